/* output.c - probes.csv, summary.json and vtk/ (see output.h). */
#include "engine/output/output.h"

#include <errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <dirent.h>
#include <fcntl.h>
#include <sys/file.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>

#include "engine/base/file.h"
#include "engine/output/probe.h"
#include "engine/linalg/sparse.h"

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

static void probes_header(FILE *f, const ancf_case *cs, int monitors) {
  fprintf(f, "step,t");
  for (int p = 0; p < cs->nprobes; p++) {
    int nc;
    const char *const *col = ancf_probe_columns(cs->probes[p].kind, &nc);
    for (int k = 0; k < nc; k++)
      fprintf(f, ",%s.%s", cs->probes[p].name, col[k]);
  }
  ancf_output_stability_header(f, cs);
  if (monitors)
    fprintf(f, ",energy.kinetic,energy.strain,energy.gravity,"
               "energy.total,constraint.position,"
               "constraint.velocity");
  if (monitors && cs->scene->ncontacts > 0)
    fprintf(f, ",energy.friction_work");
  fprintf(f, "\n");
}

static const char pvd_head[] =
    "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" "
    "version=\"0.1\" byte_order=\"LittleEndian\">\n<Collection>\n";

/* Checks that path is at least `bytes` long (its length at the
 * checkpoint) and starts with head; f: the file opened with mode, left
 * open on success. */
static int check_cut(const char *path, long bytes, const char *head,
                     const char *mode, FILE **out, ancf_error *err) {
  *out = NULL;
  FILE *f = fopen(path, mode);
  if (!f)
    return ancf_fail(err, ANCF_ERR_IO,
                     "--restart: cannot open %s: %s (the checkpoint needs "
                     "the outputs of the run it was written by); nothing "
                     "was changed",
                     path, strerror(errno));
  size_t nh = strlen(head);
  char *got = malloc(nh + 1);
  fseek(f, 0, SEEK_END);
  long size = ftell(f);
  fseek(f, 0, SEEK_SET);
  int ok = got && size >= bytes && (long)nh <= bytes &&
           fread(got, 1, nh, f) == nh && memcmp(got, head, nh) == 0;
  free(got);
  if (!ok) {
    fclose(f);
    return ancf_fail(err, ANCF_ERR_IO,
                     "--restart: %s is shorter than at the checkpoint (%ld "
                     "< %ld bytes) or has other columns: it is not the file "
                     "the checkpoint's run wrote; nothing was changed: run "
                     "without --restart",
                     path, size, bytes);
  }
  *out = f;
  return ANCF_OK;
}

/* Opens path for appending after cutting it to `bytes` (the length it had
 * at the checkpoint), once check_cut has accepted it. */
static FILE *reopen_cut(const char *path, long bytes, const char *head,
                        ancf_error *err) {
  FILE *f;
  if (check_cut(path, bytes, head, "r+", &f, err) != ANCF_OK)
    return NULL;
  fflush(f);
  if (ftruncate(fileno(f), (off_t)bytes) != 0 || fseek(f, 0, SEEK_END) != 0) {
    fclose(f);
    ancf_fail(err, ANCF_ERR_IO, "--restart: cannot cut %s: %s", path,
              strerror(errno));
    return NULL;
  }
  return f;
}

/* Removes dir/vtk/CASE_NNNNNN.vtu with NNNNNN >= first: files of the
 * interrupted run after the checkpoint (they are written again, or, beyond
 * a shorter t_end, would be stale). */
static void remove_later_vtu(const char *dir, const char *case_name,
                             long first) {
  char path[1200];
  snprintf(path, sizeof path, "%s/vtk", dir);
  DIR *d = opendir(path);
  if (!d)
    return;
  size_t nc = strlen(case_name);
  struct dirent *e;
  while ((e = readdir(d))) {
    const char *n = e->d_name;
    size_t len = strlen(n);
    if (len != nc + 11 || strncmp(n, case_name, nc) != 0 || n[nc] != '_' ||
        strcmp(n + len - 4, ".vtu") != 0)
      continue;
    char *end;
    long step = strtol(n + nc + 1, &end, 10);
    if (end != n + len - 4 || step < first)
      continue;
    char file[1500];
    snprintf(file, sizeof file, "%s/%s", path, n);
    remove(file);
  }
  closedir(d);
}

