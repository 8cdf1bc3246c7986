/* stepper.c - the time-stepping driver (see stepper.h): the time loop,
 * output rows, step control (step_control.c), rejection and retry,
 * checkpoints, interrupts and events around a method's ops table.
 *
 * One step of a one-step method (stepper_attempt): the method steps from
 * the current state into its trial state; the driver tests convergence
 * and, in adaptive mode, the error estimate (<= 1 in the weighted RMS
 * norm), looks for events in the trial state, then accepts (output row at
 * an output time, step control, checkpoint after an output row) or
 * rejects (a smaller step, or a message when none is left).
 */
#include "engine/solvers/stepper.h"

#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "engine/solvers/step_control.h"

struct ancf_stepper {
  const ancf_scene *m;
  const ancf_stepper_config *cfg;
  const void *config;          /* the solver's whole configuration       */
  const ancf_step_method *M;
  void *method;
  const ancf_numerics *num;
  ancf_solver_io *io;
  ancf_run_stats *st;
  ancf_dynamics *d;
  const ancf_event *events;
  int nevents;
  double *g;                   /* [nevents] event values at the state    */
  double *v;                   /* [ncoord] velocities in q-space          */
  double ap, ag, av;           /* absolute tolerances (IDA's defaults)    */
  ancf_step_position pos;
  long nout;                   /* index of the last output row            */
  char stop_reason[256];       /* a terminal event                         */
};

/* ---- what a method may ask ---------------------------------------------- */

const ancf_scene *ancf_stepper_scene(const ancf_stepper *S) { return S->m; }
ancf_dynamics *ancf_stepper_dynamics(const ancf_stepper *S) { return S->d; }
const ancf_numerics *ancf_stepper_numerics(const ancf_stepper *S) {
  return S->num;
}
ancf_run_stats *ancf_stepper_stats(const ancf_stepper *S) { return S->st; }
const ancf_stepper_config *ancf_stepper_config_of(const ancf_stepper *S) {
  return S->cfg;
}
int ancf_stepper_interrupted(const ancf_stepper *S) {
  return S->io->interrupted(S->io->ctx);
}
int ancf_stepper_keeps_checkpoints(const ancf_stepper *S) {
  return S->io->checkpoints || S->io->resume_state != NULL;
}
const ancf_event *ancf_stepper_events(const ancf_stepper *S, int *nevents) {
  *nevents = S->nevents;
  return S->events;
}

void ancf_stepper_atol(const ancf_stepper *S, int dof, double *aq,
                       double *av) {
  int is_pos = ancf_scene_is_position(S->m, S->m->coord_of_dof[dof]);
  *aq = is_pos ? S->ap : S->ag;
  /* the gradients' rates: the same ratio as the positions' */
  *av = *aq * S->av / S->ap;
}

void ancf_stepper_weights(const ancf_stepper *S, const double *u,
                          const double *w, double *wu, double *ww) {
  const double rtol = S->cfg->control.rtol;
  for (int i = 0; i < S->d->n; i++) {
    double aq, av;
    ancf_stepper_atol(S, i, &aq, &av);
    wu[i] = 1.0 / (rtol * fabs(u[i]) + aq);
    ww[i] = 1.0 / (rtol * fabs(w[i]) + av);
  }
}

/* IDA's defaults: atol_position = rtol x element size, atol_gradient =
 * rtol, atol_velocity = atol_position / output_interval. */
static void stepper_tolerances(ancf_stepper *S) {
  const ancf_step_control *c = &S->cfg->control;
  double L = S->d->length_scale;
  S->ap = c->atol_position > 0 ? c->atol_position : c->rtol * L;
  S->ag = c->atol_gradient > 0 ? c->atol_gradient : c->rtol;
  S->av = c->atol_velocity > 0 ? c->atol_velocity
                               : S->ap / S->cfg->times.output_interval;
}

/* ---- output rows and checkpoints ---------------------------------------- */

