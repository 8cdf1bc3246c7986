/* test_stepper.c - the time-stepping driver (engine/solvers/stepper.h)
 * against closed-form motions.
 *
 * 1. Local error estimate of generalized-alpha (ga_error_estimate) against
 *    the true local error of a closed-form motion: a rigid body on a
 *    revolute joint about z, no gravity, spinning at omega = 2 pi rad/s.
 *    Its exact motion from any state on the joint is a rotation about the
 *    axis at the state's angular velocity, so the true local error of a
 *    step from (u_n, w_n) is u_n+1 - R_z(omega_n h) u_n (omega_n from the
 *    frame vectors a, b: (a x a' + b x b')_z / (|a_xy|^2 + |b_xy|^2)). In
 *    the same weighted RMS norm (atol 1, rtol 1e-14: the plain RMS over the
 *    12 coordinates), after 50 steps (the start-up of abar, whose O(h)
 *    initial error the relation damps by rho_inf per step), the ratio
 *    estimate / true error must lie within [0.5, 2] at every step, for
 *    rho_inf 0.9 and 0.5 and h = 1/400 ... 1/100 of the period: the
 *    estimate is asymptotically exact (its derivation in
 *    generalized_alpha.c), and its O(h) relative deviation is below 1/2 at
 *    these steps (measured: within 0.2 %). Also: the estimate scales as
 *    h^3 (the observed order of its mean between h and 2h within
 *    [2.7, 3.3]). Not at h = 1/50 of the period with rho_inf 0.9: there
 *    the index-3 method itself drifts off the joint's velocity constraint
 *    (|Phi_q v| grows to 0.16 m/s over 3 s, also before the driver), and
 *    the estimate follows that motion, not the exact one.
 * 2. Events: a free rigid body falling from rest under g = 9.81 m/s^2, the
 *    event "z of its origin = -d" (d = 0.3 m) at t* = sqrt(2 d / g) =
 *    0.247333... s. Terminal: generalized-alpha (whose constant-
 *    acceleration motion is exact) and IDA stop there, t within 1e-9 s of
 *    t* (the driver's bracket is 1e-10 h; IDA's root finding to its own
 *    tolerance, 1e-9 s allowed), and st.stop_reason names the event.
 *    Non-terminal: generalized-alpha lands a step on t* (within 1e-9 s) and
 *    runs on to t_end.
 *
 * Usage: test_stepper (no arguments).
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "engine/case/case.h"
#include "engine/solvers/stepper.h"
#include "test_util.h"

/* ---- a solver io that writes nothing and records the accepted steps ---- */

typedef struct recorder {
  int n;                /* free coordinates                               */
  int max, count;
  double *t, *h, *u, *w, *err;
  int stopped;          /* 1: the io was asked to stop                     */
} recorder;

static void rec_begin(void *ctx, double t_end, int mono) {
  (void)ctx, (void)t_end, (void)mono;
}
static int rec_step(void *ctx, long step, double t, const double *q,
                    const double *v, const double *lambda,
                    const ancf_monitors *mon, int newton, ancf_error *err) {
  (void)ctx, (void)step, (void)t, (void)q, (void)v, (void)lambda, (void)mon;
  (void)newton, (void)err;
  return ANCF_OK;
}
static int rec_due(void *ctx, double t) {
  (void)ctx, (void)t;
  return 0;
}
static int rec_interrupted(void *ctx) {
  (void)ctx;
  return 0;
}
static const char *rec_name(void *ctx) {
  (void)ctx;
  return "none";
}
static void rec_monitor(void *ctx, double t, double he, const double *u,
                        const double *w, double error) {
  recorder *R = ctx;
  if (R->count >= R->max)
    return;
  int k = R->count++;
  R->t[k] = t;
  R->h[k] = he;
  R->err[k] = error;
  memcpy(R->u + (size_t)k * R->n, u, (size_t)R->n * sizeof *u);
  memcpy(R->w + (size_t)k * R->n, w, (size_t)R->n * sizeof *w);
}

static void rec_io(recorder *R, ancf_solver_io *io) {
  memset(io, 0, sizeof *io);
  io->ctx = R;
  io->begin = rec_begin;
  io->step = rec_step;
  io->checkpoint_due = rec_due;
  io->interrupted = rec_interrupted;
  io->interrupt_name = rec_name;
  io->step_monitor = rec_monitor;
}

