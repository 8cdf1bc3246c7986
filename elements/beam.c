/* beam.c - the spatial curved slender-beam element of gradient-deficient ANCF.
 *
 * What it computes
 *   Strain energy, elastic force f = dU/de, its Jacobian K = df/de, the
 *   consistent mass matrix and the gravity force of the two-node, 12-dof beam
 *   of Liu, Tian, Hu, "New spatial curved beam and cylindrical shell elements
 *   of gradient-deficient ANCF", Nonlinear Dyn 70 (2012) 1903-1918, Sect. 2
 *   and 4.1, as corrected in docs/seed-paper-notes.md (beam part):
 *     e = [r_i, r_i,x, r_j, r_j,x]                                  Eq. (1)
 *     r(xi) = S(xi) e, S1 = 1 - 3xi^2 + 2xi^3, S2 = l (xi - 2xi^2 + xi^3),
 *     S3 = 3xi^2 - 2xi^3, S4 = l (-xi^2 + xi^3), xi in [0,1]       Eq. (2)
 *     eps = 1/2 (r_xi.r_xi / |r0_xi|^2 - 1)                          Eq. (6)
 *     kbar = |r_xi x r_xixi| / |r_xi|, kbar0 alike on the reference  Eq. (17)
 *     U = 1/2 Int [EA eps^2 + EI |r0_xi|^-4 (kbar - kbar0)^2] dl,
 *     dl = |r0_xi| dxi (reference arc length)                Eqs. (8), (18), (19)
 *   integrated by Gauss-Legendre quadrature in xi. This is `bending: paper`
 *   (bending_exact = 0, the default). `bending: exact` (bending_exact = 1)
 *   replaces the measures by those of Reissner's geometrically exact
 *   extensible rod (Reissner, ZAMP 23 (1972) 795-804; no shear, no torsion),
 *   ' = d/dS, S the reference arc length (dS = |r0_xi| dxi):
 *     eps = |r'| - 1,  kappa = |r' x r''| / |r'|^2,  kappa0 alike at e0,
 *     U = Int [EA/2 eps^2 + EI/2 (kappa - kappa0)^2] dS
 *   (same quadrature; derivation, force and Jacobian: elements/beam_exact.c).
 *
 * Strain measures for output (beam_strains, at any xi in [0, 1])
 *   axial_strain = eps = 1/2 (r_xi.r_xi / |r0_xi|^2 - 1), Eq. (6): the
 *     Green strain of the centre line (stretch lambda: (lambda^2 - 1)/2).
 *   curvature = (kbar - kbar0) / |r0_xi|^2, Eqs. (17), (19): the change of
 *     the curvature measure per reference arc length X, kbar/|r0_xi|^2 =
 *     |r_X x r_XX| / |r_X| (the geometric curvature times |r_X|^2, i.e. the
 *     geometric curvature for an inextensible state); on a curved reference
 *     point the regularised kbar_d - kbar0_d below. A difference of
 *     magnitudes (signed: < 0 where the beam is less curved than its
 *     reference), not of curvature vectors (see Known limits).
 *   density = EA/2 eps^2 + EI/2 curvature^2, the integrand of Eq. (19) per
 *     unit reference length, so that Int density dl = energy() with the
 *     stiffness rule.
 *   With bending: exact the names stay and the meaning follows the option:
 *     axial_strain = |r'| - 1 (the stretch minus one), curvature = kappa -
 *     kappa0 (signed, regularised where curved, as above), density = EA/2
 *     eps^2 + EI/2 (kappa - kappa0)^2. The reference quantities at xi (|r0_xi|, kbar0, the
 *     straight/curved choice) are recomputed from the reference nodal
 *     coordinates, which the data keep for this (+112 bytes per element).
 *
 * How the force and Jacobian are formed (same content as Eqs. (51)-(55))
 *   With a = r_xi, b = r_xixi, R = a.a, N = a.b (Eq. (54)'s R and N) and the
 *   part of b normal to the tangent q = b - (N/R) a, Eq. (53) reads
 *   kbar^2 = b.b - N^2/R = q.q; it is evaluated as q.q (no cancellation).
 *   Per node block c (Theta_c = dS_c/dxi, Lambda_c = d^2S_c/dxi^2 and
 *   mu_c = Lambda_c - (N/R) Theta_c):
 *     g_c = d(kbar^2)/de_c = 2 mu_c q            (= (Psi_1 e)_c of Eq. (54))
 *     H_cd = d^2(kbar^2)/de_c de_d
 *          = 2 mu_c mu_d I - (2/R) w_c w_d^T,  w_c = mu_c a + Theta_c q
 *   which is Psi_1 - (2/R^3)(Psi_2 e)(Psi_2 e)^T of Eq. (55) written in the
 *   3-vectors a and q. With the bending energy density phi(kbar^2) at a point,
 *   K = phi' H + phi'' g g^T (Eqs. (49), (52)); the axial part is
 *   Theta_c Theta_d [alpha I + beta a a^T]. So each 3x3 block of the 12x12 is a
 *   multiple of I3 plus three rank-one terms, and the Jacobian is assembled as
 *   (4x4 scalars) (x) I3 plus the rank-one terms of all quadrature points in
 *   one 12 x 12 product of vector tiles (elements/dense.h), mirrored at the
 *   end (beam_elastic_jacobian).
 *
 * Choices (documented because the paper leaves them open)
 *   - Element length l. S2 and S4 need l, and l = Int_0^1 |S_xi(l) e0| dxi
 *     depends on them. l is the fixed point of that map, iterated from the
 *     chord |r_j - r_i| to 1e-14 relative with a 20-point Gauss rule. The mesh
 *     generator passes unit tangents as nodal gradients; then a straight
 *     element gets its exact length after one step, and a circular arc
 *     converges linearly with a small rate (36 deg: rate 0.026, 9 steps,
 *     l 2.2e-4 below R*angle; 90 deg: rate 0.14, 17 steps). Failure to
 *     converge in 100 steps is reported as bad input.
 *     The strain (6) is measured against |r0_xi| itself, so the reference has
 *     zero strain even if the nodal gradients are not unit vectors.
 *   - Straight reference: where kbar0 <= 1e-8 |r0_xi| (turning angle per
 *     element below 1e-8 rad) the point is treated as straight, kbar0 = 0,
 *     and the bending energy is EI/2 Int |r0_xi|^-4 kbar^2 dl: smooth in e,
 *     no division by kbar; an exactly straight current state is regular.
 *   - Curved reference: (kbar - kbar0)^2 = (|q| - kbar0)^2 has a genuine
 *     cone-shaped kink at q = 0 (a curved beam bent exactly straight). It is
 *     regularised: kbar -> kbar_d = sqrt(kbar^2 + delta^2) and
 *     kbar0 -> sqrt(kbar0^2 + delta^2), delta = 1e-6 kbar0 at that point;
 *     energy, force and Jacobian are all those of the regularised energy
 *     (force = exact gradient everywhere, values finite when bent straight,
 *     reference state still exactly stress free). The relative change of the
 *     bending energy density is about delta^2/(kbar kbar0) = 1e-12 kbar0/kbar:
 *     < 1e-9 while kbar > 1e-3 kbar0, and 2e-6 at kbar = 0. At the kink the
 *     Jacobian has a negative transverse stiffness about kbar0/delta = 1e6
 *     times the bending stiffness of a straight beam: the straightened state
 *     is an energy maximum in the transverse direction (cone tip).
 *   - Mass (rho A Int S^T S dl) and gravity (rho A Int S^T g dl) are constant;
 *     they are integrated once in init_reference with the 20-point rule used
 *     for l, so u^T M u = rho A l for a unit rigid translation u.
 *   - Gauss points of the stiffness kernels: default 5 (gauss_points = 0),
 *     chosen by the convergence study in tests/test_beam_element.c: for a
 *     straight reference 5 points integrate the axial energy (a polynomial of
 *     degree 8 in xi), its force and its Jacobian exactly; at a random
 *     large-deformation state the energy is within 3e-5 and the force within
 *     5e-5 of a 20-point reference for both references (4 points: 6e-4 and
 *     1.5e-3; 6 points gain little: 7e-6 / 2e-5 for the curved one).
 *     Override with gauss_points in 1..20.
 *   - bending: exact reuses the paper's bending density phi with kbar^2
 *     replaced by kx = kbar^2 R0 / R ((R0 kappa)^2): the same straight/curved
 *     split and regularisation, so the curved-reference kink and its
 *     treatment are the same. Its kernels are separate functions
 *     (elements/beam_exact.c) selected at the top of the paper kernels,
 *     leaving the paper path's code (and its results, bit for bit)
 *     unchanged. eps is formed as (R - R0)/(R0 (s+1)), exactly 0 at the
 *     reference.
 *   - The reference is rejected if |r0_xi| <= 1e-10 l at a Gauss point or at
 *     65 sample points, or if r0_xi reverses between samples (a folded
 *     element whose tangent passes through zero between the Gauss points).
 *
 * Known limits
 *   - The bending energy depends only on the magnitude of the curvature, not
 *     on its direction: a curved beam bent to the same |kappa| the other way,
 *     or out of its plane, has no bending energy.
 *   - No torsion: a twist about the tangent does no work and has no energy
 *     (the nodal coordinates carry no cross-section orientation).
 *   - Euler-Bernoulli slender beam: no shear, isotropic bending stiffness EI,
 *     bending strain linear in y (Eq. (16)); Poisson's ratio is not used.
 *   - bending: paper is Eq. (19): its measures are the exact rod's times the
 *     stretch s = |r'| (Green strain eps (1 + eps/2), kbar/R0 = s kappa), so
 *     where the axial strain is not small against the accuracy wanted it
 *     differs from the extensible elastica by O(eps) (2e-3 of the tip
 *     position at EA L^2/EI = 1e3, tests/check_extensible_elastica.py);
 *     bending: exact converges to it. Both share the magnitude-only
 *     curvature limit above (the exact rod's kappa - kappa0 is a difference
 *     of magnitudes too; in the plane of a planar problem it is dtheta/dS
 *     only while the curvature keeps its sign relative to the reference).
 *   - The reference data hold room for 20 Gauss points: data_size is
 *     ~2.8 kB per element whatever gauss_points is (of which 112 bytes, e0,
 *     EA and EI, serve the strain measures at arbitrary xi).
 *   - The energy is not defined where r_xi = 0 at a quadrature point: energy,
 *     force and Jacobian return non-zero there, and on non-finite output.
 *
 * Files
 *   beam.c: the paper kernels, mass, gravity, positions, strain measures,
 *   the reference data (init_reference) and the ops table ancf_beam_element;
 *   beam_exact.c: the `bending: exact` kernels; beam_internal.h: what the
 *   two share (sizes, reference data, point state, interpolation, Eq. (53)).
 */
