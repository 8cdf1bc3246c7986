/* dot_rows.c - the math shared by the kinds whose rows are dot products of
 * vectors linear in the coordinates (see constraint.h):
 *   Phi_r = U_r(q) . V_r(q) - c_r,  U = u0 + sum_i w_i q_(i),
 *                                   V = v0 + sum_j z_j q_(j)
 * (q_(i) the 3-block of coordinates at block[i]). Then
 *   dPhi_r/dq_(i) = w_i V,   dPhi_r/dq_(j) = z_j U,
 *   d2Phi_r/dq_(i)k dq_(j)k = w_i z_j  (both orders; 0 across components),
 * so the Hessian is constant and a row with a constant side (no blocks)
 * is linear. Jacobian entries: 3 per block of U, then 3 per block of V;
 * entries that hit the same coordinate are summed by the solvers. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "constraints/constraint.h"

void ancf_lvec_constant(ancf_lvec *v, const double x[3]) {
  memset(v, 0, sizeof *v);
  memcpy(v->v0, x, 3 * sizeof *x);
}

void ancf_lvec_point(ancf_lvec *v, const ancf_point_ref *P) {
  memset(v, 0, sizeof *v);
  v->nblocks = P->nblocks;
  for (int j = 0; j < P->nblocks; j++) {
    v->block[j] = P->block[j];
    v->weight[j] = P->weight[j];
  }
}

void ancf_lvec_direction(ancf_lvec *v, const ancf_point_ref *P,
                         const double d[3]) {
  if (!P || P->nframe != 3) {
    ancf_lvec_constant(v, d);
    return;
  }
  memset(v, 0, sizeof *v);
  v->nblocks = 3;
  for (int k = 0; k < 3; k++) {
    const double *e = P->frame0 + 3 * k; /* column k of R0 */
    v->block[k] = P->frame + 3 * k;
    v->weight[k] = e[0] * d[0] + e[1] * d[1] + e[2] * d[2];
  }
}

void ancf_lvec_carried(ancf_lvec *v, const ancf_point_ref *P, int k) {
  memset(v, 0, sizeof *v);
  v->nblocks = 1;
  v->block[0] = P->frame + 3 * k;
  v->weight[0] = 1.0;
}

int ancf_lvec_difference(ancf_lvec *v, const ancf_lvec *a,
                         const ancf_lvec *b) {
  if (a->nblocks + b->nblocks > ANCF_LVEC_MAX_BLOCKS)
    return ANCF_ERR_INPUT;
  ancf_lvec d = *a;
  for (int j = 0; j < b->nblocks; j++) {
    d.block[d.nblocks] = b->block[j];
    d.weight[d.nblocks++] = -b->weight[j];
  }
  for (int k = 0; k < 3; k++)
    d.v0[k] = a->v0[k] - b->v0[k];
  *v = d;
  return ANCF_OK;
}

int ancf_unit_axis(const double n[3], double u[3], ancf_error *err) {
  double s = 0.0;
  for (int k = 0; k < 3; k++) {
    if (!isfinite(n[k]))
      return ancf_fail(err, ANCF_ERR_INPUT, "the axis must be finite");
    s = fmax(s, fabs(n[k]));
  }
  if (!(s > 0.0))
    return ancf_fail(err, ANCF_ERR_INPUT, "the axis must not be zero");
  /* by the largest component first: |n|^2 of [0, 1e300, 0] overflows, that
   * of [0, 1e-300, 0] underflows */
  double len = 0.0;
  for (int k = 0; k < 3; k++) {
    u[k] = n[k] / s;
    len += u[k] * u[k];
  }
  len = sqrt(len);
  for (int k = 0; k < 3; k++)
    u[k] /= len;
  return ANCF_OK;
}

