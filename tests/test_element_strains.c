/* test_element_strains.c - checks of the element op strains() (elements/
 * element.h): the strain measures and strain energy density that output
 * samples inside each element, for the beam (elements/beam.c) and the shell
 * (elements/shell.c) of Liu, Tian, Hu, Nonlinear Dyn 70 (2012) 1903-1918,
 * with docs/seed-paper-notes.md.
 *
 * Reference values are recomputed here independently of the elements: the
 * reference Jacobians |r0_xi| (beam) and |r0_xi x r0_eta| (shell) from the
 * nodal coordinates, with the element lengths l, a, b found by their own
 * fixed point, the shell shape functions in factored form (as in
 * tests/test_shell_element.c), closed-form deformations, and the element
 * measures in cross-product / 2x2-matrix form.
 *
 * Checks (each prints its numbers and can fail):
 *   0. the ops table: names and counts; the rigid body has no strains; xi
 *      outside the element is refused.
 *   1. Int density = energy() with the element's own Gauss rule (points and
 *      weights of elements/quadrature.c, the same as energy's) at random
 *      large-deformation states: beam straight and curved (36 deg arc),
 *      shell flat rectangle, parallelogram, cylinder, skewed cylinder, two
 *      rules each; <= 1e-12 relative.
 *   2. the reference state has zero strains and density at arbitrary xi
 *      (reference quantities recomputed correctly off the Gauss points), and
 *      at random states and arbitrary xi the measures equal an independent
 *      evaluation of the element's definition (beam: Eqs. (6), (17) in
 *      cross-product form; shell: Eqs. (33), (43), (56) with T = M^-T).
 *   3. closed forms: straight beam stretched by (1 + s): eps = s + s^2/2
 *      (Eq. (6)), zero curvature; straight beam bent into an arc of radius
 *      rho: |curvature rho - 1| <= the Hermite bound B(L/rho) (see
 *      hermite_curvature_bound); flat parallelogram under a homogeneous
 *      in-plane deformation F: eps = (F^T F - I)/2, zero curvatures; flat
 *      rectangle rolled onto a cylinder of radius R: curvature_11 = 1/R
 *      within B(a/R), curvature_22 = curvature_12 = 0.
 *   4. rigid motion (2.5 rad rotation + translation) leaves strains and
 *      density unchanged at random xi (1e-12 relative).
 */
#define _POSIX_C_SOURCE 199309L

#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "elements/dense.h"
#include "elements/element.h"
#include "elements/quadrature.h"

extern const ancf_element_type ancf_beam_element;  /* elements/beam.c  */
extern const ancf_element_type ancf_shell_element; /* elements/shell.c */
extern const ancf_element_type ancf_rigid_element; /* elements/rigid.c */
static const ancf_element_type *const beam = &ancf_beam_element;
static const ancf_element_type *const shell = &ancf_shell_element;

#include "test_util.h"

#define BEAM_DOF 12
#define SHELL_DOF 36
#define MAX_RULE 20
#define MAX_DATA 65536 /* bytes of element data, >= both data_size */

static const double pi = 3.14159265358979323846;

/* Aligned storage for one element's reference data. */
typedef union element_storage {
  double d;
  long double ld;
  unsigned char bytes[MAX_DATA];
} element_storage;

static void rotate3(const double Q[9], const double v[3], double out[3]) {
  for (int i = 0; i < 3; ++i)
    out[i] = Q[3 * i] * v[0] + Q[3 * i + 1] * v[1] + Q[3 * i + 2] * v[2];
}

/* e -> Q e blockwise plus a translation of the position blocks (every
 * `stride`-th 3-block from 0: beam stride 2 (r, r_x), shell 3 (r, r_x, r_y)). */
static void rigid_motion(const double Q[9], const double shift[3],
                         const double *e, int ndof, int stride, double *out) {
  for (int c = 0; 3 * c < ndof; ++c) {
    rotate3(Q, e + 3 * c, out + 3 * c);
    if (c % stride == 0)
      for (int k = 0; k < 3; ++k) out[3 * c + k] += shift[k];
  }
}

static double max_abs_diff(const double *u, const double *v, int n) {
  double m = 0.0;
  for (int i = 0; i < n; ++i) m = fmax(m, fabs(u[i] - v[i]));
  return m;
}

static double max_abs(const double *u, int n) {
  double m = 0.0;
  for (int i = 0; i < n; ++i) m = fmax(m, fabs(u[i]));
  return m;
}

/* The error bound used for the curvature of an arc of radius rho
 * interpolated by one cubic Hermite segment of length h with exact nodal
 * values and unit tangents (theta = h/rho). The Birkhoff-Priver bounds of
 * cubic Hermite interpolation, applied to u.r for every fixed unit vector u
 * (|u.r''''| <= |r''''| = 1/rho^3), give |p' - r'| <= c1 theta^3 and
 * rho |p'' - r''| <= theta^2/12, c1 = sqrt(3)/216. With |r'| = 1 and |r''| =
 * 1/rho, the measure kappa = |p' x p''| / |p'| (the beam's kbar/|r0_xi|^2
 * for a straight reference of length h, and the shell's curvature_11 of a
 * rolled rectangle, which interpolates the same 1-D Hermite arc) obeys
 *   |rho kappa - 1| <= (theta^2/12 + 2 c1 theta^3 + c1 theta^5/12)
 *                      / (1 - c1 theta^3).
 * It is rigorous (no fitted constant) and O(theta^2), the order of the
 * curvature error of the cubic interpolation. */
static double hermite_curvature_bound(double theta) {
  const double c1 = sqrt(3.0) / 216.0, t2 = theta * theta, t3 = t2 * theta;
  return (t2 / 12.0 + 2.0 * c1 * t3 + c1 * t3 * t2 / 12.0) / (1.0 - c1 * t3);
}

/* ======================================================================== */
/* Beam                                                                      */
/* ======================================================================== */

/* Errata Eq. (2): first and second xi-derivatives of S1..S4. */
static void beam_shape_derivatives(double s, double l, double dS[4],
                                   double d2S[4]) {
  dS[0] = 6 * s * (s - 1);
  dS[1] = l * (1 - s) * (1 - 3 * s);
  dS[2] = 6 * s * (1 - s);
  dS[3] = l * s * (3 * s - 2);
  d2S[0] = 12 * s - 6;
  d2S[1] = l * (6 * s - 4);
  d2S[2] = 6 - 12 * s;
  d2S[3] = l * (6 * s - 2);
}

