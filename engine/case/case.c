/* case.c - a YAML case file -> an ancf_case (see case.h). The top level:
 * the blocks in the order they depend on each other (a table), the
 * parameters: block, and loading from a file or a string. Everything is
 * checked before any computation and reported as `file:line:column: what is
 * wrong`. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "engine/case/case_loader.h"

static int load_parameters(loader *L, cnode *n) {
  if (!n)
    return ANCF_OK;
  ANCF_CALL(case_expect_kind(L, n, CN_MAP, "parameters"));
  for (int i = 0; i < n->n; i++) {
    n->used[i] = 1;
    const char *name = n->keys[i];
    int ok = (name[0] >= 'a' && name[0] <= 'z') ||
             (name[0] >= 'A' && name[0] <= 'Z') || name[0] == '_';
    for (const char *c = name; *c; c++)
      if (!((*c >= 'a' && *c <= 'z') || (*c >= 'A' && *c <= 'Z') ||
            (*c >= '0' && *c <= '9') || *c == '_'))
        ok = 0;
    if (!ok || strcmp(name, "pi") == 0)
      return ancf_fail(L->err, ANCF_ERR_INPUT,
                       "%s: parameter name '%s' must be a word (letters, "
                       "digits, '_'; not 'pi')",
                       case_where(L, n->keynodes[i]), name);
    double v;
    ANCF_CALL(case_read_number(L, n->items[i], &v));
    if (cn_params_set(&L->params, name, v) != ANCF_OK)
      return ancf_fail(L->err, ANCF_ERR_MEMORY, "out of memory");
  }
  return ANCF_OK;
}

static int load_node_sets(loader *L, cnode *n) {
  L->node_sets = n;
  return case_check_node_sets(L, n);
}

static int load_description(loader *L, cnode *v) {
  return v ? case_expect_kind(L, v, CN_SCALAR, "description") : ANCF_OK;
}

static int load_units(loader *L, cnode *v) {
  if (!v)
    return ANCF_OK;
  ANCF_CALL(case_expect_kind(L, v, CN_SCALAR, "units"));
  if (strcmp(v->scalar, "SI") != 0 && strcmp(v->scalar, "consistent") != 0)
    return ancf_fail(L->err, ANCF_ERR_INPUT,
                     "%s: units must be SI or consistent (any consistent "
                     "set, e.g. lbf-in-s; nothing is converted)",
                     case_where(L, v));
  return ANCF_OK;
}

/* case: NAME, else the file's base name without its extension. */
static int load_case_name(loader *L, cnode *v) {
  ancf_case *c = L->c;
  snprintf(c->path, sizeof c->path, "%s", L->path);
  if (v)
    return case_read_name(L, v, "case name", c->name);
  const char *base = strrchr(L->path, '/');
  base = base ? base + 1 : L->path;
  snprintf(c->name, sizeof c->name, "%s", base);
  char *dot = strrchr(c->name, '.');
  if (dot)
    *dot = '\0';
  if (!case_safe_name(c->name) || strlen(base) >= ANCF_NAME_SIZE)
    return ancf_fail(L->err, ANCF_ERR_INPUT,
                     "%s: the case has no case: key, and its file's name "
                     "'%s' cannot name the output files (it may hold only "
                     "letters, digits, '_', '-' and '.', at most %d "
                     "characters): give case: NAME",
                     L->path, c->name, ANCF_NAME_SIZE - 1);
  return ANCF_OK;
}

/* The top-level blocks in the order they depend on each other: the
 * solver's type first (its flags decide what the other blocks may hold),
 * parameters before any number, bodies before node selectors, the DOF map
 * (boundary conditions) before joints, loads and joints before the
 * solver's numerics (CHOLMOD needs a symmetric matrix). */
static const struct case_block {
  const char *key;
  int (*load)(loader *L, cnode *n);
} case_blocks[] = {{"case", load_case_name},
                   {"description", load_description},
                   {"units", load_units},
                   {"solver", case_find_solver},
                   {"limits", case_load_limits},
                   {"parameters", load_parameters},
                   {"materials", case_load_materials},
                   {"bodies", case_load_bodies},
                   {"node_sets", load_node_sets},
                   {"boundary_conditions", case_load_boundary_conditions},
                   {"loads", case_load_loads},
                   {"joints", case_load_joints},
                   {"force_elements", case_load_force_elements},
                   {"contacts", case_load_contacts},
                   {"initial_conditions", case_load_initial_conditions},
                   {"initial_state", case_load_initial_state},
                   {"damping", case_load_damping},
                   {"probes", case_load_probes},
                   {"output", case_load_output},
                   {"solver", case_load_solver},
                   {"bench", case_load_bench},
                   {"stability", case_load_stability},
                   {NULL, NULL}};

/* FNV-1a over the case tree after the overrides: every key and value,
 * in order, except what a restart may change (docs/case-format.md,
 * "Checkpoints"): solver.t_end, the output: block (directory, VTK
 * cadence, checkpoint settings), bench: and description:. Part of the
 * restart identity (checkpoint.c), so that any other change - a moved
 * joint or probe, a prescribed value - refuses the restart. */