void ancf_perpendiculars(const double n[3], double t1[3], double t2[3]) {
  double u[3];
  ancf_error why;
  if (ancf_unit_axis(n, u, &why) != ANCF_OK)
    u[0] = 0.0, u[1] = 0.0, u[2] = 1.0; /* the builds refuse such an axis */
  /* start from the world axis least aligned with n */
  int m = fabs(u[0]) <= fabs(u[1]) && fabs(u[0]) <= fabs(u[2]) ? 0
          : fabs(u[1]) <= fabs(u[2])                          ? 1
                                                               : 2;
  double e[3] = {0, 0, 0};
  e[m] = 1.0;
  double ue = u[m], s = 0.0;
  for (int k = 0; k < 3; k++) {
    t1[k] = e[k] - ue * u[k];
    s += t1[k] * t1[k];
  }
  s = sqrt(s);
  for (int k = 0; k < 3; k++)
    t1[k] /= s;
  t2[0] = u[1] * t1[2] - u[2] * t1[1];
  t2[1] = u[2] * t1[0] - u[0] * t1[2];
  t2[2] = u[0] * t1[1] - u[1] * t1[0];
}

void ancf_lvec_value(const ancf_lvec *v, const double *q, double x[3]) {
  for (int k = 0; k < 3; k++)
    x[k] = v->v0[k];
  for (int j = 0; j < v->nblocks; j++)
    for (int k = 0; k < 3; k++)
      x[k] += v->weight[j] * q[v->block[j] + k];
}

int ancf_lvec_dot_nnz(const ancf_lvec *a, const ancf_lvec *b) {
  return 3 * (a->nblocks + b->nblocks);
}

void ancf_lvec_dot_pattern(const ancf_lvec *a, const ancf_lvec *b,
                           int *coords) {
  int e = 0;
  for (int j = 0; j < a->nblocks; j++)
    for (int k = 0; k < 3; k++)
      coords[e++] = a->block[j] + k;
  for (int j = 0; j < b->nblocks; j++)
    for (int k = 0; k < 3; k++)
      coords[e++] = b->block[j] + k;
}

void ancf_lvec_dot_gradient(const ancf_lvec *a, const ancf_lvec *b,
                            const double *q, double *values) {
  double A[3], B[3];
  int e = 0;
  ancf_lvec_value(a, q, A);
  ancf_lvec_value(b, q, B);
  for (int j = 0; j < a->nblocks; j++)
    for (int k = 0; k < 3; k++)
      values[e++] = a->weight[j] * B[k];
  for (int j = 0; j < b->nblocks; j++)
    for (int k = 0; k < 3; k++)
      values[e++] = b->weight[j] * A[k];
}

int ancf_lvec_dot_hessian_nnz(const ancf_lvec *a, const ancf_lvec *b) {
  return 6 * a->nblocks * b->nblocks;
}

void ancf_lvec_dot_hessian_pattern(const ancf_lvec *a, const ancf_lvec *b,
                                   int *ci, int *cj) {
  int e = 0;
  for (int i = 0; i < a->nblocks; i++)
    for (int j = 0; j < b->nblocks; j++)
      for (int k = 0; k < 3; k++) {
        ci[e] = a->block[i] + k, cj[e++] = b->block[j] + k;
        ci[e] = b->block[j] + k, cj[e++] = a->block[i] + k;
      }
}

void ancf_lvec_dot_hessian(const ancf_lvec *a, const ancf_lvec *b,
                           double *values) {
  int e = 0;
  for (int i = 0; i < a->nblocks; i++)
    for (int j = 0; j < b->nblocks; j++)
      for (int k = 0; k < 6; k++)
        values[e++] = a->weight[i] * b->weight[j];
}

int ancf_dot_rows_create(ancf_constraint *c, ancf_dot_rows *rows,
                         ancf_error *err) {
  ancf_dot_rows *D = malloc(sizeof *D);
  if (!D) {
    ancf_dot_rows_release(rows);
    return ancf_fail(err, ANCF_ERR_MEMORY, "out of memory");
  }
  *D = *rows;
  memset(rows, 0, sizeof *rows);
  c->nrows = D->nrows;
  c->data = D;
  return ANCF_OK;
}

