/* force_assembly.c - the force elements in the assembly (see
 * force_assembly.h and force_element.h). Each element's block couples every
 * pair of its nodes' free coordinates: those entries are structural (kept
 * at 0 when the element gives nothing), so the pattern, and KLU's analysis,
 * never change. The elements are few; they are evaluated on the caller's
 * thread after the element loops, the edge couplings on the pool's threads
 * when that is measured to pay (below). */
#include "engine/core/force_assembly.h"

#include "engine/core/contact/beam_contact.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

size_t ancf_force_pattern_entries(const ancf_scene *m) {
  size_t n = 0;
  for (int p = 0; p < m->ncontacts; p++)
    if (m->contacts[p].beams)
      n += (size_t)ancf_beam_contact_entries(m, &m->contacts[p]);
  for (int f = 0; f < ancf_scene_nforce_all(m); f++)
    n += (size_t)ancf_scene_force_at(m, f)->ncoord *
         (size_t)ancf_scene_force_at(m, f)->ncoord;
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
  for (int f = 0; f < ancf_scene_nforce_all(m); f++) {
    const ancf_force_element *fe = ancf_scene_force_at(m, f);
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
  a->force_map_start[ancf_scene_nforce_all(m)] = k_all;
  for (int p = 0; p < m->ncontacts; p++) /* beam against beam: bisected */
    if (m->contacts[p].beams)
      k_free = ancf_beam_contact_pairs(m, &m->contacts[p], k_free, rows, cols);
  return k_free;
}

void ancf_force_remap(ancf_assembly *a, const int64_t *pos) {
  int64_t n = a->force_map_start[ancf_scene_nforce_all(a->scene)];
  for (int64_t k = 0; k < n; k++)
    if (a->force_map[k] >= 0)
      a->force_map[k] = pos[a->force_map[k]];
}

int ancf_force_alloc(ancf_assembly *a) {
  const ancf_scene *m = a->scene;
  size_t nc = ANCF_FORCE_MAX_COORDS;
  a->force_map_start =
      malloc(((size_t)ancf_scene_nforce_all(m) + 1) * sizeof(int64_t));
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

const double *ancf_force_velocities(ancf_assembly *a, const double *w) {
  const ancf_scene *m = a->scene;
  if (!w)
    return NULL;
  for (int i = 0; i < m->ncoord; i++) {
    int d = m->dof_of_coord[i];
    a->v_full[i] = d >= 0 ? w[d] : 0.0;
  }
  return a->v_full;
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
static void force_scatter_matrix(const ancf_assembly *a, int f, const double *B,
                                 double *values) {
  const int64_t *map = a->force_map + a->force_map_start[f];
  int n = ancf_scene_force_at(a->scene, f)->ncoord;
  for (int k = 0; k < n * n; k++)
    if (map[k] >= 0)
      values[map[k]] -= B[k];
}

/* Force element f at the full coordinates a->q and velocities v (NULL:
 * statics) into Q and, when K / C are not NULL, dQ/dq and dQ/dv, on the
 * gather scratch x, xv; non-zero: it cannot be evaluated (why says why,
 * if it can). */
static int force_eval(const ancf_assembly *a, int f, const double *v,
                      double t, double *x, double *xv, double *Q, double *K,
                      double *C, char *why, size_t why_size) {
  const ancf_scene *m = a->scene;
  const ancf_force_element *fe = ancf_scene_force_at(m, f);
  const size_t n = (size_t)fe->ncoord;
  force_gather(m, fe, a->q, x);
  force_gather(m, fe, v ? v : a->force_zero, xv);
  memset(Q, 0, n * sizeof *Q);
  if (K)
    memset(K, 0, n * n * sizeof *K);
  if (C)
    memset(C, 0, n * n * sizeof *C);
  ancf_force_eval ev = {x, xv, t, v == NULL, Q, K, C, why, why_size};
  return fe->type->eval(fe, &ev);
}

static int force_failure(const ancf_scene *m, int f, double t,
                         const char *why, ancf_error *err) {
  const ancf_force_element *fe = ancf_scene_force_at(m, f);
  return ancf_fail(err, ANCF_ERR_SOLVE,
                   "at t = %.6g: force element '%s' (%s) cannot be "
                   "evaluated at this state: %s",
                   t, fe->name, fe->type->name,
                   why[0] ? why
                          : "coincident points, or a value that is not "
                            "finite");
}

/* R -= Q, vals -= K, damp -= C of force element f (each when not NULL). */
static void force_scatter(const ancf_assembly *a, int f, const double *Q,
                          const double *K, const double *C, double *R,
                          double *vals, double *damp) {
  const ancf_scene *m = a->scene;
  const ancf_force_element *fe = ancf_scene_force_at(m, f);
  for (int i = 0; R && i < fe->ncoord; i++) {
    int d = m->dof_of_coord[force_coord(m, fe, i)];
    if (d >= 0)
      R[d] -= Q[i];
  }
  if (vals)
    force_scatter_matrix(a, f, K, vals);
  if (damp)
    force_scatter_matrix(a, f, C, damp);
}

/* ---- the edge couplings on the pool's threads -------------------------------
 * Batches of COUPLING_BATCH couplings are evaluated in parallel into their
 * own slots, then scattered in order on the caller's thread: the same sums
 * in the same order as on one thread, so the same bits. The couplings are
 * pure functions of the coordinates (no state, no damping), which is what
 * makes this safe; the case's force elements and the contact elements stay
 * on the caller's thread. Whether it pays is timed per loop
 * (ancf_assembly_threads_pay). On 2 cores, the pull-out cylinder 8 x 12
 * with bending: exact (172 couplings, 53% of its time in them): see
 * docs/performance.md. */
#define COUPLING_BATCH 32

int ancf_force_alloc_threads(ancf_assembly *a, int nthreads) {
  const ancf_scene *m = a->scene;
  int n = 0;
  for (int c = 0; c < m->ncouplings; c++)
    if (m->couplings[c].ncoord > n)
      n = m->couplings[c].ncoord;
  a->coupling_ncoord = n;
  if (n == 0)
    return 1;
  const size_t slot = (size_t)n + (size_t)n * (size_t)n;
  a->coupling_x = malloc((size_t)nthreads * 2 * (size_t)n * sizeof(double));
  a->coupling_chunk = malloc(COUPLING_BATCH * slot * sizeof(double));
  return a->coupling_x && a->coupling_chunk;
}

void ancf_force_free_threads(ancf_assembly *a) {
  free(a->coupling_x);
  free(a->coupling_chunk);
  a->coupling_x = a->coupling_chunk = NULL;
  a->coupling_ncoord = 0;
}

typedef struct coupling_batch {
  ancf_assembly *a;
  int f0;       /* the batch's first force element index  */
  double t;
  int jacobian;
} coupling_batch;

static void coupling_batch_job(void *ctx, int worker, int begin, int end) {
  const coupling_batch *B = ctx;
  ancf_assembly *a = B->a;
  const size_t n = (size_t)a->coupling_ncoord, slot = n + n * n;
  double *x = a->coupling_x + (size_t)worker * 2 * n, *xv = x + n;
  for (int i = begin; i < end; i++) {
    double *Q = a->coupling_chunk + (size_t)i * slot;
    char why[8]; /* the reason is found again on one thread */
    if (force_eval(a, B->f0 + i, NULL, B->t, x, xv, Q,
                   B->jacobian ? Q + n : NULL, NULL, why, sizeof why) != 0 &&
        (a->work[worker].bad < 0 || B->f0 + i < a->work[worker].bad))
      a->work[worker].bad = B->f0 + i;
  }
}

/* The couplings [f0, f1) on the pool's threads (statics and dynamics
 * alike: they do not depend on v); the first that fails, or -1. */
static int couplings_parallel(ancf_assembly *a, int f0, int f1, double t,
                              double *R, double *vals) {
  const size_t n = (size_t)a->coupling_ncoord, slot = n + n * n;
  const int nt = ancf_pool_threads(a->pool);
  for (int b0 = f0; b0 < f1; b0 += COUPLING_BATCH) {
    const int b1 = b0 + COUPLING_BATCH < f1 ? b0 + COUPLING_BATCH : f1;
    coupling_batch B = {a, b0, t, vals != NULL};
    for (int w = 0; w < nt; w++)
      a->work[w].bad = -1;
    ancf_pool_run(a->pool, b1 - b0, coupling_batch_job, &B);
    for (int w = 0; w < nt; w++)
      if (a->work[w].bad >= 0)
        return a->work[w].bad; /* blocks are in order: the lowest first */
    for (int f = b0; f < b1; f++) {
      const double *Q = a->coupling_chunk + (size_t)(f - b0) * slot;
      force_scatter(a, f, Q, Q + n, NULL, R, vals, NULL);
    }
  }
  return -1;
}

/* The loop of ancf_force_assemble (timed there). */
static int force_assemble_all(ancf_assembly *a, const double *v, double t,
                              double *R, double *vals, double *damp, double *x,
                              double *xv, double *Q, double *K, double *C,
                              ancf_error *err) {
  const ancf_scene *m = a->scene;
  const int nall = ancf_scene_nforce_all(m);
  const int f_couplings = nall - m->ncouplings;
  const int loop =
      vals ? ANCF_LOOP_COUPLING_JACOBIANS : ANCF_LOOP_COUPLING_FORCES;
  const int threads = ancf_assembly_threads_pay(a, loop, m->ncouplings,
                                                2 * COUPLING_BATCH);
  double t_couplings = 0.0;
  int bad = -1;
  for (int f = 0; f < nall && bad < 0; f++) {
    if (f == f_couplings) {
      t_couplings = ancf_clock();
      if (threads) {
        bad = couplings_parallel(a, f_couplings, nall, t, R, vals);
        break;
      }
    }
    /* a coupling has no damping: no dQ/dv to clear and scatter (as on the
     * threads) */
    double *Cf = damp && f < f_couplings ? C : NULL;
    char why[200] = "";
    if (force_eval(a, f, v, t, x, xv, Q, vals ? K : NULL, Cf, why,
                   sizeof why) != 0)
      return force_failure(m, f, t, why, err);
    force_scatter(a, f, Q, K, Cf, R, vals, Cf ? damp : NULL);
  }
  if (bad >= 0) { /* its reason, found again on this thread */
    char why[200] = "";
    force_eval(a, bad, v, t, x, xv, Q, vals ? K : NULL, NULL, why,
               sizeof why);
    return force_failure(m, bad, t, why, err);
  }
  if (m->ncouplings)
    ancf_assembly_threads_timed(a, loop, m->ncouplings, 2 * COUPLING_BATCH,
                                ancf_clock() - t_couplings);
  for (int p = 0; p < m->ncontacts; p++)
    if (m->contacts[p].beams)
      ANCF_CALL(ancf_beam_contact_assemble(m, &m->contacts[p], a->q, v,
                                           a->colptr, a->rowind, R, vals, damp,
                                           err));
  return ANCF_OK;
}

int ancf_force_assemble(ancf_assembly *a, const double *v, double t, double *R,
                        double *vals, double *damp, ancf_error *err) {
  const ancf_scene *m = a->scene;
  const size_t nc = ANCF_FORCE_MAX_COORDS;
  double *x = a->force_scratch, *xv = x + nc, *Q = xv + nc;
  double *K = Q + nc, *C = K + nc * nc;
  if (ancf_scene_nforce_all(m) == 0 && m->ncontacts == 0)
    return ANCF_OK;
  double t_start = ancf_clock();
  int rc = force_assemble_all(a, v, t, R, vals, damp, x, xv, Q, K, C, err);
  ancf_timer_add(&a->timings.force_elements, t_start, 1);
  return rc;
}

int ancf_assembly_velocity_dependent(const ancf_assembly *a) {
  const ancf_scene *m = a->scene;
  for (int f = 0; f < ancf_scene_nforce_all(m); f++)
    if (ancf_scene_force_at(m, f)->type->velocity_dependent(
            ancf_scene_force_at(m, f)))
      return 1;
  return 0;
}

int ancf_assembly_force_energy(ancf_assembly *a, const double *u, double t,
                               double *V, ancf_error *err) {
  const ancf_scene *m = a->scene;
  double *x = a->force_scratch, *Q = x + 2 * ANCF_FORCE_MAX_COORDS;
  ancf_scene_expand(m, u, a->q);
  *V = 0.0;
  for (int f = 0; f < ancf_scene_nforce_all(m); f++) {
    const ancf_force_element *fe = ancf_scene_force_at(m, f);
    force_gather(m, fe, a->q, x);
    ancf_force_eval ev = {x, a->force_zero, t, 0, Q, NULL, NULL, NULL, 0};
    ancf_force_report r;
    if (fe->type->report(fe, &ev, &r) != 0)
      return ancf_fail(err, ANCF_ERR_SOLVE,
                       "force element '%s' (%s): its energy cannot be "
                       "evaluated at this state",
                       fe->name, fe->type->name);
    *V += r.energy;
  }
  for (int p = 0; p < m->ncontacts; p++)
    if (m->contacts[p].beams) {
      ancf_contact_totals T;
      ancf_beam_contact_totals(m, &m->contacts[p], a->q, NULL, &T);
      *V += T.energy;
    }
  return ANCF_OK;
}

/* ---- state and commit (contact friction; docs/contact.md) ------------------
 */

/* dissipated, last_power, last_t, have_last, worst_penetration, worst_t */
#define PAIR_STATE 6

size_t ancf_assembly_state_count(const ancf_assembly *a) {
  const ancf_scene *m = a->scene;
  size_t n = (size_t)m->ncontacts * PAIR_STATE;
  for (int p = 0; p < m->ncontacts; p++)
    n += (size_t)ancf_beam_contact_state_size(&m->contacts[p]);
  for (int f = 0; f < ancf_scene_nforce_all(m); f++) {
    const ancf_force_element *fe = ancf_scene_force_at(m, f);
    if (fe->type->state_size)
      n += (size_t)fe->type->state_size(fe);
  }
  return n;
}

void ancf_assembly_state_get(const ancf_assembly *a, double *out) {
  const ancf_scene *m = a->scene;
  for (int p = 0; p < m->ncontacts; p++, out += PAIR_STATE) {
    const ancf_contact_pair *P = &m->contacts[p];
    out[0] = P->dissipated, out[1] = P->last_power, out[2] = P->last_t;
    out[3] = P->have_last, out[4] = P->worst_penetration, out[5] = P->worst_t;
  }
  for (int p = 0; p < m->ncontacts; p++) {
    int k = ancf_beam_contact_state_size(&m->contacts[p]);
    if (k > 0) {
      memcpy(out, ancf_beam_contact_state(&m->contacts[p]),
             (size_t)k * sizeof *out);
      out += k;
    }
  }
  for (int f = 0; f < ancf_scene_nforce_all(m); f++) {
    const ancf_force_element *fe = ancf_scene_force_at(m, f);
    if (fe->type->state_size && fe->type->state_size(fe) > 0) {
      fe->type->state_get(fe, out);
      out += fe->type->state_size(fe);
    }
  }
}

void ancf_assembly_state_set(ancf_assembly *a, const double *in) {
  const ancf_scene *m = a->scene;
  for (int p = 0; p < m->ncontacts; p++, in += PAIR_STATE) {
    ancf_contact_pair *P = &m->contacts[p];
    P->dissipated = in[0], P->last_power = in[1], P->last_t = in[2];
    P->have_last = in[3] != 0.0;
    P->worst_penetration = in[4], P->worst_t = in[5];
  }
  for (int p = 0; p < m->ncontacts; p++) {
    int k = ancf_beam_contact_state_size(&m->contacts[p]);
    if (k > 0) {
      memcpy(ancf_beam_contact_state(&m->contacts[p]), in,
             (size_t)k * sizeof *in);
      in += k;
    }
  }
  for (int f = 0; f < ancf_scene_nforce_all(m); f++) {
    const ancf_force_element *fe = ancf_scene_force_at(m, f);
    if (fe->type->state_size && fe->type->state_size(fe) > 0) {
      fe->type->state_set(fe, in);
      in += fe->type->state_size(fe);
    }
  }
}

void ancf_assembly_state_reset(ancf_assembly *a, const double *q) {
  const ancf_scene *m = a->scene;
  double *x = a->force_scratch;
  for (int p = 0; p < m->ncontacts; p++) {
    m->contacts[p].dissipated = m->contacts[p].last_power = 0.0;
    m->contacts[p].have_last = 0;
    m->contacts[p].worst_penetration = m->contacts[p].worst_t = 0.0;
    if (m->contacts[p].beams)
      ancf_beam_contact_commit(m, &m->contacts[p], q);
  }
  for (int f = 0; f < ancf_scene_nforce_all(m); f++) {
    const ancf_force_element *fe = ancf_scene_force_at(m, f);
    if (!fe->type->state_reset)
      continue;
    force_gather(m, fe, q, x);
    fe->type->state_reset(fe, x);
  }
}

int ancf_assembly_commit(ancf_assembly *a, const double *u, const double *w,
                         double t, ancf_error *err) {
  const ancf_scene *m = a->scene;
  const size_t nc = ANCF_FORCE_MAX_COORDS;
  double *x = a->force_scratch, *xv = x + nc, *Q = xv + nc;
  ancf_scene_expand(m, u, a->q);
  const double *v = ancf_force_velocities(a, w);
  for (int p = 0; p < m->ncontacts; p++) { /* friction work: trapezoids */
    ancf_contact_pair *P = &m->contacts[p];
    ancf_contact_totals T;
    ancf_contact_pair_totals(m, p, a->q, v, &T);
    if (P->have_last)
      P->dissipated += 0.5 * (P->last_power + T.dissipation) * (t - P->last_t);
    P->last_power = T.dissipation, P->last_t = t, P->have_last = 1;
    if (T.max_penetration > P->worst_penetration)
      P->worst_penetration = T.max_penetration, P->worst_t = t;
    if (P->beams) {
      if (T.max_penetration > P->max_penetration * P->radius)
        return ancf_fail(
            err, ANCF_ERR_SOLVE,
            "at t = %.6g: contact '%s': the beams penetrate each other by "
            "%.3g of the smaller contact radius %g (the limit is "
            "max_penetration: %g): they are passing through each other; "
            "raise the contact stiffness (point_stiffness for crossing "
            "beams), take smaller steps or refine the beams",
            t, P->name, T.max_penetration / P->radius, P->radius,
            P->max_penetration);
      ancf_beam_contact_commit(m, P, a->q);
    }
  }
  for (int f = 0; f < ancf_scene_nforce_all(m); f++) {
    const ancf_force_element *fe = ancf_scene_force_at(m, f);
    if (!fe->type->commit)
      continue;
    force_gather(m, fe, a->q, x);
    force_gather(m, fe, v ? v : a->force_zero, xv);
    ancf_force_eval ev = {x, xv, t, v == NULL, Q, NULL, NULL, NULL, 0};
    ANCF_CALL(fe->type->commit(fe, &ev, err));
  }
  return ANCF_OK;
}

int ancf_assembly_needs_commit(const ancf_assembly *a) {
  const ancf_scene *m = a->scene;
  if (m->ncontacts > 0)
    return 1;
  for (int f = 0; f < ancf_scene_nforce_all(m); f++)
    if (ancf_scene_force_at(m, f)->type->commit)
      return 1;
  return 0;
}

double ancf_assembly_dissipated(const ancf_assembly *a) {
  double sum = 0.0;
  for (int p = 0; p < a->scene->ncontacts; p++)
    sum += a->scene->contacts[p].dissipated;
  return sum;
}
