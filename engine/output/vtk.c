/* vtk.c - the VTU file of one output step and its line in the PVD series
 * (ParaView, VTK, meshio).
 *
 * Geometry, sampled inside each element so that curvature shows, as its
 * element type declares (output_cell, elements/element.h):
 *   - ANCF_CELL_LINE (beams, trusses; a rigid body: a segment along its
 *     first axis): vtk_samples + 1 points along each element, joined by
 *     VTK_LINE cells (poly-lines are dropped by meshio);
 *   - ANCF_CELL_QUAD (shells): a (g + 1)^2 grid of points per element, g =
 *     vtk_samples / 2, as VTK_QUAD cells; with output.vtk_shells: surface,
 *     one continuous grid per body of a surface kind (points shared across
 *     element edges);
 *   - ANCF_CELL_NONE: nothing.
 * Cell data: body_id, element_id (the scene's element index), element_type
 * (the type's 1-based position in the element registry: 1 beam, 2 shell, 3
 * rigid body, 4 truss). Point data: displacement from the reference configuration,
 * velocity (dynamic runs), and each element type's strain measures and its
 * strain energy density (the element's strains op; 0 at points of types
 * that do not have that measure); with contacts, contact_pressure (normal
 * force per unit length or area), contact_friction (the friction force per
 * unit length or area; for the bristle law its limit mu times the pressure)
 * and contact_slip (the slip speed). Time in FieldData TimeValue.
 * Format: output.vtk_format binary (appended, zlib; default) or ascii
 * (vtu_writer.c).
 */
#include <errno.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "engine/base/file.h"
#include "engine/core/contact/contact.h"
#include "engine/output/output.h"
#include "engine/output/vtu_writer.h"

#define VTK_MAX_FIELDS 16 /* distinct strain measure names in one scene */
#define VTK_LINE 3
#define VTK_QUAD 9

/* One file's arrays while they are filled. */
typedef struct vtk_frame {
  const ancf_case *cs;
  const ancf_scene *m;
  const double *q, *v;       /* state; v NULL: no velocity (statics)  */
  long npts, ncells, ip, ic; /* sizes and fill positions              */
  double *points, *disp, *vel, *density;
  int nfields;
  const char *field_names[VTK_MAX_FIELDS];
  double *field[VTK_MAX_FIELDS];
  int64_t *conn, *offs;
  uint8_t *types;
  int32_t *body_id, *element_id, *element_type;
  double *e, *e0, *ev, *strain; /* element scratch                     */
  int element;                  /* the element e, e0, ev hold (-1: none) */
} vtk_frame;

static int cell_of(const ancf_scene *m, int k) {
  return m->element_type[k]->output_cell;
}

static int grid_of(const ancf_case *cs, int k) {
  int ns = cs->output.vtk_samples;
  return cell_of(cs->scene, k) != ANCF_CELL_QUAD ? ns
                                                 : (ns / 2 > 1 ? ns / 2 : 1);
}

static int surface_body(const ancf_case *cs, const ancf_body *b) {
  return cs->output.vtk_shells_surface && b->nelements > 0 && b->ny > 0 &&
         cell_of(cs->scene, b->first_element) == ANCF_CELL_QUAD &&
         (b->type->kind & ANCF_ELEMENT_SURFACE);
}

/* Points and cells of the frame. */
static void count(vtk_frame *F) {
  const ancf_scene *m = F->m;
  F->npts = F->ncells = 0;
  for (int b = 0; b < m->nbodies; b++) {
    const ancf_body *body = &m->bodies[b];
    if (surface_body(F->cs, body)) {
      long g = grid_of(F->cs, body->first_element);
      F->npts += (body->nx * g + 1) * (body->ny * g + 1);
      F->ncells += (long)body->nx * body->ny * g * g;
      continue;
    }
    for (int k = body->first_element;
         k < body->first_element + body->nelements; k++) {
      long g = grid_of(F->cs, k);
      int cell = cell_of(m, k);
      F->npts += cell == ANCF_CELL_QUAD   ? (g + 1) * (g + 1)
                 : cell == ANCF_CELL_LINE ? g + 1
                                          : 0;
      F->ncells += cell == ANCF_CELL_QUAD   ? g * g
                   : cell == ANCF_CELL_LINE ? g
                                            : 0;
    }
  }
}

