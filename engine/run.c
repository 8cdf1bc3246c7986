/* run.c - one run: output files around the case's solver. */
#include <stdlib.h>
#include <string.h>

#include "ancf.h"

int ancf_run(const ancf_model *m, const char *dir, int progress,
             ancf_run_stats *stats, ancf_error *err) {
  return ancf_run_interruptible(m, dir, progress, NULL, stats, err);
}

int ancf_run_interruptible(const ancf_model *m, const char *dir, int progress,
                           const volatile sig_atomic_t *interrupt,
                           ancf_run_stats *stats, ancf_error *err) {
  ancf_run_stats local;
  if (!stats)
    stats = &local;
  memset(stats, 0, sizeof *stats);
  ancf_output out;
  int rc = ancf_output_open(&out, m, dir, progress, m->solver->needs_mass, 1.0,
                            err);
  if (rc != ANCF_OK) {
    free(out.last_q);
    if (out.probes)
      fclose(out.probes);
    if (out.pvd)
      fclose(out.pvd);
    return rc;
  }
  out.interrupt = interrupt;
  stats->mass_matrix = m->solver->needs_mass;
  double t0 = ancf_wall_seconds();
  rc = m->solver->run(m, m->solver_config, &out, stats, err);
  stats->wall_seconds = ancf_wall_seconds() - t0;
  ancf_error close_err;
  int rc2 = ancf_output_close(
      &out, stats, rc, rc == ANCF_OK ? stats->stop_reason : err->message,
      &close_err);
  if (rc == ANCF_OK && rc2 != ANCF_OK) {
    *err = close_err;
    rc = rc2;
  }
  return rc;
}
