/* static_load.c - quasi-static load stepping with KINSOL (Newton with line
 * search) and KLU, `solver.type: static`.
 *
 * Solves R(u, lambda) = F(q) - Q(q, lambda) = 0 for lambda stepped from 0 to 1
 * in `steps` equal increments. Each KINSOL call is a full Newton method with
 * a fresh analytic Jacobian every iteration (KINSetMaxSetupCalls = 1) factored
 * by the back end of `solver.linear_solver` (sunlinsol_ancf.h: SUNDIALS'
 * KLU, or UMFPACK or CHOLMOD; `auto` takes CHOLMOD for shell meshes without
 * follower loads);
 * the pattern is fixed, so the symbolic analysis is done once.
 * A failed increment is halved and retried (at most `max_cutbacks` times in a
 * row); after a success the increment grows back (doubling) towards the
 * nominal one. KINSOL has no continuation: load control (`control: load`,
 * the default) stops at a limit point of the load or jumps it (the message
 * says so); `control: arc_length` (static_arc_length.c, its own
 * bordered Newton on the project's sparse solvers) follows the path through
 * limit points.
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
#include <sunmatrix/sunmatrix_sparse.h>

#include "engine/core/assembly.h"
#include "engine/linalg/sparse.h"
#include "engine/linalg/sunlinsol_ancf.h"
#include "engine/solvers/solver.h"
#include "engine/solvers/statics.h"

static const char *const static_keys[] = {
    "control", "steps", "max_cutbacks", "max_iterations", "tolerance",
    "step_tolerance", "line_search", "predictor", "arc_length",
    "arc_length_min", "arc_length_max", "arc_load_weight",
    "arc_target_iterations", "arc_max_steps", "end_load_factor",
    "joint_time", "inertia", NULL};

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
  static const char *const controls[] = {"load", "arc_length", NULL};
  ANCF_CALL(ancf_options_get_choice(o, "control", 0, controls, &c->control,
                                    err));
  /* arc length (dimensionless, static_arc_length.c): the default makes
   * the first increment 1/steps of the load on the linear path */
  ANCF_CALL(ancf_options_get_double(o, "arc_length", 1.0 / c->steps,
                                    1e-8, 100.0, &c->arc_length, err));
  ANCF_CALL(ancf_options_get_double(o, "arc_length_min", c->arc_length / 1024,
                                    1e-12, c->arc_length, &c->arc_length_min,
                                    err));
  ANCF_CALL(ancf_options_get_double(o, "arc_length_max", 4.0 * c->arc_length,
                                    c->arc_length, 1e4, &c->arc_length_max,
                                    err));
  ANCF_CALL(ancf_options_get_double(o, "arc_load_weight", 0.0, 0.0, 1e6,
                                    &c->arc_load_weight, err));
  ANCF_CALL(ancf_options_get_int(o, "arc_target_iterations", 5, 1, 100,
                                 &c->arc_target_iterations, err));
  ANCF_CALL(ancf_options_get_int(o, "arc_max_steps", 1000, 1, 100000000,
                                 &c->arc_max_steps, err));
  ANCF_CALL(ancf_options_get_double(o, "end_load_factor", 1.0, 1e-12, 1e12,
                                    &c->end_load_factor, err));
  ANCF_CALL(ancf_options_get_double(o, "joint_time", NAN, 0.0, 1e12,
                                    &c->joint_time, err));
  /* the stability check of every converged step (static_stability.c);
   * the choices in the order of enum ancf_inertia_method */
  static const char *const inertias[] = {"none", "ldlt", "shift_invert",
                                         "auto", NULL};
  ANCF_CALL(ancf_options_get_choice(o, "inertia", ANCF_INERTIA_AUTO,
                                    inertias, &c->inertia, err));
  return ancf_options_check_unused(o, static_keys, err);
}

static void static_free_config(void *config) { free(config); }

static int static_reports_inertia(const void *config) {
  return ((const static_config *)config)->inertia != ANCF_INERTIA_NONE;
}

typedef struct static_run {
  static_system sys;      /* the equations, with the joints if any         */
  double t;               /* load factor of the current solve              */
  ancf_error *err;        /* first element failure inside a callback        */
  int failed;
  long residuals, jacobians;
  ancf_solver_io *io;     /* polled for a signal inside KINSOL             */
} static_run;