static int rec_alloc(recorder *R, int n, int max) {
  memset(R, 0, sizeof *R);
  R->n = n;
  R->max = max;
  R->t = malloc((size_t)max * sizeof(double));
  R->h = malloc((size_t)max * sizeof(double));
  R->err = malloc((size_t)max * sizeof(double));
  R->u = malloc((size_t)max * (size_t)n * sizeof(double));
  R->w = malloc((size_t)max * (size_t)n * sizeof(double));
  return R->t && R->h && R->err && R->u && R->w;
}

static void rec_free(recorder *R) {
  free(R->t);
  free(R->h);
  free(R->err);
  free(R->u);
  free(R->w);
}

/* ---- 1. the error estimate against the true local error ---------------- */

static const char spinning_body[] =
    "case: spinning_body\n"
    "bodies:\n"
    "  - {name: disk, type: rigid_body, mass: 1, center_of_mass: [0.5, 0, 0],\n"
    "     inertia: [0.1, 0.1, 0.1], origin: [0, 0, 0]}\n"
    "joints:\n"
    "  - {type: revolute, name: axle, at: {body: disk, local: [0, 0, 0]},\n"
    "     to: ground, axis: [0, 0, 1]}\n"
    "initial_conditions:\n"
    "  - {body: disk, velocity: [0, 0, 0], angular_velocity: [0, 0, "
    "6.283185307179586],\n"
    "     center: [0, 0, 0]}\n"
    "solver:\n"
    "  type: generalized_alpha\n"
    "  t_end: 3\n"
    "  output_interval: 1\n"
    "  generalized_alpha: {rtol: 1e-14, atol_position: 1, atol_gradient: 1,\n"
    "                      tolerance: 1e-12}\n"
    "output: {vtk: false}\n";

/* The exact motion from (u, w) over h: every coordinate vector (the origin
 * r at the axle stays, a, b, c) turned about z by omega h. */
static void spin_exact(const double *u, const double *w, double h,
                       double *out) {
  double num = 0.0, den = 0.0;
  for (int v = 1; v <= 2; v++) { /* a, b */
    const double *x = u + 3 * v, *xd = w + 3 * v;
    num += x[0] * xd[1] - x[1] * xd[0];
    den += x[0] * x[0] + x[1] * x[1];
  }
  double th = num / den * h, c = cos(th), s = sin(th);
  for (int v = 0; v < 4; v++) {
    const double *x = u + 3 * v;
    out[3 * v] = c * x[0] - s * x[1];
    out[3 * v + 1] = s * x[0] + c * x[1];
    out[3 * v + 2] = x[2];
  }
}

/* One run at rho_inf, h: checks the ratio band, returns the mean estimate
 * over the steps after the start-up (for the order). */
static double spin_run(int *failures, double rho, double h) {
  char s1[64], s2[64];
  snprintf(s1, sizeof s1, "solver.generalized_alpha.rho_inf=%.17g", rho);
  snprintf(s2, sizeof s2, "solver.generalized_alpha.h=%.17g", h);
  const char *sets[2] = {s1, s2};
  ancf_case *c;
  ancf_error err;
  if (ancf_case_load_text_sets("spinning_body.yaml", spinning_body,
                               strlen(spinning_body), sets, 2, &c,
                               &err) != ANCF_OK) {
    printf("  case: %s\n", err.message);
    ++*failures;
    return NAN;
  }
  int n = c->scene->ndof, steps = (int)floor(3.0 / h + 0.5);
  recorder R;
  ancf_solver_io io;
  double mean = NAN;
  if (n != 12 || !rec_alloc(&R, n, steps + 10)) {
    check_true(failures, "12 free coordinates, memory", 0);
    ancf_case_free(c);
    return NAN;
  }
  rec_io(&R, &io);
  ancf_run_stats st;
  memset(&st, 0, sizeof st);
  int rc = ancf_stepper_run(c->scene, c->solver_config, &c->numerics, &io,
                            &st, &err);
  if (rc != ANCF_OK) {
    printf("  run: %s\n", err.message);
    ++*failures;
  } else {
    double lo = INFINITY, hi = 0.0, sum = 0.0;
    int count = 0;
    for (int k = 50; k < R.count; k++) {
      double ex[12], e2 = 0.0;
      spin_exact(R.u + (size_t)(k - 1) * n, R.w + (size_t)(k - 1) * n,
                 R.h[k], ex);
      for (int i = 0; i < n; i++) {
        double d = R.u[(size_t)k * n + i] - ex[i];
        e2 += d * d;
      }
      double truth = sqrt(e2 / n), ratio = R.err[k] / truth;
      lo = fmin(lo, ratio);
      hi = fmax(hi, ratio);
      sum += R.err[k];
      count++;
    }
    mean = sum / count;
    char what[120];
    snprintf(what, sizeof what,
             "rho %.1f h = T/%.0f: estimate/true in [0.5, 2] (%.6f..%.6f)",
             rho, 1.0 / h, lo, hi);
    check_true(failures, what, lo >= 0.5 && hi <= 2.0 && count > 0);
  }
  rec_free(&R);
  ancf_case_free(c);
  return mean;
}

