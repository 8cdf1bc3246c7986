/* case_loader.h - what the files of the case loader share (private to
 * engine/case/case_*.c). One file per block of docs/case-format.md:
 *   case.c             the top level: block table, parameters, the case
 *   case_read.c        typed readers (numbers, vectors, names, time
 *                      functions) that report file:line:column
 *   case_bodies.c      materials, bodies (mesh generators), element data
 *   case_nodes.c       node selectors and node sets
 *   case_conditions.c  boundary conditions (the DOF map), initial
 *                      conditions, damping
 *   case_loads.c       loads
 *   case_joints.c      joints (the constraint registry's kinds)
 *   case_forces.c      force elements (the force registry's kinds)
 *   case_contacts.c    contact pairs (engine/core/contact)
 *   case_solver.c      solver, numerics, output, probes, bench, stability
 * Each block is driven by a table of {key or type, parser}.
 */
#ifndef ANCF_CASE_LOADER_H
#define ANCF_CASE_LOADER_H

#include <stddef.h>

#include "engine/case/case.h"
#include "engine/case/yaml_tree.h"

#define ANCF_MAX_ELEMENTS_PER_BODY 1000000
#define ANCF_MAX_NODES 4000000
#define ANCF_MAX_RAMP_POINTS 100000
/* reference data of all elements (beam 2.7 kB, shell 30 kB each) */
#define ANCF_MAX_ELEMENT_DATA_BYTES ((size_t)4 << 30)

typedef struct case_material {
  char name[ANCF_NAME_SIZE];
  double E, nu, rho;
  int has_rho;
  const cnode *where;
} case_material;

typedef struct case_body_info {
  ancf_element_params params;
  const cnode *where;
  int material;                /* index into materials, or -1             */
  const char *node_constraint; /* constraint kind each node carries       */
} case_body_info;

typedef struct loader {
  const char *path;
  cnode *root;
  cn_params params;
  ancf_case *c;          /* the case being built                            */
  ancf_scene *m;         /* its scene                                       */
  ancf_error *err;
  case_material *materials;
  int nmaterials;
  case_body_info *body_info;
  int ncoord_cap, nnode_cap, nelem_cap, enode_cap, estart_cap;
  int *fixed;            /* [ncoord] 1 if fixed                              */
  cnode *node_sets;      /* the node_sets: block, or NULL                    */
  char w[1100];          /* scratch for positions                            */
} loader;

/* ---- case_read.c ---------------------------------------------------------- */
/* "file:line:column" of n (in L's scratch: valid until the next call). */
const char *case_where(loader *L, const cnode *n);
/* ANCF_OK if the active solver has capability `flag` (one
 * ANCF_SOLVER_* flag); otherwise "n: WHAT is for <the capability>, and
 * solver S is not one (remove it, or choose one of <those that are>)",
 * then "; HINT" if hint is not NULL (case_capability.c). */
int case_require_solver(loader *L, const cnode *n, unsigned flag,
                        const char *what, const char *hint);
/* names[] (NULL-terminated) as "a, b, c" into buf (case_kinds.c), and the
 * loader's own tables of names: body types (case_bodies.c), probe kinds
 * (case_solver.c), contact primitives (case_contacts.c). */
void case_name_list(const char *const *names, char *buf, int size);
void case_body_type_list(char *buf, int size);
void case_probe_kind_list(char *buf, int size);
void case_contact_primitive_list(char *buf, int size);
int case_need(loader *L, cnode *map, const char *key, const char *what,
              cnode **out);
int case_expect_kind(loader *L, const cnode *n, cn_kind kind,
                     const char *what);
int case_read_number(loader *L, const cnode *n, double *out);
int case_read_positive(loader *L, const cnode *n, const char *what,
                       double *out);
int case_read_int(loader *L, const cnode *n, const char *what, int lo, int hi,
                  int *out);
int case_read_vec3(loader *L, const cnode *n, const char *what, double v[3]);
int case_read_string(loader *L, const cnode *n, const char *what, char *out,
                     size_t size);
/* One of two words: *is_first 1 for first, 0 for second. */
int case_read_choice(loader *L, const cnode *n, const char *what,
                     const char *first, const char *second, int *is_first);
/* 1 if s can name a file: letters, digits, '_', '-', '.', not "." or "..". */
int case_safe_name(const char *s);
int case_read_name(loader *L, const cnode *n, const char *what, char *out);
/* Grows *p (elements of elem bytes, capacity *cap) to hold need_n. */
int case_grow(void **p, size_t elem, int *cap, int need_n);
/* Index of a component name among a node's ncoord coordinates (x, y, z,
 * rx.x ... ry.z for ANCF nodes; x, y, z, a.x ... c.z for a rigid body's 12),
 * or -1; ncoord -1: any node's name, a rigid body's a.x ... c.z as
 * ANCF_COMPONENT_RIGID + index (engine/base/params.h). */
int case_component_index(const char *name, int ncoord);
/* A time function (linear, constant or a table); r may be NULL (linear).
 * On failure nothing stays allocated in *ramp. */
