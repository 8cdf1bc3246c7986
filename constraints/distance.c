/* distance.c - distance joint (a massless rigid link): the material point
 * a keeps the distance L from the point b or from a fixed point p,
 *   Phi = (d.d - L^2) / (2 L),   d = p_a - p_b  (or p_a - p),
 * one row, in units of length (Phi ~ |d| - L near the constraint). A point
 * is a node's position, a point inside an element or of a rigid body, its
 * position linear in the coordinates: p = sum_j w_j q_j
 * (engine/base/params.h). Phi is quadratic in the coordinates, so this kind
 * is nonlinear:
 *   dPhi/dq_j = s_j w_j d / L,   d2Phi/dq_i dq_j = s_i s_j w_i w_j I / L
 * (s = +1 for the blocks of a, -1 for those of b), and the solvers add
 * (Phi_q^T lambda)_q to their iteration matrices (constraint.h).
 *
 * Case file: {type: distance, at: POINT, to: ground | POINT, point: [x, y,
 * z] (with to: ground: the fixed point), length: L (default: the reference
 * distance)}. Known limit: L > 0 (a zero distance is a spherical joint,
 * whose linear rows are better conditioned). */
#include <math.h>
#include <stddef.h>
#include <stdlib.h>

#include "constraints/constraint.h"

#define DIST_MAX_BLOCKS (2 * ANCF_POINT_MAX_BLOCKS)

typedef struct distance_data {
  int nblocks;                  /* blocks of a, then of b                */
  int block[DIST_MAX_BLOCKS];
  double sw[DIST_MAX_BLOCKS];   /* s_j w_j                               */
  double p[3];                  /* the fixed point (to ground)           */
  int ground;
  double length;
} distance_data;

enum { DIST_AT, DIST_TO, DIST_POINT, DIST_LENGTH };
static const ancf_param distance_params[] = {
    {"at", ANCF_PARAM_POINT, 1},
    {"to", ANCF_PARAM_POINT_OR_GROUND, 1},
    {"point", ANCF_PARAM_VECTOR, 0},
    {"length", ANCF_PARAM_NUMBER, 0},
    {NULL, 0, 0}};

/* The fixed point, or the other side's reference position, into p. */
static int distance_other_end(const ancf_param_value *v, double p[3],
                              int *bad_param, ancf_error *err) {
  const ancf_point_ref *pa = &v[DIST_AT].point;
  if (v[DIST_TO].npoints) {
    const ancf_point_ref *pb = &v[DIST_TO].point;
    if (v[DIST_POINT].present) {
      *bad_param = DIST_POINT;
      return ancf_fail(err, ANCF_ERR_INPUT,
                       "point: belongs to a distance joint to ground (this "
                       "one joins two points)");
    }
    if (pb->node >= 0 && pb->node == pa->node) {
      *bad_param = DIST_TO;
      return ancf_fail(err, ANCF_ERR_INPUT,
                       "a distance joint joins node %d to itself", pa->node);
    }
    for (int i = 0; i < 3; i++)
      p[i] = pb->p0[i];
    return ANCF_OK;
  }
  if (!v[DIST_POINT].present) {
    *bad_param = DIST_TO;
    return ancf_fail(err, ANCF_ERR_INPUT,
                     "a distance joint to ground needs point: [x, y, z], "
                     "the fixed end of the link");
  }
  for (int i = 0; i < 3; i++)
    p[i] = v[DIST_POINT].numbers[i];
  return ANCF_OK;
}

static int distance_build(ancf_constraint *c, const ancf_constraint_args *args,
                          int *bad_param, ancf_error *err) {
  const ancf_param_value *v = args->values;
  const ancf_point_ref *pa = &v[DIST_AT].point;
  double p[3];
  ANCF_CALL(distance_other_end(v, p, bad_param, err));
  double d0 = sqrt((pa->p0[0] - p[0]) * (pa->p0[0] - p[0]) +
                   (pa->p0[1] - p[1]) * (pa->p0[1] - p[1]) +
                   (pa->p0[2] - p[2]) * (pa->p0[2] - p[2]));
  double L = v[DIST_LENGTH].present ? v[DIST_LENGTH].numbers[0] : d0;
  if (!(L > args->tolerance) || !isfinite(L)) {
    *bad_param = v[DIST_LENGTH].present ? DIST_LENGTH : -1;
    return ancf_fail(err, ANCF_ERR_INPUT,
                     "the link length must be > 0 (got %g): a zero distance "
                     "is a spherical joint",
                     L);
  }
  distance_data *D = calloc(1, sizeof *D);
  if (!D)
    return ancf_fail(err, ANCF_ERR_MEMORY, "out of memory");
  for (int s = 0; s < 2; s++) {
    const ancf_point_ref *P = s ? &v[DIST_TO].point : pa;
    for (int j = 0; s < 1 + v[DIST_TO].npoints && j < P->nblocks; j++) {
      D->block[D->nblocks] = P->block[j];
      D->sw[D->nblocks++] = (s ? -1.0 : 1.0) * P->weight[j];
    }
  }
  D->ground = v[DIST_TO].npoints == 0;
  for (int i = 0; i < 3; i++)
    D->p[i] = p[i];
  D->length = L;
  c->nrows = 1;
  c->data = D;
  return ANCF_OK;
}

