/* main.c - the `ancf` command line on top of libancf.
 *
 *   ancf run CASE [-o DIR] [--set KEY=VALUE]... [--quiet] [--restart DIR]
 *   ancf check CASE [--set KEY=VALUE]...
 *   ancf compare CASE REFERENCE.csv [--results DIR | -o DIR] [--set ...]
 *   ancf bench CASE [-o DIR] [--set ...]
 *   ancf bench --kernels CASE [--set ...]
 *   ancf sweep CASE|CAMPAIGN [--grid K=A,B]... [-o DIR] [--jobs N | --dask
 *              ADDRESS | --slurm] ...   (the Python campaign runner)
 *
 * Exit codes: the library's status values (engine/base/status.h), listed
 * by exit_codes below, in `ancf --help` and in README.md.
 */
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "engine/api/ancf.h"
#include "engine/cli/cli.h"

/* SIGINT, SIGTERM, SIGHUP (a batch scheduler's stop, a closed terminal):
 * the run stops at the next output row or inside the step it is in, with
 * its outputs complete and valid (the only global of the program: a signal
 * handler needs one; it holds the signal's number). */
static volatile sig_atomic_t interrupted = 0;
static void on_stop_signal(int sig) { interrupted = sig; }

static void catch_stop_signals(void) {
  struct sigaction sa;
  memset(&sa, 0, sizeof sa);
  sa.sa_handler = on_stop_signal;
  sigemptyset(&sa.sa_mask);
  sigaction(SIGINT, &sa, NULL);
  sigaction(SIGTERM, &sa, NULL);
  sigaction(SIGHUP, &sa, NULL);
}

/* The exit codes: one table for `ancf --help` (README.md shows the same). */
static const struct exit_code_row {
  int status;
  const char *meaning;
} exit_codes[] = {
    {ANCF_OK, "ok"},
    {ANCF_ERR_SOLVE, "the solve stopped (or was interrupted); the outputs hold "
                     "every converged step"},
    {ANCF_ERR_INPUT, "bad input (case file, --set or command line): nothing "
                     "was computed"},
    {ANCF_ERR_COMPARE, "out of tolerance (a reference table, the case's "
                       "stability bounds, or an unstable static state under "
                       "stability.require_stable)"},
    {ANCF_ERR_IO, "an output or input file could not be written or read"},
    {ANCF_ERR_MEMORY, "out of memory"},
    {ANCF_ERR_INTERNAL, "internal error (a bug: please report it)"},
    {-1, NULL}};

static void usage(FILE *f) {
  fprintf(f,
          "ancf " ANCF_VERSION " - flexible multibody dynamics with gradient-"
          "deficient ANCF beams and shells\n\n"
          "usage:\n"
          "  ancf run CASE [-o DIR] [--set KEY=VALUE]... [--quiet] "
          "[--restart DIR]\n"
          "  ancf check CASE [--set KEY=VALUE]...\n"
          "  ancf compare CASE REFERENCE.csv [--results DIR | -o DIR] "
          "[--set KEY=VALUE]...\n"
          "  ancf bench CASE [-o DIR] [--set KEY=VALUE]... [--jobs N]  error "
          "against run time\n"
          "  ancf bench --kernels CASE [--set KEY=VALUE]...  us per element "
          "call: force, Jacobian, finite-difference Jacobian\n"
          "  ancf kinds [CATEGORY]   the names a case may use (element, body, "
          "joint, load, ...)\n"
          "  ancf sweep CASE|CAMPAIGN [--grid KEY=A,B]... [-o DIR] [--jobs N "
          "| --dask ADDRESS | --slurm]\n"
          "                          a campaign of runs in parallel, one "
          "table (docs/campaigns.md)\n\n"
          "  --set solver.steps=50   overrides any scalar of the case file\n"
          "  -o DIR                  output directory (default: the case's "
          "output.directory, else out/CASE)\n"
          "  --results DIR           compare an existing run instead of "
          "running the case\n"
          "  --restart DIR           continue a dynamic run from the last "
          "checkpoint in DIR\n"
          "                          (output.checkpoint_every); outputs go on "
          "in DIR\n\n"
          "exit codes:\n");
  for (const struct exit_code_row *r = exit_codes; r->meaning; r++)
    fprintf(f, "  %d  %s\n", r->status, r->meaning);
  fprintf(f, "\nancf VERB --help: a verb's options. ancf --version: the "
             "version.\ncase format: docs/case-format.md\n");
}

