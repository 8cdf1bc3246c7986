/* dynamics.c - the constrained equations of motion shared by the dynamic
 * solvers (see dynamics.h). */
#include "engine/solvers/dynamics.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

int ancf_dynamic_times_read(ancf_options *o, ancf_dynamic_times *t,
                            ancf_error *err) {
  ANCF_CALL(ancf_options_get_double(o, "t_end", 1.0, 1e-12, 1e12, &t->t_end,
                                    err));
  ANCF_CALL(ancf_options_get_double(o, "output_interval", t->t_end / 100.0,
                                    1e-12, t->t_end, &t->output_interval,
                                    err));
  double n = t->t_end / t->output_interval;
  /* a limit, with a clear error, instead of a probes.csv that fills the
   * disk: 1e8 rows of a single probe are ~10 GB */
  if (n > 1e8 + 0.5)
    return ancf_fail(err, ANCF_ERR_INPUT,
                     "%s: solver.t_end / output_interval = %.3g output rows, "
                     "more than the limit of 1e8: use a larger "
                     "output_interval",
                     o->where, n);
  if (fabs(n - floor(n + 0.5)) > 1e-9 * n)
    return ancf_fail(err, ANCF_ERR_INPUT,
                     "%s: solver.t_end = %g is not a whole number of "
                     "output_interval = %g",
                     o->where, t->t_end, t->output_interval);
  return ANCF_OK;
}

void ancf_dynamics_free(ancf_dynamics *d) {
  if (!d)
    return;
  ancf_assembly_free(d->a);
  free(d->mass);
  free(d->damping);
  free(d->force_damping);
  free(d->ms_colptr);
  free(d->ms_rowind);
  free(d->ms_val);
  free(d->xs);
  free(d->ys);
  ancf_constraint_set_free(d->cs);
  free(d->q);
  free(d->work);
  free(d->phi_t);
  free(d->phi_tt);
  free(d->phi);
  free(d);
}

/* Builds Ms if every element mass is Ms_k (x) I3 exactly (entries of
 * different components zero, equal ones per slot pair); else leaves ns = 0.
 * Element coordinates come in slots of 3 consecutive global coordinates
 * (element.h: node blocks r, r_x, r_y). */
static int build_slot_mass(ancf_dynamics *d, ancf_error *err) {
  const ancf_scene *m = d->model;
  double *Mk = d->a->K; /* scratch of the largest element */
  if (m->ncoord % 3 != 0)
    return ANCF_OK;
  for (int k = 0; k < m->nnodes; k++)
    if (m->node_ncoord[k] % 3 != 0 || m->node_offset[k] % 3 != 0)
      return ANCF_OK;
  int64_t npairs = 0;
  for (int k = 0; k < m->nelements; k++) {
    const ancf_element_type *T = m->element_type[k];
    int nd = T->ndof;
    if (nd % 3 != 0)
      return ANCF_OK;
    T->mass(ancf_scene_element_data(m, k), Mk);
    for (int j = 0; j < nd; j++)
      for (int i = 0; i < nd; i++) {
        double want = i % 3 == j % 3 ? Mk[(i - i % 3) + (size_t)nd * (j - j % 3)]
                                     : 0.0;
        if (Mk[i + (size_t)nd * j] != want)
          return ANCF_OK;
      }
    npairs += (int64_t)(nd / 3) * (nd / 3);
  }
  int64_t ns = m->ncoord / 3;
  int64_t *rows = malloc((size_t)(npairs + 1) * sizeof *rows);
  int64_t *cols = malloc((size_t)(npairs + 1) * sizeof *cols);
  int64_t *pos = malloc((size_t)(npairs + 1) * sizeof *pos);
  int *slot = malloc(((size_t)m->ncoord / 3 + 1) * sizeof *slot);
  d->xs = calloc((size_t)m->ncoord + 1, sizeof *d->xs);
  d->ys = calloc((size_t)m->ncoord + 1, sizeof *d->ys);
  if (!rows || !cols || !pos || !slot || !d->xs || !d->ys) {
    free(rows);
    free(cols);
    free(pos);
    free(slot);
    return ancf_fail(err, ANCF_ERR_MEMORY, "out of memory");
  }
  int64_t p = 0;
  for (int k = 0; k < m->nelements; k++) {
    int a = 0; /* the element's slots, in its local order */
    for (int n = m->element_node_start[k]; n < m->element_node_start[k + 1];
         n++) {
      int node = m->element_nodes[n];
      for (int c = 0; c < m->node_ncoord[node]; c += 3)
        slot[a++] = (m->node_offset[node] + c) / 3;
    }
    for (int j = 0; j < a; j++)
      for (int i = 0; i < a; i++, p++) {
        rows[p] = slot[i];
        cols[p] = slot[j];
      }
  }
  ancf_csc S;
  int rc = ancf_csc_build(ns, npairs, rows, cols, &S, pos, err);
  free(rows);
  free(cols);
  if (rc == ANCF_OK) {
    d->ms_val = calloc((size_t)S.nnz + 1, sizeof *d->ms_val);
    if (!d->ms_val) {
      ancf_csc_free(&S);
      rc = ancf_fail(err, ANCF_ERR_MEMORY, "out of memory");
    }
  }
  if (rc == ANCF_OK) {
    p = 0;
    for (int k = 0; k < m->nelements; k++) {
      int nd = m->element_type[k]->ndof, a = nd / 3;
      m->element_type[k]->mass(ancf_scene_element_data(m, k), Mk);
      for (int j = 0; j < a; j++)
        for (int i = 0; i < a; i++, p++)
          d->ms_val[pos[p]] += Mk[3 * i + (size_t)nd * 3 * j];
    }
    d->ns = ns;
    d->ms_colptr = S.colptr;
    d->ms_rowind = S.rowind;
  }
  free(pos);
  free(slot);
  return rc;
}

