/* bushing.c - a six-component linear spring-damper between two rigid
 * bodies, or a rigid body and ground (ChLinkBushing of Project Chrono; the
 * BUSHING of MSC Adams): a 6 x 6 stiffness K and damping D on the relative
 * pose g = [u; theta] of the `at` point's body against the `to` side,
 *   f = K g + D g',   V = g^T K g / 2.
 *
 * The measures, in the bushing frame: the world axes at the reference
 * state, fixed in `to` from then on (the world for ground), so that K and
 * D are given in world directions at the reference and the law is
 * objective (a rigid motion of both bodies changes nothing). With e_m the
 * bushing axes fixed in `to` and f_k the same axes fixed in `at` (world
 * coordinates: u1 a + u2 b + u3 c with u = R0^T e, the natural
 * coordinates of Garcia de Jalon & Bayo, Kinematic and Dynamic Simulation
 * of Multibody Systems, Springer 1994, ch. 3), R_mk = e_m . f_k the
 * relative rotation (I at the reference),
 *   u_m     = e_m . (p_at - p_to) - d0_m,   d0 = p_at - p_to at the
 *             reference (to: ground: p_to is the `at` point's reference
 *             position, d0 = 0): the relative displacement,
 *   theta   = vee(R - R^T) / 2,  theta_1 = (e_3 . f_2 - e_2 . f_3) / 2
 *             and cyclically: the small rotation vector (the bushing
 *             frame's components of (1/2) sum_k e_k x f_k),
 * each a dot product of vectors linear in the coordinates, so g is
 * quadratic in x (force_quadratic.h): G = dg/dx = L + H_i x exactly and
 * the Hessians H_i are constant. The generalized force is the virtual work
 * of f, Q = -G^T f (on the manifold of rigid frames this is the force
 * and torque pair: a torque tau on a frame a_k gives Q_{a_k} = tau x a_k
 * / 2, from dtheta = (1/2) sum a_k x da_k), and
 *   dQ/dx = -G^T K G - sum_i f_i H_i - G^T D [H_i v]_i,
 *   dQ/dv = -G^T D G.
 * In statics g' = 0: the damping gives nothing.
 *
 * Choices and known limits
 *   - theta = sin(psi) n for a rotation psi about n, not psi n: the small-
 *     rotation measure, exact to first order. The restoring torque of a
 *     rotation psi is K (sin psi) to O(psi^3) and, for a stiffness that
 *     is not isotropic, the rotation that balances a torque T differs
 *     from K^-1 T by O(psi) relative (the measure's derivative is I -
 *     [psi]x / 2): a bushing for small relative rotations (|psi| of a few
 *     degrees and less), as a bushing is.
 *   - K and D must be symmetric (the force derives from V, the damping
 *     from a dissipation function) and positive semi-definite unless
 *     allow_negative: true (then only symmetric). Build checks both.
 *   - The stored energy is V; the reported force is |f_1..3| (the force
 *     it transmits), the elongation |u|, the rate d|u|/dt.
 *
 * Case file: {type: bushing, name, at: POINT (of a rigid body), to: POINT
 * (of another rigid body) | ground, stiffness: [36 numbers, row-major] or
 * [6 numbers, the diagonal], damping: the same (default 0), allow_negative:
 * false}. Order of g and f: u_x, u_y, u_z, theta_x, theta_y, theta_z. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "engine/core/force_element.h"
#include "engine/core/forces/force_quadratic.h"
#include "engine/core/scene.h"

typedef struct bushing_data {
  ancf_force_quadratic g[6];  /* u_x, u_y, u_z, theta_x, theta_y, theta_z */
  double K[36], D[36];        /* row-major, symmetric                      */
  int damped;                 /* D != 0                                     */
} bushing_data;

enum { BU_AT, BU_TO, BU_K, BU_D, BU_NEG };
static const ancf_param bushing_params[] = {
    {"at", ANCF_PARAM_POINT, 1},           {"to", ANCF_PARAM_POINT_OR_GROUND, 1},
    {"stiffness", ANCF_PARAM_NUMBERS, 1},  {"damping", ANCF_PARAM_NUMBERS, 0},
    {"allow_negative", ANCF_PARAM_FLAG, 0}, {NULL, 0, 0}};