/* A fresh run: the files of an earlier run in dir/vtk (any case's .vtu,
 * .pvd and left-over .tmp) go, so that the folder holds this run only;
 * this case's own .pvd stays for now: it is rewritten from its start. */
static void remove_old_vtk(const char *dir, const char *case_name) {
  char own[300];
  snprintf(own, sizeof own, "%s.pvd", case_name);
  char path[1200];
  snprintf(path, sizeof path, "%s/vtk", dir);
  DIR *d = opendir(path);
  if (!d)
    return;
  struct dirent *e;
  while ((e = readdir(d))) {
    size_t len = strlen(e->d_name);
    const char *n = e->d_name;
    if (len > 4 && strcmp(n, own) != 0 &&
        (strcmp(n + len - 4, ".vtu") == 0 || strcmp(n + len - 4, ".pvd") == 0 ||
         strcmp(n + len - 4, ".tmp") == 0)) {
      char file[1500];
      snprintf(file, sizeof file, "%s/%s", path, n);
      remove(file);
    }
  }
  closedir(d);
}

int ancf_output_lock(const char *dir, int *fd, ancf_error *err) {
  *fd = -1;
  size_t len = strlen(dir);
  if (len == 0 || len > ANCF_OUTPUT_DIR_MAX)
    return ancf_fail(err, ANCF_ERR_INPUT,
                     "the output directory's path is %zu characters long; "
                     "it must have 1 to %d (the files' paths are built on "
                     "it)",
                     len, ANCF_OUTPUT_DIR_MAX);
  ANCF_CALL(make_dirs(dir, err));
  char path[ANCF_OUTPUT_DIR_MAX + 32];
  snprintf(path, sizeof path, "%s/.ancf-lock", dir);
  int f = open(path, O_RDWR | O_CREAT | O_CLOEXEC, 0666);
  if (f < 0)
    return ancf_fail(err, ANCF_ERR_IO, "cannot open %s: %s", path,
                     strerror(errno));
  if (flock(f, LOCK_EX | LOCK_NB) != 0) {
    int e = errno;
    close(f);
    return ancf_fail(err, ANCF_ERR_IO,
                     "%s: another run is writing into this directory (%s "
                     "is locked%s); nothing was written: wait for it, or "
                     "choose another -o",
                     dir, path, e == EWOULDBLOCK ? "" : ": cannot lock it");
  }
  *fd = f;
  return ANCF_OK;
}

void ancf_output_unlock(int fd) {
  if (fd >= 0)
    close(fd); /* releases the lock */
}

/* A restart's outputs: probes.csv (and the PVD series) cut back to the
 * checkpoint's length after both were checked, and the state of the
 * outputs at the checkpoint. */
