/* shell_exact.c - `bending: exact` of the thin shell element
 * (elements/shell.c): a bending measure that does not couple bending with
 * the stretch of the mid-surface, the shell's analogue of the beam's
 * Reissner rod (elements/beam_exact.c).
 *
 * Why a second measure
 *   The element's own measure (`bending: paper`) already is the
 *   Kirchhoff-Love measure that is exact for finite rotations (Kiendl,
 *   Bletzinger, Linhard, Wuechner, CMAME 198 (2009) 3902-3914): membrane
 *   E = (a_ab - A_ab)/2 and curvature change b_ab - B_ab with b_ab = r_,ab . n,
 *   n = unit(r_,1 x r_,2), both turned into the reference-orthonormal frame.
 *   Its bending strain is not the rotation of the normal per reference
 *   length, though: on a strip stretched by lambda and bent to the current
 *   curvature k, b_11 = lambda^2 k (reference arc length), while the normal
 *   turns by lambda k per unit reference length. A moment (which works on
 *   that rotation) then compresses the mid-surface: an end moment M on a
 *   strip of stiffnesses EA, EI gives lambda^2 - 1 = -2 M^2/(EA EI lambda^4)
 *   and closes the ring of M = 2 pi EI/L too early by the factor lambda^2
 *   (docs/shell-element.md, "Two bending measures").
 *
 * What it computes
 *   In the reference-orthonormal frame (e1, e2) of the point (Eq. (25)), with
 *   P_T the Voigt form of T^T (.) T (shell.h):
 *     membrane  eps = P_T [E11, E22, 2 E12], the paper's Green-Lagrange
 *               strain, C = I + 2 eps (2x2, the surface's right Cauchy-Green
 *               tensor), U = C^(1/2), V = U^-1;
 *     bending   beta = P_T [b11, b22, 2 b12] (the second fundamental form in
 *               that frame), kappa = sym(V beta) - beta0, beta0 = beta at the
 *               reference (V = I there): the symmetric part of the gradient
 *               of the normal's rotation Q^T dn/dX (Q the rotation of the
 *               polar decomposition F = Q U of the surface's deformation
 *               gradient; Weingarten: dn/dX = -F C^-1 beta, so Q^T dn/dX =
 *               -V beta). On the stretched strip kappa_11 = lambda k, as the
 *               rod's. kappa = beta - beta0 wherever the mid-surface is not
 *               stretched, so both measures agree to first order (and for
 *               every inextensional bending).
 *     energy    U = 1/2 Int [t eps^T D eps + t^3/12 kappa^T D kappa] dA0, the
 *               paper's material, thickness integration and Gauss rule.
 *   2x2 square root in closed form: s = sqrt(det C), tau = sqrt(tr C + 2 s),
 *   U = (C + s I)/tau, V = ((tr C + s) I - C)/(s tau).
 *
 * Force and Jacobian
 *   The point energy W depends on e through q = (Ev, Bv), Ev the paper's
 *   covariant [E11, E22, 2 E12] and Bv = [b11, b22, 2 b12]. Then
 *     f = sum_j dW/dq_j dq_j/de: the paper's force (shell_kernels.h) with the
 *         resultants Nv = P_T^T dW/deps, Mv = P_T^T dW/dbeta;
 *     K = U C_q U^T + sum_j dW/dq_j d2q_j/de2: the paper's Jacobian with those
 *         resultants in its geometric terms and the 6x6 C_q = P^T H P,
 *         P = blockdiag(P_T, P_T), H the Hessian of W in (eps, beta).
 *   kappa is linear in beta; its dependence on eps goes through V(eps),
 *   whose first and second derivatives are carried exactly by forward-mode
 *   second-order jets in the three eps (a value, gradient and Hessian per
 *   intermediate: the square root and the division by s tau above), no
 *   finite differences. With G_k,i = dkappa_i/deps_k, J = dkappa/dbeta,
 *   n_c = t w |t0| D eps, m_c = t^3/12 w |t0| D kappa:
 *     dW/deps = n_c + G^T m_c,    dW/dbeta = J^T m_c,
 *     H_ee = t w |t0| D + G^T Db G + sum_i m_c,i d2kappa_i/deps2,
 *     H_eb = G^T Db J + sum_i m_c,i dJ_i/deps,   H_bb = J^T Db J.
 *   tests/test_shell_exact.c checks f and K against central differences.
 *
 * Known limits
 *   - As the paper measure: thin Kirchhoff-Love shell, St. Venant-Kirchhoff
 *     plane stress, no drilling stiffness, the interpolation limits of the
 *     incomplete bicubic (shell.c). The membrane strain is the paper's
 *     Green-Lagrange strain (not the Biot strain U - I): the strip's
 *     stretch is decoupled from bending, not from an axial load.
 *   - Undefined where det C <= 0 (a folded mid-surface): the kernels return
 *     non-zero there, as where r_xi x r_eta = 0.
 *   - 1.2x to 1.8x the paper Jacobian's time per element (the 6x6 C_q and
 *     the jets), 1.0x to 1.3x its force's (docs/shell-element.md).
 */
