/* dense.h - tiny 3-vector helpers shared by element kernels (all inline,
 * no state). Vectors are double[3]. */
#ifndef ANCF_DENSE_H
#define ANCF_DENSE_H

#include <string.h>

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
 * x86-64-v3 (AVX2 + FMA) and for the baseline, and glibc's ifunc picks one
 * at load time by CPU (GCC function multiversioning). The element sources
 * are compiled with -ffp-contract=fast (CMakeLists.txt), so the v3 clone
 * fuses a*b + c into one FMA (one rounding instead of two) and the two
 * clones differ in the last bits (~1e-16 relative per operation); on one
 * machine the results are reproducible. -DANCF_NO_KERNEL_CLONES builds the
 * baseline only. */
#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__) && \
    defined(__linux__) && !defined(ANCF_NO_KERNEL_CLONES)
#define ANCF_KERNEL_CLONES \
  __attribute__((target_clones("arch=x86-64-v3", "default")))
#else
#define ANCF_KERNEL_CLONES
#endif

/* Helpers called from cloned kernels must be inlined into them to get the
 * clone's instruction set. */
#if defined(__GNUC__)
#define ANCF_INLINE static inline __attribute__((always_inline))
#else
#define ANCF_INLINE static inline
#endif

/* Four doubles as one vector (GCC/Clang vector extension: 4-wide AVX2 in
 * the v3 clone, two SSE2 pairs in the baseline). Loaded and stored with
 * memcpy, so no alignment or aliasing is assumed. */
typedef double ancf_v4 __attribute__((vector_size(32)));

/* (vectors are passed by pointer: by value they would change the ABI
 * between the clones) */
ANCF_INLINE void ancf_v4_add_store(double *p, const ancf_v4 *v) {
  ancf_v4 old;
  memcpy(&old, p, sizeof old);
  old += *v;
  memcpy(p, &old, sizeof old);
}

/* C += sum_r U_r W_r^T: C is m x n column-major (leading dimension m),
 * U_r = U + r*m (m values, m a multiple of 12), W_r = W + r*n (n a multiple
 * of 4), r < R. Formed in tiles of 12 rows x 4 columns with 12 vector
 * accumulators: per pair, 3 vector loads of U, 4 broadcasts of W and 12
 * multiply-adds (FMA in the v3 clone). With upper != 0 (square C) only the
 * tiles that reach the diagonal or above it are formed: the entries below
 * the diagonal that those tiles cover are added to as well, and are for the
 * caller to overwrite (mirror of a symmetric C). */
ANCF_INLINE void ancf_low_rank_update(int m, int n, int R, const double *U,
                                      const double *W, double *C, int upper) {
  for (int j0 = 0; j0 < n; j0 += 4) {
    const int iend = upper ? j0 + 4 : m;
    for (int i0 = 0; i0 < iend; i0 += 12) {
      ancf_v4 a0 = {0, 0, 0, 0}, a1 = a0, a2 = a0, b0 = a0, b1 = a0, b2 = a0;
      ancf_v4 c0 = a0, c1 = a0, c2 = a0, d0 = a0, d1 = a0, d2 = a0;
      const double *u = U + i0, *w = W + j0;
      for (int r = 0; r < R; ++r, u += m, w += n) {
        ancf_v4 u0, u1, u2;
        memcpy(&u0, u, sizeof u0);
        memcpy(&u1, u + 4, sizeof u1);
        memcpy(&u2, u + 8, sizeof u2);
        const double w0 = w[0], w1 = w[1], w2 = w[2], w3 = w[3];
        a0 += u0 * w0; a1 += u1 * w0; a2 += u2 * w0;
        b0 += u0 * w1; b1 += u1 * w1; b2 += u2 * w1;
        c0 += u0 * w2; c1 += u1 * w2; c2 += u2 * w2;
        d0 += u0 * w3; d1 += u1 * w3; d2 += u2 * w3;
      }
      double *k = C + i0 + (size_t)m * j0;
      ancf_v4_add_store(k, &a0); ancf_v4_add_store(k + 4, &a1);
      ancf_v4_add_store(k + 8, &a2);
      k += m;
      ancf_v4_add_store(k, &b0); ancf_v4_add_store(k + 4, &b1);
      ancf_v4_add_store(k + 8, &b2);
      k += m;
      ancf_v4_add_store(k, &c0); ancf_v4_add_store(k + 4, &c1);
      ancf_v4_add_store(k + 8, &c2);
      k += m;
      ancf_v4_add_store(k, &d0); ancf_v4_add_store(k + 4, &d1);
      ancf_v4_add_store(k + 8, &d2);
    }
  }
}

/* Returns 1 if all n values are finite: sum of v_i * 0, which is 0 for
 * finite v_i and NaN for an infinite or NaN one (no overflow, no branch). */
ANCF_INLINE int ancf_all_finite(const double *v, int n) {
  ancf_v4 acc = {0, 0, 0, 0};
  int i = 0;
  for (; i + 4 <= n; i += 4) {
    ancf_v4 x;
    memcpy(&x, v + i, sizeof x);
    acc += x * 0.0;
  }
  double s = acc[0] + acc[1] + acc[2] + acc[3];
  for (; i < n; ++i) s += v[i] * 0.0;
  return s == 0.0;
}

#endif
