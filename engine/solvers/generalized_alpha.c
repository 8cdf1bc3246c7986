/* generalized_alpha.c - the generalized-alpha method for the index-3
 * constrained equations of motion, `solver.type: generalized_alpha`.
 *
 * Arnold & Bruls, "Convergence of the generalized-alpha scheme for
 * constrained mechanical systems", Multibody Syst Dyn 18 (2007) 185-202,
 * Algorithm 1 (index 3), with the parameters from the spectral radius at
 * infinity rho_inf in [0, 1] (Chung & Hulbert):
 *   alpha_m = (2 rho - 1)/(rho + 1), alpha_f = rho/(rho + 1),
 *   gamma = 1/2 + alpha_f - alpha_m, beta = (gamma + 1/2)^2 / 4.
 * Per step (u positions, w velocities, acc accelerations, abar the
 * algorithmic accelerations, lambda the multipliers):
 *   u+ = u + h w + h^2 (1/2 - beta) abar + h^2 beta abar+
 *   w+ = w + h (1 - gamma) abar + h gamma abar+
 *   (1 - alpha_m) abar+ + alpha_m abar = (1 - alpha_f) acc+ + alpha_f acc
 * and Newton on the equations of motion and Phi(u+) = 0 at t + h with the
 * iteration matrix [beta' M + gamma' C + K_t + K_c, Phi_u^T; Phi_u, 0],
 * beta' = (1 - alpha_m)/(beta h^2 (1 - alpha_f)), gamma' = gamma/(beta h),
 * K_c = (Phi_u^T lambda)_u the joints' geometric stiffness (zero for
 * linear joints). Scaling (docs/solver-stack.md): the force rows are
 * multiplied by beta h^2 and the multipliers divided by it, which takes
 * the condition number from ~h^-4 to O(1); convergence is tested on the
 * unscaled corrections of positions and velocities with SUNDIALS'
 * contraction-rate test in a weighted RMS norm (ga_newton), and the
 * predictor carries the acceleration over (ga_predict). The local error
 * estimate (ga_error_estimate) drives the driver's adaptive steps.
 * The Jacobian (and its factorization; symbolic analysis once) is kept
 * across iterations and steps while Newton contracts (ratio of successive
 * corrections < 0.5), a step needs at most 6 iterations, and h is unchanged
 * (measured on the 12x8 double shell pendulum: 310 instead of 931
 * factorizations, 15.9 instead of 27.8 s, F unchanged to 1e-9 m, at 9052
 * instead of 6222 Newton iterations). The step size, output times,
 * rejection, checkpoints and interrupts are the driver's (stepper.h).
 *
 * One step is the phases of the method, each its own function: ga_predict,
 * ga_newton (ga_iteration_matrix, ga_residual, ga_correct); the driver
 * then calls ga_accept or ga_reject.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "engine/solvers/dynamics.h"
#include "engine/solvers/solver.h"
#include "engine/solvers/stepper.h"

typedef struct ga_config {
  ancf_stepper_config base; /* times and step control (stepper.h)        */
  double rho_inf;
  double tolerance;      /* Newton: |du| / L_ref and |Phi| / L_ref          */
  int tolerance_given;   /* adaptive mode: `tolerance` too (ga_newton_weights) */
  int max_iterations;
  int jacobian_reuse;
} ga_config;

static const char *const ga_keys[] = {ANCF_STEPPER_KEYS,
                                      ANCF_STEPPER_ONE_STEP_KEYS,
                                      "rho_inf",
                                      "tolerance",
                                      "max_iterations",
                                      "jacobian_reuse",
                                      NULL};

static const ancf_step_method ga_method;

static int ga_configure(ancf_options *o, void **config, ancf_error *err) {
  ga_config *c = calloc(1, sizeof *c);
  if (!c)
    return ancf_fail(err, ANCF_ERR_MEMORY, "out of memory");
  *config = c;
  ANCF_CALL(ancf_stepper_configure(o, &ga_method, &c->base, err));
  ANCF_CALL(ancf_options_get_double(o, "rho_inf", 0.9, 0.0, 1.0, &c->rho_inf,
                                    err));
  for (int i = 0; i < o->n; i++)
    c->tolerance_given |= strcmp(o->items[i].key, "tolerance") == 0;
  ANCF_CALL(ancf_options_get_double(o, "tolerance", 1e-9, 1e-15, 1e-2,
                                    &c->tolerance, err));
  ANCF_CALL(ancf_options_get_int(o, "max_iterations", 12, 1, 1000,
                                 &c->max_iterations, err));
  ANCF_CALL(ancf_options_get_bool(o, "jacobian_reuse", 1, &c->jacobian_reuse,
                                  err));
  /* at rho_inf near 1 the index-3 accelerations carry an oscillation that
   * is not damped (Arnold & Bruls 2007, Sect. 4), of a size that does not
   * fall with h; the error estimate, made of them, then stays near 1
   * whatever the step, and h shrinks without end (measured on the rigid
   * double pendulum at rho_inf = 1: h -> 7e-10 s at rtol = 1e-4) */
  if (c->base.control.adaptive && c->rho_inf > 0.99)
    return ancf_fail(err, ANCF_ERR_INPUT,
                     "%s: solver.generalized_alpha.adaptive needs rho_inf <= "
                     "0.99 (now %g): at rho_inf = 1 the accelerations carry "
                     "an undamped oscillation that the local error estimate "
                     "cannot tell from the truncation error; use rho_inf = "
                     "0.9 (the default), or a fixed h",
                     o->where, c->rho_inf);
  return ancf_options_check_unused(o, ga_keys, err);
}

