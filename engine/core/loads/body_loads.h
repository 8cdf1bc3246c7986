/* body_loads.h - the generalized forces of a torque on a rigid body and of
 * a force at a material point (dead, or following a rigid body's frame),
 * with their derivatives dQ/dq, through an ancf_load_sink (load.h). Shared
 * by the case-file load types (torque.c, point_force.c) and the stepping
 * interface's torques and point forces (engine/api/sim_forces.c), so that
 * both compute the same Q; the equations are in body_loads.c. */
#ifndef ANCF_BODY_LOADS_H
#define ANCF_BODY_LOADS_H

#include "engine/base/params.h"
#include "engine/core/load.h"
#include "engine/core/scene.h"

/* The node of rigid body b (its one node of 12 coordinates r, a, b, c), or
 * -1 if b is not a rigid body (a beam or a shell). */
int ancf_rigid_body_node(const ancf_scene *s, int b);

/* The torque T [3] on the rigid node `node` at the coordinates q [ncoord]:
 * tau = T (body_frame 0, a dead torque) or tau = sum_j T_j a_j (1, T in
 * the body's frame, a follower). Q on a, b, c and, if the sink has
 * node_stiffness, dQ/d(a, b, c). */
void ancf_torque_apply(const ancf_scene *s, int node, const double *q,
                       const double T[3], int body_frame,
                       ancf_load_sink *sink);

/* The force F [3] at the material point P at the coordinates q [ncoord]:
 * F in the world (body_frame 0, dead: Q_j = w_j F on the point's 3-blocks,
 * no stiffness), or in the frame P carries (body_frame 1, P of a rigid
 * body, nframe 3: F_world = sum_k F_k a_k, a follower, with dQ/dq). */
void ancf_point_force_apply(const ancf_scene *s, const ancf_point_ref *P,
                            const double *q, const double F[3],
                            int body_frame, ancf_load_sink *sink);

/* P <- the material point of body b at xi [3]: a rigid body's body-frame
 * coordinates (element 0), or the element-local coordinates (xi[0], and
 * xi[1] for a shell, in [0, 1]) of element `element` of a beam or shell.
 * ANCF_ERR_INPUT (no message) if element or xi is out of range. */
int ancf_body_point(const ancf_scene *s, int b, int element,
                    const double xi[3], ancf_point_ref *P);

#endif
