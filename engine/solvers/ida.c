/* ida.c - SUNDIALS IDA (variable-order BDF) on the constrained equations of
 * motion, `solver.type: ida`, with a sparse direct solver on the Jacobian.
 *
 * formulation: index3 (the mission's system), y = [u, w, lambda]:
 *   u' - w = 0,  M w' + C w + F - Q + Phi_u^T lambda = 0,  Phi(u, t) = 0;
 * formulation: ggl (stabilised index 2, Gear, Gupta & Leimkuhler, J Comput
 * Appl Math 12-13 (1985) 77-90), y = [u, w, lambda, mu]:
 *   u' - w + Phi_u^T mu = 0, the same force balance, Phi = 0,
 *   Phi_u w + Phi_t = 0.
 * What was measured on this machine decides the set-up
 * (docs/solver-stack.md): IDA's documentation covers index <= 1, so
 * IDACalcIC is not used (it returned a wrong multiplier); consistent values
 * come from ancf_dynamics_initial. Index 3 runs only with both w and lambda
 * marked algebraic (IDASetId 0) and excluded from the error test
 * (IDASetSuppressAlg); GGL with lambda and mu algebraic and suppressed was
 * 100-300 times more accurate for the same work, hence the default.
 * IDASetMaxNonlinIters(8) cut convergence failures. Tolerances are per
 * component in physical units (IDASVtolerances).
 * Jacobian dG/dy + cj dG/dy' on a pattern built once; SUNMatZero clears the
 * index arrays before every call, so the pattern is written every time.
 * Nonlinear joints add their second derivatives (constraint_set.h):
 * (Phi_u^T lambda)_u in the force rows, and for ggl (Phi_u^T mu)_u in the
 * velocity rows and (Phi_u w)_u in the velocity-constraint rows.
 */
#include <ida/ida.h>
#include <math.h>
#include <nvector/nvector_serial.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sundials/sundials_context.h>
#include <sunmatrix/sunmatrix_sparse.h>

#include "engine/linalg/sunlinsol_ancf.h"
#include "engine/solvers/dynamics.h"
#include "engine/solvers/solver.h"

typedef struct ida_config {
  ancf_dynamic_times times;
  int ggl;
  double rtol;
  double atol_position, atol_gradient; /* < 0: derived from rtol          */
  double atol_velocity;                /* < 0: atol_position/output_interval */
  int max_steps;
} ida_config;

static const char *const ida_keys[] = {"t_end",         "output_interval",
                                       "formulation",   "rtol",
                                       "atol_position", "atol_gradient",
                                       "atol_velocity", "max_steps",
                                       NULL};

static int ida_configure(ancf_options *o, void **config, ancf_error *err) {
  ida_config *c = calloc(1, sizeof *c);
  if (!c)
    return ancf_fail(err, ANCF_ERR_MEMORY, "out of memory");
  *config = c;
  static const char *const forms[] = {"index3", "ggl", NULL};
  ANCF_CALL(ancf_dynamic_times_read(o, &c->times, err));
  ANCF_CALL(ancf_options_get_choice(o, "formulation", 1, forms, &c->ggl, err));
  ANCF_CALL(ancf_options_get_double(o, "rtol", 1e-6, 1e-14, 1e-1, &c->rtol,
                                    err));
  ANCF_CALL(ancf_options_get_double(o, "atol_position", -1.0, -1.0, 1e6,
                                    &c->atol_position, err));
  ANCF_CALL(ancf_options_get_double(o, "atol_gradient", -1.0, -1.0, 1e6,
                                    &c->atol_gradient, err));
  ANCF_CALL(ancf_options_get_double(o, "atol_velocity", -1.0, -1.0, 1e9,
                                    &c->atol_velocity, err));
  ANCF_CALL(ancf_options_get_int(o, "max_steps", 1000000, 1, 2000000000,
                                 &c->max_steps, err));
  return ancf_options_check_unused(o, ida_keys, err);
}

static void ida_free_config(void *config) { free(config); }

/* Positions in the Jacobian's value array of each block entry. */
typedef struct ida_positions {
  int64_t *uu, *uw;           /* [n] cj on du'/du, -1 on -w                */
  int64_t *K, *M;             /* [nnz] K, and cj M + C                      */
  int64_t *phit, *phi;        /* [nphi] Phi_u^T (force rows), Phi_u         */
  int64_t *mu_t, *phi_w;      /* [nphi] ggl: Phi_u^T (u rows), Phi_u (w)    */
  int64_t *h_force;           /* [nhess] (Phi_u^T lambda)_u                 */
  int64_t *h_mu, *h_vel;      /* [nhess] ggl: (Phi_u^T mu)_u, (Phi_u w)_u   */
} ida_positions;

