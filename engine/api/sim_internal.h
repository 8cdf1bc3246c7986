/* sim_internal.h - the state of one ancf_sim (the stepping interface of
 * include/ancf/ancf.h), shared by the files that implement it: sim.c (load,
 * run on the solver's thread, step, read) and sim_forces.c (torques and
 * point forces on named bodies, as user forces). Not installed. */
#ifndef ANCF_SIM_INTERNAL_H
#define ANCF_SIM_INTERNAL_H

#include <pthread.h>
#include <stdatomic.h>

#include "engine/api/ancf.h"
/* the installed interface these files implement (its declarations are
 * checked against the definitions) */
#include "include/ancf/ancf.h"
#include "engine/core/loads/user.h"

enum sim_phase { SIM_LOADED, SIM_RUNNING, SIM_ENDED };

struct ancf_sim {
  ancf_case *c;
  ancf_error err;          /* the last failed call ("" if none)           */
  enum sim_phase phase;
  /* set before ancf_sim_init */
  ancf_user_force *force_fn;
  void **force_user;
  int nforces;
  /* the torques and point forces of sim_forces.c (each one of the user
   * forces above, its adapter's data): freed with the sim */
  struct sim_vector_force *vector_forces;
  ancf_step_callback step_fn;
  void *step_user;
  int write_output;
  char out_dir[ANCF_OUTPUT_DIR_MAX + 1];
  /* the run */
  const ancf_case *run_case; /* c, or view: starting at q_init          */
  ancf_case view;
  ancf_scene start;
  double *q_init;          /* initial_state: static, its converged state  */
  ancf_user_forces *forces;
  int lock_fd;
  ancf_output out;
  ancf_solver_io inner;    /* the output's io (write_output)              */
  ancf_solver_io io;       /* what the solver sees                        */
  double t_end;
  pthread_t thread;
  int thread_started;
  pthread_mutex_t mu;
  pthread_cond_t to_caller, to_solver;
  /* guarded by mu */
  int paused, resume, done;
  double target;           /* pause at the first step with t >= target    */
  int one_step;            /* pause at the next step                      */
  atomic_int stop;         /* ancf_sim_free: end the run                  */
  volatile sig_atomic_t interrupt; /* ancf_sim_interrupt: SIGINT           */
  /* solver thread only (read by the caller while it is paused) */
  int stopped_by_callback;
  double wall, resumed_at;
  /* the state of the last converged step */
  int have_state;
  double t;
  long step;
  double *q, *v, *lambda;  /* [ncoord], [ncoord], [nmultipliers]         */
  double *probe_scratch;   /* ancf_probe_values' (engine/output/probe.h)       */
  ancf_monitors mon;
  int have_mon;
  /* the outcome: status, message, counters */
  int rc;
  ancf_error run_err;
  ancf_run_stats stats;
};

/* sim.c: ANCF_OK if sim has a converged state to read and out is not
 * NULL, else the failure recorded (fn names the caller); a failure's
 * message recorded on sim. */
int ancf_sim_check_state(const ancf_sim *sim, const char *fn,
                         const void *out);
int ancf_sim_record_error(const ancf_sim *sim, int code, const char *message);

/* sim_guard.c: a callback calling back into its own sim. enter marks
 * this thread as running sim's callbacks (returns the mark before it, for
 * leave); check_reentry is ANCF_ERR_INPUT ("called from its own
 * callback", fn names the call) if this thread runs sim's callbacks. */
const ancf_sim *ancf_sim_enter_callbacks(const ancf_sim *sim);
void ancf_sim_leave_callbacks(const ancf_sim *before);
int ancf_sim_in_own_callback(const ancf_sim *sim);
int ancf_sim_check_reentry(const ancf_sim *sim, const char *fn);

/* Frees the torques' and point forces' adapters (sim_forces.c). */
void ancf_sim_vector_forces_free(ancf_sim *sim);

#endif
