/* shell_reference.c - the reference data of the thin shell element
 * (elements/shell.c): the 12-term incomplete bicubic shape functions of
 * Dmitrochenko and Pogorelov, the edge lengths a and b (fixed point of the
 * Hermite edges' arc length), and per quadrature point the derivatives,
 * the transformation T (Eqs. (25), (29)), G0 and kappa0 (Eq. (43) with the
 * reference normal n0), the membrane matrix Dm, the mass and gravity
 * integrals and the edge points of edge loads. Computed once per element;
 * the kernels in shell.c only read it. ancf_shell_reference_at recomputes
 * the reference frame at any point from the kept e0 (strain output). */
#include <math.h>
#include <stddef.h>
#include <string.h>

#include "elements/quadrature.h"
#include "elements/shell.h"

/* Coefficients of the 12 shape functions N_c (rows) in the monomials
 * 1, x, y, x^2, xy, y^2, x^3, x^2y, xy^2, y^3, x^3y, xy^3 (x = xi, y = eta);
 * row c = 3 (node) + (0: value, 1: d/dxi, 2: d/deta), before scaling by a, b. */
static const signed char shell_coef[SHELL_NSHAPE][12] = {
    {1, 0, 0, -3, -1, -3, 2, 3, 3, 2, -2, -2},
    {0, 1, 0, -2, -1, 0, 1, 2, 0, 0, -1, 0},
    {0, 0, 1, 0, -1, -2, 0, 0, 2, 1, 0, -1},
    {0, 0, 0, 3, 1, 0, -2, -3, -3, 0, 2, 2},
    {0, 0, 0, -1, 0, 0, 1, 1, 0, 0, -1, 0},
    {0, 0, 0, 0, 1, 0, 0, 0, -2, 0, 0, 1},
    {0, 0, 0, 0, -1, 0, 0, 3, 3, 0, -2, -2},
    {0, 0, 0, 0, 0, 0, 0, -1, 0, 0, 1, 0},
    {0, 0, 0, 0, 0, 0, 0, 0, -1, 0, 0, 1},
    {0, 0, 0, 0, 1, 3, 0, -3, -3, -2, 2, 2},
    {0, 0, 0, 0, 1, 0, 0, -2, 0, 0, 1, 0},
    {0, 0, 0, 0, 0, -1, 0, 0, 1, 1, 0, -1},
};

void ancf_shell_shape_eval(double x, double y, double a, double b,
                           shell_shape *s) {
  const double x2 = x * x, y2 = y * y, x3 = x2 * x, y3 = y2 * y;
  /* monomials m and their derivatives, order as in shell_coef */
  const double m[12] = {1, x, y, x2, x * y, y2, x3, x2 * y, x * y2, y3,
                        x3 * y, x * y3};
  const double mx[12] = {0, 1, 0, 2 * x, y, 0, 3 * x2, 2 * x * y, y2, 0,
                         3 * x2 * y, y3};
  const double my[12] = {0, 0, 1, 0, x, 2 * y, 0, x2, 2 * x * y, 3 * y2,
                         x3, 3 * x * y2};
  const double mxx[12] = {0, 0, 0, 2, 0, 0, 6 * x, 2 * y, 0, 0, 6 * x * y, 0};
  const double mxy[12] = {0, 0, 0, 0, 1, 0, 0, 2 * x, 2 * y, 0, 3 * x2,
                          3 * y2};
  const double myy[12] = {0, 0, 0, 0, 0, 2, 0, 0, 2 * x, 6 * y, 0, 6 * x * y};
  for (int c = 0; c < SHELL_NSHAPE; ++c) {
    double v = 0, vx = 0, vy = 0, vxx = 0, vxy = 0, vyy = 0;
    for (int j = 0; j < 12; ++j) {
      const double k = shell_coef[c][j];
      v += k * m[j];
      vx += k * mx[j];
      vy += k * my[j];
      vxx += k * mxx[j];
      vxy += k * mxy[j];
      vyy += k * myy[j];
    }
    const double scale = c % 3 == 1 ? a : c % 3 == 2 ? b : 1.0;
    s->S[c] = scale * v;
    s->Sx[c] = scale * vx;
    s->Sy[c] = scale * vy;
    s->Sxx[c] = scale * vxx;
    s->Sxy[c] = scale * vxy;
    s->Syy[c] = scale * vyy;
  }
}