typedef struct ida_run {
  ancf_dynamics *d;
  ancf_solver_io *io;  /* polled for a signal inside IDASolve             */
  const ida_config *c;
  int n, m, N;
  ancf_csc J;          /* pattern of dG/dy + cj dG/dy'                     */
  ida_positions pos;
  double *K, *tmp;
  double *v;           /* [ncoord] the velocities in q-space (io->step)    */
  ancf_error cb_err;
  int cb_failed;
  long jacobians;
} ida_run;

static int ida_residual(double t, N_Vector yy, N_Vector yp, N_Vector rr,
                        void *user) {
  ida_run *R = user;
  ancf_dynamics *d = R->d;
  int n = R->n, m = R->m;
  const double *y = N_VGetArrayPointer(yy), *p = N_VGetArrayPointer(yp);
  double *r = N_VGetArrayPointer(rr);
  const double *u = y, *w = y + n, *lambda = y + 2 * n, *mu = y + 2 * n + m;
  ancf_error e;
  if (R->io && R->io->interrupted(R->io->ctx))
    return -1; /* a signal: unrecoverable, IDASolve returns at tn */
  if (ancf_assembly_static_residual(d->a, u, t, r + n, &e) != ANCF_OK) {
    if (!R->cb_failed)
      R->cb_err = e;
    R->cb_failed = 1;
    return 1; /* recoverable: IDA reduces the step */
  }
  for (int i = 0; i < n; i++)
    r[i] = p[i] - w[i];
  ancf_dynamics_mass_times(d, p + n, R->tmp);
  for (int i = 0; i < n; i++)
    r[n + i] += R->tmp[i];
  if (d->damping) {
    ancf_dynamics_pattern_times(d, d->damping, w, R->tmp);
    for (int i = 0; i < n; i++)
      r[n + i] += R->tmp[i];
  }
  ancf_constraint_set_update(d->cs, u, t);
  ancf_constraint_set_add_transpose(d->cs, lambda, 1.0, r + n);
  ancf_constraint_set_residual(d->cs, u, t, r + 2 * n, d->phi_t, d->phi_tt);
  if (R->c->ggl) {
    ancf_constraint_set_add_transpose(d->cs, mu, 1.0, r);
    ancf_constraint_set_times(d->cs, w, r + 2 * n + m);
    for (int j = 0; j < m; j++)
      r[2 * n + m + j] += d->phi_t[j];
  }
  return 0;
}

static int ida_jacobian(double t, double cj, N_Vector yy, N_Vector yp,
                        N_Vector rr, SUNMatrix Jac, void *user, N_Vector t1,
                        N_Vector t2, N_Vector t3) {
  (void)yp;
  (void)rr;
  (void)t1;
  (void)t2;
  (void)t3;
  ida_run *R = user;
  ancf_dynamics *d = R->d;
  const ancf_constraint_set *cs = d->cs;
  const ida_positions *P = &R->pos;
  int n = R->n, m = R->m;
  R->jacobians++;
  sunindextype *cp = SUNSparseMatrix_IndexPointers(Jac);
  sunindextype *ri = SUNSparseMatrix_IndexValues(Jac);
  memcpy(cp, R->J.colptr, (size_t)(R->J.n + 1) * sizeof *cp);
  memcpy(ri, R->J.rowind, (size_t)R->J.nnz * sizeof *ri);
  double *v = SUNSparseMatrix_Data(Jac);
  memset(v, 0, (size_t)R->J.nnz * sizeof *v);
  const double *y = N_VGetArrayPointer(yy);
  ancf_error e;
  if (ancf_assembly_static_jacobian(d->a, y, t, R->K, NULL, &e) != ANCF_OK) {
    if (!R->cb_failed)
      R->cb_err = e;
    R->cb_failed = 1;
    return 1;
  }
  for (int i = 0; i < n; i++) {
    v[P->uu[i]] += cj;
    v[P->uw[i]] -= 1.0;
  }
  for (int64_t k = 0; k < d->a->nnz; k++) {
    v[P->K[k]] += R->K[k];
    v[P->M[k]] += cj * d->mass[k] + (d->damping ? d->damping[k] : 0.0);
  }
  ancf_constraint_set_update(d->cs, y, t);
  for (int e2 = 0; e2 < cs->nphi; e2++) {
    v[P->phit[e2]] += cs->phi_val[e2];
    v[P->phi[e2]] += cs->phi_val[e2];
    if (R->c->ggl) {
      v[P->mu_t[e2]] += cs->phi_val[e2];
      v[P->phi_w[e2]] += cs->phi_val[e2];
    }
  }
  const double *w = y + n, *lambda = y + 2 * n, *mu = y + 2 * n + m;
  for (int e2 = 0; e2 < cs->nhess; e2++) {
    v[P->h_force[e2]] += lambda[cs->h_row[e2]] * cs->h_val[e2];
    if (R->c->ggl) {
      v[P->h_mu[e2]] += mu[cs->h_row[e2]] * cs->h_val[e2];
      v[P->h_vel[e2]] += cs->h_val[e2] * w[cs->h_i[e2]];
    }
  }
  return 0;
}

