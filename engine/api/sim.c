/* sim.c - the stepping interface of include/ancf/ancf.h: a case's run
 * that the caller advances step by step, reads between steps, and drives
 * with its own forces and a per-step callback.
 *
 * A solver runs a whole run in one call and reports each converged step
 * through its ancf_solver_io (engine/solvers/solver.h). So the run goes on
 * a thread of its own; the io's step (sim_io_step) publishes the state
 * (t, q, v, multipliers, monitors), calls the step callback and, once the
 * caller's target is reached, hands control back (mutex + two condition
 * variables, one per direction) and waits for the next target. The
 * solvers are unchanged: what a run computes does not depend on where it
 * pauses, so a stepped run is bit-identical to one ancf_sim_finish.
 * ancf_sim_free of a paused run makes io->interrupted return 1 (the
 * solvers' way of stopping at the last converged state) and joins.
 * With ancf_sim_set_output the output layer's own io (engine/output/output.h)
 * is wrapped, so the files are those of `ancf run` (engine/api/run.c).
 *
 * Known limits: the steps are those the solver reports, its output steps
 * (solver.output_interval for generalized-alpha and IDA; every increment
 * in statics); a run cannot be restarted from a checkpoint here; the
 * assembly and linear-algebra timings are known once the run ended (the
 * solvers hand them over at the end).
 */
#include <math.h>
#include <pthread.h>
#include <signal.h>
#include <stdarg.h>
#include <stdatomic.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "engine/api/sim_internal.h"
#include "engine/core/loads/user.h"
#include "engine/output/probe.h"

const char *ancf_version(void) { return ANCF_VERSION; }

/* ---- errors ------------------------------------------------------------ */

/* Records the message of a failed call on sim; returns code. The getters
 * take a const sim and record too: the message is the one piece of sim
 * they change, never while its run goes on. */
static int sim_fail(const ancf_sim *sim, int code, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 3, 4)))
#endif
    ;
static int sim_fail(const ancf_sim *sim, int code, const char *fmt, ...) {
  ancf_sim *w = (ancf_sim *)sim; /* every ancf_sim is allocated mutable */
  va_list ap;
  va_start(ap, fmt);
  vsnprintf(w->err.message, sizeof w->err.message, fmt, ap);
  va_end(ap);
  w->err.code = code;
  return code;
}

static void copy_message(char *message, size_t size, const char *text) {
  if (message && size > 0)
    snprintf(message, size, "%s", text);
}

/* ---- the one call ------------------------------------------------------ */

/* nsets >= 0 and every sets[i] a string; else why in err. */
static int check_sets(const char *fn, const char *const *sets, int nsets,
                      ancf_error *err) {
  if (nsets < 0 || (nsets > 0 && !sets))
    return ancf_fail(err, ANCF_ERR_INPUT,
                     "%s: nsets = %d with sets %s: give nsets >= 0 and an "
                     "array of nsets \"key=value\" strings (or 0 and NULL)",
                     fn, nsets, sets ? "given" : "NULL");
  for (int i = 0; i < nsets; i++)
    if (!sets[i])
      return ancf_fail(err, ANCF_ERR_INPUT,
                       "%s: sets[%d] is NULL: every override is a "
                       "\"key=value\" string, as --set takes",
                       fn, i);
  return ANCF_OK;
}

int ancf_run_file(const char *path, const char *const *sets, int nsets,
                  const char *out_dir, char *message, size_t size) {
  return ancf_run_file_interruptible(path, sets, nsets, out_dir, NULL, message,
                                     size);
}

int ancf_run_file_interruptible(const char *path, const char *const *sets,
                                int nsets, const char *out_dir,
                                const volatile sig_atomic_t *interrupt,
                                char *message, size_t size) {
  ancf_error err;
  err.message[0] = '\0';
  int rc = path ? check_sets("ancf_run_file", sets, nsets, &err)
                : ancf_fail(&err, ANCF_ERR_INPUT,
                            "ancf_run_file: path is NULL: give the case "
                            "file's path");
  ancf_case *c = NULL;
  if (rc == ANCF_OK)
    rc = ancf_case_load(path, sets, nsets, &c, &err);
  if (rc == ANCF_OK)
    rc = ancf_run_interruptible(c, out_dir, 0, interrupt, NULL, &err);
  ancf_case_free(c);
  copy_message(message, size, rc == ANCF_OK ? "" : err.message);
  return rc;
}

