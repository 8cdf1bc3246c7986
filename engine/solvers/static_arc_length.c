/* static_arc_length.c - `solver.type: static` with `control: arc_length`:
 * continuation past limit points of the load (Riks 1979; Crisfield 1981,
 * "A fast incremental/iterative solution procedure that handles
 * snap-through", Comput Struct 13:55-62). The load factor lambda becomes an
 * unknown and each increment (Du, Dl) from the last converged state is held
 * on the sphere
 *   g(Du, Dl) = |Du|_A^2 + psi^2 Dl^2 - Ds^2 = 0,                      (A1)
 *   |x|_A^2 = sum_d (s_d x_d)^2 / u_ref^2,
 * s_d = 1/L_ref for a position and 1 for a gradient (the KINSOL unknown
 * scale of static_load.c), u_ref = |K0^-1 dQ/dlambda|_s the response of the linear
 * (reference) tangent to the whole load, so that Ds is dimensionless: on
 * the linear path |Du|_A = Dl. psi = arc_load_weight (0, the default: the
 * cylindrical arc length, displacements only, Crisfield's choice for
 * structures; measured on the 8x12 pull-out cylinder, psi = 0.1 and 1 let
 * the increments step over its shallow limit point, where the load drops
 * by ~0.4% of Pmax, and psi = 0 resolves it).
 *
 * Newton on the bordered system R(u, lambda) = 0, g = 0 (consistently
 * linearised, so quadratic convergence and no root selection):
 *   [K      -q    ] [du]    [R]      K = dR/du, q = dQ/dlambda = -dR/dlambda
 *   [2 A Du  2psi^2Dl] [dl] = -[g],                                     (A2)
 * solved by bordering with one KLU factorization of K and two solves,
 *   K du_R = -R,  K du_F = q,  dl = -(g + 2 A Du . du_R) / (2 A Du . du_F
 *   + 2 psi^2 Dl),  du = du_R + dl du_F                                 (A3)
 * (A = diag(s_d^2)/u_ref^2). q is a central difference of R in lambda
 * (exact for linear ramps up to round-off), so every load kind and ramp
 * works. Predictor: the tangent du_t = K^-1 q at the converged state,
 * Dl = +-Ds / sqrt(|du_t|_A^2 + psi^2), Du = Dl du_t, the sign that keeps
 * the direction of the previous increment (positive A-product with it;
 * Feng, Peric, Owen 1996): at a limit point du_t turns round and the sign
 * of Dl flips, which is how the load factor comes down again. Step size:
 * Ds *= sqrt(arc_target_iterations / iterations), by at most 2x up or down,
 * within [arc_length_min, arc_length_max]; a failed increment is retried
 * from the same state with Ds halved (the predictor direction is kept).
 * Converged: scaled residual <= tolerance, or stalled at round-off
 * (arc_converged); an attempt whose residual grows tenfold over the
 * predictor's is rejected (arc_correct).
 * Stop: when lambda passes end_load_factor on the way up, the state is
 * re-solved at exactly that load factor (load control from the linear
 * interpolation of the increment) and written as the last step; or at
 * arc_max_steps (an error: the end was not reached). probes.csv has one row
 * per converged increment, its t column the load factor, which may go down.
 *
 * One increment is the phases arc_predictor (tangent at the converged
 * state), arc_correct (Newton on the bordered system for one arc length),
 * arc_land (the last increment onto end_load_factor) and arc_accept. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "engine/core/assembly.h"
#include "engine/linalg/sparse.h"
#include "engine/solvers/statics.h"


typedef struct arc_run {
  const ancf_scene *m;
  const static_config *c;
  ancf_solver_io *io;
  ancf_run_stats *st;
  static_system sys; /* the equations (with the joints' rows if any)     */
  static_stability stab; /* the inertia of converged states              */
  ancf_lu *klu; /* its own LU (solver.linear_solver): the bordered solves */
  int n, N;     /* free coordinates (the arc's space), unknowns [u, mu]  */
  double *K;    /* [pattern nnz] the Jacobian of the system              */
  double *R, *Rp, *q, *w, *fs, *us;
  double *work; /* [10 N]: the vectors below and R, Rp, q (size N; the
                   arc length measures their first n entries)            */
  double *u, *u_try, *Du, *Du_prev, *du_t, *du_R, *du_F;
  double *q_full; /* [ncoord] output scratch                              */
  long residuals, jacobians, newton_total;
  /* the path so far */
  double lambda, ds, Dl_prev, psi2;
  int have_prev, tangent_valid, cutbacks, turns;
  long step;
} arc_run;

