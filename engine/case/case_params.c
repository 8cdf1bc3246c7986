/* case_params.c - a kind's parameter table (engine/base/params.h) read from
 * its YAML map: the values of every key, resolved (node selectors, shell
 * edges, components, numbers, vectors, bodies, time functions), with the
 * position of each for messages. Used by the joints: and loads: blocks, so
 * that a new constraint kind or load type needs nothing in the loader. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "engine/case/case_loader.h"

void case_params_free(case_params *P) {
  for (int i = 0; i < P->n; i++) {
    free(P->v[i].nodes);
    free(P->v[i].components);
    free(P->v[i].numbers);
    ancf_ramp_free(&P->v[i].ramp);
  }
  P->n = 0;
}

static int node_refs(loader *L, const int *nodes, int n, ancf_param_value *v) {
  const ancf_scene *m = L->m;
  v->nodes = malloc(((size_t)n + 1) * sizeof *v->nodes);
  if (!v->nodes)
    return ancf_fail(L->err, ANCF_ERR_MEMORY, "out of memory");
  for (int k = 0; k < n; k++) {
    ancf_node_ref *r = &v->nodes[k];
    r->node = nodes[k];
    r->offset = m->node_offset[nodes[k]];
    r->ncoord = m->node_ncoord[nodes[k]];
    r->q0 = m->q_ref + r->offset;
    r->body = m->node_body[nodes[k]];
  }
  v->nnodes = n;
  return ANCF_OK;
}

static int param_nodes(loader *L, cnode *n, int kind, ancf_param_value *v) {
  if (kind == ANCF_PARAM_NODE_OR_GROUND && n->kind == CN_SCALAR &&
      strcmp(n->scalar, "ground") == 0)
    return ANCF_OK;
  if (kind == ANCF_PARAM_NODES) {
    node_list nl;
    ANCF_CALL(case_select_nodes(L, n, 0, &nl));
    int rc = node_refs(L, nl.nodes, nl.n, v);
    free(nl.nodes);
    return rc;
  }
  int node;
  ANCF_CALL(case_select_one(L, n, "this key", &node));
  return node_refs(L, &node, 1, v);
}

static int param_edge(loader *L, cnode *n, ancf_param_value *v) {
  int *nodes = NULL, count = 0;
  int rc = case_edge_nodes(L, n, &nodes, &count, &v->along, &v->body,
                           &v->edge);
  if (rc == ANCF_OK)
    rc = node_refs(L, nodes, count, v);
  free(nodes);
  return rc;
}

static int param_components(loader *L, cnode *n, ancf_param_value *v) {
  ANCF_CALL(case_expect_kind(L, n, CN_SEQ, "components"));
  v->components = malloc(((size_t)n->n + 1) * sizeof(int));
  if (!v->components)
    return ancf_fail(L->err, ANCF_ERR_MEMORY, "out of memory");
  for (int k = 0; k < n->n; k++) {
    cnode *cn = n->items[k];
    int idx = cn->kind == CN_SCALAR ? case_component_index(cn->scalar, -1) : -1;
    if (idx < 0)
      return ancf_fail(L->err, ANCF_ERR_INPUT,
                       "%s: unknown component (x, y, z, rx.x, rx.y, rx.z, "
                       "ry.x, ry.y, ry.z; a rigid body's a.x ... c.z)",
                       case_where(L, cn));
    v->components[v->ncomponents++] = idx;
  }
  return ANCF_OK;
}

static int param_numbers(loader *L, cnode *n, int kind, const char *key,
                         ancf_param_value *v) {
  int count = n->kind == CN_SEQ ? n->n : 1;
  v->numbers = malloc(((size_t)count + 3) * sizeof(double));
  if (!v->numbers)
    return ancf_fail(L->err, ANCF_ERR_MEMORY, "out of memory");
  if (kind == ANCF_PARAM_VECTOR) {
    v->nnumbers = 3;
    return case_read_vec3(L, n, key, v->numbers);
  }
  if (kind == ANCF_PARAM_NUMBER)
    ANCF_CALL(case_expect_kind(L, n, CN_SCALAR, "this value (one number)"));
  for (int k = 0; k < count; k++)
    ANCF_CALL(case_read_number(L, n->kind == CN_SEQ ? n->items[k] : n,
                               &v->numbers[k]));
  v->nnumbers = count;
  return ANCF_OK;
}

/* The directions a point of a node carries: its gradients, or a rigid
 * body's frame (engine/base/params.h). */