static uint64_t tree_hash(const cnode *n, int depth, const char *top,
                          uint64_t h) {
  const unsigned char kind = (unsigned char)n->kind;
  h = (h ^ kind) * 1099511628211ULL;
  if (n->kind == CN_SCALAR) {
    for (const char *p = n->scalar; *p; p++)
      h = (h ^ (unsigned char)*p) * 1099511628211ULL;
    return (h ^ (unsigned char)n->quoted) * 1099511628211ULL;
  }
  for (int i = 0; i < n->n; i++) {
    if (n->kind == CN_MAP) {
      const char *k = n->keys[i];
      if (depth == 0 && (strcmp(k, "output") == 0 ||
                         strcmp(k, "bench") == 0 ||
                         strcmp(k, "limits") == 0 ||
                         strcmp(k, "description") == 0))
        continue;
      if (depth == 1 && strcmp(top, "solver") == 0 &&
          strcmp(k, "t_end") == 0)
        continue;
      for (const char *p = k; *p; p++)
        h = (h ^ (unsigned char)*p) * 1099511628211ULL;
      h = (h ^ 0xffu) * 1099511628211ULL;
      h = tree_hash(n->items[i], depth + 1, depth == 0 ? k : top, h);
    } else {
      h = tree_hash(n->items[i], depth + 1, top, h);
    }
  }
  return (h ^ 0xfeu) * 1099511628211ULL;
}

static int load_all(loader *L, const char *text, size_t size,
                    const char *const *sets, int nsets) {
  if (text)
    ANCF_CALL(cn_load_buffer(L->path, text, size, &L->root, L->err));
  else
    ANCF_CALL(cn_load_file(L->path, &L->root, L->err));
  for (int i = 0; i < nsets; i++)
    ANCF_CALL(cn_apply_set(L->root, sets[i], L->err));
  L->c->tree_hash = tree_hash(L->root, 0, "", 14695981039346656037ULL);
  for (const struct case_block *b = case_blocks; b->key; b++)
    ANCF_CALL(b->load(L, cn_get(L->root, b->key)));
  /* the known keys: the table's (solver appears twice in it) */
  char keys[512];
  size_t used = 0;
  keys[0] = '\0';
  for (const struct case_block *b = case_blocks; b->key; b++)
    if (!strstr(keys, b->key) && used < sizeof keys)
      used += (size_t)snprintf(keys + used, sizeof keys - used, "%s%s",
                               used ? ", " : "", b->key);
  ANCF_CALL(cn_check_unused(L->root, "the case", keys, L->err));
  /* the memory estimate once more, now with the force elements (the edge
   * couplings found after the boundary conditions, the case's and the
   * contact elements): still before any solver matrix (case_limits.c) */
  if (ancf_scene_nforce_all(L->m) > 0)
    ANCF_CALL(case_check_memory(L));
  return ANCF_OK;
}

void ancf_case_free(ancf_case *c) {
  if (!c)
    return;
  ancf_scene_free(c->scene);
  if (c->solver && c->solver->free_config)
    c->solver->free_config(c->solver_config);
  ancf_options_free(&c->solver_options);
  if (c->initial_static.solver && c->initial_static.solver->free_config)
    c->initial_static.solver->free_config(c->initial_static.config);
  ancf_options_free(&c->initial_static.options);
  free(c->initial_static.loads);
  for (int p = 0; c->probes && p < c->nprobes; p++) {
    free(c->probes[p].rows);
    free(c->probes[p].coords);
  }
  free(c->probes);
  free(c);
}

static int case_load_any(const char *path, const char *text, size_t size,
                         const char *const *sets, int nsets, ancf_case **out,
                         ancf_error *err) {
  *out = NULL;
  loader L;
  memset(&L, 0, sizeof L);
  L.path = path;
  L.err = err;
  L.c = calloc(1, sizeof *L.c);
  L.m = calloc(1, sizeof *L.m);
  if (L.c)
    L.c->scene = L.m;
  else
    free(L.m);
  if (!L.c || !L.m) {
    ancf_case_free(L.c);
    return ancf_fail(err, ANCF_ERR_MEMORY, "out of memory");
  }
  int rc = load_all(&L, text, size, sets, nsets);
  cn_free(L.root);
  cn_params_free(&L.params);
  free(L.materials);
  free(L.body_info);
  free(L.fixed);
  if (rc != ANCF_OK) {
    ancf_case_free(L.c);
    return rc;
  }
  *out = L.c;
  return ANCF_OK;
}

int ancf_case_load(const char *path, const char *const *sets, int nsets,
                   ancf_case **out, ancf_error *err) {
  return case_load_any(path, NULL, 0, sets, nsets, out, err);
}

int ancf_case_load_text(const char *name, const char *text, size_t size,
                        ancf_case **out, ancf_error *err) {
  return case_load_any(name, text, size, NULL, 0, out, err);
}

int ancf_case_load_text_sets(const char *name, const char *text, size_t size,
                             const char *const *sets, int nsets,
                             ancf_case **out, ancf_error *err) {
  return case_load_any(name, text, size, sets, nsets, out, err);
}
