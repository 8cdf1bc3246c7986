/* explicit_rk.c - an explicit Runge-Kutta method for the constrained
 * equations of motion, `solver.type: explicit_rk`, behind the
 * time-stepping driver (stepper.h).
 *
 * The index-1 form: the state y = (u, w) moves by y' = (w, a(t, u, w)),
 * the accelerations and multipliers from the saddle-point system of the
 * consistent initial values (dynamics.h),
 *   [M Phi_u^T; Phi_u 0] [a; lambda] = [Q - F - C w; -Phi_tt - (Phi_u w)_u w],
 * integrated by the embedded pair of Bogacki & Shampine, "A 3(2) pair of
 * Runge-Kutta formulas", Appl Math Lett 2 (1989) 321-325:
 *   k1 = f(t, y)          k2 = f(t + h/2, y + h/2 k1)
 *   k3 = f(t + 3h/4, y + 3h/4 k2)
 *   y+ = y + h (2/9 k1 + 1/3 k2 + 4/9 k3)                 (order 3)
 *   k4 = f(t + h, y+)
 *   e  = h (-5/72 k1 + 1/12 k2 + 1/9 k3 - 1/8 k4)        (y+ - the order-2
 *        solution with weights 7/24, 1/4, 1/3, 1/8),
 * k4 being the next step's k1 (first same as last: three evaluations a
 * step). The index-1 form keeps Phi = 0 only at the acceleration level,
 * so after every step the positions are projected onto Phi = 0 and the
 * velocities onto Phi_u w + Phi_t = 0 (M-orthogonally, the projections of
 * the consistent initial values; Hairer & Wanner, Solving ODEs II,
 * Sect. VII.2, "projection methods"), and k4 is evaluated at the projected
 * state. The error estimate e, in the weighted RMS norm of the step control
 * over positions and velocities, drives adaptive steps (adaptive: true).
 *
 * Choices
 *   - Explicit: no Newton iteration, no iteration matrix; each evaluation
 *     is a residual assembly and a solve with the factored saddle-point
 *     matrix, factored once for a scene without joints or with linear
 *     ones (Phi_u constant), at every stage for nonlinear joints.
 *   - The projection makes the constraints hold to round-off at every
 *     output; the multipliers reported are those of the last evaluation.
 *
 * Known limits
 *   The step is bounded by stability, not accuracy, once the scene has
 *   stiff modes (axial and bending vibrations of beams and shells): h below
 *   about 2.5 / omega_max. Meant for rigid mechanisms and soft flexible
 *   bodies; generalized-alpha (implicit, with numerical damping of the high
 *   frequencies) is the method for stiff ones.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "engine/solvers/dynamics.h"
#include "engine/solvers/saddle.h"
#include "engine/solvers/solver.h"
#include "engine/solvers/stepper.h"

typedef struct rk_config {
  ancf_stepper_config base; /* times and step control (stepper.h)        */
} rk_config;

static const char *const rk_keys[] = {ANCF_STEPPER_KEYS,
                                      ANCF_STEPPER_ONE_STEP_KEYS, NULL};

static const ancf_step_method rk_method;

static int rk_configure(ancf_options *o, void **config, ancf_error *err) {
  rk_config *c = calloc(1, sizeof *c);
  if (!c)
    return ancf_fail(err, ANCF_ERR_MEMORY, "out of memory");
  *config = c;
  ANCF_CALL(ancf_stepper_configure(o, &rk_method, &c->base, err));
  return ancf_options_check_unused(o, rk_keys, err);
}

static void rk_free_config(void *config) { free(config); }

/* One run: the state, the stages and the saddle-point matrix. */
typedef struct rk_run {
  ancf_stepper *drv;
  const rk_config *c;
  ancf_dynamics *d;
  ancf_saddle *S;
  ancf_run_stats *st;
  int n, m;
  int refactor;            /* nonlinear joints: factor at every stage   */
  double *u, *w, *acc, *lambda;        /* the current state, k1 = (w, acc) */
  double *u1, *w1, *acc1, *lambda1;    /* the trial state, k4              */
  double *us, *ws;                     /* a stage's state                  */
  double *k2u, *k2w, *k3u, *k3w;       /* stages 2 and 3                    */
  double *wt_u, *wt_w;                 /* weights of the error norm         */
  /* for checkpoints with nonlinear joints: the matrix whose full
   * factorization chose the pivots the refactorizations reuse */
  double *values_full;
} rk_run;

