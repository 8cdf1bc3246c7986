/* test_sim_api.c - the stepping interface of include/ancf/ancf.h, through
 * that header alone. The reference values are the engine's own normal
 * runs of the same cases (ancf_run_file, a case's own load) and exact
 * identities, never tuned tolerances:
 *   1. stepping equals running: cases/benchmarks/flexible_pendulum.yaml
 *      (Berzeri & Shabana 2000, generalized-alpha) advanced in many small
 *      calls ends bit-identical to one ancf_sim_finish; its tip probe is
 *      probes.csv's of ancf_run_file to the printed digits (%.12g), and
 *      the probes.csv the stepped sim writes is byte-identical to it;
 *   2. a user force reproduces a load: cantilever_tip_load.yaml with its
 *      tip point_force zeroed plus a user force t (0, -P, 0) on the tip's
 *      r (dQ/dq = 0, exact for a dead load) gives the case's q to 1e-12
 *      relative to the tip displacement (round-off of one linear solve);
 *   3. a step callback stops the run; ancf_sim_finished is then 1;
 *   4. two runs in two threads at once equal them run one after the
 *      other, bit for bit (no global state);
 *   5. bad input: an unknown key gives ANCF_ERR_INPUT with
 *      file:line:column, and wrong sizes, NULLs, calls out of order give
 *      ANCF_ERR_INPUT without a crash.
 * Usage: test_sim_api SOURCE_DIR OUT_DIR */
#include <ancf/ancf.h>

#include <ctype.h>
#include <math.h>
#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static int failures;

static void check_true(const char *what, int ok) {
  printf("  [%s] %s\n", ok ? "ok" : "FAIL", what);
  if (!ok)
    failures++;
}

static void check_le(const char *what, double value, double tol) {
  int ok = value <= tol;
  printf("  [%s] %-60s %10.3e (tol %.0e)\n", ok ? "ok" : "FAIL", what, value,
         tol);
  if (!ok)
    failures++;
}

static char pendulum[1200], cantilever[1200], out_dir[1200];
/* a shorter run of the pendulum: 30 output steps, 300 time steps */
static const char *const short_run[] = {"solver.t_end=0.3"};

/* q at the end of the pendulum (sets[0..nsets)) after ancf_sim_finish,
 * into q (malloc'd); *n its size. */
static int run_to_end(const char *const *sets, int nsets, double **q,
                      int *n) {
  ancf_sim *s = NULL;
  char msg[2048];
  int rc = ancf_sim_load_file(pendulum, sets, nsets, &s, msg, sizeof msg);
  if (rc == ANCF_OK)
    rc = ancf_sim_init(s);
  if (rc == ANCF_OK)
    rc = ancf_sim_finish(s);
  if (rc == ANCF_OK) {
    *n = ancf_sim_size(s, ANCF_SIZE_COORDINATES);
    *q = malloc((size_t)*n * sizeof **q);
    rc = *q ? ancf_sim_get_q(s, *q, *n) : ANCF_ERR_MEMORY;
  }
  if (rc != ANCF_OK)
    printf("  run_to_end: %s\n", s ? ancf_sim_error(s) : msg);
  ancf_sim_free(s);
  return rc;
}

/* The last line of a text file into line[size]. */
static int last_line(const char *path, char *line, size_t size) {
  FILE *f = fopen(path, "r");
  if (!f)
    return -1;
  char buf[8192];
  line[0] = '\0';
  while (fgets(buf, sizeof buf, f))
    if (buf[0] != '\n')
      snprintf(line, size, "%s", buf);
  fclose(f);
  line[strcspn(line, "\n")] = '\0';
  return 0;
}

static char *read_file(const char *path, size_t *len) {
  FILE *f = fopen(path, "rb");
  if (!f)
    return NULL;
  fseek(f, 0, SEEK_END);
  long n = ftell(f);
  fseek(f, 0, SEEK_SET);
  char *text = malloc((size_t)n + 64);
  if (text && fread(text, 1, (size_t)n, f) != (size_t)n) {
    free(text);
    text = NULL;
  }
  fclose(f);
  if (text)
    text[n] = '\0';
  *len = (size_t)n;
  return text;
}

