/* torque.c - a torque on a rigid body: Q_{a_i} = 1/2 tau x a_i on its
 * frame a, b, c (body_loads.c, Eqs. (1)-(4)), with tau = f(t) T in the
 * world (a dead torque) or tau = f(t) sum_j T_j a_j (frame: body, a
 * follower torque about body-fixed axes).
 *
 * Case file: {type: torque, body: B (a rigid body), value: [Tx, Ty, Tz],
 * frame: world | body (default world), ramp}.
 *
 * Choices
 *   - Rigid bodies only. A gradient-deficient beam node (r, r_x) has no
 *     rotation about its tangent, so a torque has no work-conjugate there;
 *     its bending part is end_moment's (Q_rx = M x r_x / |r_x|^2), which
 *     the message points to. A shell node's r_x, r_y are not an
 *     orthonormal frame, so Eq. (1) does not hold there.
 *   - follower: 1 for both forms: the dead torque's tangent (Eq. (3)) is
 *     skew, not symmetric, as the follower's is.
 *   - size: |T| / L_ref, as end_moment's.
 */
#include <math.h>
#include <stddef.h>

#include "engine/core/loads/body_loads.h"

extern const ancf_load_type ancf_torque_load; /* below */

enum { TQ_BODY, TQ_VALUE, TQ_FRAME, TQ_RAMP };
static const ancf_param torque_params[] = {{"body", ANCF_PARAM_BODY, 1},
                                           {"value", ANCF_PARAM_VECTOR, 1},
                                           {"frame", ANCF_PARAM_FRAME, 0},
                                           {"ramp", ANCF_PARAM_RAMP, 0},
                                           {NULL, 0, 0}};

static int torque_build(const ancf_scene *s, const ancf_param_value *v,
                        int (*emit)(void *, const ancf_load *), void *ctx,
                        int *bad_param, ancf_error *err) {
  int b = v[TQ_BODY].body, node = ancf_rigid_body_node(s, b);
  if (node < 0) {
    *bad_param = TQ_BODY;
    return ancf_fail(err, ANCF_ERR_INPUT,
                     "a torque acts on a rigid body; body '%s' is a %s: a "
                     "gradient-deficient ANCF beam has no torsional degree "
                     "of freedom (no rotation about its tangent), so a "
                     "torque has nothing to act on; for a bending moment at "
                     "a beam's end use end_moment, or weld the beam to a "
                     "rigid body and put the torque on that body",
                     s->bodies[b].name, s->bodies[b].type->name);
  }
  ancf_load ld = {.type = &ancf_torque_load,
                  .node = node,
                  .body = b,
                  .element = -1,
                  .edge = -1,
                  .ramp = v[TQ_RAMP].ramp,
                  .body_frame = v[TQ_FRAME].flag};
  for (int i = 0; i < 3; i++)
    ld.value[i] = v[TQ_VALUE].numbers[i];
  return emit(ctx, &ld);
}

static int torque_apply(const ancf_load *ld, const ancf_scene *s,
                        const double *q, double factor, double t,
                        ancf_load_sink *sink, ancf_error *err) {
  (void)t;
  (void)err;
  double T[3] = {factor * ld->value[0], factor * ld->value[1],
                 factor * ld->value[2]};
  ancf_torque_apply(s, ld->node, q, T, ld->body_frame, sink);
  return ANCF_OK;
}

static double torque_size(const ancf_load *ld, const ancf_scene *s,
                          double factor, double L_ref, const double *Q1) {
  (void)s;
  (void)Q1;
  return factor *
         sqrt(ld->value[0] * ld->value[0] + ld->value[1] * ld->value[1] +
              ld->value[2] * ld->value[2]) /
         L_ref;
}

/* Eqs. (3) and (4): skew parts, the tangent is unsymmetric */
static int torque_follower(const ancf_load *ld) {
  (void)ld;
  return 1;
}

const ancf_load_type ancf_torque_load = {.name = "torque",
                                         .params = torque_params,
                                         .build = torque_build,
                                         .constant_force = NULL,
                                         .apply = torque_apply,
                                         .size = torque_size,
                                         .follower = torque_follower};
