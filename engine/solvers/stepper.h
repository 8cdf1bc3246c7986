/* stepper.h - the time-stepping driver of every dynamic solver.
 *
 * As PETSc's TS keeps a method apart from its step control (TSAdapt), the
 * nonlinear solve, the monitors and the checkpoints, the driver
 * (stepper.c) owns what every time integrator needs:
 *   - the time loop and the output times (steps land exactly on them);
 *   - the step size: fixed h (halved on a failed step, grown back on its
 *     h / 2^k ladder) or adaptive (a PI controller on the method's local
 *     error estimate in IDA's weighted RMS norm, step_control.c);
 *   - rejection and retry, with the message of the last failure;
 *   - consistent initial values (through the method), the energy and
 *     constraint monitors and the output rows (ancf_solver_io);
 *   - checkpoints (the driver's position in time, then the method's block)
 *     and restore, bit for bit for one-step methods;
 *   - interrupts (polled before every step and by the methods inside it);
 *   - events: zero crossings of functions of the state (contact onset,
 *     stop conditions), located by re-stepping (one-step methods) or by
 *     the method itself (IDA's root finding);
 *   - the sweeps of `ancf bench` (fixed h, tolerances; below).
 * A method (generalized_alpha.c, ida.c, explicit_rk.c) is one file with a
 * small ops table, ancf_step_method: how to start, how to take one step
 * from the current state and how good it was, how to keep or drop it, and
 * its own checkpoint block. A method that controls its own steps (IDA)
 * gives `advance` (integrate to a time) instead of `step`.
 *
 * A dynamic solver's configuration begins with an ancf_stepper_config, and
 * its registry entry's `run` is ancf_stepper_run.
 */
#ifndef ANCF_STEPPER_H
#define ANCF_STEPPER_H

#include <stddef.h>

#include "engine/base/options.h"
#include "engine/base/status.h"
#include "engine/solvers/dynamics.h"
#include "engine/solvers/solver.h"

typedef struct ancf_stepper ancf_stepper;
typedef struct ancf_step_method ancf_step_method;

/* Step control of the driver (solver.<method>: h, adaptive, rtol, atol_*,
 * h_min, h_max, max_halvings; docs/dynamics.md). */
typedef struct ancf_step_control {
  double h;            /* fixed mode: the step; adaptive: the first step   */
  int adaptive;        /* 1: h from the local error estimate               */
  double rtol;         /* relative tolerance (adaptive mode)               */
  /* absolute tolerances in physical units; < 0: derived as IDA does
   * (rtol x element size, rtol, atol_position / output_interval) */
  double atol_position, atol_gradient, atol_velocity;
  double h_min, h_max; /* adaptive mode: limits of h (0: derived)          */
  int max_halvings;    /* fixed mode: halvings of h in a row, at most       */
} ancf_step_control;

/* What every dynamic solver's configuration begins with. */
typedef struct ancf_stepper_config {
  const ancf_step_method *method;
  ancf_dynamic_times times;
  ancf_step_control control;
} ancf_stepper_config;

/* Reads t_end, output_interval, rtol and atol_* and, for a one-step
 * method (method->step), the step control keys (h, adaptive, h_min, h_max,
 * max_halvings) into c (step_control.c; ranges checked, file:line:column
 * in messages). */
int ancf_stepper_configure(ancf_options *o, const ancf_step_method *method,
                           ancf_stepper_config *c, ancf_error *err);
/* Fails at the first of keys (NULL-terminated) that o gives: a key the
 * chosen mode would not read ("with a fixed step ..." says why). */
int ancf_stepper_refuse_unread(const ancf_options *o, const char *const *keys,
                               const char *why, ancf_error *err);
/* The keys it reads, for a solver's option_keys list: every dynamic
 * solver's, and a one-step method's. */
#define ANCF_STEPPER_KEYS                                                    \
  "t_end", "output_interval", "rtol", "atol_position", "atol_gradient",     \
      "atol_velocity"
#define ANCF_STEPPER_ONE_STEP_KEYS                                           \
  "h", "adaptive", "h_min", "h_max", "max_halvings"

/* The outcome of one attempted step of a one-step method. */
typedef struct ancf_step_attempt {
  int converged;      /* 0: the step failed (Newton), retry smaller         */
  int iterations;     /* Newton iterations (0 for an explicit method)       */
  /* the local error estimate in the weighted RMS norm of the step control
   * (<= 1: within tolerance); < 0: the method has none */
  double error;
  /* why it failed (converged = 0): a message, and where (may be "") */
  char why[600];
} ancf_step_attempt;

/* A time-stepping method behind the driver. Every function gets the
 * method's own object (create). */
struct ancf_step_method {
  const char *name;    /* for messages: "generalized-alpha"                */
  const char *solver;  /* its `solver.type` (and options block) name       */
  int order;           /* order of the method (its error estimate's
                          exponent is 1/(order + 1))                        */
  /* its own object, for the driver's run S (ancf_stepper_* below give the
   * scene, the shared equations, counters, weights, interrupts) */
  int (*create)(ancf_stepper *S, const void *config, void **method,
                ancf_error *err);
  void (*destroy)(void *method);
  /* consistent initial values at t0 (a fresh run) */
  int (*initial)(void *method, double t0, ancf_error *err);
  /* the current state over the free coordinates: positions u [n],
   * velocities w [n], multipliers lambda [m] (NULL without joints) */
  void (*state)(void *method, const double **u, const double **w,
                const double **lambda);