static double arc_dot(const arc_run *S, const double *x, const double *y) {
  double d = 0.0;
  for (int i = 0; i < S->n; i++)
    d += S->w[i] * x[i] * y[i];
  return d;
}

static double arc_residual_norm(const arc_run *S) {
  double r = 0.0;
  for (int i = 0; i < S->N; i++) {
    double v = fabs(S->fs[i] * S->R[i]);
    if (!(v <= r)) /* a NaN wins */
      r = v;
  }
  return r;
}

/* S->q = dQ/dlambda = -dR/dlambda at (u, lambda), central difference. */
static int arc_load_vector(arc_run *S, const double *u, double lambda,
                           ancf_error *err) {
  const double h = 1e-6;
  S->residuals += 2;
  ANCF_CALL(static_system_residual(&S->sys, u, lambda - h, S->Rp, err));
  ANCF_CALL(static_system_residual(&S->sys, u, lambda + h, S->q, err));
  for (int i = 0; i < S->N; i++)
    S->q[i] = (S->Rp[i] - S->q[i]) / (2.0 * h);
  return ANCF_OK;
}

/* K and R at (u, lambda). */
static int arc_tangent(arc_run *S, const double *u, double lambda,
                       ancf_error *err) {
  S->jacobians++;
  S->residuals++;
  return static_system_jacobian(&S->sys, u, lambda, S->K, S->R, err);
}

static int arc_all_finite(const double *x, int n) {
  for (int i = 0; i < n; i++)
    if (!isfinite(x[i]))
      return 0;
  return 1;
}

/* Converged: the scaled residual meets the tolerance, or it has stalled at
 * its round-off level (within 1e3 x tolerance, and less than halved by the
 * last Newton step, where quadratic convergence would have gained orders of
 * magnitude) - the counterpart of KINSOL's accepted KIN_STEP_LT_STPTOL in
 * load control. Measured on the 10x3 parallelogram plate: the residual sat
 * at 1e-10 ... 3.6e-10 for 30 iterations with tolerance 1e-10. */
static int arc_converged(const static_config *c, int it, double rn,
                         double rn_prev) {
  return rn <= c->tolerance ||
         (it > 0 && rn <= 1e3 * c->tolerance && rn > 0.5 * rn_prev);
}

/* Newton at a fixed load factor from u (landing on end_load_factor). */
static int arc_land(arc_run *S, const static_config *c, double *u,
                    double lambda, double *du, int *iterations,
                    ancf_error *err) {
  double rn_prev = INFINITY;
  for (int it = 0; it <= c->max_iterations; it++) {
    ANCF_CALL(arc_tangent(S, u, lambda, err));
    double rn = arc_residual_norm(S);
    if (arc_converged(c, it, rn, rn_prev)) {
      *iterations = it;
      return ANCF_OK;
    }
    rn_prev = rn;
    if (it == c->max_iterations)
      break;
    ANCF_CALL(ancf_lu_factor(S->klu, S->K, err));
    for (int i = 0; i < S->N; i++)
      du[i] = -S->R[i];
    ANCF_CALL(ancf_lu_solve(S->klu, du, err));
    for (int i = 0; i < S->N; i++)
      u[i] += du[i];
    if (!arc_all_finite(u, S->N))
      break;
  }
  return ancf_fail(err, ANCF_ERR_SOLVE,
                   "Newton at the end load factor did not converge");
}

