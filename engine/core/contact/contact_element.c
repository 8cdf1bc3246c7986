/* contact_element.c - the contact of one beam or shell element with a
 * pair's rigid primitive (contact.h): a force element on the element's
 * nodes and, for a primitive carried by a rigid body, that body's node.
 *
 * At each Gauss point X (points per direction: the pair's `points`; the
 * element's reference measure dL or dA times the Gauss weight w) the
 * point's position in the primitive's frame is
 *   y = r                    (a primitive fixed to ground)
 *   y = A^T (r - r_B)        (one fixed to a rigid body: A = [a1 a2 a3])
 * with r = sum_b S_b(X) e_b. y is bilinear in the coordinates x: its
 * Jacobian J = dy/dx (3 x ncoord) and the constant Hessians H_i of y_i
 * (non-zero only between the element's blocks and a_i, S_b, and between
 * r_B and a_i, -1). With the law's F(y, y'), dF/dy, dF/dy' (contact_law.c)
 * and y' = J x', the point adds
 *   Q += w J^T F
 *   dQ/dx += w [J^T (F_y J + F_v dy'/dx) + sum_i F_i H_i],
 *            (dy'/dx)_i = (H_i x')^T
 *   dQ/dx' += w J^T F_v J
 * (the virtual work of F on the relative displacement A dy: the reaction
 * acts on the body at the contact point).
 *
 * The reference measure comes from d r0 / d xi at the point, by the
 * four-point stencil that is exact for the elements' cubic interpolation
 * (as the tangent probes, probe.h). An element none of whose points is
 * within the contact (g >= 0 everywhere) adds nothing and costs its
 * points' gap evaluations only.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "elements/quadrature.h"
#include "engine/core/contact/beam_contact.h"
#include "engine/core/scene.h"

#define CE_MAX_BLOCKS ANCF_POINT_MAX_BLOCKS

typedef struct ce_data {
  ancf_contact_pair *pair;
  int element; /* the scene element it covers                      */
  int npts, nblocks, dim;
  int rigid;      /* x offset of the rigid body's coordinates, or -1  */
  double *S;      /* [npts x nblocks] shape weights                   */
  double *w;      /* [npts] weight x reference measure                */
  double *anchor; /* [npts x 3] bristle anchors, or NULL              */
} ce_data;

static void ce_free(void *data) {
  ce_data *D = data;
  if (!D)
    return;
  free(D->S);
  free(D->w);
  free(D->anchor);
  free(D);
}

/* d r0 / d xi_dir at xi: the derivative of the cubic through the
 * positions at xi_dir = 0, 1/3, 2/3, 1 (exact for the elements' cubic
 * interpolation along a parametric line). */
static int ce_reference_tangent(const ancf_element_type *T, const void *data,
                                const double *e0, const double *xi, int dir,
                                double t[3]) {
  double S[CE_MAX_BLOCKS], p[3], pt[2] = {xi[0], T->dim > 1 ? xi[1] : 0.0};
  const double z = 3.0 * xi[dir]; /* the nodes are 0, 1, 2, 3 in z */
  t[0] = t[1] = t[2] = 0.0;
  for (int s = 0; s < 4; s++) {
    /* derivative at z of the Lagrange basis l_s on nodes 0, 1, 2, 3 */
    double dl = 0.0;
    for (int a = 0; a < 4; a++) {
      if (a == s)
        continue;
      double prod = 1.0 / (s - a);
      for (int b = 0; b < 4; b++)
        if (b != s && b != a)
          prod *= (z - b) / (s - b);
      dl += prod;
    }
    pt[dir] = s / 3.0;
    if (T->material_point(data, pt, S) != 0)
      return -1;
    p[0] = p[1] = p[2] = 0.0;
    for (int b = 0; b < T->ndof / 3; b++)
      for (int k = 0; k < 3; k++)
        p[k] += S[b] * e0[3 * b + k];
    for (int k = 0; k < 3; k++)
      t[k] += 3.0 * dl * p[k]; /* d/dxi = 3 d/dz */
  }
  return 0;
}