/* The output row `index` at t of the method's current state. */
static int stepper_output(ancf_stepper *S, long index, double t, int newton,
                          ancf_error *err) {
  const double *u, *w, *lambda;
  S->M->state(S->method, &u, &w, &lambda);
  ancf_monitors mon;
  ANCF_CALL(ancf_dynamics_monitors(S->d, u, w, t, &mon, err));
  ancf_scene_expand(S->m, u, S->d->q);
  for (int i = 0; i < S->m->ncoord; i++) { /* fixed coordinates: at rest */
    int dof = S->m->dof_of_coord[i];
    S->v[i] = dof >= 0 ? w[dof] : 0.0;
  }
  return S->io->step(S->io->ctx, index, t, S->d->q, S->v,
                     S->d->m ? lambda : NULL, &mon, newton, err);
}

/* A checkpoint's solver block: this header (the driver's position in
 * time), the method's block, then the scene's state (contact friction's
 * anchors: ancf_assembly_state_get), scene_doubles of it. */
typedef struct stepper_resume {
  ancf_step_position pos;
  uint64_t method_bytes;
  uint64_t scene_doubles;
} stepper_resume;

static int stepper_checkpoint(ancf_stepper *S, ancf_error *err) {
  stepper_resume r;
  memset(&r, 0, sizeof r); /* padding too: checkpoints compare bytewise */
  r.pos = S->pos;
  r.method_bytes = S->M->checkpoint_bytes(S->method);
  r.scene_doubles = ancf_assembly_state_count(S->d->a);
  size_t bytes = sizeof r + (size_t)r.method_bytes +
                 (size_t)r.scene_doubles * sizeof(double);
  unsigned char *b = calloc(1, bytes);
  double *scene = malloc(((size_t)r.scene_doubles + 1) * sizeof *scene);
  if (!b || !scene) {
    free(b);
    free(scene);
    return ancf_fail(err, ANCF_ERR_MEMORY, "out of memory for a checkpoint");
  }
  memcpy(b, &r, sizeof r);
  S->M->checkpoint_write(S->method, b + sizeof r);
  ancf_assembly_state_get(S->d->a, scene);
  memcpy(b + sizeof r + r.method_bytes, scene,
         (size_t)r.scene_doubles * sizeof *scene);
  free(scene);
  int rc = S->io->checkpoint(S->io->ctx, S->pos.t, S->pos.out_index, S->st, b,
                             bytes, err);
  free(b);
  return rc;
}

/* A checkpoint after a step, if one is due (its own error wins). */
static int stepper_checkpoint_if_due(ancf_stepper *S, ancf_error *err) {
  if (!S->io->checkpoint_due(S->io->ctx, S->pos.t))
    return ANCF_OK;
  ancf_error ck_err;
  int rc = stepper_checkpoint(S, &ck_err);
  if (rc != ANCF_OK)
    *err = ck_err;
  return rc;
}

static int stepper_restore(ancf_stepper *S, ancf_error *err) {
  const ancf_solver_io *io = S->io;
  stepper_resume r;
  if (io->resume_bytes < sizeof r)
    return ancf_fail(err, ANCF_ERR_INPUT,
                     "--restart: the checkpoint holds no %s state",
                     S->M->name);
  memcpy(&r, io->resume_state, sizeof r);
  size_t nscene = ancf_assembly_state_count(S->d->a);
  if (r.scene_doubles != nscene || r.method_bytes > io->resume_bytes ||
      r.method_bytes + nscene * sizeof(double) !=
          io->resume_bytes - sizeof r)
    return ancf_fail(err, ANCF_ERR_INPUT,
                     "--restart: the checkpoint's %s state does not fit this "
                     "model (written by another solver or version?)",
                     S->M->name);
  S->pos = r.pos;
  const unsigned char *block =
      (const unsigned char *)io->resume_state + sizeof r;
  ANCF_CALL(S->M->checkpoint_read(S->method, r.pos.t, block,
                                  (size_t)r.method_bytes, err));
  double *scene = malloc((nscene + 1) * sizeof *scene);
  if (!scene)
    return ancf_fail(err, ANCF_ERR_MEMORY, "out of memory");
  memcpy(scene, block + r.method_bytes, nscene * sizeof *scene);
  for (size_t i = 0; i < nscene; i++)
    if (!isfinite(scene[i])) {
      free(scene);
      return ancf_fail(err, ANCF_ERR_INPUT,
                       "--restart: the checkpoint's contact state is not "
                       "finite (a damaged file)");
    }
  ancf_assembly_state_set(S->d->a, scene);
  free(scene);
  return ANCF_OK;
}