static void ga_free_config(void *config) { free(config); }

typedef struct ga_state {
  double *u, *w, *acc, *abar, *lambda;
} ga_state;

static int ga_alloc_state(ga_state *s, int n, int m) {
  s->u = malloc((size_t)(n + 1) * sizeof(double));
  s->w = malloc((size_t)(n + 1) * sizeof(double));
  s->acc = malloc((size_t)(n + 1) * sizeof(double));
  s->abar = malloc((size_t)(n + 1) * sizeof(double));
  s->lambda = calloc((size_t)(m + 1), sizeof(double));
  return s->u && s->w && s->acc && s->abar && s->lambda ? ANCF_OK
                                                        : ANCF_ERR_MEMORY;
}

static void ga_free_state(ga_state *s) {
  free(s->u);
  free(s->w);
  free(s->acc);
  free(s->abar);
  free(s->lambda);
}

static void ga_copy_state(ga_state *dst, const ga_state *src, int n, int m) {
  memcpy(dst->u, src->u, (size_t)n * sizeof(double));
  memcpy(dst->w, src->w, (size_t)n * sizeof(double));
  memcpy(dst->acc, src->acc, (size_t)n * sizeof(double));
  memcpy(dst->abar, src->abar, (size_t)n * sizeof(double));
  if (m)
    memcpy(dst->lambda, src->lambda, (size_t)m * sizeof(double));
}

/* What the Jacobian reuse keeps across steps (checkpointed with the
 * state): the step size the factorization was made for, whether it is
 * valid, and whether the last factorization chose new pivots. */
typedef struct ga_kept {
  double h_factored;
  double h_abar;   /* the step the current abar belongs to (0: at t = 0)  */
  int jac_valid, last_full, n, nm;
  int64_t saddle_nnz;
} ga_kept;

/* One run: the method's constants, the state and the work space. */
typedef struct ga_run_data {
  ancf_stepper *drv;
  const ancf_scene *m;
  const ga_config *c;
  ancf_run_stats *st;
  ancf_dynamics *d;
  ancf_saddle *S;
  int n, nm;
  double am, af, gamma, beta, L;
  ga_state cur, nxt;
  double *K, *B, *r, *phi, *tmp;
  double *abar0;        /* [n] abar for this step's length (ga_abar_for)   */
  double *aq;           /* [n] absolute tolerance of each coordinate       */
  double *inv_length;   /* [n] 1 / element size (positions), 1 (gradients) */
  double *nw_u, *nw_w;  /* [n] weights of the Newton test (ga_newton)      */
  double c_err;         /* the local error constant (ga_error_estimate)    */
  /* for checkpoints: the matrix whose full factorization chose the pivots
   * and the last one factored with them (ga_checkpoint) */
  double *values_full, *values_cur;
  ga_kept kept;
  /* the last Newton iteration of a step, for a failure message */
  int worst_dof, worst_row;
  double worst_du, worst_phi;
} ga_run_data;

/* A checkpoint block (engine/output/checkpoint.h) holds the whole state of the
 * integrator, so that a restart continues bit for bit. The reused
 * factorization enters the iterates, so it also holds the matrix whose full
 * factorization chose the pivots (values_full) and the last matrix factored
 * with them (values_cur): a restart factors the first and refactors the
 * second, which rebuilds the same factors. Layout: ga_kept, then u, w,
 * acc, abar [n], lambda [m], values_full, values_cur [saddle_nnz]. */
static size_t ga_checkpoint_bytes(void *method) {
  ga_run_data *G = method;
  size_t n = (size_t)G->n, nm = (size_t)G->nm, nz = (size_t)G->S->A.nnz;
  return sizeof(ga_kept) + (4 * n + nm + 2 * nz) * sizeof(double);
}

static void ga_checkpoint_write(void *method, unsigned char *p) {
  ga_run_data *G = method;
  ga_kept k;
  memset(&k, 0, sizeof k); /* padding too: checkpoints compare */
  k = G->kept;
  k.n = G->n;
  k.nm = G->nm;
  k.saddle_nnz = G->S->A.nnz;
  size_t n = (size_t)k.n, nm = (size_t)k.nm, nz = (size_t)k.saddle_nnz;
  memcpy(p, &k, sizeof k);
  p += sizeof k;
  const double *parts[7] = {G->cur.u,     G->cur.w,        G->cur.acc,
                            G->cur.abar,  G->cur.lambda,   G->values_full,
                            G->values_cur};
  const size_t sizes[7] = {n, n, n, n, nm, nz, nz};
  for (int i = 0; i < 7; i++) {
    memcpy(p, parts[i], sizes[i] * sizeof(double));
    p += sizes[i] * sizeof(double);
  }
}

