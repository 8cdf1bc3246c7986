/* inertia.c - the inertia of a saddle-point matrix S = [A B^T; B 0]
 * restricted to null(B) (inertia.h): the equilibration, the congruent
 * matrix that L D L^T can factor, the near-zero test, and the choice
 * between the two methods.
 *
 * Computes, for new values of S on a fixed pattern:
 *  1. a symmetric equilibration D = diag(s) (Ruiz 2001, "A scaling
 *     algorithm to equilibrate both rows and columns norms in matrices",
 *     RAL-TR-2001-034, its symmetric form: s_i <- s_i / sqrt(max_j |s_i
 *     S_ij s_j|) until every row's largest entry is within [1/2, 2]).
 *     S~ = D S D is congruent to S: the same inertia (Sylvester's law), and
 *     one scale for the zero tolerance whatever the units of the rows
 *     (positions, gradients, multipliers).
 *  2. LDLT: T = [A~ + B~^T B~, B~^T; B~, 0] = P^T S~ P with
 *     P = [I 0; B~/2 I] (the augmented Lagrangian form: congruent, so
 *     inertia(T) = inertia(S), exactly, for any weight of the B~^T B~
 *     term), factored as L D L^T by CHOLMOD without pivoting with each row
 *     of B after the coordinates it holds (inertia_ldlt.c). Why not S~
 *     itself: where A's own block is singular - a pinned pendulum's
 *     rotation, a rigid body's coordinates, whose stiffness is only the
 *     joints' (Phi_u^T mu)_u - the pivots of A~'s rows vanish before B's
 *     rows are reached, while A~ + B~^T B~ is regular whenever Z^T A Z is
 *     (but at isolated weights). neg(Z^T A Z) = #(D_kk < 0) - m; a count
 *     below 0, or fewer than m positive pivots, is impossible and sends
 *     the step to shift-invert, as a zero pivot does.
 *  3. the eigenvalue of Z^T A~ Z nearest zero by 4 steps of inverse
 *     iteration with the factor: the u-part of T^-1 [x; 0] is Z (Z^T A~
 *     Z)^-1 Z^T x, so its largest eigenvalues are the inverses of the
 *     nearest ones; 1 / |y| bounds |lambda_min| from above. singular if it
 *     is within ANCF_INERTIA_ZERO, and then a negative one is not counted.
 *  4. otherwise (unsymmetric S, no CHOLMOD, a breakdown) shift-invert
 *     (inertia_shift_invert.c). A matrix not known to be symmetric is
 *     tested at every step (its equilibrated entries against their
 *     transposes, to 1e-12): a scene flagged unsymmetric for its dynamics
 *     (a damper, whose dQ/dv does not enter statics) has a symmetric
 *     static tangent, and L D L^T takes it.
 * Known limits: the test for a near-zero eigenvalue is an estimate (4
 * inverse iterations: a cluster of small eigenvalues is reported at the
 * size of the cluster, and of a near-zero negative pair only one is left
 * out of the count); no pivoting, so a matrix whose pivots grow large
 * (a nearly singular leading block) may lose digits in the later pivots:
 * the count is the inertia of a matrix within the factorization's
 * backward error of T, correct when no eigenvalue is within that of zero.
 */
#include "engine/linalg/inertia_internal.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

const char *ancf_inertia_method_name(int method) {
  return method == ANCF_INERTIA_LDLT           ? "ldlt"
         : method == ANCF_INERTIA_SHIFT_INVERT ? "shift_invert"
         : method == ANCF_INERTIA_AUTO         ? "auto"
                                               : "none";
}

void ancf_inertia_free(ancf_inertia *I) {
  if (!I)
    return;
  if (I->ldlt)
    inertia_ldlt_free(I->ldlt);
  ancf_lu_free(I->lu);
  inertia_shift_invert_free(I->si);
  ancf_csc_free(&I->T);
  free(I->s);
  free(I->scaled);
  free(I->pos);
  free(I->tpos);
  free(I->pair_a);
  free(I->pair_b);
  free(I->tv);
  free(I->x);
  free(I->y);
  free(I);
}

