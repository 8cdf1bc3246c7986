/* ida_contact_events.c - IDA on contact onset: its own step control
 * against rootfinding on the smallest gap (docs/contact.md, "Solvers").
 * Runs cases/contact/drop_beam.yaml with IDA twice, without and with a
 * non-terminal event at every zero of the smallest contact gap
 * (ancf_contact_min_gap through ancf_stepper_run_events, IDARootInit),
 * and prints the steps, Newton iterations, error-test failures, the
 * largest penetration at the output rows and the run time. A measurement, not a
 * test: `build/bench_ida_contact SOURCE_DIR`. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "engine/core/contact/contact.h"
#include "engine/case/case.h"
#include "engine/solvers/stepper.h"

typedef struct run_ctx {
  const ancf_scene *s;
  double *q;
  double worst;
  long calls;
  double lo, hi;
} run_ctx;

static double min_gap(void *ctx, double t, const double *u, const double *w) {
  run_ctx *R = ctx;
  (void)t, (void)w;
  ancf_scene_expand(R->s, u, R->q);
  double g = ancf_contact_min_gap(R->s, 0, R->q);
  R->calls++;
  R->lo = fmin(R->lo, g), R->hi = fmax(R->hi, g);
  return g;
}

static void io_begin(void *ctx, double t_end, int mono) {
  (void)ctx, (void)t_end, (void)mono;
}
static int io_step(void *ctx, long step, double t, const double *q,
                   const double *v, const double *lambda,
                   const ancf_monitors *mon, int it, ancf_error *err) {
  run_ctx *R = ctx;
  ancf_contact_totals T;
  (void)step, (void)t, (void)lambda, (void)mon, (void)it, (void)err;
  ancf_contact_pair_totals(R->s, 0, q, v, &T);
  R->worst = fmax(R->worst, T.max_penetration);
  return ANCF_OK;
}
static int io_due(void *ctx, double t) { return (void)ctx, (void)t, 0; }
static int io_interrupted(void *ctx) { return (void)ctx, 0; }
static const char *io_name(void *ctx) { return (void)ctx, ""; }

static double now(void) {
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

int main(int argc, char **argv) {
  char path[1024];
  snprintf(path, sizeof path, "%s/cases/contact/drop_beam.yaml",
           argc > 1 ? argv[1] : ".");
  const char *sets[3] = {"solver.type=ida", "solver.t_end=0.05",
                         "solver.output_interval=1e-4"};
  printf("%-22s %8s %8s %8s %14s %10s\n", "IDA", "steps", "newton", "err.fail",
         "penetration", "seconds");
  for (int with_events = 0; with_events < 2; with_events++) {
    ancf_case *c;
    ancf_error err;
    if (ancf_case_load(path, sets, 3, &c, &err) != ANCF_OK) {
      fprintf(stderr, "%s\n", err.message);
      return 1;
    }
    run_ctx R = {c->scene, malloc((size_t)c->scene->ncoord * sizeof(double)),
                 0.0,      0,
                 INFINITY, -INFINITY};
    ancf_event ev = {.name = "contact onset",
                     .value = min_gap,
                     .ctx = &R,
                     .direction = 0,
                     .terminal = 0};
    ancf_solver_io io;
    memset(&io, 0, sizeof io);
    io.ctx = &R, io.begin = io_begin, io.step = io_step;
    io.checkpoint_due = io_due, io.interrupted = io_interrupted;
    io.interrupt_name = io_name;
    ancf_run_stats st;
    memset(&st, 0, sizeof st);
    double t0 = now();
    int rc = ancf_stepper_run_events(c->scene, c->solver_config, &c->numerics,
                                     &io, &ev, with_events, &st, &err);
    double secs = now() - t0;
    if (rc != ANCF_OK)
      fprintf(stderr, "run: %s\n", err.message);
    printf("%-22s %8ld %8ld %8ld %14.6e %10.3f\n",
           with_events ? "rootfinding on onset" : "step control only", st.steps,
           st.newton_iterations, st.error_test_failures, R.worst, secs);
    if (with_events)
      printf("  (the event function: %ld calls, gap from %.3e to %.3e m)\n",
             R.calls, R.lo, R.hi);
    free(R.q);
    ancf_case_free(c);
  }
  return 0;
}
