/* shell.c - the thin shell element of gradient-deficient ANCF (flat plate,
 * parallelogram or cylindrical patch).
 *
 * What it computes
 *   Strain energy, elastic force f = dU/de, its Jacobian K = df/de, the
 *   consistent mass matrix and the gravity force of the four-node, 36-dof
 *   shell of Liu, Tian, Hu, "New spatial curved beam and cylindrical shell
 *   elements of gradient-deficient ANCF", Nonlinear Dyn 70 (2012) 1903-1918,
 *   Sect. 3 and 4.2, as corrected in docs/seed-paper-notes.md (shell part):
 *     node k: [r_k, r_x,k, r_y,k], gradients per unit reference arc length
 *     along edge 1-2 (x) and edge 1-4 (y); nodes 1..4 at (xi, eta) = (0,0),
 *     (1,0), (1,1), (0,1), counter-clockwise                        Eq. (23)
 *     r = sum_k [N_k0 r_k + a N_k1 r_x,k + b N_k2 r_y,k]     Eq. (24) with the
 *       12-term incomplete bicubic of Dmitrochenko and Pogorelov (below)
 *     g_a = r_,a, n0 = unit(g1 x g2), e1 = g1/|g1|, e2 = n0 x e1     Eq. (25)
 *     T = [[g1.e1, g1.e2], [g2.e1, g2.e2]]^-T at every point (reference);
 *       a flat parallelogram gives Eq. (29), [[1/a, -cot/a], [0, csc/b]]
 *     membrane eps = 1/2 T^T (G - G0) T, G_ab = g_a.g_b              Eq. (33)
 *     kappa_ab = r_,ab . n, n = unit(r_xi x r_eta); kappa0_ab = r0_,ab . n0
 *       (errata Eq. (43)); bending strain -z T^T (kappa - kappa0) T
 *                                                       Eqs. (42)-(46), (56)
 *     U = 1/2 Int [t eps^T D eps + t^3/12 k^T D k] dA0,           Eqs. (34), (44)
 *       Voigt [11, 22, 2*12] in the cartesian frame (e1, e2), plane stress
 *       D = E/(1-nu^2) [[1,nu,0],[nu,1,0],[0,0,(1-nu)/2]],
 *       dA0 = |g1 x g2| dxi deta (errata), Gauss-Legendre in xi and eta.
 *   This is `bending: paper` (the default; it is the Kirchhoff-Love measure
 *   of Kiendl et al. 2009, exact for finite rotations, whose bending strain
 *   b_ab - B_ab grows with the stretch: lambda^2 k on a strip stretched by
 *   lambda). `bending: exact` (shell_data.bending_exact) keeps the membrane
 *   strain and takes the rotation of the normal per reference length,
 *   sym(U^-1 beta) - beta0 (elements/shell_exact.c); the ops below choose
 *   the kernels, the paper kernels are those of this file unchanged.
 *
 * Strain measures for output (shell_strains, at any (xi, eta) in [0, 1]^2)
 *   In the reference-orthonormalised frame (e1, e2) of Eq. (25) at that
 *   point (not covariant xi/eta components), tensor components (the 12
 *   ones are half the Voigt engineering values):
 *     membrane_strain_ab = (T^T E T)_ab, E = (G - G0)/2          Eq. (33)
 *     curvature_ab = (T^T (kappa - kappa0) T)_ab, kappa_ab = r_,ab . n,
 *       kappa0_ab = r0_,ab . n0                       Eqs. (42), (43), (56)
 *     (the bending strain at z is -z curvature_ab, Eq. (44); curvature > 0
 *     where the surface turns towards n = unit(r_xi x r_eta): a flat plate
 *     rolled with the axis on its +n side onto radius R has curvature_11 =
 *     1/R along the rolled direction e1)
 *   density = t/2 eps^T D eps + t^3/24 k^T D k per unit reference area
 *     (Eqs. (34), (44), Voigt [11, 22, 2*12]), so that Int density dA0 =
 *     energy() with the stiffness rule. T, G0 and kappa0 at the point are
 *     recomputed (ancf_shell_reference_at) from the reference nodal
 *     coordinates, which the data keep for this together with t,
 *     E/(1-nu^2) and nu (+312 bytes per element).
 *   With bending: exact the names stay and the meaning follows the option:
 *   curvature_ab is sym(U^-1 beta) - beta0 (shell_exact.c; a plate
 *   stretched by lambda and rolled onto radius R: lambda/R instead of
 *   lambda^2/R) and density its energy density.
 *
 * Shape functions (derived by inverting the 12x12 interpolation system of
 * value, d/dxi and d/deta at the four corners; checked by the test):
 *   N10 = (1-x)(1-y)(1 + x + y - 2x^2 - 2y^2)   N11 = x(1-x)^2(1-y)
 *   N12 = y(1-x)(1-y)^2                          N20 = x(1-y)(3x - 2x^2 + y - 2y^2)
 *   N21 = x^2(x-1)(1-y)                          N22 = x y (1-y)^2
 *   N30 = x y (3x + 3y - 2x^2 - 2y^2 - 1)        N31 = x^2 y (x-1)
 *   N32 = x y^2 (y-1)                            N40 = y(1-x)(x - 2x^2 + 3y - 2y^2)
 *   N41 = x y (1-x)^2                            N42 = y^2(1-x)(y-1)
 *   (x = xi, y = eta); S_c = N_c, a N_c or b N_c for c = 3(k-1) + (0,1,2).
 *
 * How the force and Jacobian are formed (equivalent to Eqs. (57)-(62), but
 * with 3-vectors instead of 36x36 products)
 *   At a point, with Sxi_c, Seta_c, Sab_c the shape-function derivatives,
 *   t = g1 x g2, n = t/|t|, P = I - n n^T, Voigt membrane Ev = [E11, E22,
 *   2 E12] with E = (G - G0)/2 and Dm = t w |t0| P_T^T D P_T (P_T: the 3x3
 *   Voigt form of T^T (.) T), membrane stress Nv = Dm Ev; bending Kv =
 *   [k11-k011, k22-k022, 2(k12-k012)], Db = t^2/12 Dm, Mv = Db Kv:
 *     d kappa(h)/de_c = H_c n + Sxi_c (g2 x q) + Seta_c (q x g1),
 *       kappa(h) = h.n, h = sum H_c e_c, q = P h / |t|
 *   The force is sum Nv_i dEv_i + sum Mv_i dKv_i; the bending part is one
 *   evaluation with h = Mv1 r11 + Mv2 r22 + 2 Mv3 r12 (kappa is linear in h).
 *   The Jacobian per point is
 *     K = U C U^T + iso (x) I3 + [z_cd]x (skew 3x3 blocks)
 *   with U = [B1 B2 B3 V1 V2 V3 b p1 p2] (36 x 9): B_i = dEv_i/de,
 *   V_i = dKv_i/de, b_c = Seta_c (n x g1) + Sxi_c (g2 x n) (= A_c^T n with
 *   dt = A_c de_c), p_k,c = Seta_c (t_k x g1) + Sxi_c (g2 x t_k) for an
 *   orthonormal tangent pair t_1, t_2; C = blockdiag(Dm, Db) plus
 *   C(V_i, b) = -Mv_i/|t| and C(p_k, p_k) = -(h.n)/|t|^2 (second derivative
 *   of kappa: -(v b^T + b v^T)/|t| - kappa/|t|^2 A^T P A, A^T P A = sum p p^T);
 *   iso_cd = Nv1 Sxi_c Sxi_d + Nv2 Seta_c Seta_d + Nv3 (Sxi_c Seta_d +
 *   Seta_c Sxi_d) (the geometric membrane term) and
 *   z_cd = [H_c y_d - H_d y_c]/|t| - (Sxi_c Seta_d - Seta_c Sxi_d) q,
 *   y_d = Seta_d g1 - Sxi_d g2 (the terms dh.dn and q.d2t of d2 kappa).
 *   The rows U_r and W_r = C U of all points are stacked and K = sum_r
 *   U_r W_r^T is formed once, in 12 x 4 vector tiles of its upper block
 *   triangle (elements/dense.h), then mirrored; iso and z of all points are
 *   one 48 x 12 product (shell_isoskew_rows). At 3x3 points the 36 x 36
 *   product is ~45% of the Jacobian's time, at the FMA rate of the CPU.
 *
 * Choices (documented because the paper leaves them open)
 *   - Edge lengths a, b. They scale the gradient shape functions and the
 *     edge curves depend on them: a is the fixed point of a = Int_0^1
 *     |d/dxi r(xi, 0)| dxi, the arc length of the cubic Hermite edge 1-2
 *     (nodes 1, 2 and their r_x only), b likewise along edge 1-4 with r_y;
 *     iterated from the chord to 1e-14 relative (20-point rule). With unit
 *     tangent gradients a straight edge gets its chord after one step.
 *   - T, G0 and kappa0 are computed at every stiffness point from the
 *     reference interpolation, so the reference is exactly stress free and
 *     curved (cylindrical, skewed) references are covered.
 *   - Gauss points of the stiffness kernels: default 3x3 (gauss_points = 0),
 *     from the study printed by tests/test_shell_element.c (max relative
 *     error against a 10x10 energy / 6x6 force, flat, parallelogram,
 *     cylindrical and skewed cylindrical references, t = 0.01 and 0.3):
 *       n x n             2x2      3x3      4x4      5x5
 *       smooth map U    1.6e-2   9.2e-5   4.8e-6   1.8e-7  (strains ~0.2)
 *       smooth map f    9.0e-2   2.6e-3   7.1e-5   3.7e-6
 *       rough random U  4.0e-1   5.8e-2   2.3e-2   3.8e-3  (nodal noise 25%)
 *     For resolved (smooth) fields 3x3 is already far below the
 *     discretisation error of the element (pure bending onto a cylinder:
 *     2e-3 at a/rho = 0.2 on a parallelogram, the same for every n >= 2),
 *     constant-strain and rigid-motion patch tests are exact for any n, and
 *     3x3 keeps the Jacobian at ~7 us. Choose 4x4 for very coarse meshes
 *     (rough nodal fields). Override with gauss_points in 1..6.
 *   - Mass rho t Int S^T S dA0 and gravity rho t Int S^T g dA0 are constant
 *     and integrated once with a 6x6 rule (exact for a flat element).
 *   - The reference is rejected if |g1 x g2| <= 1e-10 a b at a Gauss point
 *     of the stiffness or mass rule.
 *
 * Known limits
 *   - Thin Kirchhoff-Love shell: no transverse shear, bending strain linear
 *     in z, thickness t constant, isotropic linear (St. Venant-Kirchhoff)
 *     material in Green-Lagrange strain.
 *   - Gradient-deficient ANCF plate: the 12-term incomplete bicubic is the
 *     complete cubic plus x^3 y and x y^3 (no x^2 y^2, no r_xy nodal
 *     coordinate), so curvatures are interpolated to O(h^2) only and
 *     coarse meshes are stiff: the membrane locking of thin curved elements
 *     and the in-plane shear locking of this element family are expected. Pure bending of a flat
 *     plate onto a cylinder (test 6) converges as O(h^4) for a rectangle
 *     (3.5e-5 relative bending-energy error at a/rho = 0.4) but only as
 *     O(h^2) for a parallelogram with sin(theta) = 0.8 (8.3e-3 at 0.4,
 *     2.1e-3 at 0.2): prefer rectangular elements where the mesh allows.
 *   - No drilling rotation: the nodal coordinates carry no rotation about
 *     the normal; such a rotation has no stiffness of its own.
 *   - The energy is not defined where r_xi x r_eta = 0 at a quadrature point:
 *     energy, force and Jacobian return non-zero there and on non-finite
 *     output.
 *   - a and b are the lengths of edges 1-2 and 1-4; the gradients of nodes
 *     2-3 and 3-4 are scaled by the same a and b, so a quadrilateral that is
 *     not a parallelogram is interpolated with the wrong edge scale on its
 *     far edges (exact for parallelograms and the cylindrical patches).
 *   - data_size holds room for 6x6 points (~29 kB per element; 600 B per
 *     point, ~5.4 kB at the default 3x3, which is all a paper kernel reads;
 *     312 B of the header, e0, t, E/(1-nu^2) and nu, serve shell_strains;
 *     80 B per point, P_T and the weight, serve bending: exact).
 */
