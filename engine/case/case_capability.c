/* case_capability.c - the one place where what a case asks for meets what
 * its solver can do (the solver's flags, engine/solvers/solver.h). Every
 * block that needs a capability (joints, a rigid body's frame rows,
 * contacts, initial states and velocities, damping) asks
 * case_require_solver, so `ancf check` and `ancf run` accept exactly what
 * the active solver handles, and the message lists the solvers that do. */
#include <stdio.h>

#include "engine/case/case_loader.h"

static const struct capability {
  unsigned flag;
  const char *needs; /* "is for ..., and solver X is not one" */
} capabilities[] = {
    {ANCF_SOLVER_DYNAMIC, "a dynamic solver"},
    {ANCF_SOLVER_HANDLES_JOINTS,
     "a solver that enforces joints (with multipliers)"},
    {ANCF_SOLVER_HANDLES_CONTACT, "a solver that handles contact"},
    {ANCF_SOLVER_REPORTS_INERTIA,
     "a solver of static equilibria (the inertia of their tangent)"},
    {0, NULL}};

int case_require_solver(loader *L, const cnode *n, unsigned flag,
                        const char *what, const char *hint) {
  const ancf_solver_type *S = L->c->solver;
  if (S->flags & flag)
    return ANCF_OK;
  const char *needs = NULL;
  for (int i = 0; capabilities[i].needs; i++)
    if (capabilities[i].flag == flag)
      needs = capabilities[i].needs;
  if (!needs)
    return ancf_fail(L->err, ANCF_ERR_INTERNAL,
                     "case_require_solver: no capability 0x%x", flag);
  char able[256];
  ancf_solver_list_with(flag, able, sizeof able);
  return ancf_fail(L->err, ANCF_ERR_INPUT,
                   "%s: %s for %s, and solver %s is not one (remove it, or "
                   "choose one of %s)%s%s",
                   case_where(L, n), what, needs, S->name, able,
                   hint ? "; " : "", hint ? hint : "");
}
