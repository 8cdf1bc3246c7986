/* hinge.c - hinge along a shared edge of two shell bodies (the seed
 * paper's "cylindrical joint along edge CD", Sect. 6.4): for every pair of
 * nodes facing each other on the edge, equal positions and equal gradients
 * along the edge (6 rows per pair); the gradients across the edge stay
 * free, so the two bodies rotate relative to each other about the edge
 * line. Linear in the ANCF coordinates (linear_coupling.c).
 *
 * Case file: {type: hinge, a: {body: A, edge: i0|i1|j0|j1}, b: {body: B,
 * edge: ...}}. The node k of edge a is paired with the node of edge b at
 * the same reference position (within the loader's tolerance); the two
 * edges must have as many nodes, and their along-edge gradients must point
 * the same way (else the rows would flip the bodies over). */
#include <math.h>
#include <stddef.h>

#include "constraints/constraint.h"

enum { HINGE_A, HINGE_B };
static const ancf_param hinge_params[] = {
    {"a", ANCF_PARAM_SHELL_EDGE, 1},
    {"b", ANCF_PARAM_SHELL_EDGE, 1},
    {NULL, 0, 0}};

/* The node of edge b at the position of na, or -1. */
static int hinge_partner(const ancf_node_ref *na, const ancf_param_value *b,
                         double tol) {
  int match = -1;
  for (int l = 0; l < b->nnodes; l++) {
    const double *xa = na->q0, *xb = b->nodes[l].q0;
    double d = sqrt((xa[0] - xb[0]) * (xa[0] - xb[0]) +
                    (xa[1] - xb[1]) * (xa[1] - xb[1]) +
                    (xa[2] - xb[2]) * (xa[2] - xb[2]));
    if (d <= tol)
      match = l;
  }
  return match;
}

static int hinge_build(ancf_constraint *c, const ancf_constraint_args *args,
                       int *bad_param, ancf_error *err) {
  const ancf_param_value *a = &args->values[HINGE_A], *b = &args->values[HINGE_B];
  *bad_param = -1;
  if (a->nnodes != b->nnodes)
    return ancf_fail(err, ANCF_ERR_INPUT,
                     "the two hinge edges have %d and %d nodes: mesh them "
                     "alike",
                     a->nnodes, b->nnodes);
  ANCF_CALL(ancf_coupling_create(c, 6 * a->nnodes, err));
  ancf_coupling *k = c->data;
  for (int p = 0; p < a->nnodes; p++) {
    const ancf_node_ref *na = &a->nodes[p];
    int l = hinge_partner(na, b, args->tolerance);
    const double *xa = na->q0;
    if (l < 0)
      return ancf_fail(err, ANCF_ERR_INPUT,
                       "node %d of edge a, at (%g, %g, %g), has no "
                       "coincident node on edge b: the edges must coincide",
                       p, xa[0], xa[1], xa[2]);
    const ancf_node_ref *nb = &b->nodes[l];
    if (nb->node == na->node)
      return ancf_fail(err, ANCF_ERR_INPUT,
                       "a hinge joins edge a to itself (node %d is on both "
                       "sides): name two different edges",
                       na->node);
    const double *ta = xa + a->along, *tb = nb->q0 + b->along;
    double dot = ta[0] * tb[0] + ta[1] * tb[1] + ta[2] * tb[2];
    if (dot < 0.999999)
      return ancf_fail(err, ANCF_ERR_INPUT,
                       "the along-edge gradients of the two sides are not "
                       "the same direction at (%g, %g, %g) (cos = %g): "
                       "orient both edges alike",
                       xa[0], xa[1], xa[2], dot);
    for (int i = 0; i < 3; i++) {
      k->coord_a[6 * p + i] = na->offset + i;
      k->coord_b[6 * p + i] = nb->offset + i;
      k->coord_a[6 * p + 3 + i] = na->offset + a->along + i;
      k->coord_b[6 * p + 3 + i] = nb->offset + b->along + i;
    }
  }
  return ANCF_OK;
}

const ancf_constraint_type ancf_hinge_joint = {
    .name = "hinge",
    .linear = 1,
    .params = hinge_params,
    .build = hinge_build,
    .free_data = ancf_coupling_free,
    .residual = ancf_coupling_residual,
    .jacobian_nnz = ancf_coupling_jacobian_nnz,
    .jacobian_pattern = ancf_coupling_jacobian_pattern,
    .jacobian = ancf_coupling_jacobian,
    .time_derivatives = ancf_coupling_time_derivatives,
    .hessian_nnz = NULL,
    .hessian_pattern = NULL,
    .hessian = NULL};
