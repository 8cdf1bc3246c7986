/* test_util.h - what the element tests share: a seeded PRNG (splitmix64),
 * vector norms, finiteness, printed checks that count failures, and a
 * rotation matrix for rigid-motion tests. */
#ifndef ANCF_TEST_UTIL_H
#define ANCF_TEST_UTIL_H

#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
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

/* y = blockdiag(Q) x over n 3-blocks (a rigid turn of coordinates or
 * forces); y and x may not overlap. */
static inline void turn_blocks(const double Q[9], const double *x, int n,
                               double *y) {
  for (int b = 0; b < n; ++b)
    for (int i = 0; i < 3; ++i) {
      double v = 0.0;
      for (int j = 0; j < 3; ++j) v += Q[3 * i + j] * x[3 * b + j];
      y[3 * b + i] = v;
    }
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

/* The shell tests' element: E = 2e3, rho = 1, thickness t, nu, bending:
 * exact if exact (with its edge coupling, beta = 10, if coupling), its
 * reference from e0 into data (T->data_size bytes); exits on failure. */
static inline void shell_test_init(const ancf_element_type *T, void *data,
                                   const double *e0, double t, double nu,
                                   int exact, int coupling) {
  ancf_element_params p;
  memset(&p, 0, sizeof p);
  p.E = 2.0e3;
  p.nu = nu;
  p.thickness = t;
  p.rho = 1.0;
  p.bending_exact = exact;
  p.edge_coupling = coupling;
  p.edge_penalty = 10.0;
  ancf_error err = {0, ""};
  if (T->init_reference(data, e0, &p, &err) != ANCF_OK) {
    fprintf(stderr, "init_reference failed: %s\n", err.message);
    exit(1);
  }
}

/* A smooth large deformation of 3-space (the shell tests' states):
 * stretch (l1, l2) and shear g in the xy plane, roll about the y axis onto
 * radius rho (the x direction; the reference normal z goes towards the
 * axis), then rotate by Q and translate by c. */
typedef struct shell_deformation {
  double l1, l2, g, rho, Q[9], c[3];
} shell_deformation;

static inline void shell_deform(const shell_deformation *m, const double X[3],
                                double y[3]) {
  const double u = m->l1 * X[0] + m->g * X[1], v = m->l2 * X[1];
  const double R = m->rho - X[2];
  const double p[3] = {R * sin(u / m->rho), v, m->rho - R * cos(u / m->rho)};
  for (int i = 0; i < 3; ++i)
    y[i] = m->c[i] + m->Q[3 * i] * p[0] + m->Q[3 * i + 1] * p[1] +
           m->Q[3 * i + 2] * p[2];
}

/* A node [r, r_xi, r_eta] (9 values) mapped by the deformation: its
 * position, and its gradients by central differences of the map (step
 * 1e-6 along each). */
static inline void shell_deform_node(const shell_deformation *m,
                                     const double *x0, double *x) {
  shell_deform(m, x0, x);
  for (int gd = 1; gd <= 2; ++gd) {
    double xp[3], xm[3], yp[3], ym[3];
    const double h = 1e-6;
    for (int j = 0; j < 3; ++j) {
      xp[j] = x0[j] + h * x0[3 * gd + j];
      xm[j] = x0[j] - h * x0[3 * gd + j];
    }
    shell_deform(m, xp, yp);
    shell_deform(m, xm, ym);
    for (int j = 0; j < 3; ++j) x[3 * gd + j] = (yp[j] - ym[j]) / (2 * h);
  }
}

/* Stretch 0.7 .. 1.4, shear up to 0.3, roll radius 0.6 .. 3 sizes, a turn
 * of 90 .. 180 degrees, a translation of up to one size. */
static inline void shell_random_deformation(prng *g, double size,
                                            shell_deformation *m) {
  m->l1 = 1.05 + 0.35 * prng_uniform(g);
  m->l2 = 1.05 + 0.35 * prng_uniform(g);
  m->g = 0.3 * prng_uniform(g);
  m->rho = size * (1.8 + 1.2 * prng_uniform(g));
  const double axis[3] = {prng_uniform(g), prng_uniform(g),
                          prng_uniform(g) + 0.1};
  rotation(axis, 2.36 + 0.78 * prng_uniform(g), m->Q);
  for (int i = 0; i < 3; ++i) m->c[i] = size * prng_uniform(g);
}

#endif
