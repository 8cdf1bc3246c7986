/* ancf/ancf.h - the installed, public interface of libancf: flexible
 * multibody systems of gradient-deficient ANCF beams and shells (Liu, Tian,
 * Hu, Nonlinear Dyn 2012) described by YAML case files.
 *
 * This one header is all a program needs (it includes nothing of the
 * engine's own headers):
 *
 *     #include <ancf/ancf.h>
 *     cc prog.c $(pkg-config --cflags --libs ancf)        or, in CMake,
 *     find_package(ancf REQUIRED)  target_link_libraries(prog ancf::ancf)
 *
 * Two ways to use it:
 *   - ancf_run_file(): load, run and write a case's outputs, as `ancf run`.
 *   - An ancf_sim, the stepping interface: load a case (file or string,
 *     with `--set`-style overrides), add user forces and a per-step
 *     callback, initialise, advance to a time (or by one step), read the
 *     state (q, v, multipliers, probes, energies, timings), and free it.
 *
 * Conventions:
 *   - Every function that can fail returns an ancf_status (0 = ANCF_OK);
 *     the values are the exit codes of the `ancf` command. On failure the
 *     message (the same text the command prints: what, where in the case
 *     file as file:line:column, what to try) is in ancf_sim_error() or in
 *     the char buffer the call was given.
 *   - No global state: independent simulations may run in threads of one
 *     process; one ancf_sim must not be used by two threads at once.
 *     Callbacks run on a thread of the library (the solver's), while the
 *     caller's call into ancf_sim_advance() waits; they must not call back
 *     into the same ancf_sim to step it: ancf_sim_init, _advance, _step,
 *     _finish, the set-up calls and ancf_sim_free from a callback of the
 *     same sim (a step callback, or a user force, also the one call of
 *     each inside ancf_sim_init) return ANCF_ERR_INPUT, "called from its
 *     own callback" (ancf_sim_free then frees nothing and records that
 *     message); the getters (ancf_sim_get_q, _time, ...) may be called.
 *     A callback may drive a different ancf_sim.
 *   - Coordinates: q has ancf_sim_size(ANCF_SIZE_COORDINATES) entries, node
 *     by node: a beam node r, r_x (6), a shell node r, r_x, r_y (9), a
 *     rigid body's origin and its frame's three axes (12); `ancf check`
 *     and docs/case-format.md give the nodes of each body.
 */
#ifndef ANCF_PUBLIC_H
#define ANCF_PUBLIC_H

#include <signal.h>
#include <stddef.h>