/* ---- events -------------------------------------------------------------- */

static void stepper_event_values(const ancf_stepper *S, double t,
                                 const double *u, const double *w,
                                 double *g) {
  for (int e = 0; e < S->nevents; e++)
    g[e] = S->events[e].value(S->events[e].ctx, t, u, w);
}

/* The first event (lowest index) whose value crosses zero between g0 and
 * g1 in its direction, or -1. */
static int stepper_crossing(const ancf_stepper *S, const double *g0,
                            const double *g1) {
  for (int e = 0; e < S->nevents; e++) {
    int dir = S->events[e].direction;
    int up = g0[e] < 0.0 && g1[e] >= 0.0, down = g0[e] > 0.0 && g1[e] <= 0.0;
    if ((up && dir >= 0) || (down && dir <= 0))
      return e;
  }
  return -1;
}

/* The trial step of he from t crossed event e (g0 before, g1 after):
 * shorten it to end just past the zero, by the Illinois variant of regula
 * falsi on the step length (each trial a step of the method from t),
 * until the bracket is within 1e-10 of the step (or 40 trials). On return
 * the method's trial state is the step of *he_out, past the zero. */
static int stepper_locate(ancf_stepper *S, int e, double t, double he,
                          double g0, double g1, double *he_out,
                          ancf_step_attempt *a, ancf_error *err) {
  double lo = 0.0, hi = he, glo = g0, ghi = g1;
  int side = 0;
  double *g = S->g + S->nevents; /* scratch half */
  for (int it = 0; it < 40 && hi - lo > 1e-10 * he; it++) {
    double h = hi - (ghi * (hi - lo)) / (ghi - glo);
    if (!(h > lo && h < hi))
      h = 0.5 * (lo + hi);
    ANCF_CALL(S->M->step(S->method, t + h, h, a, err));
    if (!a->converged) { /* a shorter step failed: bisect towards lo */
      hi = h;
      continue;
    }
    const double *u, *w, *lambda;
    S->M->trial_state(S->method, &u, &w, &lambda);
    stepper_event_values(S, t + h, u, w, g);
    if ((g[e] >= 0.0) == (g1 >= 0.0)) { /* past the zero */
      hi = h;
      ghi = g[e];
      if (side == 1)
        glo *= 0.5;
      side = 1;
    } else {
      lo = h;
      glo = g[e];
      if (side == -1)
        ghi *= 0.5;
      side = -1;
    }
  }
  /* the trial state must be the step to hi (past the zero) */
  ANCF_CALL(S->M->step(S->method, t + hi, hi, a, err));
  *he_out = hi;
  return ANCF_OK;
}

/* ---- one-step methods ---------------------------------------------------- */

/* The message of a step that cannot be retried. */
static int stepper_give_up(ancf_stepper *S, double he, int step_rc,
                           const ancf_error *step_err,
                           const ancf_step_attempt *a, const char *what,
                           ancf_error *err) {
  char hint[400] = "";
  if (S->M->failure_hint)
    S->M->failure_hint(S->method, hint, sizeof hint);
  const ancf_step_control *c = &S->cfg->control;
  return ancf_fail(
      err, ANCF_ERR_SOLVE,
      "%s stopped at t = %.9g (the last converged step; trying t = %.9g): %s "
      "with the step %s %d times (h = %.3g)%s%s%s. Try %s%s",
      S->M->name, S->pos.t, S->pos.t + he, what,
      c->adaptive ? "reduced" : "halved", S->pos.halvings - 1, he,
      step_rc != ANCF_OK && step_err->message[0] ? ": " : "",
      step_rc != ANCF_OK ? step_err->message : "",
      step_rc == ANCF_OK ? a->why : "",
      hint[0] ? hint : "a smaller h",
      ", or check the loads and prescribed motions for a jump at this time");
}

/* A step that failed (Newton, or the error test): a smaller h, or the
 * end of the run with what went wrong, where and what to try. */
