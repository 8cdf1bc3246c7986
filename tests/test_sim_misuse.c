/* test_sim_misuse.c - the stepping interface of include/ancf/ancf.h used
 * the wrong way, through that header alone: each misuse must give a
 * status and a message, never a hang or a success.
 *   1. a callback calling back into its own sim (advance, step, finish,
 *      init, free from the step callback; advance from a user force,
 *      during ancf_sim_init and during the run) gets ANCF_ERR_INPUT,
 *      "called from its own callback", and the run goes on (the getters
 *      stay allowed); the whole test runs under alarm(): a deadlock
 *      fails it instead of hanging ctest;
 *   2. after a failed ancf_sim_init (a user force returning 1 at the
 *      reference configuration) advance, step and finish return that
 *      status and message, not ANCF_OK;
 *   3. a user force giving a NaN (or Inf) stops the run with
 *      ANCF_ERR_SOLVE and a message naming "user force 1" (its index of
 *      addition, a well-behaved force 0 before it); a user force returning
 *      non-zero with outputs leaves summary.json "status": "failed", not
 *      "interrupted";
 *   4. a run whose initial_state: static fails (ancf_run_file and a sim
 *      with outputs), or whose probes.csv cannot be written (a directory
 *      of that name; /dev/full where there is one), writes a summary.json
 *      of status "failed" into its own folder.
 * Usage: test_sim_misuse SOURCE_DIR OUT_DIR */
#include <ancf/ancf.h>

#include <math.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

static int failures;

static void check_true(const char *what, int ok) {
  printf("  [%s] %s\n", ok ? "ok" : "FAIL", what);
  fflush(stdout);
  if (!ok)
    failures++;
}

static char pendulum[1200], cantilever[1200], prebent[1200], out_dir[1200];
static const char *const short_run[] = {"solver.t_end=0.1"};
static const char *const own = "called from its own callback";

static void on_alarm(int sig) {
  (void)sig;
  static const char msg[] = "  [FAIL] hung: a call into a sim from its own "
                            "callback deadlocked\n";
  if (write(STDOUT_FILENO, msg, sizeof msg - 1) < 0)
    _exit(2);
  _exit(1);
}

/* mkdir -p path */
static void make_dirs(const char *path) {
  char p[1400];
  snprintf(p, sizeof p, "%s", path);
  for (char *c = p + 1; *c; c++)
    if (*c == '/') {
      *c = '\0';
      mkdir(p, 0777);
      *c = '/';
    }
  mkdir(p, 0777);
}

static char *read_text(const char *path) {
  FILE *f = fopen(path, "rb");
  if (!f)
    return NULL;
  fseek(f, 0, SEEK_END);
  long n = ftell(f);
  fseek(f, 0, SEEK_SET);
  char *text = malloc((size_t)n + 1);
  if (text && fread(text, 1, (size_t)n, f) != (size_t)n) {
    free(text);
    text = NULL;
  }
  fclose(f);
  if (text)
    text[n] = '\0';
  return text;
}

/* 1 if dir/summary.json exists and has "status": "<status>" and needle */
static int summary_says(const char *dir, const char *status,
                        const char *needle) {
  char path[1400], want[64];
  snprintf(path, sizeof path, "%s/summary.json", dir);
  snprintf(want, sizeof want, "\"status\": \"%s\"", status);
  char *text = read_text(path);
  int ok = text && strstr(text, want) && (!needle || strstr(text, needle));
  if (text && !ok)
    printf("  %s: %.300s\n", path, text);
  if (!text)
    printf("  %s: missing\n", path);
  free(text);
  return ok;
}

/* ---- 1 -------------------------------------------------------------- */
typedef struct reentry {
  ancf_sim *sim;
  int called, rc[5], messages_ok, getter_rc;
} reentry;

static int reenter_step(void *user, long step, double t, const double *q,
                        const double *v) {
  (void)t, (void)q, (void)v;
  reentry *R = user;
  if (step != 2 || R->called)
    return 0;
  R->called = 1;
  R->messages_ok = 1;
  ancf_sim *s = R->sim;
  R->rc[0] = ancf_sim_advance(s, 0.05);
  R->messages_ok &= strstr(ancf_sim_error(s), "ancf_sim_advance") &&
                    strstr(ancf_sim_error(s), own);
  R->rc[1] = ancf_sim_step(s);
  R->messages_ok &= strstr(ancf_sim_error(s), "ancf_sim_step") != NULL;
  R->rc[2] = ancf_sim_finish(s);
  R->messages_ok &= strstr(ancf_sim_error(s), "ancf_sim_finish") != NULL;
  R->rc[3] = ancf_sim_init(s);
  R->messages_ok &= strstr(ancf_sim_error(s), own) != NULL;
  ancf_sim_free(s); /* refused: nothing freed, the message says why */
  R->rc[4] = strstr(ancf_sim_error(s), "ancf_sim_free") ? ANCF_ERR_INPUT
                                                        : ANCF_OK;
  double p[6];
  R->getter_rc = ancf_sim_get_probe(s, 0, p);
  return 0;
}