/* `ancf VERB --help`: each verb's usage and options. */
static const struct verb_help {
  const char *verb, *text;
} verb_helps[] = {
    {"run",
     "usage: ancf run CASE [-o DIR] [--set KEY=VALUE]... [--quiet] "
     "[--restart DIR]\n\n"
     "Runs the case's solver and writes DIR/probes.csv (a row per converged "
     "step),\nDIR/summary.json and DIR/vtk/ (VTU + PVD, for ParaView).\n\n"
     "  -o, --output DIR   output directory (default: the case's "
     "output.directory,\n                     else out/CASE); locked for "
     "the run\n"
     "  --set KEY=VALUE    overrides a scalar of the case (e.g. "
     "solver.steps=50,\n                     bodies.0.elements=40, "
     "parameters.E=2e11); repeatable\n"
     "  --restart DIR      continues a dynamic run from DIR's last checkpoint"
     "\n                     (output.checkpoint_every); outputs go on in DIR\n"
     "  -q, --quiet        no progress line\n\n"
     "SIGINT, SIGTERM and SIGHUP stop the run cleanly (status interrupted, "
     "exit 1).\n"},
    {"check",
     "usage: ancf check CASE [--set KEY=VALUE]...\n\n"
     "Loads and checks the case as a run does before its first step "
     "(keys, values,\njoints, memory estimate) and prints its sizes; "
     "nothing is computed.\n"},
    {"compare",
     "usage: ancf compare CASE REFERENCE.csv [--results DIR | -o DIR] "
     "[--set KEY=VALUE]...\n\n"
     "Runs the case (or reads an earlier run with --results DIR) and "
     "compares its\nprobes with a reference table "
     "(docs/reference-tables.md); exit 3 if a\npoint is out of tolerance. "
     "The table is checked before the case runs.\n"},
    {"bench",
     "usage: ancf bench CASE [-o DIR] [--set KEY=VALUE]... [--jobs N]\n"
     "       ancf bench --kernels CASE [--set KEY=VALUE]...\n\n"
     "Error against run time: sweeps the solver's step sizes or tolerances "
     "(dynamics)\nor the mesh sequence and load increments (statics); "
     "writes DIR/bench.csv,\nbench.md, bench.svg, bench.png (default DIR: "
     "out/bench_CASE). --kernels: us per\nelement call of the force and "
     "Jacobian loops, one JSON line.\n\n"
     "  --jobs N   N runs at a time through the campaign runner (ancf "
     "sweep's, Python),\n             each an `ancf run` process; the time "
     "of a run is then its own\n             wall time (summary.json), "
     "measured inside it, one run per core:\n             N at most the "
     "cores. Default 1: the runs one after the other in\n             this "
     "process, CPU seconds by clock(). The errors are the same.\n"},
    {"sweep",
     "usage: ancf sweep CASE.yaml [--grid KEY=A,B,...]... [--zip KEY=A,B]... "
     "[-o DIR]\n"
     "       ancf sweep CAMPAIGN.yaml [-o DIR] [--jobs N | --dask ADDRESS | "
     "--slurm [--chunk K]]\n"
     "       ancf sweep --resume DIR | --table DIR\n\n"
     "A campaign: a case plus sets of overrides (a grid, lists taken "
     "together, seeded\nrandom samples), each run an `ancf run` process in "
     "DIR/runs/ID/ (ID: a hash of\nits overrides), the results in one table "
     "DIR/campaign.csv and campaign.jsonl.\nRunning it again runs only what "
     "is missing. Executors: a local pool (--jobs N,\ndefault the cores), "
     "Dask (--dask tcp://host:8786), a Slurm job array (--slurm).\n"
     "Exit 0: every run ok; 1: a run failed or was interrupted, or runs are "
     "left;\n2: bad input (nothing ran); 4: the table could not be written "
     "or the executor\nnot reached.\n\n"
     "ancf sweep is the campaign runner of the Python package: it runs\n"
     "$ANCF_PYTHON (default /usr/bin/python3) on ancf.campaign, the package "
     "of this\nbuild tree or the installed one (cmake -DANCF_PYTHON=ON), and "
     "says so when\neither is missing. docs/campaigns.md.\n"},
    {"kinds",
     "usage: ancf kinds [CATEGORY]\n\n"
     "Prints the names a case file may use, one category per line "
     "(\"joint: spherical,\nhinge, ...\"), from the engine's registries; "
     "with CATEGORY only its names,\none per line.\n"},
    {NULL, NULL}};

