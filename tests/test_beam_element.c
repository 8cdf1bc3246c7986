/* test_beam_element.c - checks of elements/beam.c, the spatial curved
 * slender-beam element of gradient-deficient ANCF (Liu, Tian, Hu, Nonlinear
 * Dyn 70 (2012) 1903-1918, Sect. 2 and 4.1, with docs/seed-paper-notes.md).
 *
 * Reference values come from the element's own definition, recomputed here
 * independently: the energy Eq. (19) with kbar = |r_xi x r_xixi| / |r_xi|
 * (Eq. (17), cross-product form, no regularisation), finite differences for
 * the force and Jacobian, the exact axial energy of a uniformly stretched
 * straight beam, rigid-motion invariance, and the total mass rho A l.
 *
 * Checks (each prints its numbers and can fail):
 *   1. force = central FD of energy, Jacobian = central FD of force, at 5
 *      random large-deformation states, straight and curved (36 deg arc,
 *      radius 0.5) references, three stiffness ratios; ||.|| ratio <= 1e-6.
 *   2. rigid motion (translation + 2.5 rad rotation): energy unchanged
 *      (1e-12), f(Qe) = Q f(e) (1e-10), K(Qe) = Q K(e) Q^T (1e-10).
 *   3. exactly straight current states: finite; straight reference unstretched:
 *      U = 0, f = 0; uniformly stretched: U = EA l eps^2 / 2.
 *   4. curved reference bent exactly straight: finite, energy close to the
 *      unregularised one; slightly off straight (1% of the reference
 *      curvature): force close to the FD gradient of the unregularised energy.
 *   5. reference state: zero energy and force.
 *   6. mass matrix symmetric, u^T M u = rho A l, gravity sums to rho A l g.
 *   7. element energy = independent energy at random states.
 *   8. bad input is rejected (parameters, gauss_points, degenerate element,
 *      zero tangent, non-finite coordinates).
 *   1, 2 are repeated with bending_exact = 1 (Reissner's extensible rod,
 *   eps = |r'| - 1, kappa = |r' x r''| / |r'|^2), same tolerances, and
 *   9. bending: exact: energy = an independent evaluation of the rod's
 *      definition (cross product of r' and r'' in arc length), strains()
 *      integrating to energy(), reference state, uniform stretch
 *      (U = EA l (lambda - 1)^2 / 2), the measures' relation to the paper's
 *      on a straight reference, bending_exact = 2 rejected.
 * Also prints a Gauss-point convergence table and timings (not pass/fail).
 */
#define _POSIX_C_SOURCE 199309L

#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "elements/dense.h"
#include "elements/element.h"

#define NDOF 12
#define MAX_POINTS 20

extern const ancf_element_type ancf_beam_element; /* elements/beam.c */
static const ancf_element_type *const beam = &ancf_beam_element;

#include "test_util.h"

static void rotate3(const double Q[9], const double v[3], double out[3]) {
  for (int i = 0; i < 3; ++i)
    out[i] = Q[3 * i] * v[0] + Q[3 * i + 1] * v[1] + Q[3 * i + 2] * v[2];
}

/* e -> Q e blockwise, plus translation of the two position blocks. */
static void rigid_motion(const double Q[9], const double shift[3],
                         const double *e, double *out) {
  for (int c = 0; c < 4; ++c) {
    rotate3(Q, e + 3 * c, out + 3 * c);
    if (c % 2 == 0)
      for (int k = 0; k < 3; ++k) out[3 * c + k] += shift[k];
  }
}

/* ---- independent evaluation of the element's definition ---------------- */

/* Gauss-Legendre on [0,1] by Newton on the three-term recurrence. */
static void gauss_rule(int n, double *x, double *w) {
  for (int i = 0; i < n; ++i) {
    double t = cos(acos(-1.0) * (i + 0.75) / (n + 0.5)), p1 = 0, p0 = 0, dp = 1;
    for (int it = 0; it < 60; ++it) {
      p0 = 1.0;
      p1 = t;
      for (int k = 2; k <= n; ++k) {
        double p2 = ((2.0 * k - 1.0) * t * p1 - (k - 1.0) * p0) / k;
        p0 = p1;
        p1 = p2;
      }
      dp = n * (p0 - t * p1) / (1.0 - t * t);
      t -= p1 / dp;
    }
    x[i] = 0.5 * (1.0 + t);
    w[i] = 1.0 / ((1.0 - t * t) * dp * dp);
  }
}

/* Errata Eq. (2): first and second xi-derivatives of S1..S4. */
static void shape_derivatives(double s, double l, double dS[4], double d2S[4]) {
  dS[0] = 6 * s * (s - 1);
  dS[1] = l * (1 - s) * (1 - 3 * s);
  dS[2] = 6 * s * (1 - s);
  dS[3] = l * s * (3 * s - 2);
  d2S[0] = 12 * s - 6;
  d2S[1] = l * (6 * s - 4);
  d2S[2] = 6 - 12 * s;
  d2S[3] = l * (6 * s - 2);
}

/* Errata Eq. (2): S1..S4. */
static void shape_values(double s, double l, double S[4]) {
  S[0] = (1 - s) * (1 - s) * (1 + 2 * s);
  S[1] = l * s * (1 - s) * (1 - s);
  S[2] = s * s * (3 - 2 * s);
  S[3] = l * s * s * (s - 1);
}

static void combine(const double coef[4], const double *e, double v[3]) {
  for (int k = 0; k < 3; ++k) {
    v[k] = 0.0;
    for (int c = 0; c < 4; ++c) v[k] += coef[c] * e[3 * c + k];
  }
}