#include <math.h>
#include <string.h>

#include "elements/shell.h"
#include "elements/shell_kernels.h"

/* A function of the three membrane strains eps (Voigt, reference frame)
 * with its gradient g and Hessian h (symmetric, row-major 3x3). */
typedef struct shell_jet {
  double v, g[3], h[9];
} shell_jet;

ANCF_INLINE shell_jet jet_affine(double v, const double g[3]) {
  shell_jet a;
  a.v = v;
  for (int k = 0; k < 3; ++k) a.g[k] = g[k];
  memset(a.h, 0, sizeof a.h);
  return a;
}

ANCF_INLINE shell_jet jet_lin(double x, const shell_jet *a, double y,
                              const shell_jet *b) {
  shell_jet c;
  c.v = x * a->v + y * b->v;
  for (int k = 0; k < 3; ++k) c.g[k] = x * a->g[k] + y * b->g[k];
  for (int k = 0; k < 9; ++k) c.h[k] = x * a->h[k] + y * b->h[k];
  return c;
}

ANCF_INLINE shell_jet jet_mul(const shell_jet *a, const shell_jet *b) {
  shell_jet c;
  c.v = a->v * b->v;
  for (int k = 0; k < 3; ++k) c.g[k] = a->v * b->g[k] + b->v * a->g[k];
  for (int k = 0; k < 3; ++k)
    for (int l = 0; l < 3; ++l)
      c.h[3 * k + l] = a->v * b->h[3 * k + l] + b->v * a->h[3 * k + l] +
                       a->g[k] * b->g[l] + b->g[k] * a->g[l];
  return c;
}

/* phi(a) from phi, phi' and phi'' at a.v (the chain rule to order 2). */
ANCF_INLINE shell_jet jet_apply(const shell_jet *a, double f0, double f1,
                                double f2) {
  shell_jet c;
  c.v = f0;
  for (int k = 0; k < 3; ++k) c.g[k] = f1 * a->g[k];
  for (int k = 0; k < 3; ++k)
    for (int l = 0; l < 3; ++l)
      c.h[3 * k + l] = f1 * a->h[3 * k + l] + f2 * a->g[k] * a->g[l];
  return c;
}

ANCF_INLINE shell_jet jet_sqrt(const shell_jet *a) {
  const double r = sqrt(a->v);
  return jet_apply(a, r, 0.5 / r, -0.25 / (r * a->v));
}

ANCF_INLINE shell_jet jet_inverse(const shell_jet *a) {
  const double r = 1.0 / a->v;
  return jet_apply(a, r, -r * r, 2.0 * r * r * r);
}

/* V = C^(-1/2) of C = I + 2 eps as jets: V[0] = V11, V[1] = V22, V[2] =
 * V12. Returns non-zero if C is not positive definite. */
