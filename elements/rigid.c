/* rigid.c - a rigid body in natural coordinates: one node of 12
 * coordinates, the position r of the body's origin and the three unit
 * vectors a, b, c of its frame (the columns of its rotation matrix),
 *   e = [r, a, b, c],  x(X) = r + X1 a + X2 b + X3 c
 * for the material point X of body-frame coordinates (X1, X2, X3)
 * (Garcia de Jalon & Bayo, Kinematic and Dynamic Simulation of Multibody
 * Systems, Springer 1994, ch. 3; the "point plus three unit vectors" form).
 *
 * What it computes
 *   The kinetic energy T = 1/2 Int |dx/dt|^2 dm = 1/2 e'^T M e' with the
 *   constant mass matrix M = Ms (x) I3,
 *     Ms = [[m, m c^T], [m c, J]]   (4 x 4 over the blocks r, a, b, c),
 *   c the centre of mass and J = Int X X^T dm the second moments about the
 *   origin, both in the body frame; the gravity force Q = Int g . dx/de dm
 *   = [m g; m c1 g; m c2 g; m c3 g]. No strain energy: the body is rigid
 *   because its frame stays orthonormal, which the six normalisation
 *   constraints (constraints/rigid_frame.c) impose, rows like any joint's.
 *
 * Choices
 *   - Natural coordinates rather than a point and Euler parameters: the
 *     mass matrix stays constant, as the beams' and shells' are (the
 *     engine's solvers assume it), the joints to ANCF nodes and to other
 *     bodies are polynomial (a point of the body is linear in e, an axis
 *     direction too), and there is no singular parametrisation. The price
 *     is 12 coordinates and 6 constraint rows per body instead of 7 and 1.
 *   - J comes from the inertia tensor I about the centre of mass (the
 *     case file's `inertia`): J = (tr I / 2) 1 - I + m c c^T.
 *
 * Known limits
 *   Ms must be positive definite: every principal moment of inertia
 *   smaller than the sum of the other two (a body with volume); a slender
 *   rod needs a small axial moment (init_reference refuses otherwise).
 */
#include <math.h>
#include <stddef.h>
#include <string.h>

#include "elements/element.h"

#define RIGID_NDOF 12

typedef struct rigid_data {
  double Ms[16];   /* [[m, m c^T], [m c, J]], column-major 4 x 4      */
  double size;     /* drawing length along a                          */
} rigid_data;

/* Cholesky of the 4 x 4 Ms: 1 if positive definite. */
static int rigid_positive(const double *A) {
  double L[16] = {0};
  for (int j = 0; j < 4; ++j) {
    double d = A[j + 4 * j];
    for (int k = 0; k < j; ++k)
      d -= L[j + 4 * k] * L[j + 4 * k];
    if (!(d > 1e-14 * A[0] * (1.0 + A[5] + A[10] + A[15])))
      return 0;
    L[j + 4 * j] = sqrt(d);
    for (int i = j + 1; i < 4; ++i) {
      double s = A[i + 4 * j];
      for (int k = 0; k < j; ++k)
        s -= L[i + 4 * k] * L[j + 4 * k];
      L[i + 4 * j] = s / L[j + 4 * j];
    }
  }
  return 1;
}