#include "elements/beam_internal.h"

#include <math.h>
#include <string.h>

#include "elements/quadrature.h"

/* Eq. (2) (errata): S_c(xi), dS_c/dxi, d^2S_c/dxi^2 for element length l. */
static void beam_shape(double xi, double l, double S[4], double dS[4],
                       double d2S[4]) {
  double xi2 = xi * xi, xi3 = xi2 * xi;
  S[0] = 1.0 - 3.0 * xi2 + 2.0 * xi3;
  S[1] = l * (xi - 2.0 * xi2 + xi3);
  S[2] = 3.0 * xi2 - 2.0 * xi3;
  S[3] = l * (-xi2 + xi3);
  dS[0] = -6.0 * xi + 6.0 * xi2;
  dS[1] = l * (1.0 - 4.0 * xi + 3.0 * xi2);
  dS[2] = 6.0 * xi - 6.0 * xi2;
  dS[3] = l * (-2.0 * xi + 3.0 * xi2);
  d2S[0] = -6.0 + 12.0 * xi;
  d2S[1] = l * (-4.0 + 6.0 * xi);
  d2S[2] = 6.0 - 12.0 * xi;
  d2S[3] = l * (-2.0 + 6.0 * xi);
}

/* Kinematics and bending density phi(kbar^2) at one point; order 0: phi,
 * 1: also phi', 2: also phi''. Returns non-zero if r_xi = 0 (or not finite). */
