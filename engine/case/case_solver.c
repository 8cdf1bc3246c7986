/* case_solver.c - the solver:, output:, probes:, bench: and stability:
 * blocks (docs/case-format.md): how the scene is run and what is written. */
#define _GNU_SOURCE /* sched_getaffinity, CPU_COUNT */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <sched.h>
#include <string.h>

#include "engine/core/contact/contact.h"
#include "engine/case/case_loader.h"
#include "engine/linalg/sparse.h"

/* ---- probes of directions and reactions (engine/output/probe.h) ------------ */

/* d r / d xi_dir at xi of element e as weights of its 3-blocks: a one-sided
 * four-point difference of the shape functions, exact for polynomials of
 * degree 3 along xi_dir (the beam's and the shell's interpolation), with
 * the widest step that stays in the element. */
static int shape_derivative(const ancf_scene *m, int e, const double *xi,
                            int dir, ancf_point_ref *D) {
  static const double c[4] = {-11.0, 18.0, -9.0, 2.0}; /* / (6 h) */
  const ancf_element_type *T = m->element_type[e];
  const void *data = ancf_scene_element_data(m, e);
  int nb = T->ndof / 3;
  double S[ANCF_POINT_MAX_BLOCKS], x[3] = {xi[0], xi[1], xi[2]};
  double sgn = xi[dir] <= 0.5 ? 1.0 : -1.0;
  double h = (sgn > 0 ? 1.0 - xi[dir] : xi[dir]) / 3.0;
  memset(D, 0, sizeof *D);
  for (int j = 0; j < 4; j++) {
    x[dir] = xi[dir] + sgn * j * h;
    if (T->material_point(data, x, S) != ANCF_OK)
      return ANCF_ERR_INPUT;
    for (int b = 0; b < nb; b++)
      D->weight[b] += sgn * c[j] * S[b] / (6.0 * h);
  }
  int b = 0;
  for (int a = m->element_node_start[e]; a < m->element_node_start[e + 1];
       a++) {
    int node = m->element_nodes[a];
    for (int k = 0; k < m->node_ncoord[node]; k += 3)
      D->block[b++] = m->node_offset[node] + k;
  }
  D->nblocks = b;
  D->node = -1;
  return ANCF_OK;
}

/* The node's gradient block g (0: r_x, 1: r_y) as a direction. */
static void node_gradient(const ancf_point_ref *P, int g, ancf_point_ref *D) {
  memset(D, 0, sizeof *D);
  D->nblocks = 1;
  D->block[0] = P->frame + 3 * g;
  D->weight[0] = 1.0;
  D->node = P->node;
}

static int probe_direction(loader *L, cnode *v, ancf_probe *p) {
  const ancf_scene *m = L->m;
  const char *what = p->kind == ANCF_PROBE_NORMAL ? "normal" : "tangent";
  if (!cn_get(v, "xi")) { /* a node: its own gradients */
    ANCF_CALL(case_read_point(L, v, "a probe", &p->point));
    int need = p->kind == ANCF_PROBE_NORMAL ? 2 : 1;
    const ancf_element_type *T = m->bodies[p->point.body].type;
    if ((T->kind & ANCF_ELEMENT_RIGID) || p->point.nframe < need)
      return ancf_fail(L->err, ANCF_ERR_INPUT,
                       "%s: probe '%s': a %s needs a %s node (this one is "
                       "of a %s body)",
                       case_where(L, v), p->name, what,
                       need == 2 ? "shell" : "beam or shell", T->name);
    node_gradient(&p->point, 0, &p->d1);
    if (need == 2)
      node_gradient(&p->point, 1, &p->d2);
    return ANCF_OK;
  }
  int body, k;
  double xi[3] = {0, 0, 0};
  ANCF_CALL(case_read_point(L, v, "a probe", &p->point));
  ANCF_CALL(case_find_body(L, cn_get(v, "body"), &body));
  ANCF_CALL(case_read_int(L, cn_get(v, "element"), "element", 0,
                          m->bodies[body].nelements - 1, &k));
  cnode *xn = cn_get(v, "xi");
  for (int i = 0; i < xn->n && i < 2; i++)
    ANCF_CALL(case_read_number(L, xn->items[i], &xi[i]));
  const ancf_element_type *T = m->bodies[body].type;
  if (!(T->kind & (ANCF_ELEMENT_LINE | ANCF_ELEMENT_SURFACE)) ||
      (p->kind == ANCF_PROBE_NORMAL && !(T->kind & ANCF_ELEMENT_SURFACE)))
    return ancf_fail(L->err, ANCF_ERR_INPUT,
                     "%s: probe '%s': a %s is a direction of a %s; body "
                     "'%s' is a %s (a gradient-deficient beam has no "
                     "cross-section frame: use kind: tangent)",
                     case_where(L, v), p->name, what,
                     p->kind == ANCF_PROBE_NORMAL ? "shell" : "beam or shell",
                     m->bodies[body].name, T->name);
  int e = m->bodies[body].first_element + k;
  if (shape_derivative(m, e, xi, 0, &p->d1) != ANCF_OK ||
      (p->kind == ANCF_PROBE_NORMAL &&
       shape_derivative(m, e, xi, 1, &p->d2) != ANCF_OK))
    return ancf_fail(L->err, ANCF_ERR_INPUT,
                     "%s: probe '%s': xi outside the element",
                     case_where(L, v), p->name);
  return ANCF_OK;
}