/* `ancf kinds [CATEGORY]`: the registries' names (engine/case/case_kinds.c) */
static int cmd_kinds(int argc, char **argv) {
  char buf[4096], cats[512];
  if (argc > 3) {
    fprintf(stderr, "ancf kinds: at most one CATEGORY\n");
    return ANCF_ERR_INPUT;
  }
  if (argc == 3) {
    ancf_error err = {0, ""};
    if (ancf_case_kinds(argv[2], buf, sizeof buf, &err) != ANCF_OK) {
      fprintf(stderr, "ancf kinds: %s\n", err.message);
      return ANCF_ERR_INPUT;
    }
    char *save = NULL;
    for (char *name = strtok_r(buf, ", ", &save); name;
         name = strtok_r(NULL, ", ", &save))
      printf("%s\n", name);
    return 0;
  }
  ancf_case_kinds(NULL, cats, sizeof cats, NULL);
  char *save = NULL;
  for (char *c = strtok_r(cats, ", ", &save); c;
       c = strtok_r(NULL, ", ", &save)) {
    ancf_case_kinds(c, buf, sizeof buf, NULL);
    printf("%s: %s\n", c, buf);
  }
  return 0;
}

/* A status of the library is its exit code; anything else is a bug. */
static int exit_code(int rc) {
  for (const struct exit_code_row *r = exit_codes; r->meaning; r++)
    if (r->status == rc)
      return rc;
  return ANCF_ERR_INTERNAL;
}

static int verb_help(const char *verb) {
  for (const struct verb_help *h = verb_helps; h->verb; h++)
    if (strcmp(h->verb, verb) == 0) {
      fputs(h->text, stdout);
      printf("\nancf --help: all verbs and the exit codes.\n");
      return 0;
    }
  return ANCF_ERR_INTERNAL;
}

/* `ancf sweep ...`: the campaign runner (runner.c) takes over the process;
 * --help shows this verb's text, then the runner's options. */
static int cmd_sweep(int argc, char **argv) {
  ancf_error err = {0, ""};
  for (int i = 2; i < argc; i++)
    if (strcmp(argv[i], "--help") == 0 || strcmp(argv[i], "-h") == 0) {
      verb_help("sweep");
      const char *help[] = {"--help"};
      int status = 0;
      printf("\nits options (from the runner):\n\n");
      fflush(stdout);
      if (cli_runner_run("sweep", help, 1, &status, &err) != ANCF_OK)
        fprintf(stderr, "%s\n", err.message);
      return 0;
    }
  cli_runner_exec("sweep", (const char *const *)argv + 2, argc - 2, &err);
  fprintf(stderr, "%s\n", err.message);
  return exit_code(err.code ? err.code : ANCF_ERR_INPUT);
}

enum cli_verb { VERB_RUN, VERB_CHECK, VERB_COMPARE, VERB_BENCH };

typedef struct cli_args {
  int verb;
  const char *case_path, *ref_path, *dir, *results, *restart;
  const char **sets;
  int nsets, quiet, kernels, jobs;
} cli_args;

/* Parses argv[2..]; returns -1 to go on, else the exit code. */
static int parse_args(int argc, char **argv, cli_args *A) {
  const char *cmd = argv[1];
  for (int i = 2; i < argc; i++) {
    const char *a = argv[i];
    if ((strcmp(a, "-o") == 0 || strcmp(a, "--output") == 0) && i + 1 < argc)
      A->dir = argv[++i];
    else if (strcmp(a, "--set") == 0 && i + 1 < argc)
      A->sets[A->nsets++] = argv[++i];
    else if (strncmp(a, "--set=", 6) == 0)
      A->sets[A->nsets++] = a + 6;
    else if (strcmp(a, "--results") == 0 && i + 1 < argc &&
             A->verb == VERB_COMPARE)
      A->results = argv[++i];
    else if (strcmp(a, "--restart") == 0 && i + 1 < argc &&
             A->verb == VERB_RUN)
      A->restart = argv[++i];
    else if (strcmp(a, "--quiet") == 0 || strcmp(a, "-q") == 0)
      A->quiet = 1;
    else if (strcmp(a, "--kernels") == 0 && A->verb == VERB_BENCH)
      A->kernels = 1;
    else if ((strcmp(a, "--jobs") == 0 || strcmp(a, "-j") == 0) &&
             i + 1 < argc && A->verb == VERB_BENCH) {
      char *end = NULL;
      long jobs = strtol(argv[++i], &end, 10);
      if (!end || *end || jobs < 1 || jobs > 4096) {
        fprintf(stderr, "ancf bench: --jobs takes a whole number of at "
                        "least 1, got '%s'\n", argv[i]);
        return ANCF_ERR_INPUT;
      }
      A->jobs = (int)jobs;
    }
    else if (strcmp(a, "--help") == 0 || strcmp(a, "-h") == 0)
      return verb_help(cmd);
    else if (a[0] == '-') {
      fprintf(stderr, "ancf %s: unknown option '%s'\n", cmd, a);
      return ANCF_ERR_INPUT;
    } else if (!A->case_path)
      A->case_path = a;
    else if (A->verb == VERB_COMPARE && !A->ref_path)
      A->ref_path = a;
    else {
      fprintf(stderr, "ancf %s: unexpected argument '%s'\n", cmd, a);
      return ANCF_ERR_INPUT;
    }
  }
  if (!A->case_path || (A->verb == VERB_COMPARE && !A->ref_path)) {
    usage(stderr);
    return ANCF_ERR_INPUT;
  }
  if (A->restart && A->dir && strcmp(A->restart, A->dir) != 0) {
    fprintf(stderr,
            "ancf run: --restart %s continues the outputs in %s; leave out "
            "-o %s\n",
            A->restart, A->restart, A->dir);
    return ANCF_ERR_INPUT;
  }
  if (A->restart)
    A->dir = A->restart;
  return -1;
}

