"""The C interface of libancf (include/ancf/ancf.h) through cffi's ABI mode.

The declarations below are copied by hand from include/ancf/ancf.h (ABI
mode reads no header and needs no compiler); keep them in step with it.
ABI mode cannot check struct layouts, so the library's version is checked
at import: a library of another major.minor version is refused rather than
read with the wrong layout.
"""
import ctypes.util
import os

import cffi

#: the header version these declarations were copied from
HEADER_VERSION = (0, 2)

CDEF = """
const char *ancf_version(void);
int ancf_kinds(const char *category, char *buf, int size);

enum ancf_status {
  ANCF_OK = 0, ANCF_ERR_SOLVE = 1, ANCF_ERR_INPUT = 2, ANCF_ERR_COMPARE = 3,
  ANCF_ERR_IO = 4, ANCF_ERR_MEMORY = 5, ANCF_ERR_INTERNAL = 6
};

int ancf_run_file(const char *path, const char *const *sets, int nsets,
                  const char *out_dir, char *message, size_t size);
typedef int sig_atomic_t;     /* glibc's and musl's; cffi has no such type */
int ancf_run_file_interruptible(const char *path, const char *const *sets,
                                int nsets, const char *out_dir,
                                const volatile sig_atomic_t *interrupt,
                                char *message, size_t size);

typedef struct ancf_sim ancf_sim;
int ancf_sim_load_file(const char *path, const char *const *sets, int nsets,
                       ancf_sim **out, char *message, size_t size);
int ancf_sim_load_string(const char *name, const char *text, size_t size_text,
                         const char *const *sets, int nsets, ancf_sim **out,
                         char *message, size_t size);
void ancf_sim_free(ancf_sim *sim);
void ancf_sim_interrupt(ancf_sim *sim);
const char *ancf_sim_error(const ancf_sim *sim);

enum ancf_size {
  ANCF_SIZE_COORDINATES, ANCF_SIZE_FREE, ANCF_SIZE_MULTIPLIERS,
  ANCF_SIZE_NODES, ANCF_SIZE_ELEMENTS, ANCF_SIZE_BODIES, ANCF_SIZE_PROBES,
  ANCF_SIZE_FORCE_ELEMENTS, ANCF_SIZE_CONTACTS
};
int ancf_sim_size(const ancf_sim *sim, enum ancf_size what);
const char *ancf_sim_solver(const ancf_sim *sim);
int ancf_sim_is_dynamic(const ancf_sim *sim);
int ancf_sim_node_offset(const ancf_sim *sim, int node, int *count);
const char *ancf_sim_probe_name(const ancf_sim *sim, int i);

typedef int (*ancf_user_force)(void *user, double t, const double *q,
                               const double *v, double *Q,
                               double *const *dQ_dq);
int ancf_sim_add_force(ancf_sim *sim, ancf_user_force f, void *user);
typedef int (*ancf_user_vector)(void *user, double t, const double *q,
                                const double *v, double out[3]);
enum ancf_frame { ANCF_FRAME_WORLD = 0, ANCF_FRAME_BODY = 1 };
int ancf_sim_add_torque(ancf_sim *sim, const char *body,
                        enum ancf_frame frame, ancf_user_vector f,
                        void *user);
int ancf_sim_add_point_force(ancf_sim *sim, const char *body, int element,
                             const double xi[3], enum ancf_frame frame,
                             ancf_user_vector f, void *user);
typedef int (*ancf_step_callback)(void *user, long step, double t,
                                  const double *q, const double *v);
int ancf_sim_set_step_callback(ancf_sim *sim, ancf_step_callback f,
                               void *user);
int ancf_sim_set_output(ancf_sim *sim, const char *dir);

int ancf_sim_init(ancf_sim *sim);
int ancf_sim_advance(ancf_sim *sim, double t_target);
int ancf_sim_step(ancf_sim *sim);
int ancf_sim_finish(ancf_sim *sim);
int ancf_sim_finished(const ancf_sim *sim);

double ancf_sim_time(const ancf_sim *sim);
long ancf_sim_steps(const ancf_sim *sim);
int ancf_sim_get_q(const ancf_sim *sim, double *out, int n);
int ancf_sim_get_v(const ancf_sim *sim, double *out, int n);
int ancf_sim_get_multipliers(const ancf_sim *sim, double *out, int n);
int ancf_sim_get_probe(const ancf_sim *sim, int i, double out[6]);

typedef struct ancf_energies {
  double kinetic, strain, gravity, total;
  double constraint_position;
  double constraint_velocity;
} ancf_energies;
int ancf_sim_get_energies(const ancf_sim *sim, ancf_energies *out);

typedef struct ancf_force_element_info {
  double force, elongation, rate, power, energy;
} ancf_force_element_info;
const char *ancf_sim_force_element_name(const ancf_sim *sim, int i);
int ancf_sim_get_force_element(const ancf_sim *sim, int i,
                               ancf_force_element_info *out);

typedef struct ancf_contact_info {
  int active_points;
  double penetration;
  double normal_force[3], friction_force[3];
  double energy, dissipated;
} ancf_contact_info;
const char *ancf_sim_contact_name(const ancf_sim *sim, int i);
int ancf_sim_get_contact(const ancf_sim *sim, int i, ancf_contact_info *out);

typedef struct ancf_sim_timings {
  double wall_seconds;
  long newton_iterations, jacobian_evaluations, residual_evaluations;
  long factorizations, failed_steps;
  double assembly_seconds, factor_seconds, solve_seconds;
} ancf_sim_timings;
int ancf_sim_get_timings(const ancf_sim *sim, ancf_sim_timings *out);
"""

