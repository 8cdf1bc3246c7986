/* test_contact.c - the Jacobians of contact with rigid primitives
 * (engine/core/contact/) against central differences:
 *   1. the gaps (ancf_primitive_gap) of a plane, a sphere and a finite
 *      cylinder: n = dg/dy, N = dn/dy;
 *   2. the law at a point (ancf_contact_law_eval): dF/dy, dF/dyd on each
 *      primitive below and above the onset depth, with and without damping
 *      (also where the damper clamps f_N to 0), Coulomb sliding fast (|v_t|
 *      >> eps) and slow (~ eps), bristle sticking and sliding (the anchor
 *      put at a trial force 0.2-0.8 or 1.25-4 times mu f_N; also statics);
 *   3. contact elements (one beam or shell element built by the case
 *      loader against a plane, sphere or cylinder fixed to ground or
 *      carried by a rigid body): K against central differences of Q in x,
 *      C in v, in the states of 2, at random large-deformation states
 *      (nodes moved by 0.1 of the element's size, gradients turned by 0.3
 *      rad and stretched by 20 %, the element turned about the surface's
 *      normal by up to pi, the body turned by up to pi with its frame 1 %
 *      off orthonormal, random velocities of all coordinates), placed so
 *      that the deepest Gauss point sinks 0.1-0.3 of the contact radius;
 *      the report's energy against the placed points'; Q = -dV/dx and K
 *      symmetric for the pure penalty;
 *   4. rigid motion of the element and the primitive's body together: the
 *      energy unchanged, Q, K and C turned (each 3-block is a vector).
 * Tolerances: a central difference with O(1) data has truncation h^2
 * |f'''| / 6 ~ 1e-12 at h = 1e-6 and round-off eps |f| / h ~ 1e-10 of the
 * largest entry: 1e-6 of it is far above both and far below a wrong term.
 * The laws are piecewise smooth (zero depth, the onset, the damper's clamp,
 * stick/slip, a sliding stretch d_t -> 0): states keep 1e-3 of the radius
 * (100 h) from the first two, 1e-3 relative from the clamp, 25 % from the
 * stick/slip limit and a sliding stretch of 1e-3 (1000 h). Rigid motion
 * and energies: round-off only (depths >= 1e-4 from coordinates of O(3):
 * 1e-9 relative). Usage: test_contact (no arguments). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "elements/quadrature.h"
#include "engine/core/contact/contact.h"
#include "engine/case/case.h"
#include "test_util.h"

#define NMAX ANCF_FORCE_MAX_COORDS
#define MAXP (ANCF_CONTACT_MAX_POINTS * ANCF_CONTACT_MAX_POINTS)
#define MAXB ANCF_POINT_MAX_BLOCKS
#define TOL_FD 1e-6
#define TOL_RM 1e-9

static const char *const prim_names[3] = {"plane", "sphere", "cylinder"};

static double u01(prng *g) { return 0.5 * (prng_uniform(g) + 1.0); }

static double dot3(const double *a, const double *b) {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

static double max_abs(const double *a, int n) {
  double m = 0.0;
  for (int i = 0; i < n; i++)
    m = fmax(m, fabs(a[i]));
  return m;
}

/* max |A - B| / max(max |A|, max |B|); 0 when both are zero. */
static double rel_err(const double *A, const double *B, int n) {
  double d = 0.0, s = fmax(max_abs(A, n), max_abs(B, n));
  for (int i = 0; i < n; i++)
    d = fmax(d, fabs(A[i] - B[i]));
  return s > 0.0 ? d / s : 0.0;
}

/* A random unit vector normal to the unit vector n. */
static void random_tangent(prng *g, const double *n, double *t) {
  double len = 0.0;
  while (len < 0.1) {
    double r[3] = {prng_uniform(g), prng_uniform(g), prng_uniform(g)};
    for (int k = 0; k < 3; k++)
      t[k] = r[k] - dot3(r, n) * n[k];
    len = norm(t, 3);
  }
  for (int k = 0; k < 3; k++)
    t[k] /= len;
}

static void cross3(const double *a, const double *b, double *c) {
  c[0] = a[1] * b[2] - a[2] * b[1], c[1] = a[2] * b[0] - a[0] * b[2];
  c[2] = a[0] * b[1] - a[1] * b[0];
}

/* b = Rm b (Rm row-major). */
static void turn3(const double *Rm, double *b) {
  double c[3] = {b[0], b[1], b[2]};
  for (int i = 0; i < 3; i++)
    b[i] = Rm[3 * i] * c[0] + Rm[3 * i + 1] * c[1] + Rm[3 * i + 2] * c[2];
}

static void random_rotation(prng *g, double max_angle, double *Rm) {
  double axis[3] = {prng_uniform(g), prng_uniform(g), prng_uniform(g)};
  rotation(axis, max_angle * prng_uniform(g), Rm);
}

/* Prints and counts the check "label: what" and keeps the worst value. */
static void check_as(int *failures, const char *label, const char *what,
                     double value, double tol, double *worst) {
  char text[400];
  snprintf(text, sizeof text, "%s: %s", label, what);
  check(failures, text, value, tol);
  *worst = fmax(*worst, value);
}