static int output_resume(ancf_output *out, const ancf_case *cs,
                         const ancf_checkpoint *c, const char *path,
                         int monitors, ancf_error *err) {
  const ancf_scene *m = cs->scene;
  char *head = NULL;
  size_t head_size = 0;
  FILE *hs = open_memstream(&head, &head_size);
  if (!hs)
    return ancf_fail(err, ANCF_ERR_MEMORY, "out of memory");
  probes_header(hs, cs, monitors);
  fclose(hs);
  /* every file a restart continues is checked before any is cut: a
   * refused restart changes nothing */
  FILE *f;
  char pvd[1200];
  snprintf(pvd, sizeof pvd, "%s/vtk/%s.pvd", out->directory, cs->name);
  int rc = check_cut(path, c->probes_bytes, head, "r", &f, err);
  if (rc == ANCF_OK) {
    fclose(f);
    if (cs->output.vtk && c->pvd_bytes >= 0) {
      rc = check_cut(pvd, c->pvd_bytes, pvd_head, "r", &f, err);
      if (rc == ANCF_OK)
        fclose(f);
    }
  }
  if (rc != ANCF_OK) {
    free(head);
    return rc;
  }
  out->probes = reopen_cut(path, c->probes_bytes, head, err);
  free(head);
  if (!out->probes)
    return err->code;
  out->probes_good = c->probes_bytes;
  memcpy(out->last_q, c->last_q, (size_t)m->ncoord * sizeof(double));
  out->last_t = c->last_t;
  out->last_checkpoint_t = c->t;
  out->steps_written = c->steps_written;
  out->steps_before = c->stats.steps;
  out->vtk_files = c->vtk_files;
  out->vtk_grid_files = c->vtk_files;
  out->pvd_grid_bytes = c->pvd_bytes;
  out->vtk_next_step = c->vtk_next_step;
  memcpy(&out->extreme_min.kinetic, c->extreme_min, sizeof c->extreme_min);
  memcpy(&out->extreme_max.kinetic, c->extreme_max, sizeof c->extreme_max);
  memcpy(&out->first.kinetic, c->first, sizeof c->first);
  out->nonfinite_steps = c->nonfinite_steps;
  out->nonfinite_t = c->nonfinite_t;
  if (out->checkpoint_every > 0.0)
    out->next_checkpoint =
        (floor(c->t / out->checkpoint_every * (1.0 + 1e-12)) + 1.0) *
        out->checkpoint_every;
  return ANCF_OK;
}

static int output_open(ancf_output *out, const ancf_case *cs, const char *dir,
                       int progress, int monitors, double t_end,
                       const ancf_checkpoint *c, ancf_error *err) {
  memset(out, 0, sizeof *out);
  const ancf_scene *m = cs->scene;
  out->cs = cs;
  out->model = m;
  out->progress = progress;
  out->start_wall = ancf_wall_seconds();
  out->last_progress = out->start_wall;
  out->t_end = t_end;
  out->monitors = monitors;
  out->restart = c;
  out->checkpoint_every = cs->output.checkpoint_every;
  out->stab.columns = cs->solver->reports_inertia &&
                      cs->solver->reports_inertia(cs->solver_config);
  out->stab.first_bad_step = -1;
  snprintf(out->directory, sizeof out->directory, "%s",
           dir ? dir : cs->output.directory);
  ANCF_CALL(make_dirs(out->directory, err));
  char path[1200];
  snprintf(path, sizeof path, "%s/probes.csv", out->directory);
  out->last_q = malloc((size_t)m->ncoord * sizeof(double));
  out->last_lambda = calloc((size_t)m->nmultipliers + 1, sizeof(double));
  out->last_v = calloc((size_t)m->ncoord + 1, sizeof(double));
  out->probe_scratch = malloc(ancf_probe_scratch_size(cs) * sizeof(double));
  if (!out->last_q || !out->last_lambda || !out->last_v ||
      !out->probe_scratch)
    return ancf_fail(err, ANCF_ERR_MEMORY, "out of memory");
  memcpy(out->last_q, m->q_ref, (size_t)m->ncoord * sizeof(double));
  if (c) {
    ANCF_CALL(output_resume(out, cs, c, path, monitors, err));
  } else {
    /* a fresh run replaces the outputs of an older one in dir: its
     * checkpoints no longer match them */
    char old[1300];
    snprintf(old, sizeof old, "%s/checkpoint.bin", out->directory);
    remove(old);
    snprintf(old, sizeof old, "%s/checkpoint.prev.bin", out->directory);
    remove(old);
    snprintf(old, sizeof old, "%s/modes.csv", out->directory);
    remove(old); /* a modal run's: written again only by one */
    remove_old_vtk(out->directory, cs->name);
    out->probes = fopen(path, "w");
    if (!out->probes)
      return ancf_fail(err, ANCF_ERR_IO, "cannot write %s: %s", path,
                       strerror(errno));
    probes_header(out->probes, cs, monitors);
    ANCF_CALL(ancf_file_flush(out->probes, path, 0, err));
    out->probes_good = ftell(out->probes);
    out->next_checkpoint = out->checkpoint_every;
  }
  if (cs->output.vtk) {
    snprintf(path, sizeof path, "%s/vtk", out->directory);
    ANCF_CALL(make_dirs(path, err));
    snprintf(path, sizeof path, "%s/vtk/%s.pvd", out->directory, cs->name);
    if (c)
      remove_later_vtu(out->directory, cs->name, c->vtk_next_step);
    if (c && c->pvd_bytes >= 0) {
      out->pvd = reopen_cut(path, c->pvd_bytes, pvd_head, err);
      if (!out->pvd)
        return err->code;
    } else {
      out->pvd = fopen(path, "w");
      if (!out->pvd)
        return ancf_fail(err, ANCF_ERR_IO, "cannot write %s: %s", path,
                         strerror(errno));
      fputs(pvd_head, out->pvd);
      ANCF_CALL(ancf_file_flush(out->pvd, path, 0, err));
      out->pvd_grid_bytes = ftell(out->pvd);
    }
  }
  return ANCF_OK;
}

