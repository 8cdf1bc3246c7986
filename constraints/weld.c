/* weld.c - weld (fixed) joint: a point `at` (or every node of `nodes`)
 * stays on the matching material point of `to` (a rigid body; or at its
 * reference position, ground) and the directions it carries follow the
 * frame of `to`:
 *   3 position rows         p_at - p_to = 0;
 *   a rigid body at `at`:   3 rows (R_at e_k) . (R_to e_k+1) = 0 (the
 *                           relative rotation locked, dot_rows.c);
 *   a beam node:            2 rows r_x . (R_to t1) = r_x . (R_to t2) = 0,
 *                           t1, t2 normal to r_x at the reference: r_x
 *                           keeps its direction in the frame of `to` and
 *                           its length is free (the root of a welded beam
 *                           stretches; a boundary-condition clamp fixes
 *                           r_x whole and so forbids axial strain there);
 *   a shell node:           the same 2 rows for r_x and 2 for r_y.
 * With `to: ground` on a beam node this is the clamp that holds the
 * direction of r_x but leaves its length free; all rows are then linear.
 * `nodes:` welds a whole set (a shell edge, a beam end) to one rigid body:
 * each node to the body's material point at its reference position. Every
 * row is bilinear in the coordinates (constant Hessian).
 *
 * Case file: {type: weld, at: POINT | nodes: SELECTOR, to: ground | POINT
 * (a rigid body's)}. */
#include <math.h>
#include <stddef.h>
#include <stdlib.h>
#include <string.h>

#include "constraints/constraint.h"

enum { WELD_AT, WELD_NODES, WELD_TO };
static const ancf_param weld_params[] = {
    {"at", ANCF_PARAM_POINT, 0},
    {"nodes", ANCF_PARAM_NODES, 0},
    {"to", ANCF_PARAM_POINT_OR_GROUND, 1},
    {NULL, 0, 0}};

/* 2 rows that keep the carried direction k of `at` parallel to its
 * reference direction fixed in `to`. */
static int weld_direction(ancf_dot_rows *R, const ancf_point_ref *at,
                          const ancf_point_ref *to, int k) {
  double t[2][3];
  ancf_lvec g, w;
  ancf_perpendiculars(at->frame0 + 3 * k, t[0], t[1]);
  ancf_lvec_carried(&g, at, k);
  for (int j = 0; j < 2; j++) {
    ancf_lvec_direction(&w, to, t[j]);
    ANCF_CALL(ancf_dot_add(R, &g, &w, 0.0));
  }
  return ANCF_OK;
}

/* The rows of one welded point (checked: to is a frame or ground). */
static int weld_point_rows(ancf_dot_rows *R, const ancf_point_ref *at,
                           const ancf_point_ref *to) {
  ANCF_CALL(ancf_dot_add_coincidence(R, at, to));
  if (at->nframe == 3)
    return ancf_dot_add_frame_lock(R, at, to);
  for (int k = 0; k < at->nframe; k++)
    ANCF_CALL(weld_direction(R, at, to, k));
  return ANCF_OK;
}

/* A node as a point that carries its gradients (or its frame). */
static void node_as_point(const ancf_node_ref *n, ancf_point_ref *P) {
  memset(P, 0, sizeof *P);
  P->nblocks = 1;
  P->block[0] = n->offset;
  P->weight[0] = 1.0;
  memcpy(P->p0, n->q0, 3 * sizeof(double));
  P->node = n->node;
  P->body = n->body;
  P->frame = n->offset + 3;
  P->nframe = n->ncoord / 3 - 1;
  memcpy(P->frame0, n->q0 + 3, 3 * (size_t)P->nframe * sizeof(double));
}

static int weld_nodes_rows(ancf_dot_rows *R, const ancf_param_value *nodes,
                           const ancf_point_ref *to) {
  for (int k = 0; k < nodes->nnodes; k++) {
    ancf_point_ref at, on;
    node_as_point(&nodes->nodes[k], &at);
    if (to)
      ancf_point_on_body(to, at.p0, &on);
    ANCF_CALL(weld_point_rows(R, &at, to ? &on : NULL));
  }
  return ANCF_OK;
}

