/* pool.h - a fixed set of worker threads for loops over independent items
 * (pool.c): the element loops of the assembly (engine/core/assembly.c,
 * solver.threads).
 *
 * ancf_pool_run splits [0, n) into one contiguous block per thread (the
 * caller's thread takes the first) and returns when every block is done;
 * which thread computes an item never changes what it computes, so a loop
 * that writes each item's result to its own place (and sums them in item
 * order afterwards) gives the same bits for any thread count. The workers
 * sleep on a condition variable between runs (no spinning: the BLAS and
 * other jobs on the machine keep the cores). Owned by its creator; no
 * global state.
 */
#ifndef ANCF_POOL_H
#define ANCF_POOL_H

#include "engine/base/status.h"

typedef struct ancf_pool ancf_pool;

/* fn(ctx, worker, begin, end): the items [begin, end) on thread `worker`
 * (0 = the caller's, < nthreads). */
typedef void (*ancf_pool_fn)(void *ctx, int worker, int begin, int end);

/* A pool of nthreads >= 1 threads (nthreads - 1 workers). */
int ancf_pool_create(int nthreads, ancf_pool **out, ancf_error *err);
void ancf_pool_free(ancf_pool *p);
int ancf_pool_threads(const ancf_pool *p);
/* fn over [0, n) on all threads of p; returns when all are done. */
void ancf_pool_run(ancf_pool *p, int n, ancf_pool_fn fn, void *ctx);

#endif
