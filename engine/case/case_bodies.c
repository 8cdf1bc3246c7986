/* case_bodies.c - the materials: and bodies: blocks (docs/case-format.md):
 * each body type is a row of the body-type table (its element type by
 * registry name, its mesh generator, its keys), then the element reference
 * data of every body. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "engine/case/case_loader.h"
#include "engine/case/mesh.h"

int case_load_materials(loader *L, cnode *n) {
  if (!n)
    return ANCF_OK;
  ANCF_CALL(case_expect_kind(L, n, CN_MAP, "materials"));
  L->materials = calloc((size_t)n->n + 1, sizeof *L->materials);
  if (!L->materials)
    return ancf_fail(L->err, ANCF_ERR_MEMORY, "out of memory");
  for (int i = 0; i < n->n; i++) {
    n->used[i] = 1;
    case_material *mat = &L->materials[L->nmaterials++];
    ANCF_CALL(case_read_name(L, n->keynodes[i], "a material name", mat->name));
    cnode *mm = n->items[i], *v;
    mat->where = mm;
    ANCF_CALL(case_expect_kind(L, mm, CN_MAP, "a material"));
    ANCF_CALL(case_need(L, mm, "E", "a material", &v));
    ANCF_CALL(case_read_positive(L, v, "Young's modulus E", &mat->E));
    mat->nu = 0.0;
    if ((v = cn_get(mm, "nu"))) {
      ANCF_CALL(case_read_number(L, v, &mat->nu));
      if (!(mat->nu > -1.0 && mat->nu < 0.5))
        return ancf_fail(L->err, ANCF_ERR_INPUT,
                         "%s: Poisson's ratio nu must be in (-1, 0.5), got %g",
                         case_where(L, v), mat->nu);
    }
    if ((v = cn_get(mm, "rho"))) {
      ANCF_CALL(case_read_number(L, v, &mat->rho));
      if (!(mat->rho > 0.0))
        return ancf_fail(L->err, ANCF_ERR_INPUT,
                         "%s: density rho must be > 0, got %g", case_where(L, v),
                         mat->rho);
      mat->has_rho = 1;
    }
    ANCF_CALL(cn_check_unused(mm, "a material", "E, nu, rho", L->err));
  }
  return ANCF_OK;
}

static int case_find_material(loader *L, const cnode *n, int *out) {
  char name[ANCF_NAME_SIZE];
  ANCF_CALL(case_read_name(L, n, "material", name));
  for (int i = 0; i < L->nmaterials; i++)
    if (strcmp(L->materials[i].name, name) == 0) {
      *out = i;
      return ANCF_OK;
    }
  return ancf_fail(L->err, ANCF_ERR_INPUT,
                   "%s: unknown material '%s' (define it under materials:)",
                   case_where(L, n), name);
}

static int case_add_mesh(loader *L, ancf_body *body, const ancf_mesh *mesh,
                    const ancf_element_type *type) {
  ancf_scene *m = L->m;
  if (m->nnodes + mesh->nnodes > ANCF_MAX_NODES)
    return ancf_fail(L->err, ANCF_ERR_INPUT,
                     "%s: the scene would have more than %d nodes",
                     case_where(L, L->body_info[m->nbodies].where), ANCF_MAX_NODES);
  /* each node keeps the element's coords_per_node first coordinates of
   * the mesh's (a truss keeps a beam mesh's positions) */
  int cpn = type->coords_per_node;
  int nn = m->nnodes + mesh->nnodes, ne = m->nelements + mesh->nelements;
  int nc = m->ncoord + mesh->nnodes * cpn;
  int nen = m->element_node_start[m->nelements] +
            mesh->nelements * mesh->nodes_per_element;
  int cap = L->nnode_cap;
  if (case_grow((void **)&m->node_ncoord, sizeof(int), &cap, nn) ||
      (cap = L->nnode_cap, case_grow((void **)&m->node_offset, sizeof(int), &cap, nn)) ||
      (cap = L->nnode_cap, case_grow((void **)&m->node_body, sizeof(int), &cap, nn)))
    return ancf_fail(L->err, ANCF_ERR_MEMORY, "out of memory");
  L->nnode_cap = cap;
  if (case_grow((void **)&m->element_type, sizeof(void *), &L->nelem_cap, ne) ||
      case_grow((void **)&m->element_node_start, sizeof(int), &L->estart_cap,
           ne + 1))
    return ancf_fail(L->err, ANCF_ERR_MEMORY, "out of memory");
  cap = L->ncoord_cap;
  if (case_grow((void **)&m->q_ref, sizeof(double), &cap, nc))
    return ancf_fail(L->err, ANCF_ERR_MEMORY, "out of memory");
  L->ncoord_cap = cap;
  cap = L->enode_cap;
  if (case_grow((void **)&m->element_nodes, sizeof(int), &cap, nen))
    return ancf_fail(L->err, ANCF_ERR_MEMORY, "out of memory");
  L->enode_cap = cap;

  body->first_node = m->nnodes;
  body->nnodes = mesh->nnodes;
  body->first_element = m->nelements;
  body->nelements = mesh->nelements;
  body->type = type;
  body->length_scale = mesh->length_scale;
  body->nx = mesh->nx;
  body->ny = mesh->ny;
  for (int i = 0; i < mesh->nnodes; i++) {
    int node = m->nnodes + i;
    m->node_ncoord[node] = cpn;
    m->node_offset[node] = m->ncoord + i * cpn;
    m->node_body[node] = m->nbodies;
    memcpy(m->q_ref + m->node_offset[node],
           mesh->q + (size_t)i * (size_t)mesh->coords_per_node,
           (size_t)cpn * sizeof(double));
  }
  int pos = m->element_node_start[m->nelements];
  for (int k = 0; k < mesh->nelements; k++) {
    m->element_type[m->nelements + k] = type;
    for (int a = 0; a < mesh->nodes_per_element; a++)
      m->element_nodes[pos++] =
          m->nnodes + mesh->connectivity[k * mesh->nodes_per_element + a];
    m->element_node_start[m->nelements + k + 1] = pos;
  }
  m->nnodes = nn;
  m->nelements = ne;
  m->ncoord = nc;
  return ANCF_OK;
}

