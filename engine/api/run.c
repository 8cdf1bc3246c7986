/* run.c - one run of a case: the output files (engine/output/output.h) around
 * the case's solver, which sees them through its ancf_solver_io. */
#include <math.h>
#include <signal.h>
#include <stdlib.h>
#include <string.h>

#include "engine/api/ancf.h"
#include "engine/output/checkpoint.h"
#include "engine/linalg/blas.h"
#include "engine/solvers/capture_io.h"

int ancf_run_solver(const ancf_case *c, const ancf_scene *m,
                    ancf_solver_io *io, ancf_run_stats *st, ancf_error *err) {
  ancf_blas_set_threads(c->numerics.blas_threads);
  return c->solver->run(m, c->solver_config, &c->numerics, io, st, err);
}

int ancf_run(const ancf_case *c, const char *dir, int progress,
             ancf_run_stats *stats, ancf_error *err) {
  return ancf_run_interruptible(c, dir, progress, NULL, stats, err);
}

/* The counters of the run a restart continues, from its checkpoint. */
static int run_resume(const ancf_case *c, const char *dir,
                      ancf_checkpoint *ck, ancf_run_stats *stats,
                      ancf_error *err) {
  if (!(c->solver->flags & ANCF_SOLVER_DYNAMIC)) {
    char dynamic[256];
    ancf_solver_list_with(ANCF_SOLVER_DYNAMIC, dynamic, sizeof dynamic);
    return ancf_fail(err, ANCF_ERR_INPUT,
                     "--restart: the %s solver writes no checkpoints; "
                     "restart is for dynamic runs (%s)",
                     c->solver->name, dynamic);
  }
  ANCF_CALL(ancf_checkpoint_read(dir, c, ck, NULL, 0, err));
  const ancf_option *te = NULL;
  for (int i = 0; i < c->solver_options.n; i++)
    if (strcmp(c->solver_options.items[i].key, "t_end") == 0)
      te = &c->solver_options.items[i];
  if (te && te->is_number && te->number < ck->t * (1.0 - 1e-12)) {
    double t = ck->t;
    ancf_checkpoint_free(ck);
    return ancf_fail(err, ANCF_ERR_INPUT,
                     "%s: --restart: solver.t_end = %.9g is before the "
                     "checkpoint's time %.9g: a restart continues a run; "
                     "nothing was changed",
                     te->where, te->number, t);
  }
  *stats = ck->stats;
  /* from a file: counters only; nothing that is printed as text or that
   * this invocation measures itself */
  stats->stop_reason[0] = '\0';
  memset(&stats->timings, 0, sizeof stats->timings);
  stats->wall_seconds = 0.0;
  return ANCF_OK;
}

/* The loads of the initial static solve (case.h, initial_static): every
 * load at its factor f(0) (ramp 0 -> f(0) over the load factor), or the
 * listed ones at factor 1 (ramp linear). ramps[2 * nloads] holds the
 * tables' points. */
static void initial_static_loads(const ancf_case *c, ancf_load *loads,
                                 double *points, int *n) {
  const ancf_scene *m = c->scene;
  *n = 0;
  for (int l = 0; l < m->nloads; l++) {
    int listed = c->initial_static.loads == NULL;
    for (int k = 0; k < c->initial_static.nloads; k++)
      listed |= c->initial_static.loads[k] == l;
    if (!listed)
      continue;
    ancf_load *ld = &loads[(*n)++];
    *ld = m->loads[l];
    memset(&ld->ramp, 0, sizeof ld->ramp);
    ld->ramp.kind = ANCF_RAMP_LINEAR;
    if (c->initial_static.loads == NULL) {
      double *t = points + 4 * l, *f = t + 2;
      t[0] = 0.0, t[1] = 1.0;
      f[0] = 0.0, f[1] = ancf_ramp_value(&m->loads[l].ramp, 0.0);
      ld->ramp.kind = ANCF_RAMP_TABLE;
      ld->ramp.npoints = 2;
      ld->ramp.t = t;
      ld->ramp.f = f;
    }
  }
}

/* The static solve of view on pre without files; *q its last state. */
static int initial_static_quiet(const ancf_case *view, const ancf_scene *pre,
                                const volatile sig_atomic_t *interrupt,
                                double *q, ancf_error *err) {
  /* no files: keep the last state (capture_io.h) */
  ancf_capture_io Q = {pre, q, NULL, 0.0, NULL, interrupt};
  ancf_solver_io io;
  ancf_capture_io_make(&Q, &io);
  ancf_run_stats st;
  memset(&st, 0, sizeof st);
  int rc = ancf_run_solver(view, pre, &io, &st, err);
  if (rc != ANCF_OK) {
    ancf_error e = *err;
    rc = ancf_fail(err, rc,
                   "the static solve of initial_state failed, so the "
                   "dynamic run did not start: %s",
                   e.message);
  }
  return rc;
}