#ifdef __cplusplus
extern "C" {
#endif

#define ANCF_VERSION_MAJOR 0
#define ANCF_VERSION_MINOR 2
#define ANCF_VERSION_PATCH 0
/* "0.2.0": the version of the library actually linked */
const char *ancf_version(void);

/* The names a case file may use for one category of kinds, comma-separated
 * into buf[size] ("beam, shell, rigid"), from the engine's registries:
 * category "element", "body", "joint", "load", "force_element",
 * "friction", "contact_primitive", "solver" or "probe"; NULL gives the
 * categories. Returns ANCF_OK, or ANCF_ERR_INPUT with the message in buf
 * for an unknown category. */
int ancf_kinds(const char *category, char *buf, int size);

#ifndef ANCF_STATUS_H /* the engine's status.h defines the same values */
enum ancf_status {
  ANCF_OK = 0,
  ANCF_ERR_SOLVE = 1,    /* a solve stopped; outputs hold every converged step */
  ANCF_ERR_INPUT = 2,    /* bad case file or argument: nothing was computed   */
  ANCF_ERR_COMPARE = 3,  /* a result out of tolerance                        */
  ANCF_ERR_IO = 4,       /* a file could not be written or read              */
  ANCF_ERR_MEMORY = 5,   /* allocation failed                                */
  ANCF_ERR_INTERNAL = 6  /* a bug of the library                             */
};
#endif

/* ---- one call: a case run as `ancf run CASE -o DIR --set ...` --------- */

/* Loads the case file at path with the overrides sets[0 .. nsets) ("a.b=v",
 * as --set), runs it, writes its outputs into out_dir (NULL: the case's
 * output.directory): probes.csv, summary.json, vtk/. message[size]
 * receives the error message (may be NULL). */
int ancf_run_file(const char *path, const char *const *sets, int nsets,
                  const char *out_dir, char *message, size_t size);

/* ancf_run_file that stops at the last converged step once *interrupt
 * becomes non-zero (a flag a signal handler or another thread sets; NULL:
 * never), as `ancf run` on SIGINT: the outputs are complete and valid,
 * summary.json says "interrupted", and the call returns ANCF_ERR_SOLVE. */
int ancf_run_file_interruptible(const char *path, const char *const *sets,
                                int nsets, const char *out_dir,
                                const volatile sig_atomic_t *interrupt,
                                char *message, size_t size);

/* ---- the stepping interface ------------------------------------------- */

typedef struct ancf_sim ancf_sim;

/* Loads and checks a case (file, or text[size] named name in messages)
 * with overrides. On failure *out is NULL and message holds why. */
int ancf_sim_load_file(const char *path, const char *const *sets, int nsets,
                       ancf_sim **out, char *message, size_t size);
int ancf_sim_load_string(const char *name, const char *text, size_t size_text,
                         const char *const *sets, int nsets, ancf_sim **out,
                         char *message, size_t size);
void ancf_sim_free(ancf_sim *sim);
/* Asks the run of sim to stop at its last converged step, as SIGINT stops
 * `ancf run`: the call into ancf_sim_init/advance/step/finish that is
 * waiting (or the next one) returns ANCF_ERR_SOLVE, the outputs of
 * ancf_sim_set_output are complete and summary.json says "interrupted".
 * The one call that may come from another thread while sim runs, or from
 * a signal handler (it only sets a flag); the run cannot be resumed. */
void ancf_sim_interrupt(ancf_sim *sim);
/* The message of the last failed call on sim ("" if none). */
const char *ancf_sim_error(const ancf_sim *sim);

enum ancf_size {
  ANCF_SIZE_COORDINATES, /* q, v                                    */
  ANCF_SIZE_FREE,        /* coordinates not fixed by a condition    */
  ANCF_SIZE_MULTIPLIERS, /* joint rows (Lagrange multipliers)       */
  ANCF_SIZE_NODES,
  ANCF_SIZE_ELEMENTS,
  ANCF_SIZE_BODIES,
  ANCF_SIZE_PROBES,
  ANCF_SIZE_FORCE_ELEMENTS, /* the case's force_elements              */
  ANCF_SIZE_CONTACTS        /* the case's contact pairs                */
};
int ancf_sim_size(const ancf_sim *sim, enum ancf_size what);
/* The solver's name ("static", "generalized_alpha", "ida") and 1 if it is
 * a dynamic one (t is time; else t is the load factor). */
const char *ancf_sim_solver(const ancf_sim *sim);
int ancf_sim_is_dynamic(const ancf_sim *sim);
/* Node k's first coordinate in q and its count (6, 9 or 12); -1 if k is
 * out of range. */
int ancf_sim_node_offset(const ancf_sim *sim, int node, int *count);
/* Probe i's name (NULL out of range). */
const char *ancf_sim_probe_name(const ancf_sim *sim, int i);

/* A force the user computes: Q[ncoord] (zeroed before the call) at time
 * (or load factor) t and coordinates q[ncoord], v[ncoord] (v = 0 in
 * statics). If dQ_dq is not NULL the callback may fill the node blocks of
 * dQ/dq: dQ_dq[node] points to a count x count column-major block of node
 * `node` (count from ancf_sim_node_offset), zeroed before the call;
 * coupling between nodes is not part of the iteration matrix (the
 * residual stays exact, Newton may need more iterations). Returns 0, or
 * non-zero to stop the run (ANCF_ERR_SOLVE, "user force failed: the
 * callback of user force N ... returned ..."); a Q or dQ_dq block with a
 * NaN or Inf stops it the same way ("user force N ... gave a Q that is
 * not finite"), N its index of addition (from 0). With
 * ancf_sim_set_output the summary.json says "status": "failed".
 * v is that of the last converged step (the force is explicit in v). Q
 * acts at factor 1 (t is given: scale by it for a ramp); it is also
 * called once by ancf_sim_init at the reference configuration (t = 1 in
 * statics, 0 in dynamics) for the residual's scale. */
typedef int (*ancf_user_force)(void *user, double t, const double *q,
                               const double *v, double *Q,
                               double *const *dQ_dq);
/* Adds a user force (before ancf_sim_init; several may be added). */
int ancf_sim_add_force(ancf_sim *sim, ancf_user_force f, void *user);

/* Torques and forces on named bodies and points, computed by the user:
 * the callback returns the vector out[3] (zeroed before the call) at time
 * (or load factor) t, coordinates q[ncoord] and velocities v[ncoord] (as
 * for ancf_user_force: v of the last converged step, 0 in statics; also
 * called once by ancf_sim_init at the reference configuration); returns 0,
 * or non-zero to stop the run ("user force failed"). The library turns
 * the vector into the generalized force (the torque Q_{a_i} = 1/2 tau x
 * a_i on a rigid body's frame; a force w_j F on the shape-function blocks
 * of a point) and adds its derivative dQ/dq at the given vector (the
 * vector's own dependence on q is the caller's and is left out of the
 * iteration matrix: the residual stays exact, Newton may need more
 * iterations). Each is one user force (ancf_sim_add_force's index in
 * messages). Before ancf_sim_init; several may be added. */
typedef int (*ancf_user_vector)(void *user, double t, const double *q,
                                const double *v, double out[3]);
/* The frame a vector is given in: the world's axes, or the rigid body's
 * (a, b, c: the vector turns with the body, a follower). */
enum ancf_frame { ANCF_FRAME_WORLD = 0, ANCF_FRAME_BODY = 1 };
/* A torque on the rigid body named body. A beam or shell body is refused
 * (a gradient-deficient beam has no rotation about its tangent; weld it
 * to a rigid body, or use the case file's end_moment). */
int ancf_sim_add_torque(ancf_sim *sim, const char *body,
                        enum ancf_frame frame, ancf_user_vector f,
                        void *user);
/* A force at a material point of the body named body: element < 0, a
 * rigid body's point of body-frame coordinates xi[0..2] (its `local`);
 * element >= 0, the point xi[0] (a beam) or (xi[0], xi[1]) (a shell), in
 * [0, 1], of that element of the body (its index within the body).
 * ANCF_FRAME_BODY: a rigid body's point only. */
int ancf_sim_add_point_force(ancf_sim *sim, const char *body, int element,
                             const double xi[3], enum ancf_frame frame,
                             ancf_user_vector f, void *user);

/* Called after every converged step the solver reports (a load
 * increment; in dynamics the steps at solver.output_interval) with
 * its time or load factor and state; returns 0, or non-zero to stop the
 * run there (ancf_sim_advance then returns ANCF_OK with
 * ancf_sim_finished() = 1). */
typedef int (*ancf_step_callback)(void *user, long step, double t,
                                  const double *q, const double *v);
int ancf_sim_set_step_callback(ancf_sim *sim, ancf_step_callback f,
                               void *user);

/* Write the case's outputs (probes.csv, summary.json, vtk/) into dir
 * (NULL: output.directory) while stepping; default: no files. Before
 * ancf_sim_init. */
int ancf_sim_set_output(ancf_sim *sim, const char *dir);

/* Sets the run up (initial state, including an initial_state: static
 * solve); t is then the start. Once. If it fails (a user force failing at
 * the reference configuration, the static solve), every later
 * ancf_sim_advance, _step and _finish returns the same status and
 * message (ancf_sim_finished() = 1, no state to read); with
 * ancf_sim_set_output the directory's summary.json says "failed" and
 * why. */
int ancf_sim_init(ancf_sim *sim);
/* Runs until the time (load factor) t_target is reached or passed by a
 * converged step (the solver's own steps: generalized-alpha's fixed h,
 * IDA's adaptive steps, load increments), or the solver's t_end. The
 * state is then that of the last converged step (ancf_sim_time). */
int ancf_sim_advance(ancf_sim *sim, double t_target);
/* One converged step. */
int ancf_sim_step(ancf_sim *sim);
/* Runs to the end (solver.t_end, or load factor 1). */
int ancf_sim_finish(ancf_sim *sim);
/* 1 once the run reached its end (or a step callback stopped it). */
int ancf_sim_finished(const ancf_sim *sim);

/* The state of the last converged step. */
double ancf_sim_time(const ancf_sim *sim);
long ancf_sim_steps(const ancf_sim *sim);
/* Copies into out[n] (n must be the size): q, v [COORDINATES],
 * multipliers [MULTIPLIERS] (the joint forces' Lagrange multipliers). */
int ancf_sim_get_q(const ancf_sim *sim, double *out, int n);
int ancf_sim_get_v(const ancf_sim *sim, double *out, int n);
int ancf_sim_get_multipliers(const ancf_sim *sim, double *out, int n);
/* Probe i's values (out[6]): a position probe's x, y, z, ux, uy, uz; a
 * tangent's or a normal's unit vector, a reaction's force, in out[0..2]
 * (out[3..5] = 0); the kinds in docs/case-format.md, "probes". */
int ancf_sim_get_probe(const ancf_sim *sim, int i, double out[6]);

/* Dynamic runs only (a static solver: ANCF_ERR_INPUT). */
typedef struct ancf_energies {
  double kinetic, strain, gravity, total; /* total = kinetic+strain+gravity */
  double constraint_position;             /* max |Phi|                      */
  double constraint_velocity;             /* max |Phi_q v + Phi_t|          */
} ancf_energies;
int ancf_sim_get_energies(const ancf_sim *sim, ancf_energies *out);

/* Force element i (0 .. ANCF_SIZE_FORCE_ELEMENTS - 1; docs/case-format.md,
 * "force_elements") at the current state: its force (a torque for the
 * rotational kinds), elongation (or angle), its rate, the power it
 * delivers to the bodies and its stored energy. */
typedef struct ancf_force_element_info {
  double force, elongation, rate, power, energy;
} ancf_force_element_info;
const char *ancf_sim_force_element_name(const ancf_sim *sim, int i);
int ancf_sim_get_force_element(const ancf_sim *sim, int i,
                               ancf_force_element_info *out);

/* Contact pair i (0 .. ANCF_SIZE_CONTACTS - 1; docs/contact.md) at the
 * current state: the points in contact, the largest penetration, the
 * total normal and friction force on its bodies (world frame), its
 * penalty (and bristle) energy, and the work its friction has dissipated
 * since the start. */
typedef struct ancf_contact_info {
  int active_points;
  double penetration;
  double normal_force[3], friction_force[3];
  double energy, dissipated;
} ancf_contact_info;
const char *ancf_sim_contact_name(const ancf_sim *sim, int i);
int ancf_sim_get_contact(const ancf_sim *sim, int i, ancf_contact_info *out);

/* The assembly, factor and solve seconds are known once the run ended. */
typedef struct ancf_sim_timings {
  double wall_seconds;   /* in the solver so far                           */
  long newton_iterations, jacobian_evaluations, residual_evaluations;
  long factorizations, failed_steps;
  double assembly_seconds, factor_seconds, solve_seconds;
} ancf_sim_timings;
int ancf_sim_get_timings(const ancf_sim *sim, ancf_sim_timings *out);

#ifdef __cplusplus
}
#endif

#endif
