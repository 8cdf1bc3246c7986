/* sparse.c - CSC pattern builder and a KLU wrapper (see sparse.h). */
#include "sparse.h"

#include <klu.h>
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

struct ancf_klu {
  const ancf_csc *A;
  klu_l_common common;
  klu_l_symbolic *symbolic;
  klu_l_numeric *numeric;
  long factorizations;
  int last_full; /* the last factorization chose its own pivots */
};

int ancf_klu_create(const ancf_csc *A, ancf_klu **out, ancf_error *err) {
  ancf_klu *k = calloc(1, sizeof *k);
  if (!k)
    return ancf_fail(err, ANCF_ERR_MEMORY, "out of memory");
  k->A = A;
  klu_l_defaults(&k->common);
  k->symbolic = klu_l_analyze(A->n, A->colptr, A->rowind, &k->common);
  if (!k->symbolic) {
    long status = (long)k->common.status;
    free(k);
    return ancf_fail(err, ANCF_ERR_SOLVE,
                     "KLU symbolic analysis failed (status %ld)", status);
  }
  *out = k;
  return ANCF_OK;
}

int ancf_klu_factor(ancf_klu *k, const double *values, ancf_error *err) {
  double *v = (double *)values; /* KLU does not modify A */
  k->factorizations++;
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

int ancf_klu_solve(ancf_klu *k, double *b, ancf_error *err) {
  if (!klu_l_solve(k->symbolic, k->numeric, k->A->n, 1, b, &k->common))
    return ancf_fail(err, ANCF_ERR_SOLVE, "KLU solve failed (status %ld)",
                     (long)k->common.status);
  return ANCF_OK;
}

void ancf_klu_free(ancf_klu *k) {
  if (!k)
    return;
  if (k->numeric)
    klu_l_free_numeric(&k->numeric, &k->common);
  if (k->symbolic)
    klu_l_free_symbolic(&k->symbolic, &k->common);
  free(k);
}

long ancf_klu_factorizations(const ancf_klu *k) { return k->factorizations; }

int ancf_klu_last_was_full(const ancf_klu *k) { return k->last_full; }

long ancf_klu_singular_column(const ancf_klu *k) {
  return k->numeric == NULL && k->common.status == KLU_SINGULAR
             ? (long)k->common.singular_col
             : -1;
}