static int stepper_reject(ancf_stepper *S, double he, int step_rc,
                          const ancf_error *step_err,
                          const ancf_step_attempt *a, ancf_error *err) {
  const ancf_step_control *c = &S->cfg->control;
  ancf_step_position *p = &S->pos;
  int newton = step_rc != ANCF_OK || !a->converged;
  S->st->failed_steps++;
  if (newton)
    S->st->convergence_failures++;
  else
    S->st->error_test_failures++;
  S->M->reject(S->method);
  p->good_steps = 0;
  const char *what = step_rc != ANCF_OK ? "Newton failed"
                     : newton ? "Newton did not converge within max_iterations"
                              : "the local error test failed";
  if (!c->adaptive) {
    /* also never below h / 2^max_halvings: failures that alternate with
     * successes (a state the step cannot pass) must not shrink the step
     * without end */
    const double h_min = c->h * ldexp(1.0, -c->max_halvings);
    if (++p->halvings > c->max_halvings || p->h / 2.0 < h_min * (1.0 - 1e-12))
      return stepper_give_up(S, he, step_rc, step_err, a, what, err);
    p->h = ancf_step_fixed_after_failure(c, he);
    return ANCF_OK;
  }
  /* adaptive: a Newton failure cuts h by 4 (as IDA), an error-test
   * failure by the controller */
  double h = newton ? 0.25 * he
                    : ancf_step_adaptive_next(c, S->M->order, he, a->error, 0,
                                              p);
  if (newton)
    p->rejected = 1;
  if (++p->halvings > c->max_halvings || he <= c->h_min * (1.0 + 1e-12))
    return stepper_give_up(S, he, step_rc, step_err, a, what, err);
  p->h = fmax(h, c->h_min);
  return ANCF_OK;
}

/* A converged step to t1 that passed the error test: the new state,
 * counters, the output row if t1 is an output time, the next h, a
 * checkpoint after an output row. */
static int stepper_accept(ancf_stepper *S, double t1, double he,
                          const ancf_step_attempt *a, ancf_error *err) {
  const ancf_step_control *c = &S->cfg->control;
  ancf_step_position *p = &S->pos;
  ancf_run_stats *st = S->st;
  S->M->accept(S->method, t1, he, a->iterations);
  const double *u, *w, *lambda;
  S->M->state(S->method, &u, &w, &lambda);
  if (S->io->step_monitor)
    S->io->step_monitor(S->io->ctx, t1, he, u, w, a->error);
  /* contact: the friction anchors of the accepted state, and the check
   * that no body passes through another */
  ANCF_CALL(ancf_assembly_commit(S->d->a, u, w, t1, err));
  p->t = t1;
  p->step++;
  st->steps = p->step;
  st->t_reached = t1;
  st->min_step = fmin(st->min_step, he);
  st->max_step = fmax(st->max_step, he);
  if (a->error >= 0.0) {
    st->local_error_max = st->local_error_known
                              ? fmax(st->local_error_max, a->error)
                              : a->error;
    st->local_error_known = 1;
  }
  p->halvings = 0;
  int wrote = 0, out_rc = ANCF_OK;
  if (p->t == p->next_out || S->stop_reason[0]) {
    out_rc = stepper_output(S, p->out_index, p->t, a->iterations, err);
    if (out_rc != ANCF_OK && !ancf_stepper_interrupted(S))
      return out_rc;
    wrote = 1;
    if (p->t == p->next_out) {
      p->out_index++;
      p->next_out = p->out_index * S->cfg->times.output_interval;
    }
  }
  if (c->adaptive)
    p->h = ancf_step_adaptive_next(c, S->M->order, he, a->error, 1, p);
  else
    ancf_step_fixed_after_success(c, p);
  /* checkpoint after an output row (also when interrupted there) */
  if (wrote)
    ANCF_CALL(stepper_checkpoint_if_due(S, err));
  return out_rc;
}

/* A signal before the step to t1: the run ends at the last converged
 * state, with a checkpoint of it when checkpoints are on, so that a
 * restart goes on exactly as the uninterrupted run. */
