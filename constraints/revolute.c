/* revolute.c - revolute joint: the point `at` stays on the point `to` (or
 * at its reference position, ground) and the two sides turn relative to
 * each other about one axis only. The axis n is given in world coordinates
 * at the reference state and is fixed in both sides from then on.
 *
 * Rows (dot products of vectors linear in q, dot_rows.c):
 *   3 position rows       p_at - p_to = 0;
 *   between two frames (rigid bodies, or a rigid body and ground):
 *   2 axis rows           (R_at n0) . (R_to t1) = 0, (R_at n0) . (R_to t2) = 0
 *                         with t1, t2 perpendicular to n at the reference:
 *                         the axis fixed in `at` stays parallel to the
 *                         axis fixed in `to` (5 rows: one rotation left);
 *   a beam node and a frame:
 *   1 axis row            r_x . (R n0) = 0: the beam's tangent turns in
 *                         the plane normal to the axis (the gradient-
 *                         deficient beam has no rotation about its own
 *                         tangent, so this leaves exactly the rotation
 *                         about n; r_x must be normal to n at the
 *                         reference); 4 rows.
 * For a rigid body R maps body-frame vectors (u = R0^T d) to u1 a + u2 b +
 * u3 c, so every row is bilinear in the coordinates: Phi_q is linear in q
 * and the Hessian constant (linear altogether when `to` is ground). A
 * shell node is refused (its edge rotation is the hinge kind), as are two
 * beam nodes (no frame carries the axis).
 *
 * The joint keeps its sides and axis (after the rows in its data, which
 * dot_rows.c reads as an ancf_dot_rows) for the force elements that act
 * about its rotation (ancf_constraint_rotation_axis, constraint.h).
 *
 * Case file: {type: revolute, at: POINT, to: ground | POINT, axis: [x, y,
 * z]}. */
#include <math.h>
#include <stddef.h>
#include <stdlib.h>

#include "constraints/constraint.h"

extern const ancf_constraint_type ancf_revolute_joint; /* below */

/* The rows first: the ancf_dot_* ops read c->data as an ancf_dot_rows (a
 * pointer to a struct points to its first member, C11 6.7.2.1). */
typedef struct revolute_data {
  ancf_dot_rows rows;
  int pairing;            /* REV_FRAMES, REV_BEAM_AT or REV_BEAM_TO        */
  ancf_point_ref at, to;  /* the sides as given; to.nblocks 0: ground      */
  double axis[3];         /* world, at the reference state                 */
} revolute_data;

static void revolute_free(void *data) {
  revolute_data *D = data;
  if (D)
    ancf_dot_rows_release(&D->rows);
  free(D);
}

enum { REV_AT, REV_TO, REV_AXIS };
static const ancf_param revolute_params[] = {
    {"at", ANCF_PARAM_POINT, 1},
    {"to", ANCF_PARAM_POINT_OR_GROUND, 1},
    {"axis", ANCF_PARAM_VECTOR, 1},
    {NULL, 0, 0}};

/* A side that carries a frame: a rigid body (its points), or ground. */
static int is_frame(const ancf_point_ref *P) { return !P || P->nframe == 3; }

/* A beam node's tangent must be normal to the axis at the reference. */
static int beam_normal_to_axis(const ancf_point_ref *node, const double n[3],
                               int *bad, int node_param, ancf_error *err) {
  const double *g = node->frame0;
  double gn = g[0] * n[0] + g[1] * n[1] + g[2] * n[2];
  double lg = sqrt(g[0] * g[0] + g[1] * g[1] + g[2] * g[2]);
  double ln = sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
  if (fabs(gn) <= 1e-9 * lg * ln)
    return ANCF_OK;
  *bad = node_param;
  return ancf_fail(err, ANCF_ERR_INPUT,
                   "the beam's tangent r_x at node %d must be normal to the "
                   "joint's axis at the reference state (r_x . n = %.3g "
                   "|r_x| |n|): the beam turns in the plane normal to the "
                   "axis",
                   node->node, gn / (lg * ln));
}

/* Which pairing of sides (revolute.c header), or a refusal. */
enum { REV_FRAMES, REV_BEAM_AT, REV_BEAM_TO };
static int revolute_pairing(const ancf_point_ref *at, const ancf_point_ref *to,
                            const double *n, int *pairing, int *bad,
                            ancf_error *err) {
  if (is_frame(at) && is_frame(to)) {
    *pairing = REV_FRAMES;
    return ANCF_OK;
  }
  if (at->nframe == 1 && is_frame(to)) {
    *pairing = REV_BEAM_AT;
    return beam_normal_to_axis(at, n, bad, REV_AT, err);
  }
  if (to && to->nframe == 1 && is_frame(at)) {
    *pairing = REV_BEAM_TO;
    return beam_normal_to_axis(to, n, bad, REV_TO, err);
  }
  const ancf_point_ref *odd = is_frame(at) ? to : at;
  *bad = odd == at ? REV_AT : REV_TO;
  return ancf_fail(err, ANCF_ERR_INPUT,
                   "a revolute joint joins rigid bodies, ground or a beam "
                   "node to a rigid body or ground; this side is %s",
                   odd->nframe == 2   ? "a shell node (a rotation about a "
                                        "shell edge is the hinge joint)"
                   : odd->nframe == 1 ? "a beam node, as is the other (no "
                                        "frame carries the axis)"
                   : odd->node >= 0   ? "a node without gradients (a "
                                        "truss's: it carries no directions; "
                                        "a spherical joint holds it)"
                                      : "a point inside an element (it "
                                        "carries no directions)");
}