/* What output_open made before it failed. */
static void output_discard(ancf_output *out) {
  free(out->last_q);
  free(out->last_lambda);
  free(out->last_v);
  free(out->probe_scratch);
  out->last_q = out->last_lambda = out->last_v = out->probe_scratch = NULL;
  if (out->probes)
    fclose(out->probes);
  if (out->pvd)
    fclose(out->pvd);
  out->probes = out->pvd = NULL;
  free(out->mode_hz);
  out->mode_hz = NULL;
}

/* A fresh run's outputs that could not be opened (probes.csv cannot be
 * written, ...) once the directory exists: its summary.json still says
 * that the run failed and why (a script reads DIR/summary.json), if it can
 * be written (else the run's message alone). Nothing was computed: no
 * steps, t null. */
static void output_failed_summary(ancf_output *out, int status,
                                  const char *message) {
  if (!out->last_q || !out->last_lambda || !out->last_v ||
      !out->probe_scratch)
    return; /* not even the directory, or out of memory */
  ancf_run_stats st;
  memset(&st, 0, sizeof st);
  st.t_reached = NAN;
  out->last_t = NAN;
  out->interrupted = 0;
  ancf_error ignored;
  ancf_output_write_summary(out, &st, status, message, &ignored);
}

int ancf_output_open(ancf_output *out, const ancf_case *cs, const char *dir,
                     int progress, int monitors, double t_end,
                     ancf_error *err) {
  int rc = output_open(out, cs, dir, progress, monitors, t_end, NULL, err);
  if (rc != ANCF_OK) {
    output_failed_summary(out, rc, err->message);
    output_discard(out);
  }
  return rc;
}

int ancf_output_open_restart(ancf_output *out, const ancf_case *cs,
                             const char *dir, int progress, int monitors,
                             double t_end, const ancf_checkpoint *c,
                             ancf_error *err) {
  int rc = output_open(out, cs, dir, progress, monitors, t_end, c, err);
  if (rc != ANCF_OK)
    output_discard(out);
  return rc;
}

int ancf_output_checkpoint_due(const ancf_output *out, double t) {
  if (!(out->checkpoint_every > 0.0))
    return 0;
  if (out->interrupted || (out->interrupt && *out->interrupt))
    return 1;
  /* and at the end, so that a restart can extend a finished run */
  return t >= out->next_checkpoint * (1.0 - 1e-12) ||
         t >= out->t_end * (1.0 - 1e-12);
}