static int shell_check_params(const ancf_element_params *p, ancf_error *err) {
  if (!(isfinite(p->E) && p->E > 0.0))
    return ancf_fail(err, ANCF_ERR_INPUT,
                     "shell: Young's modulus E = %g must be finite and > 0",
                     p->E);
  if (!(isfinite(p->nu) && p->nu > -1.0 && p->nu < 0.5))
    return ancf_fail(err, ANCF_ERR_INPUT,
                     "shell: Poisson's ratio nu = %g must be in (-1, 0.5)",
                     p->nu);
  if (!(isfinite(p->thickness) && p->thickness > 0.0))
    return ancf_fail(err, ANCF_ERR_INPUT,
                     "shell: thickness t = %g must be finite and > 0",
                     p->thickness);
  if (!(isfinite(p->rho) && p->rho >= 0.0))
    return ancf_fail(err, ANCF_ERR_INPUT,
                     "shell: density rho = %g must be finite and >= 0", p->rho);
  if (p->gauss_points < 0 || p->gauss_points > SHELL_MAX_GAUSS_POINTS)
    return ancf_fail(err, ANCF_ERR_INPUT,
                     "shell: gauss_points = %d out of range: use 1..%d, or 0 "
                     "for the default %d (per direction)",
                     p->gauss_points, SHELL_MAX_GAUSS_POINTS,
                     SHELL_DEFAULT_GAUSS_POINTS);
  return ANCF_OK;
}

/* Arc length of the cubic Hermite edge from node i to node j with gradient
 * block offset go (1: r_x, 2: r_y): Int_0^1 |dr/ds| ds with edge length l. */
static double shell_edge_arc(const double *e0, int i, int j, int go, double l,
                             const double *x, const double *w, int n) {
  const double *ri = e0 + 9 * i, *rj = e0 + 9 * j;
  const double *gi = ri + 3 * go, *gj = rj + 3 * go;
  double sum = 0.0;
  for (int m = 0; m < n; ++m) {
    const double s = x[m];
    const double d1 = 6.0 * s * (s - 1.0), d2 = l * (1.0 - s) * (1.0 - 3.0 * s);
    const double d3 = -d1, d4 = l * s * (3.0 * s - 2.0);
    double t[3];
    for (int k = 0; k < 3; ++k)
      t[k] = d1 * ri[k] + d2 * gi[k] + d3 * rj[k] + d4 * gj[k];
    sum += w[m] * sqrt(ancf_dot3(t, t));
  }
  return sum;
}

/* Fixed point l = arc length of the Hermite edge (i, j), from the chord. */
static int shell_edge_length(const double *e0, int i, int j, int go,
                             const char *which, double *length,
                             ancf_error *err) {
  double x[SHELL_EDGE_GAUSS_POINTS], w[SHELL_EDGE_GAUSS_POINTS], chord[3];
  ancf_gauss_legendre(SHELL_EDGE_GAUSS_POINTS, x, w);
  for (int k = 0; k < 3; ++k) chord[k] = e0[9 * j + k] - e0[9 * i + k];
  double l = sqrt(ancf_dot3(chord, chord));
  if (!(l > 0.0))
    return ancf_fail(err, ANCF_ERR_INPUT,
                     "shell: degenerate reference element: edge %s has "
                     "coincident nodes (chord %g)",
                     which, l);
  for (int it = 0; it < SHELL_LENGTH_MAX_ITERATIONS; ++it) {
    double next = shell_edge_arc(e0, i, j, go, l, x, w, SHELL_EDGE_GAUSS_POINTS);
    if (!(isfinite(next) && next > 0.0)) break;
    double change = fabs(next - l);
    l = next;
    if (change <= SHELL_LENGTH_TOLERANCE * l) {
      *length = l;
      return ANCF_OK;
    }
  }
  return ancf_fail(err, ANCF_ERR_INPUT,
                   "shell: the reference length of edge %s did not converge "
                   "in %d fixed-point steps (last %g, chord %g); the nodal "
                   "gradients should be unit tangents of the edges",
                   which, SHELL_LENGTH_MAX_ITERATIONS, l,
                   sqrt(ancf_dot3(chord, chord)));
}