/* Entries of P in rows < n of column c (a row of B, c >= n). */
static int64_t b_row_entries(const ancf_csc *P, int n, int64_t c) {
  int64_t k = 0;
  for (int64_t p = P->colptr[c]; p < P->colptr[c + 1]; p++)
    k += P->rowind[p] < n;
  return k;
}

/* The (row, col) pairs of T: P's entries, A's diagonal, and for every row
 * k of B each pair (i, j) of its coordinates; pair_a/pair_b the indices in
 * P of (i, n + k) and (j, n + k). */
static int inertia_pattern(ancf_inertia *I, ancf_error *err) {
  const ancf_csc *P = I->P;
  int64_t npairs = 0;
  for (int64_t c = I->n; c < I->N; c++) {
    int64_t k = b_row_entries(P, I->n, c);
    npairs += k * k;
    if (k != P->colptr[c + 1] - P->colptr[c])
      return ancf_fail(err, ANCF_ERR_INTERNAL,
                       "inertia: the multiplier block of the saddle-point "
                       "pattern is not empty (column %lld)",
                       (long long)c);
  }
  int64_t total = P->nnz + I->n + npairs;
  int64_t *rows = malloc((size_t)(total + 1) * sizeof *rows);
  int64_t *cols = malloc((size_t)(total + 1) * sizeof *cols);
  I->pos = malloc((size_t)(total + 1) * sizeof *I->pos);
  I->pair_a = malloc((size_t)(npairs + 1) * sizeof *I->pair_a);
  I->pair_b = malloc((size_t)(npairs + 1) * sizeof *I->pair_b);
  int rc = rows && cols && I->pos && I->pair_a && I->pair_b
               ? ANCF_OK
               : ancf_fail(err, ANCF_ERR_MEMORY, "out of memory");
  int64_t t = 0, q = 0;
  for (int64_t c = 0; rc == ANCF_OK && c < P->n; c++)
    for (int64_t p = P->colptr[c]; p < P->colptr[c + 1]; p++) {
      rows[t] = P->rowind[p];
      cols[t++] = c;
    }
  for (int64_t i = 0; rc == ANCF_OK && i < I->n; i++) {
    rows[t] = i;
    cols[t++] = i;
  }
  for (int64_t c = I->n; rc == ANCF_OK && c < I->N; c++)
    for (int64_t a = P->colptr[c]; a < P->colptr[c + 1]; a++)
      for (int64_t b = P->colptr[c]; b < P->colptr[c + 1]; b++) {
        rows[t] = P->rowind[a];
        cols[t++] = P->rowind[b];
        I->pair_a[q] = a;
        I->pair_b[q++] = b;
      }
  I->npairs = npairs;
  if (rc == ANCF_OK)
    rc = ancf_csc_build(I->N, total, rows, cols, &I->T, I->pos, err);
  free(rows);
  free(cols);
  if (rc == ANCF_OK) {
    I->diag = I->pos + P->nnz;
    I->pair_t = I->diag + I->n;
  }
  return rc;
}

/* tpos: for each entry (i, j) of P the index of (j, i), -1 if absent (a
 * binary search in column i: its rows are sorted, csc.h). */
static int transpose_map(ancf_inertia *I, ancf_error *err) {
  const ancf_csc *P = I->P;
  I->tpos = malloc(((size_t)P->nnz + 1) * sizeof *I->tpos);
  if (!I->tpos)
    return ancf_fail(err, ANCF_ERR_MEMORY, "out of memory");
  for (int64_t c = 0; c < P->n; c++)
    for (int64_t p = P->colptr[c]; p < P->colptr[c + 1]; p++) {
      int64_t i = P->rowind[p], lo = P->colptr[i], hi = P->colptr[i + 1];
      while (lo < hi) {
        int64_t mid = lo + (hi - lo) / 2;
        if (P->rowind[mid] < c)
          lo = mid + 1;
        else
          hi = mid;
      }
      I->tpos[p] = lo < P->colptr[i + 1] && P->rowind[lo] == c ? lo : -1;
    }
  return ANCF_OK;
}

