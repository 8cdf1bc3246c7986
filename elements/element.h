/* element.h - the ops table behind which every element type lives.
 *
 * An element type is one file in elements/ that fills one ancf_element_type
 * and registers it in element_registry.c. The element works on its own
 * nodal coordinates e (size ndof) and its own precomputed reference data
 * (data_size bytes, filled once by init_reference); it never sees global
 * vectors, YAML, solvers or output. Dense element matrices are column-major,
 * ndof x ndof. Kernels allocate nothing.
 *
 * Coordinates of a node are stored as consecutive blocks of 3; a type
 * declares its node layout (coords_per_node):
 *   truss node (3):  r                  (no gradients)
 *   beam  node (6):  r, r_x            (r_x = dr/dX, X the reference arc length)
 *   shell node (9):  r, r_x, r_y       (gradients along the element edges)
 *   rigid node (12): r, a, b, c        (origin and body frame)
 * and e is the concatenation of the element's nodes in its local node order.
 * A body's mesh generator makes nodes of positions and gradients; a node of
 * a type with fewer coordinates per node keeps the first ones (a truss on a
 * beam_line keeps r), so the scene holds no unused coordinates.
 *
 * What a type is, is declared, never inferred from its dimension or name:
 * its kind flags (a line, a surface, a rigid body: what loads, contact,
 * probes and the loader ask of a body), how the VTU output draws it and
 * which point fields it writes (output_cell, strain_names), and its own
 * case-file keys (params, set_params: section, thickness, bending measure,
 * Gauss points), which a body block of it takes besides the body type's
 * geometry and mesh keys (engine/case/case_bodies.c).
 */
#ifndef ANCF_ELEMENT_H
#define ANCF_ELEMENT_H

#include <stddef.h>

#include "engine/base/params.h"
#include "engine/base/status.h"

/* Material and section data an element needs; each type reads what it uses. */
typedef struct ancf_element_params {
  double E;          /* Young's modulus                                   */
  double nu;         /* Poisson's ratio                                   */
  double rho;        /* mass density                                      */
  double area;       /* beam, truss: cross-section area A                 */
  double inertia;    /* beam: second moment of area I (bending, isotropic) */
  double radius;     /* beam, truss: the radius of the circle inscribed in
                        the section (contact's default radius; 0: not
                        known, a section given by A and I)                */
  double thickness;  /* shell: thickness t                                */
  int gauss_points;  /* quadrature points per direction; 0 = type default */
  /* rigid body (elements/rigid.c), in its body frame, from its origin:   */
  double mass;              /* m                                          */
  double center[3];         /* centre of mass                             */
  double second_moment[9];  /* Int X X^T dm about the origin, row-major   */
  double size;              /* a length: tolerances and drawing           */
  int bending_exact; /* beam: 0 = Eq. (19) of the paper (`bending: paper`),
                        1 = Reissner's extensible rod (`bending: exact`)  */
  /* shell, bending: exact: 1 = the edge coupling (elements/shell_coupling.c,
   * `edge_coupling: interior_penalty`, the default there), 0 = none; and its
   * penalty factor beta (`edge_penalty`, default 10) */
  int edge_coupling;
  double edge_penalty;
} ancf_element_params;

/* The local nodes at which local edge e of a 4-node surface element
 * starts and ends (its parameter runs from the first to the second; the
 * numbering of edge_load below): 0 = 1-2 (eta = 0), 1 = 2-3 (xi = 1),
 * 2 = 4-3 (eta = 1), 3 = 1-4 (xi = 0), nodes counted from 0 here. */
static const int ancf_surface_edge_nodes[4][2] = {
    {0, 1}, {1, 2}, {3, 2}, {0, 3}};

/* Kind flags: exactly one of LINE, SURFACE, RIGID (tests/test_registries.c
 * checks them against the ops). */
enum ancf_element_kind {
  /* a centre line r(xi), xi in [0, 1] (dim 1): a tangent r_xi at every
   * point, points `xi: [s]`, `kind: tangent` probes, contact with
   * primitives at a radius (from its section, or `radius:`) */
  ANCF_ELEMENT_LINE = 1u << 0,
  /* a surface r(xi, eta) on [0, 1]^2 (dim 2): a normal r_xi x r_eta
   * (`kind: normal` probes), contact at an offset of half its thickness,
   * edges (edge_load), a continuous VTU grid (output.vtk_shells) */
  ANCF_ELEMENT_SURFACE = 1u << 1,
  /* a rigid body: one node [r, a, b, c] carrying the body frame (dim 3):
   * its material points are body-frame coordinates (X, Y, Z) (`local:`),
   * its points carry the frame (welds, forces and torques in the body
   * frame), it can carry contact primitives */
  ANCF_ELEMENT_RIGID = 1u << 2
};

