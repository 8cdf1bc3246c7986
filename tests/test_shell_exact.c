/* test_shell_exact.c - checks of `bending: exact` of the thin shell element
 * (elements/shell_exact.c): the curvature change sym(U^-1 beta) - beta0, the
 * rotation of the normal per unit reference length, with the paper's
 * Green-Lagrange membrane strain.
 *
 * Reference values: central differences of the element's own energy and
 * force; the closed-form energy of a homogeneous deformation (constant
 * strain patch) and of a flat plate stretched by lambda and wrapped onto a
 * cylinder of radius rho (membrane t A E/2 ((lambda^2 - 1)/2)^2, bending
 * t^3/24 E A (lambda/rho)^2 for nu = 0: the normal turns by lambda/rho per
 * unit reference length), and the paper measure (elements/shell.c), which
 * the exact one must equal on unstretched states and approach to first
 * order at small strain.
 *
 * Checks (each prints its numbers and can fail):
 *   1. force = central FD of the energy and Jacobian = central FD of the
 *      force (step 1e-5 of the element size for positions and of 1 for the
 *      gradients; relative error in the Frobenius norm <= 1e-8) at random
 *      large-deformation states: a smooth map that stretches by 0.7..1.4,
 *      shears, rolls onto a cylinder of radius 0.6..3 element sizes and
 *      turns by 90..180 degrees, plus 2% nodal noise; flat rectangle,
 *      parallelogram and cylindrical references; t = 0.01 and 0.3.
 *   2. rigid motion (2.5 rad + translation): energy (1e-12), f and K rotate.
 *   3. reference state stress free; constant membrane strain patch exact
 *      with zero bending energy.
 *   4. stretched cylinder: the energy of the closed form (both parts), and
 *      the strains op (curvature_11 = lambda/rho; density integrates to U).
 *   5. the two measures agree on unstretched bending and to first order in
 *      the strain.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "elements/dense.h"
#include "elements/element.h"

extern const ancf_element_type ancf_shell_element;
static const ancf_element_type *const shell = &ancf_shell_element;

#include "test_util.h"

#define NDOF 36

typedef struct fixture {
  const char *name;
  double e0[NDOF];
  double size; /* a length of the element: FD step and noise scale */
} fixture;

/* Reference surfaces of (u, v): kind 0 flat, 1 cylinder of radius R about
 * the y axis (u arc length). */
static void surface(int kind, double R, double u, double v, double r[3],
                    double ru[3], double rv[3]) {
  if (kind == 0) {
    r[0] = u, r[1] = v, r[2] = 0.0;
    ru[0] = 1, ru[1] = 0, ru[2] = 0;
  } else {
    r[0] = R * sin(u / R), r[1] = v, r[2] = R * (1.0 - cos(u / R));
    ru[0] = cos(u / R), ru[1] = 0, ru[2] = sin(u / R);
  }
  rv[0] = 0, rv[1] = 1, rv[2] = 0;
}

/* Nodes at P, P+A, P+A+B, P+B of the (u, v) plane mapped by surface(),
 * unit edge tangents as gradients. */
static void make_fixture(fixture *fx, const char *name, int kind, double R,
                         const double A[2], const double B[2]) {
  const double cu[4] = {0, 1, 1, 0}, cv[4] = {0, 0, 1, 1};
  const double la = hypot(A[0], A[1]), lb = hypot(B[0], B[1]);
  fx->name = name;
  fx->size = sqrt(la * lb);
  for (int k = 0; k < 4; ++k) {
    double u = 0.05 + cu[k] * A[0] + cv[k] * B[0];
    double v = -0.02 + cu[k] * A[1] + cv[k] * B[1];
    double r[3], ru[3], rv[3];
    surface(kind, R, u, v, r, ru, rv);
    for (int j = 0; j < 3; ++j) {
      fx->e0[9 * k + j] = r[j];
      fx->e0[9 * k + 3 + j] = (ru[j] * A[0] + rv[j] * A[1]) / la;
      fx->e0[9 * k + 6 + j] = (ru[j] * B[0] + rv[j] * B[1]) / lb;
    }
  }
}

