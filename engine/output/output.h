/* output.h - what a run writes: probes.csv, summary.json, vtk/ (VTU + PVD).
 *
 * probes.csv gets one row per converged step, flushed at once, so a run that
 * stops keeps every step it converged. summary.json is written at the end,
 * also when the run failed. VTU files hold the deformed structure sampled
 * inside each element, with cell and point data (vtk.c).
 */
#ifndef ANCF_OUTPUT_H
#define ANCF_OUTPUT_H

#include <signal.h>
#include <stdio.h>

#include "engine/base/status.h"
#include "engine/case/case.h"
#include "engine/output/checkpoint.h"
#include "engine/solvers/solver.h"

/* The progress line: none, one line rewritten in place (a terminal), or
 * whole lines at most every ANCF_PROGRESS_LOG_SECONDS (a log file). */
enum ancf_progress {
  ANCF_PROGRESS_NONE = 0,
  ANCF_PROGRESS_TERMINAL = 1,
  ANCF_PROGRESS_LOG = 2
};
#define ANCF_PROGRESS_LOG_SECONDS 5.0

/* The stability of the static states a run wrote (stability.c): the
 * inertia of each row's tangent (io->inertia), the probes.csv columns
 * stability.negative_eigenvalues, .singular, .stable and summary.json's
 * figures. Counts over the converged steps (step >= 1; row 0 is the
 * reference state, reported but not judged). */
#define ANCF_STABILITY_CHANGES 32
typedef struct ancf_stability_track {
  int columns;             /* the run reports it (solver reports_inertia)  */
  int given;               /* `last` belongs to the row being written      */
  long step;               /* the step `last` is of                        */
  ancf_inertia_result last;
  int methods;             /* 1 << method of every row                     */
  long checked, unstable, singular, unknown, lower_bound;
  long max_negative;
  long first_bad_step;     /* -1: none (a step not stable)                  */
  double first_bad_t;
  long first_bad_negative;
  int first_bad_singular;
  long rows;               /* rows written with a count                     */
  long prev_negative;      /* of the previous row                           */
  int nchanges;            /* changes of the count between rows, the first  */
  long changes_total;      /* ANCF_STABILITY_CHANGES kept                   */
  long change_step[ANCF_STABILITY_CHANGES];
  double change_t[ANCF_STABILITY_CHANGES];
  long change_from[ANCF_STABILITY_CHANGES], change_to[ANCF_STABILITY_CHANGES];
  char note[160];          /* the first note of a method (a fallback)       */
} ancf_stability_track;

typedef struct ancf_output {
  const ancf_case *cs;
  const ancf_scene *model; /* cs->scene                                    */
  char directory[1024];
  FILE *probes;
  long probes_good;        /* its length after the last whole row           */
  FILE *pvd;
  int vtk_files;
  long steps_written;
  double *last_q;          /* [ncoord] last written state                   */
  double *last_lambda;     /* [nmultipliers] its multipliers (0 if none
                              were given), for the joints' reactions       */
  double last_t;
  double *probe_scratch;   /* ancf_probe_values' scratch (probe.h)          */
  double *last_v;          /* [ncoord] its velocities (zero in statics)     */
  int last_static;         /* 1 if the last written step is a static one    */
  int progress;            /* enum ancf_progress: a progress line on stderr */
  double last_progress;    /* wall time of the last log line                */
  double start_wall;
  double t_end;            /* for the time-left estimate                     */
  int monitors;            /* dynamic run: monitor columns in probes.csv     */
  /* set (by a signal handler of the caller, to the signal's number) to
   * stop the run cleanly: at the step being written, or inside a step
   * (the solvers poll io->interrupted); NULL: never */
  const volatile sig_atomic_t *interrupt;
  ancf_monitors extreme_min, extreme_max; /* over the written steps          */
  ancf_monitors first;     /* monitors of the first written step              */
  long nonfinite_steps;    /* written steps with a NaN or Inf anywhere        */
  double nonfinite_t;      /* the first of them                               */
  /* set by ancf_output_close: the stability check failed (why in
   * stability_message; summary.json has the figures) */
  int stability_failed;
  char stability_message[512];
  int interrupted;         /* 1 once ancf_output_step stopped for *interrupt */
  /* checkpoints (checkpoint.h): every checkpoint_every simulated s, 0 off */
  double checkpoint_every, next_checkpoint;
  long checkpoints_written;
  double last_checkpoint_t; /* time of the last checkpoint written or read  */
  /* the checkpoint this run continues from (ancf_output_open_restart), or
   * NULL: the solver restores its state from restart->solver_state */
  const ancf_checkpoint *restart;
  long steps_before;        /* solver steps of the run before the restart   */
  /* the VTK series up to its last frame on the vtk_every grid (what a
   * checkpoint records, checkpoint.h) */
  long pvd_grid_bytes, vtk_next_step;
  int vtk_grid_files;
  int pvd_by_step;         /* PVD timestep = step number, not t (set by
                              arc-length statics, whose t is not monotone) */
  /* `solver.type: modal` (ancf_output_mode): modes.csv, the
   * vtk/CASE_modes.pvd series, and the frequencies for summary.json */
  FILE *modes_csv, *modes_pvd;
  int nmodes, modes_capacity;
  double *mode_hz;         /* [nmodes]                                      */
  ancf_stability_track stab; /* static runs with the inertia check         */
} ancf_output;