static int stepper_stop_within_step(ancf_stepper *S, double t1,
                                    ancf_error *err) {
  ANCF_CALL(stepper_checkpoint_if_due(S, err));
  return ancf_fail(err, ANCF_ERR_SOLVE,
                   "interrupted (%s) at t = %.9g, inside the step to t = "
                   "%.9g: the output rows up to it are written%s",
                   S->io->interrupt_name(S->io->ctx), S->pos.t, t1,
                   S->io->checkpoints ? "; a checkpoint of this state is "
                                        "written: continue with --restart"
                                      : "");
}

/* Events in the trial step of he from t to *t1: shortens it to the first
 * zero crossing (then *t1, *he change); a terminal event ends the run
 * after this step. */
static int stepper_step_events(ancf_stepper *S, double *t1, double *he,
                               ancf_step_attempt *a, ancf_error *err) {
  if (!S->nevents)
    return ANCF_OK;
  const double *u, *w, *lambda;
  double *g1 = S->g + S->nevents;
  S->M->trial_state(S->method, &u, &w, &lambda);
  stepper_event_values(S, *t1, u, w, g1);
  int e = stepper_crossing(S, S->g, g1);
  if (e < 0) {
    memcpy(S->g, g1, (size_t)S->nevents * sizeof *g1);
    return ANCF_OK;
  }
  double t = S->pos.t, h = *he;
  ANCF_CALL(stepper_locate(S, e, t, *he, S->g[e], g1[e], &h, a, err));
  if (h < *he) {
    *he = h;
    *t1 = t + h;
  }
  S->M->trial_state(S->method, &u, &w, &lambda);
  stepper_event_values(S, *t1, u, w, S->g);
  if (S->events[e].terminal)
    snprintf(S->stop_reason, sizeof S->stop_reason,
             "stopped at event '%s' at t = %.9g", S->events[e].name, *t1);
  return ANCF_OK;
}

/* One step from pos.t: attempt, error test, events, accept or reject. */
static int stepper_one_step(ancf_stepper *S, ancf_error *err) {
  const ancf_step_control *c = &S->cfg->control;
  double t1, he = ancf_step_length(c, &S->pos, &t1);
  if (ancf_stepper_interrupted(S))
    return stepper_stop_within_step(S, t1, err);
  ancf_step_attempt a;
  memset(&a, 0, sizeof a);
  ancf_error step_err;
  step_err.message[0] = '\0';
  int step_rc = S->M->step(S->method, t1, he, &a, &step_err);
  int ok = step_rc == ANCF_OK && a.converged &&
           (!c->adaptive || a.error <= 1.0);
  if (!ok)
    return stepper_reject(S, he, step_rc, &step_err, &a, err);
  ANCF_CALL(stepper_step_events(S, &t1, &he, &a, err));
  return stepper_accept(S, t1, he, &a, err);
}

static int stepper_run_one_step(ancf_stepper *S, ancf_error *err) {
  int rc = ANCF_OK;
  while (rc == ANCF_OK && S->pos.out_index <= S->nout && !S->stop_reason[0])
    rc = stepper_one_step(S, err);
  return rc;
}

/* ---- self-stepping methods ----------------------------------------------- */

/* Output rows pos.out_index .. nout: the method integrates to each output
 * time with its own steps; then the row and (if due) a checkpoint. */