/* ---- load and free ----------------------------------------------------- */

static int sim_create(ancf_case *c, ancf_sim **out, ancf_error *err) {
  ancf_sim *sim = calloc(1, sizeof *sim);
  if (!sim) {
    ancf_case_free(c);
    return ancf_fail(err, ANCF_ERR_MEMORY, "out of memory");
  }
  sim->c = c;
  sim->lock_fd = -1;
  sim->target = -INFINITY;
  atomic_init(&sim->stop, 0);
  int n = c->scene->ncoord, m = c->scene->nmultipliers;
  sim->q = calloc((size_t)n + 1, sizeof *sim->q);
  sim->v = calloc((size_t)n + 1, sizeof *sim->v);
  sim->lambda = calloc((size_t)m + 1, sizeof *sim->lambda);
  sim->probe_scratch = malloc(ancf_probe_scratch_size(c) * sizeof(double));
  int ok = sim->q && sim->v && sim->lambda && sim->probe_scratch;
  int mu = ok && pthread_mutex_init(&sim->mu, NULL) == 0;
  int c1 = mu && pthread_cond_init(&sim->to_caller, NULL) == 0;
  int c2 = c1 && pthread_cond_init(&sim->to_solver, NULL) == 0;
  if (!c2) {
    if (c1)
      pthread_cond_destroy(&sim->to_caller);
    if (mu)
      pthread_mutex_destroy(&sim->mu);
    free(sim->q), free(sim->v), free(sim->lambda), free(sim->probe_scratch);
    free(sim);
    ancf_case_free(c);
    return ancf_fail(err, ANCF_ERR_MEMORY,
                     "out of memory (or threads: cannot make a mutex)");
  }
  *out = sim;
  return ANCF_OK;
}

int ancf_sim_load_file(const char *path, const char *const *sets, int nsets,
                       ancf_sim **out, char *message, size_t size) {
  ancf_error err;
  if (!out) {
    copy_message(message, size, "ancf_sim_load_file: out is NULL: give the "
                                "address of an ancf_sim pointer");
    return ANCF_ERR_INPUT;
  }
  *out = NULL;
  int rc = path ? check_sets("ancf_sim_load_file", sets, nsets, &err)
                : ancf_fail(&err, ANCF_ERR_INPUT,
                            "ancf_sim_load_file: path is NULL: give the case "
                            "file's path");
  ancf_case *c = NULL;
  if (rc == ANCF_OK)
    rc = ancf_case_load(path, sets, nsets, &c, &err);
  if (rc == ANCF_OK)
    rc = sim_create(c, out, &err);
  copy_message(message, size, rc == ANCF_OK ? "" : err.message);
  return rc;
}

int ancf_sim_load_string(const char *name, const char *text, size_t size_text,
                         const char *const *sets, int nsets, ancf_sim **out,
                         char *message, size_t size) {
  ancf_error err;
  if (!out) {
    copy_message(message, size, "ancf_sim_load_string: out is NULL: give "
                                "the address of an ancf_sim pointer");
    return ANCF_ERR_INPUT;
  }
  *out = NULL;
  int rc = check_sets("ancf_sim_load_string", sets, nsets, &err);
  if (rc == ANCF_OK && (!name || !text))
    rc = ancf_fail(&err, ANCF_ERR_INPUT,
                   "ancf_sim_load_string: %s is NULL: give the case text and "
                   "the name messages call it by (e.g. \"case.yaml\")",
                   name ? "text" : "name");
  ancf_case *c = NULL;
  if (rc == ANCF_OK)
    rc = ancf_case_load_text_sets(name, text, size_text, sets, nsets, &c,
                                  &err);
  if (rc == ANCF_OK)
    rc = sim_create(c, out, &err);
  copy_message(message, size, rc == ANCF_OK ? "" : err.message);
  return rc;
}

const char *ancf_sim_error(const ancf_sim *sim) {
  return sim ? sim->err.message : "ancf_sim_error: sim is NULL";
}

/* ---- the solver thread ------------------------------------------------- */