/* Reference frame at (x, y): |t0|, T (Eq. (25), (29)), G0, kappa0. */
static int shell_reference_point(const shell_shape *sh, const double *e0,
                                 double min_area, double xi, double eta,
                                 double *jac, double T[4], double G0[3],
                                 double kappa0[3], ancf_error *err) {
  double g1[3], g2[3], r11[3], r22[3], r12[3], t[3], n0[3], e1[3], e2[3];
  shell_interpolate(sh->Sx, e0, g1);
  shell_interpolate(sh->Sy, e0, g2);
  ancf_cross3(g1, g2, t);
  const double area = sqrt(ancf_dot3(t, t));
  if (!(area > min_area))
    return ancf_fail(err, ANCF_ERR_INPUT,
                     "shell: degenerate reference element: |r0_xi x r0_eta| = "
                     "%g at (xi, eta) = (%g, %g); check the node order "
                     "(counter-clockwise) and the nodal gradients",
                     area, xi, eta);
  *jac = area;
  if (!T) return ANCF_OK;
  shell_interpolate(sh->Sxx, e0, r11);
  shell_interpolate(sh->Syy, e0, r22);
  shell_interpolate(sh->Sxy, e0, r12);
  const double len1 = sqrt(ancf_dot3(g1, g1));
  for (int k = 0; k < 3; ++k) {
    n0[k] = t[k] / area;
    e1[k] = g1[k] / len1;
  }
  ancf_cross3(n0, e1, e2);
  /* M = [[g1.e1, g1.e2], [g2.e1, g2.e2]], T = M^-T */
  const double m11 = ancf_dot3(g1, e1), m12 = ancf_dot3(g1, e2);
  const double m21 = ancf_dot3(g2, e1), m22 = ancf_dot3(g2, e2);
  const double det = m11 * m22 - m12 * m21;
  T[0] = m22 / det;  /* T11 */
  T[1] = -m21 / det; /* T12 */
  T[2] = -m12 / det; /* T21 */
  T[3] = m11 / det;  /* T22 */
  G0[0] = ancf_dot3(g1, g1);
  G0[1] = ancf_dot3(g2, g2);
  G0[2] = ancf_dot3(g1, g2);
  kappa0[0] = ancf_dot3(r11, n0); /* errata Eq. (43): n0 */
  kappa0[1] = ancf_dot3(r22, n0);
  kappa0[2] = ancf_dot3(r12, n0);
  return ANCF_OK;
}

int ancf_shell_reference_at(const shell_data *d, double xi, double eta,
                            shell_shape *sh, double *jac, double T[4],
                            double G0[3], double kappa0[3]) {
  ancf_shell_shape_eval(xi, eta, d->a, d->b, sh);
  return shell_reference_point(sh, d->ref_coords, SHELL_MIN_AREA * d->a * d->b,
                               xi, eta, jac, T, G0, kappa0, NULL);
}

/* The element's header: the zeroed data of npoints^2 points, the material
 * and thickness figures, the reference coordinates and the edge lengths a
 * and b. */
