/* solver.h - the one small interface every solver implements.
 *
 * A solver is one file in engine/solvers/ (static_load.c with
 * static_arc_length.c, modal.c; the dynamic methods ida.c,
 * generalized_alpha.c behind the time-stepping driver of stepper.h) that
 * fills an
 * ancf_solver_type and is listed in solver_registry.c under the name the
 * case file's `solver.type` uses. What a solver can do is told by its
 * flags, which the case loader and `ancf bench` read: nothing elsewhere
 * compares solver names. A solver receives the scene, its own
 * configuration, the case's numerics and an ancf_solver_io through which it
 * reports converged steps and checkpoints; it knows the assembly and scene
 * interfaces, never element types, YAML or output files.
 */
#ifndef ANCF_SOLVER_H
#define ANCF_SOLVER_H

#include <stddef.h>

#include "engine/base/options.h"
#include "engine/base/status.h"
#include "engine/base/timing.h"
#include "engine/core/scene.h"
#include "engine/linalg/inertia.h"

/* Counters every solver fills, reported in summary.json. */
typedef struct ancf_run_stats {
  long steps;                 /* converged steps (load increments, time steps) */
  long failed_steps;          /* rejected / cut-back steps                     */
  long newton_iterations;
  long jacobian_evaluations;
  long residual_evaluations;
  double t_reached;           /* last converged load factor or time           */
  double wall_seconds;
  double min_step, max_step;  /* increment / step size history                */
  /* one-step dynamic methods: the largest local error estimate of an
   * accepted step, in the weighted RMS norm of rtol and atol_* (<= 1 in
   * adaptive mode); local_error_known 0: none */
  double local_error_max;
  int local_error_known;
  long error_test_failures;   /* IDA                                          */
  long convergence_failures;  /* Newton failures (step rejected)              */
  long factorizations;        /* LU factorizations of the iteration matrix    */
  int mass_matrix;            /* 1 if a mass matrix was assembled             */
  long multipliers;           /* Lagrange multipliers (constraint rows)        */
  char stop_reason[256];      /* why a successful run stopped ("" : it ran to
                                 its end), for summary.json's message       */
  /* timers and counters of assembly and linear algebra (summary.json
   * "timings", docs/performance.md) */
  ancf_timings timings;
} ancf_run_stats;

/* Energy and constraint monitors of a dynamic run (probes.csv columns
 * energy.kinetic, energy.strain, energy.gravity, energy.total,
 * constraint.position, constraint.velocity). */
typedef struct ancf_monitors {
  double kinetic, strain, gravity, total;
  double position, velocity;   /* max |Phi|, max |Phi_u w + Phi_t|            */
  /* the work contact friction has dissipated since the start (scenes
   * with contacts; total + dissipated is the energy balance) */
  double dissipated;
} ancf_monitors;

/* How Jacobians and linear systems are computed, the same for every solver
 * (the case's solver.jacobian and solver.linear_solver). */
typedef struct ancf_numerics {
  int jacobian_finite_difference; /* element Jacobians by central differences
                                     of the element forces (assembly.h)   */
  int linear_solver;              /* enum ancf_linear_solver (sparse.h)    */
  int threads;      /* solver.threads: threads of the element loops      */
  int blas_threads; /* solver.blas_threads: the BLAS's (engine/linalg/blas.h) */
} ancf_numerics;

/* Where a solver reports to: the output layer (engine/output/output.h) fills
 * it, or any other caller. Every function gets ctx. */
typedef struct ancf_solver_io {
  void *ctx;
  /* once, before the first step: the end of the run (for a progress
   * estimate) and whether t grows monotonically (0: arc length, whose load
   * factor may go down) */
  void (*begin)(void *ctx, double t_end, int t_monotone);
  /* a converged step: q the full coordinate vector, v its velocities
   * [ncoord] (0 on fixed coordinates; NULL in statics), lambda the joints'
   * multipliers [nmultipliers] (NULL without joints), mon the monitors
   * (NULL in statics). Non-zero stops the run: an output error, or the run
   * was interrupted (then interrupted() is 1, and a checkpoint may
   * follow). */
  int (*step)(void *ctx, long step, double t, const double *q,
              const double *v, const double *lambda, const ancf_monitors *mon,
              int newton_iterations, ancf_error *err);
  /* 1 if a checkpoint is due after the step written at t */
  int (*checkpoint_due)(void *ctx, double t);
  /* writes a checkpoint: next_output the index of the next output row,
   * state[bytes] the solver's own block (opaque to the caller) */
  int (*checkpoint)(void *ctx, double t, long next_output,
                    const ancf_run_stats *stats, const void *state,
                    size_t bytes, ancf_error *err);
  /* 1 once the run is asked to stop (a signal). The solvers poll it
   * inside steps too (each Newton iteration, IDA's and KINSOL's residual
   * callbacks) and then stop at the last converged state, after a
   * checkpoint of it if checkpoint_due says so; interrupt_name says
   * which signal, for the message. */
  int (*interrupted)(void *ctx);
  const char *(*interrupt_name)(void *ctx);
  /* a mode of `solver.type: modal` (may be NULL: not reported): index
   * from 1, frequency in Hz (0 for a rigid-body mode), the generalized
   * mass phi^T M phi and the participation factors phi^T M r_d / phi^T M
   * phi of the unit rigid translations along x, y, z for the shape phi
   * scaled to a largest nodal displacement of 1; q_shape [ncoord] the
   * linearisation state plus phi at 0.1 of the model size (modal.c,
   * docs/modal.md). Non-zero: an output error. */
  int (*mode)(void *ctx, int index, double frequency_hz,
              double generalized_mass, const double participation[3],
              const double *q_shape, ancf_error *err);
  /* after every accepted step of a one-step method (may be NULL: not
   * asked for): the time reached t, the step he, the state over the free
   * coordinates u, w [ndof] and the step's local error estimate in the
   * weighted RMS norm of the step control (< 0: the method has none) */
  void (*step_monitor)(void *ctx, double t, double he, const double *u,
                       const double *w, double error);
  /* the stability of the static state of the step about to be reported
   * through step (same step and t; may be NULL: not asked for, and a
   * static solver then skips the check): the inertia of its tangent
   * restricted to the joints' manifold (engine/linalg/inertia.h,
   * docs/continuation.md "Stability") */
  void (*inertia)(void *ctx, long step, double t,
                  const ancf_inertia_result *r);
  /* 1 if checkpoint_due can ever return 1 (a solver keeps what a
   * checkpoint needs only then) */
  int checkpoints;
  /* a restart: the solver's block of the checkpoint it continues from
   * (NULL: a fresh run) */
  const void *resume_state;
  size_t resume_bytes;
} ancf_solver_io;

