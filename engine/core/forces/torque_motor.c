/* torque_motor.c - a motor that drives a revolute joint by a prescribed
 * torque (not a prescribed angle: that is the motor joint,
 * constraints/motor.c), between the joint's two sides: two rigid bodies,
 * or a rigid body and ground. The torque tau acts on `at`, positive about
 * the joint's axis, and -tau on `to`:
 *   tau = T g(t)                     (torque: T, ramp: g; g = 1 without),
 *   tau = T_s (1 - omega / w_f)      (stall_torque: T_s, free_speed: w_f),
 * the second the torque-speed line of a DC motor at constant voltage
 * (e.g. Hughes & Drury, Electric Motors and Drives, 4th ed., Newnes 2013,
 * ch. 3), omega = phi' the joint's relative angular speed. With phi the
 * joint's angle (revolute_angle.h) the generalized force is the virtual
 * work tau dphi (Shabana, Dynamics of Multibody Systems, 3rd ed., 2005,
 * ch. 3):
 *   Q = tau phi_x,
 *   dQ/dx = tau phi_xx - (T_s / w_f) phi_x (phi_xx v)^T,
 *   dQ/dv = -(T_s / w_f) phi_x phi_x^T        (the DC line only).
 * Only phi_x and phi' enter, smooth over any number of turns: the motor
 * has no range limit. In statics omega = 0: the DC motor gives its stall
 * torque, the prescribed torque T g(load factor). The motor stores no
 * energy; its power is tau omega.
 *
 * Choices
 *   - The DC line needs T_s / w_f >= 0 (the torque falls as the speed
 *     rises toward the free speed): the same sign for both (a negative
 *     pair drives the negative sense), w_f != 0. A time function of the
 *     DC line (a voltage ramp) is not offered: ramp: goes with torque:.
 *   - The reported elongation is the joint angle phi in (-pi, pi] (it
 *     wraps at each half turn; the motor does not use it), the rate omega.
 *
 * Case file: {type: torque_motor, name, joint: NAME (a revolute between
 * two rigid bodies or a rigid body and ground), and either torque: T (N m)
 * with ramp: TIME FUNCTION (default constant), or stall_torque: T_s (N m)
 * and free_speed: w_f (rad/s)}. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "engine/core/force_element.h"
#include "engine/core/forces/revolute_angle.h"
#include "engine/core/scene.h"

typedef struct tm_data {
  ancf_revolute_angle angle;
  int dc;              /* 1: the DC-motor line, 0: a prescribed torque */
  double torque;       /* T                                            */
  double stall, slope; /* T_s and T_s / w_f                           */
  int has_ramp;
  ancf_ramp ramp;
} tm_data;

enum { TM_JOINT, TM_TORQUE, TM_RAMP, TM_STALL, TM_FREE };
static const ancf_param tm_params[] = {
    {"joint", ANCF_PARAM_JOINT, 1},          {"torque", ANCF_PARAM_NUMBER, 0},
    {"ramp", ANCF_PARAM_RAMP, 0},            {"stall_torque", ANCF_PARAM_NUMBER, 0},
    {"free_speed", ANCF_PARAM_NUMBER, 0},    {NULL, 0, 0}};

static void tm_free(void *data) {
  tm_data *D = data;
  if (!D)
    return;
  ancf_revolute_angle_free(&D->angle);
  ancf_ramp_free(&D->ramp);
  free(D);
}

/* Exactly one law: torque: (with ramp:) or stall_torque: and free_speed:. */
static int tm_law_keys(const ancf_param_value *v, tm_data *D, int *bad,
                       ancf_error *err) {
  int has_t = v[TM_TORQUE].present;
  int has_s = v[TM_STALL].present, has_w = v[TM_FREE].present;
  if (has_t == (has_s || has_w)) {
    *bad = has_t ? TM_STALL : -1;
    if (has_t && !has_s)
      *bad = TM_FREE;
    return ancf_fail(err, ANCF_ERR_INPUT,
                     "give torque: (a prescribed torque, with ramp:) or "
                     "stall_torque: and free_speed: (a DC motor), one of "
                     "the two");
  }
  if (!has_t && has_s != has_w) {
    *bad = -1;
    return ancf_fail(err, ANCF_ERR_INPUT,
                     "a DC motor needs both stall_torque: and free_speed:");
  }
  if (!has_t && v[TM_RAMP].present) {
    *bad = TM_RAMP;
    return ancf_fail(err, ANCF_ERR_INPUT,
                     "ramp: is the time function of torque:; a DC motor's "
                     "line has none");
  }
  D->dc = !has_t;
  return ANCF_OK;
}