ANCF_INLINE int beam_point_evaluate(const beam_point *pt, const double *e,
                                      int order, beam_point_state *s) {
  double b[3];
  beam_interpolate(pt->dshape, e, s->tangent);
  beam_interpolate(pt->d2shape, e, b);
  double kappa_sq =
      beam_curvature_sq(s->tangent, b, &s->metric, &s->ratio, s->normal);
  if (!(s->metric > 0.0)) return ANCF_ERR_SOLVE; /* r_xi = 0: undefined */
  /* Eq. (6): eps = (R - R0) / (2 R0), exactly 0 at the reference. */
  s->strain = 0.5 * (s->metric - pt->ref_metric) * pt->inv_ref_metric;
  if (!pt->curved) {
    /* Straight reference: (kbar - 0)^2 = kbar^2, smooth (Eq. (18)). */
    s->phi = kappa_sq;
    s->dphi = 1.0;
    s->d2phi = 0.0;
    return ANCF_OK;
  }
  /* Curved reference, regularised: phi = (kbar_d - kbar0_d)^2 with
   * kbar_d = sqrt(kbar^2 + delta^2); kbar_d - kbar0_d is formed as
   * (kbar^2 - kbar0^2)/(kbar_d + kbar0_d) so that it is exact near 0. */
  double kappa_reg = sqrt(kappa_sq + pt->delta_sq);
  double diff = (kappa_sq - pt->ref_kappa_sq) / (kappa_reg + pt->ref_kappa_reg);
  s->phi = diff * diff;
  if (order >= 1) s->dphi = diff / kappa_reg; /* 1 - kbar0_d/kbar_d, Eq. (51) */
  if (order >= 2)                              /* Eq. (52) */
    s->d2phi = 0.5 * pt->ref_kappa_reg / (kappa_reg * kappa_reg * kappa_reg);
  return ANCF_OK;
}

