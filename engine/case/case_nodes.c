/* case_nodes.c - node selectors and the node_sets: block
 * (docs/case-format.md, "Node selectors"): a node-set name, {point: [..]},
 * {where: {x: ..}}, {body: b, node: first|last|index}, {body: b, edge: ..}
 * or {body: b, corner: ..}. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "engine/case/case_loader.h"

int case_find_body(loader *L, const cnode *n, int *out) {
  char name[ANCF_NAME_SIZE];
  ANCF_CALL(case_read_name(L, n, "body", name));
  for (int i = 0; i < L->m->nbodies; i++)
    if (strcmp(L->m->bodies[i].name, name) == 0) {
      *out = i;
      return ANCF_OK;
    }
  return ancf_fail(L->err, ANCF_ERR_INPUT, "%s: no body named '%s'",
                   case_where(L, n), name);
}

static const double *node_position(const ancf_scene *m, int k) {
  return m->q_ref + m->node_offset[k];
}

/* {body: b, edge: i0|i1|j0|j1} or {body: b, corner: i0j0 ...} of a shell's
 * grid of nodes. */
static int select_grid(loader *L, cnode *sel, int body, cnode *edge,
                       cnode *corner, node_list *out) {
  const ancf_scene *m = L->m;
  cnode *which = edge ? edge : corner;
  if (body < 0 || m->bodies[body].ny == 0)
    return ancf_fail(L->err, ANCF_ERR_INPUT,
                     "%s: %s: needs body: naming a shell body",
                     case_where(L, sel), edge ? "edge" : "corner");
  ANCF_CALL(case_expect_kind(L, which, CN_SCALAR, edge ? "edge" : "corner"));
  const ancf_body *bd = &m->bodies[body];
  int nx = bd->nx, ny = bd->ny;
  if (corner) {
    const char *c = which->scalar;
    if (strlen(c) != 4 || c[0] != 'i' || c[2] != 'j' ||
        (c[1] != '0' && c[1] != '1') || (c[3] != '0' && c[3] != '1'))
      return ancf_fail(L->err, ANCF_ERR_INPUT,
                       "%s: corner must be i0j0, i1j0, i1j1 or i0j1",
                       case_where(L, which));
    int i = c[1] == '1' ? nx : 0, j = c[3] == '1' ? ny : 0;
    out->nodes[out->n++] = bd->first_node + j * (nx + 1) + i;
    return ANCF_OK;
  }
  const char *e = which->scalar;
  int fix_i = -1, fix_j = -1;
  if (strcmp(e, "i0") == 0)
    fix_i = 0;
  else if (strcmp(e, "i1") == 0)
    fix_i = nx;
  else if (strcmp(e, "j0") == 0)
    fix_j = 0;
  else if (strcmp(e, "j1") == 0)
    fix_j = ny;
  else
    return ancf_fail(L->err, ANCF_ERR_INPUT,
                     "%s: edge must be i0, i1, j0 or j1 (the grid's first "
                     "or last column or row of nodes)",
                     case_where(L, which));
  for (int j = 0; j <= ny; j++)
    for (int i = 0; i <= nx; i++)
      if (i == fix_i || j == fix_j)
        out->nodes[out->n++] = bd->first_node + j * (nx + 1) + i;
  return ANCF_OK;
}

/* {body: b, node: first | last | index} */
static int select_index(loader *L, cnode *sel, int body, cnode *nd,
                        node_list *out) {
  if (body < 0)
    return ancf_fail(L->err, ANCF_ERR_INPUT,
                     "%s: node: needs body: (which body's node)",
                     case_where(L, sel));
  const ancf_body *bd = &L->m->bodies[body];
  int idx = 0;
  if (nd->kind == CN_SCALAR && strcmp(nd->scalar, "first") == 0)
    idx = 0;
  else if (nd->kind == CN_SCALAR && strcmp(nd->scalar, "last") == 0)
    idx = bd->nnodes - 1;
  else
    ANCF_CALL(case_read_int(L, nd, "node (first, last or an index)", 0,
                            bd->nnodes - 1, &idx));
  out->nodes[out->n++] = bd->first_node + idx;
  return ANCF_OK;
}

/* {point: [x, y, z]} or {where: {x: .., y: ..}}: the nodes within tol of
 * the point (or of the plane / line of the given coordinates). */