static void beam_combine(const double coef[4], const double *e, double v[3]) {
  for (int k = 0; k < 3; ++k) {
    v[k] = 0.0;
    for (int c = 0; c < 4; ++c) v[k] += coef[c] * e[3 * c + k];
  }
}

/* l = Int |S_xi(l) e0| dxi, fixed point from the chord (20-point rule). */
static double beam_reference_length(const double *e0) {
  double x[MAX_RULE], w[MAX_RULE], chord[3];
  ancf_gauss_legendre(MAX_RULE, x, w);
  for (int k = 0; k < 3; ++k) chord[k] = e0[6 + k] - e0[k];
  double l = norm(chord, 3);
  for (int it = 0; it < 200; ++it) {
    double next = 0.0;
    for (int i = 0; i < MAX_RULE; ++i) {
      double dS[4], d2S[4], a[3];
      beam_shape_derivatives(x[i], l, dS, d2S);
      beam_combine(dS, e0, a);
      next += w[i] * norm(a, 3);
    }
    l = next;
  }
  return l;
}

/* The beam's measures in cross-product form (Eqs. (6), (17), (19), no
 * regularisation): eps, (kbar - kbar0)/|r0_xi|^2; returns |r0_xi|. */
static double beam_independent(const double *e0, const double *e, double l,
                               double xi, double measures[2]) {
  double dS[4], d2S[4], a[3], b[3], a0[3], b0[3], axb[3], a0xb0[3];
  beam_shape_derivatives(xi, l, dS, d2S);
  beam_combine(dS, e, a);
  beam_combine(d2S, e, b);
  beam_combine(dS, e0, a0);
  beam_combine(d2S, e0, b0);
  ancf_cross3(a, b, axb);
  ancf_cross3(a0, b0, a0xb0);
  const double J0 = norm(a0, 3);
  const double kbar = norm(axb, 3) / norm(a, 3), kbar0 = norm(a0xb0, 3) / J0;
  measures[0] = 0.5 * (ancf_dot3(a, a) / (J0 * J0) - 1.0);
  measures[1] = (kbar - kbar0) / (J0 * J0);
  return J0;
}

typedef struct beam_fixture {
  const char *name;
  double e0[BEAM_DOF];
  double length; /* computed here, independently of beam.c */
} beam_fixture;

/* Straight reference of length L along unit dir from start. */
static void beam_straight_coords(const double start[3], const double dir[3],
                                 double L, double stretch, double *e) {
  for (int k = 0; k < 3; ++k) {
    e[k] = start[k];
    e[3 + k] = stretch * dir[k];
    e[6 + k] = start[k] + stretch * L * dir[k];
    e[9 + k] = stretch * dir[k];
  }
}

static void make_beam_straight(beam_fixture *fx) {
  const double dir[3] = {1.0 / 3, 2.0 / 3, 2.0 / 3}, start[3] = {0.3, -0.2, 0.1};
  fx->name = "straight";
  beam_straight_coords(start, dir, 0.5, 1.0, fx->e0);
  fx->length = beam_reference_length(fx->e0);
}

/* Arc of radius rad from angle 0 to angle in the plane (x, y), unit
 * tangents, moved by Q and shift. */
static void beam_arc_coords(double rad, double angle, const double Q[9],
                            const double shift[3], double *e) {
  const double local[BEAM_DOF] = {0, 0, 0, 1, 0, 0,
                                  rad * sin(angle), rad * (1 - cos(angle)), 0,
                                  cos(angle), sin(angle), 0};
  rigid_motion(Q, shift, local, BEAM_DOF, 2, e);
}

static void make_beam_curved(beam_fixture *fx) {
  const double axis[3] = {1, 1, 1}, shift[3] = {0.1, 0.2, 0.3};
  double Q[9];
  rotation(axis, 0.7, Q);
  fx->name = "curved";
  beam_arc_coords(0.5, pi / 5.0, Q, shift, fx->e0);
  fx->length = beam_reference_length(fx->e0);
}

static ancf_element_params beam_params(double EA, double EI, int points) {
  ancf_element_params p;
  memset(&p, 0, sizeof p);
  p.E = 1.0;
  p.area = EA;
  p.inertia = EI;
  p.rho = 1.0;
  p.nu = 0.3;
  p.gauss_points = points;
  return p;
}

static void init_or_die(const ancf_element_type *T, void *data,
                        const double *e0, const ancf_element_params *p) {
  ancf_error err = {0, ""};
  if (T->data_size > MAX_DATA) {
    fprintf(stderr, "%s: data_size %zu exceeds the test's storage\n", T->name,
            T->data_size);
    exit(2);
  }
  if (T->init_reference(data, e0, p, &err) != ANCF_OK) {
    fprintf(stderr, "%s: init_reference failed: %s\n", T->name, err.message);
    exit(2);
  }
}

static void beam_random_state(prng *g, const beam_fixture *fx, double *e) {
  for (int c = 0; c < 4; ++c)
    for (int k = 0; k < 3; ++k) {
      double amp = (c % 2 == 0) ? 0.3 * fx->length : 0.5;
      e[3 * c + k] = fx->e0[3 * c + k] + amp * prng_uniform(g);
    }
}

/* Sum over the n-point rule of w_i |r0_xi(x_i)| density(x_i). */
static int beam_integrated_density(const void *data, const beam_fixture *fx,
                                   const double *e, int n, double *integral) {
  double x[MAX_RULE], w[MAX_RULE], sum = 0.0;
  ancf_gauss_legendre(n, x, w);
  for (int i = 0; i < n; ++i) {
    double out[2], density, indep[2];
    if (beam->strains(data, e, &x[i], out, &density) != ANCF_OK) return 1;
    sum += w[i] * beam_independent(fx->e0, e, fx->length, x[i], indep) * density;
  }
  *integral = sum;
  return 0;
}

static void test_beam_integral(const beam_fixture *fx, void *data,
                               int *failures) {
  static const struct { const char *name; double EA, EI; } stiffness[2] = {
      {"EA=1 EI=1e-2", 1.0, 1e-2}, {"EA=1e-3 EI=1", 1e-3, 1.0}};
  static const int rules[2] = {5, 3};
  printf("\n1. beam, %s reference (l = %.15g): Int density = energy()\n",
         fx->name, fx->length);
  for (int s = 0; s < 2; ++s)
    for (int r = 0; r < 2; ++r) {
      ancf_element_params p =
          beam_params(stiffness[s].EA, stiffness[s].EI, rules[r]);
      init_or_die(beam, data, fx->e0, &p);
      prng g = {4242u + (uint64_t)(10 * s + r)};
      double worst = 0.0;
      int bad = 0;
      for (int trial = 0; trial < 5; ++trial) {
        double e[BEAM_DOF], U, integral;
        beam_random_state(&g, fx, e);
        if (beam->energy(data, e, &U) != ANCF_OK ||
            beam_integrated_density(data, fx, e, rules[r], &integral)) {
          bad = 1;
          continue;
        }
        worst = fmax(worst, fabs(integral - U) / fabs(U));
      }
      char what[96];
      snprintf(what, sizeof what, "%s, %d points: max |Int - U| / U",
               stiffness[s].name, rules[r]);
      check_true(failures, "random states evaluate", !bad);
      check(failures, what, worst, 1e-12);
    }
}

