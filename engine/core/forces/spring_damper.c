/* spring_damper.c - a translational spring-damper-actuator between two
 * material points, or a point and a fixed anchor (ChLinkTSDA of Project
 * Chrono, SpringDamper of Exudyn).
 *
 * With d = p_to - p_at, L = |d|, n = d / L, the elongation and its rate
 *   delta = L - L0,   delta' = n . (v_to - v_at),
 * the tension (positive pulls the points together)
 *   f = f_k(delta) + f_c(delta') + f_a(t),
 * f_k = k delta or a table of force against elongation, f_c = c delta' or a
 * table of force against rate, f_a = actuator * g(t), g its time function
 * (constant 1 when no ramp is given). The generalized force is the virtual
 * work of f on the two points: with D = dd/dx = S_to - S_at (the points'
 * shape functions, 3 x ncoord),
 *   Q = -f D^T n,
 *   dQ/dx = -D^T (n f_x + f (I - n n^T) D / L),
 *   f_x = f_k' n^T D + f_c' (D v)^T (I - n n^T) D / L,
 *   dQ/dv = -f_c' D^T n n^T D,
 * f_k', f_c' the slopes of the laws. The stored energy is Int f_k d delta
 * (k delta^2 / 2 for a linear spring; the table's integral otherwise).
 *
 * Case file: {type: spring_damper, name, at: POINT, to: POINT | ground,
 * anchor: [x, y, z] (with to: ground), stiffness, damping, rest_length
 * (default: the reference distance), force_table: TABLE (tension against
 * elongation, instead of stiffness), damping_table: TABLE (force against
 * rate, instead of damping), actuator: F, ramp: TIME FUNCTION,
 * allow_negative: false}. Inside a Newton iteration a table is held
 * constant beyond its ends (engine/base/ramp.h), so that a trial iterate
 * can overshoot; an accepted state beyond a table's range stops the run
 * (sd_commit), since the law there is not known.
 */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "engine/core/force_element.h"
#include "engine/core/scene.h"

extern const ancf_force_type ancf_spring_damper_force; /* below */

typedef struct sd_data {
  ancf_point_ref at, to; /* blocks as offsets into x; to.nblocks 0: anchor */
  double anchor[3];
  double k, c, L0, actuator;
  int has_force_table, has_damping_table, has_ramp;
  ancf_ramp force_table, damping_table, ramp;
} sd_data;

enum {
  SD_AT,
  SD_TO,
  SD_ANCHOR,
  SD_K,
  SD_C,
  SD_L0,
  SD_FTAB,
  SD_CTAB,
  SD_ACT,
  SD_RAMP,
  SD_NEG
};
static const ancf_param sd_params[] = {{"at", ANCF_PARAM_POINT, 1},
                                       {"to", ANCF_PARAM_POINT_OR_GROUND, 1},
                                       {"anchor", ANCF_PARAM_VECTOR, 0},
                                       {"stiffness", ANCF_PARAM_NUMBER, 0},
                                       {"damping", ANCF_PARAM_NUMBER, 0},
                                       {"rest_length", ANCF_PARAM_NUMBER, 0},
                                       {"force_table", ANCF_PARAM_RAMP, 0},
                                       {"damping_table", ANCF_PARAM_RAMP, 0},
                                       {"actuator", ANCF_PARAM_NUMBER, 0},
                                       {"ramp", ANCF_PARAM_RAMP, 0},
                                       {"allow_negative", ANCF_PARAM_FLAG, 0},
                                       {NULL, 0, 0}};

static void sd_free(void *data) {
  sd_data *D = data;
  if (!D)
    return;
  ancf_ramp_free(&D->force_table);
  ancf_ramp_free(&D->damping_table);
  ancf_ramp_free(&D->ramp);
  free(D);
}

/* A table law: a piecewise-linear table of (argument, force). */
static int sd_table(const ancf_param_value *v, int allow_negative, int *has,
                    ancf_ramp *out, ancf_error *err) {
  if (!v->present)
    return ANCF_OK;
  if (v->ramp.kind != ANCF_RAMP_TABLE)
    return ancf_fail(err, ANCF_ERR_INPUT,
                     "give a table of [argument, force] rows");
  for (int i = 1; !allow_negative && i < v->ramp.npoints; i++)
    if (v->ramp.f[i] < v->ramp.f[i - 1])
      return ancf_fail(err, ANCF_ERR_INPUT,
                       "the force must not fall as its argument grows (row "
                       "%d: a negative stiffness or damping feeds energy "
                       "into the bodies; say allow_negative: true if that "
                       "is meant)",
                       i + 1);
  *has = 1;
  return ancf_ramp_copy(out, &v->ramp);
}