static int select_near(loader *L, cnode *sel, int body, double tol,
                       cnode *point, cnode *wh, node_list *out) {
  const ancf_scene *m = L->m;
  double p[3] = {0, 0, 0};
  int use[3] = {1, 1, 1};
  if (point) {
    ANCF_CALL(case_read_vec3(L, point, "point", p));
  } else {
    ANCF_CALL(case_expect_kind(L, wh, CN_MAP, "where"));
    static const char *const axes[3] = {"x", "y", "z"};
    for (int c = 0; c < 3; c++) {
      cnode *a = cn_get(wh, axes[c]);
      use[c] = a != NULL;
      if (a)
        ANCF_CALL(case_read_number(L, a, &p[c]));
    }
    if (!use[0] && !use[1] && !use[2])
      return ancf_fail(L->err, ANCF_ERR_INPUT,
                       "%s: where: needs at least one of x, y, z",
                       case_where(L, wh));
    ANCF_CALL(cn_check_unused(wh, "where", "x, y, z", L->err));
  }
  double best = INFINITY;
  int best_node = -1;
  for (int k = 0; k < m->nnodes; k++) {
    if (body >= 0 && m->node_body[k] != body)
      continue;
    const double *x = node_position(m, k);
    double d2 = 0.0;
    for (int c = 0; c < 3; c++)
      if (use[c])
        d2 += (x[c] - p[c]) * (x[c] - p[c]);
    double d = sqrt(d2);
    if (d <= tol)
      out->nodes[out->n++] = k;
    if (d < best) {
      best = d;
      best_node = k;
    }
  }
  if (out->n > 0)
    return ANCF_OK;
  const double *x = best_node >= 0 ? node_position(m, best_node) : p;
  return ancf_fail(L->err, ANCF_ERR_INPUT,
                   "%s: no node within %g of the %s (%g, %g, %g)%s%s; the "
                   "nearest node is at (%.9g, %.9g, %.9g), %g away (put the "
                   "point on a node, refine the mesh, or raise tol:)",
                   case_where(L, sel), tol, point ? "point" : "plane/line",
                   p[0], p[1], p[2], body >= 0 ? " on body " : "",
                   body >= 0 ? m->bodies[body].name : "", x[0], x[1], x[2],
                   best);
}

/* A selector map: exactly one form, narrowed by body: and tol:. */
static int select_map(loader *L, cnode *sel, node_list *out) {
  ANCF_CALL(case_expect_kind(L, sel, CN_MAP,
                             "a node selector ({point: [x,y,z]}, {where: {x: "
                             "0}}, {body: b, node: last} or a node-set name)"));
  int body = -1;
  cnode *v;
  if ((v = cn_get(sel, "body")))
    ANCF_CALL(case_find_body(L, v, &body));
  double tol = 1e-8 * fmax(L->m->size, 1e-300);
  if ((v = cn_get(sel, "tol")))
    ANCF_CALL(case_read_positive(L, v, "tol", &tol));
  cnode *point = cn_get(sel, "point"), *wh = cn_get(sel, "where"),
        *nd = cn_get(sel, "node"), *edge = cn_get(sel, "edge"),
        *corner = cn_get(sel, "corner");
  int forms = (point != NULL) + (wh != NULL) + (nd != NULL) + (edge != NULL) +
              (corner != NULL);
  if (forms != 1)
    return ancf_fail(L->err, ANCF_ERR_INPUT,
                     "%s: a node selector needs exactly one of point:, "
                     "where:, node:, edge:, corner:",
                     case_where(L, sel));
  ANCF_CALL(cn_check_unused(sel, "a node selector",
                            "point, where, node, edge, corner, body, tol",
                            L->err));
  out->nodes = malloc(((size_t)L->m->nnodes + 1) * sizeof(int));
  if (!out->nodes)
    return ancf_fail(L->err, ANCF_ERR_MEMORY, "out of memory");
  if (edge || corner)
    return select_grid(L, sel, body, edge, corner, out);
  if (nd)
    return select_index(L, sel, body, nd, out);
  return select_near(L, sel, body, tol, point, wh, out);
}