/* Reference state zero; random states at random xi = independent form. */
static void test_beam_pointwise(const beam_fixture *fx, void *data,
                                int *failures) {
  ancf_element_params p = beam_params(1.0, 1e-2, 0);
  init_or_die(beam, data, fx->e0, &p);
  prng g = {999u};
  double worst_ref = 0.0, worst_density_ref = 0.0, worst_eps = 0.0,
         worst_kappa = 0.0;
  int bad = 0;
  for (int i = 0; i <= 20; ++i) {
    double xi = i / 20.0, out[2], density;
    if (beam->strains(data, fx->e0, &xi, out, &density) != ANCF_OK) {
      bad = 1;
      continue;
    }
    worst_ref = fmax(worst_ref, fmax(fabs(out[0]), fabs(out[1]) * fx->length));
    worst_density_ref = fmax(worst_density_ref, fabs(density));
  }
  for (int trial = 0; trial < 5; ++trial) {
    double e[BEAM_DOF];
    beam_random_state(&g, fx, e);
    for (int i = 0; i < 7; ++i) {
      double xi = 0.5 * (1.0 + prng_uniform(&g)), out[2], density, indep[2];
      if (beam->strains(data, e, &xi, out, &density) != ANCF_OK) {
        bad = 1;
        continue;
      }
      beam_independent(fx->e0, e, fx->length, xi, indep);
      worst_eps = fmax(worst_eps,
                       fabs(out[0] - indep[0]) / fmax(fabs(indep[0]), 1e-3));
      /* the curved reference's regularisation changes kbar_d - kbar0_d by
       * ~delta^2/kbar = 1e-12 kbar0^2/kbar */
      worst_kappa = fmax(worst_kappa, fabs(out[1] - indep[1]) * fx->length);
    }
  }
  printf("\n2. beam, %s reference: pointwise\n", fx->name);
  check_true(failures, "strains() evaluates at all points", !bad);
  check(failures, "reference state, 21 xi: max |eps|, |curvature| l", worst_ref,
        1e-13);
  check(failures, "reference state: max |density|", worst_density_ref, 1e-20);
  check(failures, "random xi: eps vs Eq. (6), rel.", worst_eps, 1e-12);
  check(failures, "random xi: curvature vs Eq. (17) cross form, x l",
        worst_kappa, 1e-10);
}

static void test_beam_closed_forms(void *data, int *failures) {
  const double dir[3] = {2.0 / 7, 3.0 / 7, 6.0 / 7}, start[3] = {-0.4, 0.2, 1.0};
  const double L = 0.8, EA = 2.0, EI = 0.03;
  double e0[BEAM_DOF];
  beam_straight_coords(start, dir, L, 1.0, e0);
  ancf_element_params p = beam_params(EA, EI, 0);
  init_or_die(beam, data, e0, &p);
  printf("\n3. beam closed forms (straight reference, L = %g)\n", L);
  static const double stretches[3] = {0.3, -0.2, 1e-4};
  for (int si = 0; si < 3; ++si) {
    const double s = stretches[si], eps = s + 0.5 * s * s; /* Eq. (6) */
    double e[BEAM_DOF], worst_eps = 0.0, worst_kappa = 0.0, worst_density = 0.0;
    int bad = 0;
    beam_straight_coords(start, dir, L, 1.0 + s, e);
    for (int i = 0; i <= 20; ++i) {
      double xi = i / 20.0, out[2], density;
      if (beam->strains(data, e, &xi, out, &density) != ANCF_OK) {
        bad = 1;
        continue;
      }
      /* eps = (R - R0)/(2 R0) is a difference: rounding ~1e-16 absolute,
       * so absolute errors; density errors per unit d(density)/d(eps) */
      worst_eps = fmax(worst_eps, fabs(out[0] - eps));
      worst_kappa = fmax(worst_kappa, fabs(out[1]) * L);
      worst_density =
          fmax(worst_density,
               fabs(density - 0.5 * EA * eps * eps) / (EA * fabs(eps)));
    }
    char what[96];
    check_true(failures, "stretched state evaluates", !bad);
    snprintf(what, sizeof what, "stretch 1%+g: max |eps - (s + s^2/2)|", s);
    check(failures, what, worst_eps, 1e-14);
    snprintf(what, sizeof what, "stretch 1%+g: max |curvature| L", s);
    check(failures, what, worst_kappa, 1e-13);
    snprintf(what, sizeof what,
             "stretch 1%+g: |density - EA eps^2/2| / (EA |eps|)", s);
    check(failures, what, worst_density, 1e-14);
  }
  /* Bent into an arc of radius rho through node 1 with the reference's
   * length (exact nodal r, r_x = unit tangents of the arc), in a generic
   * plane through the reference tangent. */
  const double axis[3] = {-0.3, 0.5, 0.2};
  double Q[9];
  rotation(axis, 1.1, Q);
  double prev_ratio = 0.0;
  for (int ti = 0; ti < 4; ++ti) {
    const double theta = 0.8 / (double)(1 << ti), rho = L / theta;
    const double bound = hermite_curvature_bound(theta);
    double e[BEAM_DOF], worst = 0.0, worst_eps = 0.0, worst_density = 0.0;
    int bad = 0;
    beam_arc_coords(rho, theta, Q, start, e);
    for (int i = 0; i <= 40; ++i) {
      double xi = i / 40.0, out[2], density;
      if (beam->strains(data, e, &xi, out, &density) != ANCF_OK) {
        bad = 1;
        continue;
      }
      worst = fmax(worst, fabs(out[1] * rho - 1.0));
      worst_eps = fmax(worst_eps, fabs(out[0]));
      const double closed = 0.5 * EI / (rho * rho);
      worst_density = fmax(worst_density, fabs(density - closed) / closed);
    }
    char what[112];
    check_true(failures, "arc state evaluates", !bad);
    snprintf(what, sizeof what,
             "arc L/rho = %.3f: max |curvature rho - 1| (bound %.2e)", theta,
             bound);
    check(failures, what, worst / bound, 1.0);
    printf("      |curvature rho - 1| = %.3e = %.4f theta^2 (ratio to the "
           "previous theta: %.2f); max |eps| %.2e; density vs EI/(2 rho^2): "
           "%.2e\n",
           worst, worst / (theta * theta),
           prev_ratio > 0.0 ? prev_ratio / worst : 0.0, worst_eps,
           worst_density);
    prev_ratio = worst;
  }
}