static int revolute_rows(ancf_dot_rows *R, const ancf_point_ref *at,
                         const ancf_point_ref *to, const double *n,
                         int pairing) {
  ancf_lvec u, w;
  ANCF_CALL(ancf_dot_add_coincidence(R, at, to));
  if (pairing == REV_FRAMES) {
    double t[2][3];
    ancf_perpendiculars(n, t[0], t[1]);
    ancf_lvec_direction(&u, at, n);
    for (int k = 0; k < 2; k++) {
      ancf_lvec_direction(&w, to, t[k]);
      ANCF_CALL(ancf_dot_add(R, &u, &w, 0.0));
    }
    return ANCF_OK;
  }
  /* the beam node's r_x . (R n0) = 0 */
  const ancf_point_ref *node = pairing == REV_BEAM_AT ? at : to;
  const ancf_point_ref *frame = pairing == REV_BEAM_AT ? to : at;
  ancf_lvec_carried(&u, node, 0);
  ancf_lvec_direction(&w, frame, n);
  return ancf_dot_add(R, &u, &w, 0.0);
}

static int revolute_build(ancf_constraint *c, const ancf_constraint_args *a,
                          int *bad, ancf_error *err) {
  const ancf_param_value *v = a->values;
  const ancf_point_ref *at = &v[REV_AT].point;
  const ancf_point_ref *to = v[REV_TO].npoints ? &v[REV_TO].point : NULL;
  double n[3];
  int pairing = REV_FRAMES;
  int axis_rc = ancf_unit_axis(v[REV_AXIS].numbers, n, err);
  if (axis_rc != ANCF_OK) {
    *bad = REV_AXIS;
    return axis_rc;
  }
  if (to && to->body == at->body) {
    *bad = REV_TO;
    return ancf_fail(err, ANCF_ERR_INPUT,
                     "a revolute joint joins two bodies (or a body and "
                     "ground), not a body to itself");
  }
  if (ancf_point_gap(at, to) > a->tolerance) {
    *bad = REV_TO;
    return ancf_fail(err, ANCF_ERR_INPUT,
                     "the two points are %g apart at the reference state; "
                     "a revolute joint needs them to coincide",
                     ancf_point_gap(at, to));
  }
  ANCF_CALL(revolute_pairing(at, to, n, &pairing, bad, err));
  ancf_dot_rows R = {0};
  int rc = revolute_rows(&R, at, to, n, pairing);
  revolute_data *D = rc == ANCF_OK ? calloc(1, sizeof *D) : NULL;
  if (!D) /* releases R and says why */
    return ancf_dot_rows_finish(c, &R, rc == ANCF_OK ? ANCF_ERR_MEMORY : rc,
                                err);
  D->rows = R;
  D->pairing = pairing;
  D->at = *at;
  if (to)
    D->to = *to;
  for (int k = 0; k < 3; k++)
    D->axis[k] = n[k];
  c->nrows = R.nrows;
  c->data = D;
  return ANCF_OK;
}

int ancf_constraint_rotation_axis(const ancf_constraint *c, ancf_point_ref *at,
                                  ancf_point_ref *to, double axis[3],
                                  ancf_error *err) {
  if (c->type != &ancf_revolute_joint)
    return ancf_fail(err, ANCF_ERR_INPUT,
                     "joint '%s' is a %s joint; this acts about the axis of "
                     "a revolute joint",
                     c->name, c->type->name);
  const revolute_data *D = c->data;
  if (D->pairing != REV_FRAMES)
    return ancf_fail(err, ANCF_ERR_INPUT,
                     "revolute joint '%s' joins a beam node; this acts about "
                     "a revolute between two rigid bodies or a rigid body "
                     "and ground (weld the beam to a rigid hub)",
                     c->name);
  *at = D->at;
  *to = D->to;
  for (int k = 0; k < 3; k++)
    axis[k] = D->axis[k];
  return ANCF_OK;
}

const ancf_constraint_type ancf_revolute_joint = {
    .name = "revolute",
    .linear = 0,
    .params = revolute_params,
    .build = revolute_build,
    .free_data = revolute_free,
    .residual = ancf_dot_residual,
    .jacobian_nnz = ancf_dot_jacobian_nnz,
    .jacobian_pattern = ancf_dot_jacobian_pattern,
    .jacobian = ancf_dot_jacobian,
    .time_derivatives = ancf_dot_time_derivatives,
    .hessian_nnz = ancf_dot_hessian_nnz,
    .hessian_pattern = ancf_dot_hessian_pattern,
    .hessian = ancf_dot_hessian};