ANCF_INLINE int shell_exact_inverse_stretch(const double eps[3],
                                            shell_jet V[3]) {
  static const double g11[3] = {2, 0, 0}, g22[3] = {0, 2, 0},
                      g12[3] = {0, 0, 1};
  const shell_jet c11 = jet_affine(1.0 + 2.0 * eps[0], g11);
  const shell_jet c22 = jet_affine(1.0 + 2.0 * eps[1], g22);
  const shell_jet c12 = jet_affine(eps[2], g12); /* 2 eps_12 */
  const shell_jet p = jet_mul(&c11, &c22), q = jet_mul(&c12, &c12);
  const shell_jet det = jet_lin(1.0, &p, -1.0, &q);
  if (!(det.v > 0.0) || !(c11.v > 0.0) || !isfinite(det.v))
    return ANCF_ERR_SOLVE;
  const shell_jet s = jet_sqrt(&det);
  const shell_jet tr = jet_lin(1.0, &c11, 1.0, &c22);
  const shell_jet arg = jet_lin(1.0, &tr, 2.0, &s);
  const shell_jet tau = jet_sqrt(&arg);
  const shell_jet den = jet_mul(&s, &tau);
  const shell_jet inv = jet_inverse(&den);
  const shell_jet n11 = jet_lin(1.0, &c22, 1.0, &s);
  const shell_jet n22 = jet_lin(1.0, &c11, 1.0, &s);
  V[0] = jet_mul(&n11, &inv);
  V[1] = jet_mul(&n22, &inv);
  const shell_jet m12 = jet_mul(&c12, &inv);
  V[2] = jet_lin(-1.0, &m12, 0.0, &m12);
  return ANCF_OK;
}

/* J = dkappa/dbeta (row-major 3x3) for V = (V11, V22, V12):
 * kappa = [V11 b1 + V12 b3/2, V22 b2 + V12 b3/2,
 *          V12 (b1 + b2) + (V11 + V22) b3/2] - beta0. */
ANCF_INLINE void shell_exact_beta_matrix(double V11, double V22, double V12,
                                         double J[9]) {
  J[0] = V11, J[1] = 0.0, J[2] = 0.5 * V12;
  J[3] = 0.0, J[4] = V22, J[5] = 0.5 * V12;
  J[6] = V12, J[7] = V12, J[8] = 0.5 * (V11 + V22);
}

/* y = P_T x, or y = P_T^T x (PT row-major). */
ANCF_INLINE void shell_exact_pt(const double PT[9], const double x[3],
                                double y[3], int transpose) {
  for (int r = 0; r < 3; ++r) {
    double sum = 0.0;
    for (int c = 0; c < 3; ++c)
      sum += (transpose ? PT[3 * c + r] : PT[3 * r + c]) * x[c];
    y[r] = sum;
  }
}

/* What one point gives: energy, covariant resultants and, with order 2,
 * the 6x6 Hessian C_q in (Ev, Bv) (row-major). */
typedef struct shell_exact_point {
  double eps[3], kap[3]; /* reference-frame measures (Voigt)        */
  double W;              /* point energy (weight included)          */
  double Nv[3], Mv[3];   /* dW/dEv, dW/dBv                          */
  double Cq[36];         /* d2W/dq2, q = (Ev, Bv)                   */
} shell_exact_point;