#include <math.h>
#include <stddef.h>
#include <string.h>

#include "elements/quadrature.h"
#include "elements/shell.h"
#include "elements/shell_kernels.h"

static int shell_paper_energy(const void *data, const double *e, double *U) {
  const shell_data *d = data;
  const int np = d->npoints * d->npoints;
  double energy = 0.0;
  for (int p = 0; p < np; ++p) {
    const shell_point *pt = &d->point[p];
    shell_state s;
    double Nv[3], Mv[3];
    ANCF_CALL(shell_point_evaluate(pt, e, &s));
    shell_sym3_apply(pt->Dm, s.Ev, Nv);
    shell_sym3_apply(pt->Dm, s.Kv, Mv);
    for (int k = 0; k < 3; ++k) Mv[k] *= d->bending_scale; /* Db Kv */
    energy += 0.5 * (ancf_dot3(Nv, s.Ev) + ancf_dot3(Mv, s.Kv));
  }
  *U = energy;
  return isfinite(energy) ? ANCF_OK : ANCF_ERR_SOLVE;
}


/* Adds the force of one point to f; fills Nv, Mv and the bending vectors of
 * the combined h = Mv1 r11 + Mv2 r22 + 2 Mv3 r12 (H_c in Hc). */
ANCF_INLINE double shell_point_force(const shell_point *pt, double bend,
                                       const shell_state *s, double Nv[3],
                                       double Mv[3], double Hc[SHELL_NSHAPE],
                                       double q[3], double *f) {
  shell_sym3_apply(pt->Dm, s->Ev, Nv);
  shell_sym3_apply(pt->Dm, s->Kv, Mv);
  for (int k = 0; k < 3; ++k) Mv[k] *= bend; /* Db Kv, Db = bend Dm */
  return shell_force_from_resultants(&pt->sh, s, Nv, Mv, Hc, q, f);
}

