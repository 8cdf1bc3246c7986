/* broad_phase.c - the pairs of boxes that overlap (beam_contact.h): a
 * uniform grid whose cell is the largest box's extent, so that a box
 * covers at most 2 x 2 x 2 cells; the (cell, item) keys are sorted and
 * every two items of a cell tested; a pair met in several cells is kept
 * once (the pair keys sorted and made unique). O(n log n) for boxes of
 * similar sizes, never the all-pairs loop. (Ericson, Real-Time Collision
 * Detection, Morgan Kaufmann 2005, sec. 7.1: uniform grids.) */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "engine/core/contact/beam_contact.h"

static int cmp_key(const void *a, const void *b) {
  const ancf_broad_key *x = a, *y = b;
  if (x->cell != y->cell)
    return (x->cell > y->cell) - (x->cell < y->cell);
  return (x->item > y->item) - (x->item < y->item);
}

static int cmp_i64(const void *a, const void *b) {
  int64_t x = *(const int64_t *)a, y = *(const int64_t *)b;
  return (x > y) - (x < y);
}

static int grow(void **p, long *cap, long need, size_t elem) {
  if (need <= *cap)
    return 0;
  long n = *cap ? *cap : 256;
  while (n < need)
    n *= 2;
  void *q = realloc(*p, (size_t)n * elem);
  if (!q)
    return -1;
  *p = q;
  *cap = n;
  return 0;
}

/* 21 bits per axis; indices are relative to the boxes' lower corner (>= 0).
 * A scene longer than 2^21 cells along an axis folds cells onto each other,
 * which only adds candidates (the box test below removes them). */
static int64_t cell_key(int64_t i, int64_t j, int64_t k) {
  const int64_t m = ((int64_t)1 << 21) - 1;
  return ((i & m) << 42) | ((j & m) << 21) | (k & m);
}

/* The sorted (cell, item) keys of the boxes; returns their count or -1. */
static long grid_keys(const double *box, int n, ancf_broad_phase_work *W) {
  double lo[3] = {INFINITY, INFINITY, INFINITY}, h = 0.0;
  for (int i = 0; i < n; i++)
    for (int k = 0; k < 3; k++) {
      lo[k] = fmin(lo[k], box[6 * i + k]);
      h = fmax(h, box[6 * i + 3 + k] - box[6 * i + k]);
    }
  if (!(h > 0.0) || !isfinite(h))
    h = 1.0;
  if (grow((void **)&W->keys, &W->keys_cap, 8L * n, sizeof *W->keys))
    return -1;
  long nk = 0;
  for (int i = 0; i < n; i++) {
    int64_t a[3], b[3];
    for (int k = 0; k < 3; k++) {
      a[k] = (int64_t)floor((box[6 * i + k] - lo[k]) / h);
      b[k] = (int64_t)floor((box[6 * i + 3 + k] - lo[k]) / h);
      if (b[k] > a[k] + 1)
        b[k] = a[k] + 1;
    }
    for (int64_t x = a[0]; x <= b[0]; x++)
      for (int64_t y = a[1]; y <= b[1]; y++)
        for (int64_t z = a[2]; z <= b[2]; z++) {
          W->keys[nk].cell = cell_key(x, y, z);
          W->keys[nk++].item = i;
        }
  }
  qsort(W->keys, (size_t)nk, sizeof *W->keys, cmp_key);
  return nk;
}

long ancf_broad_phase(const double *box, const int *group, int n, int cross,
                      ancf_broad_phase_work *W) {
  if (n < 2)
    return 0;
  long nk = grid_keys(box, n, W), np = 0;
  if (nk < 0)
    return -1;
  for (long s = 0; s < nk;) {
    long e = s;
    while (e < nk && W->keys[e].cell == W->keys[s].cell)
      e++;
    for (long a = s; a < e; a++)
      for (long b = a + 1; b < e; b++) {
        int i = W->keys[a].item, j = W->keys[b].item;
        if (cross && group[i] == group[j])
          continue;
        const double *A = box + 6 * i, *B = box + 6 * j;
        if (A[0] > B[3] || B[0] > A[3] || A[1] > B[4] || B[1] > A[4] ||
            A[2] > B[5] || B[2] > A[5])
          continue;
        if (grow((void **)&W->unique, &W->unique_cap, np + 1,
                 sizeof *W->unique))
          return -1;
        W->unique[np++] = (int64_t)(i < j ? i : j) * n + (i < j ? j : i);
      }
    s = e;
  }
  /* np == 0 leaves W->unique unallocated on a first call; qsort's base
   * must not be NULL even for zero items (C11 7.22.5), so skip it. */
  if (np > 1)
    qsort(W->unique, (size_t)np, sizeof *W->unique, cmp_i64);
  long u = 0;
  if (grow((void **)&W->pairs, &W->pairs_cap, 2 * np + 2, sizeof *W->pairs))
    return -1;
  for (long k = 0; k < np; k++)
    if (k == 0 || W->unique[k] != W->unique[k - 1]) {
      W->pairs[2 * u] = (int)(W->unique[k] / n);
      W->pairs[2 * u + 1] = (int)(W->unique[k] % n);
      u++;
    }
  return u;
}

void ancf_broad_phase_free(ancf_broad_phase_work *W) {
  free(W->keys);
  free(W->unique);
  free(W->pairs);
  memset(W, 0, sizeof *W);
}
