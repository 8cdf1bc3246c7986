/* statics.c - quasi-static load stepping with KINSOL (Newton with line
 * search) and KLU, `solver.type: static`.
 *
 * Solves R(u, lambda) = F(q) - Q(q, lambda) = 0 for lambda stepped from 0 to 1
 * in `steps` equal increments. Each KINSOL call is a full Newton method with
 * a fresh analytic Jacobian every iteration (KINSetMaxSetupCalls = 1) factored
 * by KLU; the pattern is fixed, so KLU's symbolic analysis is done once.
 * A failed increment is halved and retried (at most `max_cutbacks` times in a
 * row); after a success the increment grows back (doubling) towards the
 * nominal one. KINSOL has no continuation: this is load control only, so a
 * limit point of the load stops it (the message says so).
 *
 * Globalization (`line_search`): `auto` (default) runs plain Newton and
 * retries a failed increment once with KINSOL's line search before halving
 * it; `always` and `never` force one or the other. Measured on the
 * semicircular cantilever (20 increments): the line search's merit function
 * 1/2 |fscale R|^2 is dominated by the axial residual that a full Newton step
 * of a large rotation creates, so it cut every step to lambda ~ 0.02 and
 * stalled (50 iterations, |R| 0.05 -> 0.049), while plain Newton converged in
 * 5 iterations from the same state.
 *
 * Scaling (KINSOL's uscale/fscale enter its stopping tests and the line
 * search merit function): positions by 1/L_ref, gradients by 1; force rows by
 * 1/F_ref, gradient rows (moments) by 1/(F_ref L_ref), with L_ref the
 * smallest element size and F_ref the size of the applied loads at lambda = 1.
 * The tolerance is therefore relative to the applied load.
 */
#include <float.h>
#include <kinsol/kinsol.h>
#include <math.h>
#include <nvector/nvector_serial.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_klu.h>
#include <sunmatrix/sunmatrix_sparse.h>

#include "assembly.h"
#include "output.h"
#include "solver.h"

typedef struct static_config {
  int steps;
  int max_cutbacks;
  int max_iterations;
  double tolerance;
  double step_tolerance;
  int line_search; /* 0 never, 1 always, 2 auto: Newton, line search on retry */
  int predictor;  /* 0 none, 1 secant */
} static_config;

static const char *const static_keys[] = {
    "steps", "max_cutbacks", "max_iterations", "tolerance", "step_tolerance",
    "line_search", "predictor", NULL};

static int static_configure(ancf_options *o, void **config, ancf_error *err) {
  static_config *c = calloc(1, sizeof *c);
  if (!c)
    return ancf_fail(err, ANCF_ERR_MEMORY, "out of memory");
  *config = c;
  static const char *const predictors[] = {"none", "secant", NULL};
  ANCF_CALL(ancf_options_get_int(o, "steps", 10, 1, 100000000, &c->steps, err));
  ANCF_CALL(ancf_options_get_int(o, "max_cutbacks", 10, 0, 50, &c->max_cutbacks,
                                 err));
  ANCF_CALL(ancf_options_get_int(o, "max_iterations", 50, 1, 10000,
                                 &c->max_iterations, err));
  ANCF_CALL(ancf_options_get_double(o, "tolerance", 1e-10, 1e-15, 1e-2,
                                    &c->tolerance, err));
  ANCF_CALL(ancf_options_get_double(o, "step_tolerance", 1e-13, 1e-18, 1e-3,
                                    &c->step_tolerance, err));
  static const char *const ls_modes[] = {"never", "always", "auto", NULL};
  ANCF_CALL(ancf_options_get_choice(o, "line_search", 2, ls_modes,
                                    &c->line_search, err));
  ANCF_CALL(ancf_options_get_choice(o, "predictor", 0, predictors,
                                    &c->predictor, err));
  return ancf_options_check_unused(o, static_keys, err);
}

static void static_free_config(void *config) { free(config); }

typedef struct static_run {
  ancf_assembly *a;
  double t;               /* load factor of the current solve              */
  ancf_error *err;        /* first element failure inside a callback        */
  int failed;
  long residuals, jacobians;
} static_run;