ANCF_KERNEL_CLONES
static int shell_paper_force(const void *data, const double *e, double *f) {
  const shell_data *d = data;
  const int np = d->npoints * d->npoints;
  memset(f, 0, SHELL_NDOF * sizeof *f);
  for (int p = 0; p < np; ++p) {
    const shell_point *pt = &d->point[p];
    shell_state s;
    double Nv[3], Mv[3], Hc[SHELL_NSHAPE], q[3];
    ANCF_CALL(shell_point_evaluate(pt, e, &s));
    shell_point_force(pt, d->bending_scale, &s, Nv, Mv, Hc, q, f);
  }
  return ancf_all_finite(f, SHELL_NDOF) ? ANCF_OK : ANCF_ERR_SOLVE;
}




ANCF_KERNEL_CLONES
static int shell_paper_jacobian(const void *data, const double *e, double *f,
                                double *K) {
  const shell_data *d = data;
  const int np = d->npoints * d->npoints;
  double force[SHELL_NDOF] = {0.0};
  /* rows of the identity/skew product, two per point */
  double A[2 * SHELL_MAX_GAUSS_POINTS * SHELL_MAX_GAUSS_POINTS][SHELL_ISOSKEW];
  double Bs[2 * SHELL_MAX_GAUSS_POINTS * SHELL_MAX_GAUSS_POINTS][SHELL_NSHAPE];
  /* rank-one rows of all points: K_lowrank = sum_r U_r W_r^T (~2 x 23 kB
   * of stack at 3x3 points; sized for one batch of SHELL_BATCH points) */
  enum { SHELL_BATCH = 9 };
  double U[SHELL_BATCH * SHELL_NU][SHELL_NDOF], W[SHELL_BATCH * SHELL_NU][SHELL_NDOF];
  int rows = 0;
  memset(K, 0, SHELL_NDOF * SHELL_NDOF * sizeof *K);
  for (int p = 0; p < np; ++p) {
    const shell_point *pt = &d->point[p];
    const shell_derivs *sh = &pt->sh;
    shell_state s;
    double Nv[3], Mv[3], Hc[SHELL_NSHAPE], q[3];
    ANCF_CALL(shell_point_evaluate(pt, e, &s));
    const double kappa =
        shell_point_force(pt, d->bending_scale, &s, Nv, Mv, Hc, q, force);

    double (*Up)[SHELL_NDOF] = U + rows, (*Wp)[SHELL_NDOF] = W + rows;
    shell_point_rank_vectors(sh, &s, Up);
    /* W = C U with C = blockdiag(Dm, Db) + C(V_i, b) + C(p_k, p_k) */
    for (int i = 0; i < 3; ++i) {
      const double *m = pt->Dm + 3 * i, bs = d->bending_scale;
      const double b0 = bs * m[0], b1 = bs * m[1], b2 = bs * m[2]; /* Db */
      const double cvb = -Mv[i] * s.inv_t;
      for (int r = 0; r < SHELL_NDOF; ++r) {
        Wp[i][r] = m[0] * Up[0][r] + m[1] * Up[1][r] + m[2] * Up[2][r];
        Wp[3 + i][r] = b0 * Up[3][r] + b1 * Up[4][r] + b2 * Up[5][r] +
                       cvb * Up[6][r];
      }
    }
    const double c0 = -Mv[0] * s.inv_t, c1 = -Mv[1] * s.inv_t,
                 c2 = -Mv[2] * s.inv_t, cp = -kappa * s.inv_t * s.inv_t;
    for (int r = 0; r < SHELL_NDOF; ++r) {
      Wp[6][r] = c0 * Up[3][r] + c1 * Up[4][r] + c2 * Up[5][r];
      Wp[7][r] = cp * Up[7][r];
      Wp[8][r] = cp * Up[8][r];
    }
    rows += SHELL_NU;
    if (rows == SHELL_BATCH * SHELL_NU || p == np - 1) {
      ancf_low_rank_update(SHELL_NDOF, SHELL_NDOF, rows, U[0], W[0], K, 1);
      rows = 0;
    }

    /* Identity and skew parts of the 12 x 12 blocks, as the 48 x 12
     * product Z = sum over points of a1 Seta^T + a2 Sxi^T (see
     * shell_isoskew_rows), formed after the loop. */
    shell_isoskew_rows(sh, &s, Nv, Hc, q, A[2 * p], A[2 * p + 1]);
    memcpy(Bs[2 * p], sh->Sy, sizeof Bs[0]);
    memcpy(Bs[2 * p + 1], sh->Sx, sizeof Bs[0]);
  }
  return shell_jacobian_end(np, A, Bs, K, force, f);
}