static int beam_energy(const void *data, const double *e, double *U) {
  const beam_data *d = data;
  if (d->bending_exact) return ancf_beam_exact_energy(d, e, U);
  double energy = 0.0;
  for (int p = 0; p < d->npoints; ++p) {
    const beam_point *pt = &d->point[p];
    beam_point_state s;
    ANCF_CALL(beam_point_evaluate(pt, e, 0, &s));
    /* Eq. (19): EA/2 eps^2 + EI/2 |r0_xi|^-4 (kbar - kbar0)^2, dl = |r0_xi| dxi */
    energy += 0.5 * pt->axial_weight * s.strain * s.strain +
              pt->bending_weight * s.phi;
  }
  *U = energy;
  return isfinite(energy) ? ANCF_OK : ANCF_ERR_SOLVE;
}

/* Adds the force of one point: f_c += alpha Theta_c a + g mu_c q, with
 * alpha = EA w |r0_xi| eps / R0 (from Eq. (8)) and g = 2 bending_weight phi'
 * (Eqs. (48), (51), (54)). Fills mu[4]. */
ANCF_INLINE void beam_point_force(const beam_point *pt,
                                    const beam_point_state *s, double alpha,
                                    double g, double mu[4], double *f) {
  for (int c = 0; c < 4; ++c) {
    mu[c] = pt->d2shape[c] - s->ratio * pt->dshape[c];
    double ca = alpha * pt->dshape[c], cq = g * mu[c];
    for (int k = 0; k < 3; ++k)
      f[3 * c + k] += ca * s->tangent[k] + cq * s->normal[k];
  }
}

ANCF_KERNEL_CLONES
static int beam_elastic_force(const void *data, const double *e, double *f) {
  const beam_data *d = data;
  if (d->bending_exact) return ancf_beam_exact_force(d, e, f);
  memset(f, 0, BEAM_NDOF * sizeof *f);
  for (int p = 0; p < d->npoints; ++p) {
    const beam_point *pt = &d->point[p];
    beam_point_state s;
    double mu[4];
    ANCF_CALL(beam_point_evaluate(pt, e, 1, &s));
    double alpha = pt->axial_weight * s.strain * pt->inv_ref_metric;
    double g = 2.0 * pt->bending_weight * s.dphi;
    beam_point_force(pt, &s, alpha, g, mu, f);
  }
  return ancf_all_finite(f, BEAM_NDOF) ? ANCF_OK : ANCF_ERR_SOLVE;
}

/* K = sum over points of
 *   [alpha Theta Theta^T + g mu mu^T] (x) I3                  (identity part)
 *   + beta X X^T + h Y Y^T - (g/R) W W^T                      (rank-one part)
 * with X_c = Theta_c a, Y_c = mu_c q, W_c = mu_c a + Theta_c q,
 * beta = EA w |r0_xi| / R0^2, h = 4 bending_weight phi'' (Eqs. (49), (55)).
 * The rank-one vectors are formed component-major (index 4k + c for
 * component k of node block c: X = [a_0 Theta, a_1 Theta, a_2 Theta], so
 * each is three scaled 4-vectors) and summed over all points in one
 * 12 x 12 product (dense.h); Y is dropped where h = 0 (straight reference).
 * The result is permuted to the node-major order of e at the end, with the
 * identity part on the diagonal 3x3 of each block and the upper triangle
 * mirrored (exactly symmetric K). */