/* The reference positions of the two ends. */
static void sd_ends(const sd_data *D, const double *x, double pa[3],
                    double pb[3]) {
  ancf_point_position(&D->at, x, pa);
  if (D->to.nblocks)
    ancf_point_position(&D->to, x, pb);
  else
    memcpy(pb, D->anchor, sizeof D->anchor);
}

static int sd_check_numbers(const ancf_param_value *v, sd_data *D, int *bad,
                            ancf_error *err) {
  int neg = v[SD_NEG].present && v[SD_NEG].flag;
  D->k = v[SD_K].present ? v[SD_K].numbers[0] : 0.0;
  D->c = v[SD_C].present ? v[SD_C].numbers[0] : 0.0;
  D->actuator = v[SD_ACT].present ? v[SD_ACT].numbers[0] : 0.0;
  const int keys[3] = {SD_K, SD_C, SD_ACT};
  const double vals[3] = {D->k, D->c, D->actuator};
  for (int i = 0; i < 3; i++)
    if (!isfinite(vals[i])) {
      *bad = keys[i];
      return ancf_fail(err, ANCF_ERR_INPUT, "must be a finite number");
    }
  if (!neg && (D->k < 0.0 || D->c < 0.0)) {
    *bad = D->k < 0.0 ? SD_K : SD_C;
    return ancf_fail(err, ANCF_ERR_INPUT,
                     "must be >= 0 (a negative stiffness or damping feeds "
                     "energy into the bodies; say allow_negative: true if "
                     "that is meant)");
  }
  if (v[SD_FTAB].present && v[SD_K].present) {
    *bad = SD_FTAB;
    return ancf_fail(err, ANCF_ERR_INPUT,
                     "give stiffness: or force_table:, not both");
  }
  if (v[SD_CTAB].present && v[SD_C].present) {
    *bad = SD_CTAB;
    return ancf_fail(err, ANCF_ERR_INPUT,
                     "give damping: or damping_table:, not both");
  }
  return ANCF_OK;
}

static int sd_build(ancf_force_element *fe, const ancf_scene *s,
                    const ancf_param_value *v, int *bad, ancf_error *err) {
  sd_data *D = calloc(1, sizeof *D);
  if (!D)
    return ancf_fail(err, ANCF_ERR_MEMORY, "out of memory");
  fe->data = D;
  ANCF_CALL(sd_check_numbers(v, D, bad, err));
  *bad = SD_AT;
  ANCF_CALL(ancf_force_add_point(fe, s, &v[SD_AT].point, &D->at, err));
  int ground = v[SD_TO].npoints == 0;
  if (ground != v[SD_ANCHOR].present) {
    *bad = ground ? SD_TO : SD_ANCHOR;
    return ancf_fail(err, ANCF_ERR_INPUT,
                     ground ? "to: ground needs anchor: [x, y, z], the fixed "
                              "point the spring is attached to"
                            : "anchor: is the ground point of a spring with "
                              "to: ground; this one ends at a point of a body");
  }
  double pa[3], pb[3];
  memcpy(pa, v[SD_AT].point.p0, sizeof pa);
  if (ground) {
    memcpy(D->anchor, v[SD_ANCHOR].numbers, sizeof D->anchor);
    memcpy(pb, D->anchor, sizeof pb);
  } else {
    *bad = SD_TO;
    ANCF_CALL(ancf_force_add_point(fe, s, &v[SD_TO].point, &D->to, err));
    memcpy(pb, v[SD_TO].point.p0, sizeof pb);
  }
  double L = sqrt((pb[0] - pa[0]) * (pb[0] - pa[0]) +
                  (pb[1] - pa[1]) * (pb[1] - pa[1]) +
                  (pb[2] - pa[2]) * (pb[2] - pa[2]));
  double scale = 1.0 + s->size;
  if (!(L > 1e-9 * scale)) {
    *bad = SD_TO;
    return ancf_fail(err, ANCF_ERR_INPUT,
                     "the two ends coincide in the reference state (a "
                     "spring between a point and itself has no direction)");
  }
  D->L0 = v[SD_L0].present ? v[SD_L0].numbers[0] : L;
  if (!(D->L0 > 0.0) || !isfinite(D->L0)) {
    *bad = SD_L0;
    return ancf_fail(err, ANCF_ERR_INPUT, "the rest length must be > 0, got %g",
                     D->L0);
  }
  *bad = SD_FTAB;
  int neg = v[SD_NEG].present && v[SD_NEG].flag;
  ANCF_CALL(
      sd_table(&v[SD_FTAB], neg, &D->has_force_table, &D->force_table, err));
  *bad = SD_CTAB;
  ANCF_CALL(sd_table(&v[SD_CTAB], neg, &D->has_damping_table, &D->damping_table,
                     err));
  *bad = SD_RAMP;
  if (v[SD_RAMP].present && !v[SD_ACT].present)
    return ancf_fail(err, ANCF_ERR_INPUT,
                     "ramp: is the actuator's time function: give actuator: "
                     "(a force), or leave ramp: out");
  if (v[SD_RAMP].present) {
    D->has_ramp = 1;
    ANCF_CALL(ancf_ramp_copy(&D->ramp, &v[SD_RAMP].ramp));
  }
  *bad = -1;
  return ANCF_OK;
}