/* t reached target: also when they differ by rounding only (0.1 * 3 is
 * 0.30000000000000004, a step at 3 intervals of 0.1 gives 0.3) */
static int target_reached(double t, double target) {
  return t >= target - 1e-12 * fmax(1.0, fabs(target));
}


/* Hands control to the caller and waits for the next target (or for
 * ancf_sim_free). Called with mu unlocked. */
static void sim_pause(ancf_sim *sim) {
  double now = ancf_wall_seconds();
  sim->wall += now - sim->resumed_at;
  pthread_mutex_lock(&sim->mu);
  sim->paused = 1;
  pthread_cond_signal(&sim->to_caller);
  while (!sim->resume && !atomic_load(&sim->stop))
    pthread_cond_wait(&sim->to_solver, &sim->mu);
  sim->resume = 0;
  pthread_mutex_unlock(&sim->mu);
  sim->resumed_at = ancf_wall_seconds();
}

static void sim_publish(ancf_sim *sim, long step, double t, const double *q,
                        const double *v, const double *lambda,
                        const ancf_monitors *mon) {
  const ancf_scene *m = sim->c->scene;
  memcpy(sim->q, q, (size_t)m->ncoord * sizeof *q);
  if (v)
    memcpy(sim->v, v, (size_t)m->ncoord * sizeof *v);
  if (lambda)
    memcpy(sim->lambda, lambda, (size_t)m->nmultipliers * sizeof *lambda);
  sim->have_mon = mon != NULL;
  if (mon)
    sim->mon = *mon;
  sim->t = t;
  sim->step = step;
  sim->have_state = 1;
}

static void sim_io_begin(void *ctx, double t_end, int t_monotone) {
  ancf_sim *sim = ctx;
  sim->t_end = t_end;
  if (sim->write_output)
    sim->inner.begin(sim->inner.ctx, t_end, t_monotone);
}

/* A step the run ends with: no pause there, so that the caller's
 * ancf_sim_advance returns with ancf_sim_finished() = 1 (a solver that
 * goes on after all is paused at its next step). */
static int sim_at_end(const ancf_sim *sim, double t) {
  return t >= sim->t_end * (1.0 - 1e-12);
}

static int sim_io_step(void *ctx, long step, double t, const double *q,
                       const double *v, const double *lambda,
                       const ancf_monitors *mon, int newton_iterations,
                       ancf_error *err) {
  ancf_sim *sim = ctx;
  if (sim->write_output)
    ANCF_CALL(sim->inner.step(sim->inner.ctx, step, t, q, v, lambda, mon,
                              newton_iterations, err));
  sim_publish(sim, step, t, q, v, lambda, mon);
  if (sim->step_fn && sim->step_fn(sim->step_user, step, t, sim->q,
                                   sim->v) != 0) {
    sim->stopped_by_callback = 1;
    return ancf_fail(err, ANCF_ERR_SOLVE,
                     "stopped by the step callback at t = %.9g", t);
  }
  if ((sim->one_step || target_reached(t, sim->target)) &&
      !sim_at_end(sim, t))
    sim_pause(sim);
  if (atomic_load(&sim->stop))
    return ancf_fail(err, ANCF_ERR_SOLVE,
                     "interrupted (ancf_sim_free) at t = %.9g: the run was "
                     "freed before its end",
                     t);
  return ANCF_OK;
}

/* the inertia of a static step, for the outputs' stability columns */
static void sim_io_inertia(void *ctx, long step, double t,
                           const ancf_inertia_result *r) {
  ancf_sim *sim = ctx;
  sim->inner.inertia(sim->inner.ctx, step, t, r);
}

static int sim_io_checkpoint_due(void *ctx, double t) {
  ancf_sim *sim = ctx;
  return sim->write_output &&
         sim->inner.checkpoint_due(sim->inner.ctx, t);
}

static int sim_io_checkpoint(void *ctx, double t, long next_output,
                             const ancf_run_stats *stats, const void *state,
                             size_t bytes, ancf_error *err) {
  ancf_sim *sim = ctx;
  return sim->inner.checkpoint(sim->inner.ctx, t, next_output, stats, state,
                               bytes, err);
}

