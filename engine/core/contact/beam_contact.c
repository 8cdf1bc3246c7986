/* beam_contact.c - the set of a beam-against-beam contact pair
 * (beam_contact.h): the elements of its two sides (or of one side against
 * itself), the pairs of elements that may touch, and their evaluation.
 *
 * Each residual: the elements' boxes (the hull of four points of the axis,
 * inflated by the contact radii and a quarter of the element's extent for
 * the bulge of the cubic between them) go through the broad phase; each
 * candidate pair is evaluated in one of two treatments (beam_pair.c):
 * point contact where the axes cross at more than 20 degrees, line
 * contact (both elements' Gauss points against the other's axis, each
 * with half the weight, so the pair is treated symmetrically) where they
 * are closer to parallel. The treatment of a pair is chosen from the
 * angle of the two elements' mid-point tangents at the last accepted state
 * (ancf_beam_contact_commit), so within a step the force is a smooth
 * function of the unknowns.
 *
 * Self-contact: two elements of one body whose arc-length intervals are
 * closer than `self_exclusion` (default 6 contact radii: parts of one axis
 * closer than that along it cannot touch unless the axis bends tighter
 * than its own radius) are never a pair.
 *
 * The sparsity pattern holds the coupling blocks of every pair that may
 * touch (ancf_beam_contact_pairs), so it never changes: at most
 * ANCF_BEAM_CONTACT_MAX_PAIRS pairs (docs/contact.md, limits).
 */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "elements/quadrature.h"
#include "engine/core/contact/beam_contact.h"
#include "engine/core/scene.h"

#define ANCF_BEAM_CONTACT_MAX_PAIRS 20000
#define POINT_ANGLE_COS 0.9396926207859084 /* cos 20 deg */

struct ancf_beam_set {
  int n, self, nb, ngauss;
  int *element, *group; /* [n] scene element, side (0 or 1)          */
  int *ends;            /* [n] 1: first of its body, 2: last, 3: both */
  int *body;            /* [n]                                        */
  double *arc0, *arc1;  /* [n] arc-length interval along its body     */
  double *S4;           /* [n x 4 nb] shape weights at 0, 1/3, 2/3, 1 */
  double *len;          /* [n] reference length                       */
  double gxi[ANCF_CONTACT_MAX_POINTS], gw[ANCF_CONTACT_MAX_POINTS];
  double exclusion, radius_sum;
  double *q_commit; /* [ncoord] the last accepted state            */
  int ncoord;
  /* scratch of one evaluation */
  double *box, *e, *ev, *ec;
  ancf_broad_phase_work bp;
  ancf_beam_pair_out out;
};

void ancf_beam_contact_free(ancf_beam_set *B) {
  if (!B)
    return;
  free(B->element);
  free(B->ends);
  free(B->group);
  free(B->body);
  free(B->arc0);
  free(B->arc1);
  free(B->S4);
  free(B->len);
  free(B->q_commit);
  free(B->box);
  free(B->e);
  free(B->ev);
  free(B->ec);
  ancf_broad_phase_free(&B->bp);
  free(B);
}

/* 1 if the set's items i, j may touch. */
static int allowed(const ancf_beam_set *B, int i, int j) {
  if (!B->self)
    return B->group[i] != B->group[j];
  if (i == j)
    return 0;
  if (B->body[i] != B->body[j])
    return 1;
  double sep = fmax(B->arc0[j] - B->arc1[i], B->arc0[i] - B->arc1[j]);
  return sep >= B->exclusion;
}

