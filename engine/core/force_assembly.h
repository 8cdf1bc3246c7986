/* force_assembly.h - the force elements' part of the assembly (private to
 * engine/core: assembly.c calls it): their blocks in the sparsity pattern,
 * and their Q, dQ/dq and dQ/dv at a state. */
#ifndef ANCF_FORCE_ASSEMBLY_H
#define ANCF_FORCE_ASSEMBLY_H

#include <stddef.h>
#include <stdint.h>

#include "engine/core/assembly.h"

/* Entries of the force elements' blocks (sum of ncoord^2). */
size_t ancf_force_pattern_entries(const ancf_scene *m);
/* Appends the (row, col) pairs of free entries of every force element's
 * block from pair index k_free, keeping in a->force_map the pair index of
 * each block entry (-1: eliminated); returns the new pair count. */
int64_t ancf_force_pairs(ancf_assembly *a, int64_t k_free, int64_t *rows,
                         int64_t *cols);
/* Pair indices -> positions in the value array (pos from ancf_csc_build). */
void ancf_force_remap(ancf_assembly *a, const int64_t *pos);
/* Scratch of the evaluations; 1 on success. */
int ancf_force_alloc(ancf_assembly *a);
void ancf_force_free(ancf_assembly *a);
/* The edge couplings' scratch for nthreads threads (none without
 * couplings); 1 on success. */
int ancf_force_alloc_threads(ancf_assembly *a, int nthreads);
void ancf_force_free_threads(ancf_assembly *a);
/* a->v_full = the full velocities of the free ones w (fixed coordinates:
 * 0); NULL for w NULL (statics). */
const double *ancf_force_velocities(ancf_assembly *a, const double *w);
/* R -= Q, vals -= dQ/dq, damp -= dQ/dv (each skipped when NULL) at the
 * full coordinates a->q and velocities v [ncoord] (NULL: statics, v = 0).
 * On a state an element cannot evaluate: ANCF_ERR_SOLVE naming it. */
int ancf_force_assemble(ancf_assembly *a, const double *v, double t, double *R,
                        double *vals, double *damp, ancf_error *err);

#endif
