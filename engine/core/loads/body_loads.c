/* body_loads.c - a torque on a rigid body and a force at a material point,
 * as generalized forces on natural and absolute nodal coordinates (see
 * body_loads.h for who uses them).
 *
 * Torque. A rigid body's frame a_1, a_2, a_3 (= a, b, c, the columns of
 * its rotation matrix A, elements/rigid.c) turns by the angle vector
 * delta theta with delta a_i = delta theta x a_i; for an orthonormal frame
 * this is inverted by
 *   delta theta = 1/2 sum_i a_i x delta a_i                           (1)
 * (sum_i a_i x (w x a_i) = sum_i (w |a_i|^2 - a_i (a_i . w)) = 3w - w).
 * The virtual work tau . delta theta = sum_i (1/2 tau x a_i) . delta a_i
 * gives
 *   Q_{a_i} = 1/2 tau x a_i,                                          (2)
 * which does no work on the non-rigid variations delta A = A S (S
 * symmetric: sum_ik S_ki tau . (a_i x a_k) = 0), so the normalisation
 * constraints (constraints/rigid_frame.c) take no part of it. With
 * [v]x the cross-product matrix ([v]x w = v x w):
 *   dead (tau = T):             dQ_{a_i}/da_k = 1/2 delta_ik [T]x      (3)
 *   follower (tau = sum_j T_j a_j):
 *                 dQ_{a_i}/da_k = 1/2 (delta_ik [tau]x - T_k [a_i]x)   (4)
 * (d(a_k x a_i)/da_k = -[a_i]x); both are unsymmetric in general.
 *
 * Point force. A material point's position is p = sum_j w_j q_j over its
 * 3-blocks q_j (engine/base/params.h), so a force F there does the work
 * F . delta p and
 *   Q_j = w_j F.                                                      (5)
 * A force following a rigid body, F = sum_k F_k a_k (F_k in the body's
 * frame), adds
 *   dQ_j/da_k = w_j F_k I3.                                           (6)
 */
#include "engine/core/loads/body_loads.h"

#include <string.h>

int ancf_rigid_body_node(const ancf_scene *s, int b) {
  const ancf_body *bd = &s->bodies[b];
  if (!(bd->type->kind & ANCF_ELEMENT_RIGID) || bd->nelements != 1)
    return -1;
  return s->element_nodes[s->element_node_start[bd->first_element]];
}

/* X (3 x 3, column-major, into a 9 x 9 column-major block at (row, col))
 * += scale [v]x */
static void add_cross_matrix(double *D, int row, int col, double scale,
                             const double v[3]) {
  /* [v]x = [[0, -v3, v2], [v3, 0, -v1], [-v2, v1, 0]] */
  double X[9] = {0, v[2], -v[1], -v[2], 0, v[0], v[1], -v[0], 0};
  for (int j = 0; j < 3; j++)
    for (int i = 0; i < 3; i++)
      D[(col + j) * 9 + row + i] += scale * X[j * 3 + i];
}

static void cross(const double u[3], const double v[3], double w[3]) {
  w[0] = u[1] * v[2] - u[2] * v[1];
  w[1] = u[2] * v[0] - u[0] * v[2];
  w[2] = u[0] * v[1] - u[1] * v[0];
}

void ancf_torque_apply(const ancf_scene *s, int node, const double *q,
                       const double T[3], int body_frame,
                       ancf_load_sink *sink) {
  const double *abc = q + s->node_offset[node] + 3; /* a_1, a_2, a_3 */
  double tau[3] = {T[0], T[1], T[2]}, Q[9];
  if (body_frame)
    for (int c = 0; c < 3; c++)
      tau[c] = T[0] * abc[c] + T[1] * abc[3 + c] + T[2] * abc[6 + c];
  for (int i = 0; i < 3; i++) { /* Eq. (2) */
    cross(tau, abc + 3 * i, Q + 3 * i);
    for (int c = 0; c < 3; c++)
      Q[3 * i + c] *= 0.5;
  }
  sink->node_force(sink->ctx, node, 3, 9, Q);
  if (!sink->node_stiffness)
    return;
  double dQ[81] = {0};
  for (int i = 0; i < 3; i++) {
    add_cross_matrix(dQ, 3 * i, 3 * i, 0.5, tau); /* Eqs. (3), (4) */
    for (int k = 0; body_frame && k < 3; k++)     /* Eq. (4) */
      add_cross_matrix(dQ, 3 * i, 3 * k, -0.5 * T[k], abc + 3 * i);
  }
  sink->node_stiffness(sink->ctx, node, 3, 9, dQ);
}