/* Restores the state written by ga_checkpoint_write and rebuilds the
 * factors. */
static int ga_checkpoint_read(void *method, double t, const unsigned char *p,
                              size_t bytes, ancf_error *err) {
  (void)t;
  ga_run_data *G = method;
  ga_kept *k = &G->kept;
  size_t n = (size_t)G->n, nm = (size_t)G->nm, nz = (size_t)G->S->A.nnz;
  if (bytes != ga_checkpoint_bytes(G))
    return ancf_fail(err, ANCF_ERR_INPUT,
                     "--restart: the checkpoint's generalized-alpha state "
                     "does not fit this model (written by another version?)");
  memcpy(k, p, sizeof *k);
  if (k->n != G->n || k->nm != G->nm || k->saddle_nnz != G->S->A.nnz)
    return ancf_fail(err, ANCF_ERR_INPUT,
                     "--restart: the checkpoint's generalized-alpha state "
                     "does not fit this model (written by another version?)");
  p += sizeof *k;
  double *parts[7] = {G->cur.u,    G->cur.w,      G->cur.acc,
                      G->cur.abar, G->cur.lambda, G->values_full,
                      G->values_cur};
  const size_t sizes[7] = {n, n, n, n, nm, nz, nz};
  for (int i = 0; i < 7; i++) {
    memcpy(parts[i], p, sizes[i] * sizeof(double));
    p += sizes[i] * sizeof(double);
  }
  /* a fresh KLU factors values_full in full (the same pivots as in the
   * interrupted run), then refactors values_cur with them */
  ancf_saddle *S = G->S;
  memcpy(S->values, G->values_full, nz * sizeof(double));
  ANCF_CALL(ancf_lu_factor(S->lu, S->values, err));
  if (!k->last_full) {
    memcpy(S->values, G->values_cur, nz * sizeof(double));
    ANCF_CALL(ancf_lu_factor(S->lu, S->values, err));
    if (ancf_lu_last_was_full(S->lu))
      return ancf_fail(err, ANCF_ERR_INTERNAL,
                       "--restart: KLU did not reuse the restored pivots");
  }
  return ANCF_OK;
}

/* After a factorization: keep what a checkpoint needs to rebuild it. */
static void ga_track_factor(ga_run_data *G) {
  if (!G->values_full)
    return;
  size_t bytes = (size_t)G->S->A.nnz * sizeof(double);
  G->kept.last_full = ancf_lu_last_was_full(G->S->lu);
  memcpy(G->values_cur, G->S->values, bytes);
  if (G->kept.last_full)
    memcpy(G->values_full, G->S->values, bytes);
}

/* Where Newton was worst in the last iteration of a failed step: the
 * coordinate with the largest scaled correction and the joint with the
 * largest violation, for the failure message. */
static void ga_where(const ga_run_data *G, char *buf, size_t size) {
  const ancf_scene *m = G->m;
  buf[0] = '\0';
  if (G->worst_dof >= 0) {
    char what[200];
    ancf_scene_describe_coordinate(m, m->coord_of_dof[G->worst_dof], what,
                                   sizeof what);
    snprintf(buf, size,
             "; largest Newton correction %.3g (relative to the element "
             "size) at %s",
             G->worst_du, what);
  }
  if (G->worst_row >= 0) {
    int c = ancf_scene_constraint_of_row(m, G->worst_row, NULL);
    size_t len = strlen(buf);
    snprintf(buf + len, size - len,
             "; largest constraint violation %.3g m in joint '%s' (%s)",
             G->worst_phi, m->constraints[c].name,
             m->constraints[c].type->name);
  }
}

static void ga_destroy(void *method) {
  ga_run_data *G = method;
  if (!G)
    return;
  ga_free_state(&G->cur);
  ga_free_state(&G->nxt);
  free(G->K);
  free(G->B);
  free(G->r);
  free(G->phi);
  free(G->tmp);
  free(G->abar0);
  free(G->aq);
  free(G->inv_length);
  free(G->nw_u);
  free(G->nw_w);
  free(G->values_full);
  free(G->values_cur);
  ancf_saddle_free(G->S);
  free(G);
}

