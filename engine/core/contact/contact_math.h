/* contact_math.h - 3-vector and 3 x 3 helpers of the contact laws
 * (private to engine/core/contact). */
#ifndef ANCF_CONTACT_MATH_H
#define ANCF_CONTACT_MATH_H

static inline double ancf_c_dot3(const double *a, const double *b) {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

/* y = N x (N symmetric 3 x 3). */
static inline void ancf_c_sym_times(const double *N, const double *x,
                                    double *y) {
  for (int i = 0; i < 3; i++)
    y[i] = N[i] * x[0] + N[i + 3] * x[1] + N[i + 6] * x[2];
}

/* M += s a b^T (column-major 3 x 3). */
static inline void ancf_c_add_outer(double *M, double s, const double *a,
                                    const double *b) {
  for (int j = 0; j < 3; j++)
    for (int i = 0; i < 3; i++)
      M[i + 3 * j] += s * a[i] * b[j];
}

#endif
