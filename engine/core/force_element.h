/* force_element.h - the ops table behind which every force element lives:
 * a force between points of bodies (or a point and ground) that depends on
 * the positions and the velocities, such as a spring-damper-actuator, a
 * rotational spring-damper about a revolute, a bushing, a torque motor.
 *
 * A force-element kind is one file in engine/core/forces/ that fills one
 * ancf_force_type and is listed in forces/force_registry.c; the case
 * loader finds it by its case-file name (force_elements[].type), reads the
 * keys of its parameter table (engine/base/params.h) and calls build.
 *
 * An element acts on the coordinates of a few nodes (fe->node, at most
 * ANCF_FORCE_MAX_NODES): x is their coordinates concatenated in that order,
 * v their velocities. It gives its generalized force Q(x, v, t), dQ/dx and
 * dQ/dv; the assembly (force_assembly.c) subtracts them from R = F - Q, the
 * stiffness and the velocity Jacobian, on blocks it adds to the sparsity
 * pattern for every pair of its nodes (so two bodies coupled only by a
 * spring still have their coupling in the iteration matrix).
 *
 * In statics v = 0 and `statics` is 1: dampers give nothing, actuators act
 * at their value at the load factor.
 */
#ifndef ANCF_FORCE_ELEMENT_H
#define ANCF_FORCE_ELEMENT_H

#include <stddef.h>

#include "engine/base/params.h"
#include "engine/base/status.h"

struct ancf_scene;

#define ANCF_FORCE_MAX_NODES 8
#define ANCF_FORCE_MAX_COORDS (ANCF_FORCE_MAX_NODES * 12)

typedef struct ancf_force_element {
  const struct ancf_force_type *type;
  char name[64];
  int nnodes;
  int node[ANCF_FORCE_MAX_NODES]; /* scene nodes whose coordinates x holds  */
  int ncoord;                     /* the length of x                        */
  void *data;                     /* the kind's own, freed by free_data     */
} ancf_force_element;

/* What an evaluation sees and fills. */
typedef struct ancf_force_eval {
  const double *x; /* [ncoord] coordinates of the element's nodes         */
  const double *v; /* [ncoord] their velocities (zeros in statics)         */
  double t;        /* the time, or the load factor in statics             */
  int statics;     /* 1 in statics: damping and rates act as zero          */
  double *Q;       /* out [ncoord]: the generalized force                   */
  double *K;       /* out [ncoord^2] dQ/dx, column-major, or NULL           */
  double *C;       /* out [ncoord^2] dQ/dv, column-major, or NULL           */
  /* out: when eval fails, why (a kind may fill it, why_size bytes; the
   * caller zeroes it); NULL: no room for a reason */
  char *why;
  size_t why_size;
} ancf_force_eval;

/* What summary.json and the `force_element` probe report of an element. */
typedef struct ancf_force_report {
  double force;      /* the scalar force (or torque) it transmits          */
  double elongation; /* elongation (or relative angle) of its law          */
  double rate;       /* d elongation / dt                                  */
  double power;      /* the power it delivers to the bodies, Q . v         */
  double energy;     /* its stored (potential) energy                      */
} ancf_force_report;

typedef struct ancf_force_type {
  const char *name;         /* force_elements[].type in the case file     */
  const ancf_param *params; /* its keys, ends with a NULL key             */
  /* Fills fe's nodes (ancf_force_add_point and friends) and fe->data from
   * the resolved parameters. On a mistake returns ANCF_ERR_INPUT with a
   * message without position and *bad_param the index of the parameter it
   * is about (-1: the element as a whole). */
  int (*build)(ancf_force_element *fe, const struct ancf_scene *s,
               const ancf_param_value *values, int *bad_param, ancf_error *err);
  void (*free_data)(void *data);
  /* Q, and K and C where not NULL (both zeroed by the caller). Returns
   * non-zero on a state it cannot evaluate (coincident points of a spring
   * with a direction, a value that is not finite). */
  int (*eval)(const ancf_force_element *fe, const ancf_force_eval *ev);
  /* Its force, elongation, rate, power and energy at (x, v, t). */
  int (*report)(const ancf_force_element *fe, const ancf_force_eval *ev,
                ancf_force_report *out);
  /* 1 if dQ/dx may be unsymmetric (dampers, follower torques, motors), so
   * CHOLMOD may not factor the iteration matrix. */
  int (*unsymmetric)(const ancf_force_element *fe);
  /* 1 if it depends on the velocities (dQ/dv not zero): a damping matrix
   * is assembled for the dynamic solvers (modal analysis ignores it, as it
   * ignores Rayleigh damping: its modes are the undamped ones). */
  int (*velocity_dependent)(const ancf_force_element *fe);
  /* Kinds with a state (the anchors of contact friction) or a check of
   * the accepted state; all may be NULL. commit: after every accepted step
   * (a time step, a load step) at its (x, v, t): updates the state, and
   * fails (ANCF_ERR_SOLVE, with what to change) on a state the run must
   * not go on from (bodies through each other). state_size/get/set: the
   * state as doubles, for checkpoints; state_reset: the state at the
   * start of a run at x. */
  int (*commit)(const ancf_force_element *fe, const ancf_force_eval *ev,
                ancf_error *err);
  int (*state_size)(const ancf_force_element *fe);
  void (*state_get)(const ancf_force_element *fe, double *out);
  void (*state_set)(const ancf_force_element *fe, const double *in);
  void (*state_reset)(const ancf_force_element *fe, const double *x);
} ancf_force_type;

/* Registry (forces/force_registry.c). */
const ancf_force_type *ancf_force_type_find(const char *name);
void ancf_force_type_list(char *buf, int size);

/* Adds the nodes of a material point to fe (those it does not hold yet)
 * and writes in *local the point with its blocks as offsets into x. Fails
 * when fe would hold more than ANCF_FORCE_MAX_NODES nodes. */
int ancf_force_add_point(ancf_force_element *fe, const struct ancf_scene *s,
                         const ancf_point_ref *point, ancf_point_ref *local,
                         ancf_error *err);
/* The offset in x of the first coordinate of scene node `node` (added if
 * fe does not hold it yet), or -1 if fe is full. */
int ancf_force_add_node(ancf_force_element *fe, const struct ancf_scene *s,
                        int node);

#endif