static int reenter_force(void *user, double t, const double *q,
                         const double *v, double *Q, double *const *dQ_dq) {
  (void)q, (void)v, (void)Q, (void)dQ_dq;
  reentry *R = user;
  if (R->called < 2 && (t == 0.0 || t > 0.02)) {
    R->rc[R->called++] = ancf_sim_advance(R->sim, 1.0);
    R->messages_ok += strstr(ancf_sim_error(R->sim), own) != NULL;
  }
  return 0;
}

static void test_reentry(void) {
  printf("1. a callback calling back into its own sim\n");
  char msg[2048];
  reentry R;
  memset(&R, 0, sizeof R);
  int rc = ancf_sim_load_file(pendulum, short_run, 1, &R.sim, msg, sizeof msg);
  if (rc == ANCF_OK)
    rc = ancf_sim_set_step_callback(R.sim, reenter_step, &R);
  if (rc == ANCF_OK)
    rc = ancf_sim_init(R.sim);
  if (rc == ANCF_OK)
    rc = ancf_sim_advance(R.sim, 0.05);
  check_true("the outer advance returns ANCF_OK (no deadlock)",
             rc == ANCF_OK && R.called);
  printf("  %s\n", ancf_sim_error(R.sim));
  int all = 1;
  for (int i = 0; i < 5; i++)
    all &= R.rc[i] == ANCF_ERR_INPUT;
  check_true("advance, step, finish, init, free from the step callback: "
             "ANCF_ERR_INPUT, \"called from its own callback\"",
             all && R.messages_ok);
  check_true("a getter from the step callback is allowed",
             R.getter_rc == ANCF_OK);
  check_true("the run goes on to its end",
             ancf_sim_finish(R.sim) == ANCF_OK && ancf_sim_finished(R.sim) &&
                 fabs(ancf_sim_time(R.sim) - 0.1) < 1e-9);
  ancf_sim_free(R.sim);
  /* a user force: once inside ancf_sim_init (t = 0, the caller's thread),
   * once in the run (the solver's thread) */
  memset(&R, 0, sizeof R);
  rc = ancf_sim_load_file(pendulum, short_run, 1, &R.sim, msg, sizeof msg);
  if (rc == ANCF_OK)
    rc = ancf_sim_add_force(R.sim, reenter_force, &R);
  if (rc == ANCF_OK)
    rc = ancf_sim_init(R.sim);
  if (rc == ANCF_OK)
    rc = ancf_sim_finish(R.sim);
  check_true("advance from a user force, in init and in the run: "
             "ANCF_ERR_INPUT both times, the run ends",
             rc == ANCF_OK && R.called == 2 && R.rc[0] == ANCF_ERR_INPUT &&
                 R.rc[1] == ANCF_ERR_INPUT && R.messages_ok == 2);
  ancf_sim_free(R.sim);
}

/* ---- 2 -------------------------------------------------------------- */
static int failing_force(void *user, double t, const double *q,
                         const double *v, double *Q, double *const *dQ_dq) {
  (void)q, (void)v, (void)Q, (void)dQ_dq;
  const double *from = user;
  return t >= *from ? 1 : 0;
}

