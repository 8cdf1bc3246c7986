/* inertia_ldlt.c - L D L^T without pivoting of the congruent matrix T of
 * inertia.c, by CHOLMOD, and the signs of D (Sylvester's law of inertia:
 * T = L D L^T is a congruence, so T and D have the same inertia).
 *
 * Computes: a fill-reducing ordering of T's coordinate block (AMD,
 * cholmod_l_amd) with each row k >= n (a row of B) placed right after the
 * last of its coordinates; the symbolic analysis of T in that order
 * (cholmod_l_analyze_p, given ordering, postordered: a row of B stays
 * after its coordinates, its ancestors in the elimination tree); numeric
 * simplicial L D L^T factorizations (cholmod_l_factorize with
 * Common->supernodal = CHOLMOD_SIMPLICIAL and final_ll = 0: CHOLMOD's
 * up-looking rowfac, Davis, "Algorithm 849: a concise sparse Cholesky
 * factorization package", ACM TOMS 31(4), 2005; Chen, Davis, Hager,
 * Rajamanickam, ACM TOMS 35(3), 2008), which takes negative pivots and
 * stops only at a zero one (L->minor); D is the first entry of each
 * column of the simplicial factor.
 * Why a row of B after its coordinates: its diagonal is 0, so eliminated
 * first it would be a zero pivot; after them it is -b^T (A~ + B~^T B~)^-1 b
 * of the block eliminated so far.
 * Without rows of B (no joints) a supernodal Cholesky L L^T is tried first
 * (CHOLMOD's default orderings, stopping at the first non-positive pivot):
 * it exists if and only if T is positive definite, which is the answer
 * "0 negative" at the cost of the solver's own factorization, with dense
 * kernels; the simplicial L D L^T (analysed only when first needed) counts
 * the rest, and Cholesky is tried again after a count of 0.
 * Known limits: L D L^T is simplicial, so without dense kernels (CHOLMOD's
 * supernodal factorization is L L^T only): on shell meshes it costs ~5
 * supernodal Cholesky factorizations (docs/continuation.md, "Stability",
 * measured); no pivoting (inertia.c). Only in builds with
 * ANCF_WITH_CHOLMOD; else create fails and inertia.c never calls the rest.
 */
#include "engine/linalg/inertia_internal.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#ifdef ANCF_WITH_CHOLMOD

#include <cholmod.h>

#include "engine/linalg/blas.h"

typedef struct inertia_ldlt {
  cholmod_common cc;
  cholmod_sparse chT;   /* T's arrays (the caller's), stype 1            */
  cholmod_factor *L;    /* simplicial L D L^T; analysed when first needed */
  cholmod_factor *Lc;   /* without rows of B: supernodal L L^T, the test
                           for a positive definite T                     */
  int try_ll;           /* try Lc first (the last count was 0)            */
  cholmod_factor *active; /* the factor of the last success (solves)      */
  cholmod_dense *X, *Y, *E; /* cholmod_l_solve2's reused workspace     */
} inertia_ldlt;

int ancf_inertia_ldlt_available(void) { return 1; }

void inertia_ldlt_free(void *state) {
  inertia_ldlt *k = state;
  cholmod_l_free_factor(&k->L, &k->cc);
  cholmod_l_free_factor(&k->Lc, &k->cc);
  cholmod_l_free_dense(&k->X, &k->cc);
  cholmod_l_free_dense(&k->Y, &k->cc);
  cholmod_l_free_dense(&k->E, &k->cc);
  cholmod_l_finish(&k->cc);
  free(k);
}

/* The pattern of T's first n rows and columns as a CHOLMOD matrix on the
 * arrays up[n + 1], ui[...] (the caller frees them). */
