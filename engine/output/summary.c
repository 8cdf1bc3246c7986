/* summary.c - summary.json of a run: status and message, sizes, counters,
 * the last probe values, energies and constraint violation, the stability
 * check, checkpoints and the timings (docs/performance.md). Written through
 * a temporary file and a rename, so it is whole or absent. */
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/resource.h>

#include "engine/linalg/blas.h"
#include "engine/base/file.h"
#include "engine/core/contact/contact.h"
#include "engine/output/output.h"
#include "engine/output/probe.h"
#include "engine/linalg/sparse.h"

/* JSON string with escapes. */
static void json_string(FILE *f, const char *s) {
  fputc('"', f);
  for (; *s; s++) {
    unsigned char c = (unsigned char)*s;
    if (c == '"' || c == '\\')
      fprintf(f, "\\%c", c);
    else if (c == '\n')
      fputs("\\n", f);
    else if (c < 0x20)
      fprintf(f, "\\u%04x", c);
    else
      fputc(c, f);
  }
  fputc('"', f);
}

static void json_number(FILE *f, double v) {
  if (isfinite(v))
    fprintf(f, "%.12g", v);
  else
    fputs("null", f);
}

/* The force joint c applies to each node it holds, from its multipliers
 * lambda[c->nrows] at q: f = -Phi_q^T lambda on the node's position
 * coordinates (the constraint force of M q'' + Phi_q^T lambda + F = Q). */
static int write_joint_reaction(FILE *f, const ancf_scene *m,
                                const ancf_constraint *c, const double *q,
                                const double *lambda) {
  int nnz = c->type->jacobian_nnz(c);
  int *rows = malloc(((size_t)nnz + 1) * sizeof *rows);
  int *coords = malloc(((size_t)nnz + 1) * sizeof *coords);
  double *vals = malloc(((size_t)nnz + 1) * sizeof *vals);
  int *done = calloc((size_t)nnz + 1, sizeof *done);
  if (!rows || !coords || !vals || !done) {
    free(rows);
    free(coords);
    free(vals);
    free(done);
    return ANCF_ERR_MEMORY;
  }
  c->type->jacobian_pattern(c, rows, coords);
  c->type->jacobian(c, q, 0.0, vals);
  int first = 1;
  for (int e = 0; e < nnz; e++) {
    int node = m->coord_node[coords[e]];
    if (done[e] || coords[e] - m->node_offset[node] >= 3)
      continue;
    double force[3] = {0, 0, 0};
    for (int k = e; k < nnz; k++) /* every entry of this node's position */
      if (m->coord_node[coords[k]] == node &&
          coords[k] - m->node_offset[node] < 3) {
        force[coords[k] - m->node_offset[node]] -= vals[k] * lambda[rows[k]];
        done[k] = 1;
      }
    fprintf(f, "%s{\"node\": %d, \"body\": ", first ? "" : ", ", node);
    json_string(f, m->bodies[m->node_body[node]].name);
    fprintf(f, ", \"force\": [");
    for (int i = 0; i < 3; i++) {
      fprintf(f, "%s", i ? ", " : "");
      json_number(f, force[i]);
    }
    fprintf(f, "]}");
    first = 0;
  }
  free(rows);
  free(coords);
  free(vals);
  free(done);
  return ANCF_OK;
}

/* "joints": each joint's multipliers at the last written step and the
 * forces it applies to the nodes it holds. */
static int write_joints(FILE *f, const ancf_output *out) {
  const ancf_scene *m = out->model;
  if (m->nconstraints == 0)
    return ANCF_OK;
  fprintf(f, ",\n  \"joints\": {");
  int row0 = 0;
  for (int k = 0; k < m->nconstraints; k++) {
    const ancf_constraint *c = &m->constraints[k];
    const double *lambda = out->last_lambda + row0;
    fprintf(f, "%s\n    ", k ? "," : "");
    json_string(f, c->name);
    fprintf(f, ": {\"type\": \"%s\", \"rows\": %d, \"multipliers\": [",
            c->type->name, c->nrows);
    for (int r = 0; r < c->nrows; r++) {
      fprintf(f, "%s", r ? ", " : "");
      json_number(f, lambda[r]);
    }
    fprintf(f, "], \"reaction\": [");
    ANCF_CALL(write_joint_reaction(f, m, c, out->last_q, lambda));
    fprintf(f, "]}");
    row0 += c->nrows;
  }
  fprintf(f, "\n  }");
  return ANCF_OK;
}