void ancf_dynamics_mass_times(const ancf_dynamics *d, const double *x,
                              double *y) {
  if (!d->ns) {
    ancf_dynamics_pattern_times(d, d->mass, x, y);
    return;
  }
  const ancf_scene *m = d->model;
  double *xs = d->xs, *ys = d->ys;
  /* R^T x: free coordinates from x, fixed ones 0 (as on the pattern) */
  for (int i = 0; i < d->n; i++)
    xs[m->coord_of_dof[i]] = x[i];
  memset(ys, 0, (size_t)m->ncoord * sizeof *ys);
  for (int64_t J = 0; J < d->ns; J++) {
    const double x0 = xs[3 * J], x1 = xs[3 * J + 1], x2 = xs[3 * J + 2];
    for (int64_t q = d->ms_colptr[J]; q < d->ms_colptr[J + 1]; q++) {
      double *yi = ys + 3 * d->ms_rowind[q];
      const double v = d->ms_val[q];
      yi[0] += v * x0;
      yi[1] += v * x1;
      yi[2] += v * x2;
    }
  }
  for (int i = 0; i < d->n; i++)
    y[i] = ys[m->coord_of_dof[i]];
}

/* C = alpha M + beta K_ref, K_ref the tangent stiffness at the reference. */
static int build_damping(ancf_dynamics *d, ancf_error *err) {
  const ancf_scene *m = d->model;
  int64_t nnz = d->a->nnz;
  d->damping = malloc((size_t)nnz * sizeof(double));
  double *u = malloc(((size_t)d->n + 1) * sizeof(double));
  if (!d->damping || !u) {
    free(u);
    return ancf_fail(err, ANCF_ERR_MEMORY, "out of memory");
  }
  ancf_scene_restrict(m, m->q_ref, u);
  int rc = ancf_assembly_static_jacobian(d->a, u, 0.0, d->damping, NULL, err);
  free(u);
  ANCF_CALL(rc);
  for (int64_t k = 0; k < nnz; k++)
    d->damping[k] =
        m->damping_alpha * d->mass[k] + m->damping_beta * d->damping[k];
  return ANCF_OK;
}

