/* lu_cholmod.c - the CHOLMOD back end of ancf_lu (ops table:
 * lu_backend.h), with an LU fallback for matrices that are not positive
 * definite; only in builds with ANCF_WITH_CHOLMOD (its Supernodal module
 * is GPL-2+, third_party_notes.md), else this file defines nothing and the
 * registry in lu.c holds NULL for it.
 *
 * Computes: L L^T of a symmetric iteration matrix from its upper triangle
 * (the caller's full symmetric pattern, stype = 1), and solves A x = b
 * with it; a matrix that is not positive definite is factored and solved
 * by an LU (UMFPACK if compiled in, else KLU) made through the public
 * ancf_lu_create (this file depends on lu.h only, not on another back
 * end's internals).
 * Algorithm: CHOLMOD (Y. Chen, T. A. Davis, W. W. Hager, S. Rajamanickam,
 * "Algorithm 887: CHOLMOD, supernodal sparse Cholesky factorization and
 * update/downdate", ACM TOMS 35(3), 2008): fill-reducing ordering and
 * symbolic analysis once (cholmod_l_analyze), then supernodal numeric
 * factorizations (simplicial on small or very sparse matrices, L L^T
 * there too: final_ll); every call single-threaded (the OpenMP bracket
 * below). Cholesky stops at the first non-positive pivot
 * (quick_return_if_not_posdef); the LU then takes over, and Cholesky is
 * tried again after 8 LU factorizations, the gap doubling after each
 * failed try (lu_cholmod_factor).
 * Known limits: symmetric matrices only (no multipliers, no follower
 * loads: ancf_lu_choose refuses the rest); the values of the lower
 * triangle are not read, so an unsymmetric matrix would be factored as
 * the symmetric one of its upper triangle, silently; a failed Cholesky
 * try costs a partial factorization; a singular matrix's column is named
 * only when the fallback is KLU.
 */
#include "engine/linalg/blas.h"
#include "engine/linalg/lu_backend.h"

#ifdef ANCF_WITH_CHOLMOD

#include <cholmod.h>
#include <stdlib.h>
#include <string.h>

typedef struct lu_cholmod {
  const ancf_csc *A;      /* the caller's pattern (outlives the solver)   */
  ancf_timings *timings;  /* the caller's record, or NULL: counts the
                           * fallback_factorizations */
  /* CHOLMOD: supernodal Cholesky of the upper triangle */
  cholmod_common cc;
  int cc_started;
  cholmod_sparse chA;          /* the caller's arrays, stype = 1 (upper)  */
  cholmod_factor *chL;
  cholmod_dense *chX, *chY, *chE; /* reused by cholmod_l_solve2        */
  /* after a matrix that is not positive definite: the LU that takes over
   * (on_lu), and Cholesky is tried again after retry_gap LU factorizations
   * (the gap doubles after each failed try, so a long indefinite stretch,
   * e.g. past a snap, costs few wasted partial factorizations) */
  ancf_lu *fallback;
  int on_lu;
  long lu_since_try, retry_gap;
} lu_cholmod;

/* Every CHOLMOD call runs with OpenMP's parallel regions off
 * (ancf_openmp_serial_begin, blas.h: why). */

static void lu_cholmod_destroy(void *state) {
  lu_cholmod *k = state;
  if (k->cc_started) {
    cholmod_l_free_factor(&k->chL, &k->cc);
    cholmod_l_free_dense(&k->chX, &k->cc);
    cholmod_l_free_dense(&k->chY, &k->cc);
    cholmod_l_free_dense(&k->chE, &k->cc);
    cholmod_l_finish(&k->cc);
  }
  ancf_lu_free(k->fallback);
  free(k);
}

