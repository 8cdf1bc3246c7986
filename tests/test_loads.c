/* test_loads.c - the torque load and the point force at a rigid body's
 * point (engine/core/loads/torque.c, point_force.c, body_loads.c):
 *   - virtual power: at an orthonormal frame R moving rigidly (origin
 *     velocity v, angular velocity w: e' = [v, w x a, w x b, w x c]) the
 *     generalized force must give Q . e' = tau . w for a torque and
 *     Q . e' = F . (v + w x R X) for a force at the body point X (the
 *     power of a torque and of a force, e.g. Goldstein, Classical
 *     Mechanics, 3rd ed., sec. 1.4), tau = T (dead) or R T (frame: body),
 *     F likewise; tolerance: round-off, 1e-12 relative;
 *   - dQ/dq against central differences of Q at random, not orthonormal
 *     frames (large rotations and stretches of a, b, c), dead and
 *     follower. Q is linear (dead) or quadratic (follower) in q, so the
 *     central difference has no truncation error: only round-off, about
 *     eps |Q| / h = 1e-10 relative for h = 1e-6; tolerance 1e-8.
 * The loads see a scene of one rigid node (12 coordinates r, a, b, c). */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "engine/core/load.h"
#include "engine/core/scene.h"
#include "test_util.h"

/* Q [12] and dQ [144] (column-major) of the one node, as the sink gets them */
typedef struct capture {
  double Q[12], dQ[144];
} capture;

static void cap_force(void *ctx, int node, int first, int n, const double *Q) {
  capture *c = ctx;
  (void)node;
  for (int i = 0; i < n; i++)
    c->Q[first + i] += Q[i];
}

static void cap_stiffness(void *ctx, int node, int first, int n,
                          const double *dQ) {
  capture *c = ctx;
  (void)node;
  for (int j = 0; j < n; j++)
    for (int i = 0; i < n; i++)
      c->dQ[(first + j) * 12 + first + i] += dQ[j * n + i];
}

static int node_ncoord[1] = {12}, node_offset[1] = {0}, node_body[1] = {0};
static int coord_node[12] = {0};

static void one_node_scene(ancf_scene *s) {
  memset(s, 0, sizeof *s);
  s->nnodes = 1;
  s->node_ncoord = node_ncoord;
  s->node_offset = node_offset;
  s->node_body = node_body;
  s->coord_node = coord_node;
  s->ncoord = 12;
}

static void evaluate(const ancf_load *ld, const ancf_scene *s,
                     const double *q, int jacobian, capture *c) {
  memset(c, 0, sizeof *c);
  ancf_load_sink sink = {.ctx = c,
                         .node_force = cap_force,
                         .node_stiffness = jacobian ? cap_stiffness : NULL};
  ancf_error err;
  if (ld->type->apply(ld, s, q, 1.0, 0.0, &sink, &err) != ANCF_OK)
    printf("  apply failed: %s\n", err.message);
}

/* max |dQ - FD(Q)| / max |dQ| at q */
static double fd_error(const ancf_load *ld, const ancf_scene *s,
                       const double *q) {
  capture c, plus, minus;
  evaluate(ld, s, q, 1, &c);
  double qq[12], err = 0.0, scale = 0.0, h = 1e-6;
  for (int j = 0; j < 12; j++) {
    memcpy(qq, q, sizeof qq);
    qq[j] += h;
    evaluate(ld, s, qq, 0, &plus);
    qq[j] -= 2.0 * h;
    evaluate(ld, s, qq, 0, &minus);
    for (int i = 0; i < 12; i++) {
      double fd = (plus.Q[i] - minus.Q[i]) / (2.0 * h);
      err = fmax(err, fabs(fd - c.dQ[j * 12 + i]));
      scale = fmax(scale, fabs(c.dQ[j * 12 + i]));
    }
  }
  return err / (scale > 0.0 ? scale : 1.0);
}

static void cross3(const double *u, const double *v, double *w) {
  w[0] = u[1] * v[2] - u[2] * v[1];
  w[1] = u[2] * v[0] - u[0] * v[2];
  w[2] = u[0] * v[1] - u[1] * v[0];
}

/* q = [r, columns of R] for the row-major rotation R; e' of (v, w) */
static void rigid_state(prng *g, double q[12], double qd[12], double w[3]) {
  double axis[3] = {prng_uniform(g), prng_uniform(g), prng_uniform(g) + 0.1};
  double R[9];
  rotation(axis, 3.0 * prng_uniform(g), R);
  for (int k = 0; k < 3; k++) {
    q[k] = prng_uniform(g);
    qd[k] = prng_uniform(g);
    w[k] = prng_uniform(g);
  }
  for (int i = 0; i < 3; i++)
    for (int k = 0; k < 3; k++)
      q[3 + 3 * i + k] = R[3 * k + i];
  for (int i = 0; i < 3; i++)
    cross3(w, q + 3 + 3 * i, qd + 3 + 3 * i);
}