static void rk_destroy(void *method) {
  rk_run *R = method;
  if (!R)
    return;
  double *arrays[16] = {R->u,   R->w,   R->acc,  R->lambda, R->u1,   R->w1,
                        R->acc1, R->lambda1, R->us, R->ws,  R->k2u,  R->k2w,
                        R->k3u, R->k3w, R->wt_u, R->wt_w};
  for (int i = 0; i < 16; i++)
    free(arrays[i]);
  free(R->values_full);
  ancf_saddle_free(R->S);
  free(R);
}

static int rk_create(ancf_stepper *drv, const void *config, void **method,
                     ancf_error *err) {
  rk_run *R = calloc(1, sizeof *R);
  *method = R;
  if (!R)
    return ancf_fail(err, ANCF_ERR_MEMORY, "out of memory");
  R->drv = drv;
  R->c = config;
  R->d = ancf_stepper_dynamics(drv);
  R->st = ancf_stepper_stats(drv);
  R->n = R->d->n;
  R->m = R->d->m;
  R->refactor = R->m > 0 && !R->d->cs->linear;
  R->st->multipliers = R->m;
  size_t n = (size_t)R->n + 1, m = (size_t)R->m + 1;
  double **arrays[16] = {&R->u,   &R->w,   &R->acc,  &R->lambda,
                         &R->u1,  &R->w1,  &R->acc1, &R->lambda1,
                         &R->us,  &R->ws,  &R->k2u,  &R->k2w,
                         &R->k3u, &R->k3w, &R->wt_u, &R->wt_w};
  for (int i = 0; i < 16; i++) {
    size_t len = i == 3 || i == 7 ? m : n;
    if (!(*arrays[i] = calloc(len, sizeof(double))))
      return ancf_fail(err, ANCF_ERR_MEMORY, "out of memory");
  }
  ANCF_CALL(ancf_dynamics_saddle(R->d, &R->S, err));
  if (R->refactor && ancf_stepper_keeps_checkpoints(drv) &&
      !(R->values_full = malloc(((size_t)R->S->A.nnz + 1) * sizeof(double))))
    return ancf_fail(err, ANCF_ERR_MEMORY, "out of memory");
  return ANCF_OK;
}

/* The saddle-point matrix with M and Phi_u at the constraint set's last
 * update. */
/* After a factorization: keep the matrix of a full one (checkpoints). */
static void rk_track_factor(rk_run *R) {
  if (R->values_full && ancf_lu_last_was_full(R->S->lu))
    memcpy(R->values_full, R->S->values,
           (size_t)R->S->A.nnz * sizeof(double));
}

static int rk_factor(rk_run *R, ancf_error *err) {
  ANCF_CALL(ancf_saddle_factor(R->S, R->d->mass, 1.0, 0.0, NULL, err));
  rk_track_factor(R);
  return ANCF_OK;
}

/* f(t, u, w): the accelerations (and multipliers) at a stage. */
static int rk_rate(rk_run *R, double t, const double *u, const double *w,
                   double *acc, double *lambda, ancf_error *err) {
  if (R->refactor) {
    ancf_constraint_set_update(R->d->cs, u, t);
    ANCF_CALL(rk_factor(R, err));
    R->st->factorizations++;
  }
  R->st->residual_evaluations++;
  return ancf_dynamics_accelerations(R->d, R->S, t, u, w, acc, lambda, err);
}

static int rk_initial(void *method, double t0, ancf_error *err) {
  rk_run *R = method;
  int rc = ancf_dynamics_initial(R->d, R->S, t0, R->u, R->w, R->acc,
                                 R->lambda, err);
  R->st->factorizations++;
  if (rc != ANCF_OK) {
    ancf_error e = *err;
    return ancf_fail(err, rc, "explicit Runge-Kutta stopped at t = %.9g: %s",
                     t0, e.message);
  }
  rk_track_factor(R);
  return ANCF_OK;
}

static void rk_state(void *method, const double **u, const double **w,
                     const double **lambda) {
  rk_run *R = method;
  *u = R->u;
  *w = R->w;
  *lambda = R->lambda;
}

static void rk_trial_state(void *method, const double **u, const double **w,
                           const double **lambda) {
  rk_run *R = method;
  *u = R->u1;
  *w = R->w1;
  *lambda = R->lambda1;
}

/* The trial state projected onto the joints at t1 (nothing to do without
 * joints). */
static int rk_project(rk_run *R, double t1, ancf_error *err) {
  if (R->m == 0)
    return ANCF_OK;
  ancf_constraint_set_update(R->d->cs, R->u1, t1);
  ANCF_CALL(ancf_dynamics_project_positions(R->d, R->S, t1, R->u1, err));
  ANCF_CALL(ancf_dynamics_project_velocities(R->d, R->S, t1, R->u1, R->w1,
                                             err));
  rk_track_factor(R);
  R->st->factorizations++;
  return ANCF_OK;
}

