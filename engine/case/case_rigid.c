/* case_rigid.c - a `type: rigid_body` body (docs/case-format.md, "Rigid
 * bodies"; the element is elements/rigid.c): its mass properties (mass,
 * centre of mass and inertia tensor, or a shape with a density) and its
 * initial frame, read into the element parameters and a one-node mesh. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "engine/case/case_loader.h"
#include "engine/case/mesh.h"

/* Body-frame mass properties: m, c, the inertia I about c (row-major). */
typedef struct rigid_props {
  double mass, center[3], inertia[9], size;
} rigid_props;

/* inertia: [Ixx, Iyy, Izz] (principal, body axes) or a 3 x 3 list. */
static int read_inertia(loader *L, cnode *v, double I[9]) {
  memset(I, 0, 9 * sizeof *I);
  if (v->kind == CN_SEQ && v->n == 3 && v->items[0]->kind == CN_SCALAR) {
    for (int i = 0; i < 3; i++)
      ANCF_CALL(case_read_number(L, v->items[i], &I[4 * i]));
  } else if (v->kind == CN_SEQ && v->n == 3) {
    for (int i = 0; i < 3; i++) {
      double row[3];
      ANCF_CALL(case_read_vec3(L, v->items[i], "a row of inertia", row));
      memcpy(I + 3 * i, row, sizeof row);
    }
    for (int i = 0; i < 3; i++)
      for (int j = 0; j < i; j++)
        if (fabs(I[3 * i + j] - I[3 * j + i]) >
            1e-12 * (fabs(I[0]) + fabs(I[4]) + fabs(I[8])))
          return ancf_fail(L->err, ANCF_ERR_INPUT,
                           "%s: the inertia tensor must be symmetric",
                           case_where(L, v));
  } else {
    return ancf_fail(L->err, ANCF_ERR_INPUT,
                     "%s: inertia must be [Ixx, Iyy, Izz] (principal, about "
                     "the centre of mass, in the body axes) or a 3 x 3 "
                     "list",
                     case_where(L, v));
  }
  for (int i = 0; i < 3; i++)
    if (!(I[4 * i] > 0.0))
      return ancf_fail(L->err, ANCF_ERR_INPUT,
                       "%s: the moments of inertia must be > 0",
                       case_where(L, v));
  return ANCF_OK;
}

/* shape: {box: [lx, ly, lz]} | {cylinder: {radius, length, axis}} |
 * {sphere: radius}, homogeneous, centred on the body's origin. */
static int read_shape(loader *L, cnode *s, double rho, rigid_props *P) {
  cnode *v;
  memset(P->inertia, 0, sizeof P->inertia);
  ANCF_CALL(case_expect_kind(L, s, CN_MAP, "shape"));
  if ((v = cn_get(s, "box"))) {
    double l[3];
    ANCF_CALL(case_read_vec3(L, v, "box", l));
    for (int i = 0; i < 3; i++)
      if (!(l[i] > 0.0))
        return ancf_fail(L->err, ANCF_ERR_INPUT,
                         "%s: the box's sides must be > 0", case_where(L, v));
    P->mass = rho * l[0] * l[1] * l[2];
    P->inertia[0] = P->mass * (l[1] * l[1] + l[2] * l[2]) / 12.0;
    P->inertia[4] = P->mass * (l[0] * l[0] + l[2] * l[2]) / 12.0;
    P->inertia[8] = P->mass * (l[0] * l[0] + l[1] * l[1]) / 12.0;
    P->size = fmax(l[0], fmax(l[1], l[2]));
  } else if ((v = cn_get(s, "cylinder"))) {
    cnode *r, *h, *ax = NULL;
    double R, H;
    ANCF_CALL(case_expect_kind(L, v, CN_MAP, "cylinder"));
    ANCF_CALL(case_need(L, v, "radius", "a cylinder", &r));
    ANCF_CALL(case_read_positive(L, r, "radius", &R));
    ANCF_CALL(case_need(L, v, "length", "a cylinder", &h));
    ANCF_CALL(case_read_positive(L, h, "length", &H));
    int axis = 0; /* along the body's x axis unless axis: y | z */
    if ((ax = cn_get(v, "axis"))) {
      ANCF_CALL(case_expect_kind(L, ax, CN_SCALAR, "axis"));
      axis = strcmp(ax->scalar, "x") == 0   ? 0
             : strcmp(ax->scalar, "y") == 0 ? 1
             : strcmp(ax->scalar, "z") == 0 ? 2
                                            : -1;
      if (axis < 0)
        return ancf_fail(L->err, ANCF_ERR_INPUT,
                         "%s: axis must be x, y or z (of the body frame)",
                         case_where(L, ax));
    }
    ANCF_CALL(cn_check_unused(v, "a cylinder", "radius, length, axis",
                              L->err));
    P->mass = rho * M_PI * R * R * H;
    for (int i = 0; i < 3; i++)
      P->inertia[4 * i] = i == axis ? P->mass * R * R / 2.0
                                    : P->mass * (3.0 * R * R + H * H) / 12.0;
    P->size = fmax(H, 2.0 * R);
  } else if ((v = cn_get(s, "sphere"))) {
    double R;
    ANCF_CALL(case_read_positive(L, v, "sphere (its radius)", &R));
    P->mass = rho * 4.0 / 3.0 * M_PI * R * R * R;
    for (int i = 0; i < 3; i++)
      P->inertia[4 * i] = 0.4 * P->mass * R * R;
    P->size = 2.0 * R;
  } else {
    return ancf_fail(L->err, ANCF_ERR_INPUT,
                     "%s: shape must be {box: [lx, ly, lz]}, {cylinder: "
                     "{radius, length, axis}} or {sphere: radius}",
                     case_where(L, s));
  }
  memset(P->center, 0, sizeof P->center);
  return cn_check_unused(s, "a shape", "box, cylinder, sphere", L->err);
}

