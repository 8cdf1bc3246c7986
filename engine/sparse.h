/* sparse.h - building a fixed CSC pattern from (row, column) pairs, and a
 * KLU factorization that keeps its symbolic analysis for the whole run.
 *
 * Solvers assemble their iteration matrices (saddle-point systems, IDA's
 * dG/dy + cj dG/dy') from blocks; each block entry gets its position in the
 * value array once, so evaluation only scatters. 64-bit indices (klu_l_*),
 * as SUNDIALS' sunindextype.
 */
#ifndef ANCF_SPARSE_H
#define ANCF_SPARSE_H

#include <stdint.h>

#include "status.h"

typedef struct ancf_csc {
  int64_t n, nnz;
  int64_t *colptr;  /* [n+1] */
  int64_t *rowind;  /* [nnz] */
} ancf_csc;

/* Pattern of the npairs (row, col) pairs (duplicates merged); pos[k] gets the
 * value index of pair k. */
int ancf_csc_build(int64_t n, int64_t npairs, const int64_t *rows,
                   const int64_t *cols, ancf_csc *A, int64_t *pos,
                   ancf_error *err);
void ancf_csc_free(ancf_csc *A);

/* KLU on a fixed pattern: analyze once, factor, then refactor. */
typedef struct ancf_klu ancf_klu;
int ancf_klu_create(const ancf_csc *A, ancf_klu **out, ancf_error *err);
/* Factors A with values (first call: full factor; later: refactor with the
 * same pivot order, falling back to a full factor if that is unstable). */
int ancf_klu_factor(ancf_klu *k, const double *values, ancf_error *err);
/* Solves A x = b in place (b[n]). */
int ancf_klu_solve(ancf_klu *k, double *b, ancf_error *err);
void ancf_klu_free(ancf_klu *k);
long ancf_klu_factorizations(const ancf_klu *k);
/* 1 if the last ancf_klu_factor chose its pivots (a full factorization), 0
 * if it reused the previous pivot order. What a restart needs to rebuild
 * the same factors: a full factorization of the matrix that chose the
 * pivots, then (if 0) ancf_klu_factor of the last matrix. */
int ancf_klu_last_was_full(const ancf_klu *k);
/* The column without a pivot if the last factorization failed as singular,
 * else -1 (for messages that name the coordinate or joint). */
long ancf_klu_singular_column(const ancf_klu *k);

#endif
