/* bench_write.c - the outputs of `ancf bench` (bench_internal.h):
 * bench.csv (one row per run, errors to the last bit), bench.md (the
 * table, with the error's definition and the timing note), and the
 * work-precision plot: bench.dat, bench.gp, run through gnuplot into
 * bench.svg and bench.png. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "engine/base/file.h"
#include "engine/cli/bench_internal.h"

/* bench.csv: one row per run (a failed run's error is NaN; errors to the
 * last bit, %.17g, so that runs can be compared exactly). */
static int bench_write_csv(const bench *B, ancf_error *err) {
  char path[1300];
  snprintf(path, sizeof path, "%s/bench.csv", B->out);
  FILE *f = fopen(path, "w");
  if (!f)
    return ancf_fail(err, ANCF_ERR_IO, "cannot write %s", path);
  fprintf(f, "case,solver,setting,cpu_seconds,error,steps,newton_iterations,"
             "jacobians,dofs\n");
  for (int i = 0; i < B->nruns; i++) {
    const bench_run *r = &B->runs[i];
    fprintf(f, "%s,%s,%s,%.6g,%.17g,%ld,%ld,%ld,%d\n", B->case_name, r->series,
            r->setting, r->cpu, r->ok ? r->error : NAN, r->steps, r->newton,
            r->jacobians, r->dofs);
  }
  return ancf_file_close(f, path, 0, err);
}

/* bench.md: the title, the note and a table of the runs. */
static int bench_write_md(const bench *B, const char *title, const char *note,
                          ancf_error *err) {
  char path[1300];
  snprintf(path, sizeof path, "%s/bench.md", B->out);
  FILE *f = fopen(path, "w");
  if (!f)
    return ancf_fail(err, ANCF_ERR_IO, "cannot write %s", path);
  fprintf(f, "# %s: %s\n\n%s\n\n%s\n\n| solver | setting | %s | error | steps | "
             "Newton | Jacobians | dofs |\n| --- | --- | ---: | ---: | ---: | "
             "---: | ---: | ---: |\n",
          B->case_name, title, note,
          B->jobs > 1
              ? "Times: the wall seconds of each run measured inside it "
                "(summary.json), with the runs taken several at a time, one "
                "per core (ancf bench --jobs; docs/campaigns.md)."
              : "Times: the CPU seconds of each run, one after the other in "
                "one process (clock(), solver.threads=1).",
          B->jobs > 1 ? "wall s" : "CPU s");
  for (int i = 0; i < B->nruns; i++) {
    const bench_run *r = &B->runs[i];
    if (r->ok)
      fprintf(f, "| %s | %s | %.3f | %.3e | %ld | %ld | %ld | %d |\n",
              r->series, r->setting, r->cpu, r->error, r->steps, r->newton,
              r->jacobians, r->dofs);
    else
      fprintf(f, "| %s | %s | %.3f | failed | %ld | %ld | %ld | %d |\n",
              r->series, r->setting, r->cpu, r->steps, r->newton, r->jacobians,
              r->dofs);
  }
  return ancf_file_close(f, path, 0, err);
}

/* The distinct series of the runs, in order of first appearance; returns
 * how many. */
static int bench_series_names(const bench *B, char series[][64]) {
  int ns = 0;
  for (int i = 0; i < B->nruns; i++) {
    int k;
    for (k = 0; k < ns; k++)
      if (strcmp(series[k], B->runs[i].series) == 0)
        break;
    if (k == ns)
      snprintf(series[ns++], 64, "%s", B->runs[i].series);
  }
  return ns;
}

/* bench.dat: one gnuplot data block per series, then one of the failed
 * or exact runs; *nfailed: how many runs that last block holds. */