/* mass + inertia (+ center_of_mass), or shape + density (or the material's
 * rho). */
static int read_mass_properties(loader *L, cnode *b, const case_material *mat,
                                rigid_props *P) {
  cnode *v, *shape = cn_get(b, "shape");
  memset(P, 0, sizeof *P);
  if (shape) {
    double rho = mat && mat->has_rho ? mat->rho : 0.0;
    if ((v = cn_get(b, "density")))
      ANCF_CALL(case_read_positive(L, v, "density", &rho));
    if (!(rho > 0.0))
      return ancf_fail(L->err, ANCF_ERR_INPUT,
                       "%s: a rigid body with a shape needs density: (or a "
                       "material with rho)",
                       case_where(L, shape));
    if (cn_get(b, "mass") || cn_get(b, "inertia"))
      return ancf_fail(L->err, ANCF_ERR_INPUT,
                       "%s: give shape and density, or mass and inertia, not "
                       "both",
                       case_where(L, shape));
    return read_shape(L, shape, rho, P);
  }
  ANCF_CALL(case_need(L, b, "mass", "a rigid body (or shape: and density:)",
                      &v));
  ANCF_CALL(case_read_positive(L, v, "mass", &P->mass));
  ANCF_CALL(case_need(L, b, "inertia", "a rigid body", &v));
  ANCF_CALL(read_inertia(L, v, P->inertia));
  if ((v = cn_get(b, "center_of_mass")))
    ANCF_CALL(case_read_vec3(L, v, "center_of_mass", P->center));
  double tr = P->inertia[0] + P->inertia[4] + P->inertia[8];
  P->size = sqrt(tr / P->mass); /* ~ the radius of gyration */
  return ANCF_OK;
}

/* The initial frame: axes: [a, b] (c = a x b) or rotation: {axis, angle_deg}
 * (default: the world axes). axes[9] = a, b, c. */