/* initial_state: static (case.h): the static solve of the case's scene,
 * written to dir/initial_static/ (dir NULL: no files); *q (malloc'd,
 * [ncoord]) its converged state, where the dynamic run starts. */
int ancf_run_initial_static(const ancf_case *c, const char *dir, int progress,
                            const volatile sig_atomic_t *interrupt,
                            double **q, ancf_error *err) {
  const ancf_scene *m = c->scene;
  ancf_scene pre = *m;
  ancf_case view = *c;
  ancf_load *loads = calloc((size_t)m->nloads + 1, sizeof *loads);
  double *points = calloc(4 * (size_t)m->nloads + 1, sizeof *points);
  *q = malloc(((size_t)m->ncoord + 1) * sizeof **q);
  char sub[1100];
  snprintf(sub, sizeof sub, "%s/initial_static", dir ? dir : "");
  ancf_output out;
  memset(&out, 0, sizeof out);
  int rc = loads && points && *q
               ? ANCF_OK
               : ancf_fail(err, ANCF_ERR_MEMORY, "out of memory");
  if (rc == ANCF_OK) {
    initial_static_loads(c, loads, points, &pre.nloads);
    pre.loads = loads;
    pre.q_init = NULL;
    view.scene = &pre;
    view.solver = c->initial_static.solver;
    view.solver_config = c->initial_static.config;
    view.solver_options = c->initial_static.options;
    view.stability.present = 0;
    if (dir)
      rc = ancf_output_open(&out, &view, sub, progress, 0, 1.0, err);
    else
      rc = initial_static_quiet(&view, &pre, interrupt, *q, err);
  }
  if (rc == ANCF_OK && dir) {
    ancf_run_stats st;
    memset(&st, 0, sizeof st);
    out.interrupt = interrupt;
    ancf_solver_io io;
    ancf_output_solver_io(&out, &io);
    double t0 = ancf_wall_seconds();
    rc = ancf_run_solver(&view, &pre, &io, &st, err);
    st.wall_seconds = ancf_wall_seconds() - t0;
    if (rc == ANCF_OK && out.last_q)
      memcpy(*q, out.last_q, (size_t)m->ncoord * sizeof **q);
    ancf_error close_err;
    int rc2 = ancf_output_close(&out, &st, rc,
                                rc == ANCF_OK ? st.stop_reason : err->message,
                                &close_err);
    if (rc == ANCF_OK && rc2 != ANCF_OK) {
      *err = close_err;
      rc = rc2;
    }
    if (rc != ANCF_OK) {
      ancf_error e = *err;
      rc = ancf_fail(err, rc,
                     "the static solve of initial_state failed, so the "
                     "dynamic run did not start (its outputs are in %s/): "
                     "%s",
                     sub, e.message);
    }
  }
  free(loads);
  free(points);
  if (rc != ANCF_OK) {
    free(*q);
    *q = NULL;
  }
  return rc;
}

static int run_locked(const ancf_case *c, const char *dir, int progress,
                      const volatile sig_atomic_t *interrupt, int restart,
                      ancf_run_stats *stats, ancf_error *err);

void ancf_run_failed_summary(const ancf_case *c, const char *dir,
                             int interrupted, int status,
                             const char *message) {
  ancf_output out;
  ancf_error e;
  /* a failed open writes its own failed summary.json (output.c) */
  if (ancf_run_open_output(&out, c, dir, 0, NULL, &e) != ANCF_OK)
    return;
  ancf_run_stats st;
  memset(&st, 0, sizeof st);
  st.t_reached = NAN;
  st.mass_matrix = (c->solver->flags & ANCF_SOLVER_NEEDS_MASS) != 0;
  out.last_t = NAN; /* no step of the run */
  out.interrupted = interrupted;
  ancf_output_close(&out, &st, status, message, &e);
}

/* A fresh dynamic run from the static state of initial_state: the scene
 * as a view that starts at it. */