static int cmd_bench(const cli_args *A) {
  ancf_error err;
  err.message[0] = '\0';
  if (A->kernels) {
    int rc = ancf_bench_kernels(A->case_path, A->sets, A->nsets, &err);
    if (rc != ANCF_OK)
      fprintf(stderr, "%s\n", err.message);
    return exit_code(rc);
  }
  char bdir[1100];
  if (A->dir)
    snprintf(bdir, sizeof bdir, "%s", A->dir);
  else {
    const char *base = strrchr(A->case_path, '/');
    snprintf(bdir, sizeof bdir, "out/bench_%s", base ? base + 1 : A->case_path);
    char *dot = strrchr(bdir, '.');
    if (dot)
      *dot = '\0';
  }
  int rc = ancf_bench_jobs(A->case_path, A->sets, A->nsets, bdir,
                           A->jobs > 0 ? A->jobs : 1, &err);
  if (rc != ANCF_OK)
    fprintf(stderr, "%s\n", err.message);
  else
    fprintf(stderr,
            "bench written to %s/ (bench.csv, bench.md, bench.svg, "
            "bench.png)\n",
            bdir);
  return exit_code(rc);
}

static void print_check(const cli_args *A, const ancf_case *c) {
  const ancf_scene *m = c->scene;
  printf("%s: ok: case '%s', %d bodies, %d elements, %d nodes, %d "
         "coordinates (%d free), %d load(s) (%d element or node loads), "
         "%d probes, solver %s; "
         "estimated memory %.0f MiB (limit %.0f MiB)\n",
         A->case_path, c->name, m->nbodies, m->nelements, m->nnodes,
         m->ncoord, m->ndof, c->nload_entries, m->nloads, c->nprobes,
         c->solver->name,
         c->limits.memory_estimate / 1048576.0,
         c->limits.max_memory / 1048576.0);
}

/* `ancf run` (and the run of `ancf compare`). */
static int cmd_run(const cli_args *A, const ancf_case *c, const char *out_dir,
                   ancf_error *err) {
  ancf_run_stats st;
  int progress = A->quiet || A->verb != VERB_RUN ? ANCF_PROGRESS_NONE
                 : isatty(2)                     ? ANCF_PROGRESS_TERMINAL
                                                 : ANCF_PROGRESS_LOG;
  catch_stop_signals();
  int rc = A->restart ? ancf_run_restart(c, out_dir, progress, &interrupted,
                                         &st, err)
                      : ancf_run_interruptible(c, out_dir, progress,
                                               &interrupted, &st, err);
  if (rc == ANCF_ERR_INPUT) { /* --restart refused: nothing was run */
    fprintf(stderr, "%s\n", err->message);
    return rc;
  }
  if (rc == ANCF_ERR_SOLVE) {
    fprintf(stderr, "%s\nresults up to the last converged step are in %s/\n",
            err->message, out_dir);
    return rc;
  }
  if (rc != ANCF_OK) {
    fprintf(stderr, "%s\n", err->message);
    return rc;
  }
  if (!A->quiet)
    fprintf(stderr,
            "%s: ok: %ld steps, %ld Newton iterations, %.3f s; results in "
            "%s/\n",
            c->name, st.steps, st.newton_iterations, st.wall_seconds,
            out_dir);
  return ANCF_OK;
}