static void ida_message(int code, const char *module, const char *function,
                        char *msg, void *user) {
  (void)module;
  (void)function;
  ida_run *R = user;
  if (code < 0 && !R->cb_failed)
    snprintf(R->cb_err.message, sizeof R->cb_err.message, "%s", msg);
}

/* (row, col) of every block entry, in the order ida_take_positions reads
 * them back. */
static int64_t ida_block_entries(const ida_run *R, int64_t *rows,
                                 int64_t *cols) {
  const ancf_dynamics *d = R->d;
  const ancf_assembly *a = d->a;
  const ancf_constraint_set *cs = d->cs;
  int n = R->n, m = R->m, ggl = R->c->ggl;
  int64_t k = 0;
  for (int i = 0; i < n; i++) {
    rows[k] = i, cols[k++] = i;     /* du'/du: cj                         */
    rows[k] = i, cols[k++] = n + i; /* -w                                 */
  }
  for (int64_t c = 0; c < a->n; c++)
    for (int64_t p = a->colptr[c]; p < a->colptr[c + 1]; p++) {
      rows[k] = n + a->rowind[p], cols[k++] = c;     /* K                 */
      rows[k] = n + a->rowind[p], cols[k++] = n + c; /* cj M + C          */
    }
  for (int e = 0; e < cs->nphi; e++) {
    rows[k] = n + cs->phi_col[e], cols[k++] = 2 * n + cs->phi_row[e];
    rows[k] = 2 * n + cs->phi_row[e], cols[k++] = cs->phi_col[e];
    if (ggl) {
      rows[k] = cs->phi_col[e], cols[k++] = 2 * n + m + cs->phi_row[e];
      rows[k] = 2 * n + m + cs->phi_row[e], cols[k++] = n + cs->phi_col[e];
    }
  }
  for (int e = 0; e < cs->nhess; e++) {
    rows[k] = n + cs->h_i[e], cols[k++] = cs->h_j[e];
    if (ggl) {
      rows[k] = cs->h_i[e], cols[k++] = cs->h_j[e];
      rows[k] = 2 * n + m + cs->h_row[e], cols[k++] = cs->h_j[e];
    }
  }
  return k;
}

static int ida_take_positions(ida_run *R, const int64_t *pos,
                              ancf_error *err) {
  const ancf_constraint_set *cs = R->d->cs;
  ida_positions *P = &R->pos;
  int n = R->n, ggl = R->c->ggl;
  int64_t nnz = R->d->a->nnz;
  size_t np = (size_t)cs->nphi + 1, nh = (size_t)cs->nhess + 1;
  int64_t **arrays[11] = {&P->uu,    &P->uw,    &P->K,    &P->M,
                          &P->phit,  &P->phi,   &P->mu_t, &P->phi_w,
                          &P->h_force, &P->h_mu, &P->h_vel};
  size_t sizes[11] = {(size_t)n + 1, (size_t)n + 1, (size_t)nnz + 1,
                      (size_t)nnz + 1, np, np, np, np, nh, nh, nh};
  for (int i = 0; i < 11; i++)
    if (!(*arrays[i] = malloc(sizes[i] * sizeof(int64_t))))
      return ancf_fail(err, ANCF_ERR_MEMORY, "out of memory");
  int64_t k = 0;
  for (int i = 0; i < n; i++) {
    P->uu[i] = pos[k++];
    P->uw[i] = pos[k++];
  }
  for (int64_t p = 0; p < nnz; p++) {
    P->K[p] = pos[k++];
    P->M[p] = pos[k++];
  }
  for (int e = 0; e < cs->nphi; e++) {
    P->phit[e] = pos[k++];
    P->phi[e] = pos[k++];
    if (ggl) {
      P->mu_t[e] = pos[k++];
      P->phi_w[e] = pos[k++];
    }
  }
  for (int e = 0; e < cs->nhess; e++) {
    P->h_force[e] = pos[k++];
    if (ggl) {
      P->h_mu[e] = pos[k++];
      P->h_vel[e] = pos[k++];
    }
  }
  return ANCF_OK;
}

