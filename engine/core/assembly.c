/* assembly.c - global residual and sparse Jacobian (see assembly.h).
 *
 * Pattern: every pair of free coordinates that share an element is a
 * structural entry (kept even when its value is 0, so KLU's symbolic
 * analysis stays valid, docs/solver-stack.md). Built once by ancf_csc_build
 * (csc.c), which also gives each element-block entry its position in the
 * value array. Evaluation only scatters.
 */
#include "engine/core/assembly.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "engine/core/force_assembly.h"
#include "engine/linalg/sparse.h"

static void assembly_free_threads(ancf_assembly *a);

/* Free index of local coordinate i of element k (or -1). */
static void element_dofs(const ancf_scene *m, int k, int *dofs) {
  int pos = 0;
  for (int a = m->element_node_start[k]; a < m->element_node_start[k + 1];
       a++) {
    int node = m->element_nodes[a];
    for (int c = 0; c < m->node_ncoord[node]; c++)
      dofs[pos++] = m->dof_of_coord[m->node_offset[node] + c];
  }
}

static void scatter_vector(const ancf_scene *m, int k, const double *f,
                           double *R) {
  int pos = 0;
  for (int n = m->element_node_start[k]; n < m->element_node_start[k + 1];
       n++) {
    int node = m->element_nodes[n];
    for (int c = 0; c < m->node_ncoord[node]; c++) {
      int d = m->dof_of_coord[m->node_offset[node] + c];
      if (d >= 0)
        R[d] += f[pos];
      pos++;
    }
  }
}

/* Run-length form of element_map (see assembly.h): two passes, count and
 * fill. A run never crosses an entry without a position. */
static int build_scatter_runs(ancf_assembly *a, ancf_error *err) {
  const ancf_scene *m = a->scene;
  int64_t nruns = 0;
  for (int pass = 0; pass < 2; pass++) {
    int64_t r = 0;
    for (int k = 0; k < m->nelements; k++) {
      int nn = m->element_type[k]->ndof * m->element_type[k]->ndof;
      const int64_t *map = a->element_map + a->element_map_start[k];
      if (pass)
        a->run_start[k] = r;
      for (int i = 0; i < nn; i++) {
        if (map[i] < 0)
          continue;
        if (i > 0 && map[i - 1] >= 0 && map[i] == map[i - 1] + 1) {
          if (pass)
            a->run_len[r - 1]++;
          continue;
        }
        if (pass) {
          a->run_k[r] = i;
          a->run_len[r] = 1;
          a->run_pos[r] = map[i];
        }
        r++;
      }
    }
    if (pass) {
      a->run_start[m->nelements] = r;
    } else {
      nruns = r;
      a->run_start = malloc(((size_t)m->nelements + 1) * sizeof(int64_t));
      a->run_pos = malloc(((size_t)nruns + 1) * sizeof(int64_t));
      a->run_k = malloc(((size_t)nruns + 1) * sizeof(int32_t));
      a->run_len = malloc(((size_t)nruns + 1) * sizeof(int32_t));
      if (!a->run_start || !a->run_pos || !a->run_k || !a->run_len)
        return ancf_fail(err, ANCF_ERR_MEMORY,
                         "out of memory building the sparsity pattern");
    }
  }
  return ANCF_OK;
}

/* values += sign * K of element k (its runs). */
static void scatter_matrix(const ancf_assembly *a, int k, const double *K,
                           double sign, double *values) {
  for (int64_t r = a->run_start[k]; r < a->run_start[k + 1]; r++) {
    double *v = values + a->run_pos[r];
    const double *src = K + a->run_k[r];
    const int len = a->run_len[r];
    for (int t = 0; t < len; t++)
      v[t] += sign * src[t];
  }
}