int ancf_dot_rows_finish(ancf_constraint *c, ancf_dot_rows *rows, int rc,
                         ancf_error *err) {
  if (rc == ANCF_OK)
    return ancf_dot_rows_create(c, rows, err);
  ancf_dot_rows_release(rows);
  return rc == ANCF_ERR_MEMORY
             ? ancf_fail(err, rc, "out of memory")
             : ancf_fail(err, rc,
                         "the joint's points have more than %d coordinate "
                         "blocks together",
                         ANCF_LVEC_MAX_BLOCKS);
}

void ancf_dot_rows_release(ancf_dot_rows *rows) {
  free(rows->u);
  free(rows->v);
  free(rows->c);
  memset(rows, 0, sizeof *rows);
}

void ancf_dot_rows_free(void *data) {
  if (data)
    ancf_dot_rows_release(data);
  free(data);
}

void ancf_point_on_body(const ancf_point_ref *body, const double x0[3],
                        ancf_point_ref *out) {
  /* the body's reference origin: r0 = p0 - R0 X, X = the point's weights */
  double r0[3], X[3];
  for (int k = 0; k < 3; k++) {
    r0[k] = body->p0[k];
    for (int j = 1; j < 4; j++)
      r0[k] -= body->weight[j] * body->frame0[3 * (j - 1) + k];
  }
  for (int j = 0; j < 3; j++) {
    const double *e = body->frame0 + 3 * j;
    X[j] = e[0] * (x0[0] - r0[0]) + e[1] * (x0[1] - r0[1]) +
           e[2] * (x0[2] - r0[2]);
  }
  *out = *body;
  out->node = -1;
  for (int j = 1; j < 4; j++)
    out->weight[j] = X[j - 1];
  for (int k = 0; k < 3; k++)
    out->p0[k] = x0[k];
}

void ancf_dot_residual(const ancf_constraint *c, const double *q, double t,
                       double *phi) {
  (void)t;
  const ancf_dot_rows *D = c->data;
  for (int r = 0; r < D->nrows; r++) {
    double U[3], V[3];
    ancf_lvec_value(&D->u[r], q, U);
    ancf_lvec_value(&D->v[r], q, V);
    phi[r] = U[0] * V[0] + U[1] * V[1] + U[2] * V[2] - D->c[r];
  }
}

int ancf_dot_jacobian_nnz(const ancf_constraint *c) {
  const ancf_dot_rows *D = c->data;
  int n = 0;
  for (int r = 0; r < D->nrows; r++)
    n += ancf_lvec_dot_nnz(&D->u[r], &D->v[r]);
  return n;
}

void ancf_dot_jacobian_pattern(const ancf_constraint *c, int *rows,
                               int *coords) {
  const ancf_dot_rows *D = c->data;
  int e = 0;
  for (int r = 0; r < D->nrows; r++) {
    int k = ancf_lvec_dot_nnz(&D->u[r], &D->v[r]);
    ancf_lvec_dot_pattern(&D->u[r], &D->v[r], coords + e);
    for (int i = 0; i < k; i++)
      rows[e++] = r;
  }
}

void ancf_dot_jacobian(const ancf_constraint *c, const double *q, double t,
                       double *values) {
  (void)t;
  const ancf_dot_rows *D = c->data;
  int e = 0;
  for (int r = 0; r < D->nrows; r++) {
    ancf_lvec_dot_gradient(&D->u[r], &D->v[r], q, values + e);
    e += ancf_lvec_dot_nnz(&D->u[r], &D->v[r]);
  }
}

void ancf_dot_time_derivatives(const ancf_constraint *c, const double *q,
                               double t, double *phi_t, double *phi_tt) {
  (void)q;
  (void)t;
  for (int r = 0; r < c->nrows; r++)
    phi_t[r] = phi_tt[r] = 0.0;
}

