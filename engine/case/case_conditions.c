/* case_conditions.c - the boundary_conditions: block (which coordinates
 * are fixed: the DOF map), initial_conditions: (rigid velocity fields) and
 * damping: (Rayleigh) of docs/case-format.md. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "engine/case/case_loader.h"

/* The boundary-condition types: which coordinates of a selected node
 * they fix (the components list for fix). */
static int fix_clamp(loader *L, int node, const cnode *comps) {
  (void)comps;
  for (int c = 0; c < L->m->node_ncoord[node]; c++)
    L->fixed[L->m->node_offset[node] + c] = 1;
  return ANCF_OK;
}

static int fix_pin(loader *L, int node, const cnode *comps) {
  (void)comps;
  for (int c = 0; c < 3; c++)
    L->fixed[L->m->node_offset[node] + c] = 1;
  return ANCF_OK;
}

static int fix_components(loader *L, int node, const cnode *comps) {
  int nc = L->m->node_ncoord[node];
  for (int c = 0; c < comps->n; c++) {
    cnode *cn = comps->items[c];
    int idx =
        cn->kind == CN_SCALAR ? case_component_index(cn->scalar, nc) : -1;
    if (idx < 0)
      return ancf_fail(L->err, ANCF_ERR_INPUT,
                       "%s: unknown component '%s' for a node with %d "
                       "coordinates (x, y, z, %s)",
                       case_where(L, cn),
                       cn->kind == CN_SCALAR ? cn->scalar : "?", nc,
                       nc == 12  ? "a.x, a.y, a.z, b.x ... c.z: a rigid body"
                       : nc > 6 ? "rx.x, rx.y, rx.z, ry.x, ry.y, ry.z"
                       : nc > 3 ? "rx.x, rx.y, rx.z"
                                : "no gradients: a truss node");
    L->fixed[L->m->node_offset[node] + idx] = 1;
  }
  return ANCF_OK;
}

static const struct bc_type {
  const char *type;
  int components; /* takes components: */
  int (*fix)(loader *L, int node, const cnode *comps);
} bc_types[] = {{"clamp", 0, fix_clamp},
                {"pin", 0, fix_pin},
                {"fix", 1, fix_components},
                {NULL, 0, NULL}};

static int load_boundary_condition(loader *L, cnode *bc) {
  cnode *type, *at;
  ANCF_CALL(case_expect_kind(L, bc, CN_MAP, "a boundary condition"));
  ANCF_CALL(case_need(L, bc, "type", "a boundary condition", &type));
  ANCF_CALL(case_expect_kind(L, type, CN_SCALAR, "type"));
  ANCF_CALL(case_need(L, bc, "at", "a boundary condition", &at));
  const struct bc_type *bt = bc_types;
  while (bt->type && strcmp(bt->type, type->scalar) != 0)
    bt++;
  if (!bt->type)
    return ancf_fail(L->err, ANCF_ERR_INPUT,
                     "%s: unknown boundary condition '%s' (clamp: position "
                     "and gradients fixed; pin: position fixed; fix: the "
                     "listed components)",
                     case_where(L, type), type->scalar);
  cnode *comps = cn_get(bc, "components");
  if (bt->components && !comps)
    return ancf_fail(L->err, ANCF_ERR_INPUT,
                     "%s: fix needs components: [x, y, z, rx.x, ...]",
                     case_where(L, bc));
  if (!bt->components && comps)
    return ancf_fail(L->err, ANCF_ERR_INPUT,
                     "%s: components: belongs to type: fix only",
                     case_where(L, comps));
  ANCF_CALL(cn_check_unused(bc, "a boundary condition", "type, at, components",
                            L->err));
  if (comps)
    ANCF_CALL(case_expect_kind(L, comps, CN_SEQ, "components"));
  node_list nl;
  int rc = case_select_nodes(L, at, 0, &nl);
  for (int j = 0; rc == ANCF_OK && j < nl.n; j++)
    rc = bt->fix(L, nl.nodes[j], comps);
  free(nl.nodes);
  return rc;
}

int case_load_boundary_conditions(loader *L, cnode *bcs) {
  ancf_scene *m = L->m;
  L->fixed = calloc((size_t)m->ncoord + 1, sizeof(int));
  if (!L->fixed)
    return ancf_fail(L->err, ANCF_ERR_MEMORY, "out of memory");
  if (bcs) {
    ANCF_CALL(case_expect_kind(L, bcs, CN_SEQ, "boundary_conditions"));
    for (int i = 0; i < bcs->n; i++)
      ANCF_CALL(load_boundary_condition(L, bcs->items[i]));
  }
  m->coord_node = malloc((size_t)m->ncoord * sizeof(int));
  if (!m->coord_node)
    return ancf_fail(L->err, ANCF_ERR_MEMORY, "out of memory");
  for (int k = 0; k < m->nnodes; k++)
    for (int c = 0; c < m->node_ncoord[k]; c++)
      m->coord_node[m->node_offset[k] + c] = k;
  m->dof_of_coord = malloc((size_t)m->ncoord * sizeof(int));
  m->coord_of_dof = malloc((size_t)m->ncoord * sizeof(int));
  if (!m->dof_of_coord || !m->coord_of_dof)
    return ancf_fail(L->err, ANCF_ERR_MEMORY, "out of memory");
  m->ndof = 0;
  for (int i = 0; i < m->ncoord; i++) {
    if (L->fixed[i]) {
      m->dof_of_coord[i] = -1;
    } else {
      m->dof_of_coord[i] = m->ndof;
      m->coord_of_dof[m->ndof++] = i;
    }
  }
  if (m->ndof == 0)
    return ancf_fail(L->err, ANCF_ERR_INPUT,
                     "%s: every coordinate is fixed: nothing to compute",
                     case_where(L, bcs ? bcs : L->root));
  /* the edge couplings of bending: exact shells (they find the clamped
   * edges from the fixed coordinates) */
  int bad_body;
  if (ancf_scene_add_edge_couplings(m, &bad_body, L->err) != ANCF_OK) {
    char why[sizeof L->err->message];
    memcpy(why, L->err->message, sizeof why);
    const cnode *at = bad_body >= 0 ? L->body_info[bad_body].where
                                    : cn_get(L->root, "bodies");
    return ancf_fail(L->err, L->err->code, "%s: body '%s': %s",
                     case_where(L, at),
                     bad_body >= 0 ? m->bodies[bad_body].name : "?", why);
  }
  return ANCF_OK; /* their blocks enter the memory estimate at the end of
                   * loading (case.c) */
}