static int probe_reaction(loader *L, cnode *v, ancf_probe *p) {
  const ancf_scene *m = L->m;
  cnode *jn, *bn;
  char name[ANCF_NAME_SIZE];
  ANCF_CALL(case_need(L, v, "joint", "a reaction probe", &jn));
  ANCF_CALL(case_need(L, v, "body", "a reaction probe", &bn));
  ANCF_CALL(case_read_name(L, jn, "a joint name", name));
  ANCF_CALL(case_find_body(L, bn, &p->body));
  ANCF_CALL(cn_check_unused(v, "a reaction probe", "kind, joint, body",
                            L->err));
  p->joint = -1;
  for (int k = 0, row = 0; k < m->nconstraints; row += m->constraints[k++].nrows)
    if (strcmp(m->constraints[k].name, name) == 0) {
      p->joint = k;
      p->row0 = row;
    }
  if (p->joint < 0)
    return ancf_fail(L->err, ANCF_ERR_INPUT,
                     "%s: probe '%s': no joint named '%s' (joints: give "
                     "them name:)",
                     case_where(L, jn), p->name, name);
  const ancf_constraint *c = &m->constraints[p->joint];
  p->nnz = c->type->jacobian_nnz(c);
  p->rows = malloc(((size_t)p->nnz + 1) * sizeof *p->rows);
  p->coords = malloc(((size_t)p->nnz + 1) * sizeof *p->coords);
  if (!p->rows || !p->coords)
    return ancf_fail(L->err, ANCF_ERR_MEMORY, "out of memory");
  c->type->jacobian_pattern(c, p->rows, p->coords);
  int acts = 0;
  for (int e = 0; e < p->nnz; e++)
    acts |= m->node_body[m->coord_node[p->coords[e]]] == p->body;
  if (!acts)
    return ancf_fail(L->err, ANCF_ERR_INPUT,
                     "%s: probe '%s': joint '%s' does not act on body '%s'",
                     case_where(L, bn), p->name, name, m->bodies[p->body].name);
  p->point.node = -1;
  return ANCF_OK;
}

/* {kind: force_element, force: NAME}: a force element's report. */
static int probe_force_element(loader *L, cnode *v, ancf_probe *p) {
  const ancf_scene *m = L->m;
  cnode *fn;
  ANCF_CALL(case_need(L, v, "force", "a force_element probe", &fn));
  ANCF_CALL(case_expect_kind(L, fn, CN_SCALAR, "a force element's name"));
  ANCF_CALL(cn_check_unused(v, "a force_element probe", "kind, force",
                            L->err));
  for (int f = 0; f < m->nforces; f++)
    if (strcmp(m->forces[f].name, fn->scalar) == 0) {
      p->force = f;
      p->point.node = -1;
      return ANCF_OK;
    }
  return ancf_fail(L->err, ANCF_ERR_INPUT,
                   "%s: probe '%s': no force element named '%s' "
                   "(force_elements: give them name:)",
                   case_where(L, fn), p->name, fn->scalar);
}