static void bushing_free(void *data) {
  bushing_data *B = data;
  if (!B)
    return;
  for (int i = 0; i < 6; i++)
    ancf_force_quadratic_free(&B->g[i]);
  free(B);
}

/* The smallest eigenvalue of the symmetric 6 x 6 A (row-major), by cyclic
 * Jacobi rotations (Golub & Van Loan, Matrix Computations, 4th ed., 2013,
 * sec. 8.5), and the largest magnitude in *scale. */
static double smallest_eigenvalue(const double *A, double *scale) {
  double M[36];
  memcpy(M, A, sizeof M);
  for (int sweep = 0; sweep < 50; sweep++) {
    double off = 0.0;
    for (int p = 0; p < 6; p++)
      for (int q = p + 1; q < 6; q++)
        off += M[6 * p + q] * M[6 * p + q];
    if (off == 0.0)
      break;
    for (int p = 0; p < 6; p++)
      for (int q = p + 1; q < 6; q++) {
        double apq = M[6 * p + q];
        if (apq == 0.0)
          continue;
        double th = (M[6 * q + q] - M[6 * p + p]) / (2.0 * apq);
        double t = (th >= 0 ? 1.0 : -1.0) / (fabs(th) + sqrt(th * th + 1.0));
        double c = 1.0 / sqrt(t * t + 1.0), s = t * c;
        for (int k = 0; k < 6; k++) { /* columns p, q */
          double mkp = M[6 * k + p], mkq = M[6 * k + q];
          M[6 * k + p] = c * mkp - s * mkq;
          M[6 * k + q] = s * mkp + c * mkq;
        }
        for (int k = 0; k < 6; k++) { /* rows p, q */
          double mpk = M[6 * p + k], mqk = M[6 * q + k];
          M[6 * p + k] = c * mpk - s * mqk;
          M[6 * q + k] = s * mpk + c * mqk;
        }
      }
  }
  double lo = INFINITY;
  *scale = 0.0;
  for (int i = 0; i < 6; i++) {
    lo = fmin(lo, M[7 * i]);
    *scale = fmax(*scale, fabs(M[7 * i]));
  }
  return lo;
}

/* A 6 x 6 matrix from 36 numbers (row-major) or 6 (the diagonal),
 * symmetric, and positive semi-definite unless negative is allowed. */
static int bushing_matrix(const ancf_param_value *v, int negative,
                          double *M, ancf_error *err) {
  memset(M, 0, 36 * sizeof *M);
  if (v->nnumbers != 36 && v->nnumbers != 6)
    return ancf_fail(err, ANCF_ERR_INPUT,
                     "give 36 numbers (the 6 x 6 matrix row by row) or 6 "
                     "(its diagonal), not %d",
                     v->nnumbers);
  double big = 0.0;
  for (int e = 0; e < v->nnumbers; e++) {
    if (!isfinite(v->numbers[e]))
      return ancf_fail(err, ANCF_ERR_INPUT, "entry %d is not finite", e + 1);
    M[v->nnumbers == 36 ? e : 7 * e] = v->numbers[e];
    big = fmax(big, fabs(v->numbers[e]));
  }
  for (int i = 0; i < 6; i++)
    for (int j = i + 1; j < 6; j++)
      if (fabs(M[6 * i + j] - M[6 * j + i]) > 1e-12 * big)
        return ancf_fail(err, ANCF_ERR_INPUT,
                         "must be symmetric: entry (%d, %d) is %g, (%d, %d) "
                         "%g (the bushing's force derives from its energy "
                         "g^T K g / 2)",
                         i + 1, j + 1, M[6 * i + j], j + 1, i + 1,
                         M[6 * j + i]);
  double scale, lo = smallest_eigenvalue(M, &scale);
  if (!negative && lo < -1e-12 * scale)
    return ancf_fail(err, ANCF_ERR_INPUT,
                     "must be positive semi-definite: its smallest "
                     "eigenvalue is %g (it would feed energy into the "
                     "bodies; say allow_negative: true if that is meant)",
                     lo);
  return ANCF_OK;
}