static int add_bodies(ancf_beam_set *B, const ancf_scene *s, const int *bodies,
                      int nbodies, int group, ancf_error *err) {
  double S[ANCF_BEAM_MAX_BLOCKS];
  for (int i = 0; i < nbodies; i++) {
    const ancf_body *bd = &s->bodies[bodies[i]];
    double arc = 0.0;
    for (int k = bd->first_element; k < bd->first_element + bd->nelements;
         k++) {
      const ancf_element_type *T = s->element_type[k];
      if (!(T->kind & ANCF_ELEMENT_LINE) ||
          T->ndof / 3 != ANCF_BEAM_MAX_BLOCKS)
        return ancf_fail(err, ANCF_ERR_INPUT,
                         "beam against beam: body '%s' is not a beam",
                         bd->name);
      int it = B->n++;
      B->element[it] = k, B->group[it] = group, B->body[it] = bodies[i];
      B->ends[it] = (k == bd->first_element) |
                    (k == bd->first_element + bd->nelements - 1) << 1;
      const void *data = ancf_scene_element_data(s, k);
      for (int p = 0; p < 4; p++) {
        double xi = p / 3.0;
        T->material_point(data, &xi, S);
        memcpy(B->S4 + (size_t)it * 4 * B->nb + p * B->nb, S,
               (size_t)B->nb * sizeof *S);
      }
      /* reference length: Gauss rule on |r0'| */
      double e0[3 * ANCF_BEAM_MAX_BLOCKS], dS[ANCF_BEAM_MAX_BLOCKS];
      double d2S[ANCF_BEAM_MAX_BLOCKS], r[3], dr[3], d2r[3], L = 0.0;
      ancf_scene_gather(s, k, s->q_ref, e0);
      ancf_beam_curve c = {B->nb, B->S4 + (size_t)it * 4 * B->nb, e0};
      for (int g = 0; g < B->ngauss; g++) {
        ancf_beam_curve_eval(&c, B->gxi[g], S, dS, d2S, r, dr, d2r);
        L += B->gw[g] * sqrt(dr[0] * dr[0] + dr[1] * dr[1] + dr[2] * dr[2]);
      }
      B->len[it] = L;
      B->arc0[it] = arc, B->arc1[it] = arc + L;
      arc += L;
    }
  }
  return ANCF_OK;
}

int ancf_beam_contact_build(ancf_contact_pair *P, const ancf_scene *s,
                            const int *bodies_a, int na, const int *bodies_b,
                            int nb, int self, double self_exclusion,
                            ancf_error *err) {
  ancf_beam_set *B = calloc(1, sizeof *B);
  if (!B)
    return ancf_fail(err, ANCF_ERR_MEMORY, "out of memory");
  P->beams = B;
  int n = 0;
  for (int i = 0; i < na; i++)
    n += s->bodies[bodies_a[i]].nelements;
  for (int i = 0; i < nb; i++)
    n += s->bodies[bodies_b[i]].nelements;
  B->self = self, B->nb = ANCF_BEAM_MAX_BLOCKS, B->ngauss = P->points;
  B->exclusion = self_exclusion, B->ncoord = s->ncoord;
  ancf_gauss_legendre(B->ngauss, B->gxi, B->gw);
  B->element = malloc((size_t)n * sizeof *B->element);
  B->ends = malloc((size_t)n * sizeof *B->ends);
  B->group = malloc((size_t)n * sizeof *B->group);
  B->body = malloc((size_t)n * sizeof *B->body);
  B->arc0 = malloc((size_t)n * sizeof *B->arc0);
  B->arc1 = malloc((size_t)n * sizeof *B->arc1);
  B->len = malloc((size_t)n * sizeof *B->len);
  B->S4 = malloc((size_t)n * 4 * B->nb * sizeof *B->S4);
  B->box = malloc((size_t)n * 6 * sizeof *B->box);
  B->e = malloc((size_t)n * 3 * B->nb * sizeof *B->e);
  B->ev = malloc((size_t)n * 3 * B->nb * sizeof *B->ev);
  B->ec = malloc((size_t)n * 3 * B->nb * sizeof *B->ec);
  B->q_commit = malloc(((size_t)s->ncoord + 1) * sizeof *B->q_commit);
  if (!B->element || !B->ends || !B->group || !B->body || !B->arc0 ||
      !B->arc1 || !B->len || !B->S4 || !B->box || !B->e || !B->ev || !B->ec ||
      !B->q_commit)
    return ancf_fail(err, ANCF_ERR_MEMORY, "out of memory");
  memcpy(B->q_commit, s->q_init ? s->q_init : s->q_ref,
         (size_t)s->ncoord * sizeof *B->q_commit);
  ANCF_CALL(add_bodies(B, s, bodies_a, na, 0, err));
  ANCF_CALL(add_bodies(B, s, bodies_b, nb, 1, err));
  long pairs = 0;
  for (int i = 0; i < B->n; i++)
    for (int j = i + 1; j < B->n; j++)
      pairs += allowed(B, i, j);
  if (pairs > ANCF_BEAM_CONTACT_MAX_PAIRS)
    return ancf_fail(err, ANCF_ERR_INPUT,
                     "beam against beam: %ld pairs of elements may touch, "
                     "more than the %d whose coupling the sparsity pattern "
                     "can hold (docs/contact.md, limits): use fewer elements "
                     "or split the pair",
                     pairs, ANCF_BEAM_CONTACT_MAX_PAIRS);
  return ANCF_OK;
}

