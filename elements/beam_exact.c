/* beam_exact.c - the `bending: exact` kernels of the spatial curved beam
 * element (elements/beam.c): energy, elastic force, Jacobian and strain
 * measures with the measures of Reissner's geometrically exact extensible
 * rod (Reissner, ZAMP 23 (1972) 795-804; no shear, no torsion) in place of
 * the paper's Eq. (19), on the same reference data, shape functions
 * (Eq. (2)) and quadrature as the paper kernels (elements/beam_internal.h).
 *
 * What it computes
 *   With S the reference arc length (dS = J0 dxi, J0 = |r0_xi|, R0 = J0^2),
 *   r' = a / J0 and r' x r'' = (a x b) / J0^3 (the a x a part of r'' drops),
 *   so with |a x b|^2 = R kbar^2 (Eq. (53)):
 *     eps   = |r'| - 1 = sqrt(R / R0) - 1 = (R - R0) / (R0 (s + 1)), s = |r'|,
 *     kappa = |r' x r''| / |r'|^2 = kbar / (J0 sqrt(R)) = sqrt(kx) / R0,
 *     kx    = kbar^2 R0 / R,   kappa0 = kbar0 / R0 (kx = kbar0^2 at R = R0).
 *   Energy per point: aw/2 eps^2 + bw phi(kx) with the paper's weights
 *   (aw = EA w J0, bw = EI w / (2 J0^3), Eqs. (8), (18)) and the paper's
 *   bending density phi (straight: phi = kx; curved: the regularised
 *   (sqrt(kx + delta^2) - sqrt(kbar0^2 + delta^2))^2), since
 *   EI/2 (kappa - kappa0)^2 w J0 = bw (sqrt(kx) - kbar0)^2. The only change
 *   from Eq. (19) is therefore in the arguments: kbar^2 -> kbar^2 R0 / R and
 *   the Green strain -> the stretch minus one; for an unstretched state
 *   (R = R0) both options agree.
 *
 * How the force and Jacobian are formed
 *   The energy is a function E(R, K) of R = a.a and K = kbar^2 = q.q, whose
 *   gradients are dR/de_c = 2 Theta_c a = 2 X_c and dK/de_c = 2 mu_c q = 2 Y_c
 *   and whose Hessians are d2R = 2 Theta Theta^T (x) I3 and
 *   d2K = 2 mu mu^T (x) I3 - (2/R) W W^T (W_c = mu_c a + Theta_c q, the paper
 *   kernel's, Eqs. (54), (55)). Hence
 *     f = 2 E_R X + 2 E_K Y,
 *     K = [2 E_R Theta Theta^T + 2 E_K mu mu^T] (x) I3 - (2 E_K / R) W W^T
 *         + 4 E_RR X X^T + 4 E_KK Y Y^T + 4 E_RK (X Y^T + Y X^T),
 *   with, by kx_K = R0/R, kx_R = -kx/R, kx_RR = 2 kx/R^2, kx_RK = -R0/R^2,
 *     E_R  = aw eps / (2 R0 s) - bw phi' kx / R,   E_K = bw phi' R0 / R,
 *     E_RR = aw / (4 R0^2 s^3) + bw (phi'' kx^2 + 2 phi' kx) / R^2,
 *     E_KK = bw phi'' R0^2 / R^2,   E_RK = -bw (phi'' kx + phi') R0 / R^2.
 *   As in the paper kernel, the identity part is (4x4 scalars) (x) I3 and
 *   the rank-one part (three pairs per point) is summed over all points in
 *   one 12 x 12 product of vector tiles (elements/dense.h), then permuted to
 *   the node-major order of e and mirrored (exactly symmetric K).
 *
 * Choices
 *   - These kernels are separate functions, dispatched on at the top of the
 *     paper kernels in beam.c, so that the code of the paper path is
 *     unchanged (its results stay bit for bit what they were).
 *   - The paper's density phi is reused at kx (beam.c, Choices): the same
 *     straight/curved split and regularisation, hence the same
 *     curved-reference kink and the same treatment of it.
 *   - eps is formed as (R - R0)/(R0 (s + 1)): exactly 0 at the reference,
 *     no cancellation.
 *   - Compiled like beam.c with -ffp-contract=fast (CMakeLists.txt): the
 *     x86-64-v3 clones fuse a*b + c into FMA (elements/dense.h).
 */
#include "elements/beam_internal.h"

#include <math.h>
#include <string.h>

/* State of one point for bending: exact. */
typedef struct beam_exact_state {
  beam_point_state p; /* a, q, R, N/R; strain = eps; phi, phi', phi'' at kx */
  double kx;          /* kbar^2 R0 / R = (R0 kappa)^2                        */
  double stretch;     /* s = |r'| = sqrt(R / R0)                             */
} beam_exact_state;