/* {kind: contact, contact: NAME}: a contact pair's totals. */
static int probe_contact(loader *L, cnode *v, ancf_probe *p) {
  const ancf_scene *m = L->m;
  cnode *cn;
  ANCF_CALL(case_need(L, v, "contact", "a contact probe", &cn));
  ANCF_CALL(case_expect_kind(L, cn, CN_SCALAR, "a contact's name"));
  ANCF_CALL(cn_check_unused(v, "a contact probe", "kind, contact", L->err));
  for (int c = 0; c < m->ncontacts; c++)
    if (strcmp(m->contacts[c].name, cn->scalar) == 0) {
      p->force = c;
      p->point.node = -1;
      return ANCF_OK;
    }
  return ancf_fail(L->err, ANCF_ERR_INPUT,
                   "%s: probe '%s': no contact named '%s' (contacts: give "
                   "them name:)",
                   case_where(L, cn), p->name, cn->scalar);
}

/* the probe kinds, in the order of ancf_probe_kind */
static const char *const probe_kinds[] = {"position",      "tangent",
                                          "normal",        "reaction",
                                          "force_element", "contact", NULL};

void case_probe_kind_list(char *buf, int size) {
  case_name_list(probe_kinds, buf, size);
}

/* kind: of a probe map (position when absent) */
static int probe_kind(loader *L, cnode *v, int *kind) {
  const char *const *names = probe_kinds;
  *kind = ANCF_PROBE_POSITION;
  cnode *k = v->kind == CN_MAP ? cn_get(v, "kind") : NULL;
  if (!k)
    return ANCF_OK;
  ANCF_CALL(case_expect_kind(L, k, CN_SCALAR, "a probe's kind"));
  for (int i = 0; names[i]; i++)
    if (strcmp(k->scalar, names[i]) == 0) {
      *kind = i;
      return ANCF_OK;
    }
  char known[256];
  case_probe_kind_list(known, sizeof known);
  return ancf_fail(L->err, ANCF_ERR_INPUT,
                   "%s: unknown probe kind '%s' (known: %s)", case_where(L, k),
                   k->scalar, known);
}

int case_load_probes(loader *L, cnode *probes) {
  ancf_scene *m = L->m;
  ancf_case *cs = L->c;
  if (!probes)
    return ANCF_OK;
  ANCF_CALL(case_expect_kind(L, probes, CN_MAP, "probes"));
  cs->probes = calloc((size_t)probes->n + 1, sizeof *cs->probes);
  if (!cs->probes)
    return ancf_fail(L->err, ANCF_ERR_MEMORY, "out of memory");
  for (int i = 0; i < probes->n; i++) {
    probes->used[i] = 1;
    ancf_probe *p = &cs->probes[cs->nprobes];
    ANCF_CALL(case_read_name(L, probes->keynodes[i], "a probe name", p->name));
    cnode *v = probes->items[i];
    node_list nl;
    int rc;
    ANCF_CALL(probe_kind(L, v, &p->kind));
    if (p->kind == ANCF_PROBE_REACTION) {
      cs->nprobes++; /* its pattern is freed with the case */
      ANCF_CALL(probe_reaction(L, v, p));
      continue;
    }
    if (p->kind == ANCF_PROBE_FORCE_ELEMENT || p->kind == ANCF_PROBE_CONTACT) {
      ANCF_CALL(p->kind == ANCF_PROBE_CONTACT ? probe_contact(L, v, p)
                                              : probe_force_element(L, v, p));
      cs->nprobes++;
      continue;
    }
    if (p->kind != ANCF_PROBE_POSITION) {
      ANCF_CALL(probe_direction(L, v, p));
      cs->nprobes++;
      continue;
    }
    if (case_is_element_point(v)) {
      ANCF_CALL(case_read_point(L, v, "a probe", &p->point));
    } else if (v->kind == CN_SEQ) {
      /* shorthand: name: [x, y, z] */
      double x[3];
      ANCF_CALL(case_read_vec3(L, v, "a probe point", x));
      double tol = 1e-8 * fmax(L->m->size, 1e-300), best = INFINITY;
      int best_node = -1, count = 0;
      for (int k = 0; k < m->nnodes; k++) {
        const double *y = m->q_ref + m->node_offset[k];
        double d = sqrt((y[0] - x[0]) * (y[0] - x[0]) +
                        (y[1] - x[1]) * (y[1] - x[1]) +
                        (y[2] - x[2]) * (y[2] - x[2]));
        if (d <= tol)
          count++;
        if (d < best) {
          best = d;
          best_node = k;
        }
      }
      if (count == 0) {
        const double *y = m->q_ref + m->node_offset[best_node];
        return ancf_fail(L->err, ANCF_ERR_INPUT,
                         "%s: probe '%s' at (%g, %g, %g) is not a node of the "
                         "mesh: the nearest node is at (%.9g, %.9g, %.9g), %g "
                         "away",
                         case_where(L, v), p->name, x[0], x[1], x[2], y[0], y[1],
                         y[2], best);
      }
      if (count > 1)
        return ancf_fail(L->err, ANCF_ERR_INPUT,
                         "%s: probe '%s': %d nodes sit at this point; write "
                         "{point: [...], body: NAME}",
                         case_where(L, v), p->name, count);
      case_point_of_node(m, best_node, &p->point);
    } else {
      rc = case_select_nodes(L, v, 0, &nl);
      if (rc == ANCF_OK && nl.n != 1)
        rc = ancf_fail(L->err, ANCF_ERR_INPUT,
                       "%s: probe '%s' selects %d nodes; it must select one",
                       case_where(L, v), p->name, nl.n);
      if (rc == ANCF_OK)
        case_point_of_node(m, nl.nodes[0], &p->point);
      free(nl.nodes);
      ANCF_CALL(rc);
    }
    /* the names are the keys of one map: unique (yaml_tree.c refuses a
     * duplicate key), so no check here (it was quadratic in the count) */
    cs->nprobes++;
  }
  return ANCF_OK;
}