/* angles_deg: [start, end] of an arc (0 < span <= 360). */
static int case_read_arc_angles(loader *L, cnode *b, const char *what,
                           double ang[2]) {
  cnode *v;
  ANCF_CALL(case_need(L, b, "angles_deg", what, &v));
  if (v->kind != CN_SEQ || v->n != 2)
    return ancf_fail(L->err, ANCF_ERR_INPUT,
                     "%s: angles_deg must be [start, end] in degrees",
                     case_where(L, v));
  ANCF_CALL(case_read_number(L, v->items[0], &ang[0]));
  ANCF_CALL(case_read_number(L, v->items[1], &ang[1]));
  double span = fabs(ang[1] - ang[0]);
  if (!(span > 0.0) || span > 360.0)
    return ancf_fail(L->err, ANCF_ERR_INPUT,
                     "%s: the arc must span more than 0 and at most 360 "
                     "degrees, got %g",
                     case_where(L, v), span);
  return ANCF_OK;
}

/* plane: xy | yz | zx -> the two in-plane axes (u, v) and the normal w */
static int case_read_plane(loader *L, cnode *v, double u[3], double w2[3],
                      double n[3]) {
  double X[3] = {1, 0, 0}, Y[3] = {0, 1, 0}, Z[3] = {0, 0, 1};
  const double *pu = X, *pv = Y, *pn = Z;
  if (v) {
    ANCF_CALL(case_expect_kind(L, v, CN_SCALAR, "plane"));
    if (strcmp(v->scalar, "xy") == 0)
      pu = X, pv = Y, pn = Z;
    else if (strcmp(v->scalar, "yz") == 0)
      pu = Y, pv = Z, pn = X;
    else if (strcmp(v->scalar, "zx") == 0)
      pu = Z, pv = X, pn = Y;
    else
      return ancf_fail(L->err, ANCF_ERR_INPUT,
                       "%s: plane must be xy, yz or zx (angles measured from "
                       "the first axis towards the second)",
                       case_where(L, v));
  }
  memcpy(u, pu, 3 * sizeof *u);
  memcpy(w2, pv, 3 * sizeof *w2);
  memcpy(n, pn, 3 * sizeof *n);
  return ANCF_OK;
}

/* ---- the body types: geometry and mesh keys, mesh generator ------------ */