/* Work space of the assembly, sized for the largest element. */
static int assembly_alloc(ancf_assembly *a, size_t nelem, size_t ndiag) {
  const ancf_scene *m = a->scene;
  int nd = m->max_element_ndof;
  a->element_map_start = malloc(((size_t)m->nelements + 1) * sizeof(int64_t));
  a->element_map = malloc((nelem ? nelem : 1) * sizeof(int64_t));
  a->node_diag_start = malloc(((size_t)m->nnodes + 1) * sizeof(int64_t));
  a->node_diag_map = malloc((ndiag ? ndiag : 1) * sizeof(int64_t));
  a->q = malloc((size_t)m->ncoord * sizeof(double));
  a->e = malloc((size_t)nd * sizeof(double));
  a->f = malloc((size_t)nd * sizeof(double));
  a->K = malloc((size_t)nd * (size_t)nd * sizeof(double));
  a->fd_length = malloc(((size_t)m->nelements + 1) * sizeof(double));
  a->fd_plus = malloc((size_t)nd * sizeof(double));
  a->fd_minus = malloc((size_t)nd * sizeof(double));
  a->constant_force = calloc((size_t)m->nloads + 1, sizeof(double *));
  a->v_full = malloc(((size_t)m->ncoord + 1) * sizeof(double));
  return ancf_force_alloc(a) && a->v_full && a->element_map_start && a->element_map && a->node_diag_start &&
         a->node_diag_map && a->q && a->e && a->f && a->K && a->fd_length &&
         a->fd_plus && a->fd_minus && a->constant_force;
}

/* (row, col) of every free entry of the element blocks, then of every
 * node's diagonal block (for state-dependent loads such as end moments;
 * those entries are inside the element blocks already), the maps holding
 * the pair index of each block entry (-1 for an eliminated coordinate).
 * Returns the number of pairs. */
static int64_t assembly_pairs(ancf_assembly *a, int *dofs, int64_t *rows,
                              int64_t *cols) {
  const ancf_scene *m = a->scene;
  int64_t k_all = 0, k_free = 0;
  for (int k = 0; k < m->nelements; k++) {
    int ndof = m->element_type[k]->ndof;
    a->element_map_start[k] = k_all;
    element_dofs(m, k, dofs);
    for (int j = 0; j < ndof; j++)
      for (int i = 0; i < ndof; i++, k_all++) {
        int free_entry = dofs[i] >= 0 && dofs[j] >= 0;
        a->element_map[k_all] = free_entry ? k_free : -1;
        if (free_entry) {
          rows[k_free] = dofs[i];
          cols[k_free++] = dofs[j];
        }
      }
  }
  a->element_map_start[m->nelements] = k_all;
  k_all = 0;
  for (int k = 0; k < m->nnodes; k++) {
    int nc = m->node_ncoord[k], off = m->node_offset[k];
    a->node_diag_start[k] = k_all;
    for (int j = 0; j < nc; j++)
      for (int i = 0; i < nc; i++, k_all++) {
        int di = m->dof_of_coord[off + i], dj = m->dof_of_coord[off + j];
        a->node_diag_map[k_all] = di >= 0 && dj >= 0 ? k_free : -1;
        if (di >= 0 && dj >= 0) {
          rows[k_free] = di;
          cols[k_free++] = dj;
        }
      }
  }
  a->node_diag_start[m->nnodes] = k_all;
  return ancf_force_pairs(a, k_free, rows, cols);
}

/* The CSC pattern of the pairs and each block entry's position in it. */
static int assembly_pattern(ancf_assembly *a, size_t nelem, size_t ndiag,
                            ancf_error *err) {
  size_t np = nelem + ndiag + ancf_force_pattern_entries(a->scene);
  int *dofs = malloc(((size_t)a->scene->max_element_ndof + 1) * sizeof(int));
  int64_t *rows = malloc((np ? np : 1) * sizeof(int64_t));
  int64_t *cols = malloc((np ? np : 1) * sizeof(int64_t));
  int64_t *pos = malloc((np ? np : 1) * sizeof(int64_t));
  int rc = dofs && rows && cols && pos
               ? ANCF_OK
               : ancf_fail(err, ANCF_ERR_MEMORY,
                           "out of memory building the sparsity pattern");
  ancf_csc A;
  if (rc == ANCF_OK) {
    int64_t npairs = assembly_pairs(a, dofs, rows, cols);
    rc = ancf_csc_build(a->n, npairs, rows, cols, &A, pos, err);
  }
  if (rc == ANCF_OK) {
    a->nnz = A.nnz;
    a->colptr = A.colptr;
    a->rowind = A.rowind;
    /* pair index -> position in the value array */
    for (size_t k = 0; k < nelem; k++)
      if (a->element_map[k] >= 0)
        a->element_map[k] = pos[a->element_map[k]];
    for (size_t k = 0; k < ndiag; k++)
      if (a->node_diag_map[k] >= 0)
        a->node_diag_map[k] = pos[a->node_diag_map[k]];
    ancf_force_remap(a, pos);
  }
  free(dofs);
  free(rows);
  free(cols);
  free(pos);
  return rc;
}