/* l = Int |S_xi(l) e0| dxi, fixed point from the chord (20-point rule). */
static double reference_length(const double *e0) {
  double x[MAX_POINTS], w[MAX_POINTS], l = 0.0, chord[3];
  gauss_rule(MAX_POINTS, x, w);
  for (int k = 0; k < 3; ++k) chord[k] = e0[6 + k] - e0[k];
  l = norm(chord, 3);
  for (int it = 0; it < 200; ++it) {
    double next = 0.0;
    for (int i = 0; i < MAX_POINTS; ++i) {
      double dS[4], d2S[4], a[3];
      shape_derivatives(x[i], l, dS, d2S);
      combine(dS, e0, a);
      next += w[i] * norm(a, 3);
    }
    l = next;
  }
  return l;
}

/* Eq. (19) with Eq. (17) in cross-product form, unregularised, n points. */
static double exact_energy(const double *e, const double *e0, double l, int n,
                           double EA, double EI) {
  double x[MAX_POINTS], w[MAX_POINTS], U = 0.0;
  gauss_rule(n, x, w);
  for (int i = 0; i < n; ++i) {
    double dS[4], d2S[4], a[3], b[3], a0[3], b0[3], axb[3], a0xb0[3];
    shape_derivatives(x[i], l, dS, d2S);
    combine(dS, e, a);
    combine(d2S, e, b);
    combine(dS, e0, a0);
    combine(d2S, e0, b0);
    ancf_cross3(a, b, axb);
    ancf_cross3(a0, b0, a0xb0);
    double J0 = norm(a0, 3);
    double eps = 0.5 * (ancf_dot3(a, a) / (J0 * J0) - 1.0);
    double kbar = norm(axb, 3) / norm(a, 3), kbar0 = norm(a0xb0, 3) / J0;
    double dk = kbar - kbar0;
    U += w[i] * J0 * 0.5 * (EA * eps * eps + EI * dk * dk / pow(J0, 4));
  }
  return U;
}

/* bending: exact, recomputed from its definition (Reissner's extensible
 * rod): ' = d/dS = |r0_xi|^-1 d/dxi, eps = |r'| - 1, kappa = |r' x r''| /
 * |r'|^2, U = Int EA/2 eps^2 + EI/2 (kappa - kappa0)^2 dS, n points,
 * unregularised. r'' is formed with the d|r0_xi|/dxi term, which the cross
 * product with r' removes: an independent route to the element's kx. */
static double exact_rod_energy(const double *e, const double *e0, double l,
                               int n, double EA, double EI) {
  double x[MAX_POINTS], w[MAX_POINTS], U = 0.0;
  gauss_rule(n, x, w);
  for (int i = 0; i < n; ++i) {
    double dS[4], d2S[4], a[3], b[3], a0[3], b0[3];
    double r1[3], r2[3], r01[3], r02[3], c[3], c0[3];
    shape_derivatives(x[i], l, dS, d2S);
    combine(dS, e, a);
    combine(d2S, e, b);
    combine(dS, e0, a0);
    combine(d2S, e0, b0);
    double J0 = norm(a0, 3), dJ0 = ancf_dot3(a0, b0) / J0; /* dJ0/dxi */
    for (int k = 0; k < 3; ++k) {
      r1[k] = a[k] / J0;
      r2[k] = (b[k] - dJ0 / J0 * a[k]) / (J0 * J0);
      r01[k] = a0[k] / J0;
      r02[k] = (b0[k] - dJ0 / J0 * a0[k]) / (J0 * J0);
    }
    ancf_cross3(r1, r2, c);
    ancf_cross3(r01, r02, c0);
    double eps = norm(r1, 3) - 1.0;
    double kappa = norm(c, 3) / ancf_dot3(r1, r1);
    double kappa0 = norm(c0, 3) / ancf_dot3(r01, r01);
    U += w[i] * J0 * (0.5 * EA * eps * eps +
                      0.5 * EI * (kappa - kappa0) * (kappa - kappa0));
  }
  return U;
}

/* ---- test fixtures ------------------------------------------------------ */

typedef struct fixture {
  const char *name;
  double e0[NDOF];
  double length; /* computed here, independently of beam.c */
} fixture;

/* Straight reference of length 0.5 along (1,2,2)/3 from (0.3,-0.2,0.1). */
static void make_straight(fixture *fx) {
  const double dir[3] = {1.0 / 3, 2.0 / 3, 2.0 / 3}, start[3] = {0.3, -0.2, 0.1};
  fx->name = "straight";
  for (int k = 0; k < 3; ++k) {
    fx->e0[k] = start[k];
    fx->e0[3 + k] = dir[k];
    fx->e0[6 + k] = start[k] + 0.5 * dir[k];
    fx->e0[9 + k] = dir[k];
  }
  fx->length = reference_length(fx->e0);
}

/* Circular arc of radius rad from angle 0 to angle, unit tangents, in the
 * plane rotated by Q and shifted (the curved test element). */
static void make_arc(double rad, double angle, const double Q[9],
                     const double shift[3], double *e) {
  double local[NDOF] = {rad, 0, 0, 0, 1, 0,
                        rad * cos(angle), rad * sin(angle), 0,
                        -sin(angle), cos(angle), 0};
  rigid_motion(Q, shift, local, e);
}

static void arc_frame(double Q[9], double shift[3]) {
  const double axis[3] = {1, 1, 1};
  rotation(axis, 0.7, Q);
  shift[0] = 0.1; shift[1] = 0.2; shift[2] = 0.3;
}

