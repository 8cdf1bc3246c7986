/* point_force.c - a dead force on the position coordinates of each
 * selected node, Q_r = f(t) F (the gradients take none).
 *
 * Case file: {type: point_force, at: NODES, value: [Fx, Fy, Fz], ramp}. */
#include <math.h>
#include <stddef.h>

#include "engine/core/load.h"
#include "engine/core/scene.h"

extern const ancf_load_type ancf_point_force_load; /* below */

enum { PF_AT, PF_VALUE, PF_RAMP };
static const ancf_param point_params[] = {{"at", ANCF_PARAM_NODES, 1},
                                          {"value", ANCF_PARAM_VECTOR, 1},
                                          {"ramp", ANCF_PARAM_RAMP, 0},
                                          {NULL, 0, 0}};

static int point_build(const ancf_scene *s, const ancf_param_value *v,
                       int (*emit)(void *, const ancf_load *), void *ctx,
                       int *bad_param, ancf_error *err) {
  (void)bad_param;
  (void)err;
  for (int k = 0; k < v[PF_AT].nnodes; k++) {
    ancf_load ld = {&ancf_point_force_load, v[PF_AT].nodes[k].node, -1, -1,
                    -1, {0, 0, 0}, {0, 0, 0}, v[PF_RAMP].ramp, NULL};
    ld.body = s->node_body[ld.node];
    for (int i = 0; i < 3; i++)
      ld.value[i] = v[PF_VALUE].numbers[i];
    ANCF_CALL(emit(ctx, &ld));
  }
  return ANCF_OK;
}

static int point_apply(const ancf_load *ld, const ancf_scene *s,
                       const double *q, double factor, double t,
                       ancf_load_sink *sink, ancf_error *err) {
  (void)s;
  (void)q;
  (void)t;
  (void)err;
  double Q[3] = {factor * ld->value[0], factor * ld->value[1],
                 factor * ld->value[2]};
  sink->node_force(sink->ctx, ld->node, 0, 3, Q);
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

static int point_follower(const ancf_load *ld) {
  (void)ld;
  return 0;
}

const ancf_load_type ancf_point_force_load = {
    "point_force", point_params, point_build, NULL,
    point_apply,   point_size,   point_follower};
