/* case.h - a case: the scene (engine/core/scene.h) and how to run it, read
 * from a YAML case file (schema: docs/case-format.md).
 *
 * The scene is what is simulated; the case adds what the scene knows
 * nothing of: the solver and its options, the numerics (Jacobians, sparse
 * solver), the probes and outputs, and the `ancf bench` and stability
 * settings. Every mistake in a case file is reported as
 * `file:line:column: what is wrong` with ANCF_ERR_INPUT, before any
 * computation. The loader (case_*.c, one file per YAML block) is the only
 * code that knows YAML.
 */
#ifndef ANCF_CASE_H
#define ANCF_CASE_H

#include <stddef.h>
#include <stdint.h>

#include "engine/base/options.h"
#include "engine/base/status.h"
#include "engine/core/scene.h"
#include "engine/solvers/solver.h"

/* A probe (engine/output/probe.h): a material point's position and
 * displacement (a node, a point of a rigid body or inside an element), a
 * direction there, or a joint's force on a body. */
enum ancf_probe_kind {
  ANCF_PROBE_POSITION,
  ANCF_PROBE_TANGENT,
  ANCF_PROBE_NORMAL,
  ANCF_PROBE_REACTION,
  ANCF_PROBE_FORCE_ELEMENT,
  ANCF_PROBE_CONTACT
};
typedef struct ancf_probe {
  char name[ANCF_NAME_SIZE];
  int kind;               /* enum ancf_probe_kind                           */
  ancf_point_ref point;   /* position: the point                            */
  /* tangent, normal: d r / d xi (d1) and d r / d eta (d2) at the point as
   * combinations of coordinates (their p0 unused) */
  ancf_point_ref d1, d2;
  /* reaction: the joint (index into the scene's constraints), its first
   * multiplier row, the body the force acts on, the joint's Jacobian
   * pattern (nnz entries, owned) */
  int joint, row0, body, nnz;
  int *rows, *coords;
  int force;              /* force_element: index into the scene's forces;
                             contact: index into its contact pairs          */
} ancf_probe;

typedef struct ancf_output_config {
  char directory[1024];
  int vtk;            /* write VTU/PVD                                       */
  int vtk_every;      /* every n-th converged step (the last always)         */
  int vtk_samples;    /* sample points per element edge                       */
  int vtk_binary;     /* 1: appended, zlib-compressed (default); 0: ASCII     */
  int vtk_shells_surface; /* 1: a shell body as one continuous surface      */
  double checkpoint_every; /* dynamics: checkpoint every ... simulated s; 0 off */
} ancf_output_config;

/* `ancf bench` settings of a case (the case's bench: block). */
#define ANCF_BENCH_MAX 16
typedef struct ancf_bench_config {
  double length;                 /* dynamics: error scale (0: model size)    */
  int nmeshes;                   /* statics: the mesh sequence               */
  char mesh_case[ANCF_BENCH_MAX][1024];
  char mesh_reference[ANCF_BENCH_MAX][1024];
  char reference[1024];          /* statics: this case's table (steps sweep) */
  int nsteps;
  int steps[ANCF_BENCH_MAX];     /* statics: load-increment sweep            */
  /* dynamics: the solvers whose sweeps (and reference candidates) run; 0:
   * every dynamic solver */
  int nsolvers;
  const ancf_solver_type *solvers[ANCF_BENCH_MAX];
} ancf_bench_config;

/* What "stable" means for a case (the case's stability: block), checked at
 * the end of a run and reported in summary.json; a bound of 0 is unchecked.
 * Energies are relative to energy_scale (0: the largest kinetic energy of
 * the run). Every run also checks that every written value is finite. */
typedef struct ancf_stability_config {
  int present;
  double energy_growth;       /* max_t (E(t) - E(0)) / scale              */
  double energy_drift;        /* max_t |E(t) - E(0)| / scale              */
  double energy_scale;        /* J                                        */
  double constraint_position; /* max |Phi|                                */
  double constraint_velocity; /* max |Phi_q v + Phi_t|                    */
  /* statics: every converged step must be a stable equilibrium (no
   * negative eigenvalue of the tangent on the joints' manifold, none
   * zero), else exit 3 (engine/output/stability.c) */
  int require_stable;
} ancf_stability_config;

/* limits: (docs/case-format.md, "Limits"; engine/case/case_limits.c) */
#define ANCF_DEFAULT_MEMORY_FRACTION 0.75 /* of physical memory */
typedef struct ancf_limits {
  double max_memory;      /* bytes a run may need (the set-up estimate)    */
  int max_memory_given;   /* 0: the default fraction of physical memory    */
  double memory_estimate; /* bytes: the set-up estimate of this case       */
  int check_geometry;     /* 1: thin-body sanity checks (default)          */
} ancf_limits;

typedef struct ancf_case {
  char name[ANCF_NAME_SIZE * 2];
  char path[1024];
  ancf_scene *scene;
  /* a hash of the case after its overrides, but for what a restart may
   * change (case.c, tree_hash): part of the restart identity */
  uint64_t tree_hash;

  /* solver */
  const ancf_solver_type *solver;
  void *solver_config;
  ancf_options solver_options;
  ancf_numerics numerics;

  /* initial_state: static: the static solve of the scene a dynamic run
   * starts from (engine/api/run.c); present 0: none */
  struct {
    int present;
    const ancf_solver_type *solver;  /* the static solver                 */
    void *config;
    ancf_options options;
    int *loads;   /* the loads it applies at factor 1, or NULL: every load
                     at its factor at t = 0                               */
    int nloads;
  } initial_static;

  ancf_probe *probes;
  int nprobes;
  /* the case's loads: entries (an edge load is one entry but one scene
   * load per element edge) */
  int nload_entries;
  ancf_output_config output;
  ancf_bench_config bench;
  ancf_stability_config stability;
  ancf_limits limits;
} ancf_case;

/* sets: "a.b=value" overrides applied before validation (may be NULL). */
/* The names of one category of kinds a case may use ("element", "body",
 * "joint", "load", "force_element", "friction", "contact_primitive",
 * "solver", "probe"), comma-separated into buf, from the registries
 * (case_kinds.c); category NULL: the categories. ANCF_ERR_INPUT for an
 * unknown category. */
int ancf_case_kinds(const char *category, char *buf, int size,
                    ancf_error *err);

int ancf_case_load(const char *path, const char *const *sets, int nsets,
                   ancf_case **out, ancf_error *err);
/* The same from text[size] (name stands for the file in messages; relative
 * paths of a bench: block resolve against it). */
int ancf_case_load_text(const char *name, const char *text, size_t size,
                        ancf_case **out, ancf_error *err);
/* The same with overrides, as ancf_case_load. */
int ancf_case_load_text_sets(const char *name, const char *text, size_t size,
                             const char *const *sets, int nsets,
                             ancf_case **out, ancf_error *err);
void ancf_case_free(ancf_case *c);

#endif
