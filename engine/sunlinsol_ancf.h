/* sunlinsol_ancf.h - a SUNDIALS SUNLinearSolver over the project's sparse
 * direct solvers (sparse.h: KLU, UMFPACK, CHOLMOD), so that KINSOL's
 * Newton factors with the same back ends as generalized-alpha
 * (`solver.linear_solver`). Direct, matrix-based: setup factors the
 * SUNSparseMatrix (CSC, on the fixed pattern given at creation), solve
 * solves with the factors. The last failure's message is kept for the
 * caller's own report (SUNDIALS only passes a flag). */
#ifndef ANCF_SUNLINSOL_ANCF_H
#define ANCF_SUNLINSOL_ANCF_H

#include <sundials/sundials_linearsolver.h>

#include "sparse.h"

/* A: the pattern every matrix handed to setup has (kept by reference);
 * kind: a back end or ANCF_LINEAR_AUTO (resolved with `symmetric`). NULL
 * with err filled on failure. */
SUNLinearSolver ancf_sunlinsol_create(const ancf_csc *A, int kind,
                                      int symmetric, ancf_timings *timings,
                                      SUNContext ctx, ancf_error *err);
/* The message of the last failed setup or solve ("" if none). */
const char *ancf_sunlinsol_message(SUNLinearSolver S);
/* The factorizations done so far. */
long ancf_sunlinsol_factorizations(SUNLinearSolver S);

#endif
