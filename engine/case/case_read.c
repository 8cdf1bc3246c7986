/* case_read.c - the case loader's typed readers: every value is checked
 * for its kind and range and a mistake reported as file:line:column (see
 * case_loader.h). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "engine/case/case_loader.h"

const char *case_where(loader *L, const cnode *n) {
  return cn_where(n, L->w, sizeof L->w);
}

int case_need(loader *L, cnode *map, const char *key, const char *what,
                cnode **out) {
  *out = cn_get(map, key);
  if (!*out)
    return ancf_fail(L->err, ANCF_ERR_INPUT, "%s: %s needs the key '%s'",
                     case_where(L, map), what, key);
  return ANCF_OK;
}

int case_expect_kind(loader *L, const cnode *n, cn_kind kind,
                       const char *what) {
  static const char *const names[] = {"a single value", "a mapping (key: value)",
                                      "a list"};
  if (n->kind != kind)
    return ancf_fail(L->err, ANCF_ERR_INPUT, "%s: %s must be %s, found %s",
                     case_where(L, n), what,
                     (unsigned)kind < 3 ? names[kind] : "?",
                     (unsigned)n->kind < 3 ? names[n->kind] : "?");
  return ANCF_OK;
}

int case_read_number(loader *L, const cnode *n, double *out) {
  return cn_number(n, &L->params, out, L->err);
}

int case_read_positive(loader *L, const cnode *n, const char *what,
                         double *out) {
  ANCF_CALL(case_read_number(L, n, out));
  if (!(*out > 0.0))
    return ancf_fail(L->err, ANCF_ERR_INPUT, "%s: %s must be > 0, got %g",
                     case_where(L, n), what, *out);
  return ANCF_OK;
}

int case_read_int(loader *L, const cnode *n, const char *what, int lo, int hi,
                    int *out) {
  double v;
  ANCF_CALL(case_read_number(L, n, &v));
  if (v != floor(v) || v < lo || v > hi)
    return ancf_fail(L->err, ANCF_ERR_INPUT,
                     "%s: %s must be a whole number in [%d, %d], got %g",
                     case_where(L, n), what, lo, hi, v);
  *out = (int)v;
  return ANCF_OK;
}

int case_read_vec3(loader *L, const cnode *n, const char *what,
                     double v[3]) {
  if (n->kind != CN_SEQ || n->n != 3)
    return ancf_fail(L->err, ANCF_ERR_INPUT,
                     "%s: %s must be a list of 3 numbers [x, y, z]",
                     case_where(L, n), what);
  for (int i = 0; i < 3; i++)
    ANCF_CALL(case_read_number(L, n->items[i], &v[i]));
  return ANCF_OK;
}

int case_read_string(loader *L, const cnode *n, const char *what, char *out,
                       size_t size) {
  ANCF_CALL(case_expect_kind(L, n, CN_SCALAR, what));
  if (n->scalar[0] == '\0')
    return ancf_fail(L->err, ANCF_ERR_INPUT, "%s: %s is empty", case_where(L, n),
                     what);
  if (strlen(n->scalar) >= size)
    return ancf_fail(L->err, ANCF_ERR_INPUT,
                     "%s: %s is longer than %zu characters", case_where(L, n), what,
                     size - 1);
  strcpy(out, n->scalar);
  return ANCF_OK;
}

int case_safe_name(const char *s) {
  if (!*s || strcmp(s, ".") == 0 || strcmp(s, "..") == 0)
    return 0;
  for (const char *c = s; *c; c++)
    if (!((*c >= 'a' && *c <= 'z') || (*c >= 'A' && *c <= 'Z') ||
          (*c >= '0' && *c <= '9') || *c == '_' || *c == '-' || *c == '.'))
      return 0;
  return 1;
}

int case_read_name(loader *L, const cnode *n, const char *what, char *out) {
  ANCF_CALL(case_read_string(L, n, what, out, ANCF_NAME_SIZE));
  if (!case_safe_name(out))
    return ancf_fail(L->err, ANCF_ERR_INPUT,
                     "%s: %s '%s' may hold only letters, digits, '_', '-' "
                     "and '.', and be neither '.' nor '..' (it names "
                     "files)",
                     case_where(L, n), what, out);
  return ANCF_OK;
}

int case_grow(void **p, size_t elem, int *cap, int need_n) {
  if (need_n <= *cap)
    return ANCF_OK;
  int c = *cap ? *cap : 16;
  while (c < need_n)
    c *= 2;
  void *q = realloc(*p, (size_t)c * elem);
  if (!q)
    return ANCF_ERR_MEMORY;
  *p = q;
  *cap = c;
  return ANCF_OK;
}

/* Component names of a node's coordinates: position then gradients. */
int case_component_index(const char *name, int ncoord) {
  /* ANCF nodes: r, r_x (beams), r_y (shells); a rigid body's node: r and
   * its frame's unit vectors a, b, c (elements/rigid.c) */
  static const char *const ancf[9] = {"x",    "y",    "z",    "rx.x", "rx.y",
                                      "rx.z", "ry.x", "ry.y", "ry.z"};
  static const char *const rigid[12] = {"x",   "y",   "z",   "a.x",
                                        "a.y", "a.z", "b.x", "b.y",
                                        "b.z", "c.x", "c.y", "c.z"};
  for (int i = 0; i < 12; i++) {
    if (ncoord != 12 && i < 9 && (ncoord < 0 || i < ncoord) &&
        strcmp(ancf[i], name) == 0)
      return i;
    if ((ncoord == 12 || ncoord < 0) && strcmp(rigid[i], name) == 0)
      /* any node's name: a rigid body's own names as
       * ANCF_COMPONENT_RIGID + i (engine/base/params.h) */
      return ncoord < 0 && i >= 3 ? ANCF_COMPONENT_RIGID + i : i;
  }
  return -1;
}