/* ---- 1. the gap functions ------------------------------------------------ */
static void make_primitive(int kind, ancf_primitive *P) {
  static const double pl[3] = {0.3, -0.4, 0.866}, ax[3] = {0.2, 1.0, -0.3};
  const double *d = kind == ANCF_PRIMITIVE_PLANE ? pl : ax;
  memset(P, 0, sizeof *P);
  P->kind = kind;
  for (int k = 0; k < 3; k++)
    P->n[k] = d[k] / norm(d, 3);
  P->p[0] = 0.1, P->p[1] = -0.2, P->p[2] = 0.3;
  P->radius = kind == ANCF_PRIMITIVE_SPHERE ? 0.8 : 0.7;
  if (kind == ANCF_PRIMITIVE_CYLINDER)
    P->half_length = 5.0; /* finite, its ends far from the points */
}

/* Distance from the sphere's centre or the cylinder's axis. */
static double centre_distance(const ancf_primitive *P, double g, double R) {
  return P->kind ? g + R + P->radius : INFINITY; /* a plane: infinite */
}

static void check_gaps(int *failures, prng *g, double *worst) {
  const double h = 1e-6, R = 0.2;
  for (int kind = 0; kind < 3; kind++) {
    ancf_primitive P;
    make_primitive(kind, &P);
    double en = 0.0, eN = 0.0;
    for (int done = 0; done < 50;) {
      double y[3], gg, n[3], N[9], nfd[3], Nfd[9];
      for (int k = 0; k < 3; k++)
        y[k] = P.p[k] + 1.5 * prng_uniform(g);
      if (ancf_primitive_gap(&P, y, R, &gg, n, N) ||
          centre_distance(&P, gg, R) < 0.3)
        continue;
      for (int j = 0; j < 3; j++) {
        double yp[3] = {y[0], y[1], y[2]}, ym[3] = {y[0], y[1], y[2]};
        double gp, gm, np[3], nm[3], Np[9], Nm[9];
        yp[j] += h, ym[j] -= h;
        ancf_primitive_gap(&P, yp, R, &gp, np, Np);
        ancf_primitive_gap(&P, ym, R, &gm, nm, Nm);
        nfd[j] = (gp - gm) / (2 * h);
        for (int i = 0; i < 3; i++)
          Nfd[i + 3 * j] = (np[i] - nm[i]) / (2 * h);
      }
      en = fmax(en, rel_err(n, nfd, 3));
      eN = fmax(eN, rel_err(N, Nfd, 9));
      done++;
    }
    check_as(failures, prim_names[kind], "n = dg/dy (50 points)", en, TOL_FD,
             worst);
    check_as(failures, prim_names[kind], "N = dn/dy", eN, TOL_FD, worst);
  }
}

/* ---- 2. the law at one point --------------------------------------------- */
typedef struct setting { /* damping c; Coulomb: slip speed eps, (law) |v_t|
                            = eps U(lo, hi); bristle: |k_t d_t| / (mu f_N) =
                            U(lo, hi) */
  const char *name;
  double c;
  const ancf_friction_type *friction;
  double eps, lo, hi;
  int statics, separating;
} setting;

extern const ancf_friction_type ancf_friction_coulomb;
extern const ancf_friction_type ancf_friction_bristle;
#define NONE ((const ancf_friction_type *)NULL)
#define COUL (&ancf_friction_coulomb)
#define BRIS (&ancf_friction_bristle)
static const setting law_settings[] = {
    {"penalty", 0.0, NONE, 0, 0, 1, 0, 0},
    {"penalty + damping", 0.5, NONE, 0, 0, 1, 0, 0},
    {"damper clamps f_N to 0", 0.5, NONE, 0, 0, 1, 0, 1},
    {"coulomb, |v_t| 20-100 eps", 0.5, COUL, 0.05, 20, 100, 0, 0},
    {"coulomb, |v_t| 0.1-3 eps", 0.5, COUL, 0.05, 0.1, 3, 0, 0},
    {"bristle sticking", 0.5, BRIS, 0, 0.2, 0.8, 0, 0},
    {"bristle sliding", 0.5, BRIS, 0, 1.25, 4, 0, 0},
    {"bristle sticking, statics", 0.5, BRIS, 0, 0.2, 0.8, 1, 0},
    {"bristle sliding, statics", 0.5, BRIS, 0, 1.25, 4, 1, 0},
};
#define NSETTINGS (int)(sizeof law_settings / sizeof law_settings[0])

static void law_at(const ancf_primitive *P, double R, const ancf_contact_law *L,
                   const double *y, const double *yd, const double *anchor,
                   int statics, ancf_contact_force *out) {
  ancf_contact_point pt;
  pt.y = y, pt.yd = yd, pt.anchor = anchor, pt.statics = statics;
  ancf_primitive_gap(P, y, R, &pt.g, pt.n, pt.N);
  ancf_contact_law_eval(L, &pt, out);
}

/* f_n, s and the stored energy of the normal law at the depth p > 0. */
static double normal_law(const ancf_contact_law *L, double p, double *fn,
                         double *s) {
  const double d = L->onset, k = L->stiffness;
  *fn = p < d ? 0.5 * k * p * p / d : k * (p - 0.5 * d);
  *s = fmin(p / d, 1.0);
  return p < d ? k * p * p * p / (6 * d)
               : k * (0.5 * p * p - 0.5 * d * p + d * d / 6);
}