/* Element size (largest distance of a node from the first one in the
 * reference state): the scale of the finite-difference steps of positions. */
static void assembly_fd_lengths(ancf_assembly *a) {
  const ancf_scene *m = a->scene;
  for (int k = 0; k < m->nelements; k++) {
    int first = m->element_nodes[m->element_node_start[k]];
    const double *r0 = m->q_ref + m->node_offset[first];
    double size = 0.0;
    for (int n = m->element_node_start[k]; n < m->element_node_start[k + 1];
         n++) {
      const double *r = m->q_ref + m->node_offset[m->element_nodes[n]];
      double dx = r[0] - r0[0], dy = r[1] - r0[1], dz = r[2] - r0[2];
      size = fmax(size, sqrt(dx * dx + dy * dy + dz * dz));
    }
    a->fd_length[k] = size > 0.0 ? size : 1.0;
  }
}

/* The sink of a constant_force load type: Q added into the kept vector. */
static void keep_node_force(void *ctx, int node, int first, int n,
                            const double *Q) {
  ancf_assembly *a = ctx;
  const ancf_scene *m = a->scene;
  for (int c = 0; c < n; c++) {
    int d = m->dof_of_coord[m->node_offset[node] + first + c];
    if (d >= 0)
      a->kept[d] += Q[c];
  }
}

static void keep_element_force(void *ctx, int k, const double *Q) {
  ancf_assembly *a = ctx;
  scatter_vector(a->scene, k, Q, a->kept);
}

/* The generalized force of every constant (dead) load at factor 1, once:
 * the loads with a constant_force op (gravity: an element integral). */
static int assembly_constant_loads(ancf_assembly *a, ancf_error *err) {
  const ancf_scene *m = a->scene;
  ancf_load_sink sink = {a,       keep_node_force, NULL, keep_element_force,
                         NULL,    a->e,            a->f, a->K};
  for (int l = 0; l < m->nloads; l++) {
    const ancf_load *ld = &m->loads[l];
    if (!ld->type->constant_force)
      continue;
    a->kept = a->constant_force[l] = calloc((size_t)a->n + 1, sizeof(double));
    if (!a->kept)
      return ancf_fail(err, ANCF_ERR_MEMORY, "out of memory");
    ANCF_CALL(ld->type->constant_force(ld, m, &sink, err));
  }
  a->kept = NULL;
  return ANCF_OK;
}

int ancf_assembly_create(const ancf_scene *m, int jacobian_finite_difference,
                         ancf_assembly **out, ancf_error *err) {
  *out = NULL;
  ancf_assembly *a = calloc(1, sizeof *a);
  if (!a)
    return ancf_fail(err, ANCF_ERR_MEMORY, "out of memory");
  a->scene = m;
  a->n = m->ndof;
  a->jacobian_finite_difference = jacobian_finite_difference;
  size_t nelem = 0, ndiag = 0;
  for (int k = 0; k < m->nelements; k++)
    nelem += (size_t)m->element_type[k]->ndof * (size_t)m->element_type[k]->ndof;
  for (int k = 0; k < m->nnodes; k++)
    ndiag += (size_t)m->node_ncoord[k] * (size_t)m->node_ncoord[k];
  int rc = assembly_alloc(a, nelem, ndiag)
               ? ANCF_OK
               : ancf_fail(err, ANCF_ERR_MEMORY,
                           "out of memory building the sparsity pattern");
  if (rc == ANCF_OK)
    rc = assembly_pattern(a, nelem, ndiag, err);
  if (rc == ANCF_OK)
    rc = build_scatter_runs(a, err);
  if (rc == ANCF_OK) {
    /* the runs replace the map (10.6 MB on the 32x32 plate) */
    free(a->element_map);
    free(a->element_map_start);
    a->element_map = NULL;
    a->element_map_start = NULL;
    assembly_fd_lengths(a);
    rc = assembly_constant_loads(a, err);
  }
  if (rc == ANCF_OK)
    rc = ancf_assembly_set_threads(a, 1, err);
  if (rc == ANCF_OK)
    ancf_assembly_state_reset(a, m->q_init ? m->q_init : m->q_ref);
  if (rc != ANCF_OK) {
    ancf_assembly_free(a);
    return rc;
  }
  *out = a;
  return ANCF_OK;
}