void ancf_point_force_apply(const ancf_scene *s, const ancf_point_ref *P,
                            const double *q, const double F[3],
                            int body_frame, ancf_load_sink *sink) {
  double Fw[3] = {F[0], F[1], F[2]};
  if (body_frame)
    for (int c = 0; c < 3; c++)
      Fw[c] = F[0] * q[P->frame + c] + F[1] * q[P->frame + 3 + c] +
              F[2] * q[P->frame + 6 + c];
  for (int j = 0; j < P->nblocks; j++) { /* Eq. (5) */
    int node = s->coord_node[P->block[j]];
    double Q[3] = {P->weight[j] * Fw[0], P->weight[j] * Fw[1],
                   P->weight[j] * Fw[2]};
    sink->node_force(sink->ctx, node, P->block[j] - s->node_offset[node], 3,
                     Q);
  }
  if (!body_frame || !sink->node_stiffness)
    return;
  /* Eq. (6): the point's blocks and its frame are one rigid node's */
  int node = s->coord_node[P->frame], off = s->node_offset[node];
  double dQ[144] = {0};
  for (int j = 0; j < P->nblocks; j++)
    for (int k = 0; k < 3; k++)
      for (int c = 0; c < 3; c++) {
        int row = P->block[j] - off + c, col = P->frame - off + 3 * k + c;
        dQ[col * 12 + row] += P->weight[j] * F[k];
      }
  sink->node_stiffness(sink->ctx, node, 0, 12, dQ);
}

int ancf_body_point(const ancf_scene *s, int b, int element,
                    const double xi[3], ancf_point_ref *P) {
  const ancf_body *bd = &s->bodies[b];
  const ancf_element_type *T = bd->type;
  memset(P, 0, sizeof *P);
  if (element < 0 || element >= bd->nelements || !T->material_point ||
      T->ndof / 3 > ANCF_POINT_MAX_BLOCKS)
    return ANCF_ERR_INPUT;
  /* element coordinates in [0, 1]^dim; a rigid body's are body-frame
   * coordinates */
  for (int d = 0; d < T->dim && !(T->kind & ANCF_ELEMENT_RIGID); d++)
    if (!(xi[d] >= 0.0 && xi[d] <= 1.0))
      return ANCF_ERR_INPUT;
  int e = bd->first_element + element, nb = 0;
  double S[ANCF_POINT_MAX_BLOCKS];
  if (T->material_point(ancf_scene_element_data(s, e), xi, S) != ANCF_OK)
    return ANCF_ERR_INPUT;
  for (int a = s->element_node_start[e]; a < s->element_node_start[e + 1];
       a++) {
    int node = s->element_nodes[a];
    for (int c = 0; c < s->node_ncoord[node]; c += 3, nb++) {
      P->block[nb] = s->node_offset[node] + c;
      P->weight[nb] = S[nb];
      for (int k = 0; k < 3; k++)
        P->p0[k] += S[nb] * s->q_ref[P->block[nb] + k];
    }
  }
  P->nblocks = nb;
  P->node = -1;
  P->body = b;
  P->frame = -1;
  if (T->kind & ANCF_ELEMENT_RIGID) { /* its point carries the frame */
    int node = s->element_nodes[s->element_node_start[e]];
    P->frame = s->node_offset[node] + 3;
    P->nframe = 3;
    for (int k = 0; k < 9; k++)
      P->frame0[k] = s->q_ref[P->frame + k];
  }
  return ANCF_OK;
}