int case_load_output(loader *L, cnode *o) {
  ancf_output_config *c = &L->c->output;
  snprintf(c->directory, sizeof c->directory, "out/%s", L->c->name);
  c->vtk = 1;
  c->vtk_every = 1;
  c->vtk_samples = 8;
  c->vtk_binary = 1;
  c->vtk_shells_surface = 0;
  if (!o)
    return ANCF_OK;
  ANCF_CALL(case_expect_kind(L, o, CN_MAP, "output"));
  cnode *v;
  if ((v = cn_get(o, "directory")))
    ANCF_CALL(case_read_string(L, v, "output directory", c->directory,
                          sizeof c->directory));
  if ((v = cn_get(o, "vtk"))) {
    ANCF_CALL(case_expect_kind(L, v, CN_SCALAR, "vtk"));
    if (strcmp(v->scalar, "true") == 0)
      c->vtk = 1;
    else if (strcmp(v->scalar, "false") == 0)
      c->vtk = 0;
    else
      return ancf_fail(L->err, ANCF_ERR_INPUT, "%s: vtk must be true or false",
                       case_where(L, v));
  }
  if ((v = cn_get(o, "vtk_every")))
    ANCF_CALL(case_read_int(L, v, "vtk_every", 1, 1000000000, &c->vtk_every));
  if ((v = cn_get(o, "vtk_samples")))
    ANCF_CALL(case_read_int(L, v, "vtk_samples", 1, 64, &c->vtk_samples));
  if ((v = cn_get(o, "vtk_format")))
    ANCF_CALL(case_read_choice(L, v, "output.vtk_format", "binary", "ascii",
                               &c->vtk_binary));
  if ((v = cn_get(o, "vtk_shells"))) {
    int elements;
    ANCF_CALL(case_read_choice(L, v, "output.vtk_shells", "elements",
                               "surface", &elements));
    c->vtk_shells_surface = !elements;
  }
  if ((v = cn_get(o, "checkpoint_every"))) {
    ANCF_CALL(case_read_number(L, v, &c->checkpoint_every));
    if (!(c->checkpoint_every >= 0.0 && c->checkpoint_every < 1e300))
      return ancf_fail(L->err, ANCF_ERR_INPUT,
                       "%s: checkpoint_every must be >= 0 (simulated seconds; "
                       "0: no checkpoints), got %g",
                       case_where(L, v), c->checkpoint_every);
  }
  return cn_check_unused(o, "output",
                         "directory, vtk, vtk_every, vtk_samples, "
                         "vtk_format, vtk_shells, checkpoint_every",
                         L->err);
}

/* Appends the scalars of map (except `type` and the solver sub-blocks) to
 * o, with their positions. With `solver` set (the top-level block), a key
 * that only another solver reads is skipped. */