int ancf_dynamics_create(const ancf_scene *m, const ancf_numerics *num,
                         ancf_dynamics **out, ancf_error *err) {
  *out = NULL;
  ancf_dynamics *d = calloc(1, sizeof *d);
  if (!d)
    return ancf_fail(err, ANCF_ERR_MEMORY, "out of memory");
  d->model = m;
  d->n = m->ndof;
  d->m = m->nmultipliers;
  d->linear_solver = num->linear_solver;
  d->length_scale = m->length_scale;
  int rc = ancf_assembly_create(m, num->jacobian_finite_difference, &d->a, err);
  if (rc == ANCF_OK)
    rc = ancf_assembly_set_threads(d->a, num->threads, err);
  if (rc == ANCF_OK)
    rc = ancf_constraint_set_create(m, &d->cs, err);
  if (rc != ANCF_OK) {
    ancf_dynamics_free(d);
    return rc;
  }
  d->mass = malloc((size_t)d->a->nnz * sizeof(double));
  d->q = malloc((size_t)m->ncoord * sizeof(double));
  d->work = malloc((size_t)(d->n + d->m + 1) * sizeof(double));
  d->phi_t = calloc((size_t)d->m + 1, sizeof(double));
  d->phi_tt = calloc((size_t)d->m + 1, sizeof(double));
  d->phi = calloc((size_t)d->m + 1, sizeof(double));
  if (!d->mass || !d->q || !d->work || !d->phi_t || !d->phi_tt || !d->phi) {
    ancf_dynamics_free(d);
    return ancf_fail(err, ANCF_ERR_MEMORY, "out of memory");
  }
  ancf_assembly_mass(d->a, d->mass);
  rc = build_slot_mass(d, err);
  if (rc == ANCF_OK && (m->damping_alpha > 0.0 || m->damping_beta > 0.0))
    rc = build_damping(d, err);
  if (rc == ANCF_OK && ancf_assembly_velocity_dependent(d->a) &&
      !(d->force_damping = calloc((size_t)d->a->nnz + 1, sizeof(double))))
    rc = ancf_fail(err, ANCF_ERR_MEMORY, "out of memory");
  if (rc != ANCF_OK) {
    ancf_dynamics_free(d);
    return rc;
  }
  *out = d;
  return ANCF_OK;
}

void ancf_dynamics_pattern_times(const ancf_dynamics *d, const double *values,
                                 const double *x, double *y) {
  const ancf_assembly *a = d->a;
  memset(y, 0, (size_t)d->n * sizeof *y);
  for (int64_t c = 0; c < a->n; c++)
    for (int64_t p = a->colptr[c]; p < a->colptr[c + 1]; p++)
      y[a->rowind[p]] += values[p] * x[c];
}

int ancf_dynamics_saddle(const ancf_dynamics *d, ancf_saddle **out,
                         ancf_error *err) {
  /* the iteration matrix M/(beta h^2) + C gamma/(beta h) + K - dQ/dq,
   * bordered by the joints' Phi_u */
  return ancf_saddle_create(d->a, d->cs, d->linear_solver,
                            ancf_scene_unsymmetric_reason(d->model, 1), 1,
                            out, err);
}

static double max_abs(const double *x, int n) {
  double v = 0.0;
  for (int i = 0; i < n; i++)
    v = fmax(v, fabs(x[i]));
  return v;
}

/* Positions onto Phi(u, t0) = 0 by Newton with the M-orthogonal steps
 * [M Phi_u^T; Phi_u 0][du; mu] = [0; -Phi] (one step is exact for linear
 * joints, a second guards round-off; nonlinear ones iterate to |Phi| <=
 * 1e-12 L), leaving s factored at the projected u. phi[m] scratch. */
static int initial_factor(ancf_dynamics *d, ancf_saddle *s, ancf_error *err) {
  int rc = ancf_saddle_factor(s, d->mass, 1.0, 0.0, NULL, err);
  if (rc == ANCF_ERR_SOLVE)
    return ancf_fail(err, ANCF_ERR_SOLVE,
                     "consistent initial values: [M Phi_u^T; Phi_u 0] is "
                     "singular: a joint is redundant (two joints on the same "
                     "coordinates) or a body has no mass (rho)");
  return rc;
}

/* The given initial velocities must meet the joints' velocity constraints
 * Phi_u w + Phi_t = 0 (pw = Phi_u w): each row to 1e-8 of the size of its
 * terms (round-off of a consistent rigid field is ~1e-16 of it), else the
 * run is refused at its first violated row, naming the joint. */