/* tau (or F) in the world: T, or sum_j T_j a_j in the body's frame */
static void world_vector(const double *q, const double T[3], int body_frame,
                         double out[3]) {
  for (int c = 0; c < 3; c++)
    out[c] = body_frame ? T[0] * q[3 + c] + T[1] * q[6 + c] + T[2] * q[9 + c]
                        : T[c];
}

static void check_torque(int *failures, prng *g, int body_frame) {
  ancf_scene s;
  one_node_scene(&s);
  ancf_load ld = {.type = ancf_load_type_find("torque"), .node = 0,
                  .body_frame = body_frame};
  double q[12], qd[12], w[3], power = 0.0, fd = 0.0, rel = 0.0;
  for (int trial = 0; trial < 20; trial++) {
    for (int k = 0; k < 3; k++)
      ld.value[k] = 10.0 * prng_uniform(g);
    rigid_state(g, q, qd, w);
    capture c;
    evaluate(&ld, &s, q, 0, &c);
    double tau[3], P = 0.0;
    world_vector(q, ld.value, body_frame, tau);
    for (int i = 0; i < 12; i++)
      P += c.Q[i] * qd[i];
    double exact = tau[0] * w[0] + tau[1] * w[1] + tau[2] * w[2];
    rel = fmax(rel, fabs(P - exact) / (norm(tau, 3) * norm(w, 3)));
    for (int i = 3; i < 12; i++) /* a frame far from orthonormal */
      q[i] += 0.5 * prng_uniform(g);
    fd = fmax(fd, fd_error(&ld, &s, q));
  }
  power = rel;
  char what[96];
  snprintf(what, sizeof what, "torque (%s): Q . e' = tau . w",
           body_frame ? "frame: body" : "frame: world");
  check(failures, what, power, 1e-12);
  snprintf(what, sizeof what, "torque (%s): dQ/dq against central FD",
           body_frame ? "frame: body" : "frame: world");
  check(failures, what, fd, 1e-8);
}

static void check_point_force(int *failures, prng *g, int body_frame) {
  ancf_scene s;
  one_node_scene(&s);
  ancf_load ld = {.type = ancf_load_type_find("point_force"), .node = -1,
                  .body_frame = body_frame};
  double q[12], qd[12], w[3], rel = 0.0, fd = 0.0;
  for (int trial = 0; trial < 20; trial++) {
    double X[3] = {prng_uniform(g), prng_uniform(g), prng_uniform(g)};
    ld.point = (ancf_point_ref){.nblocks = 4, .block = {0, 3, 6, 9},
                                .weight = {1.0, X[0], X[1], X[2]},
                                .node = -1, .frame = 3, .nframe = 3};
    for (int k = 0; k < 3; k++)
      ld.value[k] = 10.0 * prng_uniform(g);
    rigid_state(g, q, qd, w);
    capture c;
    evaluate(&ld, &s, q, 0, &c);
    double F[3], RX[3], vP[3], P = 0.0;
    world_vector(q, ld.value, body_frame, F);
    for (int k = 0; k < 3; k++)
      RX[k] = X[0] * q[3 + k] + X[1] * q[6 + k] + X[2] * q[9 + k];
    cross3(w, RX, vP);
    for (int k = 0; k < 3; k++)
      vP[k] += qd[k];
    for (int i = 0; i < 12; i++)
      P += c.Q[i] * qd[i];
    double exact = F[0] * vP[0] + F[1] * vP[1] + F[2] * vP[2];
    rel = fmax(rel, fabs(P - exact) / (norm(F, 3) * norm(vP, 3)));
    for (int i = 3; i < 12; i++)
      q[i] += 0.5 * prng_uniform(g);
    if (body_frame)
      fd = fmax(fd, fd_error(&ld, &s, q));
  }
  char what[96];
  snprintf(what, sizeof what, "point force (%s): Q . e' = F . v_P",
           body_frame ? "follow: body" : "dead");
  check(failures, what, rel, 1e-12);
  if (body_frame)
    check(failures, "point force (follow: body): dQ/dq against central FD",
          fd, 1e-8);
}

int main(void) {
  int failures = 0;
  prng g = {20240611u};
  check_true(&failures, "the registry lists torque and point_force",
             ancf_load_type_find("torque") &&
                 ancf_load_type_find("point_force"));
  if (failures)
    return 1;
  check_torque(&failures, &g, 0);
  check_torque(&failures, &g, 1);
  check_point_force(&failures, &g, 0);
  check_point_force(&failures, &g, 1);
  printf("%s: %d failure(s)\n", failures ? "FAIL" : "ok", failures);
  return failures ? 1 : 0;
}