/* 1 if the equilibrated values are symmetric to 1e-12 (entries <= ~1). */
static int values_symmetric(const ancf_inertia *I) {
  for (int64_t p = 0; p < I->P->nnz; p++) {
    double t = I->tpos[p] >= 0 ? I->scaled[I->tpos[p]] : 0.0;
    if (!(fabs(I->scaled[p] - t) <= 1e-12))
      return 0;
  }
  return 1;
}

int ancf_inertia_create(const ancf_csc *P, int n, int symmetric, int method,
                        ancf_timings *timings, ancf_inertia **out,
                        ancf_error *err) {
  *out = NULL;
  if (method == ANCF_INERTIA_LDLT &&
      (!symmetric || !ancf_inertia_ldlt_available()))
    return ancf_fail(err, ANCF_ERR_INPUT,
                     "inertia: ldlt needs %s; use auto or shift_invert",
                     symmetric ? "a build with CHOLMOD (-DANCF_WITH_CHOLMOD="
                                 "ON)"
                               : "a symmetric tangent");
  ancf_inertia *I = calloc(1, sizeof *I);
  if (!I)
    return ancf_fail(err, ANCF_ERR_MEMORY, "out of memory");
  I->P = P;
  I->n = n;
  I->N = (int)P->n;
  I->m = I->N - n;
  I->symmetric = symmetric;
  I->method = method;
  I->timings = timings;
  size_t N1 = (size_t)I->N + 1;
  I->s = malloc(N1 * sizeof *I->s);
  I->scaled = malloc(((size_t)P->nnz + 1) * sizeof *I->scaled);
  I->x = malloc(N1 * sizeof *I->x);
  I->y = malloc(N1 * sizeof *I->y);
  int rc = I->s && I->scaled && I->x && I->y
               ? inertia_pattern(I, err)
               : ancf_fail(err, ANCF_ERR_MEMORY, "out of memory");
  if (rc == ANCF_OK) {
    I->tv = malloc(((size_t)I->T.nnz + 1) * sizeof *I->tv);
    if (!I->tv)
      rc = ancf_fail(err, ANCF_ERR_MEMORY, "out of memory");
  }
  I->ldlt_usable =
      method != ANCF_INERTIA_SHIFT_INVERT && ancf_inertia_ldlt_available();
  if (rc == ANCF_OK && I->ldlt_usable && !symmetric)
    rc = transpose_map(I, err);
  if (rc != ANCF_OK) {
    ancf_inertia_free(I);
    return rc;
  }
  *out = I;
  return ANCF_OK;
}

/* s (step 1 of the header) and scaled[e] = s_i v_e s_j; 0 if a value is
 * not finite. */
static int equilibrate(ancf_inertia *I, const double *v) {
  const ancf_csc *P = I->P;
  double *s = I->s, *r = I->y;
  for (int i = 0; i < I->N; i++)
    s[i] = 1.0;
  for (int64_t p = 0; p < P->nnz; p++)
    if (!isfinite(v[p]))
      return 0;
  for (int it = 0; it < 30; it++) {
    memset(r, 0, (size_t)I->N * sizeof *r);
    for (int64_t c = 0; c < P->n; c++)
      for (int64_t p = P->colptr[c]; p < P->colptr[c + 1]; p++) {
        int64_t i = P->rowind[p];
        double a = fabs(s[i] * v[p] * s[c]);
        r[i] = fmax(r[i], a);
        r[c] = fmax(r[c], a);
      }
    int done = 1;
    for (int i = 0; i < I->N; i++)
      if (r[i] > 0.0) {
        done &= r[i] >= 0.5 && r[i] <= 2.0;
        s[i] /= sqrt(r[i]);
      }
    if (done)
      break;
  }
  for (int64_t c = 0; c < P->n; c++)
    for (int64_t p = P->colptr[c]; p < P->colptr[c + 1]; p++)
      I->scaled[p] = s[P->rowind[p]] * v[p] * s[c];
  return 1;
}