/* A mesh generator's status (mesh.c: only memory can fail) as a message;
 * on success the body's thin-body geometry (case_check_thin: its radius of
 * curvature R, 0 straight, its smallest span and its shortest element
 * edge) is kept with the mesh. */
static int meshed(loader *L, const ancf_body *body, int rc, ancf_mesh *mesh,
                  double R, double span, double edge) {
  if (rc != ANCF_OK)
    return ancf_fail(L->err, ANCF_ERR_MEMORY, "out of memory meshing '%s'",
                     body->name);
  mesh->thin_radius = R;
  mesh->thin_span = span;
  mesh->thin_edge = edge;
  return ANCF_OK;
}

/* lines: `elements: n` */
static int line_elements(loader *L, cnode *b, int *n) {
  cnode *v;
  ANCF_CALL(case_need(L, b, "elements", "a body", &v));
  return case_read_int(L, v, "elements", 1, ANCF_MAX_ELEMENTS_PER_BODY, n);
}

static int mesh_beam_line(loader *L, cnode *b, const ancf_body *body,
        const case_material *mat, ancf_element_params *p, ancf_mesh *mesh) {
  (void)mat, (void)p;
  cnode *v;
  int n;
  double a[3], e[3];
  ANCF_CALL(line_elements(L, b, &n));
  ANCF_CALL(case_need(L, b, "start", "a beam_line body", &v));
  ANCF_CALL(case_read_vec3(L, v, "start", a));
  ANCF_CALL(case_need(L, b, "end", "a beam_line body", &v));
  ANCF_CALL(case_read_vec3(L, v, "end", e));
  double d = sqrt((e[0] - a[0]) * (e[0] - a[0]) + (e[1] - a[1]) * (e[1] - a[1]) +
                  (e[2] - a[2]) * (e[2] - a[2]));
  if (!(d > 0.0))
    return ancf_fail(L->err, ANCF_ERR_INPUT,
                     "%s: start and end of beam_line '%s' coincide",
                     case_where(L, v), body->name);
  return meshed(L, body, ancf_mesh_beam_line(a, e, n, mesh), mesh, 0.0, d,
                d / n);
}

static int mesh_beam_arc(loader *L, cnode *b, const ancf_body *body,
        const case_material *mat, ancf_element_params *p, ancf_mesh *mesh) {
  (void)mat, (void)p;
  cnode *v;
  int n;
  double c[3], R, ang[2], u[3], w[3], nrm[3];
  ANCF_CALL(line_elements(L, b, &n));
  ANCF_CALL(case_need(L, b, "center", "a beam_arc body", &v));
  ANCF_CALL(case_read_vec3(L, v, "center", c));
  ANCF_CALL(case_need(L, b, "radius", "a beam_arc body", &v));
  ANCF_CALL(case_read_positive(L, v, "radius", &R));
  ANCF_CALL(case_read_arc_angles(L, b, "a beam_arc body", ang));
  ANCF_CALL(case_read_plane(L, cn_get(b, "plane"), u, w, nrm));
  double arc = R * fabs(ang[1] - ang[0]) * M_PI / 180.0;
  return meshed(L, body,
                ancf_mesh_beam_arc(c, R, u, w, ang[0] * M_PI / 180.0,
                                   ang[1] * M_PI / 180.0, n, mesh),
                mesh, R, arc, arc / n);
}

/* surfaces: `elements: [nx, ny]` */
static int surface_elements(loader *L, cnode *b, int *nx, int *ny) {
  cnode *elements;
  ANCF_CALL(case_need(L, b, "elements", "a body", &elements));
  if (elements->kind != CN_SEQ || elements->n != 2)
    return ancf_fail(L->err, ANCF_ERR_INPUT,
                     "%s: a shell's elements must be [nx, ny] (along its "
                     "first and second edge directions)",
                     case_where(L, elements));
  ANCF_CALL(case_read_int(L, elements->items[0], "elements nx", 1, 100000, nx));
  ANCF_CALL(case_read_int(L, elements->items[1], "elements ny", 1, 100000, ny));
  if ((double)*nx * *ny > ANCF_MAX_ELEMENTS_PER_BODY)
    return ancf_fail(L->err, ANCF_ERR_INPUT,
                     "%s: %d x %d elements exceed %d per body",
                     case_where(L, elements), *nx, *ny,
                     ANCF_MAX_ELEMENTS_PER_BODY);
  return ANCF_OK;
}

