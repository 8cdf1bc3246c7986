/* edge_coupling.c - the couplings across element edges that some element
 * types ask for (element.h, edge_coupling_*: the shell's `bending: exact`,
 * elements/shell_coupling.c), as force elements the assembly evaluates
 * after the case's own and the contact elements (scene.h, couplings). They
 * are part of the discretization, not of the case: not in the force
 * registry, not in summary.json's force elements; their energy is in the
 * strain energy's monitors with the other force elements'.
 *
 * ancf_scene_add_edge_couplings finds them once, after the boundary
 * conditions: every edge that two elements of a coupled type share (by
 * its two nodes; the edges of a 4-node surface element run as element.h's
 * edge_load describes), and every edge of such an element that no other
 * shares and whose two nodes have all their coordinates fixed (a clamp).
 * An edge shared by more than two elements is an error. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "engine/core/force_element.h"
#include "engine/core/scene.h"

#define EC_MAX_NDOF 36 /* the largest element a coupling joins (shell) */

typedef struct ec_data {
  const ancf_element_type *type;
  int sides;                 /* 2, or 1 (a clamped edge: side 2 only)      */
  int offset[2][4];          /* x offset of each side's element nodes      */
  int nodes[2];              /* nodes per element                          */
  int ncoord[2][4];          /* coordinates of each of those nodes         */
  int index[2][EC_MAX_NDOF]; /* x index of each side's element coordinate */
  double coupling[];         /* the element type's coupling data (doubles:
                                its alignment, which the element's struct
                                needs)                                   */
} ec_data;

static void ec_free(void *data) { free(data); }

/* e of side s from x */
static void ec_gather(const ec_data *D, int s, const double *x, double *e) {
  int pos = 0;
  for (int a = 0; a < D->nodes[s]; a++) {
    memcpy(e + pos, x + D->offset[s][a], (size_t)D->ncoord[s][a] * sizeof *e);
    pos += D->ncoord[s][a];
  }
}

/* The x index of element-local coordinate i of side s. */
static int ec_index(const ec_data *D, int s, int i) {
  for (int a = 0; a < D->nodes[s]; a++) {
    if (i < D->ncoord[s][a])
      return D->offset[s][a] + i;
    i -= D->ncoord[s][a];
  }
  return -1;
}

static int ec_eval_energy(const ancf_force_element *fe, const double *x,
                          double *U, double *Q, double *K) {
  const ec_data *D = fe->data;
  const int nd = D->type->ndof, n = fe->ncoord;
  double e1[EC_MAX_NDOF], e2[EC_MAX_NDOF], f[2 * EC_MAX_NDOF];
  double Kc[4 * EC_MAX_NDOF * EC_MAX_NDOF]; /* no allocation per call */
  if (D->sides == 2)
    ec_gather(D, 0, x, e1);
  ec_gather(D, 1, x, e2);
  int rc = D->type->edge_coupling_eval(D->coupling, D->sides == 2 ? e1 : NULL,
                                       e2, U, f, K ? Kc : NULL);
  if (rc == ANCF_OK && Q) {
    /* Q = -dU/dx, dQ/dx = -d2U/dx2, on the sides' coordinates */
    for (int s = 2 - D->sides; s < 2; s++)
      for (int i = 0; i < nd; i++)
        Q[D->index[s][i]] -= f[s * nd + i];
    if (K)
      for (int s = 2 - D->sides; s < 2; s++)
        for (int j = 0; j < nd; j++) {
          double *col = K + (size_t)n * D->index[s][j];
          const double *kc = Kc + (size_t)2 * nd * (s * nd + j);
          for (int t = 2 - D->sides; t < 2; t++)
            for (int i = 0; i < nd; i++)
              col[D->index[t][i]] -= kc[t * nd + i];
        }
  }
  return rc;
}

static int ec_eval(const ancf_force_element *fe, const ancf_force_eval *ev) {
  double U;
  int rc = ec_eval_energy(fe, ev->x, &U, ev->Q, ev->K);
  if (rc != ANCF_OK && ev->why && ev->why_size)
    snprintf(ev->why, ev->why_size,
             "an element edge coupling met a degenerate state (a zero "
             "gradient across or along the edge)");
  return rc;
}

static int ec_report(const ancf_force_element *fe, const ancf_force_eval *ev,
                     ancf_force_report *out) {
  memset(out, 0, sizeof *out);
  return ec_eval_energy(fe, ev->x, &out->energy, NULL, NULL);
}

static int ec_no(const ancf_force_element *fe) {
  (void)fe;
  return 0;
}

const ancf_force_type ancf_edge_coupling_force = {
    .name = "edge_coupling",
    .params = NULL,
    .build = NULL,
    .free_data = ec_free,
    .eval = ec_eval,
    .report = ec_report,
    .unsymmetric = ec_no,
    .velocity_dependent = ec_no};

/* One element edge, keyed by its two nodes. */
typedef struct ec_edge {
  int lo, hi;       /* its nodes, sorted                              */
  int first;        /* the node where its parameter starts            */
  int element, edge;
} ec_edge;

static int ec_edge_cmp(const void *pa, const void *pb) {
  const ec_edge *a = pa, *b = pb;
  if (a->lo != b->lo)
    return a->lo < b->lo ? -1 : 1;
  if (a->hi != b->hi)
    return a->hi < b->hi ? -1 : 1;
  return a->element < b->element ? -1 : a->element > b->element;
}