/* Nodal coordinates of the deformed reference (test_util.h's map). */
static void deformed_state(const shell_deformation *m, const double *e0,
                           double *e) {
  for (int k = 0; k < 4; ++k) shell_deform_node(m, e0 + 9 * k, e + 9 * k);
}

static void large_state(prng *g, const fixture *fx, double *e) {
  shell_deformation m;
  shell_random_deformation(g, fx->size, &m);
  deformed_state(&m, fx->e0, e);
  for (int i = 0; i < NDOF; ++i)
    e[i] += 0.02 * ((i % 9) < 3 ? fx->size : 1.0) * prng_uniform(g);
}

static double fd_force_error(const void *data, const fixture *fx,
                             const double *e) {
  double f[NDOF], fd[NDOF], ep[NDOF];
  shell->elastic_force(data, e, f);
  for (int i = 0; i < NDOF; ++i) {
    double h = 1e-5 * ((i % 9) < 3 ? fx->size : 1.0), Up, Um;
    memcpy(ep, e, sizeof ep);
    ep[i] = e[i] + h;
    shell->energy(data, ep, &Up);
    ep[i] = e[i] - h;
    shell->energy(data, ep, &Um);
    fd[i] = (Up - Um) / (2 * h);
  }
  return diff_norm(f, fd, NDOF) / norm(f, NDOF);
}

static double fd_jacobian_error(const void *data, const fixture *fx,
                                const double *e, double *fj_error) {
  static double K[NDOF * NDOF], Kfd[NDOF * NDOF];
  double f[NDOF], fj[NDOF], fp[NDOF], fm[NDOF], ep[NDOF];
  shell->elastic_force(data, e, f);
  shell->elastic_jacobian(data, e, fj, K);
  *fj_error = diff_norm(f, fj, NDOF) / norm(f, NDOF);
  for (int j = 0; j < NDOF; ++j) {
    double h = 1e-5 * ((j % 9) < 3 ? fx->size : 1.0);
    memcpy(ep, e, sizeof ep);
    ep[j] = e[j] + h;
    shell->elastic_force(data, ep, fp);
    ep[j] = e[j] - h;
    shell->elastic_force(data, ep, fm);
    for (int i = 0; i < NDOF; ++i) Kfd[i + NDOF * j] = (fp[i] - fm[i]) / (2 * h);
  }
  return diff_norm(K, Kfd, NDOF * NDOF) / norm(K, NDOF * NDOF);
}

static void test_fd(const fixture *fx, void *data, int *failures) {
  printf("1. exact: force/Jacobian vs central FD, large deformation (%s)\n",
         fx->name);
  const double thick[2] = {0.01, 0.3};
  prng g = {4242};
  double wf = 0, wj = 0, wfj = 0;
  for (int it = 0; it < 2; ++it) {
    shell_test_init(shell, data, fx->e0, thick[it] * fx->size, 0.3, 1, 0);
    for (int s = 0; s < 6; ++s) {
      double e[NDOF], fj_err;
      large_state(&g, fx, e);
      wf = fmax(wf, fd_force_error(data, fx, e));
      wj = fmax(wj, fd_jacobian_error(data, fx, e, &fj_err));
      wfj = fmax(wfj, fj_err);
    }
  }
  check(failures, "max |f - FD(U)| / |f| (12 states)", wf, 1e-8);
  check(failures, "max |K - FD(f)| / |K| (12 states)", wj, 1e-8);
  check(failures, "force of the Jacobian op = force op", wfj, 1e-13);
}