int case_options_from_map(loader *L, cnode *map, const char *prefix,
                          const ancf_solver_type *solver, const char *skip,
                          ancf_options *o) {
  for (int i = 0; i < map->n; i++) {
    cnode *v = map->items[i];
    if (strcmp(map->keys[i], "type") == 0 || v->kind == CN_MAP ||
        (skip && strcmp(map->keys[i], skip) == 0))
      continue;
    /* read by load_linear_algebra for every solver */
    if (solver && (strcmp(map->keys[i], "jacobian") == 0 ||
                   strcmp(map->keys[i], "linear_solver") == 0 ||
                   strcmp(map->keys[i], "threads") == 0 ||
                   strcmp(map->keys[i], "blas_threads") == 0))
      continue;
    if (solver) {
      int mine = 0;
      for (int k = 0; solver->option_keys[k]; k++)
        if (strcmp(solver->option_keys[k], map->keys[i]) == 0)
          mine = 1;
      if (!mine && ancf_solver_option_known_elsewhere(map->keys[i], solver)) {
        map->used[i] = 1;
        continue;
      }
    }
    map->used[i] = 1;
    if (v->kind != CN_SCALAR)
      return ancf_fail(L->err, ANCF_ERR_INPUT,
                       "%s: %s.%s must be a single value", case_where(L, v), prefix,
                       map->keys[i]);
    ancf_option *it = &o->items[o->n++];
    snprintf(it->key, sizeof it->key, "%s", map->keys[i]);
    snprintf(it->value, sizeof it->value, "%s", v->scalar);
    snprintf(it->where, sizeof it->where, "%s", case_where(L, v));
    snprintf(it->key_where, sizeof it->key_where, "%s",
             case_where(L, map->keynodes[i]));
    ancf_error ignore;
    it->is_number = !v->quoted &&
                    cn_number(v, &L->params, &it->number, &ignore) == ANCF_OK;
  }
  return ANCF_OK;
}

/* The options of solver `type`: the solver block's own scalars (shared by
 * the solvers, e.g. t_end) plus those of its sub-block named after the
 * solver (solver.generalized_alpha.h, solver.ida.rtol), so that
 * `--set solver.type=ida` swaps the integrator with no other change. */
static int case_solver_options(loader *L, cnode *s,
                          const ancf_solver_type *solver, ancf_options *o) {
  const char *type = solver->name;
  memset(o, 0, sizeof *o);
  snprintf(o->block, sizeof o->block, "solver");
  snprintf(o->where, sizeof o->where, "%s", s ? case_where(L, s) : L->path);
  if (!s)
    return ANCF_OK;
  cnode *sub = cn_get(s, type);
  o->items = calloc((size_t)s->n + (sub ? (size_t)sub->n : 0) + 1,
                    sizeof(ancf_option));
  if (!o->items)
    return ancf_fail(L->err, ANCF_ERR_MEMORY, "out of memory");
  ANCF_CALL(case_options_from_map(L, s, "solver", solver, NULL, o));
  if (sub) {
    char prefix[128];
    snprintf(prefix, sizeof prefix, "solver.%s", type);
    ANCF_CALL(case_expect_kind(L, sub, CN_MAP, prefix));
    int first = o->n;
    ANCF_CALL(case_options_from_map(L, sub, prefix, NULL, NULL, o));
    for (int i = first; i < o->n; i++)
      for (int k = 0; k < first; k++)
        if (strcmp(o->items[i].key, o->items[k].key) == 0)
          return ancf_fail(L->err, ANCF_ERR_INPUT,
                           "%s: %s is set both in solver and in %s",
                           o->items[i].key_where, o->items[i].key, prefix);
    for (int i = 0; i < sub->n; i++)
      if (sub->items[i]->kind == CN_MAP)
        return ancf_fail(L->err, ANCF_ERR_INPUT,
                         "%s: %s.%s must be a single value",
                         case_where(L, sub->items[i]), prefix, sub->keys[i]);
  }
  return ANCF_OK;
}

/* solver.jacobian (analytic | finite_difference) and solver.linear_solver
 * (auto | klu | umfpack | cholmod): how the Jacobians and the linear
 * systems are computed, the same for every solver, so read here into the
 * case's numerics (assembly.h, sparse.h). */
static int load_jacobian_option(loader *L, cnode *v) {
  ANCF_CALL(case_expect_kind(L, v, CN_SCALAR, "solver.jacobian"));
  if (strcmp(v->scalar, "analytic") == 0)
    L->c->numerics.jacobian_finite_difference = 0;
  else if (strcmp(v->scalar, "finite_difference") == 0)
    L->c->numerics.jacobian_finite_difference = 1;
  else
    return ancf_fail(L->err, ANCF_ERR_INPUT,
                     "%s: solver.jacobian must be analytic or "
                     "finite_difference, not '%s'",
                     case_where(L, v), v->scalar);
  return ANCF_OK;
}