/* Pattern of the Jacobian, block by block, with each entry's position. */
static int ida_pattern(ida_run *R, ancf_error *err) {
  const ancf_constraint_set *cs = R->d->cs;
  int ggl = R->c->ggl;
  int64_t np = 2 * (int64_t)R->n + 2 * R->d->a->nnz +
               (ggl ? 4 : 2) * (int64_t)cs->nphi +
               (ggl ? 3 : 1) * (int64_t)cs->nhess;
  int64_t *rows = malloc((size_t)np * sizeof *rows);
  int64_t *cols = malloc((size_t)np * sizeof *cols);
  int64_t *pos = malloc((size_t)np * sizeof *pos);
  int rc = rows && cols && pos
               ? ANCF_OK
               : ancf_fail(err, ANCF_ERR_MEMORY, "out of memory");
  if (rc == ANCF_OK) {
    ida_block_entries(R, rows, cols);
    rc = ancf_csc_build(R->N, np, rows, cols, &R->J, pos, err);
  }
  if (rc == ANCF_OK)
    rc = ida_take_positions(R, pos, err);
  free(rows);
  free(cols);
  free(pos);
  return rc;
}

static void ida_free_run(ida_run *R) {
  ida_positions *P = &R->pos;
  int64_t *arrays[11] = {P->uu,   P->uw,  P->K,    P->M,       P->phit, P->phi,
                         P->mu_t, P->phi_w, P->h_force, P->h_mu, P->h_vel};
  for (int i = 0; i < 11; i++)
    free(arrays[i]);
  ancf_csc_free(&R->J);
  free(R->K);
  free(R->tmp);
  free(R->v);
  ancf_dynamics_free(R->d);
}

static int ida_output(ida_run *R, ancf_solver_io *io, long index, double t,
                      const double *y, int newton, ancf_error *err) {
  ancf_monitors mon;
  ANCF_CALL(ancf_dynamics_monitors(R->d, y, y + R->n, t, &mon, err));
  const ancf_scene *s = R->d->model;
  ancf_scene_expand(s, y, R->d->q);
  for (int i = 0; i < s->ncoord; i++) { /* fixed coordinates: at rest */
    int dof = s->dof_of_coord[i];
    R->v[i] = dof >= 0 ? y[R->n + dof] : 0.0;
  }
  return io->step(io->ctx, index, t, R->d->q, R->v,
                  R->m ? y + 2 * R->n : NULL, &mon, newton, err);
}

/* What an IDA failure means for this model, and what to try. */
static const char *ida_reason(int flag) {
  switch (flag) {
  case IDA_TOO_MUCH_WORK:
    return "max_steps steps within one output interval. Try a larger "
           "max_steps, a looser rtol, or rho_inf < 1 with generalized_alpha "
           "if high frequencies force tiny steps";
  case IDA_ERR_FAIL:
  case IDA_CONV_FAIL:
    return "the step size became too small (repeated error-test or Newton "
           "failures). Try a looser rtol, formulation: ggl, "
           "generalized_alpha, or check the loads and prescribed motions for "
           "a jump at this time";
  case IDA_LSETUP_FAIL:
  case IDA_LSOLVE_FAIL:
    return "the iteration matrix could not be factored (singular: a "
           "zero-stiffness mode - a body not held, a redundant joint, a "
           "body without mass, or a straight cable / flat membrane with "
           "zero tension loaded transversely: load it in its plane first or "
           "start from a slightly sagged shape)";
  case IDA_RES_FAIL:
  case IDA_REP_RES_ERR:
  case IDA_FIRST_RES_FAIL:
    return "an element or load could not be evaluated (see above). Try a "
           "looser rtol or a smaller initial load rate";
  default:
    return "Try a looser rtol, formulation: ggl, or generalized_alpha";
  }
}

/* IDA's counters on top of base (the counters of the run a restart
 * continues; zero otherwise). */