ANCF_KERNEL_CLONES
static int beam_elastic_jacobian(const void *data, const double *e, double *f,
                                 double *K) {
  const beam_data *d = data;
  if (d->bending_exact) return ancf_beam_exact_jacobian(d, e, f, K);
  double force[BEAM_NDOF] = {0.0};
  double iso[16] = {0.0}; /* identity coefficients of block (c,d), [c+4d] */
  double U[3 * BEAM_MAX_GAUSS_POINTS][BEAM_NDOF];
  double W[3 * BEAM_MAX_GAUSS_POINTS][BEAM_NDOF];
  int rows = 0;
  for (int p = 0; p < d->npoints; ++p) {
    const beam_point *pt = &d->point[p];
    beam_point_state s;
    double mu[4];
    ANCF_CALL(beam_point_evaluate(pt, e, 2, &s));
    const double alpha = pt->axial_weight * s.strain * pt->inv_ref_metric;
    const double beta =
        pt->axial_weight * pt->inv_ref_metric * pt->inv_ref_metric;
    const double g = 2.0 * pt->bending_weight * s.dphi;
    const double h = 4.0 * pt->bending_weight * s.d2phi;
    const double mg_over_R = -g / s.metric;
    beam_point_force(pt, &s, alpha, g, mu, force);
    const double *theta = pt->dshape;
    double *X = U[rows], *Wv = U[rows + 1];
    double *wX = W[rows], *wW = W[rows + 1];
    for (int k = 0; k < 3; ++k)
      for (int c = 0; c < 4; ++c) {
        const double x = s.tangent[k] * theta[c];
        const double w = s.tangent[k] * mu[c] + s.normal[k] * theta[c];
        X[4 * k + c] = x;
        wX[4 * k + c] = beta * x;
        Wv[4 * k + c] = w;
        wW[4 * k + c] = mg_over_R * w;
      }
    rows += 2;
    if (h != 0.0) {
      double *Y = U[rows], *wY = W[rows];
      for (int k = 0; k < 3; ++k)
        for (int c = 0; c < 4; ++c) {
          Y[4 * k + c] = s.normal[k] * mu[c];
          wY[4 * k + c] = h * Y[4 * k + c];
        }
      rows += 1;
    }
    for (int dd = 0; dd < 4; ++dd)
      for (int c = 0; c < 4; ++c)
        iso[c + 4 * dd] += alpha * theta[c] * theta[dd] + g * mu[c] * mu[dd];
  }
  double Kc[BEAM_NDOF * BEAM_NDOF]; /* component-major rank-one part */
  memset(Kc, 0, sizeof Kc);
  ancf_low_rank_update(BEAM_NDOF, BEAM_NDOF, rows, U[0], W[0], Kc, 1);
  beam_assemble_symmetric(iso, Kc, K);
  if (f) memcpy(f, force, sizeof force);
  if (!ancf_all_finite(force, BEAM_NDOF) ||
      !ancf_all_finite(K, BEAM_NDOF * BEAM_NDOF))
    return ANCF_ERR_SOLVE;
  return ANCF_OK;
}

static void beam_mass(const void *data, double *M) {
  const beam_data *d = data;
  memset(M, 0, BEAM_NDOF * BEAM_NDOF * sizeof *M);
  for (int c = 0; c < 4; ++c)
    for (int dd = 0; dd < 4; ++dd)
      for (int k = 0; k < 3; ++k)
        M[(3 * c + k) + BEAM_NDOF * (3 * dd + k)] = d->mass_coef[c + 4 * dd];
}

static void beam_gravity(const void *data, const double g[3], double *f) {
  const beam_data *d = data;
  for (int c = 0; c < 4; ++c)
    for (int k = 0; k < 3; ++k) f[3 * c + k] = d->gravity_coef[c] * g[k];
}

static void beam_position(const void *data, const double *e, const double *xi,
                          double r[3]) {
  const beam_data *d = data;
  double S[4], dS[4], d2S[4];
  beam_shape(xi[0], d->length, S, dS, d2S);
  beam_interpolate(S, e, r); /* Eq. (2) */
}

/* Reference data of the stiffness kernels at the point xi, weight w (w =
 * 1 for the strain measures at an arbitrary xi): Theta, Lambda, R0 =
 * |r0_xi|^2, the weights of Eqs. (8), (18) and the straight/curved choice
 * with its regularisation (see Choices). Returns |r0_xi|; the caller
 * rejects |r0_xi| <= BEAM_MIN_TANGENT l (the fields are not finite then). */
static double beam_reference_point(const double *e0, double xi, double l,
                                   double EA, double EI, double w,
                                   beam_point *pt) {
  double S[4], a[3], b[3], q[3], R0, ratio;
  beam_shape(xi, l, S, pt->dshape, pt->d2shape);
  beam_interpolate(pt->dshape, e0, a);
  beam_interpolate(pt->d2shape, e0, b);
  const double kappa0_sq = beam_curvature_sq(a, b, &R0, &ratio, q); /* (53) */
  const double jac = sqrt(R0);
  pt->ref_metric = R0;
  pt->inv_ref_metric = 1.0 / R0;
  pt->axial_weight = EA * w * jac;
  pt->bending_weight = 0.5 * EI * w / (R0 * jac);
  pt->curved = sqrt(kappa0_sq) > BEAM_STRAIGHT_THRESHOLD * jac;
  pt->ref_kappa_sq = 0.0;
  pt->delta_sq = 0.0;
  pt->ref_kappa_reg = 0.0;
  if (pt->curved) {
    pt->ref_kappa_sq = kappa0_sq;
    pt->delta_sq = BEAM_REGULARISATION * BEAM_REGULARISATION * kappa0_sq;
    pt->ref_kappa_reg = sqrt(kappa0_sq + pt->delta_sq);
  }
  return jac;
}

static const char *const beam_strain_names[] = {"axial_strain", "curvature"};