/* The anchor of a bristle at y (normal n, normal force fN): the trial
 * force is ratio mu fN, plus a normal offset of the anchor. Returns the
 * bristle's energy. */
static double put_anchor(prng *g, const ancf_contact_law *L, const setting *st,
                         const double *y, const double *n, double fN,
                         double *anchor) {
  double t[3], ratio = st->lo + (st->hi - st->lo) * u01(g);
  double len = ratio * L->mu * fN / L->tangential_stiffness,
         a = prng_uniform(g);
  random_tangent(g, n, t);
  for (int k = 0; k < 3; k++)
    anchor[k] = y[k] - len * t[k] - 0.5 * a * len * n[k];
  double cap = L->mu * fN, kt = L->tangential_stiffness;
  return ratio < 1.0 ? 0.5 * kt * len * len : 0.5 * cap * cap / kt;
}

/* A random point at a depth below (deep = 0) or above the onset, with its
 * velocity and anchor as setting st asks. */
static void law_state(prng *g, const ancf_primitive *P, double R,
                      const ancf_contact_law *L, const setting *st, int deep,
                      double *y, double *yd, double *anchor) {
  double y0[3], g0, n[3], N[9], t[3];
  do {
    for (int k = 0; k < 3; k++)
      y0[k] = P->p[k] + 1.5 * prng_uniform(g);
  } while (ancf_primitive_gap(P, y0, R, &g0, n, N) ||
           centre_distance(P, g0, R) < 0.5);
  const double d = L->onset;
  double pen = d * (deep ? 1.1 + 1.9 * u01(g) : 0.2 + 0.7 * u01(g)), fn, s;
  for (int k = 0; k < 3; k++) /* along the normal: g(y) = -pen */
    y[k] = y0[k] - (g0 + pen) * n[k];
  normal_law(L, pen, &fn, &s);
  double pd = prng_uniform(g);
  if (L->damping > 0.0 && !st->statics) {
    double lim = fn / (L->damping * s); /* f_N > 0 for pd > -lim */
    double lo = fmin(0.8 * lim, 1.0);
    pd = st->separating ? -lim * (1.2 + u01(g)) : -lo + (1.0 + lo) * u01(g);
  }
  double speed = st->friction == COUL
                     ? st->eps * (st->lo + (st->hi - st->lo) * u01(g))
                     : u01(g);
  random_tangent(g, n, t);
  for (int k = 0; k < 3; k++)
    yd[k] = -pd * n[k] + speed * t[k];
  if (anchor)
    put_anchor(g, L, st, y, n, fn + (st->statics ? 0.0 : L->damping * pd * s),
               anchor);
}

/* dF/dy and dF/dyd of the law at (y, yd) by central differences. */
static void law_fd(const ancf_primitive *P, double R, const ancf_contact_law *L,
                   const double *y, const double *yd, const double *anchor,
                   int statics, double *Fy, double *Fv) {
  const double h = 1e-6;
  for (int pass = 0; pass < 2; pass++)
    for (int j = 0; j < 3; j++) {
      double yp[3] = {y[0], y[1], y[2]}, ym[3] = {y[0], y[1], y[2]};
      double vp[3] = {yd[0], yd[1], yd[2]}, vm[3] = {yd[0], yd[1], yd[2]};
      ancf_contact_force fp, fm;
      (pass ? vp : yp)[j] += h;
      (pass ? vm : ym)[j] -= h;
      law_at(P, R, L, yp, vp, anchor, statics, &fp);
      law_at(P, R, L, ym, vm, anchor, statics, &fm);
      for (int i = 0; i < 3; i++)
        (pass ? Fv : Fy)[i + 3 * j] = (fp.F[i] - fm.F[i]) / (2 * h);
    }
}

static void check_law(int *failures, prng *g, double *worst) {
  const double R = 0.2;
  for (int si = 0; si < NSETTINGS; si++) {
    const setting *st = &law_settings[si];
    ancf_contact_law L = {1.0, st->c, 0.1, st->friction, 0.4, st->eps, 0.02};
    double ey = 0.0, ev = 0.0;
    int regime_ok = 1;
    for (int kind = 0; kind < 3; kind++)
      for (int deep = 0; deep < 2; deep++)
        for (int rep = 0; rep < 20; rep++) {
          ancf_primitive P;
          double y[3], yd[3], anchor[3], Fy[9], Fv[9];
          const double *a = st->friction == BRIS ? anchor : NULL;
          ancf_contact_force f;
          make_primitive(kind, &P);
          law_state(g, &P, R, &L, st, deep, y, yd, anchor);
          law_at(&P, R, &L, y, yd, a, st->statics, &f);
          law_fd(&P, R, &L, y, yd, a, st->statics, Fy, Fv);
          ey = fmax(ey, rel_err(f.Fy, Fy, 9));
          ev = fmax(ev, rel_err(f.Fv, Fv, 9));
          regime_ok &= st->separating ? max_abs(f.F, 3) == 0.0 : f.normal > 0;
          regime_ok &= st->friction != BRIS || f.stick == (st->hi < 1.0);
        }
    check_as(failures, st->name, "dF/dy (120 points)", ey, TOL_FD, worst);
    check_as(failures, st->name, "dF/dyd", ev, TOL_FD, worst);
    char what[120];
    snprintf(what, sizeof what, "%s: in the regime asked for", st->name);
    check_true(failures, what, regime_ok);
  }
}

