/* inertia_internal.h - what inertia.c (the equilibration, the congruent
 * matrix and the choice of method) shares with its two methods,
 * inertia_ldlt.c (CHOLMOD L D L^T) and inertia_shift_invert.c (ARPACK on
 * an LU). Private to these three files.
 */
#ifndef ANCF_INERTIA_INTERNAL_H
#define ANCF_INERTIA_INTERNAL_H

#include <stdint.h>

#include "engine/linalg/inertia.h"
#include "engine/linalg/lu.h"

struct ancf_inertia {
  const ancf_csc *P;      /* the caller's pattern of S (N x N)            */
  int n, m, N;            /* rows of A, of B, n + m                       */
  int symmetric;          /* known symmetric; else tested at each compute */
  int method;             /* asked: LDLT, SHIFT_INVERT or AUTO           */
  int ldlt_usable;        /* LDLT may be used: CHOLMOD, not SHIFT_INVERT  */
  /* [P->nnz] (not symmetric only) the index in P of the transposed
   * entry, -1 if the pattern lacks it */
  int64_t *tpos;
  ancf_timings *timings;  /* the caller's record, or NULL                */
  /* symmetric equilibration (inertia.c): scaled[e] = s_i s_j S_ij */
  double *s;              /* [N]                                          */
  double *scaled;         /* [P->nnz]                                     */
  /* the pattern T = P, the pairs of B^T B and the diagonal of A (both
   * methods factor matrices on it) */
  ancf_csc T;
  int64_t *pos;           /* [P->nnz] position in T of each entry of P    */
  int64_t *diag;          /* [n] position in T of (i, i)                  */
  int64_t npairs;         /* entries (k, i), (k, j) of one row k of B     */
  int64_t *pair_a, *pair_b; /* [npairs] their indices in P (column n + k) */
  int64_t *pair_t;        /* [npairs] the position of (i, j) in T         */
  double *tv;             /* [T.nnz] the values factored                  */
  double *x, *y;          /* [N] work                                     */
  void *ldlt;             /* inertia_ldlt.c's state, NULL until used      */
  ancf_lu *lu;            /* inertia_shift_invert.c's LU, NULL until used */
  void *si;               /* and its Arnoldi work space                   */
};

/* inertia_ldlt.c: the symbolic analysis of T with the rows >= n ordered
 * after their neighbours (create), L D L^T of T with values tv and the
 * signs of D (*neg, *pos; 0 returned with *ok 0 and note on a zero pivot),
 * solves with the factor (b[N] in place). Without CHOLMOD create fails. */
int inertia_ldlt_create(ancf_inertia *I, ancf_error *err);
int inertia_ldlt_factor(ancf_inertia *I, long *neg, long *pos, int *ok,
                        char *note, size_t note_size, ancf_error *err);
int inertia_ldlt_solve(ancf_inertia *I, double *b, ancf_error *err);
void inertia_ldlt_free(void *state);

/* inertia_shift_invert.c: the result by ARPACK on the LU of the scaled
 * S - sigma [I 0; 0 0]. */
int inertia_shift_invert(ancf_inertia *I, ancf_inertia_result *r,
                         ancf_error *err);
void inertia_shift_invert_free(void *state);

#endif
