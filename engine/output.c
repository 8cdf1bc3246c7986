/* output.c - probes.csv, summary.json and vtk/ (see output.h). */
#include "output.h"

#include <errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>

#include "sparse.h"

double ancf_wall_seconds(void) {
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

/* mkdir -p */
static int make_dirs(const char *path, ancf_error *err) {
  char buf[1100];
  snprintf(buf, sizeof buf, "%s", path);
  for (char *p = buf + 1; *p; p++)
    if (*p == '/') {
      *p = '\0';
      if (mkdir(buf, 0777) != 0 && errno != EEXIST)
        return ancf_fail(err, ANCF_ERR_IO, "cannot create directory %s: %s",
                         buf, strerror(errno));
      *p = '/';
    }
  if (mkdir(buf, 0777) != 0 && errno != EEXIST)
    return ancf_fail(err, ANCF_ERR_IO, "cannot create directory %s: %s", buf,
                     strerror(errno));
  return ANCF_OK;
}

int ancf_output_open(ancf_output *out, const ancf_model *m, const char *dir,
                     int progress, int monitors, double t_end,
                     ancf_error *err) {
  memset(out, 0, sizeof *out);
  out->model = m;
  out->progress = progress;
  out->start_wall = ancf_wall_seconds();
  out->t_end = t_end;
  out->monitors = monitors;
  snprintf(out->directory, sizeof out->directory, "%s",
           dir ? dir : m->output.directory);
  ANCF_CALL(make_dirs(out->directory, err));
  char path[1200];
  snprintf(path, sizeof path, "%s/probes.csv", out->directory);
  out->probes = fopen(path, "w");
  if (!out->probes)
    return ancf_fail(err, ANCF_ERR_IO, "cannot write %s: %s", path,
                     strerror(errno));
  fprintf(out->probes, "step,t");
  for (int p = 0; p < m->nprobes; p++) {
    const char *n = m->probes[p].name;
    fprintf(out->probes, ",%s.x,%s.y,%s.z,%s.ux,%s.uy,%s.uz", n, n, n, n, n, n);
  }
  if (monitors)
    fprintf(out->probes, ",energy.kinetic,energy.strain,energy.gravity,"
                         "energy.total,constraint.position,"
                         "constraint.velocity");
  fprintf(out->probes, "\n");
  fflush(out->probes);
  out->last_q = malloc((size_t)m->ncoord * sizeof(double));
  if (!out->last_q)
    return ancf_fail(err, ANCF_ERR_MEMORY, "out of memory");
  memcpy(out->last_q, m->q_ref, (size_t)m->ncoord * sizeof(double));
  if (m->output.vtk) {
    snprintf(path, sizeof path, "%s/vtk", out->directory);
    ANCF_CALL(make_dirs(path, err));
    snprintf(path, sizeof path, "%s/vtk/%s.pvd", out->directory, m->case_name);
    out->pvd = fopen(path, "w");
    if (!out->pvd)
      return ancf_fail(err, ANCF_ERR_IO, "cannot write %s: %s", path,
                       strerror(errno));
    fprintf(out->pvd, "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" "
                      "version=\"0.1\" byte_order=\"LittleEndian\">\n"
                      "<Collection>\n");
  }
  return ANCF_OK;
}

/* Sample points of element k: beams (dim 1) ns + 1 along the poly-line,
 * shells (dim 2) (ns2 + 1)^2 on a grid, ns2 = max(1, ns / 2). */
static int vtk_grid(const ancf_model *m, int k) {
  int ns = m->output.vtk_samples;
  return m->element_type[k]->dim == 1 ? ns : (ns / 2 > 1 ? ns / 2 : 1);
}

static void vtk_sample(const ancf_model *m, int k, int s, double xi[2]) {
  int g = vtk_grid(m, k);
  if (m->element_type[k]->dim == 1) {
    xi[0] = (double)s / g;
    xi[1] = 0.0;
  } else {
    xi[0] = (double)(s % (g + 1)) / g;
    xi[1] = (double)(s / (g + 1)) / g;
  }
}

static int vtk_npoints(const ancf_model *m, int k) {
  int g = vtk_grid(m, k);
  return m->element_type[k]->dim == 1 ? g + 1 : (g + 1) * (g + 1);
}

/* Beams as poly-lines (VTK_POLY_LINE), shells as quads (VTK_QUAD)
 * subdivided to show curvature; point data: the displacement from the
 * reference configuration. */
static int write_vtu(ancf_output *out, long step, double t, const double *q,
                     ancf_error *err) {
  const ancf_model *m = out->model;
  char name[256], path[1400];
  snprintf(name, sizeof name, "%s_%06ld.vtu", m->case_name, step);
  snprintf(path, sizeof path, "%s/vtk/%s", out->directory, name);
  FILE *f = fopen(path, "w");
  if (!f)
    return ancf_fail(err, ANCF_ERR_IO, "cannot write %s: %s", path,
                     strerror(errno));
  long npts = 0, ncells = 0;
  for (int k = 0; k < m->nelements; k++) {
    int g = vtk_grid(m, k);
    npts += vtk_npoints(m, k);
    ncells += m->element_type[k]->dim == 1 ? 1 : (long)g * g;
  }
  fprintf(f, "<?xml version=\"1.0\"?>\n<VTKFile type=\"UnstructuredGrid\" "
             "version=\"0.1\" byte_order=\"LittleEndian\">\n<UnstructuredGrid>\n"
             "<Piece NumberOfPoints=\"%ld\" NumberOfCells=\"%ld\">\n",
          npts, ncells);
  double *e = malloc((size_t)m->max_element_ndof * sizeof(double));
  double *e0 = malloc((size_t)m->max_element_ndof * sizeof(double));
  if (!e || !e0) {
    free(e);
    free(e0);
    fclose(f);
    return ancf_fail(err, ANCF_ERR_MEMORY, "out of memory");
  }
  for (int pass = 0; pass < 2; pass++) {
    if (pass == 0)
      fprintf(f, "<Points>\n<DataArray type=\"Float64\" "
                 "NumberOfComponents=\"3\" format=\"ascii\">\n");
    else
      fprintf(f, "</DataArray>\n</Points>\n<PointData "
                 "Vectors=\"displacement\">\n<DataArray type=\"Float64\" "
                 "Name=\"displacement\" NumberOfComponents=\"3\" "
                 "format=\"ascii\">\n");
    for (int k = 0; k < m->nelements; k++) {
      const void *d = ancf_model_element_data(m, k);
      ancf_model_gather(m, k, q, e);
      ancf_model_gather(m, k, m->q_ref, e0);
      for (int s = 0; s < vtk_npoints(m, k); s++) {
        double xi[2], r[3], r0[3];
        vtk_sample(m, k, s, xi);
        m->element_type[k]->position(d, e, xi, r);
        if (pass == 0) {
          fprintf(f, "%.10g %.10g %.10g\n", r[0], r[1], r[2]);
        } else {
          m->element_type[k]->position(d, e0, xi, r0);
          fprintf(f, "%.10g %.10g %.10g\n", r[0] - r0[0], r[1] - r0[1],
                  r[2] - r0[2]);
        }
      }
    }
  }
  fprintf(f, "</DataArray>\n</PointData>\n<Cells>\n<DataArray type=\"Int64\" "
             "Name=\"connectivity\" format=\"ascii\">\n");
  long base = 0;
  for (int k = 0; k < m->nelements; k++) {
    int g = vtk_grid(m, k);
    if (m->element_type[k]->dim == 1) {
      for (int s = 0; s <= g; s++)
        fprintf(f, "%ld ", base + s);
      fprintf(f, "\n");
    } else {
      for (int j = 0; j < g; j++)
        for (int i = 0; i < g; i++) {
          long p0 = base + j * (g + 1) + i;
          fprintf(f, "%ld %ld %ld %ld\n", p0, p0 + 1, p0 + g + 2, p0 + g + 1);
        }
    }
    base += vtk_npoints(m, k);
  }
  fprintf(f, "</DataArray>\n<DataArray type=\"Int64\" Name=\"offsets\" "
             "format=\"ascii\">\n");
  long off = 0;
  for (int k = 0; k < m->nelements; k++) {
    int g = vtk_grid(m, k);
    if (m->element_type[k]->dim == 1) {
      off += g + 1;
      fprintf(f, "%ld\n", off);
    } else {
      for (int c = 0; c < g * g; c++) {
        off += 4;
        fprintf(f, "%ld\n", off);
      }
    }
  }
  fprintf(f, "</DataArray>\n<DataArray type=\"UInt8\" Name=\"types\" "
             "format=\"ascii\">\n");
  for (int k = 0; k < m->nelements; k++) {
    int g = vtk_grid(m, k);
    if (m->element_type[k]->dim == 1)
      fprintf(f, "4\n"); /* VTK_POLY_LINE */
    else
      for (int c = 0; c < g * g; c++)
        fprintf(f, "9\n"); /* VTK_QUAD */
  }
  fprintf(f, "</DataArray>\n</Cells>\n</Piece>\n</UnstructuredGrid>\n"
             "</VTKFile>\n");
  free(e);
  free(e0);
  if (fclose(f) != 0)
    return ancf_fail(err, ANCF_ERR_IO, "error writing %s", path);
  fprintf(out->pvd, "<DataSet timestep=\"%.12g\" part=\"0\" file=\"%s\"/>\n", t,
          name);
  fflush(out->pvd);
  out->vtk_files++;
  return ANCF_OK;
}

int ancf_output_step(ancf_output *out, long step, double t, const double *q,
                     const ancf_monitors *mon, int newton_iterations,
                     ancf_error *err) {
  const ancf_model *m = out->model;
  fprintf(out->probes, "%ld,%.12g", step, t);
  for (int p = 0; p < m->nprobes; p++) {
    int off = m->node_offset[m->probes[p].node];
    fprintf(out->probes, ",%.12g,%.12g,%.12g,%.12g,%.12g,%.12g", q[off],
            q[off + 1], q[off + 2], q[off] - m->q_ref[off],
            q[off + 1] - m->q_ref[off + 1], q[off + 2] - m->q_ref[off + 2]);
  }
  if (out->monitors && mon) {
    fprintf(out->probes, ",%.12g,%.12g,%.12g,%.12g,%.6g,%.6g", mon->kinetic,
            mon->strain, mon->gravity, mon->total, mon->position,
            mon->velocity);
    const double *v = &mon->kinetic;
    double *lo = &out->extreme_min.kinetic, *hi = &out->extreme_max.kinetic;
    for (int i = 0; i < 6; i++) {
      if (out->steps_written == 0 || v[i] < lo[i])
        lo[i] = v[i];
      if (out->steps_written == 0 || v[i] > hi[i])
        hi[i] = v[i];
    }
  }
  fprintf(out->probes, "\n");
  fflush(out->probes);
  memcpy(out->last_q, q, (size_t)m->ncoord * sizeof(double));
  out->last_t = t;
  out->steps_written++;
  if (m->output.vtk && (step % m->output.vtk_every == 0 || t >= out->t_end))
    ANCF_CALL(write_vtu(out, step, t, q, err));
  if (out->interrupt && *out->interrupt)
    return ancf_fail(err, ANCF_ERR_SOLVE,
                     "interrupted (SIGINT) at t = %.9g: every step up to it is "
                     "in %s/probes.csv",
                     t, out->directory);
  if (out->progress) {
    double el = ancf_wall_seconds() - out->start_wall;
    double left = t > 0.0 ? el * (out->t_end - t) / t : 0.0;
    fprintf(stderr, "\rstep %6ld  t = %-10.6g  newton %2d  elapsed %7.2f s  "
                    "left ~%7.2f s ",
            step, t, newton_iterations, el, left);
    fflush(stderr);
  }
  return ANCF_OK;
}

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
static void json_timings(FILE *f, const ancf_model *m,
                         const ancf_run_stats *st) {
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
                          : 0.0);
  double steps = st->steps > 0 ? (double)st->steps : NAN;
  fprintf(f, ",\n  \"timings\": {\n    \"clock\": \"CLOCK_MONOTONIC\",\n"
             "    \"jacobian\": \"%s\",\n    \"linear_solver\": \"%s\",\n",
          m->jacobian_finite_difference ? "finite_difference" : "analytic",
          !lin ? "sundials_klu"
               : T->linear_solver == ANCF_LINEAR_UMFPACK ? "umfpack" : "klu");
  json_timer(f, "element_forces", &T->element_forces, 1, ",");
  json_timer(f, "element_jacobians", &T->element_jacobians, 1, ",");
  json_timer(f, "residual_assembly", &T->residual_assembly, 1, ",");
  json_timer(f, "jacobian_assembly", &T->jacobian_assembly, 1, ",");
  json_timer(f, "factorization_symbolic", &T->symbolic, lin, ",");
  json_timer(f, "factorization_numeric", &T->numeric, lin, ",");
  json_timer(f, "solves", &T->solves, lin, ",");
  fprintf(f, "    \"other_seconds\": ");
  json_number(f, st->wall_seconds - accounted);
  fprintf(f, ",\n    \"us_per_element_force\": ");
  json_number(f, us_force);
  fprintf(f, ",\n    \"us_per_element_jacobian\": ");
  json_number(f, us_jac);
  fprintf(f, ",\n    \"ms_per_step\": ");
  json_number(f, 1e3 * st->wall_seconds / steps);
  fprintf(f, ",\n    \"newton_iterations_per_step\": ");
  json_number(f, (double)st->newton_iterations / steps);
  fprintf(f, ",\n    \"jacobians_per_step\": ");
  json_number(f, (double)st->jacobian_evaluations / steps);
  fprintf(f, ",\n    \"peak_resident_mb\": ");
  json_number(f, peak_mb);
  fprintf(f, "\n  }");
}