static void distance_vector(const distance_data *D, const double *q,
                            double d[3]) {
  for (int i = 0; i < 3; i++)
    d[i] = D->ground ? -D->p[i] : 0.0;
  for (int j = 0; j < D->nblocks; j++)
    for (int i = 0; i < 3; i++)
      d[i] += D->sw[j] * q[D->block[j] + i];
}

static void distance_residual(const ancf_constraint *c, const double *q,
                              double t, double *phi) {
  (void)t;
  const distance_data *D = c->data;
  double d[3];
  distance_vector(D, q, d);
  phi[0] = (d[0] * d[0] + d[1] * d[1] + d[2] * d[2] - D->length * D->length) /
           (2.0 * D->length);
}

static int distance_jacobian_nnz(const ancf_constraint *c) {
  const distance_data *D = c->data;
  return 3 * D->nblocks;
}

static void distance_jacobian_pattern(const ancf_constraint *c, int *rows,
                                      int *coords) {
  const distance_data *D = c->data;
  for (int j = 0; j < D->nblocks; j++)
    for (int i = 0; i < 3; i++) {
      rows[3 * j + i] = 0;
      coords[3 * j + i] = D->block[j] + i;
    }
}

static void distance_jacobian(const ancf_constraint *c, const double *q,
                              double t, double *values) {
  (void)t;
  const distance_data *D = c->data;
  double d[3];
  distance_vector(D, q, d);
  for (int j = 0; j < D->nblocks; j++)
    for (int i = 0; i < 3; i++)
      values[3 * j + i] = D->sw[j] * d[i] / D->length;
}

static void distance_time_derivatives(const ancf_constraint *c,
                                      const double *q, double t,
                                      double *phi_t, double *phi_tt) {
  (void)c;
  (void)q;
  (void)t;
  phi_t[0] = 0.0;
  phi_tt[0] = 0.0;
}

/* Entries: every pair of blocks (j, l) and component i, at (j_i, l_i). */
static int distance_hessian_nnz(const ancf_constraint *c) {
  const distance_data *D = c->data;
  return 3 * D->nblocks * D->nblocks;
}

static void distance_hessian_pattern(const ancf_constraint *c, int *rows,
                                     int *ci, int *cj) {
  const distance_data *D = c->data;
  int e = 0;
  for (int j = 0; j < D->nblocks; j++)
    for (int l = 0; l < D->nblocks; l++)
      for (int i = 0; i < 3; i++, e++) {
        rows[e] = 0;
        ci[e] = D->block[j] + i;
        cj[e] = D->block[l] + i;
      }
}

static void distance_hessian(const ancf_constraint *c, const double *q,
                             double t, double *values) {
  (void)q;
  (void)t;
  const distance_data *D = c->data;
  int e = 0;
  for (int j = 0; j < D->nblocks; j++)
    for (int l = 0; l < D->nblocks; l++)
      for (int i = 0; i < 3; i++, e++)
        values[e] = D->sw[j] * D->sw[l] / D->length;
}

const ancf_constraint_type ancf_distance_joint = {
    .name = "distance",
    .linear = 0,
    .params = distance_params,
    .build = distance_build,
    .free_data = free,
    .residual = distance_residual,
    .jacobian_nnz = distance_jacobian_nnz,
    .jacobian_pattern = distance_jacobian_pattern,
    .jacobian = distance_jacobian,
    .time_derivatives = distance_time_derivatives,
    .hessian_nnz = distance_hessian_nnz,
    .hessian_pattern = distance_hessian_pattern,
    .hessian = distance_hessian};
