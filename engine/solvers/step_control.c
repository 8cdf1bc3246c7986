/* step_control.c - the driver's step-size control and its options (see
 * step_control.h and stepper.h). */
#include "engine/solvers/step_control.h"

#include <math.h>
#include <string.h>

/* The option `key` of o, or NULL when it is not given. */
static const ancf_option *option_given(const ancf_options *o,
                                       const char *key) {
  for (int i = 0; i < o->n; i++)
    if (strcmp(o->items[i].key, key) == 0)
      return &o->items[i];
  return NULL;
}

int ancf_stepper_refuse_unread(const ancf_options *o, const char *const *keys,
                               const char *why, ancf_error *err) {
  for (int k = 0; keys[k]; k++) {
    const ancf_option *v = option_given(o, keys[k]);
    if (v)
      return ancf_fail(err, ANCF_ERR_INPUT,
                       "%s: solver key '%s' is not read %s: remove it, or "
                       "change the mode (docs/case-format.md)",
                       v->key_where, keys[k], why);
  }
  return ANCF_OK;
}

int ancf_stepper_configure(ancf_options *o, const ancf_step_method *method,
                           ancf_stepper_config *c, ancf_error *err) {
  ancf_step_control *k = &c->control;
  c->method = method;
  ANCF_CALL(ancf_dynamic_times_read(o, &c->times, err));
  ANCF_CALL(ancf_options_get_double(o, "rtol", 1e-6, 1e-14, 1e-1, &k->rtol,
                                    err));
  ANCF_CALL(ancf_options_get_double(o, "atol_position", -1.0, -1.0, 1e6,
                                    &k->atol_position, err));
  ANCF_CALL(ancf_options_get_double(o, "atol_gradient", -1.0, -1.0, 1e6,
                                    &k->atol_gradient, err));
  ANCF_CALL(ancf_options_get_double(o, "atol_velocity", -1.0, -1.0, 1e9,
                                    &k->atol_velocity, err));
  if (!method->step)
    return ANCF_OK;
  ANCF_CALL(ancf_options_get_bool(o, "adaptive", 0, &k->adaptive, err));
  const double dt = c->times.output_interval;
  ANCF_CALL(ancf_options_get_double(o, "h", dt / 10.0, 1e-12, dt, &k->h, err));
  ANCF_CALL(ancf_options_get_int(o, "max_halvings", 10, 0, 40,
                                 &k->max_halvings, err));
  ANCF_CALL(ancf_options_get_double(o, "h_max", dt, 1e-12, dt, &k->h_max,
                                    err));
  ANCF_CALL(ancf_options_get_double(o, "h_min", 1e-12 * dt, 1e-300, k->h_max,
                                    &k->h_min, err));
  if (k->adaptive)
    return ANCF_OK;
  /* fixed mode: the step limits would be ignored (rtol and atol_* still
   * weigh the local error estimate summary.json reports,
   * step_size.local_error_max) */
  static const char *const adaptive_only[] = {"h_min", "h_max", NULL};
  ANCF_CALL(ancf_stepper_refuse_unread(
      o, adaptive_only, "with a fixed step (adaptive: false)", err));
  /* fixed mode: whole steps between output times, and a bounded count */
  double n = dt / k->h;
  if (c->times.t_end / k->h > 1e10)
    return ancf_fail(err, ANCF_ERR_INPUT,
                     "%s: solver.t_end / h = %.3g steps, more than the limit "
                     "of 1e10 (days of computing even for a tiny model): use "
                     "a larger h or a shorter t_end",
                     o->where, c->times.t_end / k->h);
  if (fabs(n - floor(n + 0.5)) > 1e-9 * n)
    return ancf_fail(err, ANCF_ERR_INPUT,
                     "%s: solver.output_interval = %g is not a whole number of "
                     "steps h = %g",
                     o->where, dt, k->h);
  return ANCF_OK;
}

double ancf_step_fixed_after_failure(const ancf_step_control *c, double he) {
  /* the largest h0 / 2^k not above he / 2: he can be a step shortened or
   * stretched to land on an output time, and a halved h off the h0 / 2^k
   * ladder never passes the grid test of the grow-back (without it the
   * step stayed at h0/8 for the rest of a long run after early failures) */
  double half = he / 2.0, h = c->h;
  while (h > half * (1.0 + 1e-12))
    h *= 0.5;
  return h;
}

void ancf_step_fixed_after_success(const ancf_step_control *c,
                                   ancf_step_position *p) {
  /* grow back towards the nominal step on its grid */
  if (p->h < c->h && ++p->good_steps >= 5) {
    double k = p->t / (2.0 * p->h);
    if (fabs(k - floor(k + 0.5)) < 1e-6) {
      p->h = fmin(2.0 * p->h, c->h);
      p->good_steps = 0;
    }
  }
}

double ancf_step_adaptive_next(const ancf_step_control *c, int order,
                               double he, double err, int accepted,
                               ancf_step_position *p) {
  const double k = order + 1.0;
  /* an error of exactly 0 (a motion the method integrates exactly) grows
   * h at the largest factor */
  double e = fmax(err, 1e-10);
  double fac;
  if (!accepted) {
    fac = fmax(0.2, 0.9 * pow(e, -1.0 / k));
    p->rejected = 1;
  } else {
    fac = 0.9 * pow(e, -0.7 / k);
    if (p->err_prev > 0.0)
      fac *= pow(p->err_prev, 0.4 / k);
    fac = fmin(5.0, fmax(0.2, fac));
    if (p->rejected)
      fac = fmin(fac, 1.0);
    /* a small growth is not worth a new iteration matrix: keep h (the
     * methods keep their factorization for nearby h) */
    if (fac >= 1.0 && fac < 1.2)
      fac = 1.0;
    p->rejected = 0;
    p->err_prev = e;
  }
  double h = he * fac;
  /* a step shortened to land on an output time (he < p->h) says nothing
   * against the proposed h: keep it (else h shrinks towards the output
   * time without end: every shortened step proposes a shorter one) */
  if (accepted && he < p->h)
    h = fmax(h, p->h);
  return fmin(c->h_max, fmax(c->h_min, h));
}

double ancf_step_length(const ancf_step_control *c,
                        const ancf_step_position *p, double *t1) {
  double h = p->h, left = p->next_out - p->t;
  /* land exactly on the next output time; a step that would stop short of
   * it by less than 1e-3 h is stretched instead, so that no sliver step
   * follows (after halvings t can sit off the grid of h by the tolerance
   * of the grow-back test; slivers as short as 1.6e-12 s were seen at
   * h = 1e-2) */
  if (p->t + h >= p->next_out - 1e-3 * h) {
    *t1 = p->next_out;
    return left;
  }
  /* adaptive: two equal steps rather than one and a sliver */
  if (c->adaptive && left < 1.25 * h)
    h = 0.5 * left;
  *t1 = p->t + h;
  return h;
}