/* ---- 1 -------------------------------------------------------------- */
static void test_stepping_equals_running(void) {
  printf("1. stepping equals running (flexible pendulum)\n");
  double *q_once = NULL;
  int n = 0;
  check_true("ancf_sim_finish runs", run_to_end(NULL, 0, &q_once, &n) ==
                                         ANCF_OK);
  ancf_sim *s = NULL;
  char msg[2048], dir[1300];
  snprintf(dir, sizeof dir, "%s/stepped", out_dir);
  int rc = ancf_sim_load_file(pendulum, NULL, 0, &s, msg, sizeof msg);
  if (rc == ANCF_OK)
    rc = ancf_sim_set_output(s, dir);
  if (rc == ANCF_OK)
    rc = ancf_sim_init(s);
  check_true("load, set_output, init", rc == ANCF_OK);
  check_true("init: the state is the start (t = 0, step 0)",
             ancf_sim_time(s) == 0.0 && ancf_sim_steps(s) == 0);
  long calls = 0;
  int monotone = 1;
  double t_prev = 0.0;
  for (double t = 0.0; rc == ANCF_OK && !ancf_sim_finished(s); calls++) {
    if (calls % 7 == 3)
      rc = ancf_sim_step(s);
    else
      rc = ancf_sim_advance(s, t += 0.0037);
    monotone &= ancf_sim_time(s) >= t_prev;
    t_prev = ancf_sim_time(s);
  }
  printf("  %ld advance/step calls, %ld steps, t = %.9g\n", calls,
         ancf_sim_steps(s), ancf_sim_time(s));
  check_true("stepped to the end without error, t monotone",
             rc == ANCF_OK && monotone && ancf_sim_finished(s));
  check_true("advance after the end: ANCF_OK, nothing changes",
             ancf_sim_advance(s, 1e9) == ANCF_OK);
  double *q = malloc((size_t)n * sizeof *q);
  rc = ancf_sim_get_q(s, q, n);
  check_true("q stepped == q of one ancf_sim_finish, bit for bit",
             rc == ANCF_OK && q_once &&
                 memcmp(q, q_once, (size_t)n * sizeof *q) == 0);
  double v_max = 0.0, *v = malloc((size_t)n * sizeof *v);
  if (ancf_sim_get_v(s, v, n) == ANCF_OK)
    for (int i = 0; i < n; i++)
      v_max = fmax(v_max, fabs(v[i]));
  check_true("v is the velocity of a swinging pendulum (non-zero)",
             v_max > 0.0);
  ancf_energies e;
  check_true("energies of a dynamic run",
             ancf_sim_get_energies(s, &e) == ANCF_OK &&
                 e.total == e.kinetic + e.strain + e.gravity);
  ancf_sim_timings tm;
  check_true("timings", ancf_sim_get_timings(s, &tm) == ANCF_OK &&
                            tm.newton_iterations > 0 &&
                            tm.wall_seconds > 0.0);
  /* the tip probe against ancf_run_file's probes.csv, as printed */
  char run_dir[1300], path[1400], line[8192], mine[512];
  snprintf(run_dir, sizeof run_dir, "%s/run", out_dir);
  rc = ancf_run_file(pendulum, NULL, 0, run_dir, msg, sizeof msg);
  check_true("ancf_run_file of the same case", rc == ANCF_OK);
  snprintf(path, sizeof path, "%s/probes.csv", run_dir);
  double p[6] = {0};
  int tip = -1;
  for (int i = 0; i < ancf_sim_size(s, ANCF_SIZE_PROBES); i++)
    if (strcmp(ancf_sim_probe_name(s, i), "tip") == 0)
      tip = i;
  ancf_sim_get_probe(s, tip, p);
  snprintf(mine, sizeof mine, "%ld,%.12g,%.12g,%.12g,%.12g,%.12g,%.12g,%.12g,",
           ancf_sim_steps(s), ancf_sim_time(s), p[0], p[1], p[2], p[3], p[4],
           p[5]);
  last_line(path, line, sizeof line);
  printf("  sim:         %s\n  probes.csv:  %.*s\n", mine, (int)strlen(mine),
         line);
  check_true("tip probe at t_end == probes.csv's last row (%.12g)",
             tip >= 0 && strncmp(line, mine, strlen(mine)) == 0);
  ancf_sim_free(s);
  size_t la = 0, lb = 0;
  char stepped_csv[1400];
  snprintf(stepped_csv, sizeof stepped_csv, "%s/probes.csv", dir);
  char *a = read_file(path, &la), *b = read_file(stepped_csv, &lb);
  check_true("probes.csv of the stepped sim == ancf_run_file's, byte for "
             "byte",
             a && b && la == lb && memcmp(a, b, la) == 0);
  snprintf(path, sizeof path, "%s/summary.json", dir);
  FILE *f = fopen(path, "r");
  check_true("the stepped sim wrote summary.json", f != NULL);
  if (f)
    fclose(f);
  free(a), free(b), free(q), free(v), free(q_once);
}

