/* step_pendulum.c - libancf's stepping interface on the flexible pendulum:
 * a user force (a small horizontal push on the tip, out of the plane of the
 * swing), steps of 0.1 s to the case's t_end, the tip probe at each.
 *
 *   step_pendulum cases/benchmarks/flexible_pendulum.yaml
 *
 * Exits with the library's status (0, or the `ancf` command's exit code)
 * and its message on stderr. */
#include <ancf/ancf.h>
#include <stdio.h>
#include <string.h>

/* Q[node's r_y] = fy: the force on the tip node's position, y direction. */
static int push_tip(void *user, double t, const double *q, const double *v,
                    double *Q, double *const *dQ_dq) {
  const int *tip = user;
  (void)t, (void)q, (void)v, (void)dQ_dq; /* constant: no dQ/dq to give */
  Q[*tip + 1] = 0.05; /* N */
  return 0;
}

int main(int argc, char **argv) {
  char message[2048];
  ancf_sim *sim = NULL;
  if (argc != 2) {
    fprintf(stderr, "usage: %s CASE.yaml\n", argv[0]);
    return ANCF_ERR_INPUT;
  }
  int status = ancf_sim_load_file(argv[1], NULL, 0, &sim, message, sizeof message);
  if (status != ANCF_OK) {
    fprintf(stderr, "%s\n", message);
    return status;
  }
  int count, probe = 0;
  int tip = ancf_sim_node_offset(sim, ancf_sim_size(sim, ANCF_SIZE_NODES) - 1, &count);
  for (int i = 0; i < ancf_sim_size(sim, ANCF_SIZE_PROBES); i++)
    if (strcmp(ancf_sim_probe_name(sim, i), "tip") == 0) probe = i;
  status = ancf_sim_add_force(sim, push_tip, &tip);
  if (status == ANCF_OK) status = ancf_sim_init(sim);
  for (int k = 1; status == ANCF_OK && !ancf_sim_finished(sim); k++) {
    double p[6];
    status = ancf_sim_advance(sim, k / 10.0); /* = k * 0.1 s, rounded once */
    if (status == ANCF_OK) status = ancf_sim_get_probe(sim, probe, p);
    if (status == ANCF_OK)
      printf("t = %.3f  tip = (%+.6f, %+.6f, %+.6f) m\n", ancf_sim_time(sim), p[0], p[1], p[2]);
  }
  if (status != ANCF_OK) fprintf(stderr, "%s\n", ancf_sim_error(sim));
  ancf_sim_free(sim);
  return status;
}