/* Strain measures at xi (see the header): out = [eps (Eq. (6)),
 * (kbar - kbar0)/|r0_xi|^2 (Eqs. (17), (19))], density per unit reference
 * length. The point is evaluated exactly as a stiffness point (weight 1 per
 * unit xi), so at a Gauss point density * w |r0_xi| is energy()'s term. */
static int beam_strains(const void *data, const double *e, const double *xi,
                        double *out, double *density) {
  const beam_data *d = data;
  if (!(xi[0] >= 0.0 && xi[0] <= 1.0)) return ANCF_ERR_INPUT;
  beam_point pt;
  const double jac =
      beam_reference_point(d->ref_coords, xi[0], d->length, d->axial_stiffness,
                           d->bending_stiffness, 1.0, &pt);
  if (!(jac > BEAM_MIN_TANGENT * d->length)) return ANCF_ERR_SOLVE;
  if (d->bending_exact) /* beam_exact.c */
    return ancf_beam_exact_strains(&pt, e, jac, out, density);
  beam_point_state s;
  ANCF_CALL(beam_point_evaluate(&pt, e, 0, &s));
  /* phi = (kbar - kbar0)^2 (regularised where curved); its sign is that of
   * kbar^2 - kbar0^2 = q.q - kbar0^2 (the regularised difference is formed
   * as that over a positive sum in beam_point_evaluate) */
  const double kappa_sq = ancf_dot3(s.normal, s.normal);
  const double change = copysign(sqrt(s.phi), kappa_sq - pt.ref_kappa_sq);
  out[0] = s.strain;
  out[1] = change * pt.inv_ref_metric;
  /* energy()'s term per unit xi, divided by dl/dxi = |r0_xi| (Eq. (19)) */
  *density = (0.5 * pt.axial_weight * s.strain * s.strain +
              pt.bending_weight * s.phi) / jac;
  return isfinite(out[0]) && isfinite(out[1]) && isfinite(*density)
             ? ANCF_OK
             : ANCF_ERR_SOLVE;
}

static int beam_material_point(const void *data, const double *xi,
                               double *S) {
  const beam_data *d = data;
  double dS[4], d2S[4];
  if (!(xi[0] >= 0.0 && xi[0] <= 1.0))
    return ANCF_ERR_INPUT;
  beam_shape(xi[0], d->length, S, dS, d2S); /* Eq. (2): r = sum S_c e_c */
  return ANCF_OK;
}

/* Int_0^1 |S_xi(l) e0| dxi with the rule (x, w, n). */
static double beam_arc_length(const double *e0, double l, const double *x,
                              const double *w, int n) {
  double sum = 0.0;
  for (int i = 0; i < n; ++i) {
    double S[4], dS[4], d2S[4], a[3];
    beam_shape(x[i], l, S, dS, d2S);
    beam_interpolate(dS, e0, a);
    sum += w[i] * sqrt(ancf_dot3(a, a));
  }
  return sum;
}

static int beam_check_params(const ancf_element_params *p, ancf_error *err) {
  if (!(isfinite(p->E) && p->E > 0.0))
    return ancf_fail(err, ANCF_ERR_INPUT,
                     "beam: Young's modulus E = %g must be finite and > 0", p->E);
  if (!(isfinite(p->area) && p->area > 0.0))
    return ancf_fail(err, ANCF_ERR_INPUT,
                     "beam: cross-section area A = %g must be finite and > 0",
                     p->area);
  if (!(isfinite(p->inertia) && p->inertia > 0.0))
    return ancf_fail(err, ANCF_ERR_INPUT,
                     "beam: second moment of area I = %g must be finite and > 0",
                     p->inertia);
  if (!(isfinite(p->rho) && p->rho >= 0.0))
    return ancf_fail(err, ANCF_ERR_INPUT,
                     "beam: density rho = %g must be finite and >= 0", p->rho);
  if (p->bending_exact != 0 && p->bending_exact != 1)
    return ancf_fail(err, ANCF_ERR_INPUT,
                     "beam: bending_exact = %d: use 0 (bending: paper, Eq. "
                     "(19)) or 1 (bending: exact, Reissner's rod)",
                     p->bending_exact);
  if (p->gauss_points < 0 || p->gauss_points > BEAM_MAX_GAUSS_POINTS)
    return ancf_fail(err, ANCF_ERR_INPUT,
                     "beam: gauss_points = %d out of range: use 1..%d, or 0 for "
                     "the default %d",
                     p->gauss_points, BEAM_MAX_GAUSS_POINTS,
                     BEAM_DEFAULT_GAUSS_POINTS);
  return ANCF_OK;
}