static int coordinate_block(const ancf_csc *T, int n, cholmod_sparse *U,
                            SuiteSparse_long **up, SuiteSparse_long **ui,
                            ancf_error *err) {
  int64_t nnz_u = 0;
  for (int64_t c = 0; c < n; c++)
    for (int64_t p = T->colptr[c]; p < T->colptr[c + 1]; p++)
      nnz_u += T->rowind[p] < n;
  *up = malloc(((size_t)n + 1) * sizeof **up);
  *ui = malloc(((size_t)nnz_u + 1) * sizeof **ui);
  if (!*up || !*ui)
    return ancf_fail(err, ANCF_ERR_MEMORY, "out of memory");
  int64_t q = 0;
  for (int64_t c = 0; c < n; c++) {
    (*up)[c] = q;
    for (int64_t p = T->colptr[c]; p < T->colptr[c + 1]; p++)
      if (T->rowind[p] < n)
        (*ui)[q++] = T->rowind[p];
  }
  (*up)[n] = q;
  memset(U, 0, sizeof *U);
  U->nrow = U->ncol = (size_t)n;
  U->nzmax = (size_t)nnz_u;
  U->p = *up;
  U->i = *ui;
  U->stype = 1;
  U->itype = CHOLMOD_LONG;
  U->xtype = CHOLMOD_PATTERN;
  U->dtype = CHOLMOD_DOUBLE;
  U->sorted = 1;
  U->packed = 1;
  return ANCF_OK;
}

/* perm[N] (holding AMD's order of the n coordinates in perm[0..n)) <- the
 * coordinates in that order, each row c >= n of B right after the last of
 * its coordinates (at the end if it has none): a counting sort of the rows
 * of B by that position. bucket[N], start[n + 2], order[N] are scratch. */
static void interleave(const ancf_csc *T, int n, int N, SuiteSparse_long *perm,
                       SuiteSparse_long *bucket, SuiteSparse_long *start,
                       SuiteSparse_long *order) {
  for (int i = 0; i < n; i++)
    bucket[perm[i]] = i; /* a coordinate's position */
  memset(start, 0, ((size_t)n + 2) * sizeof *start);
  for (int64_t c = n; c < N; c++) {
    SuiteSparse_long last = -1;
    for (int64_t p = T->colptr[c]; p < T->colptr[c + 1]; p++)
      if (T->rowind[p] < n && bucket[T->rowind[p]] > last)
        last = bucket[T->rowind[p]];
    bucket[c] = last < 0 ? n : last;
    start[bucket[c] + 1]++;
  }
  for (int b = 0; b <= n; b++)
    start[b + 1] += start[b];
  for (int64_t c = n; c < N; c++)
    order[start[bucket[c]]++] = c; /* start[b] ends as bucket b's end */
  memcpy(order + (N - n), perm, (size_t)n * sizeof *perm);
  SuiteSparse_long out = 0, q = 0;
  for (int b = 0; b <= n; b++) {
    if (b < n)
      perm[out++] = order[(N - n) + b];
    for (; q < start[b]; q++)
      perm[out++] = order[q];
  }
}

/* perm[N]: AMD on T's coordinate block, the rows of B interleaved. */
static int ldlt_order(ancf_inertia *I, inertia_ldlt *k, SuiteSparse_long *perm,
                      ancf_error *err) {
  int n = I->n, N = I->N;
  cholmod_sparse U;
  SuiteSparse_long *up = NULL, *ui = NULL;
  SuiteSparse_long *bucket = malloc(((size_t)N + 1) * sizeof *bucket);
  SuiteSparse_long *start = malloc(((size_t)n + 2) * sizeof *start);
  SuiteSparse_long *order = malloc(((size_t)N + 1) * sizeof *order);
  int rc = bucket && start && order
               ? coordinate_block(&I->T, n, &U, &up, &ui, err)
               : ancf_fail(err, ANCF_ERR_MEMORY, "out of memory");
  if (rc == ANCF_OK && n > 0 && !cholmod_l_amd(&U, NULL, 0, perm, &k->cc))
    rc = ancf_fail(err, ANCF_ERR_SOLVE,
                   "inertia: AMD ordering failed (CHOLMOD status %d)",
                   k->cc.status);
  if (rc == ANCF_OK)
    interleave(&I->T, n, N, perm, bucket, start, order);
  free(up);
  free(ui);
  free(bucket);
  free(start);
  free(order);
  return rc;
}

