/* motor.c - rotation motor: the side `at` (a rigid body) turns relative to
 * `to` (a rigid body or ground) about the axis n by the prescribed angle
 * theta(t) = angle f(t), f a time function (engine/base/ramp.h: linear
 * for a constant speed, spin_up for the Simo-Vu-Quoc profile). It is one
 * row and prescribes only the angle: pair it with a revolute joint about
 * the same axis.
 *
 * With t1, t2 normal to n at the reference (ancf_perpendiculars), a1 =
 * R_to t1, a2 = R_to t2 fixed in `to` and b = R_at t1 fixed in `at`:
 *   s = b . a2 = sin(phi),  c = b . a1 = cos(phi)
 * for the relative rotation phi about n (when the axes stay parallel), and
 *   Phi = remainder(atan2(s, c) - theta(t), 2 pi)
 * in radians, so that Phi_t = -theta'(t), Phi_tt = -theta''(t) do not
 * depend on q (the solvers assume Phi_qt = 0) and the multiplier is the
 * motor torque. The remainder keeps Phi continuous near Phi = 0 over any
 * number of turns (atan2 jumps by 2 pi, theta does not). Derivatives, with
 * rho = s^2 + c^2:
 *   Phi_q = (c s_q - s c_q) / rho,
 *   Phi_qq = (c/rho) s_qq - (s/rho) c_qq - (2 s c/rho^2) s_q s_q^T
 *            + ((s^2 - c^2)/rho^2) (s_q c_q^T + c_q s_q^T)
 *            + (2 s c/rho^2) c_q c_q^T,
 * s_qq, c_qq the constant Hessians of the dot products (dot_rows.c).
 *
 * Case file: {type: motor, at: POINT (a rigid body's), to: ground |
 * POINT, axis: [x, y, z], angle: RADIANS, ramp: linear | {spin_up: T} |
 * table}. The reference state is theta = 0: f(0) must be 0. */
#include <math.h>
#include <stddef.h>
#include <stdlib.h>
#include <string.h>

#include "constraints/constraint.h"

typedef struct motor_data {
  ancf_lvec a1, a2, b;
  double angle;
  ancf_ramp f;
  int ns, nc;  /* gradient entries of s and of c */
} motor_data;

enum { MOT_AT, MOT_TO, MOT_AXIS, MOT_ANGLE, MOT_RAMP };
static const ancf_param motor_params[] = {
    {"at", ANCF_PARAM_POINT, 1},      {"to", ANCF_PARAM_POINT_OR_GROUND, 1},
    {"axis", ANCF_PARAM_VECTOR, 1},   {"angle", ANCF_PARAM_NUMBER, 1},
    {"ramp", ANCF_PARAM_RAMP, 0},     {NULL, 0, 0}};

static void motor_free(void *data) {
  motor_data *D = data;
  if (D)
    ancf_ramp_free(&D->f);
  free(D);
}

