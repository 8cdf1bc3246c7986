/* checkpoint.c - restart files of dynamic runs (see checkpoint.h).
 *
 * Layout: "ANCFCKP2", the body (fields in a fixed order, native byte order:
 * a checkpoint is for continuing on the same machine), then the FNV-1a
 * 64-bit hash of the body as a checksum, so a file cut short by a crash
 * during writing is detected (and the backup used).
 */
#include "engine/output/checkpoint.h"

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "engine/base/file.h"

#define CKPT_MAGIC "ANCFCKP2"

/* FNV-1a, 64 bit (Fowler, Noll, Vo). */
static uint64_t fnv(uint64_t h, const void *p, size_t n) {
  const unsigned char *b = p;
  for (size_t i = 0; i < n; i++) {
    h ^= b[i];
    h *= 1099511628211ULL;
  }
  return h;
}
#define FNV_START 14695981039346656037ULL

static uint64_t fnv_int(uint64_t h, long v) { return fnv(h, &v, sizeof v); }
static uint64_t fnv_double(uint64_t h, double v) { return fnv(h, &v, sizeof v); }

uint64_t ancf_case_identity(const ancf_case *cs) {
  const ancf_scene *m = cs->scene;
  uint64_t h = FNV_START;
  h = fnv(h, cs->solver->name, strlen(cs->solver->name));
  h = fnv(h, &cs->tree_hash, sizeof cs->tree_hash);
  h = fnv_int(h, m->ncoord);
  h = fnv_int(h, m->ndof);
  h = fnv_int(h, m->nelements);
  h = fnv_int(h, m->nmultipliers);
  h = fnv_int(h, m->nconstraints);
  h = fnv(h, m->q_ref, (size_t)m->ncoord * sizeof(double));
  h = fnv(h, m->v_init, (size_t)m->ncoord * sizeof(double));
  h = fnv(h, m->dof_of_coord, (size_t)m->ncoord * sizeof(int));
  if (m->nelements > 0) {
    /* element data is one calloc'ed block (padding zero) */
    int k = m->nelements - 1;
    size_t bytes = m->element_data_offset[k] + m->element_type[k]->data_size;
    h = fnv(h, m->element_data, bytes);
    for (int e = 0; e < m->nelements; e++)
      h = fnv(h, m->element_type[e]->name, strlen(m->element_type[e]->name));
  }
  for (int l = 0; l < m->nloads; l++) {
    const ancf_load *ld = &m->loads[l];
    h = fnv(h, ld->type->name, strlen(ld->type->name));
    h = fnv_int(h, ld->node);
    h = fnv_int(h, ld->body);
    h = fnv_int(h, ld->element);
    h = fnv_int(h, ld->edge);
    if (ld->point.nblocks > 0 || ld->body_frame) { /* a point or a frame */
      h = fnv_int(h, ld->body_frame);
      h = fnv(h, ld->point.block,
              (size_t)ld->point.nblocks * sizeof ld->point.block[0]);
      h = fnv(h, ld->point.weight,
              (size_t)ld->point.nblocks * sizeof ld->point.weight[0]);
    }
    for (int c = 0; c < 3; c++) {
      h = fnv_double(h, ld->value[c]);
      h = fnv_double(h, ld->moment[c]);
    }
    h = fnv_int(h, ld->ramp.kind);
    h = fnv_int(h, ld->ramp.npoints);
    h = fnv_double(h, ld->ramp.period);
    if (ld->ramp.kind == ANCF_RAMP_TABLE) {
      h = fnv(h, ld->ramp.t, (size_t)ld->ramp.npoints * sizeof(double));
      h = fnv(h, ld->ramp.f, (size_t)ld->ramp.npoints * sizeof(double));
    }
  }
  h = fnv_double(h, m->damping_alpha);
  h = fnv_double(h, m->damping_beta);
  /* solver.jacobian and solver.linear_solver are taken out of the solver
   * options by the loader; they change the iterates (and the restored
   * factorization), so they are part of the identity too */
  h = fnv_int(h, cs->numerics.jacobian_finite_difference);
  h = fnv_int(h, cs->numerics.linear_solver);
  /* the solver's settings; t_end may change so that a restart extends a run */
  for (int i = 0; i < cs->solver_options.n; i++) {
    const ancf_option *o = &cs->solver_options.items[i];
    if (strcmp(o->key, "t_end") == 0)
      continue;
    h = fnv(h, o->key, strlen(o->key));
    h = fnv(h, "=", 1);
    /* by value, so that 1e-3 and 0.001 are the same setting */
    if (o->is_number)
      h = fnv_double(h, o->number);
    else
      h = fnv(h, o->value, strlen(o->value));
  }
  return h;
}

/* growing byte buffer */
typedef struct buf {
  unsigned char *p;
  size_t n, cap;
  int failed;
} buf;

static void put(buf *b, const void *p, size_t n) {
  if (b->failed)
    return;
  if (b->n + n > b->cap) {
    size_t cap = b->cap ? b->cap : 4096;
    while (cap < b->n + n)
      cap *= 2;
    unsigned char *q = realloc(b->p, cap);
    if (!q) {
      b->failed = 1;
      return;
    }
    b->p = q;
    b->cap = cap;
  }
  memcpy(b->p + b->n, p, n);
  b->n += n;
}