/* probes.csv of DIR/A and DIR/B (under out_dir) are the same bytes */
static int same_probes(const char *a_dir, const char *b_dir) {
  char pa[1400], pb[1400];
  snprintf(pa, sizeof pa, "%s/%s/probes.csv", out_dir, a_dir);
  snprintf(pb, sizeof pb, "%s/%s/probes.csv", out_dir, b_dir);
  size_t la = 0, lb = 0;
  char *a = read_file(pa, &la), *b = read_file(pb, &lb);
  int same = a && b && la == lb && memcmp(a, b, la) == 0;
  free(a), free(b);
  return same;
}

/* A dynamic run from a static solve (initial_state: static): the sim
 * stepped writes what ancf_run_file writes, initial_static/ included. */
static void test_initial_state(const char *source) {
  printf("1b. initial_state: static (sagged_cable_release.yaml)\n");
  char path[1200], dir[1300], msg[2048];
  snprintf(path, sizeof path, "%s/cases/benchmarks/sagged_cable_release.yaml",
           source);
  snprintf(dir, sizeof dir, "%s/cable_run", out_dir);
  int rc = ancf_run_file(path, NULL, 0, dir, msg, sizeof msg);
  ancf_sim *s = NULL;
  snprintf(dir, sizeof dir, "%s/cable_sim", out_dir);
  if (rc == ANCF_OK)
    rc = ancf_sim_load_file(path, NULL, 0, &s, msg, sizeof msg);
  if (rc == ANCF_OK)
    rc = ancf_sim_set_output(s, dir);
  if (rc == ANCF_OK)
    rc = ancf_sim_init(s);
  for (double t = 0.0; rc == ANCF_OK && !ancf_sim_finished(s);)
    rc = ancf_sim_advance(s, t += 0.013);
  if (rc != ANCF_OK)
    printf("  %s\n", s ? ancf_sim_error(s) : msg);
  check_true("run_file and a stepped sim of it", rc == ANCF_OK);
  ancf_sim_free(s);
  check_true("probes.csv the same bytes", same_probes("cable_run",
                                                      "cable_sim"));
  check_true("initial_static/probes.csv the same bytes",
             same_probes("cable_run/initial_static",
                         "cable_sim/initial_static"));
}

/* ---- 2 -------------------------------------------------------------- */
typedef struct tip_force {
  int offset;   /* the tip node's first coordinate */
  double P;
  int fail_in_jacobian;
} tip_force;

/* Q = t (0, -P, 0) on the tip's r: the point_force of the case, linear
 * ramp; a dead load, so dQ/dq = 0 (the blocks stay zero). */
static int tip_force_fn(void *user, double t, const double *q,
                        const double *v, double *Q, double *const *dQ_dq) {
  (void)q, (void)v;
  const tip_force *F = user;
  if (F->fail_in_jacobian && dQ_dq)
    return 7;
  Q[F->offset + 1] = t * -F->P;
  return 0;
}

