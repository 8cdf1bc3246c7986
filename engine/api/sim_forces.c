/* sim_forces.c - torques and point forces on named bodies for the stepping
 * interface (include/ancf/ancf.h: ancf_sim_add_torque,
 * ancf_sim_add_point_force).
 *
 * Each is a user force (ancf_sim_add_force, engine/core/loads/user.c)
 * whose callback is an adapter here: it asks the caller's callback for the
 * vector (a torque, a force) at (t, q, v) and turns it into the
 * generalized force and its node blocks of dQ/dq with the kernels of the
 * case-file loads torque and point_force (engine/core/loads/body_loads.c),
 * through a load sink that writes into the user force's Q and blocks. So
 * a torque from a program and one from a case file give the same Q.
 *
 * Choices
 *   - A callback per residual rather than a value set between steps: a
 *     controller's law is then evaluated at the state Newton iterates on
 *     (a PD law's position term is implicit, its velocity term uses the
 *     last converged v, as every user force does), not held over a step.
 *   - The derivative is that of the kernel at the returned vector; the
 *     vector's own dependence on q (a controller's gain) is left out, as
 *     ancf_user_force's coupling between nodes is.
 */
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "engine/api/sim_internal.h"
#include "engine/core/loads/body_loads.h"

/* One torque or point force: its callback and where it acts. */
typedef struct sim_vector_force {
  ancf_user_vector f;
  void *user;
  const ancf_scene *s;
  int node;          /* a torque's rigid node, else -1                    */
  ancf_point_ref P;  /* a point force's point                             */
  int body_frame;
  struct sim_vector_force *next;
} sim_vector_force;

/* The sink that writes into a user force's Q [ncoord] and node blocks. */
typedef struct vector_sink {
  const ancf_scene *s;
  double *Q;
  double *const *blocks;
} vector_sink;

static void sink_force(void *ctx, int node, int first, int n,
                       const double *Q) {
  vector_sink *V = ctx;
  double *dst = V->Q + V->s->node_offset[node] + first;
  for (int i = 0; i < n; i++)
    dst[i] += Q[i];
}

static void sink_stiffness(void *ctx, int node, int first, int n,
                           const double *dQ) {
  vector_sink *V = ctx;
  double *B = V->blocks[node];
  int nc = V->s->node_ncoord[node];
  if (!B)
    return;
  for (int j = 0; j < n; j++)
    for (int i = 0; i < n; i++)
      B[(first + j) * nc + first + i] += dQ[j * n + i];
}

/* The user force of one torque or point force (ancf_user_force). */
static int vector_adapter(void *user, double t, const double *q,
                          const double *v, double *Q, double *const *dQ_dq) {
  const sim_vector_force *F = user;
  double out[3] = {0.0, 0.0, 0.0};
  int rc = F->f(F->user, t, q, v, out);
  if (rc != 0)
    return rc;
  vector_sink V = {F->s, Q, dQ_dq};
  ancf_load_sink sink = {.ctx = &V,
                         .node_force = sink_force,
                         .node_stiffness = dQ_dq ? sink_stiffness : NULL};
  if (F->node >= 0)
    ancf_torque_apply(F->s, F->node, q, out, F->body_frame, &sink);
  else
    ancf_point_force_apply(F->s, &F->P, q, out, F->body_frame, &sink);
  return 0;
}

void ancf_sim_vector_forces_free(ancf_sim *sim) {
  while (sim->vector_forces) {
    sim_vector_force *next = sim->vector_forces->next;
    free(sim->vector_forces);
    sim->vector_forces = next;
  }
}

/* Records a failed call's message on sim; returns code. */
static int forces_fail(ancf_sim *sim, int code, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 3, 4)))
#endif
    ;
static int forces_fail(ancf_sim *sim, int code, const char *fmt, ...) {
  va_list ap;
  va_start(ap, fmt);
  vsnprintf(sim->err.message, sizeof sim->err.message, fmt, ap);
  va_end(ap);
  sim->err.code = code;
  return code;
}

/* The body named name (set up not begun, a callback given), or -1 with
 * the message recorded. */