static int ga_create(ancf_stepper *drv, const void *config, void **method,
                     ancf_error *err) {
  ga_run_data *G = calloc(1, sizeof *G);
  *method = G;
  if (!G)
    return ancf_fail(err, ANCF_ERR_MEMORY, "out of memory");
  G->drv = drv;
  G->m = ancf_stepper_scene(drv);
  G->c = config;
  G->st = ancf_stepper_stats(drv);
  G->d = ancf_stepper_dynamics(drv);
  int n = G->n = G->d->n, nm = G->nm = G->d->m;
  int64_t nnz = G->d->a->nnz;
  G->K = malloc((size_t)nnz * sizeof *G->K);
  G->B = malloc((size_t)nnz * sizeof *G->B);
  G->r = malloc((size_t)(n + nm + 1) * sizeof *G->r);
  G->phi = malloc((size_t)(nm + 1) * sizeof *G->phi);
  G->tmp = malloc((size_t)(n + 1) * sizeof *G->tmp);
  G->abar0 = malloc((size_t)(n + 1) * sizeof *G->abar0);
  G->aq = malloc((size_t)(n + 1) * sizeof *G->aq);
  G->inv_length = malloc((size_t)(n + 1) * sizeof *G->inv_length);
  G->nw_u = malloc((size_t)(n + 1) * sizeof *G->nw_u);
  G->nw_w = malloc((size_t)(n + 1) * sizeof *G->nw_w);
  if (!G->K || !G->B || !G->r || !G->phi || !G->tmp || !G->abar0 || !G->aq ||
      !G->inv_length || !G->nw_u || !G->nw_w ||
      ga_alloc_state(&G->cur, n, nm) || ga_alloc_state(&G->nxt, n, nm))
    return ancf_fail(err, ANCF_ERR_MEMORY, "out of memory");
  ANCF_CALL(ancf_dynamics_saddle(G->d, &G->S, err));
  if (ancf_stepper_keeps_checkpoints(drv)) {
    G->values_full = malloc((size_t)(G->S->A.nnz + 1) * sizeof(double));
    G->values_cur = malloc((size_t)(G->S->A.nnz + 1) * sizeof(double));
    if (!G->values_full || !G->values_cur)
      return ancf_fail(err, ANCF_ERR_MEMORY, "out of memory");
  }
  const double rho = G->c->rho_inf;
  G->am = (2.0 * rho - 1.0) / (rho + 1.0);
  G->af = rho / (rho + 1.0);
  G->gamma = 0.5 + G->af - G->am;
  G->beta = 0.25 * (G->gamma + 0.5) * (G->gamma + 0.5);
  G->L = G->d->length_scale;
  G->c_err = G->beta - 0.5 * G->gamma + 1.0 / 12.0;
  for (int i = 0; i < n; i++) {
    double av;
    ancf_stepper_atol(drv, i, &G->aq[i], &av);
    int is_pos = ancf_scene_is_position(G->m, G->m->coord_of_dof[i]);
    G->inv_length[i] = is_pos ? 1.0 / G->L : 1.0;
  }
  G->st->multipliers = nm;
  G->kept.h_factored = -1.0;
  G->kept.last_full = 1;
  return ANCF_OK;
}

/* Consistent initial values at t0 (abar = acc). */
static int ga_initial(void *method, double t0, ancf_error *err) {
  ga_run_data *G = method;
  int rc = ancf_dynamics_initial(G->d, G->S, t0, G->cur.u, G->cur.w,
                                 G->cur.acc, G->cur.lambda, err);
  if (rc != ANCF_OK) {
    char which[300];
    ancf_scene_describe_unknown(G->m, ancf_lu_singular_column(G->S->lu), which,
                                sizeof which);
    ancf_error e = *err;
    return ancf_fail(err, rc, "generalized-alpha stopped at t = %.9g: %s%s",
                     t0, e.message, which);
  }
  ga_track_factor(G);
  memcpy(G->cur.abar, G->cur.acc, (size_t)G->n * sizeof(double));
  return ANCF_OK;
}

static void ga_state_of(void *method, const double **u, const double **w,
                        const double **lambda) {
  ga_run_data *G = method;
  *u = G->cur.u;
  *w = G->cur.w;
  *lambda = G->cur.lambda;
}

static void ga_trial_state(void *method, const double **u, const double **w,
                           const double **lambda) {
  ga_run_data *G = method;
  *u = G->nxt.u;
  *w = G->nxt.w;
  *lambda = G->nxt.lambda;
}

/* abar belongs to the step it was made with: abar_n = a(t_n + (alpha_m -
 * alpha_f) h) + O(h^2) (the relation (1 - alpha_m) abar+ + alpha_m abar =
 * (1 - alpha_f) acc+ + alpha_f acc is met by it to first order; Arnold &
 * Bruls 2007, Sect. 3), so abar - acc = (alpha_m - alpha_f) h a' +
 * O(h^2). A step of another length he reads abar as acc + (he / h)(abar -
 * acc), which keeps the method second order when h changes (an unscaled
 * abar makes an O(h^2 dh) error at each change). abar0 gets the values
 * for he. */
static void ga_abar_for(ga_run_data *G, double he) {
  const ga_state *cur = &G->cur;
  double h = G->kept.h_abar, ratio = h > 0.0 ? he / h : 1.0;
  if (fabs(ratio - 1.0) <= 1e-9) {
    memcpy(G->abar0, cur->abar, (size_t)G->n * sizeof(double));
    return;
  }
  for (int i = 0; i < G->n; i++)
    G->abar0[i] = cur->acc[i] + ratio * (cur->abar[i] - cur->acc[i]);
}

