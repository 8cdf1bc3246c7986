/* test_capabilities.c - the loader's one place for solver capabilities
 * (engine/case/case_capability.c): a solver without a flag is refused what
 * needs it, at the node's file:line:column, with the solvers that have it;
 * a solver with the flag is not. The built-in solvers all enforce joints,
 * so a solver type made here without ANCF_SOLVER_HANDLES_JOINTS stands for
 * a new contributor's solver (docs/architecture.md, "a new solver"): the
 * rigid body's frame rows and every joint must be refused for it.
 * tests/check_capabilities.py checks that the loader decides capabilities
 * nowhere else. */
#include <stdio.h>
#include <string.h>

#include "engine/case/case_loader.h"

static int failures;

static void expect(int ok, const char *what, const char *message) {
  printf("%s %s%s%s\n", ok ? "ok  " : "FAIL", what, message ? ": " : "",
         message ? message : "");
  failures += !ok;
}

int main(void) {
  static const ancf_solver_type no_joints = {.name = "no_joints",
                                             .flags = ANCF_SOLVER_DYNAMIC};
  ancf_case c;
  memset(&c, 0, sizeof c);
  c.solver = &no_joints;
  ancf_error err = {0, ""};
  loader L;
  memset(&L, 0, sizeof L);
  L.c = &c;
  L.err = &err;
  cnode where;
  memset(&where, 0, sizeof where);
  where.kind = CN_MAP, where.line = 12, where.col = 5, where.origin = "x.yaml";

  int rc = case_require_solver(&L, &where, ANCF_SOLVER_HANDLES_JOINTS,
                               "body 'link' (its frame's rigid_frame rows) is",
                               NULL);
  expect(rc == ANCF_ERR_INPUT && strncmp(err.message, "x.yaml:12:5: ", 13) == 0 &&
             strstr(err.message, "body 'link'") &&
             strstr(err.message, "enforces joints") &&
             strstr(err.message, "solver no_joints is not one") &&
             strstr(err.message, "generalized_alpha"),
         "a rigid body's frame rows refused for a solver without joints",
         err.message);
  err.message[0] = 0;
  rc = case_require_solver(&L, &where, ANCF_SOLVER_HANDLES_CONTACT,
                           "the contacts: block is", "a hint");
  expect(rc == ANCF_ERR_INPUT && strstr(err.message, "handles contact") &&
             strstr(err.message, "; a hint"),
         "contact refused, with the hint", err.message);
  err.message[0] = 0;
  rc = case_require_solver(&L, &where, ANCF_SOLVER_DYNAMIC,
                           "initial_state is", NULL);
  expect(rc == ANCF_OK && err.message[0] == 0, "a flag it has is accepted",
         NULL);
  rc = case_require_solver(&L, &where, 1u << 30, "x is", NULL);
  expect(rc == ANCF_ERR_INTERNAL, "a flag without a capability text is an "
                                  "internal error", err.message);
  printf("%s\n", failures ? "FAIL" : "PASS");
  return failures != 0;
}
