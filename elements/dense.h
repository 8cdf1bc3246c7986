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

/* Element kernels marked ANCF_KERNEL_CLONES are compiled twice, for
 * x86-64 with AVX2 and for the baseline, and glibc's ifunc
 * picks one at load time by CPU (GCC function multiversioning). The build
 * is ISO C (-std=c11: no FMA contraction, no reassociation), so both clones
 * give bit-identical results; the AVX2 one uses 4-wide vectors (callgrind,
 * 16x16 plate: shell Jacobian 243k -> 152k instructions per call,
 * docs/performance.md). -DANCF_NO_KERNEL_CLONES builds the baseline only. */
#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__) && \
    defined(__linux__) && !defined(ANCF_NO_KERNEL_CLONES)
#define ANCF_KERNEL_CLONES \
  __attribute__((target_clones("avx2", "default")))
#else
#define ANCF_KERNEL_CLONES
#endif

#endif