static int shell_reference_header(shell_data *d, const double *e0,
                                  const ancf_element_params *p,
                                  ancf_error *err) {
  /* zero only what is used: the header and npoints^2 points. The unused
   * points (room for 6x6, ~17 kB of the 26 kB at the default 3x3) are then
   * never touched, so their pages stay out of resident memory (the loader
   * callocs the element data): 1024 shells, 20 MB less */
  const int npoints =
      p->gauss_points ? p->gauss_points : SHELL_DEFAULT_GAUSS_POINTS;
  memset(d, 0, offsetof(shell_data, point) +
                   (size_t)(npoints * npoints) * sizeof(shell_point));
  d->npoints = npoints;
  d->bending_scale = p->thickness * p->thickness / 12.0; /* Eq. (44) */
  memcpy(d->ref_coords, e0, sizeof d->ref_coords);
  d->thickness = p->thickness;
  d->plane_modulus = p->E / (1.0 - p->nu * p->nu);
  d->nu = p->nu;
  d->bending_exact = p->bending_exact;
  d->edge_coupling = p->bending_exact && p->edge_coupling;
  d->edge_penalty = p->edge_penalty;
  ANCF_CALL(shell_edge_length(e0, 0, 1, 1, "1-2", &d->a, err));
  ANCF_CALL(shell_edge_length(e0, 0, 3, 2, "1-4", &d->b, err));
  return ANCF_OK;
}

/* The mass and gravity integrals (mass_coef, gravity_coef), 6x6 rule. */
static int shell_reference_mass(shell_data *d, const double *e0,
                                const ancf_element_params *p,
                                ancf_error *err) {
  const double a = d->a, b = d->b, min_area = SHELL_MIN_AREA * a * b;
  double x[SHELL_MAX_GAUSS_POINTS], w[SHELL_MAX_GAUSS_POINTS];
  ancf_gauss_legendre(SHELL_MASS_GAUSS_POINTS, x, w);
  const double rho_t = p->rho * p->thickness;
  for (int i = 0; i < SHELL_MASS_GAUSS_POINTS; ++i)
    for (int j = 0; j < SHELL_MASS_GAUSS_POINTS; ++j) {
      shell_shape sh;
      double jac;
      ancf_shell_shape_eval(x[i], x[j], a, b, &sh);
      ANCF_CALL(shell_reference_point(&sh, e0, min_area, x[i], x[j], &jac,
                                      NULL, NULL, NULL, err));
      const double weight = rho_t * w[i] * w[j] * jac;
      for (int c = 0; c < SHELL_NSHAPE; ++c) {
        d->gravity_coef[c] += weight * sh.S[c];
        for (int dd = c; dd < SHELL_NSHAPE; ++dd)
          d->mass_coef[c + SHELL_NSHAPE * dd] += weight * sh.S[c] * sh.S[dd];
      }
    }
  for (int c = 0; c < SHELL_NSHAPE; ++c)
    for (int dd = 0; dd < c; ++dd)
      d->mass_coef[c + SHELL_NSHAPE * dd] = d->mass_coef[dd + SHELL_NSHAPE * c];
  return ANCF_OK;
}

/* The edge points of edge loads: edge 0 (eta = 0) and 2 (eta = 1) run along
 * xi, edges 1 (xi = 1) and 3 (xi = 0) along eta. */
static void shell_reference_edge_points(shell_data *d, const double *e0) {
  const double a = d->a, b = d->b;
  double xe[SHELL_MAX_GAUSS_POINTS], we[SHELL_MAX_GAUSS_POINTS];
  ancf_gauss_legendre(SHELL_EDGE_LOAD_POINTS, xe, we);
  for (int edge = 0; edge < 4; ++edge)
    for (int k = 0; k < SHELL_EDGE_LOAD_POINTS; ++k) {
      const int along_xi = edge % 2 == 0;
      const double xi = along_xi ? xe[k] : (edge == 1 ? 1.0 : 0.0);
      const double eta = along_xi ? (edge == 2 ? 1.0 : 0.0) : xe[k];
      shell_shape sh;
      ancf_shell_shape_eval(xi, eta, a, b, &sh);
      shell_edge_point *ep = &d->edge[edge][k];
      const double *St = along_xi ? sh.Sx : sh.Sy;
      double rt[3] = {0, 0, 0};
      for (int c = 0; c < SHELL_NSHAPE; ++c) {
        ep->S[c] = sh.S[c];
        ep->Sn[c] = along_xi ? sh.Sy[c] : sh.Sx[c];
        for (int q = 0; q < 3; ++q)
          rt[q] += St[c] * e0[3 * c + q];
      }
      ep->w = we[k] * sqrt(ancf_dot3(rt, rt));
    }
}