/* ---- 3. whole contact elements ------------------------------------------ */
/* The element-level settings: stiffness 1e3 per unit length (area), onset
 * 0.15 of the contact radius 0.1 (so that penetrations up to 0.3 R fall on
 * both sides), damping 5, mu 0.4, bristle k_t 10. */
static const setting el_settings[] = {
    {"penalty", 0.0, NONE, 0, 0, 1, 0, 0},
    {"damped", 5.0, NONE, 0, 0, 1, 0, 0},
    {"coulomb fast (eps 0.01)", 5.0, COUL, 0.01, 0, 0, 0, 0},
    {"coulomb slow (eps 3)", 5.0, COUL, 3.0, 0, 0, 0, 0},
    {"bristle sticking", 5.0, BRIS, 0, 0.2, 0.75, 0, 0},
    {"bristle sliding", 5.0, BRIS, 0, 1.25, 3, 0, 0},
    {"bristle sticking, statics", 5.0, BRIS, 0, 0.2, 0.75, 1, 0},
    {"bristle sliding, statics", 5.0, BRIS, 0, 1.25, 3, 1, 0},
};
#define NEL_SETTINGS (int)(sizeof el_settings / sizeof el_settings[0])

/* The case text of one scene: body `flex` (one beam or shell element),
 * optionally the rigid body `hub` carrying the primitive. */
static int scene_text(char *buf, size_t size, int shell, int prim, int carried,
                      const setting *st) {
  static const char *const flex[2] = {
      "  - {name: flex, type: beam_line, material: steel, section: {shape: "
      "circle, diameter: 0.2},\n     start: [0, 0, 0], end: [1, 0, 0], "
      "elements: 1}\n",
      "  - {name: flex, type: shell_parallelogram, material: steel, "
      "thickness: 0.2,\n     lengths: [1, 0.8], angle_deg: 70, elements: [1, "
      "1]}\n"};
  static const char *const with[3] = {
      "plane: {point: [0, 0, -0.3], normal: [0.2, -0.3, 1]}",
      "sphere: {center: [0.5, 0.3, -1.3], radius: 1}",
      "cylinder: {point: [0.4, 0.3, -1.0], axis: [0.3, 1, 0.1], radius: 0.8, "
      "length: 20}"};
  char fr[160] = "";
  if (st->friction != NONE)
    snprintf(fr, sizeof fr, "    friction: {mu: 0.4, %s: %g}\n",
             st->friction == COUL ? "law: coulomb, slip_speed"
                                  : "law: bristle, stiffness",
             st->friction == COUL ? st->eps : 10.0);
  int len = snprintf(
      buf, size,
      "case: contact_unit\nmaterials:\n  steel: {E: 2.1e11, nu: 0.3, rho: "
      "7850}\nbodies:\n%s%s"
      "contacts:\n  - name: touch\n    bodies: flex\n    with: {%s%s}\n"
      "    stiffness: 1000\n    onset: 0.015\n    damping: %g\n%s"
      "    points: %d\n    initial_penetration: allowed\n"
      "solver: {type: generalized_alpha, t_end: 1, output_interval: 1,\n"
      "         generalized_alpha: {h: 0.01}}\noutput: {vtk: false}\n",
      flex[shell],
      carried ? "  - {name: hub, type: rigid_body, mass: 1, inertia: [0.1, "
                "0.12, 0.15],\n     origin: [0.3, 0.2, -0.6], axes: [[0.6, "
                "0.8, 0], [-0.8, 0.6, 0]]}\n"
              : "",
      with[prim], carried ? ", body: hub" : "", st->c, fr, shell ? 3 : 5);
  return len > 0 && (size_t)len < size ? 0 : -1;
}

/* A loaded scene and, on the test's side, its contact element's
 * kinematics (independent of contact_element.c's). */
typedef struct scene_info {
  ancf_case *c;
  const ancf_force_element *fe;
  const ancf_contact_pair *P;
  const setting *st;
  int n, nb, npts, rigid, pos[NMAX / 3];   /* pos: 1 for a position block */
  double S[MAXP][MAXB], w[MAXP], x0[NMAX]; /* w: weight x measure */
} scene_info;

