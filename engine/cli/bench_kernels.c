/* bench_kernels.c - `ancf bench --kernels CASE` (cli.h): us per element
 * call of the assembly's element loops. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "engine/api/ancf.h"
#include "engine/base/timing.h"
#include "engine/cli/cli.h"

/* ---- ancf bench --kernels CASE -------------------------------------------
 * Per-element cost of the element loops of the assembly, in one process:
 * residual assembly (forces), Jacobian assembly with the analytic element
 * Jacobians, and with solver.jacobian: finite_difference, on all elements
 * of the case at its reference state plus a deterministic perturbation
 * (1e-3 of the element size on positions, 1e-3 on gradients, so that no
 * term vanishes). The three are timed in interleaved batches and the
 * fastest batch of each is kept (robust against other load on the
 * machine); us per element call = batch time / (calls x elements), the
 * same quantity as summary.json's timings.us_per_element_*. One JSON line
 * on stdout. */
static double bench_batch(ancf_assembly *a, const double *u, int what,
                          int reps, double *R, double *vals,
                          ancf_error *err, int *rc) {
  double t0 = ancf_clock();
  for (int r = 0; r < reps && *rc == ANCF_OK; r++)
    *rc = what == 0 ? ancf_assembly_static_residual(a, u, 0.0, R, err)
                    : ancf_assembly_static_jacobian(a, u, 0.0, vals, NULL, err);
  return ancf_clock() - t0;
}

int ancf_bench_kernels(const char *case_path, const char *const *sets,
                       int nsets, ancf_error *err) {
  ancf_case *cs;
  ANCF_CALL(ancf_case_load(case_path, sets, nsets, &cs, err));
  const ancf_scene *m = cs->scene;
  ancf_assembly *an = NULL, *fd = NULL;
  int rc = ancf_assembly_create(m, 0, &an, err);
  if (rc == ANCF_OK)
    rc = ancf_assembly_create(m, 1, &fd, err);
  double *u = NULL, *R = NULL, *vals = NULL;
  if (rc == ANCF_OK) {
    u = malloc(((size_t)m->ndof + 1) * sizeof *u);
    R = malloc(((size_t)m->ndof + 1) * sizeof *R);
    vals = malloc(((size_t)an->nnz + 1) * sizeof *vals);
    if (!u || !R || !vals)
      rc = ancf_fail(err, ANCF_ERR_MEMORY, "out of memory");
  }
  double best[3] = {INFINITY, INFINITY, INFINITY};
  int reps[3] = {0, 0, 0};
  if (rc == ANCF_OK) {
    ancf_scene_restrict(m, m->q_ref, u);
    unsigned long s = 12345;
    for (int i = 0; i < m->ndof; i++) {
      s = s * 6364136223846793005UL + 1442695040888963407UL;
      double r = (double)(s >> 11) / 9007199254740992.0 - 0.5;
      int is_pos = ancf_scene_is_position(m, m->coord_of_dof[i]);
      u[i] += 1e-3 * r * (is_pos ? m->length_scale : 1.0);
    }
    /* ~2e5 element force calls per batch, 1/10 of that for the Jacobians
     * and 1/100 for the finite differences (2 ndof force calls each) */
    int ne = m->nelements > 0 ? m->nelements : 1;
    reps[0] = 200000 / ne + 1;
    reps[1] = 20000 / ne + 1;
    reps[2] = 2000 / ne + 1;
    for (int b = 0; b < 7 && rc == ANCF_OK; b++) {
      best[0] = fmin(best[0], bench_batch(an, u, 0, reps[0], R, vals, err, &rc));
      best[1] = fmin(best[1], bench_batch(an, u, 1, reps[1], R, vals, err, &rc));
      best[2] = fmin(best[2], bench_batch(fd, u, 1, reps[2], R, vals, err, &rc));
    }
  }
  if (rc == ANCF_OK) {
    double ne = (double)m->nelements;
    double us[3];
    for (int i = 0; i < 3; i++)
      us[i] = 1e6 * best[i] / ((double)reps[i] * ne);
    printf("{\"case\": \"%s\", \"elements\": %d, \"dofs\": %d, "
           "\"us_per_element_force\": %.6g, "
           "\"us_per_element_jacobian\": %.6g, "
           "\"us_per_element_jacobian_fd\": %.6g, "
           "\"fd_over_analytic\": %.6g}\n",
           cs->name, m->nelements, m->ndof, us[0], us[1], us[2],
           us[2] / us[1]);
  }
  free(u);
  free(R);
  free(vals);
  ancf_assembly_free(an);
  ancf_assembly_free(fd);
  ancf_case_free(cs);
  return rc;
}