void ancf_assembly_free(ancf_assembly *a) {
  if (!a)
    return;
  for (int l = 0; a->constant_force && l < a->scene->nloads; l++)
    free(a->constant_force[l]);
  free(a->constant_force);
  free(a->colptr);
  free(a->rowind);
  free(a->element_map);
  free(a->run_start);
  free(a->run_pos);
  free(a->run_k);
  free(a->run_len);
  free(a->element_map_start);
  free(a->node_diag_map);
  free(a->node_diag_start);
  free(a->q);
  free(a->e);
  free(a->f);
  free(a->K);
  free(a->fd_length);
  free(a->fd_plus);
  free(a->fd_minus);
  free(a->v_full);
  ancf_force_free(a);
  assembly_free_threads(a);
  free(a);
}

static int element_failure(const ancf_scene *m, int k, double t,
                           ancf_error *err) {
  int b = ancf_scene_body_of_element(m, k);
  return ancf_fail(err, ANCF_ERR_SOLVE,
                   "at t = %.6g: element %d of body '%s' (%s) reached a "
                   "degenerate state (zero tangent, or a value that is not "
                   "finite); try smaller load increments or a smaller time "
                   "step",
                   t, k - m->bodies[b].first_element, m->bodies[b].name,
                   m->element_type[k]->name);
}

static int all_finite(const double *x, int64_t n) {
  double s = 0.0;
  for (int64_t i = 0; i < n; i++)
    s += x[i] * 0.0; /* NaN for a NaN or an Inf, 0 otherwise */
  return s == 0.0;
}

/* An assembled value is not finite (found by one sum over the assembled
 * vector/matrix): only now find where it came from - the state itself, the
 * first element whose force or stiffness block is not finite, or the loads. */
static int locate_non_finite(ancf_assembly *a, const double *u, double t,
                             int jacobian, ancf_error *err) {
  const ancf_scene *m = a->scene;
  for (int64_t i = 0; i < a->n; i++)
    if (!isfinite(u[i])) {
      int coord = m->coord_of_dof[i], node = m->coord_node[coord];
      return ancf_fail(err, ANCF_ERR_SOLVE,
                       "at t = %.6g: the state is not finite (coordinate %d "
                       "of node %d, body '%s'): the iteration diverged; try "
                       "a smaller step or load increment",
                       t, coord - m->node_offset[node], node,
                       m->bodies[m->node_body[node]].name);
    }
  for (int k = 0; k < m->nelements; k++) {
    const ancf_element_type *T = m->element_type[k];
    ancf_scene_gather(m, k, a->q, a->e);
    int bad = jacobian ? T->elastic_jacobian(ancf_scene_element_data(m, k),
                                             a->e, a->f, a->K)
                       : T->elastic_force(ancf_scene_element_data(m, k), a->e,
                                          a->f);
    if (bad == 0)
      bad = !all_finite(a->f, T->ndof) ||
            (jacobian && !all_finite(a->K, (int64_t)T->ndof * T->ndof));
    if (bad) {
      int b = ancf_scene_body_of_element(m, k);
      return ancf_fail(
          err, ANCF_ERR_SOLVE,
          "at t = %.6g: element %d of body '%s' (%s, element %d of the "
          "scene) gives a %s that is not finite (NaN or Inf) at this state: "
          "the state is far from a physical one (a diverging iteration) or "
          "the material/section values overflow; try a smaller time step or "
          "load increment, and check E, rho and the section",
          t, k - m->bodies[b].first_element, m->bodies[b].name, T->name, k,
          jacobian ? "force or stiffness" : "force");
    }
  }
  return ancf_fail(err, ANCF_ERR_SOLVE,
                   "at t = %.6g: the applied loads are not finite at this "
                   "state (a load on a vanishing gradient, or values that "
                   "overflow); check the loads' values",
                   t);
}

/* The sink of the loads' apply op (load.h): -Q into R, -dQ into the
 * Jacobian's values (a->R, a->vals: the arrays being assembled). */