static void ida_fill_stats(void *mem, const ida_run *R,
                           const ancf_run_stats *base, ancf_run_stats *st) {
  long v = 0;
  IDAGetNumSteps(mem, &v);
  st->steps = base->steps + v;
  IDAGetNumNonlinSolvIters(mem, &v);
  st->newton_iterations = base->newton_iterations + v;
  IDAGetNumResEvals(mem, &v);
  st->residual_evaluations = base->residual_evaluations + v;
  IDAGetNumErrTestFails(mem, &v);
  st->error_test_failures = base->error_test_failures + v;
  IDAGetNumNonlinSolvConvFails(mem, &v);
  st->convergence_failures = base->convergence_failures + v;
  IDAGetNumLinSolvSetups(mem, &v);
  st->factorizations = base->factorizations + v;
  st->jacobian_evaluations = base->jacobian_evaluations + R->jacobians;
  st->failed_steps = st->error_test_failures + st->convergence_failures;
}

/* A checkpoint of IDA (engine/io/checkpoint.h): y, y' at an output time. A
 * restart begins a new IDA history there (order 1, its own first step), so
 * it agrees with the uninterrupted run within the integration tolerances,
 * not bit for bit. Layout: this header, then y [N], y' [N]. */
typedef struct ida_resume {
  double t;
  long next_output;
  int n, m, N, ggl;
} ida_resume;

static int ida_checkpoint(ancf_solver_io *io, const ida_run *R, double t,
                          long next_output, const double *y, const double *yp,
                          const ancf_run_stats *st, ancf_error *err) {
  ida_resume h;
  memset(&h, 0, sizeof h);
  h.t = t;
  h.next_output = next_output;
  h.n = R->n;
  h.m = R->m;
  h.N = R->N;
  h.ggl = R->c->ggl;
  size_t bytes = sizeof h + 2 * (size_t)R->N * sizeof(double);
  unsigned char *b = malloc(bytes);
  if (!b)
    return ancf_fail(err, ANCF_ERR_MEMORY, "out of memory for a checkpoint");
  memcpy(b, &h, sizeof h);
  memcpy(b + sizeof h, y, (size_t)R->N * sizeof(double));
  memcpy(b + sizeof h + (size_t)R->N * sizeof(double), yp,
         (size_t)R->N * sizeof(double));
  int rc = io->checkpoint(io->ctx, t, next_output, st, b, bytes, err);
  free(b);
  return rc;
}

static int ida_restore(const ancf_solver_io *io, const ida_run *R,
                       ida_resume *h, double *y, double *yp, ancf_error *err) {
  size_t bytes = sizeof *h + 2 * (size_t)R->N * sizeof(double);
  if (io->resume_bytes != bytes)
    return ancf_fail(err, ANCF_ERR_INPUT,
                     "--restart: the checkpoint holds no IDA state of this "
                     "model (another solver or formulation?)");
  const unsigned char *s = io->resume_state;
  memcpy(h, s, sizeof *h);
  if (h->n != R->n || h->m != R->m || h->N != R->N || h->ggl != R->c->ggl)
    return ancf_fail(err, ANCF_ERR_INPUT,
                     "--restart: the checkpoint's IDA state does not fit "
                     "this model");
  memcpy(y, s + sizeof *h, (size_t)R->N * sizeof(double));
  memcpy(yp, s + sizeof *h + (size_t)R->N * sizeof(double),
         (size_t)R->N * sizeof(double));
  return ANCF_OK;
}

/* The SUNDIALS objects of one run. */
typedef struct ida_sundials {
  SUNContext ctx;
  void *mem;
  N_Vector y, yp, id, atol;
  SUNMatrix A;
  SUNLinearSolver LS;
  int lin_timed; /* LS is the project's LU (timed), not SUNDIALS' KLU */
} ida_sundials;

static void ida_sundials_free(ida_sundials *S) {
  if (S->mem)
    IDAFree(&S->mem);
  if (S->LS)
    SUNLinSolFree(S->LS);
  if (S->A)
    SUNMatDestroy(S->A);
  N_VDestroy(S->y);
  N_VDestroy(S->yp);
  N_VDestroy(S->id);
  N_VDestroy(S->atol);
  if (S->ctx)
    SUNContext_Free(&S->ctx);
}

/* y, y' at the start: consistent initial values (u' = w, w' = a), or the
 * checkpoint's. */
