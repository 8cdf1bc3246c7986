/* bench.c - `ancf bench CASE`: error against run time.
 *
 * Dynamics (the case's solver is dynamic): the same case is run with the
 * sweep of every dynamic solver (solver.h bench_sweep; the driver's
 * helpers in stepper.h), from coarse to fine: generalized-alpha at fixed
 * h from 16 h0 (two rho_inf) and with adaptive steps, IDA in both
 * formulations, the explicit Runge-Kutta method with adaptive steps. The
 * error of a run is the largest distance, over the output times and the
 * probes, between its probe positions and a reference's, relative to
 * bench.length (default: the size of the scene). The reference is the
 * case's reference table when it has one (bench.reference: the columns t
 * and <probe>.x/y/z, an `# estimated_error:` comment for its own error),
 * else the most accurate of the dynamic solvers' reference candidates
 * (solver.h bench_reference: three runs of increasing accuracy), accepted
 * only when the three differ with the method's order (within 0.5); when
 * none is accepted, bench.md says the error could not be estimated and
 * the figures are distances to the finest run.
 * Statics: every case of bench.meshes against its reference table, and the
 * case itself with solver.steps from bench.steps against bench.reference;
 * the error of a run is the largest error of the table.
 * CPU seconds by clock() around each run (one process; solver.threads=1,
 * as clock() sums the threads). With --jobs N > 1 the bench runs twice:
 * a first pass only plans its runs (the case, the overrides, the folder of
 * each), the campaign runner (runner.c, python/ancf/campaign.py `runs`)
 * runs them N at a time as `ancf run` processes, and the second pass reads
 * them back in the order of the first: the same probes.csv files, so the
 * same errors to the last bit; the time of a run is then its own
 * wall_seconds of summary.json (measured inside the run, solver.threads=1:
 * one run per core).
 * Writes bench.csv, bench.md, and a work-precision plot bench.svg and
 * bench.png (log-log error vs CPU seconds, one line per solver
 * configuration) with gnuplot; a progress line per run on stderr.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>

#include "engine/api/ancf.h"
#include "engine/cli/cli.h"
#include "engine/base/file.h"
#include "engine/base/timing.h"
#include "engine/cli/bench_internal.h"
#include "engine/cli/csv.h"

/* The planned run of r->dir (BENCH_READ), or NULL. */
static bench_planned *bench_find_planned(bench *B, const char *dir) {
  for (int i = 0; i < B->nplanned; i++)
    if (strcmp(B->planned[i].dir, dir) == 0)
      return &B->planned[i];
  return NULL;
}

/* BENCH_PLAN: notes the run for the runner; nothing runs. */
static int bench_plan_run(bench *B, const char *case_path, const char **extra,
                          int nextra, bench_run *r, ancf_error *err) {
  if (B->nplanned == BENCH_MAX_PLANNED || nextra > BENCH_MAX_EXTRA)
    return ancf_fail(err, ANCF_ERR_INTERNAL, "bench: too many runs");
  bench_planned *p = &B->planned[B->nplanned++];
  memset(p, 0, sizeof *p);
  snprintf(p->case_path, sizeof p->case_path, "%s", case_path);
  snprintf(p->dir, sizeof p->dir, "%s", r->dir);
  p->nextra = nextra;
  for (int i = 0; i < nextra; i++)
    snprintf(p->extra[i], sizeof p->extra[i], "%s", extra[i]);
  p->exit_code = -1;
  r->ok = 0;
  (void)err;
  return ANCF_OK; /* what follows reads no outputs of this pass: it is
                     done again in BENCH_READ */
}

/* BENCH_READ: the runner's result of the run into r. */
static int bench_read_run(bench *B, bench_run *r, ancf_error *err) {
  const bench_planned *p = bench_find_planned(B, r->dir);
  if (!p || p->exit_code != 0) {
    r->ok = 0;
    return ancf_fail(err, ANCF_ERR_SOLVE, "bench: the run in %s failed",
                     r->dir);
  }
  r->cpu = p->wall;
  r->steps = p->steps;
  r->newton = p->newton;
  r->jacobians = p->jacobians;
  r->dofs = p->dofs;
  r->ok = 1;
  return ANCF_OK;
}

/* Runs case_path with the user's --set plus extra ones into r->dir (in
 * this process, or planned and read back with --jobs). */