static void make_curved(fixture *fx) {
  double Q[9], shift[3];
  arc_frame(Q, shift);
  fx->name = "curved";
  make_arc(0.5, acos(-1.0) / 5.0, Q, shift, fx->e0);
  fx->length = reference_length(fx->e0);
}

static ancf_element_params params(double E, double A, double I, double rho,
                                  int points) {
  ancf_element_params p;
  memset(&p, 0, sizeof p);
  p.E = E;
  p.area = A;
  p.inertia = I;
  p.rho = rho;
  p.nu = 0.3;
  p.gauss_points = points;
  return p;
}

/* Initialises data (beam->data_size bytes); aborts the test on failure. */
static void init_or_die(void *data, const double *e0,
                        const ancf_element_params *p) {
  ancf_error err = {0, ""};
  if (beam->init_reference(data, e0, p, &err) != ANCF_OK) {
    fprintf(stderr, "init_reference failed: %s\n", err.message);
    exit(2);
  }
}

static void random_state(prng *g, const fixture *fx, double *e) {
  for (int c = 0; c < 4; ++c)
    for (int k = 0; k < 3; ++k) {
      double amp = (c % 2 == 0) ? 0.3 * fx->length : 0.5;
      e[3 * c + k] = fx->e0[3 * c + k] + amp * prng_uniform(g);
    }
}

/* ---- finite differences -------------------------------------------------- */

static double step_for(double v, double l, double rel) {
  return rel * fmax(fabs(v), l);
}

/* ||f - grad_FD U|| / ||f||; energy_of may be the element or exact energy. */
static double fd_force_ratio(const void *data, const double *e, double l,
                             double rel_step, const double *f) {
  double fd[NDOF], ep[NDOF];
  for (int i = 0; i < NDOF; ++i) {
    double h = step_for(e[i], l, rel_step), Up, Um;
    memcpy(ep, e, sizeof ep);
    ep[i] = e[i] + h;
    beam->energy(data, ep, &Up);
    ep[i] = e[i] - h;
    beam->energy(data, ep, &Um);
    fd[i] = (Up - Um) / (2 * h);
  }
  return diff_norm(f, fd, NDOF) / norm(f, NDOF);
}

static double fd_jacobian_ratio(const void *data, const double *e, double l,
                                double rel_step, const double *K) {
  double fd[NDOF * NDOF], ep[NDOF], fp[NDOF], fm[NDOF];
  for (int j = 0; j < NDOF; ++j) {
    double h = step_for(e[j], l, rel_step);
    memcpy(ep, e, sizeof ep);
    ep[j] = e[j] + h;
    beam->elastic_force(data, ep, fp);
    ep[j] = e[j] - h;
    beam->elastic_force(data, ep, fm);
    for (int i = 0; i < NDOF; ++i) fd[i + NDOF * j] = (fp[i] - fm[i]) / (2 * h);
  }
  return diff_norm(K, fd, NDOF * NDOF) / norm(K, NDOF * NDOF);
}

/* ---- the checks ---------------------------------------------------------- */

static void test_fd(const fixture *fx, void *data, int *failures,
                    int bending_exact) {
  static const struct { const char *name; double A, I; } stiffness[3] = {
      {"balanced EA=1 EI=1e-2", 1.0, 1e-2},
      {"axial    EA=1 EI=1e-12", 1.0, 1e-12},
      {"bending  EA=1e-12 EI=1", 1e-12, 1.0}};
  printf("\n1. FD checks, %s reference (l = %.15g), bending: %s, rel. step "
         "1e-6\n", fx->name, fx->length, bending_exact ? "exact" : "paper");
  for (int s = 0; s < 3; ++s) {
    ancf_element_params p = params(1.0, stiffness[s].A, stiffness[s].I, 1.0, 0);
    p.bending_exact = bending_exact;
    init_or_die(data, fx->e0, &p);
    prng g = {12345u + (uint64_t)s};
    double worst_f = 0.0, worst_K = 0.0, worst_same = 0.0, worst_sym = 0.0;
    printf("  %s: force ratios / Jacobian ratios:\n   ", stiffness[s].name);
    for (int trial = 0; trial < 5; ++trial) {
      double e[NDOF], f[NDOF], fj[NDOF], K[NDOF * NDOF];
      random_state(&g, fx, e);
      int rc = beam->elastic_force(data, e, f) |
               beam->elastic_jacobian(data, e, fj, K);
      if (rc) {
        check_true(failures, "random state evaluates", 0);
        continue;
      }
      double rf = fd_force_ratio(data, e, fx->length, 1e-6, f);
      double rK = fd_jacobian_ratio(data, e, fx->length, 1e-6, K);
      printf(" %.2e/%.2e", rf, rK);
      worst_f = fmax(worst_f, rf);
      worst_K = fmax(worst_K, rK);
      worst_same = fmax(worst_same, diff_norm(f, fj, NDOF) / norm(f, NDOF));
      double asym = 0.0;
      for (int i = 0; i < NDOF; ++i)
        for (int j = 0; j < NDOF; ++j)
          asym = fmax(asym, fabs(K[i + NDOF * j] - K[j + NDOF * i]));
      worst_sym = fmax(worst_sym, asym / norm(K, NDOF * NDOF));
    }
    printf("\n");
    check(failures, "max ||f - FD(U)|| / ||f||", worst_f, 1e-6);
    check(failures, "max ||K - FD(f)||_F / ||K||_F", worst_K, 1e-6);
    check(failures, "force from jacobian() = elastic_force()", worst_same, 1e-14);
    check(failures, "K symmetric: max |K_ij - K_ji| / ||K||", worst_sym, 1e-15);
  }
}

