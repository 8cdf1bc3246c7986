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
 * Friction:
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

static double dot3(const double *a, const double *b) {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

/* y = N x (N symmetric 3 x 3). */
static void sym_times(const double *N, const double *x, double *y) {
  for (int i = 0; i < 3; i++)
    y[i] = N[i] * x[0] + N[i + 3] * x[1] + N[i + 6] * x[2];
}

/* M += s a b^T (column-major 3 x 3). */
static void add_outer(double *M, double s, const double *a, const double *b) {
  for (int j = 0; j < 3; j++)
    for (int i = 0; i < 3; i++)
      M[i + 3 * j] += s * a[i] * b[j];
}

/* The normal force f_N, its gradients (rows) dfy, dfv, and the stored
 * energy. */
typedef struct normal_state {
  double p, fN, dfy[3], dfv[3], energy;
} normal_state;

void ancf_contact_normal_force(const ancf_contact_law *L, double p,
                               double pd, int statics,
                               ancf_contact_normal *out) {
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

static void normal_force(const ancf_contact_law *L, const ancf_contact_point *pt,
                         normal_state *S) {
  double p = -pt->g, Nyd[3];
  double pd = pt->statics ? 0.0 : -dot3(pt->n, pt->yd);
  ancf_contact_normal N;
  ancf_contact_normal_force(L, p, pd, pt->statics, &N);
  memset(S, 0, sizeof *S);
  S->p = p;
  S->energy = N.energy;
  if (N.force <= 0.0)
    return;
  S->fN = N.force;
  sym_times(pt->N, pt->yd, Nyd);
  /* p = -g(y): dp/dy = -n; pd = -n . yd: dpd/dy = -(N yd), dpd/dyd = -n */
  for (int j = 0; j < 3; j++) {
    S->dfy[j] = -N.dp * pt->n[j] - N.dpdot * Nyd[j];
    S->dfv[j] = -N.dpdot * pt->n[j];
  }
}

/* Regularized Coulomb friction into out (F, Fy, Fv added). */
static void coulomb(const ancf_contact_law *L, const ancf_contact_point *pt,
                    const normal_state *S, ancf_contact_force *out) {
  const double *n = pt->n, *yd = pt->yd;
  double nyd = dot3(n, yd), Nyd[3], vt[3];
  sym_times(pt->N, yd, Nyd);
  for (int k = 0; k < 3; k++)
    vt[k] = yd[k] - n[k] * nyd;
  double w = sqrt(dot3(vt, vt) + L->slip_speed * L->slip_speed), phi[3];
  for (int k = 0; k < 3; k++)
    phi[k] = vt[k] / w;
  /* Phi = (I - phi phi^T) / w; dvt/dy = -(n . yd) N - n (N yd)^T; dvt/dyd = P */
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
  add_outer(out->Fy, -mu, phi, S->dfy);
  add_outer(out->Fv, -mu, phi, S->dfv);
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
  out->dissipation = mu * fN * dot3(vt, vt) / w;
}

/* The bristle's tangential stretch d_t = P (y - a) and dd_t/dy. */
static void bristle_stretch(const ancf_contact_point *pt, double dt[3],
                            double D[9]) {
  const double *n = pt->n;
  double d[3] = {pt->y[0] - pt->anchor[0], pt->y[1] - pt->anchor[1],
                 pt->y[2] - pt->anchor[2]};
  double dn = dot3(n, d), Nd[3];
  sym_times(pt->N, d, Nd);
  for (int k = 0; k < 3; k++)
    dt[k] = d[k] - n[k] * dn;
  /* D = I - dn N - n (N d + n)^T */
  for (int j = 0; j < 3; j++)
    for (int i = 0; i < 3; i++)
      D[i + 3 * j] = (i == j) - dn * pt->N[i + 3 * j] - n[i] * (Nd[j] + n[j]);
}

static void bristle(const ancf_contact_law *L, const ancf_contact_point *pt,
                    const normal_state *S, ancf_contact_force *out) {
  double dt[3], D[9];
  bristle_stretch(pt, dt, D);
  const double kt = L->tangential_stiffness, cap = L->mu * S->fN;
  double len = sqrt(dot3(dt, dt));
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
  add_outer(out->Fy, -L->mu, u, S->dfy);
  add_outer(out->Fv, -L->mu, u, S->dfv);
  for (int j = 0; j < 3; j++)
    for (int i = 0; i < 3; i++) {
      double s = 0.0;
      for (int m = 0; m < 3; m++)
        s += ((i == m) - u[i] * u[m]) * D[m + 3 * j];
      out->Fy[i + 3 * j] -= cap / len * s;
    }
  out->energy += 0.5 * cap * cap / kt;
  double nyd = dot3(pt->n, pt->yd), slip = 0.0;
  for (int k = 0; k < 3; k++)
    slip += u[k] * (pt->yd[k] - pt->n[k] * nyd);
  out->dissipation = pt->statics ? 0.0 : fmax(0.0, cap * slip);
}

void ancf_contact_law_eval(const ancf_contact_law *law,
                           const ancf_contact_point *pt,
                           ancf_contact_force *out) {
  memset(out, 0, sizeof *out);
  normal_state S;
  normal_force(law, pt, &S);
  if (S.p <= 0.0)
    return;
  out->energy = S.energy;
  out->normal = S.fN;
  for (int k = 0; k < 3; k++)
    out->F[k] = S.fN * pt->n[k];
  add_outer(out->Fy, 1.0, pt->n, S.dfy);
  add_outer(out->Fv, 1.0, pt->n, S.dfv);
  for (int k = 0; k < 9; k++)
    out->Fy[k] += S.fN * pt->N[k];
  if (S.fN <= 0.0)
    return;
  if (law->friction == ANCF_FRICTION_COULOMB && !pt->statics)
    coulomb(law, pt, &S, out);
  else if (law->friction == ANCF_FRICTION_BRISTLE)
    bristle(law, pt, &S, out);
}

void ancf_contact_law_commit(const ancf_contact_law *law,
                             const ancf_contact_point *pt, double *anchor) {
  normal_state S;
  normal_force(law, pt, &S);
  if (S.p <= 0.0 || S.fN <= 0.0) {
    memcpy(anchor, pt->y, 3 * sizeof *anchor);
    return;
  }
  double dt[3], D[9];
  bristle_stretch(pt, dt, D);
  const double kt = law->tangential_stiffness, cap = law->mu * S.fN;
  double len = sqrt(dot3(dt, dt));
  if (kt * len <= cap)
    return; /* sticking: the anchor stays */
  for (int k = 0; k < 3; k++)
    anchor[k] = pt->y[k] - cap / kt * dt[k] / len;
}