static int bench_run_case(bench *B, const char *case_path, const char **extra,
                          int nextra, bench_run *r, ancf_error *err) {
  const char *sets[64];
  int n = 0;
  for (int i = 0; i < B->nsets && n < 58; i++)
    sets[n++] = B->sets[i];
  sets[n++] = "output.vtk=false";
  /* CPU seconds of one thread (clock() sums the threads of a process) */
  sets[n++] = "solver.threads=1";
  for (int i = 0; i < nextra && n < 64; i++)
    sets[n++] = extra[i];
  if (B->pass == BENCH_PLAN)
    return bench_plan_run(B, case_path, sets + B->nsets, n - B->nsets, r,
                          err);
  if (B->pass == BENCH_READ)
    return bench_read_run(B, r, err);
  ancf_case *m;
  ANCF_CALL(ancf_case_load(case_path, sets, n, &m, err));
  ancf_run_stats st;
  clock_t c0 = clock();
  int rc = ancf_run(m, r->dir, 0, &st, err);
  r->cpu = (double)(clock() - c0) / CLOCKS_PER_SEC;
  r->steps = st.steps;
  r->newton = st.newton_iterations;
  r->jacobians = st.jacobian_evaluations;
  r->dofs = m->scene->ndof;
  r->ok = rc == ANCF_OK;
  if (!B->case_name[0])
    snprintf(B->case_name, sizeof B->case_name, "%s", m->name);
  ancf_case_free(m);
  return rc;
}

static void bench_progress(const bench *B, const bench_run *r) {
  if (B->pass == BENCH_PLAN)
    return;
  if (r->ok)
    fprintf(stderr, "[%d/%d] %-28s %-18s %8.2f s  error %.3e\n", B->nruns,
            B->total, r->series, r->setting, r->cpu, r->error);
  else /* a failed run has no error figure: none is printed */
    fprintf(stderr, "[%d/%d] %-28s %-18s %8.2f s  failed\n", B->nruns,
            B->total, r->series, r->setting, r->cpu);
}

/* Largest probe-position distance between a run's probes.csv (path_a)
 * and a reference (path_b: a run's probes.csv or a reference table with
 * the columns t and <probe>.x/y/z), over the rows of equal time (to 1e-9
 * of the time); the probes of the reference only. *rows: how many rows
 * matched (0: no error figure, INFINITY). */
static int bench_distance(const char *path_a, const char *path_b,
                          double *dist, int *rows, ancf_error *err) {
  csv_table a, b;
  ANCF_CALL(csv_read(path_a, &a, NULL, NULL, 0, err));
  int rc = csv_read(path_b, &b, NULL, NULL, 0, err);
  if (rc != ANCF_OK) {
    csv_free(&a);
    return rc;
  }
  int ta = csv_column(&a, "t"), tb = csv_column(&b, "t");
  double d = 0.0;
  int matched = 0;
  for (int ra = 0, rb = 0; ta >= 0 && tb >= 0 && ra < a.nrows; ra++) {
    double t = a.data[(size_t)ra * a.ncols + ta];
    while (rb < b.nrows &&
           b.data[(size_t)rb * b.ncols + tb] < t - 1e-9 * fmax(1.0, fabs(t)))
      rb++;
    if (rb == b.nrows)
      break;
    if (fabs(b.data[(size_t)rb * b.ncols + tb] - t) >
        1e-9 * fmax(1.0, fabs(t)))
      continue;
    matched++;
    for (int c = 0; c < b.ncols; c++) {
      size_t len = strlen(b.names[c]);
      if (len < 3 || strcmp(b.names[c] + len - 2, ".x") != 0 ||
          strncmp(b.names[c], "energy", 6) == 0)
        continue;
      int ca = csv_column(&a, b.names[c]);
      if (ca < 0 || ca + 2 >= a.ncols || c + 2 >= b.ncols)
        continue;
      double s2 = 0.0;
      for (int k = 0; k < 3; k++) {
        double x = a.data[(size_t)ra * a.ncols + ca + k] -
                   b.data[(size_t)rb * b.ncols + c + k];
        s2 += x * x;
      }
      d = fmax(d, sqrt(s2));
    }
  }
  csv_free(&a);
  csv_free(&b);
  *dist = matched ? d : INFINITY;
  *rows = matched;
  return ANCF_OK;
}

/* dir/probes.csv into buf. */
static const char *bench_probes(const char *dir, char *buf, size_t size) {
  snprintf(buf, size, "%s/probes.csv", dir);
  return buf;
}

