/* sim_guard.c - a callback that calls back into its own ancf_sim
 * (include/ancf/ancf.h: callbacks "must not call back into the same
 * ancf_sim").
 *
 * A step callback and a user force run on the sim's solver thread while
 * the caller waits inside ancf_sim_advance (sim.c); the user forces also
 * run once on the caller's thread inside ancf_sim_init (their size at the
 * reference configuration). A stepping call made from there would wait
 * for the solver thread that is making it: a deadlock. So each thread
 * that runs a sim's callbacks marks that sim (a thread-local pointer,
 * one per thread: independent sims in other threads are not affected, a
 * callback may still drive a different sim), and the stepping calls
 * (init, advance, step, finish, free) refuse it with ANCF_ERR_INPUT. The
 * getters stay allowed: the state they read is the published one. */
#include <stdio.h>

#include "engine/api/sim_internal.h"

/* the sim whose callbacks this thread is running (NULL: none) */
static _Thread_local const ancf_sim *running_callbacks_of;

const ancf_sim *ancf_sim_enter_callbacks(const ancf_sim *sim) {
  const ancf_sim *before = running_callbacks_of;
  running_callbacks_of = sim;
  return before;
}

void ancf_sim_leave_callbacks(const ancf_sim *before) {
  running_callbacks_of = before;
}

int ancf_sim_in_own_callback(const ancf_sim *sim) {
  return sim && running_callbacks_of == sim;
}

int ancf_sim_check_reentry(const ancf_sim *sim, const char *fn) {
  if (!ancf_sim_in_own_callback(sim))
    return ANCF_OK;
  char msg[512];
  snprintf(msg, sizeof msg,
           "%s: called from its own callback (a step callback or a user "
           "force of this sim): a callback must not call back into its "
           "simulation (it would wait for itself); use the t, q, v it is "
           "given, or return non-zero from the step callback to stop the "
           "run",
           fn);
  return ancf_sim_record_error(sim, ANCF_ERR_INPUT, msg);
}