static void test_user_force_equals_load(void) {
  printf("2. a user force reproduces the cantilever's point_force\n");
  ancf_sim *ref = NULL, *user = NULL;
  char msg[2048];
  int rc = ancf_sim_load_file(cantilever, NULL, 0, &ref, msg, sizeof msg);
  if (rc == ANCF_OK)
    rc = ancf_sim_init(ref);
  check_true("the case as it is", rc == ANCF_OK);
  int n = ancf_sim_size(ref, ANCF_SIZE_COORDINATES);
  double *q0 = malloc((size_t)n * sizeof *q0), *qa = malloc(n * sizeof *qa),
         *qb = malloc((size_t)n * sizeof *qb);
  ancf_sim_get_q(ref, q0, n); /* the start: the reference configuration */
  /* the tip: the node at x = L = 1 on the axis */
  tip_force F = {-1, 0.0, 0};
  for (int k = 0; k < ancf_sim_size(ref, ANCF_SIZE_NODES); k++) {
    int off = ancf_sim_node_offset(ref, k, NULL);
    if (q0[off] == 1.0 && q0[off + 1] == 0.0 && q0[off + 2] == 0.0)
      F.offset = off;
  }
  /* the case's P = 1e-4 E I / L^2, I = h^4/12, h = 0.01, E = 2.1e11 */
  F.P = 1e-4 * 2.1e11 * (0.01 * 0.01 * 0.01 * 0.01 / 12.0) / (1.0 * 1.0);
  rc = ancf_sim_finish(ref);
  if (rc != ANCF_OK)
    printf("  %s\n", ancf_sim_error(ref));
  check_true("the case as it is runs", rc == ANCF_OK);
  ancf_sim_get_q(ref, qa, n);
  const char *no_load[] = {"loads.0.value.1=0"};
  if (rc == ANCF_OK)
    rc = ancf_sim_load_file(cantilever, no_load, 1, &user, msg, sizeof msg);
  if (rc == ANCF_OK)
    rc = ancf_sim_add_force(user, tip_force_fn, &F);
  if (rc == ANCF_OK)
    rc = ancf_sim_init(user);
  if (rc == ANCF_OK)
    rc = ancf_sim_finish(user);
  if (rc != ANCF_OK)
    printf("  %s\n", user ? ancf_sim_error(user) : msg);
  check_true("the case with the point force zeroed and the user force",
             F.offset >= 0 && rc == ANCF_OK);
  ancf_sim_get_q(user, qb, n);
  double d = 0.0, u = 0.0;
  for (int i = 0; i < n; i++) {
    d += (qa[i] - qb[i]) * (qa[i] - qb[i]);
    u += (qa[i] - q0[i]) * (qa[i] - q0[i]);
  }
  printf("  tip deflection %.12g m (closed form P L^3/(3EI) = %.12g)\n",
         qa[F.offset + 1] - q0[F.offset + 1],
         -F.P / (3.0 * 2.1e11 * (1e-8 / 12.0)));
  check_le("|q_user - q_load| / |q_load - q_ref|", sqrt(d / u), 1e-12);
  ancf_sim_free(user);
  /* a callback that fails stops the run with "user force failed" */
  user = NULL;
  F.fail_in_jacobian = 1;
  rc = ancf_sim_load_file(cantilever, no_load, 1, &user, msg, sizeof msg);
  if (rc == ANCF_OK)
    rc = ancf_sim_add_force(user, tip_force_fn, &F);
  if (rc == ANCF_OK)
    rc = ancf_sim_init(user);
  if (rc == ANCF_OK)
    rc = ancf_sim_finish(user);
  printf("  %s\n", ancf_sim_error(user));
  check_true("a failing user force: ANCF_ERR_SOLVE, \"user force failed\"",
             rc == ANCF_ERR_SOLVE &&
                 strstr(ancf_sim_error(user), "user force failed") != NULL);
  check_true("... and the run is finished", ancf_sim_finished(user));
  ancf_sim_free(user);
  ancf_sim_free(ref);
  free(q0), free(qa), free(qb);
}

/* ---- 3 -------------------------------------------------------------- */
typedef struct stopper {
  double t_stop, t_last;
  long calls;
} stopper;