/* A sweep entry of a solver (solver.h) as the --set list of a run. */
static void bench_sweep_sets(const ancf_bench_sweep *w, const char **extra) {
  for (int i = 0; i < w->nsets; i++)
    extra[i] = w->sets[i];
}

/* One run of a dynamic sweep: its error against the reference run, relative
 * to length; a failed run is kept as failed. */
static void bench_swept_run(bench *B, bench_run *r, const ancf_bench_sweep *w,
                            const char *ref_path, double length) {
  ancf_error e;
  const char *extra[6];
  char probes[1300];
  int rows = 0;
  bench_sweep_sets(w, extra);
  if (bench_run_case(B, B->case_path, extra, w->nsets, r, &e) == ANCF_OK &&
      bench_distance(bench_probes(r->dir, probes, sizeof probes), ref_path,
                     &r->error, &rows, &e) == ANCF_OK)
    r->error /= length;
  else
    r->ok = 0;
  bench_progress(B, r);
}

/* The case as solver S reads it (solver.type=S plus the user's --set). */
static int bench_case_for(const bench *B, const ancf_solver_type *S,
                          ancf_case **out, ancf_error *err) {
  const char *sets[64];
  char type[128];
  int n = 0;
  for (int i = 0; i < B->nsets && n < 63; i++)
    sets[n++] = B->sets[i];
  snprintf(type, sizeof type, "solver.type=%s", S->name);
  sets[n++] = type;
  return ancf_case_load(B->case_path, sets, n, out, err);
}

/* Size of the scene: the default error scale of a dynamic bench. */
static double bench_scene_size(const ancf_scene *m) {
  double lo[3] = {INFINITY, INFINITY, INFINITY};
  double hi[3] = {-INFINITY, -INFINITY, -INFINITY};
  for (int k = 0; k < m->nnodes; k++)
    for (int c = 0; c < 3; c++) {
      lo[c] = fmin(lo[c], m->q_ref[m->node_offset[k] + c]);
      hi[c] = fmax(hi[c], m->q_ref[m->node_offset[k] + c]);
    }
  return sqrt((hi[0] - lo[0]) * (hi[0] - lo[0]) +
              (hi[1] - lo[1]) * (hi[1] - lo[1]) +
              (hi[2] - lo[2]) * (hi[2] - lo[2]));
}

/* The sweep of every dynamic solver of the registry that has one, in
 * registry order, into B->runs (at most BENCH_MAX_RUNS). */
/* 1 if solver S takes part in the case's dynamic bench (bench.solvers,
 * default: every dynamic solver). */
static int bench_selected(const ancf_case *c, const ancf_solver_type *S) {
  if (!(S->flags & ANCF_SOLVER_DYNAMIC))
    return 0;
  if (c->bench.nsolvers == 0)
    return 1;
  for (int i = 0; i < c->bench.nsolvers; i++)
    if (c->bench.solvers[i] == S)
      return 1;
  return 0;
}

static int bench_plan(bench *B, const ancf_case *cs, ancf_bench_sweep *plan,
                      int max, int *count, ancf_error *err) {
  int n = 0;
  for (int i = 0; ancf_solver_at(i); i++) {
    const ancf_solver_type *S = ancf_solver_at(i);
    if (!bench_selected(cs, S) || !S->bench_sweep)
      continue;
    ancf_case *c;
    ANCF_CALL(bench_case_for(B, S, &c, err));
    n += S->bench_sweep(c->solver_config, plan + n, max - n);
    ancf_case_free(c);
  }
  *count = n;
  return ANCF_OK;
}

/* The reference of a dynamic sweep: the case's reference table
 * (bench.reference), or the runs of the first dynamic solver that gives
 * them (solver.h bench_reference), accepted only when the three show the
 * method's order. */
typedef struct bench_reference_info {
  char path[1300];   /* the probes of the reference                        */
  double error;      /* its own error estimate (m; NAN: unknown)           */
  int accepted;      /* 0: the error of the sweep could not be estimated   */
  char what[3000];   /* what it is, for bench.md                           */
  int table;         /* 1: the case's table, 0: a run                       */
} bench_reference_info;