static int load_linear_solver_option(loader *L, cnode *v) {
  static const char *const names[] = {"auto", "klu", "umfpack", "cholmod",
                                      NULL};
  static const int kinds[] = {ANCF_LINEAR_AUTO, ANCF_LINEAR_KLU,
                              ANCF_LINEAR_UMFPACK, ANCF_LINEAR_CHOLMOD};
  ANCF_CALL(case_expect_kind(L, v, CN_SCALAR, "solver.linear_solver"));
  int k = 0;
  while (names[k] && strcmp(names[k], v->scalar) != 0)
    k++;
  if (!names[k])
    return ancf_fail(L->err, ANCF_ERR_INPUT,
                     "%s: solver.linear_solver must be auto, klu, umfpack "
                     "or cholmod, not '%s'",
                     case_where(L, v), v->scalar);
  int kind = L->c->numerics.linear_solver = kinds[k];
  const ancf_solver_type *S = L->c->solver;
  /* joints and loads are loaded before the solver block: a scene whose
   * matrix cannot be symmetric is refused here, with its place */
  const char *why = S->flags & ANCF_SOLVER_UNSYMMETRIC_MATRIX
                        ? "an unsymmetric iteration matrix (dG/dy + cj "
                          "dG/dy' of the first-order system)"
                        : ancf_scene_unsymmetric_reason(
                              L->m, (S->flags &
                                     ANCF_SOLVER_MULTIPLIERS_IN_MATRIX) != 0);
  if (kind == ANCF_LINEAR_CHOLMOD && why)
    return ancf_fail(L->err, ANCF_ERR_INPUT,
                     "%s: solver.linear_solver: cholmod needs a symmetric "
                     "matrix, and this scene has %s: use auto, umfpack or klu",
                     case_where(L, v), why);
  if (!ancf_lu_available(kind))
    return ancf_fail(L->err, ANCF_ERR_INPUT,
                     "%s: solver.linear_solver: %s is not in this build "
                     "(configure with -DANCF_WITH_%s=ON)",
                     case_where(L, v), v->scalar,
                     kind == ANCF_LINEAR_CHOLMOD ? "CHOLMOD" : "UMFPACK");
  return ANCF_OK;
}

/* The cores this process may run on (its affinity mask), at least 1. */
static int available_cores(void) {
  cpu_set_t set;
  CPU_ZERO(&set);
  int n = sched_getaffinity(0, sizeof set, &set) == 0 ? CPU_COUNT(&set) : 1;
  return n > 0 ? n : 1;
}

/* solver.jacobian, solver.linear_solver, solver.threads (default: the
 * cores the process may use), solver.blas_threads (default 1: with
 * OpenBLAS, 2 threads made the 32x32 plate of cases/peers 1.45 times
 * slower on a 2-core machine, its numeric factorizations and solves
 * slower too, and changed the last bits of the answers;
 * docs/performance.md). */
static int load_numerics(loader *L, cnode *s) {
  ancf_numerics *num = &L->c->numerics;
  num->jacobian_finite_difference = 0;
  num->linear_solver = ANCF_LINEAR_AUTO;
  num->threads = available_cores();
  num->blas_threads = 1;
  for (int i = 0; s && i < s->n; i++) {
    if (strcmp(s->keys[i], "jacobian") == 0) {
      s->used[i] = 1;
      ANCF_CALL(load_jacobian_option(L, s->items[i]));
    } else if (strcmp(s->keys[i], "linear_solver") == 0) {
      s->used[i] = 1;
      ANCF_CALL(load_linear_solver_option(L, s->items[i]));
    } else if (strcmp(s->keys[i], "threads") == 0) {
      s->used[i] = 1;
      ANCF_CALL(case_read_int(L, s->items[i], "solver.threads", 1, 1024,
                              &num->threads));
    } else if (strcmp(s->keys[i], "blas_threads") == 0) {
      s->used[i] = 1;
      ANCF_CALL(case_read_int(L, s->items[i], "solver.blas_threads", 1, 1024,
                              &num->blas_threads));
    }
  }
  return ANCF_OK;
}

/* solver.type, before the other blocks: what the solver can do (its
 * flags) decides which of them are accepted. */