static int mesh_shell_parallelogram(loader *L, cnode *b, const ancf_body *body,
        const case_material *mat, ancf_element_params *p, ancf_mesh *mesh) {
  (void)mat, (void)p;
  cnode *v;
  int nx, ny;
  double o[3] = {0, 0, 0}, len[2], theta = 90.0, u[3], w[3], nrm[3];
  ANCF_CALL(surface_elements(L, b, &nx, &ny));
  if ((v = cn_get(b, "origin")))
    ANCF_CALL(case_read_vec3(L, v, "origin", o));
  ANCF_CALL(case_need(L, b, "lengths", "a shell_parallelogram body", &v));
  if (v->kind != CN_SEQ || v->n != 2)
    return ancf_fail(L->err, ANCF_ERR_INPUT,
                     "%s: lengths must be [first edge, second edge]",
                     case_where(L, v));
  ANCF_CALL(case_read_positive(L, v->items[0], "first edge length", &len[0]));
  ANCF_CALL(case_read_positive(L, v->items[1], "second edge length", &len[1]));
  if ((v = cn_get(b, "angle_deg"))) {
    ANCF_CALL(case_read_number(L, v, &theta));
    if (!(theta > 0.0 && theta < 180.0))
      return ancf_fail(L->err, ANCF_ERR_INPUT,
                       "%s: angle_deg (between the two edges) must be in "
                       "(0, 180), got %g",
                       case_where(L, v), theta);
  }
  ANCF_CALL(case_read_plane(L, cn_get(b, "plane"), u, w, nrm));
  /* the heights of the parallelogram across each pair of edges */
  double sn = sin(theta * M_PI / 180.0);
  return meshed(L, body,
                ancf_mesh_shell_parallelogram(o, u, w, len[0], len[1],
                                              theta * M_PI / 180.0, nx, ny,
                                              mesh),
                mesh, 0.0, fmin(len[0], len[1]) * sn,
                fmin(len[0] / nx, len[1] / ny) * sn);
}

/* axis: x | y | z -> (u, v, w) right handed, w the axis */
static int read_axis(loader *L, cnode *v, const double **pu,
                     const double **pv, const double **pw) {
  static const double X[3] = {1, 0, 0}, Y[3] = {0, 1, 0}, Z[3] = {0, 0, 1};
  *pu = X, *pv = Y, *pw = Z;
  if (!v)
    return ANCF_OK;
  ANCF_CALL(case_expect_kind(L, v, CN_SCALAR, "axis"));
  if (strcmp(v->scalar, "z") == 0)
    *pu = X, *pv = Y, *pw = Z;
  else if (strcmp(v->scalar, "x") == 0)
    *pu = Y, *pv = Z, *pw = X;
  else if (strcmp(v->scalar, "y") == 0)
    *pu = Z, *pv = X, *pw = Y;
  else
    return ancf_fail(L->err, ANCF_ERR_INPUT, "%s: axis must be x, y or z",
                     case_where(L, v));
  return ANCF_OK;
}

/* skew_deg (helical generatrices) or cut_slopes (oblique end planes) */
static int read_cylinder_ends(loader *L, cnode *b, double *skew,
                              double cut[2], int *has_cut) {
  cnode *v;
  if ((v = cn_get(b, "skew_deg"))) {
    ANCF_CALL(case_read_number(L, v, skew));
    if (!(fabs(*skew) < 80.0))
      return ancf_fail(L->err, ANCF_ERR_INPUT,
                       "%s: skew_deg must be in (-80, 80), got %g",
                       case_where(L, v), *skew);
  }
  cnode *cutn = cn_get(b, "cut_slopes");
  *has_cut = cutn != NULL;
  if (!cutn)
    return ANCF_OK;
  if (cutn->kind != CN_SEQ || cutn->n != 2)
    return ancf_fail(L->err, ANCF_ERR_INPUT,
                     "%s: cut_slopes must be [slope along u, slope along "
                     "v] of the end planes",
                     case_where(L, cutn));
  ANCF_CALL(case_read_number(L, cutn->items[0], &cut[0]));
  ANCF_CALL(case_read_number(L, cutn->items[1], &cut[1]));
  if (*skew != 0.0)
    return ancf_fail(L->err, ANCF_ERR_INPUT,
                     "%s: give skew_deg (helical generatrices) or "
                     "cut_slopes (oblique end planes), not both",
                     case_where(L, cutn));
  return ANCF_OK;
}