static int ce_points(ce_data *D, const ancf_scene *s, int k, ancf_error *err) {
  const ancf_element_type *T = s->element_type[k];
  const void *data = ancf_scene_element_data(s, k);
  double gx[ANCF_CONTACT_MAX_POINTS], gw[ANCF_CONTACT_MAX_POINTS];
  double e0[ANCF_FORCE_MAX_COORDS];
  int n = D->pair->points;
  ancf_gauss_legendre(n, gx, gw);
  ancf_scene_gather(s, k, s->q_ref, e0);
  for (int i = 0; i < D->npts; i++) {
    double xi[2] = {gx[i % n], T->dim > 1 ? gx[i / n] : 0.0}, t1[3], t2[3];
    double wt = gw[i % n] * (T->dim > 1 ? gw[i / n] : 1.0), measure;
    if (T->material_point(data, xi, D->S + (size_t)i * D->nblocks) != 0 ||
        ce_reference_tangent(T, data, e0, xi, 0, t1) != 0)
      return ancf_fail(err, ANCF_ERR_INPUT,
                       "contact: element %d has no "
                       "material points",
                       k);
    if (T->dim > 1) {
      if (ce_reference_tangent(T, data, e0, xi, 1, t2) != 0)
        return ancf_fail(err, ANCF_ERR_INPUT,
                         "contact: element %d has no "
                         "material points",
                         k);
      double c[3] = {t1[1] * t2[2] - t1[2] * t2[1],
                     t1[2] * t2[0] - t1[0] * t2[2],
                     t1[0] * t2[1] - t1[1] * t2[0]};
      measure = sqrt(c[0] * c[0] + c[1] * c[1] + c[2] * c[2]);
    } else {
      measure = sqrt(t1[0] * t1[0] + t1[1] * t1[1] + t1[2] * t1[2]);
    }
    D->w[i] = wt * measure;
  }
  return ANCF_OK;
}

int ancf_contact_element_build(ancf_force_element *fe, const ancf_scene *s,
                               ancf_contact_pair *pair, int k,
                               ancf_error *err) {
  const ancf_element_type *T = s->element_type[k];
  memset(fe, 0, sizeof *fe);
  fe->type = &ancf_contact_element_type;
  /* for messages: the element's index within its body, and the body */
  const ancf_body *bd = &s->bodies[ancf_scene_body_of_element(s, k)];
  snprintf(fe->name, sizeof fe->name, "%d of body '%.40s'",
           k - bd->first_element, bd->name);
  ce_data *D = calloc(1, sizeof *D);
  if (!D)
    return ancf_fail(err, ANCF_ERR_MEMORY, "out of memory");
  fe->data = D;
  D->pair = pair;
  D->element = k;
  D->dim = T->dim;
  D->nblocks = T->ndof / 3;
  D->npts = T->dim > 1 ? pair->points * pair->points : pair->points;
  if (!(T->kind & (ANCF_ELEMENT_LINE | ANCF_ELEMENT_SURFACE)) ||
      D->nblocks > CE_MAX_BLOCKS || !T->material_point)
    return ancf_fail(err, ANCF_ERR_INPUT,
                     "contact is for beams and shells, not for element type "
                     "'%s'",
                     T->name);
  for (int a = s->element_node_start[k]; a < s->element_node_start[k + 1]; a++)
    if (ancf_force_add_node(fe, s, s->element_nodes[a]) < 0)
      return ancf_fail(err, ANCF_ERR_INPUT, "contact: too many nodes");
  D->rigid = -1;
  if (pair->body_node >= 0 &&
      (D->rigid = ancf_force_add_node(fe, s, pair->body_node)) < 0)
    return ancf_fail(err, ANCF_ERR_INPUT, "contact: too many nodes");
  D->S = malloc((size_t)D->npts * (size_t)D->nblocks * sizeof *D->S);
  D->w = malloc((size_t)D->npts * sizeof *D->w);
  if (!D->S || !D->w)
    return ancf_fail(err, ANCF_ERR_MEMORY, "out of memory");
  if (pair->law.friction && pair->law.friction->anchored) {
    D->anchor = malloc((size_t)D->npts * 3 * sizeof *D->anchor);
    if (!D->anchor)
      return ancf_fail(err, ANCF_ERR_MEMORY, "out of memory");
  }
  ANCF_CALL(ce_points(D, s, k, err));
  return ANCF_OK;
}