  /* One-step methods (the driver chooses h). step: a step of length he
   * from the current state, ending at t1, into the method's trial state
   * (the current one
   * unchanged); a failure inside (assembly, factorization) is returned
   * with its message, a step that did not converge is attempt->converged
   * = 0. accept: the trial state becomes the current one. trial_state:
   * the trial state, as state (for events). */
  int (*step)(void *method, double t1, double he, ancf_step_attempt *attempt,
              ancf_error *err);
  void (*accept)(void *method, double t1, double he, int iterations);
  void (*reject)(void *method);
  void (*trial_state)(void *method, const double **u, const double **w,
                      const double **lambda);

  /* Self-stepping methods (their own step control): integrate from the
   * current time to tout, stopping early at an event's zero (*event = its
   * index, else -1) or at a signal; *t_reached, *iterations the Newton
   * iterations taken. */
  int (*advance)(void *method, double tout, double *t_reached, int *event,
                 int *iterations, ancf_error *err);

  /* Checkpoints: the method's block (its state and what a restart needs
   * to continue exactly), and restoring it. */
  size_t (*checkpoint_bytes)(void *method);
  void (*checkpoint_write)(void *method, unsigned char *block);
  int (*checkpoint_read)(void *method, double t, const unsigned char *block,
                         size_t bytes, ancf_error *err);
  /* what to try after a failed step, for the driver's message ("a
   * smaller h, more max_iterations (now 12) ..."); may be NULL */
  void (*failure_hint)(void *method, char *buf, size_t size);
  /* the counters the method keeps itself (IDA's), into st; may be NULL */
  void (*fill_stats)(void *method, ancf_run_stats *st);

};

/* An event: a function of the state whose zero crossing the driver
 * locates (direction +1 rising, -1 falling, 0 both); terminal: the run
 * stops there (a successful end, named in summary.json's message). */
typedef struct ancf_event {
  const char *name;
  double (*value)(void *ctx, double t, const double *u, const double *w);
  void *ctx;
  int direction;
  int terminal;
} ancf_event;

/* The driver's entry point: the `run` of every dynamic solver (solver.h);
 * config begins with an ancf_stepper_config. */
int ancf_stepper_run(const ancf_scene *m, const void *config,
                     const ancf_numerics *num, ancf_solver_io *io,
                     ancf_run_stats *st, ancf_error *err);

/* The same with events (the contact module, a test). */
int ancf_stepper_run_events(const ancf_scene *m, const void *config,
                            const ancf_numerics *num, ancf_solver_io *io,
                            const ancf_event *events, int nevents,
                            ancf_run_stats *st, ancf_error *err);

/* What a method may ask of the driver. */
const ancf_scene *ancf_stepper_scene(const ancf_stepper *S);
ancf_dynamics *ancf_stepper_dynamics(const ancf_stepper *S);
const ancf_numerics *ancf_stepper_numerics(const ancf_stepper *S);
ancf_run_stats *ancf_stepper_stats(const ancf_stepper *S);
const ancf_stepper_config *ancf_stepper_config_of(const ancf_stepper *S);
/* 1 once the run is asked to stop (a signal): poll inside long steps */
int ancf_stepper_interrupted(const ancf_stepper *S);
/* 1 if the solver must keep what a checkpoint needs (restart or
 * checkpoints on) */
int ancf_stepper_keeps_checkpoints(const ancf_stepper *S);
/* The weights of the step control's weighted RMS norm: 1 / (rtol |x_i| +
 * atol_i) at the state u, w [n] into wu, ww [n]. */
void ancf_stepper_weights(const ancf_stepper *S, const double *u,
                          const double *w, double *wu, double *ww);
/* The absolute tolerances: of coordinate i's position or gradient (aq)
 * and of its velocity (av). */
void ancf_stepper_atol(const ancf_stepper *S, int dof, double *aq,
                       double *av);
/* The events of the run, for a self-stepping method's own root finding. */
const ancf_event *ancf_stepper_events(const ancf_stepper *S, int *nevents);

/* `ancf bench` (solver.h bench_sweep), from coarse to fine, for a solver
 * of this driver whose configuration is c; each run also gets variant_set
 * (e.g. "solver.generalized_alpha.rho_inf=0.9"; may be NULL). Fixed steps:
 * the five coarsest of h = 16 h0, 8 h0, ..., h0/4 (h0 the case's) with
 * whole steps between output times (finer ones reach the round-off floor
 * of index-3 methods, where the error grows again as h falls). Tolerances: rtol = 1e-from ... 1e-to, adaptive
 * steps for a one-step method (adaptive = 1). Return how many (<= max). */
int ancf_stepper_bench_fixed(const ancf_stepper_config *c,
                             const char *series, const char *variant_set,
                             ancf_bench_sweep *runs, int max);
int ancf_stepper_bench_tolerances(const ancf_stepper_config *c,
                                  const char *series, const char *variant_set,
                                  int adaptive, int from, int to,
                                  ancf_bench_sweep *runs, int max);

/* `ancf bench` (solver.h bench_reference): the three reference runs of a
 * one-step method at fixed h0/divisor, h0/(2 divisor), h0/(4 divisor), each
 * with variant_set and variant_set2 (either may be NULL). Returns 3. */
int ancf_stepper_bench_reference(const ancf_stepper_config *c, int divisor,
                                 const char *variant_set,
                                 const char *variant_set2,
                                 ancf_bench_sweep runs[3]);

#endif
