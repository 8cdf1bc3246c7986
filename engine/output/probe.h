/* probe.h - what a probe measures (docs/case-format.md, "probes"):
 *   position  (default) the point's position and displacement:
 *             NAME.x, .y, .z, .ux, .uy, .uz
 *   tangent   the unit tangent d r / d xi at the point (a beam's axis; a
 *             shell's first parametric direction): NAME.tx, .ty, .tz
 *   normal    a shell's unit normal r_xi x r_eta / |...|: NAME.nx, .ny, .nz
 *   reaction  the force a joint applies to a body, sum over the body's
 *             nodes of -Phi_q^T lambda on their positions (the constraint
 *             force of M q'' + Phi_q^T lambda + F = Q): NAME.fx, .fy, .fz
 *   force_element  a force element's (engine/core/force_element.h) force
 *             or torque, elongation or angle, its rate, the power it
 *             delivers to the bodies and its stored energy: NAME.force,
 *             .elongation, .rate, .power, .energy
 *   contact   a contact pair's total force on its bodies (normal and
 *             friction, world frame), its largest penetration, its penalty
 *             (and bristle) energy and the work its friction has
 *             dissipated since the start: NAME.fx, .fy, .fz, .penetration,
 *             .energy, .dissipated
 * The directions are exact: d r / d xi comes from the element's shape
 * functions at four points of a one-sided stencil that is exact for the
 * cubic interpolation of the ANCF beam and shell (probe setup,
 * case_solver.c), so it is a fixed linear combination of coordinates.
 */
#ifndef ANCF_PROBE_H
#define ANCF_PROBE_H

#include "engine/case/case.h"

/* The column suffixes of kind (ncols of them). */
const char *const *ancf_probe_columns(int kind, int *ncols);
/* The values of probe p at q (and the velocities v[ncoord], NULL: zero,
 * for force elements; the multipliers lambda[nmultipliers], NULL: none,
 * for reactions; t for a joint that moves) into out[ncols] (at most 6);
 * scratch: ancf_probe_scratch_size(cs) doubles. Returns the count. */
int ancf_probe_values(const ancf_case *cs, int p, const double *q,
                      const double *v, const double *lambda, double t,
                      double *scratch, double *out);
/* A force element's report at (q, v, t) (v NULL: zero, statics: 1 in a
 * static run); scratch of ancf_probe_scratch_size(cs) doubles. Non-zero if
 * it cannot be evaluated there. */
int ancf_probe_force_element(const ancf_case *cs, int f, const double *q,
                             const double *v, double t, int statics,
                             double *scratch, ancf_force_report *out);
/* Doubles of scratch ancf_probe_values needs (>= 1). */
size_t ancf_probe_scratch_size(const ancf_case *cs);

#endif