static int stop_at(void *user, long step, double t, const double *q,
                   const double *v) {
  (void)step, (void)q, (void)v;
  stopper *S = user;
  S->calls++;
  S->t_last = t;
  return t >= S->t_stop;
}

static void test_callback_stops(void) {
  printf("3. the step callback stops the run\n");
  ancf_sim *s = NULL;
  char msg[2048];
  stopper S = {0.1, -1.0, 0};
  int rc = ancf_sim_load_file(pendulum, short_run, 1, &s, msg, sizeof msg);
  if (rc == ANCF_OK)
    rc = ancf_sim_set_step_callback(s, stop_at, &S);
  if (rc == ANCF_OK)
    rc = ancf_sim_init(s);
  check_true("init, not finished", rc == ANCF_OK && !ancf_sim_finished(s));
  rc = ancf_sim_finish(s);
  printf("  stopped at t = %.9g after %ld callbacks (step %ld)\n",
         ancf_sim_time(s), S.calls, ancf_sim_steps(s));
  check_true("ancf_sim_finish: ANCF_OK, finished, at the callback's t",
             rc == ANCF_OK && ancf_sim_finished(s) &&
                 ancf_sim_time(s) == S.t_last && S.t_last >= S.t_stop &&
                 ancf_sim_time(s) < 0.3);
  check_true("one callback per step (the start is step 0)",
             S.calls == ancf_sim_steps(s) + 1);
  ancf_sim_free(s);
}

/* ---- 4 -------------------------------------------------------------- */
typedef struct thread_run {
  const char *const *sets;
  int nsets, rc, n;
  double *q;
} thread_run;

static void *run_thread(void *arg) {
  thread_run *R = arg;
  R->rc = run_to_end(R->sets, R->nsets, &R->q, &R->n);
  return NULL;
}

static void test_two_threads(void) {
  printf("4. two runs in two threads at once == one after the other\n");
  static const char *const ga[] = {"solver.t_end=0.3"};
  static const char *const ida[] = {"solver.t_end=0.3",
                                    "solver.type=ida"};
  thread_run seq[2] = {{ga, 1, 0, 0, NULL}, {ida, 2, 0, 0, NULL}};
  thread_run par[2] = {{ga, 1, 0, 0, NULL}, {ida, 2, 0, 0, NULL}};
  for (int i = 0; i < 2; i++)
    run_thread(&seq[i]);
  pthread_t th[2];
  for (int i = 0; i < 2; i++)
    pthread_create(&th[i], NULL, run_thread, &par[i]);
  for (int i = 0; i < 2; i++)
    pthread_join(th[i], NULL);
  for (int i = 0; i < 2; i++) {
    char what[128];
    snprintf(what, sizeof what, "%s: q in a thread == q alone, bit for bit",
             i ? "ida" : "generalized_alpha");
    check_true(what, seq[i].rc == ANCF_OK && par[i].rc == ANCF_OK &&
                         seq[i].n == par[i].n &&
                         memcmp(seq[i].q, par[i].q,
                                (size_t)seq[i].n * sizeof(double)) == 0);
    free(seq[i].q), free(par[i].q);
  }
}

/* ---- 5 -------------------------------------------------------------- */
/* 1 if text has "name:LINE:COLUMN:" */
static int has_position(const char *text, const char *name) {
  const char *p = strstr(text, name);
  if (!p)
    return 0;
  p += strlen(name);
  for (int field = 0; field < 2; field++) {
    if (*p++ != ':' || !isdigit((unsigned char)*p))
      return 0;
    while (isdigit((unsigned char)*p))
      p++;
  }
  return *p == ':';
}

static int dummy_force(void *user, double t, const double *q, const double *v,
                       double *Q, double *const *dQ_dq) {
  (void)user, (void)t, (void)q, (void)v, (void)Q, (void)dQ_dq;
  return 0;
}