/* Predictor of a step of length he: the acceleration carried over, acc+
 * = acc, abar+ from the acceleration relation, u+ and w+ from them;
 * lambda+ = lambda. nxt->abar keeps the part of abar+ without acc+
 * ((alpha_f acc - alpha_m abar)/(1 - alpha_m)), to which ga_accept adds
 * (1 - alpha_f)/(1 - alpha_m) acc+ once Newton has corrected acc+. The
 * first correction is then of the size of h^2 (acc+ - acc) = O(h^3),
 * where a zero acceleration left one of the size of h^2 acc. */
static void ga_predict(ga_run_data *G, double he) {
  const double am = G->am, af = G->af, beta = G->beta, gamma = G->gamma;
  const double bh2 = beta * he * he, s = (1.0 - af) / (1.0 - am);
  ga_state *cur = &G->cur, *nxt = &G->nxt;
  const double *abar = G->abar0;
  for (int i = 0; i < G->n; i++) {
    nxt->abar[i] = (af * cur->acc[i] - am * abar[i]) / (1.0 - am);
    nxt->acc[i] = cur->acc[i];
    double abar1 = nxt->abar[i] + s * nxt->acc[i];
    nxt->u[i] = cur->u[i] + he * cur->w[i] +
                he * he * (0.5 - beta) * abar[i] + bh2 * abar1;
    nxt->w[i] = cur->w[i] + he * (1.0 - gamma) * abar[i] + he * gamma * abar1;
  }
  if (G->nm)
    memcpy(nxt->lambda, cur->lambda, (size_t)G->nm * sizeof(double));
}

/* The scaled iteration matrix at the iterate, factored (r gets F - Q):
 * B = (1 - am)/(1 - af) M + beta h^2 (K + K_c) + gamma h C. */
static int ga_iteration_matrix(ga_run_data *G, double t1, double he,
                               ancf_error *err) {
  ancf_dynamics *d = G->d;
  const double bh2 = G->beta * he * he;
  G->st->jacobian_evaluations++;
  ANCF_CALL(ancf_assembly_jacobian(d->a, G->nxt.u, G->nxt.w, t1, G->K,
                                   d->force_damping, G->r, err));
  const double sm = (1.0 - G->am) / (1.0 - G->af), sc = G->gamma * he;
  for (int64_t k = 0; k < d->a->nnz; k++)
    G->B[k] = sm * d->mass[k] + bh2 * G->K[k] +
              (d->damping ? sc * d->damping[k] : 0.0) +
              (d->force_damping ? sc * d->force_damping[k] : 0.0);
  int rc = ancf_saddle_factor(G->S, G->B, 1.0, bh2, G->nxt.lambda, err);
  G->st->factorizations++;
  if (rc != ANCF_OK) {
    char which[300];
    ancf_scene_describe_unknown(G->m, ancf_lu_singular_column(G->S->lu), which,
                                sizeof which);
    size_t len = strlen(err->message);
    snprintf(err->message + len, sizeof err->message - len, "%s", which);
    return rc;
  }
  ga_track_factor(G);
  G->kept.jac_valid = 1;
  G->kept.h_factored = he;
  return ANCF_OK;
}

/* r += M acc + C w + Phi_u^T lambda (r holds F - Q); phi = Phi; returns
 * max |Phi| (and its row in worst_row). */
static double ga_residual(ga_run_data *G, double t1) {
  ancf_dynamics *d = G->d;
  ga_state *nxt = &G->nxt;
  int n = G->n;
  ancf_dynamics_mass_times(d, nxt->acc, G->tmp);
  for (int i = 0; i < n; i++)
    G->r[i] += G->tmp[i];
  if (d->damping) {
    ancf_dynamics_pattern_times(d, d->damping, nxt->w, G->tmp);
    for (int i = 0; i < n; i++)
      G->r[i] += G->tmp[i];
  }
  ancf_constraint_set_add_transpose(d->cs, nxt->lambda, 1.0, G->r);
  ancf_constraint_set_residual(d->cs, nxt->u, t1, G->phi, NULL, NULL);
  double phi_norm = 0.0;
  for (int j = 0; j < G->nm; j++)
    if (fabs(G->phi[j]) > phi_norm) {
      phi_norm = fabs(G->phi[j]);
      G->worst_row = j;
    }
  return phi_norm;
}

/* Solves the scaled system [B Phi^T; Phi 0][du; dlambda bh2] = -[bh2 r; phi]
 * and corrects the iterate; *du_out: max |du| relative to the element size
 * (INFINITY if not finite), *norm_out: the correction of positions and
 * velocities in the weighted RMS norm of the Newton test (ga_newton),
 * *norm_u_out: its position part. */