static void test_rigid(const fixture *fx, void *data, int *failures,
                       int bending_exact) {
  ancf_element_params p = params(1.0, 1.0, 1e-2, 1.0, 0);
  p.bending_exact = bending_exact;
  init_or_die(data, fx->e0, &p);
  prng g = {777u};
  double axis[3] = {prng_uniform(&g), prng_uniform(&g), prng_uniform(&g)};
  double Q[9], shift[3] = {1.5, -2.0, 0.7};
  rotation(axis, 2.5, Q);
  double worst_U = 0, worst_f = 0, worst_K = 0;
  for (int trial = 0; trial < 3; ++trial) {
    double e[NDOF], eq[NDOF], f[NDOF], fq[NDOF], Qf[NDOF];
    double K[NDOF * NDOF], Kq[NDOF * NDOF], QKQ[NDOF * NDOF], U, Uq;
    random_state(&g, fx, e);
    rigid_motion(Q, shift, e, eq);
    beam->energy(data, e, &U);
    beam->energy(data, eq, &Uq);
    beam->elastic_jacobian(data, e, f, K);
    beam->elastic_jacobian(data, eq, fq, Kq);
    for (int c = 0; c < 4; ++c) rotate3(Q, f + 3 * c, Qf + 3 * c);
    /* (Q K Q^T) blockwise: QKQ_{(c,i),(d,j)} = sum Q_ik K_{(c,k),(d,m)} Q_jm */
    for (int c = 0; c < 4; ++c)
      for (int d = 0; d < 4; ++d)
        for (int i = 0; i < 3; ++i)
          for (int j = 0; j < 3; ++j) {
            double s = 0.0;
            for (int k = 0; k < 3; ++k)
              for (int m = 0; m < 3; ++m)
                s += Q[3 * i + k] * K[(3 * c + k) + NDOF * (3 * d + m)] *
                     Q[3 * j + m];
            QKQ[(3 * c + i) + NDOF * (3 * d + j)] = s;
          }
    worst_U = fmax(worst_U, fabs(Uq - U) / fabs(U));
    worst_f = fmax(worst_f, diff_norm(fq, Qf, NDOF) / norm(f, NDOF));
    worst_K = fmax(worst_K, diff_norm(Kq, QKQ, NDOF * NDOF) / norm(K, NDOF * NDOF));
  }
  printf("\n2. Rigid motion (2.5 rad about a random axis + shift), %s reference, "
         "bending: %s\n", fx->name, bending_exact ? "exact" : "paper");
  check(failures, "|U(Qe+c) - U(e)| / |U(e)|", worst_U, 1e-12);
  check(failures, "||f(Qe+c) - Q f(e)|| / ||f||", worst_f, 1e-10);
  check(failures, "||K(Qe+c) - Q K(e) Q^T|| / ||K||", worst_K, 1e-10);
}

/* Straight current state of length stretch*l from p along u. */
static void straight_state(double l, double stretch, double *e) {
  const double u[3] = {-2.0 / 7, 3.0 / 7, 6.0 / 7}, p[3] = {1.0, 2.0, -0.5};
  for (int k = 0; k < 3; ++k) {
    e[k] = p[k];
    e[3 + k] = stretch * u[k];
    e[6 + k] = p[k] + stretch * l * u[k];
    e[9 + k] = stretch * u[k];
  }
}

static void test_straight_current(const fixture *straight, const fixture *curved,
                                  void *data, int *failures) {
  const double EA = 1.0, EI = 1e-2;
  ancf_element_params p = params(1.0, EA, EI, 1.0, 0);
  double e[NDOF], f[NDOF], K[NDOF * NDOF], U;
  int rc;
  printf("\n3. Exactly straight current configurations\n");
  init_or_die(data, straight->e0, &p);
  straight_state(straight->length, 1.0, e);
  rc = beam->energy(data, e, &U) | beam->elastic_jacobian(data, e, f, K);
  check_true(failures, "straight ref, straight unstretched: all calls succeed, finite",
             rc == 0 && isfinite(U) && all_finite(f, NDOF) && all_finite(K, 144));
  check(failures, "  energy / (EA l)", fabs(U) / (EA * straight->length), 1e-24);
  check(failures, "  ||f|| / EA", norm(f, NDOF) / EA, 1e-12);
  const double stretch = 1.3, eps = 0.5 * (stretch * stretch - 1.0);
  straight_state(straight->length, stretch, e);
  rc = beam->energy(data, e, &U) | beam->elastic_jacobian(data, e, f, K);
  double expected = 0.5 * EA * straight->length * eps * eps;
  check_true(failures, "straight ref, straight stretched 1.3: calls succeed, finite",
             rc == 0 && all_finite(f, NDOF) && all_finite(K, 144));
  printf("      U = %.15g, EA l eps^2/2 = %.15g\n", U, expected);
  check(failures, "  |U - EA l eps^2/2| / U", fabs(U - expected) / expected, 1e-13);

  init_or_die(data, curved->e0, &p);
  for (int s = 0; s < 2; ++s) {
    double st = s == 0 ? 1.0 : 1.3;
    straight_state(curved->length, st, e);
    rc = beam->energy(data, e, &U) | beam->elastic_jacobian(data, e, f, K);
    char what[120];
    snprintf(what, sizeof what,
             "curved ref, straight stretch %.1f: calls succeed, finite", st);
    check_true(failures, what,
               rc == 0 && isfinite(U) && all_finite(f, NDOF) && all_finite(K, 144));
    printf("      U = %.12g, ||f|| = %.3e, ||K|| = %.3e\n", U, norm(f, NDOF),
           norm(K, 144));
  }
}

