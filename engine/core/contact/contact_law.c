/* contact_law.c - the normal and friction laws at one contact point
 * (contact.h), in the primitive's frame, with their exact derivatives.
 *
 * Normal (penalty with a smooth onset): with the depth p = -g, delta the
 * onset depth and k the stiffness,
 *   f_n = k p^2 / (2 delta)           0 < p < delta
 *   f_n = k (p - delta / 2)           p >= delta
 * (C1 in p: Newton's iteration matrix is continuous at the onset) and the
 * stored energy Int f_n dp; damping f_d = c p' s(p), s = min(p / delta, 1)
 * (so the damper also starts from zero), p' = -n . y'. The normal force is
 * f_N = max(f_n + f_d, 0) (the damper never pulls) along the normal n.
 *
 * Friction: a friction-law kind (ancf_friction_type; friction_*.c, one
 * file each, listed in friction_registry.c) adds its force to the normal
 * one:
 *   Coulomb, regularized: F_t = -mu f_N v_t / sqrt(|v_t|^2 + eps^2),
 *     v_t = (I - n n^T) y' the slip velocity; exact below mu f_N only for
 *     |v_t| >> eps (a creep of order eps under a force below the limit).
 *   bristle (elastic stick-slip): a tangential spring of stiffness k_t
 *     from the point's anchor a (a point of the primitive's frame):
 *     d_t = (I - n n^T)(y - a), trial force -k_t d_t; sticking while
 *     |k_t d_t| <= mu f_N, else sliding at -mu f_N d_t / |d_t| (a return
 *     mapping, as in elasto-plasticity: Wriggers, Computational Contact
 *     Mechanics, 2nd ed., Springer 2006, sec. 5.2); the anchor moves only
 *     at accepted steps (ancf_contact_law_commit), so a step's equations
 *     are a smooth function of its unknowns on either side of the limit.
 * Derivatives: the normal's, dn/dy = N (the gap's Hessian), enter through
 * p', v_t and d_t (docs/contact.md gives the forms used below).
 */
#include <math.h>
#include <string.h>

#include "engine/core/contact/contact.h"
#include "engine/core/contact/contact_math.h"

void ancf_contact_normal_force(const ancf_contact_law *L, double p, double pd,
                               int statics, ancf_contact_normal *out) {
  const double k = L->stiffness, delta = L->onset, c = L->damping;
  double fn, dfn, s, ds;
  memset(out, 0, sizeof *out);
  if (p <= 0.0)
    return;
  if (p < delta) {
    fn = 0.5 * k * p * p / delta, dfn = k * p / delta;
    s = p / delta, ds = 1.0 / delta;
    out->energy = k * p * p * p / (6.0 * delta);
  } else {
    fn = k * (p - 0.5 * delta), dfn = k, s = 1.0, ds = 0.0;
    out->energy = k * (0.5 * p * p - 0.5 * delta * p + delta * delta / 6.0);
  }
  if (statics)
    pd = 0.0;
  double f = fn + c * pd * s;
  if (f <= 0.0)
    return; /* separating faster than the damper allows: no force */
  out->force = f;
  out->dp = dfn + c * pd * ds;
  out->dpdot = statics ? 0.0 : c * s;
}

void ancf_contact_normal_state_at(const ancf_contact_law *L,
                                  const ancf_contact_point *pt,
                                  ancf_contact_normal_state *S) {
  double p = -pt->g, Nyd[3];
  double pd = pt->statics ? 0.0 : -ancf_c_dot3(pt->n, pt->yd);
  ancf_contact_normal N;
  ancf_contact_normal_force(L, p, pd, pt->statics, &N);
  memset(S, 0, sizeof *S);
  S->p = p;
  S->energy = N.energy;
  if (N.force <= 0.0)
    return;
  S->fN = N.force;
  ancf_c_sym_times(pt->N, pt->yd, Nyd);
  /* p = -g(y): dp/dy = -n; pd = -n . yd: dpd/dy = -(N yd), dpd/dyd = -n */
  for (int j = 0; j < 3; j++) {
    S->dfy[j] = -N.dp * pt->n[j] - N.dpdot * Nyd[j];
    S->dfv[j] = -N.dpdot * pt->n[j];
  }
}

void ancf_contact_law_eval(const ancf_contact_law *law,
                           const ancf_contact_point *pt,
                           ancf_contact_force *out) {
  memset(out, 0, sizeof *out);
  ancf_contact_normal_state S;
  ancf_contact_normal_state_at(law, pt, &S);
  if (S.p <= 0.0)
    return;
  out->energy = S.energy;
  out->normal = S.fN;
  for (int k = 0; k < 3; k++)
    out->F[k] = S.fN * pt->n[k];
  ancf_c_add_outer(out->Fy, 1.0, pt->n, S.dfy);
  ancf_c_add_outer(out->Fv, 1.0, pt->n, S.dfv);
  for (int k = 0; k < 9; k++)
    out->Fy[k] += S.fN * pt->N[k];
  if (S.fN <= 0.0)
    return;
  if (law->friction && !(law->friction->needs_velocities && pt->statics))
    law->friction->eval(law, pt, &S, out);
}

void ancf_contact_law_commit(const ancf_contact_law *law,
                             const ancf_contact_point *pt, double *anchor) {
  ancf_contact_normal_state S;
  ancf_contact_normal_state_at(law, pt, &S);
  if (S.p <= 0.0 || S.fN <= 0.0) { /* out of contact: follows the point */
    memcpy(anchor, pt->y, 3 * sizeof *anchor);
    return;
  }
  if (law->friction && law->friction->commit)
    law->friction->commit(law, pt, &S, anchor);
}
