/* constraint.h - the ops table behind which every constraint kind lives.
 *
 * A constraint kind is one file in constraints/ that fills one
 * ancf_constraint_type and is listed in constraint_registry.c; the case
 * loader finds it by its case-file name (joints[].type), reads the keys its
 * parameter table declares, and hands the resolved values to its build op.
 * A kind owns its data (c->data) and works on the full coordinate vector q
 * (every nodal coordinate, engine/core/scene.h); it knows nothing of the
 * scene structure, solvers, YAML or output.
 *
 * For the constraint rows Phi(q, t) = 0 of one joint a kind gives, at the
 * (q, t) of each call:
 *   residual          Phi [nrows]
 *   jacobian          Phi_q as entries in the fixed order of
 *                     jacobian_pattern (row, coordinate): the pattern never
 *                     changes, so the solvers' sparse analysis is reused
 *   time_derivatives  Phi_t, Phi_tt [nrows] (partial derivatives in t)
 *   hessian           the second derivatives d2 Phi_r / dq_i dq_j as entries
 *                     (r, i, j) in the fixed order of hessian_pattern, both
 *                     (i, j) and (j, i) listed: from them the solvers form
 *                     (Phi_q^T lambda)_q = sum_r lambda_r H_r and
 *                     (Phi_q v)_q. NULL for a kind whose Phi is linear in q.
 * `linear` declares Phi linear in q (Phi_q constant, no Hessian): a scene of
 * linear kinds keeps the fast path (Phi_q evaluated once). The solvers
 * assume Phi_t does not depend on q (Phi_qt = 0), true of every kind here.
 */
#ifndef ANCF_CONSTRAINT_H
#define ANCF_CONSTRAINT_H

#include "engine/base/params.h"
#include "engine/base/ramp.h"
#include "engine/base/status.h"

typedef struct ancf_constraint_args {
  const ancf_param_value *values; /* one per entry of the kind's params
                                     (engine/base/params.h)               */
  double tolerance;      /* distance under which two points coincide (the
                            loader's 1e-8 of the scene size)              */
} ancf_constraint_args;

typedef struct ancf_constraint {
  const struct ancf_constraint_type *type;
  char name[64];
  int nrows;
  void *data;            /* the kind's own, freed by its free_data         */
} ancf_constraint;

typedef struct ancf_constraint_type {
  const char *name;      /* joints[].type in the case file                 */
  int linear;            /* Phi linear in q (hessian ops NULL)             */
  const ancf_param *params; /* its case-file keys, ends with a NULL key      */
  /* Builds c (type, nrows, data) from the parameter values. On a mistake
   * in the input returns ANCF_ERR_INPUT with a message without position
   * and *bad_param the index of the parameter it is about (-1: the joint
   * as a whole); the loader adds the file:line:column. */
  int (*build)(ancf_constraint *c, const ancf_constraint_args *args,
               int *bad_param, ancf_error *err);
  void (*free_data)(void *data);
  void (*residual)(const ancf_constraint *c, const double *q, double t,
                   double *phi);
  int (*jacobian_nnz)(const ancf_constraint *c);
  /* rows[nnz] in [0, nrows), coords[nnz] indices into q */
  void (*jacobian_pattern)(const ancf_constraint *c, int *rows, int *coords);
  void (*jacobian)(const ancf_constraint *c, const double *q, double t,
                   double *values);
  void (*time_derivatives)(const ancf_constraint *c, const double *q,
                           double t, double *phi_t, double *phi_tt);
  int (*hessian_nnz)(const ancf_constraint *c);
  void (*hessian_pattern)(const ancf_constraint *c, int *rows, int *ci,
                          int *cj);
  void (*hessian)(const ancf_constraint *c, const double *q, double t,
                  double *values);
} ancf_constraint_type;

/* The one relative rotation a joint leaves free, for the force elements
 * that act about it (a rotational spring-damper, a torque motor): fills
 * the joint's two sides as material points (at, and to with nblocks 0 for
 * ground; blocks, frame and reference values as the joint received them,
 * offsets into q) and the axis (world coordinates at the reference state,
 * fixed in both sides), and returns ANCF_OK; for a joint that is not a
 * revolute between two frames (rigid bodies, or a rigid body and ground)
 * returns ANCF_ERR_INPUT with the reason. Implemented in revolute.c, the
 * only kind with such a rotation. (An op of ancf_constraint_type would be
 * the registry's way; the kinds' ops tables use positional initialisers,
 * which -Wmissing-field-initializers refuses to extend by one op.) */