/* As beam_point_evaluate, with the measures of the exact rod (see above). */
ANCF_INLINE int beam_exact_point_evaluate(const beam_point *pt,
                                            const double *e, int order,
                                            beam_exact_state *x) {
  beam_point_state *s = &x->p;
  double b[3];
  beam_interpolate(pt->dshape, e, s->tangent);
  beam_interpolate(pt->d2shape, e, b);
  const double kappa_sq =
      beam_curvature_sq(s->tangent, b, &s->metric, &s->ratio, s->normal);
  if (!(s->metric > 0.0)) return ANCF_ERR_SOLVE; /* r_xi = 0: undefined */
  x->stretch = sqrt(s->metric * pt->inv_ref_metric);
  /* s - 1 = (s^2 - 1)/(s + 1): exactly 0 at the reference, no cancellation */
  s->strain = (s->metric - pt->ref_metric) * pt->inv_ref_metric /
              (x->stretch + 1.0);
  x->kx = kappa_sq * pt->ref_metric / s->metric;
  if (!pt->curved) { /* kappa0 = 0: phi = kx, smooth */
    s->phi = x->kx;
    s->dphi = 1.0;
    s->d2phi = 0.0;
    return ANCF_OK;
  }
  /* the paper's regularised density (beam_point_evaluate) at kx */
  const double kappa_reg = sqrt(x->kx + pt->delta_sq);
  const double diff =
      (x->kx - pt->ref_kappa_sq) / (kappa_reg + pt->ref_kappa_reg);
  s->phi = diff * diff;
  if (order >= 1) s->dphi = diff / kappa_reg;
  if (order >= 2)
    s->d2phi = 0.5 * pt->ref_kappa_reg / (kappa_reg * kappa_reg * kappa_reg);
  return ANCF_OK;
}

/* The point's energy density per unit xi: aw/2 eps^2 + bw phi(kx). */
ANCF_INLINE double beam_exact_point_energy(const beam_point *pt,
                                             const beam_exact_state *x) {
  return 0.5 * pt->axial_weight * x->p.strain * x->p.strain +
         pt->bending_weight * x->p.phi;
}

/* First derivatives E_R, E_K of the point's energy (see above). */
ANCF_INLINE void beam_exact_point_gradient(const beam_point *pt,
                                             const beam_exact_state *x,
                                             double *E_R, double *E_K) {
  const double R = x->p.metric, bw_dphi = pt->bending_weight * x->p.dphi;
  *E_R = 0.5 * pt->axial_weight * pt->inv_ref_metric * x->p.strain /
             x->stretch -
         bw_dphi * x->kx / R;
  *E_K = bw_dphi * pt->ref_metric / R;
}

int ancf_beam_exact_energy(const beam_data *d, const double *e, double *U) {
  double energy = 0.0;
  for (int p = 0; p < d->npoints; ++p) {
    beam_exact_state x;
    ANCF_CALL(beam_exact_point_evaluate(&d->point[p], e, 0, &x));
    energy += beam_exact_point_energy(&d->point[p], &x);
  }
  *U = energy;
  return isfinite(energy) ? ANCF_OK : ANCF_ERR_SOLVE;
}

/* f_c += alpha Theta_c a + g mu_c q with alpha = 2 E_R, g = 2 E_K; fills mu. */
ANCF_INLINE void beam_exact_point_force(const beam_point *pt,
                                          const beam_exact_state *x,
                                          double alpha, double g, double mu[4],
                                          double *f) {
  for (int c = 0; c < 4; ++c) {
    mu[c] = pt->d2shape[c] - x->p.ratio * pt->dshape[c];
    const double ca = alpha * pt->dshape[c], cq = g * mu[c];
    for (int k = 0; k < 3; ++k)
      f[3 * c + k] += ca * x->p.tangent[k] + cq * x->p.normal[k];
  }
}

ANCF_KERNEL_CLONES
int ancf_beam_exact_force(const beam_data *d, const double *e, double *f) {
  memset(f, 0, BEAM_NDOF * sizeof *f);
  for (int p = 0; p < d->npoints; ++p) {
    const beam_point *pt = &d->point[p];
    beam_exact_state x;
    double mu[4], E_R, E_K;
    ANCF_CALL(beam_exact_point_evaluate(pt, e, 1, &x));
    beam_exact_point_gradient(pt, &x, &E_R, &E_K);
    beam_exact_point_force(pt, &x, 2.0 * E_R, 2.0 * E_K, mu, f);
  }
  return ancf_all_finite(f, BEAM_NDOF) ? ANCF_OK : ANCF_ERR_SOLVE;
}


