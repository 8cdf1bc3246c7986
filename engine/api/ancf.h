/* ancf.h - the public interface of libancf.
 *
 * Data flows case file -> case (scene + how to run it) -> assembly ->
 * solver -> output (docs/architecture.md):
 *   ancf_case_load()   reads and checks a YAML case (engine/case/case.h)
 *   ancf_run()         runs the case's solver and writes its outputs
 *   ancf_sim_*()       the stepping interface of include/ancf/ancf.h (sim.c):
 *                      the same run on a thread of its own, paused
 *                      between converged steps
 * Lower layers (scene.h, assembly.h, solver.h, output.h, elements/element.h)
 * are public too, for users who drive the engine from C.
 * Every function returns an ancf_status and fills an ancf_error (status.h).
 */
#ifndef ANCF_H
#define ANCF_H

#include <stdio.h>

#include "engine/base/status.h"
#include "engine/core/assembly.h"
#include "engine/core/scene.h"
#include "engine/case/case.h"
#include "engine/output/output.h"
#include "engine/solvers/solver.h"

/* the same as include/ancf/ancf.h's ANCF_VERSION_MAJOR.MINOR.PATCH and
 * ancf_version() (engine/api/sim.c) */
#define ANCF_VERSION "0.2.0"

/* Runs the case's solver on its scene, writing into dir (NULL: the case's output.directory).
 * stats may be NULL. Returns the solver's status; outputs are written also
 * when the solve fails (every converged step). */
int ancf_run(const ancf_case *c, const char *dir, int progress,
             ancf_run_stats *stats, ancf_error *err);
/* The same; the run stops cleanly (outputs complete, status failed) after
 * the first written step at which *interrupt is non-zero. */
int ancf_run_interruptible(const ancf_case *c, const char *dir, int progress,
                           const volatile sig_atomic_t *interrupt,
                           ancf_run_stats *stats, ancf_error *err);
/* The same, continuing a dynamic run from the last checkpoint in dir
 * (checkpoint.h; the backup if the last is unreadable): probes.csv, the VTK
 * series and the summary's counters go on from it. Refused (ANCF_ERR_INPUT)
 * if the checkpoint was written for another case or settings. */
int ancf_run_restart(const ancf_case *c, const char *dir, int progress,
                     const volatile sig_atomic_t *interrupt,
                     ancf_run_stats *stats, ancf_error *err);

/* Runs solver S of a case on scene m (its configuration and numerics
 * from c) through io: every solve of the API goes through it, so that the
 * run's settings that are process-wide (the BLAS's threads,
 * solver.blas_threads) are set first. */
int ancf_run_solver(const ancf_case *c, const ancf_scene *m,
                    ancf_solver_io *io, ancf_run_stats *st, ancf_error *err);

/* The parts of a run that ancf_run and the stepping interface (sim.c)
 * share, so that both write the same files and messages. */
/* initial_state: static (case.h): the static solve of c's scene, its
 * outputs in dir/initial_static/ (dir NULL: no files); *q (malloc'd,
 * [ncoord]) its converged state, where the dynamic run starts. */
int ancf_run_initial_static(const ancf_case *c, const char *dir, int progress,
                            const volatile sig_atomic_t *interrupt,
                            double **q, ancf_error *err);
/* The outputs in dir of c's run that failed (status, message) before its
 * solver started (the static solve of initial_state): probes.csv without
 * rows and a summary.json of status "failed" ("interrupted" if
 * interrupted), so that dir/summary.json says why. Best effort: a file
 * that cannot be written is left out. */
void ancf_run_failed_summary(const ancf_case *c, const char *dir,
                             int interrupted, int status,
                             const char *message);
/* Opens the outputs of c's run in dir (monitor columns for a dynamic
 * solver), continuing checkpoint restart (NULL: a fresh run); on failure
 * nothing stays open (a fresh run's summary.json says why, output.c). */
int ancf_run_open_output(ancf_output *out, const ancf_case *c,
                         const char *dir, int progress,
                         const ancf_checkpoint *restart, ancf_error *err);
/* After the solver returned rc: the restart hint of a failed run with
 * checkpoints, summary.json, and the case's stability: check
 * (ANCF_ERR_COMPARE); returns the run's status. */
int ancf_run_close_output(ancf_output *out, int rc, int restart,
                          ancf_run_stats *stats, ancf_error *err);

#endif