static void test_rigid(const fixture *fx, void *data, int *failures) {
  printf("2. exact: rigid motion (%s)\n", fx->name);
  shell_test_init(shell, data, fx->e0, 0.05 * fx->size, 0.3, 1, 0);
  prng g = {777};
  double e[NDOF], eq[NDOF], f[NDOF], fq[NDOF], Qf[NDOF];
  static double K[NDOF * NDOF], Kq[NDOF * NDOF], QKQ[NDOF * NDOF];
  large_state(&g, fx, e);
  const double axis[3] = {0.3, -1.0, 0.5}, c[3] = {1.5, -2.0, 0.7};
  double Q[9];
  rotation(axis, 2.5, Q);
  turn_blocks(Q, e, NDOF / 3, eq);
  for (int b = 0; b < NDOF / 3; b += 3) /* the nodes' positions move by c */
    for (int i = 0; i < 3; ++i) eq[3 * b + i] += c[i];
  double U, Uq;
  shell->energy(data, e, &U);
  shell->energy(data, eq, &Uq);
  shell->elastic_jacobian(data, e, f, K);
  shell->elastic_jacobian(data, eq, fq, Kq);
  turn_blocks(Q, f, NDOF / 3, Qf);
  for (int cb = 0; cb < NDOF; ++cb) /* QKQ = blockdiag(Q) K blockdiag(Q)^T */
    for (int r = 0; r < NDOF; ++r) {
      double v = 0.0;
      for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j)
          v += Q[3 * (r % 3) + i] *
               K[(3 * (r / 3) + i) + NDOF * (3 * (cb / 3) + j)] *
               Q[3 * (cb % 3) + j];
      QKQ[r + NDOF * cb] = v;
    }
  check(failures, "|U(Qe + c) - U(e)| / U", fabs(Uq - U) / U, 1e-12);
  check(failures, "|f(Qe + c) - Q f(e)| / |f|",
        diff_norm(fq, Qf, NDOF) / norm(f, NDOF), 1e-12);
  check(failures, "|K(Qe + c) - Q K Q^T| / |K|",
        diff_norm(Kq, QKQ, NDOF * NDOF) / norm(K, NDOF * NDOF), 1e-12);
}

/* Energy of the membrane (t) and bending (t^3) parts from two thicknesses. */
static void energy_parts(void *data, const double *e0, const double *e,
                         double nu, int exact, double *Um, double *Ub) {
  double U1, U2;
  const double t1 = 0.01, t2 = 0.02;
  shell_test_init(shell, data, e0, t1, nu, exact, 0);
  shell->energy(data, e, &U1);
  shell_test_init(shell, data, e0, t2, nu, exact, 0);
  shell->energy(data, e, &U2);
  /* U = t Um + t^3 Ub */
  *Ub = (U2 / t2 - U1 / t1) / (t2 * t2 - t1 * t1);
  *Um = U1 / t1 - t1 * t1 * *Ub;
}

static void test_patch(const fixture *fx, void *data, int *failures) {
  printf("3. exact: reference stress free, constant strain patch (%s)\n",
         fx->name);
  double U, f[NDOF], e[NDOF];
  shell_test_init(shell, data, fx->e0, 0.05, 0.3, 1, 0);
  shell->energy(data, fx->e0, &U);
  shell->elastic_force(data, fx->e0, f);
  check(failures, "reference: |U| + |f|", fabs(U) + norm(f, NDOF), 1e-14);
  /* r = F X (flat references only): a homogeneous stretch and shear */
  const double F[9] = {1.3, 0.4, 0.0, -0.2, 0.8, 0.0, 0.1, 0.3, 1.0};
  for (int b = 0; b < NDOF / 3; ++b)
    for (int i = 0; i < 3; ++i) {
      double v = 0.0;
      for (int j = 0; j < 3; ++j) v += F[3 * i + j] * fx->e0[3 * b + j];
      e[3 * b + i] = v;
    }
  /* Green-Lagrange strain in the (x, y) plane; area of the element */
  double C[4];
  for (int a = 0; a < 2; ++a)
    for (int b = 0; b < 2; ++b)
      C[2 * a + b] = F[a] * F[b] + F[3 + a] * F[3 + b] + F[6 + a] * F[6 + b];
  const double ex = 0.5 * (C[0] - 1), ey = 0.5 * (C[3] - 1), gxy = C[1];
  const double *X = fx->e0;
  double d1[3], d2[3], n[3];
  for (int k = 0; k < 3; ++k) {
    d1[k] = X[9 + k] - X[k];
    d2[k] = X[27 + k] - X[k];
  }
  ancf_cross3(d1, d2, n);
  const double area = norm(n, 3), nu = 0.3, Dp = 2.0e3 / (1 - nu * nu);
  const double ws = Dp * (ex * ex + ey * ey + 2 * nu * ex * ey +
                          0.5 * (1 - nu) * gxy * gxy);
  double Um, Ub;
  energy_parts(data, fx->e0, e, nu, 1, &Um, &Ub);
  check(failures, "membrane energy = t A/2 eps D eps (relative)",
        fabs(Um - 0.5 * area * ws) / (0.5 * area * ws), 1e-12);
  check(failures, "bending energy (relative to membrane)",
        fabs(Ub) / (0.5 * area * ws), 1e-12);
}