static int ida_initial(ida_run *R, const ancf_solver_io *io, ida_sundials *S,
                       ida_resume *res, ancf_error *err) {
  int n = R->n;
  double *yv = N_VGetArrayPointer(S->y), *ypv = N_VGetArrayPointer(S->yp);
  N_VConst(0.0, S->y);
  N_VConst(0.0, S->yp);
  memset(res, 0, sizeof *res);
  res->next_output = 1;
  if (io->resume_state)
    /* y, y' as IDA returned them at the checkpoint's output time:
     * consistent to within the tolerances */
    return ida_restore(io, R, res, yv, ypv, err);
  double *acc = malloc((size_t)(n + 1) * sizeof(double));
  if (!acc)
    return ancf_fail(err, ANCF_ERR_MEMORY, "out of memory");
  int rc = ancf_dynamics_initial(R->d, NULL, 0.0, yv, yv + n, acc,
                                 yv + 2 * n, err);
  if (rc != ANCF_OK) {
    ancf_error e = *err;
    rc = ancf_fail(err, rc, "IDA stopped at t = 0: %s", e.message);
  } else {
    memcpy(ypv, yv + n, (size_t)n * sizeof(double));
    memcpy(ypv + n, acc, (size_t)n * sizeof(double));
  }
  free(acc);
  return rc;
}

/* Tolerances in physical units; id: 1 differential, 0 algebraic. */
static void ida_tolerances(const ida_run *R, ida_sundials *S) {
  const ida_config *c = R->c;
  const ancf_dynamics *d = R->d;
  const ancf_scene *m = d->model;
  int n = R->n, nm = R->m;
  double L = d->length_scale, dt = c->times.output_interval;
  double ap = c->atol_position > 0 ? c->atol_position : c->rtol * L;
  double ag = c->atol_gradient > 0 ? c->atol_gradient : c->rtol;
  /* velocities: atol_velocity for positions' rates, the same ratio for the
   * gradients' rates */
  double av = c->atol_velocity > 0 ? c->atol_velocity : ap / dt;
  double F = ancf_assembly_load_scale(d->a, L);
  double *at = N_VGetArrayPointer(S->atol), *idv = N_VGetArrayPointer(S->id);
  for (int i = 0; i < n; i++) {
    int is_pos = ancf_scene_is_position(m, m->coord_of_dof[i]);
    at[i] = is_pos ? ap : ag;
    at[n + i] = at[i] * av / ap;
    idv[i] = 1.0;
    idv[n + i] = c->ggl ? 1.0 : 0.0;
  }
  for (int j = 2 * n; j < R->N; j++) {
    at[j] = j < 2 * n + nm ? c->rtol * F : c->rtol * L;
    idv[j] = 0.0;
  }
}

/* IDA with its linear solver: SUNDIALS' KLU (with AMD: its default COLAMD
 * gave more fill on these finite-element matrices), or UMFPACK behind
 * SUNDIALS' interface (sunlinsol_ancf.h); the matrix dG/dy + cj dG/dy' is
 * not symmetric, so never CHOLMOD. `auto` is KLU here: IDA refactors often
 * (20 factorizations for 191 solves on the 12x8 double shell pendulum over
 * 0.2 s), and UMFPACK's factorization took 0.86 s against KLU's 0.43 s
 * there (the run 1.26 s against 0.88 s). */
static int ida_create(ida_run *R, int linear_solver, double t_start,
                      ida_sundials *S, ancf_error *err) {
  const ida_config *c = R->c;
  int kind = linear_solver == ANCF_LINEAR_AUTO ? ANCF_LINEAR_KLU
                                               : linear_solver;
  S->mem = IDACreate(S->ctx);
  ANCF_CALL(ancf_sunlinsol_create(&R->J, kind, S->y, S->A, &R->d->a->timings,
                                  &S->lin_timed, S->ctx, &S->LS, err));
  if (!S->mem ||
      IDAInit(S->mem, ida_residual, t_start, S->y, S->yp) != IDA_SUCCESS ||
      IDASVtolerances(S->mem, c->rtol, S->atol) != IDA_SUCCESS ||
      IDASetUserData(S->mem, R) != IDA_SUCCESS ||
      IDASetId(S->mem, S->id) != IDA_SUCCESS ||
      IDASetSuppressAlg(S->mem, SUNTRUE) != IDA_SUCCESS ||
      IDASetLinearSolver(S->mem, S->LS, S->A) != IDA_SUCCESS ||
      IDASetJacFn(S->mem, ida_jacobian) != IDA_SUCCESS)
    return ancf_fail(err, ANCF_ERR_INTERNAL, "setting up IDA failed");
  IDASetErrHandlerFn(S->mem, ida_message, R);
  IDASetMaxNonlinIters(S->mem, 8);
  /* the first step: IDA's own estimate, 0.5 / |y'| in its weighted norm,
   * was 1e-10 s on the rigid slider-crank at 150 rad/s
   * (cases/benchmarks/rigid_slider_crank.yaml), where the iteration
   * matrix (cj^2 M beside Phi_u, cj ~ 1/h) is too ill-conditioned for
   * Newton: convergence failures at ever smaller steps, for both
   * formulations, at rtol <= 1e-7. Starting from 1e-4 of the output
   * interval lets the error test choose the steps from there (it ran at
   * 1e-8 ... 1e-6 s there; 1e-6 s on the 0.01 s intervals elsewhere). */
  IDASetInitStep(S->mem, 1e-4 * c->times.output_interval);
  IDASetMaxNumSteps(S->mem, c->max_steps);
  IDASetStopTime(S->mem, c->times.t_end);
  return ANCF_OK;
}