#define PUT(b, v) put(b, &(v), sizeof(v))

int ancf_checkpoint_write(const char *dir, const ancf_checkpoint *c,
                          ancf_error *err) {
  buf b = {0};
  put(&b, CKPT_MAGIC, 8);
  PUT(&b, c->identity);
  PUT(&b, c->ncoord);
  PUT(&b, c->ndof);
  PUT(&b, c->nmultipliers);
  PUT(&b, c->t);
  PUT(&b, c->next_output);
  PUT(&b, c->probes_bytes);
  PUT(&b, c->pvd_bytes);
  PUT(&b, c->steps_written);
  PUT(&b, c->vtk_files);
  PUT(&b, c->vtk_next_step);
  PUT(&b, c->last_t);
  put(&b, c->extreme_min, sizeof c->extreme_min);
  put(&b, c->extreme_max, sizeof c->extreme_max);
  put(&b, c->first, sizeof c->first);
  PUT(&b, c->nonfinite_steps);
  PUT(&b, c->nonfinite_t);
  PUT(&b, c->stats);
  put(&b, c->last_q, (size_t)c->ncoord * sizeof(double));
  uint64_t nb = c->solver_bytes;
  PUT(&b, nb);
  put(&b, c->solver_state, c->solver_bytes);
  uint64_t sum = fnv(FNV_START, b.p + 8, b.n - 8);
  PUT(&b, sum);
  if (b.failed) {
    free(b.p);
    return ancf_fail(err, ANCF_ERR_MEMORY, "out of memory for a checkpoint");
  }
  char path[1200], tmp[1300], prev[1300];
  snprintf(path, sizeof path, "%s/checkpoint.bin", dir);
  snprintf(tmp, sizeof tmp, "%s/checkpoint.tmp", dir);
  snprintf(prev, sizeof prev, "%s/checkpoint.prev.bin", dir);
  FILE *f = fopen(tmp, "wb");
  if (!f) {
    free(b.p);
    return ancf_fail(err, ANCF_ERR_IO, "cannot write checkpoint %s: %s", tmp,
                     strerror(errno));
  }
  fwrite(b.p, 1, b.n, f); /* a short write sets the error flag */
  free(b.p);
  ANCF_CALL(ancf_file_close(f, tmp, 1, err));
  /* keep the last good one as the backup; a missing one is fine */
  if (rename(path, prev) != 0 && errno != ENOENT)
    return ancf_fail(err, ANCF_ERR_IO, "cannot move %s to %s: %s", path, prev,
                     strerror(errno));
  if (rename(tmp, path) != 0)
    return ancf_fail(err, ANCF_ERR_IO, "cannot rename %s to %s: %s", tmp,
                     path, strerror(errno));
  return ANCF_OK;
}

/* reading cursor */
typedef struct rd {
  const unsigned char *p;
  size_t n, at;
  int failed;
} rd;

static void get(rd *r, void *p, size_t n) {
  if (r->failed || r->at + n > r->n) {
    r->failed = 1;
    return;
  }
  memcpy(p, r->p + r->at, n);
  r->at += n;
}
#define GET(r, v) get(r, &(v), sizeof(v))

/* Values a checkpoint of a real run has (its checksum only shows that
 * the file is whole; one written by another tool, or a fuzzer, may hold
 * anything): times finite and not negative, counts and file lengths not
 * negative (pvd_bytes -1: no VTK), the state finite. */
static int fields_plausible(ancf_checkpoint *c) {
  c->stats.stop_reason[sizeof c->stats.stop_reason - 1] = '\0';
  if (!(isfinite(c->t) && c->t >= 0.0 && isfinite(c->last_t)) ||
      c->ncoord < 0 || c->ndof < 0 || c->nmultipliers < 0 ||
      c->next_output < 0 || c->probes_bytes < 0 || c->pvd_bytes < -1 ||
      c->steps_written < 0 || c->vtk_files < 0 || c->vtk_next_step < 0 ||
      c->nonfinite_steps < 0 || c->stats.steps < 0)
    return 0;
  for (int i = 0; i < c->ncoord; i++)
    if (!isfinite(c->last_q[i]))
      return 0;
  return 1;
}

