/* rotational_spring_damper.c - a torsional spring-damper-actuator about a
 * revolute joint's axis (ChLinkRSDA of Project Chrono, TorsionalSpringDamper
 * of Exudyn), between the joint's two sides: two rigid bodies, or a rigid
 * body and ground.
 *
 * With phi the rotation of the joint's `at` side relative to its `to`
 * side about the axis (revolute_angle.h: the motor joint's atan2 form, 0
 * at the reference state) and phi' its rate, the torque on `at` (and -tau
 * on `to`) is
 *   tau = -k (phi - phi0) - c phi' + tau_a g(t),
 * g the time function of the actuator torque tau_a (1 if no ramp: is
 * given). Its generalized force is the virtual work tau dphi:
 *   Q = tau phi_x,
 *   dQ/dx = tau phi_xx - k phi_x phi_x^T - c phi_x (phi_xx v)^T,
 *   dQ/dv = -c phi_x phi_x^T,
 * (the generalized force of a torque by virtual work, Q = (dphi/dq)^T tau:
 * Shabana, Dynamics of Multibody Systems, 3rd ed., Cambridge University
 * Press 2005, ch. 3). The stored energy
 * is k (phi - phi0)^2 / 2; the damper and the actuator store none. In
 * statics v = 0: the damper gives nothing and the actuator acts at g of
 * the load factor.
 *
 * Choices
 *   - phi is a function of the coordinates alone (eval is pure): atan2 in
 *     (-pi, pi] of the relative rotation measured from the reference
 *     state. No such function counts turns, so the spring holds within
 *     less than half a turn of the reference: |phi| < 0.9 pi. Beyond it,
 *     with k != 0, eval refuses the state (returns -1, the run stops
 *     naming the element) rather than letting -k phi jump by 2 pi k where
 *     phi passes pi; the margin 0.1 pi catches any step that turns the
 *     joint by less than 0.2 pi across the jump. The rest angle phi0 may
 *     be any number (a spring wound up by several turns at the reference
 *     state). Without a spring (k = 0) the damper and the actuator see
 *     only phi' and phi_x, smooth over any number of turns: no limit.
 *   - The reported elongation is the twist phi - phi0, the rate phi'.
 *
 * Case file: {type: rotational_spring_damper, name, joint: NAME (a
 * revolute between two rigid bodies or a rigid body and ground),
 * stiffness: k (N m/rad, default 0), damping: c (N m s/rad, default 0),
 * rest_angle: phi0 (rad, default 0), torque: tau_a (N m, default 0),
 * ramp: TIME FUNCTION (of the torque), allow_negative: false}. k and c
 * must be >= 0 unless allow_negative: true. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "engine/core/force_element.h"
#include "engine/core/forces/revolute_angle.h"
#include "engine/core/scene.h"

/* |phi| beyond which a spring refuses the state (see Choices) */
#define RSD_PHI_LIMIT (0.9 * M_PI)

typedef struct rsd_data {
  ancf_revolute_angle angle;
  double k, c, phi0, torque;
  int has_ramp;
  ancf_ramp ramp;
} rsd_data;

enum { RSD_JOINT, RSD_K, RSD_C, RSD_PHI0, RSD_TORQUE, RSD_RAMP, RSD_NEG };
static const ancf_param rsd_params[] = {
    {"joint", ANCF_PARAM_JOINT, 1},       {"stiffness", ANCF_PARAM_NUMBER, 0},
    {"damping", ANCF_PARAM_NUMBER, 0},    {"rest_angle", ANCF_PARAM_NUMBER, 0},
    {"torque", ANCF_PARAM_NUMBER, 0},     {"ramp", ANCF_PARAM_RAMP, 0},
    {"allow_negative", ANCF_PARAM_FLAG, 0}, {NULL, 0, 0}};

static void rsd_free(void *data) {
  rsd_data *D = data;
  if (!D)
    return;
  ancf_revolute_angle_free(&D->angle);
  ancf_ramp_free(&D->ramp);
  free(D);
}

static int rsd_numbers(const ancf_param_value *v, rsd_data *D, int *bad,
                       ancf_error *err) {
  const int keys[4] = {RSD_K, RSD_C, RSD_PHI0, RSD_TORQUE};
  double *dest[4] = {&D->k, &D->c, &D->phi0, &D->torque};
  for (int i = 0; i < 4; i++) {
    *dest[i] = v[keys[i]].present ? v[keys[i]].numbers[0] : 0.0;
    if (!isfinite(*dest[i])) {
      *bad = keys[i];
      return ancf_fail(err, ANCF_ERR_INPUT, "must be a finite number");
    }
  }
  int neg = v[RSD_NEG].present && v[RSD_NEG].flag;
  if (!neg && (D->k < 0.0 || D->c < 0.0)) {
    *bad = D->k < 0.0 ? RSD_K : RSD_C;
    return ancf_fail(err, ANCF_ERR_INPUT,
                     "must be >= 0 (a negative stiffness or damping feeds "
                     "energy into the bodies; say allow_negative: true if "
                     "that is meant)");
  }
  if (v[RSD_RAMP].present && !v[RSD_TORQUE].present) {
    *bad = RSD_RAMP;
    return ancf_fail(err, ANCF_ERR_INPUT,
                     "ramp: is the time function of the actuator torque; "
                     "give torque: too");
  }
  return ANCF_OK;
}