static int open_scene(scene_info *si, const char *text, const setting *st,
                      ancf_error *err) {
  memset(si, 0, sizeof *si);
  si->st = st;
  if (ancf_case_load_text("contact_unit.yaml", text, strlen(text), &si->c,
                          err) != ANCF_OK)
    return -1;
  const ancf_scene *s = si->c->scene;
  si->fe = &s->contact_elements[0];
  si->P = &s->contacts[0];
  int k = s->bodies[0].first_element, np = si->P->points;
  const ancf_element_type *T = s->element_type[k];
  si->n = si->fe->ncoord, si->nb = T->ndof / 3;
  si->npts = T->dim > 1 ? np * np : np;
  si->rigid = si->P->body_node >= 0 ? T->ndof : -1;
  double gx[ANCF_CONTACT_MAX_POINTS], gw[ANCF_CONTACT_MAX_POINTS];
  ancf_gauss_legendre(np, gx, gw);
  for (int i = 0; i < si->npts; i++) {
    double xi[2] = {gx[i % np], T->dim > 1 ? gx[i / np] : 0.0};
    T->material_point(ancf_scene_element_data(s, k), xi, si->S[i]);
    /* times scene_text's beam length 1 or parallelogram area */
    si->w[i] =
        gw[i % np] * (T->dim > 1 ? gw[i / np] * 0.8 * sin(7 * M_PI / 18) : 1.0);
  }
  for (int a = 0, off = 0; a < si->fe->nnodes; a++) {
    int nc = s->node_ncoord[si->fe->node[a]];
    si->pos[off / 3] = 1;
    memcpy(si->x0 + off, s->q_ref + s->node_offset[si->fe->node[a]],
           (size_t)nc * sizeof(double));
    off += nc;
  }
  return 0;
}

/* Point i's y and y' in the primitive's frame at (x, v). */
static void point_kin(const scene_info *si, int i, const double *x,
                      const double *v, double *y, double *yd) {
  double r[3] = {0, 0, 0}, rd[3] = {0, 0, 0};
  for (int b = 0; b < si->nb; b++)
    for (int k = 0; k < 3; k++)
      r[k] += si->S[i][b] * x[3 * b + k], rd[k] += si->S[i][b] * v[3 * b + k];
  memcpy(y, r, sizeof r), memcpy(yd, rd, sizeof rd);
  const double *xb = x + si->nb * 3, *vb = v + si->nb * 3; /* the body */
  for (int k = 0; si->rigid >= 0 && k < 3; k++)
    r[k] -= xb[k], rd[k] -= vb[k];
  for (int j = 0; si->rigid >= 0 && j < 3; j++) /* y = A^T (r - r_B) */
    y[j] = dot3(xb + 3 + 3 * j, r),
    yd[j] = dot3(vb + 3 + 3 * j, r) + dot3(xb + 3 + 3 * j, rd);
}

/* Every 3-block of x turned by Rm about c and moved by t (positions), of
 * the element only or of the element and the body. */
static void move_blocks(const scene_info *si, double *x, const double *Rm,
                        const double *c, const double *t, int element_only) {
  for (int b = 0; b < (element_only ? si->nb : si->n / 3); b++) {
    double *xb = x + 3 * b;
    for (int k = 0; si->pos[b] && k < 3; k++)
      xb[k] -= c[k];
    turn3(Rm, xb);
    for (int k = 0; si->pos[b] && k < 3; k++)
      xb[k] += c[k] + t[k];
  }
}

/* The largest penetration over the points at x, and the outward normal of
 * the deepest one in world coordinates; NAN where a gap is undefined. */
static double deepest(const scene_info *si, const double *x, double *dir) {
  double best = -INFINITY, zero[NMAX] = {0};
  const double *A = si->rigid >= 0 ? x + si->rigid + 3 : x;
  for (int i = 0; i < si->npts; i++) {
    double y[3], yd[3], g, n[3], N[9];
    point_kin(si, i, x, zero, y, yd);
    if (ancf_primitive_gap(&si->P->primitive, y, si->P->radius, &g, n, N))
      return NAN;
    if (-g <= best)
      continue;
    best = -g;
    for (int k = 0; k < 3; k++) /* on a body: A n */
      dir[k] = si->rigid < 0 ? n[k]
                             : n[0] * A[k] + n[1] * A[3 + k] + n[2] * A[6 + k];
  }
  return best;
}

/* Turns the element (blocks posb: its nodes' positions) about its centroid
 * c so that it lies along the primitive's surface at its deepest point (a
 * beam's chord tangent to it, a shell's normal along its normal), then by
 * a random angle about that normal and tilts it by up to 0.1 rad. */
static void align(prng *g, const scene_info *si, double *x, const int *posb,
                  int nodes, const double *c) {
  double nw[3], d[3], e[3], Rm[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1};
  double zero[3] = {0, 0, 0};
  if (isnan(deepest(si, x, nw)))
    return;
  for (int k = 0; k < 3; k++)
    d[k] = x[3 * posb[1] + k] - x[3 * posb[0] + k],
    e[k] = x[3 * posb[nodes - 1] + k] - x[3 * posb[0] + k];
  double dn = dot3(d, nw), t[3], ax[3], f[3];
  if (nodes > 2) { /* a shell: its normal d x e onto +-nw */
    cross3(d, e, f);
    memcpy(d, f, sizeof f);
    dn = dot3(d, nw) < 0.0 ? -1.0 : 1.0;
  }
  for (int k = 0; k < 3; k++) /* a beam: its chord d onto the tangent plane */
    t[k] = nodes > 2 ? dn * nw[k] : d[k] - dn * nw[k];
  cross3(d, t, ax);
  if (norm(ax, 3) > 1e-12 * norm(d, 3) * norm(t, 3)) /* turn d onto t */
    rotation(ax, atan2(norm(ax, 3), dot3(d, t)), Rm);
  move_blocks(si, x, Rm, c, zero, 1);
  rotation(nw, M_PI * prng_uniform(g), Rm);
  move_blocks(si, x, Rm, c, zero, 1);
  random_rotation(g, 0.1, Rm);
  move_blocks(si, x, Rm, c, zero, 1);
}

