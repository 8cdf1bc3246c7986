/* inertia_shift_invert.c - the eigenvalues of the restricted tangent
 * nearest zero, for the count of inertia.h where L D L^T cannot give it
 * (an unsymmetric tangent, a build without CHOLMOD, a zero pivot).
 *
 * Computes: the ANCF_INERTIA_NEV eigenvalues lambda nearest sigma of
 *   Z^T A~ Z v = lambda v        (A~, B~ the equilibrated blocks, inertia.c)
 * by ARPACK-ng's implicitly restarted Arnoldi method (dnaupd/dneupd,
 * Lehoucq, Sorensen & Yang, ARPACK Users' Guide, SIAM 1998) in
 * shift-invert mode 3 on the u-space: OP x is the u-part y of
 *   [A~ - sigma I, B~^T; B~, 0] [y; nu] = [x; 0],
 * that is y = Z (Z^T (A~ - sigma I) Z)^-1 Z^T x (Z orthonormal in null(B~)):
 * its largest eigenvalues are 1 / (lambda - sigma) on range(Z), 0 on the
 * rest (the spectral transformation, Ericsson & Ruhe, Math Comp 35, 1980,
 * as in engine/solvers/modal.c, with the unit matrix for the mass). The
 * saddle matrix is factored by the project's LU (KLU or UMFPACK: `auto`
 * for an unsymmetric matrix, lu.h). sigma = 0, or -1e-8 if that is an
 * eigenvalue (the LU fails). Negative: Re lambda < -ANCF_INERTIA_ZERO;
 * singular: |lambda| <= ANCF_INERTIA_ZERO.
 * Known limits: a count among the eigenvalues computed: a negative
 * eigenvalue farther from zero than the ANCF_INERTIA_NEV nearest is
 * missed (all computed negative: lower_bound). For an unsymmetric tangent
 * the eigenvalues are those of the pencil in the equilibrated metric: a
 * real eigenvalue through zero (divergence: a limit or bifurcation point)
 * is found in any metric, complex pairs (flutter) are a question of
 * dynamics that a static tangent cannot settle. Problems with fewer than
 * 3 free directions (n - m) are not handled (ARPACK needs ncv > nev + 1).
 */
#include "engine/linalg/inertia_internal.h"

#include <arpack/arpack.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

typedef struct si_work {
  int n, nev, ncv, lworkl;
  double *resid, *V, *workd, *workl, *dr, *di, *workev;
  int *select;
  int iparam[11], ipntr[14];
} si_work;

static void si_free(si_work *W) {
  free(W->resid);
  free(W->V);
  free(W->workd);
  free(W->workl);
  free(W->dr);
  free(W->di);
  free(W->workev);
  free(W->select);
}

static int si_alloc(si_work *W, int n, int nev, int ncv, ancf_error *err) {
  memset(W, 0, sizeof *W);
  W->n = n;
  W->nev = nev;
  W->ncv = ncv;
  W->lworkl = 3 * ncv * ncv + 6 * ncv;
  W->resid = malloc((size_t)n * sizeof *W->resid);
  W->V = malloc((size_t)n * (size_t)ncv * sizeof *W->V);
  W->workd = malloc(3 * (size_t)n * sizeof *W->workd);
  W->workl = malloc((size_t)W->lworkl * sizeof *W->workl);
  W->dr = malloc(((size_t)nev + 1) * sizeof *W->dr);
  W->di = malloc(((size_t)nev + 1) * sizeof *W->di);
  W->workev = malloc(3 * (size_t)ncv * sizeof *W->workev);
  W->select = calloc((size_t)ncv, sizeof *W->select);
  if (!W->resid || !W->V || !W->workd || !W->workl || !W->dr || !W->di ||
      !W->workev || !W->select)
    return ancf_fail(err, ANCF_ERR_MEMORY,
                     "out of memory for ARPACK (%d x %d Arnoldi vectors)", n,
                     ncv);
  return ANCF_OK;
}

/* tv <- the scaled S - sigma [I 0; 0 0] on T; the LU of it. 0 with *ok 0
 * if it is singular. */
static int si_factor(ancf_inertia *I, double sigma, int *ok,
                     ancf_error *err) {
  *ok = 0;
  if (!I->lu)
    ANCF_CALL(ancf_lu_create(&I->T, ANCF_LINEAR_AUTO, NULL, &I->lu, err));
  memset(I->tv, 0, (size_t)I->T.nnz * sizeof *I->tv);
  for (int64_t p = 0; p < I->P->nnz; p++)
    I->tv[I->pos[p]] += I->scaled[p];
  for (int i = 0; i < I->n; i++)
    I->tv[I->diag[i]] -= sigma;
  ancf_error e;
  int rc = ancf_lu_factor(I->lu, I->tv, &e);
  if (rc == ANCF_ERR_MEMORY) {
    *err = e;
    return rc;
  }
  *ok = rc == ANCF_OK;
  return ANCF_OK;
}

/* y[n] = OP x[n] (the header). */
static int si_apply(ancf_inertia *I, const double *x, double *y,
                    ancf_error *err) {
  memcpy(I->x, x, (size_t)I->n * sizeof *x);
  memset(I->x + I->n, 0, (size_t)I->m * sizeof *I->x);
  ANCF_CALL(ancf_lu_solve(I->lu, I->x, err));
  memcpy(y, I->x, (size_t)I->n * sizeof *y);
  return ANCF_OK;
}