/* 1 once the run is to end: ancf_sim_free, the step callback, a user
 * force that failed. The output then writes its checkpoint as for a
 * signal (output.h, interrupted). */
static int sim_io_interrupted(void *ctx) {
  ancf_sim *sim = ctx;
  int index, code;
  double t;
  int stop = atomic_load(&sim->stop) || sim->interrupt ||
             sim->stopped_by_callback ||
             (sim->forces &&
              ancf_user_forces_failed(sim->forces, &index, &code, &t));
  if (stop && sim->write_output)
    sim->out.interrupted = 1;
  return stop;
}

static const char *sim_io_interrupt_name(void *ctx) {
  ancf_sim *sim = ctx;
  return atomic_load(&sim->stop) ? "ancf_sim_free"
         : sim->interrupt           ? "ancf_sim_interrupt"
         : sim->stopped_by_callback ? "the step callback"
                                    : "a user force failed";
}

static void sim_solver_io(ancf_sim *sim) {
  ancf_solver_io *io = &sim->io;
  memset(io, 0, sizeof *io);
  io->ctx = sim;
  io->begin = sim_io_begin;
  io->step = sim_io_step;
  io->checkpoint_due = sim_io_checkpoint_due;
  io->checkpoint = sim_io_checkpoint;
  io->interrupted = sim_io_interrupted;
  io->interrupt_name = sim_io_interrupt_name;
  io->checkpoints = sim->write_output && sim->inner.checkpoints;
  io->inertia = sim->write_output && sim->inner.inertia ? sim_io_inertia
                                                        : NULL;
}

/* The run's status from the solver's rc: a stop by the step callback is
 * a success; a user force's failure says which force. */
static int sim_outcome(ancf_sim *sim, int rc, ancf_error *err) {
  int index, code;
  double t;
  if (rc != ANCF_OK && sim->stopped_by_callback) {
    snprintf(sim->stats.stop_reason, sizeof sim->stats.stop_reason,
             "stopped by the step callback at t = %.9g", sim->t);
    return ANCF_OK;
  }
  if (rc == ANCF_OK || !sim->forces ||
      !ancf_user_forces_failed(sim->forces, &index, &code, &t))
    return rc;
  sim->out.interrupted = 0; /* a failure (summary.json: "failed") */
  return ancf_fail(err, ANCF_ERR_SOLVE,
                   "user force failed: %s; the run stopped at the last "
                   "converged step, t = %.9g",
                   ancf_user_forces_failure(sim->forces), sim->t);
}

/* The run: the static solve of initial_state, the outputs, the solver. */
static int sim_run(ancf_sim *sim) {
  ancf_error *err = &sim->run_err;
  const ancf_case *c = sim->c;
  const char *dir = sim->write_output ? sim->out_dir : NULL;
  if (c->initial_static.present) {
    if (sim->forces) /* a static solve: v = 0 */
      ancf_user_forces_velocity(sim->forces, NULL);
    int rc0 = ancf_run_initial_static(c, dir, 0, &sim->interrupt,
                                      &sim->q_init, err);
    if (rc0 != ANCF_OK && dir) /* dir/summary.json says why too */
      ancf_run_failed_summary(c, dir, 0, rc0, err->message);
    ANCF_CALL(rc0);
    sim->start = *c->scene;
    sim->start.q_init = sim->q_init;
    sim->view = *c;
    sim->view.scene = &sim->start;
    sim->view.initial_static.present = 0;
    c = &sim->view;
  }
  int dynamic = (c->solver->flags & ANCF_SOLVER_DYNAMIC) != 0;
  if (sim->forces)
    ancf_user_forces_velocity(sim->forces, dynamic ? sim->v : NULL);
  if (sim->write_output) {
    ANCF_CALL(ancf_run_open_output(&sim->out, c, dir, 0, NULL, err));
    sim->out.interrupt = &sim->interrupt; /* as run.c: it names SIGINT */
    ancf_output_solver_io(&sim->out, &sim->inner);
  }
  sim->run_case = c;
  sim_solver_io(sim);
  sim->stats.mass_matrix = (c->solver->flags & ANCF_SOLVER_NEEDS_MASS) != 0;
  int rc = ancf_run_solver(c, c->scene, &sim->io,
                          &sim->stats, err);
  sim->wall += ancf_wall_seconds() - sim->resumed_at;
  sim->stats.wall_seconds = sim->wall;
  rc = sim_outcome(sim, rc, err);
  if (sim->write_output)
    rc = ancf_run_close_output(&sim->out, rc, 0, &sim->stats, err);
  return rc;
}