/* The random deformation and motion of the scene's reference state. */
static void random_motion(prng *g, const scene_info *si, double *x) {
  int ne = si->nb, nodes = 0, posb[4];
  double Rm[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1}, c[3] = {0, 0, 0};
  memcpy(x, si->x0, (size_t)si->n * sizeof *x);
  for (int b = 0; b < ne; b++) {
    if (si->pos[b]) { /* a node: turn its gradients, move its position */
      random_rotation(g, 0.3, Rm);
      for (int k = 0; k < 3; k++)
        x[3 * b + k] += 0.1 * prng_uniform(g), c[k] += x[3 * b + k];
      posb[nodes++] = b;
      continue;
    }
    turn3(Rm, x + 3 * b);
    double stretch = 1.0 + 0.2 * prng_uniform(g);
    for (int k = 0; k < 3; k++)
      x[3 * b + k] = stretch * x[3 * b + k] + 0.1 * prng_uniform(g);
  }
  for (int k = 0; k < 3; k++)
    c[k] /= nodes;
  align(g, si, x, posb, nodes, c);
  if (si->rigid < 0)
    return;
  double t[3] = {0.5 * prng_uniform(g), 0.5 * prng_uniform(g),
                 0.5 * prng_uniform(g)};
  double origin[3] = {x[si->rigid], x[si->rigid + 1], x[si->rigid + 2]};
  random_rotation(g, M_PI, Rm);
  move_blocks(si, x, Rm, origin, t, 0);
  for (int k = 3; k < 12; k++)
    x[si->rigid + k] += 0.01 * prng_uniform(g);
}

/* Moves the element along the deepest point's normal until that point
 * penetrates `target`; 0 on success. */
static int place(const scene_info *si, double *x, double target) {
  for (int it = 0; it < 60; it++) {
    double dir[3] = {0, 0, 0}, pen = deepest(si, x, dir);
    if (isnan(pen))
      return -1;
    if (fabs(pen - target) < 1e-9)
      return 0;
    for (int b = 0; b < si->nb; b++)
      for (int k = 0; si->pos[b] && k < 3; k++)
        x[3 * b + k] -= (target - pen) * dir[k];
  }
  return -1;
}

typedef struct eval_out {
  double Q[NMAX], K[NMAX * NMAX], C[NMAX * NMAX];
} eval_out;
typedef struct work { /* too large for the stack: allocated once */
  eval_out base, plus, minus, other;
  double Kfd[NMAX * NMAX], Cfd[NMAX * NMAX];
} work;

static int eval_at(const scene_info *si, const double *x, const double *v,
                   eval_out *o) {
  int n = si->n;
  memset(o->Q, 0, (size_t)n * sizeof(double));
  memset(o->K, 0, (size_t)n * (size_t)n * sizeof(double));
  memset(o->C, 0, (size_t)n * (size_t)n * sizeof(double));
  ancf_force_eval ev = {x, v, 0.5, si->st->statics, o->Q, o->K, o->C, NULL, 0};
  return si->fe->type->eval(si->fe, &ev);
}

static double energy_at(const scene_info *si, const double *x,
                        const double *v) {
  double Q[NMAX];
  ancf_force_report r;
  ancf_force_eval ev = {x, v, 0.5, si->st->statics, Q, NULL, NULL, NULL, 0};
  si->fe->type->report(si->fe, &ev, &r);
  return r.energy;
}

/* Statistics of the accepted states of one scene and setting. */
typedef struct stats { /* vt: |v_t| / eps over the points in contact */
  int points, below, above, stick, slide;
  double vt_min, vt_max, energy_err; /* the report's energy's error */
} stats;

/* Checks the points of the state (x, v) against the kinks and counts the
 * points in contact (-1: a point is too near a kink). With `anchors`,
 * puts the bristle anchors (st's ratio) of the points in contact. */