static void arc_free(arc_run *S) {
  if (S->sys.a) {
    S->st->timings = S->sys.a->timings;
    S->st->timings.linear_timed = 1; /* its own LU, timed (not SUNDIALS') */
  }
  S->st->newton_iterations = S->newton_total;
  S->st->residual_evaluations = S->residuals;
  S->st->jacobian_evaluations = S->jacobians;
  if (S->klu)
    S->st->factorizations = ancf_lu_factorizations(S->klu);
  ancf_lu_free(S->klu);
  static_stability_free(&S->stab);
  static_system_free(&S->sys);
  free(S->K);
  free(S->fs);
  free(S->w);
  free(S->work);
  free(S->us);
  free(S->q_full);
}

/* The system (static_system.c), work space, scales and the LU of its
 * Jacobian. */
static int arc_setup(arc_run *S, const ancf_numerics *num, ancf_error *err) {
  const ancf_scene *m = S->m;
  ANCF_CALL(static_system_create(&S->sys, m, num, S->c->joint_time, err));
  int n = S->n = S->sys.n, N = S->N = S->sys.N;
  S->q_full = malloc((size_t)m->ncoord * sizeof *S->q_full);
  S->us = malloc((size_t)N * sizeof *S->us);
  S->work = calloc((size_t)N * 10 + 1, sizeof *S->work);
  S->fs = malloc((size_t)N * sizeof *S->fs);
  S->w = malloc((size_t)n * sizeof *S->w);
  S->K = malloc(((size_t)S->sys.pattern.nnz + 1) * sizeof *S->K);
  if (!S->q_full || !S->us || !S->work || !S->fs || !S->w || !S->K)
    return ancf_fail(err, ANCF_ERR_MEMORY, "out of memory");
  double *wk = S->work;
  S->u = wk;
  S->u_try = wk + N;
  S->Du = wk + 2 * N;
  S->Du_prev = wk + 3 * N;
  S->du_t = wk + 4 * N;
  S->du_R = wk + 5 * N;
  S->du_F = wk + 6 * N;
  S->R = wk + 7 * N;
  S->Rp = wk + 8 * N;
  S->q = wk + 9 * N;
  ANCF_CALL(static_scales(&S->sys, S->c->tolerance, S->us, S->fs, S->u, err));
  ANCF_CALL(static_stability_create(&S->stab, &S->sys, S->c->inertia, S->io,
                                    err));
  int kind;
  ANCF_CALL(ancf_lu_choose(&S->sys.pattern, num->linear_solver,
                           ancf_scene_unsymmetric_reason(m, 1), &kind, err));
  return ancf_lu_create(&S->sys.pattern, kind, &S->sys.a->timings, &S->klu,
                        err);
}

/* u_ref, the response of the reference tangent to the whole load (A1),
 * and the weights w of the A-norm. */
static int arc_reference(arc_run *S, ancf_error *err) {
  int n = S->n;
  ANCF_CALL(arc_tangent(S, S->u, 0.0, err));
  ANCF_CALL(arc_load_vector(S, S->u, 0.0, err));
  if (ancf_lu_factor(S->klu, S->K, err) != ANCF_OK) {
    ancf_error why = *err; /* not err->message itself: it is overwritten */
    return ancf_fail(err, ANCF_ERR_SOLVE,
                     "arc length: the tangent at the reference state is "
                     "singular (%s): a zero-stiffness mode; fix it with "
                     "boundary conditions",
                     why.message);
  }
  memcpy(S->du_t, S->q, (size_t)S->N * sizeof *S->du_t);
  ANCF_CALL(ancf_lu_solve(S->klu, S->du_t, err));
  double u_ref = 0.0;
  for (int i = 0; i < n; i++)
    u_ref += S->us[i] * S->us[i] * S->du_t[i] * S->du_t[i];
  u_ref = sqrt(u_ref);
  if (!(u_ref > 0.0) || !isfinite(u_ref))
    return ancf_fail(err, ANCF_ERR_INPUT,
                     "arc length needs a load that moves the structure (the "
                     "linear response to the load at factor 1 is %g)",
                     u_ref);
  for (int i = 0; i < n; i++)
    S->w[i] = S->us[i] * S->us[i] / (u_ref * u_ref);
  return ANCF_OK;
}