static int mesh_shell_cylinder(loader *L, cnode *b, const ancf_body *body,
        const case_material *mat, ancf_element_params *p, ancf_mesh *mesh) {
  (void)mat, (void)p;
  cnode *v;
  int nx, ny, cut_ends = 0;
  double c[3], R, ang[2], len, skew = 0.0, cut[2] = {0, 0};
  const double *pu, *pv, *pw;
  ANCF_CALL(surface_elements(L, b, &nx, &ny));
  ANCF_CALL(case_need(L, b, "center", "a shell_cylinder body", &v));
  ANCF_CALL(case_read_vec3(L, v, "center", c));
  ANCF_CALL(case_need(L, b, "radius", "a shell_cylinder body", &v));
  ANCF_CALL(case_read_positive(L, v, "radius", &R));
  ANCF_CALL(case_need(L, b, "length", "a shell_cylinder body", &v));
  ANCF_CALL(case_read_positive(L, v, "length", &len));
  ANCF_CALL(case_read_arc_angles(L, b, "a shell_cylinder body", ang));
  ANCF_CALL(read_axis(L, cn_get(b, "axis"), &pu, &pv, &pw));
  ANCF_CALL(read_cylinder_ends(L, b, &skew, cut, &cut_ends));
  double phi0 = ang[0] * M_PI / 180.0, phi1 = ang[1] * M_PI / 180.0;
  double arc = R * fabs(phi1 - phi0);
  int rc = cut_ends ? ancf_mesh_shell_cylinder_cut(c, pu, pv, pw, R, phi0,
                                                   phi1, len, cut, nx, ny,
                                                   mesh)
                    : ancf_mesh_shell_cylinder(c, pu, pv, pw, R, phi0, phi1,
                                               len, skew * M_PI / 180.0, nx,
                                               ny, mesh);
  return meshed(L, body, rc, mesh, R, fmin(arc, len),
                fmin(arc / nx, len / ny));
}

/* The body types: `type:` -> its mesh generator (which reads the type's
 * geometry and mesh keys, listed in `keys`), the node layout of its mesh
 * and the element kind it is a mesh of, and its default element type (by
 * registry name). `element:` may choose another type of that kind whose
 * nodes and coordinates fit the mesh's; the element type's own keys
 * (section, thickness, ...: elements/element.h params) are read with the
 * body type's. A new body shape is a generator in mesh.c and one row here. */
typedef int (*body_mesher)(loader *L, cnode *b, const ancf_body *body,
                           const case_material *mat, ancf_element_params *p,
                           ancf_mesh *mesh);
static const struct body_type {
  const char *type;
  const char *element; /* the default element type                     */
  unsigned kind;       /* the element kind it meshes (ancf_element_kind) */
  int nodes, coords;   /* its mesh: nodes per element, coordinates per
                          node (an element may keep fewer)              */
  int material; /* 1: material: required (its E, nu, rho); 0: optional */
  body_mesher mesh;
  const char *keys;    /* its geometry and mesh keys                    */
  /* the constraint kind every node of the body carries (the rigid body's
   * frame normalisation), added by case_joints.c; NULL: none */
  const char *node_constraint;
} body_types[] = {
    {"beam_line", "beam", ANCF_ELEMENT_LINE, 2, 6, 1, mesh_beam_line,
     "elements, start, end", NULL},
    {"beam_arc", "beam", ANCF_ELEMENT_LINE, 2, 6, 1, mesh_beam_arc,
     "elements, center, radius, angles_deg, plane", NULL},
    {"shell_parallelogram", "shell", ANCF_ELEMENT_SURFACE, 4, 9, 1,
     mesh_shell_parallelogram,
     "elements, origin, lengths, angle_deg, plane", NULL},
    {"shell_cylinder", "shell", ANCF_ELEMENT_SURFACE, 4, 9, 1,
     mesh_shell_cylinder,
     "elements, center, axis, radius, angles_deg, length, skew_deg, "
     "cut_slopes",
     NULL},
    {"rigid_body", "rigid", ANCF_ELEMENT_RIGID, 1, 12, 0,
     case_mesh_rigid_body,
     "mass, inertia, center_of_mass, shape, density, origin, axes, "
     "rotation, size",
     "rigid_frame"},
    {NULL, NULL, 0, 0, 0, 0, NULL, NULL, NULL}};