/* The simplicial L D L^T's symbolic analysis, in the order of
 * ldlt_order. */
static int ldlt_analyze(ancf_inertia *I, inertia_ldlt *k, ancf_error *err) {
  SuiteSparse_long *perm = malloc(((size_t)I->N + 1) * sizeof *perm);
  if (!perm)
    return ancf_fail(err, ANCF_ERR_MEMORY, "out of memory");
  k->cc.supernodal = CHOLMOD_SIMPLICIAL; /* L D L^T: simplicial only */
  k->cc.nmethods = 1;
  k->cc.method[0].ordering = CHOLMOD_GIVEN;
  int rc = ldlt_order(I, k, perm, err);
  if (rc == ANCF_OK) {
    int omp = ancf_openmp_serial_begin();
    k->L = cholmod_l_analyze_p(&k->chT, perm, NULL, 0, &k->cc);
    ancf_openmp_serial_end(omp);
    if (!k->L)
      rc = ancf_fail(err, ANCF_ERR_SOLVE,
                     "inertia: CHOLMOD symbolic analysis failed (status %d)",
                     k->cc.status);
  }
  free(perm);
  return rc;
}

/* Without rows of B: the supernodal L L^T's analysis (CHOLMOD's default
 * orderings), whose success proves T positive definite. */
static int ll_analyze(inertia_ldlt *k, ancf_error *err) {
  k->cc.supernodal = CHOLMOD_SUPERNODAL; /* never L D L^T, which would
                                            pass negative pivots */
  k->cc.nmethods = 0;
  int omp = ancf_openmp_serial_begin();
  k->Lc = cholmod_l_analyze(&k->chT, &k->cc);
  ancf_openmp_serial_end(omp);
  if (!k->Lc)
    return ancf_fail(err, ANCF_ERR_SOLVE,
                     "inertia: CHOLMOD symbolic analysis failed (status %d)",
                     k->cc.status);
  k->try_ll = 1;
  return ANCF_OK;
}

int inertia_ldlt_create(ancf_inertia *I, ancf_error *err) {
  inertia_ldlt *k = calloc(1, sizeof *k);
  if (!k)
    return ancf_fail(err, ANCF_ERR_MEMORY, "out of memory");
  cholmod_l_start(&k->cc);
  I->ldlt = k;
  k->cc.print = 0; /* failures are reported through ancf_error */
  k->cc.quick_return_if_not_posdef = 1;
  k->cc.postorder = 1;
  cholmod_sparse *S = &k->chT;
  S->nrow = S->ncol = (size_t)I->N;
  S->nzmax = (size_t)I->T.nnz;
  S->p = I->T.colptr;
  S->i = I->T.rowind;
  S->stype = 1; /* the upper triangle */
  S->itype = CHOLMOD_LONG;
  S->xtype = CHOLMOD_PATTERN;
  S->dtype = CHOLMOD_DOUBLE;
  S->sorted = 1;
  S->packed = 1;
  return I->m == 0 ? ll_analyze(k, err) : ldlt_analyze(I, k, err);
}

/* Cholesky of T: *pd 1 if it is positive definite. */
static int ll_factor(ancf_inertia *I, inertia_ldlt *k, int *pd,
                     ancf_error *err) {
  int omp = ancf_openmp_serial_begin();
  int done = cholmod_l_factorize(&k->chT, k->Lc, &k->cc);
  ancf_openmp_serial_end(omp);
  if (k->cc.status == CHOLMOD_OUT_OF_MEMORY)
    return ancf_fail(err, ANCF_ERR_MEMORY,
                     "out of memory (inertia: Cholesky factorization)");
  *pd = done && k->cc.status == CHOLMOD_OK && k->Lc->minor == k->Lc->n &&
        k->Lc->is_ll;
  (void)I;
  return ANCF_OK;
}