/* Predictor: the tangent du_t = K^-1 q at the converged state (S->K holds
 * K there: the converged iterate's tangent, assembled by its check). */
static int arc_predictor(arc_run *S, ancf_error *err) {
  if (S->tangent_valid)
    return ANCF_OK;
  ancf_error step_err;
  if (ancf_lu_factor(S->klu, S->K, &step_err) != ANCF_OK)
    return ancf_fail(err, ANCF_ERR_SOLVE,
                     "arc length: the tangent at load factor %.6g is "
                     "singular (%s): the path meets a bifurcation or the "
                     "step landed on a limit point; try another arc_length",
                     S->lambda, step_err.message);
  ANCF_CALL(arc_load_vector(S, S->u, S->lambda, err));
  memcpy(S->du_t, S->q, (size_t)S->N * sizeof *S->du_t);
  ANCF_CALL(ancf_lu_solve(S->klu, S->du_t, err));
  S->tangent_valid = 1;
  return ANCF_OK;
}

/* One attempt at arc length ds in direction sign: the predictor step, then
 * Newton on the bordered system (A2) by (A3). Returns 1 if converged (then
 * *lam_try, *Dl, *iterations), 0 with *why otherwise. */
static int arc_correct(arc_run *S, double sign, double nt2, double *lam_try,
                       double *Dl_out, int *iterations, const char **why,
                       ancf_error *step_err) {
  const static_config *c = S->c;
  int n = S->N; /* all unknowns move; the arc measures the first S->n */
  double Dl = sign * S->ds / sqrt(nt2 + S->psi2);
  for (int i = 0; i < n; i++) {
    S->Du[i] = Dl * S->du_t[i];
    S->u_try[i] = S->u[i] + S->Du[i];
  }
  *lam_try = S->lambda + Dl;
  *why = "Newton reached max_iterations";
  step_err->message[0] = '\0';
  double rn_prev = INFINITY, rn_first = INFINITY;
  for (int it = 0;; it++) {
    if (S->io->interrupted(S->io->ctx)) {
      *why = "interrupted";
      return 0; /* arc_increment stops the run */
    }
    if (arc_tangent(S, S->u_try, *lam_try, step_err) != ANCF_OK) {
      *why = step_err->message;
      return 0;
    }
    double rn = arc_residual_norm(S);
    if (arc_converged(c, it, rn, rn_prev)) {
      *iterations = it;
      *Dl_out = Dl;
      return 1;
    }
    if (it == 0)
      rn_first = rn;
    rn_prev = rn;
    /* a corrector whose residual grows tenfold over the predictor's is
     * leaving the branch: measured on the strip roll-up (end moment,
     * psi = 0, first arc length 0.1), the load factor iterates swung
     * 0.1 -> 158 -> -109 ... and converged to a spurious equilibrium off
     * the path (tip 6% of L from the closed form); rejecting such an
     * attempt (arc length halved) keeps it on the path */
    if (it > 0 && rn > 10.0 * rn_first) {
      *why = "Newton diverged (the residual grew tenfold over the "
             "predictor's; for large rotations try arc_load_weight 0.3 "
             "... 1)";
      return 0;
    }
    if (it == c->max_iterations || !isfinite(rn)) {
      if (!isfinite(rn))
        *why = "the residual is not finite";
      return 0;
    }
    if (ancf_lu_factor(S->klu, S->K, step_err) != ANCF_OK ||
        arc_load_vector(S, S->u_try, *lam_try, step_err) != ANCF_OK) {
      *why = step_err->message;
      return 0;
    }
    for (int i = 0; i < n; i++) {
      S->du_R[i] = -S->R[i];
      S->du_F[i] = S->q[i];
    }
    if (ancf_lu_solve(S->klu, S->du_R, step_err) != ANCF_OK ||
        ancf_lu_solve(S->klu, S->du_F, step_err) != ANCF_OK) {
      *why = step_err->message;
      return 0;
    }
    double g = arc_dot(S, S->Du, S->Du) + S->psi2 * Dl * Dl - S->ds * S->ds;
    double denom = 2.0 * arc_dot(S, S->Du, S->du_F) + 2.0 * S->psi2 * Dl;
    double dl = -(g + 2.0 * arc_dot(S, S->Du, S->du_R)) / denom; /* (A3) */
    if (!isfinite(dl)) {
      *why = "the bordered system is singular";
      return 0;
    }
    for (int i = 0; i < n; i++) {
      double d = S->du_R[i] + dl * S->du_F[i];
      S->Du[i] += d;
      S->u_try[i] += d;
    }
    Dl += dl;
    *lam_try += dl;
    S->newton_total++;
  }
}

