/* dynamics.h - what the dynamic solvers (ida.c, generalized_alpha.c) share:
 * the constrained equations of motion over the free coordinates u,
 *   M u'' + C u' + Phi_u^T lambda + F(u) - Q(u, t) = 0,   Phi(u, t) = 0,
 * with M the constant consistent mass matrix (assembled once on the
 * stiffness pattern), C = alpha M + beta K_ref optional Rayleigh damping,
 * the joints as a constraint set (engine/core/constraint_set.h: Phi_u at
 * the current state, and the Hessian terms of nonlinear kinds), consistent
 * initial values, energy and constraint monitors.
 */
#ifndef ANCF_DYNAMICS_H
#define ANCF_DYNAMICS_H

#include "engine/base/status.h"
#include "engine/core/assembly.h"
#include "engine/core/constraint_set.h"
#include "engine/core/scene.h"
#include "engine/linalg/sparse.h"
#include "engine/solvers/saddle.h"
#include "engine/solvers/solver.h"

typedef struct ancf_dynamics {
  const ancf_scene *model;
  ancf_assembly *a;
  int n;               /* free coordinates                                  */
  int m;               /* multipliers                                       */
  double *mass;        /* [nnz] M on the stiffness pattern                   */
  double *damping;     /* [nnz] C, or NULL without damping                   */
  /* [nnz] dR/dw of the force elements at the last Jacobian (their
   * -dQ/dv: dampers), or NULL when none depends on the velocities */
  double *force_damping;
  /* M = Ms (x) I3 over coordinate slots (the 3 components of r, r_x or r_y
   * of a node), when every element's mass has that form (beam and shell
   * do): Ms has a ninth of M's entries, so M x moves a ninth of the memory
   * (ancf_dynamics_mass_times). ns = 0: M x on the stiffness pattern. */
  int64_t ns;
  int64_t *ms_colptr, *ms_rowind;
  double *ms_val;
  double *xs, *ys;     /* [ncoord] scratch of the slot product               */
  ancf_constraint_set *cs; /* the joints: Phi, Phi_u, Hessian entries   */
  int linear_solver;   /* the case's solver.linear_solver                   */
  double *q;           /* [ncoord] scratch                                  */
  double *work;        /* [n + m] scratch                                   */
  double *phi_t, *phi_tt; /* [m]                                            */
  double *phi;            /* [m] scratch                                    */
  double length_scale;
} ancf_dynamics;

int ancf_dynamics_create(const ancf_scene *m, const ancf_numerics *num,
                         ancf_dynamics **out, ancf_error *err);
void ancf_dynamics_free(ancf_dynamics *d);

/* y[n] = M x (the slot form if there is one, else the pattern) */
void ancf_dynamics_mass_times(const ancf_dynamics *d, const double *x,
                              double *y);
/* y[n] = A x for a matrix on the stiffness pattern (values[nnz]) */
void ancf_dynamics_pattern_times(const ancf_dynamics *d, const double *values,
                                 const double *x, double *y);

/* The saddle-point matrix of the scene (saddle.h) with an LU of the case's
 * back end: the iteration matrix of generalized-alpha and the system of the
 * consistent initial values. */
int ancf_dynamics_saddle(const ancf_dynamics *d, ancf_saddle **out,
                         ancf_error *err);

/* Consistent initial values at t0: positions projected onto Phi = 0
 * (Newton, M-orthogonal steps), velocities onto Phi_u w + Phi_t = 0
 * (M-orthogonally, from the case's initial velocities), then accelerations
 * and multipliers from
 *   [M Phi_u^T; Phi_u 0] [a; lambda] = [Q - F - C w; -Phi_tt - (Phi_u w)_u w].
 * u, w, acc [n]; lambda [m]. s: a saddle matrix of this scene to factor
 * (its KLU analysis is reused, e.g. generalized-alpha's iteration matrix), or
 * NULL to make a temporary one. Not IDACalcIC (docs/solver-stack.md). */
int ancf_dynamics_initial(ancf_dynamics *d, ancf_saddle *s, double t0,
                          double *u, double *w, double *acc, double *lambda,
                          ancf_error *err);

/* The pieces of ancf_dynamics_initial, for a method that projects its
 * state (explicit_rk.c). The constraint set must be updated to (u, t0).
 * Positions onto Phi(u, t0) = 0 by Newton with M-orthogonal steps,
 * leaving s factored with M and Phi_u at the projected u: */
int ancf_dynamics_project_positions(ancf_dynamics *d, ancf_saddle *s,
                                    double t0, double *u, ancf_error *err);
/* velocities onto Phi_u w + Phi_t = 0, M-orthogonally (s factored at u): */
int ancf_dynamics_project_velocities(ancf_dynamics *d, ancf_saddle *s,
                                     double t0, const double *u, double *w,
                                     ancf_error *err);
/* accelerations acc [n] and multipliers lambda [m] at (u, w) (s factored
 * at u). */
int ancf_dynamics_accelerations(ancf_dynamics *d, ancf_saddle *s, double t0,
                                const double *u, const double *w, double *acc,
                                double *lambda, ancf_error *err);

/* Energies and constraint violation at a state, for probes.csv. */
int ancf_dynamics_monitors(ancf_dynamics *d, const double *u, const double *w,
                           double t, ancf_monitors *mon, ancf_error *err);

/* Common options of the dynamic solvers. */
typedef struct ancf_dynamic_times {
  double t_end;            /* end time                                       */
  double output_interval;  /* output every ... (simulated seconds)          */
} ancf_dynamic_times;
int ancf_dynamic_times_read(ancf_options *o, ancf_dynamic_times *t,
                            ancf_error *err);

#endif
