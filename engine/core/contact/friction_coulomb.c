/* friction_coulomb.c - regularized Coulomb friction (contact.h): the
 * friction force at a contact point
 *   F_t = -mu f_N v_t / sqrt(|v_t|^2 + eps^2),   v_t = (I - n n^T) y'
 * in the primitive's frame, with its exact derivatives (dn/dy = N enters
 * through v_t). Exact below mu f_N only for |v_t| >> eps: a force below
 * the limit creeps at a speed of order eps. Needs velocities: a static
 * solve refuses it.
 * Case file: friction: {law: coulomb, mu, slip_speed}. */
#include <math.h>
#include <stddef.h>

#include "engine/core/contact/contact.h"
#include "engine/core/contact/contact_math.h"

enum { CF_MU, CF_EPS };
static const ancf_param coulomb_params[] = {
    {"mu", ANCF_PARAM_NUMBER, 1},
    {"slip_speed", ANCF_PARAM_NUMBER, 1},
    {NULL, 0, 0}};

static int coulomb_build(ancf_contact_law *law, const ancf_param_value *v,
                         int *bad, ancf_error *err) {
  law->mu = v[CF_MU].numbers[0];
  law->slip_speed = v[CF_EPS].numbers[0];
  if (!(law->mu >= 0.0) || !isfinite(law->mu)) {
    *bad = CF_MU;
    return ancf_fail(err, ANCF_ERR_INPUT,
                     "mu must be a finite number >= 0, got %g", law->mu);
  }
  if (!(law->slip_speed > 0.0) || !isfinite(law->slip_speed)) {
    *bad = CF_EPS;
    return ancf_fail(err, ANCF_ERR_INPUT,
                     "slip_speed must be > 0 (the speed under which the "
                     "friction is regularized), got %g",
                     law->slip_speed);
  }
  return ANCF_OK;
}

/* Regularized Coulomb friction into out (F, Fy, Fv added). */
static void coulomb_eval(const ancf_contact_law *L,
                         const ancf_contact_point *pt,
                         const ancf_contact_normal_state *S,
                         ancf_contact_force *out) {
  const double *n = pt->n, *yd = pt->yd;
  double nyd = ancf_c_dot3(n, yd), Nyd[3], vt[3];
  ancf_c_sym_times(pt->N, yd, Nyd);
  for (int k = 0; k < 3; k++)
    vt[k] = yd[k] - n[k] * nyd;
  double w = sqrt(ancf_c_dot3(vt, vt) + L->slip_speed * L->slip_speed), phi[3];
  for (int k = 0; k < 3; k++)
    phi[k] = vt[k] / w;
  /* Phi = (I - phi phi^T) / w; dvt/dy = -(n . yd) N - n (N yd)^T; dvt/dyd = P
   */
  double Phi[9], dvy[9], P[9];
  for (int j = 0; j < 3; j++)
    for (int i = 0; i < 3; i++) {
      Phi[i + 3 * j] = ((i == j) - phi[i] * phi[j]) / w;
      dvy[i + 3 * j] = -nyd * pt->N[i + 3 * j] - n[i] * Nyd[j];
      P[i + 3 * j] = (i == j) - n[i] * n[j];
    }
  const double mu = L->mu, fN = S->fN;
  for (int k = 0; k < 3; k++) {
    out->tangential[k] = -mu * fN * phi[k];
    out->F[k] += out->tangential[k];
  }
  ancf_c_add_outer(out->Fy, -mu, phi, S->dfy);
  ancf_c_add_outer(out->Fv, -mu, phi, S->dfv);
  for (int j = 0; j < 3; j++)
    for (int i = 0; i < 3; i++) {
      double sy = 0.0, sv = 0.0;
      for (int m = 0; m < 3; m++) {
        sy += Phi[i + 3 * m] * dvy[m + 3 * j];
        sv += Phi[i + 3 * m] * P[m + 3 * j];
      }
      out->Fy[i + 3 * j] -= mu * fN * sy;
      out->Fv[i + 3 * j] -= mu * fN * sv;
    }
  out->dissipation = mu * fN * ancf_c_dot3(vt, vt) / w;
}

static double coulomb_sample(const ancf_contact_law *law,
                             const ancf_contact_force *cf) {
  (void)law;
  return sqrt(ancf_c_dot3(cf->tangential, cf->tangential));
}

const ancf_friction_type ancf_friction_coulomb = {
    .name = "coulomb",
    .params = coulomb_params,
    .build = coulomb_build,
    .needs_velocities = 1,
    .anchored = 0,
    .eval = coulomb_eval,
    .commit = NULL,
    .sample = coulomb_sample,
};