static int classify(prng *g, const scene_info *si, const double *x,
                    const double *v, stats *S, double *anchors,
                    double *energy) {
  const ancf_contact_law *L = &si->P->law;
  const double R = si->P->radius, m = 1e-3 * R;
  int count = 0;
  stats T = *S;
  for (int i = 0; i < si->npts; i++) {
    double y[3], yd[3], gg, n[3], N[9], fn, s;
    point_kin(si, i, x, v, y, yd);
    if (anchors)
      memcpy(anchors + 3 * i, y, sizeof y);
    if (ancf_primitive_gap(&si->P->primitive, y, R, &gg, n, N))
      return -1;
    double p = -gg, pd = -dot3(n, yd), vt[3];
    if (fabs(p) < m || fabs(p - L->onset) < m || p > 0.35 * R)
      return -1;
    if (p < 0.0)
      continue;
    *energy += si->w[i] * normal_law(L, p, &fn, &s);
    double fd = si->st->statics ? 0.0 : L->damping * pd * s;
    if (fabs(fn + fd) < 1e-3 * (fn + fabs(fd)))
      return -1;
    count++, T.points++;
    T.below += p < L->onset, T.above += p >= L->onset;
    for (int k = 0; k < 3; k++)
      vt[k] = yd[k] + pd * n[k];
    double slip = norm(vt, 3) / fmax(L->slip_speed, 1e-300); /* Coulomb */
    T.vt_min = fmin(T.vt_min, slip), T.vt_max = fmax(T.vt_max, slip);
    if (anchors && si->st->hi > 1.0 && /* sliding at a stretch < 1000 h */
        si->st->lo * L->mu * (fn + fd) < 1e-3 * L->tangential_stiffness)
      return -1;
    if (anchors && fn + fd > 0.0) {
      *energy +=
          si->w[i] * put_anchor(g, L, si->st, y, n, fn + fd, anchors + 3 * i);
      T.stick += (si->st->hi < 1.0), T.slide += (si->st->hi > 1.0);
    }
  }
  if (count > 0)
    *S = T;
  return count;
}

/* A random state with points in contact (and anchors put): 0, or -1. */
static int element_state(prng *g, const scene_info *si, double *x, double *v,
                         stats *S) {
  random_motion(g, si, x);
  if (place(si, x, si->P->radius * (0.1 + 0.2 * u01(g))) != 0)
    return -1;
  for (int i = 0; i < si->n; i++)
    v[i] = prng_uniform(g);
  double anchors[3 * MAXP], energy = 0.0;
  int bristle = si->P->law.friction == BRIS;
  if (classify(g, si, x, v, S, bristle ? anchors : NULL, &energy) < 1)
    return -1;
  if (bristle)
    si->fe->type->state_set(si->fe, anchors);
  S->energy_err =
      fmax(S->energy_err, fabs(energy_at(si, x, v) - energy) / energy);
  return 0;
}

/* K, C against central differences of Q at (x, v) (worst into e[0], e[1]),
 * Q = -dV/dx into e[2] and K's asymmetry into e[3] (penalty only). */
static int fd_check(work *W, const scene_info *si, double *x, double *v,
                    double *e) {
  const int n = si->n,
            penalty = si->st->c == 0.0 && si->P->law.friction == NONE;
  const double h = 1e-6;
  double dV[NMAX];
  if (eval_at(si, x, v, &W->base) != 0)
    return -1;
  for (int j = 0; j < n; j++)
    for (int pass = 0; pass < 2; pass++) {
      double *z = pass ? v : x, keep = z[j];
      z[j] = keep + h;
      int rc = eval_at(si, x, v, &W->plus);
      double ep = penalty && !pass ? energy_at(si, x, v) : 0.0;
      z[j] = keep - h;
      rc |= eval_at(si, x, v, &W->minus);
      double em = penalty && !pass ? energy_at(si, x, v) : 0.0;
      z[j] = keep;
      if (rc)
        return -1;
      double *col = (pass ? W->Cfd : W->Kfd) + n * j;
      for (int i = 0; i < n; i++)
        col[i] = (W->plus.Q[i] - W->minus.Q[i]) / (2 * h);
      if (!pass)
        dV[j] = -(ep - em) / (2 * h);
    }
  e[0] = fmax(e[0], rel_err(W->base.K, W->Kfd, n * n));
  e[1] = fmax(e[1], rel_err(W->base.C, W->Cfd, n * n));
  if (si->st->statics) /* C must vanish in statics */
    e[1] = fmax(e[1], max_abs(W->base.C, n * n));
  if (penalty) {
    double sym = 0.0;
    e[2] = fmax(e[2], rel_err(W->base.Q, dV, n));
    for (int i = 0; i < n; i++)
      for (int j = 0; j < n; j++)
        sym = fmax(sym, fabs(W->base.K[i + n * j] - W->base.K[j + n * i]));
    e[3] = fmax(e[3], sym / fmax(max_abs(W->base.K, n * n), 1e-300));
  }
  return 0;
}

/* out = Rb M Rb^T with Rb block-diagonal (Rm on every 3-block). */
static void turn_matrix(int n, const double *Rm, const double *M, double *out) {
  for (int c = 0; c < n; c++)
    for (int r = 0; r < n; r++) {
      double sum = 0.0;
      for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++)
          sum += Rm[3 * (r % 3) + i] * Rm[3 * (c % 3) + j] *
                 M[3 * (r / 3) + i + n * (3 * (c / 3) + j)];
      out[r + n * c] = sum;
    }
}

/* 4: the state (x, v) and the same turned and moved as a whole: energy
 * (e[0]), Q (e[1]), K and C (e[2]). */