static void test_beam_rigid(const beam_fixture *fx, void *data, int *failures) {
  ancf_element_params p = beam_params(1.0, 1e-2, 0);
  init_or_die(beam, data, fx->e0, &p);
  prng g = {31337u};
  double axis[3] = {prng_uniform(&g), prng_uniform(&g), prng_uniform(&g)};
  double Q[9], shift[3] = {1.5, -2.0, 0.7};
  rotation(axis, 2.5, Q);
  double worst = 0.0, worst_density = 0.0;
  int bad = 0;
  for (int trial = 0; trial < 5; ++trial) {
    double e[BEAM_DOF], eq[BEAM_DOF];
    beam_random_state(&g, fx, e);
    rigid_motion(Q, shift, e, BEAM_DOF, 2, eq);
    for (int i = 0; i < 7; ++i) {
      double xi = 0.5 * (1.0 + prng_uniform(&g)), out[2], outq[2], dens, densq;
      if (beam->strains(data, e, &xi, out, &dens) != ANCF_OK ||
          beam->strains(data, eq, &xi, outq, &densq) != ANCF_OK) {
        bad = 1;
        continue;
      }
      const double scaled[2] = {out[0], out[1] * fx->length};
      const double scaledq[2] = {outq[0], outq[1] * fx->length};
      worst = fmax(worst, max_abs_diff(scaled, scaledq, 2) / max_abs(scaled, 2));
      worst_density = fmax(worst_density, fabs(densq - dens) / fabs(dens));
    }
  }
  printf("\n4. beam, %s reference: rigid motion (2.5 rad + translation)\n",
         fx->name);
  check_true(failures, "states evaluate", !bad);
  check(failures, "max |strains(Qe + c) - strains(e)| / max |strains|", worst,
        1e-12);
  check(failures, "max |density(Qe + c) - density(e)| / density", worst_density,
        1e-12);
}

/* ======================================================================== */
/* Shell                                                                     */
/* ======================================================================== */

/* ---- shape functions, factored (as tests/test_shell_element.c) ---------- */


typedef struct shp {
  double v[12], dx[12], dy[12], dxx[12], dxy[12], dyy[12];
} shp;

static void shape_factored(double x, double y, shp *s) {
  s->v[0] = -(x - 1)*(y - 1)*(2*x*x - x + 2*y*y - y - 1);
  s->v[1] = -x*pow(x - 1, 2)*(y - 1);
  s->v[2] = -y*(x - 1)*pow(y - 1, 2);
  s->v[3] = x*(y - 1)*(2*x*x - 3*x + 2*y*y - y);
  s->v[4] = -x*x*(x - 1)*(y - 1);
  s->v[5] = x*y*pow(y - 1, 2);
  s->v[6] = -x*y*(2*x*x - 3*x + 2*y*y - 3*y + 1);
  s->v[7] = x*x*y*(x - 1);
  s->v[8] = x*y*y*(y - 1);
  s->v[9] = y*(x - 1)*(2*x*x - x + 2*y*y - 3*y);
  s->v[10] = x*y*pow(x - 1, 2);
  s->v[11] = -y*y*(x - 1)*(y - 1);
  s->dx[0] = -(y - 1)*(6*x*x - 6*x + 2*y*y - y);
  s->dx[1] = -(x - 1)*(3*x - 1)*(y - 1);
  s->dx[2] = -y*pow(y - 1, 2);
  s->dx[3] = (y - 1)*(6*x*x - 6*x + 2*y*y - y);
  s->dx[4] = -x*(3*x - 2)*(y - 1);
  s->dx[5] = y*pow(y - 1, 2);
  s->dx[6] = -y*(6*x*x - 6*x + 2*y*y - 3*y + 1);
  s->dx[7] = x*y*(3*x - 2);
  s->dx[8] = y*y*(y - 1);
  s->dx[9] = y*(6*x*x - 6*x + 2*y*y - 3*y + 1);
  s->dx[10] = y*(x - 1)*(3*x - 1);
  s->dx[11] = -y*y*(y - 1);
  s->dy[0] = -(x - 1)*(2*x*x - x + 6*y*y - 6*y);
  s->dy[1] = -x*pow(x - 1, 2);
  s->dy[2] = -(x - 1)*(y - 1)*(3*y - 1);
  s->dy[3] = x*(2*x*x - 3*x + 6*y*y - 6*y + 1);
  s->dy[4] = -x*x*(x - 1);
  s->dy[5] = x*(y - 1)*(3*y - 1);
  s->dy[6] = -x*(2*x*x - 3*x + 6*y*y - 6*y + 1);
  s->dy[7] = x*x*(x - 1);
  s->dy[8] = x*y*(3*y - 2);
  s->dy[9] = (x - 1)*(2*x*x - x + 6*y*y - 6*y);
  s->dy[10] = x*pow(x - 1, 2);
  s->dy[11] = -y*(x - 1)*(3*y - 2);
  s->dxx[0] = -6*(2*x - 1)*(y - 1);
  s->dxx[1] = -2*(3*x - 2)*(y - 1);
  s->dxx[2] = 0;
  s->dxx[3] = 6*(2*x - 1)*(y - 1);
  s->dxx[4] = -2*(3*x - 1)*(y - 1);
  s->dxx[5] = 0;
  s->dxx[6] = -6*y*(2*x - 1);
  s->dxx[7] = 2*y*(3*x - 1);
  s->dxx[8] = 0;
  s->dxx[9] = 6*y*(2*x - 1);
  s->dxx[10] = 2*y*(3*x - 2);
  s->dxx[11] = 0;
  s->dxy[0] = -6*x*x + 6*x - 6*y*y + 6*y - 1;
  s->dxy[1] = -(x - 1)*(3*x - 1);
  s->dxy[2] = -(y - 1)*(3*y - 1);
  s->dxy[3] = 6*x*x - 6*x + 6*y*y - 6*y + 1;
  s->dxy[4] = -x*(3*x - 2);
  s->dxy[5] = (y - 1)*(3*y - 1);
  s->dxy[6] = -6*x*x + 6*x - 6*y*y + 6*y - 1;
  s->dxy[7] = x*(3*x - 2);
  s->dxy[8] = y*(3*y - 2);
  s->dxy[9] = 6*x*x - 6*x + 6*y*y - 6*y + 1;
  s->dxy[10] = (x - 1)*(3*x - 1);
  s->dxy[11] = -y*(3*y - 2);
  s->dyy[0] = -6*(x - 1)*(2*y - 1);
  s->dyy[1] = 0;
  s->dyy[2] = -2*(x - 1)*(3*y - 2);
  s->dyy[3] = 6*x*(2*y - 1);
  s->dyy[4] = 0;
  s->dyy[5] = 2*x*(3*y - 2);
  s->dyy[6] = -6*x*(2*y - 1);
  s->dyy[7] = 0;
  s->dyy[8] = 2*x*(3*y - 1);
  s->dyy[9] = 6*(x - 1)*(2*y - 1);
  s->dyy[10] = 0;
  s->dyy[11] = -2*(x - 1)*(3*y - 1);
}

