/* friction_bristle.c - elastic stick-slip friction (contact.h): a
 * tangential spring of stiffness k_t (per unit length or area) from the
 * point's anchor a, a point of the primitive's frame:
 *   d_t = (I - n n^T)(y - a),  trial force -k_t d_t;
 * sticking while |k_t d_t| <= mu f_N, else sliding at -mu f_N d_t / |d_t|
 * (a return mapping as in elasto-plasticity: Wriggers, Computational
 * Contact Mechanics, 2nd ed., Springer 2006, sec. 5.2). The anchor moves
 * only at accepted steps (bristle_commit), so a step's equations are a
 * smooth function of its unknowns on either side of the limit; it is the
 * solver state the checkpoints carry. Works in statics: the anchors carry
 * the tangential state from load step to load step.
 * Case file: friction: {law: bristle, mu, stiffness}. */
#include <math.h>
#include <stddef.h>

#include "engine/core/contact/contact.h"
#include "engine/core/contact/contact_math.h"

enum { BF_MU, BF_KT };
static const ancf_param bristle_params[] = {{"mu", ANCF_PARAM_NUMBER, 1},
                                            {"stiffness", ANCF_PARAM_NUMBER, 1},
                                            {NULL, 0, 0}};

static int bristle_build(ancf_contact_law *law, const ancf_param_value *v,
                         int *bad, ancf_error *err) {
  law->mu = v[BF_MU].numbers[0];
  law->tangential_stiffness = v[BF_KT].numbers[0];
  if (!(law->mu >= 0.0) || !isfinite(law->mu)) {
    *bad = BF_MU;
    return ancf_fail(err, ANCF_ERR_INPUT,
                     "mu must be a finite number >= 0, got %g", law->mu);
  }
  if (!(law->tangential_stiffness > 0.0) ||
      !isfinite(law->tangential_stiffness)) {
    *bad = BF_KT;
    return ancf_fail(err, ANCF_ERR_INPUT,
                     "the tangential stiffness must be > 0, got %g",
                     law->tangential_stiffness);
  }
  return ANCF_OK;
}

/* The bristle's tangential stretch d_t = P (y - a) and dd_t/dy. */
static void bristle_stretch(const ancf_contact_point *pt, double dt[3],
                            double D[9]) {
  const double *n = pt->n;
  double d[3] = {pt->y[0] - pt->anchor[0], pt->y[1] - pt->anchor[1],
                 pt->y[2] - pt->anchor[2]};
  double dn = ancf_c_dot3(n, d), Nd[3];
  ancf_c_sym_times(pt->N, d, Nd);
  for (int k = 0; k < 3; k++)
    dt[k] = d[k] - n[k] * dn;
  /* D = I - dn N - n (N d + n)^T */
  for (int j = 0; j < 3; j++)
    for (int i = 0; i < 3; i++)
      D[i + 3 * j] = (i == j) - dn * pt->N[i + 3 * j] - n[i] * (Nd[j] + n[j]);
}

static void bristle_eval(const ancf_contact_law *L,
                         const ancf_contact_point *pt,
                         const ancf_contact_normal_state *S,
                         ancf_contact_force *out) {
  double dt[3], D[9];
  bristle_stretch(pt, dt, D);
  const double kt = L->tangential_stiffness, cap = L->mu * S->fN;
  double len = sqrt(ancf_c_dot3(dt, dt));
  if (kt * len <= cap) { /* sticking */
    out->stick = 1;
    for (int k = 0; k < 3; k++) {
      out->tangential[k] = -kt * dt[k];
      out->F[k] += out->tangential[k];
    }
    for (int k = 0; k < 9; k++)
      out->Fy[k] -= kt * D[k];
    out->energy += 0.5 * kt * len * len;
    return;
  }
  double u[3] = {dt[0] / len, dt[1] / len, dt[2] / len};
  for (int k = 0; k < 3; k++) {
    out->tangential[k] = -cap * u[k];
    out->F[k] += out->tangential[k];
  }
  ancf_c_add_outer(out->Fy, -L->mu, u, S->dfy);
  ancf_c_add_outer(out->Fv, -L->mu, u, S->dfv);
  for (int j = 0; j < 3; j++)
    for (int i = 0; i < 3; i++) {
      double s = 0.0;
      for (int m = 0; m < 3; m++)
        s += ((i == m) - u[i] * u[m]) * D[m + 3 * j];
      out->Fy[i + 3 * j] -= cap / len * s;
    }
  out->energy += 0.5 * cap * cap / kt;
  double nyd = ancf_c_dot3(pt->n, pt->yd), slip = 0.0;
  for (int k = 0; k < 3; k++)
    slip += u[k] * (pt->yd[k] - pt->n[k] * nyd);
  out->dissipation = pt->statics ? 0.0 : fmax(0.0, cap * slip);
}

static void bristle_commit(const ancf_contact_law *law,
                           const ancf_contact_point *pt,
                           const ancf_contact_normal_state *S, double *anchor) {
  double dt[3], D[9];
  bristle_stretch(pt, dt, D);
  const double kt = law->tangential_stiffness, cap = law->mu * S->fN;
  double len = sqrt(ancf_c_dot3(dt, dt));
  if (kt * len <= cap)
    return; /* sticking: the anchor stays */
  for (int k = 0; k < 3; k++)
    anchor[k] = pt->y[k] - cap / kt * dt[k] / len;
}

/* between the Gauss points there is no anchor: the limit mu f_N */
static double bristle_sample(const ancf_contact_law *law,
                             const ancf_contact_force *cf) {
  return law->mu * cf->normal;
}

const ancf_friction_type ancf_friction_bristle = {
    .name = "bristle",
    .params = bristle_params,
    .build = bristle_build,
    .needs_velocities = 0,
    .anchored = 1,
    .eval = bristle_eval,
    .commit = bristle_commit,
    .sample = bristle_sample,
};
