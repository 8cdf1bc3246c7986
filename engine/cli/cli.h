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
/* `ancf bench --kernels CASE`: us per element call of the force, analytic
 * Jacobian and finite-difference Jacobian loops, measured in one process;
 * one JSON line on stdout (docs/performance.md). */
int ancf_bench_kernels(const char *case_path, const char *const *sets,
                       int nsets, ancf_error *err);

#endif