/* The six measures of the header as quadratics in x. */
static void bushing_measures(bushing_data *B, const ancf_point_ref *at,
                             const ancf_point_ref *to, const double d0[3],
                             const double ground[3]) {
  static const double axis[3][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  ancf_lvec e[3], f[3], pa, pt, d;
  for (int k = 0; k < 3; k++) {
    ancf_lvec_direction(&e[k], to, axis[k]); /* to NULL: the world axis */
    ancf_lvec_direction(&f[k], at, axis[k]);
  }
  ancf_lvec_point(&pa, at);
  if (to)
    ancf_lvec_point(&pt, to);
  else
    ancf_lvec_constant(&pt, ground);
  ancf_lvec_difference(&d, &pa, &pt); /* 8 blocks at most: fits */
  for (int m = 0; m < 3; m++) {
    ancf_force_quadratic_add_dot(&B->g[m], 1.0, &e[m], &d);
    B->g[m].g0 -= d0[m];
    int k1 = (m + 1) % 3, k2 = (m + 2) % 3; /* theta_m: (R_k2k1 - R_k1k2)/2 */
    ancf_force_quadratic_add_dot(&B->g[3 + m], 0.5, &e[k2], &f[k1]);
    ancf_force_quadratic_add_dot(&B->g[3 + m], -0.5, &e[k1], &f[k2]);
  }
}

static int bushing_build(ancf_force_element *fe, const ancf_scene *s,
                         const ancf_param_value *v, int *bad,
                         ancf_error *err) {
  bushing_data *B = calloc(1, sizeof *B);
  if (!B)
    return ancf_fail(err, ANCF_ERR_MEMORY, "out of memory");
  fe->data = B;
  int negative = v[BU_NEG].present && v[BU_NEG].flag;
  *bad = BU_K;
  ANCF_CALL(bushing_matrix(&v[BU_K], negative, B->K, err));
  if (v[BU_D].present) {
    *bad = BU_D;
    ANCF_CALL(bushing_matrix(&v[BU_D], negative, B->D, err));
  }
  for (int e = 0; e < 36; e++)
    B->damped |= B->D[e] != 0.0;
  const ancf_point_ref *at = &v[BU_AT].point;
  const ancf_point_ref *to = v[BU_TO].npoints ? &v[BU_TO].point : NULL;
  if (at->nframe != 3 || (to && to->nframe != 3)) {
    *bad = at->nframe != 3 ? BU_AT : BU_TO;
    return ancf_fail(err, ANCF_ERR_INPUT,
                     "a bushing joins points of rigid bodies (or one and "
                     "ground): its rotation is the bodies' frames'");
  }
  if (to && to->body == at->body) {
    *bad = BU_TO;
    return ancf_fail(err, ANCF_ERR_INPUT,
                     "a bushing joins two bodies, not a body to itself");
  }
  ancf_point_ref at_x, to_x;
  *bad = BU_AT;
  ANCF_CALL(ancf_force_add_point(fe, s, at, &at_x, err));
  double d0[3] = {0, 0, 0};
  if (to) {
    *bad = BU_TO;
    ANCF_CALL(ancf_force_add_point(fe, s, to, &to_x, err));
    for (int k = 0; k < 3; k++)
      d0[k] = at->p0[k] - to->p0[k];
  }
  for (int i = 0; i < 6; i++)
    ANCF_CALL(ancf_force_quadratic_init(&B->g[i], fe->ncoord, err));
  bushing_measures(B, &at_x, to ? &to_x : NULL, d0, at->p0);
  *bad = -1;
  return ANCF_OK;
}

/* g, g' and G (6 rows of n, row i at G + n i) at (x, v); f = K g + D g'. */
typedef struct bushing_state {
  double g[6], rate[6], f[6];
  double G[6 * ANCF_FORCE_MAX_COORDS];
} bushing_state;

static int bushing_law(const bushing_data *B, int n, const ancf_force_eval *ev,
                       bushing_state *S) {
  for (int i = 0; i < 6; i++) {
    double *Gi = S->G + n * i;
    S->g[i] = ancf_force_quadratic_eval(&B->g[i], ev->x, Gi);
    S->rate[i] = 0.0;
    for (int j = 0; !ev->statics && j < n; j++)
      S->rate[i] += Gi[j] * ev->v[j];
  }
  for (int i = 0; i < 6; i++) {
    S->f[i] = 0.0;
    for (int j = 0; j < 6; j++)
      S->f[i] += B->K[6 * i + j] * S->g[j] + B->D[6 * i + j] * S->rate[j];
    if (!isfinite(S->f[i]))
      return -1;
  }
  return 0;
}

/* K -= G^T M Y: M 6 x 6 row-major, Y 6 rows of n like G. */
static void sub_gt_m_y(int n, const double *G, const double *M,
                       const double *Y, double *K) {
  for (int a = 0; a < 6; a++)
    for (int b = 0; b < 6; b++) {
      double m = M[6 * a + b];
      if (m == 0.0)
        continue;
      for (int j = 0; j < n; j++)
        for (int i = 0; i < n; i++)
          K[i + n * j] -= G[n * a + i] * m * Y[n * b + j];
    }
}

static int bushing_eval(const ancf_force_element *fe,
                        const ancf_force_eval *ev) {
  const bushing_data *B = fe->data;
  int n = fe->ncoord;
  bushing_state S;
  if (bushing_law(B, n, ev, &S) != 0)
    return -1;
  for (int j = 0; j < n; j++) {
    ev->Q[j] = 0.0;
    for (int i = 0; i < 6; i++)
      ev->Q[j] -= S.G[n * i + j] * S.f[i];
  }
  int damped = B->damped && !ev->statics;
  if (ev->K) {
    sub_gt_m_y(n, S.G, B->K, S.G, ev->K);
    for (int i = 0; i < 6; i++)
      ancf_force_quadratic_add_hessian(&B->g[i], -S.f[i], ev->K);
    if (damped) { /* d g'_i / dx = (H_i v)^T */
      double Hv[6 * ANCF_FORCE_MAX_COORDS];
      for (int i = 0; i < 6; i++)
        ancf_force_quadratic_hessian_times(&B->g[i], ev->v, Hv + n * i);
      sub_gt_m_y(n, S.G, B->D, Hv, ev->K);
    }
  }
  if (ev->C && damped)
    sub_gt_m_y(n, S.G, B->D, S.G, ev->C);
  return 0;
}

static int bushing_report(const ancf_force_element *fe,
                          const ancf_force_eval *ev, ancf_force_report *out) {
  const bushing_data *B = fe->data;
  bushing_state S;
  if (bushing_law(B, fe->ncoord, ev, &S) != 0)
    return -1;
  double u2 = 0.0, uu = 0.0, f2 = 0.0, power = 0.0, energy = 0.0;
  for (int i = 0; i < 6; i++) {
    if (i < 3) {
      u2 += S.g[i] * S.g[i];
      uu += S.g[i] * S.rate[i];
      f2 += S.f[i] * S.f[i];
    }
    power -= S.f[i] * S.rate[i]; /* Q . v = -f . G v */
    for (int j = 0; j < 6; j++)
      energy += 0.5 * S.g[i] * B->K[6 * i + j] * S.g[j];
  }
  out->force = sqrt(f2);
  out->elongation = sqrt(u2);
  out->rate = u2 > 0.0 ? uu / sqrt(u2) : 0.0;
  out->power = power;
  out->energy = energy;
  return 0;
}

static int bushing_damped(const ancf_force_element *fe) {
  const bushing_data *B = fe->data;
  return B->damped;
}

const ancf_force_type ancf_bushing_force = {
    .name = "bushing",
    .params = bushing_params,
    .build = bushing_build,
    .free_data = bushing_free,
    .eval = bushing_eval,
    .report = bushing_report,
    .unsymmetric = bushing_damped,
    .velocity_dependent = bushing_damped,
};