static int static_residual(N_Vector u, N_Vector f, void *user) {
  static_run *S = user;
  S->residuals++;
  if (S->io && S->io->interrupted(S->io->ctx))
    return -1; /* a signal: unrecoverable, KINSol returns */
  ancf_error e;
  if (static_system_residual(&S->sys, N_VGetArrayPointer(u), S->t,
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
  const ancf_csc *A = &S->sys.pattern;
  /* SUNMatZero cleared the index arrays too: write the whole pattern. */
  sunindextype *cp = SUNSparseMatrix_IndexPointers(J);
  sunindextype *ri = SUNSparseMatrix_IndexValues(J);
  memcpy(cp, A->colptr, (size_t)(A->n + 1) * sizeof *cp);
  memcpy(ri, A->rowind, (size_t)A->nnz * sizeof *ri);
  ancf_error e;
  if (static_system_jacobian(&S->sys, N_VGetArrayPointer(u), S->t,
                             SUNSparseMatrix_Data(J), NULL, &e) != ANCF_OK) {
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

/* The linear solver of the system's Jacobian (the tangent, or with joints
 * the saddle-point matrix, which CHOLMOD cannot factor). */
static int static_linear_solver(static_system *sys, int linear_solver,
                                N_Vector u, SUNMatrix J, SUNContext ctx,
                                SUNLinearSolver *LS, int *timed,
                                ancf_error *err) {
  int kind;
  ANCF_CALL(ancf_lu_choose(&sys->pattern, linear_solver,
                           ancf_scene_unsymmetric_reason(sys->scene, 1),
                           &kind, err));
  return ancf_sunlinsol_create(&sys->pattern, kind, u, J, &sys->a->timings,
                               timed, ctx, LS, err);
}

/* 1 if a body of s deforms (a beam, cable or shell: its type has strains);
 * 0 for rigid bodies only. */
static int scene_has_flexible_body(const ancf_scene *s) {
  for (int b = 0; b < s->nbodies; b++)
    if (s->bodies[b].type && s->bodies[b].type->nstrains > 0)
      return 1;
  return 0;
}

static const char *kinsol_reason(int flag, const ancf_scene *s) {
  if (flag == KIN_LSETUP_FAIL && !scene_has_flexible_body(s))
    return "the Jacobian could not be factored (singular tangent: a "
           "zero-stiffness mode. The scene has rigid bodies only, and a "
           "rigid body's rotation that its joints leave free (about a "
           "revolute's axis, or any rotation at a spherical joint) has no "
           "stiffness: a mechanism has no static equilibrium to solve for. "
           "Hold each free rotation (a motor, a rotational spring, a "
           "boundary condition), or let it move: a dynamic solver from the "
           "reference state, without initial_state: static)";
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

/* The SUNDIALS objects of a load-stepping run and its state. */
typedef struct static_kinsol {
  SUNContext ctx;
  void *kin;
  N_Vector u, u_try, u_prev, uscale, fscale;
  SUNMatrix J;
  SUNLinearSolver LS;
  int lin_timed;     /* LS is the project's LU (timed), not SUNDIALS' KLU  */
  static_run S;      /* the callbacks' data                               */
  static_stability stab; /* the inertia of converged states              */
  ancf_error cb_err; /* the first element failure inside a callback        */
  double *q;         /* [ncoord] output scratch                           */
} static_kinsol;

static void static_kinsol_free(static_kinsol *K) {
  if (K->kin)
    KINFree(&K->kin);
  if (K->LS)
    SUNLinSolFree(K->LS);
  if (K->J)
    SUNMatDestroy(K->J);
  N_VDestroy(K->u);
  N_VDestroy(K->u_try);
  N_VDestroy(K->u_prev);
  N_VDestroy(K->uscale);
  N_VDestroy(K->fscale);
  if (K->ctx)
    SUNContext_Free(&K->ctx);
  static_stability_free(&K->stab);
  static_system_free(&K->S.sys);
  free(K->q);
}

/* Assembly, vectors, the linear solver (SUNDIALS' KLU, or UMFPACK /
 * CHOLMOD behind its interface, sunlinsol_ancf.h), KINSOL and the scales. */
static int static_kinsol_setup(static_kinsol *K, const ancf_scene *m,
                               const static_config *c,
                               const ancf_numerics *num, ancf_error *err) {
  K->cb_err.message[0] = '\0';
  K->S.err = &K->cb_err;
  K->q = malloc((size_t)m->ncoord * sizeof *K->q);
  if (!K->q)
    return ancf_fail(err, ANCF_ERR_MEMORY, "out of memory");
  ANCF_CALL(static_system_create(&K->S.sys, m, num, c->joint_time, err));
  if (SUNContext_Create(NULL, &K->ctx) != 0)
    return ancf_fail(err, ANCF_ERR_INTERNAL, "SUNContext_Create failed");
  sunindextype n = (sunindextype)K->S.sys.N;
  K->u = N_VNew_Serial(n, K->ctx);
  K->u_try = N_VNew_Serial(n, K->ctx);
  K->u_prev = N_VNew_Serial(n, K->ctx);
  K->uscale = N_VNew_Serial(n, K->ctx);
  K->fscale = N_VNew_Serial(n, K->ctx);
  K->J = SUNSparseMatrix(n, n, (sunindextype)K->S.sys.pattern.nnz, CSC_MAT,
                         K->ctx);
  if (!K->u || !K->u_try || !K->u_prev || !K->uscale || !K->fscale || !K->J)
    return ancf_fail(err, ANCF_ERR_MEMORY, "out of memory for the solver");
  ANCF_CALL(static_linear_solver(&K->S.sys, num->linear_solver, K->u, K->J,
                                 K->ctx, &K->LS, &K->lin_timed, err));
  K->kin = KINCreate(K->ctx);
  if (!K->LS || !K->kin ||
      KINInit(K->kin, static_residual, K->u) != KIN_SUCCESS ||
      KINSetUserData(K->kin, &K->S) != KIN_SUCCESS ||
      KINSetLinearSolver(K->kin, K->LS, K->J) != KIN_SUCCESS ||
      KINSetJacFn(K->kin, static_jacobian) != KIN_SUCCESS)
    return ancf_fail(err, ANCF_ERR_INTERNAL, "setting up KINSOL failed");
  KINSetErrHandlerFn(K->kin, static_kinsol_message, NULL);
  KINSetFuncNormTol(K->kin, c->tolerance);
  KINSetScaledStepTol(K->kin, c->step_tolerance);
  KINSetNumMaxIters(K->kin, c->max_iterations);
  KINSetMaxSetupCalls(K->kin, 1);
  return static_scales(&K->S.sys, c->tolerance, N_VGetArrayPointer(K->uscale),
                       N_VGetArrayPointer(K->fscale), N_VGetArrayPointer(K->u),
                       err);
}

/* One KINSOL solve at load factor target from u_try; *nni its iterations,
 * *fnorm its scaled residual. Returns 1 if it converged to a finite state:
 * KINSOL's successes, or a step below step_tolerance with the residual
 * within 1e3 x tolerance (a round-off floor). */
static int static_solve(static_kinsol *K, const static_config *c, int use_ls,
                        int *flag, long *nni, double *fnorm) {
  *flag = KINSol(K->kin, K->u_try, use_ls ? KIN_LINESEARCH : KIN_NONE,
                 K->uscale, K->fscale);
  *nni = 0;
  KINGetNumNonlinSolvIters(K->kin, nni);
  *fnorm = 0.0;
  KINGetFuncNorm(K->kin, fnorm);
  int ok = *flag == KIN_SUCCESS || *flag == KIN_INITIAL_GUESS_OK ||
           (*flag == KIN_STEP_LT_STPTOL && *fnorm <= 1e3 * c->tolerance);
  /* guard: a NaN must never be accepted as converged */
  const double *ut = N_VGetArrayPointer(K->u_try);
  for (int d = 0; ok && d < K->S.sys.N; d++)
    if (!isfinite(ut[d]))
      ok = 0;
  return ok;
}

/* Why the increments were halved max_cutbacks times, and what to try. */
static int static_fail(static_kinsol *K, const static_config *c,
                       double lambda, double target, int flag, double fnorm,
                       ancf_error *err) {
  const char *why = K->S.failed ? K->cb_err.message
                                   : kinsol_reason(flag, K->S.sys.scene);
  char lin_why[ANCF_ERROR_MESSAGE_SIZE + 32];
  if (!K->S.failed && (flag == KIN_LSETUP_FAIL || flag == KIN_LSOLVE_FAIL) &&
      ancf_sunlinsol_message(K->LS)[0]) {
    snprintf(lin_why, sizeof lin_why, "%s; %s", why,
             ancf_sunlinsol_message(K->LS));
    why = lin_why;
  }
  /* A residual that stalls far below the load but above the tolerance is
   * a round-off floor of an ill-conditioned tangent, not a limit point:
   * measured on the semicircular shell at t/R = 1e-4, which stalls at
   * 3.2e-6 with tolerance 1e-10 and converges with 1e-7
   * (cases/extreme/thin_shell_roll_up.yaml). A tangent that could not be
   * factored at all is explained by kinsol_reason (a zero-stiffness mode),
   * not by this. */
  int stalled = !K->S.failed && fnorm < 1e-3 && flag != KIN_LSETUP_FAIL;
  return ancf_fail(err, ANCF_ERR_SOLVE,
                   "static solve stopped at load factor %.6g (last "
                   "converged; trying %.6g): %s (KINSOL flag %d, scaled "
                   "residual %.3g) after %d halvings of the increment. %s"
                   "Try more steps (--set solver.steps=...), more "
                   "max_cutbacks, or, if the load passed a limit point, a "
                   "smaller total load or solver.control: arc_length: load "
                   "control cannot pass a limit point",
                   lambda, target, why, flag, fnorm, c->max_cutbacks,
                   stalled ? "The residual stalled far below the load "
                             "scale: the tangent is probably "
                             "ill-conditioned (very thin shell, large "
                             "stiffness ratio: try a looser "
                             "solver.tolerance, e.g. 1e-7) or there is no "
                             "equilibrium nearby (e.g. a curved beam bent "
                             "straight: its energy has a kink there). "
                           : "");
}

/* The increments from lambda = 0 to 1, each a KINSOL solve; a failed one
 * is retried with the line search (line_search: auto), then halved. */
static int static_step_load(static_kinsol *K, const ancf_scene *m,
                            const static_config *c, ancf_solver_io *io,
                            ancf_run_stats *st, long *newton_total,
                            ancf_error *err) {
  double lambda = 0.0, lambda_prev = 0.0, nominal = 1.0 / c->steps;
  double dl = nominal;
  int cutbacks = 0, retry_ls = 0;
  long step = 0;
  while (lambda < 1.0 - 1e-14) {
    double target = lambda + dl;
    if (target > 1.0 - 1e-12 * nominal)
      target = 1.0;
    K->S.t = target;
    K->S.failed = 0;
    N_VScale(1.0, K->u, K->u_try);
    if (c->predictor == 1 && step > 0 && lambda > lambda_prev) {
      double s = (target - lambda) / (lambda - lambda_prev);
      N_VLinearSum(1.0 + s, K->u, -s, K->u_prev, K->u_try);
    }
    /* line_search auto: plain Newton first; a failed increment is retried
     * once with KINSOL's line search before it is halved. */
    int use_ls = c->line_search == 1 || (c->line_search == 2 && retry_ls);
    int flag;
    long nni;
    double fnorm;
    K->S.io = io;
    int ok = static_solve(K, c, use_ls, &flag, &nni, &fnorm);
    *newton_total += nni;
    if (!ok && io->interrupted(io->ctx))
      return ancf_fail(err, ANCF_ERR_SOLVE,
                       "interrupted (%s) at load factor %.6g, inside the "
                       "increment to %.6g: the converged increments are "
                       "written",
                       io->interrupt_name(io->ctx), lambda, target);
    if (ok) {
      N_VScale(1.0, K->u, K->u_prev);
      N_VScale(1.0, K->u_try, K->u);
      lambda_prev = lambda;
      st->min_step = fmin(st->min_step, target - lambda);
      st->max_step = fmax(st->max_step, target - lambda);
      lambda = target;
      step++;
      st->steps = step;
      st->t_reached = lambda;
      const double *y = N_VGetArrayPointer(K->u);
      ancf_scene_expand(m, y, K->q);
      /* its tangent, before the contact state moves on */
      ANCF_CALL(static_stability_report(&K->stab, &K->S.sys, y, lambda, NULL,
                                        step, io, err));
      /* contact: friction carries its tangential state from load step to
       * load step (the anchors of the converged state) */
      ANCF_CALL(ancf_assembly_commit(K->S.sys.a, y, NULL, lambda, err));
      ANCF_CALL(io->step(io->ctx, step, lambda, K->q, NULL,
                         static_system_multipliers(&K->S.sys, y), NULL,
                         (int)nni, err));
      cutbacks = 0;
      retry_ls = 0;
      if (dl < nominal)
        dl = fmin(2.0 * dl, nominal);
      continue;
    }
    st->failed_steps++;
    if (c->line_search == 2 && !retry_ls) {
      retry_ls = 1; /* same increment again, with the line search */
      continue;
    }
    retry_ls = 0;
    if (++cutbacks > c->max_cutbacks)
      return static_fail(K, c, lambda, target, flag, fnorm, err);
    dl *= 0.5;
  }
  return ANCF_OK;
}

static int static_run_model(const ancf_scene *m, const void *config,
                            const ancf_numerics *num, ancf_solver_io *io,
                            ancf_run_stats *st, ancf_error *err) {
  const static_config *c = config;
  if (c->control == 1)
    return static_run_arc_length(m, c, num, io, st, err);
  io->begin(io->ctx, 1.0, 1);
  static_kinsol K;
  memset(&K, 0, sizeof K);
  long newton_total = 0;
  int rc = static_kinsol_setup(&K, m, c, num, err);
  if (rc == ANCF_OK)
    rc = static_stability_create(&K.stab, &K.S.sys, c->inertia, io, err);
  if (rc == ANCF_OK) {
    double *y = N_VGetArrayPointer(K.u);
    N_VConst(0.0, K.u); /* multipliers start at 0 */
    ancf_scene_restrict(m, m->q_ref, y);
    N_VScale(1.0, K.u, K.u_prev);
    st->min_step = INFINITY;
    st->max_step = 0.0;
    st->multipliers = K.S.sys.nm;
    ancf_scene_expand(m, y, K.q);
    rc = static_stability_report(&K.stab, &K.S.sys, y, 0.0, NULL, 0, io,
                                 err);
  }
  if (rc == ANCF_OK) {
    const double *y = N_VGetArrayPointer(K.u);
    rc = io->step(io->ctx, 0, 0.0, K.q, NULL,
                  static_system_multipliers(&K.S.sys, y), NULL, 0, err);
  }
  if (rc == ANCF_OK)
    rc = static_step_load(&K, m, c, io, st, &newton_total, err);
  if (K.S.sys.a) {
    st->timings = K.S.sys.a->timings;
    st->timings.linear_timed = K.lin_timed;
  }
  /* full Newton (KINSetMaxSetupCalls = 1): one factorization per Jacobian */
  st->factorizations = K.S.jacobians;
  st->newton_iterations = newton_total;
  st->residual_evaluations = K.S.residuals;
  st->jacobian_evaluations = K.S.jacobians;
  static_kinsol_free(&K);
  return rc;
}

const ancf_solver_type ancf_static_solver = {
    .name = "static",
    .flags = ANCF_SOLVER_HANDLES_JOINTS | ANCF_SOLVER_MULTIPLIERS_IN_MATRIX |
             ANCF_SOLVER_HANDLES_CONTACT | ANCF_SOLVER_REPORTS_INERTIA,
    /* 60 of the 120 bytes per entry: the inertia check's own factor of the
     * tangent (static_stability.c; measured on the 24x36 pull-out
     * cylinder, peak 116 -> 156 MiB with it) */
    .memory_per_entry = 120.0,
    .memory_per_coordinate = 128.0,
    .option_keys = static_keys,
    .configure = static_configure,
    .free_config = static_free_config,
    .run = static_run_model,
    .bench_sweep = NULL,
    .bench_reference = NULL,
    .reports_inertia = static_reports_inertia};
