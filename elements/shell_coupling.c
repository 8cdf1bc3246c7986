/* shell_coupling.c - the edge coupling of `bending: exact` shells: the
 * interior-penalty terms that make the incomplete bicubic consistent where
 * its cross-edge slope is not continuous between neighbouring elements.
 *
 * Why
 *   The element's r_y (r_x) coordinates enter the position linearly along
 *   xi (eta): a field of the across-width gradients, such as a strip's
 *   cupping, is only C0 along the strip, and its slope across an element
 *   edge jumps (a kink; the element is non-conforming, like the
 *   Adini-Clough-Melosh plate it generalises). The elements' energies
 *   leave the kinks out. In a flat plate that is harmless (the patch test
 *   holds), but in a bent state the kinks carry work: the moment m of a
 *   strip rolled to curvature k does work m k^2 d phi(eta) per unit length
 *   on a cupping d of profile phi, inside the elements, which the kinks
 *   would cancel. Left out, it cups the strip (d = 8.4e-3 at 32x1 on
 *   Sze's strip, as that estimate predicts) and the tip misses the ring by
 *   9.4e-4 L at any number of elements along the strip
 *   (docs/shell-element.md, "Edge coupling").
 *
 * What it adds
 *   The symmetric interior-penalty (Nitsche) terms of discontinuous
 *   Galerkin Kirchhoff-Love shells (Noels and Radovitzky, CMAME 197 (2008)
 *   2901-2929; for plates, Engel et al., CMAME 191 (2002) 3669-3750), in
 *   the measure of `bending: exact` (kappa = the rotation of the normal
 *   per reference length, so a kink of angle theta is theta times a Dirac):
 *     Pi_e = Int_edge [ <m_nn> theta + (beta/2) (Db_nn / h) theta^2 ] ds,
 *   on every edge two elements share and on every clamped edge (whose
 *   nodes have all their coordinates fixed; there the clamp is the other
 *   side and <m_nn> is the element's own). theta is the kink: the angle
 *   from the first side's cross-edge gradient A to the second's B about
 *   the edge tangent C, theta = -sigma C.(A x B)/(|A||B||C| s1 s2)
 *   (sigma = +-1: a positive theta turns the surface towards the normal,
 *   as a positive curvature; s1, s2 the reference sines of A's and B's
 *   angles to C, 1 on rectangular meshes: a fold phi gives s1 s2 sin(phi)
 *   before the division, on skewed edges too), less its reference value.
 *   On a clamped edge A is the edge nodes' cross gradient interpolated
 *   linearly (what the clamp holds). m_nn = t^3/12 n^T (D kappa) n, the
 *   bending moment across the edge of each side at the edge point (n the
 *   edge's unit in-plane normal in the reference frame: on a skewed
 *   element's edges across xi the twisting moment enters), <.> the mean
 *   of the two. Db_nn = t^3/12 E/(1-nu^2), h the smaller element height
 *   across the edge, beta = edge_penalty (default 10).
 *   The first variation of the first term supplies the kinks' work (the
 *   consistency term); its other half, <dm> theta, makes the whole a
 *   potential (a symmetric Jacobian); the penalty keeps it positive.
 *   At a smooth solution theta = 0, so neither the symmetric term nor the
 *   penalty moves it: the coupling changes only how the discrete solution
 *   approaches it.
 *
 * Numbers
 *   4 Gauss points per edge (SHELL_EDGE_LOAD_POINTS). Derivatives: the
 *   moment's gradient and Hessian from the exact measure's own kernels
 *   (ancf_shell_exact_linear_points), theta's from the triple product below;
 *   tests/test_shell_coupling.c checks both against central differences.
 *
 * Limits: the clamp is recognised from fixed coordinates only (a weld
 *   joint is not a clamp here); an edge shared by more than two elements
 *   is an error (engine/core/forces/edge_coupling.c).
 */
#include <math.h>
#include <string.h>

#include "elements/dense.h"
#include "elements/quadrature.h"
#include "elements/shell.h"

#define SC_P SHELL_EDGE_LOAD_POINTS
#define SC_BLOCKS (2 * SHELL_NSHAPE) /* 3-blocks of [e1; e2] */
#define SC_NDOF (2 * SHELL_NDOF)