static int stepper_run_self_stepping(ancf_stepper *S, ancf_error *err) {
  ancf_step_position *p = &S->pos;
  const ancf_dynamic_times *T = &S->cfg->times;
  while (p->out_index <= S->nout) {
    long k = p->out_index;
    double tout = k == S->nout ? T->t_end : k * T->output_interval;
    double tret = p->t;
    int event = -1, newton = 0;
    ANCF_CALL(S->M->advance(S->method, tout, &tret, &event, &newton, err));
    p->t = tret;
    if (tret < tout && ancf_stepper_interrupted(S)) {
      /* a signal inside: the state at tret is the last converged one */
      ANCF_CALL(stepper_checkpoint_if_due(S, err));
      return ancf_fail(err, ANCF_ERR_SOLVE,
                       "interrupted (%s) at t = %.9g, inside the output "
                       "interval to t = %.9g: the output rows up to it are "
                       "written%s",
                       S->io->interrupt_name(S->io->ctx), tret, tout,
                       S->io->checkpoints ? "; a checkpoint of this state "
                                            "is written: continue with "
                                            "--restart"
                                          : "");
    }
    int terminal = event >= 0 && S->events[event].terminal;
    if (event >= 0 && !terminal)
      continue; /* a non-terminal event: the method goes on */
    if (terminal)
      snprintf(S->stop_reason, sizeof S->stop_reason,
               "stopped at event '%s' at t = %.9g", S->events[event].name,
               tret);
    S->st->t_reached = tret;
    int rc = stepper_output(S, k, tret, newton, err);
    if (rc != ANCF_OK && !ancf_stepper_interrupted(S))
      return rc;
    if (!terminal)
      p->out_index = k + 1;
    /* checkpoint after an output row (also when interrupted there) */
    ANCF_CALL(stepper_checkpoint_if_due(S, err));
    if (rc != ANCF_OK || terminal)
      return rc;
  }
  return ANCF_OK;
}

/* ---- the run ------------------------------------------------------------- */

static void stepper_free(ancf_stepper *S) {
  if (S->method)
    S->M->destroy(S->method);
  free(S->g);
  free(S->v);
  ancf_dynamics_free(S->d);
}

/* The state at t = 0 (consistent initial values, output row 0) or at the
 * checkpoint a restart continues from. */
static int stepper_start(ancf_stepper *S, ancf_error *err) {
  ancf_step_position *p = &S->pos;
  const ancf_stepper_config *cfg = S->cfg;
  if (S->io->resume_state) {
    ANCF_CALL(stepper_restore(S, err));
  } else {
    memset(p, 0, sizeof *p);
    p->h = cfg->control.h;
    p->out_index = 1;
    p->next_out = cfg->times.output_interval;
    S->st->min_step = INFINITY;
    S->st->max_step = 0.0;
    ANCF_CALL(S->M->initial(S->method, 0.0, err));
    ANCF_CALL(stepper_output(S, 0, 0.0, 0, err));
  }
  if (S->nevents) {
    const double *u, *w, *lambda;
    S->M->state(S->method, &u, &w, &lambda);
    stepper_event_values(S, p->t, u, w, S->g);
  }
  return ANCF_OK;
}

static int stepper_setup(ancf_stepper *S, ancf_error *err) {
  ANCF_CALL(ancf_dynamics_create(S->m, S->num, &S->d, err));
  S->v = malloc(((size_t)S->m->ncoord + 1) * sizeof *S->v);
  S->g = malloc(((size_t)2 * S->nevents + 1) * sizeof *S->g);
  if (!S->v || !S->g)
    return ancf_fail(err, ANCF_ERR_MEMORY, "out of memory");
  stepper_tolerances(S);
  S->nout = (long)floor(S->cfg->times.t_end / S->cfg->times.output_interval +
                        0.5);
  S->st->mass_matrix = 1;
  return S->M->create(S, S->config, &S->method, err);
}

int ancf_stepper_run_events(const ancf_scene *m, const void *config,
                            const ancf_numerics *num, ancf_solver_io *io,
                            const ancf_event *events, int nevents,
                            ancf_run_stats *st, ancf_error *err) {
  ancf_stepper S;
  memset(&S, 0, sizeof S);
  S.m = m;
  S.cfg = config;
  S.config = config;
  S.M = S.cfg->method;
  S.num = num;
  S.io = io;
  S.st = st;
  S.events = events;
  S.nevents = nevents;
  io->begin(io->ctx, S.cfg->times.t_end, 1);
  int rc = stepper_setup(&S, err);
  if (rc == ANCF_OK)
    rc = stepper_start(&S, err);
  if (rc == ANCF_OK)
    rc = S.M->step ? stepper_run_one_step(&S, err)
                   : stepper_run_self_stepping(&S, err);
  if (rc == ANCF_OK && S.stop_reason[0])
    snprintf(st->stop_reason, sizeof st->stop_reason, "%s", S.stop_reason);
  if (S.d) {
    st->timings = S.d->a->timings;
    st->timings.linear_timed = 1;
  }
  if (S.method && S.M->fill_stats)
    S.M->fill_stats(S.method, st);
  stepper_free(&S);
  return rc;
}