/* ---- 2. events ------------------------------------------------------------ */

static const char falling_body[] =
    "case: falling_body\n"
    "bodies:\n"
    "  - {name: block, type: rigid_body, mass: 2, inertia: [0.1, 0.1, 0.1],\n"
    "     origin: [0, 0, 0]}\n"
    "loads:\n"
    "  - {type: gravity, value: [0, 0, -9.81], ramp: constant}\n"
    "solver:\n"
    "  type: generalized_alpha\n"
    "  t_end: 0.5\n"
    "  output_interval: 0.1\n"
    "  generalized_alpha: {h: 0.01}\n"
    "  ida: {rtol: 1e-10}\n"
    "output: {vtk: false}\n";

static double below_plane(void *ctx, double t, const double *u,
                          const double *w) {
  (void)t, (void)w;
  return u[2] + *(const double *)ctx; /* z of the origin + d */
}

static void event_run(int *failures, const char *solver, int terminal) {
  char s1[64];
  snprintf(s1, sizeof s1, "solver.type=%s", solver);
  const char *sets[1] = {s1};
  ancf_case *c;
  ancf_error err;
  if (ancf_case_load_text_sets("falling_body.yaml", falling_body,
                               strlen(falling_body), sets, 1, &c,
                               &err) != ANCF_OK) {
    printf("  case: %s\n", err.message);
    ++*failures;
    return;
  }
  const double d = 0.3, t_star = sqrt(2.0 * d / 9.81);
  ancf_event ev = {.name = "floor", .value = below_plane, .ctx = (void *)&d,
                   .direction = -1, .terminal = terminal};
  recorder R;
  ancf_solver_io io;
  if (!rec_alloc(&R, c->scene->ndof, 1000)) {
    ancf_case_free(c);
    ++*failures;
    return;
  }
  rec_io(&R, &io);
  ancf_run_stats st;
  memset(&st, 0, sizeof st);
  int rc = ancf_stepper_run_events(c->scene, c->solver_config, &c->numerics,
                                   &io, &ev, 1, &st, &err);
  char what[400];
  if (rc != ANCF_OK) {
    printf("  run: %s\n", err.message);
    ++*failures;
  } else if (terminal) {
    snprintf(what, sizeof what,
             "%s: terminal event, |t - t*| (t* = %.9f s; '%s')", solver,
             t_star, st.stop_reason);
    check(failures, what, fabs(st.t_reached - t_star), 1e-9);
    check_true(failures, "  stop_reason names the event",
               strstr(st.stop_reason, "event 'floor'") != NULL);
  } else {
    double best = INFINITY;
    for (int k = 0; k < R.count; k++)
      best = fmin(best, fabs(R.t[k] - t_star));
    snprintf(what, sizeof what, "%s: a step lands on the event", solver);
    check(failures, what, best, 1e-9);
    snprintf(what, sizeof what, "%s: non-terminal event, runs to t_end",
             solver);
    check(failures, what, fabs(st.t_reached - 0.5), 1e-12);
  }
  rec_free(&R);
  ancf_case_free(c);
}

int main(void) {
  int failures = 0;
  printf("generalized-alpha local error estimate (spinning body, T = 1 s)\n");
  const double rhos[2] = {0.9, 0.5};
  for (int r = 0; r < 2; r++) {
    double prev = NAN;
    for (int k = 0; k < 3; k++) {
      double h = 1.0 / (400.0 / (double)(1 << k));
      double mean = spin_run(&failures, rhos[r], h);
      if (k > 0) {
        double order = log(mean / prev) / log(2.0);
        char what[100];
        snprintf(what, sizeof what,
                 "rho %.1f: observed order of the estimate %.3f in [2.7, 3.3]",
                 rhos[r], order);
        check_true(&failures, what, order >= 2.7 && order <= 3.3);
      }
      prev = mean;
    }
  }
  printf("events (falling body, floor 0.3 m below)\n");
  event_run(&failures, "generalized_alpha", 1);
  event_run(&failures, "ida", 1);
  event_run(&failures, "generalized_alpha", 0);
  printf("%s: %d failure(s)\n", failures ? "FAILED" : "passed", failures);
  return failures ? 1 : 0;
}