typedef struct shell_coupling {
  int sides;                        /* 2: two elements; 1: a clamped edge  */
  shell_point pt[2][SC_P];          /* each side's edge points             */
  shell_frame fr[2][SC_P];
  double a[SC_P][SC_BLOCKS];        /* t1's vector A = sum a_c E_c         */
  double b[SC_P][SC_BLOCKS];        /* t2's vector B                       */
  double c[SC_P][SC_BLOCKS];        /* the edge tangent's vector C         */
  double w[SC_P];                   /* Gauss weight x reference arc length */
  double mrow[2][SC_P][3];          /* share x t^3/12 n^T D n, Voigt       */
  double penalty;                   /* beta Db_nn / h                      */
  double sigma;                     /* orientation of theta                */
  double kink_scale[SC_P];          /* 1 / (s1 s2), the reference sines    */
  double theta0[SC_P];              /* the reference kink                  */
  int nz[SC_P][SC_BLOCKS], nnz[SC_P]; /* blocks A, B or C depend on       */
} shell_coupling;

size_t ancf_shell_coupling_size(void) { return sizeof(shell_coupling); }

/* theta = -sigma C.(A x B)/(|A||B||C|) with gradient g[9] (A, B, C) and,
 * if H, Hessian H[81] (row-major). */
ANCF_INLINE double coupling_kink(const double A[3], const double B[3],
                            const double C[3], double sigma, double g[9],
                            double *H) {
  const double *v[3] = {A, B, C};
  double len2[3], gT[9], gf[9];
  for (int k = 0; k < 3; ++k) len2[k] = ancf_dot3(v[k], v[k]);
  const double f = 1.0 / sqrt(len2[0] * len2[1] * len2[2]);
  double AxB[3], BxC[3], CxA[3];
  ancf_cross3(A, B, AxB);
  ancf_cross3(B, C, BxC);
  ancf_cross3(C, A, CxA);
  const double T = ancf_dot3(C, AxB);
  for (int i = 0; i < 3; ++i) {
    gT[i] = BxC[i];
    gT[3 + i] = CxA[i];
    gT[6 + i] = AxB[i];
  }
  for (int k = 0; k < 3; ++k)
    for (int i = 0; i < 3; ++i) gf[3 * k + i] = -f * v[k][i] / len2[k];
  for (int i = 0; i < 9; ++i) g[i] = -sigma * (gT[i] * f + T * gf[i]);
  if (H) {
    for (int X = 0; X < 3; ++X)
      for (int Y = 0; Y < 3; ++Y)
        for (int i = 0; i < 3; ++i)
          for (int j = 0; j < 3; ++j) {
            /* d2T: eps_ijk times the third vector, for X != Y */
            double hT = 0.0;
            if (X != Y) {
              const int Z = 3 - X - Y;
              for (int k = 0; k < 3; ++k) {
                /* T = eps_{pqr} A_p B_q C_r: indices of X, Y, Z in (p,q,r) */
                int idx[3];
                idx[X] = i, idx[Y] = j, idx[Z] = k;
                const int p = idx[0], q = idx[1], r = idx[2];
                const double eps = (double)((p - q) * (q - r) * (r - p)) / 2.0;
                hT += eps * v[Z][k];
              }
            }
            double hf;
            if (X == Y)
              hf = f * (3.0 * v[X][i] * v[X][j] / (len2[X] * len2[X]) -
                        (i == j ? 1.0 / len2[X] : 0.0));
            else
              hf = f * v[X][i] * v[Y][j] / (len2[X] * len2[Y]);
            const int r = 3 * X + i, c = 3 * Y + j;
            H[9 * r + c] = -sigma * (hT * f + gT[r] * gf[c] + gf[r] * gT[c] +
                                     T * hf);
          }
  }
  return -sigma * T * f;
}

/* A, B, C of point p from E = [e1; e2] (3-blocks), over the blocks they
 * depend on (cp->nz, filled by coupling_sparsity). */
ANCF_INLINE void coupling_vectors(const shell_coupling *cp, int p, const double *E,
                             double A[3], double B[3], double C[3]) {
  for (int q = 0; q < 3; ++q) A[q] = B[q] = C[q] = 0.0;
  for (int u = 0; u < cp->nnz[p]; ++u) {
    const int k = cp->nz[p][u];
    const double a = cp->a[p][k], b = cp->b[p][k], c = cp->c[p][k];
    for (int q = 0; q < 3; ++q) {
      A[q] += a * E[3 * k + q];
      B[q] += b * E[3 * k + q];
      C[q] += c * E[3 * k + q];
    }
  }
}