/* monitors: 1 for dynamic runs (monitor columns); t_end for the progress
 * estimate. On failure nothing stays allocated or open; once dir exists,
 * its summary.json (status "failed", no steps) says why. */
int ancf_output_open(ancf_output *out, const ancf_case *c, const char *dir,
                     int progress, int monitors, double t_end,
                     ancf_error *err);
/* The same for a run that continues from checkpoint c (read from dir):
 * probes.csv and the PVD series are cut back to their length at c->t
 * (later rows of the interrupted run are dropped) and continued, the
 * summary's counters and extremes go on from c. */
int ancf_output_open_restart(ancf_output *out, const ancf_case *cs,
                             const char *dir, int progress, int monitors,
                             double t_end, const ancf_checkpoint *c,
                             ancf_error *err);
/* 1 if a checkpoint is to be written after the output row at time t (a
 * multiple of checkpoint_every reached, or the run was interrupted). */
int ancf_output_checkpoint_due(const ancf_output *out, double t);
/* Writes a checkpoint at time t (an output time, its row written):
 * next_output the index of the next output row, stats the counters so far,
 * state/bytes the solver's own block. */
int ancf_output_checkpoint(ancf_output *out, double t, long next_output,
                           const ancf_run_stats *stats, const void *state,
                           size_t bytes, ancf_error *err);
/* One converged step: q is the full coordinate vector; mon the monitors
 * (NULL in statics). */
/* v: the velocities [ncoord] (NULL in statics) */
int ancf_output_step(ancf_output *out, long step, double t, const double *q,
                     const double *v, const double *lambda,
                     const ancf_monitors *mon, int newton_iterations,
                     ancf_error *err);
/* Writes summary.json and closes the files. status is the run's status,
 * message its message (or "" on success). */
int ancf_output_close(ancf_output *out, const ancf_run_stats *stats,
                      int status, const char *message, ancf_error *err);

/* One mode of a modal run (solver.h, io->mode): a row of modes.csv,
 * vtk/CASE_mode_NNN.vtu of q_shape in vtk/CASE_modes.pvd (timestep: the
 * mode's index), its frequency in summary.json's "modes". */
int ancf_output_mode(ancf_output *out, int index, double frequency_hz,
                     double generalized_mass, const double participation[3],
                     const double *q_shape, ancf_error *err);

/* The parts of the outputs in their own files (vtk.c, summary.c). */
int ancf_output_write_vtu(ancf_output *out, long step, double t,
                          const double *q, const double *v, ancf_error *err);
/* The same frame as vtk/NAME.vtu (NAME without its extension), added to
 * no series: the caller lists it. */
int ancf_output_write_vtu_named(ancf_output *out, const char *name, double t,
                                const double *q, const double *v,
                                ancf_error *err);
int ancf_output_write_summary(ancf_output *out, const ancf_run_stats *st,
                              int status, const char *message,
                              ancf_error *err);

/* The output directory of a run, locked for the whole run: created if
 * needed, then an exclusive lock on DIR/.ancf-lock (flock), so that a
 * second run into it is refused (ANCF_ERR_IO) before it touches a file;
 * a path longer than ANCF_OUTPUT_DIR_MAX is refused (ANCF_ERR_INPUT). The
 * lock goes with *fd (ancf_output_unlock, or the process's end). */
#define ANCF_OUTPUT_DIR_MAX 900
int ancf_output_lock(const char *dir, int *fd, ancf_error *err);
void ancf_output_unlock(int fd);
/* "SIGINT", "SIGTERM" or "SIGHUP": the signal that set *out->interrupt
 * (its value is the signal number). */
const char *ancf_output_signal_name(const ancf_output *out);
/* io <- the solver's view of out (solver.h): steps, checkpoints, the
 * interruption, and the restart's solver state. */
void ancf_output_solver_io(ancf_output *out, ancf_solver_io *io);

/* The stability of static states (stability.c): io->inertia's target;
 * probes.csv's header columns and a row's values (and the counts);
 * summary.json's figures inside its "stability" object, with the
 * stability.require_stable verdict appended to msg[size] at *used. */
void ancf_output_inertia(void *ctx, long step, double t,
                         const ancf_inertia_result *r);
void ancf_output_stability_header(FILE *f, const ancf_case *cs);
void ancf_output_stability_row(ancf_output *out, long step, double t);
void ancf_output_stability_summary(FILE *f, const ancf_output *out, char *msg,
                                   size_t size, size_t *used);

double ancf_wall_seconds(void);

#endif