/* tv <- T = [A~ + B~^T B~, B~^T; B~, 0] (step 2). */
static void fill_augmented(ancf_inertia *I) {
  memset(I->tv, 0, (size_t)I->T.nnz * sizeof *I->tv);
  for (int64_t p = 0; p < I->P->nnz; p++)
    I->tv[I->pos[p]] += I->scaled[p];
  for (int64_t q = 0; q < I->npairs; q++)
    I->tv[I->pair_t[q]] += I->scaled[I->pair_a[q]] * I->scaled[I->pair_b[q]];
}

/* Step 3: the eigenvalue of Z^T A~ Z nearest zero, signed. */
static int nearest_eigenvalue(ancf_inertia *I, double *out, ancf_error *err) {
  int n = I->n;
  double *x = I->x;
  double nx = 0.0;
  for (int i = 0; i < n; i++) {
    x[i] = 1.0 + 0.5 * sin(1.0 + i); /* any vector not orthogonal to the
                                        mode: fixed, for repeatable runs */
    nx += x[i] * x[i];
  }
  nx = sqrt(nx);
  double lambda = NAN;
  for (int it = 0; it < 4 && nx > 0.0; it++) {
    for (int i = 0; i < n; i++)
      I->y[i] = x[i] / nx;
    memset(I->y + n, 0, (size_t)I->m * sizeof *I->y);
    memcpy(x, I->y, (size_t)n * sizeof *x); /* x: the unit vector */
    ANCF_CALL(inertia_ldlt_solve(I, I->y, err));
    double ny = 0.0, xy = 0.0;
    for (int i = 0; i < n; i++) {
      ny += I->y[i] * I->y[i];
      xy += x[i] * I->y[i];
    }
    ny = sqrt(ny);
    if (!(ny > 0.0) || !isfinite(ny))
      break;
    lambda = copysign(1.0 / ny, xy);
    memcpy(x, I->y, (size_t)n * sizeof *x);
    nx = ny;
  }
  *out = lambda;
  return ANCF_OK;
}

/* Steps 2 and 3; r->method stays NONE (with r->note) if the factor cannot
 * be used. */
static int compute_ldlt(ancf_inertia *I, ancf_inertia_result *r,
                        ancf_error *err) {
  if (!I->ldlt) /* analysed at the first symmetric tangent */
    ANCF_CALL(inertia_ldlt_create(I, err));
  fill_augmented(I);
  long neg = 0, pos = 0;
  int ok = 0;
  ANCF_CALL(inertia_ldlt_factor(I, &neg, &pos, &ok, r->note, sizeof r->note,
                                err));
  if (ok && (neg < I->m || pos < I->m)) {
    snprintf(r->note, sizeof r->note,
             "L D L^T gave %ld negative and %ld positive pivots for %d "
             "constraint rows (impossible: rounding)",
             neg, pos, I->m);
    ok = 0;
  }
  if (!ok)
    return ANCF_OK;
  double nearest;
  ANCF_CALL(nearest_eigenvalue(I, &nearest, err));
  r->method = ANCF_INERTIA_LDLT;
  r->negative = neg - I->m;
  r->nearest = nearest;
  r->singular = !(fabs(nearest) > ANCF_INERTIA_ZERO);
  /* a zero eigenvalue that came out negative is not counted (one: a
   * near-zero pair of one sign counts one of them) */
  if (r->singular && nearest < 0.0 && r->negative > 0)
    r->negative--;
  return ANCF_OK;
}

int ancf_inertia_compute(ancf_inertia *I, const double *values,
                         ancf_inertia_result *r, ancf_error *err) {
  double t0 = ancf_clock();
  memset(r, 0, sizeof *r);
  r->method = ANCF_INERTIA_NONE;
  r->negative = -1;
  r->nearest = NAN;
  int rc = ANCF_OK;
  if (!equilibrate(I, values)) {
    snprintf(r->note, sizeof r->note, "the tangent is not finite");
  } else {
    if (I->ldlt_usable && (I->symmetric || values_symmetric(I)))
      rc = compute_ldlt(I, r, err);
    if (rc == ANCF_OK && r->method == ANCF_INERTIA_NONE) {
      r->negative = -1;
      rc = inertia_shift_invert(I, r, err);
    }
  }
  if (I->timings)
    ancf_timer_add(&I->timings->inertia, t0, 1);
  return rc;
}