static void coupling_sparsity(shell_coupling *cp) {
  for (int p = 0; p < SC_P; ++p) {
    cp->nnz[p] = 0;
    for (int k = 0; k < SC_BLOCKS; ++k)
      if (cp->a[p][k] != 0.0 || cp->b[p][k] != 0.0 || cp->c[p][k] != 0.0)
        cp->nz[p][cp->nnz[p]++] = k;
  }
}

/* The edge point of local edge `edge` at parameter s along it (from its
 * first node to its second), into pt, fr; its shape rows Sn (across) and
 * St (along), weight factor |r0_s| (per unit s), the Voigt row w of the
 * normal component n^T M n of a moment M across the edge (n the unit
 * in-plane normal of the edge in the reference frame e1 = g1/|g1|,
 * e2 = n0 x e1 of the measures, Voigt [M11, M22, M12] against
 * [k11, k22, 2 k12]: w = [n1^2, n2^2, 2 n1 n2] before D) and the sine of
 * the angle between the element's reference gradients. */
static int coupling_point(const shell_data *d, int edge, double s,
                          shell_point *pt, shell_frame *fr, double *Sn,
                          double *St, double *arc, double nn[3],
                          double *sin_g) {
  const int along_xi = edge % 2 == 0;
  const double xi = along_xi ? s : (edge == 1 ? 1.0 : 0.0);
  const double eta = along_xi ? (edge == 2 ? 1.0 : 0.0) : s;
  shell_shape sh;
  double jac, T[4];
  ANCF_CALL(ancf_shell_reference_at(d, xi, eta, &sh, &jac, T, pt->G0,
                                    pt->kappa0));
  memcpy(pt->sh.Sx, sh.Sx, sizeof pt->sh.Sx);
  memcpy(pt->sh.Sy, sh.Sy, sizeof pt->sh.Sy);
  memcpy(pt->sh.Sxx, sh.Sxx, sizeof pt->sh.Sxx);
  memcpy(pt->sh.Sxy, sh.Sxy, sizeof pt->sh.Sxy);
  memcpy(pt->sh.Syy, sh.Syy, sizeof pt->sh.Syy);
  memset(pt->Dm, 0, sizeof pt->Dm);
  shell_voigt_transform(T, fr->PT);
  fr->weight = 0.0; /* the weights are in the linear functional */
  double g1[3], g2[3], rt[3] = {0, 0, 0}, t[3], e1[3], e2[3];
  shell_interpolate(sh.Sx, d->ref_coords, g1);
  shell_interpolate(sh.Sy, d->ref_coords, g2);
  for (int c = 0; c < SHELL_NSHAPE; ++c) {
    Sn[c] = along_xi ? sh.Sy[c] : sh.Sx[c];
    St[c] = along_xi ? sh.Sx[c] : sh.Sy[c];
    for (int q = 0; q < 3; ++q) rt[q] += St[c] * d->ref_coords[3 * c + q];
  }
  *arc = sqrt(ancf_dot3(rt, rt));
  ancf_cross3(g1, g2, t);
  const double l1 = sqrt(ancf_dot3(g1, g1)), area = sqrt(ancf_dot3(t, t));
  *sin_g = area / (l1 * sqrt(ancf_dot3(g2, g2)));
  if (!(*sin_g > 1e-6 && *arc > 0.0))
    return ANCF_ERR_INPUT; /* degenerate reference */
  for (int q = 0; q < 3; ++q) e1[q] = g1[q] / l1, t[q] /= area;
  ancf_cross3(t, e1, e2);
  const double n1 = ancf_dot3(rt, e2) / *arc, n2 = -ancf_dot3(rt, e1) / *arc;
  nn[0] = n1 * n1;
  nn[1] = n2 * n2;
  nn[2] = 2.0 * n1 * n2;
  return ANCF_OK;
}

/* The coupling's orientation and reference kink from the reference
 * state: B's sign, sigma, the kink scale and theta0 (coupling init). */