/* The weighted RMS norm of the error of the step (u, w parts). */
static double rk_error_norm(rk_run *R, double he) {
  const double e1 = -5.0 / 72.0, e2 = 1.0 / 12.0, e3 = 1.0 / 9.0,
               e4 = -1.0 / 8.0;
  ancf_stepper_weights(R->drv, R->u, R->w, R->wt_u, R->wt_w);
  double sum = 0.0;
  for (int i = 0; i < R->n; i++) {
    double eu = he * (e1 * R->w[i] + e2 * R->k2u[i] + e3 * R->k3u[i] +
                      e4 * R->w1[i]);
    double ew = he * (e1 * R->acc[i] + e2 * R->k2w[i] + e3 * R->k3w[i] +
                      e4 * R->acc1[i]);
    sum += (eu * R->wt_u[i]) * (eu * R->wt_u[i]) +
           (ew * R->wt_w[i]) * (ew * R->wt_w[i]);
  }
  return R->n > 0 ? sqrt(sum / (2.0 * R->n)) : 0.0;
}

/* Stage states: us = u + h a (w), ws = w + h a (acc) for the stage's
 * rates (ku, kw). */
static void rk_stage(rk_run *R, double ha, const double *ku,
                     const double *kw) {
  for (int i = 0; i < R->n; i++) {
    R->us[i] = R->u[i] + ha * ku[i];
    R->ws[i] = R->w[i] + ha * kw[i];
  }
}

/* One step of he to t1 from the current state (k1 = (w, acc)). */
static int rk_step(void *method, double t1, double he, ancf_step_attempt *a,
                   ancf_error *err) {
  rk_run *R = method;
  const double t = t1 - he;
  int n = R->n;
  a->iterations = 0;
  a->converged = 1;
  a->why[0] = '\0';
  rk_stage(R, 0.5 * he, R->w, R->acc);
  memcpy(R->k2u, R->ws, (size_t)n * sizeof(double));
  ANCF_CALL(rk_rate(R, t + 0.5 * he, R->us, R->ws, R->k2w, R->lambda1, err));
  rk_stage(R, 0.75 * he, R->k2u, R->k2w);
  memcpy(R->k3u, R->ws, (size_t)n * sizeof(double));
  ANCF_CALL(rk_rate(R, t + 0.75 * he, R->us, R->ws, R->k3w, R->lambda1, err));
  for (int i = 0; i < n; i++) {
    R->u1[i] = R->u[i] + he * (2.0 / 9.0 * R->w[i] + 1.0 / 3.0 * R->k2u[i] +
                               4.0 / 9.0 * R->k3u[i]);
    R->w1[i] = R->w[i] + he * (2.0 / 9.0 * R->acc[i] + 1.0 / 3.0 * R->k2w[i] +
                               4.0 / 9.0 * R->k3w[i]);
  }
  ANCF_CALL(rk_project(R, t1, err));
  ANCF_CALL(rk_rate(R, t1, R->u1, R->w1, R->acc1, R->lambda1, err));
  a->error = rk_error_norm(R, he);
  return ANCF_OK;
}

static void rk_accept(void *method, double t1, double he, int iterations) {
  (void)t1, (void)he, (void)iterations;
  rk_run *R = method;
  size_t n = (size_t)R->n * sizeof(double);
  memcpy(R->u, R->u1, n);
  memcpy(R->w, R->w1, n);
  memcpy(R->acc, R->acc1, n);
  if (R->m)
    memcpy(R->lambda, R->lambda1, (size_t)R->m * sizeof(double));
}

static void rk_reject(void *method) {
  rk_run *R = method;
  /* the stages of a nonlinear scene left the matrix factored elsewhere;
   * the next step's stages factor their own */
  (void)R;
}

/* A checkpoint block: u, w, acc [n] (k1 of the next step), lambda [m],
 * and with nonlinear joints the matrix whose full factorization chose the
 * pivots (a restart factors it in full first, so that its
 * refactorizations are the uninterrupted run's bit for bit). */
static size_t rk_checkpoint_bytes(void *method) {
  rk_run *R = method;
  size_t nz = R->values_full ? (size_t)R->S->A.nnz : 0;
  return (3 * (size_t)R->n + (size_t)R->m + nz) * sizeof(double);
}