/* The body type of `type:`, or a refusal listing the known ones. */
void case_body_type_list(char *buf, int size) {
  const char *names[sizeof body_types / sizeof body_types[0]];
  int n = 0;
  for (const struct body_type *bt = body_types; bt->type; bt++)
    names[n++] = bt->type;
  names[n] = NULL;
  case_name_list(names, buf, size);
}

static int find_body_type(loader *L, cnode *type,
                          const struct body_type **out) {
  for (const struct body_type *bt = body_types; bt->type; bt++)
    if (strcmp(bt->type, type->scalar) == 0) {
      *out = bt;
      return ANCF_OK;
    }
  char known[256];
  case_body_type_list(known, sizeof known);
  return ancf_fail(L->err, ANCF_ERR_INPUT,
                   "%s: unknown body type '%s' (known: %s)",
                   case_where(L, type), type->scalar, known);
}

/* The element type of a body: the body type's, or `element:`, which must
 * be of the body type's kind and fit its mesh: as many nodes per element,
 * and as many coordinates per node or fewer (a node keeps the first
 * ones: the position, then the gradients). */
static int body_element(loader *L, cnode *b, const struct body_type *bt,
                        const ancf_element_type **out) {
  cnode *v = cn_get(b, "element");
  const char *name = bt->element;
  if (v) {
    ANCF_CALL(case_expect_kind(L, v, CN_SCALAR, "element"));
    name = v->scalar;
  }
  const ancf_element_type *T = ancf_element_type_find(name);
  if (!T)
    return ancf_fail(L->err, v ? ANCF_ERR_INPUT : ANCF_ERR_INTERNAL,
                     "%s: no element type '%s' in this build",
                     case_where(L, v ? v : b), name);
  if (T->nodes != bt->nodes || T->coords_per_node > bt->coords ||
      T->coords_per_node % 3 != 0)
    return ancf_fail(L->err, ANCF_ERR_INPUT,
                     "%s: element '%s' has %d nodes of %d coordinates, and a "
                     "%s body's mesh has %d of %d (an element takes a mesh "
                     "of its nodes per element, whose nodes carry its "
                     "coordinates or more)",
                     case_where(L, v), name, T->nodes, T->coords_per_node,
                     bt->type, bt->nodes, bt->coords);
  if (!(T->kind & bt->kind))
    return ancf_fail(L->err, ANCF_ERR_INPUT,
                     "%s: element '%s' is not of the kind a %s body meshes "
                     "(a line, a surface or a rigid body)",
                     case_where(L, v), name, bt->type);
  *out = T;
  return ANCF_OK;
}

/* name, material (and its density where the solver needs a mass matrix;
 * optional for a rigid body, whose mass is its own): the keys every body
 * has. */
static int body_common(loader *L, cnode *b, int material, ancf_body *body,
                       case_body_info *info) {
  ancf_scene *m = L->m;
  cnode *v;
  ANCF_CALL(case_need(L, b, "name", "a body", &v));
  ANCF_CALL(case_read_name(L, v, "body name", body->name));
  for (int i = 0; i < m->nbodies; i++)
    if (strcmp(m->bodies[i].name, body->name) == 0)
      return ancf_fail(L->err, ANCF_ERR_INPUT, "%s: a second body named '%s'",
                       case_where(L, v), body->name);
  info->material = -1;
  if (!material && !cn_get(b, "material")) {
    body->has_mass = 1;
    return ANCF_OK;
  }
  ANCF_CALL(case_need(L, b, "material", "a body", &v));
  ANCF_CALL(case_find_material(L, v, &info->material));
  const case_material *mat = &L->materials[info->material];
  if (!material) {
    body->has_mass = 1;
    return ANCF_OK;
  }
  if (!mat->has_rho && (L->c->solver->flags & ANCF_SOLVER_NEEDS_MASS))
    return ancf_fail(L->err, ANCF_ERR_INPUT,
                     "%s: body '%s': material '%s' has no density rho, and "
                     "solver %s needs a mass matrix: give rho",
                     case_where(L, v), body->name, mat->name,
                     L->c->solver->name);
  body->has_mass = mat->has_rho;
  info->params.E = mat->E;
  info->params.nu = mat->nu;
  info->params.rho = mat->has_rho ? mat->rho : 0.0;
  return ANCF_OK;
}

