/* truss.c - the two-node truss (bar) element: axial stiffness only, nodes of
 * positions alone (3 coordinates, no gradients).
 *
 * What it computes
 *   Strain energy, elastic force f = dU/de, its Jacobian K = df/de, the
 *   consistent mass matrix and the gravity force of a straight bar between
 *   two nodes, with Green's (Green-Lagrange) axial strain and a linear
 *   elastic (St. Venant-Kirchhoff) law: the total-Lagrangian truss of
 *   Crisfield, "Non-linear Finite Element Analysis of Solids and
 *   Structures", Vol. 1 (Wiley 1991), and of Wriggers, "Nonlinear Finite
 *   Element Methods" (Springer 2008); every step is derived here:
 *     e = [r_1, r_2],  d = r_2 - r_1,  D = X_2 - X_1,  L0 = |D|       (1)
 *     r(xi) = (1 - xi) r_1 + xi r_2,  xi in [0, 1]                    (2)
 *     eps = (l^2 - L0^2) / (2 L0^2),  l = |d|                          (3)
 *     U = EA L0 / 2 eps^2                                              (4)
 *   Force, with N = EA eps the axial (second Piola-Kirchhoff) force:
 *     f_2 = -f_1 = (N / L0) d                                          (5)
 *   Jacobian, with Kb = (EA / L0) (eps I + d d^T / L0^2) (the geometric
 *   part N/L0 I and the material part EA/L0^3 d d^T):
 *     K = [[Kb, -Kb], [-Kb, Kb]]                                       (6)
 *   Consistent mass (linear shape functions (2)), per component:
 *     M = rho A L0 / 6 [[2, 1], [1, 2]]                                (7)
 *   Gravity: f_1 = f_2 = rho A L0 / 2 g.                                (8)
 *   U, f and K are polynomials in e (of degree 4, 3, 2): no quadrature, and
 *   they are regular at every state, l = 0 included.
 *
 * Strain measures for output (truss_strains, at any xi in [0, 1])
 *   axial_strain = eps of (3), constant along the element (the name and
 *   the measure are the beam's axial_strain with bending: paper);
 *   density = EA/2 eps^2 per unit reference length: L0 times it is U.
 *
 * Choices
 *   - Green's strain rather than Biot's (l - L0)/L0: U is then a polynomial
 *     in the coordinates (no square root, regular at l = 0), the choice of
 *     the cited texts; the two agree to first order in the strain. The
 *     closed-form check (cases/benchmarks/von_mises_truss.yaml) is exact for
 *     this measure.
 *   - Consistent mass (7), not lumped: the same rule as the beam and shell.
 *   - Keys (a body of `element: truss`): `section:` with A (`{A: a}`, or a
 *     shape; an I given with it is not used). No gauss_points: nothing is
 *     integrated numerically.
 *
 * Known limits
 *   - No bending: a chain of trusses is a mechanism under transverse loads
 *     unless tension or supports hold it (a cable, a pin-jointed frame); its
 *     static solve from an unloaded straight state is singular.
 *   - In compression the Green-strain bar softens: the axial force N d/L0
 *     has its extreme at l = L0 / sqrt(3) and vanishes at l = 0 (a material
 *     instability of the St. Venant-Kirchhoff law at strains no structure
 *     reaches).
 *   - No torsion, no cross-section frame (`kind: tangent` probes at a point
 *     inside it work; at its nodes, which carry no gradients, they do not).
 *
 * Every array argument: e[6], f[6], K[36] and M[36] column-major, S[2]
 * (the two position blocks), xi[1].
 */
#include <math.h>
#include <string.h>

#include "elements/dense.h"
#include "elements/element.h"

#define TRUSS_NODES 2
#define TRUSS_NDOF 6

typedef struct truss_data {
  double length;       /* L0                                              */
  double length2;      /* L0^2, as |D|^2 (the reference has eps = 0)      */
  double axial;        /* EA                                              */
  double mass;         /* rho A L0                                        */
} truss_data;

static int truss_finite(const double *x, int n) {
  for (int i = 0; i < n; ++i)
    if (!isfinite(x[i]))
      return 0;
  return 1;
}

/* d = r_2 - r_1 and eps of Eq. (3) */
static double truss_strain(const truss_data *t, const double *e, double d[3]) {
  for (int k = 0; k < 3; ++k)
    d[k] = e[3 + k] - e[k];
  return (ancf_dot3(d, d) - t->length2) / (2.0 * t->length2);
}

static int truss_init_reference(void *data, const double *e0,
                                const ancf_element_params *p,
                                ancf_error *err) {
  truss_data *t = data;
  if (!(isfinite(p->E) && p->E > 0.0))
    return ancf_fail(err, ANCF_ERR_INPUT,
                     "truss: Young's modulus E = %g must be finite and > 0",
                     p->E);
  if (!(isfinite(p->area) && p->area > 0.0))
    return ancf_fail(err, ANCF_ERR_INPUT,
                     "truss: cross-section area A = %g must be finite and > 0",
                     p->area);
  if (!(isfinite(p->rho) && p->rho >= 0.0))
    return ancf_fail(err, ANCF_ERR_INPUT,
                     "truss: density rho = %g must be finite and >= 0", p->rho);
  double D[3];
  for (int k = 0; k < 3; ++k)
    D[k] = e0[3 + k] - e0[k];
  t->length2 = ancf_dot3(D, D);
  t->length = sqrt(t->length2);
  if (!(t->length > 0.0) || !isfinite(t->length))
    return ancf_fail(err, ANCF_ERR_INPUT,
                     "truss: degenerate reference element: its nodes "
                     "coincide (length %g)",
                     t->length);
  t->axial = p->E * p->area;
  t->mass = p->rho * p->area * t->length;
  return ANCF_OK;
}