static int static_residual(N_Vector u, N_Vector f, void *user) {
  static_run *S = user;
  S->residuals++;
  ancf_error e;
  if (ancf_assembly_static_residual(S->a, N_VGetArrayPointer(u), S->t,
                                    N_VGetArrayPointer(f), &e) != ANCF_OK) {
    if (!S->failed)
      *S->err = e;
    S->failed = 1;
    return 1; /* recoverable: the line search may step back */
  }
  return 0;
}

static int static_jacobian(N_Vector u, N_Vector fu, SUNMatrix J, void *user,
                           N_Vector tmp1, N_Vector tmp2) {
  (void)fu;
  (void)tmp1;
  (void)tmp2;
  static_run *S = user;
  S->jacobians++;
  ancf_assembly *a = S->a;
  /* SUNMatZero cleared the index arrays too: write the whole pattern. */
  sunindextype *cp = SUNSparseMatrix_IndexPointers(J);
  sunindextype *ri = SUNSparseMatrix_IndexValues(J);
  memcpy(cp, a->colptr, (size_t)(a->n + 1) * sizeof *cp);
  memcpy(ri, a->rowind, (size_t)a->nnz * sizeof *ri);
  ancf_error e;
  if (ancf_assembly_static_jacobian(a, N_VGetArrayPointer(u), S->t,
                                    SUNSparseMatrix_Data(J), NULL,
                                    &e) != ANCF_OK) {
    if (!S->failed)
      *S->err = e;
    S->failed = 1;
    return 1;
  }
  return 0;
}

static void static_kinsol_message(int code, const char *module,
                                  const char *function, char *msg,
                                  void *user) {
  (void)code;
  (void)module;
  (void)function;
  (void)msg;
  (void)user; /* KINSOL's own messages are replaced by the engine's */
}

static const char *kinsol_reason(int flag) {
  switch (flag) {
  case KIN_LINESEARCH_NONCONV:
    return "the line search could not reduce the residual";
  case KIN_MAXITER_REACHED:
    return "Newton reached max_iterations";
  case KIN_MXNEWT_5X_EXCEEDED:
    return "five Newton steps in a row were too large";
  case KIN_LINESEARCH_BCFAIL:
    return "the line search kept failing its beta condition";
  case KIN_LSETUP_FAIL:
    return "the Jacobian could not be factored (singular tangent: a "
           "zero-stiffness mode. The beam has no torsional stiffness, so a "
           "curved beam held at one end turns freely about that end's "
           "tangent: for a planar problem fix the out-of-plane components, "
           "e.g. {type: fix, at: {where: {z: 0}}, components: [z, rx.z]}; a "
           "straight cable or flat membrane without tension is singular too: "
           "load it in its plane first)";
  case KIN_LSOLVE_FAIL:
    return "the linear solve failed";
  case KIN_SYSFUNC_FAIL:
  case KIN_REPTD_SYSFUNC_ERR:
  case KIN_FIRST_SYSFUNC_ERR:
    return "an element reached a degenerate state";
  default:
    return "KINSOL stopped";
  }
}