/* Flat rectangle a x b at the origin stretched by lambda along x and
 * wrapped onto radius rho: nodal coordinates. */
static void stretched_cylinder(const double *e0, double lambda, double rho,
                               double *e) {
  shell_deformation m = {lambda, 1.0, 0.0, rho, {1, 0, 0, 0, 1, 0, 0, 0, 1},
                   {0, 0, 0}};
  deformed_state(&m, e0, e);
}

static void test_cylinder(void *data, int *failures) {
  printf("4. exact: flat rectangle stretched and wrapped onto a cylinder\n");
  fixture fx;
  const double A[2] = {0.1, 0.0}, B[2] = {0.0, 0.08};
  make_fixture(&fx, "rectangle 0.1 x 0.08", 0, 0.0, A, B);
  const double lambda = 1.2, rho = 1.0, area = 0.1 * 0.08, E = 2.0e3;
  double e[NDOF], Um, Ub;
  stretched_cylinder(fx.e0, lambda, rho, e);
  energy_parts(data, fx.e0, e, 0.0, 1, &Um, &Ub);
  const double eps = 0.5 * (lambda * lambda - 1.0);
  const double Um_ref = 0.5 * E * area * eps * eps;
  const double Ub_ref = E / 24.0 * area * pow(lambda / rho, 2);
  printf("     membrane %.10e (closed form %.10e), bending %.10e (%.10e)\n",
         Um, Um_ref, Ub, Ub_ref);
  check(failures, "membrane energy vs t A E/2 ((l^2 - 1)/2)^2",
        fabs(Um - Um_ref) / Um_ref, 1e-5);
  check(failures, "bending energy vs t^3/24 E A (lambda/rho)^2",
        fabs(Ub - Ub_ref) / Ub_ref, 1e-5);
  double Ump, Ubp;
  energy_parts(data, fx.e0, e, 0.0, 0, &Ump, &Ubp);
  printf("     paper: bending %.10e = lambda^2 x exact's closed form "
         "(ratio %.6f)\n", Ubp, Ubp / Ub_ref);
  check(failures, "paper bending energy vs t^3/24 E A (lambda^2/rho)^2",
        fabs(Ubp - Ub_ref * lambda * lambda) / (Ub_ref * lambda * lambda),
        1e-5);
  /* strains op: curvature_11 = lambda/rho at the centre; the density
   * integrates (3x3 Gauss) to the energy */
  shell_test_init(shell, data, fx.e0, 0.01, 0.0, 1, 0);
  double out[6], dens, U, xi[2] = {0.5, 0.5};
  shell->strains(data, e, xi, out, &dens);
  /* pointwise, the cubic's own error (lambda a/rho)^2/24 = 6e-4 remains */
  check(failures, "strains: curvature_11 = lambda/rho (pointwise)",
        fabs(out[3] - lambda / rho) / (lambda / rho), 2e-3);
  check(failures, "strains: membrane_strain_11 = (lambda^2 - 1)/2",
        fabs(out[0] - eps) / eps, 1e-5);
  const double gx[3] = {0.5 - sqrt(0.15), 0.5, 0.5 + sqrt(0.15)};
  const double gw[3] = {5.0 / 18, 8.0 / 18, 5.0 / 18};
  double sum = 0.0;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      double x2[2] = {gx[i], gx[j]};
      shell->strains(data, e, x2, out, &dens);
      sum += gw[i] * gw[j] * dens * area;
    }
  shell->energy(data, e, &U);
  check(failures, "strains: Int density dA0 = energy", fabs(sum - U) / U,
        1e-12);
}

