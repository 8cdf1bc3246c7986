/* constraint_set.c - the scene's joints as one system over the free
 * coordinates (see constraint_set.h). */
#include "engine/core/constraint_set.h"

#include <stdlib.h>
#include <string.h>

#include "engine/linalg/sparse.h"

void ancf_constraint_set_free(ancf_constraint_set *cs) {
  if (!cs)
    return;
  free(cs->phi_row);
  free(cs->phi_col);
  free(cs->phi_val);
  free(cs->h_row);
  free(cs->h_i);
  free(cs->h_j);
  free(cs->h_val);
  free(cs->phi_src);
  free(cs->h_src);
  free(cs->all_val);
  free(cs->hall_val);
  free(cs->q);
  free(cs);
}

/* Every kind's Jacobian entries, in the order of the kinds, scattered: the
 * kept ones (free coordinate) get their row, column and source index. */
static void set_jacobian_pattern(ancf_constraint_set *cs, int *rows,
                                 int *coords) {
  const ancf_scene *s = cs->scene;
  int row0 = 0, e0 = 0;
  cs->nphi = 0;
  for (int c = 0; c < s->nconstraints; c++) {
    const ancf_constraint *con = &s->constraints[c];
    int k = con->type->jacobian_nnz(con);
    con->type->jacobian_pattern(con, rows, coords);
    for (int e = 0; e < k; e++) {
      int dof = s->dof_of_coord[coords[e]];
      if (dof < 0)
        continue;
      cs->phi_row[cs->nphi] = row0 + rows[e];
      cs->phi_col[cs->nphi] = dof;
      cs->phi_src[cs->nphi++] = e0 + e;
    }
    row0 += con->nrows;
    e0 += k;
  }
}

/* The same for the Hessian entries of the nonlinear kinds. */
static void set_hessian_pattern(ancf_constraint_set *cs, int *rows, int *ci,
                                int *cj) {
  const ancf_scene *s = cs->scene;
  int row0 = 0, e0 = 0;
  cs->nhess = 0;
  for (int c = 0; c < s->nconstraints; c++) {
    const ancf_constraint *con = &s->constraints[c];
    if (!con->type->linear) {
      int k = con->type->hessian_nnz(con);
      con->type->hessian_pattern(con, rows, ci, cj);
      for (int e = 0; e < k; e++) {
        int di = s->dof_of_coord[ci[e]], dj = s->dof_of_coord[cj[e]];
        if (di < 0 || dj < 0)
          continue;
        cs->h_row[cs->nhess] = row0 + rows[e];
        cs->h_i[cs->nhess] = di;
        cs->h_j[cs->nhess] = dj;
        cs->h_src[cs->nhess++] = e0 + e;
      }
      e0 += k;
    }
    row0 += con->nrows;
  }
}

int ancf_constraint_set_create(const ancf_scene *s, ancf_constraint_set **out,
                               ancf_error *err) {
  *out = NULL;
  ancf_constraint_set *cs = calloc(1, sizeof *cs);
  if (!cs)
    return ancf_fail(err, ANCF_ERR_MEMORY, "out of memory");
  cs->scene = s;
  cs->n = s->ndof;
  cs->m = s->nmultipliers;
  cs->linear = 1;
  int maxk = 0;
  for (int c = 0; c < s->nconstraints; c++) {
    const ancf_constraint *con = &s->constraints[c];
    int k = con->type->jacobian_nnz(con);
    cs->nall += k;
    maxk = k > maxk ? k : maxk;
    if (!con->type->linear) {
      int h = con->type->hessian_nnz(con);
      cs->linear = 0;
      cs->nhall += h;
      maxk = h > maxk ? h : maxk;
    }
  }
  size_t na = (size_t)cs->nall + 1, nh = (size_t)cs->nhall + 1;
  cs->phi_row = malloc(na * sizeof(int64_t));
  cs->phi_col = malloc(na * sizeof(int64_t));
  cs->phi_val = malloc(na * sizeof(double));
  cs->phi_src = malloc(na * sizeof(int));
  cs->all_val = malloc(na * sizeof(double));
  cs->h_row = malloc(nh * sizeof(int64_t));
  cs->h_i = malloc(nh * sizeof(int64_t));
  cs->h_j = malloc(nh * sizeof(int64_t));
  cs->h_val = malloc(nh * sizeof(double));
  cs->h_src = malloc(nh * sizeof(int));
  cs->hall_val = malloc(nh * sizeof(double));
  cs->q = malloc(((size_t)s->ncoord + 1) * sizeof(double));
  int *rows = malloc(((size_t)maxk + 1) * sizeof(int));
  int *ci = malloc(((size_t)maxk + 1) * sizeof(int));
  int *cj = malloc(((size_t)maxk + 1) * sizeof(int));
  int ok = cs->phi_row && cs->phi_col && cs->phi_val && cs->phi_src &&
           cs->all_val && cs->h_row && cs->h_i && cs->h_j && cs->h_val &&
           cs->h_src && cs->hall_val && cs->q && rows && ci && cj;
  if (ok) {
    set_jacobian_pattern(cs, rows, ci);
    set_hessian_pattern(cs, rows, ci, cj);
  }
  free(rows);
  free(ci);
  free(cj);
  if (!ok) {
    ancf_constraint_set_free(cs);
    return ancf_fail(err, ANCF_ERR_MEMORY, "out of memory");
  }
  /* a linear set: Phi_u is constant, evaluated here once */
  int linear = cs->linear;
  cs->linear = 0;
  double *u = malloc(((size_t)s->ndof + 1) * sizeof *u);
  if (!u) {
    ancf_constraint_set_free(cs);
    return ancf_fail(err, ANCF_ERR_MEMORY, "out of memory");
  }
  ancf_scene_restrict(s, s->q_ref, u);
  ancf_constraint_set_update(cs, u, 0.0);
  free(u);
  cs->linear = linear;
  *out = cs;
  return ANCF_OK;
}

