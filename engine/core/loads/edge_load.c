/* edge_load.c - loads per unit reference length along a grid edge of a
 * shell body, one load per element edge, through the element's edge_load
 * op (elements/element.h): edge_force, a dead force f_l (Q does not depend
 * on the state), and edge_moment, a moment m_l that turns the direction
 * across the edge (a follower load, with the load stiffness dQ/de). The
 * moment's virtual work is exact only where the cross gradient is normal to
 * the edge, so edge_moment is refused on skewed elements.
 *
 * Case file: {type: edge_force | edge_moment, at: {body: B, edge: i0 | i1 |
 * j0 | j1}, value: [x, y, z] (per unit length), ramp}. */
#include <math.h>
#include <stddef.h>
#include <string.h>

#include "engine/core/load.h"
#include "engine/core/scene.h"

extern const ancf_load_type ancf_edge_force_load; /* below */
extern const ancf_load_type ancf_edge_moment_load; /* below */

enum { EL_AT, EL_VALUE, EL_RAMP };
static const ancf_param edge_params[] = {{"at", ANCF_PARAM_SHELL_EDGE, 1},
                                         {"value", ANCF_PARAM_VECTOR, 1},
                                         {"ramp", ANCF_PARAM_RAMP, 0},
                                         {NULL, 0, 0}};

/* 1 if the gradients of element k's nodes are orthogonal (r_x . r_y = 0) */
static int edge_square(const ancf_scene *s, int k) {
  for (int a = s->element_node_start[k]; a < s->element_node_start[k + 1];
       a++) {
    const double *g = s->q_ref + s->node_offset[s->element_nodes[a]];
    double c = g[3] * g[6] + g[4] * g[7] + g[5] * g[8];
    double n1 = sqrt(g[3] * g[3] + g[4] * g[4] + g[5] * g[5]);
    double n2 = sqrt(g[6] * g[6] + g[7] * g[7] + g[8] * g[8]);
    if (fabs(c) > 1e-8 * n1 * n2)
      return 0;
  }
  return 1;
}

static int edge_build(const ancf_load_type *T, int is_moment,
                      const ancf_scene *s, const ancf_param_value *v,
                      int (*emit)(void *, const ancf_load *), void *ctx,
                      int *bad_param, ancf_error *err) {
  const ancf_body *bd = &s->bodies[v[EL_AT].body];
  *bad_param = EL_AT;
  if (bd->ny == 0 || !bd->type->edge_load)
    return ancf_fail(err, ANCF_ERR_INPUT,
                     "body '%s' has no edges (edge loads act on shells)",
                     bd->name);
  /* grid edge i0, i1, j0, j1 -> the element's local edge (element.h) and
   * the elements along it */
  static const int local_of[4] = {3, 1, 0, 2};
  int local = local_of[v[EL_AT].edge], nx = bd->nx, ny = bd->ny;
  int count = local == 1 || local == 3 ? ny : nx;
  for (int k = 0; k < count; k++) {
    int i = local == 1 ? nx - 1 : local == 3 ? 0 : k;
    int j = local == 2 ? ny - 1 : local == 0 ? 0 : k;
    ancf_load ld = {.type = T,
                    .node = -1,
                    .body = v[EL_AT].body,
                    .element = bd->first_element + j * nx + i,
                    .edge = local,
                    .ramp = v[EL_RAMP].ramp};
    memcpy(is_moment ? ld.moment : ld.value, v[EL_VALUE].numbers,
           3 * sizeof(double));
    if (is_moment && !edge_square(s, ld.element))
      return ancf_fail(err, ANCF_ERR_INPUT,
                       "edge_moment needs elements whose edges meet at right "
                       "angles along the loaded edge (body '%s' is skewed "
                       "there): not supported yet",
                       bd->name);
    ANCF_CALL(emit(ctx, &ld));
  }
  return ANCF_OK;
}

static int edge_force_build(const ancf_scene *s, const ancf_param_value *v,
                            int (*emit)(void *, const ancf_load *), void *ctx,
                            int *bad_param, ancf_error *err) {
  return edge_build(&ancf_edge_force_load, 0, s, v, emit, ctx, bad_param, err);
}

static int edge_moment_build(const ancf_scene *s, const ancf_param_value *v,
                             int (*emit)(void *, const ancf_load *),
                             void *ctx, int *bad_param, ancf_error *err) {
  return edge_build(&ancf_edge_moment_load, 1, s, v, emit, ctx, bad_param,
                    err);
}

static int edge_apply(const ancf_load *ld, const ancf_scene *s,
                      const double *q, double factor, double t,
                      ancf_load_sink *sink, ancf_error *err) {
  int k = ld->element;
  const ancf_element_type *T = s->element_type[k];
  double f[3] = {factor * ld->value[0], factor * ld->value[1],
                 factor * ld->value[2]};
  double mo[3] = {factor * ld->moment[0], factor * ld->moment[1],
                  factor * ld->moment[2]};
  int has_moment = mo[0] != 0.0 || mo[1] != 0.0 || mo[2] != 0.0;
  int stiffness = sink->element_stiffness && has_moment;
  ancf_scene_gather(s, k, q, sink->e);
  if (T->edge_load(ancf_scene_element_data(s, k), sink->e, ld->edge, f, mo,
                   sink->Q, stiffness ? sink->dQ : NULL) != 0)
    return ancf_fail(err, ANCF_ERR_SOLVE,
                     "at t = %.6g: an edge load on element %d met a "
                     "degenerate state (zero cross-edge gradient or a value "
                     "that is not finite)",
                     t, k);
  sink->element_force(sink->ctx, k, sink->Q);
  if (stiffness)
    sink->element_stiffness(sink->ctx, k, sink->dQ);
  return ANCF_OK;
}

/* per unit length on one element edge (length ~ L_ref) */
static double edge_size(const ancf_load *ld, const ancf_scene *s,
                        double factor, double L_ref, const double *Q1) {
  (void)s;
  (void)Q1;
  double v = factor * sqrt(ld->value[0] * ld->value[0] +
                           ld->value[1] * ld->value[1] +
                           ld->value[2] * ld->value[2]);
  double mo = factor * sqrt(ld->moment[0] * ld->moment[0] +
                            ld->moment[1] * ld->moment[1] +
                            ld->moment[2] * ld->moment[2]);
  return v * L_ref + mo;
}

static int edge_follower(const ancf_load *ld) {
  return ld->moment[0] != 0.0 || ld->moment[1] != 0.0 || ld->moment[2] != 0.0;
}

const ancf_load_type ancf_edge_force_load = {
    .name = "edge_force",
    .params = edge_params,
    .build = edge_force_build,
    .constant_force = NULL,
    .apply = edge_apply,
    .size = edge_size,
    .follower = edge_follower};

const ancf_load_type ancf_edge_moment_load = {
    .name = "edge_moment",
    .params = edge_params,
    .build = edge_moment_build,
    .constant_force = NULL,
    .apply = edge_apply,
    .size = edge_size,
    .follower = edge_follower};