static int bench_reference_table(const ancf_case *c,
                                 bench_reference_info *R, ancf_error *err) {
  char meta[32][512];
  int nmeta = 0;
  csv_table t;
  ANCF_CALL(csv_read(c->bench.reference, &t, meta, &nmeta, 32, err));
  int has_t = csv_column(&t, "t") >= 0;
  csv_free(&t);
  if (!has_t)
    return ancf_fail(err, ANCF_ERR_INPUT,
                     "%s: bench.reference of a dynamic case must have a "
                     "column t (the output times) and <probe>.x, .y, .z",
                     c->bench.reference);
  snprintf(R->path, sizeof R->path, "%s", c->bench.reference);
  R->error = NAN;
  for (int i = 0; i < nmeta; i++)
    if (strncmp(meta[i], "estimated_error:", 16) == 0)
      R->error = strtod(meta[i] + 16, NULL);
  R->accepted = 1;
  R->table = 1;
  snprintf(R->what, sizeof R->what, "the case's reference table %.1100s",
           c->bench.reference);
  return ANCF_OK;
}

/* One solver's candidate reference: its three runs (solver.h
 * bench_reference) into runs/reference_<solver>_<k>; the finest is the
 * candidate, accepted when the differences of the three fall with the
 * method's order; a failed run rejects it. */
static void bench_reference_candidate(bench *B, const ancf_solver_type *S,
                                      bench_reference_info *C) {
  memset(C, 0, sizeof *C);
  C->error = NAN;
  ancf_case *cs;
  ancf_bench_sweep w[3];
  int order = 2, n = 0;
  ancf_error e;
  if (bench_case_for(B, S, &cs, &e) != ANCF_OK) {
    snprintf(C->what, sizeof C->what, "%s: %.1200s", S->name, e.message);
    return;
  }
  n = S->bench_reference(cs->solver_config, w, &order);
  ancf_case_free(cs);
  bench_run ref[3];
  for (int k = 0; k < n && k < 3; k++) {
    bench_run *r = &ref[k];
    memset(r, 0, sizeof *r);
    snprintf(r->series, sizeof r->series, "reference %.50s", S->name);
    snprintf(r->setting, sizeof r->setting, "%.63s", w[k].setting);
    snprintf(r->dir, sizeof r->dir, "%s/runs/reference_%s_%d", B->out,
             S->name, k);
    const char *extra[6];
    bench_sweep_sets(&w[k], extra);
    B->nruns++;
    int rc = bench_run_case(B, B->case_path, extra, w[k].nsets, r, &e);
    bench_progress(B, r);
    if (rc != ANCF_OK) {
      snprintf(C->what, sizeof C->what, "%s at %s failed", S->name,
               r->setting);
      return;
    }
  }
  /* the three levels' differences must fall with the method's order */
  char p0[1300], p1[1300], p2[1300];
  double d1 = NAN, d2 = NAN;
  int rows;
  if (n != 3 ||
      bench_distance(bench_probes(ref[0].dir, p0, sizeof p0),
                     bench_probes(ref[1].dir, p1, sizeof p1), &d1, &rows,
                     &e) != ANCF_OK ||
      bench_distance(p1, bench_probes(ref[2].dir, p2, sizeof p2), &d2, &rows,
                     &e) != ANCF_OK) {
    snprintf(C->what, sizeof C->what, "%s: its reference runs could not be "
                                      "compared",
             S->name);
    return;
  }
  double observed = log2(d1 / d2);
  snprintf(C->path, sizeof C->path, "%s", p2);
  C->error = d2 / (ldexp(1.0, order) - 1.0);
  C->accepted = isfinite(observed) && fabs(observed - order) <= 0.5;
  snprintf(C->what, sizeof C->what,
           "%s at %s (the finest of %s, %s, %s, whose differences %.2e, %.2e "
           "fall with the observed order %.2f against the method's %d%s)",
           S->name, ref[2].setting, ref[0].setting, ref[1].setting,
           ref[2].setting, d1, d2, observed, order,
           C->accepted ? "" : ": not accepted");
}

/* The reference: the case's table, else the most accurate accepted
 * candidate of the dynamic solvers that give one (the smallest estimated
 * error), else none accepted. */
