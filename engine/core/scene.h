/* scene.h - what is simulated: nodes with ANCF coordinates, the DOF map with
 * fixed coordinates eliminated, bodies, elements, loads, constraints
 * (joints), initial velocities and damping. The scene knows nothing of how
 * it is solved or written: solver choice and options, outputs, probes,
 * bench and stability settings belong to the case (engine/case/case.h).
 *
 * The case loader builds a scene; assembly.c evaluates it; solvers drive
 * assembly. The scene owns all its arrays; ancf_scene_free releases them.
 *
 * Coordinates: q (the "full" vector, size ncoord) holds every nodal
 * coordinate; node k owns q[node_offset[k] .. node_offset[k]+node_ncoord[k]).
 * A coordinate is either free (dof_of_coord[i] >= 0, an unknown of the
 * solvers) or fixed at its value in q_ref (dof_of_coord[i] == -1): fixed
 * coordinates are eliminated, never enforced by multipliers.
 */
#ifndef ANCF_SCENE_H
#define ANCF_SCENE_H

#include <stddef.h>

#include "constraints/constraint.h"
#include "elements/element.h"
#include "engine/base/ramp.h"
#include "engine/base/status.h"
#include "engine/core/force_element.h"
#include "engine/core/load.h"

#define ANCF_NAME_SIZE 64

typedef struct ancf_body {
  char name[ANCF_NAME_SIZE];
  const ancf_element_type *type;
  int first_element, nelements;
  int first_node, nnodes;
  double length_scale;   /* typical element size, for scaling and tolerances */
  int nx, ny;            /* shells: nx x ny grid, node (i,j) = j (nx+1) + i;
                            beams: nx = elements, ny = 0                    */
  int has_mass;          /* its material has a density rho                 */
} ancf_body;

typedef struct ancf_scene {
  /* nodes */
  int nnodes;
  int *node_ncoord;      /* [nnodes] coordinates of the node (6 or 9)        */
  int *node_offset;      /* [nnodes] first coordinate of the node in q       */
  int *node_body;        /* [nnodes]                                         */
  int ncoord;            /* total coordinates                                */
  double *q_ref;         /* [ncoord] reference configuration = fixed values  */
  int *coord_node;       /* [ncoord] the node a coordinate belongs to        */

  /* DOF map */
  int *dof_of_coord;     /* [ncoord] free index or -1 (fixed, eliminated)    */
  int *coord_of_dof;     /* [ndof]                                           */
  int ndof;

  /* elements */
  int nelements;
  const ancf_element_type **element_type;  /* [nelements]                    */
  int *element_node_start;                 /* [nelements+1] into element_nodes */
  int *element_nodes;
  size_t *element_data_offset;             /* [nelements] into element_data  */
  unsigned char *element_data;
  int max_element_ndof;

  ancf_body *bodies;
  int nbodies;
  ancf_load *loads;
  int nloads;

  /* force elements between bodies (engine/core/force_element.h) */
  ancf_force_element *forces;
  int nforces;
  /* contact pairs (engine/core/contact/contact.h) and their contact
   * elements (force elements the assembly evaluates after `forces`) */
  struct ancf_contact_pair *contacts;
  int ncontacts;
  ancf_force_element *contact_elements;
  int ncontact_elements;
  /* couplings across element edges that element types ask for (the
   * shell's bending: exact; engine/core/forces/edge_coupling.c), force
   * elements evaluated after the contact elements */
  ancf_force_element *couplings;
  int ncouplings;

  /* joints (constraints with multipliers) */
  ancf_constraint *constraints;
  int nconstraints;
  int nmultipliers;      /* total rows                                      */

  /* dynamics: initial velocity of every coordinate and Rayleigh damping
   * C = damping_alpha M + damping_beta K_ref (K_ref the tangent stiffness at
   * the reference state) */
  double *v_init;        /* [ncoord], zero unless initial_conditions say    */
  /* where a dynamic run starts: NULL for q_ref, or the converged state of
   * a static solve of the scene (initial_state: static, engine/api/run.c);
   * owned by whoever set it */
  const double *q_init;
  /* 1: initial velocities are projected onto the joints' velocity
   * constraints Phi_q v + Phi_t = 0 (initial_state: {velocities:
   * project}); 0 (default): they must meet them, else the run is refused
   * naming the joint */
  int project_velocities;
  double damping_alpha, damping_beta;

  double length_scale;   /* smallest body length scale                      */
  double size;           /* diagonal of the reference bounding box          */
} ancf_scene;