static void *sim_thread(void *arg) {
  ancf_sim *sim = arg;
  ancf_sim_enter_callbacks(sim); /* this thread runs sim's callbacks */
  sim->resumed_at = ancf_wall_seconds();
  int rc = sim_run(sim);
  pthread_mutex_lock(&sim->mu);
  sim->rc = rc;
  sim->done = 1;
  pthread_cond_signal(&sim->to_caller);
  pthread_mutex_unlock(&sim->mu);
  return NULL;
}

/* resume: lets the paused solver go on (target / one_step set); then
 * waits until it pauses again or the run ended. ancf_sim_init only waits
 * (the solver may have paused at its first step already). */
static void sim_resume_and_wait(ancf_sim *sim, int resume) {
  pthread_mutex_lock(&sim->mu);
  if (resume) {
    sim->paused = 0;
    sim->resume = 1;
    pthread_cond_signal(&sim->to_solver);
  }
  while (!sim->paused && !sim->done)
    pthread_cond_wait(&sim->to_caller, &sim->mu);
  pthread_mutex_unlock(&sim->mu);
}

/* After a wait: the run's end, with its status and message. */
static int sim_after_wait(ancf_sim *sim) {
  if (!sim->done)
    return ANCF_OK;
  if (sim->thread_started) {
    pthread_join(sim->thread, NULL);
    sim->thread_started = 0;
  }
  sim->phase = SIM_ENDED;
  if (sim->rc != ANCF_OK)
    return sim_fail(sim, sim->rc, "%s", sim->run_err.message);
  return ANCF_OK;
}

static void sim_free_run(ancf_sim *sim) {
  ancf_user_forces_free(sim->forces);
  sim->forces = NULL;
  free(sim->q_init);
  sim->q_init = NULL;
  ancf_output_unlock(sim->lock_fd);
  sim->lock_fd = -1;
}

void ancf_sim_interrupt(ancf_sim *sim) {
  if (sim)
    sim->interrupt = SIGINT;
}

void ancf_sim_free(ancf_sim *sim) {
  if (!sim || ancf_sim_check_reentry(sim, "ancf_sim_free") != ANCF_OK)
    return;
  if (sim->thread_started) {
    pthread_mutex_lock(&sim->mu);
    atomic_store(&sim->stop, 1);
    pthread_cond_signal(&sim->to_solver);
    pthread_mutex_unlock(&sim->mu);
    pthread_join(sim->thread, NULL);
  }
  sim_free_run(sim);
  pthread_cond_destroy(&sim->to_solver);
  pthread_cond_destroy(&sim->to_caller);
  pthread_mutex_destroy(&sim->mu);
  ancf_sim_vector_forces_free(sim);
  free(sim->force_fn);
  free(sim->force_user);
  free(sim->q);
  free(sim->v);
  free(sim->lambda);
  free(sim->probe_scratch);
  ancf_case_free(sim->c);
  free(sim);
}

/* ---- set-up ------------------------------------------------------------ */

/* sim not NULL and, for a call that sets the run up, not yet initialised. */
static int sim_check(const ancf_sim *sim, const char *fn, int before_init) {
  if (!sim)
    return ANCF_ERR_INPUT;
  ANCF_CALL(ancf_sim_check_reentry(sim, fn));
  if (before_init && sim->phase != SIM_LOADED)
    return sim_fail(sim, ANCF_ERR_INPUT,
                    "%s: the run is set up already (ancf_sim_init was "
                    "called): call it before ancf_sim_init, on a sim "
                    "loaded anew",
                    fn);
  return ANCF_OK;
}