int ancf_output_checkpoint(ancf_output *out, double t, long next_output,
                           const ancf_run_stats *st, const void *state,
                           size_t bytes, ancf_error *err) {
  const ancf_scene *m = out->model;
  const ancf_case *cs = out->cs;
  ancf_checkpoint c;
  memset(&c, 0, sizeof c);
  c.identity = ancf_case_identity(cs);
  c.ncoord = m->ncoord;
  c.ndof = m->ndof;
  c.nmultipliers = m->nmultipliers;
  c.t = t;
  c.next_output = next_output;
  fflush(out->probes);
  c.probes_bytes = ftell(out->probes);
  /* the VTK series as the uninterrupted run has it: up to its last frame
   * on the vtk_every grid */
  c.pvd_bytes = out->pvd ? out->pvd_grid_bytes : -1;
  c.vtk_next_step = out->vtk_next_step;
  c.steps_written = out->steps_written;
  c.vtk_files = out->vtk_grid_files;
  c.last_t = out->last_t;
  memcpy(c.extreme_min, &out->extreme_min.kinetic, sizeof c.extreme_min);
  memcpy(c.extreme_max, &out->extreme_max.kinetic, sizeof c.extreme_max);
  memcpy(c.first, &out->first.kinetic, sizeof c.first);
  c.nonfinite_steps = out->nonfinite_steps;
  c.nonfinite_t = out->nonfinite_t;
  memcpy(&c.stats, st, sizeof *st); /* padding too: checkpoints compare */
  c.last_q = out->last_q;
  c.solver_bytes = bytes;
  c.solver_state = (unsigned char *)state;
  if (c.probes_bytes < 0)
    return ancf_fail(err, ANCF_ERR_IO, "checkpoint: cannot tell the length "
                                       "of probes.csv");
  ANCF_CALL(ancf_checkpoint_write(out->directory, &c, err));
  out->checkpoints_written++;
  out->last_checkpoint_t = t;
  out->next_checkpoint =
      (floor(t / out->checkpoint_every * (1.0 + 1e-12)) + 1.0) *
      out->checkpoint_every;
  return ANCF_OK;
}

/* A row's monitors (and the finiteness of the state, the first and the
 * extreme monitors for summary.json). */
static void output_monitors(ancf_output *out, double t, const double *q,
                            const ancf_monitors *mon) {
  const ancf_scene *m = out->model;
  int finite = 1;
  for (int i = 0; i < m->ncoord && finite; i++)
    finite = isfinite(q[i]);
  if (out->monitors && mon)
    for (const double *v = &mon->kinetic; v <= &mon->velocity && finite; v++)
      finite = isfinite(*v);
  if (!finite && out->nonfinite_steps++ == 0)
    out->nonfinite_t = t;
  if (!out->monitors || !mon)
    return;
  if (out->steps_written == 0)
    out->first = *mon;
  fprintf(out->probes, ",%.12g,%.12g,%.12g,%.12g,%.6g,%.6g", mon->kinetic,
          mon->strain, mon->gravity, mon->total, mon->position,
          mon->velocity);
  if (out->cs->scene->ncontacts > 0)
    fprintf(out->probes, ",%.12g", mon->dissipated);
  const double *v = &mon->kinetic;
  double *lo = &out->extreme_min.kinetic, *hi = &out->extreme_max.kinetic;
  for (int i = 0; i < 6; i++) {
    if (out->steps_written == 0 || v[i] < lo[i])
      lo[i] = v[i];
    if (out->steps_written == 0 || v[i] > hi[i])
      hi[i] = v[i];
  }
}