/* The field index of a strain measure name (a new one is added). */
static int field_index(vtk_frame *F, const char *name) {
  for (int i = 0; i < F->nfields; i++)
    if (strcmp(F->field_names[i], name) == 0)
      return i;
  if (F->nfields == VTK_MAX_FIELDS)
    return -1;
  F->field_names[F->nfields] = name;
  return F->nfields++;
}

static int frame_alloc(vtk_frame *F) {
  const ancf_scene *m = F->m;
  int max_strains = 0;
  for (int k = 0; k < m->nelements; k++) {
    const ancf_element_type *t = m->element_type[k];
    if (t->strains)
      for (int s = 0; s < t->nstrains; s++)
        field_index(F, t->strain_names[s]);
    if (t->nstrains > max_strains)
      max_strains = t->nstrains;
  }
  if (m->ncontacts > 0) { /* engine/core/contact/contact.h */
    field_index(F, "contact_pressure");
    field_index(F, "contact_friction");
    field_index(F, "contact_slip");
  }
  size_t np = (size_t)F->npts, nc = (size_t)F->ncells;
  F->points = malloc(3 * np * sizeof(double));
  F->disp = malloc(3 * np * sizeof(double));
  F->vel = F->v ? malloc(3 * np * sizeof(double)) : NULL;
  F->density = calloc(np + 1, sizeof(double));
  for (int i = 0; i < F->nfields; i++)
    if (!(F->field[i] = calloc(np + 1, sizeof(double))))
      return ANCF_ERR_MEMORY;
  F->conn = malloc(4 * nc * sizeof(int64_t) + 1);
  F->offs = malloc(nc * sizeof(int64_t) + 1);
  F->types = malloc(nc + 1);
  F->body_id = malloc(nc * sizeof(int32_t) + 1);
  F->element_id = malloc(nc * sizeof(int32_t) + 1);
  F->element_type = malloc(nc * sizeof(int32_t) + 1);
  size_t nd = (size_t)m->max_element_ndof;
  F->e = malloc((3 * nd + (size_t)max_strains + 1) * sizeof(double));
  F->e0 = F->e ? F->e + nd : NULL;
  F->ev = F->e ? F->e + 2 * nd : NULL;
  F->strain = F->e ? F->e + 3 * nd : NULL;
  F->element = -1;
  return F->points && F->disp && (F->vel || !F->v) && F->density && F->conn &&
                 F->offs && F->types && F->body_id && F->element_id &&
                 F->element_type && F->e
             ? ANCF_OK
             : ANCF_ERR_MEMORY;
}

static void frame_free(vtk_frame *F) {
  free(F->points);
  free(F->disp);
  free(F->vel);
  free(F->density);
  for (int i = 0; i < F->nfields; i++)
    free(F->field[i]);
  free(F->conn);
  free(F->offs);
  free(F->types);
  free(F->body_id);
  free(F->element_id);
  free(F->element_type);
  free(F->e);
}

/* Point p at xi of element k: position, displacement, velocity, strains. */
static void sample(vtk_frame *F, long p, int k, const double xi[3]) {
  const ancf_scene *m = F->m;
  const ancf_element_type *t = m->element_type[k];
  const void *d = ancf_scene_element_data(m, k);
  if (F->element != k) {
    ancf_scene_gather(m, k, F->q, F->e);
    ancf_scene_gather(m, k, m->q_ref, F->e0);
    if (F->v)
      ancf_scene_gather(m, k, F->v, F->ev);
    F->element = k;
  }
  double r[3], r0[3];
  t->position(d, F->e, xi, r);
  t->position(d, F->e0, xi, r0);
  for (int c = 0; c < 3; c++) {
    F->points[3 * p + c] = r[c];
    F->disp[3 * p + c] = r[c] - r0[c];
  }
  if (F->v) /* r is linear in the coordinates: r' = S(xi) e' */
    t->position(d, F->ev, xi, F->vel + 3 * p);
  if (m->ncontacts > 0) {
    double pr, fr, sl;
    ancf_contact_sample(m, k, xi, F->q, F->v, &pr, &fr, &sl);
    F->field[field_index(F, "contact_pressure")][p] = pr;
    F->field[field_index(F, "contact_friction")][p] = fr;
    F->field[field_index(F, "contact_slip")][p] = sl;
  }
  double density = 0.0;
  if (t->strains && t->strains(d, F->e, xi, F->strain, &density) == 0) {
    F->density[p] = density;
    for (int s = 0; s < t->nstrains; s++) {
      int i = field_index(F, t->strain_names[s]);
      if (i >= 0)
        F->field[i][p] = F->strain[s];
    }
  }
}

