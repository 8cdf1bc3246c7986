/* force_quadratic.h - scalar functions of a force element's coordinates x
 * (engine/core/force_element.h) that are quadratic in x: a dot product
 * a(x) . b(x) of two vectors linear in x (constraints/constraint.h's
 * ancf_lvec with its blocks as offsets into x: points of rigid bodies and
 * directions fixed in them, or constants for ground), or a sum of such
 * products. Stored as
 *   g(x) = g0 + l . x + x^T H x / 2,   dg/dx = l + H x,   d2g/dx2 = H,
 * exact, with the constant H formed once at build time (dense n x n: an
 * element between two rigid bodies has n = 24), so that eval allocates
 * nothing and forms no pattern. The relative rotation and displacement
 * measures of the rotational force elements and the bushing are built
 * from these (natural coordinates keep them bilinear: Garcia de Jalon &
 * Bayo, Kinematic and Dynamic Simulation of Multibody Systems, Springer
 * 1994, ch. 3). */
#ifndef ANCF_FORCE_QUADRATIC_H
#define ANCF_FORCE_QUADRATIC_H

#include "constraints/constraint.h"
#include "engine/base/status.h"

typedef struct ancf_force_quadratic {
  int n;       /* the length of x                                   */
  double g0;   /* g(0)                                              */
  double *l;   /* [n] dg/dx at x = 0                                */
  double *H;   /* [n * n] d2g/dx2, column-major, symmetric          */
} ancf_force_quadratic;

/* g = 0 over n coordinates (ANCF_ERR_MEMORY if out of memory). */
int ancf_force_quadratic_init(ancf_force_quadratic *g, int n,
                              ancf_error *err);
void ancf_force_quadratic_free(ancf_force_quadratic *g);
/* g += scale (a . b) - the blocks of a and b must lie inside x. */
void ancf_force_quadratic_add_dot(ancf_force_quadratic *g, double scale,
                                  const ancf_lvec *a, const ancf_lvec *b);
/* g(x), and grad[n] = dg/dx at x when grad is not NULL. */
double ancf_force_quadratic_eval(const ancf_force_quadratic *g,
                                 const double *x, double *grad);
/* out[n] = H y (the change of the gradient along y). */
void ancf_force_quadratic_hessian_times(const ancf_force_quadratic *g,
                                        const double *y, double *out);
/* K[n * n] += scale H. */
void ancf_force_quadratic_add_hessian(const ancf_force_quadratic *g,
                                      double scale, double *K);

#endif
