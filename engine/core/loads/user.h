/* user.h - the user load type (user.c): forces computed by the program
 * that drives a run through the stepping interface (include/ancf/ancf.h,
 * ancf_sim_add_force). Not a case-file load: the registry does not list
 * it, the stepping interface (engine/api/sim.c) makes its loads. */
#ifndef ANCF_USER_LOAD_H
#define ANCF_USER_LOAD_H

#include "engine/base/status.h"
#include "engine/core/load.h"
#include "engine/core/scene.h"

/* the callback: include/ancf/ancf.h's ancf_user_force */
typedef int (*ancf_user_force_fn)(void *user, double t, const double *q,
                                  const double *v, double *Q,
                                  double *const *dQ_dq);

typedef struct ancf_user_forces ancf_user_forces;

/* Room for n forces on scene s (their scratch: Q, the node blocks). */
int ancf_user_forces_create(const ancf_scene *s, int n,
                            ancf_user_forces **out, ancf_error *err);
void ancf_user_forces_free(ancf_user_forces *F);
/* The velocities [ncoord] the callbacks see (NULL: zeros, statics). */
void ancf_user_forces_velocity(ancf_user_forces *F, const double *v);
/* Makes ld the load of callback f (ld->user points into F). */
void ancf_user_forces_add(ancf_user_forces *F, ancf_user_force_fn f,
                          void *user, ancf_load *ld);
/* 1 if a callback failed (returned non-zero, or a Q or dQ/dq that is
 * not finite): which (index), its code (0: not finite) and t. */
int ancf_user_forces_failed(const ancf_user_forces *F, int *index,
                            int *code, double *t);
/* The first failure as text ("the callback of user force 0
 * (ancf_sim_add_force) returned 1 at t = 0.5", "user force 0 ... gave a Q
 * that is not finite ..."), or "" if none. */
const char *ancf_user_forces_failure(const ancf_user_forces *F);
/* The load's size (value[0]) from its Q at (q, t), once at the start. */
int ancf_user_load_measure(ancf_load *ld, const ancf_scene *s,
                           const double *q, double t, ancf_error *err);

#endif