static int initial_velocities_check(const ancf_dynamics *d, const double *w,
                                    const double *pw, const double *phi_t,
                                    ancf_error *err) {
  const ancf_constraint_set *cs = d->cs;
  const ancf_scene *m = d->model;
  double *size = d->work;
  for (int r = 0; r < cs->m; r++)
    size[r] = fabs(phi_t[r]);
  for (int e = 0; e < cs->nphi; e++)
    size[cs->phi_row[e]] += fabs(cs->phi_val[e] * w[cs->phi_col[e]]);
  for (int r = 0; r < cs->m; r++) {
    double v = pw[r] + phi_t[r];
    if (fabs(v) <= 1e-8 * size[r] + 1e-300)
      continue;
    int local, k = ancf_scene_constraint_of_row(m, r, &local);
    return ancf_fail(err, ANCF_ERR_INPUT,
                     "the initial velocities violate joint '%s' (%s, row %d): "
                     "Phi_q v + Phi_t = %.6g, not 0 (the joint moves%s); give "
                     "initial velocities the joints allow "
                     "(initial_conditions), or let the loader project them "
                     "(initial_state: {velocities: project})",
                     m->constraints[k].name, m->constraints[k].type->name,
                     local, v,
                     phi_t[r] != 0.0 ? " by itself: a prescribed motion or "
                                       "motor"
                                     : " apart");
  }
  return ANCF_OK;
}

int ancf_dynamics_project_positions(ancf_dynamics *d, ancf_saddle *s,
                                    double t0, double *u, ancf_error *err) {
  ancf_constraint_set *cs = d->cs;
  int n = d->n, nm = d->m, linear = cs->linear;
  double *x = d->work, *phi = d->phi;
  ANCF_CALL(initial_factor(d, s, err));
  for (int it = 0; nm > 0 && it < (linear ? 2 : 50); it++) {
    ancf_constraint_set_residual(cs, u, t0, phi, NULL, NULL);
    if (!linear && max_abs(phi, nm) <= 1e-12 * d->length_scale)
      return ANCF_OK;
    memset(x, 0, (size_t)n * sizeof *x);
    for (int r = 0; r < nm; r++)
      x[n + r] = -phi[r];
    ANCF_CALL(ancf_lu_solve(s->lu, x, err));
    for (int i = 0; i < n; i++)
      u[i] += x[i];
    if (!linear) {
      ancf_constraint_set_update(cs, u, t0);
      ANCF_CALL(initial_factor(d, s, err));
    }
  }
  if (!linear && nm > 0)
    return ancf_fail(err, ANCF_ERR_SOLVE,
                     "consistent initial values: the positions could not be "
                     "brought onto the joints' constraints (|Phi| = %.3g "
                     "after 50 Newton steps): check that the joints can be "
                     "met together at the reference state",
                     max_abs(phi, nm));
  return ANCF_OK;
}

/* Velocities: w += dw, [M Phi^T; Phi 0][dw; mu] = [0; -(Phi_u w + Phi_t)];
 * check: refuse velocities that violate the joints (the case's initial
 * velocities without initial_state: {velocities: project}). */
static int project_velocities(ancf_dynamics *d, ancf_saddle *s, double t0,
                              const double *u, double *w, int check,
                              ancf_error *err) {
  ancf_constraint_set *cs = d->cs;
  int n = d->n, nm = d->m;
  double *x = d->work, *phi = d->phi;
  if (nm == 0)
    return ANCF_OK;
  ancf_constraint_set_residual(cs, u, t0, NULL, d->phi_t, d->phi_tt);
  ancf_constraint_set_times(cs, w, phi);
  if (check)
    ANCF_CALL(initial_velocities_check(d, w, phi, d->phi_t, err));
  memset(x, 0, (size_t)n * sizeof *x);
  for (int r = 0; r < nm; r++)
    x[n + r] = -(phi[r] + d->phi_t[r]);
  ANCF_CALL(ancf_lu_solve(s->lu, x, err));
  for (int i = 0; i < n; i++)
    w[i] += x[i];
  return ANCF_OK;
}

int ancf_dynamics_project_velocities(ancf_dynamics *d, ancf_saddle *s,
                                     double t0, const double *u, double *w,
                                     ancf_error *err) {
  return project_velocities(d, s, t0, u, w, 0, err);
}