/* The point's y, y' and (if J != NULL) J [3 x nc], column-major. */
static void ce_kinematics(const ce_data *D, int i, int nc, const double *x,
                          const double *v, double y[3], double yd[3],
                          double *J) {
  const double *S = D->S + (size_t)i * D->nblocks;
  double r[3] = {0, 0, 0}, rd[3] = {0, 0, 0};
  for (int b = 0; b < D->nblocks; b++)
    for (int k = 0; k < 3; k++) {
      r[k] += S[b] * x[3 * b + k];
      rd[k] += S[b] * v[3 * b + k];
    }
  if (J)
    memset(J, 0, (size_t)(3 * nc) * sizeof *J);
  if (D->rigid < 0) {
    memcpy(y, r, sizeof r);
    memcpy(yd, rd, sizeof rd);
    for (int b = 0; J && b < D->nblocks; b++)
      for (int k = 0; k < 3; k++)
        J[k + 3 * (3 * b + k)] = S[b];
    return;
  }
  const double *xb = x + D->rigid, *vb = v + D->rigid;
  double z[3], zd[3];
  for (int k = 0; k < 3; k++)
    z[k] = r[k] - xb[k], zd[k] = rd[k] - vb[k];
  for (int i2 = 0; i2 < 3; i2++) {
    const double *a = xb + 3 + 3 * i2, *ad = vb + 3 + 3 * i2;
    y[i2] = a[0] * z[0] + a[1] * z[1] + a[2] * z[2];
    yd[i2] = ad[0] * z[0] + ad[1] * z[1] + ad[2] * z[2] + a[0] * zd[0] +
             a[1] * zd[1] + a[2] * zd[2];
    if (!J)
      continue;
    for (int b = 0; b < D->nblocks; b++)
      for (int k = 0; k < 3; k++)
        J[i2 + 3 * (3 * b + k)] = S[b] * a[k];
    for (int k = 0; k < 3; k++) {
      J[i2 + 3 * (D->rigid + k)] = -a[k];
      J[i2 + 3 * (D->rigid + 3 + 3 * i2 + k)] = z[k];
    }
  }
}

/* The law at point i, 0 if in contact (out filled), 1 if not. */
static int ce_point_force(const ce_data *D, int i, const double *y,
                          const double *yd, int statics,
                          ancf_contact_force *out) {
  const ancf_contact_pair *P = D->pair;
  ancf_contact_point pt;
  pt.y = y, pt.yd = yd, pt.statics = statics;
  pt.anchor = D->anchor ? D->anchor + 3 * i : NULL;
  if (ancf_primitive_gap(&P->primitive, y, P->radius, &pt.g, pt.n, pt.N) ||
      pt.g >= 0.0)
    return 1;
  ancf_contact_law_eval(&P->law, &pt, out);
  return 0;
}

/* K += w sum_i F_i H_i and K += w J^T F_v (dy'/dx) with (dy'/dx)_i =
 * (H_i x')^T: the terms of a primitive on a rigid body. */