static int cholmod_analyze_pattern(lu_cholmod *k, ancf_error *err) {
  const ancf_csc *A = k->A;
  cholmod_l_start(&k->cc);
  k->cc_started = 1;
  k->cc.print = 0; /* failures are reported through ancf_error */
  /* stop at the first non-positive pivot: the LU takes over then */
  k->cc.quick_return_if_not_posdef = 1;
  /* L L^T also where CHOLMOD factors simplicially (small or very sparse
   * matrices): its default there is L D L^T without pivoting, which would
   * factor an indefinite matrix without the stability of a pivoting LU */
  k->cc.final_ll = 1;
  cholmod_sparse *S = &k->chA;
  S->nrow = S->ncol = (size_t)A->n;
  S->nzmax = (size_t)A->nnz;
  S->p = A->colptr;
  S->i = A->rowind;
  S->stype = 1; /* symmetric: only the upper triangle is read */
  S->itype = CHOLMOD_LONG;
  S->xtype = CHOLMOD_PATTERN;
  S->dtype = CHOLMOD_DOUBLE;
  S->sorted = 1;
  S->packed = 1;
  /* The fill-reducing ordering, by measurement on the plates of cases/peers
   * (docs/performance.md, "Orderings"): CHOLMOD's default (AMD, and METIS
   * as well when AMD's fill is large) up to 64x64 shells, where METIS alone
   * gave up to 4 % more entries and NESDIS (METIS nested dissection with
   * constrained minimum degree) 5-10 % fewer at the same factorization
   * time; from 128x128 shells (1e5 unknowns) NESDIS, whose 5 % fewer
   * entries made each numeric factorization 16 % faster (4.58 s against
   * 5.43 s for two), for a symbolic analysis 0.5 s longer, once. */
  if (A->n >= 100000) {
    k->cc.nmethods = 1;
    k->cc.method[0].ordering = CHOLMOD_NESDIS;
  }
  int omp = ancf_openmp_serial_begin();
  k->chL = cholmod_l_analyze(S, &k->cc);
  ancf_openmp_serial_end(omp);
  if (!k->chL)
    return ancf_fail(err, ANCF_ERR_SOLVE,
                     "CHOLMOD symbolic analysis failed (status %d)",
                     k->cc.status);
  return ANCF_OK;
}

static int lu_cholmod_create(const ancf_csc *A, ancf_timings *timings,
                             void **state, ancf_error *err) {
  *state = NULL;
  lu_cholmod *k = calloc(1, sizeof *k);
  if (!k)
    return ancf_fail(err, ANCF_ERR_MEMORY, "out of memory");
  k->A = A;
  k->timings = timings;
  int rc = cholmod_analyze_pattern(k, err);
  if (rc != ANCF_OK) {
    lu_cholmod_destroy(k);
    return rc;
  }
  *state = k;
  return ANCF_OK;
}

/* Cholesky of the upper triangle: ANCF_OK, 1 if the matrix is not positive
 * definite, or a failure. */
static int cholmod_try(lu_cholmod *k, double *v, ancf_error *err) {
  k->chA.x = v;
  k->chA.xtype = CHOLMOD_REAL;
  int omp = ancf_openmp_serial_begin();
  int ok = cholmod_l_factorize(&k->chA, k->chL, &k->cc);
  ancf_openmp_serial_end(omp);
  if (ok && k->cc.status == CHOLMOD_OK)
    return ANCF_OK;
  if (k->cc.status == CHOLMOD_NOT_POSDEF)
    return 1;
  return ancf_fail(err, ANCF_ERR_SOLVE,
                   "the iteration matrix could not be factored (CHOLMOD "
                   "status %d%s)",
                   k->cc.status,
                   k->cc.status == CHOLMOD_OUT_OF_MEMORY ? ": out of memory"
                                                         : "");
}

#define CHOLMOD_RETRY_GAP 8 /* LU factorizations before Cholesky again */

/* A matrix that is not positive definite (an unstable equilibrium, a
 * compressed structure past buckling, a step too long for the mass term to
 * dominate a negative stiffness) is factored by the LU that `auto` would
 * pick without symmetry; Cholesky is tried again later (see on_lu). */
