/* modal.c - natural frequencies and mode shapes, `solver.type: modal`
 * (docs/modal.md).
 *
 * The scene is linearised about a state (q0, mu0): its reference
 * configuration (`about: reference`, load factor 0, mu0 = 0) or the
 * converged state of the static solver on the same scene (`about: static`,
 * load factor 1: the tangent stiffness there carries the prestress). Over
 * the free coordinates u (boundary conditions eliminate the others) with the
 * joints' rows Phi_u, the constrained generalized eigenproblem is
 *   [K  Phi_u^T] [x ]           [M 0] [x ]
 *   [Phi_u    0] [mu] = omega^2 [0 0] [mu],
 * K = dR/du + (Phi_u^T mu0)_u the tangent (assembly.h, saddle.h), M the
 * consistent mass. It is solved by ARPACK-ng's implicitly restarted Lanczos
 * method (dsaupd/dseupd, Lehoucq, Sorensen & Yang, ARPACK Users' Guide,
 * SIAM 1998) in its shift-invert mode 3 on the u-part alone: with S the
 * (1,1) block of the inverse of the saddle matrix with K - sigma M,
 *   OP x = S M x,  i.e. solve [K - sigma M, Phi_u^T; Phi_u, 0][y; nu] =
 *   [M x; 0] and take y,
 * which is M-symmetric (S is symmetric, the (1,1) block of the inverse of a
 * symmetric matrix), has the eigenvalues 1/(omega^2 - sigma) on the
 * constrained subspace Phi_u x = 0 and 0 on the rest (Ericsson & Ruhe,
 * Math Comp 35, 1980, the spectral transformation). The saddle matrix is
 * factored once by the project's sparse LU (lu.h).
 *
 * Choices:
 *   - shift sigma (`shift`): default -1e-8 s, s = max_i K_ii / M_ii over
 *     the free coordinates (an upper estimate of the mesh's highest
 *     omega^2). Negative, so K - sigma M is positive definite for a
 *     positive semi-definite K (rigid-body modes have omega^2 = 0), and the
 *     eigenvalues nearest sigma are the lowest ones.
 *   - rigid-body modes: |omega^2| <= ANCF_MODAL_ZERO x max_i |omega_i^2|
 *     (over the computed modes), or <= 100 eps s (the round-off of K -
 *     sigma M), is reported as frequency 0.
 *   - mode shapes: ARPACK's M-orthonormal x scaled to a largest nodal
 *     position component of 1 (phi), sign such that that component is
 *     positive. Generalized mass phi^T M phi; participation factor of the
 *     unit rigid translation r_d (1 on the position components along axis
 *     d, 0 on the gradients): Gamma_d = phi^T M r_d / phi^T M phi.
 *   - q_shape (io->mode): q0 + 0.1 D phi on the free coordinates, D the
 *     diagonal of the bounding box of the nodes at q0, so that a viewer
 *     shows the shape at 10% of the model size.
 *
 * Known limits: symmetric problems only (dsaupd): follower loads in an
 * `about: static` linearisation are refused. Damping is ignored.
 */
#include <arpack/arpack.h>
#include <float.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "engine/core/assembly.h"
#include "engine/core/constraint_set.h"
#include "engine/linalg/lu.h"
#include "engine/solvers/capture_io.h"
#include "engine/solvers/saddle.h"
#include "engine/solvers/solver.h"

/* |omega^2| below this fraction of the largest computed one: a rigid-body
 * mode, reported as 0 (docs/modal.md). A rigid-body omega^2 comes out at
 * the round-off of the factored K - sigma M, ~eps s with s the stiffness
 * scale below, far under 1e-8 of a flexible omega^2 unless the mesh's
 * frequencies span more than ~1e4 (omega_max / omega_min). */
#define ANCF_MODAL_ZERO 1e-8
/* model-size fraction of the largest displacement of a q_shape */
#define ANCF_MODAL_SHAPE_SCALE 0.1