/* Solves l = Int_0^1 |S_xi(l) e0| dxi by fixed-point iteration from the chord. */
static int beam_reference_length(const double *e0, const double *x,
                                 const double *w, int n, double *length,
                                 ancf_error *err) {
  /* positions relative to the first node: the arc length is translation
   * invariant, and far from the origin (x ~ 0.8 with l ~ 2e-3 on a 512-element
   * cable) the absolute positions would cancel in S_xi e0 to ~1e-13
   * relative, above the tolerance of the fixed point */
  double e0s[12];
  for (int k = 0; k < 12; ++k) e0s[k] = e0[k];
  for (int k = 0; k < 3; ++k) {
    e0s[k] = 0.0;
    e0s[6 + k] = e0[6 + k] - e0[k];
  }
  e0 = e0s;
  double chord[3];
  for (int k = 0; k < 3; ++k) chord[k] = e0[6 + k] - e0[k];
  double l = sqrt(ancf_dot3(chord, chord));
  if (!(l > 0.0))
    return ancf_fail(err, ANCF_ERR_INPUT,
                     "beam: degenerate reference element: its two nodes "
                     "coincide (chord length %g); split the curve into more "
                     "elements", l);
  for (int it = 0; it < BEAM_LENGTH_MAX_ITERATIONS; ++it) {
    double next = beam_arc_length(e0, l, x, w, n);
    if (!(isfinite(next) && next > 0.0)) break;
    double change = fabs(next - l);
    l = next;
    if (change <= BEAM_LENGTH_TOLERANCE * l) {
      *length = l;
      return ANCF_OK;
    }
  }
  return ancf_fail(err, ANCF_ERR_INPUT,
                   "beam: the reference arc length l = Int |S_xi(l) e0| dxi did "
                   "not converge in %d fixed-point steps (last l = %g, chord %g); "
                   "the nodal gradients should be unit tangents of the "
                   "reference curve",
                   BEAM_LENGTH_MAX_ITERATIONS, l, sqrt(ancf_dot3(chord, chord)));
}

static int beam_init_reference(void *data, const double *e0,
                               const ancf_element_params *p, ancf_error *err) {
  if (!data || !e0 || !p)
    return ancf_fail(err, ANCF_ERR_INTERNAL,
                     "beam: init_reference called with a NULL argument");
  ANCF_CALL(beam_check_params(p, err));
  for (int i = 0; i < BEAM_NDOF; ++i)
    if (!isfinite(e0[i]))
      return ancf_fail(err, ANCF_ERR_INPUT,
                       "beam: reference nodal coordinate %d is not finite", i);
  beam_data *d = data;
  memset(d, 0, sizeof *d);
  d->npoints = p->gauss_points ? p->gauss_points : BEAM_DEFAULT_GAUSS_POINTS;
  d->bending_exact = p->bending_exact;

  /* Element length, mass and gravity with the high-order arc rule. */
  double x[BEAM_MAX_GAUSS_POINTS], w[BEAM_MAX_GAUSS_POINTS];
  ancf_gauss_legendre(BEAM_ARC_GAUSS_POINTS, x, w);
  ANCF_CALL(beam_reference_length(e0, x, w, BEAM_ARC_GAUSS_POINTS, &d->length,
                                  err));
  const double l = d->length, rho_area = p->rho * p->area;
  for (int i = 0; i < BEAM_ARC_GAUSS_POINTS; ++i) {
    double S[4], dS[4], d2S[4], a[3];
    beam_shape(x[i], l, S, dS, d2S);
    beam_interpolate(dS, e0, a);
    double jac = sqrt(ancf_dot3(a, a)); /* dl = |r0_xi| dxi */
    if (!(jac > BEAM_MIN_TANGENT * l))
      return ancf_fail(err, ANCF_ERR_INPUT,
                       "beam: degenerate reference element: |r0_xi| = %g at "
                       "xi = %g (length %g); check the nodal gradients",
                       jac, x[i], l);
    const double weight = rho_area * w[i] * jac;
    for (int c = 0; c < 4; ++c) {
      d->gravity_coef[c] += weight * S[c];
      for (int dd = c; dd < 4; ++dd)
        d->mass_coef[c + 4 * dd] += weight * S[c] * S[dd];
    }
  }
  for (int c = 0; c < 4; ++c) /* symmetric by construction */
    for (int dd = 0; dd < c; ++dd)
      d->mass_coef[c + 4 * dd] = d->mass_coef[dd + 4 * c];

  /* r0_xi must neither vanish nor reverse between the points: sampled. */
  double a_prev[3] = {0.0, 0.0, 0.0};
  for (int i = 0; i <= BEAM_TANGENT_SAMPLES; ++i) {
    double xi = (double)i / BEAM_TANGENT_SAMPLES, S[4], dS[4], d2S[4], a[3];
    beam_shape(xi, l, S, dS, d2S);
    beam_interpolate(dS, e0, a);
    if (!(sqrt(ancf_dot3(a, a)) > BEAM_MIN_TANGENT * l) ||
        (i > 0 && !(ancf_dot3(a, a_prev) > 0.0)))
      return ancf_fail(err, ANCF_ERR_INPUT,
                       "beam: degenerate reference element: the tangent r0_xi "
                       "vanishes or reverses near xi = %g (length %g); check "
                       "the nodal gradients (unit tangents expected)",
                       xi, l);
    memcpy(a_prev, a, sizeof a);
  }

  /* Reference data of the stiffness rule. */
  const double EA = p->E * p->area, EI = p->E * p->inertia;
  ancf_gauss_legendre(d->npoints, x, w);
  memcpy(d->ref_coords, e0, sizeof d->ref_coords);
  d->axial_stiffness = EA;
  d->bending_stiffness = EI;
  for (int i = 0; i < d->npoints; ++i) {
    const double jac =
        beam_reference_point(e0, x[i], l, EA, EI, w[i], &d->point[i]);
    if (!(jac > BEAM_MIN_TANGENT * l))
      return ancf_fail(err, ANCF_ERR_INPUT,
                       "beam: degenerate reference element: |r0_xi| = %g at "
                       "Gauss point xi = %g (length %g); check the nodal "
                       "gradients",
                       jac, x[i], l);
  }
  return ANCF_OK;
}