static void ce_rigid_terms(const ce_data *D, int i, int nc, const double *x,
                           const double *v, double w,
                           const ancf_contact_force *cf, const double *J,
                           double *K) {
  const double *S = D->S + (size_t)i * D->nblocks;
  const int o = D->rigid;
  double Hv[3][ANCF_FORCE_MAX_COORDS];
  double zd[3] = {0, 0, 0};
  for (int b = 0; b < D->nblocks; b++)
    for (int k = 0; k < 3; k++)
      zd[k] += S[b] * v[3 * b + k];
  for (int k = 0; k < 3; k++)
    zd[k] -= v[o + k];
  for (int i2 = 0; i2 < 3; i2++) {
    const double *ad = v + o + 3 + 3 * i2;
    memset(Hv[i2], 0, (size_t)nc * sizeof(double));
    for (int b = 0; b < D->nblocks; b++)
      for (int k = 0; k < 3; k++)
        Hv[i2][3 * b + k] = S[b] * ad[k];
    for (int k = 0; k < 3; k++) {
      Hv[i2][o + k] = -ad[k];
      Hv[i2][o + 3 + 3 * i2 + k] = zd[k];
    }
    /* w F_i H_i */
    double Fi = w * cf->F[i2];
    for (int k = 0; k < 3; k++) {
      int ak = o + 3 + 3 * i2 + k;
      for (int b = 0; b < D->nblocks; b++) {
        K[(3 * b + k) + nc * ak] += Fi * S[b];
        K[ak + nc * (3 * b + k)] += Fi * S[b];
      }
      K[(o + k) + nc * ak] -= Fi;
      K[ak + nc * (o + k)] -= Fi;
    }
  }
  (void)x;
  /* w J^T F_v Hv: G = F_v Hv (3 x nc), then J^T G */
  for (int c = 0; c < nc; c++) {
    double G[3];
    for (int r = 0; r < 3; r++)
      G[r] = cf->Fv[r] * Hv[0][c] + cf->Fv[r + 3] * Hv[1][c] +
             cf->Fv[r + 6] * Hv[2][c];
    if (G[0] == 0.0 && G[1] == 0.0 && G[2] == 0.0)
      continue;
    for (int r = 0; r < nc; r++)
      K[r + nc * c] +=
          w * (J[3 * r] * G[0] + J[3 * r + 1] * G[1] + J[3 * r + 2] * G[2]);
  }
}

/* B += w J^T M J (M 3 x 3, column-major). */
static void ce_add_jtmj(int nc, const double *J, const double *M, double w,
                        double *B) {
  double MJ[3 * ANCF_FORCE_MAX_COORDS];
  for (int c = 0; c < nc; c++)
    for (int r = 0; r < 3; r++)
      MJ[r + 3 * c] =
          M[r] * J[3 * c] + M[r + 3] * J[3 * c + 1] + M[r + 6] * J[3 * c + 2];
  for (int c = 0; c < nc; c++) {
    const double *m = MJ + 3 * c;
    if (m[0] == 0.0 && m[1] == 0.0 && m[2] == 0.0)
      continue;
    for (int r = 0; r < nc; r++)
      B[r + nc * c] +=
          w * (J[3 * r] * m[0] + J[3 * r + 1] * m[1] + J[3 * r + 2] * m[2]);
  }
}

static int ce_eval(const ancf_force_element *fe, const ancf_force_eval *ev) {
  const ce_data *D = fe->data;
  const int nc = fe->ncoord;
  double J[3 * ANCF_FORCE_MAX_COORDS], y[3], yd[3];
  for (int i = 0; i < D->npts; i++) {
    ancf_contact_force cf;
    ce_kinematics(D, i, nc, ev->x, ev->v, y, yd, NULL);
    if (ce_point_force(D, i, y, yd, ev->statics, &cf))
      continue;
    ce_kinematics(D, i, nc, ev->x, ev->v, y, yd, J);
    const double w = D->w[i];
    for (int c = 0; c < nc; c++)
      ev->Q[c] += w * (J[3 * c] * cf.F[0] + J[3 * c + 1] * cf.F[1] +
                       J[3 * c + 2] * cf.F[2]);
    if (ev->K) {
      ce_add_jtmj(nc, J, cf.Fy, w, ev->K);
      if (D->rigid >= 0)
        ce_rigid_terms(D, i, nc, ev->x, ev->v, w, &cf, J, ev->K);
    }
    if (ev->C && !ev->statics)
      ce_add_jtmj(nc, J, cf.Fv, w, ev->C);
    if (!isfinite(cf.F[0] + cf.F[1] + cf.F[2]))
      return -1;
  }
  return 0;
}

