/* element.h - the ops table behind which every element type lives.
 *
 * An element type is one file in elements/ that fills one ancf_element_type
 * and registers it in element_registry.c. The element works on its own
 * nodal coordinates e (size ndof) and its own precomputed reference data
 * (data_size bytes, filled once by init_reference); it never sees global
 * vectors, YAML, solvers or output. Dense element matrices are column-major,
 * ndof x ndof. Kernels allocate nothing.
 *
 * Coordinates of a node are stored as consecutive blocks of 3:
 *   beam  node (6):  r, r_x            (r_x = dr/dX, X the reference arc length)
 *   shell node (9):  r, r_x, r_y       (gradients along the element edges)
 * and e is the concatenation of the element's nodes in its local node order.
 */
#ifndef ANCF_ELEMENT_H
#define ANCF_ELEMENT_H

#include <stddef.h>

#include "engine/base/status.h"

/* Material and section data an element needs; each type reads what it uses. */
typedef struct ancf_element_params {
  double E;          /* Young's modulus                                   */
  double nu;         /* Poisson's ratio                                   */
  double rho;        /* mass density                                      */
  double area;       /* beam: cross-section area A                        */
  double inertia;    /* beam: second moment of area I (bending, isotropic) */
  double thickness;  /* shell: thickness t                                */
  int gauss_points;  /* quadrature points per direction; 0 = type default */
  /* rigid body (elements/rigid.c), in its body frame, from its origin:   */
  double mass;              /* m                                          */
  double center[3];         /* centre of mass                             */
  double second_moment[9];  /* Int X X^T dm about the origin, row-major   */
  double size;              /* a length: tolerances and drawing           */
  int bending_exact; /* beam: 0 = Eq. (19) of the paper (`bending: paper`),
                        1 = Reissner's extensible rod (`bending: exact`)  */
} ancf_element_params;

typedef struct ancf_element_type {
  const char *name;      /* as in the case file and summary.json ("beam")   */
  int dim;               /* parametric dimension: 1 (beam), 2 (shell), 3
                            (rigid body: its body-frame coordinates)       */
  int nodes;             /* nodes per element                                */
  int coords_per_node;   /* 6 for the beam, 9 for the shell                  */
  int ndof;              /* nodes * coords_per_node                          */
  size_t data_size;      /* bytes of per-element reference data              */

  /* Precomputes reference data from the reference nodal coordinates
   * e0[ndof] and the parameters. Fails (ANCF_ERR_INPUT) on a degenerate
   * reference element or parameters out of range. */
  int (*init_reference)(void *data, const double *e0,
                        const ancf_element_params *p, ancf_error *err);

  /* Strain energy U(e). Returns non-zero if e is degenerate (e.g. a zero
   * tangent) or a value is not finite. */
  int (*energy)(const void *data, const double *e, double *U);

  /* Elastic force f = dU/de, f[ndof]. Same return convention. */
  int (*elastic_force)(const void *data, const double *e, double *f);

  /* Elastic force f[ndof] (may be NULL) and Jacobian K = d f / d e,
   * K[ndof*ndof] column-major. Same return convention. */
  int (*elastic_jacobian)(const void *data, const double *e, double *f,
                          double *K);

  /* Constant consistent mass matrix M[ndof*ndof], column-major. */
  void (*mass)(const void *data, double *M);

  /* Generalized gravity force f[ndof] = Int rho S^T g dV0. */
  void (*gravity)(const void *data, const double g[3], double *f);

  /* Uniform load per unit reference length along local edge `edge`
   * (shell: 0 = nodes 1-2 (eta = 0), 1 = 2-3 (xi = 1), 2 = 3-4 (eta = 1),
   * 3 = 4-1 (xi = 0)): a dead force f_l[3] and a moment m_l[3]. The moment
   * turns the direction across the edge, r_n = dr/d(cross parameter): its
   * virtual work is m_l . (r_n x dr_n)/|r_n|^2 (exact for an edge normal to
   * r_n; the loader allows edge moments only there). Writes the generalized
   * force Q[ndof] and, if dQ != NULL, dQ/de [ndof*ndof] (column-major).
   * NULL for element types without edges (beams). */
  int (*edge_load)(const void *data, const double *e, int edge,
                   const double f_l[3], const double m_l[3], double *Q,
                   double *dQ);

  /* Position r(xi) on the element (xi[dim] in [0,1]^dim), for output. */
  void (*position)(const void *data, const double *e, const double *xi,
                   double r[3]);

  /* The position of a material point is linear in the coordinates: r =
   * sum_b S[b] e_b over the element's 3-blocks e_b (ndof / 3 of them).
   * Writes S for the point xi (beam: xi in [0, 1]; shell: (xi, eta) in
   * [0, 1]^2; rigid body: its body-frame coordinates (X, Y, Z)); returns
   * non-zero if xi is outside the element. For joints at material points. */
  int (*material_point)(const void *data, const double *xi, double *S);

  /* Strain measures at the parametric point xi[dim] (as in position) of
   * state e: writes out[nstrains] (names in strain_names) and *density,
   * the strain energy per unit reference length (beam) or area (shell) at
   * that point, such that integrating density over the element with the
   * element's own quadrature gives energy(). NULL for types without
   * strains (rigid bodies). Returns non-zero as energy() does (and for xi
   * outside the element or a reference degenerate at xi). Allocates
   * nothing. For output (strain fields sampled inside the element). */
  int (*strains)(const void *data, const double *e, const double *xi,
                 double *out, double *density);
  int nstrains;                    /* 0 when strains is NULL */
  const char *const *strain_names; /* e.g. {"axial_strain", "curvature"} */
} ancf_element_type;

/* Registry: the element types compiled in, looked up by name. */
const ancf_element_type *ancf_element_type_find(const char *name);
/* "beam, shell, rigid" into buf, for messages and `ancf kinds`. */
void ancf_element_type_list(char *buf, int size);


#endif