/* The beam's keys in a body block (docs/case-format.md, "bodies"): its
 * section (A and I), the curvature measure and the Gauss points. */
enum { BEAM_SECTION, BEAM_BENDING, BEAM_GAUSS };
static const ancf_param beam_params[] = {
    {"section", ANCF_PARAM_SECTION, 1},
    {"bending", ANCF_PARAM_WORD, 0},
    {"gauss_points", ANCF_PARAM_NUMBER, 0},
    {NULL, 0, 0}};

static int beam_set_params(const ancf_param_value *v, ancf_element_params *p,
                           int *bad, ancf_error *err) {
  *bad = BEAM_SECTION;
  if (!(v[BEAM_SECTION].numbers[1] > 0.0))
    return ancf_fail(err, ANCF_ERR_INPUT,
                     "a beam's section needs I, its second moment of area "
                     "(the bending stiffness EI; a section without bending "
                     "is a truss's: element: truss)");
  p->area = v[BEAM_SECTION].numbers[0];
  p->inertia = v[BEAM_SECTION].numbers[1];
  p->radius = v[BEAM_SECTION].numbers[2];
  p->bending_exact = 0; /* paper: Eq. (19), the default */
  if (v[BEAM_BENDING].present) {
    *bad = BEAM_BENDING;
    if (strcmp(v[BEAM_BENDING].word, "exact") == 0)
      p->bending_exact = 1;
    else if (strcmp(v[BEAM_BENDING].word, "paper") != 0)
      return ancf_fail(err, ANCF_ERR_INPUT,
                       "unknown bending '%s' (paper: the strains of Eq. "
                       "(19) of Liu et al. 2012, the default; exact: those "
                       "of Reissner's extensible rod, eps = |r'| - 1, kappa "
                       "= |r' x r''| / |r'|^2)",
                       v[BEAM_BENDING].word);
  }
  p->gauss_points = 0;
  *bad = BEAM_GAUSS;
  if (v[BEAM_GAUSS].present)
    ANCF_CALL(ancf_element_param_count(&v[BEAM_GAUSS], "gauss_points", 1,
                                       BEAM_MAX_GAUSS_POINTS,
                                       &p->gauss_points, err));
  return ANCF_OK;
}

/* The section depth of a square section of the same A and I. */
static double beam_thickness(const ancf_element_params *p, const char **what) {
  *what = "section depth sqrt(12 I/A)";
  return sqrt(12.0 * p->inertia / p->area);
}

const ancf_element_type ancf_beam_element = {
    .name = "beam",
    .kind = ANCF_ELEMENT_LINE,
    .dim = 1,
    .output_cell = ANCF_CELL_LINE,
    .params = beam_params,
    .set_params = beam_set_params,
    .thickness = beam_thickness,
    .nodes = BEAM_NODES,
    .coords_per_node = BEAM_NDOF / BEAM_NODES,
    .ndof = BEAM_NDOF,
    .data_size = sizeof(beam_data),
    .init_reference = beam_init_reference,
    .energy = beam_energy,
    .elastic_force = beam_elastic_force,
    .elastic_jacobian = beam_elastic_jacobian,
    .mass = beam_mass,
    .gravity = beam_gravity,
    .position = beam_position,
    .material_point = beam_material_point,
    .strains = beam_strains,
    .nstrains = 2,
    .strain_names = beam_strain_names,
};
