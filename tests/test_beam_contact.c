/* test_beam_contact.c - beam against beam contact (engine/core/contact/
 * beam_pair.c, beam_contact.c) against central differences:
 *   1. ancf_beam_pair_project: the stationary point found meets its
 *      conditions d . r_B' = 0 (and d . r_A' = 0 for point contact) to
 *      round-off;
 *   2. ancf_beam_pair_force in modes 2 (point: both parameters stationary),
 *      1 (line: xi_A fixed, xi_B stationary) and 0 (both fixed): K = dQ/dx
 *      against central differences of Q over the 24 coordinates of the two
 *      elements, re-projecting at every perturbed state in modes 1 and 2
 *      (so the implicit-function Hessian is what is checked; the printed
 *      "implicit term" is how far K is from the fixed-parameter one, i.e.
 *      what a wrong Hessian would miss), C = dQ/dv against differences in
 *      v; without damping, with damping, and statics with damping (C must
 *      vanish); Q = -dV/dx and K symmetric without damping;
 *   3. rigid motion of both elements (rotation up to pi + translation): the
 *      gap and energy unchanged, Q, K and C turned (each 3-block a vector);
 *   4. the whole set through the assembly: two scenes from YAML (crossed
 *      beams of 3 elements each with clamped roots: point contact; one rod
 *      bent into a hairpin touching itself: line contact, a root end
 *      against the other leg, the tip end beyond the root end: end against
 *      end), at a randomly perturbed state in contact: the contact part of
 *      the assembled Jacobian (that of the scene less that of the same
 *      scene without the contact) against central differences of the
 *      contact part of the residual over all free coordinates, statics
 *      and with velocities, and the damping matrix against differences in
 *      the velocities. Compared as dense matrices, so an entry the
 *      pattern lacks (dropped by the scatter's bisection) fails too.
 *   5. ancf_broad_phase against brute force on random boxes.
 * States (2, 3): two elements of one beam_line element type (length 1),
 * nodes moved by 0.1, nodal gradients turned by up to 0.4 rad and
 * stretched by up to 20 %, in four configurations: crossing at 30-90 deg
 * (mode 2), near-parallel at 0-10 deg (mode 1, xi_A random), the tip of A
 * against B's interior at 30-90 deg (mode 1, xi_A = 1) and A's tip against
 * B's start (mode 0); B moved along the normal so that the depth is 0.05-
 * 0.3 of the radius sum (a third of the states below the onset 0.1; a
 * translation along n keeps the stationary point).
 * Angles at the contact point; random velocities of all 24 coordinates.
 * Margins from the non-smooth points: the stationary parameters within
 * [0.1, 0.9] (ownership [0, 1): 1e5 h away), the depth 2 % of the onset
 * away from it, the damper at least 10 % of the spring force from its
 * clamp. (The 20 deg treatment switch of the set acts at committed states
 * only, never inside a Jacobian.)
 * Tolerances: central differences with h = 1e-6 on coordinates of O(1):
 * truncation h^2 |Q'''| / 6 with Q''' ~ |Q| / dist^3 (dist >= 0.14) is
 * ~ 1e-10 of max |K|, round-off eps |Q| / h ~ 1e-11 of it, and the
 * re-projection (Newton to 1e-14 in xi) adds ~ 1e-14 / h = 1e-8 at worst:
 * 1e-6 relative to the largest entry is far above these and far below a
 * wrong term (the implicit term is >= 1e-2 of K). Stationarity, rigid
 * motion, symmetry: round-off only (1e-12, 1e-9). The assembly: the same
 * h; the elastic parts (cancelled by the subtraction) are of the contact's
 * size, so 1e-6 of the contact part holds as well. (No arguments.) */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "engine/core/assembly.h"
#include "engine/core/contact/beam_contact.h"
#include "engine/case/case.h"
#include "test_util.h"

#define NB ANCF_BEAM_MAX_BLOCKS
#define NC ANCF_BEAM_NC /* 24 */
#define NE (NC / 2)
#define TOL_FD 1e-6
#define TOL_RM 1e-9
#define TOL_STAT 1e-12
#define RS 0.2 /* the radius sum of the kernel tests */
#define NSTATES 12

enum { K_CROSS, K_PARA, K_TIP, K_END, NKIND };
static const char *const kind_names[NKIND] = {
    "crossing 30-90 deg, point (mode 2)", "near-parallel 0-10 deg, line (mode 1)",
    "tip against interior, (mode 1, xi_A = 1)", "end against end (mode 0)"};
static const int kind_mode[NKIND] = {2, 1, 1, 0};

static double g_S4[4 * NB]; /* the element's S at xi = 0, 1/3, 2/3, 1 */

static double u01(prng *g) { return 0.5 * (prng_uniform(g) + 1.0); }