/* The element's share of its pair's totals (world frame). */
static void ce_totals(const ancf_force_element *fe, const ancf_force_eval *ev,
                      ancf_contact_totals *T) {
  const ce_data *D = fe->data;
  double y[3], yd[3];
  for (int i = 0; i < D->npts; i++) {
    ancf_contact_force cf;
    ce_kinematics(D, i, fe->ncoord, ev->x, ev->v, y, yd, NULL);
    if (ce_point_force(D, i, y, yd, ev->statics, &cf))
      continue;
    ancf_contact_point pt;
    ancf_primitive_gap(&D->pair->primitive, y, D->pair->radius, &pt.g, pt.n,
                       pt.N);
    T->active_points++;
    T->max_penetration = fmax(T->max_penetration, -pt.g);
    double fn[3], ft[3];
    for (int k = 0; k < 3; k++)
      fn[k] = cf.normal * pt.n[k], ft[k] = cf.tangential[k];
    if (D->rigid >= 0) { /* to world: A f */
      const double *a = ev->x + D->rigid + 3;
      double wn[3] = {0, 0, 0}, wt[3] = {0, 0, 0};
      for (int i2 = 0; i2 < 3; i2++)
        for (int k = 0; k < 3; k++)
          wn[k] += a[3 * i2 + k] * fn[i2], wt[k] += a[3 * i2 + k] * ft[i2];
      memcpy(fn, wn, sizeof fn);
      memcpy(ft, wt, sizeof ft);
    }
    for (int k = 0; k < 3; k++) {
      T->normal[k] += D->w[i] * fn[k];
      T->tangential[k] += D->w[i] * ft[k];
    }
    T->energy += D->w[i] * cf.energy;
    T->dissipation += D->w[i] * cf.dissipation;
  }
}

static int ce_report(const ancf_force_element *fe, const ancf_force_eval *ev,
                     ancf_force_report *out) {
  ancf_contact_totals T;
  memset(&T, 0, sizeof T);
  memset(out, 0, sizeof *out);
  ce_totals(fe, ev, &T);
  out->force = sqrt(T.normal[0] * T.normal[0] + T.normal[1] * T.normal[1] +
                    T.normal[2] * T.normal[2]);
  out->elongation = T.max_penetration;
  out->power = -T.dissipation;
  out->energy = T.energy;
  return 0;
}

static int ce_commit(const ancf_force_element *fe, const ancf_force_eval *ev,
                     ancf_error *err) {
  ce_data *D = fe->data;
  ancf_contact_pair *P = D->pair;
  double y[3], yd[3];
  for (int i = 0; i < D->npts; i++) {
    ce_kinematics(D, i, fe->ncoord, ev->x, ev->v, y, yd, NULL);
    ancf_contact_point pt;
    pt.y = y, pt.yd = yd, pt.statics = ev->statics;
    pt.anchor = D->anchor ? D->anchor + 3 * i : NULL;
    if (ancf_primitive_gap(&P->primitive, y, P->radius, &pt.g, pt.n, pt.N))
      pt.g = INFINITY;
    if (-pt.g > P->max_penetration * P->radius)
      return ancf_fail(
          err, ANCF_ERR_SOLVE,
          "at t = %.6g: contact '%s': a point of element %s penetrates "
          "%.3g of the contact radius %g (the limit is max_penetration: "
          "%g): the bodies are passing through each other; raise the "
          "contact stiffness, take smaller steps (solver h or h_max) or "
          "more points per element",
          ev->t, P->name, fe->name, -pt.g / P->radius, P->radius,
          P->max_penetration);
    if (D->anchor) {
      if (!isfinite(pt.g)) {
        memcpy(D->anchor + 3 * i, y, sizeof y);
        continue;
      }
      ancf_contact_law_commit(&P->law, &pt, D->anchor + 3 * i);
    }
  }
  return ANCF_OK;
}