/* The stability figures of the run against the case's stability: block
 * (ancf_stability_config); sets out->stability_failed and the message. */
static void write_stability(FILE *f, ancf_output *out) {
  const ancf_stability_config *c = &out->cs->stability;
  char *msg = out->stability_message;
  size_t size = sizeof out->stability_message, used = 0;
  msg[0] = '\0';
  fprintf(f, ",\n  \"stability\": {\"finite\": %s",
          out->nonfinite_steps ? "false" : "true");
  if (out->nonfinite_steps)
    used += (size_t)snprintf(msg + used, size - used,
                             "%ld written steps hold NaN or Inf, the first at "
                             "t = %.9g; ",
                             out->nonfinite_steps, out->nonfinite_t);
  ancf_output_stability_summary(f, out, msg, size, &used);
  if (out->monitors && out->steps_written > 0) {
    double scale = c->energy_scale > 0 ? c->energy_scale
                                       : out->extreme_max.kinetic;
    if (!(scale > 0))
      scale = 1.0; /* nothing moved: report energies in J */
    double growth = (out->extreme_max.total - out->first.total) / scale;
    double drop = (out->first.total - out->extreme_min.total) / scale;
    double drift = growth > drop ? growth : drop;
    fprintf(f, ", \"energy_scale\": ");
    json_number(f, scale);
    fprintf(f, ", \"energy_growth\": ");
    json_number(f, growth);
    fprintf(f, ", \"energy_drift\": ");
    json_number(f, drift);
    const char *names[4] = {"energy_growth", "energy_drift",
                            "constraint_position", "constraint_velocity"};
    double value[4] = {growth, drift, out->extreme_max.position,
                       out->extreme_max.velocity};
    double bound[4] = {c->energy_growth, c->energy_drift,
                       c->constraint_position, c->constraint_velocity};
    for (int i = 0; i < 4; i++) {
      if (!(bound[i] > 0))
        continue;
      fprintf(f, ", \"%s_bound\": ", names[i]);
      json_number(f, bound[i]);
      if (!(value[i] <= bound[i]) && used < size)
        used += (size_t)snprintf(msg + used, size - used,
                                 "%s %.3g exceeds the bound %.3g; ", names[i],
                                 value[i], bound[i]);
    }
  }
  out->stability_failed = msg[0] != '\0';
  fprintf(f, ", \"pass\": %s}", out->stability_failed ? "false" : "true");
}

/* ---- summary.json "timings" (docs/performance.md) ---------------------- */
static void json_timer(FILE *f, const char *name, const ancf_timer *t,
                       int valid, const char *tail) {
  fprintf(f, "    \"%s\": {\"seconds\": ", name);
  json_number(f, valid ? t->seconds : NAN);
  fprintf(f, ", \"calls\": ");
  if (valid)
    fprintf(f, "%ld", t->calls);
  else
    fputs("null", f);
  fprintf(f, "}%s\n", tail);
}

/* Element loops per element call (us), per-step rates, the process's peak
 * resident memory (getrusage ru_maxrss, kB on Linux), and the time not in
 * assembly or our LU wrapper (SUNDIALS' own KLU for static and ida, vector
 * updates, output). */