/* initial_conditions: rigid-body velocity fields v + w x (r - c) on
 * positions and w x r_x, w x r_y on gradients. */
/* A block only dynamic solvers use, in a case whose solver is not one. */
int case_load_initial_conditions(loader *L, cnode *ics) {
  ancf_scene *m = L->m;
  m->v_init = calloc((size_t)m->ncoord, sizeof(double));
  if (!m->v_init)
    return ancf_fail(L->err, ANCF_ERR_MEMORY, "out of memory");
  if (!ics)
    return ANCF_OK;
  ANCF_CALL(case_require_solver(L, ics, ANCF_SOLVER_DYNAMIC,
                                "initial_conditions are", NULL));
  ANCF_CALL(case_expect_kind(L, ics, CN_SEQ, "initial_conditions"));
  for (int i = 0; i < ics->n; i++) {
    cnode *ic = ics->items[i], *v;
    ANCF_CALL(case_expect_kind(L, ic, CN_MAP, "an initial condition"));
    int body = -1;
    double vel[3] = {0, 0, 0}, w[3] = {0, 0, 0}, c[3] = {0, 0, 0};
    if ((v = cn_get(ic, "body")))
      ANCF_CALL(case_find_body(L, v, &body));
    if ((v = cn_get(ic, "velocity")))
      ANCF_CALL(case_read_vec3(L, v, "velocity", vel));
    if ((v = cn_get(ic, "angular_velocity")))
      ANCF_CALL(case_read_vec3(L, v, "angular_velocity", w));
    if ((v = cn_get(ic, "center")))
      ANCF_CALL(case_read_vec3(L, v, "center", c));
    ANCF_CALL(cn_check_unused(ic, "an initial condition",
                              "body, velocity, angular_velocity, center",
                              L->err));
    for (int k = 0; k < m->nnodes; k++) {
      if (body >= 0 && m->node_body[k] != body)
        continue;
      double *vk = m->v_init + m->node_offset[k];
      const double *qk = m->q_ref + m->node_offset[k];
      double r[3] = {qk[0] - c[0], qk[1] - c[1], qk[2] - c[2]};
      vk[0] += vel[0] + w[1] * r[2] - w[2] * r[1];
      vk[1] += vel[1] + w[2] * r[0] - w[0] * r[2];
      vk[2] += vel[2] + w[0] * r[1] - w[1] * r[0];
      for (int g = 3; g + 2 < m->node_ncoord[k]; g += 3) {
        const double *x = qk + g;
        vk[g] += w[1] * x[2] - w[2] * x[1];
        vk[g + 1] += w[2] * x[0] - w[0] * x[2];
        vk[g + 2] += w[0] * x[1] - w[1] * x[0];
      }
    }
  }
  /* fixed coordinates do not move */
  for (int i = 0; i < m->ncoord; i++)
    if (m->dof_of_coord[i] < 0 && m->v_init[i] != 0.0)
      return ancf_fail(L->err, ANCF_ERR_INPUT,
                       "%s: an initial velocity moves a coordinate that a "
                       "boundary condition fixes",
                       case_where(L, ics));
  return ANCF_OK;
}

int case_load_damping(loader *L, cnode *d) {
  if (!d)
    return ANCF_OK;
  ANCF_CALL(case_require_solver(L, d, ANCF_SOLVER_DYNAMIC, "damping is", NULL));
  ANCF_CALL(case_expect_kind(L, d, CN_MAP, "damping"));
  cnode *v;
  if ((v = cn_get(d, "alpha"))) {
    ANCF_CALL(case_read_number(L, v, &L->m->damping_alpha));
    if (L->m->damping_alpha < 0)
      return ancf_fail(L->err, ANCF_ERR_INPUT, "%s: alpha must be >= 0",
                       case_where(L, v));
  }
  if ((v = cn_get(d, "beta"))) {
    ANCF_CALL(case_read_number(L, v, &L->m->damping_beta));
    if (L->m->damping_beta < 0)
      return ancf_fail(L->err, ANCF_ERR_INPUT, "%s: beta must be >= 0",
                       case_where(L, v));
  }
  return cn_check_unused(d, "damping (Rayleigh: C = alpha M + beta K)",
                         "alpha, beta", L->err);
}
