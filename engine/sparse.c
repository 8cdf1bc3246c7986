/* sparse.c - CSC pattern builder and a sparse LU wrapper, KLU or UMFPACK
 * (see sparse.h). */
#include "sparse.h"

#include <klu.h>
#ifdef ANCF_WITH_UMFPACK
#include <umfpack.h>
#endif
#include <stdlib.h>
#include <string.h>

static int cmp_key(const void *a, const void *b) {
  int64_t x = *(const int64_t *)a, y = *(const int64_t *)b;
  return (x > y) - (x < y);
}

int ancf_csc_build(int64_t n, int64_t npairs, const int64_t *rows,
                   const int64_t *cols, ancf_csc *A, int64_t *pos,
                   ancf_error *err) {
  memset(A, 0, sizeof *A);
  A->n = n;
  int64_t *keys = malloc((size_t)(npairs ? npairs : 1) * sizeof *keys);
  A->colptr = calloc((size_t)n + 1, sizeof(int64_t));
  if (!keys || !A->colptr) {
    free(keys);
    ancf_csc_free(A);
    return ancf_fail(err, ANCF_ERR_MEMORY, "out of memory (sparse pattern)");
  }
  for (int64_t k = 0; k < npairs; k++)
    keys[k] = cols[k] * n + rows[k];
  qsort(keys, (size_t)npairs, sizeof *keys, cmp_key);
  int64_t nu = 0;
  for (int64_t k = 0; k < npairs; k++)
    if (nu == 0 || keys[k] != keys[nu - 1])
      keys[nu++] = keys[k];
  A->nnz = nu;
  A->rowind = malloc((size_t)(nu ? nu : 1) * sizeof(int64_t));
  if (!A->rowind) {
    free(keys);
    ancf_csc_free(A);
    return ancf_fail(err, ANCF_ERR_MEMORY, "out of memory (sparse pattern)");
  }
  for (int64_t k = 0; k < nu; k++) {
    A->rowind[k] = keys[k] % n;
    A->colptr[keys[k] / n + 1]++;
  }
  for (int64_t c = 0; c < n; c++)
    A->colptr[c + 1] += A->colptr[c];
  for (int64_t k = 0; k < npairs; k++) {
    int64_t key = cols[k] * n + rows[k], lo = 0, hi = nu - 1;
    while (lo < hi) {
      int64_t mid = (lo + hi) / 2;
      if (keys[mid] < key)
        lo = mid + 1;
      else
        hi = mid;
    }
    pos[k] = lo;
  }
  free(keys);
  return ANCF_OK;
}

void ancf_csc_free(ancf_csc *A) {
  free(A->colptr);
  free(A->rowind);
  A->colptr = A->rowind = NULL;
}

struct ancf_lu {
  const ancf_csc *A;
  int kind;
  ancf_timings *timings;
  long factorizations;
  /* KLU */
  klu_l_common common;
  klu_l_symbolic *symbolic;
  klu_l_numeric *numeric;
#ifdef ANCF_WITH_UMFPACK
  /* UMFPACK */
  void *umf_symbolic, *umf_numeric;
  double control[UMFPACK_CONTROL], info[UMFPACK_INFO];
  SuiteSparse_long *umf_wi; /* [n]   workspace of umfpack_dl_wsolve     */
  double *umf_w;            /* [5n]                                      */
  double *umf_x;            /* [n]   solution (wsolve is not in place)   */
#endif
};

int ancf_lu_available(int kind) {
#ifdef ANCF_WITH_UMFPACK
  return kind == ANCF_LINEAR_KLU || kind == ANCF_LINEAR_UMFPACK;
#else
  return kind == ANCF_LINEAR_KLU;
#endif
}

int ancf_lu_create(const ancf_csc *A, int kind, ancf_timings *timings,
                   ancf_lu **out, ancf_error *err) {
  *out = NULL;
  if (!ancf_lu_available(kind))
    return ancf_fail(err, ANCF_ERR_INPUT,
                     "linear solver %d is not compiled in (build with "
                     "-DANCF_WITH_UMFPACK=ON for umfpack)",
                     kind);
  ancf_lu *k = calloc(1, sizeof *k);
  if (!k)
    return ancf_fail(err, ANCF_ERR_MEMORY, "out of memory");
  k->A = A;
  k->kind = kind;
  k->timings = timings;
  double t0 = ancf_clock();
  if (kind == ANCF_LINEAR_KLU) {
    klu_l_defaults(&k->common);
    k->symbolic = klu_l_analyze(A->n, A->colptr, A->rowind, &k->common);
    if (!k->symbolic) {
      long status = (long)k->common.status;
      free(k);
      return ancf_fail(err, ANCF_ERR_SOLVE,
                       "KLU symbolic analysis failed (status %ld)", status);
    }
  }
#ifdef ANCF_WITH_UMFPACK
  if (kind == ANCF_LINEAR_UMFPACK) {
    umfpack_dl_defaults(k->control);
    /* no iterative refinement: KLU does none either, and Newton corrects
     * the increments (measured: the same iterations per step) */
    k->control[UMFPACK_IRSTEP] = 0;
    /* the iteration matrices are structurally symmetric (element blocks,
     * joint rows and their transposes) with a strong diagonal: the
     * symmetric strategy (AMD on A + A', diagonal pivots preferred) gave
     * 1.8e6 instead of 3.8e6 entries in L + U and 3.9x fewer flops than
     * the automatic choice on the 32x32 plate (docs/performance.md) */
    k->control[UMFPACK_STRATEGY] = UMFPACK_STRATEGY_SYMMETRIC;
    size_t n = (size_t)A->n + 1;
    k->umf_wi = malloc(n * sizeof *k->umf_wi);
    k->umf_w = malloc(5 * n * sizeof *k->umf_w);
    k->umf_x = malloc(n * sizeof *k->umf_x);
    if (!k->umf_wi || !k->umf_w || !k->umf_x) {
      ancf_lu_free(k);
      return ancf_fail(err, ANCF_ERR_MEMORY, "out of memory (UMFPACK)");
    }
    SuiteSparse_long st =
        umfpack_dl_symbolic(A->n, A->n, A->colptr, A->rowind, NULL,
                            &k->umf_symbolic, k->control, k->info);
    if (st != UMFPACK_OK) {
      ancf_lu_free(k);
      return ancf_fail(err, ANCF_ERR_SOLVE,
                       "UMFPACK symbolic analysis failed (status %ld)",
                       (long)st);
    }
  }
#endif
  if (timings)
    ancf_timer_add(&timings->symbolic, t0, 1);
  *out = k;
  return ANCF_OK;
}