/* The measures eps, kappa (values) and the jets of kappa in eps. */
ANCF_INLINE int shell_exact_strains(const shell_point *pt,
                                    const shell_frame *fr, const shell_state *s,
                                    double eps[3], double beta[3],
                                    shell_jet V[3], shell_jet K[3]) {
  double Bv[3], B0[3], beta0[3];
  Bv[0] = ancf_dot3(s->r11, s->n);
  Bv[1] = ancf_dot3(s->r22, s->n);
  Bv[2] = 2.0 * ancf_dot3(s->r12, s->n);
  B0[0] = pt->kappa0[0];
  B0[1] = pt->kappa0[1];
  B0[2] = 2.0 * pt->kappa0[2];
  shell_exact_pt(fr->PT, s->Ev, eps, 0);
  shell_exact_pt(fr->PT, Bv, beta, 0);
  shell_exact_pt(fr->PT, B0, beta0, 0);
  ANCF_CALL(shell_exact_inverse_stretch(eps, V));
  const double b1 = beta[0], b2 = beta[1], h3 = 0.5 * beta[2];
  shell_jet t1 = jet_lin(b1, &V[0], h3, &V[2]);
  shell_jet t2 = jet_lin(b2, &V[1], h3, &V[2]);
  shell_jet t3 = jet_lin(h3, &V[0], h3, &V[1]);
  t3 = jet_lin(1.0, &t3, b1 + b2, &V[2]);
  K[0] = t1, K[1] = t2, K[2] = t3;
  K[0].v -= beta0[0];
  K[1].v -= beta0[1];
  K[2].v -= beta0[2];
  return ANCF_OK;
}

/* H (6x6 in (eps, beta), row-major) into C_q = P^T H P. */
ANCF_INLINE void shell_exact_pull_back(const double PT[9], const double H[36],
                                       double Cq[36]) {
  for (int bi = 0; bi < 2; ++bi)
    for (int bj = 0; bj < 2; ++bj)
      for (int a = 0; a < 3; ++a)
        for (int b = 0; b < 3; ++b) {
          double sum = 0.0;
          for (int r = 0; r < 3; ++r)
            for (int c = 0; c < 3; ++c)
              sum += PT[3 * r + a] * H[6 * (3 * bi + r) + 3 * bj + c] *
                     PT[3 * c + b];
          Cq[6 * (3 * bi + a) + 3 * bj + b] = sum;
        }
}

/* The Hessian H of W in (eps, beta) (see the header). */
ANCF_INLINE void shell_exact_hessian(const double Dm[9], const double Db[9],
                                     const shell_jet V[3], const shell_jet K[3],
                                     const double mc[3], double H[36]) {
  double J[9], dJ[3][9], G[9], DbG[9], DbJ[9];
  shell_exact_beta_matrix(V[0].v, V[1].v, V[2].v, J);
  for (int k = 0; k < 3; ++k)
    shell_exact_beta_matrix(V[0].g[k], V[1].g[k], V[2].g[k], dJ[k]);
  for (int i = 0; i < 3; ++i)
    for (int k = 0; k < 3; ++k) G[3 * i + k] = K[i].g[k]; /* dkappa_i/deps_k */
  for (int i = 0; i < 3; ++i)
    for (int k = 0; k < 3; ++k) {
      double sg = 0.0, sj = 0.0;
      for (int l = 0; l < 3; ++l) {
        sg += Db[3 * i + l] * G[3 * l + k];
        sj += Db[3 * i + l] * J[3 * l + k];
      }
      DbG[3 * i + k] = sg;
      DbJ[3 * i + k] = sj;
    }
  for (int k = 0; k < 3; ++k)
    for (int l = 0; l < 3; ++l) {
      double ee = Dm[3 * k + l], eb = 0.0, bb = 0.0;
      for (int i = 0; i < 3; ++i) {
        ee += G[3 * i + k] * DbG[3 * i + l] + mc[i] * K[i].h[3 * k + l];
        eb += G[3 * i + k] * DbJ[3 * i + l] + mc[i] * dJ[k][3 * i + l];
        bb += J[3 * i + k] * DbJ[3 * i + l];
      }
      H[6 * k + l] = ee;
      H[6 * k + 3 + l] = eb;
      H[6 * (3 + l) + k] = eb;
      H[6 * (3 + k) + 3 + l] = bb;
    }
}

/* One point: measures, energy, resultants and (order 2) C_q. With `linear`
 * (not NULL) the point "energy" is the linear functional W = linear . kappa
 * instead of the material's (d is not read): its gradient and Hessian are
 * what the edge coupling (shell_coupling.c) needs of the edge moment. */