int ancf_dynamics_accelerations(ancf_dynamics *d, ancf_saddle *s, double t0,
                                const double *u, const double *w, double *acc,
                                double *lambda, ancf_error *err) {
  ancf_constraint_set *cs = d->cs;
  int n = d->n, nm = d->m;
  double *x = d->work, *phi = d->phi;
  /* [M Phi^T; Phi 0][a; lambda] = [Q - F - C w; -Phi_tt - (Phi_u w)_u w] */
  ANCF_CALL(ancf_assembly_residual(d->a, u, w, t0, x, err));
  for (int i = 0; i < n; i++)
    x[i] = -x[i];
  if (d->damping) {
    ancf_dynamics_pattern_times(d, d->damping, w, acc);
    for (int i = 0; i < n; i++)
      x[i] -= acc[i];
  }
  ancf_constraint_set_residual(cs, u, t0, NULL, d->phi_t, d->phi_tt);
  for (int r = 0; r < nm; r++)
    x[n + r] = -d->phi_tt[r];
  memset(phi, 0, (size_t)nm * sizeof *phi);
  ancf_constraint_set_add_quadratic(cs, w, phi);
  for (int r = 0; r < nm; r++)
    x[n + r] -= phi[r];
  ANCF_CALL(ancf_lu_solve(s->lu, x, err));
  memcpy(acc, x, (size_t)n * sizeof *acc);
  if (nm)
    memcpy(lambda, x + n, (size_t)nm * sizeof *lambda);
  return ANCF_OK;
}

int ancf_dynamics_initial(ancf_dynamics *d, ancf_saddle *shared, double t0,
                          double *u, double *w, double *acc, double *lambda,
                          ancf_error *err) {
  const ancf_scene *m = d->model;
  ancf_scene_restrict(m, m->q_init ? m->q_init : m->q_ref, u);
  ancf_scene_restrict(m, m->v_init, w);
  ancf_constraint_set_update(d->cs, u, t0);
  ancf_saddle *s = shared;
  if (!s)
    ANCF_CALL(ancf_dynamics_saddle(d, &s, err));
  int rc = ancf_dynamics_project_positions(d, s, t0, u, err);
  if (rc == ANCF_OK)
    rc = project_velocities(d, s, t0, u, w, !m->project_velocities, err);
  if (rc == ANCF_OK)
    rc = ancf_dynamics_accelerations(d, s, t0, u, w, acc, lambda, err);
  if (!shared)
    ancf_saddle_free(s);
  return rc;
}

int ancf_dynamics_monitors(ancf_dynamics *d, const double *u, const double *w,
                           double t, ancf_monitors *mon, ancf_error *err) {
  const ancf_scene *m = d->model;
  int n = d->n;
  double *y = d->work;
  ancf_dynamics_mass_times(d, w, y);
  double T = 0.0;
  for (int i = 0; i < n; i++)
    T += 0.5 * w[i] * y[i];
  double U;
  ANCF_CALL(ancf_assembly_strain_energy(d->a, u, &U, err));
  if (ancf_scene_nforce_all(m) > 0) { /* springs, contact penalty */
    double Vs;
    ANCF_CALL(ancf_assembly_force_energy(d->a, u, t, &Vs, err));
    U += Vs;
  }
  /* potential of the constant loads (gravity): -f(t) Q . u (up to a
   * constant) */
  double V = 0.0;
  for (int l = 0; l < m->nloads; l++)
    if (d->a->constant_force[l]) {
      double s = ancf_ramp_value(&m->loads[l].ramp, t);
      const double *g = d->a->constant_force[l];
      for (int i = 0; i < n; i++)
        V -= s * g[i] * u[i];
    }
  mon->dissipated = ancf_assembly_dissipated(d->a);
  mon->kinetic = T;
  mon->strain = U;
  mon->gravity = V;
  mon->total = T + U + V;
  mon->position = mon->velocity = 0.0;
  if (d->m > 0) {
    double *phi = y; /* work holds n + m entries */
    ancf_constraint_set_update(d->cs, u, t);
    ancf_constraint_set_residual(d->cs, u, t, phi, d->phi_t, d->phi_tt);
    for (int r = 0; r < d->m; r++)
      mon->position = fmax(mon->position, fabs(phi[r]));
    ancf_constraint_set_times(d->cs, w, phi);
    for (int r = 0; r < d->m; r++)
      mon->velocity = fmax(mon->velocity, fabs(phi[r] + d->phi_t[r]));
  }
  return ANCF_OK;
}