static int ga_correct(ga_run_data *G, double he, double *du_out,
                      double *norm_out, double *norm_u_out, ancf_error *err) {
  const double bh2 = G->beta * he * he;
  const double bp = (1.0 - G->am) / (bh2 * (1.0 - G->af));
  const double gp = G->gamma / (G->beta * he);
  int n = G->n;
  double *r = G->r;
  ga_state *nxt = &G->nxt;
  for (int i = 0; i < n; i++)
    r[i] *= -bh2;
  for (int j = 0; j < G->nm; j++)
    r[n + j] = -G->phi[j];
  ANCF_CALL(ancf_lu_solve(G->S->lu, r, err));
  double du = 0.0, sum = 0.0, sum_u = 0.0;
  for (int i = 0; i < n; i++) {
    if (!isfinite(r[i])) {
      du = INFINITY;
      break;
    }
    double dui = fabs(r[i]) * G->inv_length[i];
    if (dui > du) {
      du = dui;
      G->worst_dof = i;
    }
    double eu = r[i] * G->nw_u[i], ew = gp * r[i] * G->nw_w[i];
    sum_u += eu * eu;
    sum += eu * eu + ew * ew;
    nxt->u[i] += r[i];
    nxt->w[i] += gp * r[i];
    nxt->acc[i] += bp * r[i];
  }
  for (int j = 0; j < G->nm; j++)
    nxt->lambda[j] += r[n + j] / bh2;
  *du_out = du;
  *norm_out = isfinite(du) && n > 0 ? sqrt(sum / (2.0 * n)) : du;
  *norm_u_out = isfinite(du) && n > 0 ? sqrt(sum_u / (2.0 * n)) : du;
  return ANCF_OK;
}

/* The weights of the Newton test (ga_newton), nw_u and nw_w [n]:
 * adaptive mode, the step control's (IDA's: 1 / (rtol |x| + atol) at the
 * step's start); fixed mode, from `tolerance`: positions to tolerance x
 * the element size (gradients to tolerance), velocities to tolerance x the
 * element size per output interval dt. That velocity weight bounds what
 * Newton's errors do over time: a position error e left in a step is a
 * velocity error gamma e/(beta h) (a momentum M gamma e/(beta h) the
 * force balance misses), which the following steps integrate into
 * positions, about 2 e per step; over the steps of one output interval
 * these add up to at most (dt/h) 2 e, and the test keeps that at about
 * tolerance x the element size (errors of one sign, as with a kept
 * Jacobian, are the worst case). A run of very many steps that must
 * conserve energy (rho_inf = 1) needs a tolerance below the default
 * (cases/benchmarks/rigid_double_pendulum.yaml: 1e-13 for 40000 steps). */
static void ga_newton_weights(ga_run_data *G) {
  const ga_config *c = G->c;
  const double dt = c->base.times.output_interval;
  if (c->base.control.adaptive) {
    /* a third of the local error tolerance (IDA's epsNewt 0.33); with a
     * `tolerance` given too, each weight the stricter of the two tests, so
     * that both hold (the RMS of the larger weights bounds each RMS) */
    ancf_stepper_weights(G->drv, G->cur.u, G->cur.w, G->nw_u, G->nw_w);
    for (int i = 0; i < G->n; i++) {
      G->nw_u[i] /= 0.33;
      G->nw_w[i] /= 0.33;
      if (c->tolerance_given) {
        double wu = G->inv_length[i] / c->tolerance;
        G->nw_u[i] = fmax(G->nw_u[i], wu);
        G->nw_w[i] = fmax(G->nw_w[i], wu * dt);
      }
    }
    return;
  }
  for (int i = 0; i < G->n; i++) {
    G->nw_u[i] = G->inv_length[i] / c->tolerance;
    G->nw_w[i] = G->nw_u[i] * dt;
  }
}

/* Newton on the step to t1 = t + he from the predictor: *converged, the
 * iterations in *iterations; a failure inside (assembly, factorization) is
 * returned with its message.
 * The test is SUNDIALS' (IDA's idaNlsConvTest; Hindmarsh et al., ACM TOMS
 * 31 (2005) 363-396, Sect. 3): with the contraction rate of the
 * iteration, rate = (|d_m| / |d_1|)^(1/(m-1)), the error left after the
 * correction d_m is about rate/(1 - rate) |d_m|, and Newton stops when
 *   rate/(1 - rate) |d_m| <= 1
 * in the weighted RMS norm of positions and velocities, the tolerance in
 * the weights (ga_newton_weights): in adaptive mode a
 * third of the local error tolerance (IDA's epsNewt, 0.33), in fixed mode
 * `tolerance`.
 * The first correction has no rate yet: it is taken as 20 (IDA's value
 * after a new Jacobian), so one iteration ends a step only when its
 * correction is 20 times below the tolerance. Carrying the rate of the
 * step before over (as IDA does) ended most cable steps after one
 * iteration and moved the peer cable's tip by 6e-7 m, ten times its error
 * against the converged reference.
 * The velocities are part of the norm because they follow the positions,
 * w+ = ... + gamma/(beta h) du: a position error e left by Newton is a
 * velocity error gamma e/(beta h), made again in every step, so that with
 * a kept Jacobian (linear convergence, errors of one sign) it accumulates
 * over the T/h steps (measured on cases/benchmarks/rigid_double_pendulum.yaml,
 * h = 1e-4, 2 s: with |du| <= 1e-9 only, the energy drifted by 1 % of the
 * peak kinetic energy). */