static void test_curved_straightened(const fixture *curved, void *data,
                                     int *failures) {
  const double EA = 1.0, EI = 1e-2;
  ancf_element_params p = params(1.0, EA, EI, 1.0, 0);
  double e[NDOF], f[NDOF], K[NDOF * NDOF], U;
  init_or_die(data, curved->e0, &p);
  printf("\n4. Curved reference bent straight (regularised cone tip)\n");
  straight_state(curved->length, 1.0, e);
  int rc = beam->energy(data, e, &U) | beam->elastic_jacobian(data, e, f, K);
  double Uexact = exact_energy(e, curved->e0, curved->length, 5, EA, EI);
  check_true(failures, "bent exactly straight: finite energy, force, Jacobian",
             rc == 0 && isfinite(U) && all_finite(f, NDOF) && all_finite(K, 144));
  printf("      U = %.15g, unregularised U = %.15g, ||f|| = %.3e\n", U, Uexact,
         norm(f, NDOF));
  check(failures, "  |U - U_unregularised| / U (expect ~2 delta/kbar0 = 2e-6)",
        fabs(U - Uexact) / Uexact, 1e-5);
  /* Slightly off straight: an arc of the same length with 1% of the angle. */
  double Q[9], shift[3], theta = 0.01 * acos(-1.0) / 5.0;
  arc_frame(Q, shift);
  make_arc(curved->length / theta, theta, Q, shift, e);
  rc = beam->energy(data, e, &U) | beam->elastic_force(data, e, f);
  Uexact = exact_energy(e, curved->e0, curved->length, 5, EA, EI);
  double fd[NDOF], ep[NDOF];
  for (int i = 0; i < NDOF; ++i) {
    double h = step_for(e[i], curved->length, 1e-7);
    memcpy(ep, e, sizeof ep);
    ep[i] = e[i] + h;
    double Up = exact_energy(ep, curved->e0, curved->length, 5, EA, EI);
    ep[i] = e[i] - h;
    double Um = exact_energy(ep, curved->e0, curved->length, 5, EA, EI);
    fd[i] = (Up - Um) / (2 * h);
  }
  check_true(failures, "1% of reference curvature: calls succeed", rc == 0);
  check(failures, "  |U - U_unregularised| / U", fabs(U - Uexact) / Uexact, 1e-8);
  check(failures, "  ||f - FD(U_unregularised)|| / ||f||",
        diff_norm(f, fd, NDOF) / norm(f, NDOF), 1e-5);
}

static void test_reference_state(const fixture *fx, void *data, int *failures) {
  const double EA = 1.0, EI = 1e-2;
  ancf_element_params p = params(1.0, EA, EI, 1.0, 0);
  double f[NDOF], K[NDOF * NDOF], U;
  init_or_die(data, fx->e0, &p);
  int rc = beam->energy(data, fx->e0, &U) | beam->elastic_jacobian(data, fx->e0, f, K);
  char what[100];
  printf("\n5. Reference state, %s\n", fx->name);
  snprintf(what, sizeof what, "%s: calls succeed", fx->name);
  check_true(failures, what, rc == 0);
  check(failures, "  |U| / (EA l)", fabs(U) / (EA * fx->length), 1e-24);
  check(failures, "  ||f|| / EA", norm(f, NDOF) / EA, 1e-12);
}

static void test_mass(const fixture *fx, void *data, int *failures) {
  const double rho = 7800.0, A = 1e-4;
  ancf_element_params p = params(2e11, A, 1e-9, rho, 0);
  double M[NDOF * NDOF], fg[NDOF], g[3] = {0.0, 0.0, -9.81};
  init_or_die(data, fx->e0, &p);
  beam->mass(data, M);
  beam->gravity(data, g, fg);
  double asym = 0.0, mx = 0.0, mtot = rho * A * fx->length;
  for (int i = 0; i < NDOF; ++i)
    for (int j = 0; j < NDOF; ++j) asym = fmax(asym, fabs(M[i + NDOF * j] - M[j + NDOF * i]));
  /* u = rigid translation along x: r = (1,0,0), r_x = 0 -> entries 0 and 6 */
  const int ux[2] = {0, 6};
  for (int a = 0; a < 2; ++a)
    for (int b = 0; b < 2; ++b) mx += M[ux[a] + NDOF * ux[b]];
  double gsum[3] = {0, 0, 0};
  for (int k = 0; k < 3; ++k) gsum[k] = fg[k] + fg[6 + k];
  double gexp[3] = {mtot * g[0], mtot * g[1], mtot * g[2]};
  printf("\n6. Mass and gravity, %s (rho A l = %.15g)\n", fx->name, mtot);
  printf("      u^T M u = %.15g\n", mx);
  check(failures, "  max |M_ij - M_ji|", asym, 0.0);
  check(failures, "  |u^T M u - rho A l| / (rho A l)", fabs(mx - mtot) / mtot, 1e-13);
  check(failures, "  |sum gravity(positions) - rho A l g| / |rho A l g|",
        diff_norm(gsum, gexp, 3) / norm(gexp, 3), 1e-13);
  /* Full quadratic form and gravity work for a random u, against
   * rho A Int |S u|^2 dl and rho A Int g.(S u) dl (own shapes, 20 points);
   * and position() against S(xi) u. */
  double u[NDOF], Mu = 0.0, gu = 0.0, x[MAX_POINTS], w[MAX_POINTS];
  double Mu_ref = 0.0, gu_ref = 0.0, pos_err = 0.0;
  prng gen = {2024u};
  for (int i = 0; i < NDOF; ++i) u[i] = prng_uniform(&gen);
  for (int i = 0; i < NDOF; ++i) {
    gu += fg[i] * u[i];
    for (int j = 0; j < NDOF; ++j) Mu += u[i] * M[i + NDOF * j] * u[j];
  }
  gauss_rule(MAX_POINTS, x, w);
  for (int i = 0; i < MAX_POINTS; ++i) {
    double S[4], dS[4], d2S[4], r[3], a0[3], r_elem[3];
    shape_values(x[i], fx->length, S);
    shape_derivatives(x[i], fx->length, dS, d2S);
    combine(S, u, r);
    combine(dS, fx->e0, a0);
    Mu_ref += rho * A * w[i] * norm(a0, 3) * ancf_dot3(r, r);
    gu_ref += rho * A * w[i] * norm(a0, 3) * ancf_dot3(g, r);
    beam->position(data, u, &x[i], r_elem);
    pos_err = fmax(pos_err, diff_norm(r, r_elem, 3) / norm(u, NDOF));
  }
  check(failures, "  random u: |u^T M u - rho A Int |S u|^2 dl| / ref",
        fabs(Mu - Mu_ref) / Mu_ref, 1e-13);
  check(failures, "  random u: |f_g.u - rho A Int g.(S u) dl| / |ref|",
        fabs(gu - gu_ref) / fabs(gu_ref), 1e-12);
  check(failures, "  position(xi) = S(xi) u at 20 points (max rel.)", pos_err, 1e-14);
  double Mdiag_min = 1e300;
  for (int i = 0; i < NDOF; ++i) Mdiag_min = fmin(Mdiag_min, M[i + NDOF * i]);
  check_true(failures, "  mass diagonal positive", Mdiag_min > 0.0);
}