int ancf_sim_add_force(ancf_sim *sim, ancf_user_force f, void *user) {
  ANCF_CALL(sim_check(sim, "ancf_sim_add_force", 1));
  if (!f)
    return sim_fail(sim, ANCF_ERR_INPUT,
                    "ancf_sim_add_force: the force callback is NULL: give "
                    "a function that fills Q");
  size_t n = (size_t)sim->nforces + 1;
  ancf_user_force *fn = realloc(sim->force_fn, n * sizeof *fn);
  if (fn)
    sim->force_fn = fn;
  void **us = fn ? realloc(sim->force_user, n * sizeof *us) : NULL;
  if (!fn || !us)
    return sim_fail(sim, ANCF_ERR_MEMORY, "out of memory");
  sim->force_user = us;
  sim->force_fn[sim->nforces] = f;
  sim->force_user[sim->nforces++] = user;
  return ANCF_OK;
}

int ancf_sim_set_step_callback(ancf_sim *sim, ancf_step_callback f,
                               void *user) {
  ANCF_CALL(sim_check(sim, "ancf_sim_set_step_callback", 1));
  sim->step_fn = f; /* NULL: none */
  sim->step_user = user;
  return ANCF_OK;
}

int ancf_sim_set_output(ancf_sim *sim, const char *dir) {
  ANCF_CALL(sim_check(sim, "ancf_sim_set_output", 1));
  const char *d = dir ? dir : sim->c->output.directory;
  size_t len = strlen(d);
  if (len == 0 || len > ANCF_OUTPUT_DIR_MAX)
    return sim_fail(sim, ANCF_ERR_INPUT,
                    "the output directory's path is %zu characters long; "
                    "it must have 1 to %d (the files' paths are built on "
                    "it)",
                    len, ANCF_OUTPUT_DIR_MAX);
  snprintf(sim->out_dir, sizeof sim->out_dir, "%s", d);
  sim->write_output = 1;
  return ANCF_OK;
}

/* The user forces as loads of the scene, appended after the case's (the
 * initial_state's load indices stay valid), each measured at the
 * reference configuration at the run's end in statics (load factor 1),
 * its start in dynamics (user.c, size). */
static int sim_add_user_loads(ancf_sim *sim, ancf_error *err) {
  ancf_scene *m = sim->c->scene;
  if (sim->nforces == 0)
    return ANCF_OK;
  ANCF_CALL(ancf_user_forces_create(m, sim->nforces, &sim->forces, err));
  ancf_load *loads =
      realloc(m->loads, ((size_t)m->nloads + (size_t)sim->nforces) *
                            sizeof *loads);
  if (!loads)
    return ancf_fail(err, ANCF_ERR_MEMORY, "out of memory");
  m->loads = loads;
  int dynamic = (sim->c->solver->flags & ANCF_SOLVER_DYNAMIC) != 0;
  for (int i = 0; i < sim->nforces; i++) {
    ancf_load *ld = &m->loads[m->nloads];
    ancf_user_forces_add(sim->forces, sim->force_fn[i], sim->force_user[i],
                         ld);
    m->nloads++;
    ANCF_CALL(ancf_user_load_measure(ld, m, m->q_ref, dynamic ? 0.0 : 1.0,
                                     err));
  }
  return ANCF_OK;
}

int ancf_sim_init(ancf_sim *sim) {
  ANCF_CALL(sim_check(sim, "ancf_sim_init", 1));
  ancf_error err;
  const ancf_sim *before = ancf_sim_enter_callbacks(sim);
  int rc = sim_add_user_loads(sim, &err);
  ancf_sim_leave_callbacks(before);
  if (rc == ANCF_OK && sim->write_output)
    rc = ancf_output_lock(sim->out_dir, &sim->lock_fd, &err);
  if (rc == ANCF_OK) {
    memcpy(sim->q, sim->c->scene->q_ref,
           (size_t)sim->c->scene->ncoord * sizeof *sim->q);
    memcpy(sim->v, sim->c->scene->v_init,
           (size_t)sim->c->scene->ncoord * sizeof *sim->v);
    sim->phase = SIM_RUNNING;
    if (pthread_create(&sim->thread, NULL, sim_thread, sim) != 0)
      rc = ancf_fail(&err, ANCF_ERR_MEMORY,
                     "ancf_sim_init: cannot start the solver's thread");
    else
      sim->thread_started = 1;
  }
  if (rc != ANCF_OK) { /* the run's status: every later call returns it */
    sim->phase = SIM_ENDED;
    sim->rc = rc;
    sim->run_err = err;
    return sim_fail(sim, rc, "%s", err.message);
  }
  /* to the first step: the start (t0, or load factor 0) */
  sim_resume_and_wait(sim, 0);
  return sim_after_wait(sim);
}

