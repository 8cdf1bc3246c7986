/* test_inertia.c - the inertia of saddle-point matrices with a closed-form
 * answer (engine/linalg/inertia.h): the number of negative eigenvalues of
 * K restricted to null(B) for S = [K B^T; B 0], by both methods.
 *
 *  1. K = diag(1, -2, 3) with one constraint row b (Sylvester's law on the
 *     null space {x : b.x = 0}; the quadratic form there, by hand):
 *       b = (0, 1, 0): x = (s, 0, t), s^2 + 3 t^2            -> 0 negative
 *       b = (1, 0, 0): x = (0, s, t), -2 s^2 + 3 t^2         -> 1
 *       b = (1, 1, 0): x = (s, -s, t), -s^2 + 3 t^2          -> 1
 *       b = (0, 1, 1): x = (s, t, -t), s^2 + t^2             -> 0
 *       b = (1, 0, 1): x = (s, t, -s), 4 s^2 - 2 t^2         -> 1
 *       no row: K itself                                    -> 1
 *     and K = diag(1, -1, 3), b = (1, 1, 0): s^2 - s^2 + 3 t^2, a zero
 *     eigenvalue: singular (L D L^T meets an exact zero pivot; the LU of
 *     the shift-invert method fails at shift 0, which shows it).
 *  2. n = 40, K = tridiag(-1, 2 - c, -1): eigenvalues 4 sin^2(k pi /
 *     (2 (n + 1))) - c, k = 1..n (the discrete Laplacian); c = 0.05 gives
 *     2 negative (0.00587 and 0.0235 < c < 0.0527). With the rows x_0 = 0
 *     (scaled by 1000: units must not matter) and x_39 = 0 the restricted
 *     matrix is the same tridiagonal of order 38: 4 sin^2(k pi / 78) - c,
 *     again 2 negative (0.0065, 0.0259 < c < 0.0582). Both methods.
 *     c = 4 sin^2(pi / 82) makes the lowest eigenvalue of the unconstrained
 *     K zero: singular, both methods.
 *  3. unsymmetric K = tridiag(-0.5, 2 - c, -2): similar to the symmetric
 *     tridiagonal with off-diagonal -sqrt(0.5 x 2) = -1, so the same
 *     eigenvalues; with the rows x_0 = 0, x_39 = 0: 2 negative, by
 *     shift-invert.
 *  4. method auto on a matrix not known to be symmetric: the symmetric
 *     tridiagonal goes to L D L^T (its values are tested), the
 *     unsymmetric one to shift-invert; the same counts.
 * LDLT only in builds with CHOLMOD (skipped otherwise). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "engine/linalg/csc.h"
#include "engine/linalg/inertia.h"

static int failures = 0;

#define MAXN 48

/* S = [K B^T; B 0] dense (N x N, column-major) to a pattern and values of
 * its nonzeros (and the structural diagonal of K). */
static int build(int n, int m, const double *S, ancf_csc *P, double *v) {
  int N = n + m;
  int64_t rows[MAXN * MAXN], cols[MAXN * MAXN], pos[MAXN * MAXN];
  double val[MAXN * MAXN];
  int64_t k = 0;
  for (int j = 0; j < N; j++)
    for (int i = 0; i < N; i++)
      if (S[i + j * N] != 0.0 || (i == j && i < n)) {
        rows[k] = i;
        cols[k] = j;
        val[k++] = S[i + j * N];
      }
  ancf_error err;
  if (ancf_csc_build(N, k, rows, cols, P, pos, &err) != ANCF_OK) {
    printf("FAIL: pattern: %s\n", err.message);
    return 0;
  }
  for (int64_t e = 0; e < k; e++)
    v[pos[e]] = val[e];
  return 1;
}

/* want_method: the method that must give the answer (the one asked, or
 * the fallback) */
static void expect(const char *what, int n, int m, const double *S,
                   int symmetric, int method, int want_method, long negative,
                   int singular) {
  ancf_csc P;
  double v[MAXN * MAXN];
  if (!build(n, m, S, &P, v)) {
    failures++;
    return;
  }
  ancf_inertia *I;
  ancf_inertia_result r;
  ancf_error err;
  int rc = ancf_inertia_create(&P, n, symmetric, method, NULL, &I, &err);
  if (rc == ANCF_OK) {
    rc = ancf_inertia_compute(I, v, &r, &err);
    ancf_inertia_free(I);
  }
  ancf_csc_free(&P);
  if (rc != ANCF_OK) {
    printf("FAIL %s: %s\n", what, err.message);
    failures++;
    return;
  }
  int ok = r.singular == singular &&
           (singular || r.negative == negative) &&
           r.method == want_method && !r.lower_bound;
  printf("%s %s [%s]: negative %ld (want %ld), singular %d (want %d), "
         "nearest %.3g%s%s\n",
         ok ? "ok  " : "FAIL", what, ancf_inertia_method_name(r.method),
         r.negative, negative, r.singular, singular, r.nearest,
         r.note[0] ? ", note: " : "", r.note);
  failures += !ok;
}

