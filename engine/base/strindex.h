/* strindex.h - a hash index over an array of strings the caller owns
 * (names of parameters, keys of a YAML map): find and add in O(1), so
 * that loading a case stays linear in its size (100k parameters, probes
 * or node sets). Open addressing with linear probing over slots holding
 * index + 1 (0 = empty), at most half full.
 */
#ifndef ANCF_STRINDEX_H
#define ANCF_STRINDEX_H

#include "engine/base/status.h"

typedef struct ancf_strindex {
  int cap;     /* slots, a power of two (0: none yet)                     */
  int *slot;
} ancf_strindex;

/* The index of key in keys[0 .. n) (all told to the index), or -1. Up to
 * ANCF_STRINDEX_LINEAR keys there is no table: a plain scan. */
#define ANCF_STRINDEX_LINEAR 8
int ancf_strindex_find(const ancf_strindex *x, char *const *keys, int n,
                       const char *key);
/* Adds keys[i] (keys[0 .. i) added before): ANCF_ERR_MEMORY if the index
 * cannot grow. */
int ancf_strindex_add(ancf_strindex *x, char *const *keys, int i);
void ancf_strindex_free(ancf_strindex *x);

#endif
