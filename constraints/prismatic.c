/* prismatic.c - prismatic (slider) joint: the side `at` (a rigid body)
 * keeps its orientation relative to `to` (a rigid body or ground) and its
 * point slides along the axis n through the point of `to` it starts on:
 *   3 rows   (R_at e_k) . (R_to e_k+1) = 0         (no relative rotation)
 *   2 rows   (p_at - p_to) . (R_to t1) = 0, . (R_to t2) = 0
 * with p_to the material point of `to` at p_at's reference position (for
 * ground the fixed point itself) and t1, t2 normal to n at the reference:
 * 5 rows, one translation left. All rows are bilinear in the coordinates
 * (dot_rows.c); with `to: ground` they are linear. n is given in world
 * coordinates at the reference state and is fixed in `to`.
 *
 * Case file: {type: prismatic, at: POINT (a rigid body's), to: ground |
 * POINT (a rigid body's, at the same place), axis: [x, y, z]}. */
#include <math.h>
#include <stddef.h>
#include <stdlib.h>

#include "constraints/constraint.h"

enum { PRI_AT, PRI_TO, PRI_AXIS };
static const ancf_param prismatic_params[] = {
    {"at", ANCF_PARAM_POINT, 1},
    {"to", ANCF_PARAM_POINT_OR_GROUND, 1},
    {"axis", ANCF_PARAM_VECTOR, 1},
    {NULL, 0, 0}};

/* 3 rows locking the rotation, 2 keeping p_at on the line. */
static int prismatic_rows(ancf_dot_rows *R, const ancf_point_ref *at,
                          const ancf_point_ref *to, const double *n) {
  double t[2][3];
  ancf_lvec pa, pb, d, w;
  ANCF_CALL(ancf_dot_add_frame_lock(R, at, to));
  ancf_perpendiculars(n, t[0], t[1]);
  ancf_lvec_point(&pa, at);
  if (to)
    ancf_lvec_point(&pb, to);
  else
    ancf_lvec_constant(&pb, at->p0);
  ANCF_CALL(ancf_lvec_difference(&d, &pa, &pb));
  for (int k = 0; k < 2; k++) {
    ancf_lvec_direction(&w, to, t[k]);
    ANCF_CALL(ancf_dot_add(R, &d, &w, 0.0));
  }
  return ANCF_OK;
}

static int prismatic_build(ancf_constraint *c, const ancf_constraint_args *a,
                           int *bad, ancf_error *err) {
  const ancf_param_value *v = a->values;
  const ancf_point_ref *at = &v[PRI_AT].point;
  const ancf_point_ref *to = v[PRI_TO].npoints ? &v[PRI_TO].point : NULL;
  double n[3];
  int axis_rc = ancf_unit_axis(v[PRI_AXIS].numbers, n, err);
  if (axis_rc != ANCF_OK) {
    *bad = PRI_AXIS;
    return axis_rc;
  }
  if (at->nframe != 3 || (to && to->nframe != 3)) {
    *bad = at->nframe != 3 ? PRI_AT : PRI_TO;
    return ancf_fail(err, ANCF_ERR_INPUT,
                     "a prismatic joint joins a rigid body to a rigid body "
                     "or ground: give a rigid body's point");
  }
  if (to && to->body == at->body) {
    *bad = PRI_TO;
    return ancf_fail(err, ANCF_ERR_INPUT,
                     "a prismatic joint joins two bodies, not a body to "
                     "itself");
  }
  if (ancf_point_gap(at, to) > a->tolerance) {
    *bad = PRI_TO;
    return ancf_fail(err, ANCF_ERR_INPUT,
                     "the two points are %g apart at the reference state; "
                     "the slider's point must start on the point of `to`",
                     ancf_point_gap(at, to));
  }
  ancf_dot_rows R = {0};
  return ancf_dot_rows_finish(c, &R, prismatic_rows(&R, at, to, n), err);
}

const ancf_constraint_type ancf_prismatic_joint = {
    .name = "prismatic",
    .linear = 0,
    .params = prismatic_params,
    .build = prismatic_build,
    .free_data = ancf_dot_rows_free,
    .residual = ancf_dot_residual,
    .jacobian_nnz = ancf_dot_jacobian_nnz,
    .jacobian_pattern = ancf_dot_jacobian_pattern,
    .jacobian = ancf_dot_jacobian,
    .time_derivatives = ancf_dot_time_derivatives,
    .hessian_nnz = ancf_dot_hessian_nnz,
    .hessian_pattern = ancf_dot_hessian_pattern,
    .hessian = ancf_dot_hessian};
