/* statics.h - what the two algorithms of `solver.type: static` share:
 * load stepping with KINSOL (static_load.c, `control: load`) and the
 * arc-length continuation (static_arc_length.c, `control: arc_length`).
 * Private to these two files.
 *
 * Both solve R(u, lambda) = F(q) - Q(q, lambda) = 0 over the free
 * coordinates, with the joints' multipliers and constraint rows when the
 * scene has joints (static_system), with the same unknown and residual
 * scales (static_scales),
 * so that their tolerances mean the same: positions by 1/L_ref, gradients
 * by 1; force rows by 1/F_ref, gradient rows (moments) by 1/(F_ref L_ref),
 * with L_ref the smallest element size and F_ref the size of the applied
 * loads at lambda = 1, floored at the round-off level of each row.
 */
#ifndef ANCF_STATICS_H
#define ANCF_STATICS_H

#include "engine/core/assembly.h"
#include "engine/core/constraint_set.h"
#include "engine/core/scene.h"
#include "engine/linalg/sparse.h"
#include "engine/solvers/saddle.h"
#include "engine/solvers/solver.h"

typedef struct static_config {
  int control;    /* 0 load (factor stepped 0 -> 1), 1 arc_length          */
  int steps;
  int max_cutbacks;
  int max_iterations;
  double tolerance;
  double step_tolerance;
  int line_search; /* 0 never, 1 always, 2 auto: Newton, line search on retry */
  int predictor;  /* 0 none, 1 secant */
  /* control: arc_length (static_arc_length.c) */
  double arc_length, arc_length_min, arc_length_max;
  double arc_load_weight;      /* psi: weight of the load factor in the arc  */
  int arc_target_iterations;
  int arc_max_steps;
  double end_load_factor;
  /* the time at which the joints are evaluated (prescribed motions,
   * motors); NAN: the load factor, as the loads (the default) */
  double joint_time;
  /* the inertia of the tangent at every converged step: enum
   * ancf_inertia_method (NONE: off; static_stability.c) */
  int inertia;
} static_config;

/* The equations (static_system.c): without joints R = F - Q over the n
 * free coordinates; with joints also the multipliers, y = [u, mu] and
 * G = [R + Phi_u^T mu; Phi] (N = n + nm unknowns). */
typedef struct static_system {
  const ancf_scene *scene;
  ancf_assembly *a;
  ancf_constraint_set *cs; /* NULL without joints                          */
  ancf_saddle *sad;        /* the pattern with joints, else NULL           */
  ancf_csc pattern;        /* of the Jacobian: the assembly's or sad->A    */
  int n, nm, N;
  double *K;               /* [nnz] the tangent scratch (with joints)      */
  double joint_time;       /* static_config.joint_time                     */
} static_system;
int static_system_create(static_system *S, const ancf_scene *m,
                         const ancf_numerics *num, double joint_time,
                         ancf_error *err);
void static_system_free(static_system *S);
/* G[N] at (y, load factor t). */
int static_system_residual(static_system *S, const double *y, double t,
                           double *G, ancf_error *err);
/* values [pattern.nnz] = dG/dy at (y, t), and G[N] too if not NULL. */
int static_system_jacobian(static_system *S, const double *y, double t,
                           double *values, double *G, ancf_error *err);
/* The multipliers of y (NULL without joints). */
const double *static_system_multipliers(const static_system *S,
                                        const double *y);
/* Unknown scales us[N] and residual scales fs[N] (see the header and
 * static_system.c); work[N] is scratch. */
int static_scales(static_system *S, double tolerance, double *us, double *fs,
                  double *work, ancf_error *err);

/* The stability of converged states (static_stability.c): the inertia of
 * the tangent on the joints' manifold, reported through io->inertia. */
typedef struct static_stability {
  ancf_inertia *I;   /* NULL: not asked (inertia: none, or io->inertia NULL) */
  double *J;         /* [pattern nnz] the tangent, when the caller has none */
} static_stability;
/* For the system S and the method of static_config.inertia. */
int static_stability_create(static_stability *T, const static_system *S,
                            int method, const ancf_solver_io *io,
                            ancf_error *err);
/* Reports the inertia at (y, load factor t), step `step`, through
 * io->inertia: J the system's Jacobian there on S->pattern, or NULL
 * (assembled here). Nothing if T is off. */
int static_stability_report(static_stability *T, static_system *S,
                            const double *y, double t, const double *J,
                            long step, ancf_solver_io *io, ancf_error *err);
void static_stability_free(static_stability *T);

/* `control: arc_length` (static_arc_length.c). */
int static_run_arc_length(const ancf_scene *m, const static_config *c,
                          const ancf_numerics *num, ancf_solver_io *io,
                          ancf_run_stats *st, ancf_error *err);

#endif