static int ce_state_size(const ancf_force_element *fe) {
  const ce_data *D = fe->data;
  return D->anchor ? 3 * D->npts : 0;
}

static void ce_state_get(const ancf_force_element *fe, double *out) {
  const ce_data *D = fe->data;
  if (D->anchor)
    memcpy(out, D->anchor, (size_t)(3 * D->npts) * sizeof *out);
}

static void ce_state_set(const ancf_force_element *fe, const double *in) {
  ce_data *D = fe->data;
  if (D->anchor)
    memcpy(D->anchor, in, (size_t)(3 * D->npts) * sizeof *in);
}

/* Bristle anchors start at the points' reference positions. */
static void ce_state_reset(const ancf_force_element *fe, const double *x) {
  ce_data *D = fe->data;
  double zero[ANCF_FORCE_MAX_COORDS] = {0}, yd[3];
  for (int i = 0; D->anchor && i < D->npts; i++)
    ce_kinematics(D, i, fe->ncoord, x, zero, D->anchor + 3 * i, yd, NULL);
}

/* Without friction and damping the contact force is the gradient of the
 * penalty energy: a symmetric tangent that depends on positions only. */
static int ce_unsymmetric(const ancf_force_element *fe) {
  const ce_data *D = fe->data;
  return D->pair->law.friction != NULL || D->pair->law.damping != 0.0;
}

/* The contact element of pair P on scene element k (the pair's elements
 * are in increasing element order), or NULL. */
static const ancf_force_element *ce_find(const ancf_scene *s,
                                         const ancf_contact_pair *P, int k) {
  int lo = P->first_element, hi = P->first_element + P->nelements - 1;
  while (lo <= hi) {
    int mid = (lo + hi) / 2;
    const ce_data *D = s->contact_elements[mid].data;
    if (D->element == k)
      return &s->contact_elements[mid];
    if (D->element < k)
      lo = mid + 1;
    else
      hi = mid - 1;
  }
  return NULL;
}

void ancf_contact_sample(const ancf_scene *s, int k, const double *xi,
                         const double *q, const double *v, double *pressure,
                         double *friction, double *slip) {
  *pressure = *friction = *slip = 0.0;
  const ancf_element_type *T = s->element_type[k];
  const void *data = ancf_scene_element_data(s, k);
  for (int p = 0; p < s->ncontacts; p++) {
    if (s->contacts[p].beams) {
      if (T->kind & ANCF_ELEMENT_LINE)
        ancf_beam_contact_sample(s, &s->contacts[p], k, xi[0], q, pressure);
      continue;
    }
    const ancf_force_element *fe = ce_find(s, &s->contacts[p], k);
    if (!fe)
      continue;
    const ce_data *D = fe->data;
    double x[ANCF_FORCE_MAX_COORDS], xv[ANCF_FORCE_MAX_COORDS];
    double S[CE_MAX_BLOCKS], y[3], yd[3];
    int pos = 0;
    for (int a = 0; a < fe->nnodes; a++) {
      int off = s->node_offset[fe->node[a]];
      for (int c = 0; c < s->node_ncoord[fe->node[a]]; c++, pos++) {
        x[pos] = q[off + c];
        xv[pos] = v ? v[off + c] : 0.0;
      }
    }
    if (T->material_point(data, xi, S) != 0)
      continue;
    /* the point's kinematics with its own shape weights (the element's
     * ce_kinematics reads them from the Gauss points' table) */
    ce_data one = *D;
    one.S = S;
    one.anchor = NULL; /* the bristle's anchors live at the Gauss points */
    one.npts = 1;
    ce_kinematics(&one, 0, fe->ncoord, x, xv, y, yd, NULL);
    ancf_contact_point pt;
    pt.y = y, pt.yd = yd, pt.statics = v == NULL, pt.anchor = NULL;
    if (ancf_primitive_gap(&D->pair->primitive, y, D->pair->radius, &pt.g, pt.n,
                           pt.N) ||
        pt.g >= 0.0)
      continue;
    ancf_contact_law law = D->pair->law;
    if (law.friction && law.friction->anchored)
      law.friction = NULL; /* no anchor between Gauss points */
    ancf_contact_force cf;
    ancf_contact_law_eval(&law, &pt, &cf);
    *pressure += cf.normal;
    double nyd = pt.n[0] * yd[0] + pt.n[1] * yd[1] + pt.n[2] * yd[2], vt2 = 0;
    for (int c = 0; c < 3; c++)
      vt2 += (yd[c] - nyd * pt.n[c]) * (yd[c] - nyd * pt.n[c]);
    *slip = fmax(*slip, sqrt(vt2));
    if (D->pair->law.friction)
      *friction += D->pair->law.friction->sample(&D->pair->law, &cf);
  }
}

