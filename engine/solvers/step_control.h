/* step_control.h - the driver's step-size control (step_control.c), apart
 * from the time loop (stepper.c) as PETSc's TSAdapt is apart from TSSolve.
 *
 * Fixed mode: h stays the case's h0; a failed step is retried at the
 * largest h0 / 2^k not above half of it, and after 5 good steps h doubles
 * back (on the grid of the doubled step), never above h0.
 * Adaptive mode: the PI controller of Gustafsson (ACM TOMS 17 (1991)
 * 533-554) in the form of Hairer & Wanner, Solving ODEs II, Sect. IV.2,
 * Eq. (2.43c): h_new = h 0.9 err_n^(-0.7/k) err_(n-1)^(0.4/k), k = p + 1
 * for a method of order p, the factor kept within [0.2, 5], no growth
 * right after a rejection, err the local error estimate in the weighted
 * RMS norm (<= 1 accepted).
 */
#ifndef ANCF_STEP_CONTROL_H
#define ANCF_STEP_CONTROL_H

#include "engine/solvers/stepper.h"

/* The driver's position in time and its step control: what a checkpoint
 * holds of the driver besides the method's block. */
typedef struct ancf_step_position {
  double t, h;          /* time reached; the step the control proposes    */
  double next_out;      /* the next output time                            */
  double err_prev;      /* adaptive: the error of the last accepted step   */
  long step, out_index; /* accepted steps; index of the next output row   */
  long good_steps;      /* fixed mode: good steps since the last change    */
  int halvings;         /* failures in a row                               */
  int rejected;         /* adaptive: the last attempt was rejected          */
} ancf_step_position;

/* Fixed mode after a failed step of length he: the next h. */
double ancf_step_fixed_after_failure(const ancf_step_control *c, double he);
/* Fixed mode after an accepted step: h grows back towards h0. */
void ancf_step_fixed_after_success(const ancf_step_control *c,
                                   ancf_step_position *p);
/* Adaptive mode: the next h after a step of length he with error
 * estimate err (accepted: err <= 1), for a method of order `order`. */
double ancf_step_adaptive_next(const ancf_step_control *c, int order,
                               double he, double err, int accepted,
                               ancf_step_position *p);
/* The step to take from p->t: p->h, shortened or stretched to land on
 * the next output time (no sliver step before it); *t1 where it ends
 * (exactly the output time when it lands there). */
double ancf_step_length(const ancf_step_control *c,
                        const ancf_step_position *p, double *t1);

#endif
