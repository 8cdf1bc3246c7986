/* shell_kernels.h - the point kernels the two strain measures of the thin
 * shell element share (private to elements/shell.c, `bending: paper`, and
 * elements/shell_exact.c, `bending: exact`): the kinematics at a point,
 * the gradient of a curvature component, the rows U of the Jacobian's
 * low-rank part, the identity/skew rows and the assembly of the 12 x 12
 * blocks. The formulas are those of shell.c's header comment; all inline
 * (called from the cloned kernels, elements/dense.h). */
#ifndef ANCF_SHELL_KERNELS_H
#define ANCF_SHELL_KERNELS_H

#include <math.h>
#include <string.h>

#include "elements/shell.h"

ANCF_INLINE void shell_sym3_apply(const double A[9], const double x[3],
                                    double y[3]) {
  for (int i = 0; i < 3; ++i)
    y[i] = A[3 * i] * x[0] + A[3 * i + 1] * x[1] + A[3 * i + 2] * x[2];
}

/* Kinematics at one point; returns non-zero if r_xi x r_eta = 0. */
ANCF_INLINE int shell_point_evaluate(const shell_point *pt, const double *e,
                                       shell_state *s) {
  const shell_derivs *sh = &pt->sh;
  double t[3];
  shell_interpolate(sh->Sx, e, s->g1);
  shell_interpolate(sh->Sy, e, s->g2);
  shell_interpolate(sh->Sxx, e, s->r11);
  shell_interpolate(sh->Syy, e, s->r22);
  shell_interpolate(sh->Sxy, e, s->r12);
  ancf_cross3(s->g1, s->g2, t);
  const double len = sqrt(ancf_dot3(t, t));
  if (!(len > 0.0) || !isfinite(len)) return ANCF_ERR_SOLVE;
  s->inv_t = 1.0 / len;
  for (int k = 0; k < 3; ++k) s->n[k] = t[k] * s->inv_t;
  /* Eq. (33) before the transformation T (folded into Dm) */
  s->Ev[0] = 0.5 * (ancf_dot3(s->g1, s->g1) - pt->G0[0]);
  s->Ev[1] = 0.5 * (ancf_dot3(s->g2, s->g2) - pt->G0[1]);
  s->Ev[2] = ancf_dot3(s->g1, s->g2) - pt->G0[2];
  /* Eqs. (42), (43), (56): curvature change in [11, 22, 2*12] order */
  s->Kv[0] = ancf_dot3(s->r11, s->n) - pt->kappa0[0];
  s->Kv[1] = ancf_dot3(s->r22, s->n) - pt->kappa0[1];
  s->Kv[2] = 2.0 * (ancf_dot3(s->r12, s->n) - pt->kappa0[2]);
  return ANCF_OK;
}

/* Gradient of kappa(h) = h.n for h = sum H_c e_c (see header):
 * grad_c = H_c n + Sxi_c u1 + Seta_c u2, u1 = g2 x q, u2 = q x g1,
 * q = P h / |t|. Fills q, u1, u2 and returns h.n. */
ANCF_INLINE double shell_curvature_vectors(const shell_state *s,
                                             const double h[3], double q[3],
                                             double u1[3], double u2[3]) {
  const double kappa = ancf_dot3(h, s->n);
  for (int k = 0; k < 3; ++k) q[k] = (h[k] - kappa * s->n[k]) * s->inv_t;
  ancf_cross3(s->g2, q, u1);
  ancf_cross3(q, s->g1, u2);
  return kappa;
}

/* Fills column col of U (36 rows): U_c = A_c x + B_c y + C_c z per block. */
ANCF_INLINE void shell_column(double *col, const double *A, const double x[3],
                                const double *B, const double y[3],
                                const double *C, const double z[3]) {
  for (int c = 0; c < SHELL_NSHAPE; ++c)
    for (int k = 0; k < 3; ++k)
      col[3 * c + k] = A[c] * x[k] + B[c] * y[k] + (C ? C[c] * z[k] : 0.0);
}