ANCF_INLINE int shell_exact_point_eval(const shell_data *d,
                                       const shell_point *pt,
                                       const shell_frame *fr,
                                       const shell_state *s, int order,
                                       const double *linear,
                                       shell_exact_point *out) {
  shell_jet V[3], K[3];
  double beta[3], Dm[9] = {0}, Db[9] = {0}, nc[3], mc[3], ge[3], gb[3], J[9];
  ANCF_CALL(shell_exact_strains(pt, fr, s, out->eps, beta, V, K));
  if (!linear) {
    const double Dp = d->plane_modulus, nu = d->nu;
    const double D[9] = {Dp, Dp * nu, 0.0, Dp * nu, Dp, 0.0,
                         0.0, 0.0, 0.5 * Dp * (1.0 - nu)};
    const double wm = fr->weight, wb = wm * d->bending_scale;
    for (int k = 0; k < 9; ++k) {
      Dm[k] = wm * D[k];
      Db[k] = wb * D[k];
    }
  }
  for (int i = 0; i < 3; ++i) out->kap[i] = K[i].v;
  for (int i = 0; i < 3; ++i) {
    nc[i] = Dm[3 * i] * out->eps[0] + Dm[3 * i + 1] * out->eps[1] +
            Dm[3 * i + 2] * out->eps[2];
    mc[i] = linear ? linear[i]
                   : Db[3 * i] * out->kap[0] + Db[3 * i + 1] * out->kap[1] +
                         Db[3 * i + 2] * out->kap[2];
  }
  out->W = linear ? ancf_dot3(linear, out->kap)
                  : 0.5 * (ancf_dot3(nc, out->eps) + ancf_dot3(mc, out->kap));
  if (order < 1) return ANCF_OK;
  shell_exact_beta_matrix(V[0].v, V[1].v, V[2].v, J);
  for (int k = 0; k < 3; ++k) {
    ge[k] = nc[k];
    gb[k] = 0.0;
    for (int i = 0; i < 3; ++i) {
      ge[k] += mc[i] * K[i].g[k];
      gb[k] += mc[i] * J[3 * i + k];
    }
  }
  shell_exact_pt(fr->PT, ge, out->Nv, 1);
  shell_exact_pt(fr->PT, gb, out->Mv, 1);
  if (order < 2) return ANCF_OK;
  double H[36];
  shell_exact_hessian(Dm, Db, V, K, mc, H);
  shell_exact_pull_back(fr->PT, H, out->Cq);
  return ANCF_OK;
}

int ancf_shell_exact_measures(const shell_data *d, const shell_point *pt,
                              const shell_frame *fr, const double *e,
                              double eps[3], double kap[3]) {
  shell_state s;
  shell_exact_point ep;
  ANCF_CALL(shell_point_evaluate(pt, e, &s));
  ANCF_CALL(shell_exact_point_eval(d, pt, fr, &s, 0, NULL, &ep));
  memcpy(eps, ep.eps, sizeof ep.eps);
  memcpy(kap, ep.kap, sizeof ep.kap);
  return ANCF_OK;
}

int ancf_shell_exact_energy(const shell_data *d, const double *e, double *U) {
  const int np = d->npoints * d->npoints;
  double energy = 0.0;
  for (int p = 0; p < np; ++p) {
    shell_state s;
    shell_exact_point ep;
    ANCF_CALL(shell_point_evaluate(&d->point[p], e, &s));
    ANCF_CALL(shell_exact_point_eval(d, &d->point[p], &d->frame[p], &s, 0, NULL,
                                     &ep));
    energy += ep.W;
  }
  *U = energy;
  return isfinite(energy) ? ANCF_OK : ANCF_ERR_SOLVE;
}

/* With per (not NULL; lin's linear mode): per point p also its value
 * per->values[p] and (the Jacobian pass only) gradient per->grads[p] of
 * lin[p] . kappa, while f, U and K are those of sum_p per->scale[p]
 * lin[p] . kappa. */
typedef struct shell_exact_per_point {
  const double *scale;
  double *values;
  double (*grads)[SHELL_NDOF];
} shell_exact_per_point;