static int rsd_build(ancf_force_element *fe, const ancf_scene *s,
                     const ancf_param_value *v, int *bad, ancf_error *err) {
  rsd_data *D = calloc(1, sizeof *D);
  if (!D)
    return ancf_fail(err, ANCF_ERR_MEMORY, "out of memory");
  fe->data = D;
  ANCF_CALL(rsd_numbers(v, D, bad, err));
  *bad = RSD_JOINT;
  ANCF_CALL(ancf_revolute_angle_build(&D->angle, fe, s, v[RSD_JOINT].joint,
                                      err));
  if (v[RSD_RAMP].present) {
    *bad = RSD_RAMP;
    D->has_ramp = 1;
    ANCF_CALL(ancf_ramp_copy(&D->ramp, &v[RSD_RAMP].ramp));
  }
  *bad = -1;
  return ANCF_OK;
}

/* The angle state and the torque at (x, v, t). */
static int rsd_law(const rsd_data *D, const ancf_force_eval *ev,
                   ancf_angle_state *S, double *tau) {
  if (ancf_revolute_angle_eval(&D->angle, ev->x, ev->statics ? NULL : ev->v,
                               S) != 0)
    return -1;
  if (D->k != 0.0 && fabs(S->phi) > RSD_PHI_LIMIT) {
    /* the spring's range (file comment, Choices) */
    if (ev->why)
      snprintf(ev->why, ev->why_size,
               "the joint turned %.3g rad from the reference, beyond the "
               "spring's range |phi| < 0.9 pi (a pure function of the "
               "state cannot count turns)",
               S->phi);
    return -1;
  }
  double g = D->has_ramp ? ancf_ramp_value(&D->ramp, ev->t) : 1.0;
  *tau = -D->k * (S->phi - D->phi0) - D->c * S->rate + D->torque * g;
  return isfinite(*tau) ? 0 : -1;
}

static int rsd_eval(const ancf_force_element *fe, const ancf_force_eval *ev) {
  const rsd_data *D = fe->data;
  ancf_angle_state S;
  double tau;
  if (rsd_law(D, ev, &S, &tau) != 0)
    return -1;
  int n = fe->ncoord;
  for (int i = 0; i < n; i++)
    ev->Q[i] = tau * S.phi_x[i];
  if (ev->K) {
    ancf_revolute_angle_add_hessian(&D->angle, &S, tau, ev->K);
    double c = ev->statics ? 0.0 : D->c;
    for (int j = 0; j < n; j++)
      for (int i = 0; i < n; i++)
        ev->K[i + n * j] -= S.phi_x[i] * (D->k * S.phi_x[j] +
                                          c * S.phi_xx_v[j]);
  }
  if (ev->C && !ev->statics && D->c != 0.0)
    for (int j = 0; j < n; j++)
      for (int i = 0; i < n; i++)
        ev->C[i + n * j] -= D->c * S.phi_x[i] * S.phi_x[j];
  return 0;
}

static int rsd_report(const ancf_force_element *fe, const ancf_force_eval *ev,
                      ancf_force_report *out) {
  const rsd_data *D = fe->data;
  ancf_angle_state S;
  double tau;
  if (rsd_law(D, ev, &S, &tau) != 0)
    return -1;
  double twist = S.phi - D->phi0;
  out->force = tau;
  out->elongation = twist;
  out->rate = S.rate;
  out->power = tau * S.rate; /* Q . v = tau phi_x . v */
  out->energy = 0.5 * D->k * twist * twist;
  return 0;
}

/* Only the damper breaks the symmetry of dQ/dx (the spring and the
 * actuator are gradients of -k (phi - phi0)^2 / 2 + tau_a g phi). */
static int rsd_damped(const ancf_force_element *fe) {
  const rsd_data *D = fe->data;
  return D->c != 0.0;
}

const ancf_force_type ancf_rotational_spring_damper_force = {
    .name = "rotational_spring_damper",
    .params = rsd_params,
    .build = rsd_build,
    .free_data = rsd_free,
    .eval = rsd_eval,
    .report = rsd_report,
    .unsymmetric = rsd_damped,
    .velocity_dependent = rsd_damped,
};
