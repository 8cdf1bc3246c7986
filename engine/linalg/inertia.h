/* inertia.h - the inertia of a sparse saddle-point matrix: how many
 * eigenvalues of A restricted to the null space of B are negative (and
 * whether one is near zero), for
 *
 *   S = [A  B^T]   (A n x n, B m x n, full row rank; N = n + m),
 *       [B  0  ]
 *
 * the tangent of a static equilibrium with joints (A the tangent stiffness
 * with the joints' (Phi_u^T mu)_u, B = Phi_u), or A alone (m = 0). With Z
 * a basis of null(B), Sylvester's law of inertia and Haynsworth's inertia
 * additivity give (Gould 1985, "On practical conditions for the existence
 * and uniqueness of solutions to the general equality quadratic
 * programming problem", Math Prog 32:90-99; Nocedal & Wright, Numerical
 * Optimization, 2nd ed., Lemma 16.3)
 *
 *   inertia(S) = inertia(Z^T A Z) + (m, m, 0)   (positive, negative, zero)
 *
 * so neg(Z^T A Z) = neg(S) - m (docs/continuation.md, "Stability").
 *
 * Two methods (inertia.c chooses, inertia_ldlt.c and
 * inertia_shift_invert.c compute):
 *   ANCF_INERTIA_LDLT          symmetric S: the signs of D of CHOLMOD's
 *                              simplicial L D L^T (no pivoting) of a
 *                              congruent matrix, exact by Sylvester's law;
 *                              only in builds with ANCF_WITH_CHOLMOD;
 *   ANCF_INERTIA_SHIFT_INVERT  any S: the eigenvalues nearest 0 of the
 *                              restricted pencil by ARPACK's implicitly
 *                              restarted Arnoldi method in shift-invert
 *                              mode on an LU of S (KLU or UMFPACK); a
 *                              count among those computed.
 * The pattern is analysed once (create); compute takes new values.
 */
#ifndef ANCF_INERTIA_H
#define ANCF_INERTIA_H

#include "engine/base/status.h"
#include "engine/base/timing.h"
#include "engine/linalg/csc.h"

enum ancf_inertia_method {
  ANCF_INERTIA_NONE = 0,          /* not computed (off, or it failed)   */
  ANCF_INERTIA_LDLT = 1,
  ANCF_INERTIA_SHIFT_INVERT = 2,
  ANCF_INERTIA_AUTO = 3           /* LDLT where it can, else shift-invert */
};

/* An eigenvalue of the equilibrated restricted matrix (entries of size 1,
 * inertia.c) of magnitude at most this is "zero": the tangent is
 * singular (a limit or bifurcation point, a mechanism), and such an
 * eigenvalue is not counted as negative. ~450 machine epsilon, the
 * round-off of the assembled tangent (static_system.c). Measured
 * (docs/continuation.md, "Stability of the equilibria"): the zero of a
 * mechanism comes out at 1e-16 to 5e-15; the softest mode of an unloaded
 * straight cantilever at 5e-9 with 100 elements, 6e-11 with 300, 5e-13
 * with 1000 (as N^-4), its sign still right at 1e-14. */
#define ANCF_INERTIA_ZERO 1e-13

/* Eigenvalues the shift-invert method computes (at most; fewer for small
 * problems). */
#define ANCF_INERTIA_NEV 6

typedef struct ancf_inertia_result {
  int method;       /* enum ancf_inertia_method that gave it; NONE: failed */
  /* eigenvalues of Z^T A Z below -ANCF_INERTIA_ZERO; -1 unknown */
  long negative;
  int singular;     /* an eigenvalue of magnitude <= ANCF_INERTIA_ZERO     */
  /* shift-invert: every eigenvalue computed is negative, so there may be
   * more than `negative` */
  int lower_bound;
  /* the eigenvalue nearest zero (equilibrated scale): LDLT by 4 steps of
   * inverse iteration (its magnitude an upper bound), shift-invert the
   * computed one; NAN unknown */
  double nearest;
  /* why the method is not the one asked for, or why it failed ("" none) */
  char note[160];
} ancf_inertia_result;

typedef struct ancf_inertia ancf_inertia;

/* 1 if ANCF_INERTIA_LDLT is compiled in (CHOLMOD). */
int ancf_inertia_ldlt_available(void);

/* For S on the pattern P (N x N, full storage of both triangles; its m x m
 * block (rows and columns >= n) must be empty), the first n rows A's.
 * symmetric: the caller knows S's values are symmetric (else they are
 * tested at each compute, and LDLT used where they are). method: enum
 * ancf_inertia_method (not NONE); LDLT for an S not known symmetric, or
 * without CHOLMOD, is an input error. timings (may be NULL): the record its
 * factorizations and solves are timed into (timings->inertia). P must
 * outlive the object. */
int ancf_inertia_create(const ancf_csc *P, int n, int symmetric, int method,
                        ancf_timings *timings, ancf_inertia **out,
                        ancf_error *err);
/* The inertia of S with values[P->nnz] (in P's order) into *r. LDLT that
 * breaks down (a zero pivot) or gives an impossible count falls back to
 * shift-invert (r->note says why). A failure of both is no error: r->method
 * NONE, negative -1, r->note says why; only out of memory is. */
int ancf_inertia_compute(ancf_inertia *I, const double *values,
                         ancf_inertia_result *r, ancf_error *err);
void ancf_inertia_free(ancf_inertia *I);
/* "ldlt", "shift_invert", "none" */
const char *ancf_inertia_method_name(int method);

#endif