extern const ancf_solver_type ancf_static_solver;

static const char *const modal_keys[] = {"modes", "shift", "about",
                                         "tolerance", "max_iterations",
                                         "steps", NULL};

typedef struct modal_config {
  int modes;
  double shift;         /* NAN: the default (see the header)              */
  int about;            /* 0 reference, 1 static                          */
  double tolerance;     /* ARPACK's relative accuracy of the Ritz values  */
  int max_iterations;   /* ARPACK's restarts                              */
  void *static_config;  /* about: static, the static solver's             */
} modal_config;

static void modal_free_config(void *config) {
  modal_config *c = config;
  if (c && c->static_config)
    ancf_static_solver.free_config(c->static_config);
  free(c);
}

/* The static pre-solve's options: `steps` only (its load increments);
 * every other setting the static solver's default. */
static int modal_static_configure(ancf_options *o, modal_config *c,
                                  ancf_error *err) {
  ancf_option steps[1];
  ancf_options so = *o;
  so.n = 0;
  so.items = steps;
  for (int i = 0; i < o->n; i++)
    if (strcmp(o->items[i].key, "steps") == 0) {
      steps[0] = o->items[i];
      so.n = 1;
      o->items[i].used = 1;
    }
  return ancf_static_solver.configure(&so, &c->static_config, err);
}

static int modal_configure(ancf_options *o, void **config, ancf_error *err) {
  modal_config *c = calloc(1, sizeof *c);
  if (!c)
    return ancf_fail(err, ANCF_ERR_MEMORY, "out of memory");
  *config = c;
  static const char *const abouts[] = {"reference", "static", NULL};
  ANCF_CALL(ancf_options_get_int(o, "modes", 6, 1, 10000, &c->modes, err));
  ANCF_CALL(ancf_options_get_double(o, "shift", NAN, -1e300, 1e300,
                                    &c->shift, err));
  ANCF_CALL(ancf_options_get_choice(o, "about", 0, abouts, &c->about, err));
  ANCF_CALL(ancf_options_get_double(o, "tolerance", 1e-12, 0.0, 1e-2,
                                    &c->tolerance, err));
  ANCF_CALL(ancf_options_get_int(o, "max_iterations", 1000, 1, 1000000,
                                 &c->max_iterations, err));
  /* (about: reference too: `steps` is checked, and --set
   * solver.about=static needs nothing else) */
  ANCF_CALL(modal_static_configure(o, c, err));
  return ancf_options_check_unused(o, modal_keys, err);
}

/* ---- the linearisation state ------------------------------------------- */

/* The solver's view of the static pre-solve: keeps its last state. */
/* q[ncoord], lambda[nm], *t <- the static equilibrium (about: static). */
static int modal_static_state(const ancf_scene *s, const modal_config *c,
                              const ancf_numerics *num, ancf_solver_io *io,
                              double *q, double *lambda, double *t,
                              ancf_error *err) {
  /* no files: keep the converged state (capture_io.h) */
  ancf_capture_io Q = {s, q, lambda, 0.0, io, NULL};
  ancf_solver_io qio;
  ancf_capture_io_make(&Q, &qio);
  ancf_run_stats st;
  memset(&st, 0, sizeof st);
  int rc = ancf_static_solver.run(s, c->static_config, num, &qio, &st, err);
  if (rc != ANCF_OK) {
    ancf_error e = *err;
    return ancf_fail(err, rc,
                     "the static solve of modal.about: static failed, so no "
                     "modes were computed: %s",
                     e.message);
  }
  *t = Q.t;
  return ANCF_OK;
}

/* ---- the shift-inverted operator --------------------------------------- */