static int read_frame(loader *L, cnode *b, double axes[9]) {
  static const double I[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1};
  memcpy(axes, I, sizeof I);
  cnode *ax = cn_get(b, "axes"), *rot = cn_get(b, "rotation");
  if (ax && rot)
    return ancf_fail(L->err, ANCF_ERR_INPUT,
                     "%s: give axes: or rotation:, not both", case_where(L, rot));
  if (ax) {
    if (ax->kind != CN_SEQ || ax->n != 2)
      return ancf_fail(L->err, ANCF_ERR_INPUT,
                       "%s: axes must be [a, b], the body's x and y axes in "
                       "world coordinates (z = a x b)",
                       case_where(L, ax));
    ANCF_CALL(case_read_vec3(L, ax->items[0], "axis a", axes));
    ANCF_CALL(case_read_vec3(L, ax->items[1], "axis b", axes + 3));
    double *a = axes, *bb = axes + 3;
    double na = sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]);
    double nb = sqrt(bb[0] * bb[0] + bb[1] * bb[1] + bb[2] * bb[2]);
    double ab = a[0] * bb[0] + a[1] * bb[1] + a[2] * bb[2];
    if (!(fabs(na - 1.0) < 1e-9 && fabs(nb - 1.0) < 1e-9 && fabs(ab) < 1e-9))
      return ancf_fail(L->err, ANCF_ERR_INPUT,
                       "%s: the axes must be orthonormal (|a| = %.12g, |b| = "
                       "%.12g, a.b = %.3g)",
                       case_where(L, ax), na, nb, ab);
  } else if (rot) {
    cnode *v;
    double k[3], ang;
    ANCF_CALL(case_expect_kind(L, rot, CN_MAP, "rotation"));
    ANCF_CALL(case_need(L, rot, "axis", "a rotation", &v));
    ANCF_CALL(case_read_vec3(L, v, "axis", k));
    double nk = sqrt(k[0] * k[0] + k[1] * k[1] + k[2] * k[2]);
    if (!(nk > 0.0))
      return ancf_fail(L->err, ANCF_ERR_INPUT, "%s: a zero rotation axis",
                       case_where(L, v));
    ANCF_CALL(case_need(L, rot, "angle_deg", "a rotation", &v));
    ANCF_CALL(case_read_number(L, v, &ang));
    ANCF_CALL(cn_check_unused(rot, "a rotation", "axis, angle_deg", L->err));
    double th = ang * M_PI / 180.0, c = cos(th), s = sin(th);
    for (int i = 0; i < 3; i++)
      k[i] /= nk;
    for (int col = 0; col < 3; col++) /* Rodrigues: R e_col */
      for (int i = 0; i < 3; i++) {
        double kxe = (i == 0   ? (col == 2 ? k[1] : col == 1 ? -k[2] : 0)
                      : i == 1 ? (col == 0 ? k[2] : col == 2 ? -k[0] : 0)
                               : (col == 1 ? k[0] : col == 0 ? -k[1] : 0));
        axes[3 * col + i] = c * I[3 * col + i] + s * kxe +
                            (1.0 - c) * k[i] * k[col];
      }
  }
  double *a = axes, *bb = axes + 3, *cc = axes + 6;
  cc[0] = a[1] * bb[2] - a[2] * bb[1];
  cc[1] = a[2] * bb[0] - a[0] * bb[2];
  cc[2] = a[0] * bb[1] - a[1] * bb[0];
  return ANCF_OK;
}

int case_mesh_rigid_body(loader *L, cnode *b, const ancf_body *body,
                         const case_material *mat, ancf_element_params *p,
                         ancf_mesh *mesh) {
  rigid_props P;
  double origin[3] = {0, 0, 0}, axes[9];
  cnode *v;
  ANCF_CALL(read_mass_properties(L, b, mat, &P));
  if ((v = cn_get(b, "origin")))
    ANCF_CALL(case_read_vec3(L, v, "origin", origin));
  ANCF_CALL(read_frame(L, b, axes));
  if ((v = cn_get(b, "size")))
    ANCF_CALL(case_read_positive(L, v, "size", &P.size));
  /* its keys are checked by the loader (case_bodies.c, the body-type
   * table) */
  /* J = Int X X^T dm about the origin = (tr I / 2) 1 - I + m c c^T */
  double tr = P.inertia[0] + P.inertia[4] + P.inertia[8];
  p->mass = P.mass;
  memcpy(p->center, P.center, sizeof p->center);
  for (int i = 0; i < 3; i++)
    for (int j = 0; j < 3; j++)
      p->second_moment[3 * i + j] = (i == j ? tr / 2.0 : 0.0) -
                                    P.inertia[3 * i + j] +
                                    P.mass * P.center[i] * P.center[j];
  p->size = P.size;
  if (ancf_mesh_rigid(origin, axes, P.size, mesh) != ANCF_OK)
    return ancf_fail(L->err, ANCF_ERR_MEMORY, "out of memory meshing '%s'",
                     body->name);
  return ANCF_OK;
}