/* The ops: the measure the body chose (`bending: paper | exact`). */
static int shell_energy(const void *data, const double *e, double *U) {
  const shell_data *d = data;
  return d->bending_exact ? ancf_shell_exact_energy(d, e, U)
                          : shell_paper_energy(data, e, U);
}

static int shell_elastic_force(const void *data, const double *e, double *f) {
  const shell_data *d = data;
  return d->bending_exact ? ancf_shell_exact_force(d, e, f)
                          : shell_paper_force(data, e, f);
}

static int shell_elastic_jacobian(const void *data, const double *e, double *f,
                                  double *K) {
  const shell_data *d = data;
  return d->bending_exact ? ancf_shell_exact_jacobian(d, e, f, K)
                          : shell_paper_jacobian(data, e, f, K);
}

static const char *const shell_strain_names[] = {
    "membrane_strain_11", "membrane_strain_22", "membrane_strain_12",
    "curvature_11",       "curvature_22",       "curvature_12"};

/* D v . v for the plane-stress D of the header in Voigt [11, 22, 2*12]. */
static double shell_plane_stress_form(const shell_data *d, const double v[3]) {
  return d->plane_modulus *
         (v[0] * v[0] + v[1] * v[1] + 2.0 * d->nu * v[0] * v[1] +
          0.5 * (1.0 - d->nu) * v[2] * v[2]);
}