int case_select_nodes(loader *L, cnode *sel, int depth, node_list *out) {
  out->nodes = NULL;
  out->n = 0;
  int rc;
  if (sel->kind == CN_SCALAR) {
    cnode *def = L->node_sets ? cn_get(L->node_sets, sel->scalar) : NULL;
    if (!def)
      return ancf_fail(L->err, ANCF_ERR_INPUT,
                       "%s: no node set named '%s' (define it under "
                       "node_sets:, or write {point: [x, y, z]})",
                       case_where(L, sel), sel->scalar);
    if (depth > 0)
      return ancf_fail(L->err, ANCF_ERR_INPUT,
                       "%s: a node set cannot refer to another node set",
                       case_where(L, sel));
    rc = case_select_nodes(L, def, depth + 1, out);
  } else {
    rc = select_map(L, sel, out);
  }
  if (rc != ANCF_OK) {
    free(out->nodes);
    out->nodes = NULL;
    out->n = 0;
  }
  return rc;
}

int case_check_node_sets(loader *L, cnode *ns) {
  if (!ns)
    return ANCF_OK;
  ANCF_CALL(case_expect_kind(L, ns, CN_MAP, "node_sets"));
  for (int i = 0; i < ns->n; i++) {
    char name[ANCF_NAME_SIZE];
    ANCF_CALL(case_read_name(L, ns->keynodes[i], "a node-set name", name));
    node_list nl;
    int rc = case_select_nodes(L, ns->items[i], 1, &nl);
    free(nl.nodes);
    ANCF_CALL(rc);
    ns->used[i] = 1;
  }
  return ANCF_OK;
}

int case_select_one(loader *L, cnode *sel, const char *what, int *node) {
  node_list nl;
  int rc = case_select_nodes(L, sel, 0, &nl);
  if (rc == ANCF_OK && nl.n != 1)
    rc = ancf_fail(L->err, ANCF_ERR_INPUT,
                   "%s: %s must select exactly one node, this selects %d (add "
                   "body: to tell bodies apart)",
                   case_where(L, sel), what, nl.n);
  if (rc == ANCF_OK)
    *node = nl.nodes[0];
  free(nl.nodes);
  return rc;
}

/* The nodes of a shell's grid edge in grid order, and the coordinate offset
 * (3 or 6) of the gradient along that edge. */
int case_edge_nodes(loader *L, cnode *sel, int **nodes, int *n, int *grad,
                    int *body_out, int *edge_out) {
  cnode *bn = sel->kind == CN_MAP ? cn_get(sel, "body") : NULL;
  cnode *en = sel->kind == CN_MAP ? cn_get(sel, "edge") : NULL;
  if (!bn || !en || sel->n != 2)
    return ancf_fail(L->err, ANCF_ERR_INPUT,
                     "%s: a shell edge must be {body: B, edge: i0|i1|j0|j1}",
                     case_where(L, sel));
  int body = 0;
  ANCF_CALL(case_find_body(L, bn, &body));
  const ancf_body *bd = &L->m->bodies[body];
  ANCF_CALL(case_expect_kind(L, en, CN_SCALAR, "edge"));
  if (!(bd->type->kind & ANCF_ELEMENT_SURFACE) || bd->ny == 0)
    return ancf_fail(L->err, ANCF_ERR_INPUT,
                     "%s: body '%s' is not a shell: only shell bodies have "
                     "edges (join beams with spherical joints)",
                     case_where(L, bn), bd->name);
  const char *e = en->scalar;
  int along_i = strcmp(e, "j0") == 0 || strcmp(e, "j1") == 0;
  if (!along_i && strcmp(e, "i0") != 0 && strcmp(e, "i1") != 0)
    return ancf_fail(L->err, ANCF_ERR_INPUT,
                     "%s: edge must be i0, i1, j0 or j1", case_where(L, en));
  int nx = bd->nx, ny = bd->ny;
  *n = along_i ? nx + 1 : ny + 1;
  *nodes = malloc((size_t)*n * sizeof(int));
  if (!*nodes)
    return ancf_fail(L->err, ANCF_ERR_MEMORY, "out of memory");
  for (int k = 0; k < *n; k++) {
    int i = along_i ? k : (e[1] == '1' ? nx : 0);
    int j = along_i ? (e[1] == '1' ? ny : 0) : k;
    (*nodes)[k] = bd->first_node + j * (nx + 1) + i;
  }
  *grad = along_i ? 3 : 6;
  *body_out = body;
  *edge_out = (along_i ? 2 : 0) + (e[1] == '1');
  return ANCF_OK;
}
