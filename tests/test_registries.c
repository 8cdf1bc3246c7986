/* test_registries.c - every entry of the registries (constraint kinds, load
 * types, solvers, element types, force-element kinds) has a name, the ops
 * its kind requires, and a name unique within its registry:
 *   - constraint: residual, jacobian_nnz, jacobian_pattern, jacobian,
 *     time_derivatives, and the hessian ops when !linear;
 *   - load: build, apply or constant_force, size, follower;
 *   - solver: configure, run; reports_inertia exactly with the flag
 *     ANCF_SOLVER_REPORTS_INERTIA;
 *   - element: init_reference, energy, elastic_force, elastic_jacobian,
 *     mass, gravity, position, material_point, ndof = nodes *
 *     coords_per_node, and its kind flags consistent with its ops (a line,
 *     a surface with edges, a rigid body of one 12-coordinate node), its
 *     output cell and its case-file keys (check_kind, check_params);
 *   - force element: build, eval, report, unsymmetric, velocity_dependent.
 * The constraint, load and force registries are walked through their list
 * strings ("a, b, c") and find; the solvers and elements through their
 * _at functions. */
#include <stdio.h>
#include <string.h>

#include "constraints/constraint.h"
#include "elements/element.h"
#include "engine/base/names.h"
#include "engine/core/force_element.h"
#include "engine/core/load.h"
#include "engine/solvers/solver.h"

#define MAXN 64
#define BUF 4096

static int failures = 0;

static void check(int ok, const char *what, const char *name) {
  if (!ok) {
    fprintf(stderr, "FAIL: %s: %s\n", name ? name : "(null)", what);
    failures++;
  }
}

/* Splits "a, b, c" in place into names[]; returns how many. */
static int split_list(char *buf, char **names) {
  int n = 0;
  for (char *tok = strtok(buf, ", "); tok && n < MAXN;
       tok = strtok(NULL, ", "))
    names[n++] = tok;
  return n;
}

static void check_unique(const char *const *names, int n, const char *reg) {
  for (int i = 0; i < n; i++)
    for (int j = i + 1; j < n; j++)
      if (names[i] && names[j] && strcmp(names[i], names[j]) == 0) {
        fprintf(stderr, "FAIL: %s: name %s appears twice\n", reg, names[i]);
        failures++;
      }
}

static void test_constraints(void) {
  char buf[BUF];
  char *names[MAXN];
  ancf_constraint_type_list(buf, BUF);
  int n = split_list(buf, names);
  check(n > 0, "constraint registry is empty", "constraints");
  for (int i = 0; i < n; i++) {
    const ancf_constraint_type *T = ancf_constraint_type_find(names[i]);
    check(T != NULL, "listed constraint kind not found", names[i]);
    if (!T)
      continue;
    check(T->name && T->name[0], "no name", names[i]);
    check(T->name && strcmp(T->name, names[i]) == 0, "name differs from list",
          names[i]);
    check(T->params != NULL, "params NULL", names[i]);
    check(T->build != NULL, "build NULL", names[i]);
    check(T->residual != NULL, "residual NULL", names[i]);
    check(T->jacobian_nnz != NULL, "jacobian_nnz NULL", names[i]);
    check(T->jacobian_pattern != NULL, "jacobian_pattern NULL", names[i]);
    check(T->jacobian != NULL, "jacobian NULL", names[i]);
    check(T->time_derivatives != NULL, "time_derivatives NULL", names[i]);
    if (!T->linear) {
      check(T->hessian_nnz != NULL, "hessian_nnz NULL (nonlinear)", names[i]);
      check(T->hessian_pattern != NULL, "hessian_pattern NULL (nonlinear)",
            names[i]);
      check(T->hessian != NULL, "hessian NULL (nonlinear)", names[i]);
    }
  }
  check_unique((const char *const *)names, n, "constraints");
  printf("constraint kinds: %d\n", n);
}

static void test_loads(void) {
  char buf[BUF];
  char *names[MAXN];
  ancf_load_type_list(buf, BUF);
  int n = split_list(buf, names);
  check(n > 0, "load registry is empty", "loads");
  for (int i = 0; i < n; i++) {
    const ancf_load_type *T = ancf_load_type_find(names[i]);
    check(T != NULL, "listed load type not found", names[i]);
    if (!T)
      continue;
    check(T->name && T->name[0], "no name", names[i]);
    check(T->name && strcmp(T->name, names[i]) == 0, "name differs from list",
          names[i]);
    check(T->params != NULL, "params NULL", names[i]);
    check(T->build != NULL, "build NULL", names[i]);
    check(T->apply != NULL || T->constant_force != NULL,
          "neither apply nor constant_force", names[i]);
    check(T->size != NULL, "size NULL", names[i]);
    check(T->follower != NULL, "follower NULL", names[i]);
  }
  check_unique((const char *const *)names, n, "loads");
  printf("load types: %d\n", n);
}