static void test_after_failed_init(void) {
  printf("2. stepping after a failed ancf_sim_init\n");
  ancf_sim *s = NULL;
  char msg[2048], init_msg[2048];
  static const double from_start = -INFINITY;
  int rc = ancf_sim_load_file(cantilever, NULL, 0, &s, msg, sizeof msg);
  if (rc == ANCF_OK)
    rc = ancf_sim_add_force(s, failing_force, (void *)&from_start);
  check_true("loads", rc == ANCF_OK);
  int init_rc = ancf_sim_init(s);
  snprintf(init_msg, sizeof init_msg, "%s", ancf_sim_error(s));
  printf("  init: %d, %s\n", init_rc, init_msg);
  check_true("init: ANCF_ERR_SOLVE naming user force 0",
             init_rc == ANCF_ERR_SOLVE && strstr(init_msg, "user force 0"));
  int rc_a = ancf_sim_advance(s, 0.5);
  int same_a = strcmp(ancf_sim_error(s), init_msg) == 0;
  int rc_s = ancf_sim_step(s);
  int same_s = strcmp(ancf_sim_error(s), init_msg) == 0;
  int rc_f = ancf_sim_finish(s);
  int same_f = strcmp(ancf_sim_error(s), init_msg) == 0;
  printf("  advance %d, step %d, finish %d\n", rc_a, rc_s, rc_f);
  check_true("advance, step, finish: the init's status and message",
             rc_a == init_rc && rc_s == init_rc && rc_f == init_rc &&
                 same_a && same_s && same_f);
  check_true("no state to read: time NaN, steps -1",
             isnan(ancf_sim_time(s)) && ancf_sim_steps(s) == -1);
  ancf_sim_free(s);
}

/* ---- 3 -------------------------------------------------------------- */
/* the pendulum's coordinates */
static int ncoord;

/* NaN or Inf (*user) on every coordinate after t = 0.02 */
static int nan_force(void *user, double t, const double *q, const double *v,
                     double *Q, double *const *dQ_dq) {
  (void)q, (void)v, (void)dQ_dq;
  const double *value = user;
  for (int i = 0; t > 0.02 && i < ncoord; i++)
    Q[i] = *value;
  return 0;
}

static int zero_force(void *user, double t, const double *q, const double *v,
                      double *Q, double *const *dQ_dq) {
  (void)user, (void)t, (void)q, (void)v, (void)Q, (void)dQ_dq;
  return 0;
}

/* The pendulum's short run with forces zero_force, then f(user); its
 * outputs in out_dir/name. Returns the finish's status, message in msg. */
static int run_with_force(const char *name, ancf_user_force f, void *user,
                          char *dir, size_t dir_size, char *msg,
                          size_t size) {
  ancf_sim *s = NULL;
  snprintf(dir, dir_size, "%s/%s", out_dir, name);
  int rc = ancf_sim_load_file(pendulum, short_run, 1, &s, msg, size);
  if (rc == ANCF_OK) {
    ncoord = ancf_sim_size(s, ANCF_SIZE_COORDINATES);
    rc = ancf_sim_add_force(s, zero_force, NULL);
  }
  if (rc == ANCF_OK)
    rc = ancf_sim_add_force(s, f, user);
  if (rc == ANCF_OK)
    rc = ancf_sim_set_output(s, dir);
  if (rc == ANCF_OK)
    rc = ancf_sim_init(s);
  if (rc == ANCF_OK)
    rc = ancf_sim_finish(s);
  if (s)
    snprintf(msg, size, "%s", ancf_sim_error(s));
  ancf_sim_free(s);
  printf("  %s: %d, %s\n", name, rc, msg);
  return rc;
}

static void test_user_force_failures(void) {
  printf("3. a user force that fails or gives NaN/Inf\n");
  char dir[1300], msg[2048], what[128];
  static const double bad[2] = {NAN, INFINITY};
  for (int i = 0; i < 2; i++) {
    int rc = run_with_force(i ? "inf_force" : "nan_force", nan_force,
                            (void *)&bad[i], dir, sizeof dir, msg,
                            sizeof msg);
    snprintf(what, sizeof what,
             "%s in Q: ANCF_ERR_SOLVE naming \"user force 1\", not finite",
             i ? "Inf" : "NaN");
    check_true(what, rc == ANCF_ERR_SOLVE && strstr(msg, "user force 1") &&
                         strstr(msg, "not finite"));
    check_true("... summary.json: failed, naming user force 1",
               summary_says(dir, "failed", "user force 1"));
  }
  static const double from = 0.05;
  int rc = run_with_force("failed_force", failing_force, (void *)&from, dir,
                          sizeof dir, msg, sizeof msg);
  check_true("a user force returning 1: ANCF_ERR_SOLVE naming user force 1",
             rc == ANCF_ERR_SOLVE && strstr(msg, "user force 1") &&
                 strstr(msg, "returned 1"));
  check_true("... summary.json: \"status\": \"failed\", not interrupted",
             summary_says(dir, "failed", "user force 1"));
}