static void test_independent_energy(const fixture *fx, void *data, int *failures) {
  const double EA = 1.0, EI = 1e-2;
  printf("\n7. Element energy vs independent Eq. (19) (cross product), %s\n",
         fx->name);
  for (int n = 3; n <= 7; n += 2) {
    ancf_element_params p = params(1.0, EA, EI, 1.0, n);
    init_or_die(data, fx->e0, &p);
    prng g = {999u};
    double worst = 0.0;
    for (int trial = 0; trial < 5; ++trial) {
      double e[NDOF], U;
      random_state(&g, fx, e);
      beam->energy(data, e, &U);
      double Ux = exact_energy(e, fx->e0, fx->length, n, EA, EI);
      worst = fmax(worst, fabs(U - Ux) / fabs(Ux));
    }
    char what[80];
    snprintf(what, sizeof what, "%d Gauss points: max |U - U_indep| / U", n);
    check(failures, what, worst, 1e-10);
  }
}

static void test_bad_input(const fixture *fx, void *data, int *failures) {
  ancf_error err = {0, ""};
  printf("\n8. Bad input is rejected\n");
  struct { const char *what; ancf_element_params p; } bad[] = {
      {"E = 0", params(0.0, 1, 1, 1, 0)},
      {"A < 0", params(1.0, -1, 1, 1, 0)},
      {"I = NaN", params(1.0, 1, NAN, 1, 0)},
      {"rho < 0", params(1.0, 1, 1, -1, 0)},
      {"E = inf", params(INFINITY, 1, 1, 1, 0)},
      {"gauss_points = 21", params(1.0, 1, 1, 1, 21)},
      {"gauss_points = -1", params(1.0, 1, 1, 1, -1)}};
  for (size_t i = 0; i < sizeof bad / sizeof bad[0]; ++i) {
    err.message[0] = '\0';
    int rc = beam->init_reference(data, fx->e0, &bad[i].p, &err);
    char what[ANCF_ERROR_MESSAGE_SIZE + 64];
    snprintf(what, sizeof what, "%-18s -> rc %d: %s", bad[i].what, rc, err.message);
    check_true(failures, what, rc == ANCF_ERR_INPUT && err.message[0] != '\0');
  }
  ancf_element_params p = params(1.0, 1, 1, 1, 20);
  check_true(failures, "gauss_points = 20 accepted",
             beam->init_reference(data, fx->e0, &p, &err) == ANCF_OK);
  p.gauss_points = 1;
  check_true(failures, "gauss_points = 1 accepted",
             beam->init_reference(data, fx->e0, &p, &err) == ANCF_OK);
  double degenerate[NDOF] = {0};
  p.gauss_points = 0;
  err.message[0] = '\0';
  int rc = beam->init_reference(data, degenerate, &p, &err);
  printf("      degenerate: %s\n", err.message);
  check_true(failures, "coincident nodes, zero gradients -> ANCF_ERR_INPUT",
             rc == ANCF_ERR_INPUT);
  /* Gradients pointing backwards hard enough that r0_xi vanishes inside. */
  double folded[NDOF] = {0, 0, 0, -0.5, 0, 0, 1, 0, 0, -0.5, 0, 0};
  err.message[0] = '\0';
  rc = beam->init_reference(data, folded, &p, &err);
  printf("      folded: rc %d %s\n", rc, err.message);
  check_true(failures, "folded reference (r0_xi reverses) -> ANCF_ERR_INPUT",
             rc == ANCF_ERR_INPUT && strstr(err.message, "reverses") != NULL);
  /* Gradients that make the length iteration diverge. */
  double wild[NDOF] = {0, 0, 0, -3, 0, 0, 1, 0, 0, -3, 0, 0};
  err.message[0] = '\0';
  rc = beam->init_reference(data, wild, &p, &err);
  printf("      wild: rc %d %s\n", rc, err.message);
  check_true(failures, "diverging length iteration -> ANCF_ERR_INPUT",
             rc == ANCF_ERR_INPUT);

  init_or_die(data, fx->e0, &p);
  double zero[NDOF] = {0}, f[NDOF], K[NDOF * NDOF], U;
  check_true(failures, "zero tangent: energy returns non-zero",
             beam->energy(data, zero, &U) != ANCF_OK);
  check_true(failures, "zero tangent: elastic_force returns non-zero",
             beam->elastic_force(data, zero, f) != ANCF_OK);
  check_true(failures, "zero tangent: elastic_jacobian returns non-zero",
             beam->elastic_jacobian(data, zero, f, K) != ANCF_OK);
  double e[NDOF];
  memcpy(e, fx->e0, sizeof e);
  e[4] = NAN;
  check_true(failures, "NaN coordinate: energy, force, jacobian return non-zero",
             beam->energy(data, e, &U) != ANCF_OK &&
                 beam->elastic_force(data, e, f) != ANCF_OK &&
                 beam->elastic_jacobian(data, e, NULL, K) != ANCF_OK);
}