int case_find_solver(loader *L, cnode *s) {
  const char *type = "static";
  cnode *t = NULL;
  if (s) {
    ANCF_CALL(case_expect_kind(L, s, CN_MAP, "solver"));
    ANCF_CALL(case_need(L, s, "type", "the solver block", &t));
    ANCF_CALL(case_expect_kind(L, t, CN_SCALAR, "solver type"));
    type = t->scalar;
  }
  L->c->solver = ancf_solver_find(type);
  if (!L->c->solver) {
    char known[256];
    ancf_solver_list(known, sizeof known);
    return t ? ancf_fail(L->err, ANCF_ERR_INPUT,
                         "%s: unknown solver type '%s' (known: %s)",
                         case_where(L, t), type, known)
             : ancf_fail(L->err, ANCF_ERR_INTERNAL,
                         "no static solver compiled in");
  }
  return ANCF_OK;
}

/* Every sub-block of solver: must be a solver's. Then every inactive
 * solver's configure runs on the block's shared scalars and its own
 * sub-block, so that the values of keys only an inactive solver reads
 * (`steps: abc` on a dynamic case) are checked too and --set
 * solver.type=... never meets a mistake. No solver requires a key (each
 * has a default), so this checks values only. */
static int check_solver_blocks(loader *L, cnode *s) {
  for (int i = 0; i < s->n; i++) {
    if (s->items[i]->kind != CN_MAP)
      continue;
    const ancf_solver_type *other = ancf_solver_find(s->keys[i]);
    if (!other) {
      char known[256];
      ancf_solver_list(known, sizeof known);
      return ancf_fail(L->err, ANCF_ERR_INPUT,
                       "%s: solver.%s is not a solver's block (known: %s)",
                       case_where(L, s->keynodes[i]), s->keys[i], known);
    }
    s->used[i] = 1;
  }
  for (int i = 0; ancf_solver_at(i); i++) {
    const ancf_solver_type *other = ancf_solver_at(i);
    if (other == L->c->solver)
      continue;
    ancf_options o;
    void *cfg = NULL;
    int rc = case_solver_options(L, s, other, &o);
    if (rc == ANCF_OK)
      rc = other->configure(&o, &cfg, L->err);
    if (other->free_config)
      other->free_config(cfg);
    ancf_options_free(&o);
    if (rc != ANCF_OK && L->err) { /* say whose key it was */
      size_t len = strlen(L->err->message);
      snprintf(L->err->message + len, sizeof L->err->message - len,
               " (a key of the inactive solver %s, checked so that "
               "--set solver.type=%s runs)", other->name, other->name);
    }
    ANCF_CALL(rc);
  }
  return ANCF_OK;
}

int case_load_solver(loader *L, cnode *s) {
  ancf_case *c = L->c;
  ANCF_CALL(load_numerics(L, s));
  ANCF_CALL(case_solver_options(L, s, c->solver, &c->solver_options));
  ANCF_CALL(c->solver->configure(&c->solver_options, &c->solver_config,
                                 L->err));
  /* the inactive solvers' blocks after the active one: a key no solver
   * knows is reported with the active solver's keys */
  return s ? check_solver_blocks(L, s) : ANCF_OK;
}

/* bench: {length, meshes: [{case, reference}], reference, steps: [...],
 * solvers: [...]}; paths relative to the case file's folder. */