/* The Jacobian of the exact rod (formula above). Per point three rank-one
 * pairs of the low-rank product: X (cXX X + cXY Y)^T, Y (cXY X + cYY Y)^T and
 * W (-(g/R) W)^T, whose sum is the symmetric 4 E_RR X X^T + 4 E_KK Y Y^T +
 * 4 E_RK (X Y^T + Y X^T) - (g/R) W W^T. */
ANCF_KERNEL_CLONES
int ancf_beam_exact_jacobian(const beam_data *d, const double *e, double *f,
                             double *K) {
  double force[BEAM_NDOF] = {0.0};
  double iso[16] = {0.0};
  double U[3 * BEAM_MAX_GAUSS_POINTS][BEAM_NDOF];
  double W[3 * BEAM_MAX_GAUSS_POINTS][BEAM_NDOF];
  int rows = 0;
  for (int p = 0; p < d->npoints; ++p) {
    const beam_point *pt = &d->point[p];
    beam_exact_state x;
    double mu[4], E_R, E_K;
    ANCF_CALL(beam_exact_point_evaluate(pt, e, 2, &x));
    beam_exact_point_gradient(pt, &x, &E_R, &E_K);
    const double alpha = 2.0 * E_R, g = 2.0 * E_K;
    beam_exact_point_force(pt, &x, alpha, g, mu, force);
    const double R = x.p.metric, R0 = pt->ref_metric, kx = x.kx;
    const double bw = pt->bending_weight, s = x.stretch;
    const double dphi = x.p.dphi, d2phi = x.p.d2phi;
    const double cXX =
        pt->axial_weight * pt->inv_ref_metric * pt->inv_ref_metric /
            (s * s * s) +
        4.0 * bw * (d2phi * kx * kx + 2.0 * dphi * kx) / (R * R);
    const double cYY = 4.0 * bw * d2phi * (R0 / R) * (R0 / R);
    const double cXY = -4.0 * bw * (d2phi * kx + dphi) * R0 / (R * R);
    const double mg_over_R = -g / R;
    const double *theta = pt->dshape;
    double *X = U[rows], *Y = U[rows + 1], *Wv = U[rows + 2];
    double *wX = W[rows], *wY = W[rows + 1], *wW = W[rows + 2];
    for (int k = 0; k < 3; ++k)
      for (int c = 0; c < 4; ++c) {
        const double xv = x.p.tangent[k] * theta[c];
        const double yv = x.p.normal[k] * mu[c];
        const double wv = x.p.tangent[k] * mu[c] + x.p.normal[k] * theta[c];
        X[4 * k + c] = xv;
        Y[4 * k + c] = yv;
        Wv[4 * k + c] = wv;
        wX[4 * k + c] = cXX * xv + cXY * yv;
        wY[4 * k + c] = cXY * xv + cYY * yv;
        wW[4 * k + c] = mg_over_R * wv;
      }
    rows += 3;
    for (int dd = 0; dd < 4; ++dd)
      for (int c = 0; c < 4; ++c)
        iso[c + 4 * dd] += alpha * theta[c] * theta[dd] + g * mu[c] * mu[dd];
  }
  double Kc[BEAM_NDOF * BEAM_NDOF];
  memset(Kc, 0, sizeof Kc);
  ancf_low_rank_update(BEAM_NDOF, BEAM_NDOF, rows, U[0], W[0], Kc, 1);
  beam_assemble_symmetric(iso, Kc, K);
  if (f) memcpy(f, force, sizeof force);
  if (!ancf_all_finite(force, BEAM_NDOF) ||
      !ancf_all_finite(K, BEAM_NDOF * BEAM_NDOF))
    return ANCF_ERR_SOLVE;
  return ANCF_OK;
}

/* beam_strains for bending: exact: eps = |r'| - 1 and kappa - kappa0 =
 * (sqrt(kx) - kbar0) / R0 (signed like the paper's, by kx - kbar0^2;
 * regularised where curved); density per unit reference length. */
int ancf_beam_exact_strains(const beam_point *pt, const double *e, double jac,
                            double *out, double *density) {
  beam_exact_state x;
  ANCF_CALL(beam_exact_point_evaluate(pt, e, 0, &x));
  out[0] = x.p.strain;
  out[1] =
      copysign(sqrt(x.p.phi), x.kx - pt->ref_kappa_sq) * pt->inv_ref_metric;
  *density = beam_exact_point_energy(pt, &x) / jac;
  return isfinite(out[0]) && isfinite(out[1]) && isfinite(*density)
             ? ANCF_OK
             : ANCF_ERR_SOLVE;
}