int inertia_ldlt_factor(ancf_inertia *I, long *neg, long *pos, int *ok,
                        char *note, size_t note_size, ancf_error *err) {
  inertia_ldlt *k = I->ldlt;
  *ok = 0;
  *neg = *pos = 0;
  k->chT.x = I->tv;
  k->chT.xtype = CHOLMOD_REAL;
  if (k->Lc && k->try_ll) {
    int pd;
    ANCF_CALL(ll_factor(I, k, &pd, err));
    if (pd) { /* all pivots positive: the inertia without L D L^T */
      *pos = I->N;
      *ok = 1;
      k->active = k->Lc;
      return ANCF_OK;
    }
    k->try_ll = 0; /* until a count of 0 again */
  }
  if (!k->L)
    ANCF_CALL(ldlt_analyze(I, k, err));
  k->cc.final_ll = 0; /* keep L D L^T */
  int omp = ancf_openmp_serial_begin();
  int done = cholmod_l_factorize(&k->chT, k->L, &k->cc);
  ancf_openmp_serial_end(omp);
  if (k->cc.status == CHOLMOD_OUT_OF_MEMORY)
    return ancf_fail(err, ANCF_ERR_MEMORY,
                     "out of memory (inertia: L D L^T factorization)");
  if (!done || k->cc.status != CHOLMOD_OK || k->L->minor < k->L->n ||
      k->L->is_ll || k->L->is_super) {
    snprintf(note, note_size,
             "L D L^T met a zero pivot at row %ld of %ld (CHOLMOD status "
             "%d)",
             (long)k->L->minor, (long)k->L->n, k->cc.status);
    return ANCF_OK;
  }
  const SuiteSparse_long *Lp = k->L->p;
  const double *Lx = k->L->x;
  for (size_t j = 0; j < k->L->n; j++) {
    double d = Lx[Lp[j]];
    *neg += d < 0.0;
    *pos += d > 0.0;
  }
  *ok = 1;
  k->active = k->L;
  k->try_ll = k->Lc && *neg == 0;
  return ANCF_OK;
}

int inertia_ldlt_solve(ancf_inertia *I, double *b, ancf_error *err) {
  inertia_ldlt *k = I->ldlt;
  cholmod_dense B;
  memset(&B, 0, sizeof B);
  B.nrow = B.nzmax = B.d = (size_t)I->N;
  B.ncol = 1;
  B.x = b;
  B.xtype = CHOLMOD_REAL;
  B.dtype = CHOLMOD_DOUBLE;
  int omp = ancf_openmp_serial_begin();
  int done = cholmod_l_solve2(CHOLMOD_A, k->active, &B, NULL, &k->X, NULL,
                              &k->Y, &k->E, &k->cc);
  ancf_openmp_serial_end(omp);
  if (!done)
    return ancf_fail(err, k->cc.status == CHOLMOD_OUT_OF_MEMORY
                              ? ANCF_ERR_MEMORY
                              : ANCF_ERR_SOLVE,
                     "inertia: CHOLMOD solve failed (status %d)",
                     k->cc.status);
  memcpy(b, k->X->x, (size_t)I->N * sizeof *b);
  return ANCF_OK;
}

#else /* !ANCF_WITH_CHOLMOD */

int ancf_inertia_ldlt_available(void) { return 0; }

int inertia_ldlt_create(ancf_inertia *I, ancf_error *err) {
  (void)I;
  return ancf_fail(err, ANCF_ERR_INPUT,
                   "inertia: ldlt needs a build with CHOLMOD");
}

int inertia_ldlt_factor(ancf_inertia *I, long *neg, long *pos, int *ok,
                        char *note, size_t note_size, ancf_error *err) {
  (void)I, (void)neg, (void)pos, (void)note, (void)note_size;
  *ok = 0;
  return ancf_fail(err, ANCF_ERR_INTERNAL, "inertia: no CHOLMOD");
}

int inertia_ldlt_solve(ancf_inertia *I, double *b, ancf_error *err) {
  (void)I, (void)b;
  return ancf_fail(err, ANCF_ERR_INTERNAL, "inertia: no CHOLMOD");
}

void inertia_ldlt_free(void *state) { (void)state; }

#endif /* ANCF_WITH_CHOLMOD */