static void point_frame(const ancf_scene *m, int node, ancf_point_ref *P) {
  P->frame = m->node_offset[node] + 3;
  P->nframe = m->node_ncoord[node] / 3 - 1;
  for (int k = 0; k < 3 * P->nframe; k++)
    P->frame0[k] = m->q_ref[P->frame + k];
}

/* |r0(xi) - x|^2 on element e in the reference configuration */
static double distance2(const ancf_scene *m, int e, const double *xi,
                        const double x[3], double *S, double *e0) {
  const ancf_element_type *T = m->element_type[e];
  if (T->material_point(ancf_scene_element_data(m, e), xi, S) != ANCF_OK)
    return INFINITY;
  ancf_scene_gather(m, e, m->q_ref, e0);
  double r[3] = {0, 0, 0}, d = 0.0;
  for (int b = 0; b < T->ndof / 3; b++)
    for (int k = 0; k < 3; k++)
      r[k] += S[b] * e0[3 * b + k];
  for (int k = 0; k < 3; k++)
    d += (r[k] - x[k]) * (r[k] - x[k]);
  return d;
}

/* The diagonal of the box around body b's nodes in the reference state:
 * the body's size, the farthest a `nearest:` position may lie from it. */
static double body_size(const ancf_scene *m, int b) {
  const ancf_body *bd = &m->bodies[b];
  double lo[3] = {INFINITY, INFINITY, INFINITY},
         hi[3] = {-INFINITY, -INFINITY, -INFINITY}, d2 = 0.0;
  for (int e = bd->first_element; e < bd->first_element + bd->nelements; e++)
    for (int a = m->element_node_start[e]; a < m->element_node_start[e + 1];
         a++)
      for (int c = 0; c < 3; c++) {
        double x = m->q_ref[m->node_offset[m->element_nodes[a]] + c];
        lo[c] = fmin(lo[c], x), hi[c] = fmax(hi[c], x);
      }
  for (int c = 0; c < 3; c++)
    d2 += (hi[c] - lo[c]) * (hi[c] - lo[c]);
  return sqrt(d2);
}

/* {body: B, nearest: [x, y, z]}: the material point of B nearest to x in
 * the reference configuration: the best of a 16-per-direction grid over
 * every element, then a pattern search that halves its step down to
 * 1e-12 of the element (the distance is smooth in xi; no derivative of
 * the shape functions is needed). *k: the element within B. */
static int nearest_point(loader *L, cnode *xn, int body, int *k, double *xi,
                         double *dist) {
  const ancf_scene *m = L->m;
  const ancf_body *bd = &m->bodies[body];
  double x[3], S[ANCF_POINT_MAX_BLOCKS], e0[3 * ANCF_POINT_MAX_BLOCKS];
  ANCF_CALL(case_read_vec3(L, xn, "nearest", x));
  int dim = bd->type->dim, ng = 16; /* the element's parametric dimension */
  double best = INFINITY;
  if ((bd->type->kind & ANCF_ELEMENT_RIGID) ||
      bd->type->ndof / 3 > ANCF_POINT_MAX_BLOCKS)
    return ancf_fail(L->err, ANCF_ERR_INPUT,
                     "%s: nearest: is for beams and shells; give a rigid "
                     "body's point as local: [X, Y, Z]",
                     case_where(L, xn));
  for (int j = 0; j < bd->nelements; j++)
    for (int a = 0; a <= ng; a++)
      for (int b = 0; b <= (dim > 1 ? ng : 0); b++) {
        double t[3] = {(double)a / ng, (double)b / ng, 0.0};
        double d = distance2(m, bd->first_element + j, t, x, S, e0);
        if (d < best)
          best = d, *k = j, xi[0] = t[0], xi[1] = t[1];
      }
  int e = bd->first_element + *k;
  for (double h = 1.0 / ng; h > 1e-12; h *= 0.5)
    for (int moved = 1; moved;) {
      moved = 0;
      for (int c = 0; c < dim; c++)
        for (int sgn = -1; sgn <= 1; sgn += 2) {
          double t[3] = {xi[0], xi[1], 0.0};
          t[c] = fmin(1.0, fmax(0.0, t[c] + sgn * h));
          double d = distance2(m, e, t, x, S, e0);
          if (d < best)
            best = d, xi[0] = t[0], xi[1] = t[1], moved = 1;
        }
    }
  *dist = sqrt(best);
  /* a position farther from the body than its size is a mistake (a typo,
   * a wrong unit), not a point of it: the search would snap it to the
   * body's boundary without a word */
  double size = body_size(m, body);
  if (*dist > size)
    return ancf_fail(L->err, ANCF_ERR_INPUT,
                     "%s: nearest: [%g, %g, %g] is %g from body '%s', "
                     "farther than the body's size (%g): give a position on "
                     "or near the body (its reference configuration)",
                     case_where(L, xn), x[0], x[1], x[2], *dist, bd->name,
                     size);
  return ANCF_OK;
}

