/* prescribed.c - prescribed motion of chosen coordinates,
 * q_i(t) = q_ref,i + amplitude_i f(t), f a time function of the case
 * (engine/base/ramp.h). Enforced by multipliers (its reaction is the
 * multiplier); coordinates fixed for all time are eliminated instead
 * (boundary conditions). Linear in q (linear_coupling.c).
 *
 * Case file: {type: prescribed, at: NODES, components: [x, rx.y, ...],
 * value: number | [one per component], ramp: linear | constant | table}. */
#include <stddef.h>

#include "constraints/constraint.h"

enum { PRE_AT, PRE_COMPONENTS, PRE_VALUE, PRE_RAMP };
static const ancf_param prescribed_params[] = {
    {"at", ANCF_PARAM_NODES, 1},
    {"components", ANCF_PARAM_COMPONENTS, 1},
    {"value", ANCF_PARAM_NUMBERS, 1},
    {"ramp", ANCF_PARAM_RAMP, 0},
    {NULL, 0, 0}};

static int prescribed_build(ancf_constraint *c, const ancf_constraint_args *a,
                            int *bad_param, ancf_error *err) {
  const ancf_param_value *at = &a->values[PRE_AT];
  const ancf_param_value *comp = &a->values[PRE_COMPONENTS];
  const ancf_param_value *val = &a->values[PRE_VALUE];
  if (val->nnumbers != 1 && val->nnumbers != comp->ncomponents) {
    *bad_param = PRE_VALUE;
    return ancf_fail(err, ANCF_ERR_INPUT,
                     "value needs one number per component (%d), or one "
                     "number for all",
                     comp->ncomponents);
  }
  for (int n = 0; n < at->nnodes; n++)
    for (int k = 0; k < comp->ncomponents; k++)
      if (ancf_component_index(comp->components[k], at->nodes[n].ncoord) < 0) {
        int nc = at->nodes[n].ncoord;
        *bad_param = PRE_COMPONENTS;
        return ancf_fail(err, ANCF_ERR_INPUT,
                         "unknown component for a node with %d coordinates "
                         "(x, y, z, %s)",
                         nc,
                         nc == 12  ? "a.x ... c.z: a rigid body"
                         : nc > 6 ? "rx.x, rx.y, rx.z, ry.x, ry.y, ry.z"
                         : nc > 3 ? "rx.x, rx.y, rx.z"
                                  : "no gradients: a truss node");
      }
  ANCF_CALL(ancf_coupling_create(c, at->nnodes * comp->ncomponents, err));
  ancf_coupling *k = c->data;
  for (int n = 0; n < at->nnodes; n++)
    for (int j = 0; j < comp->ncomponents; j++) {
      int r = n * comp->ncomponents + j;
      int local = ancf_component_index(comp->components[j],
                                       at->nodes[n].ncoord);
      k->coord_a[r] = at->nodes[n].offset + local;
      k->target[r] = at->nodes[n].q0[local];
      k->amplitude[r] = val->numbers[val->nnumbers == 1 ? 0 : j];
    }
  if (ancf_ramp_copy(&k->motion, &a->values[PRE_RAMP].ramp) != ANCF_OK)
    return ancf_fail(err, ANCF_ERR_MEMORY, "out of memory");
  return ANCF_OK;
}

const ancf_constraint_type ancf_prescribed_motion = {
    .name = "prescribed",
    .linear = 1,
    .params = prescribed_params,
    .build = prescribed_build,
    .free_data = ancf_coupling_free,
    .residual = ancf_coupling_residual,
    .jacobian_nnz = ancf_coupling_jacobian_nnz,
    .jacobian_pattern = ancf_coupling_jacobian_pattern,
    .jacobian = ancf_coupling_jacobian,
    .time_derivatives = ancf_coupling_time_derivatives,
    .hessian_nnz = NULL,
    .hessian_pattern = NULL,
    .hessian = NULL};