static void add_cell(vtk_frame *F, int k, int type, const long *pts, int n) {
  long c = F->ic++;
  long start = c ? F->offs[c - 1] : 0;
  for (int i = 0; i < n; i++)
    F->conn[start + i] = pts[i];
  F->offs[c] = start + n;
  F->types[c] = (uint8_t)type;
  F->element_id[c] = k;
  F->body_id[c] = ancf_scene_body_of_element(F->m, k);
  F->element_type[c] = ancf_element_type_index(F->m->element_type[k]);
}

/* One element on its own points: a line of g + 1 points or a quad grid. */
static void fill_element(vtk_frame *F, int k) {
  int g = grid_of(F->cs, k);
  long base = F->ip;
  if (cell_of(F->m, k) == ANCF_CELL_NONE)
    return;
  if (cell_of(F->m, k) == ANCF_CELL_LINE) {
    for (int s = 0; s <= g; s++) {
      double xi[3] = {(double)s / g, 0.0, 0.0};
      sample(F, F->ip++, k, xi);
    }
    for (int s = 0; s < g; s++) {
      long pts[2] = {base + s, base + s + 1};
      add_cell(F, k, VTK_LINE, pts, 2);
    }
    return;
  }
  for (int j = 0; j <= g; j++)
    for (int i = 0; i <= g; i++) {
      double xi[3] = {(double)i / g, (double)j / g, 0.0};
      sample(F, F->ip++, k, xi);
    }
  for (int j = 0; j < g; j++)
    for (int i = 0; i < g; i++) {
      long p0 = base + (long)j * (g + 1) + i;
      long pts[4] = {p0, p0 + 1, p0 + g + 2, p0 + g + 1};
      add_cell(F, k, VTK_QUAD, pts, 4);
    }
}

/* A shell body as one grid of (nx g + 1) x (ny g + 1) points: a point on
 * an element edge is sampled from the element before it (positions agree;
 * strains may jump there, as they do between C1-incomplete elements). */
static void fill_surface(vtk_frame *F, const ancf_body *b) {
  int g = grid_of(F->cs, b->first_element);
  long NI = (long)b->nx * g + 1, NJ = (long)b->ny * g + 1, base = F->ip;
  for (long J = 0; J < NJ; J++)
    for (long I = 0; I < NI; I++) {
      long i = I / g < b->nx ? I / g : b->nx - 1;
      long j = J / g < b->ny ? J / g : b->ny - 1;
      double xi[3] = {(double)(I - i * g) / g, (double)(J - j * g) / g, 0.0};
      sample(F, F->ip++, b->first_element + (int)(j * b->nx + i), xi);
    }
  for (long J = 0; J + 1 < NJ; J++)
    for (long I = 0; I + 1 < NI; I++) {
      int k = b->first_element + (int)((J / g) * b->nx + I / g);
      long p0 = base + J * NI + I;
      long pts[4] = {p0, p0 + 1, p0 + NI + 1, p0 + NI};
      add_cell(F, k, VTK_QUAD, pts, 4);
    }
}

static void frame_arrays(vtk_frame *F, vtu_writer *w, double t) {
  size_t np = (size_t)F->npts, nc = (size_t)F->ncells;
  vtu_add(w, VTU_FIELD_DATA, VTU_FLOAT64, "TimeValue", 1, &t, 1);
  vtu_add(w, VTU_POINTS, VTU_FLOAT64, "Points", 3, F->points, 3 * np);
  vtu_add(w, VTU_CELLS, VTU_INT64, "connectivity", 1, F->conn,
          nc ? (size_t)F->offs[nc - 1] : 0);
  vtu_add(w, VTU_CELLS, VTU_INT64, "offsets", 1, F->offs, nc);
  vtu_add(w, VTU_CELLS, VTU_UINT8, "types", 1, F->types, nc);
  vtu_add(w, VTU_POINT_DATA, VTU_FLOAT64, "displacement", 3, F->disp, 3 * np);
  if (F->vel)
    vtu_add(w, VTU_POINT_DATA, VTU_FLOAT64, "velocity", 3, F->vel, 3 * np);
  for (int i = 0; i < F->nfields; i++)
    vtu_add(w, VTU_POINT_DATA, VTU_FLOAT64, F->field_names[i], 1, F->field[i],
            np);
  if (F->nfields)
    vtu_add(w, VTU_POINT_DATA, VTU_FLOAT64, "strain_energy_density", 1,
            F->density, np);
  vtu_add(w, VTU_CELL_DATA, VTU_INT32, "body_id", 1, F->body_id, nc);
  vtu_add(w, VTU_CELL_DATA, VTU_INT32, "element_id", 1, F->element_id, nc);
  vtu_add(w, VTU_CELL_DATA, VTU_INT32, "element_type", 1, F->element_type,
          nc);
}

