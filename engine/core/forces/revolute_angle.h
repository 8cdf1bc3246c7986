/* revolute_angle.h - the relative rotation phi of a revolute joint's side
 * `at` against its side `to` about the joint's axis, as a function of a
 * force element's coordinates x, with its first and second derivatives:
 * what the force elements acting about a revolute share
 * (rotational_spring_damper.c, torque_motor.c).
 *
 * As the motor joint measures it (constraints/motor.c): with t1, t2
 * normal to the axis n at the reference (ancf_perpendiculars, so (t1, t2,
 * n) is right-handed), a1 = R_to t1 and a2 = R_to t2 fixed in `to` (the
 * world's t1, t2 for ground), b = R_at t1 fixed in `at`,
 *   s = b . a2 = sin(phi),  c = b . a1 = cos(phi),  phi = atan2(s, c),
 * phi = 0 at the reference state. s and c are bilinear in the natural
 * coordinates (force_quadratic.h), and with rho = s^2 + c^2
 *   phi_x  = (c s_x - s c_x) / rho,
 *   phi_xx = (c H_s - s H_c) / rho - (2 s c / rho^2) s_x s_x^T
 *            + ((s^2 - c^2) / rho^2) (s_x c_x^T + c_x s_x^T)
 *            + (2 s c / rho^2) c_x c_x^T,
 * smooth in x wherever rho > 0: so are the torque's generalized force
 * tau phi_x and the rate phi' = phi_x . v over any number of turns. phi
 * itself is atan2's, in (-pi, pi]: a function of x alone cannot count
 * turns (the states at phi and phi + 2 pi are the same x), so a law in
 * phi (a spring) holds within half a turn of the reference state. */
#ifndef ANCF_REVOLUTE_ANGLE_H
#define ANCF_REVOLUTE_ANGLE_H

#include "engine/core/force_element.h"
#include "engine/core/forces/force_quadratic.h"

struct ancf_scene;

typedef struct ancf_revolute_angle {
  ancf_force_quadratic s, c;  /* sin and cos of phi, in x                 */
} ancf_revolute_angle;

/* The angle at x (and its rate when v is not NULL). */
typedef struct ancf_angle_state {
  double s, c, rho;
  double s_x[ANCF_FORCE_MAX_COORDS], c_x[ANCF_FORCE_MAX_COORDS];
  double phi;                           /* atan2(s, c), (-pi, pi]         */
  double phi_x[ANCF_FORCE_MAX_COORDS];  /* dphi/dx                        */
  double rate;                          /* phi' = phi_x . v (0 if no v)   */
  double phi_xx_v[ANCF_FORCE_MAX_COORDS]; /* phi_xx v (0 if no v)         */
} ancf_angle_state;

/* Adds the two sides of scene joint `joint` to fe (at first) and builds
 * the angle; ANCF_ERR_INPUT with the reason if the joint is not a
 * revolute between two rigid bodies or a rigid body and ground. */
int ancf_revolute_angle_build(ancf_revolute_angle *A, ancf_force_element *fe,
                              const struct ancf_scene *scene, int joint,
                              ancf_error *err);
void ancf_revolute_angle_free(ancf_revolute_angle *A);
/* The state at (x, v); v may be NULL. Returns -1 where rho is not > 0 (the
 * sides' axes far from parallel: no state of the joint) or not finite. */
int ancf_revolute_angle_eval(const ancf_revolute_angle *A, const double *x,
                             const double *v, ancf_angle_state *S);
/* K[n * n] += scale phi_xx at the state S. */
void ancf_revolute_angle_add_hessian(const ancf_revolute_angle *A,
                                     const ancf_angle_state *S, double scale,
                                     double *K);

#endif