static void sub_node_force(void *ctx, int node, int first, int n,
                           const double *Q) {
  ancf_assembly *a = ctx;
  const ancf_scene *m = a->scene;
  if (!a->R)
    return;
  for (int c = 0; c < n; c++) {
    int d = m->dof_of_coord[m->node_offset[node] + first + c];
    if (d >= 0)
      a->R[d] -= Q[c];
  }
}

static void sub_node_stiffness(void *ctx, int node, int first, int n,
                               const double *dQ) {
  ancf_assembly *a = ctx;
  const int64_t *map = a->node_diag_map + a->node_diag_start[node];
  int nc = a->scene->node_ncoord[node];
  for (int j = 0; j < n; j++)
    for (int i = 0; i < n; i++) {
      int64_t p = map[(first + j) * nc + (first + i)];
      if (p >= 0)
        a->vals[p] -= dQ[j * n + i];
    }
}

static void sub_element_force(void *ctx, int k, const double *Q) {
  ancf_assembly *a = ctx;
  if (!a->R)
    return;
  const ancf_scene *m = a->scene;
  int pos = 0;
  for (int n = m->element_node_start[k]; n < m->element_node_start[k + 1];
       n++) {
    int node = m->element_nodes[n];
    for (int c = 0; c < m->node_ncoord[node]; c++, pos++) {
      int d = m->dof_of_coord[m->node_offset[node] + c];
      if (d >= 0)
        a->R[d] -= Q[pos];
    }
  }
}

static void sub_element_stiffness(void *ctx, int k, const double *dQ) {
  ancf_assembly *a = ctx;
  scatter_matrix(a, k, dQ, -1.0, a->vals);
}

/* Adds -Q(q, t) into R (over free coordinates; skipped if R is NULL); with
 * vals != NULL also the load stiffness -dQ/dq into the CSC values. */
static int add_external_loads(ancf_assembly *a, double t, double *R,
                              double *vals, ancf_error *err) {
  const ancf_scene *m = a->scene;
  a->R = R;
  a->vals = vals;
  ancf_load_sink sink = {a,
                         sub_node_force,
                         vals ? sub_node_stiffness : NULL,
                         sub_element_force,
                         vals ? sub_element_stiffness : NULL,
                         a->e,
                         a->f,
                         a->K};
  for (int l = 0; l < m->nloads; l++) {
    const ancf_load *ld = &m->loads[l];
    double s = ancf_ramp_value(&ld->ramp, t);
    const double *g = a->constant_force[l];
    if (g) { /* a constant load, kept at factor 1 */
      for (int64_t d = 0; R && d < a->n; d++)
        R[d] -= s * g[d];
      continue;
    }
    if (!R && !vals)
      continue;
    ANCF_CALL(ld->type->apply(ld, m, a->q, s, t, &sink, err));
  }
  return ANCF_OK;
}

/* ---- the element loops ----------------------------------------------------
 * On one thread: each element evaluated and scattered in turn. On the
 * pool's threads (ancf_assembly_set_threads): batches of ASSEMBLY_BATCH
 * elements, evaluated in parallel into their own slots, then scattered in
 * element order on the caller's thread, so that every sum is formed in the
 * same order as on one thread: the same bits for any thread count. A
 * failure names the first failing element (the lowest index), as on one
 * thread. */
#define ASSEMBLY_BATCH 128


/* Element k's force f (and with K its Jacobian) from the coordinates q,
 * on the scratch w; non-zero: the element failed. */
static int element_eval(const ancf_assembly *a, ancf_assembly_work *w, int k,
                        double *f, double *K) {
  const ancf_scene *m = a->scene;
  const ancf_element_type *T = m->element_type[k];
  ancf_scene_gather(m, k, a->q, w->e);
  if (!K)
    return T->elastic_force(ancf_scene_element_data(m, k), w->e, f);
  return a->jacobian_finite_difference
             ? ancf_assembly_element_jacobian_fd(a, w, k, f, K)
             : T->elastic_jacobian(ancf_scene_element_data(m, k), w->e, f, K);
}

static int element_forces_serial(ancf_assembly *a, double *R) {
  const ancf_scene *m = a->scene;
  for (int k = 0; k < m->nelements; k++) {
    if (element_eval(a, &a->work[0], k, a->f, NULL) != 0)
      return k;
    scatter_vector(m, k, a->f, R);
  }
  return -1;
}