/* A point inside an element: {body: B, element: K, xi: [..]} (an ANCF
 * body), {body: B, nearest: [x, y, z]} (the material point nearest to a
 * position), or {body: B, local: [X, Y, Z]} (a rigid body: its one
 * element, body-frame coordinates); the weights from the element's
 * material_point. */
static int point_in_element(loader *L, cnode *n, ancf_point_ref *P) {
  const ancf_scene *m = L->m;
  cnode *bn = cn_get(n, "body"), *loc = cn_get(n, "local"),
        *el = cn_get(n, "element"), *xn = cn_get(n, "xi"),
        *near = cn_get(n, "nearest");
  int body, k = 0;
  double xi[3] = {0, 0, 0};
  if (!bn)
    return ancf_fail(L->err, ANCF_ERR_INPUT,
                     "%s: a point needs body: with local: [X, Y, Z] (a "
                     "rigid body) or element: and xi: (inside an element)",
                     case_where(L, n));
  ANCF_CALL(case_find_body(L, bn, &body));
  const ancf_body *bd = &m->bodies[body];
  const ancf_element_type *T = bd->type;
  ANCF_CALL(cn_check_unused(n, "a point",
                            "body, local, element, xi, nearest", L->err));
  if (near) {
    double dist;
    if (loc || el || xn)
      return ancf_fail(L->err, ANCF_ERR_INPUT,
                       "%s: give nearest: alone (not with element:, xi: or "
                       "local:)",
                       case_where(L, near));
    ANCF_CALL(nearest_point(L, near, body, &k, xi, &dist));
  } else if (loc) {
    if (!(T->kind & ANCF_ELEMENT_RIGID))
      return ancf_fail(L->err, ANCF_ERR_INPUT,
                       "%s: local: is a point of a rigid body; body '%s' is "
                       "not one (give element: and xi:)",
                       case_where(L, loc), bd->name);
    ANCF_CALL(case_read_vec3(L, loc, "local", xi));
  } else {
    if (!el || !xn)
      return ancf_fail(L->err, ANCF_ERR_INPUT,
                       "%s: a point inside body '%s' needs element: (its "
                       "index) and xi: (%d coordinate(s) in [0, 1])",
                       case_where(L, n), bd->name, T->dim);
    ANCF_CALL(case_read_int(L, el, "element", 0, bd->nelements - 1, &k));
    if (xn->kind != CN_SEQ || xn->n != T->dim ||
        (T->kind & ANCF_ELEMENT_RIGID))
      return ancf_fail(L->err, ANCF_ERR_INPUT,
                       "%s: xi must be a list of %d number(s) in [0, 1]",
                       case_where(L, xn), T->dim);
    for (int i = 0; i < xn->n; i++)
      ANCF_CALL(case_read_number(L, xn->items[i], &xi[i]));
  }
  int e = bd->first_element + k, nb = 0;
  double S[ANCF_POINT_MAX_BLOCKS];
  if (T->ndof / 3 > ANCF_POINT_MAX_BLOCKS || !T->material_point ||
      T->material_point(ancf_scene_element_data(m, e), xi, S) != ANCF_OK)
    return ancf_fail(L->err, ANCF_ERR_INPUT,
                     "%s: this point is not on element %d of body '%s' (xi "
                     "outside [0, 1])",
                     case_where(L, n), k, bd->name);
  for (int a = m->element_node_start[e]; a < m->element_node_start[e + 1];
       a++) {
    int node = m->element_nodes[a];
    for (int c = 0; c < m->node_ncoord[node]; c += 3, nb++) {
      P->block[nb] = m->node_offset[node] + c;
      P->weight[nb] = S[nb];
    }
  }
  P->nblocks = nb;
  P->node = -1;
  P->body = body;
  P->frame = -1;
  if (T->kind & ANCF_ELEMENT_RIGID) /* its point carries the body's frame */
    point_frame(m, m->element_nodes[m->element_node_start[e]], P);
  return ANCF_OK;
}

