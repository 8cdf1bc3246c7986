/* revolute_angle.c - the angle about a revolute joint's axis and its
 * derivatives (revolute_angle.h; the formulas are in its header). */
#include "engine/core/forces/revolute_angle.h"

#include <math.h>
#include <string.h>

#include "engine/core/scene.h"

int ancf_revolute_angle_build(ancf_revolute_angle *A, ancf_force_element *fe,
                              const ancf_scene *scene, int joint,
                              ancf_error *err) {
  ancf_point_ref at, to, at_x, to_x;
  double axis[3], t1[3], t2[3];
  memset(A, 0, sizeof *A);
  ANCF_CALL(ancf_constraint_rotation_axis(&scene->constraints[joint], &at,
                                          &to, axis, err));
  ANCF_CALL(ancf_force_add_point(fe, scene, &at, &at_x, err));
  memset(&to_x, 0, sizeof to_x); /* ground: no blocks, no frame */
  if (to.nblocks)
    ANCF_CALL(ancf_force_add_point(fe, scene, &to, &to_x, err));
  ancf_perpendiculars(axis, t1, t2);
  ancf_lvec a1, a2, b;
  ancf_lvec_direction(&a1, to.nblocks ? &to_x : NULL, t1);
  ancf_lvec_direction(&a2, to.nblocks ? &to_x : NULL, t2);
  ancf_lvec_direction(&b, &at_x, t1);
  ANCF_CALL(ancf_force_quadratic_init(&A->s, fe->ncoord, err));
  ANCF_CALL(ancf_force_quadratic_init(&A->c, fe->ncoord, err));
  ancf_force_quadratic_add_dot(&A->s, 1.0, &b, &a2);
  ancf_force_quadratic_add_dot(&A->c, 1.0, &b, &a1);
  return ANCF_OK;
}

void ancf_revolute_angle_free(ancf_revolute_angle *A) {
  ancf_force_quadratic_free(&A->s);
  ancf_force_quadratic_free(&A->c);
}

static double dot_n(const double *a, const double *b, int n) {
  double d = 0.0;
  for (int i = 0; i < n; i++)
    d += a[i] * b[i];
  return d;
}

int ancf_revolute_angle_eval(const ancf_revolute_angle *A, const double *x,
                             const double *v, ancf_angle_state *S) {
  int n = A->s.n;
  S->s = ancf_force_quadratic_eval(&A->s, x, S->s_x);
  S->c = ancf_force_quadratic_eval(&A->c, x, S->c_x);
  S->rho = S->s * S->s + S->c * S->c;
  /* |b| |a1| ~ 1 on the joint; rho ~ 0 only with b along the axis */
  if (!(S->rho > 1e-12) || !isfinite(S->rho))
    return -1;
  S->phi = atan2(S->s, S->c);
  for (int i = 0; i < n; i++)
    S->phi_x[i] = (S->c * S->s_x[i] - S->s * S->c_x[i]) / S->rho;
  S->rate = 0.0;
  memset(S->phi_xx_v, 0, (size_t)n * sizeof *S->phi_xx_v);
  if (!v)
    return 0;
  S->rate = dot_n(S->phi_x, v, n);
  /* phi_xx v, term by term of the header's phi_xx */
  double hs_v[ANCF_FORCE_MAX_COORDS], hc_v[ANCF_FORCE_MAX_COORDS];
  ancf_force_quadratic_hessian_times(&A->s, v, hs_v);
  ancf_force_quadratic_hessian_times(&A->c, v, hc_v);
  double s = S->s, c = S->c, r2 = S->rho * S->rho;
  double sv = dot_n(S->s_x, v, n), cv = dot_n(S->c_x, v, n);
  double fss = -2.0 * s * c / r2, fcc = -fss, fsc = (s * s - c * c) / r2;
  for (int i = 0; i < n; i++)
    S->phi_xx_v[i] = (c * hs_v[i] - s * hc_v[i]) / S->rho +
                     S->s_x[i] * (fss * sv + fsc * cv) +
                     S->c_x[i] * (fsc * sv + fcc * cv);
  return isfinite(S->rate) ? 0 : -1;
}

void ancf_revolute_angle_add_hessian(const ancf_revolute_angle *A,
                                     const ancf_angle_state *S, double scale,
                                     double *K) {
  if (scale == 0.0)
    return;
  int n = A->s.n;
  double s = S->s, c = S->c, r2 = S->rho * S->rho;
  double fss = -2.0 * s * c / r2, fcc = -fss, fsc = (s * s - c * c) / r2;
  ancf_force_quadratic_add_hessian(&A->s, scale * c / S->rho, K);
  ancf_force_quadratic_add_hessian(&A->c, -scale * s / S->rho, K);
  for (int j = 0; j < n; j++)
    for (int i = 0; i < n; i++)
      K[i + n * j] +=
          scale * (fss * S->s_x[i] * S->s_x[j] +
                   fsc * (S->s_x[i] * S->c_x[j] + S->c_x[i] * S->s_x[j]) +
                   fcc * S->c_x[i] * S->c_x[j]);
}