/* Strain measures at (xi, eta) (see the header): the point is evaluated as
 * a stiffness point (shell_point_evaluate), its covariant Ev and Kv turned
 * into reference-orthonormal components with P_T (Eqs. (33), (56)). */
static int shell_strains(const void *data, const double *e, const double *xi,
                         double *out, double *density) {
  const shell_data *d = data;
  if (!(xi[0] >= 0.0 && xi[0] <= 1.0 && xi[1] >= 0.0 && xi[1] <= 1.0))
    return ANCF_ERR_INPUT;
  shell_shape sh;
  shell_point pt;
  double jac, T[4], PT[9], ev[3], kv[3];
  if (ancf_shell_reference_at(d, xi[0], xi[1], &sh, &jac, T, pt.G0,
                              pt.kappa0) != ANCF_OK)
    return ANCF_ERR_SOLVE; /* reference degenerate at this point */
  memcpy(pt.sh.Sx, sh.Sx, sizeof pt.sh.Sx);
  memcpy(pt.sh.Sy, sh.Sy, sizeof pt.sh.Sy);
  memcpy(pt.sh.Sxx, sh.Sxx, sizeof pt.sh.Sxx);
  memcpy(pt.sh.Sxy, sh.Sxy, sizeof pt.sh.Sxy);
  memcpy(pt.sh.Syy, sh.Syy, sizeof pt.sh.Syy);
  memset(pt.Dm, 0, sizeof pt.Dm); /* not read by shell_point_evaluate */
  shell_state s;
  shell_voigt_transform(T, PT);
  if (d->bending_exact) { /* the measures of shell_exact.c */
    shell_frame fr;
    memcpy(fr.PT, PT, sizeof fr.PT);
    ANCF_CALL(ancf_shell_exact_measures(d, &pt, &fr, e, ev, kv));
  } else {
    ANCF_CALL(shell_point_evaluate(&pt, e, &s));
    for (int r = 0; r < 3; ++r) {
      const double *row = PT + 3 * r;
      ev[r] = row[0] * s.Ev[0] + row[1] * s.Ev[1] + row[2] * s.Ev[2];
      kv[r] = row[0] * s.Kv[0] + row[1] * s.Kv[1] + row[2] * s.Kv[2];
    }
  }
  out[0] = ev[0];
  out[1] = ev[1];
  out[2] = 0.5 * ev[2];
  out[3] = kv[0];
  out[4] = kv[1];
  out[5] = 0.5 * kv[2];
  /* Eqs. (34), (44): t/2 eps D eps + t^3/24 k D k, Db = t^2/12 Dm */
  *density = 0.5 * d->thickness *
             (shell_plane_stress_form(d, ev) +
              d->bending_scale * shell_plane_stress_form(d, kv));
  return ancf_all_finite(out, 6) && isfinite(*density) ? ANCF_OK
                                                       : ANCF_ERR_SOLVE;
}