static int ga_newton(ga_run_data *G, double t1, double he, int *converged,
                     int *iterations, ancf_error *err) {
  const ga_config *c = G->c;
  ancf_constraint_set *cs = G->d->cs;
  double prev_norm = INFINITY, first_norm = 0.0;
  *converged = 0;
  G->worst_dof = G->worst_row = -1;
  G->worst_du = G->worst_phi = 0.0;
  /* a step that lands on an output time differs from h by round-off
   * only (next_out - t): keep the factorization then (it was refactored
   * twice per output time: 10 of the 11 factorizations of the 16x16
   * plate of cases/peers); adaptive steps change h a little from step to
   * step: the kept matrix then is that of a nearby h (an inexact Newton,
   * still contracting: the rate test below refactors when it does not) */
  const double band = c->base.control.adaptive ? 0.25 : 1e-9;
  if (fabs(he - G->kept.h_factored) > band * he)
    G->kept.jac_valid = 0;
  ga_newton_weights(G);
  int it;
  for (it = 1; it <= c->max_iterations; it++) {
    G->st->residual_evaluations++;
    ancf_constraint_set_update(cs, G->nxt.u, t1);
    if (!G->kept.jac_valid || !c->jacobian_reuse) {
      ANCF_CALL(ga_iteration_matrix(G, t1, he, err));
    } else {
      ANCF_CALL(ancf_assembly_residual(G->d->a, G->nxt.u, G->nxt.w, t1,
                                       G->r, err));
    }
    double phi_norm = ga_residual(G, t1), du, norm, norm_u;
    G->worst_phi = phi_norm;
    ANCF_CALL(ga_correct(G, he, &du, &norm, &norm_u, err));
    G->worst_du = du;
    G->st->newton_iterations++;
    if (!isfinite(du))
      return ancf_fail(err, ANCF_ERR_SOLVE,
                       "Newton produced a value that is not finite");
    double ss = 20.0;
    if (it == 1)
      first_norm = norm;
    else if (first_norm > 0.0) {
      double rate = pow(norm / first_norm, 1.0 / (it - 1));
      ss = rate < 1.0 ? rate / (1.0 - rate) : INFINITY;
    }
    /* a correction at round-off (1e-13 of the element size) cannot be
     * made smaller: then the positions' part decides (a scene at rest, or
     * starting from rest, has a velocity scale near 0) */
    if (ss * norm <= 1.0 || (du <= 1e-13 && ss * norm_u <= 1.0) ||
        norm == 0.0) {
      *converged = 1;
      break;
    }
    /* keep the Jacobian while Newton contracts well */
    if (norm > 0.5 * prev_norm)
      G->kept.jac_valid = 0;
    prev_norm = norm;
  }
  *iterations = it;
  return ANCF_OK;
}

/* The local error of the positions in a step of he, in the weighted RMS
 * norm of the step control (stepper.h):
 *   e = he^2 (beta - gamma/2 + 1/12) (abar+ - abar).
 * Taylor expansion of u+ = u + h w + h^2 (1/2 - beta) abar + h^2 beta
 * abar+ with abar = a(t + (alpha_m - alpha_f) h) (ga_abar_for) against
 * the exact u(t + h) leaves h^3 u^(3) (beta - 1/6 + (alpha_m - alpha_f)/2)
 * = h^3 u^(3) (beta - gamma/2 + 1/12), and abar+ - abar = h u^(3) +
 * O(h^2). For the trapezoidal rule (rho_inf = 1: beta = 1/4, gamma = 1/2)
 * this is the estimate of Zienkiewicz & Xie, Earthquake Eng Struct Dyn 20
 * (1991) 871-887, e = h^2 (beta - 1/6) (a+ - a); the velocities' h^2 term
 * vanishes (gamma = 1/2 + alpha_f - alpha_m), so the positions carry the
 * leading error. tests/test_stepper.c checks it against the true local
 * error of a closed-form motion. */
static double ga_error_estimate(const ga_run_data *G, double he) {
  const double rtol = G->c->base.control.rtol;
  const double c = G->c_err * he * he, s = (1.0 - G->af) / (1.0 - G->am);
  const ga_state *cur = &G->cur, *nxt = &G->nxt;
  double sum = 0.0;
  for (int i = 0; i < G->n; i++) {
    double abar1 = nxt->abar[i] + s * nxt->acc[i];
    double e = c * (abar1 - G->abar0[i]);
    double wt = rtol * fmax(fabs(cur->u[i]), fabs(nxt->u[i])) + G->aq[i];
    sum += (e / wt) * (e / wt);
  }
  return G->n > 0 ? sqrt(sum / G->n) : 0.0;
}

