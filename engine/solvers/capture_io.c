/* capture_io.c - see capture_io.h. */
#include "engine/solvers/capture_io.h"

#include <string.h>

static void capture_begin(void *ctx, double t_end, int t_monotone) {
  (void)ctx, (void)t_end, (void)t_monotone;
}

static int capture_step(void *ctx, long step, double t, const double *q,
                        const double *v, const double *lambda,
                        const ancf_monitors *mon, int newton_iterations,
                        ancf_error *err) {
  (void)step, (void)v, (void)mon, (void)newton_iterations, (void)err;
  ancf_capture_io *C = ctx;
  memcpy(C->q, q, (size_t)C->scene->ncoord * sizeof *q);
  if (C->lambda && lambda && C->scene->nmultipliers)
    memcpy(C->lambda, lambda,
           (size_t)C->scene->nmultipliers * sizeof *lambda);
  C->t = t;
  return ANCF_OK; /* a signal: the solvers poll interrupted() */
}

static int capture_checkpoint_due(void *ctx, double t) {
  (void)ctx, (void)t;
  return 0;
}

static int capture_interrupted(void *ctx) {
  ancf_capture_io *C = ctx;
  if (C->outer)
    return C->outer->interrupted && C->outer->interrupted(C->outer->ctx);
  return C->interrupt && *C->interrupt;
}

static const char *capture_interrupt_name(void *ctx) {
  ancf_capture_io *C = ctx;
  if (C->outer && C->outer->interrupt_name)
    return C->outer->interrupt_name(C->outer->ctx);
  int s = C->interrupt ? (int)*C->interrupt : 0;
  return s == SIGTERM ? "SIGTERM" : s == SIGHUP ? "SIGHUP" : "SIGINT";
}

void ancf_capture_io_make(ancf_capture_io *C, ancf_solver_io *io) {
  memset(io, 0, sizeof *io);
  io->ctx = C;
  io->begin = capture_begin;
  io->step = capture_step;
  io->checkpoint_due = capture_checkpoint_due;
  io->interrupted = capture_interrupted;
  io->interrupt_name = capture_interrupt_name;
}