static int rigid_init_reference(void *data, const double *e0,
                                const ancf_element_params *p,
                                ancf_error *err) {
  rigid_data *d = data;
  memset(d, 0, sizeof *d);
  for (int i = 0; i < RIGID_NDOF; ++i)
    if (!isfinite(e0[i]))
      return ancf_fail(err, ANCF_ERR_INPUT,
                       "rigid body: reference coordinate %d is not finite", i);
  if (!(p->mass > 0.0 && isfinite(p->mass)))
    return ancf_fail(err, ANCF_ERR_INPUT,
                     "rigid body: the mass must be > 0, got %g", p->mass);
  d->Ms[0] = p->mass;
  for (int i = 0; i < 3; ++i) {
    d->Ms[1 + i] = d->Ms[4 * (1 + i)] = p->mass * p->center[i];
    for (int j = 0; j < 3; ++j)
      d->Ms[(1 + i) + 4 * (1 + j)] = p->second_moment[3 * i + j];
  }
  if (!rigid_positive(d->Ms))
    return ancf_fail(err, ANCF_ERR_INPUT,
                     "rigid body: its mass matrix is not positive definite: "
                     "every principal moment of inertia must be smaller than "
                     "the sum of the other two (give a slender rod a small "
                     "moment about its axis)");
  d->size = p->size > 0.0 ? p->size : 1.0;
  return ANCF_OK;
}

static int rigid_energy(const void *data, const double *e, double *U) {
  (void)data;
  (void)e;
  *U = 0.0;
  return ANCF_OK;
}

static int rigid_elastic_force(const void *data, const double *e, double *f) {
  (void)data;
  (void)e;
  memset(f, 0, RIGID_NDOF * sizeof *f);
  return ANCF_OK;
}

static int rigid_elastic_jacobian(const void *data, const double *e,
                                  double *f, double *K) {
  (void)data;
  (void)e;
  if (f)
    memset(f, 0, RIGID_NDOF * sizeof *f);
  memset(K, 0, RIGID_NDOF * RIGID_NDOF * sizeof *K);
  return ANCF_OK;
}

/* M = Ms (x) I3 */
static void rigid_mass(const void *data, double *M) {
  const rigid_data *d = data;
  memset(M, 0, RIGID_NDOF * RIGID_NDOF * sizeof *M);
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j)
      for (int k = 0; k < 3; ++k)
        M[(3 * i + k) + RIGID_NDOF * (3 * j + k)] = d->Ms[i + 4 * j];
}

/* Q = [m g; m c g] = first column of Ms (x) g */
static void rigid_gravity(const void *data, const double g[3], double *f) {
  const rigid_data *d = data;
  for (int i = 0; i < 4; ++i)
    for (int k = 0; k < 3; ++k)
      f[3 * i + k] = d->Ms[i] * g[k];
}

/* For output: a segment from the origin along a, of the body's size. */
static void rigid_position(const void *data, const double *e, const double *xi,
                           double r[3]) {
  const rigid_data *d = data;
  for (int k = 0; k < 3; ++k)
    r[k] = e[k] + xi[0] * d->size * e[3 + k];
}

/* x(X) = r + X1 a + X2 b + X3 c */
static int rigid_material_point(const void *data, const double *xi,
                                double *S) {
  (void)data;
  S[0] = 1.0;
  S[1] = xi[0];
  S[2] = xi[1];
  S[3] = xi[2];
  return isfinite(xi[0]) && isfinite(xi[1]) && isfinite(xi[2])
             ? ANCF_OK
             : ANCF_ERR_INPUT;
}

const ancf_element_type ancf_rigid_element = {
    .name = "rigid",
    .kind = ANCF_ELEMENT_RIGID,
    .dim = 3,
    .output_cell = ANCF_CELL_LINE, /* a segment along its first axis */
    .params = NULL, /* its keys (mass properties, frame) are the rigid_body
                       body type's: it has no other body type */
    .set_params = NULL,
    .thickness = NULL,
    .nodes = 1,
    .coords_per_node = RIGID_NDOF,
    .ndof = RIGID_NDOF,
    .data_size = sizeof(rigid_data),
    .init_reference = rigid_init_reference,
    .energy = rigid_energy,
    .elastic_force = rigid_elastic_force,
    .elastic_jacobian = rigid_elastic_jacobian,
    .mass = rigid_mass,
    .gravity = rigid_gravity,
    .position = rigid_position,
    .material_point = rigid_material_point,
    .strains = NULL, /* a rigid body has no strains */
    .nstrains = 0,
    .strain_names = NULL,
};