static void test_solvers(void) {
  const char *names[MAXN];
  int n = 0;
  for (const ancf_solver_type *T; n < MAXN && (T = ancf_solver_at(n)); n++) {
    names[n] = T->name;
    check(T->name && T->name[0], "no name", "solver");
    check(T->option_keys != NULL, "option_keys NULL", T->name);
    check(T->configure != NULL, "configure NULL", T->name);
    check(T->run != NULL, "run NULL", T->name);
    check(!(T->flags & ANCF_SOLVER_REPORTS_INERTIA) == !T->reports_inertia,
          "ANCF_SOLVER_REPORTS_INERTIA without reports_inertia, or the op "
          "without the flag",
          T->name);
    check(T->name && ancf_solver_find(T->name) == T,
          "find does not return it", T->name);
  }
  check(n > 0, "solver registry is empty", "solvers");
  check_unique(names, n, "solvers");
  printf("solvers: %d\n", n);
}

/* An element type's kind flags against its ops (elements/element.h):
 * exactly one kind; a line has dim 1 and a tangent along xi (material
 * points, strains, drawn as lines); a surface has dim 2, edges
 * (edge_load) and is drawn as quads; a rigid body has dim 3, one node of
 * 12 coordinates [r, a, b, c] whose material point has 4 weights (1, X,
 * Y, Z: it reads 3 body-frame coordinates), and no strains. */
static void check_kind(const ancf_element_type *T, const char *name) {
  unsigned all = ANCF_ELEMENT_LINE | ANCF_ELEMENT_SURFACE | ANCF_ELEMENT_RIGID;
  unsigned k = T->kind;
  check(k != 0 && (k & ~all) == 0 && (k & (k - 1)) == 0,
        "kind is not exactly one of LINE, SURFACE, RIGID", name);
  check(T->coords_per_node % 3 == 0 && T->coords_per_node >= 3,
        "coords_per_node is not 3, 6, 9, ... (blocks of 3, position first)",
        name);
  check(T->material_point != NULL, "material_point NULL", name);
  check(T->output_cell == ANCF_CELL_NONE || T->output_cell == ANCF_CELL_LINE ||
            T->output_cell == ANCF_CELL_QUAD,
        "output_cell out of range", name);
  if (k & ANCF_ELEMENT_LINE) {
    check(T->dim == 1, "a line with dim != 1", name);
    check(T->edge_load == NULL, "a line with edge_load", name);
    check(T->output_cell == ANCF_CELL_LINE, "a line not drawn as lines",
          name);
    check(T->strains != NULL, "a line without strains", name);
  }
  if (k & ANCF_ELEMENT_SURFACE) {
    check(T->dim == 2, "a surface with dim != 2", name);
    check(T->edge_load != NULL, "a surface without edge_load", name);
    check(T->output_cell == ANCF_CELL_QUAD, "a surface not drawn as quads",
          name);
    check(T->strains != NULL, "a surface without strains", name);
    check(T->thickness != NULL, "a surface without a thickness", name);
  }
  if (k & ANCF_ELEMENT_RIGID) {
    check(T->dim == 3, "a rigid body with dim != 3", name);
    check(T->nodes == 1 && T->coords_per_node == 12,
          "a rigid body not one node of 12 coordinates", name);
    check(T->strains == NULL && T->edge_load == NULL,
          "a rigid body with strains or edges", name);
    double S[4] = {0, 0, 0, 0}, X[3] = {0.25, -0.5, 2.0};
    check(T->material_point != NULL &&
              T->material_point(NULL, X, S) == 0 && S[0] == 1.0 &&
              S[1] == X[0] && S[2] == X[1] && S[3] == X[2],
          "a rigid body's material point is not r + X a + Y b + Z c", name);
  }
}

/* Its case-file keys: a table with set_params (or neither), keys unique
 * and none of the keys every body has. */