/* One step of he to t1 from the current state into the trial state. */
static int ga_step(void *method, double t1, double he, ancf_step_attempt *a,
                   ancf_error *err) {
  ga_run_data *G = method;
  ga_abar_for(G, he);
  ga_predict(G, he);
  a->error = -1.0;
  a->why[0] = '\0';
  ANCF_CALL(ga_newton(G, t1, he, &a->converged, &a->iterations, err));
  if (!a->converged)
    ga_where(G, a->why, sizeof a->why);
  else
    a->error = ga_error_estimate(G, he);
  return ANCF_OK;
}

/* The trial state becomes the current one. */
static void ga_accept(void *method, double t1, double he, int iterations) {
  (void)t1;
  ga_run_data *G = method;
  G->kept.h_abar = he;
  for (int i = 0; i < G->n; i++)
    G->nxt.abar[i] += (1.0 - G->af) / (1.0 - G->am) * G->nxt.acc[i];
  ga_copy_state(&G->cur, &G->nxt, G->n, G->nm);
  if (iterations > 6)
    G->kept.jac_valid = 0;
}

static void ga_reject(void *method) {
  ga_run_data *G = method;
  G->kept.jac_valid = 0;
}

static void ga_failure_hint(void *method, char *buf, size_t size) {
  ga_run_data *G = method;
  snprintf(buf, size,
           "a smaller h, more max_iterations (now %d) or max_halvings (now "
           "%d), a looser tolerance, rho_inf < 1 for damping of high "
           "frequencies",
           G->c->max_iterations, G->c->base.control.max_halvings);
}

static const ancf_step_method ga_method = {
    .name = "generalized-alpha",
    .solver = "generalized_alpha",
    .order = 2,
    .create = ga_create,
    .destroy = ga_destroy,
    .initial = ga_initial,
    .state = ga_state_of,
    .step = ga_step,
    .accept = ga_accept,
    .reject = ga_reject,
    .trial_state = ga_trial_state,
    .checkpoint_bytes = ga_checkpoint_bytes,
    .checkpoint_write = ga_checkpoint_write,
    .checkpoint_read = ga_checkpoint_read,
    .failure_hint = ga_failure_hint,
};

/* `ancf bench` (stepper.h): fixed h from 16 h0 at rho_inf 0.9 and 0.5,
 * and adaptive steps at rho_inf 0.9 (rtol 1e-3 ... 1e-8). */
static int ga_bench_sweep(const void *config, ancf_bench_sweep *runs,
                          int max) {
  const ga_config *c = config;
  const ancf_stepper_config *b = &c->base;
  int k = 0;
  k += ancf_stepper_bench_fixed(b, "generalized_alpha rho 0.9",
                                "solver.generalized_alpha.rho_inf=0.9",
                                runs + k, max - k);
  k += ancf_stepper_bench_fixed(b, "generalized_alpha rho 0.5",
                                "solver.generalized_alpha.rho_inf=0.5",
                                runs + k, max - k);
  k += ancf_stepper_bench_tolerances(
      b, "generalized_alpha adaptive rho 0.9",
      "solver.generalized_alpha.rho_inf=0.9", 1, 3, 8, runs + k, max - k);
  return k;
}

/* The reference of a dynamic sweep without a reference table: rho_inf 0.9
 * at h0/8, h0/16, h0/32 (finer than every run of the sweep; the bench
 * checks their order 2 and takes the finest, with the Richardson estimate
 * |q(h0/32) - q(h0/16)|/3 of its error). */
static int ga_bench_reference(const void *config, ancf_bench_sweep runs[3],
                              int *order) {
  const ga_config *c = config;
  *order = 2;
  /* a Newton tolerance 1000 times below the default: Newton's drift over
   * the finest level's many steps (64000 on the 6x4 double shell
   * pendulum) must not enter the reference */
  return ancf_stepper_bench_reference(
      &c->base, 8, "solver.generalized_alpha.rho_inf=0.9",
      "solver.generalized_alpha.tolerance=1e-12", runs);
}

const ancf_solver_type ancf_generalized_alpha_solver = {
    .name = "generalized_alpha",
    .flags = ANCF_SOLVER_DYNAMIC | ANCF_SOLVER_NEEDS_MASS |
             ANCF_SOLVER_HANDLES_JOINTS | ANCF_SOLVER_MULTIPLIERS_IN_MATRIX |
             ANCF_SOLVER_HANDLES_CONTACT,
    .memory_per_entry = 80.0,
    .memory_per_coordinate = 256.0,
    .option_keys = ga_keys,
    .configure = ga_configure,
    .free_config = ga_free_config,
    .run = ancf_stepper_run,
    .bench_sweep = ga_bench_sweep,
    .bench_reference = ga_bench_reference};
