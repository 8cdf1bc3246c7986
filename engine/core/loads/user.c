/* user.c - a force computed by the program that drives a run through the
 * stepping interface (include/ancf/ancf.h, ancf_sim_add_force): at every
 * residual the callback gets t, the full coordinates q and velocities v
 * and returns Q [ncoord] and, when the sink wants a Jacobian, dQ/dq as one
 * count x count column-major block per node; the blocks go through the
 * sink's node_stiffness, so the coupling between nodes is not part of the
 * iteration matrix (the residual stays exact; Newton may take more
 * iterations).
 *
 * Choices:
 *   - Factor: the load's ramp is constant, so Q is the callback's (the
 *     callback sees t, the time or load factor, and scales by it itself).
 *     Where a run scales every load (the static solve of initial_state,
 *     engine/api/run.c, ramps them 0 -> f(0)), Q is scaled the same way.
 *   - v: the velocities of the last converged step (the solvers give the
 *     assembly positions only); the stepping interface points v at them
 *     (ancf_user_forces_velocity); in statics v = 0.
 *   - size: the norm of Q over the free position coordinates, measured
 *     once at the run's start (ancf_user_load_measure) and kept in
 *     value[0]: the same figure a point_force of that Q gives.
 *   - follower: 1, the user's dQ/dq may be unsymmetric.
 *
 * Known limits: not a case-file load (it is not in the registry, so the
 * loader reports `type: user` as an unknown load type at its position); a
 * velocity-dependent force is explicit in v (lagged by one step).
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "engine/core/loads/user.h"

extern const ancf_load_type ancf_user_load; /* below */

/* One added force; ld->user points here. */
typedef struct user_entry {
  ancf_user_force_fn f;
  void *user;
  int index; /* its order of addition, for messages */
  ancf_user_forces *all;
} user_entry;

/* The forces of one scene and the scratch they share (the callbacks run
 * one after the other on the solver's thread). */
struct ancf_user_forces {
  const ancf_scene *s;
  int n, used;
  user_entry *entries;   /* [n]                                          */
  double *Q;             /* [ncoord]                                     */
  double *dQ;            /* the node blocks, sum of count^2              */
  double **blocks;       /* [nnodes] into dQ                             */
  size_t dQ_size;
  const double *v;       /* [ncoord] velocities the callbacks see        */
  double *zero;          /* [ncoord] v in statics                        */
  /* the first failure of a callback: the run is to stop */
  int failed, failed_index, failed_code;
  double failed_t;
  char failed_what[512]; /* what it did (user_result_wrong), and t */
};

void ancf_user_forces_free(ancf_user_forces *F) {
  if (!F)
    return;
  free(F->entries);
  free(F->Q);
  free(F->dQ);
  free(F->blocks);
  free(F->zero);
  free(F);
}

/* Scratch for n forces on scene s (its node layout is fixed from now). */
int ancf_user_forces_create(const ancf_scene *s, int n,
                            ancf_user_forces **out, ancf_error *err) {
  *out = NULL;
  ancf_user_forces *F = calloc(1, sizeof *F);
  if (!F)
    return ancf_fail(err, ANCF_ERR_MEMORY, "out of memory");
  F->s = s;
  F->n = n;
  for (int k = 0; k < s->nnodes; k++)
    F->dQ_size += (size_t)s->node_ncoord[k] * (size_t)s->node_ncoord[k];
  F->entries = calloc((size_t)n + 1, sizeof *F->entries);
  F->Q = calloc((size_t)s->ncoord + 1, sizeof *F->Q);
  F->zero = calloc((size_t)s->ncoord + 1, sizeof *F->zero);
  F->dQ = calloc(F->dQ_size + 1, sizeof *F->dQ);
  F->blocks = calloc((size_t)s->nnodes + 1, sizeof *F->blocks);
  if (!F->entries || !F->Q || !F->zero || !F->dQ || !F->blocks) {
    ancf_user_forces_free(F);
    return ancf_fail(err, ANCF_ERR_MEMORY, "out of memory");
  }
  size_t at = 0;
  for (int k = 0; k < s->nnodes; k++) {
    F->blocks[k] = F->dQ + at;
    at += (size_t)s->node_ncoord[k] * (size_t)s->node_ncoord[k];
  }
  F->v = F->zero;
  *out = F;
  return ANCF_OK;
}

/* The velocities the callbacks see from now: v [ncoord] (kept, not
 * copied), or NULL for zeros. */
void ancf_user_forces_velocity(ancf_user_forces *F, const double *v) {
  F->v = v ? v : F->zero;
}

/* ld <- the load of the next force (f, user) of F. */
void ancf_user_forces_add(ancf_user_forces *F, ancf_user_force_fn f,
                          void *user, ancf_load *ld) {
  user_entry *E = &F->entries[F->used];
  E->f = f;
  E->user = user;
  E->index = F->used++;
  E->all = F;
  memset(ld, 0, sizeof *ld);
  ld->type = &ancf_user_load;
  ld->node = ld->body = ld->element = ld->edge = -1;
  ld->ramp.kind = ANCF_RAMP_CONSTANT;
  ld->user = E;
}

/* 1 once a callback returned non-zero; which, its value and t. */
int ancf_user_forces_failed(const ancf_user_forces *F, int *index, int *code,
                            double *t) {
  *index = F->failed_index;
  *code = F->failed_code;
  *t = F->failed_t;
  return F->failed;
}

const char *ancf_user_forces_failure(const ancf_user_forces *F) {
  return F->failed ? F->failed_what : "";
}

/* The first entry of x[0 .. n) that is NaN or Inf, or -1. */
static long first_nonfinite(const double *x, size_t n) {
  for (size_t i = 0; i < n; i++)
    if (!isfinite(x[i]))
      return (long)i;
  return -1;
}