/* dnaupd's reverse-communication loop and dneupd; *nconv the eigenvalues
 * found (in W->dr, W->di, already lambda = sigma + 1/theta). */
static int si_arnoldi(ancf_inertia *I, si_work *W, double sigma, int *nconv,
                      ancf_error *err) {
  double *w = W->workd; /* the start: OP of a fixed vector (in range Z) */
  for (int i = 0; i < W->n; i++)
    w[i] = 1.0 + 0.5 * sin(1.0 + i);
  ANCF_CALL(si_apply(I, w, W->resid, err));
  int ido = 0, info = 1;
  memset(W->iparam, 0, sizeof W->iparam);
  W->iparam[0] = 1;   /* exact shifts */
  W->iparam[2] = 300; /* restarts */
  W->iparam[6] = 3;   /* shift-invert */
  for (;;) {
    dnaupd_c(&ido, "I", W->n, "LM", W->nev, 1e-10, W->resid, W->ncv, W->V,
             W->n, W->iparam, W->ipntr, W->workd, W->workl, W->lworkl, &info);
    if (ido != -1 && ido != 1)
      break;
    ANCF_CALL(si_apply(I, W->workd + W->ipntr[0] - 1,
                       W->workd + W->ipntr[1] - 1, err));
  }
  *nconv = 0;
  if (info < 0 || (info != 0 && info != 1) || W->iparam[4] < 1)
    return ANCF_OK;
  int rinfo = 0;
  dneupd_c(0, "A", W->select, W->dr, W->di, W->V, W->n, sigma, 0.0,
           W->workev, "I", W->n, "LM", W->nev, 1e-10, W->resid, W->ncv, W->V,
           W->n, W->iparam, W->ipntr, W->workd, W->workl, W->lworkl, &rinfo);
  if (rinfo == 0)
    *nconv = W->iparam[4] < W->nev ? W->iparam[4] : W->nev;
  return ANCF_OK;
}

/* The count from the eigenvalues (header). */
static void si_count(const si_work *W, int nconv, int room,
                     ancf_inertia_result *r) {
  long neg = 0;
  double best = INFINITY;
  r->nearest = NAN;
  for (int i = 0; i < nconv; i++) {
    double mag = hypot(W->dr[i], W->di[i]);
    neg += W->dr[i] < -ANCF_INERTIA_ZERO;
    if (mag < best) {
      best = mag;
      r->nearest = W->dr[i];
    }
  }
  r->method = ANCF_INERTIA_SHIFT_INVERT;
  r->negative = neg;
  r->singular = !(best > ANCF_INERTIA_ZERO);
  r->lower_bound = neg == nconv && nconv < room;
}

/* note += "; " text (or text into an empty note), cut to its size. */
static void note_add(char *note, size_t size, const char *text) {
  size_t len = strlen(note);
  if (len > 0 && len + 2 < size) {
    memcpy(note + len, "; ", 3);
    len += 2;
  }
  size_t room = size - 1 - len, t = strlen(text);
  memcpy(note + len, text, t < room ? t : room);
  note[len + (t < room ? t : room)] = '\0';
}

int inertia_shift_invert(ancf_inertia *I, ancf_inertia_result *r,
                         ancf_error *err) {
  int room = I->n - I->m; /* dimension of null(B) */
  int nev = room - 2 < ANCF_INERTIA_NEV ? room - 2 : ANCF_INERTIA_NEV;
  double sigma = 0.0;
  int ok, regular;
  ANCF_CALL(si_factor(I, sigma, &regular, err));
  ok = regular;
  if (!regular) { /* 0 is an eigenvalue: the tangent is singular */
    r->method = ANCF_INERTIA_SHIFT_INVERT;
    r->singular = 1;
    r->nearest = 0.0;
    sigma = -1e-8;
    if (nev >= 1)
      ANCF_CALL(si_factor(I, sigma, &ok, err));
  }
  if (nev < 1 || !ok) {
    char text[112];
    snprintf(text, sizeof text,
             nev < 1 ? "shift-invert needs 3 free directions, the tangent "
                       "has %d"
                     : "the tangent could not be factored (LU) at either "
                       "shift (%d free directions)",
             room);
    note_add(r->note, sizeof r->note, text);
    return ANCF_OK;
  }
  int ncv = 2 * nev + 1 > 20 ? 2 * nev + 1 : 20;
  if (ncv > room)
    ncv = room;
  if (!I->si) { /* the Arnoldi work space, once: sizes do not change */
    I->si = calloc(1, sizeof(si_work));
    if (!I->si)
      return ancf_fail(err, ANCF_ERR_MEMORY, "out of memory");
    ANCF_CALL(si_alloc(I->si, I->n, nev, ncv, err));
  }
  si_work *W = I->si;
  int nconv = 0;
  ANCF_CALL(si_arnoldi(I, W, sigma, &nconv, err));
  if (nconv > 0) {
    si_count(W, nconv, room, r);
    r->singular |= !regular;
  } else {
    note_add(r->note, sizeof r->note, "ARPACK found no eigenvalue near zero");
  }
  return ANCF_OK;
}

void inertia_shift_invert_free(void *state) {
  if (!state)
    return;
  si_free(state);
  free(state);
}