static int bench_reference(bench *B, const ancf_case *c,
                           bench_reference_info *R, ancf_error *err) {
  memset(R, 0, sizeof *R);
  if (c->bench.reference[0])
    return bench_reference_table(c, R, err);
  char others[1600] = "";
  int found = 0;
  for (int i = 0; ancf_solver_at(i); i++) {
    const ancf_solver_type *S = ancf_solver_at(i);
    if (!bench_selected(c, S) || !S->bench_reference)
      continue;
    bench_reference_info C;
    bench_reference_candidate(B, S, &C);
    int better = C.accepted && (!R->accepted || C.error < R->error);
    if (!found || better) {
      if (found) {
        size_t len = strlen(others);
        snprintf(others + len, sizeof others - len, "; %.700s", R->what);
      }
      *R = C;
      found = 1;
    } else {
      size_t len = strlen(others);
      snprintf(others + len, sizeof others - len, "; %.700s", C.what);
    }
  }
  if (!found)
    return ancf_fail(err, ANCF_ERR_INTERNAL,
                     "bench: no dynamic solver gives a reference solution");
  if (others[0]) {
    size_t len = strlen(R->what);
    snprintf(R->what + len, sizeof R->what - len, " (also tried%.1000s)",
             others + 1);
  }
  return ANCF_OK;
}

static int bench_dynamic(bench *B, ancf_case *c, ancf_error *err) {
  double length = c->bench.length > 0.0 ? c->bench.length
                                        : bench_scene_size(c->scene);
  ancf_bench_sweep plan[BENCH_MAX_RUNS];
  int nplan = 0;
  ANCF_CALL(bench_plan(B, c, plan, BENCH_MAX_RUNS, &nplan, err));
  B->total = (c->bench.reference[0] ? 0 : 6) + nplan;
  bench_reference_info R;
  ANCF_CALL(bench_reference(B, c, &R, err));
  if (B->pass != BENCH_PLAN)
    fprintf(stderr, "reference: %s; its estimated error %.3e m%s\n", R.what,
          R.error, R.accepted ? "" : " - NOT ACCEPTED: the errors below are "
                                     "distances to it, not errors");
  B->nruns = 0;
  B->total = nplan;
  for (int k = 0; k < nplan; k++) {
    bench_run *r = &B->runs[B->nruns++];
    memset(r, 0, sizeof *r);
    snprintf(r->series, sizeof r->series, "%.63s", plan[k].series);
    snprintf(r->setting, sizeof r->setting, "%.63s", plan[k].setting);
    snprintf(r->dir, sizeof r->dir, "%s/runs/run_%d", B->out, k);
    bench_swept_run(B, r, &plan[k], R.path, length);
  }
  char note[4000];
  if (R.accepted)
    snprintf(note, sizeof note,
             "Error: max over output times and probes of the position "
             "distance to the reference, relative to %g m. Reference: %s; its "
             "own estimated error %.2e m.",
             length, R.what, R.error);
  else
    snprintf(note, sizeof note,
             "**The error could not be estimated**: the reference runs do "
             "not converge with the method's order (%s), so no run of them "
             "is a reference. The figures below are the distances to the "
             "finest of them, relative to %g m, not errors.",
             R.what, length);
  snprintf(B->error_label, sizeof B->error_label,
           !R.accepted ? "max probe distance to the finest run / L, L = %g m "
                         "(not an error: reference not accepted)"
           : R.table   ? "max probe distance to the reference table / L, L = "
                         "%g m (1)"
                       : "max probe distance to the reference run / L, L = %g "
                         "m (1)",
           length);
  if (B->pass == BENCH_PLAN)
    return ANCF_OK;
  return bench_write(B, "work-precision (dynamics)", note, err);
}