static int bench_write_dat(const bench *B, char series[][64], int ns,
                           int *nfailed, ancf_error *err) {
  char path[1300];
  snprintf(path, sizeof path, "%s/bench.dat", B->out);
  FILE *f = fopen(path, "w");
  if (!f)
    return ancf_fail(err, ANCF_ERR_IO, "cannot write %s", path);
  /* failed runs (no error figure) are drawn as crosses above the largest
   * error, labelled with their setting, so that they do not vanish */
  double top = 0.0;
  *nfailed = 0;
  for (int i = 0; i < B->nruns; i++) {
    const bench_run *r = &B->runs[i];
    if (r->ok && isfinite(r->error))
      top = fmax(top, r->error);
    *nfailed += !(r->ok && r->error > 0.0 && isfinite(r->error));
  }
  top = top > 0.0 ? 4.0 * top : 1.0;
  for (int k = 0; k <= ns; k++) {
    fprintf(f, "# %s\n", k < ns ? series[k] : "failed or exact (no error)");
    for (int i = 0; i < B->nruns; i++) {
      const bench_run *r = &B->runs[i];
      int good = r->ok && r->error > 0.0 && isfinite(r->error);
      if (k < ns ? good && strcmp(r->series, series[k]) == 0 : !good)
        fprintf(f, "%.6g %.6g \"%s%s\"\n", fmax(r->cpu, 1e-4),
                k < ns ? r->error : top, r->setting, k < ns ? "" : " failed");
    }
    fprintf(f, "\n\n");
  }
  return ancf_file_close(f, path, 0, err);
}

/* bench.gp: the gnuplot script drawing bench.dat into bench.svg and
 * bench.png. */
static int bench_write_gp(const bench *B, const char *title,
                          char series[][64], int ns, int nfailed,
                          ancf_error *err) {
  char path[1300];
  snprintf(path, sizeof path, "%s/bench.gp", B->out);
  FILE *f = fopen(path, "w");
  if (!f)
    return ancf_fail(err, ANCF_ERR_IO, "cannot write %s", path);
  for (int t = 0; t < 2; t++) {
    fprintf(f, "%s\nset output '%s/bench.%s'\n",
            t ? "set terminal pngcairo size 900,600"
              : "set terminal svg size 900,600",
            B->out, t ? "png" : "svg");
    /* powers-of-ten ticks (1e-7, not 0.0000001); each point labelled
     * with its setting (h or rtol, load increments) */
    fprintf(f, "set termoption noenhanced\nset logscale xy\nset grid\n"
               "set format x '1e%%T'\nset format y '1e%%T'\n"
               "set key outside right\n"
               "set xlabel 'CPU time of the run (s)'\nset ylabel '%s'\n"
               "set title '%s: %s'\nplot ",
            B->error_label, B->case_name, title);
    for (int k = 0; k < ns; k++)
      fprintf(f, "%s'%s/bench.dat' index %d using 1:2 with linespoints "
                 "title '%s', '' index %d using 1:2:3 with labels "
                 "offset char 1,0.6 font ',7' notitle",
              k ? ", " : "", B->out, k, series[k], k);
    if (nfailed)
      fprintf(f, ", '%s/bench.dat' index %d using 1:2 with points pt 2 ps 2 "
                 "lc rgb 'red' title 'failed (no error)', '' index %d using "
                 "1:2:3 with labels offset char 1,-0.8 font ',7' "
                 "tc rgb 'red' notitle",
              B->out, ns, ns);
    fprintf(f, "\n");
  }
  return ancf_file_close(f, path, 0, err);
}

/* Writes bench.csv, bench.md, bench.dat and bench.gp, then runs gnuplot
 * (its failure is only reported). */
int bench_write(bench *B, const char *title, const char *note,
                       ancf_error *err) {
  ANCF_CALL(bench_write_csv(B, err));
  ANCF_CALL(bench_write_md(B, title, note, err));
  /* gnuplot: one data block per series */
  char series[BENCH_MAX_RUNS][64];
  int ns = bench_series_names(B, series);
  int nfailed = 0;
  ANCF_CALL(bench_write_dat(B, series, ns, &nfailed, err));
  ANCF_CALL(bench_write_gp(B, title, series, ns, nfailed, err));
  char cmd[1400];
  snprintf(cmd, sizeof cmd, "gnuplot '%s/bench.gp' 2>/dev/null", B->out);
  if (system(cmd) != 0)
    fprintf(stderr, "bench: gnuplot failed or is missing (apt-get install "
                    "gnuplot-nox); bench.csv and bench.md are written\n");
  return ANCF_OK;
}