static void rk_checkpoint_write(void *method, unsigned char *p) {
  rk_run *R = method;
  size_t n = (size_t)R->n * sizeof(double);
  memcpy(p, R->u, n);
  memcpy(p + n, R->w, n);
  memcpy(p + 2 * n, R->acc, n);
  memcpy(p + 3 * n, R->lambda, (size_t)R->m * sizeof(double));
  if (R->values_full)
    memcpy(p + 3 * n + (size_t)R->m * sizeof(double), R->values_full,
           (size_t)R->S->A.nnz * sizeof(double));
}

static int rk_checkpoint_read(void *method, double t, const unsigned char *p,
                              size_t bytes, ancf_error *err) {
  rk_run *R = method;
  if (bytes != rk_checkpoint_bytes(R))
    return ancf_fail(err, ANCF_ERR_INPUT,
                     "--restart: the checkpoint's explicit Runge-Kutta state "
                     "does not fit this model");
  size_t n = (size_t)R->n * sizeof(double);
  memcpy(R->u, p, n);
  memcpy(R->w, p + n, n);
  memcpy(R->acc, p + 2 * n, n);
  memcpy(R->lambda, p + 3 * n, (size_t)R->m * sizeof(double));
  if (R->values_full) {
    /* the pivots of the uninterrupted run; every stage refactors */
    memcpy(R->S->values, p + 3 * n + (size_t)R->m * sizeof(double),
           (size_t)R->S->A.nnz * sizeof(double));
    memcpy(R->values_full, R->S->values,
           (size_t)R->S->A.nnz * sizeof(double));
    return ancf_lu_factor(R->S->lu, R->S->values, err);
  }
  /* the matrix as the uninterrupted run has it: factored at u */
  ancf_constraint_set_update(R->d->cs, R->u, t);
  return rk_factor(R, err);
}

static void rk_failure_hint(void *method, char *buf, size_t size) {
  (void)method;
  snprintf(buf, size,
           "a smaller h (an explicit method is stable only for h below "
           "about 2.5 / the highest natural frequency), adaptive: true, or "
           "generalized_alpha for a stiff scene");
}

static const ancf_step_method rk_method = {
    .name = "explicit Runge-Kutta",
    .solver = "explicit_rk",
    .order = 2, /* the embedded solution's: the error estimate's exponent */
    .create = rk_create,
    .destroy = rk_destroy,
    .initial = rk_initial,
    .state = rk_state,
    .step = rk_step,
    .accept = rk_accept,
    .reject = rk_reject,
    .trial_state = rk_trial_state,
    .checkpoint_bytes = rk_checkpoint_bytes,
    .checkpoint_write = rk_checkpoint_write,
    .checkpoint_read = rk_checkpoint_read,
    .failure_hint = rk_failure_hint,
};

/* `ancf bench` (stepper.h): adaptive, rtol 1e-4 ... 1e-9, with h_min =
 * 1e-3 of the output interval: on a stiff scene the step falls to its
 * stability limit, and the run then stops there at once (marked failed)
 * instead of taking millions of steps (at 1e-4 the 6x4 double shell
 * pendulum ran 235 s per point; the rigid double pendulum's steps stay
 * above 4e-5 s = 4e-3 of its output interval). */
static int rk_bench_sweep(const void *config, ancf_bench_sweep *runs,
                          int max) {
  const rk_config *c = config;
  char h_min[128];
  snprintf(h_min, sizeof h_min, "solver.explicit_rk.h_min=%.17g",
           1e-3 * c->base.times.output_interval);
  return ancf_stepper_bench_tolerances(&c->base, "explicit_rk adaptive",
                                       h_min, 1, 4, 9, runs, max);
}

/* The reference of a dynamic sweep (bench.c): fixed h0/4, h0/8, h0/16
 * (h0 the case's h), order 3 (a failed or unstable run, as on stiff
 * scenes, rejects it). */
static int rk_bench_reference(const void *config, ancf_bench_sweep runs[3],
                              int *order) {
  const rk_config *c = config;
  *order = 3;
  return ancf_stepper_bench_reference(&c->base, 4, NULL, NULL, runs);
}

const ancf_solver_type ancf_explicit_rk_solver = {
    .name = "explicit_rk",
    .flags = ANCF_SOLVER_DYNAMIC | ANCF_SOLVER_NEEDS_MASS |
             ANCF_SOLVER_HANDLES_JOINTS | ANCF_SOLVER_MULTIPLIERS_IN_MATRIX |
             ANCF_SOLVER_HANDLES_CONTACT,
    .memory_per_entry = 80.0,
    .memory_per_coordinate = 256.0,
    .option_keys = rk_keys,
    .configure = rk_configure,
    .free_config = rk_free_config,
    .run = ancf_stepper_run,
    .bench_sweep = rk_bench_sweep,
    .bench_reference = rk_bench_reference};
