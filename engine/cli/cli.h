/* cli.h - what the parts of the `ancf` command share: `ancf compare`
 * (compare.c) and `ancf bench` (bench.c), on top of libancf. */
#ifndef ANCF_CLI_H
#define ANCF_CLI_H

#include <stdio.h>

#include "engine/api/ancf.h"

/* Compares dir/probes.csv with a reference table (format in
 * docs/reference-tables.md) and prints the table to report. Returns ANCF_OK
 * if every point is within tolerance, ANCF_ERR_COMPARE if one is not. */
int ancf_compare(const char *probes_csv, const char *reference_csv,
                 FILE *report, ancf_error *err);
/* The same, also giving the largest error over the table (as the table
 * measures it: relative to its scale or to |reference|). report may be a
 * null stream. */
int ancf_compare_worst(const char *probes_csv, const char *reference_csv,
                       FILE *report, double *worst_error, ancf_error *err);

/* Reads and checks a reference table alone (readable, its header names
 * an abscissa and a tolerance, its values finite), so that `ancf compare`
 * refuses a bad table before it runs the case. */
int ancf_compare_check_reference(const char *reference_csv, ancf_error *err);

/* Error against run time (docs/benchmarks.md): sweeps the case's solver
 * settings (dynamics) or its mesh sequence and load increments (statics),
 * writes out_dir/bench.csv, bench.md, bench.svg, bench.png. */
int ancf_bench(const char *case_path, const char *const *sets, int nsets,
               const char *out_dir, ancf_error *err);
/* The same with --jobs N: jobs > 1 runs the sweep's runs through the
 * campaign runner (runner.c), N at a time, each an `ancf run` process; the
 * time of a run is then its own wall_seconds (summary.json), measured
 * inside it. */
int ancf_bench_jobs(const char *case_path, const char *const *sets,
                    int nsets, const char *out_dir, int jobs,
                    ancf_error *err);
/* `ancf bench --kernels CASE`: us per element call of the force, analytic
 * Jacobian and finite-difference Jacobian loops, measured in one process;
 * one JSON line on stdout (docs/performance.md). */
int ancf_bench_kernels(const char *case_path, const char *const *sets,
                       int nsets, ancf_error *err);

/* The campaign runner of the Python package (runner.c): `python3 -c
 * BOOTSTRAP VERB ARGS... --ancf SELF` with the package of this build tree
 * or the installed one. cli_runner_exec replaces the process (it returns
 * only on failure, with the message in err); cli_runner_run waits for it
 * and gives its exit status. */
int cli_runner_exec(const char *verb, const char *const *args, int nargs,
                    ancf_error *err);
int cli_runner_run(const char *verb, const char *const *args, int nargs,
                   int *exit_status, ancf_error *err);

#endif