/* The scene's free index of local coordinate c of set item i, or -1. */
static int item_dof(const ancf_scene *s, const ancf_beam_set *B, int i, int c) {
  int k = B->element[i], pos = c;
  for (int a = s->element_node_start[k]; a < s->element_node_start[k + 1];
       a++) {
    int node = s->element_nodes[a];
    if (pos < s->node_ncoord[node])
      return s->dof_of_coord[s->node_offset[node] + pos];
    pos -= s->node_ncoord[node];
  }
  return -1;
}

long ancf_beam_contact_entries(const ancf_scene *s,
                               const ancf_contact_pair *P) {
  (void)s;
  const ancf_beam_set *B = P->beams;
  long pairs = 0, nc = 3L * B->nb;
  for (int i = 0; i < B->n; i++)
    for (int j = i + 1; j < B->n; j++)
      pairs += allowed(B, i, j);
  return pairs * 2 * nc * nc;
}

int64_t ancf_beam_contact_pairs(const ancf_scene *s, const ancf_contact_pair *P,
                                int64_t k_free, int64_t *rows, int64_t *cols) {
  const ancf_beam_set *B = P->beams;
  const int nc = 3 * B->nb;
  for (int i = 0; i < B->n; i++)
    for (int j = i + 1; j < B->n; j++) {
      if (!allowed(B, i, j))
        continue;
      for (int a = 0; a < nc; a++)
        for (int b = 0; b < nc; b++) {
          int di = item_dof(s, B, i, a), dj = item_dof(s, B, j, b);
          if (di < 0 || dj < 0)
            continue;
          rows[k_free] = di, cols[k_free++] = dj;
          rows[k_free] = dj, cols[k_free++] = di;
        }
    }
  return k_free;
}

/* The set's coordinates of every item from q into dst [n x 3 nb]. */
static void gather_items(const ancf_scene *s, const ancf_beam_set *B,
                         const double *q, double *dst) {
  for (int i = 0; i < B->n; i++)
    ancf_scene_gather(s, B->element[i], q, dst + (size_t)i * 3 * B->nb);
}

/* Each item's box from the four points of its axis. */
static void item_boxes(ancf_beam_set *B) {
  const int nb = B->nb;
  for (int i = 0; i < B->n; i++) {
    double *bx = B->box + 6 * i, p[4][3];
    const double *S4 = B->S4 + (size_t)i * 4 * nb,
                 *e = B->e + (size_t)i * 3 * nb;
    for (int s = 0; s < 4; s++)
      for (int k = 0; k < 3; k++) {
        p[s][k] = 0.0;
        for (int b = 0; b < nb; b++)
          p[s][k] += S4[s * nb + b] * e[3 * b + k];
      }
    double ext = 0.0;
    for (int k = 0; k < 3; k++) {
      bx[k] = fmin(fmin(p[0][k], p[1][k]), fmin(p[2][k], p[3][k]));
      bx[3 + k] = fmax(fmax(p[0][k], p[1][k]), fmax(p[2][k], p[3][k]));
      ext = fmax(ext, bx[3 + k] - bx[k]);
    }
    double pad = B->radius_sum + 0.25 * ext;
    for (int k = 0; k < 3; k++)
      bx[k] -= pad, bx[3 + k] += pad;
  }
}

/* 1 if the pair (i, j) takes point contact: its axes crossed at more than
 * 20 degrees in the last accepted state. */