static int case_load_ramp_table(loader *L, cnode *r, ancf_ramp *ramp) {
  ramp->kind = ANCF_RAMP_LINEAR;
  if (!r)
    return ANCF_OK;
  if (r->kind == CN_SCALAR) {
    if (strcmp(r->scalar, "linear") == 0)
      return ANCF_OK;
    if (strcmp(r->scalar, "constant") == 0) {
      ramp->kind = ANCF_RAMP_CONSTANT;
      return ANCF_OK;
    }
    return ancf_fail(L->err, ANCF_ERR_INPUT,
                     "%s: ramp must be linear, constant, {spin_up: T} or a "
                     "list of [t, factor] pairs",
                     case_where(L, r));
  }
  if (r->kind == CN_MAP) {
    cnode *T = cn_get(r, "spin_up");
    if (!T)
      return ancf_fail(L->err, ANCF_ERR_INPUT,
                       "%s: a ramp given as a map is {spin_up: T} (the "
                       "spin-up profile of duration T)",
                       case_where(L, r));
    ANCF_CALL(case_read_positive(L, T, "spin_up", &ramp->period));
    ANCF_CALL(cn_check_unused(r, "a ramp", "spin_up", L->err));
    ramp->kind = ANCF_RAMP_SPIN_UP;
    return ANCF_OK;
  }
  ANCF_CALL(case_expect_kind(L, r, CN_SEQ, "ramp"));
  if (r->n < 1 || r->n > ANCF_MAX_RAMP_POINTS)
    return ancf_fail(L->err, ANCF_ERR_INPUT,
                     "%s: a ramp table needs 1 to %d [t, factor] pairs",
                     case_where(L, r), ANCF_MAX_RAMP_POINTS);
  ramp->kind = ANCF_RAMP_TABLE;
  ramp->npoints = r->n;
  ramp->t = malloc((size_t)r->n * sizeof(double));
  ramp->f = malloc((size_t)r->n * sizeof(double));
  if (!ramp->t || !ramp->f)
    return ancf_fail(L->err, ANCF_ERR_MEMORY, "out of memory");
  for (int i = 0; i < r->n; i++) {
    cnode *pair = r->items[i];
    if (pair->kind != CN_SEQ || pair->n != 2)
      return ancf_fail(L->err, ANCF_ERR_INPUT,
                       "%s: each ramp entry is a pair [t, factor]",
                       case_where(L, pair));
    ANCF_CALL(case_read_number(L, pair->items[0], &ramp->t[i]));
    ANCF_CALL(case_read_number(L, pair->items[1], &ramp->f[i]));
    if (i > 0 && !(ramp->t[i] > ramp->t[i - 1]))
      return ancf_fail(L->err, ANCF_ERR_INPUT,
                       "%s: ramp times must increase strictly",
                       case_where(L, pair->items[0]));
  }
  return ANCF_OK;
}

/* A ramp; on failure nothing stays allocated in *ramp. */
int case_load_ramp(loader *L, cnode *r, ancf_ramp *ramp) {
  memset(ramp, 0, sizeof *ramp);
  int rc = case_load_ramp_table(L, r, ramp);
  if (rc != ANCF_OK) {
    free(ramp->t);
    free(ramp->f);
    memset(ramp, 0, sizeof *ramp);
  }
  return rc;
}

int case_resolve_path(loader *L, const cnode *n, char *out, size_t size) {
  char rel[1024];
  ANCF_CALL(case_read_string(L, n, "a path", rel, sizeof rel));
  const char *slash = strrchr(L->path, '/');
  if (rel[0] == '/' || !slash)
    snprintf(out, size, "%s", rel);
  else
    snprintf(out, size, "%.*s/%s", (int)(slash - L->path), L->path, rel);
  return ANCF_OK;
}

int case_read_choice(loader *L, const cnode *n, const char *what,
                     const char *first, const char *second, int *is_first) {
  ANCF_CALL(case_expect_kind(L, n, CN_SCALAR, what));
  if (strcmp(n->scalar, first) == 0)
    *is_first = 1;
  else if (strcmp(n->scalar, second) == 0)
    *is_first = 0;
  else
    return ancf_fail(L->err, ANCF_ERR_INPUT, "%s: %s must be %s or %s, got '%s'",
                     case_where(L, n), what, first, second, n->scalar);
  return ANCF_OK;
}
