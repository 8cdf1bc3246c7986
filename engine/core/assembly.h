/* assembly.h - global residual and sparse Jacobian of a model.
 *
 * The sparsity pattern (CSC, 64-bit indices to match SUNDIALS' sunindextype
 * and KLU's klu_l_*) is built once per scene from element connectivity over
 * the free coordinates; each element's dense block is scattered through a
 * precomputed map (element-local entry -> position in the value array, or -1
 * for an eliminated coordinate). The pattern never changes afterwards, so KLU
 * reuses its symbolic analysis for every factorization. No allocation happens
 * in the evaluation functions.
 *
 * Residual convention (statics): R(u, t) = F(q) - Q(q, t), q = expand(u), with
 * F the elastic force and Q the external load at load factor t.
 * Jacobian: dR/du = K(q) - dQ/dq (the load stiffness of end moments).
 */
#ifndef ANCF_ASSEMBLY_H
#define ANCF_ASSEMBLY_H

#include <stdint.h>

#include "engine/core/scene.h"
#include "engine/base/pool.h"
#include "engine/base/status.h"
#include "engine/base/timing.h"

/* The loops that may run on the pool's threads: the element forces and
 * Jacobians, and the edge couplings' (force_assembly.c). */
enum {
  ANCF_LOOP_ELEMENT_FORCES,
  ANCF_LOOP_ELEMENT_JACOBIANS,
  ANCF_LOOP_COUPLING_FORCES,
  ANCF_LOOP_COUPLING_JACOBIANS,
  ANCF_NLOOPS
};

/* The scratch of one thread's element evaluations, sized for the largest
 * element. */
typedef struct ancf_assembly_work {
  double *e, *f, *K, *fd_plus, *fd_minus;
  int bad; /* the first element (scene index) whose evaluation failed   */
} ancf_assembly_work;

typedef struct ancf_assembly {
  const ancf_scene *scene;
  int64_t n;         /* number of free coordinates                           */
  int64_t nnz;
  int64_t *colptr;   /* [n+1]                                                */
  int64_t *rowind;   /* [nnz]                                                */
  /* per element ndof*ndof positions or -1; only while the pattern is
   * built (NULL afterwards: the runs below replace it) */
  int64_t *element_map;
  int64_t *element_map_start; /* [nelements]                                  */
  /* the same map as runs of consecutive positions (a node's free
   * coordinates are consecutive rows of a column), for the scatter of
   * element matrices: run r adds K[run_k[r] .. + run_len[r]) to
   * values[run_pos[r] ..); element k owns runs run_start[k] .. [k+1] */
  int64_t *run_start;         /* [nelements + 1]                              */
  int64_t *run_pos;
  int32_t *run_k, *run_len;
  int64_t *node_diag_map;     /* per node, ncoord*ncoord positions or -1 (loads) */
  int64_t *node_diag_start;   /* [nnodes]                                     */
  /* generalized force at factor 1 of each constant (dead) load, [n] each
   * (load.h: constant_force; gravity), NULL for the others: integrated
   * once here */
  double **constant_force;    /* [nloads]                                     */
  /* the arrays the loads' sink writes into during one assembly (and the
   * vector a constant load is kept in while it is integrated) */
  double *R, *vals, *kept;
  /* work space, sized for the largest element */
  double *q, *e, *f, *K;
  /* summary.json "timings": assembly, element loops and (filled by the
   * LU wrapper, sparse.h) factorizations and solves */
  ancf_timings timings;
  /* solver.jacobian: finite_difference: element Jacobians by central
   * differences of the element forces */
  int jacobian_finite_difference;
  double *fd_length;          /* [nelements] element size, for the steps     */
  double *fd_plus, *fd_minus; /* [max ndof] scratch                          */
  /* solver.threads (ancf_assembly_set_threads): the element loops run on
   * the pool's threads in batches of elements, each element's result in
   * its own slot of chunk_f / chunk_K, scattered in element order after
   * the batch, so the sums are the same bits for any thread count.
   * work[0] is the scratch above (e, f, K, fd_plus, fd_minus). */
  ancf_pool *pool;
  ancf_assembly_work *work;   /* [nwork]: one per pool thread                */
  int nwork;
  double *chunk_f, *chunk_K;  /* [batch x max ndof], [batch x max ndof^2]    */
  /* whether the threads pay off, per loop (ANCF_LOOP_*): decided by
   * timing the loop's second call on one thread against its fourth on all
   * (the bits are the same either way; assembly.c,
   * ancf_assembly_threads_pay) */
  int tune_calls[ANCF_NLOOPS];
  double tune_serial[ANCF_NLOOPS];
  int use_threads[ANCF_NLOOPS]; /* -1: undecided                             */
  /* the edge couplings' loop on the pool's threads (force_assembly.c):
   * per thread the gathered coordinates, per slot of a batch Q and dQ/dq
   * (coupling_ncoord + its square doubles) */
  double *coupling_x, *coupling_chunk;
  int coupling_ncoord;
  /* the force elements (force_assembly.c): each block entry's position
   * (or -1), element f's entries from force_map_start[f]; scratch; the
   * full velocities of a dynamic evaluation and a zero vector (statics) */
  int64_t *force_map, *force_map_start;
  double *force_scratch, *force_zero, *v_full;
} ancf_assembly;

