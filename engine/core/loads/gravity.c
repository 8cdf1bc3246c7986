/* gravity.c - the weight of the bodies (all, or one): a body force rho g
 * per unit reference volume, Q = f(t) Int rho S^T g dV0 over each element
 * (the element's gravity op). It does not depend on the state, so the
 * assembly integrates it once (constant_force) and keeps the vector; its
 * potential -f(t) Q . u is the energy.gravity monitor of dynamic runs.
 *
 * Case file: {type: gravity, value: [gx, gy, gz], body: NAME (default:
 * every body), ramp}. Every body it acts on needs a density rho. */
#include <math.h>
#include <stddef.h>

#include "engine/core/load.h"
#include "engine/core/scene.h"

extern const ancf_load_type ancf_gravity_load; /* below */

enum { GR_VALUE, GR_BODY, GR_RAMP };
static const ancf_param gravity_params[] = {{"value", ANCF_PARAM_VECTOR, 1},
                                            {"body", ANCF_PARAM_BODY, 0},
                                            {"ramp", ANCF_PARAM_RAMP, 0},
                                            {NULL, 0, 0}};

static int gravity_build(const ancf_scene *s, const ancf_param_value *v,
                         int (*emit)(void *, const ancf_load *), void *ctx,
                         int *bad_param, ancf_error *err) {
  int body = v[GR_BODY].body;
  for (int k = 0; k < s->nbodies; k++)
    if ((body < 0 || body == k) && !s->bodies[k].has_mass) {
      *bad_param = -1;
      return ancf_fail(err, ANCF_ERR_INPUT,
                       "gravity acts on body '%s' whose material has no "
                       "density rho",
                       s->bodies[k].name);
    }
  ancf_load ld = {.type = &ancf_gravity_load,
                  .node = -1,
                  .body = body,
                  .element = -1,
                  .edge = -1,
                  .ramp = v[GR_RAMP].ramp};
  for (int i = 0; i < 3; i++)
    ld.value[i] = v[GR_VALUE].numbers[i];
  return emit(ctx, &ld);
}

static int gravity_constant(const ancf_load *ld, const ancf_scene *s,
                            ancf_load_sink *sink, ancf_error *err) {
  (void)err;
  for (int k = 0; k < s->nelements; k++) {
    if (ld->body >= 0 && (k < s->bodies[ld->body].first_element ||
                          k >= s->bodies[ld->body].first_element +
                                   s->bodies[ld->body].nelements))
      continue;
    s->element_type[k]->gravity(ancf_scene_element_data(s, k), ld->value,
                                sink->Q);
    sink->element_force(sink->ctx, k, sink->Q);
  }
  return ANCF_OK;
}

/* the weight: |Q1| summed over the free position coordinates */
static double gravity_size(const ancf_load *ld, const ancf_scene *s,
                           double factor, double L_ref, const double *Q1) {
  (void)ld;
  (void)L_ref;
  double W = 0.0;
  for (int d = 0; d < s->ndof; d++)
    if (ancf_scene_is_position(s, s->coord_of_dof[d]))
      W += factor * fabs(Q1[d]);
  return W;
}

static int gravity_follower(const ancf_load *ld) {
  (void)ld;
  return 0;
}

const ancf_load_type ancf_gravity_load = {
    .name = "gravity",
    .params = gravity_params,
    .build = gravity_build,
    .constant_force = gravity_constant,
    .apply = NULL,
    .size = gravity_size,
    .follower = gravity_follower};