static void check_params(const ancf_element_type *T, const char *name) {
  static const char *const body_keys[] = {"name", "type", "material",
                                          "element", "elements"};
  int n = 0;
  while (T->params && T->params[n].key)
    n++;
  check((n > 0) == (T->set_params != NULL),
        "params and set_params: both or neither", name);
  check(n <= 16, "more than 16 parameters (CASE_MAX_PARAMS)", name);
  for (int i = 0; i < n; i++) {
    for (int j = i + 1; j < n; j++)
      check(strcmp(T->params[i].key, T->params[j].key) != 0,
            "a parameter key appears twice", name);
    for (size_t b = 0; b < sizeof body_keys / sizeof body_keys[0]; b++)
      check(strcmp(T->params[i].key, body_keys[b]) != 0,
            "a parameter key is one of the body's own keys", name);
  }
}

static void test_elements(void) {
  /* the types compiled in, walked by ancf_element_type_at */
  const char *names[MAXN];
  int n = 0;
  for (const ancf_element_type *T; n < MAXN && (T = ancf_element_type_at(n));
       n++) {
    const char *name = T->name;
    names[n] = name;
    check(name && name[0], "no name", "element");
    if (!name)
      continue;
    check(ancf_element_type_find(name) == T, "find does not return it", name);
    check(ancf_element_type_index(T) == n + 1, "index is not its position",
          name);
    check(T->ndof == T->nodes * T->coords_per_node && T->ndof > 0,
          "ndof != nodes * coords_per_node", name);
    check(T->init_reference != NULL, "init_reference NULL", name);
    check(T->energy != NULL, "energy NULL", name);
    check(T->elastic_force != NULL, "elastic_force NULL", name);
    check(T->elastic_jacobian != NULL, "elastic_jacobian NULL", name);
    check(T->mass != NULL, "mass NULL", name);
    check(T->gravity != NULL, "gravity NULL", name);
    check(T->position != NULL, "position NULL", name);
    check((T->strains == NULL) == (T->nstrains == 0),
          "strains NULL iff nstrains 0", name);
    check(T->nstrains == 0 || T->strain_names != NULL,
          "strains without strain_names", name);
    check_kind(T, name);
    check_params(T, name);
  }
  check(n > 0, "element registry is empty", "elements");
  check(ancf_element_type_at(-1) == NULL, "at(-1) is not NULL", "elements");
  check(ancf_element_type_find("no_such_element") == NULL,
        "find of an unknown name is not NULL", "elements");
  check(ancf_element_type_index(NULL) == 0, "index of NULL is not 0",
        "elements");
  check_unique(names, n, "elements");
  printf("element types: %d\n", n);
}

static void test_forces(void) {
  char buf[BUF];
  char *names[MAXN];
  ancf_force_type_list(buf, BUF);
  int n = split_list(buf, names);
  check(n > 0, "force registry is empty", "forces");
  for (int i = 0; i < n; i++) {
    const ancf_force_type *T = ancf_force_type_find(names[i]);
    check(T != NULL, "listed force kind not found", names[i]);
    if (!T)
      continue;
    check(T->name && T->name[0], "no name", names[i]);
    check(T->name && strcmp(T->name, names[i]) == 0, "name differs from list",
          names[i]);
    check(T->params != NULL, "params NULL", names[i]);
    check(T->build != NULL, "build NULL", names[i]);
    check(T->eval != NULL, "eval NULL", names[i]);
    check(T->report != NULL, "report NULL", names[i]);
    check(T->unsymmetric != NULL, "unsymmetric NULL", names[i]);
    check(T->velocity_dependent != NULL, "velocity_dependent NULL", names[i]);
  }
  check_unique((const char *const *)names, n, "forces");
  printf("force-element kinds: %d\n", n);
}

/* ancf_names_append: the joined list, and a buffer too small truncates
 * without overrunning (the bytes after it untouched). */
static void test_names(void) {
  char buf[16];
  size_t used = 0;
  buf[0] = '\0';
  ancf_names_append(buf, sizeof buf, &used, "beam");
  ancf_names_append(buf, sizeof buf, &used, "shell");
  check(strcmp(buf, "beam, shell") == 0, "joined list", buf);
  char small[12] = {0};
  small[8] = 'X';
  used = 0;
  ancf_names_append(small, 8, &used, "spherical");
  ancf_names_append(small, 8, &used, "hinge");
  check(strcmp(small, "spheric") == 0 && small[8] == 'X',
        "a full buffer truncates and stays in bounds", small);
}

int main(void) {
  test_names();
  test_constraints();
  test_loads();
  test_solvers();
  test_elements();
  test_forces();
  if (failures) {
    fprintf(stderr, "%d failure(s)\n", failures);
    return 1;
  }
  printf("all registries ok\n");
  return 0;
}