/* The stiffness points: per point the shape derivatives, G0, kappa0 and
 * the weighted membrane matrix Dm. */
static int shell_reference_stiffness_points(shell_data *d, const double *e0,
                                            const ancf_element_params *p,
                                            ancf_error *err) {
  const double a = d->a, b = d->b, min_area = SHELL_MIN_AREA * a * b;
  const double Dp = d->plane_modulus;
  const double D[9] = {Dp, Dp * p->nu, 0.0, Dp * p->nu, Dp, 0.0,
                       0.0, 0.0, 0.5 * Dp * (1.0 - p->nu)};
  const int n = d->npoints;
  double x[SHELL_MAX_GAUSS_POINTS], w[SHELL_MAX_GAUSS_POINTS];
  ancf_gauss_legendre(n, x, w);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      shell_point *pt = &d->point[i * n + j];
      double jac, T[4];
      shell_shape sh;
      ancf_shell_shape_eval(x[i], x[j], a, b, &sh);
      ANCF_CALL(shell_reference_point(&sh, e0, min_area, x[i], x[j], &jac, T,
                                      pt->G0, pt->kappa0, err));
      memcpy(pt->sh.Sx, sh.Sx, sizeof pt->sh.Sx);
      memcpy(pt->sh.Sy, sh.Sy, sizeof pt->sh.Sy);
      memcpy(pt->sh.Sxx, sh.Sxx, sizeof pt->sh.Sxx);
      memcpy(pt->sh.Sxy, sh.Sxy, sizeof pt->sh.Sxy);
      memcpy(pt->sh.Syy, sh.Syy, sizeof pt->sh.Syy);
      /* Voigt form of eps = T^T E T: eps_v = P_T [E11, E22, 2 E12] */
      double PT[9];
      shell_voigt_transform(T, PT);
      const double wj = w[i] * w[j] * jac;
      memcpy(d->frame[i * n + j].PT, PT, sizeof PT);
      d->frame[i * n + j].weight = p->thickness * wj;
      for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) {
          double sum = 0.0;
          for (int k = 0; k < 3; ++k)
            for (int l = 0; l < 3; ++l)
              sum += PT[3 * k + r] * D[3 * k + l] * PT[3 * l + c];
          pt->Dm[3 * r + c] = p->thickness * wj * sum;
        }
    }
  return ANCF_OK;
}

int ancf_shell_init_reference(void *data, const double *e0,
                              const ancf_element_params *p, ancf_error *err) {
  if (!data || !e0 || !p)
    return ancf_fail(err, ANCF_ERR_INTERNAL,
                     "shell: init_reference called with a NULL argument");
  ANCF_CALL(shell_check_params(p, err));
  for (int i = 0; i < SHELL_NDOF; ++i)
    if (!isfinite(e0[i]))
      return ancf_fail(err, ANCF_ERR_INPUT,
                       "shell: reference nodal coordinate %d is not finite", i);
  shell_data *d = data;
  ANCF_CALL(shell_reference_header(d, e0, p, err));
  ANCF_CALL(shell_reference_mass(d, e0, p, err));
  shell_reference_edge_points(d, e0);
  ANCF_CALL(shell_reference_stiffness_points(d, e0, p, err));
  return ANCF_OK;
}