void ancf_constraint_set_update(ancf_constraint_set *cs, const double *u,
                                double t) {
  if (cs->linear)
    return;
  const ancf_scene *s = cs->scene;
  ancf_scene_expand(s, u, cs->q);
  int e0 = 0, h0 = 0;
  for (int c = 0; c < s->nconstraints; c++) {
    const ancf_constraint *con = &s->constraints[c];
    con->type->jacobian(con, cs->q, t, cs->all_val + e0);
    e0 += con->type->jacobian_nnz(con);
    if (!con->type->linear) {
      con->type->hessian(con, cs->q, t, cs->hall_val + h0);
      h0 += con->type->hessian_nnz(con);
    }
  }
  for (int e = 0; e < cs->nphi; e++)
    cs->phi_val[e] = cs->all_val[cs->phi_src[e]];
  for (int e = 0; e < cs->nhess; e++)
    cs->h_val[e] = cs->hall_val[cs->h_src[e]];
}

void ancf_constraint_set_residual(ancf_constraint_set *cs, const double *u,
                                  double t, double *phi, double *phi_t,
                                  double *phi_tt) {
  const ancf_scene *s = cs->scene;
  ancf_scene_expand(s, u, cs->q);
  int row0 = 0;
  for (int c = 0; c < s->nconstraints; c++) {
    const ancf_constraint *con = &s->constraints[c];
    if (phi)
      con->type->residual(con, cs->q, t, phi + row0);
    if (phi_t)
      con->type->time_derivatives(con, cs->q, t, phi_t + row0, phi_tt + row0);
    row0 += con->nrows;
  }
}

void ancf_constraint_set_add_transpose(const ancf_constraint_set *cs,
                                       const double *lambda, double s,
                                       double *y) {
  for (int k = 0; k < cs->nphi; k++)
    y[cs->phi_col[k]] += s * cs->phi_val[k] * lambda[cs->phi_row[k]];
}

void ancf_constraint_set_times(const ancf_constraint_set *cs, const double *x,
                               double *y) {
  memset(y, 0, (size_t)cs->m * sizeof *y);
  for (int k = 0; k < cs->nphi; k++)
    y[cs->phi_row[k]] += cs->phi_val[k] * x[cs->phi_col[k]];
}

void ancf_constraint_set_add_quadratic(const ancf_constraint_set *cs,
                                       const double *w, double *y) {
  for (int e = 0; e < cs->nhess; e++)
    y[cs->h_row[e]] += cs->h_val[e] * w[cs->h_i[e]] * w[cs->h_j[e]];
}

/* The rank probe: [I Phi_u^T; Phi_u D] on one pattern, with the rows out
 * of the tested set decoupled (their Phi_u entries 0, D_rr = 1) and D_rr = 0
 * for the rows in it. Singular exactly when the tested rows of Phi_u are
 * linearly dependent (the Schur complement -Phi_u Phi_u^T of those rows). */
struct ancf_rank_probe {
  const ancf_constraint_set *cs;
  ancf_csc A;
  int64_t *pos;
  double *v;
};

void ancf_rank_probe_free(ancf_rank_probe *p) {
  if (!p)
    return;
  ancf_csc_free(&p->A);
  free(p->pos);
  free(p->v);
  free(p);
}