/* The state of the law at (x, v, t): n, L, delta, rate, D v, the tension
 * and the slopes. */
typedef struct sd_state {
  double n[3], L, delta, rate, dv[3], f, fk, fk_slope, fc, fc_slope;
} sd_state;

static int sd_law(const sd_data *D, const ancf_force_eval *ev, sd_state *S) {
  double pa[3], pb[3], va[3], vb[3] = {0, 0, 0};
  sd_ends(D, ev->x, pa, pb);
  ancf_point_position(&D->at, ev->v, va);
  if (D->to.nblocks)
    ancf_point_position(&D->to, ev->v, vb);
  double d[3] = {pb[0] - pa[0], pb[1] - pa[1], pb[2] - pa[2]};
  S->L = sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
  if (!(S->L > 1e-12 * D->L0) || !isfinite(S->L))
    return -1;
  S->rate = 0.0;
  for (int i = 0; i < 3; i++) {
    S->n[i] = d[i] / S->L;
    S->dv[i] = vb[i] - va[i];
    S->rate += S->n[i] * S->dv[i];
  }
  S->delta = S->L - D->L0;
  if (D->has_force_table)
    ancf_ramp_eval(&D->force_table, S->delta, &S->fk, &S->fk_slope);
  else
    S->fk = D->k * S->delta, S->fk_slope = D->k;
  if (D->has_damping_table)
    ancf_ramp_eval(&D->damping_table, S->rate, &S->fc, &S->fc_slope);
  else
    S->fc = D->c * S->rate, S->fc_slope = D->c;
  if (ev->statics) /* no rates in statics */
    S->fc = S->fc_slope = 0.0;
  double g = D->has_ramp ? ancf_ramp_value(&D->ramp, ev->t) : 1.0;
  S->f = S->fk + S->fc + D->actuator * g;
  return isfinite(S->f) ? 0 : -1;
}

/* Row vector a^T D (a[3]) into out[ncoord] (D = S_to - S_at). */
static void sd_row(const sd_data *D, const double *a, int ncoord, double *out) {
  memset(out, 0, (size_t)ncoord * sizeof *out);
  for (int j = 0; j < D->at.nblocks; j++)
    for (int k = 0; k < 3; k++)
      out[D->at.block[j] + k] -= D->at.weight[j] * a[k];
  for (int j = 0; j < D->to.nblocks; j++)
    for (int k = 0; k < 3; k++)
      out[D->to.block[j] + k] += D->to.weight[j] * a[k];
}

static int sd_eval(const ancf_force_element *fe, const ancf_force_eval *ev) {
  const sd_data *D = fe->data;
  sd_state S;
  if (sd_law(D, ev, &S) != 0)
    return -1;
  int nc = fe->ncoord;
  double nD[ANCF_FORCE_MAX_COORDS], e_k[3], col[ANCF_FORCE_MAX_COORDS];
  sd_row(D, S.n, nc, nD);
  for (int i = 0; i < nc; i++)
    ev->Q[i] = -S.f * nD[i];
  if (ev->K) {
    /* f_x = fk' nD + fc' (P dv)^T D / L, P = I - n n^T */
    double ndv = S.n[0] * S.dv[0] + S.n[1] * S.dv[1] + S.n[2] * S.dv[2];
    double pdv[3], fx[ANCF_FORCE_MAX_COORDS];
    for (int k = 0; k < 3; k++)
      pdv[k] = (S.dv[k] - ndv * S.n[k]) / S.L;
    sd_row(D, pdv, nc, fx);
    for (int j = 0; j < nc; j++)
      fx[j] = S.fk_slope * nD[j] + S.fc_slope * fx[j];
    /* column j: -(nD_i fx_j + f (D^T P D)_ij / L) */
    for (int k = 0; k < 3; k++) {
      /* D^T P D = sum_k (D^T P e_k)(e_k^T D): row k of D is e_k^T D */
      for (int m = 0; m < 3; m++)
        e_k[m] = (m == k) - S.n[m] * S.n[k];
      sd_row(D, e_k, nc, col); /* (P e_k)^T D */
      double ek[3] = {k == 0, k == 1, k == 2}, rowk[ANCF_FORCE_MAX_COORDS];
      sd_row(D, ek, nc, rowk);
      for (int j = 0; j < nc; j++)
        if (rowk[j] != 0.0)
          for (int i = 0; i < nc; i++)
            ev->K[i + nc * j] -= S.f / S.L * col[i] * rowk[j];
    }
    for (int j = 0; j < nc; j++)
      for (int i = 0; i < nc; i++)
        ev->K[i + nc * j] -= nD[i] * fx[j];
  }
  if (ev->C && S.fc_slope != 0.0 && !ev->statics)
    for (int j = 0; j < nc; j++)
      for (int i = 0; i < nc; i++)
        ev->C[i + nc * j] -= S.fc_slope * nD[i] * nD[j];
  return 0;
}