static int run_from_static(const ancf_case *c, const char *dir, int progress,
                           const volatile sig_atomic_t *interrupt,
                           ancf_run_stats *stats, ancf_error *err) {
  double *q = NULL;
  if (!dir)
    dir = c->output.directory;
  int rc0 = ancf_run_initial_static(c, dir, progress, interrupt, &q, err);
  if (rc0 != ANCF_OK) {
    ancf_run_failed_summary(c, dir, interrupt && *interrupt, rc0,
                            err->message);
    return rc0;
  }
  ancf_scene start = *c->scene;
  ancf_case view = *c;
  start.q_init = q;
  view.scene = &start;
  view.initial_static.present = 0;
  int rc = run_locked(&view, dir, progress, interrupt, 0, stats, err);
  free(q);
  return rc;
}

/* The run with its output directory locked throughout (output.h). */
static int run(const ancf_case *c, const char *dir, int progress,
               const volatile sig_atomic_t *interrupt, int restart,
               ancf_run_stats *stats, ancf_error *err) {
  int fd;
  if (!dir)
    dir = c->output.directory;
  ANCF_CALL(ancf_output_lock(dir, &fd, err));
  int rc = run_locked(c, dir, progress, interrupt, restart, stats, err);
  ancf_output_unlock(fd);
  return rc;
}

static int run_locked(const ancf_case *c, const char *dir, int progress,
                      const volatile sig_atomic_t *interrupt, int restart,
                      ancf_run_stats *stats, ancf_error *err) {
  if (c->initial_static.present && !restart)
    return run_from_static(c, dir, progress, interrupt, stats, err);
  ancf_run_stats local;
  if (!stats)
    stats = &local;
  memset(stats, 0, sizeof *stats);
  ancf_checkpoint ck;
  memset(&ck, 0, sizeof ck);
  if (!dir)
    dir = c->output.directory;
  if (restart)
    ANCF_CALL(run_resume(c, dir, &ck, stats, err));
  ancf_output out;
  int rc = ancf_run_open_output(&out, c, dir, progress, restart ? &ck : NULL,
                                err);
  if (rc != ANCF_OK) {
    ancf_checkpoint_free(&ck);
    return rc;
  }
  out.interrupt = interrupt;
  stats->mass_matrix = (c->solver->flags & ANCF_SOLVER_NEEDS_MASS) != 0;
  ancf_solver_io io;
  ancf_output_solver_io(&out, &io);
  double t0 = ancf_wall_seconds();
  rc = ancf_run_solver(c, c->scene, &io, stats, err);
  stats->wall_seconds = ancf_wall_seconds() - t0; /* this invocation */
  rc = ancf_run_close_output(&out, rc, restart, stats, err);
  ancf_checkpoint_free(&ck);
  return rc;
}

int ancf_run_open_output(ancf_output *out, const ancf_case *c,
                         const char *dir, int progress,
                         const ancf_checkpoint *restart, ancf_error *err) {
  int dynamic = (c->solver->flags & ANCF_SOLVER_DYNAMIC) != 0;
  int rc = restart ? ancf_output_open_restart(out, c, dir, progress, dynamic,
                                              1.0, restart, err)
                   : ancf_output_open(out, c, dir, progress, dynamic, 1.0,
                                      err);
  return rc; /* on failure nothing stays open (ancf_output_open) */
}

int ancf_run_close_output(ancf_output *out, int rc, int restart,
                          ancf_run_stats *stats, ancf_error *err) {
  if (rc == ANCF_ERR_SOLVE && !out->interrupted &&
      (out->checkpoints_written > 0 || restart)) {
    size_t len = strlen(err->message);
    snprintf(err->message + len, sizeof err->message - len,
             ". The last checkpoint (t = %.9g) is in %s/: after changing "
             "output or t_end only, continue with --restart",
             out->last_checkpoint_t, out->directory);
  }
  ancf_error close_err;
  int rc2 = ancf_output_close(
      out, stats, rc, rc == ANCF_OK ? stats->stop_reason : err->message,
      &close_err);
  if (rc == ANCF_OK && rc2 != ANCF_OK) {
    *err = close_err;
    rc = rc2;
  }
  if (rc == ANCF_OK && out->stability_failed)
    rc = ancf_fail(err, ANCF_ERR_COMPARE,
                   "the run finished but fails the case's stability: "
                   "block: %s(figures in %s/summary.json)",
                   out->stability_message, out->directory);
  return rc;
}

int ancf_run_interruptible(const ancf_case *c, const char *dir, int progress,
                           const volatile sig_atomic_t *interrupt,
                           ancf_run_stats *stats, ancf_error *err) {
  return run(c, dir, progress, interrupt, 0, stats, err);
}

int ancf_run_restart(const ancf_case *c, const char *dir, int progress,
                     const volatile sig_atomic_t *interrupt,
                     ancf_run_stats *stats, ancf_error *err) {
  return run(c, dir, progress, interrupt, 1, stats, err);
}