static int element_jacobians_serial(ancf_assembly *a, double *values,
                                    double *R) {
  const ancf_scene *m = a->scene;
  for (int k = 0; k < m->nelements; k++) {
    if (element_eval(a, &a->work[0], k, R ? a->f : NULL, a->K) != 0)
      return k;
    scatter_matrix(a, k, a->K, 1.0, values);
    if (R)
      scatter_vector(m, k, a->f, R);
  }
  return -1;
}

/* One batch of elements k0 + [begin, end) on thread `worker`. */
typedef struct assembly_batch {
  ancf_assembly *a;
  int k0, jacobian, with_f;
} assembly_batch;

static void assembly_batch_job(void *ctx, int worker, int begin, int end) {
  const assembly_batch *B = ctx;
  ancf_assembly *a = B->a;
  ancf_assembly_work *w = &a->work[worker];
  size_t nd = (size_t)a->scene->max_element_ndof;
  for (int i = begin; i < end; i++) {
    int k = B->k0 + i;
    double *f = B->with_f ? a->chunk_f + (size_t)i * nd : NULL;
    double *K = B->jacobian ? a->chunk_K + (size_t)i * nd * nd : NULL;
    if (element_eval(a, w, k, f, K) != 0 && (w->bad < 0 || k < w->bad))
      w->bad = k;
  }
}

/* The batch [k0, k1) in parallel; the first failing element or -1. */
static int assembly_run_batch(ancf_assembly *a, int k0, int k1, int jacobian,
                              int with_f) {
  assembly_batch B = {a, k0, jacobian, with_f};
  int nt = ancf_pool_threads(a->pool), bad = -1;
  for (int t = 0; t < nt; t++)
    a->work[t].bad = -1;
  ancf_pool_run(a->pool, k1 - k0, assembly_batch_job, &B);
  for (int t = 0; t < nt; t++)
    if (a->work[t].bad >= 0 && (bad < 0 || a->work[t].bad < bad))
      bad = a->work[t].bad;
  return bad;
}

static int element_forces_parallel(ancf_assembly *a, double *R) {
  const ancf_scene *m = a->scene;
  size_t nd = (size_t)m->max_element_ndof;
  for (int k0 = 0; k0 < m->nelements; k0 += ASSEMBLY_BATCH) {
    int k1 = k0 + ASSEMBLY_BATCH < m->nelements ? k0 + ASSEMBLY_BATCH
                                                 : m->nelements;
    int bad = assembly_run_batch(a, k0, k1, 0, 1);
    if (bad >= 0)
      return bad;
    for (int k = k0; k < k1; k++)
      scatter_vector(m, k, a->chunk_f + (size_t)(k - k0) * nd, R);
  }
  return -1;
}

static int element_jacobians_parallel(ancf_assembly *a, double *values,
                                      double *R) {
  const ancf_scene *m = a->scene;
  size_t nd = (size_t)m->max_element_ndof;
  for (int k0 = 0; k0 < m->nelements; k0 += ASSEMBLY_BATCH) {
    int k1 = k0 + ASSEMBLY_BATCH < m->nelements ? k0 + ASSEMBLY_BATCH
                                                 : m->nelements;
    int bad = assembly_run_batch(a, k0, k1, 1, R != NULL);
    if (bad >= 0)
      return bad;
    for (int k = k0; k < k1; k++) {
      scatter_matrix(a, k, a->chunk_K + (size_t)(k - k0) * nd * nd, 1.0,
                     values);
      if (R)
        scatter_vector(m, k, a->chunk_f + (size_t)(k - k0) * nd, R);
    }
  }
  return -1;
}

/* Threads pay off once a loop has more work than waking them costs (at
 * least min_items items, ASSEMBLY_BATCH elements, each costlier than the
 * wake-up). That is measured per loop: its first two calls run on one
 * thread, the next two on all (the first of each pair warms caches and
 * buffers, the second is timed), and the faster way is kept (on 2 cores
 * the 128- and 512-element cables, 0.1 us per beam force, were 3 times
 * slower on two threads; the shells, 1 us, faster). The choice changes
 * the time, never the bits. ancf_assembly_threads_timed gets each call's
 * time. */
int ancf_assembly_threads_pay(const ancf_assembly *a, int loop, int items,
                              int min_items) {
  if (!a->pool || ancf_pool_threads(a->pool) < 2 || items < min_items)
    return 0;
  if (a->use_threads[loop] >= 0)
    return a->use_threads[loop];
  return a->tune_calls[loop] >= 2; /* calls 0, 1: one thread; 2, 3: all */
}