static int coupling_orient(shell_coupling *cp, const shell_data *d1,
                           const shell_data *d2, ancf_error *err) {
  /* orientation from the reference: B must point across the edge as A
   * does (their components normal to the edge, which on a skewed edge
   * decide it, not A . B), and a positive theta turn t towards the
   * normal n0 (of side 2) */
  coupling_sparsity(cp);
  double E0[SC_NDOF];
  memset(E0, 0, sizeof E0);
  if (d1) memcpy(E0, d1->ref_coords, sizeof d1->ref_coords);
  memcpy(E0 + SHELL_NDOF, d2->ref_coords, sizeof d2->ref_coords);
  double A[3], B[3], C[3], n0[3], AxC[3];
  coupling_vectors(cp, 0, E0, A, B, C);
  double BxC[3];
  ancf_cross3(A, C, AxC);
  ancf_cross3(B, C, BxC);
  if (ancf_dot3(AxC, BxC) < 0.0)
    for (int p = 0; p < SC_P; ++p)
      for (int k = 0; k < SC_BLOCKS; ++k) cp->b[p][k] = -cp->b[p][k];
  {
    double g1[3], g2[3];
    shell_interpolate(cp->pt[1][0].sh.Sx, d2->ref_coords, g1);
    shell_interpolate(cp->pt[1][0].sh.Sy, d2->ref_coords, g2);
    ancf_cross3(g1, g2, n0);
  }
  cp->sigma = ancf_dot3(n0, AxC) >= 0.0 ? 1.0 : -1.0;
  for (int p = 0; p < SC_P; ++p) {
    /* C.(A x B)/(|A||B||C|) is s1 s2 sin(phi) for a fold phi about the
     * edge, s the sines of A's and B's angles to the edge: 1 / (s1 s2) of
     * the reference makes theta the fold angle on skewed edges too */
    double g[9], AxC0[3], BxC0[3];
    coupling_vectors(cp, p, E0, A, B, C);
    ancf_cross3(A, C, AxC0);
    ancf_cross3(B, C, BxC0);
    const double lc = ancf_dot3(C, C);
    const double s1 = sqrt(ancf_dot3(AxC0, AxC0) / (ancf_dot3(A, A) * lc));
    const double s2 = sqrt(ancf_dot3(BxC0, BxC0) / (ancf_dot3(B, B) * lc));
    if (!(s1 > 1e-6 && s2 > 1e-6))
      return ancf_fail(err, ANCF_ERR_INPUT,
                       "the edge coupling of bending: exact: a cross-edge "
                       "gradient runs along the edge (a degenerate "
                       "element): mend the mesh, or edge_coupling: none");
    cp->kink_scale[p] = 1.0 / (s1 * s2);
    cp->theta0[p] =
        coupling_kink(A, B, C, cp->sigma * cp->kink_scale[p], g, NULL);
  }
  return ANCF_OK;
}