void case_point_of_node(const ancf_scene *m, int node, ancf_point_ref *P) {
  memset(P, 0, sizeof *P);
  P->nblocks = 1;
  P->block[0] = m->node_offset[node];
  P->weight[0] = 1.0;
  P->node = node;
  P->body = m->node_body[node];
  for (int c = 0; c < 3; c++)
    P->p0[c] = m->q_ref[P->block[0] + c];
  point_frame(m, node, P);
}

int case_is_element_point(cnode *n) {
  return n->kind == CN_MAP &&
         (cn_get(n, "local") || cn_get(n, "xi") || cn_get(n, "nearest"));
}

int case_read_point(loader *L, cnode *n, const char *what, ancf_point_ref *P) {
  memset(P, 0, sizeof *P);
  if (!case_is_element_point(n)) {
    int node;
    ANCF_CALL(case_select_one(L, n, what, &node));
    case_point_of_node(L->m, node, P);
    return ANCF_OK;
  }
  ANCF_CALL(point_in_element(L, n, P));
  for (int j = 0; j < P->nblocks; j++)
    for (int c = 0; c < 3; c++)
      P->p0[c] += P->weight[j] * L->m->q_ref[P->block[j] + c];
  return ANCF_OK;
}

/* A material point (engine/base/params.h), or the word ground. */
static int param_point(loader *L, cnode *n, int kind, ancf_param_value *v) {
  memset(&v->point, 0, sizeof v->point);
  if (kind == ANCF_PARAM_POINT_OR_GROUND && n->kind == CN_SCALAR &&
      strcmp(n->scalar, "ground") == 0)
    return ANCF_OK;
  ANCF_CALL(case_read_point(L, n, "this point", &v->point));
  v->npoints = 1;
  return ANCF_OK;
}

/* A joint's name: its index among the scene's constraints (the joints:
 * block is read before the blocks whose kinds refer to joints). */
static int param_joint(loader *L, cnode *n, ancf_param_value *v) {
  ANCF_CALL(case_expect_kind(L, n, CN_SCALAR, "a joint's name"));
  for (int c = 0; c < L->m->nconstraints; c++)
    if (strcmp(L->m->constraints[c].name, n->scalar) == 0) {
      v->joint = c;
      return ANCF_OK;
    }
  return ancf_fail(L->err, ANCF_ERR_INPUT,
                   "%s: no joint is named '%s' (the joints: block names its "
                   "joints with name:)",
                   case_where(L, n), n->scalar);
}

/* A cross-section (engine/base/params.h): numbers [A, I, R], I 0 when
 * {A} alone is given, R the inscribed radius (0 for {A, I}). */
static int param_section(loader *L, cnode *s, ancf_param_value *v) {
  ANCF_CALL(case_expect_kind(L, s, CN_MAP, "section"));
  v->numbers = calloc(3, sizeof(double));
  if (!v->numbers)
    return ancf_fail(L->err, ANCF_ERR_MEMORY, "out of memory");
  v->nnumbers = 3;
  double *A = &v->numbers[0], *I = &v->numbers[1], *R = &v->numbers[2], h;
  cnode *shape = cn_get(s, "shape"), *n;
  if (!shape) {
    ANCF_CALL(case_need(L, s, "A", "a section without shape:", &n));
    ANCF_CALL(case_read_positive(L, n, "section area A", A));
    if ((n = cn_get(s, "I")))
      ANCF_CALL(case_read_positive(L, n, "second moment of area I", I));
    return cn_check_unused(s, "section", "shape, A, I", L->err);
  }
  ANCF_CALL(case_expect_kind(L, shape, CN_SCALAR, "section shape"));
  if (strcmp(shape->scalar, "square") == 0) {
    ANCF_CALL(case_need(L, s, "side", "a square section", &n));
    ANCF_CALL(case_read_positive(L, n, "side", &h));
    *A = h * h;
    *I = h * h * h * h / 12.0;
    *R = 0.5 * h;
    return cn_check_unused(s, "a square section", "shape, side", L->err);
  }
  if (strcmp(shape->scalar, "circle") == 0) {
    ANCF_CALL(case_need(L, s, "diameter", "a circular section", &n));
    ANCF_CALL(case_read_positive(L, n, "diameter", &h));
    *A = M_PI * h * h / 4.0;
    *I = M_PI * h * h * h * h / 64.0;
    *R = 0.5 * h;
    return cn_check_unused(s, "a circular section", "shape, diameter",
                           L->err);
  }
  return ancf_fail(L->err, ANCF_ERR_INPUT,
                   "%s: unknown section shape '%s' (square, circle; or give A "
                   "and I without shape:). This beam's bending stiffness is "
                   "isotropic: one I for both directions",
                   case_where(L, shape), shape->scalar);
}