int ancf_constraint_rotation_axis(const ancf_constraint *c, ancf_point_ref *at,
                                  ancf_point_ref *to, double axis[3],
                                  ancf_error *err);

/* Registry (constraint_registry.c): the kinds compiled in. */
const ancf_constraint_type *ancf_constraint_type_find(const char *name);
/* "spherical, hinge, ..." into buf, for messages. */
void ancf_constraint_type_list(char *buf, int size);
/* Frees c's data (c itself is the caller's). */
void ancf_constraint_free(ancf_constraint *c);

/* The math shared by the kinds that are linear couplings of nodal
 * coordinates (linear_coupling.c), row r:
 *   Phi_r = q[a_r] - q[b_r]                    (two nodes), or
 *   Phi_r = q[a_r] - (target_r + amp_r f(t))   (ground / prescribed).
 * A kind's build fills one with ancf_coupling_create and points its ops at
 * the ancf_coupling_* functions. */
typedef struct ancf_coupling {
  int *coord_a;          /* [nrows] coordinate with coefficient +1          */
  int *coord_b;          /* [nrows] coordinate with coefficient -1, or -1   */
  double *target;        /* [nrows] ground value when coord_b < 0           */
  double *amplitude;     /* [nrows] prescribed motion amplitude (or 0)      */
  ancf_ramp motion;      /* f(t); kind LINEAR with amplitude 0: fixed       */
} ancf_coupling;
/* Allocates c->data as a coupling of nrows rows (coord_b = -1, targets and
 * amplitudes 0) and sets c->nrows. */
int ancf_coupling_create(ancf_constraint *c, int nrows, ancf_error *err);
void ancf_coupling_free(void *data);
void ancf_coupling_residual(const ancf_constraint *c, const double *q,
                            double t, double *phi);
int ancf_coupling_jacobian_nnz(const ancf_constraint *c);
void ancf_coupling_jacobian_pattern(const ancf_constraint *c, int *rows,
                                    int *coords);
void ancf_coupling_jacobian(const ancf_constraint *c, const double *q,
                            double t, double *values);
void ancf_coupling_time_derivatives(const ancf_constraint *c, const double *q,
                                    double t, double *phi_t, double *phi_tt);

/* The math shared by the kinds built from dot products of vectors that
 * are linear in the coordinates (dot_rows.c): revolute, prismatic, weld.
 * A linear vector is v(q) = v0 + sum_j w_j q[block_j .. block_j + 3): a
 * material point (a node's position, a point of an element or of a rigid
 * body), a direction fixed in a rigid body (u1 a + u2 b + u3 c), a node's
 * gradient, a constant, or a difference of two of these. Row r is
 *   Phi_r = U_r(q) . V_r(q) - c_r,
 * bilinear in the coordinates: a position coincidence is three rows with
 * V = e_x, e_y, e_z; a direction kept perpendicular to another is one row
 * with c = 0. Phi_q and the (constant) Hessian follow in closed form; rows
 * with a constant side have no Hessian entries. */
#define ANCF_LVEC_MAX_BLOCKS (2 * ANCF_POINT_MAX_BLOCKS)
typedef struct ancf_lvec {
  int nblocks;
  int block[ANCF_LVEC_MAX_BLOCKS];   /* first coordinate of each 3-block */
  double weight[ANCF_LVEC_MAX_BLOCKS];
  double v0[3];
} ancf_lvec;

/* Rows being built start zeroed ({0}); ancf_dot_add grows them;
 * ancf_dot_rows_create hands them to a constraint, ancf_dot_rows_release
 * frees rows that were not handed over. */
typedef struct ancf_dot_rows {
  int nrows, cap;
  ancf_lvec *u, *v;
  double *c;
} ancf_dot_rows;

/* Building linear vectors. A "side" of a joint is a material point
 * (engine/base/params.h) or ground (NULL). */
void ancf_lvec_constant(ancf_lvec *v, const double x[3]);
void ancf_lvec_point(ancf_lvec *v, const ancf_point_ref *P);
/* The direction d (world coordinates at the reference state) fixed in the
 * side's frame: a rigid body's u1 a + u2 b + u3 c with u = R0^T d, or the
 * constant d for ground. The side must carry a frame (nframe 3) or be
 * ground. */
void ancf_lvec_direction(ancf_lvec *v, const ancf_point_ref *P,
                         const double d[3]);
/* The side's k-th carried direction (a node's gradient r_x, r_y), as is. */
void ancf_lvec_carried(ancf_lvec *v, const ancf_point_ref *P, int k);
/* v = a - b; ANCF_ERR_INPUT if the blocks do not fit. */
int ancf_lvec_difference(ancf_lvec *v, const ancf_lvec *a,
                         const ancf_lvec *b);