static int rigid_check(work *W, prng *g, const scene_info *si, const double *x,
                       const double *v, double *e) {
  const int n = si->n;
  double x2[NMAX], v2[NMAX], Rm[9], zero[3] = {0, 0, 0}, turned[NMAX];
  double t[3] = {1.0, -2.0, 0.5};
  double *M = W->Kfd;
  random_rotation(g, M_PI, Rm);
  memcpy(x2, x, (size_t)n * sizeof *x);
  memcpy(v2, v, (size_t)n * sizeof *v);
  move_blocks(si, x2, Rm, zero, t, 0);
  move_blocks(si, v2, Rm, zero, zero, 0);
  if (eval_at(si, x, v, &W->base) || eval_at(si, x2, v2, &W->other))
    return -1;
  double e1 = energy_at(si, x, v), e2 = energy_at(si, x2, v2);
  e[0] = fmax(e[0], fabs(e1 - e2) / fmax(fabs(e1), 1e-300));
  memcpy(turned, W->base.Q, (size_t)n * sizeof *turned);
  for (int b = 0; b < n / 3; b++)
    turn3(Rm, turned + 3 * b);
  e[1] = fmax(e[1], rel_err(turned, W->other.Q, n));
  turn_matrix(n, Rm, W->base.K, M);
  e[2] = fmax(e[2], rel_err(M, W->other.K, n * n));
  turn_matrix(n, Rm, W->base.C, M);
  e[2] = fmax(e[2], rel_err(M, W->other.C, n * n));
  return 0;
}

/* Checks 3 and 4 of one scene and setting; worst errors into worst[]. */
static void check_scene(int *failures, work *W, prng *g, const scene_info *si,
                        const char *label, double *worst) {
  double x[NMAX], v[NMAX], e[4] = {0, 0, 0, 0}, r[3] = {0, 0, 0};
  stats S = {0, 0, 0, 0, 0, INFINITY, 0.0, 0.0};
  int states = 0, tries = 0, moved = 0;
  while (states < 10 && tries < 3000) {
    tries++;
    if (element_state(g, si, x, v, &S) != 0 || fd_check(W, si, x, v, e) != 0)
      continue;
    states++;
    if (si->rigid >= 0 && rigid_check(W, g, si, x, v, r) == 0)
      moved++;
  }
  char what[400], vt[64] = "";
  int bristle = si->P->law.friction == BRIS;
  if (si->P->law.friction == COUL)
    snprintf(vt, sizeof vt, ", |v_t| / eps %.3g-%.3g", S.vt_min, S.vt_max);
  snprintf(what, sizeof what,
           "%s: %d states (%d tried), %d points in "
           "contact: %d/%d below/above onset, %d/%d sticking/sliding%s",
           label, states, tries, S.points, S.below, S.above, S.stick, S.slide,
           vt);
  check_true(failures, what, states == 10 && (!bristle || S.stick + S.slide));
  check_as(failures, label, "report's energy = Sum w (penalty + bristle)",
           S.energy_err, TOL_RM, &worst[8]);
  check_as(failures, label, "K = dQ/dx", e[0], TOL_FD, &worst[1]);
  check_as(failures, label, "C = dQ/dv", e[1], TOL_FD, &worst[2]);
  if (si->st->c == 0.0 && si->P->law.friction == NONE) {
    check_as(failures, label, "Q = -dV/dx", e[2], TOL_FD, &worst[3]);
    check_as(failures, label, "K symmetric", e[3], 1e-12, &worst[4]);
  }
  if (si->rigid < 0)
    return;
  check_as(failures, label, "rigid motion: energy",
           moved == states ? r[0] : INFINITY, TOL_RM, &worst[5]);
  check_as(failures, label, "rigid motion: Q turned", r[1], TOL_RM, &worst[6]);
  check_as(failures, label, "rigid motion: K, C turned", r[2], TOL_RM,
           &worst[7]);
}

int main(void) {
  int failures = 0;
  prng g = {20270311u};
  double worst[10] = {0};
  work *W = malloc(sizeof *W);
  if (!W)
    return 1;
  printf("test_contact: the gap functions\n");
  check_gaps(&failures, &g, &worst[9]);
  printf("the law at one point\n");
  check_law(&failures, &g, worst);
  for (int shell = 0; shell < 2; shell++)
    for (int carried = 0; carried < 2; carried++)
      for (int prim = 0; prim < 3; prim++)
        for (int k = 0; k < NEL_SETTINGS; k++) {
          char text[2048], label[160];
          scene_info si;
          ancf_error err;
          memset(&err, 0, sizeof err);
          snprintf(label, sizeof label, "%s / %s%s, %s",
                   shell ? "shell" : "beam", prim_names[prim],
                   carried ? " on a body" : "", el_settings[k].name);
          if (scene_text(text, sizeof text, shell, prim, carried,
                         &el_settings[k]) != 0 ||
              open_scene(&si, text, &el_settings[k], &err) != 0) {
            printf("  %s: case: %s\n", label, err.message);
            failures++;
            continue;
          }
          check_scene(&failures, W, &g, &si, label, worst);
          ancf_case_free(si.c);
        }
  printf("worst: law %.3g, K %.3g, C %.3g, Q = -dV/dx %.3g, K symmetry "
         "%.3g,\n  rigid motion: energy %.3g, Q %.3g, K and C %.3g; element "
         "energy %.3g, gaps %.3g\n",
         worst[0], worst[1], worst[2], worst[3], worst[4], worst[5], worst[6],
         worst[7], worst[8], worst[9]);
  free(W);
  printf("%s (%d failed)\n", failures ? "FAIL" : "PASS", failures);
  return failures ? 1 : 0;
}