int ancf_output_step(ancf_output *out, long step, double t, const double *q,
                     const double *v, const double *lambda,
                     const ancf_monitors *mon, int newton_iterations,
                     ancf_error *err) {
  const ancf_scene *m = out->model;
  const ancf_case *cs = out->cs;
  fprintf(out->probes, "%ld,%.12g", step, t);
  for (int p = 0; p < cs->nprobes; p++) {
    double x[6];
    int n = ancf_probe_values(cs, p, q, v, lambda, t, out->probe_scratch, x);
    for (int k = 0; k < n; k++)
      fprintf(out->probes, ",%.12g", x[k]);
  }
  ancf_output_stability_row(out, step, t);
  output_monitors(out, t, q, mon);
  fprintf(out->probes, "\n");
  char path[1100];
  snprintf(path, sizeof path, "%s/probes.csv", out->directory);
  if (ancf_file_flush(out->probes, path, 0, err) != ANCF_OK) {
    /* no torn row: back to the end of the last whole one (a file-size
     * limit or a full disk may have taken part of this row) */
    if (out->probes_good >= 0 && ftruncate(fileno(out->probes),
                                           (off_t)out->probes_good) == 0)
      clearerr(out->probes);
    size_t len = strlen(err->message);
    snprintf(err->message + len, sizeof err->message - len,
             "; the rows up to t = %.9g are whole in it", out->last_t);
    return err->code;
  }
  out->probes_good = ftell(out->probes);
  memcpy(out->last_q, q, (size_t)m->ncoord * sizeof(double));
  out->last_static = v == NULL;
  if (v)
    memcpy(out->last_v, v, (size_t)m->ncoord * sizeof(double));
  if (lambda && m->nmultipliers)
    memcpy(out->last_lambda, lambda, (size_t)m->nmultipliers * sizeof(double));
  out->last_t = t;
  out->steps_written++;
  int stop = out->interrupt && *out->interrupt;
  /* the last row of a run, and of an interrupted one, is in the VTK series
   * too (off the vtk_every grid: a restart drops it again) */
  int grid = step % cs->output.vtk_every == 0;
  if (cs->output.vtk && (grid || t >= out->t_end || stop)) {
    ANCF_CALL(ancf_output_write_vtu(out, step, t, q, v, err));
    if (grid) {
      out->pvd_grid_bytes = ftell(out->pvd);
      out->vtk_grid_files = out->vtk_files;
      out->vtk_next_step = step + 1;
    }
  }
  if (stop) {
    out->interrupted = 1;
    return ancf_fail(err, ANCF_ERR_SOLVE,
                     "interrupted (%s) at t = %.9g: every step up to it is "
                     "in %s/probes.csv%s",
                     ancf_output_signal_name(out), t, out->directory,
                     out->checkpoint_every > 0.0
                         ? "; a checkpoint at this time is written: continue "
                           "with `ancf run CASE --restart DIR`"
                         : "");
  }
  if (out->progress) {
    double now = ancf_wall_seconds(), el = now - out->start_wall;
    double left = t > 0.0 ? el * (out->t_end - t) / t : 0.0;
    if (out->progress == ANCF_PROGRESS_TERMINAL) {
      fprintf(stderr, "\rstep %6ld  t = %-10.6g  newton %2d  elapsed %7.2f s  "
                      "left ~%7.2f s ",
              step, t, newton_iterations, el, left);
      fflush(stderr);
    } else if (now - out->last_progress >= ANCF_PROGRESS_LOG_SECONDS) {
      /* a log (stderr not a terminal): whole lines, at most one per
       * ANCF_PROGRESS_LOG_SECONDS, so that a long run is never silent */
      fprintf(stderr, "%s: step %ld, t = %.6g of %.6g, elapsed %.1f s, "
                      "left ~%.1f s\n",
              out->cs->name, step, t, out->t_end, el, left);
      out->last_progress = now;
    }
  }
  return ANCF_OK;
}

/* ---- modes (solver.type: modal) ----------------------------------------- */
static const char modes_head[] =
    "mode,frequency_hz,generalized_mass,participation_x,participation_y,"
    "participation_z\n";

/* modes.csv and, with output.vtk, vtk/CASE_modes.pvd: at the first mode. */
static int mode_files_open(ancf_output *out, ancf_error *err) {
  char path[1200];
  snprintf(path, sizeof path, "%s/modes.csv", out->directory);
  out->modes_csv = fopen(path, "w");
  if (!out->modes_csv)
    return ancf_fail(err, ANCF_ERR_IO, "cannot write %s: %s", path,
                     strerror(errno));
  fputs(modes_head, out->modes_csv);
  ANCF_CALL(ancf_file_flush(out->modes_csv, path, 0, err));
  if (!out->cs->output.vtk)
    return ANCF_OK;
  snprintf(path, sizeof path, "%s/vtk/%s_modes.pvd", out->directory,
           out->cs->name);
  out->modes_pvd = fopen(path, "w");
  if (!out->modes_pvd)
    return ancf_fail(err, ANCF_ERR_IO, "cannot write %s: %s", path,
                     strerror(errno));
  fputs(pvd_head, out->modes_pvd);
  return ancf_file_flush(out->modes_pvd, path, 0, err);
}