int ancf_dot_hessian_nnz(const ancf_constraint *c) {
  const ancf_dot_rows *D = c->data;
  int n = 0;
  for (int r = 0; r < D->nrows; r++)
    n += ancf_lvec_dot_hessian_nnz(&D->u[r], &D->v[r]);
  return n;
}

void ancf_dot_hessian_pattern(const ancf_constraint *c, int *rows, int *ci,
                              int *cj) {
  const ancf_dot_rows *D = c->data;
  int e = 0;
  for (int r = 0; r < D->nrows; r++) {
    int k = ancf_lvec_dot_hessian_nnz(&D->u[r], &D->v[r]);
    ancf_lvec_dot_hessian_pattern(&D->u[r], &D->v[r], ci + e, cj + e);
    for (int i = 0; i < k; i++)
      rows[e++] = r;
  }
}

void ancf_dot_hessian(const ancf_constraint *c, const double *q, double t,
                      double *values) {
  (void)q;
  (void)t;
  const ancf_dot_rows *D = c->data;
  int e = 0;
  for (int r = 0; r < D->nrows; r++) {
    ancf_lvec_dot_hessian(&D->u[r], &D->v[r], values + e);
    e += ancf_lvec_dot_hessian_nnz(&D->u[r], &D->v[r]);
  }
}

int ancf_dot_add(ancf_dot_rows *R, const ancf_lvec *u, const ancf_lvec *v,
                 double c) {
  if (R->nrows == R->cap) {
    int cap = R->cap ? 2 * R->cap : 8;
    ancf_lvec *nu = realloc(R->u, (size_t)cap * sizeof *nu);
    if (nu)
      R->u = nu;
    ancf_lvec *nv = realloc(R->v, (size_t)cap * sizeof *nv);
    if (nv)
      R->v = nv;
    double *nc = realloc(R->c, (size_t)cap * sizeof *nc);
    if (nc)
      R->c = nc;
    if (!nu || !nv || !nc)
      return ANCF_ERR_MEMORY;
    R->cap = cap;
  }
  R->u[R->nrows] = *u;
  R->v[R->nrows] = *v;
  R->c[R->nrows++] = c;
  return ANCF_OK;
}

int ancf_dot_add_coincidence(ancf_dot_rows *R, const ancf_point_ref *a,
                             const ancf_point_ref *b) {
  ancf_lvec pa, pb, d;
  ancf_lvec_point(&pa, a);
  if (b)
    ancf_lvec_point(&pb, b);
  else
    ancf_lvec_constant(&pb, a->p0);
  ANCF_CALL(ancf_lvec_difference(&d, &pa, &pb));
  for (int k = 0; k < 3; k++) {
    double e[3] = {0, 0, 0};
    ancf_lvec axis;
    e[k] = 1.0;
    ancf_lvec_constant(&axis, e);
    ANCF_CALL(ancf_dot_add(R, &d, &axis, 0.0));
  }
  return ANCF_OK;
}

int ancf_dot_add_frame_lock(ancf_dot_rows *R, const ancf_point_ref *at,
                            const ancf_point_ref *to) {
  for (int k = 0; k < 3; k++) {
    double e1[3] = {0, 0, 0}, e2[3] = {0, 0, 0};
    e1[k] = 1.0;
    e2[(k + 1) % 3] = 1.0;
    ancf_lvec u, v;
    ancf_lvec_direction(&u, at, e1);
    ancf_lvec_direction(&v, to, e2);
    ANCF_CALL(ancf_dot_add(R, &u, &v, 0.0));
  }
  return ANCF_OK;
}

double ancf_point_gap(const ancf_point_ref *a, const ancf_point_ref *b) {
  if (!b)
    return 0.0;
  double s = 0.0;
  for (int k = 0; k < 3; k++)
    s += (a->p0[k] - b->p0[k]) * (a->p0[k] - b->p0[k]);
  return sqrt(s);
}