void ancf_assembly_threads_timed(ancf_assembly *a, int loop, int items,
                                 int min_items, double seconds) {
  if (!a->pool || ancf_pool_threads(a->pool) < 2 || items < min_items ||
      a->use_threads[loop] >= 0)
    return;
  int call = a->tune_calls[loop]++;
  if (call == 1)
    a->tune_serial[loop] = seconds;
  else if (call == 3)
    a->use_threads[loop] = seconds < 0.9 * a->tune_serial[loop];
}

static void assembly_free_threads(ancf_assembly *a) {
  ancf_pool_free(a->pool);
  a->pool = NULL;
  for (int t = 1; a->work && t < a->nwork; t++) {
    free(a->work[t].e);
    free(a->work[t].f);
    free(a->work[t].K);
    free(a->work[t].fd_plus);
    free(a->work[t].fd_minus);
  }
  free(a->work);
  free(a->chunk_f);
  free(a->chunk_K);
  ancf_force_free_threads(a);
  a->work = NULL;
  a->chunk_f = a->chunk_K = NULL;
  a->nwork = 0;
}

int ancf_assembly_set_threads(ancf_assembly *a, int nthreads,
                              ancf_error *err) {
  assembly_free_threads(a);
  size_t nd = (size_t)a->scene->max_element_ndof;
  if (nthreads < 1)
    nthreads = 1;
  a->work = calloc((size_t)nthreads, sizeof *a->work);
  if (!a->work)
    return ancf_fail(err, ANCF_ERR_MEMORY, "out of memory");
  a->nwork = nthreads;
  for (int loop = 0; loop < ANCF_NLOOPS; loop++) {
    a->tune_calls[loop] = 0;
    a->tune_serial[loop] = 0.0;
    a->use_threads[loop] = -1;
  }
  a->work[0] = (ancf_assembly_work){a->e, a->f, a->K, a->fd_plus,
                                    a->fd_minus, -1};
  if (nthreads == 1)
    return ANCF_OK;
  for (int t = 1; t < nthreads; t++) {
    ancf_assembly_work *w = &a->work[t];
    w->e = malloc(nd * sizeof(double));
    w->f = malloc(nd * sizeof(double));
    w->K = malloc(nd * nd * sizeof(double));
    w->fd_plus = malloc(nd * sizeof(double));
    w->fd_minus = malloc(nd * sizeof(double));
    if (!w->e || !w->f || !w->K || !w->fd_plus || !w->fd_minus)
      return ancf_fail(err, ANCF_ERR_MEMORY, "out of memory");
  }
  a->chunk_f = malloc(ASSEMBLY_BATCH * nd * sizeof(double));
  a->chunk_K = malloc(ASSEMBLY_BATCH * nd * nd * sizeof(double));
  if (!a->chunk_f || !a->chunk_K || !ancf_force_alloc_threads(a, nthreads))
    return ancf_fail(err, ANCF_ERR_MEMORY, "out of memory");
  return ancf_pool_create(nthreads, &a->pool, err);
}

int ancf_assembly_static_residual(ancf_assembly *a, const double *u, double t,
                                  double *R, ancf_error *err) {
  return ancf_assembly_residual(a, u, NULL, t, R, err);
}

int ancf_assembly_residual(ancf_assembly *a, const double *u, const double *w,
                           double t, double *R, ancf_error *err) {
  const ancf_scene *m = a->scene;
  double t_call = ancf_clock();
  ancf_scene_expand(m, u, a->q);
  memset(R, 0, (size_t)a->n * sizeof *R);
  double t_elements = ancf_clock();
  int bad = ancf_assembly_threads_pay(a, ANCF_LOOP_ELEMENT_FORCES,
                                      m->nelements, ASSEMBLY_BATCH)
                ? element_forces_parallel(a, R)
                : element_forces_serial(a, R);
  if (bad >= 0)
    return element_failure(m, bad, t, err);
  ancf_assembly_threads_timed(a, ANCF_LOOP_ELEMENT_FORCES, m->nelements,
                              ASSEMBLY_BATCH, ancf_clock() - t_elements);
  ancf_timer_add(&a->timings.element_forces, t_elements, m->nelements);
  int rc = add_external_loads(a, t, R, NULL, err);
  if (rc == ANCF_OK)
    rc = ancf_force_assemble(a, ancf_force_velocities(a, w), t, R, NULL, NULL,
                             err);
  ancf_timer_add(&a->timings.residual_assembly, t_call, 1);
  if (rc != ANCF_OK)
    return rc;
  if (!all_finite(R, a->n))
    return locate_non_finite(a, u, t, 0, err);
  return ANCF_OK;
}

