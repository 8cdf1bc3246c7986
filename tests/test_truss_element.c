/* test_truss_element.c - checks of elements/truss.c, the two-node truss with
 * Green's axial strain (nodes of 3 coordinates, no gradients).
 *
 * Reference values come from the element's definition, recomputed here:
 * U = EA L0 / 2 eps^2, eps = (l^2 - L0^2) / (2 L0^2) (truss.c, Eqs. (3),
 * (4)), central differences for the force and the Jacobian, rigid-motion
 * invariance, and the mass of a bar with linear shape functions.
 *
 * Checks (each prints its numbers and can fail):
 *   1. at 12 random large-deformation states (nodes moved by up to 0.8 L0,
 *      stretches from near 0 to about 2.5): force = central FD of energy,
 *      Jacobian = central FD of force (the four-point central stencil,
 *      exact for these polynomials up to rounding), relative (Frobenius)
 *      <= 1e-8; the Jacobian symmetric (1e-14).
 *   2. rigid motion (translation + 2.1 rad rotation): energy unchanged
 *      (1e-12 relative), f(Qe + c) = Q f(e), K(Qe + c) = Q K(e) Q^T (1e-12).
 *   3. energy = the independent evaluation of Eqs. (3), (4) at the random
 *      states (1e-13); uniform stretch lambda: U = EA L0 ((lambda^2 - 1)/2)^2
 *      / 2; the reference state has U = 0, f = 0.
 *   4. strains: axial_strain = eps at xi in {0, 0.3, 1}; L0 density = U.
 *   5. mass: symmetric, u^T M u = rho A L0 for a unit translation, the
 *      kinetic energy of a rotation about the midpoint = rho A L0^3 w^2 / 24
 *      (exact: the velocity is linear along the bar), gravity sums to
 *      rho A L0 g.
 *   6. bad input refused: A <= 0, E <= 0, coincident nodes; xi outside [0, 1]
 *      in material_point and strains.
 *   7. the type from the registry: 2 nodes of 3 coordinates, a line.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "elements/element.h"

#include "test_util.h"

#define NDOF 6

static const ancf_element_params params = {
    .E = 2.1e11, .nu = 0.3, .rho = 7850.0, .area = 3.0e-4};

/* Eqs. (3), (4) from scratch */
static double independent_energy(const double *e0, const double *e) {
  double L2 = 0.0, l2 = 0.0;
  for (int k = 0; k < 3; ++k) {
    L2 += (e0[3 + k] - e0[k]) * (e0[3 + k] - e0[k]);
    l2 += (e[3 + k] - e[k]) * (e[3 + k] - e[k]);
  }
  double eps = (l2 - L2) / (2.0 * L2);
  return 0.5 * params.E * params.area * sqrt(L2) * eps * eps;
}

static void rotate3(const double Q[9], const double v[3], double out[3]) {
  for (int i = 0; i < 3; ++i)
    out[i] = Q[3 * i] * v[0] + Q[3 * i + 1] * v[1] + Q[3 * i + 2] * v[2];
}

static void test_fd(const ancf_element_type *T, const void *d,
                    const double *e0, double L0, int *failures) {
  prng g = {20240607u};
  double worst_f = 0.0, worst_K = 0.0, worst_sym = 0.0, worst_U = 0.0;
  for (int s = 0; s < 12; ++s) {
    double e[NDOF], f[NDOF], K[NDOF * NDOF], fd[NDOF], Kfd[NDOF * NDOF];
    for (int i = 0; i < NDOF; ++i)
      e[i] = e0[i] + 0.8 * L0 * prng_uniform(&g);
    double U;
    T->energy(d, e, &U);
    worst_U = fmax(worst_U, fabs(U - independent_energy(e0, e)) /
                                fmax(fabs(U), 1e-300));
    T->elastic_jacobian(d, e, f, K);
    /* the central four-point stencil (8 (g(h) - g(-h)) - (g(2h) -
     * g(-2h))) / (12 h): exact for polynomials of degree 4, as U (4), f
     * (3) are, so what remains is rounding */
    const double h = 1e-3 * L0;
    memset(fd, 0, sizeof fd);
    memset(Kfd, 0, sizeof Kfd);
    for (int j = 0; j < NDOF; ++j)
      for (int m = -2; m <= 2; ++m) {
        static const double c[5] = {1.0, -8.0, 0.0, 8.0, -1.0};
        double ep[NDOF], Up, fp[NDOF];
        if (m == 0)
          continue;
        memcpy(ep, e, sizeof ep);
        ep[j] += m * h;
        T->energy(d, ep, &Up);
        T->elastic_force(d, ep, fp);
        fd[j] += c[m + 2] * Up / (12.0 * h);
        for (int i = 0; i < NDOF; ++i)
          Kfd[i + NDOF * j] += c[m + 2] * fp[i] / (12.0 * h);
      }
    worst_f = fmax(worst_f, diff_norm(f, fd, NDOF) / norm(f, NDOF));
    worst_K = fmax(worst_K, diff_norm(K, Kfd, NDOF * NDOF) /
                                norm(K, NDOF * NDOF));
    for (int i = 0; i < NDOF; ++i)
      for (int j = 0; j < NDOF; ++j)
        worst_sym = fmax(worst_sym, fabs(K[i + NDOF * j] - K[j + NDOF * i]) /
                                        norm(K, NDOF * NDOF));
  }
  check(failures, "force vs central FD of energy (relative, worst)", worst_f,
        1e-8);
  check(failures, "Jacobian vs central FD of force (relative, worst)",
        worst_K, 1e-8);
  check(failures, "Jacobian symmetric (relative, worst)", worst_sym, 1e-14);
  check(failures, "energy vs independent Eqs. (3), (4) (relative)", worst_U,
        1e-13);
}