/* One parameter p from map's key, into v. */
static int read_param(loader *L, cnode *map, const char *what,
                      const ancf_param *p, ancf_param_value *v,
                      const cnode **where) {
  cnode *n = cn_get(map, p->key);
  memset(v, 0, sizeof *v);
  v->body = -1;
  *where = n ? n : map;
  if (!n) {
    if (p->required)
      return ancf_fail(L->err, ANCF_ERR_INPUT, "%s: %s needs the key '%s'",
                       case_where(L, map), what, p->key);
    return ANCF_OK;
  }
  v->present = 1;
  switch (p->kind) {
  case ANCF_PARAM_NODE:
  case ANCF_PARAM_NODE_OR_GROUND:
  case ANCF_PARAM_NODES:
    return param_nodes(L, n, p->kind, v);
  case ANCF_PARAM_SHELL_EDGE:
    return param_edge(L, n, v);
  case ANCF_PARAM_COMPONENTS:
    return param_components(L, n, v);
  case ANCF_PARAM_NUMBERS:
  case ANCF_PARAM_NUMBER:
  case ANCF_PARAM_VECTOR:
    return param_numbers(L, n, p->kind, p->key, v);
  case ANCF_PARAM_RAMP:
    return case_load_ramp(L, n, &v->ramp);
  case ANCF_PARAM_POINT:
  case ANCF_PARAM_POINT_OR_GROUND:
    return param_point(L, n, p->kind, v);
  case ANCF_PARAM_BODY:
    return case_find_body(L, n, &v->body);
  case ANCF_PARAM_FLAG:
    return case_read_choice(L, n, p->key, "true", "false", &v->flag);
  case ANCF_PARAM_FRAME:
    return case_read_choice(L, n, p->key, "body", "world", &v->flag);
  case ANCF_PARAM_JOINT:
    return param_joint(L, n, v);
  case ANCF_PARAM_SECTION:
    return param_section(L, n, v);
  case ANCF_PARAM_WORD:
    ANCF_CALL(case_expect_kind(L, n, CN_SCALAR, p->key));
    v->word = n->scalar;
    return ANCF_OK;
  default:
    return ancf_fail(L->err, ANCF_ERR_INTERNAL,
                     "%s: parameter '%s' of unknown kind %d", what, p->key,
                     p->kind);
  }
}

int case_read_param_values(loader *L, cnode *map, const char *what,
                           const ancf_param *params, case_params *P) {
  int n = 0;
  memset(P, 0, sizeof *P);
  while (params && params[n].key)
    n++;
  if (n > CASE_MAX_PARAMS)
    return ancf_fail(L->err, ANCF_ERR_INTERNAL,
                     "%s has more than %d parameters", what, CASE_MAX_PARAMS);
  P->n = n;
  for (int i = 0; i < P->n; i++)
    ANCF_CALL(read_param(L, map, what, &params[i], &P->v[i], &P->where[i]));
  return ANCF_OK;
}

void case_param_keys(const char *common_keys, const ancf_param *params,
                     char *keys, size_t size) {
  size_t used = (size_t)snprintf(keys, size, "%s", common_keys);
  for (int i = 0; params && params[i].key && used < size; i++)
    used += (size_t)snprintf(keys + used, size - used, "%s%s",
                             used ? ", " : "", params[i].key);
}

int case_read_params(loader *L, cnode *map, const char *what,
                     const char *common_keys, const ancf_param *params,
                     case_params *P) {
  ANCF_CALL(case_read_param_values(L, map, what, params, P));
  char keys[512];
  case_param_keys(common_keys, params, keys, sizeof keys);
  return cn_check_unused(map, what, keys, L->err);
}

int case_param_error(loader *L, const case_params *P, const cnode *map,
                     int bad, const ancf_error *why) {
  const cnode *at = bad >= 0 && bad < P->n ? P->where[bad] : map;
  return ancf_fail(L->err, why->code, "%s: %s", case_where(L, at),
                   why->message);
}