static int point_treatment(const ancf_beam_set *B, int i, int j) {
  double S[ANCF_BEAM_MAX_BLOCKS], dS[ANCF_BEAM_MAX_BLOCKS];
  double d2S[ANCF_BEAM_MAX_BLOCKS], r[3], ta[3], tb[3], d2r[3];
  const int nb = B->nb;
  ancf_beam_curve a = {nb, B->S4 + (size_t)i * 4 * nb,
                       B->ec + (size_t)i * 3 * nb};
  ancf_beam_curve b = {nb, B->S4 + (size_t)j * 4 * nb,
                       B->ec + (size_t)j * 3 * nb};
  ancf_beam_curve_eval(&a, 0.5, S, dS, d2S, r, ta, d2r);
  ancf_beam_curve_eval(&b, 0.5, S, dS, d2S, r, tb, d2r);
  double c = ta[0] * tb[0] + ta[1] * tb[1] + ta[2] * tb[2];
  double la = sqrt(ta[0] * ta[0] + ta[1] * ta[1] + ta[2] * ta[2]);
  double lb = sqrt(tb[0] * tb[0] + tb[1] * tb[1] + tb[2] * tb[2]);
  return fabs(c) < POINT_ANGLE_COS * la * lb;
}

/* One evaluation of pair (i, j) with a given treatment: calls back with
 * each contribution (Q, K, C over [e_first, e_second]). */
typedef struct pair_sink {
  const ancf_scene *s;
  const ancf_beam_set *B;
  const int64_t *colptr, *rowind;
  double *R, *vals, *damp;
  ancf_contact_totals *T; /* or NULL */
  const double *q;
} pair_sink;

static void scatter_block(const pair_sink *k, int first, int second,
                          const double *M, double *dst) {
  const int nc = 3 * k->B->nb, N = 2 * nc;
  for (int c = 0; c < N; c++) {
    int dj = item_dof(k->s, k->B, c < nc ? first : second, c % nc);
    if (dj < 0)
      continue;
    for (int r = 0; r < N; r++) {
      int di = item_dof(k->s, k->B, r < nc ? first : second, r % nc);
      if (di < 0 || M[r + N * c] == 0.0)
        continue;
      /* the entry's position in column dj: bisection over its rows */
      int64_t lo = k->colptr[dj], hi = k->colptr[dj + 1] - 1;
      while (lo <= hi) {
        int64_t mid = (lo + hi) / 2;
        if (k->rowind[mid] == di) {
          dst[mid] -= M[r + N * c];
          break;
        }
        if (k->rowind[mid] < di)
          lo = mid + 1;
        else
          hi = mid - 1;
      }
    }
  }
}

static void sink_add(pair_sink *k, int first, int second,
                     const ancf_beam_pair_out *o, const double *v_pair) {
  const int nc = 3 * k->B->nb;
  (void)v_pair;
  if (k->T) {
    ancf_contact_totals *T = k->T;
    T->active_points++;
    T->max_penetration = fmax(T->max_penetration, -o->g);
    T->energy += o->energy;
    /* the force on `first`: its blocks of Q summed with their position
     * weights, sum_b S_b f = f (the shape weights sum to 1 on positions) */
    for (int b = 0; b < k->B->nb; b += 2)
      for (int c = 0; c < 3; c++)
        T->normal[c] += o->Q[3 * b + c];
    return;
  }
  for (int r = 0; k->R && r < 2 * nc; r++) {
    int d = item_dof(k->s, k->B, r < nc ? first : second, r % nc);
    if (d >= 0)
      k->R[d] -= o->Q[r];
  }
  if (k->vals)
    scatter_block(k, first, second, o->K, k->vals);
  if (k->damp)
    scatter_block(k, first, second, o->C, k->damp);
}

/* The contact law of point contact: the pair's, with the stiffness and the
 * damping per unit depth (point_stiffness, scaled alike). */
static ancf_contact_law point_law(const ancf_contact_pair *P) {
  ancf_contact_law L = P->law;
  double f = P->point_stiffness / P->law.stiffness;
  L.stiffness *= f;
  L.damping *= f;
  return L;
}