static int ec_node_fixed(const ancf_scene *s, int node) {
  for (int c = 0; c < s->node_ncoord[node]; c++)
    if (s->dof_of_coord[s->node_offset[node] + c] >= 0)
      return 0;
  return 1;
}

static int ec_add(ancf_scene *s, int *cap, const ec_edge *one,
                  const ec_edge *two, ancf_error *err) {
  const int k2 = two->element;
  const ancf_element_type *T = s->element_type[k2];
  if (s->ncouplings == *cap) {
    int ncap = *cap ? 2 * *cap : 64;
    ancf_force_element *g = realloc(s->couplings, (size_t)ncap * sizeof *g);
    if (!g)
      return ancf_fail(err, ANCF_ERR_MEMORY, "out of memory");
    s->couplings = g;
    *cap = ncap;
  }
  ancf_force_element *fe = &s->couplings[s->ncouplings];
  memset(fe, 0, sizeof *fe);
  ec_data *D = calloc(1, sizeof *D + T->edge_coupling_size());
  if (!D)
    return ancf_fail(err, ANCF_ERR_MEMORY, "out of memory");
  fe->type = &ancf_edge_coupling_force;
  fe->data = D;
  s->ncouplings++; /* freed with the scene, built or not */
  snprintf(fe->name, sizeof fe->name, "edge coupling %d", s->ncouplings);
  D->type = T;
  D->sides = one ? 2 : 1;
  const ec_edge *side[2] = {one, two};
  for (int t = 2 - D->sides; t < 2; t++) {
    int k = side[t]->element;
    D->nodes[t] = s->element_node_start[k + 1] - s->element_node_start[k];
    if (D->nodes[t] > 4 || s->element_type[k]->ndof > EC_MAX_NDOF)
      return ancf_fail(err, ANCF_ERR_INTERNAL,
                       "edge coupling: element %d is too large", k);
    for (int a = 0; a < D->nodes[t]; a++) {
      int node = s->element_nodes[s->element_node_start[k] + a];
      D->offset[t][a] = ancf_force_add_node(fe, s, node);
      D->ncoord[t][a] = s->node_ncoord[node];
      if (D->offset[t][a] < 0)
        return ancf_fail(err, ANCF_ERR_INTERNAL,
                         "edge coupling: too many nodes");
    }
  }
  for (int t = 2 - D->sides; t < 2; t++)
    for (int i = 0; i < T->ndof; i++)
      D->index[t][i] = ec_index(D, t, i);
  return T->edge_coupling_init(
      D->coupling, one ? ancf_scene_element_data(s, one->element) : NULL,
      one ? one->edge : -1, ancf_scene_element_data(s, k2), two->edge,
      one ? one->first != two->first : 0, err);
}

/* 1 if element k's type asks for couplings of its edges */
static int ec_wanted(const ancf_scene *s, int k) {
  const ancf_element_type *T = s->element_type[k];
  return T->edge_coupling_wanted &&
         T->edge_coupling_wanted(ancf_scene_element_data(s, k));
}

int ancf_scene_add_edge_couplings(ancf_scene *s, int *bad_body,
                                  ancf_error *err) {
  int n = 0;
  *bad_body = -1;
  for (int k = 0; k < s->nelements; k++)
    n += 4 * ec_wanted(s, k);
  if (n == 0)
    return ANCF_OK; /* a scene pays only for what it uses */
  ec_edge *edges = malloc((size_t)n * sizeof *edges);
  if (!edges)
    return ancf_fail(err, ANCF_ERR_MEMORY, "out of memory");
  int m = 0;
  for (int k = 0; k < s->nelements; k++) {
    if (!ec_wanted(s, k))
      continue;
    const int *nodes = s->element_nodes + s->element_node_start[k];
    for (int e = 0; e < 4; e++) {
      int a = nodes[ancf_surface_edge_nodes[e][0]],
          b = nodes[ancf_surface_edge_nodes[e][1]];
      edges[m++] = (ec_edge){.lo = a < b ? a : b, .hi = a < b ? b : a,
                             .first = a, .element = k, .edge = e};
    }
  }
  qsort(edges, (size_t)m, sizeof *edges, ec_edge_cmp);
  int cap = 0, rc = ANCF_OK;
  for (int i = 0; i < m && rc == ANCF_OK;) {
    int j = i + 1;
    while (j < m && edges[j].lo == edges[i].lo && edges[j].hi == edges[i].hi)
      j++;
    if (j - i > 2)
      rc = ancf_fail(err, ANCF_ERR_INPUT,
                     "an element edge (nodes %d and %d) is shared by %d "
                     "elements: the edge coupling of bending: exact joins "
                     "two; use edge_coupling: none",
                     edges[i].lo, edges[i].hi, j - i);
    else if (j - i == 2)
      rc = ec_add(s, &cap, &edges[i], &edges[i + 1], err);
    else if (ec_node_fixed(s, edges[i].lo) && ec_node_fixed(s, edges[i].hi))
      rc = ec_add(s, &cap, NULL, &edges[i], err);
    if (rc != ANCF_OK)
      *bad_body = s->node_body[edges[i].lo];
    i = j;
  }
  free(edges);
  return rc;
}