/* ---- 4 -------------------------------------------------------------- */
/* the static solve of initial_state cannot converge in one iteration */
static const char *const static_fails[] = {
    "initial_state.static.max_iterations=1", "solver.t_end=0.01"};

static void clear_summary(const char *dir) {
  char path[1400];
  snprintf(path, sizeof path, "%s/summary.json", dir);
  remove(path);
}

static void test_failed_start_summary(void) {
  printf("4. a run that fails before its solver: DIR/summary.json\n");
  char dir[1300], msg[2048];
  snprintf(dir, sizeof dir, "%s/static_fails_run", out_dir);
  clear_summary(dir);
  int rc = ancf_run_file(prebent, static_fails, 2, dir, msg, sizeof msg);
  printf("  ancf_run_file: %d, %.200s\n", rc, msg);
  check_true("initial_state: static fails: ANCF_ERR_SOLVE",
             rc == ANCF_ERR_SOLVE && strstr(msg, "initial_state"));
  check_true("... DIR/summary.json: failed, naming initial_state",
             summary_says(dir, "failed", "initial_state"));
  ancf_sim *s = NULL;
  snprintf(dir, sizeof dir, "%s/static_fails_sim", out_dir);
  clear_summary(dir);
  rc = ancf_sim_load_file(prebent, static_fails, 2, &s, msg, sizeof msg);
  if (rc == ANCF_OK)
    rc = ancf_sim_set_output(s, dir);
  if (rc == ANCF_OK)
    rc = ancf_sim_init(s);
  check_true("the same in a sim with outputs: ANCF_ERR_SOLVE",
             rc == ANCF_ERR_SOLVE);
  ancf_sim_free(s);
  check_true("... DIR/summary.json: failed",
             summary_says(dir, "failed", "initial_state"));
  /* probes.csv cannot be written: a directory of that name */
  char path[1400];
  snprintf(dir, sizeof dir, "%s/probes_unwritable", out_dir);
  snprintf(path, sizeof path, "%s/probes.csv", dir);
  make_dirs(path);
  clear_summary(dir);
  rc = ancf_run_file(cantilever, NULL, 0, dir, msg, sizeof msg);
  printf("  ancf_run_file: %d, %.200s\n", rc, msg);
  check_true("probes.csv a directory: ANCF_ERR_IO",
             rc == ANCF_ERR_IO && strstr(msg, "probes.csv"));
  check_true("... DIR/summary.json: failed, naming probes.csv",
             summary_says(dir, "failed", "probes.csv"));
  struct stat st;
  if (stat("/dev/full", &st) != 0) {
    printf("  (no /dev/full: its case skipped)\n");
    return;
  }
  snprintf(dir, sizeof dir, "%s/probes_full", out_dir);
  snprintf(path, sizeof path, "%s/probes.csv", dir);
  make_dirs(dir);
  remove(path);
  clear_summary(dir);
  check_true("probes.csv -> /dev/full", symlink("/dev/full", path) == 0);
  rc = ancf_run_file(cantilever, NULL, 0, dir, msg, sizeof msg);
  printf("  ancf_run_file: %d, %.200s\n", rc, msg);
  check_true("probes.csv on a full disk: ANCF_ERR_IO",
             rc == ANCF_ERR_IO && strstr(msg, "probes.csv"));
  check_true("... DIR/summary.json: failed",
             summary_says(dir, "failed", "probes.csv"));
  remove(path);
}

int main(int argc, char **argv) {
  if (argc != 3) {
    fprintf(stderr, "usage: test_sim_misuse SOURCE_DIR OUT_DIR\n");
    return 2;
  }
  snprintf(pendulum, sizeof pendulum,
           "%s/cases/benchmarks/flexible_pendulum.yaml", argv[1]);
  snprintf(cantilever, sizeof cantilever,
           "%s/cases/benchmarks/cantilever_tip_load.yaml", argv[1]);
  snprintf(prebent, sizeof prebent,
           "%s/tests/cases/prebent_cantilever_release.yaml", argv[1]);
  snprintf(out_dir, sizeof out_dir, "%s", argv[2]);
  make_dirs(out_dir);
  signal(SIGALRM, on_alarm);
  alarm(120); /* the whole test takes a few seconds; a deadlock fails */
  test_reentry();
  test_after_failed_init();
  test_user_force_failures();
  test_failed_start_summary();
  printf("%s: %d failure(s)\n", failures ? "FAIL" : "ok", failures);
  return failures ? 1 : 0;
}