static void json_timings(FILE *f, const ancf_case *cs,
                         const ancf_run_stats *st, long steps_before) {
  const ancf_timings *T = &st->timings;
  int lin = T->linear_timed;
  struct rusage ru;
  double peak_mb = getrusage(RUSAGE_SELF, &ru) == 0
                       ? (double)ru.ru_maxrss / 1024.0
                       : NAN;
  double us_force = T->element_forces.calls
                        ? 1e6 * T->element_forces.seconds /
                              (double)T->element_forces.calls
                        : NAN;
  double us_jac = T->element_jacobians.calls
                      ? 1e6 * T->element_jacobians.seconds /
                            (double)T->element_jacobians.calls
                      : NAN;
  double accounted = T->residual_assembly.seconds +
                     T->jacobian_assembly.seconds +
                     (lin ? T->symbolic.seconds + T->numeric.seconds +
                                T->solves.seconds
                          : 0.0) +
                     T->inertia.seconds;
  double steps = st->steps > 0 ? (double)st->steps : NAN;
  fprintf(f, ",\n  \"timings\": {\n    \"clock\": \"CLOCK_MONOTONIC\",\n"
             "    \"jacobian\": \"%s\",\n    \"linear_solver\": \"%s\",\n",
          cs->numerics.jacobian_finite_difference ? "finite_difference" : "analytic",
          !lin ? "sundials_klu"
               : T->linear_solver == ANCF_LINEAR_UMFPACK ? "umfpack"
               : T->linear_solver == ANCF_LINEAR_CHOLMOD ? "cholmod"
                                                         : "klu");
  ancf_blas_info blas;
  ancf_blas_query(&blas);
  fprintf(f, "    \"threads\": %d,\n    \"blas\": {\"library\": ",
          cs->numerics.threads);
  json_string(f, blas.name);
  fprintf(f, ", \"threads\": %d},\n", blas.threads);
  json_timer(f, "element_forces", &T->element_forces, 1, ",");
  json_timer(f, "element_jacobians", &T->element_jacobians, 1, ",");
  json_timer(f, "residual_assembly", &T->residual_assembly, 1, ",");
  json_timer(f, "jacobian_assembly", &T->jacobian_assembly, 1, ",");
  json_timer(f, "force_elements_and_contact", &T->force_elements, 1, ",");
  json_timer(f, "factorization_symbolic", &T->symbolic, lin, ",");
  json_timer(f, "factorization_numeric", &T->numeric, lin, ",");
  json_timer(f, "solves", &T->solves, lin, ",");
  json_timer(f, "inertia", &T->inertia, 1, ",");
  fprintf(f, "    \"factor_entries\": ");
  json_number(f, lin && T->factor_entries > 0.0 ? T->factor_entries : NAN);
  fprintf(f, ",\n    \"fallback_factorizations\": ");
  if (lin && T->linear_solver == ANCF_LINEAR_CHOLMOD)
    fprintf(f, "%ld", T->fallback_factorizations);
  else
    fputs("null", f);
  fprintf(f, ",\n    \"other_seconds\": ");
  json_number(f, st->wall_seconds - accounted);
  fprintf(f, ",\n    \"us_per_element_force\": ");
  json_number(f, us_force);
  fprintf(f, ",\n    \"us_per_element_jacobian\": ");
  json_number(f, us_jac);
  fprintf(f, ",\n    \"ms_per_step\": ");
  /* this invocation's time over this invocation's steps (a restart's
   * counters include the steps before it) */
  json_number(f, st->steps > steps_before
                     ? 1e3 * st->wall_seconds / (double)(st->steps - steps_before)
                     : NAN);
  fprintf(f, ",\n    \"newton_iterations_per_step\": ");
  json_number(f, (double)st->newton_iterations / steps);
  fprintf(f, ",\n    \"jacobians_per_step\": ");
  json_number(f, (double)st->jacobian_evaluations / steps);
  fprintf(f, ",\n    \"peak_resident_mb\": ");
  json_number(f, peak_mb);
  fprintf(f, "\n  }");
}

/* "case" .. "elements": what ran, its status and the scene's sizes. */
static void write_header(FILE *f, const ancf_output *out,
                         const ancf_run_stats *st, int status,
                         const char *message) {
  const ancf_scene *m = out->model;
  const ancf_case *cs = out->cs;
  fprintf(f, "{\n  \"case\": ");
  json_string(f, cs->name);
  fprintf(f, ",\n  \"case_file\": ");
  json_string(f, cs->path);
  fprintf(f, ",\n  \"solver\": ");
  json_string(f, cs->solver->name);
  fprintf(f, ",\n  \"status\": \"%s\",\n  \"message\": ",
          status == ANCF_OK ? "ok"
          : out->interrupted ? "interrupted"
                             : "failed");
  json_string(f, message ? message : "");
  fprintf(f, ",\n  \"wall_seconds\": ");
  json_number(f, st->wall_seconds);
  fprintf(f, ",\n  \"dofs\": %d,\n  \"coordinates\": %d,\n  \"nodes\": %d,\n"
             "  \"multipliers\": %ld,\n  \"mass_matrix\": %s,\n"
             "  \"elements\": {",
          m->ndof, m->ncoord, m->nnodes, st->multipliers,
          st->mass_matrix ? "true" : "false");
  const char *names[16];
  int counts[16];
  int nt = ancf_scene_element_counts(m, names, counts, 16);
  for (int i = 0; i < nt; i++) {
    fprintf(f, "%s", i ? ", " : "");
    json_string(f, names[i]);
    fprintf(f, ": %d", counts[i]);
  }
  fprintf(f, "}");
}