int ancf_stepper_run(const ancf_scene *m, const void *config,
                     const ancf_numerics *num, ancf_solver_io *io,
                     ancf_run_stats *st, ancf_error *err) {
  return ancf_stepper_run_events(m, config, num, io, NULL, 0, st, err);
}

/* ---- ancf bench ---------------------------------------------------------- */

/* One run of a sweep: series, its point label, and --set overrides. */
static void bench_entry(ancf_bench_sweep *r, const char *series,
                        const char *setting, const char *const *sets,
                        int nsets) {
  memset(r, 0, sizeof *r);
  snprintf(r->series, sizeof r->series, "%s", series);
  snprintf(r->setting, sizeof r->setting, "%s", setting);
  for (int i = 0; i < nsets && i < 6; i++)
    snprintf(r->sets[r->nsets++], sizeof r->sets[0], "%s", sets[i]);
}

int ancf_stepper_bench_fixed(const ancf_stepper_config *c,
                             const char *series, const char *variant_set,
                             ancf_bench_sweep *runs, int max) {
  const char *name = c->method->solver;
  const double dt = c->times.output_interval;
  int k = 0;
  for (int j = 4; j >= -2 && k < max && k < 5; j--) {
    double h = ldexp(c->control.h, j), n = dt / h;
    /* the driver's fixed mode needs whole steps between output times */
    if (h > dt * (1.0 + 1e-12) || fabs(n - floor(n + 0.5)) > 1e-9 * n ||
        c->times.t_end / h > 1e10)
      continue;
    char type[128], hset[128], fixed[128], setting[64];
    snprintf(type, sizeof type, "solver.type=%s", name);
    snprintf(hset, sizeof hset, "solver.%s.h=%.17g", name, h);
    snprintf(fixed, sizeof fixed, "solver.%s.adaptive=false", name);
    snprintf(setting, sizeof setting, "h=%g", h);
    const char *sets[4] = {type, hset, fixed, variant_set};
    bench_entry(&runs[k++], series, setting, sets, variant_set ? 4 : 3);
  }
  return k;
}

int ancf_stepper_bench_tolerances(const ancf_stepper_config *c,
                                  const char *series, const char *variant_set,
                                  int adaptive, int from, int to,
                                  ancf_bench_sweep *runs, int max) {
  const char *name = c->method->solver;
  int k = 0;
  for (int j = from; j <= to && k < max; j++) {
    char type[128], rset[128], aset[128], setting[64];
    snprintf(type, sizeof type, "solver.type=%s", name);
    snprintf(rset, sizeof rset, "solver.%s.rtol=1e-%d", name, j);
    snprintf(aset, sizeof aset, "solver.%s.adaptive=true", name);
    snprintf(setting, sizeof setting, "rtol=1e-%d", j);
    const char *sets[4] = {type, rset, NULL, NULL};
    int n = 2;
    if (adaptive)
      sets[n++] = aset;
    if (variant_set)
      sets[n++] = variant_set;
    bench_entry(&runs[k++], series, setting, sets, n);
  }
  return k;
}

int ancf_stepper_bench_reference(const ancf_stepper_config *c, int divisor,
                                 const char *variant_set,
                                 const char *variant_set2,
                                 ancf_bench_sweep runs[3]) {
  const char *name = c->method->solver;
  for (int k = 0; k < 3; k++) {
    double h = c->control.h / (double)(divisor << k);
    char type[128], hset[128], fixed[128], setting[64];
    snprintf(type, sizeof type, "solver.type=%s", name);
    snprintf(hset, sizeof hset, "solver.%s.h=%.17g", name, h);
    snprintf(fixed, sizeof fixed, "solver.%s.adaptive=false", name);
    snprintf(setting, sizeof setting, "h=%g", h);
    const char *sets[5] = {type, hset, fixed, variant_set, variant_set2};
    bench_entry(&runs[k], "reference", setting, sets,
                3 + (variant_set != NULL) + (variant_set2 != NULL));
  }
  return 3;
}