double ancf_contact_min_gap(const ancf_scene *s, int pair, const double *q) {
  const ancf_contact_pair *P = &s->contacts[pair];
  double x[ANCF_FORCE_MAX_COORDS], zero[ANCF_FORCE_MAX_COORDS] = {0};
  double best = INFINITY;
  for (int e = P->first_element;
       !P->beams && e < P->first_element + P->nelements; e++) {
    const ancf_force_element *fe = &s->contact_elements[e];
    const ce_data *D = fe->data;
    int pos = 0;
    for (int k = 0; k < fe->nnodes; k++) {
      int off = s->node_offset[fe->node[k]];
      for (int c = 0; c < s->node_ncoord[fe->node[k]]; c++)
        x[pos++] = q[off + c];
    }
    for (int i = 0; i < D->npts; i++) {
      double y[3], yd[3], g, n[3], N[9];
      ce_kinematics(D, i, fe->ncoord, x, zero, y, yd, NULL);
      if (!ancf_primitive_gap(&P->primitive, y, P->radius, &g, n, N))
        best = fmin(best, g);
    }
  }
  return best;
}

int ancf_contact_pair_totals(const ancf_scene *s, int pair, const double *q,
                             const double *v, ancf_contact_totals *out) {
  const ancf_contact_pair *P = &s->contacts[pair];
  double x[ANCF_FORCE_MAX_COORDS], xv[ANCF_FORCE_MAX_COORDS];
  double Q[ANCF_FORCE_MAX_COORDS];
  memset(out, 0, sizeof *out);
  if (P->beams) {
    ancf_beam_contact_totals(s, P, q, v, out);
    return ANCF_OK;
  }
  for (int e = P->first_element; e < P->first_element + P->nelements; e++) {
    const ancf_force_element *fe = &s->contact_elements[e];
    int pos = 0;
    for (int k = 0; k < fe->nnodes; k++) {
      int off = s->node_offset[fe->node[k]];
      for (int c = 0; c < s->node_ncoord[fe->node[k]]; c++, pos++) {
        x[pos] = q[off + c];
        xv[pos] = v ? v[off + c] : 0.0;
      }
    }
    ancf_force_eval ev = {x, xv, 0.0, v == NULL, Q, NULL, NULL, NULL, 0};
    ce_totals(fe, &ev, out);
  }
  return ANCF_OK;
}

const ancf_force_type ancf_contact_element_type = {
    .name = "contact",
    .params = NULL,
    .build = NULL,
    .free_data = ce_free,
    .eval = ce_eval,
    .report = ce_report,
    .unsymmetric = ce_unsymmetric,
    .velocity_dependent = ce_unsymmetric,
    .commit = ce_commit,
    .state_size = ce_state_size,
    .state_get = ce_state_get,
    .state_set = ce_state_set,
    .state_reset = ce_state_reset,
};