/* ---- stepping ---------------------------------------------------------- */

static int sim_check_running(const ancf_sim *sim, const char *fn) {
  if (!sim)
    return ANCF_ERR_INPUT;
  if (sim->phase == SIM_LOADED)
    return sim_fail(sim, ANCF_ERR_INPUT,
                    "%s: the run is not set up: call ancf_sim_init first",
                    fn);
  return ANCF_OK;
}

/* A call that steps the run: not from sim's own callbacks, set up. */
static int sim_check_stepping(const ancf_sim *sim, const char *fn) {
  ANCF_CALL(ancf_sim_check_reentry(sim, fn));
  return sim_check_running(sim, fn);
}

/* Runs to the first step with t >= target (one_step: the next step). */
static int sim_go(ancf_sim *sim, double target, int one_step) {
  if (sim->phase == SIM_ENDED) /* the run's own status, again */
    return sim->rc != ANCF_OK
               ? sim_fail(sim, sim->rc, "%s", sim->run_err.message)
               : ANCF_OK;
  if (!one_step && sim->have_state && target_reached(sim->t, target))
    return ANCF_OK;
  pthread_mutex_lock(&sim->mu);
  sim->target = target;
  sim->one_step = one_step;
  pthread_mutex_unlock(&sim->mu);
  sim_resume_and_wait(sim, 1);
  return sim_after_wait(sim);
}

int ancf_sim_advance(ancf_sim *sim, double t_target) {
  ANCF_CALL(sim_check_stepping(sim, "ancf_sim_advance"));
  if (isnan(t_target))
    return sim_fail(sim, ANCF_ERR_INPUT,
                    "ancf_sim_advance: t_target is NaN: give a time (load "
                    "factor), or INFINITY for the run's end");
  return sim_go(sim, t_target, 0);
}

int ancf_sim_step(ancf_sim *sim) {
  ANCF_CALL(sim_check_stepping(sim, "ancf_sim_step"));
  return sim_go(sim, INFINITY, 1);
}

int ancf_sim_finish(ancf_sim *sim) {
  ANCF_CALL(sim_check_stepping(sim, "ancf_sim_finish"));
  return sim_go(sim, INFINITY, 0);
}

int ancf_sim_finished(const ancf_sim *sim) {
  return sim && sim->phase == SIM_ENDED;
}

/* ---- queries ----------------------------------------------------------- */

int ancf_sim_size(const ancf_sim *sim, enum ancf_size what) {
  if (!sim)
    return -1;
  const ancf_scene *m = sim->c->scene;
  switch (what) {
  case ANCF_SIZE_COORDINATES: return m->ncoord;
  case ANCF_SIZE_FREE: return m->ndof;
  case ANCF_SIZE_MULTIPLIERS: return m->nmultipliers;
  case ANCF_SIZE_NODES: return m->nnodes;
  case ANCF_SIZE_ELEMENTS: return m->nelements;
  case ANCF_SIZE_BODIES: return m->nbodies;
  case ANCF_SIZE_PROBES: return sim->c->nprobes;
  case ANCF_SIZE_FORCE_ELEMENTS: return m->nforces;
  case ANCF_SIZE_CONTACTS: return m->ncontacts;
  }
  sim_fail(sim, ANCF_ERR_INPUT,
           "ancf_sim_size: %d is not an enum ancf_size (COORDINATES ... "
           "CONTACTS)",
           (int)what);
  return -1;
}

const char *ancf_sim_solver(const ancf_sim *sim) {
  return sim ? sim->c->solver->name : NULL;
}

int ancf_sim_is_dynamic(const ancf_sim *sim) {
  return sim && (sim->c->solver->flags & ANCF_SOLVER_DYNAMIC) != 0;
}

