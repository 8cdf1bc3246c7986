/* test_util.h - what the element tests share: a seeded PRNG (splitmix64),
 * vector norms, finiteness, printed checks that count failures, and a
 * rotation matrix for rigid-motion tests. */
#ifndef ANCF_TEST_UTIL_H
#define ANCF_TEST_UTIL_H

#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <time.h>

#include "elements/element.h"


typedef struct prng { uint64_t state; } prng;

/* splitmix64, mapped to [-1, 1). */
static inline double prng_uniform(prng *g) {
  uint64_t z = (g->state += 0x9E3779B97F4A7C15ull);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  z ^= z >> 31;
  return 2.0 * ((double)(z >> 11) * (1.0 / 9007199254740992.0)) - 1.0;
}

static inline double norm(const double *v, int n) {
  double s = 0.0;
  for (int i = 0; i < n; ++i) s += v[i] * v[i];
  return sqrt(s);
}

static inline double diff_norm(const double *u, const double *v, int n) {
  double s = 0.0;
  for (int i = 0; i < n; ++i) s += (u[i] - v[i]) * (u[i] - v[i]);
  return sqrt(s);
}

static inline int all_finite(const double *v, int n) {
  for (int i = 0; i < n; ++i)
    if (!isfinite(v[i])) return 0;
  return 1;
}

/* Prints one check and counts a failure when !(value <= tol). */
static inline void check(int *failures, const char *what, double value, double tol) {
  int ok = value <= tol;
  printf("  [%s] %-58s %10.3e (tol %.0e)\n", ok ? "ok" : "FAIL", what, value,
         tol);
  if (!ok) ++*failures;
}

static inline void check_true(int *failures, const char *what, int ok) {
  printf("  [%s] %s\n", ok ? "ok" : "FAIL", what);
  if (!ok) ++*failures;
}

/* Rotation matrix (row-major) about unit axis n by angle t (Rodrigues). */
static inline void rotation(const double axis[3], double t, double Q[9]) {
  double n[3], len = norm(axis, 3);
  for (int k = 0; k < 3; ++k) n[k] = axis[k] / len;
  double c = cos(t), s = sin(t);
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) Q[3 * i + j] = (1 - c) * n[i] * n[j] + (i == j ? c : 0.0);
  Q[1] -= s * n[2]; Q[2] += s * n[1];
  Q[3] += s * n[2]; Q[5] -= s * n[0];
  Q[6] -= s * n[1]; Q[7] += s * n[0];
}

static inline double seconds_now(void) {
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

/* Per-call times (us) of energy, force and force + Jacobian of an element at
 * state e (perturbed by 1e-12 per call so nothing is hoisted): the best of
 * `batches` batches of `reps` calls (robust against a loaded machine).
 * Printed for information; never a pass criterion. */
static inline void element_kernel_times(const ancf_element_type *T,
                                        const void *data, double *e, int reps,
                                        int batches, double us[3]) {
  double *f = malloc((size_t)T->ndof * sizeof *f);
  double *K = malloc((size_t)T->ndof * (size_t)T->ndof * sizeof *K);
  double U, sink = 0.0;
  us[0] = us[1] = us[2] = INFINITY;
  for (int b = 0; f && K && b < batches; ++b) {
    double t0 = seconds_now();
    for (int r = 0; r < reps; ++r) {
      e[0] += 1e-12;
      T->energy(data, e, &U);
      sink += U;
    }
    double t1 = seconds_now();
    for (int r = 0; r < reps; ++r) {
      e[0] += 1e-12;
      T->elastic_force(data, e, f);
      sink += f[3];
    }
    double t2 = seconds_now();
    for (int r = 0; r < reps; ++r) {
      e[0] += 1e-12;
      T->elastic_jacobian(data, e, f, K);
      sink += K[17];
    }
    double t3 = seconds_now();
    us[0] = fmin(us[0], 1e6 * (t1 - t0) / reps);
    us[1] = fmin(us[1], 1e6 * (t2 - t1) / reps);
    us[2] = fmin(us[2], 1e6 * (t3 - t2) / reps);
  }
  if (!isfinite(sink))
    printf("  (timing sink not finite)\n");
  free(f);
  free(K);
}

#endif