static void test_agreement(const fixture *fx, void *data, int *failures) {
  printf("5. exact vs paper (%s)\n", fx->name);
  prng g = {99};
  double e[NDOF], Up, Ux, worst = 0.0;
  /* unstretched bending: a rigid rotation of a cylindrical wrap */
  shell_deformation m = {1.0, 1.0, 0.0, 2.0 * fx->size, {0}, {0.1, 0.2, 0.3}};
  const double axis[3] = {1.0, 2.0, 0.5};
  rotation(axis, 1.7, m.Q);
  deformed_state(&m, fx->e0, e);
  shell_test_init(shell, data, fx->e0, 0.02 * fx->size, 0.3, 0, 0);
  shell->energy(data, e, &Up);
  shell_test_init(shell, data, fx->e0, 0.02 * fx->size, 0.3, 1, 0);
  shell->energy(data, e, &Ux);
  printf("     unstretched wrap: paper %.10e, exact %.10e\n", Up, Ux);
  const double wrap = fabs(Ux - Up) / Up;
  /* small strain: the difference is of higher order */
  for (int k = 0; k < 2; ++k) {
    const double amp = k == 0 ? 1e-3 : 1e-4;
    for (int i = 0; i < NDOF; ++i)
      e[i] = fx->e0[i] + amp * ((i % 9) < 3 ? fx->size : 1.0) *
                             prng_uniform(&g);
    shell_test_init(shell, data, fx->e0, 0.02 * fx->size, 0.3, 0, 0);
    shell->energy(data, e, &Up);
    shell_test_init(shell, data, fx->e0, 0.02 * fx->size, 0.3, 1, 0);
    shell->energy(data, e, &Ux);
    const double rel = fabs(Ux - Up) / Up;
    printf("     nodal noise %.0e: |U_exact - U_paper| / U = %.3e\n", amp, rel);
    worst = fmax(worst, rel / amp);
  }
  check(failures, "unstretched wrap: |U_exact - U_paper| / U", wrap, 1e-3);
  check(failures, "small strain: |dU| / U per unit noise amplitude", worst,
        10.0);
}

int main(void) {
  int failures = 0;
  static unsigned char data_buf[1 << 16];
  void *data = data_buf;
  if (shell->data_size > sizeof data_buf) {
    fprintf(stderr, "data_size %zu too large\n", shell->data_size);
    return 1;
  }
  fixture fx[3];
  const double A[2] = {0.2, 0.0}, B[2] = {0.0, 0.15}, Bp[2] = {0.09, 0.12};
  const double Ac[2] = {0.5 * acos(-1.0) / 6.0, 0.0}, Bc[2] = {0.0, 0.2};
  make_fixture(&fx[0], "flat rectangle", 0, 0.0, A, B);
  make_fixture(&fx[1], "flat parallelogram", 0, 0.0, A, Bp);
  make_fixture(&fx[2], "cylinder R = 0.5", 1, 0.5, Ac, Bc);
  for (int k = 0; k < 3; ++k) test_fd(&fx[k], data, &failures);
  for (int k = 0; k < 3; ++k) test_rigid(&fx[k], data, &failures);
  for (int k = 0; k < 2; ++k) test_patch(&fx[k], data, &failures);
  test_cylinder(data, &failures);
  for (int k = 0; k < 3; ++k) test_agreement(&fx[k], data, &failures);
  printf("%s: %d failure(s)\n", failures ? "FAIL" : "PASS", failures);
  return failures ? 1 : 0;
}