typedef struct modal_system {
  const ancf_scene *scene;
  ancf_assembly *a;
  ancf_constraint_set *cs;  /* NULL without joints                         */
  ancf_saddle *sad;         /* with joints                                 */
  ancf_csc pattern;         /* of the factored matrix                      */
  ancf_lu *lu;              /* without joints (sad->lu with them)          */
  int n, nm;
  double *K, *M, *A;        /* [nnz] tangent, mass, K - sigma M            */
  double *rhs;              /* [n + nm] solve scratch                      */
  double *q, *u, *lambda;   /* [ncoord], [n], [nm]: the linearisation state */
  double t;                 /* its load factor                             */
  double sigma;
} modal_system;

static void modal_system_free(modal_system *S) {
  ancf_lu_free(S->lu);
  ancf_saddle_free(S->sad);
  ancf_constraint_set_free(S->cs);
  ancf_assembly_free(S->a);
  free(S->K);
  free(S->M);
  free(S->A);
  free(S->rhs);
  free(S->q);
  free(S->u);
  free(S->lambda);
}

static int modal_system_create(modal_system *S, const ancf_scene *s,
                               const ancf_numerics *num, ancf_error *err) {
  memset(S, 0, sizeof *S);
  S->scene = s;
  S->n = s->ndof;
  S->nm = s->nmultipliers;
  ANCF_CALL(ancf_assembly_create(s, num->jacobian_finite_difference, &S->a,
                                 err));
  ANCF_CALL(ancf_assembly_set_threads(S->a, num->threads, err));
  size_t nnz = (size_t)S->a->nnz + 1;
  S->K = malloc(nnz * sizeof *S->K);
  S->M = malloc(nnz * sizeof *S->M);
  S->A = malloc(nnz * sizeof *S->A);
  S->rhs = malloc(((size_t)S->n + (size_t)S->nm + 1) * sizeof *S->rhs);
  S->q = malloc(((size_t)s->ncoord + 1) * sizeof *S->q);
  S->u = malloc(((size_t)S->n + 1) * sizeof *S->u);
  S->lambda = calloc((size_t)S->nm + 1, sizeof *S->lambda);
  if (!S->K || !S->M || !S->A || !S->rhs || !S->q || !S->u || !S->lambda)
    return ancf_fail(err, ANCF_ERR_MEMORY, "out of memory");
  if (S->nm == 0) {
    S->pattern.n = S->a->n;
    S->pattern.nnz = S->a->nnz;
    S->pattern.colptr = S->a->colptr;
    S->pattern.rowind = S->a->rowind;
    int kind;
    ANCF_CALL(ancf_lu_choose(&S->pattern, num->linear_solver, NULL, &kind,
                             err));
    return ancf_lu_create(&S->pattern, kind, &S->a->timings, &S->lu, err);
  }
  ANCF_CALL(ancf_constraint_set_create(s, &S->cs, err));
  ANCF_CALL(ancf_saddle_create(S->a, S->cs, num->linear_solver, "joints", 1,
                               &S->sad, err));
  S->pattern = S->sad->A;
  return ANCF_OK;
}

/* max_i K_ii / M_ii over the free coordinates. */
static double modal_stiffness_scale(const modal_system *S) {
  const ancf_assembly *a = S->a;
  double s = 0.0;
  for (int64_t col = 0; col < a->n; col++)
    for (int64_t p = a->colptr[col]; p < a->colptr[col + 1]; p++)
      if (a->rowind[p] == col && S->M[p] > 0.0)
        s = fmax(s, fabs(S->K[p]) / S->M[p]);
  return s > 0.0 ? s : 1.0;
}

/* K and M at the linearisation state; sigma; the factors of the saddle
 * matrix with K - sigma M. */
