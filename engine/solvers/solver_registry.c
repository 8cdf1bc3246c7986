/* solver_registry.c - the solver registry: `solver.type` name -> solver. A
 * new solver is one file in engine/solvers/ and one entry here (its
 * declaration and its line in the table; docs/architecture.md). */
#include <string.h>

#include "engine/base/names.h"
#include "engine/solvers/solver.h"

extern const ancf_solver_type ancf_static_solver;
extern const ancf_solver_type ancf_generalized_alpha_solver;
extern const ancf_solver_type ancf_ida_solver;
extern const ancf_solver_type ancf_modal_solver;
extern const ancf_solver_type ancf_explicit_rk_solver;

static const ancf_solver_type *const ancf_solvers[] = {
    &ancf_static_solver, &ancf_generalized_alpha_solver, &ancf_ida_solver,
    &ancf_modal_solver, &ancf_explicit_rk_solver, NULL};

const ancf_solver_type *ancf_solver_find(const char *name) {
  for (int i = 0; ancf_solvers[i]; i++)
    if (strcmp(ancf_solvers[i]->name, name) == 0)
      return ancf_solvers[i];
  return NULL;
}

const ancf_solver_type *ancf_solver_at(int i) {
  int n = (int)(sizeof ancf_solvers / sizeof ancf_solvers[0]) - 1;
  return i >= 0 && i < n ? ancf_solvers[i] : NULL;
}

void ancf_solver_list(char *buf, size_t size) {
  ancf_solver_list_with(0, buf, size);
}

void ancf_solver_list_with(unsigned flags, char *buf, size_t size) {
  size_t used = 0;
  buf[0] = '\0';
  for (int i = 0; ancf_solvers[i]; i++)
    if ((ancf_solvers[i]->flags & flags) == flags)
      ancf_names_append(buf, size, &used, ancf_solvers[i]->name);
}

int ancf_solver_option_known_elsewhere(const char *key,
                                       const ancf_solver_type *except) {
  for (int i = 0; ancf_solvers[i]; i++) {
    if (ancf_solvers[i] == except)
      continue;
    for (int k = 0; ancf_solvers[i]->option_keys[k]; k++)
      if (strcmp(ancf_solvers[i]->option_keys[k], key) == 0)
        return 1;
  }
  return 0;
}