static int bench_static(bench *B, ancf_case *m, ancf_error *err) {
  const ancf_bench_config *c = &m->bench;
  B->total = c->nmeshes + (c->reference[0] ? c->nsteps : 0);
  if (B->total == 0)
    return ancf_fail(err, ANCF_ERR_INPUT,
                     "%s: a static bench needs a bench: block with meshes: "
                     "[{case, reference}] and/or reference: with steps: [...]",
                     B->case_path);
  FILE *null = fopen("/dev/null", "w");
  if (!null)
    return ancf_fail(err, ANCF_ERR_IO, "cannot open /dev/null");
  for (int i = 0; i < c->nmeshes; i++) {
    bench_run *r = &B->runs[B->nruns++];
    memset(r, 0, sizeof *r);
    snprintf(r->series, sizeof r->series, "mesh sequence");
    const char *base = strrchr(c->mesh_case[i], '/');
    snprintf(r->setting, sizeof r->setting, "%.120s",
             base ? base + 1 : c->mesh_case[i]);
    snprintf(r->dir, sizeof r->dir, "%s/runs/mesh_%d", B->out, i);
    ancf_error e;
    char probes[1300];
    snprintf(probes, sizeof probes, "%s/probes.csv", r->dir);
    if (bench_run_case(B, c->mesh_case[i], NULL, 0, r, &e) != ANCF_OK ||
        ancf_compare_worst(probes, c->mesh_reference[i], null, &r->error,
                           &e) == ANCF_ERR_INPUT)
      r->ok = 0;
    bench_progress(B, r);
  }
  for (int i = 0; c->reference[0] && i < c->nsteps; i++) {
    bench_run *r = &B->runs[B->nruns++];
    memset(r, 0, sizeof *r);
    snprintf(r->series, sizeof r->series, "load increments");
    snprintf(r->setting, sizeof r->setting, "steps=%d", c->steps[i]);
    snprintf(r->dir, sizeof r->dir, "%s/runs/steps_%d", B->out, i);
    char s1[64];
    snprintf(s1, sizeof s1, "solver.steps=%d", c->steps[i]);
    const char *extra[1] = {s1};
    ancf_error e;
    char probes[1300];
    snprintf(probes, sizeof probes, "%s/probes.csv", r->dir);
    if (bench_run_case(B, B->case_path, extra, 1, r, &e) != ANCF_OK ||
        ancf_compare_worst(probes, c->reference, null, &r->error, &e) ==
            ANCF_ERR_INPUT)
      r->ok = 0;
    bench_progress(B, r);
  }
  fclose(null);
  snprintf(B->error_label, sizeof B->error_label,
           "largest error over the reference table (relative, 1)");
  if (B->pass == BENCH_PLAN)
    return ANCF_OK;
  return bench_write(B, "error against the published table (statics)",
                     "Error: the largest error over the reference table, as "
                     "the table measures it (relative to |reference| or to "
                     "its stated scale).",
                     err);
}

/* A JSON string. */
static void bench_json_string(FILE *f, const char *s) {
  fputc('"', f);
  for (; *s; s++) {
    unsigned char c = (unsigned char)*s;
    if (c == '"' || c == '\\')
      fprintf(f, "\\%c", c);
    else if (c < 0x20)
      fprintf(f, "\\u%04x", c);
    else
      fputc(c, f);
  }
  fputc('"', f);
}

/* An override "key=value" as the JSON pair ["key", "value"]. */
static void bench_json_set(FILE *f, const char *set) {
  const char *eq = strchr(set, '=');
  char key[256];
  snprintf(key, sizeof key, "%.*s", eq ? (int)(eq - set) : (int)strlen(set),
           set);
  fputc('[', f);
  bench_json_string(f, key);
  fputs(", ", f);
  bench_json_string(f, eq ? eq + 1 : "");
  fputc(']', f);
}

/* out/runs/plan.json: the planned runs for the runner's `runs` verb. */
static int bench_write_plan(const bench *B, const char *plan,
                            const char *table, ancf_error *err) {
  FILE *f = fopen(plan, "w");
  if (!f)
    return ancf_fail(err, ANCF_ERR_IO, "cannot write %s", plan);
  fputs("{\"vtk\": true, \"table\": ", f);
  bench_json_string(f, table);
  fputs(", \"collect\": [[\"summary\", \"steps\"], [\"summary\", "
        "\"newton_iterations\"], [\"summary\", \"jacobian_evaluations\"], "
        "[\"summary\", \"dofs\"]],\n \"runs\": [",
        f);
  for (int i = 0; i < B->nplanned; i++) {
    const bench_planned *p = &B->planned[i];
    fputs(i ? ",\n  {\"case\": " : "\n  {\"case\": ", f);
    bench_json_string(f, p->case_path);
    fputs(", \"dir\": ", f);
    bench_json_string(f, p->dir);
    fputs(", \"set\": [", f);
    for (int k = 0; k < B->nsets + p->nextra; k++) {
      if (k)
        fputs(", ", f);
      bench_json_set(f, k < B->nsets ? B->sets[k] : p->extra[k - B->nsets]);
    }
    fputs("]}", f);
  }
  fputs("]}\n", f);
  return ancf_file_close(f, plan, 0, err);
}

/* The planned runs through the campaign runner, jobs at a time; their
 * results (exit code, wall seconds, counters) into B->planned. */