int case_load_bench(loader *L, cnode *b) {
  ancf_bench_config *c = &L->c->bench;
  if (!b)
    return ANCF_OK;
  ANCF_CALL(case_expect_kind(L, b, CN_MAP, "bench"));
  cnode *v;
  if ((v = cn_get(b, "length")))
    ANCF_CALL(case_read_positive(L, v, "bench length", &c->length));
  if ((v = cn_get(b, "reference")))
    ANCF_CALL(case_resolve_path(L, v, c->reference, sizeof c->reference));
  if ((v = cn_get(b, "steps"))) {
    ANCF_CALL(case_expect_kind(L, v, CN_SEQ, "bench steps"));
    if (v->n > ANCF_BENCH_MAX)
      return ancf_fail(L->err, ANCF_ERR_INPUT, "%s: at most %d entries",
                       case_where(L, v), ANCF_BENCH_MAX);
    for (int i = 0; i < v->n; i++)
      ANCF_CALL(case_read_int(L, v->items[i], "steps", 1, 100000000,
                         &c->steps[c->nsteps++]));
  }
  if ((v = cn_get(b, "solvers"))) {
    ANCF_CALL(case_expect_kind(L, v, CN_SEQ, "bench solvers"));
    if (v->n > ANCF_BENCH_MAX)
      return ancf_fail(L->err, ANCF_ERR_INPUT, "%s: at most %d entries",
                       case_where(L, v), ANCF_BENCH_MAX);
    for (int i = 0; i < v->n; i++) {
      char name[64];
      ANCF_CALL(case_read_string(L, v->items[i], "a bench solver", name,
                                 sizeof name));
      const ancf_solver_type *S = ancf_solver_find(name);
      if (!S || !(S->flags & ANCF_SOLVER_DYNAMIC)) {
        char known[256];
        ancf_solver_list_with(ANCF_SOLVER_DYNAMIC, known, sizeof known);
        return ancf_fail(L->err, ANCF_ERR_INPUT,
                         "%s: bench solvers: '%s' is not a dynamic solver "
                         "(known: %s)",
                         case_where(L, v->items[i]), name, known);
      }
      c->solvers[c->nsolvers++] = S;
    }
  }
  if ((v = cn_get(b, "meshes"))) {
    ANCF_CALL(case_expect_kind(L, v, CN_SEQ, "bench meshes"));
    if (v->n > ANCF_BENCH_MAX)
      return ancf_fail(L->err, ANCF_ERR_INPUT, "%s: at most %d entries",
                       case_where(L, v), ANCF_BENCH_MAX);
    for (int i = 0; i < v->n; i++) {
      cnode *e = v->items[i], *cs, *rf;
      ANCF_CALL(case_expect_kind(L, e, CN_MAP, "a bench mesh"));
      ANCF_CALL(case_need(L, e, "case", "a bench mesh", &cs));
      ANCF_CALL(case_need(L, e, "reference", "a bench mesh", &rf));
      ANCF_CALL(cn_check_unused(e, "a bench mesh", "case, reference", L->err));
      ANCF_CALL(case_resolve_path(L, cs, c->mesh_case[c->nmeshes],
                             sizeof c->mesh_case[0]));
      ANCF_CALL(case_resolve_path(L, rf, c->mesh_reference[c->nmeshes],
                             sizeof c->mesh_reference[0]));
      c->nmeshes++;
    }
  }
  return cn_check_unused(b, "bench", "length, reference, steps, meshes, solvers",
                         L->err);
}

/* The stability: block: bounds the run is checked against (docs/case-format.md). */
int case_load_stability(loader *L, cnode *b) {
  ancf_stability_config *c = &L->c->stability;
  if (!b)
    return ANCF_OK;
  ANCF_CALL(case_expect_kind(L, b, CN_MAP, "stability"));
  c->present = 1;
  static const char *const keys[5] = {"energy_growth", "energy_drift",
                                      "energy_scale", "constraint_position",
                                      "constraint_velocity"};
  double *dst[5] = {&c->energy_growth, &c->energy_drift, &c->energy_scale,
                    &c->constraint_position, &c->constraint_velocity};
  for (int i = 0; i < 5; i++) {
    cnode *v = cn_get(b, keys[i]);
    if (v)
      ANCF_CALL(case_read_positive(L, v, keys[i], dst[i]));
  }
  if (c->energy_growth > 0 || c->energy_drift > 0 ||
      c->constraint_position > 0 || c->constraint_velocity > 0)
    ANCF_CALL(case_require_solver(
        L, b, ANCF_SOLVER_DYNAMIC, "energy and constraint bounds are",
        "a static run has no energy or constraint monitors: keep an empty "
        "stability: {} to check only for finite outputs"));
  cnode *v = cn_get(b, "require_stable");
  if (v) {
    ANCF_CALL(case_read_choice(L, v, "require_stable", "true", "false",
                               &c->require_stable));
    const ancf_solver_type *S = L->c->solver;
    if (c->require_stable)
      ANCF_CALL(case_require_solver(L, v, ANCF_SOLVER_REPORTS_INERTIA,
                                    "require_stable is", NULL));
    if (c->require_stable && !S->reports_inertia(L->c->solver_config))
      return ancf_fail(L->err, ANCF_ERR_INPUT,
                       "%s: require_stable needs the inertia of the static "
                       "equilibria, and this case turns it off "
                       "(solver.inertia: none)",
                       case_where(L, v));
  }
  return cn_check_unused(b, "stability",
                         "energy_growth, energy_drift, energy_scale, "
                         "constraint_position, constraint_velocity, "
                         "require_stable",
                         L->err);
}
