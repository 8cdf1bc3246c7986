/* primitive.c - gap functions of the rigid primitives (contact.h): the
 * signed distance of a point from the surface less the contact offset,
 * with its gradient (the unit outward normal) and Hessian, exact:
 *   plane     g = n . (y - p) - R,            dg = n, d2g = 0
 *   sphere    g = |y - p| - r - R,            dg = d / |d|,
 *             d2g = (I - n n^T) / |d|         (d = y - p)
 *   cylinder  g = |P (y - p)| - r - R,        P = I - a a^T, rho = P (y - p),
 *             dg = rho / |rho|, d2g = (P - n n^T) / |rho|
 * A finite cylinder (half_length > 0) has no contact beyond its ends: the
 * flat end faces are not part of it (docs/contact.md, limits). */
#include <math.h>
#include <string.h>

#include "engine/core/contact/contact.h"

int ancf_primitive_gap(const ancf_primitive *P, const double y[3],
                       double offset, double *g, double n[3], double N[9]) {
  double d[3] = {y[0] - P->p[0], y[1] - P->p[1], y[2] - P->p[2]};
  memset(N, 0, 9 * sizeof *N);
  if (P->kind == ANCF_PRIMITIVE_PLANE) {
    memcpy(n, P->n, 3 * sizeof *n);
    *g = n[0] * d[0] + n[1] * d[1] + n[2] * d[2] - offset;
    return 0;
  }
  double proj[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1};
  if (P->kind == ANCF_PRIMITIVE_CYLINDER) {
    const double *a = P->n;
    double s = a[0] * d[0] + a[1] * d[1] + a[2] * d[2];
    if (P->half_length > 0.0 && fabs(s) > P->half_length)
      return 1;
    for (int k = 0; k < 3; k++)
      d[k] -= s * a[k];
    for (int j = 0; j < 3; j++)
      for (int i = 0; i < 3; i++)
        proj[i + 3 * j] -= a[i] * a[j];
  }
  double r = sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
  if (!(r > 1e-12 * (P->radius + offset)))
    return 1;
  for (int k = 0; k < 3; k++)
    n[k] = d[k] / r;
  for (int j = 0; j < 3; j++)
    for (int i = 0; i < 3; i++)
      N[i + 3 * j] = (proj[i + 3 * j] - n[i] * n[j]) / r;
  *g = r - P->radius - offset;
  return 0;
}
