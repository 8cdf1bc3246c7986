/* beam_pair.c - the contact of two beam elements (contact.h, "beam
 * against beam"): the gap at a stationary point of the distance between
 * their axes, its gradient and Hessian in the two elements' coordinates,
 * and the normal law on it.
 *
 * Each element's axis is r(xi) = sum_b S_b(xi) e_b; S is cubic in xi for
 * the ANCF beam (Hermite), so S(xi) = sum_s l_s(xi) S(xi_s) through the
 * four parameters xi_s = 0, 1/3, 2/3, 1 (l_s the cubic Lagrange basis):
 * the element's material_point op at four points gives S, S' and S''
 * everywhere, exactly.
 *
 * Two treatments (Meier, Popp & Wall, A unified approach for beam-to-beam
 * contact, CMAME 315, 2017, who blend them by the angle):
 *   point contact (crossing beams): the closest points (xi_A, xi_B) of the
 *     two axes, m = 2 parameters; a penalty force per unit depth;
 *   line contact (near-parallel beams, where the closest points are not
 *     unique): each Gauss point xi_A of A against its closest point xi_B
 *     on B, m = 1; a penalty force per unit length of A, integrated.
 * Both are phi(x) = |d(x, xi*(x))| - (R_A + R_B), d = r_A(xi_A) - r_B(xi_B),
 * at a stationary xi* (phi_xi = 0), so with D = [S_A, -S_B] (3 x N):
 *   g_x = D^T n,                 n = d / |d|,  P = I - n n^T,
 *   H = D^T P D / |d| - Phi_xxi Phi_xixi^-1 Phi_xix,
 *   Phi_xxi[:, k] = (dD/dxi_k)^T n + D^T P (dd/dxi_k) / |d|,
 *   Phi_xixi[k, l] = (dd/dxi_k)^T P (dd/dxi_l) / |d| + n . d2d/dxi_k dxi_l
 * (the Hessian of a function defined through a minimisation: the implicit
 * function theorem on phi_xi = 0). A stationary point outside [0, 1) of
 * an element belongs to its neighbour (each point of a body's axis is
 * owned by one element).
 */
#include <math.h>
#include <string.h>

#include "engine/core/contact/beam_contact.h"

/* Cubic Lagrange basis on 0, 1/3, 2/3, 1 and its first two derivatives. */
static void lagrange4(double xi, double l[4], double dl[4], double d2l[4]) {
  const double z = 3.0 * xi; /* nodes 0, 1, 2, 3 in z */
  for (int s = 0; s < 4; s++) {
    double den = 1.0;
    int o[3], k = 0;
    for (int a = 0; a < 4; a++)
      if (a != s) {
        den *= (double)(s - a);
        o[k++] = a;
      }
    double u0 = z - o[0], u1 = z - o[1], u2 = z - o[2];
    l[s] = u0 * u1 * u2 / den;
    dl[s] = 3.0 * (u1 * u2 + u0 * u2 + u0 * u1) / den;
    d2l[s] = 9.0 * 2.0 * (u0 + u1 + u2) / den;
  }
}

void ancf_beam_curve_eval(const ancf_beam_curve *c, double xi, double *S,
                          double *dS, double *d2S, double r[3], double dr[3],
                          double d2r[3]) {
  double l[4], dl[4], d2l[4];
  lagrange4(xi, l, dl, d2l);
  for (int b = 0; b < c->nb; b++) {
    S[b] = dS[b] = d2S[b] = 0.0;
    for (int s = 0; s < 4; s++) {
      S[b] += l[s] * c->S4[s * c->nb + b];
      dS[b] += dl[s] * c->S4[s * c->nb + b];
      d2S[b] += d2l[s] * c->S4[s * c->nb + b];
    }
  }
  for (int k = 0; k < 3; k++) {
    r[k] = dr[k] = d2r[k] = 0.0;
    for (int b = 0; b < c->nb; b++) {
      r[k] += S[b] * c->e[3 * b + k];
      dr[k] += dS[b] * c->e[3 * b + k];
      d2r[k] += d2S[b] * c->e[3 * b + k];
    }
  }
}