/* Scales the gradient functions by the edge lengths a (x) and b (y). */
static void shape_scaled(double x, double y, double a, double b, shp *s) {
  shape_factored(x, y, s);
  for (int c = 0; c < 12; ++c) {
    double k = c % 3 == 1 ? a : c % 3 == 2 ? b : 1.0;
    s->v[c] *= k; s->dx[c] *= k; s->dy[c] *= k;
    s->dxx[c] *= k; s->dxy[c] *= k; s->dyy[c] *= k;
  }
}

static void shell_combine(const double coef[12], const double *e, double v[3]) {
  for (int k = 0; k < 3; ++k) {
    v[k] = 0.0;
    for (int c = 0; c < 12; ++c) v[k] += coef[c] * e[3 * c + k];
  }
}

typedef struct shell_fixture {
  const char *name;
  double e0[SHELL_DOF];
  double a, b;  /* edge lengths (Hermite arc lengths, fixed point here) */
  double size;  /* sqrt(a b): scale of positions and of 1/curvature    */
} shell_fixture;

/* Isometric maps of the parameter plane (u, v): kind 0 flat (u, v, 0),
 * kind 1 cylinder of radius R about an axis parallel to y at height R
 * (u arc length; the axis lies on the +z side, the side of n0 = +z). */
static void surface(int kind, double R, double u, double v, double r[3],
                    double ru[3], double rv[3]) {
  if (kind == 0) {
    r[0] = u; r[1] = v; r[2] = 0.0;
    ru[0] = 1; ru[1] = 0; ru[2] = 0;
  } else {
    r[0] = R * sin(u / R); r[1] = v; r[2] = R * (1.0 - cos(u / R));
    ru[0] = cos(u / R); ru[1] = 0; ru[2] = sin(u / R);
  }
  rv[0] = 0; rv[1] = 1; rv[2] = 0;
}

/* Nodes at P, P+A, P+A+B, P+B of the parameter plane mapped by surface();
 * exact positions and unit edge tangents (A, B directions) as gradients. */
static void patch_coordinates(int kind, double R, const double P[2],
                              const double A[2], const double B[2],
                              double *e) {
  const double cu[4] = {0, 1, 1, 0}, cv[4] = {0, 0, 1, 1};
  const double la = hypot(A[0], A[1]), lb = hypot(B[0], B[1]);
  for (int k = 0; k < 4; ++k) {
    const double u = P[0] + cu[k] * A[0] + cv[k] * B[0];
    const double v = P[1] + cu[k] * A[1] + cv[k] * B[1];
    double r[3], ru[3], rv[3];
    surface(kind, R, u, v, r, ru, rv);
    for (int j = 0; j < 3; ++j) {
      e[9 * k + j] = r[j];
      e[9 * k + 3 + j] = (ru[j] * A[0] + rv[j] * A[1]) / la;
      e[9 * k + 6 + j] = (ru[j] * B[0] + rv[j] * B[1]) / lb;
    }
  }
}

/* Hermite arc length of edge (i, j) with gradient block go, fixed point. */
static double shell_edge_length(const double *e0, int i, int j, int go) {
  double x[MAX_RULE], w[MAX_RULE], d[3];
  ancf_gauss_legendre(MAX_RULE, x, w);
  for (int k = 0; k < 3; ++k) d[k] = e0[9 * j + k] - e0[9 * i + k];
  double l = norm(d, 3);
  for (int it = 0; it < 200; ++it) {
    double next = 0.0;
    for (int m = 0; m < MAX_RULE; ++m) {
      const double s = x[m], h1 = 6 * s * (s - 1),
                   h2 = l * (1 - s) * (1 - 3 * s), h4 = l * s * (3 * s - 2);
      double t[3];
      for (int k = 0; k < 3; ++k)
        t[k] = h1 * (e0[9 * i + k] - e0[9 * j + k]) +
               h2 * e0[9 * i + 3 * go + k] + h4 * e0[9 * j + 3 * go + k];
      next += w[m] * norm(t, 3);
    }
    l = next;
  }
  return l;
}

static void finish_shell_fixture(shell_fixture *fx) {
  fx->a = shell_edge_length(fx->e0, 0, 1, 1);
  fx->b = shell_edge_length(fx->e0, 0, 3, 2);
  fx->size = sqrt(fx->a * fx->b);
}

static void make_shell_flat(shell_fixture *fx, const char *name, double a,
                            double b, double cos_theta) {
  const double P[2] = {0.1, -0.05}, A[2] = {a, 0.0};
  const double B[2] = {b * cos_theta, b * sqrt(1.0 - cos_theta * cos_theta)};
  fx->name = name;
  patch_coordinates(0, 0.0, P, A, B, fx->e0);
  finish_shell_fixture(fx);
}

static void make_shell_cylinder(shell_fixture *fx, const char *name,
                                double skew) {
  const double R = 0.5, P[2] = {0.05, 0.0};
  const double A[2] = {R * pi / 6.0, 0.0}, B[2] = {skew, 0.2};
  fx->name = name;
  patch_coordinates(1, R, P, A, B, fx->e0);
  finish_shell_fixture(fx);
}

static ancf_element_params shell_params(double nu, double t, int gauss) {
  ancf_element_params p;
  memset(&p, 0, sizeof p);
  p.E = 1.0;
  p.nu = nu;
  p.thickness = t;
  p.rho = 1.0;
  p.gauss_points = gauss;
  return p;
}

static void shell_random_state(prng *g, const shell_fixture *fx, double amp,
                               double *e) {
  for (int i = 0; i < SHELL_DOF; ++i) {
    const double scale = (i % 9) < 3 ? fx->size : 1.0;
    e[i] = fx->e0[i] + amp * scale * prng_uniform(g);
  }
}