/* Case 1: K = diag(k0, k1, k2), one row b (or none). */
static void small(const char *what, double k1, const double *b,
                  long negative, int singular) {
  double S[16];
  int m = b ? 1 : 0, N = 3 + m;
  memset(S, 0, sizeof S);
  const double K[3] = {1.0, k1, 3.0};
  for (int i = 0; i < 3; i++)
    S[i + i * N] = K[i];
  for (int i = 0; b && i < 3; i++) {
    S[3 + i * N] = b[i];
    S[i + 3 * N] = b[i];
  }
  if (ancf_inertia_ldlt_available())
    /* an exactly singular K: L D L^T meets a zero pivot, and the LU of
     * shift-invert (too small for ARPACK) shows the singularity */
    expect(what, 3, m, S, 1, ANCF_INERTIA_LDLT,
           singular ? ANCF_INERTIA_SHIFT_INVERT : ANCF_INERTIA_LDLT,
           negative, singular);
  else
    printf("skip %s: no CHOLMOD in this build\n", what);
}

/* Cases 2 and 3: n = 40, tridiag(lo, 2 - c, up), rows holding x_0 and
 * x_39 (rows 0, 1, or 2 of them). */
static void tridiagonal_as(const char *what, double lo, double up, double c,
                           int rows, int known_symmetric, int method,
                           int want_method, long negative, int singular) {
  enum { n = 40 };
  static double S[MAXN * MAXN];
  int N = n + rows;
  memset(S, 0, sizeof S);
  for (int i = 0; i < n; i++) {
    S[i + i * N] = 2.0 - c;
    if (i + 1 < n) {
      S[(i + 1) + i * N] = lo;
      S[i + (i + 1) * N] = up;
    }
  }
  const int at[2] = {0, 39};
  const double scale[2] = {1000.0, 1.0};
  for (int k = 0; k < rows; k++) {
    S[(n + k) + at[k] * N] = scale[k];
    S[at[k] + (n + k) * N] = scale[k];
  }
  if (want_method == ANCF_INERTIA_LDLT && !ancf_inertia_ldlt_available()) {
    printf("skip %s: no CHOLMOD in this build\n", what);
    return;
  }
  expect(what, n, rows, S, known_symmetric, method, want_method, negative,
         singular);
}

static void tridiagonal(const char *what, double lo, double up, double c,
                        int rows, int method, long negative, int singular) {
  tridiagonal_as(what, lo, up, c, rows, lo == up, method, method, negative,
                 singular);
}

static void large(void) {
  const int methods[2] = {ANCF_INERTIA_LDLT, ANCF_INERTIA_SHIFT_INVERT};
  const double c0 = 4.0 * pow(sin(M_PI / 82.0), 2.0);
  char what[128];
  for (int k = 0; k < 2; k++) {
    const char *name = ancf_inertia_method_name(methods[k]);
    snprintf(what, sizeof what, "tridiagonal n = 40, c = 0.05 (%s)", name);
    tridiagonal(what, -1.0, -1.0, 0.05, 0, methods[k], 2, 0);
    snprintf(what, sizeof what,
             "tridiagonal n = 40, c = 0.05, x_0 = x_39 = 0 (%s)", name);
    tridiagonal(what, -1.0, -1.0, 0.05, 2, methods[k], 2, 0);
    snprintf(what, sizeof what,
             "tridiagonal n = 40, c = 4 sin^2(pi/82): singular (%s)", name);
    tridiagonal(what, -1.0, -1.0, c0, 0, methods[k], 0, 1);
  }
  tridiagonal("unsymmetric tridiag(-0.5, 1.95, -2), x_0 = x_39 = 0 "
              "(shift_invert)",
              -0.5, -2.0, 0.05, 2, ANCF_INERTIA_SHIFT_INVERT, 2, 0);
  /* not known symmetric, method auto: the values are tested; symmetric
   * ones go to L D L^T, unsymmetric ones to shift-invert */
  tridiagonal_as("auto, not known symmetric, symmetric values -> ldlt",
                 -1.0, -1.0, 0.05, 2, 0, ANCF_INERTIA_AUTO, ANCF_INERTIA_LDLT,
                 2, 0);
  tridiagonal_as("auto, unsymmetric values -> shift_invert", -0.5, -2.0,
                 0.05, 2, 0, ANCF_INERTIA_AUTO, ANCF_INERTIA_SHIFT_INVERT, 2,
                 0);
}

int main(void) {
  const double b1[3] = {0, 1, 0}, b2[3] = {1, 0, 0}, b3[3] = {1, 1, 0},
               b4[3] = {0, 1, 1}, b5[3] = {1, 0, 1};
  small("K = diag(1,-2,3), b = (0,1,0)", -2.0, b1, 0, 0);
  small("K = diag(1,-2,3), b = (1,0,0)", -2.0, b2, 1, 0);
  small("K = diag(1,-2,3), b = (1,1,0)", -2.0, b3, 1, 0);
  small("K = diag(1,-2,3), b = (0,1,1)", -2.0, b4, 0, 0);
  small("K = diag(1,-2,3), b = (1,0,1)", -2.0, b5, 1, 0);
  small("K = diag(1,-2,3), no row", -2.0, NULL, 1, 0);
  small("K = diag(1,-1,3), b = (1,1,0): singular", -1.0, b3, 0, 1);
  large();
  printf(failures ? "FAILED: %d\n" : "all passed\n", failures);
  return failures ? 1 : 0;
}