/* The solver objects: the Jacobian pattern, vectors, matrix, IDA. */
static int ida_setup(ida_run *R, const ancf_numerics *num, ida_sundials *S,
                     ancf_error *err) {
  int N = R->N;
  R->K = malloc((size_t)(R->d->a->nnz + 1) * sizeof(double));
  R->tmp = malloc((size_t)(R->n + 1) * sizeof(double));
  R->v = malloc((size_t)(R->d->model->ncoord + 1) * sizeof(double));
  if (!R->K || !R->tmp || !R->v)
    return ancf_fail(err, ANCF_ERR_MEMORY, "out of memory");
  ANCF_CALL(ida_pattern(R, err));
  if (SUNContext_Create(NULL, &S->ctx) != 0)
    return ancf_fail(err, ANCF_ERR_INTERNAL, "SUNContext_Create failed");
  S->y = N_VNew_Serial(N, S->ctx);
  S->yp = N_VNew_Serial(N, S->ctx);
  S->id = N_VNew_Serial(N, S->ctx);
  S->atol = N_VNew_Serial(N, S->ctx);
  S->A = SUNSparseMatrix(N, N, (sunindextype)R->J.nnz, CSC_MAT, S->ctx);
  if (!S->y || !S->yp || !S->id || !S->atol || !S->A)
    return ancf_fail(err, ANCF_ERR_MEMORY, "out of memory for IDA");
  (void)num;
  return ANCF_OK;
}

/* Output rows first_output .. nout: one IDASolve per output time, then the
 * row and (if due) a checkpoint. */
static int ida_integrate(ida_run *R, ancf_solver_io *io, ida_sundials *S,
                         long first_output, const ancf_run_stats *base,
                         ancf_run_stats *st, ancf_error *err) {
  const ida_config *c = R->c;
  double *yv = N_VGetArrayPointer(S->y), *ypv = N_VGetArrayPointer(S->yp);
  long nout = (long)floor(c->times.t_end / c->times.output_interval + 0.5);
  long nni_prev = 0;
  int rc = ANCF_OK;
  for (long k = first_output; k <= nout; k++) {
    double tout = k == nout ? c->times.t_end : k * c->times.output_interval;
    double tret = 0.0;
    int flag = IDASolve(S->mem, tout, &tret, S->y, S->yp, IDA_NORMAL);
    long nst = 0, nni = 0;
    IDAGetNumSteps(S->mem, &nst);
    IDAGetNumNonlinSolvIters(S->mem, &nni);
    st->steps = base->steps + nst;
    double hl = 0.0;
    if (IDAGetLastStep(S->mem, &hl) == IDA_SUCCESS && hl > 0.0) {
      st->min_step = fmin(st->min_step, hl);
      st->max_step = fmax(st->max_step, hl);
    }
    if (flag < 0 && io->interrupted(io->ctx)) {
      /* a signal inside IDASolve: y, y' hold the last converged state at
       * tret; a checkpoint of it continues the run */
      if (io->checkpoint_due(io->ctx, tret)) {
        ida_fill_stats(S->mem, R, base, st);
        ANCF_CALL(ida_checkpoint(io, R, tret, k, yv, ypv, st, err));
      }
      return ancf_fail(err, ANCF_ERR_SOLVE,
                       "interrupted (%s) at t = %.9g, inside the output "
                       "interval to t = %.9g: the output rows up to it are "
                       "written%s",
                       io->interrupt_name(io->ctx), tret, tout,
                       io->checkpoints ? "; a checkpoint of this state is "
                                         "written: continue with --restart"
                                       : "");
    }
    if (flag < 0) {
      const char *lsmsg = ancf_sunlinsol_message(S->LS);
      return ancf_fail(err, ANCF_ERR_SOLVE,
                       "IDA stopped at t = %.9g (flag %d; the last output row "
                       "is t = %.9g): %s; %s",
                       tret, flag, st->t_reached,
                       R->cb_err.message[0] ? R->cb_err.message
                       : lsmsg[0]           ? lsmsg
                                            : "no message",
                       ida_reason(flag));
    }
    st->t_reached = tret;
    rc = ida_output(R, io, k, tret, yv, (int)(nni - nni_prev), err);
    if (rc != ANCF_OK && !io->interrupted(io->ctx))
      return rc;
    nni_prev = nni;
    /* checkpoint after an output row (also when interrupted there) */
    if (io->checkpoint_due(io->ctx, tret)) {
      ancf_error ck_err;
      ida_fill_stats(S->mem, R, base, st);
      int ck_rc = ida_checkpoint(io, R, tret, k + 1, yv, ypv, st, &ck_err);
      if (ck_rc != ANCF_OK) {
        *err = ck_err;
        rc = ck_rc;
      }
    }
    if (rc != ANCF_OK)
      return rc;
  }
  return ANCF_OK;
}