int ancf_sim_node_offset(const ancf_sim *sim, int node, int *count) {
  if (!sim || node < 0 || node >= sim->c->scene->nnodes) {
    if (sim)
      sim_fail(sim, ANCF_ERR_INPUT,
               "ancf_sim_node_offset: node %d is not a node of the scene "
               "(0 .. %d)",
               node, sim->c->scene->nnodes - 1);
    if (count)
      *count = 0;
    return -1;
  }
  if (count)
    *count = sim->c->scene->node_ncoord[node];
  return sim->c->scene->node_offset[node];
}

const char *ancf_sim_probe_name(const ancf_sim *sim, int i) {
  if (!sim || i < 0 || i >= sim->c->nprobes)
    return NULL;
  return sim->c->probes[i].name;
}

double ancf_sim_time(const ancf_sim *sim) {
  return sim && sim->have_state ? sim->t : NAN;
}

long ancf_sim_steps(const ancf_sim *sim) {
  return sim && sim->have_state ? sim->step : -1;
}

/* The state can be read: set up, an out array of the right size. */
static int sim_check_read(const ancf_sim *sim, const char *fn,
                          const void *out, int n, int size, const char *what) {
  ANCF_CALL(sim_check_running(sim, fn));
  if (!sim->have_state)
    return sim_fail(sim, ANCF_ERR_INPUT,
                    "%s: the run has no converged state (it failed at its "
                    "start: ancf_sim_error of ancf_sim_init says why)",
                    fn);
  if (!out)
    return sim_fail(sim, ANCF_ERR_INPUT, "%s: out is NULL: give an array",
                    fn);
  if (n != size)
    return sim_fail(sim, ANCF_ERR_INPUT,
                    "%s: n = %d, but %s has %d entries: give an array of "
                    "ancf_sim_size(sim, %s) doubles",
                    fn, n, what, size,
                    size == sim->c->scene->ncoord ? "ANCF_SIZE_COORDINATES"
                                                  : "ANCF_SIZE_MULTIPLIERS");
  return ANCF_OK;
}

int ancf_sim_check_state(const ancf_sim *sim, const char *fn,
                         const void *out) {
  return sim_check_read(sim, fn, out, 1, 1, "");
}

int ancf_sim_record_error(const ancf_sim *sim, int code, const char *message) {
  return sim_fail(sim, code, "%s", message);
}

int ancf_sim_get_q(const ancf_sim *sim, double *out, int n) {
  ANCF_CALL(sim_check_read(sim, "ancf_sim_get_q", out, n,
                           sim ? sim->c->scene->ncoord : 0, "q"));
  memcpy(out, sim->q, (size_t)n * sizeof *out);
  return ANCF_OK;
}

int ancf_sim_get_v(const ancf_sim *sim, double *out, int n) {
  ANCF_CALL(sim_check_read(sim, "ancf_sim_get_v", out, n,
                           sim ? sim->c->scene->ncoord : 0, "v"));
  memcpy(out, sim->v, (size_t)n * sizeof *out);
  return ANCF_OK;
}

int ancf_sim_get_multipliers(const ancf_sim *sim, double *out, int n) {
  ANCF_CALL(sim_check_read(sim, "ancf_sim_get_multipliers", out, n,
                           sim ? sim->c->scene->nmultipliers : 0,
                           "the multipliers"));
  memcpy(out, sim->lambda, (size_t)n * sizeof *out);
  return ANCF_OK;
}

int ancf_sim_get_timings(const ancf_sim *sim, ancf_sim_timings *out) {
  ANCF_CALL(sim_check_running(sim, "ancf_sim_get_timings"));
  if (!out)
    return sim_fail(sim, ANCF_ERR_INPUT,
                    "ancf_sim_get_timings: out is NULL: give an "
                    "ancf_sim_timings");
  const ancf_run_stats *st = &sim->stats;
  const ancf_timings *tm = &st->timings;
  out->wall_seconds = sim->wall;
  out->newton_iterations = st->newton_iterations;
  out->jacobian_evaluations = st->jacobian_evaluations;
  out->residual_evaluations = st->residual_evaluations;
  out->factorizations = st->factorizations;
  out->failed_steps = st->failed_steps;
  out->assembly_seconds =
      tm->residual_assembly.seconds + tm->jacobian_assembly.seconds;
  out->factor_seconds = tm->symbolic.seconds + tm->numeric.seconds;
  out->solve_seconds = tm->solves.seconds;
  return ANCF_OK;
}