static double dot3(const double *a, const double *b) {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

/* The points of A and B at xi and their derivatives. */
typedef struct pair_geom {
  double SA[ANCF_BEAM_MAX_BLOCKS], dSA[ANCF_BEAM_MAX_BLOCKS],
      d2SA[ANCF_BEAM_MAX_BLOCKS];
  double SB[ANCF_BEAM_MAX_BLOCKS], dSB[ANCF_BEAM_MAX_BLOCKS],
      d2SB[ANCF_BEAM_MAX_BLOCKS];
  double rA[3], drA[3], d2rA[3], rB[3], drB[3], d2rB[3], d[3];
} pair_geom;

static void pair_eval(const ancf_beam_curve *A, const ancf_beam_curve *B,
                      double xa, double xb, pair_geom *G) {
  ancf_beam_curve_eval(A, xa, G->SA, G->dSA, G->d2SA, G->rA, G->drA, G->d2rA);
  ancf_beam_curve_eval(B, xb, G->SB, G->dSB, G->d2SB, G->rB, G->drB, G->d2rB);
  for (int k = 0; k < 3; k++)
    G->d[k] = G->rA[k] - G->rB[k];
}

int ancf_beam_pair_project(const ancf_beam_curve *A, const ancf_beam_curve *B,
                           int point, double *xa, double *xb) {
  pair_geom G;
  for (int it = 0; it < 30; it++) {
    pair_eval(A, B, *xa, *xb, &G);
    /* gradient and Hessian of |d|^2 / 2 in (xi_B) or (xi_A, xi_B) */
    double gB = -dot3(G.d, G.drB);
    double hBB = dot3(G.drB, G.drB) - dot3(G.d, G.d2rB);
    double dxa = 0.0, dxb;
    if (point) {
      double gA = dot3(G.d, G.drA);
      double hAA = dot3(G.drA, G.drA) + dot3(G.d, G.d2rA);
      double hAB = -dot3(G.drA, G.drB);
      double det = hAA * hBB - hAB * hAB;
      if (!(det > 1e-14 * (hAA * hBB + 1e-300)) || !(hAA > 0.0))
        return -1; /* near-parallel: no unique closest points */
      dxa = -(hBB * gA - hAB * gB) / det;
      dxb = -(hAA * gB - hAB * gA) / det;
    } else {
      if (!(hBB > 0.0))
        return -1;
      dxb = -gB / hBB;
    }
    /* limit the step so the iteration stays near the element */
    double big = fmax(fabs(dxa), fabs(dxb));
    if (big > 0.5) {
      dxa *= 0.5 / big;
      dxb *= 0.5 / big;
    }
    *xa += dxa;
    *xb += dxb;
    if (*xa < -1.0 || *xa > 2.0 || *xb < -1.0 || *xb > 2.0)
      return -1;
    if (fabs(dxa) < 1e-14 && fabs(dxb) < 1e-14)
      break;
    if (it == 29)
      return -1;
  }
  /* one owner per point: [0, 1) */
  if (*xb < 0.0 || *xb >= 1.0 || (point && (*xa < 0.0 || *xa >= 1.0)))
    return 1;
  return 0;
}

/* g, g_x [N] and H [N x N] (column-major) at the stationary point; m = 1
 * (line: xi_A fixed) or 2 (point), or m = 0: both points fixed (a point
 * against the end of a body's axis, where the closest point is the end
 * itself, not a stationary point). N = 3 (nbA + nbB). */
static int pair_gap(const ancf_beam_curve *A, const ancf_beam_curve *B, int m,
                    double xa, double xb, double radius_sum, double *g,
                    double *gx, double *H) {
  pair_geom G;
  pair_eval(A, B, xa, xb, &G);
  const int na = A->nb, nb = B->nb, N = 3 * (na + nb);
  double dist = sqrt(dot3(G.d, G.d));
  if (!(dist > 0.0))
    return -1;
  double n[3] = {G.d[0] / dist, G.d[1] / dist, G.d[2] / dist};
  *g = dist - radius_sum;
  /* D^T v for a 3-vector v: blocks S_A v, -S_B v */
  for (int b = 0; b < na; b++)
    for (int k = 0; k < 3; k++)
      gx[3 * b + k] = G.SA[b] * n[k];
  for (int b = 0; b < nb; b++)
    for (int k = 0; k < 3; k++)
      gx[3 * (na + b) + k] = -G.SB[b] * n[k];
  /* H = D^T P D / dist */
  memset(H, 0, (size_t)N * (size_t)N * sizeof *H);
  double W[2 * ANCF_BEAM_MAX_BLOCKS];
  for (int b = 0; b < na; b++)
    W[b] = G.SA[b];
  for (int b = 0; b < nb; b++)
    W[na + b] = -G.SB[b];
  for (int bj = 0; bj < na + nb; bj++)
    for (int bi = 0; bi < na + nb; bi++)
      for (int kj = 0; kj < 3; kj++)
        for (int ki = 0; ki < 3; ki++)
          H[(3 * bi + ki) + N * (3 * bj + kj)] =
              W[bi] * W[bj] * ((ki == kj) - n[ki] * n[kj]) / dist;
  /* the xi terms: dd/dxi_A = r_A', dd/dxi_B = -r_B' */
  double dd[2][3], X[2][6 * ANCF_BEAM_MAX_BLOCKS], M[4];
  int np = 0;
  if (m == 0)
    return 0;
  if (m == 2) {
    memcpy(dd[np], G.drA, sizeof G.drA);
    np++;
  }
  for (int k = 0; k < 3; k++)
    dd[np][k] = -G.drB[k];
  np++;
  for (int p = 0; p < np; p++) {
    int isA = m == 2 && p == 0;
    double Pdd[3], nd = dot3(n, dd[p]);
    for (int k = 0; k < 3; k++)
      Pdd[k] = (dd[p][k] - nd * n[k]) / dist;
    /* Phi_xxi[:, p] = (dD/dxi_p)^T n + D^T P dd_p / dist */
    for (int b = 0; b < na; b++)
      for (int k = 0; k < 3; k++)
        X[p][3 * b + k] = (isA ? G.dSA[b] * n[k] : 0.0) + G.SA[b] * Pdd[k];
    for (int b = 0; b < nb; b++)
      for (int k = 0; k < 3; k++)
        X[p][3 * (na + b) + k] =
            (isA ? 0.0 : -G.dSB[b] * n[k]) - G.SB[b] * Pdd[k];
  }
  for (int p = 0; p < np; p++)
    for (int q2 = 0; q2 < np; q2++) {
      double nd_p = dot3(n, dd[p]), nd_q = dot3(n, dd[q2]);
      double v = (dot3(dd[p], dd[q2]) - nd_p * nd_q) / dist;
      int pA = m == 2 && p == 0, qA = m == 2 && q2 == 0;
      if (pA && qA)
        v += dot3(n, G.d2rA);
      else if (!pA && !qA)
        v -= dot3(n, G.d2rB);
      M[p + 2 * q2] = v;
    }
  double Minv[4];
  if (np == 1) {
    if (!(M[0] > 0.0))
      return -1;
    Minv[0] = 1.0 / M[0];
  } else {
    double det = M[0] * M[3] - M[2] * M[1];
    if (!(fabs(det) > 0.0))
      return -1;
    Minv[0] = M[3] / det, Minv[3] = M[0] / det;
    Minv[1] = -M[1] / det, Minv[2] = -M[2] / det;
  }
  for (int j = 0; j < N; j++)
    for (int i = 0; i < N; i++) {
      double s = 0.0;
      for (int p = 0; p < np; p++)
        for (int q2 = 0; q2 < np; q2++)
          s += X[p][i] * Minv[p + 2 * q2] * X[q2][j];
      H[i + N * j] -= s;
    }
  return 0;
}

int ancf_beam_pair_force(const ancf_beam_curve *A, const ancf_beam_curve *B,
                         int mode, double xa, double xb, double radius_sum,
                         const ancf_contact_law *law, double weight,
                         const double *v, int statics,
                         ancf_beam_pair_out *out) {
  const int N = 3 * (A->nb + B->nb);
  double gx[6 * ANCF_BEAM_MAX_BLOCKS];
  double *H = out->H;
  if (pair_gap(A, B, mode, xa, xb, radius_sum, &out->g, gx, H) != 0)
    return -1;
  if (out->g >= 0.0)
    return 1;
  double pdot = 0.0, Hv[6 * ANCF_BEAM_MAX_BLOCKS];
  for (int i = 0; i < N; i++)
    pdot -= gx[i] * v[i];
  ancf_contact_normal N_law;
  ancf_contact_normal_force(law, -out->g, statics ? 0.0 : pdot, statics,
                            &N_law);
  out->normal = weight * N_law.force;
  out->energy = weight * N_law.energy;
  if (N_law.force <= 0.0)
    return 1;
  for (int i = 0; i < N; i++) {
    out->Q[i] = weight * N_law.force * gx[i];
    double s = 0.0;
    for (int j = 0; j < N; j++)
      s += H[i + N * j] * v[j];
    Hv[i] = s;
  }
  /* K = w [-f_p g_x g_x^T + f H - f_pd g_x (H v)^T],
   * C = w [-f_pd g_x g_x^T]   (p = -g, p' = -g_x . v) */
  for (int j = 0; j < N; j++)
    for (int i = 0; i < N; i++) {
      double k = -N_law.dp * gx[i] * gx[j] + N_law.force * H[i + N * j];
      if (!statics)
        k -= N_law.dpdot * gx[i] * Hv[j];
      out->K[i + N * j] = weight * k;
      out->C[i + N * j] = statics ? 0.0 : -weight * N_law.dpdot * gx[i] * gx[j];
    }
  return 0;
}