static int cmd_case(const cli_args *A) {
  ancf_error err;
  err.message[0] = '\0';
  ancf_case *c = NULL;
  int rc = ancf_case_load(A->case_path, A->sets, A->nsets, &c, &err);
  if (rc != ANCF_OK) {
    fprintf(stderr, "%s\n", err.message);
    return exit_code(rc);
  }
  if (A->verb == VERB_CHECK) {
    print_check(A, c);
    ancf_case_free(c);
    return 0;
  }
  /* the table before the run: a missing or malformed table must not cost
   * a whole run first */
  if (A->verb == VERB_COMPARE &&
      (rc = ancf_compare_check_reference(A->ref_path, &err)) != ANCF_OK) {
    fprintf(stderr, "%s\n", err.message);
    ancf_case_free(c);
    return exit_code(rc);
  }
  char out_dir[1100];
  snprintf(out_dir, sizeof out_dir, "%s",
           A->results ? A->results : A->dir ? A->dir : c->output.directory);
  if (!A->results)
    rc = cmd_run(A, c, out_dir, &err);
  if (rc == ANCF_OK && A->verb == VERB_COMPARE) {
    char probes[1200];
    snprintf(probes, sizeof probes, "%s/probes.csv", out_dir);
    printf("case %s against %s\n", A->case_path, A->ref_path);
    rc = ancf_compare(probes, A->ref_path, stdout, &err);
    if (rc != ANCF_OK && rc != ANCF_ERR_COMPARE)
      fprintf(stderr, "%s\n", err.message);
  }
  ancf_case_free(c);
  return exit_code(rc);
}

/* OpenBLAS starts one worker thread per core when it is loaded, before
 * main, unless OPENBLAS_NUM_THREADS says otherwise; each worker then
 * allocates a 128 MB buffer, and where the address space is limited below
 * that (`ulimit -v`), its allocation retries for ever and the process
 * hangs (OpenBLAS 0.3.21; tests/check_exit_codes.py). A run sets its own
 * count anyway (solver.blas_threads, default 1: engine/linalg/blas.c), so
 * the command starts itself again with OPENBLAS_NUM_THREADS=1 when the
 * variable is not set: no worker is started that no run asked for. A
 * failed exec goes on as it is. */
static void blas_single_threaded_start(char **argv) {
  if (getenv("OPENBLAS_NUM_THREADS"))
    return;
  if (setenv("OPENBLAS_NUM_THREADS", "1", 1) != 0)
    return;
  execv("/proc/self/exe", argv);
}

int main(int argc, char **argv) {
  blas_single_threaded_start(argv);
  if (argc < 2) {
    usage(stderr);
    return ANCF_ERR_INPUT;
  }
  const char *cmd = argv[1];
  if (strcmp(cmd, "-h") == 0 || strcmp(cmd, "--help") == 0 ||
      strcmp(cmd, "help") == 0) {
    usage(stdout);
    return 0;
  }
  if (strcmp(cmd, "--version") == 0) {
    printf("ancf %s\n", ANCF_VERSION);
    return 0;
  }
  if (strcmp(cmd, "sweep") == 0)
    return cmd_sweep(argc, argv);
  if (strcmp(cmd, "kinds") == 0)
    return argc == 3 && (strcmp(argv[2], "--help") == 0 ||
                         strcmp(argv[2], "-h") == 0)
               ? verb_help("kinds")
               : cmd_kinds(argc, argv);
  static const char *const verbs[] = {"run", "check", "compare", "bench",
                                      NULL};
  cli_args A;
  memset(&A, 0, sizeof A);
  A.verb = -1;
  for (int v = 0; verbs[v]; v++)
    if (strcmp(cmd, verbs[v]) == 0)
      A.verb = v;
  if (A.verb < 0) {
    fprintf(stderr, "ancf: unknown command '%s'\n\n", cmd);
    usage(stderr);
    return ANCF_ERR_INPUT;
  }
  A.sets = calloc((size_t)argc, sizeof *A.sets);
  if (!A.sets)
    return ANCF_ERR_MEMORY;
  int rc = parse_args(argc, argv, &A);
  if (rc < 0)
    rc = A.verb == VERB_BENCH ? cmd_bench(&A) : cmd_case(&A);
  free(A.sets);
  return rc;
}