static int modal_factor(modal_system *S, const modal_config *c,
                        ancf_error *err) {
  ancf_scene_restrict(S->scene, S->q, S->u);
  /* the checks of an accepted state (a force table's range) hold here too */
  ANCF_CALL(ancf_assembly_commit(S->a, S->u, NULL, S->t, err));
  ANCF_CALL(ancf_assembly_static_jacobian(S->a, S->u, S->t, S->K, NULL, err));
  ancf_assembly_mass(S->a, S->M);
  double scale = modal_stiffness_scale(S);
  /* far beyond the mesh's highest omega^2 every shift-inverted eigenvalue
   * 1/(omega^2 - sigma) is about -1/sigma: ARPACK cannot separate them */
  if (!isnan(c->shift) && !(fabs(c->shift) <= 1e3 * scale))
    return ancf_fail(err, ANCF_ERR_INPUT,
                     "modal: solver.shift = %g is beyond 1000 times the "
                     "mesh's highest omega^2 (about %.3g (rad/s)^2): the "
                     "shifted eigenvalues would all be about -1/shift and "
                     "could not be told apart; give a shift near the "
                     "frequencies wanted, (2 pi f)^2, or leave it out",
                     c->shift, scale);
  S->sigma = isnan(c->shift) ? -1e-8 * scale : c->shift;
  for (int64_t k = 0; k < S->a->nnz; k++)
    S->A[k] = S->K[k] - S->sigma * S->M[k];
  int rc;
  if (S->nm == 0) {
    rc = ancf_lu_factor(S->lu, S->A, err);
  } else {
    ancf_constraint_set_update(S->cs, S->u, S->t);
    rc = ancf_saddle_factor(S->sad, S->A, 1.0, 1.0, S->lambda, err);
  }
  if (rc != ANCF_OK) {
    ancf_error e = *err;
    return ancf_fail(err, ANCF_ERR_SOLVE,
                     "modal: K - sigma M (sigma = %.6g) could not be "
                     "factored: %s. sigma is an eigenvalue, or a joint is "
                     "redundant: try another solver.shift",
                     S->sigma, e.message);
  }
  return ANCF_OK;
}

/* y[n] = M x[n] (M on the assembly's full CSC pattern). */
static void modal_mass_times(const modal_system *S, const double *x,
                             double *y) {
  const ancf_assembly *a = S->a;
  memset(y, 0, (size_t)S->n * sizeof *y);
  for (int64_t col = 0; col < a->n; col++)
    for (int64_t p = a->colptr[col]; p < a->colptr[col + 1]; p++)
      y[a->rowind[p]] += S->M[p] * x[col];
}

/* y[n] = S z: the u-part of the saddle solve with right-hand side [z; 0]. */
static int modal_solve(modal_system *S, const double *z, double *y,
                       ancf_error *err) {
  memcpy(S->rhs, z, (size_t)S->n * sizeof *z);
  memset(S->rhs + S->n, 0, (size_t)S->nm * sizeof *S->rhs);
  ANCF_CALL(ancf_lu_solve(S->nm ? S->sad->lu : S->lu, S->rhs, err));
  memcpy(y, S->rhs, (size_t)S->n * sizeof *y);
  return ANCF_OK;
}

/* ---- ARPACK ------------------------------------------------------------- */

typedef struct modal_arpack {
  int n, nev, ncv, lworkl;
  double *resid, *V, *workd, *workl, *d;
  int *select;
  int iparam[11], ipntr[11];
} modal_arpack;

static void modal_arpack_free(modal_arpack *R) {
  free(R->resid);
  free(R->V);
  free(R->workd);
  free(R->workl);
  free(R->d);
  free(R->select);
}

static int modal_arpack_create(modal_arpack *R, int n, int nev,
                               ancf_error *err) {
  memset(R, 0, sizeof *R);
  R->n = n;
  R->nev = nev;
  /* ncv: ARPACK's guide recommends ncv >= 2 nev; more vectors cost memory
   * n ncv but fewer restarts */
  R->ncv = 2 * nev + 20 < n ? 2 * nev + 20 : n;
  R->lworkl = R->ncv * (R->ncv + 8);
  R->resid = malloc((size_t)n * sizeof *R->resid);
  R->V = malloc((size_t)n * (size_t)R->ncv * sizeof *R->V);
  R->workd = malloc(3 * (size_t)n * sizeof *R->workd);
  R->workl = malloc((size_t)R->lworkl * sizeof *R->workl);
  R->d = malloc((size_t)nev * sizeof *R->d);
  R->select = calloc((size_t)R->ncv, sizeof *R->select);
  if (!R->resid || !R->V || !R->workd || !R->workl || !R->d || !R->select)
    return ancf_fail(err, ANCF_ERR_MEMORY, "out of memory for ARPACK (%d x "
                     "%d Lanczos vectors)", n, R->ncv);
  return ANCF_OK;
}