/* The frequency for summary.json's "modes". */
static int mode_keep(ancf_output *out, double frequency_hz, ancf_error *err) {
  if (out->nmodes == out->modes_capacity) {
    int cap = out->modes_capacity ? 2 * out->modes_capacity : 16;
    double *p = realloc(out->mode_hz, (size_t)cap * sizeof *p);
    if (!p)
      return ancf_fail(err, ANCF_ERR_MEMORY, "out of memory");
    out->mode_hz = p;
    out->modes_capacity = cap;
  }
  out->mode_hz[out->nmodes++] = frequency_hz;
  return ANCF_OK;
}

int ancf_output_mode(ancf_output *out, int index, double frequency_hz,
                     double generalized_mass, const double participation[3],
                     const double *q_shape, ancf_error *err) {
  if (!out->modes_csv)
    ANCF_CALL(mode_files_open(out, err));
  char path[1200];
  snprintf(path, sizeof path, "%s/modes.csv", out->directory);
  fprintf(out->modes_csv, "%d,%.12g,%.12g,%.12g,%.12g,%.12g\n", index,
          frequency_hz, generalized_mass, participation[0], participation[1],
          participation[2]);
  ANCF_CALL(ancf_file_flush(out->modes_csv, path, 0, err));
  ANCF_CALL(mode_keep(out, frequency_hz, err));
  if (!out->modes_pvd)
    return ANCF_OK;
  char name[300];
  snprintf(name, sizeof name, "%s_mode_%03d", out->cs->name, index);
  ANCF_CALL(ancf_output_write_vtu_named(out, name, (double)index, q_shape,
                                        NULL, err));
  fprintf(out->modes_pvd,
          "<DataSet timestep=\"%d\" part=\"0\" file=\"%s.vtu\"/>\n", index,
          name);
  snprintf(path, sizeof path, "%s/vtk/%s_modes.pvd", out->directory,
           out->cs->name);
  ANCF_CALL(ancf_file_flush(out->modes_pvd, path, 0, err));
  out->vtk_files++;
  return ANCF_OK;
}

/* Closes modes.csv and the modes' PVD (ends it); the first failure into
 * *rc / *e unless one is there already. */
static void mode_files_close(ancf_output *out, int *rc, ancf_error *e) {
  char path[1200];
  ancf_error here;
  if (out->modes_csv) {
    snprintf(path, sizeof path, "%s/modes.csv", out->directory);
    if (ancf_file_close(out->modes_csv, path, 0, &here) != ANCF_OK &&
        *rc == ANCF_OK) {
      *rc = here.code;
      *e = here;
    }
    out->modes_csv = NULL;
  }
  if (out->modes_pvd) {
    fprintf(out->modes_pvd, "</Collection>\n</VTKFile>\n");
    snprintf(path, sizeof path, "%s/vtk/%s_modes.pvd", out->directory,
             out->cs->name);
    if (ancf_file_close(out->modes_pvd, path, 0, &here) != ANCF_OK &&
        *rc == ANCF_OK) {
      *rc = here.code;
      *e = here;
    }
    out->modes_pvd = NULL;
  }
}