static int bench_run_planned(bench *B, ancf_error *err) {
  char plan[1300], table[1300], jobs[32];
  snprintf(plan, sizeof plan, "%s/runs/plan.json", B->out);
  snprintf(table, sizeof table, "%s/runs/plan_results.csv", B->out);
  snprintf(jobs, sizeof jobs, "%d", B->jobs);
  ANCF_CALL(bench_write_plan(B, plan, table, err));
  remove(table);
  fprintf(stderr, "bench: %d runs, %d at a time (the campaign runner)\n",
          B->nplanned, B->jobs);
  const char *args[] = {plan, "--jobs", jobs};
  int status = 0;
  ANCF_CALL(cli_runner_run("runs", args, 3, &status, err));
  if (status != 0)
    return ancf_fail(err, status == ANCF_ERR_INPUT ? ANCF_ERR_INPUT
                                                   : ANCF_ERR_SOLVE,
                     "bench: the campaign runner stopped (exit %d)", status);
  csv_table t;
  ANCF_CALL(csv_read(table, &t, NULL, NULL, 0, err));
  int ci = csv_column(&t, "index"), ce = csv_column(&t, "exit_code");
  int cw = csv_column(&t, "wall_seconds");
  int cs = csv_column(&t, "summary.steps");
  int cn = csv_column(&t, "summary.newton_iterations");
  int cj = csv_column(&t, "summary.jacobian_evaluations");
  int cd = csv_column(&t, "summary.dofs");
  if (ci < 0 || ce < 0 || cw < 0 || cs < 0 || cn < 0 || cj < 0 || cd < 0) {
    csv_free(&t);
    return ancf_fail(err, ANCF_ERR_IO, "%s: not the runner's table", table);
  }
  for (int r = 0; r < t.nrows; r++) {
    const double *row = t.data + (size_t)r * t.ncols;
    int i = (int)row[ci];
    if (i < 0 || i >= B->nplanned)
      continue;
    bench_planned *p = &B->planned[i];
    p->exit_code = isfinite(row[ce]) ? (int)row[ce] : -1;
    p->wall = row[cw];
    p->steps = isfinite(row[cs]) ? (long)row[cs] : 0;
    p->newton = isfinite(row[cn]) ? (long)row[cn] : 0;
    p->jacobians = isfinite(row[cj]) ? (long)row[cj] : 0;
    p->dofs = isfinite(row[cd]) ? (int)row[cd] : 0;
  }
  csv_free(&t);
  return ANCF_OK;
}

static int bench_pass(bench *B, ancf_case *m, int pass, ancf_error *err) {
  B->pass = pass;
  B->nruns = 0;
  return m->solver->flags & ANCF_SOLVER_DYNAMIC ? bench_dynamic(B, m, err)
                                                : bench_static(B, m, err);
}

int ancf_bench_jobs(const char *case_path, const char *const *sets,
                    int nsets, const char *out_dir, int jobs,
                    ancf_error *err) {
  bench *B = calloc(1, sizeof *B);
  if (!B)
    return ancf_fail(err, ANCF_ERR_MEMORY, "out of memory");
  B->case_path = case_path;
  B->sets = sets;
  B->nsets = nsets;
  B->out = out_dir;
  B->jobs = jobs > 1 ? jobs : 1;
  ancf_case *m;
  int rc = ancf_case_load(case_path, sets, nsets, &m, err);
  if (rc != ANCF_OK) {
    free(B);
    return rc;
  }
  char runs[1300];
  snprintf(runs, sizeof runs, "%s", out_dir);
  mkdir(runs, 0777);
  snprintf(runs, sizeof runs, "%s/runs", out_dir);
  mkdir(runs, 0777);
  snprintf(B->case_name, sizeof B->case_name, "%s", m->name);
  if (B->jobs == 1)
    rc = bench_pass(B, m, BENCH_RUN, err);
  else {
    rc = bench_pass(B, m, BENCH_PLAN, err);
    if (rc == ANCF_OK)
      rc = bench_run_planned(B, err);
    if (rc == ANCF_OK)
      rc = bench_pass(B, m, BENCH_READ, err);
  }
  ancf_case_free(m);
  free(B);
  return rc;
}

int ancf_bench(const char *case_path, const char *const *sets, int nsets,
               const char *out_dir, ancf_error *err) {
  return ancf_bench_jobs(case_path, sets, nsets, out_dir, 1, err);
}