/* What is wrong with a callback's result: rc non-zero, or a Q (or dQ/dq)
 * that is not finite; into what[size]. 0 if nothing. */
static int user_result_wrong(const user_entry *E, int rc, int jacobian,
                             char *what, size_t size) {
  const ancf_user_forces *F = E->all;
  if (rc != 0) {
    snprintf(what, size, "the callback of user force %d "
             "(ancf_sim_add_force) returned %d", E->index, rc);
    return 1;
  }
  long i = first_nonfinite(F->Q, (size_t)F->s->ncoord);
  long k = i < 0 && jacobian ? first_nonfinite(F->dQ, F->dQ_size) : -1;
  if (i < 0 && k < 0)
    return 0;
  if (i >= 0)
    snprintf(what, size, "user force %d (ancf_sim_add_force) gave a Q that "
             "is not finite (Q[%ld] = %g)", E->index, i, F->Q[i]);
  else
    snprintf(what, size, "user force %d (ancf_sim_add_force) gave a dQ/dq "
             "block that is not finite (NaN or Inf)", E->index);
  return 1;
}

/* Q <- the callback's force at (t, q, F->v), with the node blocks of dQ/dq
 * if blocks (zeroed here) is not NULL. A non-zero return or a result that
 * is not finite is a failure of the force: the run is to stop (the
 * stepping interface names the force, ancf_user_forces_failure). */
static int user_evaluate(const user_entry *E, double t, const double *q,
                         int jacobian, ancf_error *err) {
  ancf_user_forces *F = E->all;
  memset(F->Q, 0, (size_t)F->s->ncoord * sizeof *F->Q);
  if (jacobian)
    memset(F->dQ, 0, F->dQ_size * sizeof *F->dQ);
  int rc = E->f(E->user, t, q, F->v, F->Q, jacobian ? F->blocks : NULL);
  char what[256];
  if (!user_result_wrong(E, rc, jacobian, what, sizeof what))
    return ANCF_OK;
  if (!F->failed) {
    F->failed = 1;
    F->failed_index = E->index;
    F->failed_code = rc;
    F->failed_t = t;
    snprintf(F->failed_what, sizeof F->failed_what, "%s at t = %.9g", what,
             t);
  }
  return ancf_fail(err, ANCF_ERR_SOLVE, "user force failed: %s at t = %.9g",
                   what, t);
}

/* 1 if x[0 .. n) has a non-zero entry (zero blocks are not scattered). */
static int any_nonzero(const double *x, size_t n) {
  for (size_t i = 0; i < n; i++)
    if (x[i] != 0.0)
      return 1;
  return 0;
}

static int user_apply(const ancf_load *ld, const ancf_scene *s,
                      const double *q, double factor, double t,
                      ancf_load_sink *sink, ancf_error *err) {
  const user_entry *E = ld->user;
  ancf_user_forces *F = E->all;
  int jacobian = sink->node_stiffness != NULL;
  ANCF_CALL(user_evaluate(E, t, q, jacobian, err));
  for (int k = 0; k < s->nnodes; k++) {
    int nc = s->node_ncoord[k];
    double *Qk = F->Q + s->node_offset[k];
    if (!any_nonzero(Qk, (size_t)nc))
      continue;
    for (int i = 0; i < nc; i++)
      Qk[i] *= factor;
    sink->node_force(sink->ctx, k, 0, nc, Qk);
  }
  for (int k = 0; jacobian && k < s->nnodes; k++) {
    size_t nb = (size_t)s->node_ncoord[k] * (size_t)s->node_ncoord[k];
    double *B = F->blocks[k];
    if (!any_nonzero(B, nb))
      continue;
    for (size_t i = 0; i < nb; i++)
      B[i] *= factor;
    sink->node_stiffness(sink->ctx, k, 0, s->node_ncoord[k], B);
  }
  return ANCF_OK;
}

/* ld->value[0] <- |Q| over the free position coordinates at (t, q) (the
 * size op's figure). */
int ancf_user_load_measure(ancf_load *ld, const ancf_scene *s,
                           const double *q, double t, ancf_error *err) {
  const user_entry *E = ld->user;
  ANCF_CALL(user_evaluate(E, t, q, 0, err));
  double sum = 0.0;
  for (int i = 0; i < s->ncoord; i++)
    if (s->dof_of_coord[i] >= 0 && ancf_scene_is_position(s, i))
      sum += E->all->Q[i] * E->all->Q[i];
  ld->value[0] = sqrt(sum);
  return ANCF_OK;
}

static int user_build(const ancf_scene *s, const ancf_param_value *values,
                      int (*emit)(void *ctx, const ancf_load *ld), void *ctx,
                      int *bad_param, ancf_error *err) {
  (void)s, (void)values, (void)emit, (void)ctx;
  *bad_param = -1;
  return ancf_fail(err, ANCF_ERR_INPUT,
                   "a user load is computed by a program (ancf_sim_add_force "
                   "in include/ancf/ancf.h), not given in a case file: use "
                   "point_force, end_moment, gravity, edge_force or "
                   "edge_moment");
}

static double user_size(const ancf_load *ld, const ancf_scene *s,
                        double factor, double L_ref, const double *Q1) {
  (void)s, (void)L_ref, (void)Q1;
  return factor * ld->value[0];
}

static int user_follower(const ancf_load *ld) {
  (void)ld;
  return 1;
}

static const ancf_param user_params[] = {{NULL, 0, 0}};

const ancf_load_type ancf_user_load = {
    .name = "user",
    .params = user_params,
    .build = user_build,
    .constant_force = NULL,
    .apply = user_apply,
    .size = user_size,
    .follower = user_follower};