/* A converged increment that passes end_load_factor on the way up is
 * re-solved there (load control from the linear interpolation): returns
 * 1 if it landed, 0 if not passing, -1 if the landing failed (*why). */
static int arc_try_land(arc_run *S, double *lam_try, int *iterations,
                        const char **why, ancf_error *step_err) {
  const double lambda_end = S->c->end_load_factor;
  if (!(S->lambda < lambda_end && *lam_try >= lambda_end))
    return 0;
  double s = (lambda_end - S->lambda) / (*lam_try - S->lambda);
  for (int i = 0; i < S->N; i++)
    S->u_try[i] = S->u[i] + s * S->Du[i];
  int land_it = 0;
  if (arc_land(S, S->c, S->u_try, lambda_end, S->du_R, &land_it, step_err) !=
      ANCF_OK) {
    *why = step_err->message;
    return -1;
  }
  *lam_try = lambda_end;
  *iterations += land_it;
  S->newton_total += land_it;
  return 1;
}

/* The converged increment becomes the state; output row; next arc length. */
static int arc_accept(arc_run *S, double lam_try, double Dl, int iterations,
                      ancf_error *err) {
  ancf_run_stats *st = S->st;
  if (S->have_prev && (Dl > 0.0) != (S->Dl_prev > 0.0))
    S->turns++;
  st->min_step = fmin(st->min_step, S->ds);
  st->max_step = fmax(st->max_step, S->ds);
  memcpy(S->Du_prev, S->Du, (size_t)S->N * sizeof *S->Du);
  S->Dl_prev = Dl;
  S->have_prev = 1;
  memcpy(S->u, S->u_try, (size_t)S->N * sizeof *S->u);
  S->lambda = lam_try;
  S->step++;
  st->steps = S->step;
  st->t_reached = S->lambda;
  ancf_scene_expand(S->m, S->u, S->q_full);
  /* its tangent (S->K: assembled by the convergence test at this state),
   * before the contact state moves on */
  ANCF_CALL(static_stability_report(&S->stab, &S->sys, S->u, S->lambda, S->K,
                                    S->step, S->io, err));
  /* contact: the friction anchors of the converged point of the path */
  ANCF_CALL(ancf_assembly_commit(S->sys.a, S->u, NULL, S->lambda, err));
  return S->io->step(S->io->ctx, S->step, S->lambda, S->q_full, NULL,
                     static_system_multipliers(&S->sys, S->u), NULL,
                     iterations, err);
}

/* One increment: predictor, attempts with the arc length halved until one
 * converges (or max_cutbacks / arc_length_min), accept; *landed once the
 * end load factor is reached. */
