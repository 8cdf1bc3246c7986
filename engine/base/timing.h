/* timing.h - wall-clock timers and call counters of a run (summary.json's
 * "timings", docs/performance.md).
 *
 * CLOCK_MONOTONIC, read once before and once after a whole assembly or
 * linear-solver call (never per element: two clock reads cost ~50 ns, a
 * beam force ~0.3 us), so the overhead stays below 0.1% of a step.
 */
#ifndef ANCF_TIMING_H
#define ANCF_TIMING_H

#include <time.h>

typedef struct ancf_timer {
  double seconds;
  long calls;
} ancf_timer;

typedef struct ancf_timings {
  /* element loops of residual assemblies (gather, kernel, scatter);
   * calls = element evaluations */
  ancf_timer element_forces;
  /* element loops of Jacobian assemblies; calls = element evaluations
   * (finite_difference: one per element, of 2 ndof + 1 force calls) */
  ancf_timer element_jacobians;
  ancf_timer residual_assembly;  /* whole ancf_assembly_static_residual     */
  ancf_timer jacobian_assembly;  /* whole ancf_assembly_static_jacobian     */
  ancf_timer symbolic;           /* ordering + symbolic analysis            */
  ancf_timer numeric;            /* numeric factorizations (and refactors)  */
  ancf_timer solves;             /* triangular solves                       */
  int linear_timed;              /* 0: the linear solver is SUNDIALS' own   */
  int linear_solver;             /* the ancf_linear_solver in use (sparse.h) */
  /* entries of the last factorization (L + U; CHOLMOD: L), the memory a
   * triangular solve reads; 0 if unknown */
  double factor_entries;
  /* CHOLMOD: factorizations done by its LU fallback (matrices that were
   * not positive definite, and those until Cholesky is tried again) */
  long fallback_factorizations;
  /* the force elements and contacts of residual and Jacobian assemblies
   * (inside residual_assembly and jacobian_assembly); calls = assemblies */
  ancf_timer force_elements;
  /* the inertia of the static tangent at every converged step (its
   * equilibration, factorization and solves, engine/linalg/inertia.h);
   * calls = steps checked */
  ancf_timer inertia;
} ancf_timings;

static inline double ancf_clock(void) {
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static inline void ancf_timer_add(ancf_timer *t, double start, long calls) {
  t->seconds += ancf_clock() - start;
  t->calls += calls;
}

#endif