/* The shell's measures by 2x2 matrix algebra (Eqs. (25), (33), (43) with
 * n0, (56)): [eps11, eps22, eps12, k11, k22, k12] in the frame e1 =
 * unit(g0_1), e2 = n0 x e1, T = M^-T; returns |g0_1 x g0_2|. */
static double shell_independent(const shell_fixture *fx, const double *e,
                                double x, double y, double out[6]) {
  shp s;
  shape_scaled(x, y, fx->a, fx->b, &s);
  double G[2][3], Gc[2][3], R0[3][3], Rc[3][3];
  shell_combine(s.dx, fx->e0, G[0]);
  shell_combine(s.dy, fx->e0, G[1]);
  shell_combine(s.dx, e, Gc[0]);
  shell_combine(s.dy, e, Gc[1]);
  shell_combine(s.dxx, fx->e0, R0[0]);
  shell_combine(s.dyy, fx->e0, R0[1]);
  shell_combine(s.dxy, fx->e0, R0[2]);
  shell_combine(s.dxx, e, Rc[0]);
  shell_combine(s.dyy, e, Rc[1]);
  shell_combine(s.dxy, e, Rc[2]);
  double t0[3], n0[3], tc[3], nc[3], e1[3], e2[3];
  ancf_cross3(G[0], G[1], t0);
  ancf_cross3(Gc[0], Gc[1], tc);
  const double J0 = norm(t0, 3), Jc = norm(tc, 3), l1 = norm(G[0], 3);
  for (int k = 0; k < 3; ++k) {
    n0[k] = t0[k] / J0;
    nc[k] = tc[k] / Jc;
    e1[k] = G[0][k] / l1;
  }
  ancf_cross3(n0, e1, e2);
  const double M[2][2] = {{ancf_dot3(G[0], e1), ancf_dot3(G[0], e2)},
                          {ancf_dot3(G[1], e1), ancf_dot3(G[1], e2)}};
  const double det = M[0][0] * M[1][1] - M[0][1] * M[1][0];
  const double T[2][2] = {{M[1][1] / det, -M[1][0] / det},
                          {-M[0][1] / det, M[0][0] / det}}; /* M^-T */
  double Em[2][2], Km[2][2];
  const int ia[3] = {0, 1, 0}, ib[3] = {0, 1, 1};
  for (int q = 0; q < 3; ++q) {
    const int A = ia[q], B = ib[q];
    Em[A][B] = Em[B][A] =
        0.5 * (ancf_dot3(Gc[A], Gc[B]) - ancf_dot3(G[A], G[B]));
    Km[A][B] = Km[B][A] = ancf_dot3(Rc[q], nc) - ancf_dot3(R0[q], n0);
  }
  double eps[2][2] = {{0}}, kap[2][2] = {{0}};
  for (int I = 0; I < 2; ++I)
    for (int J = 0; J < 2; ++J)
      for (int A = 0; A < 2; ++A)
        for (int B = 0; B < 2; ++B) {
          eps[I][J] += T[A][I] * Em[A][B] * T[B][J];
          kap[I][J] += T[A][I] * Km[A][B] * T[B][J];
        }
  out[0] = eps[0][0]; out[1] = eps[1][1]; out[2] = eps[0][1];
  out[3] = kap[0][0]; out[4] = kap[1][1]; out[5] = kap[0][1];
  return J0;
}

static void shell_scale(const shell_fixture *fx, const double in[6],
                        double out[6]) {
  for (int i = 0; i < 6; ++i) out[i] = i < 3 ? in[i] : in[i] * fx->size;
}

static void test_shell_integral(const shell_fixture *fx, void *data,
                                int *failures) {
  static const double thickness[2] = {0.01, 0.3};
  static const int rules[2] = {3, 4};
  printf("\n1. shell, %s (a = %.6g, b = %.6g): Int density dA0 = energy()\n",
         fx->name, fx->a, fx->b);
  for (int ti = 0; ti < 2; ++ti)
    for (int r = 0; r < 2; ++r) {
      const int n = rules[r];
      ancf_element_params p = shell_params(0.3, thickness[ti], n);
      init_or_die(shell, data, fx->e0, &p);
      prng g = {777u + (uint64_t)(10 * ti + r)};
      double x[MAX_RULE], w[MAX_RULE], worst = 0.0;
      int bad = 0;
      ancf_gauss_legendre(n, x, w);
      for (int trial = 0; trial < 5; ++trial) {
        double e[SHELL_DOF], U, sum = 0.0;
        shell_random_state(&g, fx, 0.25, e);
        if (shell->energy(data, e, &U) != ANCF_OK) {
          bad = 1;
          continue;
        }
        for (int i = 0; i < n; ++i)
          for (int j = 0; j < n; ++j) {
            const double xi[2] = {x[i], x[j]};
            double out[6], density, indep[6];
            if (shell->strains(data, e, xi, out, &density) != ANCF_OK) {
              bad = 1;
              continue;
            }
            sum += w[i] * w[j] *
                   shell_independent(fx, e, x[i], x[j], indep) * density;
          }
        worst = fmax(worst, fabs(sum - U) / fabs(U));
      }
      char what[96];
      snprintf(what, sizeof what, "t = %g, %dx%d points: max |Int - U| / U",
               thickness[ti], n, n);
      check_true(failures, "random states evaluate", !bad);
      check(failures, what, worst, 1e-12);
    }
}

static void test_shell_pointwise(const shell_fixture *fx, void *data,
                                 int *failures) {
  ancf_element_params p = shell_params(0.3, 0.05, 0);
  init_or_die(shell, data, fx->e0, &p);
  double worst_ref = 0.0, worst_density_ref = 0.0, worst = 0.0;
  int bad = 0;
  for (int i = 0; i <= 6; ++i)
    for (int j = 0; j <= 6; ++j) {
      const double xi[2] = {i / 6.0, j / 6.0};
      double out[6], scaled[6], density;
      if (shell->strains(data, fx->e0, xi, out, &density) != ANCF_OK) {
        bad = 1;
        continue;
      }
      shell_scale(fx, out, scaled);
      worst_ref = fmax(worst_ref, max_abs(scaled, 6));
      worst_density_ref = fmax(worst_density_ref, fabs(density));
    }
  prng g = {2024u};
  for (int trial = 0; trial < 5; ++trial) {
    double e[SHELL_DOF];
    shell_random_state(&g, fx, 0.25, e);
    for (int i = 0; i < 7; ++i) {
      const double xi[2] = {0.5 * (1.0 + prng_uniform(&g)),
                            0.5 * (1.0 + prng_uniform(&g))};
      double out[6], indep[6], so[6], si[6], density;
      if (shell->strains(data, e, xi, out, &density) != ANCF_OK) {
        bad = 1;
        continue;
      }
      shell_independent(fx, e, xi[0], xi[1], indep);
      shell_scale(fx, out, so);
      shell_scale(fx, indep, si);
      worst = fmax(worst, max_abs_diff(so, si, 6) / max_abs(si, 6));
    }
  }
  printf("\n2. shell, %s: pointwise\n", fx->name);
  check_true(failures, "strains() evaluates at all points", !bad);
  check(failures, "reference, 7x7 points: max |eps|, |curvature| sqrt(ab)",
        worst_ref, 1e-13);
  check(failures, "reference state: max |density|", worst_density_ref, 1e-24);
  check(failures, "random xi: vs 2x2-matrix form, max diff / max", worst,
        1e-12);
}

