/* strindex.c - hash index over caller-owned strings (see strindex.h). */
#include "engine/base/strindex.h"

#include <stdint.h>
#include <stdlib.h>
#include <string.h>

/* FNV-1a, 64 bit */
static uint64_t str_hash(const char *s) {
  uint64_t h = 14695981039346656037ULL;
  for (; *s; s++)
    h = (h ^ (unsigned char)*s) * 1099511628211ULL;
  return h;
}

static void put(ancf_strindex *x, char *const *keys, int i) {
  unsigned mask = (unsigned)x->cap - 1;
  unsigned s = (unsigned)str_hash(keys[i]) & mask;
  while (x->slot[s])
    s = (s + 1) & mask;
  x->slot[s] = i + 1;
}

int ancf_strindex_find(const ancf_strindex *x, char *const *keys, int n,
                       const char *key) {
  if (!x->cap) {
    for (int i = 0; i < n; i++)
      if (strcmp(keys[i], key) == 0)
        return i;
    return -1;
  }
  unsigned mask = (unsigned)x->cap - 1;
  for (unsigned s = (unsigned)str_hash(key) & mask; x->slot[s];
       s = (s + 1) & mask)
    if (strcmp(keys[x->slot[s] - 1], key) == 0)
      return x->slot[s] - 1;
  return -1;
}

int ancf_strindex_add(ancf_strindex *x, char *const *keys, int i) {
  if (!x->cap && i < ANCF_STRINDEX_LINEAR)
    return ANCF_OK; /* small: scanned */
  if (2 * (i + 1) > x->cap) {
    int cap = x->cap ? 2 * x->cap : 64;
    while (2 * (i + 1) > cap)
      cap *= 2;
    int *slot = calloc((size_t)cap, sizeof *slot);
    if (!slot)
      return ANCF_ERR_MEMORY;
    free(x->slot);
    x->slot = slot;
    x->cap = cap;
    for (int k = 0; k < i; k++) /* the earlier ones again */
      put(x, keys, k);
  }
  put(x, keys, i);
  return ANCF_OK;
}

void ancf_strindex_free(ancf_strindex *x) {
  free(x->slot);
  x->slot = NULL;
  x->cap = 0;
}