static int static_run_model(const ancf_model *m, const void *config,
                            ancf_output *out, ancf_run_stats *st,
                            ancf_error *err) {
  const static_config *c = config;
  int rc = ANCF_OK;
  SUNContext ctx = NULL;
  void *kin = NULL;
  N_Vector u = NULL, u_try = NULL, u_prev = NULL, uscale = NULL, fscale = NULL;
  SUNMatrix J = NULL;
  SUNLinearSolver LS = NULL;
  ancf_assembly *a = NULL;
  double *q = malloc((size_t)m->ncoord * sizeof *q);
  long newton_total = 0;
  static_run S;
  memset(&S, 0, sizeof S);
  ancf_error cb_err;
  cb_err.message[0] = '\0';
  S.err = &cb_err;
  if (!q)
    return ancf_fail(err, ANCF_ERR_MEMORY, "out of memory");
  if ((rc = ancf_assembly_create(m, &a, err)) != ANCF_OK)
    goto done;
  S.a = a;
  if (SUNContext_Create(NULL, &ctx) != 0) {
    rc = ancf_fail(err, ANCF_ERR_INTERNAL, "SUNContext_Create failed");
    goto done;
  }
  sunindextype n = (sunindextype)m->ndof;
  u = N_VNew_Serial(n, ctx);
  u_try = N_VNew_Serial(n, ctx);
  u_prev = N_VNew_Serial(n, ctx);
  uscale = N_VNew_Serial(n, ctx);
  fscale = N_VNew_Serial(n, ctx);
  J = SUNSparseMatrix(n, n, (sunindextype)a->nnz, CSC_MAT, ctx);
  if (!u || !u_try || !u_prev || !uscale || !fscale || !J) {
    rc = ancf_fail(err, ANCF_ERR_MEMORY, "out of memory for the solver");
    goto done;
  }
  LS = SUNLinSol_KLU(u, J, ctx);
  /* AMD, as our own KLU wrapper uses: SUNDIALS' default COLAMD gave 1.6x
   * the run time on the 16x24 pull-out (42 s -> 27 s, same iterates). */
  if (LS) SUNLinSol_KLUSetOrdering(LS, 0);
  kin = KINCreate(ctx);
  if (!LS || !kin || KINInit(kin, static_residual, u) != KIN_SUCCESS ||
      KINSetUserData(kin, &S) != KIN_SUCCESS ||
      KINSetLinearSolver(kin, LS, J) != KIN_SUCCESS ||
      KINSetJacFn(kin, static_jacobian) != KIN_SUCCESS) {
    rc = ancf_fail(err, ANCF_ERR_INTERNAL, "setting up KINSOL/KLU failed");
    goto done;
  }
  KINSetErrHandlerFn(kin, static_kinsol_message, NULL);
  KINSetFuncNormTol(kin, c->tolerance);
  KINSetScaledStepTol(kin, c->step_tolerance);
  KINSetNumMaxIters(kin, c->max_iterations);
  KINSetMaxSetupCalls(kin, 1);

  double L_ref = m->length_scale;
  double F_ref = ancf_assembly_load_scale(a, L_ref);
  {
    double *us = N_VGetArrayPointer(uscale), *fs = N_VGetArrayPointer(fscale);
    for (int d = 0; d < m->ndof; d++) {
      int coord = m->coord_of_dof[d];
      int is_pos = ancf_model_is_position(m, coord);
      us[d] = is_pos ? 1.0 / L_ref : 1.0;
      fs[d] = is_pos ? 1.0 / F_ref : 1.0 / (F_ref * L_ref);
    }
    /* Round-off floor of the residual: a strain is computed to an absolute
     * error ~ eps, so row i of R cannot be resolved below ~ eps K_ii s_i
     * (s_i = L_ref for positions, 1 for gradients; K at the reference). A
     * small load on a stiff structure (P = 1e-6 EA) would otherwise never
     * meet a load-relative tolerance. Rows are scaled by
     * 1 / (F_ref_i + floor_i / tolerance): converged means
     * |R_i| <= tolerance F_ref_i + floor_i. */
    double *K = malloc((size_t)a->nnz * sizeof *K);
    if (!K) {
      rc = ancf_fail(err, ANCF_ERR_MEMORY, "out of memory");
      goto done;
    }
    ancf_model_restrict(m, m->q_ref, N_VGetArrayPointer(u));
    if ((rc = ancf_assembly_static_jacobian(a, N_VGetArrayPointer(u), 0.0, K,
                                            NULL, err)) != ANCF_OK) {
      free(K);
      goto done;
    }
    for (int64_t col = 0; col < a->n; col++)
      for (int64_t p = a->colptr[col]; p < a->colptr[col + 1]; p++)
        if (a->rowind[p] == col) {
          double floor_i =
              1e3 * DBL_EPSILON * fabs(K[p]) / us[col];
          fs[col] = 1.0 / (1.0 / fs[col] + floor_i / c->tolerance);
        }
    free(K);
  }

  ancf_model_restrict(m, m->q_ref, N_VGetArrayPointer(u));
  N_VScale(1.0, u, u_prev);
  double lambda = 0.0, lambda_prev = 0.0, nominal = 1.0 / c->steps;
  double dl = nominal;
  int cutbacks = 0, retry_ls = 0;
  long step = 0;
  st->min_step = INFINITY;
  st->max_step = 0.0;
  ancf_model_expand(m, N_VGetArrayPointer(u), q);
  if ((rc = ancf_output_step(out, 0, 0.0, q, NULL, 0, err)) != ANCF_OK)
    goto done;
  while (lambda < 1.0 - 1e-14) {
    double target = lambda + dl;
    if (target > 1.0 - 1e-12 * nominal)
      target = 1.0;
    S.t = target;
    S.failed = 0;
    N_VScale(1.0, u, u_try);
    if (c->predictor == 1 && step > 0 && lambda > lambda_prev) {
      double s = (target - lambda) / (lambda - lambda_prev);
      N_VLinearSum(1.0 + s, u, -s, u_prev, u_try);
    }
    /* line_search auto: plain Newton first; a failed increment is retried
     * once with KINSOL's line search before it is halved. */
    int use_ls = c->line_search == 1 || (c->line_search == 2 && retry_ls);
    int flag = KINSol(kin, u_try, use_ls ? KIN_LINESEARCH : KIN_NONE, uscale,
                      fscale);
    long nni = 0;
    KINGetNumNonlinSolvIters(kin, &nni);
    newton_total += nni;
    double fnorm = 0.0;
    KINGetFuncNorm(kin, &fnorm);
    int ok = flag == KIN_SUCCESS || flag == KIN_INITIAL_GUESS_OK ||
             (flag == KIN_STEP_LT_STPTOL && fnorm <= 1e3 * c->tolerance);
    if (ok) {
      /* guard: a NaN must never be accepted as converged */
      const double *ut = N_VGetArrayPointer(u_try);
      for (int d = 0; d < m->ndof; d++)
        if (!isfinite(ut[d])) {
          ok = 0;
          break;
        }
    }
    if (ok) {
      N_VScale(1.0, u, u_prev);
      N_VScale(1.0, u_try, u);
      lambda_prev = lambda;
      st->min_step = fmin(st->min_step, target - lambda);
      st->max_step = fmax(st->max_step, target - lambda);
      lambda = target;
      step++;
      st->steps = step;
      st->t_reached = lambda;
      ancf_model_expand(m, N_VGetArrayPointer(u), q);
      if ((rc = ancf_output_step(out, step, lambda, q, NULL, (int)nni, err)) !=
          ANCF_OK)
        goto done;
      cutbacks = 0;
      retry_ls = 0;
      if (dl < nominal)
        dl = fmin(2.0 * dl, nominal);
    } else {
      st->failed_steps++;
      if (c->line_search == 2 && !retry_ls) {
        retry_ls = 1; /* same increment again, with the line search */
        continue;
      }
      retry_ls = 0;
      if (++cutbacks > c->max_cutbacks) {
        const char *why = S.failed ? cb_err.message : kinsol_reason(flag);
        rc = ancf_fail(err, ANCF_ERR_SOLVE,
                       "static solve stopped at load factor %.6g (last "
                       "converged; trying %.6g): %s (KINSOL flag %d, scaled "
                       "residual %.3g) after %d halvings of the increment. Try "
                       "more steps (--set solver.steps=...), more "
                       "max_cutbacks, or, if the load passed a limit point, "
                       "a smaller total load: load control cannot pass a "
                       "limit point",
                       lambda, target, why, flag, fnorm, c->max_cutbacks);
        goto done;
      }
      dl *= 0.5;
    }
  }
done:
  if (a)
    st->timings = a->timings;
  st->newton_iterations = newton_total;
  st->residual_evaluations = S.residuals;
  st->jacobian_evaluations = S.jacobians;
  if (kin)
    KINFree(&kin);
  if (LS)
    SUNLinSolFree(LS);
  if (J)
    SUNMatDestroy(J);
  N_VDestroy(u);
  N_VDestroy(u_try);
  N_VDestroy(u_prev);
  N_VDestroy(uscale);
  N_VDestroy(fscale);
  if (ctx)
    SUNContext_Free(&ctx);
  ancf_assembly_free(a);
  free(q);
  return rc;
}

const ancf_solver_type ancf_static_solver = {
    "static", 0, static_keys, static_configure, static_free_config,
    static_run_model};
