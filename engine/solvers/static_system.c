/* static_system.c - the equations both static algorithms solve (see
 * statics.h): without joints R(u, lambda) = F(q) - Q(q, lambda) = 0 over
 * the free coordinates; with joints the unknowns y = [u, mu] add the
 * multipliers mu and the equations the constraints,
 *   G(y, lambda) = [R(u, lambda) + Phi_u^T mu;  Phi(u, lambda)] = 0,
 * with the saddle-point Jacobian [K + (Phi_u^T mu)_u, Phi_u^T; Phi_u, 0]
 * (saddle.h) on the project's sparse back ends. The load factor lambda is
 * the time of the joints' time functions (a prescribed motion follows its
 * ramp in statics as the loads do). */
#include <float.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "engine/solvers/statics.h"

void static_system_free(static_system *S) {
  ancf_saddle_free(S->sad);
  ancf_constraint_set_free(S->cs);
  ancf_assembly_free(S->a);
  free(S->K);
  memset(S, 0, sizeof *S);
}

int static_system_create(static_system *S, const ancf_scene *m,
                         const ancf_numerics *num, double joint_time,
                         ancf_error *err) {
  memset(S, 0, sizeof *S);
  S->scene = m;
  S->joint_time = joint_time;
  S->n = m->ndof;
  S->nm = m->nmultipliers;
  S->N = S->n + S->nm;
  ANCF_CALL(ancf_assembly_create(m, num->jacobian_finite_difference, &S->a,
                                 err));
  ANCF_CALL(ancf_assembly_set_threads(S->a, num->threads, err));
  if (S->nm == 0) {
    /* a view of the assembly's pattern (S->a owns the arrays) */
    S->pattern.n = S->a->n;
    S->pattern.nnz = S->a->nnz;
    S->pattern.colptr = S->a->colptr;
    S->pattern.rowind = S->a->rowind;
    return ANCF_OK;
  }
  ANCF_CALL(ancf_constraint_set_create(m, &S->cs, err));
  ANCF_CALL(ancf_saddle_create(S->a, S->cs, num->linear_solver,
                               ancf_scene_unsymmetric_reason(m, 1), 0,
                               &S->sad, err));
  S->pattern = S->sad->A;
  S->K = malloc(((size_t)S->a->nnz + 1) * sizeof *S->K);
  if (!S->K)
    return ancf_fail(err, ANCF_ERR_MEMORY, "out of memory");
  return ANCF_OK;
}

/* G_u += Phi_u^T mu, G_mu = Phi (the constraint set updated at u). */
static void add_joints(static_system *S, const double *y, double t,
                       double *G) {
  t = isnan(S->joint_time) ? t : S->joint_time;
  ancf_constraint_set_update(S->cs, y, t);
  ancf_constraint_set_add_transpose(S->cs, y + S->n, 1.0, G);
  ancf_constraint_set_residual(S->cs, y, t, G + S->n, NULL, NULL);
}

int static_system_residual(static_system *S, const double *y, double t,
                           double *G, ancf_error *err) {
  ANCF_CALL(ancf_assembly_static_residual(S->a, y, t, G, err));
  if (S->nm)
    add_joints(S, y, t, G);
  return ANCF_OK;
}

int static_system_jacobian(static_system *S, const double *y, double t,
                           double *values, double *G, ancf_error *err) {
  if (S->nm == 0)
    return ancf_assembly_static_jacobian(S->a, y, t, values, G, err);
  ANCF_CALL(ancf_assembly_static_jacobian(S->a, y, t, S->K, G, err));
  if (G)
    add_joints(S, y, t, G);
  else
    ancf_constraint_set_update(S->cs, y,
                               isnan(S->joint_time) ? t : S->joint_time);
  ancf_saddle_fill(S->sad, S->K, 1.0, 1.0, y + S->n, values);
  return ANCF_OK;
}

/* Unknown and residual scales (statics.h): us[d] = 1/L_ref for a position,
 * 1 for a gradient, 1/F_ref for a multiplier (a force); fs[d] = 1/(F_ref_d
 * + floor_d/tolerance) for a force row, 1/L_ref for a constraint row (its
 * violation as a length). work[N] is scratch. */
int static_scales(static_system *S, double tolerance, double *us, double *fs,
                  double *work, ancf_error *err) {
  const ancf_scene *m = S->scene;
  ancf_assembly *a = S->a;
  double L_ref = m->length_scale;
  double F_ref = ancf_assembly_load_scale(a, L_ref);
  for (int d = 0; d < m->ndof; d++) {
    int coord = m->coord_of_dof[d];
    int is_pos = ancf_scene_is_position(m, coord);
    us[d] = is_pos ? 1.0 / L_ref : 1.0;
    fs[d] = is_pos ? 1.0 / F_ref : 1.0 / (F_ref * L_ref);
  }
  for (int r = 0; r < S->nm; r++) {
    us[S->n + r] = 1.0 / F_ref;
    fs[S->n + r] = 1.0 / L_ref;
  }
  /* Round-off floor of the residual: a strain is computed to an absolute
   * error ~ eps, so row i of R cannot be resolved below ~ eps K_ii s_i
   * (s_i = L_ref for positions, 1 for gradients; K at the reference). A
   * small load on a stiff structure (P = 1e-6 EA) would otherwise never
   * meet a load-relative tolerance. Rows are scaled by
   * 1 / (F_ref_i + floor_i / tolerance): converged means
   * |R_i| <= tolerance F_ref_i + floor_i. */
  double *K = malloc(((size_t)a->nnz + 1) * sizeof *K);
  if (!K)
    return ancf_fail(err, ANCF_ERR_MEMORY, "out of memory");
  ancf_scene_restrict(m, m->q_ref, work);
  int rc = ancf_assembly_static_jacobian(a, work, 0.0, K, NULL, err);
  if (rc != ANCF_OK) {
    free(K);
    return rc;
  }
  for (int64_t col = 0; col < a->n; col++)
    for (int64_t p = a->colptr[col]; p < a->colptr[col + 1]; p++)
      if (a->rowind[p] == col) {
        double floor_i = 1e3 * DBL_EPSILON * fabs(K[p]) / us[col];
        fs[col] = 1.0 / (1.0 / fs[col] + floor_i / tolerance);
      }
  free(K);
  return ANCF_OK;
}

/* Multipliers of the state y (NULL without joints), for the outputs. */
const double *static_system_multipliers(const static_system *S,
                                        const double *y) {
  return S->nm ? y + S->n : NULL;
}