static void shell_mass(const void *data, double *M) {
  const shell_data *d = data;
  memset(M, 0, SHELL_NDOF * SHELL_NDOF * sizeof *M);
  for (int c = 0; c < SHELL_NSHAPE; ++c)
    for (int dd = 0; dd < SHELL_NSHAPE; ++dd)
      for (int k = 0; k < 3; ++k)
        M[(3 * c + k) + SHELL_NDOF * (3 * dd + k)] =
            d->mass_coef[c + SHELL_NSHAPE * dd];
}

static void shell_gravity(const void *data, const double g[3], double *f) {
  const shell_data *d = data;
  for (int c = 0; c < SHELL_NSHAPE; ++c)
    for (int k = 0; k < 3; ++k) f[3 * c + k] = d->gravity_coef[c] * g[k];
}

static void shell_position(const void *data, const double *e, const double *xi,
                           double r[3]) {
  const shell_data *d = data;
  shell_shape sh;
  ancf_shell_shape_eval(xi[0], xi[1], d->a, d->b, &sh);
  shell_interpolate(sh.S, e, r); /* Eq. (24) */
}

static int shell_material_point(const void *data, const double *xi,
                                double *S) {
  const shell_data *d = data;
  shell_shape sh;
  if (!(xi[0] >= 0.0 && xi[0] <= 1.0 && xi[1] >= 0.0 && xi[1] <= 1.0))
    return ANCF_ERR_INPUT;
  ancf_shell_shape_eval(xi[0], xi[1], d->a, d->b, &sh);
  for (int c = 0; c < SHELL_NSHAPE; ++c)
    S[c] = sh.S[c]; /* Eq. (24): r = sum S_c e_c */
  return ANCF_OK;
}