/* "steps" .. "step_size": the solver's counters. */
static void write_counters(FILE *f, const ancf_run_stats *st) {
  fprintf(f, ",\n  \"steps\": %ld,\n  \"failed_steps\": %ld,\n"
             "  \"newton_iterations\": %ld,\n  \"jacobian_evaluations\": %ld,\n"
             "  \"residual_evaluations\": %ld,\n  \"error_test_failures\": %ld,\n"
             "  \"convergence_failures\": %ld,\n  \"factorizations\": %ld,\n"
             "  \"t_reached\": ",
          st->steps, st->failed_steps, st->newton_iterations,
          st->jacobian_evaluations, st->residual_evaluations,
          st->error_test_failures, st->convergence_failures,
          st->factorizations);
  json_number(f, st->t_reached);
  fprintf(f, ",\n  \"step_size\": {\"min\": ");
  json_number(f, st->steps ? st->min_step : NAN);
  fprintf(f, ", \"max\": ");
  json_number(f, st->steps ? st->max_step : NAN);
  fprintf(f, ", \"rejected\": %ld, \"local_error_max\": ", st->failed_steps);
  json_number(f, st->local_error_known ? st->local_error_max : NAN);
  fprintf(f, "}");
}

/* "force_elements": each one's force, elongation, rate, power and stored
 * energy at the last written step (absent without force elements). */
static void write_force_elements(FILE *f, const ancf_output *out) {
  const ancf_case *cs = out->cs;
  const ancf_scene *m = cs->scene;
  if (m->nforces == 0)
    return;
  fprintf(f, ",\n  \"force_elements\": {");
  for (int k = 0; k < m->nforces; k++) {
    ancf_force_report r;
    if (ancf_probe_force_element(cs, k, out->last_q, out->last_v, out->last_t,
                                 out->last_static, out->probe_scratch,
                                 &r) != 0)
      r.force = r.elongation = r.rate = r.power = r.energy = NAN;
    fprintf(f, "%s\n    ", k ? "," : "");
    json_string(f, m->forces[k].name);
    fprintf(f, ": {\"type\": ");
    json_string(f, m->forces[k].type->name);
    const char *keys[5] = {"force", "elongation", "rate", "power", "energy"};
    const double vals[5] = {r.force, r.elongation, r.rate, r.power, r.energy};
    for (int i = 0; i < 5; i++) {
      fprintf(f, ", \"%s\": ", keys[i]);
      json_number(f, vals[i]);
    }
    fprintf(f, "}");
  }
  fprintf(f, "\n  }");
}

/* "contacts": each pair at the last written step (active points, largest
 * penetration, total normal and friction force on its bodies, penalty
 * energy), the largest penetration of the run and the friction work. */
static void write_contacts(FILE *f, const ancf_output *out) {
  const ancf_scene *m = out->cs->scene;
  if (m->ncontacts == 0)
    return;
  fprintf(f, ",\n  \"contacts\": {");
  for (int p = 0; p < m->ncontacts; p++) {
    const ancf_contact_pair *P = &m->contacts[p];
    ancf_contact_totals T;
    ancf_contact_pair_totals(m, p, out->last_q,
                             out->last_static ? NULL : out->last_v, &T);
    fprintf(f, "%s\n    ", p ? "," : "");
    json_string(f, P->name);
    fprintf(f, ": {\"active_points\": %d, \"penetration\": ",
            T.active_points);
    json_number(f, T.max_penetration);
    fprintf(f, ", \"penetration_over_radius\": ");
    json_number(f, T.max_penetration / P->radius);
    const char *keys[2] = {"normal_force", "friction_force"};
    const double *vec[2] = {T.normal, T.tangential};
    for (int i = 0; i < 2; i++) {
      fprintf(f, ", \"%s\": [", keys[i]);
      for (int k = 0; k < 3; k++) {
        fprintf(f, "%s", k ? ", " : "");
        json_number(f, vec[i][k]);
      }
      fprintf(f, "]");
    }
    fprintf(f, ", \"energy\": ");
    json_number(f, T.energy);
    fprintf(f, ", \"dissipated\": ");
    json_number(f, P->dissipated);
    fprintf(f, ", \"largest_penetration\": ");
    json_number(f, P->worst_penetration);
    fprintf(f, ", \"largest_penetration_t\": ");
    json_number(f, P->worst_t);
    fprintf(f, "}");
  }
  fprintf(f, "\n  }");
}

