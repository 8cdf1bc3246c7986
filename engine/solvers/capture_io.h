/* capture_io.h - a solver io (solver.h) that writes nothing and keeps the
 * last converged state: for a solve whose result another computation
 * starts from (the static pre-solve of initial_state, engine/api/run.c;
 * modal's `about: static`, modal.c). Interruption is asked of an outer io,
 * or read from a signal flag. */
#ifndef ANCF_CAPTURE_IO_H
#define ANCF_CAPTURE_IO_H

#include <signal.h>

#include "engine/solvers/solver.h"

typedef struct ancf_capture_io {
  const ancf_scene *scene;
  double *q;         /* [ncoord] the last converged coordinates           */
  double *lambda;    /* [nmultipliers] its multipliers, or NULL: not kept  */
  double t;          /* its time or load factor                           */
  /* interrupted when outer says so (outer not NULL), else when *interrupt
   * is set (a signal number; NULL: never) */
  const ancf_solver_io *outer;
  const volatile sig_atomic_t *interrupt;
} ancf_capture_io;

/* io's callbacks over C (io->ctx = C). */
void ancf_capture_io_make(ancf_capture_io *C, ancf_solver_io *io);

#endif