int ancf_output_close(ancf_output *out, const ancf_run_stats *st, int status,
                      const char *message, ancf_error *err) {
  if (out->progress == ANCF_PROGRESS_TERMINAL)
    fprintf(stderr, "\n");
  /* the files' ends must land too; the first that does not becomes the
   * run's status (a success otherwise reported as "ok") */
  char path[1200];
  ancf_error close_err;
  int close_rc = ANCF_OK;
  if (out->probes) {
    snprintf(path, sizeof path, "%s/probes.csv", out->directory);
    close_rc = ancf_file_close(out->probes, path, 0, &close_err);
  }
  out->probes = NULL;
  if (out->pvd) {
    fprintf(out->pvd, "</Collection>\n</VTKFile>\n");
    snprintf(path, sizeof path, "%s/vtk/%s.pvd", out->directory,
             out->cs->name);
    ancf_error e;
    int rc = ancf_file_close(out->pvd, path, 0, &e);
    if (rc != ANCF_OK && close_rc == ANCF_OK) {
      close_rc = rc;
      close_err = e;
    }
    out->pvd = NULL;
  }
  mode_files_close(out, &close_rc, &close_err);
  if (close_rc != ANCF_OK && status == ANCF_OK) {
    status = close_rc;
    message = close_err.message;
  }
  int rc = ancf_output_write_summary(out, st, status, message, err);
  if (close_rc != ANCF_OK) {
    *err = close_err;
    rc = close_rc;
  }
  free(out->last_q);
  free(out->last_lambda);
  free(out->last_v);
  free(out->probe_scratch);
  free(out->mode_hz);
  out->last_q = NULL;
  out->last_lambda = NULL;
  out->last_v = NULL;
  out->probe_scratch = NULL;
  out->mode_hz = NULL;
  return rc;
}

/* ---- the solver's view (solver.h) ---------------------------------------- */
static void io_begin(void *ctx, double t_end, int t_monotone) {
  ancf_output *out = ctx;
  out->t_end = t_end;
  /* a load factor that goes down (arc length) is no time axis for a
   * viewer, which sorts by timestep: the PVD uses the increment number */
  out->pvd_by_step = !t_monotone;
}

static int io_step(void *ctx, long step, double t, const double *q,
                   const double *v, const double *lambda,
                   const ancf_monitors *mon, int newton_iterations,
                   ancf_error *err) {
  return ancf_output_step(ctx, step, t, q, v, lambda, mon, newton_iterations,
                          err);
}

static int io_mode(void *ctx, int index, double frequency_hz,
                   double generalized_mass, const double participation[3],
                   const double *q_shape, ancf_error *err) {
  return ancf_output_mode(ctx, index, frequency_hz, generalized_mass,
                          participation, q_shape, err);
}

static int io_checkpoint_due(void *ctx, double t) {
  return ancf_output_checkpoint_due(ctx, t);
}

static int io_checkpoint(void *ctx, double t, long next_output,
                         const ancf_run_stats *stats, const void *state,
                         size_t bytes, ancf_error *err) {
  return ancf_output_checkpoint(ctx, t, next_output, stats, state, bytes,
                                err);
}

/* polled by the solvers (also inside a step): a signal latches it */
static int io_interrupted(void *ctx) {
  ancf_output *out = ctx;
  if (out->interrupt && *out->interrupt)
    out->interrupted = 1;
  return out->interrupted;
}

const char *ancf_output_signal_name(const ancf_output *out) {
  int s = out->interrupt ? (int)*out->interrupt : 0;
  return s == SIGTERM ? "SIGTERM" : s == SIGHUP ? "SIGHUP" : "SIGINT";
}

static const char *io_interrupt_name(void *ctx) {
  return ancf_output_signal_name(ctx);
}

void ancf_output_solver_io(ancf_output *out, ancf_solver_io *io) {
  memset(io, 0, sizeof *io);
  io->ctx = out;
  io->begin = io_begin;
  io->step = io_step;
  io->checkpoint_due = io_checkpoint_due;
  io->checkpoint = io_checkpoint;
  io->interrupted = io_interrupted;
  io->interrupt_name = io_interrupt_name;
  io->mode = io_mode;
  io->inertia = out->stab.columns ? ancf_output_inertia : NULL;
  io->checkpoints = out->checkpoint_every > 0.0;
  if (out->restart) {
    io->resume_state = out->restart->solver_state;
    io->resume_bytes = out->restart->solver_bytes;
  }
}