static double dot3(const double *a, const double *b) {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

static void cross3(const double *a, const double *b, double *c) {
  c[0] = a[1] * b[2] - a[2] * b[1], c[1] = a[2] * b[0] - a[0] * b[2];
  c[2] = a[0] * b[1] - a[1] * b[0];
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

/* b = Rm b (Rm row-major). */
static void turn3(const double *Rm, double *b) {
  double c[3] = {b[0], b[1], b[2]};
  for (int i = 0; i < 3; i++)
    b[i] = Rm[3 * i] * c[0] + Rm[3 * i + 1] * c[1] + Rm[3 * i + 2] * c[2];
}

static void unit_vector(prng *g, double *t) {
  double len = 0.0;
  while (len < 0.1) {
    for (int k = 0; k < 3; k++)
      t[k] = prng_uniform(g);
    len = norm(t, 3);
  }
  for (int k = 0; k < 3; k++)
    t[k] /= len;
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

static void check_as(int *failures, const char *label, const char *what,
                     double value, double tol, double *worst) {
  char text[400];
  snprintf(text, sizeof text, "%s: %s", label, what);
  check(failures, text, value, tol);
  *worst = fmax(*worst, value);
}

/* ---- the pair kernel ------------------------------------------------------- */
/* A state of the two elements: [e_A, e_B], velocities, the pair's mode and
 * its parameters. */
typedef struct kstate {
  int kind, mode;
  double e[NC], v[NC], xa, xb;
} kstate;

static ancf_beam_curve curve_of(const double *e) {
  return (ancf_beam_curve){NB, g_S4, e};
}

static void point_at(const double *e, double xi, double *r, double *dr) {
  double S[NB], dS[NB], d2S[NB], d2r[3];
  ancf_beam_curve c = curve_of(e);
  ancf_beam_curve_eval(&c, xi, S, dS, d2S, r, dr, d2r);
}

/* An element along t about c: nodes moved by up to 0.1, gradients turned
 * by up to `turn` rad and stretched by up to 20 %. Blocks r1, r1', r2, r2'. */
static void random_element(prng *g, const double *c, const double *t,
                           double turn, double *e) {
  for (int a = 0; a < 2; a++) {
    double Rm[9], ax[3];
    unit_vector(g, ax);
    rotation(ax, turn * prng_uniform(g), Rm);
    double s = 1.0 + 0.2 * prng_uniform(g);
    for (int k = 0; k < 3; k++) {
      e[6 * a + k] = c[k] + (a - 0.5) * t[k] + 0.1 * prng_uniform(g);
      e[6 * a + 3 + k] = s * t[k];
    }
    turn3(Rm, e + 6 * a + 3);
  }
}

/* The pair's force at st with law L (re-projecting first from st's
 * parameters in modes 1 and 2 when reproject). */
static int pair_at(const kstate *st, const double *e, const double *v,
                   int reproject, const ancf_contact_law *L, int statics,
                   ancf_beam_pair_out *out) {
  ancf_beam_curve A = curve_of(e), B = curve_of(e + NE);
  double xa = st->xa, xb = st->xb;
  if (reproject && st->mode > 0 &&
      ancf_beam_pair_project(&A, &B, st->mode == 2, &xa, &xb) != 0)
    return -1;
  double w = st->mode == 1 ? 0.37 : 1.0; /* a Gauss weight x length */
  return ancf_beam_pair_force(&A, &B, st->mode, xa, xb, RS, L, w, v, statics,
                              out);
}

/* The configuration of kind st->kind (not yet placed): e, v, the guess. */
static void configure(prng *g, kstate *st) {
  static const double deg = M_PI / 180.0;
  double tA[3], u[3], tB[3], nrm[3], cA[3] = {0, 0, 0}, cB[3];
  const int k = st->kind;
  double th = (k == K_PARA ? 10.0 * u01(g)
               : k == K_END ? 60.0 * u01(g) : 30.0 + 60.0 * u01(g)) * deg;
  unit_vector(g, tA);
  random_tangent(g, tA, u);
  for (int i = 0; i < 3; i++)
    tB[i] = cos(th) * tA[i] + sin(th) * u[i];
  random_tangent(g, tA, nrm);
  for (int i = 0; i < 3; i++) {
    cB[i] = 0.15 * nrm[i];
    if (k == K_PARA)
      cB[i] += 0.2 * prng_uniform(g) * tA[i];
    if (k == K_TIP) /* A ends near B's middle */
      cA[i] = -0.5 * tA[i] + 0.15 * nrm[i], cB[i] = 0.0;
    if (k == K_END) /* B starts near A's end */
      cB[i] = 0.5 * tA[i] + 0.5 * tB[i] + 0.15 * nrm[i];
  }
  random_element(g, cA, tA, 0.4, st->e);
  if (k == K_PARA) { /* B: A turned by th (0-10 deg), moved, a little off */
    double Rm[9], ax[3];
    cross3(tA, u, ax);
    rotation(ax, th, Rm);
    for (int b = 0; b < NB; b++) {
      memcpy(st->e + NE + 3 * b, st->e + 3 * b, 3 * sizeof(double));
      turn3(Rm, st->e + NE + 3 * b);
      for (int i = 0; b % 2 == 0 && i < 3; i++)
        st->e[NE + 3 * b + i] += cB[i] + 0.01 * prng_uniform(g);
    }
  } else {
    random_element(g, cB, tB, 0.4, st->e + NE);
  }
  for (int i = 0; i < NC; i++)
    st->v[i] = prng_uniform(g);
  st->mode = kind_mode[k];
  st->xa = k == K_PARA ? 0.15 + 0.7 * u01(g) : k == K_CROSS ? 0.5 : 1.0;
  st->xb = k == K_END ? 0.0 : 0.5;
}

/* The acute angle (deg) of the axes at the contact point, and the
 * stationarity residual (the conditions the mode imposes, as cosines). */
static void contact_geometry(const kstate *st, double *angle, double *stat) {
  double rA[3], tA[3], rB[3], tB[3], d[3];
  point_at(st->e, st->xa, rA, tA);
  point_at(st->e + NE, st->xb, rB, tB);
  for (int k = 0; k < 3; k++)
    d[k] = rA[k] - rB[k];
  double c = fabs(dot3(tA, tB)) / (norm(tA, 3) * norm(tB, 3));
  *angle = acos(fmin(c, 1.0)) * 180.0 / M_PI;
  *stat = 0.0;
  if (st->mode >= 1)
    *stat = fabs(dot3(d, tB)) / (norm(d, 3) * norm(tB, 3));
  if (st->mode == 2)
    *stat = fmax(*stat, fabs(dot3(d, tA)) / (norm(d, 3) * norm(tA, 3)));
}

/* A random state of st->kind in contact at depth 0.05-0.3 RS, a margin
 * from the non-smooth points; 0, or -1 (rejected: try again). */
static int kernel_state(prng *g, kstate *st, const ancf_contact_law *Ld,
                        int below, double *stat, ancf_beam_pair_out *out) {
  configure(g, st);
  ancf_beam_curve A = curve_of(st->e), B = curve_of(st->e + NE);
  if (st->mode > 0 &&
      ancf_beam_pair_project(&A, &B, st->mode == 2, &st->xa, &st->xb) != 0)
    return -1;
  if (st->mode > 0 && (st->xb < 0.1 || st->xb > 0.9 ||
                       (st->mode == 2 && (st->xa < 0.1 || st->xa > 0.9))))
    return -1;
  double rA[3], rB[3], t[3], d[3];
  point_at(st->e, st->xa, rA, t);
  point_at(st->e + NE, st->xb, rB, t);
  for (int k = 0; k < 3; k++)
    d[k] = rA[k] - rB[k];
  /* below the onset (0.1 RS): depth 0.05-0.098 RS, else 0.102-0.3 RS */
  double depth = below ? 0.05 + 0.048 * u01(g) : 0.102 + 0.198 * u01(g);
  double dist = norm(d, 3), target = RS * (1.0 - depth);
  if (dist < 0.05)
    return -1;
  for (int b = 0; b < NB; b += 2) /* B's positions along n */
    for (int k = 0; k < 3; k++)
      st->e[NE + 3 * b + k] += (dist - target) * d[k] / dist;
  if (st->mode > 0 &&
      ancf_beam_pair_project(&A, &B, st->mode == 2, &st->xa, &st->xb) != 0)
    return -1;
  double angle;
  contact_geometry(st, &angle, stat);
  int k = st->kind;
  if ((k == K_PARA && angle > 10.0) ||
      ((k == K_CROSS || k == K_TIP) && (angle < 30.0 || angle > 90.0)))
    return -1;
  double p = RS - target;
  if (fabs(p / Ld->onset - 1.0) < 0.02)
    return -1;
  /* the damper a margin from its clamp: f_N >= 0.1 f_n */
  ancf_contact_normal spring;
  ancf_contact_normal_force(Ld, p, 0.0, 1, &spring);
  if (pair_at(st, st->e, st->v, 0, Ld, 0, out) != 0)
    return -1;
  double w = st->mode == 1 ? 0.37 : 1.0;
  if (out->normal < 0.1 * w * spring.force)
    return -1;
  return 0;
}

typedef struct kwork {
  ancf_beam_pair_out base, plus, minus, other;
  double Kfd[NC * NC], Cfd[NC * NC], M[NC * NC];
} kwork;

/* K, C against central differences of Q (e[0], e[1]); with conservative:
 * Q = -dV/dx (e[2]), K's asymmetry (e[3]); statics: max |C| into e[1]. */
static int kernel_fd(kwork *W, const kstate *st, const ancf_contact_law *L,
                     int statics, int conservative, double *e) {
  const double h = 1e-6;
  double x[NC], v[NC], dV[NC];
  memcpy(x, st->e, sizeof x);
  memcpy(v, st->v, sizeof v);
  if (pair_at(st, x, v, 0, L, statics, &W->base) != 0)
    return -1;
  for (int j = 0; j < NC; j++)
    for (int pass = 0; pass < 2; pass++) {
      double *z = pass ? v : x, keep = z[j];
      z[j] = keep + h;
      int rc = pair_at(st, x, v, 1, L, statics, &W->plus);
      z[j] = keep - h;
      rc |= pair_at(st, x, v, 1, L, statics, &W->minus);
      z[j] = keep;
      if (rc)
        return -1;
      double *col = (pass ? W->Cfd : W->Kfd) + NC * j;
      for (int i = 0; i < NC; i++)
        col[i] = (W->plus.Q[i] - W->minus.Q[i]) / (2 * h);
      if (!pass)
        dV[j] = -(W->plus.energy - W->minus.energy) / (2 * h);
    }
  e[0] = fmax(e[0], rel_err(W->base.K, W->Kfd, NC * NC));
  e[1] = fmax(e[1], statics ? max_abs(W->base.C, NC * NC)
                            : rel_err(W->base.C, W->Cfd, NC * NC));
  if (conservative) {
    double sym = 0.0;
    e[2] = fmax(e[2], rel_err(W->base.Q, dV, NC));
    for (int i = 0; i < NC; i++)
      for (int j = 0; j < NC; j++)
        sym = fmax(sym, fabs(W->base.K[i + NC * j] - W->base.K[j + NC * i]));
    e[3] = fmax(e[3], sym / max_abs(W->base.K, NC * NC));
  }
  return 0;
}

/* out = Rb M Rb^T with Rb block-diagonal (Rm on every 3-block). */
static void turn_matrix(int n, const double *Rm, const double *M,
                        double *out) {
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

/* 3: st turned by up to pi and moved: g, energy (e[0]), Q (e[1]), K and C
 * (e[2]). */
static int kernel_rigid(kwork *W, prng *g, const kstate *st,
                        const ancf_contact_law *L, double *e) {
  kstate s2 = *st;
  double Rm[9], ax[3], t[3] = {1.0, -2.0, 0.5}, turned[NC];
  unit_vector(g, ax);
  rotation(ax, M_PI * prng_uniform(g), Rm);
  for (int b = 0; b < NC / 3; b++) {
    turn3(Rm, s2.e + 3 * b);
    turn3(Rm, s2.v + 3 * b);
    for (int k = 0; b % 2 == 0 && k < 3; k++)
      s2.e[3 * b + k] += t[k];
  }
  if (pair_at(st, st->e, st->v, 0, L, 0, &W->base) != 0 ||
      pair_at(&s2, s2.e, s2.v, 1, L, 0, &W->other) != 0)
    return -1;
  e[0] = fmax(e[0], fabs(W->base.g - W->other.g) / fabs(W->base.g));
  e[0] = fmax(e[0], fabs(W->base.energy - W->other.energy) / W->base.energy);
  memcpy(turned, W->base.Q, sizeof turned);
  for (int b = 0; b < NC / 3; b++)
    turn3(Rm, turned + 3 * b);
  e[1] = fmax(e[1], rel_err(turned, W->other.Q, NC));
  turn_matrix(NC, Rm, W->base.K, W->M);
  e[2] = fmax(e[2], rel_err(W->M, W->other.K, NC * NC));
  turn_matrix(NC, Rm, W->base.C, W->M);
  e[2] = fmax(e[2], rel_err(W->M, W->other.C, NC * NC));
  return 0;
}

/* How far K is from the same pair's with both parameters held (mode 0):
 * the implicit-function term the differences must see. */
static double implicit_term(kwork *W, const kstate *st,
                            const ancf_contact_law *L) {
  kstate fixed = *st;
  fixed.mode = 0;
  if (st->mode == 0 || pair_at(st, st->e, st->v, 0, L, 1, &W->base) != 0 ||
      pair_at(&fixed, st->e, st->v, 0, L, 1, &W->other) != 0)
    return INFINITY;
  double w = st->mode == 1 ? 0.37 : 1.0;
  for (int i = 0; i < NC * NC; i++) /* the weights differ: compare K / w */
    W->other.K[i] *= w;
  return rel_err(W->base.K, W->other.K, NC * NC);
}

/* Checks 1-3 at NSTATES states of one kind; worst errors into worst[]. */
static void check_kind(int *failures, kwork *W, prng *g, int kind,
                       double *worst) {
  const ancf_contact_law L0 = {.stiffness = 1e3, .onset = 0.1 * RS};
  ancf_contact_law Ld = L0;
  Ld.damping = 10.0;
  double stat_w = 0.0, e0[4] = {0}, e1[4] = {0}, e2[4] = {0}, r[3] = {0};
  double imp = INFINITY;
  int states = 0, tries = 0, below = 0;
  kstate st;
  st.kind = kind;
  while (states < NSTATES && tries < 20000) {
    tries++;
    double stat, t0[4] = {0}, t1[4] = {0}, t2[4] = {0}, tr[3] = {0};
    if (kernel_state(g, &st, &Ld, states % 3 == 0, &stat, &W->base) != 0)
      continue;
    double p = -W->base.g;
    if (kernel_fd(W, &st, &L0, 0, 1, t0) || kernel_fd(W, &st, &Ld, 0, 0, t1) ||
        kernel_fd(W, &st, &Ld, 1, 0, t2) || kernel_rigid(W, g, &st, &Ld, tr))
      continue;
    states++;
    below += p < L0.onset;
    stat_w = fmax(stat_w, stat);
    for (int i = 0; i < 4; i++)
      e0[i] = fmax(e0[i], t0[i]), e1[i] = fmax(e1[i], t1[i]),
      e2[i] = fmax(e2[i], t2[i]);
    for (int i = 0; i < 3; i++)
      r[i] = fmax(r[i], tr[i]);
    if (st.mode > 0)
      imp = fmin(imp, implicit_term(W, &st, &L0));
  }
  char what[400];
  const char *lb = kind_names[kind];
  snprintf(what, sizeof what, "%s: %d states (%d tried), %d/%d below/above "
           "the onset", lb, states, tries, below, states - below);
  check_true(failures, what, states == NSTATES && below > 0 && below < states);
  if (kind_mode[kind] > 0) {
    check_as(failures, lb, "stationarity of the projection", stat_w, TOL_STAT,
             &worst[0]);
    printf("  %s: implicit term |K - K(xi held)| / |K| >= %.3g\n", lb, imp);
    check_true(failures, "  (the implicit term is >= 1e-3: the check sees it)",
               imp >= 1e-3);
  }
  check_as(failures, lb, "K = dQ/dx, no damping", e0[0], TOL_FD, &worst[1]);
  check_as(failures, lb, "C = dQ/dv, no damping", e0[1], TOL_FD, &worst[2]);
  check_as(failures, lb, "K = dQ/dx, damping", e1[0], TOL_FD, &worst[1]);
  check_as(failures, lb, "C = dQ/dv, damping", e1[1], TOL_FD, &worst[2]);
  check_as(failures, lb, "K = dQ/dx, statics (damping ignored)", e2[0],
           TOL_FD, &worst[1]);
  check_as(failures, lb, "C = 0 in statics", e2[1], 0.0, &worst[2]);
  check_as(failures, lb, "Q = -dV/dx, no damping", e0[2], TOL_FD, &worst[3]);
  check_as(failures, lb, "K symmetric, no damping", e0[3], 1e-12, &worst[4]);
  const char *rm[3] = {"rigid motion: g, energy", "rigid motion: Q turned",
                       "rigid motion: K, C turned"};
  for (int i = 0; i < 3; i++)
    check_as(failures, lb, rm[i], r[i], TOL_RM, &worst[5]);
}

/* ---- 4. the set through the assembly --------------------------------------- */
/* The hairpin: a leg along x from 0 to HP_A, a half circle of radius HP_RHO
 * and a leg back, sloping down to touch the first one deeper towards its
 * tip, beyond the root (end against end). */
#define HP_A 0.8
#define HP_RHO 0.045
#define HP_LEN 1.791
#define HP_TIPZ 0.078
#define HP_EL 9

static int scene_text(char *buf, size_t size, int hairpin, int contact) {
  static const char *const bodies[2] = {
      "  - {name: upper, type: beam_line, material: soft, section: {shape: "
      "circle, diameter: 0.1},\n     start: [0, 0, 0.08], end: [1, 0, 0.08], "
      "elements: 3}\n"
      "  - {name: lower, type: beam_line, material: soft, section: {shape: "
      "circle, diameter: 0.1},\n     start: [0.5, -0.45, 0], end: [0.5, 0.55, "
      "0], elements: 3}\n"
      "node_sets:\n  upper_root: {body: upper, node: first}\n"
      "  lower_root: {body: lower, node: first}\n"
      "boundary_conditions:\n  - {type: clamp, at: upper_root}\n"
      "  - {type: clamp, at: lower_root}\n",
      "  - {name: rod, type: beam_line, material: soft, section: {shape: "
      "circle, diameter: 0.1},\n     start: [0, 0, 0], end: [1.791, 0, 0], "
      "elements: 9}\n"};
  static const char *const sides[2] = {
      "    bodies: upper\n    with: {bodies: lower}\n",
      "    bodies: rod\n    self: true\n    self_exclusion: 0.3\n"};
  char ct[600] = "";
  if (contact)
    snprintf(ct, sizeof ct,
             "contacts:\n  - name: touch\n%s    stiffness: 1e5\n"
             "    point_stiffness: 1e4\n    damping: 1e4\n    onset: 0.005\n"
             "    points: 3\n    max_penetration: 1\n"
             "    initial_penetration: allowed\n",
             sides[hairpin]);
  int len = snprintf(buf, size,
                     "case: beam_contact_unit\nmaterials:\n  soft: {E: 1e6, "
                     "nu: 0.3, rho: 1000}\nbodies:\n%s%s"
                     "solver:\n  type: static\n  steps: 1\n"
                     "output: {vtk: false}\n",
                     bodies[hairpin], ct);
  return len > 0 && (size_t)len < size ? 0 : -1;
}

/* The hairpin's point and unit tangent at arc length s. */
static void hairpin(double s, double *r, double *t) {
  const double bend = M_PI * HP_RHO, l2 = HP_LEN - HP_A - bend;
  const double sb = (2.0 * HP_RHO - HP_TIPZ) / l2, cb = sqrt(1.0 - sb * sb);
  if (s <= HP_A) {
    r[0] = s, r[1] = 0.0, r[2] = 0.0, t[0] = 1.0, t[1] = 0.0, t[2] = 0.0;
  } else if (s <= HP_A + bend) {
    double f = (s - HP_A) / HP_RHO;
    r[0] = HP_A + HP_RHO * sin(f), r[1] = 0.0, r[2] = HP_RHO * (1 - cos(f));
    t[0] = cos(f), t[1] = 0.0, t[2] = sin(f);
  } else {
    double z = s - HP_A - bend;
    t[0] = -cb, t[1] = 0.0, t[2] = -sb;
    r[0] = HP_A + z * t[0], r[1] = 0.0, r[2] = 2.0 * HP_RHO + z * t[2];
  }
}

typedef struct ascene {
  ancf_case *c;
  ancf_assembly *a;
  int n;
  double *vals, *damp, *R;
} ascene;

static void close_ascene(ascene *S) {
  if (S->a)
    ancf_assembly_free(S->a);
  if (S->c)
    ancf_case_free(S->c);
  free(S->vals), free(S->damp), free(S->R);
}

static int open_ascene(ascene *S, int hairpin, int contact, ancf_error *err) {
  char text[4096];
  memset(S, 0, sizeof *S);
  if (scene_text(text, sizeof text, hairpin, contact) != 0 ||
      ancf_case_load_text("beam_contact_unit.yaml", text, strlen(text), &S->c,
                          err) != ANCF_OK ||
      ancf_assembly_create(S->c->scene, 0, &S->a, err) != ANCF_OK)
    return -1;
  S->n = S->c->scene->ndof;
  S->vals = malloc((size_t)S->a->nnz * sizeof *S->vals);
  S->damp = malloc((size_t)S->a->nnz * sizeof *S->damp);
  S->R = malloc((size_t)S->n * sizeof *S->R);
  return S->vals && S->damp && S->R ? 0 : -1;
}

/* The state: the reference (crossed) or the hairpin, perturbed by `pos`
 * (positions) and `grad` (gradients); its velocities w. */
static void scene_state(prng *g, const ascene *S, int hp, double *u,
                        double *w) {
  const ancf_scene *m = S->c->scene;
  double *q = malloc((size_t)m->ncoord * sizeof *q);
  memcpy(q, m->q_ref, (size_t)m->ncoord * sizeof *q);
  for (int k = 0; hp && k < m->nelements; k++)
    for (int a = 0; a < 2; a++) {
      int node = m->element_nodes[m->element_node_start[k] + a];
      double *qn = q + m->node_offset[node];
      hairpin((k + a) * HP_LEN / HP_EL, qn, qn + 3);
    }
  ancf_scene_restrict(m, q, u);
  free(q);
  for (int i = 0; i < S->n; i++) {
    int pos = ancf_scene_is_position(m, m->coord_of_dof[i]);
    u[i] += (hp ? 0.2 : 1.0) * (pos ? 0.005 : 0.02) * prng_uniform(g);
    w[i] = 0.05 * prng_uniform(g);
  }
}

/* The dense matrix D[i + n j] of the pattern's values; mask: 1 where the
 * pattern has an entry. */
static void densify(const ascene *S, const double *vals, double *D,
                    unsigned char *mask) {
  const int n = S->n;
  memset(D, 0, (size_t)n * n * sizeof *D);
  if (mask)
    memset(mask, 0, (size_t)n * n);
  for (int64_t c = 0; c < S->a->n; c++)
    for (int64_t p = S->a->colptr[c]; p < S->a->colptr[c + 1]; p++) {
      D[S->a->rowind[p] + n * c] += vals[p];
      if (mask)
        mask[S->a->rowind[p] + n * c] = 1;
    }
}

typedef struct awork {
  double *J, *Je, *Jfd, *C, *Cfd, *Rp, *Rm, *Ep, *Em, *q;
  unsigned char *mask;
} awork;

/* The contact part of R at (u, w) into out: R(S) - R(E). */
static int contact_residual(ascene *S, ascene *E, const double *u,
                            const double *w, double *out, double *scratch) {
  ancf_error err;
  if (ancf_assembly_residual(S->a, u, w, 0.0, out, &err) != ANCF_OK ||
      ancf_assembly_residual(E->a, u, w, 0.0, scratch, &err) != ANCF_OK)
    return -1;
  for (int i = 0; i < S->n; i++)
    out[i] -= scratch[i];
  return 0;
}

/* The contact part of dR/du (e[0]) and dR/dw (e[1], with w) against central
 * differences; e[2]: the largest difference outside the pattern. */
static int assembly_fd(awork *A, ascene *S, ascene *E, double *u, double *w,
                       double *e) {
  const int n = S->n;
  const double h = 1e-6;
  ancf_error err;
  if (ancf_assembly_jacobian(S->a, u, w, 0.0, S->vals, w ? S->damp : NULL,
                             NULL, &err) != ANCF_OK ||
      ancf_assembly_jacobian(E->a, u, w, 0.0, E->vals, NULL, NULL, &err) !=
          ANCF_OK)
    return -1;
  densify(S, S->vals, A->J, A->mask);
  densify(E, E->vals, A->Je, NULL);
  for (int i = 0; i < n * n; i++)
    A->J[i] -= A->Je[i];
  if (w)
    densify(S, S->damp, A->C, NULL);
  for (int j = 0; j < n; j++)
    for (int pass = 0; pass < (w ? 2 : 1); pass++) {
      double *z = pass ? w : u, keep = z[j];
      z[j] = keep + h;
      int rc = contact_residual(S, E, u, w, A->Rp, A->Ep);
      z[j] = keep - h;
      rc |= contact_residual(S, E, u, w, A->Rm, A->Em);
      z[j] = keep;
      if (rc)
        return -1;
      double *col = (pass ? A->Cfd : A->Jfd) + (size_t)n * j;
      for (int i = 0; i < n; i++)
        col[i] = (A->Rp[i] - A->Rm[i]) / (2 * h);
    }
  e[0] = rel_err(A->J, A->Jfd, n * n);
  e[1] = w ? rel_err(A->C, A->Cfd, n * n) : 0.0;
  double out = 0.0;
  for (int i = 0; i < n * n; i++)
    if (!A->mask[i])
      out = fmax(out, fmax(fabs(A->Jfd[i]), w ? fabs(A->Cfd[i]) : 0.0));
  e[2] = out / max_abs(A->J, n * n);
  return 0;
}

static int awork_alloc(awork *A, int n, int ncoord) {
  size_t nn = (size_t)n * n;
  double **m[5] = {&A->J, &A->Je, &A->Jfd, &A->C, &A->Cfd};
  double **v[4] = {&A->Rp, &A->Rm, &A->Ep, &A->Em};
  int ok = 1;
  for (int i = 0; i < 5; i++)
    ok &= (*m[i] = calloc(nn, sizeof(double))) != NULL;
  for (int i = 0; i < 4; i++)
    ok &= (*v[i] = calloc((size_t)n, sizeof(double))) != NULL;
  ok &= (A->q = calloc((size_t)ncoord, sizeof(double))) != NULL;
  ok &= (A->mask = calloc(nn, 1)) != NULL;
  return ok ? 0 : -1;
}

static void awork_free(awork *A) {
  free(A->J), free(A->Je), free(A->Jfd), free(A->C), free(A->Cfd);
  free(A->Rp), free(A->Rm), free(A->Ep), free(A->Em), free(A->q);
  free(A->mask);
}

/* The hairpin's two end contacts, found with the kernel at q: its tip
 * (xi = 1 of the last element) beyond the root (projected before xi = 0
 * of the first: end against end) and its root (xi = 0 of the first)
 * against the last element's interior; 1 if both are there, in contact. */
static int hairpin_ends(const ancf_scene *m, const double *q, double radius) {
  double e[2][NE], S4[2][4 * NB], xa = 1.0, xb = 0.5, r0[3], r1[3], rb[3];
  double S[NB], dS[NB], d2S[NB], t[3], t2[3];
  ancf_beam_curve c[2];
  for (int i = 0; i < 2; i++) { /* the first and the last element */
    int k = i ? HP_EL - 1 : 0;
    ancf_scene_gather(m, k, q, e[i]);
    for (int p = 0; p < 4; p++) {
      double xi = p / 3.0;
      m->element_type[k]->material_point(ancf_scene_element_data(m, k), &xi,
                                         S4[i] + p * NB);
    }
    c[i] = (ancf_beam_curve){NB, S4[i], e[i]};
  }
  int tip = ancf_beam_pair_project(&c[1], &c[0], 0, &xa, &xb) == 1 && xb < 0;
  ancf_beam_curve_eval(&c[1], 1.0, S, dS, d2S, r1, t, t2);
  ancf_beam_curve_eval(&c[0], 0.0, S, dS, d2S, r0, t, t2);
  double tip_depth = radius - diff_norm(r1, r0, 3);
  xa = 0.0, xb = 0.5;
  int root = ancf_beam_pair_project(&c[0], &c[1], 0, &xa, &xb) == 0;
  ancf_beam_curve_eval(&c[1], xb, S, dS, d2S, rb, t, t2);
  double root_depth = radius - diff_norm(r0, rb, 3);
  printf("  hairpin: the tip beyond the root end (%s, depth %.3g), the "
         "root on the tip's element at xi %.3f (depth %.3g)\n",
         tip ? "end against end" : "NOT end against end", tip_depth, xb,
         root_depth);
  return tip && root && tip_depth > 0.0 && root_depth > 0.0;
}

/* Check 4 on one scene; worst errors into worst[6..8]. */
static void check_assembly(int *failures, prng *g, int hp, double *worst) {
  const char *lb = hp ? "set: hairpin, self-contact (line, ends)"
                      : "set: crossed beams (point)";
  ascene S, E;
  awork A;
  ancf_error err;
  memset(&err, 0, sizeof err);
  memset(&A, 0, sizeof A);
  if (open_ascene(&S, hp, 1, &err) != 0 || open_ascene(&E, hp, 0, &err) != 0) {
    printf("  [FAIL] %s: case: %s\n", lb, err.message);
    ++*failures;
    return;
  }
  const ancf_scene *m = S.c->scene;
  double *u = malloc((size_t)S.n * sizeof *u), *w = malloc((size_t)S.n * sizeof *w);
  double es[3] = {INFINITY, 0, INFINITY}, ed[3] = {INFINITY, INFINITY, INFINITY};
  ancf_contact_totals T;
  memset(&T, 0, sizeof T);
  if (u && w && awork_alloc(&A, S.n, m->ncoord) == 0) {
    scene_state(g, &S, hp, u, w);
    ancf_scene_expand(m, u, A.q);
    ancf_assembly_state_reset(S.a, A.q); /* the treatment from this state */
    ancf_contact_pair_totals(m, 0, A.q, NULL, &T);
    if (assembly_fd(&A, &S, &E, u, NULL, es) != 0 ||
        assembly_fd(&A, &S, &E, u, w, ed) != 0)
      es[0] = ed[0] = INFINITY;
  }
  char what[400];
  snprintf(what, sizeof what, "%s: %d free coordinates, %d points in contact, "
           "depth %.3g of the radius sum", lb, S.n, T.active_points,
           T.max_penetration / 0.1);
  check_true(failures, what, T.active_points >= (hp ? 4 : 1) &&
                                 (!hp || hairpin_ends(m, A.q, 0.1)));
  check_as(failures, lb, "statics: dR/du (contact part)", es[0], TOL_FD,
           &worst[6]);
  check_as(failures, lb, "dynamic: dR/du (contact part)", ed[0], TOL_FD,
           &worst[6]);
  check_as(failures, lb, "dynamic: dR/dw (damping)", ed[1], TOL_FD, &worst[7]);
  check_as(failures, lb, "differences outside the pattern",
           fmax(es[2], ed[2]), 1e-9, &worst[8]);
  awork_free(&A);
  free(u), free(w);
  close_ascene(&S), close_ascene(&E);
}

/* The element's S at xi = 0, 1/3, 2/3, 1 (a beam_line element of length 1
 * built by the case loader) into g_S4. */
static int load_shape(ancf_error *err) {
  static const char text[] =
      "case: beam_shape\nmaterials:\n  soft: {E: 1e6, nu: 0.3, rho: 1000}\n"
      "bodies:\n  - {name: b, type: beam_line, material: soft, section: "
      "{shape: circle, diameter: 0.1},\n     start: [0, 0, 0], end: [1, 0, 0], "
      "elements: 1}\nsolver:\n  type: static\n  steps: 1\noutput: {vtk: "
      "false}\n";
  ancf_case *c;
  if (ancf_case_load_text("beam_shape.yaml", text, strlen(text), &c, err) !=
      ANCF_OK)
    return -1;
  const ancf_scene *s = c->scene;
  const ancf_element_type *T = s->element_type[0];
  int ok = T->dim == 1 && T->ndof == NE;
  for (int p = 0; ok && p < 4; p++) {
    double xi = p / 3.0;
    T->material_point(ancf_scene_element_data(s, 0), &xi, g_S4 + p * NB);
  }
  ancf_case_free(c);
  return ok ? 0 : -1;
}

/* 5. ancf_broad_phase against all pairs tested by brute force, on random
 * boxes in both modes, with a fresh work each time (the first call of a
 * scene whose boxes do not touch finds no pair: nothing allocated). */
static void check_broad_phase(int *failures, prng *g) {
  enum { NMAX = 40 };
  double box[6 * NMAX];
  int group[NMAX], bad = 0, total = 0;
  for (int trial = 0; trial < 200; trial++) {
    int n = 1 + trial % NMAX, cross = trial % 2;
    double spread = trial < 20 ? 1e3 : 4.0; /* far apart: often no pair */
    for (int i = 0; i < n; i++) {
      group[i] = (int)(3 * u01(g)) % 3;
      for (int k = 0; k < 3; k++) {
        double c = spread * u01(g), h = 0.05 + 0.5 * u01(g);
        box[6 * i + k] = c - h;
        box[6 * i + 3 + k] = c + h;
      }
    }
    ancf_broad_phase_work bw;
    memset(&bw, 0, sizeof bw);
    long np = ancf_broad_phase(box, group, n, cross, &bw);
    long expect = 0, found = 0;
    for (int i = 0; i < n; i++)
      for (int j = i + 1; j < n; j++) {
        const double *A = box + 6 * i, *B = box + 6 * j;
        if ((cross && group[i] == group[j]) || A[0] > B[3] || B[0] > A[3] ||
            A[1] > B[4] || B[1] > A[4] || A[2] > B[5] || B[2] > A[5])
          continue;
        expect++;
        for (long p = 0; p < np; p++)
          if (bw.pairs[2 * p] == i && bw.pairs[2 * p + 1] == j)
            found++;
      }
    total += (int)expect;
    if (np != expect || found != expect)
      bad++;
    ancf_broad_phase_free(&bw);
  }
  printf("broad phase: 200 random sets, %d overlapping pairs, %d sets "
         "differ from brute force\n", total, bad);
  check(failures, "broad phase equals brute force", (double)bad, 0.0);
}

int main(void) {
  int failures = 0;
  prng g = {20270412u};
  double worst[9] = {0};
  ancf_error err;
  memset(&err, 0, sizeof err);
  kwork *W = malloc(sizeof *W);
  if (!W || load_shape(&err) != 0) {
    printf("test_beam_contact: the element: %s\n", err.message);
    return 1;
  }
  printf("test_beam_contact: the pair kernel (radius sum %g)\n", RS);
  for (int kind = 0; kind < NKIND; kind++)
    check_kind(&failures, W, &g, kind, worst);
  printf("the set through the assembly\n");
  for (int hp = 0; hp < 2; hp++)
    check_assembly(&failures, &g, hp, worst);
  check_broad_phase(&failures, &g);
  printf("worst: stationarity %.3g, K %.3g, C %.3g, Q = -dV/dx %.3g, K "
         "symmetry %.3g, rigid motion %.3g;\n  set: dR/du %.3g, dR/dw %.3g, "
         "outside the pattern %.3g\n",
         worst[0], worst[1], worst[2], worst[3], worst[4], worst[5], worst[6],
         worst[7], worst[8]);
  free(W);
  printf("%s (%d failed)\n", failures ? "FAIL" : "PASS", failures);
  return failures ? 1 : 0;
}