/* bending: exact beyond the FD and rigid-motion checks: its energy against
 * the independent exact_rod_energy, the exact axial energy of a uniform
 * stretch (EA l (lambda - 1)^2 / 2), the reference state, strains() at the
 * Gauss points integrating to energy(), and the exact measures' relation to
 * the paper's (eps: Green strain -> stretch - 1; kappa: divided by |r'|). */
static void test_exact_rod(const fixture *straight, const fixture *curved,
                           void *data, int *failures) {
  const double EA = 1.0, EI = 1e-2;
  const fixture *fx_all[2] = {straight, curved};
  printf("\n9. bending: exact (Reissner's extensible rod)\n");
  for (int f_i = 0; f_i < 2; ++f_i) {
    const fixture *fx = fx_all[f_i];
    double worst = 0.0, worst_density = 0.0;
    for (int n = 3; n <= 7; n += 2) {
      ancf_element_params p = params(1.0, EA, EI, 1.0, n);
      p.bending_exact = 1;
      init_or_die(data, fx->e0, &p);
      prng g = {999u};
      double xg[MAX_POINTS], wg[MAX_POINTS];
      gauss_rule(n, xg, wg);
      for (int trial = 0; trial < 5; ++trial) {
        double e[NDOF], U, sum = 0.0;
        random_state(&g, fx, e);
        beam->energy(data, e, &U);
        double Ux = exact_rod_energy(e, fx->e0, fx->length, n, EA, EI);
        worst = fmax(worst, fabs(U - Ux) / fabs(Ux));
        for (int i = 0; i < n; ++i) {
          double out[2], density, dS[4], d2S[4], a0[3];
          beam->strains(data, e, &xg[i], out, &density);
          shape_derivatives(xg[i], fx->length, dS, d2S);
          combine(dS, fx->e0, a0);
          sum += wg[i] * norm(a0, 3) * density;
        }
        worst_density = fmax(worst_density, fabs(sum - U) / fabs(U));
      }
    }
    char what[100];
    snprintf(what, sizeof what, "%s: max |U - U_rod_indep| / U (3, 5, 7 points)",
             fx->name);
    check(failures, what, worst, 1e-10);
    snprintf(what, sizeof what, "%s: |Int density dl - U| / U (strains())",
             fx->name);
    check(failures, what, worst_density, 1e-12);
    ancf_element_params p = params(1.0, EA, EI, 1.0, 0);
    p.bending_exact = 1;
    init_or_die(data, fx->e0, &p);
    double f[NDOF], K[NDOF * NDOF], U;
    int rc = beam->energy(data, fx->e0, &U) |
             beam->elastic_jacobian(data, fx->e0, f, K);
    snprintf(what, sizeof what, "%s reference state: calls succeed", fx->name);
    check_true(failures, what, rc == 0);
    check(failures, "  |U| / (EA l)", fabs(U) / (EA * fx->length), 1e-24);
    check(failures, "  ||f|| / EA", norm(f, NDOF) / EA, 1e-12);
  }
  /* uniform stretch of the straight reference: eps = lambda - 1 exactly */
  ancf_element_params p = params(1.0, EA, EI, 1.0, 0);
  p.bending_exact = 1;
  init_or_die(data, straight->e0, &p);
  const double stretch = 1.3;
  double e[NDOF], U, out[2], density, half = 0.5;
  straight_state(straight->length, stretch, e);
  beam->energy(data, e, &U);
  beam->strains(data, e, &half, out, &density);
  double expected = 0.5 * EA * straight->length * (stretch - 1) * (stretch - 1);
  printf("      stretch 1.3: U = %.15g, EA l (lambda-1)^2/2 = %.15g, "
         "axial_strain = %.15g\n", U, expected, out[0]);
  check(failures, "  |U - EA l (lambda - 1)^2/2| / U", fabs(U - expected) / expected,
        1e-13);
  check(failures, "  |axial_strain - (lambda - 1)|", fabs(out[0] - 0.3), 1e-15);
  /* the two options' measures at one point of a random state: with s =
   * |r'| = sqrt(1 + 2 eps_paper), eps_exact = s - 1 and kappa_exact =
   * kappa_paper / s (straight reference, kbar0 = 0) */
  prng g = {55u};
  double worst_ratio = 0.0;
  ancf_element_params pp = params(1.0, EA, EI, 1.0, 0);
  for (int trial = 0; trial < 5; ++trial) {
    double ee[NDOF], op[2], ox[2], dp, dx, xi = 0.5 * (1.0 + prng_uniform(&g));
    random_state(&g, straight, ee);
    pp.bending_exact = 0;
    init_or_die(data, straight->e0, &pp);
    beam->strains(data, ee, &xi, op, &dp);
    pp.bending_exact = 1;
    init_or_die(data, straight->e0, &pp);
    beam->strains(data, ee, &xi, ox, &dx);
    /* straight reference: paper kappa = kbar/R0, exact = kbar/(J0 sqrt(R));
     * paper eps = (s^2 - 1)/2, exact eps = s - 1 with the same s */
    double s_from_paper = sqrt(1.0 + 2.0 * op[0]);
    worst_ratio = fmax(worst_ratio, fabs(ox[1] * s_from_paper / op[1] - 1.0));
    worst_ratio = fmax(worst_ratio, fabs((ox[0] + 1.0) / s_from_paper - 1.0));
  }
  check(failures, "straight ref: exact = paper measures mapped (s, kappa s)",
        worst_ratio, 1e-12);
  ancf_error err = {0, ""};
  pp.bending_exact = 2;
  check_true(failures, "bending_exact = 2 rejected",
             beam->init_reference(data, straight->e0, &pp, &err) == ANCF_ERR_INPUT);
}