/* Uniform edge force f_l and moment m_l per unit reference length on one
 * edge (see element.h): Q_c = Int [S_c f_l + Sn_c (m_l x r_n)/|r_n|^2] ds,
 * dQ_cd = Int Sn_c Sn_d ([m_l]x - 2 (m_l x r_n) r_n^T/|r_n|^2)/|r_n|^2 ds. */
static int shell_edge_load(const void *data, const double *e, int edge,
                           const double f_l[3], const double m_l[3], double *Q,
                           double *dQ) {
  const shell_data *d = data;
  if (edge < 0 || edge > 3)
    return 1;
  memset(Q, 0, SHELL_NDOF * sizeof *Q);
  if (dQ)
    memset(dQ, 0, SHELL_NDOF * SHELL_NDOF * sizeof *dQ);
  const double X[9] = {0, m_l[2], -m_l[1], -m_l[2], 0, m_l[0],
                       m_l[1], -m_l[0], 0}; /* [m]x column-major */
  for (int k = 0; k < SHELL_EDGE_LOAD_POINTS; ++k) {
    const shell_edge_point *ep = &d->edge[edge][k];
    double rn[3] = {0, 0, 0};
    for (int c = 0; c < SHELL_NSHAPE; ++c)
      for (int q = 0; q < 3; ++q)
        rn[q] += ep->Sn[c] * e[3 * c + q];
    const double rr = ancf_dot3(rn, rn);
    if (!(rr > 0.0))
      return 1;
    double mq[3];
    ancf_cross3(m_l, rn, mq);
    for (int q = 0; q < 3; ++q)
      mq[q] /= rr;
    for (int c = 0; c < SHELL_NSHAPE; ++c)
      for (int q = 0; q < 3; ++q)
        Q[3 * c + q] += ep->w * (ep->S[c] * f_l[q] + ep->Sn[c] * mq[q]);
    if (!dQ)
      continue;
    double B[9]; /* d(m x r_n / |r_n|^2)/dr_n, column-major */
    for (int j = 0; j < 3; ++j)
      for (int i = 0; i < 3; ++i)
        B[i + 3 * j] = X[i + 3 * j] / rr - 2.0 * mq[i] * rn[j] / rr;
    for (int c = 0; c < SHELL_NSHAPE; ++c)
      for (int dd = 0; dd < SHELL_NSHAPE; ++dd) {
        const double s = ep->w * ep->Sn[c] * ep->Sn[dd];
        if (s == 0.0)
          continue;
        for (int j = 0; j < 3; ++j)
          for (int i = 0; i < 3; ++i)
            dQ[(3 * c + i) + SHELL_NDOF * (3 * dd + j)] += s * B[i + 3 * j];
      }
  }
  return ancf_all_finite(Q, SHELL_NDOF) ? ANCF_OK : ANCF_ERR_SOLVE;
}

/* The shell's keys in a body block (docs/case-format.md, "bodies"). */
enum {
  SHELL_THICKNESS,
  SHELL_BENDING,
  SHELL_GAUSS,
  SHELL_EDGE_COUPLING,
  SHELL_EDGE_PENALTY
};
static const ancf_param shell_params[] = {
    {"thickness", ANCF_PARAM_NUMBER, 1},
    {"bending", ANCF_PARAM_WORD, 0},
    {"gauss_points", ANCF_PARAM_NUMBER, 0},
    {"edge_coupling", ANCF_PARAM_WORD, 0},
    {"edge_penalty", ANCF_PARAM_NUMBER, 0},
    {NULL, 0, 0}};

/* edge_coupling and edge_penalty (shell_coupling.c): only with bending:
 * exact, where the coupling is on by default. */