void ancf_scene_free(ancf_scene *s);

/* All force elements: the case's (forces), the contact elements, then the
 * edge couplings. */
static inline int ancf_scene_nforce_all(const ancf_scene *s) {
  return s->nforces + s->ncontact_elements + s->ncouplings;
}
static inline const ancf_force_element *ancf_scene_force_at(const ancf_scene *s,
                                                           int f) {
  if (f < s->nforces)
    return &s->forces[f];
  f -= s->nforces;
  return f < s->ncontact_elements ? &s->contact_elements[f]
                                  : &s->couplings[f - s->ncontact_elements];
}

/* Adds the edge couplings the scene's elements ask for (element.h,
 * edge_coupling_*), once, after the boundary conditions (it recognises
 * clamped edges by their fixed coordinates). On a failure *bad_body is the
 * body it is about (-1: none). */
int ancf_scene_add_edge_couplings(ancf_scene *s, int *bad_body,
                                  ancf_error *err);

/* Element data and node list of element k. */
static inline const void *ancf_scene_element_data(const ancf_scene *s, int k) {
  return s->element_data + s->element_data_offset[k];
}

/* 1 if coordinate `coord` is a position component (x, y, z of its node), 0
 * for a gradient component: the two have different units, hence different
 * scales and tolerances in the solvers. */
static inline int ancf_scene_is_position(const ancf_scene *s, int coord) {
  return coord - s->node_offset[s->coord_node[coord]] < 3;
}

/* Why the scene's iteration matrix is not symmetric, or NULL if it is.
 * Element Jacobians, mass, Rayleigh damping and dead loads are symmetric;
 * follower loads (end and edge moments) are not, and with
 * multipliers_in_matrix
 * (a saddle-point iteration matrix) joints border it. The one rule behind
 * CHOLMOD's use (engine/linalg/sparse.h), for the loader and the solvers
 * alike. */
const char *ancf_scene_unsymmetric_reason(const ancf_scene *s,
                                          int multipliers_in_matrix);

/* Gathers e (the element's nodal coordinates, size ndof) from q. */
void ancf_scene_gather(const ancf_scene *s, int k, const double *q, double *e);

/* Fills q (size ncoord) from the free unknowns u (size ndof): fixed
 * coordinates take their reference values. */
void ancf_scene_expand(const ancf_scene *s, const double *u, double *q);
/* u <- the free part of q. */
void ancf_scene_restrict(const ancf_scene *s, const double *q, double *u);

/* Element counts per type, for summary.json: writes up to max pairs. */
int ancf_scene_element_counts(const ancf_scene *s, const char **names,
                              int *counts, int max);

/* Body of element k (bodies hold consecutive elements). */
int ancf_scene_body_of_element(const ancf_scene *s, int k);

/* For messages: " (x of node 12 of body 'beam')" for a coordinate. */
void ancf_scene_describe_coordinate(const ancf_scene *s, int coord, char *buf,
                                    size_t size);
/* " (the column of x of node 3 ...)" or " (the column of row 2 of joint
 * 'j' ...)" for column col of a saddle-point matrix over the free
 * coordinates then the multiplier rows; "" for col < 0. For singular-matrix
 * messages. */
void ancf_scene_describe_unknown(const ancf_scene *m, long col, char *buf,
                                 size_t size);
/* The constraint that holds multiplier row `row` (0 .. nmultipliers), and
 * the row within it (*local, may be NULL). */
int ancf_scene_constraint_of_row(const ancf_scene *s, long row, int *local);

#endif