static void gauss_table(const fixture *fx, void *data) {
  const double EA = 1.0, EI = 1e-2;
  double e[NDOF], f_ref[NDOF], U_ref;
  prng g = {4242u};
  random_state(&g, fx, e);
  ancf_element_params p = params(1.0, EA, EI, 1.0, 20);
  init_or_die(data, fx->e0, &p);
  beam->energy(data, e, &U_ref);
  beam->elastic_force(data, e, f_ref);
  printf("\nGauss-point convergence, %s reference, large-deformation state "
         "(vs 20 points, U20 = %.12g)\n   n   |U_n - U20|/|U20|   ||f_n - f20||/||f20||\n",
         fx->name, U_ref);
  for (int n = 1; n <= 12; ++n) {
    double U, f[NDOF];
    p.gauss_points = n;
    init_or_die(data, fx->e0, &p);
    beam->energy(data, e, &U);
    beam->elastic_force(data, e, f);
    printf("  %2d   %.3e           %.3e\n", n, fabs(U - U_ref) / fabs(U_ref),
           diff_norm(f, f_ref, NDOF) / norm(f_ref, NDOF));
  }
}

static void timing(const fixture *fx, void *data) {
  ancf_element_params p = params(1.0, 1.0, 1e-2, 1.0, 0);
  init_or_die(data, fx->e0, &p);
  double e[NDOF], us[3];
  prng g = {31u};
  random_state(&g, fx, e);
  const int calls = 100000;
  element_kernel_times(beam, data, e, calls, 1, us);
  printf("Timing, %s reference, default Gauss points, %d calls: energy %.3f us, "
         "force %.3f us, jacobian+force %.3f us per call\n",
         fx->name, calls, us[0], us[1], us[2]);
}

int main(void) {
  int failures = 0;
  fixture straight, curved;
  make_straight(&straight);
  make_curved(&curved);
  void *data = malloc(beam->data_size);
  if (!data) return 3;
  printf("beam element: ndof %d, data_size %zu bytes\n", beam->ndof, beam->data_size);
  double arc = 0.5 * acos(-1.0) / 5.0;
  printf("curved reference: l (fixed point) = %.15g, exact arc R theta = %.15g, "
         "rel. diff %.2e\n", curved.length, arc, fabs(curved.length - arc) / arc);
  check(&failures, "straight: |l - 0.5| / 0.5", fabs(straight.length - 0.5) / 0.5, 1e-14);
  check(&failures, "curved: |l - R theta| / (R theta) (Hermite arc error)",
        fabs(curved.length - arc) / arc, 1e-3);
  check_true(&failures, "element type: ndof 12, 2 nodes x 6, dim 1",
             beam->ndof == 12 && beam->nodes == 2 && beam->coords_per_node == 6 &&
                 beam->dim == 1);

  test_fd(&straight, data, &failures, 0);
  test_fd(&curved, data, &failures, 0);
  test_rigid(&straight, data, &failures, 0);
  test_rigid(&curved, data, &failures, 0);
  test_fd(&straight, data, &failures, 1);
  test_fd(&curved, data, &failures, 1);
  test_rigid(&straight, data, &failures, 1);
  test_rigid(&curved, data, &failures, 1);
  test_exact_rod(&straight, &curved, data, &failures);
  test_straight_current(&straight, &curved, data, &failures);
  test_curved_straightened(&curved, data, &failures);
  test_reference_state(&straight, data, &failures);
  test_reference_state(&curved, data, &failures);
  test_mass(&straight, data, &failures);
  test_mass(&curved, data, &failures);
  test_independent_energy(&straight, data, &failures);
  test_independent_energy(&curved, data, &failures);
  test_bad_input(&straight, data, &failures);
  gauss_table(&straight, data);
  gauss_table(&curved, data);
  printf("\n");
  timing(&straight, data);
  timing(&curved, data);

  free(data);
  printf("\n%s: %d failed check(s)\n", failures ? "FAIL" : "PASS", failures);
  return failures ? 1 : 0;
}