/* jacobian_finite_difference: element Jacobians by central differences of
 * the element forces instead of the elements' analytic ones. */
int ancf_assembly_create(const ancf_scene *s, int jacobian_finite_difference,
                         ancf_assembly **out, ancf_error *err);
void ancf_assembly_free(ancf_assembly *a);
/* The element loops on nthreads threads (1: on the caller's, the
 * default); the results are the same bits for any nthreads. */
int ancf_assembly_set_threads(ancf_assembly *a, int nthreads,
                              ancf_error *err);

/* Whether loop (ANCF_LOOP_*) over `items` items runs on the pool's
 * threads this call (never below min_items), and its time afterwards (the
 * tuning of the choice). */
int ancf_assembly_threads_pay(const ancf_assembly *a, int loop, int items,
                              int min_items);
void ancf_assembly_threads_timed(ancf_assembly *a, int loop, int items,
                                 int min_items, double seconds);

/* R[n] = F(q) - Q(q,t). On an element failure (degenerate state, NaN)
 * returns ANCF_ERR_SOLVE naming the element. */
int ancf_assembly_static_residual(ancf_assembly *a, const double *u, double t,
                                  double *R, ancf_error *err);
/* values[nnz] = dR/du in the pattern's order; R[n] also if R != NULL. */
int ancf_assembly_static_jacobian(ancf_assembly *a, const double *u, double t,
                                  double *values, double *R, ancf_error *err);

/* The same with the velocities w[n] of the free coordinates, for the
 * dynamic solvers: force elements (engine/core/force_element.h) depend on
 * them. damping (may be NULL) gets dR/dw on the stiffness pattern: the
 * force elements' -dQ/dv. The static forms above are these with w = 0 and
 * the force elements in their static form (dampers give nothing). */
int ancf_assembly_residual(ancf_assembly *a, const double *u, const double *w,
                           double t, double *R, ancf_error *err);
int ancf_assembly_jacobian(ancf_assembly *a, const double *u, const double *w,
                           double t, double *values, double *damping,
                           double *R, ancf_error *err);
/* 1 if a force element depends on the velocities (a damping matrix to
 * assemble). */
int ancf_assembly_velocity_dependent(const ancf_assembly *a);
/* The stored energy of the force elements (springs) at u. */
int ancf_assembly_force_energy(ancf_assembly *a, const double *u, double t,
                               double *V, ancf_error *err);

/* Element k's Jacobian K (and force f if not NULL) at the coordinates in
 * w->e by central differences of its force op (assembly_fd.c; the
 * assembly's solver.jacobian: finite_difference). 0, or -1 if the element
 * cannot be evaluated. */
int ancf_assembly_element_jacobian_fd(const ancf_assembly *a,
                                      ancf_assembly_work *w, int k,
                                      double *f, double *K);

/* The state of the force elements that have one (contact friction's
 * anchors, each pair's friction work): its size, a copy (for checkpoints),
 * setting it back, and its value at the start of a run at the full
 * coordinates q (ancf_assembly_create resets it at the scene's start). */
size_t ancf_assembly_state_count(const ancf_assembly *a);
void ancf_assembly_state_get(const ancf_assembly *a, double *out);
void ancf_assembly_state_set(ancf_assembly *a, const double *in);
void ancf_assembly_state_reset(ancf_assembly *a, const double *q);
/* After every accepted step (a time step at (u, w, t), a load step with w
 * NULL): updates that state and checks it (a contact penetration beyond
 * its limit: ANCF_ERR_SOLVE with what to change). */
int ancf_assembly_commit(ancf_assembly *a, const double *u, const double *w,
                         double t, ancf_error *err);
/* 1 if ancf_assembly_commit does something (contacts, or a force element
 * with a commit: friction state, a table's range), so that a solver that
 * can take its own steps (IDA) steps one at a time only then. */
int ancf_assembly_needs_commit(const ancf_assembly *a);
/* The work friction has dissipated since the start (all pairs). */
double ancf_assembly_dissipated(const ancf_assembly *a);

/* values[nnz] = the constant consistent mass matrix over free coordinates
 * (on the stiffness pattern). */
void ancf_assembly_mass(ancf_assembly *a, double *values);

/* Size of the applied loads (largest over t = 0 and 1): point forces,
 * moments / L_ref, edge loads, weights; 1 if there are none. For residual
 * scales and tolerances. */
double ancf_assembly_load_scale(const ancf_assembly *a, double L_ref);

/* Total strain energy at u. */
int ancf_assembly_strain_energy(ancf_assembly *a, const double *u, double *U,
                                ancf_error *err);

#endif