static void test_rigid(const ancf_element_type *T, const void *d,
                       const double *e0, double L0, int *failures) {
  prng g = {77u};
  double e[NDOF], Qe[NDOF], Q[9], axis[3] = {0.3, -0.8, 0.5},
                                   shift[3] = {1.5, -2.0, 0.7};
  for (int i = 0; i < NDOF; ++i)
    e[i] = e0[i] + 0.5 * L0 * prng_uniform(&g);
  rotation(axis, 2.1, Q);
  for (int b = 0; b < 2; ++b) {
    rotate3(Q, e + 3 * b, Qe + 3 * b);
    for (int k = 0; k < 3; ++k)
      Qe[3 * b + k] += shift[k];
  }
  double U, UQ, f[NDOF], fQ[NDOF], Qf[NDOF], K[NDOF * NDOF],
      KQ[NDOF * NDOF], QKQ[NDOF * NDOF];
  T->energy(d, e, &U);
  T->energy(d, Qe, &UQ);
  T->elastic_jacobian(d, e, f, K);
  T->elastic_jacobian(d, Qe, fQ, KQ);
  for (int b = 0; b < 2; ++b)
    rotate3(Q, f + 3 * b, Qf + 3 * b);
  /* (Q K Q^T) blockwise: Q_b = blockdiag(Q, Q) */
  for (int i = 0; i < NDOF; ++i)
    for (int j = 0; j < NDOF; ++j) {
      double s = 0.0;
      for (int a = 0; a < 3; ++a)
        for (int c = 0; c < 3; ++c)
          s += Q[3 * (i % 3) + a] *
               K[(3 * (i / 3) + a) + NDOF * (3 * (j / 3) + c)] *
               Q[3 * (j % 3) + c];
      QKQ[i + NDOF * j] = s;
    }
  check(failures, "rigid motion: |U(Qe+c) - U(e)| / U", fabs(UQ - U) / U,
        1e-12);
  check(failures, "rigid motion: |f(Qe+c) - Q f(e)| / |f|",
        diff_norm(fQ, Qf, NDOF) / norm(f, NDOF), 1e-12);
  check(failures, "rigid motion: |K(Qe+c) - Q K Q^T| / |K|",
        diff_norm(KQ, QKQ, NDOF * NDOF) / norm(K, NDOF * NDOF), 1e-12);
}

static void test_closed_form(const ancf_element_type *T, const void *d,
                             const double *e0, double L0, int *failures) {
  double U, f[NDOF], e[NDOF], eps, dens, xi;
  T->energy(d, e0, &U);
  T->elastic_force(d, e0, f);
  check(failures, "reference state: |U| + |f|", fabs(U) + norm(f, NDOF),
        0.0);
  const double lambda = 1.7, EA = params.E * params.area;
  for (int b = 0; b < 2; ++b)
    for (int k = 0; k < 3; ++k)
      e[3 * b + k] = lambda * e0[3 * b + k];
  T->energy(d, e, &U);
  double eps0 = (lambda * lambda - 1.0) / 2.0, U0 = 0.5 * EA * L0 * eps0 * eps0;
  check(failures, "uniform stretch 1.7: U vs EA L0 eps^2 / 2 (relative)",
        fabs(U - U0) / U0, 1e-14);
  double worst = 0.0;
  for (int i = 0; i < 3; ++i) {
    xi = i == 0 ? 0.0 : i == 1 ? 0.3 : 1.0;
    T->strains(d, e, &xi, &eps, &dens);
    worst = fmax(worst, fabs(eps - eps0) / eps0 + fabs(dens * L0 - U) / U);
  }
  check(failures, "strains: axial_strain = eps, L0 density = U", worst,
        1e-14);
}