/* The element type's keys (its parameter table) into info->params. */
static int element_params(loader *L, cnode *b, const char *what,
                          const ancf_element_type *T, case_body_info *info) {
  case_params P;
  int rc = case_read_param_values(L, b, what, T->params, &P);
  if (rc == ANCF_OK && T->set_params) {
    int bad = -1;
    ancf_error why;
    if (T->set_params(P.v, &info->params, &bad, &why) != ANCF_OK)
      rc = case_param_error(L, &P, b, bad, &why);
  }
  case_params_free(&P);
  return rc;
}

/* After meshing: no key but the body type's and the element type's, and
 * the thin-body checks of the element's model. */
static int body_checks(loader *L, cnode *b, const char *what,
                       const struct body_type *bt, const ancf_element_type *T,
                       const ancf_body *body, const case_body_info *info,
                       const ancf_mesh *mesh) {
  char common[256], keys[512];
  snprintf(common, sizeof common, "name, type, material, element, %s",
           bt->keys);
  case_param_keys(common, T->params, keys, sizeof keys);
  ANCF_CALL(cn_check_unused(b, what, keys, L->err));
  if (mesh->coords_per_node != bt->coords ||
      mesh->nodes_per_element != bt->nodes)
    return ancf_fail(L->err, ANCF_ERR_INTERNAL,
                     "%s: body type %s made a mesh of %d nodes of %d "
                     "coordinates, not of its %d of %d",
                     case_where(L, b), bt->type, mesh->nodes_per_element,
                     mesh->coords_per_node, bt->nodes, bt->coords);
  if (!T->thickness)
    return ANCF_OK;
  const char *measure = "thickness";
  double t = T->thickness(&info->params, &measure);
  return case_check_thin(L, b, body->name, measure, t, mesh->thin_radius,
                         mesh->thin_span, mesh->thin_edge);
}

static int case_load_body(loader *L, cnode *b) {
  ancf_scene *m = L->m;
  ANCF_CALL(case_expect_kind(L, b, CN_MAP, "a body"));
  ancf_body *body = &m->bodies[m->nbodies];
  case_body_info *info = &L->body_info[m->nbodies];
  memset(body, 0, sizeof *body);
  memset(info, 0, sizeof *info);
  info->where = b;
  cnode *type;
  const struct body_type *bt = NULL;
  const ancf_element_type *T = NULL;
  ANCF_CALL(case_need(L, b, "type", "a body", &type));
  ANCF_CALL(case_expect_kind(L, type, CN_SCALAR, "body type"));
  ANCF_CALL(find_body_type(L, type, &bt));
  ANCF_CALL(body_common(L, b, bt->material, body, info));
  info->node_constraint = bt->node_constraint;
  ANCF_CALL(body_element(L, b, bt, &T));
  char what[128];
  if (strcmp(T->name, bt->element) == 0)
    snprintf(what, sizeof what, "a %s body", bt->type);
  else
    snprintf(what, sizeof what, "a %s body of %s elements", bt->type,
             T->name);
  ANCF_CALL(element_params(L, b, what, T, info));
  ancf_mesh mesh;
  memset(&mesh, 0, sizeof mesh);
  const case_material *mat =
      info->material >= 0 ? &L->materials[info->material] : NULL;
  int rc = bt->mesh(L, b, body, mat, &info->params, &mesh);
  if (rc == ANCF_OK)
    rc = body_checks(L, b, what, bt, T, body, info, &mesh);
  if (rc == ANCF_OK)
    rc = case_add_mesh(L, body, &mesh, T);
  ancf_mesh_free(&mesh);
  if (rc == ANCF_OK)
    m->nbodies++;
  return rc;
}