int ancf_assembly_static_jacobian(ancf_assembly *a, const double *u, double t,
                                  double *values, double *R, ancf_error *err) {
  return ancf_assembly_jacobian(a, u, NULL, t, values, NULL, R, err);
}

int ancf_assembly_jacobian(ancf_assembly *a, const double *u, const double *w,
                           double t, double *values, double *damping,
                           double *R, ancf_error *err) {
  const ancf_scene *m = a->scene;
  double t_call = ancf_clock();
  ancf_scene_expand(m, u, a->q);
  memset(values, 0, (size_t)a->nnz * sizeof *values);
  if (R)
    memset(R, 0, (size_t)a->n * sizeof *R);
  double t_elements = ancf_clock();
  int bad = ancf_assembly_threads_pay(a, ANCF_LOOP_ELEMENT_JACOBIANS,
                                      m->nelements, ASSEMBLY_BATCH)
                ? element_jacobians_parallel(a, values, R)
                : element_jacobians_serial(a, values, R);
  if (bad >= 0)
    return element_failure(m, bad, t, err);
  ancf_assembly_threads_timed(a, ANCF_LOOP_ELEMENT_JACOBIANS, m->nelements,
                              ASSEMBLY_BATCH, ancf_clock() - t_elements);
  ancf_timer_add(&a->timings.element_jacobians, t_elements, m->nelements);
  int rc = add_external_loads(a, t, R, values, err);
  if (damping)
    memset(damping, 0, (size_t)a->nnz * sizeof *damping);
  if (rc == ANCF_OK)
    rc = ancf_force_assemble(a, ancf_force_velocities(a, w), t, R, values,
                             damping, err);
  ancf_timer_add(&a->timings.jacobian_assembly, t_call, 1);
  if (rc != ANCF_OK)
    return rc;
  if (!all_finite(values, a->nnz) || (R && !all_finite(R, a->n)))
    return locate_non_finite(a, u, t, 1, err);
  return ANCF_OK;
}

void ancf_assembly_mass(ancf_assembly *a, double *values) {
  const ancf_scene *m = a->scene;
  memset(values, 0, (size_t)a->nnz * sizeof *values);
  for (int k = 0; k < m->nelements; k++) {
    const ancf_element_type *T = m->element_type[k];
    T->mass(ancf_scene_element_data(m, k), a->K);
    scatter_matrix(a, k, a->K, 1.0, values);
  }
}

int ancf_assembly_strain_energy(ancf_assembly *a, const double *u, double *U,
                                ancf_error *err) {
  const ancf_scene *m = a->scene;
  ancf_scene_expand(m, u, a->q);
  double sum = 0.0;
  for (int k = 0; k < m->nelements; k++) {
    double Uk;
    ancf_scene_gather(m, k, a->q, a->e);
    if (m->element_type[k]->energy(ancf_scene_element_data(m, k), a->e, &Uk) !=
        0)
      return element_failure(m, k, 0.0, err);
    sum += Uk;
  }
  *U = sum;
  return ANCF_OK;
}

/* Size of the applied loads (largest over lambda = 0 and 1), for the
 * residual scale: each load type's own measure (load.h: forces, moments /
 * L_ref, loads per length * L_ref, the weight of the bodies under
 * gravity). */
double ancf_assembly_load_scale(const ancf_assembly *a, double L_ref) {
  const ancf_scene *m = a->scene;
  double F = 0.0;
  for (int l = 0; l < m->nloads; l++) {
    const ancf_load *ld = &m->loads[l];
    double s = fmax(fabs(ancf_ramp_value(&ld->ramp, 1.0)),
                    fabs(ancf_ramp_value(&ld->ramp, 0.0)));
    F = fmax(F, ld->type->size(ld, m, s, L_ref, a->constant_force[l]));
  }
  return F > 0.0 ? F : 1.0;
}