/* Rows of U for one point (see header): B1 B2 B3 V1 V2 V3 b p1 p2. */
ANCF_INLINE void shell_point_rank_vectors(const shell_derivs *sh,
                                     const shell_state *s,
                                     double (*U)[SHELL_NDOF]) {
  double qq[3], u1[3], u2[3], w1[3], w2[3], t1[3], t2[3], v1[3], v2[3];
  static const double zero[3] = {0.0, 0.0, 0.0};
  shell_column(U[0], sh->Sx, s->g1, sh->Sy, zero, NULL, NULL);
  shell_column(U[1], sh->Sx, zero, sh->Sy, s->g2, NULL, NULL);
  shell_column(U[2], sh->Sx, s->g2, sh->Sy, s->g1, NULL, NULL);
  const double *Sab[3] = {sh->Sxx, sh->Syy, sh->Sxy};
  const double *rab[3] = {s->r11, s->r22, s->r12};
  for (int i = 0; i < 3; ++i) { /* V_i = dKv_i/de */
    shell_curvature_vectors(s, rab[i], qq, u1, u2);
    if (i == 2)
      for (int k = 0; k < 3; ++k) {
        u1[k] *= 2.0;
        u2[k] *= 2.0;
      }
    double nn[3] = {s->n[0], s->n[1], s->n[2]};
    if (i == 2)
      for (int k = 0; k < 3; ++k) nn[k] *= 2.0;
    shell_column(U[3 + i], sh->Sx, u1, sh->Sy, u2, Sab[i], nn);
  }
  ancf_cross3(s->g2, s->n, w1);
  ancf_cross3(s->n, s->g1, w2);
  shell_column(U[6], sh->Sx, w1, sh->Sy, w2, NULL, NULL);
  const double len1 = sqrt(ancf_dot3(s->g1, s->g1));
  for (int k = 0; k < 3; ++k) t1[k] = s->g1[k] / len1;
  ancf_cross3(s->n, t1, t2);
  ancf_cross3(s->g2, t1, v1);
  ancf_cross3(t1, s->g1, v2);
  shell_column(U[7], sh->Sx, v1, sh->Sy, v2, NULL, NULL);
  ancf_cross3(s->g2, t2, v1);
  ancf_cross3(t2, s->g1, v2);
  shell_column(U[8], sh->Sx, v1, sh->Sy, v2, NULL, NULL);
}

/* The identity part iso_cd (geometric membrane term) and the skew part
 * z_cd of the 3x3 blocks (see header) summed over the points are bilinear
 * in (Sxi, Seta): with Hi = H / |t| and y_d = Seta_d g1 - Sxi_d g2,
 *   iso_cd = ix_c Sxi_d + iy_c Seta_d,  ix = Nv1 Sxi + Nv3 Seta,
 *                                       iy = Nv2 Seta + Nv3 Sxi,
 *   z_cd,k = M_k[c,d] - M_k[d,c],
 *   M_k = sum (g1_k Hi) Seta^T + (q_k Seta - g2_k Hi) Sxi^T,
 * so one 48 x 12 product Z = sum_p a1 Seta^T + a2 Sxi^T holds iso (rows
 * 0-11) and M_x, M_y, M_z (rows 12-47). Fills a1, a2 for one point. */
ANCF_INLINE void shell_isoskew_rows(const shell_derivs *sh, const shell_state *s,
                                    const double Nv[3],
                                    const double Hc[SHELL_NSHAPE],
                                    const double q[3], double *a1, double *a2) {
  for (int c = 0; c < SHELL_NSHAPE; ++c) {
    const double xc = sh->Sx[c], yc = sh->Sy[c], hi = Hc[c] * s->inv_t;
    a1[c] = Nv[1] * yc + Nv[2] * xc;
    a2[c] = Nv[0] * xc + Nv[2] * yc;
    for (int k = 0; k < 3; ++k) {
      a1[SHELL_NSHAPE * (k + 1) + c] = s->g1[k] * hi;
      a2[SHELL_NSHAPE * (k + 1) + c] = q[k] * yc - s->g2[k] * hi;
    }
  }
}

/* K += the identity and skew parts of the 12 x 12 blocks of all np points
 * (the 48 x 12 product Z = sum a1 Seta^T + a2 Sxi^T of the rows A, Bs that
 * shell_isoskew_rows filled, two per point), then K's lower triangle from
 * its upper one. */