static int motor_build(ancf_constraint *c, const ancf_constraint_args *a,
                       int *bad, ancf_error *err) {
  const ancf_param_value *v = a->values;
  const ancf_point_ref *at = &v[MOT_AT].point;
  const ancf_point_ref *to = v[MOT_TO].npoints ? &v[MOT_TO].point : NULL;
  double n[3];
  int axis_rc = ancf_unit_axis(v[MOT_AXIS].numbers, n, err);
  if (axis_rc != ANCF_OK) {
    *bad = MOT_AXIS;
    return axis_rc;
  }
  if (at->nframe != 3 || (to && to->nframe != 3)) {
    *bad = at->nframe != 3 ? MOT_AT : MOT_TO;
    return ancf_fail(err, ANCF_ERR_INPUT,
                     "a motor turns a rigid body relative to a rigid body "
                     "or ground: give a rigid body's point (a beam driven "
                     "by a motor: weld it to a rigid hub)");
  }
  if (to && to->body == at->body) {
    *bad = MOT_TO;
    return ancf_fail(err, ANCF_ERR_INPUT,
                     "a motor turns one body relative to another, not to "
                     "itself");
  }
  if (!isfinite(v[MOT_ANGLE].numbers[0])) {
    *bad = MOT_ANGLE;
    return ancf_fail(err, ANCF_ERR_INPUT, "the angle must be finite");
  }
  double f0 = ancf_ramp_value(&v[MOT_RAMP].ramp, 0.0);
  if (fabs(f0 * v[MOT_ANGLE].numbers[0]) > 1e-12) {
    *bad = MOT_RAMP;
    return ancf_fail(err, ANCF_ERR_INPUT,
                     "the motor angle at t = 0 is %g rad; the reference "
                     "state is angle 0 (use a ramp with f(0) = 0)",
                     f0 * v[MOT_ANGLE].numbers[0]);
  }
  motor_data *D = calloc(1, sizeof *D);
  if (!D)
    return ancf_fail(err, ANCF_ERR_MEMORY, "out of memory");
  double t1[3], t2[3];
  ancf_perpendiculars(n, t1, t2);
  ancf_lvec_direction(&D->a1, to, t1);
  ancf_lvec_direction(&D->a2, to, t2);
  ancf_lvec_direction(&D->b, at, t1);
  D->angle = v[MOT_ANGLE].numbers[0];
  D->ns = ancf_lvec_dot_nnz(&D->b, &D->a2);
  D->nc = ancf_lvec_dot_nnz(&D->b, &D->a1);
  if (ancf_ramp_copy(&D->f, &v[MOT_RAMP].ramp) != ANCF_OK) {
    free(D);
    return ancf_fail(err, ANCF_ERR_MEMORY, "out of memory");
  }
  c->nrows = 1;
  c->data = D;
  return ANCF_OK;
}

static double dot_at(const ancf_lvec *x, const ancf_lvec *y, const double *q) {
  double X[3], Y[3];
  ancf_lvec_value(x, q, X);
  ancf_lvec_value(y, q, Y);
  return X[0] * Y[0] + X[1] * Y[1] + X[2] * Y[2];
}

static void motor_residual(const ancf_constraint *c, const double *q,
                           double t, double *phi) {
  const motor_data *D = c->data;
  double s = dot_at(&D->b, &D->a2, q), co = dot_at(&D->b, &D->a1, q);
  phi[0] = remainder(atan2(s, co) - D->angle * ancf_ramp_value(&D->f, t),
                     2.0 * M_PI);
}

static int motor_jacobian_nnz(const ancf_constraint *c) {
  const motor_data *D = c->data;
  return D->ns + D->nc;
}

/* the entries of s_q, then of c_q */
static void motor_jacobian_pattern(const ancf_constraint *c, int *rows,
                                   int *coords) {
  const motor_data *D = c->data;
  ancf_lvec_dot_pattern(&D->b, &D->a2, coords);
  ancf_lvec_dot_pattern(&D->b, &D->a1, coords + D->ns);
  for (int e = 0; e < D->ns + D->nc; e++)
    rows[e] = 0;
}

/* s, c, rho and the gradient entries s_q, c_q (into g: ns then nc) */
static void motor_gradients(const motor_data *D, const double *q, double *s,
                            double *co, double *g) {
  *s = dot_at(&D->b, &D->a2, q);
  *co = dot_at(&D->b, &D->a1, q);
  ancf_lvec_dot_gradient(&D->b, &D->a2, q, g);
  ancf_lvec_dot_gradient(&D->b, &D->a1, q, g + D->ns);
}

static void motor_jacobian(const ancf_constraint *c, const double *q,
                           double t, double *values) {
  (void)t;
  const motor_data *D = c->data;
  double s, co;
  motor_gradients(D, q, &s, &co, values);
  double rho = s * s + co * co;
  for (int e = 0; e < D->ns; e++)
    values[e] *= co / rho;
  for (int e = D->ns; e < D->ns + D->nc; e++)
    values[e] *= -s / rho;
}