/* Parses one file: ANCF_OK, or a reason in why (unreadable, damaged). */
static int read_one(const char *path, long long max_bytes, ancf_checkpoint *c,
                    char *why, size_t why_size) {
  memset(c, 0, sizeof *c);
  char reason[200];
  long long bytes;
  FILE *f = ancf_open_regular(path, max_bytes, &bytes, reason, sizeof reason);
  if (!f) {
    snprintf(why, why_size, "%.1100s: %s", path, reason);
    return ANCF_ERR_IO;
  }
  long size = (long)bytes;
  unsigned char *p = size > 0 ? malloc((size_t)size) : NULL;
  if (!p || fread(p, 1, (size_t)size, f) != (size_t)size) {
    fclose(f);
    free(p);
    snprintf(why, why_size, "%.1100s: cannot read it", path);
    return ANCF_ERR_IO;
  }
  fclose(f);
  uint64_t sum = 0;
  if ((size_t)size < 8 + sizeof sum || memcmp(p, CKPT_MAGIC, 8) != 0) {
    free(p);
    snprintf(why, why_size, "%.1100s: not an ancf checkpoint", path);
    return ANCF_ERR_IO;
  }
  memcpy(&sum, p + size - (long)sizeof sum, sizeof sum);
  if (fnv(FNV_START, p + 8, (size_t)size - 8 - sizeof sum) != sum) {
    free(p);
    snprintf(why, why_size, "%.1100s: damaged (checksum does not match; cut short "
                            "while it was written?)",
             path);
    return ANCF_ERR_IO;
  }
  rd r = {p, (size_t)size - sizeof sum, 8, 0};
  GET(&r, c->identity);
  GET(&r, c->ncoord);
  GET(&r, c->ndof);
  GET(&r, c->nmultipliers);
  GET(&r, c->t);
  GET(&r, c->next_output);
  GET(&r, c->probes_bytes);
  GET(&r, c->pvd_bytes);
  GET(&r, c->steps_written);
  GET(&r, c->vtk_files);
  GET(&r, c->vtk_next_step);
  GET(&r, c->last_t);
  get(&r, c->extreme_min, sizeof c->extreme_min);
  get(&r, c->extreme_max, sizeof c->extreme_max);
  get(&r, c->first, sizeof c->first);
  GET(&r, c->nonfinite_steps);
  GET(&r, c->nonfinite_t);
  GET(&r, c->stats);
  uint64_t nb = 0;
  if (!r.failed && c->ncoord > 0 &&
      (size_t)c->ncoord <= (r.n - r.at) / sizeof(double)) {
    c->last_q = malloc((size_t)c->ncoord * sizeof(double));
    if (c->last_q)
      get(&r, c->last_q, (size_t)c->ncoord * sizeof(double));
  }
  GET(&r, nb);
  if (!r.failed && c->last_q && nb <= r.n - r.at) {
    c->solver_bytes = (size_t)nb;
    c->solver_state = malloc(nb ? (size_t)nb : 1);
    if (c->solver_state)
      get(&r, c->solver_state, (size_t)nb);
  }
  free(p);
  if (r.failed || !c->last_q || !c->solver_state || r.at != r.n ||
      !fields_plausible(c)) {
    ancf_checkpoint_free(c);
    snprintf(why, why_size, "%.1100s: inconsistent contents", path);
    return ANCF_ERR_IO;
  }
  return ANCF_OK;
}

int ancf_checkpoint_read(const char *dir, const ancf_case *cs,
                         ancf_checkpoint *c, char *used, size_t used_size,
                         ancf_error *err) {
  char path[2][1200], why[2][1400];
  snprintf(path[0], sizeof path[0], "%s/checkpoint.bin", dir);
  snprintf(path[1], sizeof path[1], "%s/checkpoint.prev.bin", dir);
  /* a bound from the model, so that a huge (e.g. sparse) file is never
   * read whole: the state vectors and the solvers' matrices are far
   * smaller than 8 KiB per coordinate */
  long long max_bytes = (1LL << 20) + 8192LL * cs->scene->ncoord;
  int which = -1;
  for (int i = 0; i < 2 && which < 0; i++)
    if (read_one(path[i], max_bytes, c, why[i], sizeof why[i]) == ANCF_OK)
      which = i;
  if (which < 0)
    return ancf_fail(err, ANCF_ERR_INPUT,
                     "--restart %s: no usable checkpoint (%s; backup %s). "
                     "Run without --restart, with output.checkpoint_every "
                     "set so that checkpoints are written",
                     dir, why[0], why[1]);
  if (which == 1)
    fprintf(stderr, "ancf: %s; restarting from the backup %s\n", why[0],
            path[1]);
  if (used)
    snprintf(used, used_size, "%s", path[which]);
  const ancf_scene *m = cs->scene;
  uint64_t id = ancf_case_identity(cs);
  if (c->identity != id || c->ncoord != m->ncoord || c->ndof != m->ndof ||
      c->nmultipliers != m->nmultipliers) {
    int rc = ancf_fail(
        err, ANCF_ERR_INPUT,
        "--restart %s: %s was written for a different case or settings "
        "(identity %016llx, %d coordinates, %d free, %d multipliers; this run "
        "%016llx, %d, %d, %d). Restart with the case file and --set options "
        "it was written with (only solver.t_end and output.* may change), or "
        "run without --restart",
        dir, path[which], (unsigned long long)c->identity, c->ncoord, c->ndof,
        c->nmultipliers, (unsigned long long)id, m->ncoord, m->ndof,
        m->nmultipliers);
    ancf_checkpoint_free(c);
    return rc;
  }
  return ANCF_OK;
}

void ancf_checkpoint_free(ancf_checkpoint *c) {
  free(c->last_q);
  free(c->solver_state);
  c->last_q = NULL;
  c->solver_state = NULL;
}