/* What a solver can do, read by the case loader and `ancf bench`. */
enum ancf_solver_flags {
  /* integrates in time: energy and constraint monitors, checkpoints,
   * --restart, initial velocities and damping are used */
  ANCF_SOLVER_DYNAMIC = 1u << 0,
  /* assembles the mass matrix: every body needs a density rho */
  ANCF_SOLVER_NEEDS_MASS = 1u << 1,
  /* enforces the scene's joints (multipliers); without it a case with
   * joints is refused at the joint */
  ANCF_SOLVER_HANDLES_JOINTS = 1u << 2,
  /* its iteration matrix is bordered by the joints' Phi_u (saddle point) */
  ANCF_SOLVER_MULTIPLIERS_IN_MATRIX = 1u << 3,
  /* its iteration matrix is never symmetric (solver.linear_solver: cholmod
   * refused) */
  ANCF_SOLVER_UNSYMMETRIC_MATRIX = 1u << 4,
  /* takes contact (engine/core/contact): calls ancf_assembly_commit after
   * every accepted step; without it a contacts: block is refused */
  ANCF_SOLVER_HANDLES_CONTACT = 1u << 5,
  /* solves for static equilibria and can report the inertia of their
   * tangent (io->inertia; its reports_inertia op says whether a
   * configuration does): stability.require_stable is accepted */
  ANCF_SOLVER_REPORTS_INERTIA = 1u << 6
};

/* One run of `ancf bench`'s error-against-run-time sweep (bench.h). */
typedef struct ancf_bench_sweep {
  char series[64];       /* line of the plot: "generalized_alpha rho 0.9"   */
  char setting[64];      /* point label: "h=0.0005"                        */
  int nsets;
  char sets[6][128];     /* --set overrides that select it                 */
} ancf_bench_sweep;

typedef struct ancf_solver_type {
  const char *name;   /* `solver.type` in the case file                        */
  unsigned flags;     /* enum ancf_solver_flags                                */
  /* the set-up memory estimate (engine/case/case_limits.c): bytes per entry
   * of the element matrices (assembly maps, the matrices the solver keeps,
   * their LU factors) and per coordinate (its vectors), calibrated against
   * peak resident memory (docs/case-format.md, "Limits") */
  double memory_per_entry, memory_per_coordinate;
  /* the option keys it reads (NULL-terminated): a key of the solver block
   * that only another solver knows is skipped, so that
   * `--set solver.type=...` swaps solvers without editing the case */
  const char *const *option_keys;
  /* Reads the solver's own options (checked, with file:line:column). */
  int (*configure)(ancf_options *opts, void **config, ancf_error *err);
  void (*free_config)(void *config);
  /* Runs the scene; reports every converged step through io; on failure
   * returns ANCF_ERR_SOLVE with a message naming t reached and what to try. */
  int (*run)(const ancf_scene *s, const void *config, const ancf_numerics *num,
             ancf_solver_io *io, ancf_run_stats *stats, ancf_error *err);
  /* `ancf bench` (dynamic solvers, may be NULL): the runs of this solver's
   * sweep for a case whose configuration (as this solver reads it) is
   * config, at most max; returns how many. */
  int (*bench_sweep)(const void *config, ancf_bench_sweep *runs, int max);
  /* `ancf bench`: three runs of increasing accuracy that give the
   * reference solution of a dynamic sweep when the case has no reference
   * table (the last is the reference; the three must show the method's
   * order p, *order, for it to be accepted: bench.c), or NULL for solvers
   * that cannot give one; returns how many (3). */
  int (*bench_reference)(const void *config, ancf_bench_sweep runs[3],
                         int *order);
  /* 1 if a run with this configuration reports the inertia of every
   * converged step through io->inertia (the static solver unless
   * `inertia: none`); NULL: never (required with
   * ANCF_SOLVER_REPORTS_INERTIA). The outputs read it for their columns,
   * the loader for `stability: {require_stable: true}`. */
  int (*reports_inertia)(const void *config);
} ancf_solver_type;

const ancf_solver_type *ancf_solver_find(const char *name);
/* The i-th registered solver, NULL past the end. */
const ancf_solver_type *ancf_solver_at(int i);
/* "static, generalized_alpha, ida" into buf, for messages. */
void ancf_solver_list(char *buf, size_t size);
/* The same, of the solvers that have every flag of flags. */
void ancf_solver_list_with(unsigned flags, char *buf, size_t size);
/* 1 if some solver other than `except` reads option `key`. */
int ancf_solver_option_known_elsewhere(const char *key,
                                       const ancf_solver_type *except);

#endif