ANCF_INLINE void shell_jacobian_finish(
    int np, double (*A)[SHELL_ISOSKEW], double (*Bs)[SHELL_NSHAPE], double *K) {
  double Z[SHELL_ISOSKEW * SHELL_NSHAPE];
  memset(Z, 0, sizeof Z);
  ancf_low_rank_update(SHELL_ISOSKEW, SHELL_NSHAPE, 2 * np, A[0], Bs[0], Z, 0);
  for (int dd = 0; dd < SHELL_NSHAPE; ++dd)
    for (int c = 0; c <= dd; ++c) {
      double *blk = K + 3 * c + SHELL_NDOF * 3 * dd; /* block (c, dd) */
      const double v = Z[c + SHELL_ISOSKEW * dd];      /* iso_cd          */
      for (int k = 0; k < 3; ++k) blk[k + SHELL_NDOF * k] += v;
      if (dd == c) continue;
      double z[3]; /* z_cd = M_k[c, dd] - M_k[dd, c] */
      for (int k = 0; k < 3; ++k)
        z[k] = Z[SHELL_NSHAPE * (k + 1) + c + SHELL_ISOSKEW * dd] -
               Z[SHELL_NSHAPE * (k + 1) + dd + SHELL_ISOSKEW * c];
      /* [z]x: (0,1) = -z2, (0,2) = z1, (1,0) = z2, (1,2) = -z0, ... */
      blk[0 + SHELL_NDOF * 1] -= z[2];
      blk[0 + SHELL_NDOF * 2] += z[1];
      blk[1 + SHELL_NDOF * 0] += z[2];
      blk[1 + SHELL_NDOF * 2] -= z[0];
      blk[2 + SHELL_NDOF * 0] -= z[1];
      blk[2 + SHELL_NDOF * 1] += z[0];
    }
  for (int j = 0; j < SHELL_NDOF; ++j)
    for (int i = j + 1; i < SHELL_NDOF; ++i)
      K[i + SHELL_NDOF * j] = K[j + SHELL_NDOF * i];
}

/* The end of both measures' Jacobians: shell_jacobian_finish, f (if not
 * NULL) from the summed force, and the finiteness of both. */
ANCF_INLINE int shell_jacobian_end(int np, double (*A)[SHELL_ISOSKEW],
                                   double (*Bs)[SHELL_NSHAPE], double *K,
                                   const double force[SHELL_NDOF], double *f) {
  shell_jacobian_finish(np, A, Bs, K);
  if (f) memcpy(f, force, SHELL_NDOF * sizeof *f);
  if (!ancf_all_finite(force, SHELL_NDOF) ||
      !ancf_all_finite(K, SHELL_NDOF * SHELL_NDOF))
    return ANCF_ERR_SOLVE;
  return ANCF_OK;
}

/* Adds to f the force of one point with given stress resultants: Nv, the
 * derivative of the point's energy by the covariant membrane strains Ev,
 * and Mv, by the covariant curvatures [b11, b22, 2 b12] (b_ab = r_,ab . n):
 * f += sum Nv_i dEv_i/de + sum Mv_i dKv_i/de. Fills H_c in Hc and q of h = Mv1 r11 + Mv2 r22 +
 * 2 Mv3 r12 (for the Jacobian) and returns h.n. The paper measure's
 * shell_point_force (shell.c) calls it after forming its resultants. */
ANCF_INLINE double shell_force_from_resultants(const shell_derivs *sh,
                                               const shell_state *s,
                                               const double Nv[3],
                                               const double Mv[3],
                                               double Hc[SHELL_NSHAPE],
                                               double q[3], double *f) {
  double h[3], u1[3], u2[3], ax[3], ay[3];
  const double m3 = 2.0 * Mv[2];
  for (int k = 0; k < 3; ++k)
    h[k] = Mv[0] * s->r11[k] + Mv[1] * s->r22[k] + m3 * s->r12[k];
  const double kappa = shell_curvature_vectors(s, h, q, u1, u2);
  for (int k = 0; k < 3; ++k) {
    ax[k] = Nv[0] * s->g1[k] + Nv[2] * s->g2[k] + u1[k];
    ay[k] = Nv[1] * s->g2[k] + Nv[2] * s->g1[k] + u2[k];
  }
  for (int c = 0; c < SHELL_NSHAPE; ++c) {
    Hc[c] = Mv[0] * sh->Sxx[c] + Mv[1] * sh->Syy[c] + m3 * sh->Sxy[c];
    const double hc = Hc[c], sx = sh->Sx[c], sy = sh->Sy[c];
    for (int k = 0; k < 3; ++k)
      f[3 * c + k] += hc * s->n[k] + sx * ax[k] + sy * ay[k];
  }
  return kappa;
}

#endif
