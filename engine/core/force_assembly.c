/* force_assembly.c - the force elements in the assembly (see
 * force_assembly.h and force_element.h). Each element's block couples every
 * pair of its nodes' free coordinates: those entries are structural (kept
 * at 0 when the element gives nothing), so the pattern, and KLU's analysis,
 * never change. The elements are few; they are evaluated on the caller's
 * thread after the element loops. */
#include "engine/core/force_assembly.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

size_t ancf_force_pattern_entries(const ancf_scene *m) {
  size_t n = 0;
  for (int f = 0; f < m->nforces; f++)
    n += (size_t)m->forces[f].ncoord * (size_t)m->forces[f].ncoord;
  return n;
}

/* The q index of local coordinate i of force element fe. */
static int force_coord(const ancf_scene *m, const ancf_force_element *fe,
                       int i) {
  for (int k = 0; k < fe->nnodes; k++) {
    int nc = m->node_ncoord[fe->node[k]];
    if (i < nc)
      return m->node_offset[fe->node[k]] + i;
    i -= nc;
  }
  return -1;
}

int64_t ancf_force_pairs(ancf_assembly *a, int64_t k_free, int64_t *rows,
                         int64_t *cols) {
  const ancf_scene *m = a->scene;
  int64_t k_all = 0;
  for (int f = 0; f < m->nforces; f++) {
    const ancf_force_element *fe = &m->forces[f];
    a->force_map_start[f] = k_all;
    for (int j = 0; j < fe->ncoord; j++)
      for (int i = 0; i < fe->ncoord; i++, k_all++) {
        int di = m->dof_of_coord[force_coord(m, fe, i)];
        int dj = m->dof_of_coord[force_coord(m, fe, j)];
        a->force_map[k_all] = di >= 0 && dj >= 0 ? k_free : -1;
        if (di >= 0 && dj >= 0) {
          rows[k_free] = di;
          cols[k_free++] = dj;
        }
      }
  }
  a->force_map_start[m->nforces] = k_all;
  return k_free;
}

void ancf_force_remap(ancf_assembly *a, const int64_t *pos) {
  int64_t n = a->force_map_start[a->scene->nforces];
  for (int64_t k = 0; k < n; k++)
    if (a->force_map[k] >= 0)
      a->force_map[k] = pos[a->force_map[k]];
}

int ancf_force_alloc(ancf_assembly *a) {
  const ancf_scene *m = a->scene;
  size_t nc = ANCF_FORCE_MAX_COORDS;
  a->force_map_start = malloc(((size_t)m->nforces + 1) * sizeof(int64_t));
  a->force_map = malloc((ancf_force_pattern_entries(m) + 1) * sizeof(int64_t));
  a->force_scratch = malloc((4 * nc + 2 * nc * nc) * sizeof(double));
  a->force_zero = calloc((size_t)m->ncoord + 1, sizeof(double));
  return a->force_map_start && a->force_map && a->force_scratch &&
         a->force_zero;
}

void ancf_force_free(ancf_assembly *a) {
  free(a->force_map_start);
  free(a->force_map);
  free(a->force_scratch);
  free(a->force_zero);
}

/* Gathers fe's coordinates of the full vector q into x. */
static void force_gather(const ancf_scene *m, const ancf_force_element *fe,
                         const double *q, double *x) {
  int pos = 0;
  for (int k = 0; k < fe->nnodes; k++) {
    int nc = m->node_ncoord[fe->node[k]];
    memcpy(x + pos, q + m->node_offset[fe->node[k]], (size_t)nc * sizeof *x);
    pos += nc;
  }
}

/* values[map] -= B (an ncoord x ncoord block of fe). */
static void force_scatter_matrix(const ancf_assembly *a, int f,
                                 const double *B, double *values) {
  const int64_t *map = a->force_map + a->force_map_start[f];
  int n = a->scene->forces[f].ncoord;
  for (int k = 0; k < n * n; k++)
    if (map[k] >= 0)
      values[map[k]] -= B[k];
}

int ancf_force_assemble(ancf_assembly *a, const double *v, double t,
                        double *R, double *vals, double *damp,
                        ancf_error *err) {
  const ancf_scene *m = a->scene;
  const size_t nc = ANCF_FORCE_MAX_COORDS;
  double *x = a->force_scratch, *xv = x + nc, *Q = xv + nc;
  double *K = Q + nc, *C = K + nc * nc;
  for (int f = 0; f < m->nforces; f++) {
    const ancf_force_element *fe = &m->forces[f];
    int n = fe->ncoord;
    force_gather(m, fe, a->q, x);
    force_gather(m, fe, v ? v : a->force_zero, xv);
    memset(Q, 0, (size_t)n * sizeof *Q);
    if (vals)
      memset(K, 0, (size_t)n * (size_t)n * sizeof *K);
    if (damp)
      memset(C, 0, (size_t)n * (size_t)n * sizeof *C);
    ancf_force_eval ev = {x, xv, t, v == NULL, Q, vals ? K : NULL,
                          damp ? C : NULL};
    if (fe->type->eval(fe, &ev) != 0)
      return ancf_fail(err, ANCF_ERR_SOLVE,
                       "at t = %.6g: force element '%s' (%s) cannot be "
                       "evaluated at this state (coincident points, or a "
                       "value that is not finite)",
                       t, fe->name, fe->type->name);
    for (int i = 0; R && i < n; i++) {
      int d = m->dof_of_coord[force_coord(m, fe, i)];
      if (d >= 0)
        R[d] -= Q[i];
    }
    if (vals)
      force_scatter_matrix(a, f, K, vals);
    if (damp)
      force_scatter_matrix(a, f, C, damp);
  }
  return ANCF_OK;
}

int ancf_assembly_velocity_dependent(const ancf_assembly *a) {
  const ancf_scene *m = a->scene;
  for (int f = 0; f < m->nforces; f++)
    if (m->forces[f].type->velocity_dependent(&m->forces[f]))
      return 1;
  return 0;
}

int ancf_assembly_force_energy(ancf_assembly *a, const double *u, double t,
                               double *V, ancf_error *err) {
  const ancf_scene *m = a->scene;
  double *x = a->force_scratch, *Q = x + 2 * ANCF_FORCE_MAX_COORDS;
  ancf_scene_expand(m, u, a->q);
  *V = 0.0;
  for (int f = 0; f < m->nforces; f++) {
    const ancf_force_element *fe = &m->forces[f];
    force_gather(m, fe, a->q, x);
    ancf_force_eval ev = {x, a->force_zero, t, 0, Q, NULL, NULL};
    ancf_force_report r;
    if (fe->type->report(fe, &ev, &r) != 0)
      return ancf_fail(err, ANCF_ERR_SOLVE,
                       "force element '%s' (%s): its energy cannot be "
                       "evaluated at this state",
                       fe->name, fe->type->name);
    *V += r.energy;
  }
  return ANCF_OK;
}