static const char *arpack_reason(int info) {
  switch (info) {
  case 1:
    return "the maximum number of restarts was reached (raise "
           "solver.max_iterations or loosen solver.tolerance)";
  case 3:
    return "no shifts could be applied (raise the number of modes or "
           "change solver.shift)";
  case -9999:
    return "no Arnoldi factorization could be built";
  default:
    return "ARPACK reported an error";
  }
}

/* The reverse-communication loop of dsaupd (bmat 'G', mode 3): ido -1 and
 * 1 want OP x = S M x (for 1 with M x given), ido 2 wants M x. */
static int modal_lanczos(modal_system *S, modal_arpack *R,
                         const modal_config *c, ancf_solver_io *io,
                         long *solves, ancf_error *err) {
  int ido = 0, info = 0;
  memset(R->iparam, 0, sizeof R->iparam);
  R->iparam[0] = 1;                  /* exact shifts                       */
  R->iparam[2] = c->max_iterations;
  R->iparam[6] = 3;                  /* shift-invert mode                  */
  for (;;) {
    dsaupd_c(&ido, "G", R->n, "LM", R->nev, c->tolerance, R->resid, R->ncv,
             R->V, R->n, R->iparam, R->ipntr, R->workd, R->workl, R->lworkl,
             &info);
    double *x = R->workd + R->ipntr[0] - 1;
    double *y = R->workd + R->ipntr[1] - 1;
    if (ido == -1) {
      modal_mass_times(S, x, y);
      ANCF_CALL(modal_solve(S, y, y, err));
      (*solves)++;
    } else if (ido == 1) {
      ANCF_CALL(modal_solve(S, R->workd + R->ipntr[2] - 1, y, err));
      (*solves)++;
    } else if (ido == 2) {
      modal_mass_times(S, x, y);
    } else {
      break;
    }
    if (io->interrupted(io->ctx))
      return ancf_fail(err, ANCF_ERR_SOLVE,
                       "interrupted (%s) during the Lanczos iteration: no "
                       "modes were written",
                       io->interrupt_name(io->ctx));
  }
  if (info < 0 || info == 1 || info == 3)
    return ancf_fail(err, ANCF_ERR_SOLVE,
                     "modal: ARPACK dsaupd stopped (info %d): %s; %d of %d "
                     "modes had converged",
                     info, arpack_reason(info),
                     R->iparam[4] < R->nev ? R->iparam[4] : R->nev, R->nev);
  int rinfo = 0;
  dseupd_c(1, "A", R->select, R->d, R->V, R->n, S->sigma, "G", R->n, "LM",
           R->nev, c->tolerance, R->resid, R->ncv, R->V, R->n, R->iparam,
           R->ipntr, R->workd, R->workl, R->lworkl, &rinfo);
  if (rinfo != 0)
    return ancf_fail(err, ANCF_ERR_SOLVE,
                     "modal: ARPACK dseupd failed (info %d)", rinfo);
  return ANCF_OK;
}

/* ---- the modes' outputs ------------------------------------------------- */

/* Diagonal of the bounding box of the nodes' positions in q. */
static double modal_model_size(const ancf_scene *s, const double *q) {
  double lo[3] = {INFINITY, INFINITY, INFINITY};
  double hi[3] = {-INFINITY, -INFINITY, -INFINITY};
  for (int i = 0; i < s->ncoord; i++)
    if (ancf_scene_is_position(s, i)) {
      int d = i - s->node_offset[s->coord_node[i]];
      lo[d] = fmin(lo[d], q[i]);
      hi[d] = fmax(hi[d], q[i]);
    }
  double D2 = 0.0;
  for (int d = 0; d < 3; d++)
    if (hi[d] >= lo[d])
      D2 += (hi[d] - lo[d]) * (hi[d] - lo[d]);
  return D2 > 0.0 ? sqrt(D2) : s->length_scale;
}