static int arc_increment(arc_run *S, int *landed, ancf_error *err) {
  const static_config *c = S->c;
  ANCF_CALL(arc_predictor(S, err));
  double nt2 = arc_dot(S, S->du_t, S->du_t);
  double sign = 1.0;
  if (S->have_prev)
    sign = arc_dot(S, S->Du_prev, S->du_t) + S->psi2 * S->Dl_prev >= 0.0
               ? 1.0
               : -1.0;
  double lam_try = S->lambda, Dl = 0.0;
  int iterations = 0;
  ancf_error step_err;
  *landed = 0;
  for (;;) {
    const char *why = "";
    int converged = arc_correct(S, sign, nt2, &lam_try, &Dl, &iterations,
                                &why, &step_err);
    if (converged) {
      int land = arc_try_land(S, &lam_try, &iterations, &why, &step_err);
      *landed = land == 1;
      converged = land >= 0;
    }
    if (converged)
      break;
    if (S->io->interrupted(S->io->ctx))
      return ancf_fail(err, ANCF_ERR_SOLVE,
                       "interrupted (%s) at load factor %.6g (step %ld), "
                       "inside the next increment: the converged increments "
                       "are written",
                       S->io->interrupt_name(S->io->ctx), S->lambda, S->step);
    S->st->failed_steps++;
    S->st->convergence_failures++;
    S->ds *= 0.5;
    if (++S->cutbacks > c->max_cutbacks || S->ds < c->arc_length_min)
      return ancf_fail(err, ANCF_ERR_SOLVE,
                       "arc length stopped at load factor %.6g (step %ld, "
                       "last converged): %s; the arc length was halved to "
                       "%.3g (arc_length_min %.3g, %d halvings in a row, "
                       "max_cutbacks %d). Try a smaller arc_length or "
                       "arc_length_max, more max_iterations, or a smaller "
                       "arc_length_min",
                       S->lambda, S->step, why, S->ds, c->arc_length_min,
                       S->cutbacks, c->max_cutbacks);
    /* retry from u with the same predictor direction du_t */
  }
  ANCF_CALL(arc_accept(S, lam_try, Dl, iterations, err));
  if (*landed)
    return ANCF_OK;
  S->cutbacks = 0;
  S->tangent_valid = 0; /* K holds the converged state's values */
  double f = sqrt((double)c->arc_target_iterations /
                  (double)(iterations > 0 ? iterations : 1));
  f = fmin(2.0, fmax(0.5, f));
  S->ds = fmin(c->arc_length_max, fmax(c->arc_length_min, S->ds * f));
  return ANCF_OK;
}

int static_run_arc_length(const ancf_scene *m, const static_config *c,
                          const ancf_numerics *num, ancf_solver_io *io,
                          ancf_run_stats *st, ancf_error *err) {
  arc_run S;
  memset(&S, 0, sizeof S);
  S.m = m;
  S.c = c;
  S.io = io;
  S.st = st;
  /* the load factor may go down: outputs index by increment */
  io->begin(io->ctx, c->end_load_factor, 0);
  int rc = arc_setup(&S, num, err);
  if (rc == ANCF_OK) {
    S.psi2 = c->arc_load_weight * c->arc_load_weight;
    ancf_scene_restrict(m, m->q_ref, S.u);
    st->min_step = INFINITY;
    st->max_step = 0.0;
    ancf_scene_expand(m, S.u, S.q_full);
    st->multipliers = S.sys.nm;
    rc = static_stability_report(&S.stab, &S.sys, S.u, 0.0, NULL, 0, io,
                                 err);
  }
  if (rc == ANCF_OK) {
    rc = io->step(io->ctx, 0, 0.0, S.q_full, NULL,
                  static_system_multipliers(&S.sys, S.u), NULL, 0, err);
  }
  if (rc == ANCF_OK)
    rc = arc_reference(&S, err);
  S.ds = c->arc_length;
  S.tangent_valid = 1;
  int landed = 0;
  while (rc == ANCF_OK && !landed) {
    if (S.step >= c->arc_max_steps) {
      rc = ancf_fail(err, ANCF_ERR_SOLVE,
                     "arc length: arc_max_steps = %d increments done at load "
                     "factor %.6g before reaching end_load_factor %.6g (%d "
                     "limit point(s) passed). Raise arc_max_steps or "
                     "arc_length_max",
                     c->arc_max_steps, S.lambda, c->end_load_factor, S.turns);
      break;
    }
    rc = arc_increment(&S, &landed, err);
  }
  if (rc == ANCF_OK)
    snprintf(st->stop_reason, sizeof st->stop_reason,
             "arc length: reached end_load_factor %.6g after %ld "
             "increments; the load factor turned %d time(s) on the way "
             "(limit points)",
             c->end_load_factor, S.step, S.turns);
  arc_free(&S);
  return rc;
}