static void test_mass(const ancf_element_type *T, const void *d,
                      const double *e0, double L0, int *failures) {
  double M[NDOF * NDOF], fg[NDOF], gvec[3] = {0.0, -9.81, 0.0};
  const double m = params.rho * params.area * L0;
  T->mass(d, M);
  double asym = 0.0, uMu = 0.0, vMv = 0.0, v[NDOF], dir[3], w = 3.0;
  for (int i = 0; i < NDOF; ++i)
    for (int j = 0; j < NDOF; ++j)
      asym = fmax(asym, fabs(M[i + NDOF * j] - M[j + NDOF * i]));
  for (int i = 0; i < NDOF; ++i)
    for (int j = 0; j < NDOF; ++j)
      uMu += (i % 3 == 0) * M[i + NDOF * j] * (j % 3 == 0);
  /* rotation about the midpoint, axis normal to the bar: v = w x (r - c) */
  for (int k = 0; k < 3; ++k)
    dir[k] = (e0[3 + k] - e0[k]) / L0;
  double nrm[3] = {dir[1], -dir[0], 0.0}; /* the bar lies off the z axis */
  double nn = norm(nrm, 3);
  for (int k = 0; k < 3; ++k)
    nrm[k] /= nn;
  for (int b = 0; b < 2; ++b)
    for (int k = 0; k < 3; ++k)
      v[3 * b + k] = (b ? 0.5 : -0.5) * L0 * w * nrm[k];
  for (int i = 0; i < NDOF; ++i)
    for (int j = 0; j < NDOF; ++j)
      vMv += v[i] * M[i + NDOF * j] * v[j];
  T->gravity(d, gvec, fg);
  check(failures, "mass symmetric (max |M - M^T|)", asym, 0.0);
  check(failures, "unit translation: |u^T M u - rho A L0| / (rho A L0)",
        fabs(uMu - m) / m, 1e-15);
  check(failures, "rotation about the midpoint: T vs rho A L0^3 w^2 / 24",
        fabs(0.5 * vMv - m * L0 * L0 * w * w / 24.0) /
            (m * L0 * L0 * w * w / 24.0),
        1e-14);
  check(failures, "gravity sums to rho A L0 g (relative)",
        fabs(fg[1] + fg[4] - m * gvec[1]) / (m * 9.81) + fabs(fg[0]) +
            fabs(fg[2]) + fabs(fg[3]) + fabs(fg[5]),
        1e-15);
}

static void test_bad_input(const ancf_element_type *T, void *d,
                           const double *e0, int *failures) {
  ancf_element_params p = params;
  ancf_error err;
  p.area = 0.0;
  check_true(failures, "A = 0 refused",
             T->init_reference(d, e0, &p, &err) != ANCF_OK);
  p = params;
  p.E = -1.0;
  check_true(failures, "E < 0 refused",
             T->init_reference(d, e0, &p, &err) != ANCF_OK);
  double same[NDOF] = {1, 2, 3, 1, 2, 3};
  check_true(failures, "coincident nodes refused",
             T->init_reference(d, same, &params, &err) != ANCF_OK);
  T->init_reference(d, e0, &params, &err);
  double xi = 1.2, S[2], eps, dens;
  check_true(failures, "xi outside [0, 1] refused",
             T->material_point(d, &xi, S) != ANCF_OK &&
                 T->strains(d, e0, &xi, &eps, &dens) != ANCF_OK);
}

int main(void) {
  int failures = 0;
  const ancf_element_type *T = ancf_element_type_find("truss");
  if (!T) {
    fprintf(stderr, "FAIL: no element type 'truss' in the registry\n");
    return 1;
  }
  check_true(&failures, "element type: 2 nodes x 3 coordinates, a line",
             T->nodes == 2 && T->coords_per_node == 3 && T->ndof == NDOF &&
                 T->dim == 1 && T->kind == ANCF_ELEMENT_LINE);
  void *d = malloc(T->data_size);
  if (!d)
    return 3;
  /* a bar of length 1.3 along a skew direction */
  const double e0[NDOF] = {0.2, -0.1, 0.4, 0.2 + 0.6, -0.1 + 1.1, 0.4 + 0.3};
  const double L0 = sqrt(0.36 + 1.21 + 0.09);
  ancf_error err;
  if (T->init_reference(d, e0, &params, &err) != ANCF_OK) {
    fprintf(stderr, "FAIL: init_reference: %s\n", err.message);
    return 1;
  }
  printf("truss element: ndof %d, data_size %zu bytes, L0 %.6g\n", T->ndof,
         T->data_size, L0);
  test_fd(T, d, e0, L0, &failures);
  test_rigid(T, d, e0, L0, &failures);
  test_closed_form(T, d, e0, L0, &failures);
  test_mass(T, d, e0, L0, &failures);
  test_bad_input(T, d, e0, &failures);
  free(d);
  printf("%s: %d failure(s)\n", failures ? "FAIL" : "PASS", failures);
  return failures ? 1 : 0;
}
