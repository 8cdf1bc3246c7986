/* dense.h - tiny 3-vector helpers shared by element kernels (all inline,
 * no state). Vectors are double[3]. */
#ifndef ANCF_DENSE_H
#define ANCF_DENSE_H

/* Returns x . y. */
static inline double ancf_dot3(const double x[3], const double y[3]) {
  return x[0] * y[0] + x[1] * y[1] + x[2] * y[2];
}

/* z = x cross y (z must not alias x or y). */
static inline void ancf_cross3(const double x[3], const double y[3],
                               double z[3]) {
  z[0] = x[1] * y[2] - x[2] * y[1];
  z[1] = x[2] * y[0] - x[0] * y[2];
  z[2] = x[0] * y[1] - x[1] * y[0];
}

/* y += s x. */
static inline void ancf_axpy3(double s, const double x[3], double y[3]) {
  y[0] += s * x[0];
  y[1] += s * x[1];
  y[2] += s * x[2];
}

#endif