/* The frame's file through a temporary one: a run killed while writing
 * leaves no truncated VTU behind. */
static int write_file(vtk_frame *F, double t, const char *path,
                      ancf_error *err) {
  char tmp[1500];
  snprintf(tmp, sizeof tmp, "%s.tmp", path);
  vtu_writer w;
  vtu_init(&w, F->cs->output.vtk_binary);
  frame_arrays(F, &w, t);
  FILE *f = fopen(tmp, "wb");
  if (!f) {
    vtu_free(&w);
    return ancf_fail(err, ANCF_ERR_IO, "cannot write %s: %s", tmp,
                     strerror(errno));
  }
  int rc = vtu_write(&w, f, tmp, F->npts, F->ncells, err);
  vtu_free(&w);
  if (rc != ANCF_OK) {
    fclose(f);
    remove(tmp);
    return rc;
  }
  ANCF_CALL(ancf_file_close(f, tmp, 0, err));
  if (rename(tmp, path) != 0)
    return ancf_fail(err, ANCF_ERR_IO, "cannot rename %s to %s: %s", tmp,
                     path, strerror(errno));
  return ANCF_OK;
}

/* The frame of q, v written to path. */
static int write_frame(ancf_output *out, const char *path, double t,
                       const double *q, const double *v, ancf_error *err) {
  const ancf_case *cs = out->cs;
  vtk_frame F;
  memset(&F, 0, sizeof F);
  F.cs = cs;
  F.m = out->model;
  F.q = q;
  F.v = v;
  count(&F);
  int rc = frame_alloc(&F);
  if (rc != ANCF_OK) {
    frame_free(&F);
    return ancf_fail(err, ANCF_ERR_MEMORY, "out of memory for a VTU frame");
  }
  for (int b = 0; b < F.m->nbodies; b++) {
    const ancf_body *body = &F.m->bodies[b];
    if (surface_body(cs, body))
      fill_surface(&F, body);
    else
      for (int k = body->first_element;
           k < body->first_element + body->nelements; k++)
        fill_element(&F, k);
  }
  rc = write_file(&F, t, path, err);
  frame_free(&F);
  return rc;
}

int ancf_output_write_vtu_named(ancf_output *out, const char *name, double t,
                                const double *q, const double *v,
                                ancf_error *err) {
  char path[1400];
  snprintf(path, sizeof path, "%s/vtk/%s.vtu", out->directory, name);
  return write_frame(out, path, t, q, v, err);
}

int ancf_output_write_vtu(ancf_output *out, long step, double t,
                          const double *q, const double *v, ancf_error *err) {
  const ancf_case *cs = out->cs;
  char name[256], path[1400];
  snprintf(name, sizeof name, "%s_%06ld.vtu", cs->name, step);
  snprintf(path, sizeof path, "%s/vtk/%s", out->directory, name);
  ANCF_CALL(write_frame(out, path, t, q, v, err));
  /* a load factor that goes down (arc length) is no time axis for a
   * viewer, which sorts by timestep: use the increment number there */
  fprintf(out->pvd, "<DataSet timestep=\"%.12g\" part=\"0\" file=\"%s\"/>\n",
          out->pvd_by_step ? (double)step : t, name);
  snprintf(path, sizeof path, "%s/vtk/%s.pvd", out->directory, cs->name);
  ANCF_CALL(ancf_file_flush(out->pvd, path, 0, err));
  out->vtk_files++;
  return ANCF_OK;
}