int ancf_rank_probe_create(const ancf_constraint_set *cs,
                           ancf_rank_probe **out, ancf_error *err) {
  *out = NULL;
  int64_t n = cs->n, np = n + 2 * (int64_t)cs->nphi + cs->m;
  ancf_rank_probe *p = calloc(1, sizeof *p);
  int64_t *rows = malloc((size_t)(np + 1) * sizeof *rows);
  int64_t *cols = malloc((size_t)(np + 1) * sizeof *cols);
  if (p)
    p->pos = malloc((size_t)(np + 1) * sizeof *p->pos);
  int rc = p && rows && cols && p->pos
               ? ANCF_OK
               : ancf_fail(err, ANCF_ERR_MEMORY, "out of memory");
  if (rc == ANCF_OK) {
    p->cs = cs;
    int64_t k = 0;
    for (int64_t i = 0; i < n; i++, k++)
      rows[k] = cols[k] = i;
    for (int e = 0; e < cs->nphi; e++) {
      rows[k] = n + cs->phi_row[e], cols[k++] = cs->phi_col[e];
      rows[k] = cs->phi_col[e], cols[k++] = n + cs->phi_row[e];
    }
    for (int64_t r = 0; r < cs->m; r++, k++)
      rows[k] = cols[k] = n + r;
    rc = ancf_csc_build(n + cs->m, np, rows, cols, &p->A, p->pos, err);
  }
  if (rc == ANCF_OK && !(p->v = malloc((size_t)(p->A.nnz + 1) * sizeof *p->v)))
    rc = ancf_fail(err, ANCF_ERR_MEMORY, "out of memory");
  free(rows);
  free(cols);
  if (rc != ANCF_OK)
    ancf_rank_probe_free(p);
  else
    *out = p;
  return rc;
}

int ancf_rank_probe_dependent(ancf_rank_probe *p, const unsigned char *use,
                              int *dependent, ancf_error *err) {
  const ancf_constraint_set *cs = p->cs;
  int64_t n = cs->n;
  *dependent = 0;
  memset(p->v, 0, (size_t)p->A.nnz * sizeof *p->v);
  for (int64_t i = 0; i < n; i++)
    p->v[p->pos[i]] += 1.0;
  for (int e = 0; e < cs->nphi; e++)
    if (!use || use[cs->phi_row[e]]) {
      p->v[p->pos[n + 2 * e]] += cs->phi_val[e];
      p->v[p->pos[n + 2 * e + 1]] += cs->phi_val[e];
    }
  for (int r = 0; r < cs->m; r++)
    if (use && !use[r])
      p->v[p->pos[n + 2 * (int64_t)cs->nphi + r]] += 1.0;
  /* a fresh factorization each time: its own pivots, singular only on a
   * pivotless column (no refactor with the pivots of another row set) */
  ancf_lu *lu = NULL;
  int rc = ancf_lu_create(&p->A, ANCF_LINEAR_KLU, NULL, &lu, err);
  if (rc == ANCF_OK) {
    ancf_error why;
    if (ancf_lu_factor(lu, p->v, &why) != ANCF_OK) {
      if (ancf_lu_singular_column(lu) < 0) /* not singular: out of memory */
        rc = ancf_fail(err, why.code, "%s", why.message);
      else
        *dependent = 1;
    }
  }
  ancf_lu_free(lu);
  return rc;
}

/* Rows [0, k) in the tested set. */
static int prefix_dependent(ancf_rank_probe *p, unsigned char *use, long k,
                            int *dependent, ancf_error *err) {
  for (long r = 0; r < p->cs->m; r++)
    use[r] = r < k;
  return ancf_rank_probe_dependent(p, use, dependent, err);
}

int ancf_constraint_set_redundant_row(const ancf_constraint_set *cs,
                                      long *row, ancf_error *err) {
  *row = -1;
  if (cs->m == 0)
    return ANCF_OK;
  ancf_rank_probe *p;
  ANCF_CALL(ancf_rank_probe_create(cs, &p, err));
  int dep = 0;
  int rc = ancf_rank_probe_dependent(p, NULL, &dep, err);
  unsigned char *use = rc == ANCF_OK && dep ? malloc((size_t)cs->m) : NULL;
  if (rc == ANCF_OK && dep && !use)
    rc = ancf_fail(err, ANCF_ERR_MEMORY, "out of memory");
  /* the shortest dependent prefix of rows [0, hi): a redundant scene only,
   * log2(m) more factorizations; rows [0, lo) are independent */
  long lo = 0, hi = cs->m;
  while (use && rc == ANCF_OK && hi - lo > 1) {
    long mid = lo + (hi - lo) / 2;
    rc = prefix_dependent(p, use, mid, &dep, err);
    if (dep)
      hi = mid;
    else
      lo = mid;
  }
  if (use && rc == ANCF_OK)
    *row = hi - 1;
  free(use);
  ancf_rank_probe_free(p);
  return rc;
}