static int ida_run_model(const ancf_scene *m, const void *config,
                         const ancf_numerics *num, ancf_solver_io *io,
                         ancf_run_stats *st, ancf_error *err) {
  const ida_config *c = config;
  ida_run R;
  memset(&R, 0, sizeof R);
  R.c = c;
  R.io = io;
  io->begin(io->ctx, c->times.t_end, 1);
  int rc = ancf_dynamics_create(m, num, &R.d, err);
  if (rc != ANCF_OK)
    return rc;
  R.n = R.d->n;
  R.m = R.d->m;
  R.N = 2 * R.n + (c->ggl ? 2 : 1) * R.m;
  st->mass_matrix = 1;
  st->multipliers = (c->ggl ? 2 : 1) * R.m;
  ida_sundials S;
  memset(&S, 0, sizeof S);
  ida_resume res;
  const ancf_run_stats base = *st;
  rc = ida_setup(&R, num, &S, err);
  if (rc == ANCF_OK)
    rc = ida_initial(&R, io, &S, &res, err);
  if (rc == ANCF_OK) {
    ida_tolerances(&R, &S);
    rc = ida_create(&R, num->linear_solver, io->resume_state ? res.t : 0.0,
                    &S, err);
  }
  if (rc == ANCF_OK && !io->resume_state) {
    rc = ida_output(&R, io, 0, 0.0, N_VGetArrayPointer(S.y), 0, err);
    st->min_step = INFINITY;
    st->max_step = 0.0;
  }
  if (rc == ANCF_OK)
    rc = ida_integrate(&R, io, &S, res.next_output, &base, st, err);
  if (S.mem) {
    ida_fill_stats(S.mem, &R, &base, st);
    st->timings = R.d->a->timings;
    st->timings.linear_timed = S.lin_timed;
  }
  ida_sundials_free(&S);
  ida_free_run(&R);
  return rc;
}

/* `ancf bench`: rtol 1e-3 ... 1e-8 in both formulations. */
static int ida_bench_sweep(const void *config, ancf_bench_sweep *runs,
                           int max) {
  (void)config;
  static const double rtols[6] = {1e-3, 1e-4, 1e-5, 1e-6, 1e-7, 1e-8};
  int k = 0;
  for (int a = 0; a < 2; a++)
    for (int j = 0; j < 6 && k < max; j++, k++) {
      ancf_bench_sweep *r = &runs[k];
      memset(r, 0, sizeof *r);
      snprintf(r->series, sizeof r->series, "ida %s", a ? "ggl" : "index3");
      snprintf(r->setting, sizeof r->setting, "rtol=%g", rtols[j]);
      r->nsets = 3;
      snprintf(r->sets[0], sizeof r->sets[0], "solver.type=ida");
      snprintf(r->sets[1], sizeof r->sets[1], "solver.ida.formulation=%s",
               a ? "ggl" : "index3");
      snprintf(r->sets[2], sizeof r->sets[2], "solver.ida.rtol=%g", rtols[j]);
    }
  return k;
}

const ancf_solver_type ancf_ida_solver = {
    "ida",
    ANCF_SOLVER_DYNAMIC | ANCF_SOLVER_NEEDS_MASS | ANCF_SOLVER_HANDLES_JOINTS |
        ANCF_SOLVER_MULTIPLIERS_IN_MATRIX | ANCF_SOLVER_UNSYMMETRIC_MATRIX,
    200.0, 512.0,
    ida_keys,
    ida_configure,
    ida_free_config,
    ida_run_model,
    ida_bench_sweep,
    NULL};