static void test_shell_closed_forms(void *data, int *failures) {
  printf("\n3. shell closed forms\n");
  /* Homogeneous in-plane deformation r = Q F X + c of a flat parallelogram
   * in the plane z = 0 with edge 1-2 along x: the frame of Eq. (25) is
   * (x, y), so eps = (F^T F - I)/2 there and the curvatures vanish. */
  shell_fixture fx;
  make_shell_flat(&fx, "parallelogram", 0.3, 0.2, 0.6);
  const double t = 0.02, nu = 0.25, Dp = 1.0 / (1.0 - nu * nu);
  ancf_element_params p = shell_params(nu, t, 0);
  init_or_die(shell, data, fx.e0, &p);
  static const double F_cases[3][4] = {/* F11, F12, F21, F22 */
                                       {1.2, 0.0, 0.0, 0.9},
                                       {1.1, 0.3, -0.1, 0.8},
                                       {1.0, 1e-4, 0.0, 1.0}};
  const double axis[3] = {0.4, -0.7, 0.2}, shift[3] = {0.3, 0.1, -0.5};
  double Q[9];
  rotation(axis, 0.9, Q);
  for (int fc = 0; fc < 3; ++fc) {
    const double *F = F_cases[fc];
    double e[SHELL_DOF];
    for (int c = 0; c < 12; ++c) { /* every 3-block: F applied, then Q */
      const double *v = fx.e0 + 3 * c;
      const double Fv[3] = {F[0] * v[0] + F[1] * v[1],
                            F[2] * v[0] + F[3] * v[1], v[2]};
      rotate3(Q, Fv, e + 3 * c);
      if (c % 3 == 0)
        for (int k = 0; k < 3; ++k) e[3 * c + k] += shift[k];
    }
    const double exact[3] = {0.5 * (F[0] * F[0] + F[2] * F[2] - 1.0),
                             0.5 * (F[1] * F[1] + F[3] * F[3] - 1.0),
                             0.5 * (F[0] * F[1] + F[2] * F[3])};
    const double ev[3] = {exact[0], exact[1], 2.0 * exact[2]};
    const double density_exact =
        0.5 * t * Dp * (ev[0] * ev[0] + ev[1] * ev[1] + 2 * nu * ev[0] * ev[1] +
                        0.5 * (1 - nu) * ev[2] * ev[2]);
    double worst = 0.0, worst_k = 0.0, worst_density = 0.0;
    int bad = 0;
    for (int i = 0; i <= 4; ++i)
      for (int j = 0; j <= 4; ++j) {
        const double xi[2] = {i / 4.0, j / 4.0};
        double out[6], density;
        if (shell->strains(data, e, xi, out, &density) != ANCF_OK) {
          bad = 1;
          continue;
        }
        /* absolute (eps is formed from G - G0, rounding ~1e-16 absolute);
         * density per unit of its sensitivity t Dp |eps| */
        worst = fmax(worst, max_abs_diff(out, exact, 3));
        worst_k = fmax(worst_k, max_abs(out + 3, 3) * fx.size);
        worst_density = fmax(worst_density, fabs(density - density_exact) /
                                                 (t * Dp * max_abs(ev, 3)));
      }
    char what[112];
    check_true(failures, "homogeneous state evaluates", !bad);
    snprintf(what, sizeof what,
             "F = [%g %g; %g %g]: max |eps - (F^T F - I)/2|", F[0], F[1], F[2],
             F[3]);
    check(failures, what, worst, 1e-14);
    check(failures, "  max |curvature_ab| sqrt(ab)", worst_k, 1e-13);
    check(failures, "  |density - t/2 eps^T D eps| / (t D |eps|)", worst_density,
          1e-14);
  }

  /* A flat a x b rectangle rolled onto a cylinder of radius R about an axis
   * parallel to its edge 1-4, on the +n side (inextensible map, exact nodal
   * r, r_x, r_y): curvature_11 = 1/R along e1 within the Hermite bound of
   * the beam (the element interpolates the rolled direction by the same
   * 1-D cubic Hermite, the straight one exactly), curvature_22 =
   * curvature_12 = 0, eps_22 = eps_12 = 0. */
  const double a = 0.3, b = 0.2, P[2] = {0.0, 0.0}, A[2] = {a, 0.0},
               B[2] = {0.0, b};
  shell_fixture rect;
  rect.name = "rectangle";
  patch_coordinates(0, 0.0, P, A, B, rect.e0);
  finish_shell_fixture(&rect);
  init_or_die(shell, data, rect.e0, &p);
  double prev = 0.0;
  for (int ti = 0; ti < 4; ++ti) {
    const double theta = 0.8 / (double)(1 << ti), R = a / theta;
    const double bound = hermite_curvature_bound(theta);
    double e[SHELL_DOF], worst = 0.0, worst_other = 0.0, worst_e11 = 0.0,
                         worst_shear = 0.0;
    int bad = 0;
    patch_coordinates(1, R, P, A, B, e);
    for (int i = 0; i <= 8; ++i)
      for (int j = 0; j <= 4; ++j) {
        const double xi[2] = {i / 8.0, j / 4.0};
        double out[6], density;
        if (shell->strains(data, e, xi, out, &density) != ANCF_OK) {
          bad = 1;
          continue;
        }
        worst = fmax(worst, fabs(out[3] * R - 1.0));
        worst_other = fmax(worst_other, fmax(fabs(out[4]), fabs(out[5])) * R);
        worst_e11 = fmax(worst_e11, fabs(out[0]));
        worst_shear = fmax(worst_shear, fmax(fabs(out[1]), fabs(out[2])));
      }
    char what[112];
    check_true(failures, "rolled state evaluates", !bad);
    snprintf(what, sizeof what,
             "rolled a/R = %.3f: max |curvature_11 R - 1| (bound %.2e)", theta,
             bound);
    check(failures, what, worst / bound, 1.0);
    check(failures, "  max |curvature_22|, |curvature_12| x R", worst_other,
          1e-12);
    check(failures, "  max |eps_22|, |eps_12|", worst_shear, 1e-14);
    printf("      |curvature_11 R - 1| = %.3e = %.4f theta^2 (ratio to the "
           "previous: %.2f); max |eps_11| %.2e\n",
           worst, worst / (theta * theta), prev > 0.0 ? prev / worst : 0.0,
           worst_e11);
    prev = worst;
  }
}

