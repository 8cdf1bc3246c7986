/* point_force.c - a force at selected nodes or at a material point.
 *
 *   at: NODES     a dead force on each node's position coordinates,
 *                 Q_r = f(t) F (the gradients take none);
 *   point: POINT  a force at one material point (a node, a rigid body's
 *                 {body, local}, a point inside a beam or shell element
 *                 {body, element, xi} or {body, nearest}), Q_j = w_j f(t) F
 *                 on the point's 3-blocks (body_loads.c, Eq. (5)); with
 *                 follow: body, F is given in the rigid body's frame and
 *                 turns with it, F_world = sum_k F_k a_k (Eq. (6)).
 *
 * Case file: {type: point_force, at: NODES | point: POINT, value: [Fx, Fy,
 * Fz], follow: world | body (default world; body needs a rigid body's
 * point), ramp}.
 *
 * Known limits: follow: body is refused for a point of a beam or a shell:
 * a beam's r_x is one direction with no rotation about it, and a shell's
 * r_x, r_y at a point are neither unit nor orthogonal once it strains, so
 * neither carries a frame a force could follow without a definition of
 * its own (a shell normal is nonlinear in the coordinates).
 */
#include <math.h>
#include <stddef.h>

#include "engine/core/loads/body_loads.h"

extern const ancf_load_type ancf_point_force_load; /* below */

enum { PF_AT, PF_POINT, PF_VALUE, PF_FOLLOW, PF_RAMP };
static const ancf_param point_params[] = {{"at", ANCF_PARAM_NODES, 0},
                                          {"point", ANCF_PARAM_POINT, 0},
                                          {"value", ANCF_PARAM_VECTOR, 1},
                                          {"follow", ANCF_PARAM_FRAME, 0},
                                          {"ramp", ANCF_PARAM_RAMP, 0},
                                          {NULL, 0, 0}};

/* The one load of point: P (its checks first). */
static int point_build_material(const ancf_scene *s,
                                const ancf_param_value *v,
                                ancf_load *ld, int *bad_param,
                                ancf_error *err) {
  const ancf_point_ref *P = &v[PF_POINT].point;
  if (v[PF_FOLLOW].flag && P->nframe != 3) {
    *bad_param = PF_FOLLOW;
    return ancf_fail(err, ANCF_ERR_INPUT,
                     "follow: body needs a point of a rigid body; body '%s' "
                     "is a %s, whose points carry no full frame (a beam's "
                     "tangent has no rotation about it, a shell's "
                     "gradients are not orthonormal): give the force in "
                     "the world (follow: world)",
                     s->bodies[P->body].name, s->bodies[P->body].type->name);
  }
  ld->point = *P;
  ld->body = P->body;
  ld->body_frame = v[PF_FOLLOW].flag;
  return ANCF_OK;
}

static int point_build(const ancf_scene *s, const ancf_param_value *v,
                       int (*emit)(void *, const ancf_load *), void *ctx,
                       int *bad_param, ancf_error *err) {
  if (v[PF_AT].present == v[PF_POINT].present) {
    *bad_param = v[PF_POINT].present ? PF_POINT : -1;
    return ancf_fail(err, ANCF_ERR_INPUT,
                     "a point_force needs exactly one of at: (nodes) and "
                     "point: (one material point), got %s",
                     v[PF_AT].present ? "both" : "neither");
  }
  ancf_load ld = {.type = &ancf_point_force_load,
                  .node = -1,
                  .body = -1,
                  .element = -1,
                  .edge = -1,
                  .ramp = v[PF_RAMP].ramp};
  for (int i = 0; i < 3; i++)
    ld.value[i] = v[PF_VALUE].numbers[i];
  if (v[PF_POINT].present) {
    ANCF_CALL(point_build_material(s, v, &ld, bad_param, err));
    return emit(ctx, &ld);
  }
  if (v[PF_FOLLOW].flag) {
    *bad_param = PF_FOLLOW;
    return ancf_fail(err, ANCF_ERR_INPUT,
                     "follow: body is for a force at a rigid body's point: "
                     "give it as point: {body: B, local: [X, Y, Z]} instead "
                     "of at:");
  }
  for (int k = 0; k < v[PF_AT].nnodes; k++) {
    ld.node = v[PF_AT].nodes[k].node;
    ld.body = s->node_body[ld.node];
    ANCF_CALL(emit(ctx, &ld));
  }
  return ANCF_OK;
}

static int point_apply(const ancf_load *ld, const ancf_scene *s,
                       const double *q, double factor, double t,
                       ancf_load_sink *sink, ancf_error *err) {
  (void)t;
  (void)err;
  double F[3] = {factor * ld->value[0], factor * ld->value[1],
                 factor * ld->value[2]};
  if (ld->point.nblocks > 0)
    ancf_point_force_apply(s, &ld->point, q, F, ld->body_frame, sink);
  else
    sink->node_force(sink->ctx, ld->node, 0, 3, F);
  return ANCF_OK;
}

static double point_size(const ancf_load *ld, const ancf_scene *s,
                         double factor, double L_ref, const double *Q1) {
  (void)s;
  (void)L_ref;
  (void)Q1;
  return factor * sqrt(ld->value[0] * ld->value[0] +
                       ld->value[1] * ld->value[1] +
                       ld->value[2] * ld->value[2]);
}

/* a force following the body: Eq. (6) is not symmetric */
static int point_follower(const ancf_load *ld) { return ld->body_frame; }

const ancf_load_type ancf_point_force_load = {.name = "point_force",
                                              .params = point_params,
                                              .build = point_build,
                                              .constant_force = NULL,
                                              .apply = point_apply,
                                              .size = point_size,
                                              .follower = point_follower};