int ancf_shell_coupling_init(void *out, const void *data1, int edge1,
                             const void *data2, int edge2, int reversed,
                             ancf_error *err) {
  shell_coupling *cp = out;
  const shell_data *d1 = data1, *d2 = data2;
  memset(cp, 0, sizeof *cp);
  if (!d2 || edge2 < 0 || edge2 > 3 || (d1 && (edge1 < 0 || edge1 > 3)))
    return ancf_fail(err, ANCF_ERR_INTERNAL, "shell coupling: bad edges");
  cp->sides = d1 ? 2 : 1;
  double xg[SC_P], wg[SC_P];
  ancf_gauss_legendre(SC_P, xg, wg);
  /* each side's moment row at each point: m_nn = share t^3/12 n^T (D
   * kappa) n (coupling_point's w times the plane-stress D of [k11, k22,
   * 2 k12]); h the smaller height across the edge */
  const shell_data *ds[2] = {d1, d2};
  const int edges[2] = {edge1, edge2};
  double h = INFINITY, Dbn = 0.0;
  for (int p = 0; p < SC_P; ++p) {
    double Sn[2][SHELL_NSHAPE], St[2][SHELL_NSHAPE], arc[2];
    for (int k = 2 - cp->sides; k < 2; ++k) {
      const shell_data *d = ds[k];
      const double s = k == 1 && reversed ? 1.0 - xg[p] : xg[p];
      double w[3], sin_g;
      if (coupling_point(d, edges[k], s, &cp->pt[k][p], &cp->fr[k][p],
                         Sn[k], St[k], &arc[k], w, &sin_g) != ANCF_OK)
        return ancf_fail(err, ANCF_ERR_INPUT,
                         "the edge coupling of bending: exact: a degenerate "
                         "element edge (its reference gradients are "
                         "parallel): mend the mesh, or edge_coupling: none");
      const double share = cp->sides == 2 ? 0.5 : 1.0;
      const double db = d->thickness * d->thickness * d->thickness / 12.0 *
                        d->plane_modulus;
      cp->mrow[k][p][0] = share * db * (w[0] + d->nu * w[1]);
      cp->mrow[k][p][1] = share * db * (d->nu * w[0] + w[1]);
      cp->mrow[k][p][2] = share * db * 0.5 * (1.0 - d->nu) * w[2];
      if (p == 0) {
        h = fmin(h, (edges[k] % 2 == 1 ? d->a : d->b) * sin_g);
        Dbn = fmax(Dbn, db);
      }
    }
    const int o2 = SHELL_NSHAPE; /* side 2's blocks follow side 1's */
    for (int c = 0; c < SHELL_NSHAPE; ++c) {
      cp->b[p][o2 + c] = Sn[1][c];
      if (cp->sides == 2) {
        cp->a[p][c] = Sn[0][c];
        cp->c[p][c] = St[0][c];
      } else {
        cp->c[p][o2 + c] = St[1][c];
      }
    }
    if (cp->sides == 1) {
      /* the clamp's direction: the edge nodes' cross gradients, linear */
      const int go = edge2 % 2 == 0 ? 2 : 1;
      const int *ends = ancf_surface_edge_nodes[edge2];
      cp->a[p][o2 + 3 * ends[0] + go] = 1.0 - xg[p];
      cp->a[p][o2 + 3 * ends[1] + go] = xg[p];
    }
    cp->w[p] = wg[p] * arc[1];
  }
  cp->penalty = d2->edge_penalty * Dbn / h;
  return coupling_orient(cp, d1, d2, err);
}

/* (<m> + pen theta) d2theta of point p into K: block (kb, lb) =
 * sum_XY ca_X cb_Y H_XY over the blocks A, B or C depend on (the upper
 * block half, then mirrored: K is symmetric so far). */
ANCF_INLINE void coupling_kink_hessian(const shell_coupling *cp, int p,
                                  double scale, const double Hk[81],
                                  double *K) {
  const int *nz = cp->nz[p], nnz = cp->nnz[p];
  for (int u = 0; u < nnz; ++u) {
    const int kb = nz[u];
    const double ca[3] = {cp->a[p][kb], cp->b[p][kb], cp->c[p][kb]};
    double Mk[3][9]; /* scale sum_X ca_X H[(X, i), (Y, j)] */
    for (int i = 0; i < 3; ++i)
      for (int c = 0; c < 9; ++c)
        Mk[i][c] = scale * (ca[0] * Hk[9 * i + c] + ca[1] * Hk[9 * (3 + i) + c] +
                            ca[2] * Hk[9 * (6 + i) + c]);
    for (int v = u; v < nnz; ++v) {
      const int lb = nz[v];
      const double cb[3] = {cp->a[p][lb], cp->b[p][lb], cp->c[p][lb]};
      for (int j = 0; j < 3; ++j) {
        double *col = K + (size_t)SC_NDOF * (3 * lb + j) + 3 * kb;
        for (int i = 0; i < 3; ++i)
          col[i] += cb[0] * Mk[i][j] + cb[1] * Mk[i][3 + j] +
                    cb[2] * Mk[i][6 + j];
      }
    }
  }
  for (int u = 0; u < nnz; ++u)
    for (int v = u + 1; v < nnz; ++v)
      for (int j = 0; j < 3; ++j)
        for (int i = 0; i < 3; ++i)
          K[(3 * nz[v] + j) + (size_t)SC_NDOF * (3 * nz[u] + i)] =
              K[(3 * nz[u] + i) + (size_t)SC_NDOF * (3 * nz[v] + j)];
}

