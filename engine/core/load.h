/* load.h - the ops table behind which every load type lives.
 *
 * A load type is one file in engine/core/loads/ that fills one
 * ancf_load_type and is listed in loads/load_registry.c; the case loader
 * finds it by its case-file name (loads[].type), reads the keys of its
 * parameter table (engine/base/params.h) and calls its build op, which
 * makes one or more ancf_load (an edge load is one per element edge). The
 * assembly (assembly.c) evaluates them at the current state through an
 * ancf_load_sink: a type computes its generalized force Q (and, for loads
 * that depend on the state, dQ/dq) on one node's or one element's
 * coordinates and the sink scatters them, -Q into the residual
 * R = F - Q and -dQ/dq into the Jacobian.
 *
 * Loads are scaled by their time function: Q(q, t) = f(t) Q1(q), with
 * f = ramp (the load factor in statics, the time in dynamics).
 */
#ifndef ANCF_LOAD_H
#define ANCF_LOAD_H

#include "engine/base/params.h"
#include "engine/base/ramp.h"
#include "engine/base/status.h"

struct ancf_scene;

typedef struct ancf_load {
  const struct ancf_load_type *type;
  int node;          /* a node's load: its node, else -1                     */
  int body;          /* the body it acts on, or -1 for all                  */
  int element, edge; /* an element edge's load: element and local edge     */
  double value[3];   /* force, moment or acceleration vector (at factor 1)  */
  double moment[3];  /* a second vector (edge load: moment per length)      */
  ancf_ramp ramp;    /* f(t)                                                */
  void *user;        /* a user force's callback (loads/user.c), else NULL   */
  /* point_force at a material point (point.nblocks > 0; node -1): where
   * it acts, p = sum_j weight_j q[block_j ..] (engine/base/params.h) */
  ancf_point_ref point;
  int body_frame;    /* value is given in the rigid body's frame (torque
                        frame: body, point_force follow: body): a follower */
} ancf_load;

/* Where a load's contribution goes (the assembly fills it). Q and dQ are
 * the load's generalized force and its derivative, already scaled by f(t);
 * the assembly subtracts them from R and K over the free coordinates (or,
 * for constant_force, keeps Q). */
typedef struct ancf_load_sink {
  void *ctx;
  /* Q[0..n) on coordinates first .. first+n of node */
  void (*node_force)(void *ctx, int node, int first, int n, const double *Q);
  /* dQ (n x n, column-major) on those coordinates; NULL when only the
   * residual is assembled */
  void (*node_stiffness)(void *ctx, int node, int first, int n,
                         const double *dQ);
  /* Q[ndof] of element k; dQ[ndof^2] (NULL: residual only) */
  void (*element_force)(void *ctx, int k, const double *Q);
  void (*element_stiffness)(void *ctx, int k, const double *dQ);
  /* scratch of the largest element: e, Q [ndof], dQ [ndof^2] */
  double *e, *Q, *dQ;
} ancf_load_sink;

typedef struct ancf_load_type {
  const char *name;          /* loads[].type in the case file              */
  const ancf_param *params;  /* its keys, ends with a NULL key             */
  /* The loads this entry of the case stands for: calls emit(ctx, load) for
   * each (the ramp is copied by the caller). On a mistake returns
   * ANCF_ERR_INPUT with a message without position and *bad_param the
   * index of the parameter it is about (-1: the load as a whole). */
  int (*build)(const struct ancf_scene *s, const ancf_param_value *values,
               int (*emit)(void *ctx, const ancf_load *ld), void *ctx,
               int *bad_param, ancf_error *err);
  /* A dead load whose Q1 does not depend on q (gravity): its Q1 at factor
   * 1 through the sink, once, at assembly creation; the assembly keeps it
   * as a vector and applies f(t) Q1 (and counts -f Q1 . u as potential
   * energy, engine/solvers/dynamics.c). NULL otherwise. */
  int (*constant_force)(const ancf_load *ld, const struct ancf_scene *s,
                        ancf_load_sink *sink, ancf_error *err);
  /* Q(q) = factor Q1(q) and, if the sink wants it, dQ/dq, at the full
   * coordinate vector q. NULL for constant_force types. */
  int (*apply)(const ancf_load *ld, const struct ancf_scene *s,
               const double *q, double factor, double t, ancf_load_sink *sink,
               ancf_error *err);
  /* The size of the load at factor (a force: moments / L_ref, loads per
   * length * L_ref), for residual scales and tolerances; Q1 is the kept
   * vector over the free coordinates of a constant_force type, else NULL. */
  double (*size)(const ancf_load *ld, const struct ancf_scene *s,
                 double factor, double L_ref, const double *Q1);
  /* 1 if this load makes the tangent unsymmetric (a follower load) */
  int (*follower)(const ancf_load *ld);
} ancf_load_type;

/* Registry (loads/load_registry.c): the load types compiled in. */
const ancf_load_type *ancf_load_type_find(const char *name);
/* "point_force, end_moment, ..." into buf, for messages. */
void ancf_load_type_list(char *buf, int size);

#endif