ANCF_INLINE void shell_exact_scale_point(shell_exact_point *ep, double c) {
  ep->W *= c;
  for (int k = 0; k < 3; ++k) {
    ep->Nv[k] *= c;
    ep->Mv[k] *= c;
  }
  for (int k = 0; k < 36; ++k) ep->Cq[k] *= c;
}

/* Point p of pts, frs: its state s and its measures' evaluation ep (order
 * as shell_exact_point_eval: 1 the force's terms, 2 also the Jacobian's);
 * with per, the point's own value (order 2: and gradient) are kept before
 * ep is scaled by per->scale[p]. Hc, q: scratch. */
ANCF_INLINE int shell_exact_point_at(const shell_data *d,
                                     const shell_point *pts,
                                     const shell_frame *frs,
                                     const double (*lin)[3], int p,
                                     const double *e, int order,
                                     const shell_exact_per_point *per,
                                     shell_state *s, shell_exact_point *ep,
                                     double Hc[SHELL_NSHAPE], double q[3]) {
  ANCF_CALL(shell_point_evaluate(&pts[p], e, s));
  ANCF_CALL(shell_exact_point_eval(d, &pts[p], &frs[p], s, order,
                                   lin ? lin[p] : NULL, ep));
  if (per) { /* linear in lin: the point's own, then scaled */
    if (order == 2) {
      memset(per->grads[p], 0, sizeof per->grads[p]);
      shell_force_from_resultants(&pts[p].sh, s, ep->Nv, ep->Mv, Hc, q,
                                  per->grads[p]);
    }
    per->values[p] = ep->W;
    shell_exact_scale_point(ep, per->scale[p]);
  }
  return ANCF_OK;
}

/* f = dU/de summed over np points (pts, frs), U their energies (or, with
 * lin, the linear functionals lin[p] . kappa). */
ANCF_INLINE int shell_exact_points_force(const shell_data *d,
                                         const shell_point *pts,
                                         const shell_frame *frs,
                                         const double (*lin)[3], int np,
                                         const double *e, double *f,
                                         double *U,
                                         const shell_exact_per_point *per) {
  double energy = 0.0;
  memset(f, 0, SHELL_NDOF * sizeof *f);
  for (int p = 0; p < np; ++p) {
    shell_state s;
    shell_exact_point ep;
    double Hc[SHELL_NSHAPE], q[3];
    ANCF_CALL(shell_exact_point_at(d, pts, frs, lin, p, e, 1, per, &s, &ep,
                                   Hc, q));
    shell_force_from_resultants(&pts[p].sh, &s, ep.Nv, ep.Mv, Hc, q, f);
    energy += ep.W;
  }
  if (U) *U = energy;
  return ancf_all_finite(f, SHELL_NDOF) && isfinite(energy) ? ANCF_OK
                                                            : ANCF_ERR_SOLVE;
}

ANCF_KERNEL_CLONES
int ancf_shell_exact_force(const shell_data *d, const double *e, double *f) {
  return shell_exact_points_force(d, d->point, d->frame, NULL,
                                  d->npoints * d->npoints, e, f, NULL, NULL);
}

/* W = C U for one point's nine rows U (shell.c's header): C_q on the six
 * strain rows, then the curvature's second-derivative couplings with the
 * resultants Mv and kappa = h.n. */
ANCF_INLINE void shell_exact_weight_rows(const shell_exact_point *ep,
                                         double inv_t, double kappa,
                                         double (*Up)[SHELL_NDOF],
                                         double (*Wp)[SHELL_NDOF]) {
  for (int a = 0; a < 6; ++a) {
    const double *c = ep->Cq + 6 * a;
    const double cvb = a >= 3 ? -ep->Mv[a - 3] * inv_t : 0.0;
    for (int r = 0; r < SHELL_NDOF; ++r)
      Wp[a][r] = c[0] * Up[0][r] + c[1] * Up[1][r] + c[2] * Up[2][r] +
                 c[3] * Up[3][r] + c[4] * Up[4][r] + c[5] * Up[5][r] +
                 cvb * Up[6][r];
  }
  const double c0 = -ep->Mv[0] * inv_t, c1 = -ep->Mv[1] * inv_t,
               c2 = -ep->Mv[2] * inv_t, cp = -kappa * inv_t * inv_t;
  for (int r = 0; r < SHELL_NDOF; ++r) {
    Wp[6][r] = c0 * Up[3][r] + c1 * Up[4][r] + c2 * Up[5][r];
    Wp[7][r] = cp * Up[7][r];
    Wp[8][r] = cp * Up[8][r];
  }
}