/* Int_0^delta f_k: k delta^2 / 2, or the table's piecewise-linear
 * integral (constant beyond its ends). */
static double sd_energy(const sd_data *D, double delta) {
  if (!D->has_force_table)
    return 0.5 * D->k * delta * delta;
  /* trapezoids from 0 to delta over the table's knots */
  const ancf_ramp *T = &D->force_table;
  double a = fmin(0.0, delta), b = fmax(0.0, delta), sum = 0.0;
  double x0 = a;
  for (int i = 0; i <= T->npoints; i++) {
    double x1 = i < T->npoints ? fmin(fmax(T->t[i], a), b) : b;
    if (x1 > x0)
      sum +=
          0.5 * (x1 - x0) * (ancf_ramp_value(T, x0) + ancf_ramp_value(T, x1));
    x0 = fmax(x0, x1);
  }
  return delta >= 0.0 ? sum : -sum;
}

static int sd_report(const ancf_force_element *fe, const ancf_force_eval *ev,
                     ancf_force_report *out) {
  const sd_data *D = fe->data;
  sd_state S;
  if (sd_law(D, ev, &S) != 0)
    return -1;
  out->force = S.f;
  out->elongation = S.delta;
  out->rate = S.rate;
  out->power = -S.f * S.rate; /* Q . v = -f n . (v_to - v_at) */
  out->energy = sd_energy(D, S.delta);
  return 0;
}

static int sd_unsymmetric(const ancf_force_element *fe) {
  const sd_data *D = fe->data;
  return D->c != 0.0 || D->has_damping_table;
}

/* "beyond the table's range" of table T at argument x, or 0. */
static int sd_check_range(const ancf_force_element *fe, const ancf_ramp *T,
                          double x, const char *table, const char *argument,
                          double t, ancf_error *err) {
  double lo = T->t[0], hi = T->t[T->npoints - 1];
  if (x >= lo && x <= hi)
    return ANCF_OK;
  return ancf_fail(err, ANCF_ERR_SOLVE,
                   "at t = %.6g: spring_damper '%s': its %s %.9g is beyond "
                   "its %s's range [%g, %g]; the law is not known there: "
                   "extend the table to span the motion",
                   t, fe->name, argument, x, table, lo, hi);
}

/* After every accepted step: the state must lie inside the tables. */
static int sd_commit(const ancf_force_element *fe, const ancf_force_eval *ev,
                     ancf_error *err) {
  const sd_data *D = fe->data;
  if (!D->has_force_table && !D->has_damping_table)
    return ANCF_OK;
  sd_state S;
  if (sd_law(D, ev, &S) != 0)
    return ancf_fail(err, ANCF_ERR_SOLVE,
                     "at t = %.6g: spring_damper '%s': its ends coincide or "
                     "its force is not finite", ev->t, fe->name);
  if (D->has_force_table)
    ANCF_CALL(sd_check_range(fe, &D->force_table, S.delta, "force_table",
                             "elongation", ev->t, err));
  if (D->has_damping_table && !ev->statics)
    ANCF_CALL(sd_check_range(fe, &D->damping_table, S.rate, "damping_table",
                             "elongation rate", ev->t, err));
  return ANCF_OK;
}

const ancf_force_type ancf_spring_damper_force = {
    .name = "spring_damper",
    .params = sd_params,
    .build = sd_build,
    .free_data = sd_free,
    .eval = sd_eval,
    .report = sd_report,
    .unsymmetric = sd_unsymmetric,
    .velocity_dependent = sd_unsymmetric,
    .commit = sd_commit,
};