/* at (or each node) must carry directions, to must be a rigid body or
 * ground, and they must be different bodies. */
static int weld_check_sides(const ancf_point_ref *at, const ancf_point_ref *to,
                            int at_param, int *bad, ancf_error *err) {
  if (to && to->nframe != 3) {
    *bad = WELD_TO;
    return ancf_fail(err, ANCF_ERR_INPUT,
                     "a weld joins a node or a rigid body to a rigid body or "
                     "ground: `to` must be a rigid body's point or ground "
                     "(two ANCF nodes: join them by a spherical joint, a "
                     "hinge or a shared mesh)");
  }
  if (to && to->body == at->body) {
    *bad = WELD_TO;
    return ancf_fail(err, ANCF_ERR_INPUT,
                     "a weld joins two bodies (or a body and ground), not a "
                     "body to itself");
  }
  if (at->nframe == 0 && at->node >= 0) {
    *bad = at_param;
    return ancf_fail(err, ANCF_ERR_INPUT,
                     "a weld holds directions, and node %d carries none (its "
                     "element type has no gradient coordinates, as a "
                     "truss's): hold its position by a spherical joint",
                     at->node);
  }
  if (at->nframe == 0) {
    *bad = at_param;
    return ancf_fail(err, ANCF_ERR_INPUT,
                     "a weld holds directions: `at` must be a node or a "
                     "rigid body's point, not a point inside an element");
  }
  return ANCF_OK;
}

static int weld_build(ancf_constraint *c, const ancf_constraint_args *a,
                      int *bad, ancf_error *err) {
  const ancf_param_value *v = a->values;
  const ancf_point_ref *to = v[WELD_TO].npoints ? &v[WELD_TO].point : NULL;
  ancf_dot_rows R = {0};
  if (v[WELD_AT].present == v[WELD_NODES].present) {
    *bad = -1;
    return ancf_fail(err, ANCF_ERR_INPUT,
                     "a weld needs exactly one of at: (a point) and nodes: "
                     "(a set of nodes welded to one rigid body)");
  }
  if (v[WELD_NODES].present) {
    for (int k = 0; k < v[WELD_NODES].nnodes; k++) {
      ancf_point_ref at;
      node_as_point(&v[WELD_NODES].nodes[k], &at);
      ANCF_CALL(weld_check_sides(&at, to, WELD_NODES, bad, err));
    }
    return ancf_dot_rows_finish(c, &R, weld_nodes_rows(&R, &v[WELD_NODES], to),
                                err);
  }
  const ancf_point_ref *at = &v[WELD_AT].point;
  ANCF_CALL(weld_check_sides(at, to, WELD_AT, bad, err));
  if (ancf_point_gap(at, to) > a->tolerance) {
    *bad = WELD_TO;
    return ancf_fail(err, ANCF_ERR_INPUT,
                     "the two points are %g apart at the reference state; "
                     "a weld needs them to coincide (or weld nodes: to the "
                     "body's point where each node is)",
                     ancf_point_gap(at, to));
  }
  return ancf_dot_rows_finish(c, &R, weld_point_rows(&R, at, to), err);
}

const ancf_constraint_type ancf_weld_joint = {
    .name = "weld",
    .linear = 0,
    .params = weld_params,
    .build = weld_build,
    .free_data = ancf_dot_rows_free,
    .residual = ancf_dot_residual,
    .jacobian_nnz = ancf_dot_jacobian_nnz,
    .jacobian_pattern = ancf_dot_jacobian_pattern,
    .jacobian = ancf_dot_jacobian,
    .time_derivatives = ancf_dot_time_derivatives,
    .hessian_nnz = ancf_dot_hessian_nnz,
    .hessian_pattern = ancf_dot_hessian_pattern,
    .hessian = ancf_dot_hessian};