ANCF_KERNEL_CLONES
int ancf_shell_coupling_eval(const void *data, const double *e1,
                             const double *e2, double *U, double *f,
                             double *K) {
  const shell_coupling *cp = data;
  double E[SC_NDOF];
  memset(E, 0, sizeof E);
  if (cp->sides == 2) memcpy(E, e1, SHELL_NDOF * sizeof *E);
  memcpy(E + SHELL_NDOF, e2, SHELL_NDOF * sizeof *E);
  memset(f, 0, SC_NDOF * sizeof *f);
  if (K) memset(K, 0, (size_t)SC_NDOF * SC_NDOF * sizeof *K);
  /* the kinks: theta, its gradient and (with K) Hessian at every point */
  double th[SC_P], dth[SC_P][SC_NDOF], Hk[SC_P][81], wth[SC_P];
  for (int p = 0; p < SC_P; ++p) {
    double A[3], B[3], C[3], g[9];
    coupling_vectors(cp, p, E, A, B, C);
    if (!(ancf_dot3(A, A) > 0.0 && ancf_dot3(B, B) > 0.0 &&
          ancf_dot3(C, C) > 0.0))
      return ANCF_ERR_SOLVE;
    th[p] = coupling_kink(A, B, C, cp->sigma * cp->kink_scale[p], g,
                          K ? Hk[p] : NULL) -
            cp->theta0[p];
    wth[p] = cp->w[p] * th[p];
    memset(dth[p], 0, sizeof dth[p]);
    for (int u = 0; u < cp->nnz[p]; ++u) {
      const int k = cp->nz[p][u];
      for (int q = 0; q < 3; ++q)
        dth[p][3 * k + q] = cp->a[p][k] * g[q] + cp->b[p][k] * g[3 + q] +
                            cp->c[p][k] * g[6 + q];
    }
  }
  /* the moments m_s(p) of each side and the gradient of sum_p w theta m_s;
   * with K also each point's gradient dm_s(p) and that sum's Hessian */
  double m[2][SC_P] = {{0.0}}, dm[2][SC_P][SHELL_NDOF];
  for (int s = 2 - cp->sides; s < 2; ++s) {
    double g[SHELL_NDOF], Hs[SHELL_NDOF * SHELL_NDOF];
    ANCF_CALL(ancf_shell_exact_linear_points(
        cp->pt[s], cp->fr[s], (const double(*)[3])cp->mrow[s], wth, SC_P,
        E + s * SHELL_NDOF,
        m[s], K ? dm[s] : NULL, g, K ? Hs : NULL));
    for (int i = 0; i < SHELL_NDOF; ++i) f[s * SHELL_NDOF + i] += g[i];
    if (K)
      for (int j = 0; j < SHELL_NDOF; ++j)
        for (int i = 0; i < SHELL_NDOF; ++i)
          K[(s * SHELL_NDOF + i) + (size_t)SC_NDOF * (s * SHELL_NDOF + j)] +=
              Hs[i + SHELL_NDOF * j];
  }
  double energy = 0.0;
  for (int p = 0; p < SC_P; ++p) {
    const double w = cp->w[p], mean = m[0][p] + m[1][p];
    const double coef = mean + cp->penalty * th[p];
    energy += w * (mean * th[p] + 0.5 * cp->penalty * th[p] * th[p]);
    for (int i = 0; i < SC_NDOF; ++i) f[i] += w * coef * dth[p][i];
    if (!K) continue;
    coupling_kink_hessian(cp, p, w * coef, Hk[p], K);
    /* pen dtheta dtheta^T + dm dtheta^T + dtheta dm^T in one pass */
    double dmv[SC_NDOF] = {0.0};
    for (int s = 2 - cp->sides; s < 2; ++s)
      memcpy(dmv + s * SHELL_NDOF, dm[s][p], sizeof dm[s][p]);
    const double *u = dth[p];
    for (int j = 0; j < SC_NDOF; ++j) {
      const double uj = w * u[j], vj = w * (cp->penalty * u[j] + dmv[j]);
      double *col = K + (size_t)SC_NDOF * j;
      for (int i = 0; i < SC_NDOF; ++i) col[i] += u[i] * vj + dmv[i] * uj;
    }
  }
  *U = energy;
  if (!isfinite(energy) || !ancf_all_finite(f, SC_NDOF) ||
      (K && !ancf_all_finite(K, SC_NDOF * SC_NDOF)))
    return ANCF_ERR_SOLVE;
  return ANCF_OK;
}
