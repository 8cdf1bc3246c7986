/* sparse.c - CSC pattern builder and a sparse LU wrapper, KLU or UMFPACK
 * (see sparse.h). */
#include "sparse.h"

#include <klu.h>
#ifdef ANCF_WITH_UMFPACK
#include <umfpack.h>
#endif
#include <stdlib.h>
#include <string.h>

/* Pattern by a counting sort on the columns (O(npairs)), then per column
 * the distinct rows in ascending order by insertion sort (a column holds
 * at most a few hundred rows: the nodes of the elements around it times
 * their coordinates). Replaced a qsort of all pairs with a comparison
 * callback, which took 12% of the instructions of a whole 0.05 s run of
 * the 512-element cable and ~0.2 s of set-up on the 32x32 plate. */
int ancf_csc_build(int64_t n, int64_t npairs, const int64_t *rows,
                   const int64_t *cols, ancf_csc *A, int64_t *pos,
                   ancf_error *err) {
  memset(A, 0, sizeof *A);
  A->n = n;
  size_t np1 = (size_t)(npairs ? npairs : 1), n1 = (size_t)n + 1;
  int64_t *start = calloc(n1 + 1, sizeof *start); /* pairs of column c   */
  int64_t *order = malloc(np1 * sizeof *order);   /* pair ids by column   */
  int64_t *mark = malloc(n1 * sizeof *mark);      /* last column of a row */
  int64_t *slot = malloc(n1 * sizeof *slot);      /* row -> value index   */
  int64_t *uniq = malloc(np1 * sizeof *uniq);     /* distinct rows        */
  A->colptr = calloc(n1, sizeof(int64_t));
  if (!start || !order || !mark || !slot || !uniq || !A->colptr) {
    free(start);
    free(order);
    free(mark);
    free(slot);
    free(uniq);
    ancf_csc_free(A);
    return ancf_fail(err, ANCF_ERR_MEMORY, "out of memory (sparse pattern)");
  }
  for (int64_t k = 0; k < npairs; k++)
    start[cols[k] + 2]++;
  for (int64_t c = 0; c < n; c++)
    start[c + 2] += start[c + 1];
  for (int64_t k = 0; k < npairs; k++)
    order[start[cols[k] + 1]++] = k; /* start[c + 1] ends as column c's end */
  for (int64_t r = 0; r < n; r++)
    mark[r] = -1;
  int64_t nu = 0;
  for (int64_t c = 0; c < n; c++) {
    int64_t first = nu;
    for (int64_t q = start[c]; q < start[c + 1]; q++) {
      int64_t r = rows[order[q]];
      if (mark[r] != c) {
        mark[r] = c;
        /* insertion into the sorted distinct rows of this column */
        int64_t i = nu++;
        while (i > first && uniq[i - 1] > r) {
          uniq[i] = uniq[i - 1];
          i--;
        }
        uniq[i] = r;
      }
    }
    for (int64_t i = first; i < nu; i++)
      slot[uniq[i]] = i;
    for (int64_t q = start[c]; q < start[c + 1]; q++)
      pos[order[q]] = slot[rows[order[q]]];
    A->colptr[c + 1] = nu;
  }
  free(start);
  free(order);
  free(mark);
  free(slot);
  A->nnz = nu;
  A->rowind = realloc(uniq, (size_t)(nu ? nu : 1) * sizeof(int64_t));
  if (!A->rowind) {
    free(uniq);
    ancf_csc_free(A);
    return ancf_fail(err, ANCF_ERR_MEMORY, "out of memory (sparse pattern)");
  }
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
  int last_full; /* the last factorization chose its own pivots */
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
  return kind == ANCF_LINEAR_KLU || kind == ANCF_LINEAR_UMFPACK ||
         kind == ANCF_LINEAR_AUTO;
#else
  return kind == ANCF_LINEAR_KLU || kind == ANCF_LINEAR_AUTO;
#endif
}

int ancf_lu_resolve(const ancf_csc *A, int kind) {
  if (kind != ANCF_LINEAR_AUTO)
    return kind;
  int dense = A->n > 0 && A->nnz >= (int64_t)ANCF_LU_AUTO_DENSITY * A->n;
  return dense && ancf_lu_available(ANCF_LINEAR_UMFPACK) ? ANCF_LINEAR_UMFPACK
                                                          : ANCF_LINEAR_KLU;
}

int ancf_lu_create(const ancf_csc *A, int kind, ancf_timings *timings,
                   ancf_lu **out, ancf_error *err) {
  *out = NULL;
  kind = ancf_lu_resolve(A, kind);
  if (timings)
    timings->linear_solver = kind;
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
      if (k->common.rcond > 1e-14) {
        k->last_full = 0;
        return ANCF_OK;
      }
    }
    klu_l_free_numeric(&k->numeric, &k->common);
  }
  k->numeric = klu_l_factor(k->A->colptr, k->A->rowind, v, k->symbolic,
                            &k->common);
  k->last_full = 1;
  if (!k->numeric) {
    if (k->common.status == KLU_SINGULAR)
      return ancf_fail(
          err, ANCF_ERR_SOLVE,
          "the iteration matrix is singular (KLU: no pivot in column %ld of "
          "%ld): a zero-stiffness mode - a body not held (missing boundary "
          "conditions or joints), a redundant joint, a body without mass, or "
          "a straight cable / flat membrane with zero tension loaded "
          "transversely (load it in its plane first, or start from a "
          "slightly sagged shape)",
          (long)k->common.singular_col, (long)k->A->n);
    return ancf_fail(err, ANCF_ERR_SOLVE,
                     "the iteration matrix could not be factored (KLU status "
                     "%ld%s)",
                     (long)k->common.status,
                     k->common.status == KLU_OUT_OF_MEMORY ? ": out of memory"
                                                           : "");
  }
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
    /* positive codes 2 and 3 are determinant under/overflow warnings of a
     * good factorization; only 1 (singular) and errors (< 0) fail */
    if (st < 0 || st == UMFPACK_WARNING_singular_matrix)
      rc = ancf_fail(err, ANCF_ERR_SOLVE,
                     "the iteration matrix is singular (UMFPACK status %ld): "
                     "a zero-stiffness mode - a body not held (missing "
                     "boundary conditions or joints), a redundant joint, a "
                     "body without mass, or a straight cable / flat membrane "
                     "with zero tension loaded transversely; "
                     "solver.linear_solver: klu names the column",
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

int ancf_lu_last_was_full(const ancf_lu *k) {
  return k->kind == ANCF_LINEAR_KLU ? k->last_full : 1;
}

long ancf_lu_singular_column(const ancf_lu *k) {
  return k->kind == ANCF_LINEAR_KLU && k->numeric == NULL &&
                 k->common.status == KLU_SINGULAR
             ? (long)k->common.singular_col
             : -1;
}