static void test_shell_rigid(const shell_fixture *fx, void *data,
                             int *failures) {
  ancf_element_params p = shell_params(0.3, 0.05, 0);
  init_or_die(shell, data, fx->e0, &p);
  prng g = {4711u};
  double axis[3] = {prng_uniform(&g), prng_uniform(&g), prng_uniform(&g)};
  double Q[9], shift[3] = {1.5, -2.0, 0.7};
  rotation(axis, 2.5, Q);
  double worst = 0.0, worst_density = 0.0;
  int bad = 0;
  for (int trial = 0; trial < 5; ++trial) {
    double e[SHELL_DOF], eq[SHELL_DOF];
    shell_random_state(&g, fx, 0.25, e);
    rigid_motion(Q, shift, e, SHELL_DOF, 3, eq);
    for (int i = 0; i < 7; ++i) {
      const double xi[2] = {0.5 * (1.0 + prng_uniform(&g)),
                            0.5 * (1.0 + prng_uniform(&g))};
      double out[6], outq[6], so[6], sq[6], dens, densq;
      if (shell->strains(data, e, xi, out, &dens) != ANCF_OK ||
          shell->strains(data, eq, xi, outq, &densq) != ANCF_OK) {
        bad = 1;
        continue;
      }
      shell_scale(fx, out, so);
      shell_scale(fx, outq, sq);
      worst = fmax(worst, max_abs_diff(so, sq, 6) / max_abs(so, 6));
      worst_density = fmax(worst_density, fabs(densq - dens) / fabs(dens));
    }
  }
  printf("\n4. shell, %s: rigid motion (2.5 rad + translation)\n", fx->name);
  check_true(failures, "states evaluate", !bad);
  check(failures, "max |strains(Qe + c) - strains(e)| / max |strains|", worst,
        1e-12);
  check(failures, "max |density(Qe + c) - density(e)| / density", worst_density,
        1e-12);
}

/* ======================================================================== */

static void test_ops_table(void *beam_data, void *shell_data, int *failures) {
  static const char *const beam_names[2] = {"axial_strain", "curvature"};
  static const char *const shell_names[6] = {
      "membrane_strain_11", "membrane_strain_22", "membrane_strain_12",
      "curvature_11",       "curvature_22",       "curvature_12"};
  printf("0. ops table\n");
  int ok = beam->strains && beam->nstrains == 2 && beam->strain_names;
  for (int i = 0; ok && i < 2; ++i)
    ok = strcmp(beam->strain_names[i], beam_names[i]) == 0;
  check_true(failures, "beam: strains, nstrains = 2, names", ok);
  ok = shell->strains && shell->nstrains == 6 && shell->strain_names;
  for (int i = 0; ok && i < 6; ++i)
    ok = strcmp(shell->strain_names[i], shell_names[i]) == 0;
  check_true(failures, "shell: strains, nstrains = 6, names", ok);
  check_true(failures, "rigid: strains NULL, nstrains 0, names NULL",
             !ancf_rigid_element.strains && ancf_rigid_element.nstrains == 0 &&
                 !ancf_rigid_element.strain_names);
  /* xi outside the element is refused */
  beam_fixture bf;
  make_beam_straight(&bf);
  ancf_element_params bp = beam_params(1.0, 1e-2, 0);
  init_or_die(beam, beam_data, bf.e0, &bp);
  shell_fixture sf;
  make_shell_flat(&sf, "rectangle", 0.3, 0.2, 0.0);
  ancf_element_params sp = shell_params(0.3, 0.01, 0);
  init_or_die(shell, shell_data, sf.e0, &sp);
  double out[6], density;
  const double beam_out[2] = {-0.1, 1.0 + 1e-12};
  const double shell_out[3][2] = {{-1e-9, 0.5}, {0.5, 1.5}, {NAN, 0.5}};
  int refused = 1;
  for (int i = 0; i < 2; ++i)
    refused &= beam->strains(beam_data, bf.e0, &beam_out[i], out, &density) != 0;
  for (int i = 0; i < 3; ++i)
    refused &= shell->strains(shell_data, sf.e0, shell_out[i], out, &density) != 0;
  check_true(failures, "xi outside [0, 1]^dim (or NaN) refused", refused);
}

int main(void) {
  int failures = 0;
  element_storage *storage = malloc(2 * sizeof *storage);
  if (!storage) return 2;
  void *bdata = storage[0].bytes, *sdata = storage[1].bytes;
  printf("strains op: beam data %zu B, shell data %zu B\n", beam->data_size,
         shell->data_size);
  test_ops_table(bdata, sdata, &failures);

  beam_fixture beams[2];
  make_beam_straight(&beams[0]);
  make_beam_curved(&beams[1]);
  for (int i = 0; i < 2; ++i) {
    test_beam_integral(&beams[i], bdata, &failures);
    test_beam_pointwise(&beams[i], bdata, &failures);
  }
  test_beam_closed_forms(bdata, &failures);
  for (int i = 0; i < 2; ++i) test_beam_rigid(&beams[i], bdata, &failures);

  shell_fixture shells[4];
  make_shell_flat(&shells[0], "flat rectangle", 0.3, 0.2, 0.0);
  make_shell_flat(&shells[1], "flat parallelogram", 0.3, 0.2, 0.6);
  make_shell_cylinder(&shells[2], "cylindrical patch", 0.0);
  make_shell_cylinder(&shells[3], "skewed cylindrical patch", 0.06);
  for (int i = 0; i < 4; ++i) {
    test_shell_integral(&shells[i], sdata, &failures);
    test_shell_pointwise(&shells[i], sdata, &failures);
  }
  test_shell_closed_forms(sdata, &failures);
  for (int i = 0; i < 4; ++i) test_shell_rigid(&shells[i], sdata, &failures);

  free(storage);
  printf("\n%s: %d failure(s)\n", failures ? "FAILED" : "passed", failures);
  return failures ? 1 : 0;
}