/* phi[n] <- x scaled to a largest position component of +1 (all
 * components if no position moves). */
static void modal_normalise(const ancf_scene *s, const double *x,
                            double *phi) {
  int best = -1, best_any = 0;
  for (int d = 0; d < s->ndof; d++) {
    if (fabs(x[d]) > fabs(x[best_any]))
      best_any = d;
    if (ancf_scene_is_position(s, s->coord_of_dof[d]) &&
        (best < 0 || fabs(x[d]) > fabs(x[best])))
      best = d;
  }
  if (best < 0 || x[best] == 0.0)
    best = best_any;
  double scale = x[best] != 0.0 ? 1.0 / x[best] : 1.0;
  for (int d = 0; d < s->ndof; d++)
    phi[d] = scale * x[d];
}

/* Generalized mass and participation factors of phi[n]; work[n]. */
static void modal_participation(const modal_system *S, const double *phi,
                                double *work, double *mass,
                                double participation[3]) {
  const ancf_scene *s = S->scene;
  modal_mass_times(S, phi, work);
  double m = 0.0, g[3] = {0.0, 0.0, 0.0};
  for (int d = 0; d < S->n; d++) {
    int coord = s->coord_of_dof[d];
    m += phi[d] * work[d];
    if (ancf_scene_is_position(s, coord))
      g[coord - s->node_offset[s->coord_node[coord]]] += work[d];
  }
  *mass = m;
  for (int k = 0; k < 3; k++)
    participation[k] = m > 0.0 ? g[k] / m : 0.0;
}

static int modal_report(modal_system *S, const modal_arpack *R,
                        ancf_solver_io *io, ancf_error *err) {
  const ancf_scene *s = S->scene;
  double *phi = malloc(((size_t)S->n + 1) * sizeof *phi);
  double *work = malloc(((size_t)S->n + 1) * sizeof *work);
  double *shape = malloc(((size_t)s->ncoord + 1) * sizeof *shape);
  if (!phi || !work || !shape) {
    free(phi), free(work), free(shape);
    return ancf_fail(err, ANCF_ERR_MEMORY, "out of memory");
  }
  double top = 0.0;
  for (int i = 0; i < R->nev; i++)
    top = fmax(top, fabs(R->d[i]));
  /* the round-off of K - sigma M is of the size eps s (s the estimate of
   * the highest omega^2): below 100 eps s an omega^2 is a rigid-body mode
   * even when it is the only one computed (relative to the others alone,
   * a lone rigid mode of a free-free beam read -0.000144 Hz) */
  double zero = fmax(ANCF_MODAL_ZERO * top,
                     100.0 * DBL_EPSILON * modal_stiffness_scale(S));
  double amplitude = ANCF_MODAL_SHAPE_SCALE * modal_model_size(s, S->q);
  int rc = ANCF_OK;
  for (int i = 0; i < R->nev && rc == ANCF_OK; i++) {
    double w2 = R->d[i];
    double f = fabs(w2) <= zero
                   ? 0.0
                   : copysign(sqrt(fabs(w2)), w2) / (2.0 * M_PI);
    modal_normalise(s, R->V + (size_t)i * (size_t)R->n, phi);
    double mass, part[3];
    modal_participation(S, phi, work, &mass, part);
    memcpy(shape, S->q, (size_t)s->ncoord * sizeof *shape);
    for (int d = 0; d < S->n; d++)
      shape[s->coord_of_dof[d]] += amplitude * phi[d];
    if (io->mode)
      rc = io->mode(io->ctx, i + 1, f, mass, part, shape, err);
  }
  free(phi);
  free(work);
  free(shape);
  return rc;
}