int case_load_bodies(loader *L, cnode *n) {
  if (!n)
    return ancf_fail(L->err, ANCF_ERR_INPUT,
                     "%s: the case has no bodies: add a 'bodies:' list",
                     L->path);
  ANCF_CALL(case_expect_kind(L, n, CN_SEQ, "bodies"));
  if (n->n == 0)
    return ancf_fail(L->err, ANCF_ERR_INPUT, "%s: bodies is an empty list",
                     case_where(L, n));
  L->m->bodies = calloc((size_t)n->n, sizeof *L->m->bodies);
  L->body_info = calloc((size_t)n->n, sizeof *L->body_info);
  L->m->element_node_start = calloc(1, sizeof(int));
  L->estart_cap = 1;
  if (!L->m->bodies || !L->body_info || !L->m->element_node_start)
    return ancf_fail(L->err, ANCF_ERR_MEMORY, "out of memory");
  for (int i = 0; i < n->n; i++)
    ANCF_CALL(case_load_body(L, n->items[i]));
  /* bounding box for default tolerances */
  double lo[3] = {INFINITY, INFINITY, INFINITY}, hi[3] = {-INFINITY, -INFINITY, -INFINITY};
  for (int k = 0; k < L->m->nnodes; k++)
    for (int c = 0; c < 3; c++) {
      double x = L->m->q_ref[L->m->node_offset[k] + c];
      lo[c] = fmin(lo[c], x);
      hi[c] = fmax(hi[c], x);
    }
  L->m->size = sqrt((hi[0] - lo[0]) * (hi[0] - lo[0]) +
                      (hi[1] - lo[1]) * (hi[1] - lo[1]) +
                      (hi[2] - lo[2]) * (hi[2] - lo[2]));
  L->m->length_scale = INFINITY;
  for (int b = 0; b < L->m->nbodies; b++)
    L->m->length_scale = fmin(L->m->length_scale, L->m->bodies[b].length_scale);
  /* the element reference data now: points inside elements (joints) read
   * their shape functions */
  return case_init_elements(L);
}

int case_init_elements(loader *L) {
  ancf_scene *m = L->m;
  ANCF_CALL(case_check_memory(L));
  m->element_data_offset = malloc((size_t)m->nelements * sizeof(size_t));
  if (!m->element_data_offset)
    return ancf_fail(L->err, ANCF_ERR_MEMORY, "out of memory");
  size_t total = 0;
  m->max_element_ndof = 0;
  for (int k = 0; k < m->nelements; k++) {
    m->element_data_offset[k] = total;
    size_t sz = (m->element_type[k]->data_size + 15) / 16 * 16;
    total += sz;
    if (m->element_type[k]->ndof > m->max_element_ndof)
      m->max_element_ndof = m->element_type[k]->ndof;
  }
  if (total > ANCF_MAX_ELEMENT_DATA_BYTES)
    return ancf_fail(L->err, ANCF_ERR_INPUT,
                     "%s: the scene's %d elements need %.1f GiB of reference "
                     "data, more than the limit of %.0f GiB: use fewer "
                     "elements",
                     L->path, m->nelements, (double)total / (1 << 30),
                     (double)ANCF_MAX_ELEMENT_DATA_BYTES / (1 << 30));
  m->element_data = calloc(total ? total : 1, 1);
  double *e0 = malloc((size_t)m->max_element_ndof * sizeof(double));
  if (!m->element_data || !e0) {
    free(e0);
    return ancf_fail(L->err, ANCF_ERR_MEMORY,
                     "out of memory for element data (%zu bytes)", total);
  }
  for (int b = 0; b < m->nbodies; b++) {
    const ancf_body *body = &m->bodies[b];
    for (int k = body->first_element;
         k < body->first_element + body->nelements; k++) {
      ancf_scene_gather(m, k, m->q_ref, e0);
      ancf_error why;
      if (m->element_type[k]->init_reference(
              m->element_data + m->element_data_offset[k], e0,
              &L->body_info[b].params, &why) != ANCF_OK) {
        free(e0);
        return ancf_fail(L->err, ANCF_ERR_INPUT, "%s: body '%s', element %d: %s",
                         case_where(L, L->body_info[b].where), body->name,
                         k - body->first_element, why.message);
      }
    }
  }
  free(e0);
  return ANCF_OK;
}