/* u = n/|n|, scaled by n's largest component first (no overflow or
 * underflow for any finite n); ANCF_ERR_INPUT ("the axis must not be zero"
 * or "... finite") otherwise. */
int ancf_unit_axis(const double n[3], double u[3], ancf_error *err);
/* Two unit vectors t1, t2 with (t1, t2, n/|n|) right-handed orthonormal. */
void ancf_perpendiculars(const double n[3], double t1[3], double t2[3]);

/* Appends the row U . V - c to R (ANCF_ERR_MEMORY if out of memory). */
int ancf_dot_add(ancf_dot_rows *R, const ancf_lvec *u, const ancf_lvec *v,
                 double c);
/* Appends the 3 rows p_a - p_b = 0 (b NULL: p_a - p_a0 = 0, ground). */
int ancf_dot_add_coincidence(ancf_dot_rows *R, const ancf_point_ref *a,
                             const ancf_point_ref *b);
/* Appends the rows that keep the side `at`'s frame fixed relative to the
 * side `to`'s (a rigid body's, or ground's): (R_at e_k) . (R_to e_k+1) = 0
 * for k = x, y, z with e the world axes at the reference state (3 rows,
 * full rank about the reference orientation). */
int ancf_dot_add_frame_lock(ancf_dot_rows *R, const ancf_point_ref *at,
                            const ancf_point_ref *to);
/* The distance between the reference positions of a and b (b NULL: 0). */
double ancf_point_gap(const ancf_point_ref *a, const ancf_point_ref *b);
/* Moves rows into c->data (rows is left empty) and sets c->nrows. */
int ancf_dot_rows_create(ancf_constraint *c, ancf_dot_rows *rows,
                         ancf_error *err);
void ancf_dot_rows_release(ancf_dot_rows *rows);
/* The end of a kind's build, after its inputs were checked: on rc ==
 * ANCF_OK moves rows into c (as ancf_dot_rows_create), else releases them
 * and fails with the message of rc from ancf_dot_add ("out of memory") or
 * ancf_lvec_difference ("too many blocks"). */
int ancf_dot_rows_finish(ancf_constraint *c, ancf_dot_rows *rows, int rc,
                         ancf_error *err);
/* free_data of the kinds built on dot rows */
void ancf_dot_rows_free(void *data);
/* The material point of the rigid body that `body` (a point of it) belongs
 * to which sits at x0 at the reference state: X = R0^T (x0 - r0). */
void ancf_point_on_body(const ancf_point_ref *body, const double x0[3],
                        ancf_point_ref *out);
void ancf_dot_residual(const ancf_constraint *c, const double *q, double t,
                       double *phi);
int ancf_dot_jacobian_nnz(const ancf_constraint *c);
void ancf_dot_jacobian_pattern(const ancf_constraint *c, int *rows,
                               int *coords);
void ancf_dot_jacobian(const ancf_constraint *c, const double *q, double t,
                       double *values);
void ancf_dot_time_derivatives(const ancf_constraint *c, const double *q,
                               double t, double *phi_t, double *phi_tt);
int ancf_dot_hessian_nnz(const ancf_constraint *c);
void ancf_dot_hessian_pattern(const ancf_constraint *c, int *rows, int *ci,
                              int *cj);
void ancf_dot_hessian(const ancf_constraint *c, const double *q, double t,
                      double *values);
/* The gradient of a . b for linear vectors a, b at q, as entries in the
 * order of ancf_lvec_dot_pattern (3 per block of a, then of b): shared
 * with kinds that are functions of such dot products (motor.c). */
int ancf_lvec_dot_nnz(const ancf_lvec *a, const ancf_lvec *b);
void ancf_lvec_dot_pattern(const ancf_lvec *a, const ancf_lvec *b,
                           int *coords);
void ancf_lvec_dot_gradient(const ancf_lvec *a, const ancf_lvec *b,
                            const double *q, double *values);
void ancf_lvec_value(const ancf_lvec *v, const double *q, double x[3]);
/* The (constant) Hessian of a . b: for every block pair (i of a, j of b)
 * and component k the entries (i+k, j+k) and (j+k, i+k), value w_i w_j. */
int ancf_lvec_dot_hessian_nnz(const ancf_lvec *a, const ancf_lvec *b);
void ancf_lvec_dot_hessian_pattern(const ancf_lvec *a, const ancf_lvec *b,
                                   int *ci, int *cj);
void ancf_lvec_dot_hessian(const ancf_lvec *a, const ancf_lvec *b,
                           double *values);

#endif
