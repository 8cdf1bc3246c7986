/* end_moment.c - a moment M on a beam node, acting on its gradient: the
 * tangent turns by dtheta = (r_x x dr_x)/|r_x|^2, so its virtual work
 * M . dtheta gives Q_rx = (M x r_x)/|r_x|^2, a follower load with
 *   dQ/dr_x = [M]x / |r_x|^2 - 2 Q r_x^T / |r_x|^2
 * ([M]x the cross-product matrix, M x a = [M]x a).
 *
 * Case file: {type: end_moment, at: NODES (beam nodes), value: [Mx, My,
 * Mz], ramp}. */
#include <math.h>
#include <stddef.h>

#include "engine/core/load.h"
#include "engine/core/scene.h"

extern const ancf_load_type ancf_end_moment_load; /* below */

enum { EM_AT, EM_VALUE, EM_RAMP };
static const ancf_param moment_params[] = {{"at", ANCF_PARAM_NODES, 1},
                                           {"value", ANCF_PARAM_VECTOR, 1},
                                           {"ramp", ANCF_PARAM_RAMP, 0},
                                           {NULL, 0, 0}};

static int moment_build(const ancf_scene *s, const ancf_param_value *v,
                        int (*emit)(void *, const ancf_load *), void *ctx,
                        int *bad_param, ancf_error *err) {
  for (int k = 0; k < v[EM_AT].nnodes; k++) {
    const ancf_node_ref *n = &v[EM_AT].nodes[k];
    if (n->ncoord != 6) {
      *bad_param = EM_AT;
      return ancf_fail(err, ANCF_ERR_INPUT,
                       "end_moment acts on beam nodes only");
    }
    ancf_load ld = {.type = &ancf_end_moment_load,
                    .node = n->node,
                    .body = s->node_body[n->node],
                    .element = -1,
                    .edge = -1,
                    .ramp = v[EM_RAMP].ramp};
    for (int i = 0; i < 3; i++)
      ld.value[i] = v[EM_VALUE].numbers[i];
    ANCF_CALL(emit(ctx, &ld));
  }
  return ANCF_OK;
}

static int moment_apply(const ancf_load *ld, const ancf_scene *s,
                        const double *q, double factor, double t,
                        ancf_load_sink *sink, ancf_error *err) {
  const double *r = q + s->node_offset[ld->node] + 3;
  double M[3] = {factor * ld->value[0], factor * ld->value[1],
                 factor * ld->value[2]};
  double rr = r[0] * r[0] + r[1] * r[1] + r[2] * r[2];
  if (!(rr > 0.0))
    return ancf_fail(err, ANCF_ERR_SOLVE,
                     "at t = %.6g: an end moment acts on node %d whose "
                     "gradient vanished",
                     t, ld->node);
  double Q[3] = {(M[1] * r[2] - M[2] * r[1]) / rr,
                 (M[2] * r[0] - M[0] * r[2]) / rr,
                 (M[0] * r[1] - M[1] * r[0]) / rr};
  sink->node_force(sink->ctx, ld->node, 3, 3, Q);
  if (sink->node_stiffness) {
    double X[9] = {0, M[2], -M[1], -M[2], 0, M[0], M[1], -M[0], 0};
    double dQ[9];
    for (int j = 0; j < 3; j++)
      for (int i = 0; i < 3; i++)
        dQ[j * 3 + i] = X[j * 3 + i] / rr - 2.0 * Q[i] * r[j] / rr;
    sink->node_stiffness(sink->ctx, ld->node, 3, 3, dQ);
  }
  return ANCF_OK;
}

static double moment_size(const ancf_load *ld, const ancf_scene *s,
                          double factor, double L_ref, const double *Q1) {
  (void)s;
  (void)Q1;
  return factor *
         sqrt(ld->value[0] * ld->value[0] + ld->value[1] * ld->value[1] +
              ld->value[2] * ld->value[2]) /
         L_ref;
}

/* dQ/dr_x holds the skew matrix [M]x / |r_x|^2: not symmetric */
static int moment_follower(const ancf_load *ld) {
  (void)ld;
  return 1;
}

const ancf_load_type ancf_end_moment_load = {
    .name = "end_moment",
    .params = moment_params,
    .build = moment_build,
    .constant_force = NULL,
    .apply = moment_apply,
    .size = moment_size,
    .follower = moment_follower};