static void test_bad_input(void) {
  printf("5. bad input\n");
  size_t len;
  char *text = read_file(cantilever, &len), msg[2048];
  ancf_sim *s = NULL;
  /* an unknown key, appended at the top level */
  char *bad = malloc(len + 64);
  snprintf(bad, len + 64, "%sbogus_key: 1\n", text);
  int rc = ancf_sim_load_string("bad.yaml", bad, strlen(bad), NULL, 0, &s,
                                msg, sizeof msg);
  printf("  %s\n", msg);
  check_true("unknown key: ANCF_ERR_INPUT, bad.yaml:line:column, no sim",
             rc == ANCF_ERR_INPUT && has_position(msg, "bad.yaml") && !s);
  /* type: user is not a case-file load */
  char *user = malloc(len + 64), *at = strstr(text, "type: point_force");
  snprintf(user, len + 64, "%.*stype: user%s", (int)(at - text), text,
           at + strlen("type: point_force"));
  rc = ancf_sim_load_string("user.yaml", user, strlen(user), NULL, 0, &s, msg,
                            sizeof msg);
  printf("  %s\n", msg);
  check_true("type: user in a case: ANCF_ERR_INPUT, user.yaml:line:column",
             rc == ANCF_ERR_INPUT && has_position(msg, "user.yaml"));
  check_true("load: NULL path, NULL out, nsets < 0, NULL set",
             ancf_sim_load_file(NULL, NULL, 0, &s, msg, sizeof msg) ==
                     ANCF_ERR_INPUT &&
                 ancf_sim_load_file(cantilever, NULL, 0, NULL, NULL, 0) ==
                     ANCF_ERR_INPUT &&
                 ancf_sim_load_file(cantilever, NULL, -1, &s, msg, 0) ==
                     ANCF_ERR_INPUT &&
                 ancf_sim_load_file(cantilever, (const char *[]){NULL}, 1,
                                    &s, msg, sizeof msg) == ANCF_ERR_INPUT &&
                 ancf_run_file(NULL, NULL, 0, NULL, msg, sizeof msg) ==
                     ANCF_ERR_INPUT);
  check_true("load_string: NULL text",
             ancf_sim_load_string("x", NULL, 0, NULL, 0, &s, msg,
                                  sizeof msg) == ANCF_ERR_INPUT);
  /* overrides of a text apply as those of a file */
  check_true("load_string with an override",
             ancf_sim_load_string("x.yaml", text, len,
                                  (const char *[]){"solver.steps=2"}, 1, &s,
                                  msg, sizeof msg) == ANCF_OK);
  ancf_sim_free(s);
  s = NULL;
  check_true("NULL sim", ancf_sim_advance(NULL, 1.0) == ANCF_ERR_INPUT &&
                             ancf_sim_init(NULL) == ANCF_ERR_INPUT &&
                             ancf_sim_get_q(NULL, NULL, 0) ==
                                 ANCF_ERR_INPUT &&
                             ancf_sim_finished(NULL) == 0);
  ancf_sim_free(NULL);
  rc = ancf_sim_load_string("cantilever.yaml", text, len, NULL, 0, &s, msg,
                            sizeof msg);
  check_true("the text itself loads", rc == ANCF_OK && s);
  int n = ancf_sim_size(s, ANCF_SIZE_COORDINATES);
  double *q = malloc((size_t)n * sizeof *q), p[6];
  check_true("before init: advance, step, finish, get_q refused",
             ancf_sim_advance(s, 1.0) == ANCF_ERR_INPUT &&
                 strstr(ancf_sim_error(s), "ancf_sim_init") &&
                 ancf_sim_step(s) == ANCF_ERR_INPUT &&
                 ancf_sim_finish(s) == ANCF_ERR_INPUT &&
                 ancf_sim_get_q(s, q, n) == ANCF_ERR_INPUT);
  check_true("add_force(NULL callback)",
             ancf_sim_add_force(s, NULL, NULL) == ANCF_ERR_INPUT);
  check_true("node_offset out of range: -1",
             ancf_sim_node_offset(s, -1, NULL) == -1 &&
                 ancf_sim_node_offset(s, 1 << 30, NULL) == -1 &&
                 ancf_sim_probe_name(s, 5) == NULL);
  rc = ancf_sim_init(s);
  check_true("init", rc == ANCF_OK);
  check_true("after init: init, add_force, set_output, set_step_callback",
             ancf_sim_init(s) == ANCF_ERR_INPUT &&
                 ancf_sim_add_force(s, dummy_force, NULL) == ANCF_ERR_INPUT &&
                 ancf_sim_set_output(s, out_dir) == ANCF_ERR_INPUT &&
                 ancf_sim_set_step_callback(s, stop_at, NULL) ==
                     ANCF_ERR_INPUT);
  check_true("advance(NaN)", ancf_sim_advance(s, NAN) == ANCF_ERR_INPUT);
  check_true("get_q: n wrong, NULL out",
             ancf_sim_get_q(s, q, n - 1) == ANCF_ERR_INPUT &&
                 ancf_sim_get_q(s, NULL, n) == ANCF_ERR_INPUT &&
                 ancf_sim_get_v(s, q, n + 1) == ANCF_ERR_INPUT &&
                 ancf_sim_get_multipliers(s, q, 3) == ANCF_ERR_INPUT);
  check_true("get_probe: out of range, NULL out",
             ancf_sim_get_probe(s, -1, p) == ANCF_ERR_INPUT &&
                 ancf_sim_get_probe(s, 1, p) == ANCF_ERR_INPUT &&
                 ancf_sim_get_probe(s, 0, NULL) == ANCF_ERR_INPUT);
  check_true("energies of a static run refused, NULL timings",
             ancf_sim_get_energies(s, NULL) == ANCF_ERR_INPUT &&
                 ancf_sim_get_timings(s, NULL) == ANCF_ERR_INPUT);
  ancf_energies e;
  printf("  %s\n", ancf_sim_get_energies(s, &e) == ANCF_ERR_INPUT
                       ? ancf_sim_error(s)
                       : "(accepted)");
  check_true("and the run still goes to its end",
             ancf_sim_finish(s) == ANCF_OK && ancf_sim_finished(s));
  ancf_sim_free(s);
  /* freed in the middle of a run: its summary.json says so */
  s = NULL;
  char dir[1300], path[1400];
  snprintf(dir, sizeof dir, "%s/freed", out_dir);
  snprintf(path, sizeof path, "%s/summary.json", dir);
  remove(path);
  rc = ancf_sim_load_file(pendulum, short_run, 1, &s, msg, sizeof msg);
  if (rc == ANCF_OK)
    rc = ancf_sim_set_output(s, dir);
  if (rc == ANCF_OK)
    rc = ancf_sim_init(s);
  if (rc == ANCF_OK)
    rc = ancf_sim_advance(s, 0.05);
  check_true("advance to 0.05, then free mid-run",
             rc == ANCF_OK && !ancf_sim_finished(s) &&
                 ancf_sim_time(s) >= 0.05);
  ancf_sim_free(s);
  size_t slen = 0;
  char *summary = read_file(path, &slen);
  check_true("... summary.json written, naming ancf_sim_free",
             summary && strstr(summary, "ancf_sim_free"));
  free(summary);
  check_true("ancf_version() is 0.2.0",
             strcmp(ancf_version(), "0.2.0") == 0);
  free(q), free(text), free(bad), free(user);
}

int main(int argc, char **argv) {
  if (argc != 3) {
    fprintf(stderr, "usage: test_sim_api SOURCE_DIR OUT_DIR\n");
    return 2;
  }
  snprintf(pendulum, sizeof pendulum,
           "%s/cases/benchmarks/flexible_pendulum.yaml", argv[1]);
  snprintf(cantilever, sizeof cantilever,
           "%s/cases/benchmarks/cantilever_tip_load.yaml", argv[1]);
  snprintf(out_dir, sizeof out_dir, "%s", argv[2]);
  test_stepping_equals_running();
  test_initial_state(argv[1]);
  test_user_force_equals_load();
  test_callback_stops();
  test_two_threads();
  test_bad_input();
  printf("%s: %d failure(s)\n", failures ? "FAIL" : "ok", failures);
  return failures ? 1 : 0;
}