static int lu_cholmod_factor(void *state, double *v, ancf_error *err) {
  lu_cholmod *k = state;
  if (k->on_lu && ++k->lu_since_try < k->retry_gap) {
    if (k->timings)
      k->timings->fallback_factorizations++;
    return ancf_lu_factor(k->fallback, v, err);
  }
  int rc = cholmod_try(k, v, err);
  if (rc == ANCF_OK) {
    k->on_lu = 0;
    return ANCF_OK;
  }
  if (rc != 1)
    return rc;
  if (k->on_lu) {
    k->retry_gap *= 2; /* the try failed: wait longer next time */
  } else if (!k->fallback) {
    int kind = ancf_lu_available(ANCF_LINEAR_UMFPACK) ? ANCF_LINEAR_UMFPACK
                                                      : ANCF_LINEAR_KLU;
    ANCF_CALL(ancf_lu_create(k->A, kind, NULL, &k->fallback, err));
    k->retry_gap = CHOLMOD_RETRY_GAP;
  }
  k->on_lu = 1;
  k->lu_since_try = 0;
  if (k->timings)
    k->timings->fallback_factorizations++;
  return ancf_lu_factor(k->fallback, v, err);
}

static int cholmod_solve_in_place(lu_cholmod *k, double *b, ancf_error *err) {
  cholmod_dense B;
  memset(&B, 0, sizeof B);
  B.nrow = B.nzmax = B.d = (size_t)k->A->n;
  B.ncol = 1;
  B.x = b;
  B.xtype = CHOLMOD_REAL;
  B.dtype = CHOLMOD_DOUBLE;
  int omp = ancf_openmp_serial_begin();
  int ok = cholmod_l_solve2(CHOLMOD_A, k->chL, &B, NULL, &k->chX, NULL,
                            &k->chY, &k->chE, &k->cc);
  ancf_openmp_serial_end(omp);
  if (!ok)
    return ancf_fail(err, ANCF_ERR_SOLVE, "CHOLMOD solve failed (status %d)",
                     k->cc.status);
  memcpy(b, k->chX->x, (size_t)k->A->n * sizeof *b);
  return ANCF_OK;
}

static int lu_cholmod_solve(void *state, double *b, ancf_error *err) {
  lu_cholmod *k = state;
  return k->on_lu ? ancf_lu_solve(k->fallback, b, err)
                  : cholmod_solve_in_place(k, b, err);
}

static double lu_cholmod_factor_entries(const void *state) {
  const lu_cholmod *k = state;
  /* supernodal: the dense supernode blocks a solve reads */
  return k->on_lu           ? ancf_lu_factor_entries(k->fallback)
         : !k->chL          ? 0.0
         : k->chL->is_super ? (double)k->chL->xsize
                            : k->cc.lnz;
}

/* Cholesky has no pivots to keep: 1, or the fallback LU's answer */
static int lu_cholmod_last_was_full(const void *state) {
  const lu_cholmod *k = state;
  return k->on_lu ? ancf_lu_last_was_full(k->fallback) : 1;
}

static long lu_cholmod_singular_column(const void *state) {
  const lu_cholmod *k = state;
  return k->on_lu ? ancf_lu_singular_column(k->fallback) : -1;
}

const ancf_lu_backend ancf_lu_backend_cholmod = {
    .kind = ANCF_LINEAR_CHOLMOD,
    .name = "cholmod",
    .create = lu_cholmod_create,
    .factor = lu_cholmod_factor,
    .solve = lu_cholmod_solve,
    .destroy = lu_cholmod_destroy,
    .factor_entries = lu_cholmod_factor_entries,
    .last_was_full = lu_cholmod_last_was_full,
    .singular_column = lu_cholmod_singular_column,
};

#endif /* ANCF_WITH_CHOLMOD */