/* How the VTU output (engine/output/vtk.c) draws an element. */
enum ancf_element_cell {
  ANCF_CELL_NONE = 0, /* not drawn                                          */
  ANCF_CELL_LINE,     /* position() at xi = (s, 0, 0), s in [0, 1] sampled,
                         joined by VTK_LINE cells                            */
  ANCF_CELL_QUAD      /* position() on a grid over (xi, eta) in [0, 1]^2,
                         VTK_QUAD cells                                      */
};

typedef struct ancf_element_type {
  const char *name;      /* as in the case file and summary.json ("beam")   */
  unsigned kind;         /* enum ancf_element_kind                          */
  int dim;               /* parametric dimension: the number of coordinates
                            xi of position, material_point and strains (1
                            line, 2 surface, 3 rigid body: its body-frame
                            coordinates)                                    */
  int nodes;             /* nodes per element                                */
  int coords_per_node;   /* 3 truss, 6 beam, 9 shell, 12 rigid body          */
  int ndof;              /* nodes * coords_per_node                          */
  size_t data_size;      /* bytes of per-element reference data              */

  /* Output: how VTU draws it (enum ancf_element_cell); its point fields
   * are its strain measures (strains, strain_names) and their energy
   * density. */
  int output_cell;

  /* Its case-file keys in a body block (engine/base/params.h; NULL or an
   * empty table: none), NULL-terminated, and set_params, which fills the
   * section and numerics of p from their resolved values v[] (the
   * material's E, nu, rho are in p already). set_params reports a mistake
   * with the index of the parameter it is about in *bad (-1: the body);
   * the loader adds file:line:column. NULL when params is empty. */
  const ancf_param *params;
  int (*set_params)(const ancf_param_value *v, ancf_element_params *p,
                    int *bad, ancf_error *err);

  /* The through-thickness size of its thin-body model (a shell's
   * thickness, a beam's section depth sqrt(12 I / A)) and its name, for
   * the loader's thin-body checks against the body's curvature, span and
   * elements; NULL: no such model (a truss, a rigid body). */
  double (*thickness)(const ancf_element_params *p, const char **what);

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

  /* Coupling across element edges, for element types whose cross-edge
   * slope is not continuous between neighbours (the shell with `bending:
   * exact`: elements/shell_coupling.c). The engine makes one coupling per
   * edge that two elements share and per clamped edge (all coordinates of
   * its two nodes fixed) of elements for which edge_coupling_wanted says 1;
   * NULL pointers: never. edge_coupling_size: bytes of one coupling's data;
   * edge_coupling_init fills them from the first element's data and local
   * edge (data1 NULL: the edge edge2 of data2 is clamped) and the second's;
   * reversed: the two run between their nodes in opposite directions.
   * edge_coupling_eval: its energy U, gradient f[2 ndof] = dU/d[e1; e2] and,
   * if K is not NULL, K = df/d[e1; e2] [(2 ndof)^2] (column-major,
   * symmetric); e1 NULL for a clamped edge (f's first half is zero then). */
  int (*edge_coupling_wanted)(const void *data);
  size_t (*edge_coupling_size)(void);
  int (*edge_coupling_init)(void *out, const void *data1, int edge1,
                            const void *data2, int edge2, int reversed,
                            ancf_error *err);
  int (*edge_coupling_eval)(const void *coupling, const double *e1,
                            const double *e2, double *U, double *f, double *K);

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

/* Registry: the element types compiled in, looked up by name; the i-th
 * (0-based, NULL past the last); the 1-based position of T in the
 * registry (the VTU's element_type cell field), 0 if T is not in it. */
const ancf_element_type *ancf_element_type_find(const char *name);
/* "beam, shell, rigid" into buf, for messages and `ancf kinds`. */
void ancf_element_type_list(char *buf, int size);
const ancf_element_type *ancf_element_type_at(int i);
int ancf_element_type_index(const ancf_element_type *T);

/* A whole number in [lo, hi] from a NUMBER parameter (a set_params
 * helper: gauss_points). */
static inline int ancf_element_param_count(const ancf_param_value *v,
                                           const char *key, int lo, int hi,
                                           int *out, ancf_error *err) {
  double x = v->nnumbers == 1 ? v->numbers[0] : 0.5;
  if (!(x >= lo && x <= hi) || x != (double)(int)x)
    return ancf_fail(err, ANCF_ERR_INPUT,
                     "%s must be a whole number in [%d, %d], got %g", key, lo,
                     hi, x);
  *out = (int)x;
  return ANCF_OK;
}

/* A positive number from a NUMBER parameter (a set_params helper). */
static inline int ancf_element_param_positive(const ancf_param_value *v,
                                              const char *what, double *out,
                                              ancf_error *err) {
  double x = v->nnumbers == 1 ? v->numbers[0] : 0.0;
  if (!(x > 0.0))
    return ancf_fail(err, ANCF_ERR_INPUT, "%s must be > 0, got %g", what, x);
  *out = x;
  return ANCF_OK;
}


#endif