/* ---- the run ------------------------------------------------------------ */

static int modal_state(modal_system *S, const ancf_scene *s,
                       const modal_config *c, const ancf_numerics *num,
                       ancf_solver_io *io, ancf_error *err) {
  if (c->about == 0) {
    memcpy(S->q, s->q_ref, (size_t)s->ncoord * sizeof *S->q);
    S->t = 0.0;
    return ANCF_OK;
  }
  const char *why = ancf_scene_unsymmetric_reason(s, 0);
  if (why)
    return ancf_fail(err, ANCF_ERR_INPUT,
                     "modal.about: static needs a symmetric tangent, but "
                     "%s; linearise about the reference state (about: "
                     "reference) or replace the follower load by a dead one",
                     why);
  return modal_static_state(s, c, num, io, S->q, S->lambda, &S->t, err);
}

static int modal_check_size(const ancf_scene *s, const modal_config *c,
                            ancf_error *err) {
  int room = s->ndof - s->nmultipliers - 1;
  if (c->modes > room)
    return ancf_fail(err, ANCF_ERR_INPUT,
                     "modal: %d modes asked, but the scene has %d free "
                     "coordinates and %d joint rows, so at most %d can be "
                     "computed: lower solver.modes or refine the mesh",
                     c->modes, s->ndof, s->nmultipliers, room > 0 ? room : 0);
  return ANCF_OK;
}

static int modal_run(const ancf_scene *s, const void *config,
                     const ancf_numerics *num, ancf_solver_io *io,
                     ancf_run_stats *st, ancf_error *err) {
  const modal_config *c = config;
  io->begin(io->ctx, 0.0, 1);
  ANCF_CALL(modal_check_size(s, c, err));
  modal_system S;
  modal_arpack R;
  memset(&R, 0, sizeof R);
  long solves = 0;
  int rc = modal_system_create(&S, s, num, err);
  if (rc == ANCF_OK)
    rc = modal_state(&S, s, c, num, io, err);
  if (rc == ANCF_OK)
    rc = modal_factor(&S, c, err);
  if (rc == ANCF_OK)
    rc = io->step(io->ctx, 0, S.t, S.q, NULL, S.nm ? S.lambda : NULL, NULL,
                  0, err);
  if (rc == ANCF_OK)
    rc = modal_arpack_create(&R, S.n, c->modes, err);
  if (rc == ANCF_OK)
    rc = modal_lanczos(&S, &R, c, io, &solves, err);
  if (rc == ANCF_OK)
    rc = modal_report(&S, &R, io, err);
  st->steps = rc == ANCF_OK ? 1 : 0;
  st->t_reached = S.t;
  st->factorizations = 1;
  st->jacobian_evaluations = 1;
  st->newton_iterations = R.iparam[2]; /* Lanczos restarts               */
  st->residual_evaluations = solves;   /* applications of OP             */
  st->multipliers = s->nmultipliers;
  if (S.a)
    st->timings = S.a->timings;
  if (rc == ANCF_OK)
    snprintf(st->stop_reason, sizeof st->stop_reason,
             "%d modes about the %s state (shift %.6g)", c->modes,
             c->about ? "static" : "reference", S.sigma);
  modal_arpack_free(&R);
  modal_system_free(&S);
  return rc;
}

/* memory: the static solver's estimates x 1.5 (the mass, K - sigma M and
 * the tangent on the pattern besides the factors; ncv + 3 Lanczos vectors
 * per coordinate) */
const ancf_solver_type ancf_modal_solver = {
    .name = "modal",
    .flags = ANCF_SOLVER_NEEDS_MASS | ANCF_SOLVER_HANDLES_JOINTS,
    .memory_per_entry = 90.0,
    .memory_per_coordinate = 192.0,
    .option_keys = modal_keys,
    .configure = modal_configure,
    .free_config = modal_free_config,
    .run = modal_run,
    .bench_sweep = NULL,
    .bench_reference = NULL};
