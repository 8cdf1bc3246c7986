/* spherical.c - spherical joint: a material point held at its reference
 * position (to ground) or on another material point (point to point). A
 * point is a node's position, a point inside an element (its shape
 * functions) or a point of a rigid body (elements/rigid.c); its position
 * is linear in the coordinates, p = sum_j w_j q_j (engine/base/params.h),
 * so the 3 rows Phi = p_a - p_b (or p_a - p_a0) are linear and Phi_q is
 * constant. The bodies turn freely about the point.
 *
 * Case file: {type: spherical, at: POINT, to: ground | POINT}. */
#include <stddef.h>
#include <stdlib.h>
#include <string.h>

#include "constraints/constraint.h"

typedef struct spherical_data {
  ancf_point_ref a, b; /* b.nblocks 0: ground at target                    */
  double target[3];
} spherical_data;

enum { SPH_AT, SPH_TO };
static const ancf_param spherical_params[] = {
    {"at", ANCF_PARAM_POINT, 1},
    {"to", ANCF_PARAM_POINT_OR_GROUND, 1},
    {NULL, 0, 0}};

static int spherical_build(ancf_constraint *c, const ancf_constraint_args *a,
                           int *bad_param, ancf_error *err) {
  const ancf_point_ref *pa = &a->values[SPH_AT].point;
  const ancf_point_ref *pb =
      a->values[SPH_TO].npoints ? &a->values[SPH_TO].point : NULL;
  if (pb && pb->node >= 0 && pb->node == pa->node) {
    *bad_param = SPH_TO;
    return ancf_fail(err, ANCF_ERR_INPUT,
                     "a spherical joint joins node %d to itself", pa->node);
  }
  spherical_data *D = calloc(1, sizeof *D);
  if (!D)
    return ancf_fail(err, ANCF_ERR_MEMORY, "out of memory");
  D->a = *pa;
  if (pb)
    D->b = *pb;
  memcpy(D->target, pa->p0, sizeof D->target);
  c->nrows = 3;
  c->data = D;
  return ANCF_OK;
}

static void spherical_residual(const ancf_constraint *c, const double *q,
                               double t, double *phi) {
  (void)t;
  const spherical_data *D = c->data;
  double pa[3], pb[3];
  ancf_point_position(&D->a, q, pa);
  if (D->b.nblocks)
    ancf_point_position(&D->b, q, pb);
  else
    memcpy(pb, D->target, sizeof pb);
  for (int k = 0; k < 3; k++)
    phi[k] = pa[k] - pb[k];
}

static int spherical_jacobian_nnz(const ancf_constraint *c) {
  const spherical_data *D = c->data;
  return 3 * (D->a.nblocks + D->b.nblocks);
}

/* entries: for each block of a then of b, the rows x, y, z */
static void spherical_jacobian_pattern(const ancf_constraint *c, int *rows,
                                       int *coords) {
  const spherical_data *D = c->data;
  const ancf_point_ref *side[2] = {&D->a, &D->b};
  int e = 0;
  for (int s = 0; s < 2; s++)
    for (int j = 0; j < side[s]->nblocks; j++)
      for (int k = 0; k < 3; k++, e++) {
        rows[e] = k;
        coords[e] = side[s]->block[j] + k;
      }
}

static void spherical_jacobian(const ancf_constraint *c, const double *q,
                               double t, double *values) {
  (void)q;
  (void)t;
  const spherical_data *D = c->data;
  const ancf_point_ref *side[2] = {&D->a, &D->b};
  int e = 0;
  for (int s = 0; s < 2; s++)
    for (int j = 0; j < side[s]->nblocks; j++)
      for (int k = 0; k < 3; k++, e++)
        values[e] = (s ? -1.0 : 1.0) * side[s]->weight[j];
}

static void spherical_time_derivatives(const ancf_constraint *c,
                                       const double *q, double t,
                                       double *phi_t, double *phi_tt) {
  (void)c;
  (void)q;
  (void)t;
  for (int k = 0; k < 3; k++)
    phi_t[k] = phi_tt[k] = 0.0;
}

const ancf_constraint_type ancf_spherical_joint = {
    .name = "spherical",
    .linear = 1,
    .params = spherical_params,
    .build = spherical_build,
    .free_data = free,
    .residual = spherical_residual,
    .jacobian_nnz = spherical_jacobian_nnz,
    .jacobian_pattern = spherical_jacobian_pattern,
    .jacobian = spherical_jacobian,
    .time_derivatives = spherical_time_derivatives,
    .hessian_nnz = NULL,
    .hessian_pattern = NULL,
    .hessian = NULL};