static int factor_klu(ancf_lu *k, double *v, ancf_error *err) {
  if (k->numeric) {
    if (klu_l_refactor(k->A->colptr, k->A->rowind, v, k->symbolic, k->numeric,
                       &k->common)) {
      /* the old pivot order may have become poor: check, refactor fully */
      klu_l_rcond(k->symbolic, k->numeric, &k->common);
      if (k->common.rcond > 1e-14)
        return ANCF_OK;
    }
    klu_l_free_numeric(&k->numeric, &k->common);
  }
  k->numeric = klu_l_factor(k->A->colptr, k->A->rowind, v, k->symbolic,
                            &k->common);
  if (!k->numeric)
    return ancf_fail(err, ANCF_ERR_SOLVE,
                     "the iteration matrix is singular (KLU status %ld)",
                     (long)k->common.status);
  return ANCF_OK;
}

int ancf_lu_factor(ancf_lu *k, const double *values, ancf_error *err) {
  double *v = (double *)values; /* neither KLU nor UMFPACK modifies A */
  k->factorizations++;
  double t0 = ancf_clock();
  int rc = ANCF_OK;
  if (k->kind == ANCF_LINEAR_KLU)
    rc = factor_klu(k, v, err);
#ifdef ANCF_WITH_UMFPACK
  if (k->kind == ANCF_LINEAR_UMFPACK) {
    if (k->umf_numeric)
      umfpack_dl_free_numeric(&k->umf_numeric);
    SuiteSparse_long st =
        umfpack_dl_numeric(k->A->colptr, k->A->rowind, v, k->umf_symbolic,
                           &k->umf_numeric, k->control, k->info);
    if (st != UMFPACK_OK)
      rc = ancf_fail(err, ANCF_ERR_SOLVE,
                     "the iteration matrix is singular (UMFPACK status %ld)",
                     (long)st);
  }
#endif
  if (k->timings)
    ancf_timer_add(&k->timings->numeric, t0, 1);
  return rc;
}

int ancf_lu_solve(ancf_lu *k, double *b, ancf_error *err) {
  double t0 = ancf_clock();
  int rc = ANCF_OK;
  if (k->kind == ANCF_LINEAR_KLU &&
      !klu_l_solve(k->symbolic, k->numeric, k->A->n, 1, b, &k->common))
    rc = ancf_fail(err, ANCF_ERR_SOLVE, "KLU solve failed (status %ld)",
                   (long)k->common.status);
#ifdef ANCF_WITH_UMFPACK
  if (k->kind == ANCF_LINEAR_UMFPACK) {
    SuiteSparse_long st = umfpack_dl_wsolve(
        UMFPACK_A, k->A->colptr, k->A->rowind, NULL, k->umf_x, b,
        k->umf_numeric, k->control, k->info, k->umf_wi, k->umf_w);
    if (st != UMFPACK_OK)
      rc = ancf_fail(err, ANCF_ERR_SOLVE, "UMFPACK solve failed (status %ld)",
                     (long)st);
    else
      memcpy(b, k->umf_x, (size_t)k->A->n * sizeof *b);
  }
#endif
  if (k->timings)
    ancf_timer_add(&k->timings->solves, t0, 1);
  return rc;
}

void ancf_lu_free(ancf_lu *k) {
  if (!k)
    return;
  if (k->numeric)
    klu_l_free_numeric(&k->numeric, &k->common);
  if (k->symbolic)
    klu_l_free_symbolic(&k->symbolic, &k->common);
#ifdef ANCF_WITH_UMFPACK
  if (k->umf_numeric)
    umfpack_dl_free_numeric(&k->umf_numeric);
  if (k->umf_symbolic)
    umfpack_dl_free_symbolic(&k->umf_symbolic);
  free(k->umf_wi);
  free(k->umf_w);
  free(k->umf_x);
#endif
  free(k);
}

long ancf_lu_factorizations(const ancf_lu *k) { return k->factorizations; }
