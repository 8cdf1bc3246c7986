/* static_stability.c - the stability of the static equilibria of
 * `solver.type: static` (load stepping and arc length): at every
 * converged step the inertia of the tangent restricted to the joints'
 * manifold, reported through io->inertia (docs/continuation.md,
 * "Stability").
 *
 * The system's Jacobian at a converged state (static_system.c) is the
 * saddle-point matrix
 *   S = [K + (Phi_u^T mu)_u   Phi_u^T]   (K = dR/du over the free
 *       [Phi_u                0      ]    coordinates),
 * or K alone without joints. The state is stable when the second
 * variation of the potential energy on the constraint manifold, Z^T (K +
 * (Phi_u^T mu)_u) Z with Z a basis of null(Phi_u), is positive definite
 * (the second-order condition of a constrained minimum; Nocedal & Wright,
 * Numerical Optimization, 2nd ed., Thm. 12.6); its negative eigenvalues
 * count the directions in which the state is unstable. They are the
 * inertia of S less the joint rows (engine/linalg/inertia.h: L D L^T by
 * CHOLMOD for a symmetric tangent, else shift-invert by ARPACK).
 * A tangent that is not symmetric (follower loads, damped force elements,
 * friction: ancf_scene_unsymmetric_reason) goes to shift-invert.
 * Cost: load stepping assembles the tangent at the converged state once
 * more (KINSOL's last one is at the previous iterate); arc length has it
 * (its convergence test assembled it); then one symbolic analysis per run
 * and one factorization and four solves per step.
 */
#include <stdlib.h>
#include <string.h>

#include "engine/solvers/statics.h"

void static_stability_free(static_stability *T) {
  ancf_inertia_free(T->I);
  free(T->J);
  memset(T, 0, sizeof *T);
}

int static_stability_create(static_stability *T, const static_system *S,
                            int method, const ancf_solver_io *io,
                            ancf_error *err) {
  memset(T, 0, sizeof *T);
  if (method == ANCF_INERTIA_NONE || !io->inertia)
    return ANCF_OK;
  const char *why = ancf_scene_unsymmetric_reason(S->scene, 0);
  if (method == ANCF_INERTIA_LDLT && why)
    return ancf_fail(err, ANCF_ERR_INPUT,
                     "solver.inertia: ldlt needs a symmetric tangent, and "
                     "this scene has %s: use auto or shift_invert",
                     why);
  T->J = malloc(((size_t)S->pattern.nnz + 1) * sizeof *T->J);
  if (!T->J)
    return ancf_fail(err, ANCF_ERR_MEMORY, "out of memory");
  return ancf_inertia_create(&S->pattern, S->n, why == NULL, method,
                             &S->a->timings, &T->I, err);
}

int static_stability_report(static_stability *T, static_system *S,
                            const double *y, double t, const double *J,
                            long step, ancf_solver_io *io, ancf_error *err) {
  if (!T->I)
    return ANCF_OK;
  if (!J) {
    ANCF_CALL(static_system_jacobian(S, y, t, T->J, NULL, err));
    J = T->J;
  }
  ancf_inertia_result r;
  ANCF_CALL(ancf_inertia_compute(T->I, J, &r, err));
  io->inertia(io->ctx, step, t, &r);
  return ANCF_OK;
}