static int shell_set_coupling(const ancf_param_value *v,
                              ancf_element_params *p, int *bad,
                              ancf_error *err) {
  p->edge_coupling = p->bending_exact;
  p->edge_penalty = 10.0;
  if (v[SHELL_EDGE_COUPLING].present) {
    *bad = SHELL_EDGE_COUPLING;
    const char *w = v[SHELL_EDGE_COUPLING].word;
    if (strcmp(w, "none") == 0)
      p->edge_coupling = 0;
    else if (strcmp(w, "interior_penalty") != 0)
      return ancf_fail(err, ANCF_ERR_INPUT,
                       "unknown edge_coupling '%s' (interior_penalty: the "
                       "kinks' work and a penalty across element edges, the "
                       "default of bending: exact; none: the elements alone)",
                       w);
    else if (!p->bending_exact)
      return ancf_fail(err, ANCF_ERR_INPUT,
                       "edge_coupling: interior_penalty is a term of bending: "
                       "exact (its moments are that measure's); add bending: "
                       "exact, or remove edge_coupling");
  }
  if (v[SHELL_EDGE_PENALTY].present) {
    *bad = SHELL_EDGE_PENALTY;
    if (!p->edge_coupling)
      return ancf_fail(err, ANCF_ERR_INPUT,
                       "edge_penalty is read only with the edge coupling "
                       "(bending: exact, edge_coupling: interior_penalty)");
    ANCF_CALL(ancf_element_param_positive(&v[SHELL_EDGE_PENALTY],
                                          "edge_penalty", &p->edge_penalty,
                                          err));
  }
  return ANCF_OK;
}

static int shell_set_params(const ancf_param_value *v, ancf_element_params *p,
                            int *bad, ancf_error *err) {
  *bad = SHELL_THICKNESS;
  ANCF_CALL(ancf_element_param_positive(&v[SHELL_THICKNESS], "thickness",
                                        &p->thickness, err));
  p->bending_exact = 0; /* paper: b_ab - B_ab of Eqs. (42)-(46), the default */
  if (v[SHELL_BENDING].present) {
    *bad = SHELL_BENDING;
    if (strcmp(v[SHELL_BENDING].word, "exact") == 0)
      p->bending_exact = 1;
    else if (strcmp(v[SHELL_BENDING].word, "paper") != 0)
      return ancf_fail(err, ANCF_ERR_INPUT,
                       "unknown bending '%s' (paper: the curvature change "
                       "b_ab - B_ab of Liu et al. 2012, Eqs. (42)-(46), the "
                       "default; exact: the rotation of the normal per "
                       "reference length, sym(U^-1 b) - B, which does not "
                       "couple bending with stretch)",
                       v[SHELL_BENDING].word);
  }
  p->gauss_points = 0;
  *bad = SHELL_GAUSS;
  if (v[SHELL_GAUSS].present)
    ANCF_CALL(ancf_element_param_count(&v[SHELL_GAUSS], "gauss_points", 1,
                                       SHELL_MAX_GAUSS_POINTS,
                                       &p->gauss_points, err));
  return shell_set_coupling(v, p, bad, err);
}

static int shell_coupling_wanted(const void *data) {
  return ((const shell_data *)data)->edge_coupling;
}

static double shell_thickness(const ancf_element_params *p, const char **what) {
  *what = "thickness";
  return p->thickness;
}

const ancf_element_type ancf_shell_element = {
    .name = "shell",
    .kind = ANCF_ELEMENT_SURFACE,
    .dim = 2,
    .output_cell = ANCF_CELL_QUAD,
    .params = shell_params,
    .set_params = shell_set_params,
    .thickness = shell_thickness,
    .nodes = SHELL_NODES,
    .coords_per_node = SHELL_NDOF / SHELL_NODES,
    .ndof = SHELL_NDOF,
    .data_size = sizeof(shell_data),
    .init_reference = ancf_shell_init_reference,
    .energy = shell_energy,
    .elastic_force = shell_elastic_force,
    .elastic_jacobian = shell_elastic_jacobian,
    .mass = shell_mass,
    .gravity = shell_gravity,
    .position = shell_position,
    .edge_load = shell_edge_load,
    .edge_coupling_wanted = shell_coupling_wanted,
    .edge_coupling_size = ancf_shell_coupling_size,
    .edge_coupling_init = ancf_shell_coupling_init,
    .edge_coupling_eval = ancf_shell_coupling_eval,
    .material_point = shell_material_point,
    .strains = shell_strains,
    .nstrains = 6,
    .strain_names = shell_strain_names,
};
