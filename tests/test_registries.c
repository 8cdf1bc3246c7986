/* test_registries.c - every entry of the registries (constraint kinds, load
 * types, solvers, element types, force-element kinds) has a name, the ops
 * its kind requires, and a name unique within its registry:
 *   - constraint: residual, jacobian_nnz, jacobian_pattern, jacobian,
 *     time_derivatives, and the hessian ops when !linear;
 *   - load: build, apply or constant_force, size, follower;
 *   - solver: configure, run;
 *   - element: init_reference, energy, elastic_force, elastic_jacobian,
 *     mass, position, ndof = nodes * coords_per_node;
 *   - force element: build, eval, report, unsymmetric, velocity_dependent.
 * The constraint, load and force registries are walked through their list
 * strings ("a, b, c") and find; the solvers through ancf_solver_at. */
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
    check(T->name && ancf_solver_find(T->name) == T,
          "find does not return it", T->name);
  }
  check(n > 0, "solver registry is empty", "solvers");
  check_unique(names, n, "solvers");
  printf("solvers: %d\n", n);
}

static void test_elements(void) {
  /* no list function: the types compiled in (elements/element_registry.c) */
  static const char *const kinds[] = {"beam", "shell", "rigid"};
  const int n = (int)(sizeof kinds / sizeof kinds[0]);
  const char *names[MAXN];
  for (int i = 0; i < n; i++) {
    const ancf_element_type *T = ancf_element_type_find(kinds[i]);
    names[i] = T ? T->name : NULL;
    check(T != NULL, "element type not found", kinds[i]);
    if (!T)
      continue;
    check(T->name && strcmp(T->name, kinds[i]) == 0, "name differs",
          kinds[i]);
    check(T->ndof == T->nodes * T->coords_per_node && T->ndof > 0,
          "ndof != nodes * coords_per_node", kinds[i]);
    check(T->init_reference != NULL, "init_reference NULL", kinds[i]);
    check(T->energy != NULL, "energy NULL", kinds[i]);
    check(T->elastic_force != NULL, "elastic_force NULL", kinds[i]);
    check(T->elastic_jacobian != NULL, "elastic_jacobian NULL", kinds[i]);
    check(T->mass != NULL, "mass NULL", kinds[i]);
    check(T->position != NULL, "position NULL", kinds[i]);
    check((T->strains == NULL) == (T->nstrains == 0),
          "strains NULL iff nstrains 0", kinds[i]);
  }
  check(ancf_element_type_find("no_such_element") == NULL,
        "find of an unknown name is not NULL", "elements");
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