ffi = cffi.FFI()
ffi.cdef(CDEF)


def _installed_library():
    """The path _config.py was given at installation (None in a source tree)."""
    try:
        from . import _config
    except ImportError:
        return None
    return getattr(_config, "LIBRARY", None)


def find_library():
    """The libancf.so to load, with where it was found, or (None, tried).

    Order: ANCF_LIBRARY (explicit choice wins, e.g. a build tree), the path
    recorded at installation, then the system's library search path.
    """
    tried = []
    env = os.environ.get("ANCF_LIBRARY")
    if env:
        return env, "ANCF_LIBRARY"
    tried.append("ANCF_LIBRARY is not set")
    installed = _installed_library()
    if installed and os.path.exists(installed):
        return installed, "ancf/_config.py"
    tried.append("ancf/_config.py: " + (
        "%s does not exist" % installed if installed else "no path recorded"))
    system = ctypes.util.find_library("ancf")
    if system:
        return system, "ctypes.util.find_library('ancf')"
    tried.append("ctypes.util.find_library('ancf') found nothing")
    return None, tried


def _load():
    path, where = find_library()
    if path is None:
        raise ImportError(
            "ancf: cannot find the shared library libancf.so (%s). Set "
            "ANCF_LIBRARY=/path/to/libancf.so (in a build tree: "
            "build/libancf.so, built by `cmake --build build`), or install "
            "the package with `cmake -DANCF_PYTHON=ON` and `cmake --install`, "
            "which records the library's path." % "; ".join(where))
    try:
        lib = ffi.dlopen(path)
    except OSError as e:
        raise ImportError("ancf: cannot load %s (from %s): %s; set "
                          "ANCF_LIBRARY to a libancf.so built on this machine"
                          % (path, where, e)) from e
    try:
        version = ffi.string(lib.ancf_version()).decode()
    except AttributeError as e:
        raise ImportError("ancf: %s (from %s) has no ancf_version(): not "
                          "libancf, or an older one" % (path, where)) from e
    major_minor = tuple(int(x) for x in version.split(".")[:2])
    if major_minor != HEADER_VERSION:
        raise ImportError(
            "ancf: %s is libancf %s but this package was written for %d.%d "
            "(its struct layouts may differ); install the package of that "
            "library version or point ANCF_LIBRARY at a %d.%d library"
            % (path, version, *HEADER_VERSION, *HEADER_VERSION))
    return lib, path, version


lib, LIBRARY_PATH, LIBRARY_VERSION = _load()
