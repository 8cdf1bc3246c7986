/* bench_internal.h - the state of one `ancf bench` (bench.c: the sweeps
 * and their errors; bench_write.c: bench.csv, bench.md and the gnuplot
 * plot). Private to engine/cli. */
#ifndef ANCF_BENCH_INTERNAL_H
#define ANCF_BENCH_INTERNAL_H

#include "engine/base/status.h"

#define BENCH_MAX_RUNS 64
/* the runs of one bench: its sweep and the reference candidates' */
#define BENCH_MAX_PLANNED (BENCH_MAX_RUNS + 24)
#define BENCH_MAX_EXTRA 8

/* One run of a bench with --jobs: what to run, and what the runner gave. */
typedef struct bench_planned {
  char case_path[1100];
  char dir[1200];
  int nextra;
  char extra[BENCH_MAX_EXTRA][128]; /* the overrides after the user's */
  int exit_code;                    /* -1: no result                  */
  double wall;
  long steps, newton, jacobians;
  int dofs;
} bench_planned;

enum bench_pass { BENCH_RUN, BENCH_PLAN, BENCH_READ };

typedef struct bench_run {
  char series[64];   /* line of the plot: "generalized_alpha rho 0.9" ...   */
  char setting[128]; /* "h=0.0005" ...                                       */
  double cpu, error;
  long steps, newton, jacobians;
  int dofs, ok;
  char dir[1200];
} bench_run;

typedef struct bench {
  const char *case_path;
  const char *const *sets;
  int nsets;
  const char *out;
  bench_run runs[BENCH_MAX_RUNS];
  int nruns, total;
  char case_name[128];
  char error_label[256]; /* the error's definition, for the plot's y axis */
  int jobs;              /* runs at a time (> 1: through the runner)      */
  int pass;              /* enum bench_pass                               */
  bench_planned planned[BENCH_MAX_PLANNED];
  int nplanned;
} bench;

/* bench.csv, bench.md, bench.dat/.gp and the plot (gnuplot) into B->out;
 * title and note head bench.md (bench_write.c). */
int bench_write(bench *B, const char *title, const char *note,
                ancf_error *err);

#endif