static int find_body(ancf_sim *sim, const char *fn, const char *name,
                     ancf_user_vector f, enum ancf_frame frame) {
  const ancf_scene *s = sim->c->scene;
  if (sim->phase != SIM_LOADED)
    return forces_fail(sim, ANCF_ERR_INPUT,
                       "%s: the run is set up already (ancf_sim_init was "
                       "called): call it before ancf_sim_init",
                       fn), -1;
  if (!f || !name)
    return forces_fail(sim, ANCF_ERR_INPUT,
                       "%s: the %s is NULL: give a body's name and a "
                       "function that fills the vector",
                       fn, name ? "callback" : "body's name"), -1;
  if (frame != ANCF_FRAME_WORLD && frame != ANCF_FRAME_BODY)
    return forces_fail(sim, ANCF_ERR_INPUT,
                       "%s: frame %d is not ANCF_FRAME_WORLD (0) or "
                       "ANCF_FRAME_BODY (1)",
                       fn, (int)frame), -1;
  for (int b = 0; b < s->nbodies; b++)
    if (strcmp(s->bodies[b].name, name) == 0)
      return b;
  return forces_fail(sim, ANCF_ERR_INPUT,
                     "%s: the case has no body named '%s' (bodies[].name)",
                     fn, name), -1;
}

/* Adds F (copied) as a user force of sim. */
static int add_vector_force(ancf_sim *sim, const sim_vector_force *F) {
  sim_vector_force *G = malloc(sizeof *G);
  if (!G)
    return forces_fail(sim, ANCF_ERR_MEMORY, "out of memory");
  *G = *F;
  int rc = ancf_sim_add_force(sim, vector_adapter, G);
  if (rc != ANCF_OK) {
    free(G);
    return rc;
  }
  G->next = sim->vector_forces;
  sim->vector_forces = G;
  return ANCF_OK;
}

int ancf_sim_add_torque(ancf_sim *sim, const char *body,
                        enum ancf_frame frame, ancf_user_vector f,
                        void *user) {
  if (!sim)
    return ANCF_ERR_INPUT;
  int b = find_body(sim, "ancf_sim_add_torque", body, f, frame);
  if (b < 0)
    return sim->err.code;
  const ancf_scene *s = sim->c->scene;
  sim_vector_force F = {.f = f, .user = user, .s = s,
                        .node = ancf_rigid_body_node(s, b),
                        .body_frame = frame == ANCF_FRAME_BODY};
  if (F.node < 0)
    return forces_fail(sim, ANCF_ERR_INPUT,
                       "ancf_sim_add_torque: body '%s' is a %s, not a rigid "
                       "body: a gradient-deficient ANCF beam has no "
                       "torsional degree of freedom (no rotation about its "
                       "tangent); weld it to a rigid body and put the "
                       "torque there (a bending moment at a beam's end is "
                       "the case file's end_moment)",
                       body, s->bodies[b].type->name);
  return add_vector_force(sim, &F);
}

int ancf_sim_add_point_force(ancf_sim *sim, const char *body, int element,
                             const double xi[3], enum ancf_frame frame,
                             ancf_user_vector f, void *user) {
  if (!sim)
    return ANCF_ERR_INPUT;
  const char *fn = "ancf_sim_add_point_force";
  int b = find_body(sim, fn, body, f, frame);
  if (b < 0)
    return sim->err.code;
  const ancf_scene *s = sim->c->scene;
  const ancf_body *bd = &s->bodies[b];
  int rigid = (bd->type->kind & ANCF_ELEMENT_RIGID) != 0;
  if (!xi)
    return forces_fail(sim, ANCF_ERR_INPUT, "%s: xi is NULL: give the "
                       "point's coordinates", fn);
  if (rigid != (element < 0))
    return forces_fail(sim, ANCF_ERR_INPUT,
                       "%s: body '%s' is a %s: give %s", fn, body,
                       bd->type->name,
                       rigid ? "element = -1 and xi = its body-frame point"
                             : "element >= 0 (an element of the body) and "
                               "xi in [0, 1]");
  sim_vector_force F = {.f = f, .user = user, .s = s, .node = -1,
                        .body_frame = frame == ANCF_FRAME_BODY};
  if (ancf_body_point(s, b, rigid ? 0 : element, xi, &F.P) != ANCF_OK)
    return forces_fail(sim, ANCF_ERR_INPUT,
                       "%s: element %d, xi [%g, %g] is not a point of body "
                       "'%s' (%d elements, xi in [0, 1])",
                       fn, element, xi[0], xi[1], body, bd->nelements);
  if (F.body_frame && F.P.nframe != 3)
    return forces_fail(sim, ANCF_ERR_INPUT,
                       "%s: ANCF_FRAME_BODY needs a rigid body's point; "
                       "body '%s' is a %s, whose points carry no full frame "
                       "(give the force in ANCF_FRAME_WORLD)",
                       fn, body, bd->type->name);
  return add_vector_force(sim, &F);
}