int ancf_output_close(ancf_output *out, const ancf_run_stats *st, int status,
                      const char *message, ancf_error *err) {
  const ancf_model *m = out->model;
  if (out->progress)
    fprintf(stderr, "\n");
  if (out->probes)
    fclose(out->probes);
  out->probes = NULL;
  if (out->pvd) {
    fprintf(out->pvd, "</Collection>\n</VTKFile>\n");
    fclose(out->pvd);
    out->pvd = NULL;
  }
  char path[1200], tmp[1300];
  snprintf(path, sizeof path, "%s/summary.json", out->directory);
  snprintf(tmp, sizeof tmp, "%s.tmp", path);
  FILE *f = fopen(tmp, "w");
  if (!f) {
    free(out->last_q);
    out->last_q = NULL;
    return ancf_fail(err, ANCF_ERR_IO, "cannot write %s: %s", tmp,
                     strerror(errno));
  }
  fprintf(f, "{\n  \"case\": ");
  json_string(f, m->case_name);
  fprintf(f, ",\n  \"case_file\": ");
  json_string(f, m->case_path);
  fprintf(f, ",\n  \"solver\": ");
  json_string(f, m->solver->name);
  fprintf(f, ",\n  \"status\": \"%s\",\n  \"message\": ",
          status == ANCF_OK ? "ok" : "failed");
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
  int nt = ancf_model_element_counts(m, names, counts, 16);
  for (int i = 0; i < nt; i++) {
    fprintf(f, "%s", i ? ", " : "");
    json_string(f, names[i]);
    fprintf(f, ": %d", counts[i]);
  }
  fprintf(f, "},\n  \"steps\": %ld,\n  \"failed_steps\": %ld,\n"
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
  fprintf(f, ", \"rejected\": %ld},\n  \"probes\": {", st->failed_steps);
  for (int p = 0; p < m->nprobes; p++) {
    int off = m->node_offset[m->probes[p].node];
    const double *q = out->last_q;
    fprintf(f, "%s\n    ", p ? "," : "");
    json_string(f, m->probes[p].name);
    fprintf(f, ": {\"x\": ");
    json_number(f, q[off]);
    fprintf(f, ", \"y\": ");
    json_number(f, q[off + 1]);
    fprintf(f, ", \"z\": ");
    json_number(f, q[off + 2]);
    fprintf(f, ", \"ux\": ");
    json_number(f, q[off] - m->q_ref[off]);
    fprintf(f, ", \"uy\": ");
    json_number(f, q[off + 1] - m->q_ref[off + 1]);
    fprintf(f, ", \"uz\": ");
    json_number(f, q[off + 2] - m->q_ref[off + 2]);
    fprintf(f, "}");
  }
  fprintf(f, "%s}", m->nprobes ? "\n  " : "");
  if (out->monitors) {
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
  json_timings(f, m, st);
  fprintf(f, ",\n  \"t\": ");
  json_number(f, out->last_t);
  fprintf(f, "\n}\n");
  free(out->last_q);
  out->last_q = NULL;
  if (fclose(f) != 0 || rename(tmp, path) != 0)
    return ancf_fail(err, ANCF_ERR_IO, "cannot write %s", path);
  return ANCF_OK;
}