/* f and K = df/de over np points (as shell_exact_points_force). */
ANCF_INLINE int shell_exact_points_jacobian(const shell_data *d,
                                            const shell_point *pts,
                                            const shell_frame *frs,
                                            const double (*lin)[3], int np,
                                            const double *e, double *f,
                                            double *K,
                                            const shell_exact_per_point *per) {
  double force[SHELL_NDOF] = {0.0};
  double A[2 * SHELL_MAX_GAUSS_POINTS * SHELL_MAX_GAUSS_POINTS][SHELL_ISOSKEW];
  double Bs[2 * SHELL_MAX_GAUSS_POINTS * SHELL_MAX_GAUSS_POINTS][SHELL_NSHAPE];
  enum { SHELL_BATCH = 9 };
  double U[SHELL_BATCH * SHELL_NU][SHELL_NDOF], W[SHELL_BATCH * SHELL_NU][SHELL_NDOF];
  int rows = 0;
  memset(K, 0, SHELL_NDOF * SHELL_NDOF * sizeof *K);
  for (int p = 0; p < np; ++p) {
    const shell_derivs *sh = &pts[p].sh;
    shell_state s;
    shell_exact_point ep;
    double Hc[SHELL_NSHAPE], q[3];
    ANCF_CALL(shell_exact_point_at(d, pts, frs, lin, p, e, 2, per, &s, &ep,
                                   Hc, q));
    const double kappa =
        shell_force_from_resultants(sh, &s, ep.Nv, ep.Mv, Hc, q, force);
    shell_point_rank_vectors(sh, &s, U + rows);
    shell_exact_weight_rows(&ep, s.inv_t, kappa, U + rows, W + rows);
    rows += SHELL_NU;
    if (rows == SHELL_BATCH * SHELL_NU || p == np - 1) {
      ancf_low_rank_update(SHELL_NDOF, SHELL_NDOF, rows, U[0], W[0], K, 1);
      rows = 0;
    }
    shell_isoskew_rows(sh, &s, ep.Nv, Hc, q, A[2 * p], A[2 * p + 1]);
    memcpy(Bs[2 * p], sh->Sy, sizeof Bs[0]);
    memcpy(Bs[2 * p + 1], sh->Sx, sizeof Bs[0]);
  }
  return shell_jacobian_end(np, A, Bs, K, force, f);
}

ANCF_KERNEL_CLONES
int ancf_shell_exact_jacobian(const shell_data *d, const double *e, double *f,
                              double *K) {
  return shell_exact_points_jacobian(d, d->point, d->frame, NULL,
                                     d->npoints * d->npoints, e, f, K, NULL);
}

ANCF_KERNEL_CLONES
int ancf_shell_exact_linear_points(const shell_point *pts,
                                   const shell_frame *frs,
                                   const double (*c)[3],
                                   const double *scale, int np,
                                   const double *e, double *values,
                                   double (*grads)[SHELL_NDOF],
                                   double *grad_sum, double *hess) {
  if (np < 1 || np > SHELL_MAX_GAUSS_POINTS * SHELL_MAX_GAUSS_POINTS)
    return ANCF_ERR_INTERNAL;
  double U;
  const shell_exact_per_point per = {scale, values, grads};
  if (!hess)
    return shell_exact_points_force(NULL, pts, frs, c, np, e, grad_sum, &U,
                                    &per);
  return shell_exact_points_jacobian(NULL, pts, frs, c, np, e, grad_sum, hess,
                                     &per);
}
