/* pool.c - see pool.h. One mutex and two condition variables: a run bumps
 * the generation and wakes the workers; each worker takes its block of the
 * run, and the last one to finish wakes the caller. */
#include "engine/base/pool.h"

#include <pthread.h>
#include <stdlib.h>

typedef struct pool_worker {
  ancf_pool *pool;
  int index;
} pool_worker;

struct ancf_pool {
  int nthreads;
  pthread_t *threads;      /* [nthreads - 1]                              */
  pool_worker *workers;    /* [nthreads - 1]                              */
  int started;             /* workers created                              */
  pthread_mutex_t mu;
  pthread_cond_t go, done;
  long generation;         /* bumped by every run                          */
  int pending;             /* workers still busy with this generation      */
  int quit;
  /* the current run */
  int n;
  ancf_pool_fn fn;
  void *ctx;
};

int ancf_pool_threads(const ancf_pool *p) { return p ? p->nthreads : 1; }

/* Thread `index` of nthreads takes [n index / nthreads, n (index + 1) /
 * nthreads). */
static void pool_block(const ancf_pool *p, int index, int *begin, int *end) {
  long n = p->n, t = p->nthreads;
  *begin = (int)(n * index / t);
  *end = (int)(n * (index + 1) / t);
}

static void *pool_main(void *arg) {
  pool_worker *w = arg;
  ancf_pool *p = w->pool;
  long seen = 0;
  pthread_mutex_lock(&p->mu);
  for (;;) {
    while (p->generation == seen && !p->quit)
      pthread_cond_wait(&p->go, &p->mu);
    if (p->quit)
      break;
    seen = p->generation;
    int begin, end;
    pool_block(p, w->index, &begin, &end);
    ancf_pool_fn fn = p->fn;
    void *ctx = p->ctx;
    pthread_mutex_unlock(&p->mu);
    if (begin < end)
      fn(ctx, w->index, begin, end);
    pthread_mutex_lock(&p->mu);
    if (--p->pending == 0)
      pthread_cond_signal(&p->done);
  }
  pthread_mutex_unlock(&p->mu);
  return NULL;
}

int ancf_pool_create(int nthreads, ancf_pool **out, ancf_error *err) {
  *out = NULL;
  if (nthreads < 1)
    nthreads = 1;
  ancf_pool *p = calloc(1, sizeof *p);
  if (!p)
    return ancf_fail(err, ANCF_ERR_MEMORY, "out of memory");
  p->nthreads = nthreads;
  pthread_mutex_init(&p->mu, NULL);
  pthread_cond_init(&p->go, NULL);
  pthread_cond_init(&p->done, NULL);
  if (nthreads > 1) {
    p->threads = calloc((size_t)nthreads - 1, sizeof *p->threads);
    p->workers = calloc((size_t)nthreads - 1, sizeof *p->workers);
    if (!p->threads || !p->workers) {
      ancf_pool_free(p);
      return ancf_fail(err, ANCF_ERR_MEMORY, "out of memory");
    }
    for (int i = 0; i < nthreads - 1; i++) {
      p->workers[i].pool = p;
      p->workers[i].index = i + 1;
      if (pthread_create(&p->threads[i], NULL, pool_main, &p->workers[i]) !=
          0) {
        ancf_pool_free(p);
        return ancf_fail(err, ANCF_ERR_MEMORY,
                         "could not start thread %d of solver.threads = %d: "
                         "use fewer threads",
                         i + 2, nthreads);
      }
      p->started++;
    }
  }
  *out = p;
  return ANCF_OK;
}

void ancf_pool_free(ancf_pool *p) {
  if (!p)
    return;
  pthread_mutex_lock(&p->mu);
  p->quit = 1;
  pthread_cond_broadcast(&p->go);
  pthread_mutex_unlock(&p->mu);
  for (int i = 0; i < p->started; i++)
    pthread_join(p->threads[i], NULL);
  pthread_cond_destroy(&p->go);
  pthread_cond_destroy(&p->done);
  pthread_mutex_destroy(&p->mu);
  free(p->threads);
  free(p->workers);
  free(p);
}

void ancf_pool_run(ancf_pool *p, int n, ancf_pool_fn fn, void *ctx) {
  if (!p || p->nthreads == 1 || n < 2) {
    if (n > 0)
      fn(ctx, 0, 0, n);
    return;
  }
  pthread_mutex_lock(&p->mu);
  p->n = n;
  p->fn = fn;
  p->ctx = ctx;
  p->pending = p->nthreads - 1;
  p->generation++;
  pthread_cond_broadcast(&p->go);
  pthread_mutex_unlock(&p->mu);
  int begin, end;
  pool_block(p, 0, &begin, &end);
  if (begin < end)
    fn(ctx, 0, begin, end);
  pthread_mutex_lock(&p->mu);
  while (p->pending > 0)
    pthread_cond_wait(&p->done, &p->mu);
  pthread_mutex_unlock(&p->mu);
}
