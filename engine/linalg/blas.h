/* blas.h - the BLAS under CHOLMOD's and UMFPACK's dense kernels (blas.c):
 * which one the process runs on, and its threads.
 *
 * ancf links the BLAS only through SuiteSparse, so which library serves
 * it is Debian's alternatives choice (libblas.so.3): the reference BLAS,
 * or OpenBLAS once libopenblas0-pthread is installed (tools/install-deps.sh;
 * docs/performance.md measures both). OpenBLAS starts one thread per core;
 * on a machine where another job holds a core its threads wait for each
 * other and the factorizations became 5-6 times slower than on one thread,
 * so the engine sets the count itself (solver.blas_threads) for the run.
 * OpenBLAS's count is process-wide: a run sets it at its start.
 */
#ifndef ANCF_BLAS_H
#define ANCF_BLAS_H

#include <stddef.h>

typedef struct ancf_blas_info {
  char name[160];   /* "OpenBLAS 0.3.21 ..." or "reference BLAS (path)"   */
  int threads;      /* its thread count (1 for a single-threaded BLAS)     */
  int settable;     /* 1 if ancf_blas_set_threads can change it            */
} ancf_blas_info;

/* Which BLAS serves libblas.so.3 in this process, and its threads. */
void ancf_blas_query(ancf_blas_info *info);
/* Sets the BLAS's threads to n >= 1 where it has such a setting
 * (OpenBLAS); returns 1 if it was set, 0 if this BLAS has none. */
int ancf_blas_set_threads(int n);

/* Debian's CHOLMOD runs parts of its supernodal factorization in OpenMP
 * regions of 4 threads (CHOLMOD_OMP_NUM_THREADS, fixed when it was built).
 * On the 2-core machine of docs/performance.md that oversubscription
 * doubled the numeric factorization of the 32x32 plate (2.5 s against
 * 1.1-1.5 s single-threaded over the run). Every CHOLMOD call
 * (lu_cholmod.c, inertia_ldlt.c) is therefore bracketed by these two:
 * max-active-levels 0 (no parallel region is active: each runs on the
 * calling thread), and the caller's setting restored after (begin returns
 * it, -1 without OpenMP: weak references, so a CHOLMOD built without
 * OpenMP brings no libgomp). */
int ancf_openmp_serial_begin(void);
void ancf_openmp_serial_end(int old);

#endif
