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
#include "engine/solvers/stepper.h"

typedef struct ida_config {
  ancf_stepper_config base; /* times, rtol and atol_* (stepper.h)        */
  int ggl;
  int max_steps;
} ida_config;

static const char *const ida_keys[] = {ANCF_STEPPER_KEYS, "formulation",
                                       "max_steps", NULL};

static const ancf_step_method ida_method;

static int ida_configure(ancf_options *o, void **config, ancf_error *err) {
  ida_config *c = calloc(1, sizeof *c);
  if (!c)
    return ancf_fail(err, ANCF_ERR_MEMORY, "out of memory");
  *config = c;
  static const char *const forms[] = {"index3", "ggl", NULL};
  ANCF_CALL(ancf_stepper_configure(o, &ida_method, &c->base, err));
  ANCF_CALL(ancf_options_get_choice(o, "formulation", 1, forms, &c->ggl, err));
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

/* The SUNDIALS objects of one run. */
typedef struct ida_sundials {
  SUNContext ctx;
  void *mem;
  N_Vector y, yp, id, atol;
  SUNMatrix A;
  SUNLinearSolver LS;
  int lin_timed; /* LS is the project's LU (timed), not SUNDIALS' KLU */
} ida_sundials;

typedef struct ida_run {
  ancf_stepper *drv;   /* polled for a signal inside IDASolve             */
  ancf_dynamics *d;
  const ida_config *c;
  ancf_run_stats *st;
  ancf_run_stats base; /* the counters a restart continues from          */
  int n, m, N;
  ida_sundials S;
  long nni_prev;       /* Newton iterations at the last output row        */
  ancf_csc J;          /* pattern of dG/dy + cj dG/dy'                     */
  ida_positions pos;
  double *K, *tmp;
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
  if (ancf_stepper_interrupted(R->drv))
    return -1; /* a signal: unrecoverable, IDASolve returns at tn */
  if (ancf_assembly_residual(d->a, u, w, t, r + n, &e) != ANCF_OK) {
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
  if (ancf_assembly_jacobian(d->a, y, y + n, t, R->K, d->force_damping, NULL,
                             &e) != ANCF_OK) {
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
    v[P->M[k]] += cj * d->mass[k] + (d->damping ? d->damping[k] : 0.0) +
                  (d->force_damping ? d->force_damping[k] : 0.0);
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

static void ida_destroy(void *method) {
  ida_run *R = method;
  if (!R)
    return;
  ida_positions *P = &R->pos;
  int64_t *arrays[11] = {P->uu,   P->uw,  P->K,    P->M,       P->phit, P->phi,
                         P->mu_t, P->phi_w, P->h_force, P->h_mu, P->h_vel};
  for (int i = 0; i < 11; i++)
    free(arrays[i]);
  ida_sundials_free(&R->S);
  ancf_csc_free(&R->J);
  free(R->K);
  free(R->tmp);
  free(R);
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

/* IDA's counters on top of the counters of the run a restart continues
 * (zero otherwise). */
static void ida_fill_stats(void *method, ancf_run_stats *st) {
  ida_run *R = method;
  void *mem = R->S.mem;
  const ancf_run_stats *base = &R->base;
  st->timings.linear_timed = R->S.lin_timed;
  if (!mem)
    return;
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

/* A checkpoint block of IDA (engine/output/checkpoint.h): y, y' at an output
 * time. A restart begins a new IDA history there (order 1, its own first
 * step), so it agrees with the uninterrupted run within the integration
 * tolerances, not bit for bit. Layout: this header, then y [N], y' [N]. */
typedef struct ida_resume {
  int n, m, N, ggl;
} ida_resume;

static size_t ida_checkpoint_bytes(void *method) {
  ida_run *R = method;
  return sizeof(ida_resume) + 2 * (size_t)R->N * sizeof(double);
}

static void ida_checkpoint_write(void *method, unsigned char *b) {
  ida_run *R = method;
  ida_resume h;
  memset(&h, 0, sizeof h);
  h.n = R->n;
  h.m = R->m;
  h.N = R->N;
  h.ggl = R->c->ggl;
  /* the counters are in the checkpoint's stats: fill them first */
  ida_fill_stats(R, R->st);
  memcpy(b, &h, sizeof h);
  memcpy(b + sizeof h, N_VGetArrayPointer(R->S.y),
         (size_t)R->N * sizeof(double));
  memcpy(b + sizeof h + (size_t)R->N * sizeof(double),
         N_VGetArrayPointer(R->S.yp), (size_t)R->N * sizeof(double));
}

/* Tolerances in physical units (the driver's: stepper.h); id: 1
 * differential, 0 algebraic. */
static void ida_tolerances(const ida_run *R, ida_sundials *S) {
  const ida_config *c = R->c;
  const ancf_dynamics *d = R->d;
  int n = R->n, nm = R->m;
  double L = d->length_scale, rtol = c->base.control.rtol;
  double F = ancf_assembly_load_scale(d->a, L);
  double *at = N_VGetArrayPointer(S->atol), *idv = N_VGetArrayPointer(S->id);
  for (int i = 0; i < n; i++) {
    ancf_stepper_atol(R->drv, i, &at[i], &at[n + i]);
    idv[i] = 1.0;
    idv[n + i] = c->ggl ? 1.0 : 0.0;
  }
  for (int j = 2 * n; j < R->N; j++) {
    at[j] = j < 2 * n + nm ? rtol * F : rtol * L;
    idv[j] = 0.0;
  }
}

/* The events of the driver as IDA's root functions. */
static int ida_roots(double t, N_Vector yy, N_Vector yp, realtype *g,
                     void *user) {
  (void)yp;
  ida_run *R = user;
  int ne;
  const ancf_event *ev = ancf_stepper_events(R->drv, &ne);
  const double *y = N_VGetArrayPointer(yy);
  for (int e = 0; e < ne; e++)
    g[e] = ev[e].value(ev[e].ctx, t, y, y + R->n);
  return 0;
}

/* IDA with its linear solver: SUNDIALS' KLU (with AMD: its default COLAMD
 * gave more fill on these finite-element matrices), or UMFPACK behind
 * SUNDIALS' interface (sunlinsol_ancf.h); the matrix dG/dy + cj dG/dy' is
 * not symmetric, so never CHOLMOD. `auto` is KLU here: IDA refactors often
 * (20 factorizations for 191 solves on the 12x8 double shell pendulum over
 * 0.2 s), and UMFPACK's factorization took 0.86 s against KLU's 0.43 s
 * there (the run 1.26 s against 0.88 s). */
static int ida_start_sundials(ida_run *R, double t_start, ancf_error *err) {
  const ida_config *c = R->c;
  ida_sundials *S = &R->S;
  int ls = ancf_stepper_numerics(R->drv)->linear_solver;
  int kind = ls == ANCF_LINEAR_AUTO ? ANCF_LINEAR_KLU : ls;
  ida_tolerances(R, S);
  S->mem = IDACreate(S->ctx);
  ANCF_CALL(ancf_sunlinsol_create(&R->J, kind, S->y, S->A, &R->d->a->timings,
                                  &S->lin_timed, S->ctx, &S->LS, err));
  if (!S->mem ||
      IDAInit(S->mem, ida_residual, t_start, S->y, S->yp) != IDA_SUCCESS ||
      IDASVtolerances(S->mem, c->base.control.rtol, S->atol) != IDA_SUCCESS ||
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
  IDASetInitStep(S->mem, 1e-4 * c->base.times.output_interval);
  IDASetMaxNumSteps(S->mem, c->max_steps);
  IDASetStopTime(S->mem, c->base.times.t_end);
  int ne;
  const ancf_event *ev = ancf_stepper_events(R->drv, &ne);
  if (ne > 0) {
    int dir[64];
    if (ne > 64)
      return ancf_fail(err, ANCF_ERR_INPUT, "IDA: at most 64 events");
    for (int e = 0; e < ne; e++)
      dir[e] = ev[e].direction;
    if (IDARootInit(S->mem, ne, ida_roots) != IDA_SUCCESS ||
        IDASetRootDirection(S->mem, dir) != IDA_SUCCESS)
      return ancf_fail(err, ANCF_ERR_INTERNAL, "setting up IDA's roots failed");
  }
  return ANCF_OK;
}

static int ida_checkpoint_read(void *method, double t, const unsigned char *s,
                               size_t bytes, ancf_error *err) {
  ida_run *R = method;
  ida_resume h;
  if (bytes != ida_checkpoint_bytes(R))
    return ancf_fail(err, ANCF_ERR_INPUT,
                     "--restart: the checkpoint holds no IDA state of this "
                     "model (another solver or formulation?)");
  memcpy(&h, s, sizeof h);
  if (h.n != R->n || h.m != R->m || h.N != R->N || h.ggl != R->c->ggl)
    return ancf_fail(err, ANCF_ERR_INPUT,
                     "--restart: the checkpoint's IDA state does not fit "
                     "this model");
  /* y, y' as IDA returned them at the checkpoint's output time:
   * consistent to within the tolerances */
  memcpy(N_VGetArrayPointer(R->S.y), s + sizeof h,
         (size_t)R->N * sizeof(double));
  memcpy(N_VGetArrayPointer(R->S.yp), s + sizeof h + (size_t)R->N * sizeof(double),
         (size_t)R->N * sizeof(double));
  return ida_start_sundials(R, t, err);
}

/* y, y' at t0: consistent initial values (u' = w, w' = a). */
static int ida_initial(void *method, double t0, ancf_error *err) {
  ida_run *R = method;
  int n = R->n;
  double *yv = N_VGetArrayPointer(R->S.y), *ypv = N_VGetArrayPointer(R->S.yp);
  double *acc = malloc((size_t)(n + 1) * sizeof(double));
  if (!acc)
    return ancf_fail(err, ANCF_ERR_MEMORY, "out of memory");
  int rc = ancf_dynamics_initial(R->d, NULL, t0, yv, yv + n, acc, yv + 2 * n,
                                 err);
  if (rc != ANCF_OK) {
    ancf_error e = *err;
    rc = ancf_fail(err, rc, "IDA stopped at t = %.9g: %s", t0, e.message);
  } else {
    memcpy(ypv, yv + n, (size_t)n * sizeof(double));
    memcpy(ypv + n, acc, (size_t)n * sizeof(double));
  }
  free(acc);
  if (rc == ANCF_OK)
    rc = ida_start_sundials(R, t0, err);
  return rc;
}

static void ida_state_of(void *method, const double **u, const double **w,
                         const double **lambda) {
  ida_run *R = method;
  const double *y = N_VGetArrayPointer(R->S.y);
  *u = y;
  *w = y + R->n;
  *lambda = y + 2 * R->n;
}

/* The solver objects: the Jacobian pattern, vectors, matrix (IDA itself
 * starts in ida_initial or ida_checkpoint_read). */
static int ida_create(ancf_stepper *drv, const void *config, void **method,
                      ancf_error *err) {
  ida_run *R = calloc(1, sizeof *R);
  *method = R;
  if (!R)
    return ancf_fail(err, ANCF_ERR_MEMORY, "out of memory");
  R->drv = drv;
  R->c = config;
  R->d = ancf_stepper_dynamics(drv);
  R->st = ancf_stepper_stats(drv);
  R->base = *R->st;
  R->n = R->d->n;
  R->m = R->d->m;
  R->N = 2 * R->n + (R->c->ggl ? 2 : 1) * R->m;
  R->st->multipliers = (R->c->ggl ? 2 : 1) * R->m;
  int N = R->N;
  ida_sundials *S = &R->S;
  R->K = malloc((size_t)(R->d->a->nnz + 1) * sizeof(double));
  R->tmp = malloc((size_t)(R->n + 1) * sizeof(double));
  if (!R->K || !R->tmp)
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
  N_VConst(0.0, S->y);
  N_VConst(0.0, S->yp);
  return ANCF_OK;
}

#define IDA_SOLVE_COMMIT_FAILED (-1000)

/* IDASolve to tout. With contact or another force element that checks
 * its accepted states, one step at a time (IDA_ONE_STEP, not beyond
 * tout): after each accepted step the state is committed (friction
 * anchors, the friction work, the penetration check, a table's range:
 * ancf_assembly_commit), as generalized-alpha does after its steps.
 * Returns IDA's flag, or IDA_SOLVE_COMMIT_FAILED with err set. */
static int ida_solve(ida_run *R, double tout, double *tret, ancf_error *err) {
  ida_sundials *S = &R->S;
  ancf_dynamics *d = R->d;
  if (!ancf_assembly_needs_commit(d->a))
    return IDASolve(S->mem, tout, tret, S->y, S->yp, IDA_NORMAL);
  IDASetStopTime(S->mem, tout);
  int flag;
  do {
    flag = IDASolve(S->mem, tout, tret, S->y, S->yp, IDA_ONE_STEP);
    if (flag < 0 || flag == IDA_ROOT_RETURN)
      return flag;
    const double *y = N_VGetArrayPointer(S->y);
    if (ancf_assembly_commit(d->a, y, y + R->n, *tret, err) != ANCF_OK)
      return IDA_SOLVE_COMMIT_FAILED;
  } while (flag != IDA_TSTOP_RETURN && *tret < tout);
  return flag;
}

/* Integrates to tout (IDA's own steps; one IDASolve), or to an event's
 * zero. */
static int ida_advance(void *method, double tout, double *t_reached,
                       int *event, int *iterations, ancf_error *err) {
  ida_run *R = method;
  ida_sundials *S = &R->S;
  ancf_run_stats *st = R->st;
  double tret = *t_reached;
  int flag = ida_solve(R, tout, &tret, err);
  if (flag == IDA_SOLVE_COMMIT_FAILED)
    return err->code;
  long nst = 0, nni = 0;
  IDAGetNumSteps(S->mem, &nst);
  IDAGetNumNonlinSolvIters(S->mem, &nni);
  st->steps = R->base.steps + nst;
  double hl = 0.0;
  if (IDAGetLastStep(S->mem, &hl) == IDA_SUCCESS && hl > 0.0) {
    st->min_step = fmin(st->min_step, hl);
    st->max_step = fmax(st->max_step, hl);
  }
  *t_reached = tret;
  *event = -1;
  *iterations = (int)(nni - R->nni_prev);
  R->nni_prev = nni;
  if (flag == IDA_ROOT_RETURN) {
    int ne, found[64];
    ancf_stepper_events(R->drv, &ne);
    IDAGetRootInfo(S->mem, found);
    for (int e = 0; e < ne && *event < 0; e++)
      if (found[e])
        *event = e;
    return ANCF_OK;
  }
  if (flag < 0 && ancf_stepper_interrupted(R->drv)) {
    /* a signal inside IDASolve: y, y' hold the last converged state at
     * tret; the driver writes a checkpoint of it */
    ida_fill_stats(R, st);
    return ANCF_OK;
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
  return ANCF_OK;
}

static const ancf_step_method ida_method = {
    .name = "IDA",
    .solver = "ida",
    .order = 5,
    .create = ida_create,
    .destroy = ida_destroy,
    .initial = ida_initial,
    .state = ida_state_of,
    .advance = ida_advance,
    .checkpoint_bytes = ida_checkpoint_bytes,
    .checkpoint_write = ida_checkpoint_write,
    .checkpoint_read = ida_checkpoint_read,
    .fill_stats = ida_fill_stats,
};

/* `ancf bench` (stepper.h): rtol 1e-3 ... 1e-8 in both formulations. */
static int ida_bench_sweep(const void *config, ancf_bench_sweep *runs,
                           int max) {
  const ida_config *c = config;
  int k = ancf_stepper_bench_tolerances(&c->base, "ida index3",
                                        "solver.ida.formulation=index3", 0, 3,
                                        8, runs, max);
  k += ancf_stepper_bench_tolerances(&c->base, "ida ggl",
                                     "solver.ida.formulation=ggl", 0, 3, 8,
                                     runs + k, max - k);
  return k;
}

const ancf_solver_type ancf_ida_solver = {
    .name = "ida",
    .flags = ANCF_SOLVER_DYNAMIC | ANCF_SOLVER_NEEDS_MASS |
             ANCF_SOLVER_HANDLES_JOINTS | ANCF_SOLVER_MULTIPLIERS_IN_MATRIX |
             ANCF_SOLVER_UNSYMMETRIC_MATRIX | ANCF_SOLVER_HANDLES_CONTACT,
    .memory_per_entry = 200.0,
    .memory_per_coordinate = 512.0,
    .option_keys = ida_keys,
    .configure = ida_configure,
    .free_config = ida_free_config,
    .run = ancf_stepper_run,
    .bench_sweep = ida_bench_sweep,
    .bench_reference = NULL};
