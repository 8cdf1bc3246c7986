/* force_assembly.c - the force elements in the assembly (see
 * force_assembly.h and force_element.h). Each element's block couples every
 * pair of its nodes' free coordinates: those entries are structural (kept
 * at 0 when the element gives nothing), so the pattern, and KLU's analysis,
 * never change. The elements are few; they are evaluated on the caller's
 * thread after the element loops. */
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

static int force_assemble_all(ancf_assembly *a, const double *v, double t,
                              double *R, double *vals, double *damp, double *x,
                              double *xv, double *Q, double *K, double *C,
                              ancf_error *err);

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

/* The loop of ancf_force_assemble (timed there). */
static int force_assemble_all(ancf_assembly *a, const double *v, double t,
                              double *R, double *vals, double *damp, double *x,
                              double *xv, double *Q, double *K, double *C,
                              ancf_error *err) {
  const ancf_scene *m = a->scene;
  for (int f = 0; f < ancf_scene_nforce_all(m); f++) {
    const ancf_force_element *fe = ancf_scene_force_at(m, f);
    int n = fe->ncoord;
    force_gather(m, fe, a->q, x);
    force_gather(m, fe, v ? v : a->force_zero, xv);
    memset(Q, 0, (size_t)n * sizeof *Q);
    if (vals)
      memset(K, 0, (size_t)n * (size_t)n * sizeof *K);
    if (damp)
      memset(C, 0, (size_t)n * (size_t)n * sizeof *C);
    char why[200] = "";
    ancf_force_eval ev = {
        x,   xv,        t, v == NULL, Q, vals ? K : NULL, damp ? C : NULL,
        why, sizeof why};
    if (fe->type->eval(fe, &ev) != 0)
      return ancf_fail(err, ANCF_ERR_SOLVE,
                       "at t = %.6g: force element '%s' (%s) cannot be "
                       "evaluated at this state: %s",
                       t, fe->name, fe->type->name,
                       why[0] ? why
                              : "coincident points, or a value that is not "
                                "finite");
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
  for (int p = 0; p < m->ncontacts; p++)
    if (m->contacts[p].beams)
      ANCF_CALL(ancf_beam_contact_assemble(m, &m->contacts[p], a->q, v,
                                           a->colptr, a->rowind, R, vals, damp,
                                           err));
  return ANCF_OK;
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