static int tm_numbers(const ancf_param_value *v, tm_data *D, int *bad,
                      ancf_error *err) {
  ANCF_CALL(tm_law_keys(v, D, bad, err));
  const int keys[3] = {TM_TORQUE, TM_STALL, TM_FREE};
  for (int i = 0; i < 3; i++)
    if (v[keys[i]].present && !isfinite(v[keys[i]].numbers[0])) {
      *bad = keys[i];
      return ancf_fail(err, ANCF_ERR_INPUT, "must be a finite number");
    }
  if (!D->dc) {
    D->torque = v[TM_TORQUE].numbers[0];
    return ANCF_OK;
  }
  D->stall = v[TM_STALL].numbers[0];
  double w_f = v[TM_FREE].numbers[0];
  if (w_f == 0.0 || D->stall / w_f < 0.0) {
    *bad = TM_FREE;
    return ancf_fail(err, ANCF_ERR_INPUT,
                     "the free speed must be != 0 and of the stall torque's "
                     "sign (the torque falls to 0 as the speed rises to "
                     "it), got %g with stall_torque %g",
                     w_f, D->stall);
  }
  D->slope = D->stall / w_f;
  return ANCF_OK;
}

static int tm_build(ancf_force_element *fe, const ancf_scene *s,
                    const ancf_param_value *v, int *bad, ancf_error *err) {
  tm_data *D = calloc(1, sizeof *D);
  if (!D)
    return ancf_fail(err, ANCF_ERR_MEMORY, "out of memory");
  fe->data = D;
  ANCF_CALL(tm_numbers(v, D, bad, err));
  *bad = TM_JOINT;
  ANCF_CALL(ancf_revolute_angle_build(&D->angle, fe, s, v[TM_JOINT].joint,
                                      err));
  if (v[TM_RAMP].present) {
    *bad = TM_RAMP;
    D->has_ramp = 1;
    ANCF_CALL(ancf_ramp_copy(&D->ramp, &v[TM_RAMP].ramp));
  }
  *bad = -1;
  return ANCF_OK;
}

static int tm_law(const tm_data *D, const ancf_force_eval *ev,
                  ancf_angle_state *S, double *tau) {
  if (ancf_revolute_angle_eval(&D->angle, ev->x, ev->statics ? NULL : ev->v,
                               S) != 0)
    return -1;
  if (D->dc)
    *tau = D->stall - D->slope * S->rate;
  else
    *tau = D->torque * (D->has_ramp ? ancf_ramp_value(&D->ramp, ev->t) : 1.0);
  return isfinite(*tau) ? 0 : -1;
}

static int tm_eval(const ancf_force_element *fe, const ancf_force_eval *ev) {
  const tm_data *D = fe->data;
  ancf_angle_state S;
  double tau;
  if (tm_law(D, ev, &S, &tau) != 0)
    return -1;
  int n = fe->ncoord;
  double slope = D->dc && !ev->statics ? D->slope : 0.0;
  for (int i = 0; i < n; i++)
    ev->Q[i] = tau * S.phi_x[i];
  if (ev->K) {
    ancf_revolute_angle_add_hessian(&D->angle, &S, tau, ev->K);
    if (slope != 0.0)
      for (int j = 0; j < n; j++)
        for (int i = 0; i < n; i++)
          ev->K[i + n * j] -= slope * S.phi_x[i] * S.phi_xx_v[j];
  }
  if (ev->C && slope != 0.0)
    for (int j = 0; j < n; j++)
      for (int i = 0; i < n; i++)
        ev->C[i + n * j] -= slope * S.phi_x[i] * S.phi_x[j];
  return 0;
}

static int tm_report(const ancf_force_element *fe, const ancf_force_eval *ev,
                     ancf_force_report *out) {
  const tm_data *D = fe->data;
  ancf_angle_state S;
  double tau;
  if (tm_law(D, ev, &S, &tau) != 0)
    return -1;
  out->force = tau;
  out->elongation = S.phi;
  out->rate = S.rate;
  out->power = tau * S.rate;
  out->energy = 0.0;
  return 0;
}

/* A prescribed torque is the gradient of tau(t) phi (symmetric, no
 * velocities); the DC line depends on omega. */
static int tm_dc(const ancf_force_element *fe) {
  const tm_data *D = fe->data;
  return D->dc && D->slope != 0.0;
}

const ancf_force_type ancf_torque_motor_force = {
    .name = "torque_motor",
    .params = tm_params,
    .build = tm_build,
    .free_data = tm_free,
    .eval = tm_eval,
    .report = tm_report,
    .unsymmetric = tm_dc,
    .velocity_dependent = tm_dc,
};