/* The axes of items a and b and their velocities [e_a', e_b'] (vp). */
static void pair_setup(const ancf_beam_set *B, int a, int b,
                       ancf_beam_curve *A, ancf_beam_curve *C, double *vp) {
  const int nb = B->nb, nc = 3 * nb;
  ancf_beam_curve ca = {nb, B->S4 + (size_t)a * 4 * nb,
                        B->e + (size_t)a * 3 * nb};
  ancf_beam_curve cb = {nb, B->S4 + (size_t)b * 4 * nb,
                        B->e + (size_t)b * 3 * nb};
  *A = ca, *C = cb;
  memcpy(vp, B->ev + (size_t)a * nc, (size_t)nc * sizeof *vp);
  memcpy(vp + nc, B->ev + (size_t)b * nc, (size_t)nc * sizeof *vp);
}

/* The contact of the point xa of a (point: the closest points of both)
 * against b's axis: projected, beyond a body's end its end, then the law
 * L times weight into the sink. 0, or -1 on coincident axes. */
static int contact_at(const ancf_contact_pair *P, pair_sink *k, int a, int b,
                      const ancf_beam_curve *A, const ancf_beam_curve *C,
                      const double *vp, int point, double xa,
                      const ancf_contact_law *L, double weight, int statics) {
  ancf_beam_set *B = (ancf_beam_set *)P->beams;
  double xb = 0.5;
  int mode = point ? 2 : 1, found = ancf_beam_pair_project(A, C, point, &xa, &xb);
  if (found == 1 && !point &&
      ((xb < 0.0 && (B->ends[b] & 1)) || (xb >= 1.0 && (B->ends[b] & 2)))) {
    xb = xb < 0.0 ? 0.0 : 1.0; /* beyond b's body end: the end itself */
    mode = 0;
  } else if (found != 0) {
    return 0;
  }
  int rc = ancf_beam_pair_force(A, C, mode, xa, xb, B->radius_sum, L, weight,
                                vp, statics, &B->out);
  if (rc == 0)
    sink_add(k, a, b, &B->out, vp);
  return rc < 0 ? -1 : 0;
}

/* Pair (i, j): point contact, or both elements' Gauss points against the
 * other's axis (line contact, half weight each). */
static int pair_evaluate(const ancf_contact_pair *P, pair_sink *k, int i,
                         int j, int statics, int point) {
  const ancf_beam_set *B = P->beams;
  const ancf_contact_law Lp = point_law(P);
  for (int pass = 0; pass < (point ? 1 : 2); pass++) {
    int a = pass ? j : i, b = pass ? i : j;
    ancf_beam_curve A, C;
    double vp[ANCF_BEAM_NC];
    pair_setup(B, a, b, &A, &C, vp);
    for (int g = 0; g < (point ? 1 : B->ngauss); g++)
      if (contact_at(P, k, a, b, &A, &C, vp, point, point ? 0.5 : B->gxi[g],
                     point ? &Lp : &P->law,
                     point ? 1.0 : 0.5 * B->gw[g] * B->len[a], statics) != 0)
        return -1;
  }
  return 0;
}

/* The ends of item a's body that a holds (its first or last element)
 * against b's axis: a point force each (point_stiffness), so a tip that
 * lands on another part is felt at its end and not only where a Gauss
 * point happens to be. */
static int pair_ends(const ancf_contact_pair *P, pair_sink *k, int a, int b,
                     int statics) {
  const ancf_beam_set *B = P->beams;
  const ancf_contact_law Lp = point_law(P);
  ancf_beam_curve A, C;
  double vp[ANCF_BEAM_NC];
  pair_setup(B, a, b, &A, &C, vp);
  for (int end = 0; end < 2; end++)
    if ((B->ends[a] & (1 << end)) &&
        contact_at(P, k, a, b, &A, &C, vp, 0, end, &Lp, 1.0, statics) != 0)
      return -1;
  return 0;
}

/* Every candidate pair of the broad phase through sink k. */
static int evaluate_all(const ancf_scene *s, ancf_contact_pair *P, pair_sink *k,
                        const double *q, const double *v) {
  ancf_beam_set *B = P->beams;
  gather_items(s, B, q, B->e);
  if (v)
    gather_items(s, B, v, B->ev);
  else
    memset(B->ev, 0, (size_t)B->n * 3 * B->nb * sizeof *B->ev);
  gather_items(s, B, B->q_commit, B->ec);
  item_boxes(B);
  long np = ancf_broad_phase(B->box, B->group, B->n, !B->self, &B->bp);
  if (np < 0)
    return ANCF_ERR_MEMORY;
  for (long c = 0; c < np; c++) {
    int i = B->bp.pairs[2 * c], j = B->bp.pairs[2 * c + 1];
    if (!allowed(B, i, j))
      continue;
    if (pair_evaluate(P, k, i, j, v == NULL, point_treatment(B, i, j)) != 0 ||
        pair_ends(P, k, i, j, v == NULL) != 0 ||
        pair_ends(P, k, j, i, v == NULL) != 0)
      return ANCF_ERR_SOLVE;
  }
  return ANCF_OK;
}