/* "probes": each probe's values at the last written step (probe.h). */
static void write_probes(FILE *f, const ancf_output *out) {
  const ancf_case *cs = out->cs;
  fprintf(f, ",\n  \"probes\": {");
  for (int p = 0; p < cs->nprobes; p++) {
    int n;
    const char *const *keys = ancf_probe_columns(cs->probes[p].kind, &n);
    double x[6];
    ancf_probe_values(cs, p, out->last_q,
                      out->last_static ? NULL : out->last_v, out->last_lambda,
                      out->last_t, out->probe_scratch, x);
    fprintf(f, "%s\n    ", p ? "," : "");
    json_string(f, cs->probes[p].name);
    for (int k = 0; k < n; k++) {
      fprintf(f, "%s\"%s\": ", k ? ", " : ": {", keys[k]);
      json_number(f, x[k]);
    }
    fprintf(f, "}");
  }
  fprintf(f, "%s}", cs->nprobes ? "\n  " : "");
}

/* "energy", "constraint_violation": extremes of the dynamic monitors. */
static void write_monitors(FILE *f, const ancf_output *out) {
  if (!out->monitors)
    return;
  static const char *const names[6] = {"kinetic", "strain", "gravity",
                                       "total"};
  const double *lo = &out->extreme_min.kinetic,
               *hi = &out->extreme_max.kinetic;
  fprintf(f, ",\n  \"energy\": {");
  for (int i = 0; i < 4; i++) {
    fprintf(f, "%s\"%s\": {\"min\": ", i ? ", " : "", names[i]);
    json_number(f, lo[i]);
    fprintf(f, ", \"max\": ");
    json_number(f, hi[i]);
    fprintf(f, "}");
  }
  fprintf(f, "},\n  \"constraint_violation\": {\"position_max\": ");
  json_number(f, hi[4]);
  fprintf(f, ", \"velocity_max\": ");
  json_number(f, hi[5]);
  fprintf(f, "}");
}

/* "checkpoints" (when written or restarted from) and "modes" (modal). */
static void write_checkpoints_and_modes(FILE *f, const ancf_output *out) {
  if (out->checkpoint_every > 0.0 || out->restart) {
    fprintf(f, ",\n  \"checkpoints\": {\"every\": ");
    json_number(f, out->checkpoint_every);
    fprintf(f, ", \"written\": %ld, \"last_t\": ", out->checkpoints_written);
    json_number(f, out->checkpoints_written || out->restart
                       ? out->last_checkpoint_t
                       : NAN);
    fprintf(f, ", \"restarted_from\": ");
    json_number(f, out->restart ? out->restart->t : NAN);
    fprintf(f, "}");
  }
  if (out->nmodes) {
    fprintf(f, ",\n  \"modes\": [");
    for (int i = 0; i < out->nmodes; i++) {
      fprintf(f, "%s\n    {\"index\": %d, \"frequency_hz\": ", i ? "," : "",
              i + 1);
      json_number(f, out->mode_hz[i]);
      fprintf(f, "}");
    }
    fprintf(f, "\n  ]");
  }
}

int ancf_output_write_summary(ancf_output *out, const ancf_run_stats *st,
                              int status, const char *message,
                              ancf_error *err) {
  char path[1200], tmp[1300];
  snprintf(path, sizeof path, "%s/summary.json", out->directory);
  snprintf(tmp, sizeof tmp, "%s.tmp", path);
  FILE *f = fopen(tmp, "w");
  if (!f)
    return ancf_fail(err, ANCF_ERR_IO, "cannot write %s: %s", tmp,
                     strerror(errno));
  write_header(f, out, st, status, message);
  write_counters(f, st);
  write_probes(f, out);
  write_force_elements(f, out);
  write_contacts(f, out);
  write_monitors(f, out);
  if (write_joints(f, out) != ANCF_OK) {
    fclose(f);
    remove(tmp);
    return ancf_fail(err, ANCF_ERR_MEMORY, "out of memory writing %s", path);
  }
  write_stability(f, out);
  write_checkpoints_and_modes(f, out);
  json_timings(f, out->cs, st, out->steps_before);
  fprintf(f, ",\n  \"t\": ");
  json_number(f, out->last_t);
  fprintf(f, "\n}\n");
  ANCF_CALL(ancf_file_close(f, tmp, 1, err));
  if (rename(tmp, path) != 0)
    return ancf_fail(err, ANCF_ERR_IO, "cannot rename %s to %s: %s", tmp,
                     path, strerror(errno));
  return ANCF_OK;
}