int case_load_ramp(loader *L, cnode *r, ancf_ramp *ramp);
/* A path relative to the case file's folder. */
int case_resolve_path(loader *L, const cnode *n, char *out, size_t size);

/* ---- case_nodes.c --------------------------------------------------------- */
typedef struct node_list {
  int *nodes;
  int n;
} node_list;
int case_find_body(loader *L, const cnode *n, int *out);
/* Resolves a node selector into out (caller frees out->nodes). */
int case_select_nodes(loader *L, cnode *sel, int depth, node_list *out);
int case_select_one(loader *L, cnode *sel, const char *what, int *node);
/* The nodes of a shell's grid edge {body, edge} in grid order, the offset
 * (3 or 6) of the gradient along the edge, the body and the edge (0 i0,
 * 1 i1, 2 j0, 3 j1). */
int case_edge_nodes(loader *L, cnode *sel, int **nodes, int *n, int *grad,
                    int *body, int *edge);
int case_check_node_sets(loader *L, cnode *ns);

/* ---- case_params.c: a kind's parameter table (engine/base/params.h) ----- */
#define CASE_MAX_PARAMS 16
typedef struct case_params {
  int n;
  ancf_param_value v[CASE_MAX_PARAMS];
  const cnode *where[CASE_MAX_PARAMS]; /* the key's value, or the map     */
} case_params;
/* Reads every key of params from map (what: "a spherical joint", for
 * messages), then refuses keys neither the table nor common_keys ("type,
 * name") list. */
int case_read_params(loader *L, cnode *map, const char *what,
                     const char *common_keys, const ancf_param *params,
                     case_params *P);
/* The same without the check of unused keys (params may be NULL: none),
 * for a map whose keys come from two tables (a body block: its body
 * type's and its element type's). */
int case_read_param_values(loader *L, cnode *map, const char *what,
                           const ancf_param *params, case_params *P);
/* "common_keys, key1, key2, ...": the keys of a table after common_keys
 * (either may be empty), for cn_check_unused. */
void case_param_keys(const char *common_keys, const ancf_param *params,
                     char *keys, size_t size);
void case_params_free(case_params *P);
/* Material points (docs/case-format.md, "Points"): a selector of one node,
 * {body, local: [X, Y, Z]} (a rigid body) or {body, element, xi} (inside
 * an element); is_element_point tells the last two forms apart. */
int case_is_element_point(cnode *n);
int case_read_point(loader *L, cnode *n, const char *what, ancf_point_ref *P);
void case_point_of_node(const ancf_scene *m, int node, ancf_point_ref *P);
/* A kind's build error (why, about parameter bad or, for -1, the whole map)
 * with the position of that parameter. */
int case_param_error(loader *L, const case_params *P, const cnode *map,
                     int bad, const ancf_error *why);

/* ---- case_rigid.c: the mesh and mass properties of a rigid_body -------- */
struct ancf_mesh;
int case_mesh_rigid_body(loader *L, cnode *b, const ancf_body *body,
                         const case_material *mat, ancf_element_params *p,
                         struct ancf_mesh *mesh);

/* ---- the blocks ----------------------------------------------------------- */
int case_load_materials(loader *L, cnode *n);
int case_load_bodies(loader *L, cnode *n);
int case_init_elements(loader *L);
int case_load_boundary_conditions(loader *L, cnode *bcs);
int case_load_initial_conditions(loader *L, cnode *ics);
int case_load_damping(loader *L, cnode *d);
int case_load_loads(loader *L, cnode *loads);
int case_load_joints(loader *L, cnode *joints);
int case_load_force_elements(loader *L, cnode *forces);
int case_load_contacts(loader *L, cnode *contacts);
int case_find_solver(loader *L, cnode *s);
int case_load_solver(loader *L, cnode *s);
int case_load_output(loader *L, cnode *o);
int case_load_probes(loader *L, cnode *probes);
/* The scalars of map as solver options (o->items has room for map->n);
 * solver: its own and the shared keys only (NULL: all); skip: a key left
 * for the caller (or NULL). */
int case_options_from_map(loader *L, cnode *map, const char *prefix,
                          const ancf_solver_type *solver, const char *skip,
                          ancf_options *o);
/* ---- case_initial_state.c ------------------------------------------------ */
int case_load_initial_state(loader *L, cnode *s);
int case_load_bench(loader *L, cnode *b);
/* ---- case_limits.c: limits:, the memory estimate, thin-body checks ------ */
int case_load_limits(loader *L, cnode *n);
/* The set-up estimate of the run's memory against limits.max_memory:
 * called before the element data and any solver matrix are allocated. */
int case_check_memory(loader *L);
/* A thin body's thickness (shell) or section depth sqrt(12 I / A) (beam)
 * t against its radius of curvature R (0: straight), its smallest span
 * and its shortest element edge (where: the body's map). */
int case_check_thin(loader *L, const cnode *where, const char *body,
                    const char *what, double t, double R, double span,
                    double edge);
int case_load_stability(loader *L, cnode *b);

#endif
