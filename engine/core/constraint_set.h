/* constraint_set.h - the scene's joints as one system over the free
 * coordinates u (q = expand(u), engine/core/scene.h):
 *   Phi(u, t) [m], its Jacobian Phi_u (sparse: the entries of every kind's
 *   Phi_q whose coordinate is free), Phi_t, Phi_tt [m], and, for kinds that
 *   are nonlinear in q, the entries of the row Hessians H_r = d2 Phi_r/du2
 *   with both coordinates free, from which the solvers form
 *     (Phi_u^T lambda)_u = sum_r lambda_r H_r        (n x n, the geometric
 *                                                     stiffness of joints)
 *     (Phi_u w)_u        : row r = w^T H_r           (m x n)
 *     (Phi_u w)_u w      : row r = w^T H_r w         (m, accelerations).
 * Entries with a fixed coordinate are dropped: a fixed coordinate does not
 * vary, so its column of Phi_u and of H_r never enters the equations.
 *
 * The patterns are fixed at creation (the solvers build their CSC patterns
 * from them once). Values are evaluated at the current (u, t) by
 * ancf_constraint_set_update; a set whose kinds are all linear evaluates
 * Phi_u once, at creation, and update does nothing (the fast path of
 * linear scenes). Allocation-free after creation.
 */
#ifndef ANCF_CONSTRAINT_SET_H
#define ANCF_CONSTRAINT_SET_H

#include <stdint.h>

#include "engine/base/status.h"
#include "engine/core/scene.h"

typedef struct ancf_constraint_set {
  const ancf_scene *scene;
  int n, m;            /* free coordinates, constraint rows                 */
  int linear;          /* every kind is linear in q                         */
  /* Phi_u: nphi entries (row phi_row, free column phi_col, value phi_val) */
  int nphi;
  int64_t *phi_row, *phi_col;
  double *phi_val;
  /* Hessian entries: (row h_row; free coordinates h_i, h_j; value h_val) */
  int nhess;
  int64_t *h_row, *h_i, *h_j;
  double *h_val;
  /* private: where the kept entries come from in the kinds' full lists */
  int nall, nhall;     /* entries of all kinds, fixed columns included     */
  int *phi_src, *h_src;
  double *all_val, *hall_val;
  double *q;           /* [ncoord] scratch                                 */
} ancf_constraint_set;

int ancf_constraint_set_create(const ancf_scene *s, ancf_constraint_set **out,
                               ancf_error *err);
void ancf_constraint_set_free(ancf_constraint_set *cs);

/* Phi_u and the Hessian entries at (u, t) (nothing for a linear set). */
void ancf_constraint_set_update(ancf_constraint_set *cs, const double *u,
                                double t);
/* phi[m] = Phi(u, t); phi_t, phi_tt [m] too if not NULL. */
void ancf_constraint_set_residual(ancf_constraint_set *cs, const double *u,
                                  double t, double *phi, double *phi_t,
                                  double *phi_tt);
/* y[n] += s Phi_u^T lambda */
void ancf_constraint_set_add_transpose(const ancf_constraint_set *cs,
                                       const double *lambda, double s,
                                       double *y);
/* y[m] = Phi_u x */
void ancf_constraint_set_times(const ancf_constraint_set *cs, const double *x,
                               double *y);
/* The first constraint row that is linearly dependent on the rows before
 * it at the state of the last update (a redundant joint, or one that holds
 * only what other joints hold), or -1 if Phi_u has full row rank: from a
 * sparse LU of [I Phi_u^T; Phi_u 0], whose Schur complement -Phi_u Phi_u^T
 * is singular exactly when Phi_u is rank deficient. Rows are in joint order,
 * so the row is in the later of two joints that repeat each other, never
 * in the earlier one (whatever the LU's ordering). Cost: one factorization
 * when Phi_u has full rank; 1 + ceil(log2 m) when not (a bisection on the
 * number of leading rows: the shortest dependent prefix ends at the row). */
int ancf_constraint_set_redundant_row(const ancf_constraint_set *cs,
                                      long *row, ancf_error *err);

/* A rank test of any subset of Phi_u's rows (at the last update), for the
 * messages that name the joints a redundant one repeats. */
typedef struct ancf_rank_probe ancf_rank_probe;
int ancf_rank_probe_create(const ancf_constraint_set *cs,
                           ancf_rank_probe **out, ancf_error *err);
/* *dependent = 1 if the rows r with use[r] (all rows: use NULL) are
 * linearly dependent; one sparse LU. */
int ancf_rank_probe_dependent(ancf_rank_probe *p, const unsigned char *use,
                              int *dependent, ancf_error *err);
void ancf_rank_probe_free(ancf_rank_probe *p);
/* y[m] += (Phi_u w)_u w (0 for a linear set) */
void ancf_constraint_set_add_quadratic(const ancf_constraint_set *cs,
                                       const double *w, double *y);

#endif