int ancf_beam_contact_assemble(const ancf_scene *s, ancf_contact_pair *P,
                               const double *q, const double *v,
                               const int64_t *colptr, const int64_t *rowind,
                               double *R, double *vals, double *damp,
                               ancf_error *err) {
  pair_sink k = {s, P->beams, colptr, rowind, R, vals, damp, NULL, q};
  int rc = evaluate_all(s, P, &k, q, v);
  if (rc == ANCF_ERR_MEMORY)
    return ancf_fail(err, rc, "out of memory in the contact search");
  if (rc != ANCF_OK)
    return ancf_fail(err, rc,
                     "contact '%s': two beam axes coincide at a contact "
                     "point (the bodies have passed through each other)",
                     P->name);
  return ANCF_OK;
}

void ancf_beam_contact_totals(const ancf_scene *s, const ancf_contact_pair *P,
                              const double *q, const double *v,
                              ancf_contact_totals *out) {
  memset(out, 0, sizeof *out);
  pair_sink k = {s, P->beams, NULL, NULL, NULL, NULL, NULL, out, q};
  evaluate_all(s, (ancf_contact_pair *)P, &k, q, v);
}

void ancf_beam_contact_commit(const ancf_scene *s, ancf_contact_pair *P,
                              const double *q) {
  memcpy(P->beams->q_commit, q, (size_t)s->ncoord * sizeof *q);
}

int ancf_beam_contact_state_size(const ancf_contact_pair *P) {
  return P->beams ? P->beams->ncoord : 0;
}

double *ancf_beam_contact_state(ancf_contact_pair *P) {
  return P->beams ? P->beams->q_commit : NULL;
}

void ancf_beam_contact_set_radius(ancf_contact_pair *P, double radius_sum) {
  P->beams->radius_sum = radius_sum;
}

void ancf_beam_contact_sample(const ancf_scene *s, const ancf_contact_pair *P,
                              int k, double xi, const double *q,
                              double *pressure) {
  const ancf_beam_set *B = P->beams;
  const int nb = B->nb;
  double ea[3 * ANCF_BEAM_MAX_BLOCKS], eb[3 * ANCF_BEAM_MAX_BLOCKS];
  for (int i = 0; i < B->n; i++) {
    if (B->element[i] != k)
      continue;
    ancf_scene_gather(s, k, q, ea);
    ancf_beam_curve A = {nb, B->S4 + (size_t)i * 4 * nb, ea};
    for (int j = 0; j < B->n; j++) {
      if (!allowed(B, i, j))
        continue;
      ancf_scene_gather(s, B->element[j], q, eb);
      ancf_beam_curve C = {nb, B->S4 + (size_t)j * 4 * nb, eb};
      double xa = xi, xb = 0.5;
      if (ancf_beam_pair_project(&A, &C, 0, &xa, &xb) != 0)
        continue;
      double S[ANCF_BEAM_MAX_BLOCKS], dS[ANCF_BEAM_MAX_BLOCKS];
      double d2S[ANCF_BEAM_MAX_BLOCKS], ra[3], rb[3], t[3], t2[3];
      ancf_beam_curve_eval(&A, xi, S, dS, d2S, ra, t, t2);
      ancf_beam_curve_eval(&C, xb, S, dS, d2S, rb, t, t2);
      double dx = ra[0] - rb[0], dy = ra[1] - rb[1], dz = ra[2] - rb[2];
      double p = B->radius_sum - sqrt(dx * dx + dy * dy + dz * dz);
      ancf_contact_normal N;
      ancf_contact_normal_force(&P->law, p, 0.0, 1, &N);
      *pressure += N.force;
    }
    return;
  }
}