static void motor_time_derivatives(const ancf_constraint *c, const double *q,
                                   double t, double *phi_t, double *phi_tt) {
  (void)q;
  const motor_data *D = c->data;
  double f, df, ddf;
  ancf_ramp_eval2(&D->f, t, &f, &df, &ddf);
  phi_t[0] = -D->angle * df;
  phi_tt[0] = -D->angle * ddf;
}

/* Entries: s_qq, c_qq (constant pattern of the dot products), then the
 * outer product of the gradient list [s_q, c_q] with itself. */
static int motor_hessian_nnz(const ancf_constraint *c) {
  const motor_data *D = c->data;
  int ng = D->ns + D->nc;
  return ancf_lvec_dot_hessian_nnz(&D->b, &D->a2) +
         ancf_lvec_dot_hessian_nnz(&D->b, &D->a1) + ng * ng;
}

static void motor_hessian_pattern(const ancf_constraint *c, int *rows,
                                  int *ci, int *cj) {
  const motor_data *D = c->data;
  int hs = ancf_lvec_dot_hessian_nnz(&D->b, &D->a2);
  int hc = ancf_lvec_dot_hessian_nnz(&D->b, &D->a1), ng = D->ns + D->nc;
  int g[2 * ANCF_LVEC_MAX_BLOCKS * 3];
  ancf_lvec_dot_hessian_pattern(&D->b, &D->a2, ci, cj);
  ancf_lvec_dot_hessian_pattern(&D->b, &D->a1, ci + hs, cj + hs);
  ancf_lvec_dot_pattern(&D->b, &D->a2, g);
  ancf_lvec_dot_pattern(&D->b, &D->a1, g + D->ns);
  int e = hs + hc;
  for (int i = 0; i < ng; i++)
    for (int j = 0; j < ng; j++, e++) {
      ci[e] = g[i];
      cj[e] = g[j];
    }
  for (int k = 0; k < e; k++)
    rows[k] = 0;
}

static void motor_hessian(const ancf_constraint *c, const double *q, double t,
                          double *values) {
  (void)t;
  const motor_data *D = c->data;
  int hs = ancf_lvec_dot_hessian_nnz(&D->b, &D->a2);
  int hc = ancf_lvec_dot_hessian_nnz(&D->b, &D->a1), ng = D->ns + D->nc;
  double g[2 * ANCF_LVEC_MAX_BLOCKS * 3], s, co;
  motor_gradients(D, q, &s, &co, g);
  double rho = s * s + co * co, r2 = rho * rho;
  double fs = co / rho, fc = -s / rho;
  double fss = -2.0 * s * co / r2, fcc = 2.0 * s * co / r2,
         fsc = (s * s - co * co) / r2;
  ancf_lvec_dot_hessian(&D->b, &D->a2, values);
  ancf_lvec_dot_hessian(&D->b, &D->a1, values + hs);
  for (int e = 0; e < hs; e++)
    values[e] *= fs;
  for (int e = hs; e < hs + hc; e++)
    values[e] *= fc;
  int e = hs + hc;
  for (int i = 0; i < ng; i++)
    for (int j = 0; j < ng; j++, e++) {
      double w = i < D->ns ? (j < D->ns ? fss : fsc)
                           : (j < D->ns ? fsc : fcc);
      values[e] = w * g[i] * g[j];
    }
}

const ancf_constraint_type ancf_rotation_motor = {
    .name = "motor",
    .linear = 0,
    .params = motor_params,
    .build = motor_build,
    .free_data = motor_free,
    .residual = motor_residual,
    .jacobian_nnz = motor_jacobian_nnz,
    .jacobian_pattern = motor_jacobian_pattern,
    .jacobian = motor_jacobian,
    .time_derivatives = motor_time_derivatives,
    .hessian_nnz = motor_hessian_nnz,
    .hessian_pattern = motor_hessian_pattern,
    .hessian = motor_hessian};
