/* beam_contact.h - beam against beam contact (docs/contact.md): the pair
 * kernel (beam_pair.c), the broad phase (broad_phase.c) and the set of a
 * contact pair whose two sides are beams (beam_contact.c), evaluated by
 * the assembly after the force elements. Private to engine/core. */
#ifndef ANCF_BEAM_CONTACT_H
#define ANCF_BEAM_CONTACT_H

#include <stddef.h>
#include <stdint.h>

#include "engine/core/contact/contact.h"

#define ANCF_BEAM_MAX_BLOCKS 4 /* 3-blocks of a beam element (r, r_x x 2) */
#define ANCF_BEAM_NC (3 * 2 * ANCF_BEAM_MAX_BLOCKS) /* two elements' coords */

/* An element's axis: S at xi = 0, 1/3, 2/3, 1 ([4 x nb]) and its
 * coordinates e [3 nb]. */
typedef struct ancf_beam_curve {
  int nb;
  const double *S4;
  const double *e;
} ancf_beam_curve;

/* S, S', S'' [nb] and r, r', r'' at xi. */
void ancf_beam_curve_eval(const ancf_beam_curve *c, double xi, double *S,
                          double *dS, double *d2S, double r[3], double dr[3],
                          double d2r[3]);
/* The stationary point of |r_A(xa) - r_B(xb)| from the guess in (xa, xb):
 * over xb (line contact, point = 0) or both (point = 1). 0: found inside
 * both elements ([0, 1)); 1: found outside (a neighbour's); -1: none
 * (parallel axes for point contact, no convergence). */
int ancf_beam_pair_project(const ancf_beam_curve *A, const ancf_beam_curve *B,
                           int point, double *xa, double *xb);

typedef struct ancf_beam_pair_out {
  double g, normal, energy; /* gap, weighted normal force, energy */
  double Q[ANCF_BEAM_NC];   /* on [e_A, e_B]                      */
  double K[ANCF_BEAM_NC * ANCF_BEAM_NC], C[ANCF_BEAM_NC * ANCF_BEAM_NC];
  double H[ANCF_BEAM_NC * ANCF_BEAM_NC]; /* scratch: the gap's Hessian     */
} ancf_beam_pair_out;
/* The normal law at (xa, xb) of (A, B), times weight (1: point contact, a
 * force per depth; a Gauss weight times length: line contact): Q, dQ/dx,
 * dQ/dv over [e_A, e_B] with v their velocities. mode: 2 point contact
 * (both a stationary point), 1 line contact (xb stationary), 0 both fixed
 * (a point against a body's end). 0 in contact, 1 not (g >= 0), -1
 * degenerate (coincident axes). */
int ancf_beam_pair_force(const ancf_beam_curve *A, const ancf_beam_curve *B,
                         int mode, double xa, double xb, double radius_sum,
                         const ancf_contact_law *law, double weight,
                         const double *v, int statics, ancf_beam_pair_out *out);

/* ---- broad phase (broad_phase.c) ------------------------------------------
 */
/* Its work space, grown as needed and kept between calls (no allocation
 * once it has reached the scene's size). */
typedef struct ancf_broad_key {
  int64_t cell;
  int item;
} ancf_broad_key;
typedef struct ancf_broad_phase_work {
  ancf_broad_key *keys;
  long keys_cap;
  int64_t *unique;
  long unique_cap;
  int *pairs; /* [2 x count] the result                          */
  long pairs_cap;
} ancf_broad_phase_work;
/* Boxes [n x 6] (min x, y, z, max x, y, z) of n items, each in group
 * group[i]; the pairs (i < j) whose boxes overlap, of different groups if
 * cross, into W->pairs; returns their count, or -1 out of memory. A
 * uniform grid of cells of the largest box's extent (a box covers at most
 * 2 x 2 x 2 cells), the (cell, item) keys sorted: O(n log n). */
long ancf_broad_phase(const double *box, const int *group, int n, int cross,
                      ancf_broad_phase_work *W);
void ancf_broad_phase_free(ancf_broad_phase_work *W);

/* ---- the set of a beam-beam pair (beam_contact.c) ---------------------------
 */
struct ancf_scene;
struct ancf_assembly;
/* Builds pair P's set over the elements of bodies A (and B, or A itself
 * when self): the shape tables, Gauss points, the allowed element pairs. */
int ancf_beam_contact_build(ancf_contact_pair *P, const struct ancf_scene *s,
                            const int *bodies_a, int na, const int *bodies_b,
                            int nb, int self, double self_exclusion,
                            ancf_error *err);
void ancf_beam_contact_free(ancf_beam_set *B);
/* The coupling entries the pattern must hold (every pair of coordinates of
 * two elements that may touch, both ways), and their (row, col) pairs
 * appended from pair index k_free (eliminated ones skipped). */
long ancf_beam_contact_entries(const struct ancf_scene *s,
                               const ancf_contact_pair *P);
int64_t ancf_beam_contact_pairs(const struct ancf_scene *s,
                                const ancf_contact_pair *P, int64_t k_free,
                                int64_t *rows, int64_t *cols);
/* R -= Q, vals -= dQ/dq, damp -= dQ/dv (NULL: skipped) at the full q and v
 * (NULL: statics); colptr/rowind: the pattern. */
int ancf_beam_contact_assemble(const struct ancf_scene *s, ancf_contact_pair *P,
                               const double *q, const double *v,
                               const int64_t *colptr, const int64_t *rowind,
                               double *R, double *vals, double *damp,
                               ancf_error *err);
void ancf_beam_contact_totals(const struct ancf_scene *s,
                              const ancf_contact_pair *P, const double *q,
                              const double *v, ancf_contact_totals *out);
/* After an accepted step: the treatment of each pair (point or line) for
 * the next step, from the angle of the axes at q. */
void ancf_beam_contact_commit(const struct ancf_scene *s, ancf_contact_pair *P,
                              const double *q);

/* The line load of the normal law (without its damper) at the point xi of
 * scene element k against the axes of the set's other elements, at q:
 * added to *pressure (for output). */
void ancf_beam_contact_sample(const struct ancf_scene *s,
                              const ancf_contact_pair *P, int k, double xi,
                              const double *q, double *pressure);

/* The set's state (the last accepted coordinates, ncoord doubles, which
 * choose each pair's treatment) for checkpoints; the radii's sum. */
int ancf_beam_contact_state_size(const ancf_contact_pair *P);
double *ancf_beam_contact_state(ancf_contact_pair *P);
void ancf_beam_contact_set_radius(ancf_contact_pair *P, double radius_sum);

#endif