/* Eq. (4) */
static int truss_energy(const void *data, const double *e, double *U) {
  const truss_data *t = data;
  double d[3];
  const double eps = truss_strain(t, e, d);
  *U = 0.5 * t->axial * t->length * eps * eps;
  return isfinite(*U) ? ANCF_OK : ANCF_ERR_SOLVE;
}

/* Eq. (5) */
static void truss_force(const truss_data *t, const double d[3], double eps,
                        double *f) {
  const double s = t->axial * eps / t->length;
  for (int k = 0; k < 3; ++k) {
    f[3 + k] = s * d[k];
    f[k] = -s * d[k];
  }
}

static int truss_elastic_force(const void *data, const double *e, double *f) {
  const truss_data *t = data;
  double d[3];
  truss_force(t, d, truss_strain(t, e, d), f);
  return truss_finite(f, TRUSS_NDOF) ? ANCF_OK : ANCF_ERR_SOLVE;
}

/* Eq. (6) */
static int truss_elastic_jacobian(const void *data, const double *e, double *f,
                                  double *K) {
  const truss_data *t = data;
  double d[3];
  const double eps = truss_strain(t, e, d);
  if (f)
    truss_force(t, d, eps, f);
  const double a = t->axial / t->length,
               b = t->axial / (t->length * t->length * t->length);
  for (int j = 0; j < 3; ++j)
    for (int i = 0; i < 3; ++i) {
      const double kb = (i == j ? a * eps : 0.0) + b * d[i] * d[j];
      for (int J = 0; J < 2; ++J)
        for (int I = 0; I < 2; ++I)
          K[(3 * I + i) + TRUSS_NDOF * (3 * J + j)] = I == J ? kb : -kb;
    }
  return truss_finite(K, TRUSS_NDOF * TRUSS_NDOF) &&
                 (!f || truss_finite(f, TRUSS_NDOF))
             ? ANCF_OK
             : ANCF_ERR_SOLVE;
}

/* Eq. (7) */
static void truss_mass(const void *data, double *M) {
  const truss_data *t = data;
  memset(M, 0, TRUSS_NDOF * TRUSS_NDOF * sizeof *M);
  for (int J = 0; J < 2; ++J)
    for (int I = 0; I < 2; ++I)
      for (int k = 0; k < 3; ++k)
        M[(3 * I + k) + TRUSS_NDOF * (3 * J + k)] =
            t->mass / 6.0 * (I == J ? 2.0 : 1.0);
}

/* Eq. (8) */
static void truss_gravity(const void *data, const double g[3], double *f) {
  const truss_data *t = data;
  for (int k = 0; k < 3; ++k)
    f[k] = f[3 + k] = 0.5 * t->mass * g[k];
}

/* Eq. (2) */
static void truss_position(const void *data, const double *e, const double *xi,
                           double r[3]) {
  (void)data;
  for (int k = 0; k < 3; ++k)
    r[k] = (1.0 - xi[0]) * e[k] + xi[0] * e[3 + k];
}

static int truss_material_point(const void *data, const double *xi,
                                double *S) {
  (void)data;
  if (!(xi[0] >= 0.0 && xi[0] <= 1.0))
    return ANCF_ERR_INPUT;
  S[0] = 1.0 - xi[0];
  S[1] = xi[0];
  return ANCF_OK;
}

static const char *const truss_strain_names[] = {"axial_strain"};

static int truss_strains(const void *data, const double *e, const double *xi,
                         double *out, double *density) {
  const truss_data *t = data;
  double d[3];
  if (!(xi[0] >= 0.0 && xi[0] <= 1.0))
    return ANCF_ERR_INPUT;
  out[0] = truss_strain(t, e, d);
  *density = 0.5 * t->axial * out[0] * out[0];
  return isfinite(*density) ? ANCF_OK : ANCF_ERR_SOLVE;
}

/* Its keys in a body block: the section (A). */
enum { TRUSS_SECTION };
static const ancf_param truss_params[] = {
    {"section", ANCF_PARAM_SECTION, 1}, {NULL, 0, 0}};

static int truss_set_params(const ancf_param_value *v, ancf_element_params *p,
                            int *bad, ancf_error *err) {
  (void)err;
  *bad = TRUSS_SECTION;
  p->area = v[TRUSS_SECTION].numbers[0];
  p->radius = v[TRUSS_SECTION].numbers[2];
  return ANCF_OK;
}

const ancf_element_type ancf_truss_element = {
    .name = "truss",
    .kind = ANCF_ELEMENT_LINE,
    .dim = 1,
    .nodes = TRUSS_NODES,
    .coords_per_node = TRUSS_NDOF / TRUSS_NODES,
    .ndof = TRUSS_NDOF,
    .data_size = sizeof(truss_data),
    .output_cell = ANCF_CELL_LINE,
    .params = truss_params,
    .set_params = truss_set_params,
    .thickness = NULL, /* no thin-body model: a bar is its axis */
    .init_reference = truss_init_reference,
    .energy = truss_energy,
    .elastic_force = truss_elastic_force,
    .elastic_jacobian = truss_elastic_jacobian,
    .mass = truss_mass,
    .gravity = truss_gravity,
    .edge_load = NULL,
    .position = truss_position,
    .material_point = truss_material_point,
    .strains = truss_strains,
    .nstrains = 1,
    .strain_names = truss_strain_names,
};
