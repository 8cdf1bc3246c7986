/* compare.c - a run's probes against a reference table.
 *
 * Reference table (tests/reference/NAME.csv, documented in
 * docs/reference-tables.md): '#' header lines with the citation and
 *   # abscissa: t                 column of probes.csv the rows are taken at
 *   # scale: 1.5708               errors are |computed - reference| / scale;
 *                                 without it they are relative to |reference|
 *   # tolerance: 0.01             allowed error, every quantity
 *   # tolerance QUANTITY: 0.03    allowed error for one quantity
 * then a CSV header: the abscissa, then quantities, and optionally a
 * `tolerance` column (per-row allowed error, overriding the above).
 * A quantity is [-]PROBE.COMPONENT (x y z ux uy uz) or [-]dist(P:Q), the
 * distance between two probes' current positions. Probes are interpolated
 * linearly in the abscissa.
 *
 * A table is refused (ANCF_ERR_INPUT, at its file:line) when it has no
 * data rows or no quantity column, when a scale is not a finite number
 * > 0, when a tolerance (any of the three kinds) is not a finite number
 * >= 0, or when a quantity has no tolerance: a refusal, never a PASS
 * that checked nothing. A UTF-8 byte order mark is skipped.
 *
 * The abscissa may be negated (`# abscissa: -C.uz`), so that a path is
 * compared against a displacement that grows along it (an arc-length run,
 * whose load factor t goes down past a limit point: then `t` is a
 * quantity). An abscissa that is not monotone in probes.csv is allowed:
 * each reference row is taken at the FIRST crossing along the path (for a
 * load factor that is the point load control would reach, i.e. the stable
 * branch while the load rises); the report says how often it turned.
 */
#include <ctype.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "engine/api/ancf.h"
#include "engine/base/file.h"
#include "engine/cli/cli.h"
#include "engine/cli/csv.h"
#define CMP_LINE 65536

void csv_free(csv_table *t) {
  for (int i = 0; i < t->ncols; i++)
    free(t->names[i]);
  free(t->data);
  free(t->row_line);
  t->data = NULL;
  t->row_line = NULL;
}

static char *trim(char *s) {
  while (isspace((unsigned char)*s))
    s++;
  char *e = s + strlen(s);
  while (e > s && isspace((unsigned char)e[-1]))
    *--e = '\0';
  return s;
}

/* Room for one more data row (data and row_line grow together). */
static int csv_grow(csv_table *t, ancf_error *err) {
  if (t->nrows < t->caprows)
    return ANCF_OK;
  int cap = t->caprows ? 2 * t->caprows : 64;
  double *d = realloc(t->data, (size_t)cap * (size_t)t->ncols * sizeof *d);
  if (d)
    t->data = d;
  int *l = d ? realloc(t->row_line, (size_t)cap * sizeof *l) : NULL;
  if (l)
    t->row_line = l;
  if (!d || !l)
    return ancf_fail(err, ANCF_ERR_MEMORY, "out of memory");
  t->caprows = cap;
  return ANCF_OK;
}

int csv_read(const char *path, csv_table *t, char meta[][512], int *nmeta,
             int maxmeta, ancf_error *err) {
  return csv_read_lines(path, t, meta, NULL, nmeta, maxmeta, err);
}

/* Reads a CSV with one header line; '#' lines go to meta (if not NULL),
 * their line numbers to meta_line (if not NULL). */
int csv_read_lines(const char *path, csv_table *t, char meta[][512],
                   int *meta_line, int *nmeta, int maxmeta, ancf_error *err) {
  memset(t, 0, sizeof *t);
  char why[200];
  long long bytes;
  FILE *f = ancf_open_regular(path, 1LL << 34, &bytes, why, sizeof why);
  if (!f)
    return ancf_fail(err, ANCF_ERR_INPUT, "%s: cannot read it: %s", path, why);
  char *line = malloc(CMP_LINE);
  if (!line) {
    fclose(f);
    return ancf_fail(err, ANCF_ERR_MEMORY, "out of memory");
  }
  int lineno = 0, rc = ANCF_OK;
  if (nmeta)
    *nmeta = 0;
  while (fgets(line, CMP_LINE, f)) {
    lineno++;
    /* a UTF-8 byte order mark (an editor's on Windows), as libyaml skips
     * one in a case file */
    char *s = trim(lineno == 1 && strncmp(line, "\xEF\xBB\xBF", 3) == 0
                       ? line + 3
                       : line);
    if (*s == '\0')
      continue;
    if (*s == '#') {
      if (meta && *nmeta < maxmeta) {
        if (meta_line)
          meta_line[*nmeta] = lineno;
        snprintf(meta[(*nmeta)++], 512, "%s", trim(s + 1));
      }
      continue;
    }
    if (t->ncols == 0) {
      t->header_line = lineno;
      char *save, *tok = strtok_r(s, ",", &save);
      while (tok && t->ncols < CMP_MAX_COLS) {
        t->names[t->ncols] = malloc(strlen(tok) + 1);
        if (!t->names[t->ncols]) {
          rc = ancf_fail(err, ANCF_ERR_MEMORY, "out of memory");
          break;
        }
        strcpy(t->names[t->ncols++], trim(tok));
        tok = strtok_r(NULL, ",", &save);
      }
      continue;
    }
    if ((rc = csv_grow(t, err)) != ANCF_OK)
      break;
    t->row_line[t->nrows] = lineno;
    char *save, *tok = strtok_r(s, ",", &save);
    int c = 0;
    for (; tok && c < t->ncols; c++, tok = strtok_r(NULL, ",", &save)) {
      char *end;
      double v = strtod(trim(tok), &end);
      if (*end != '\0') {
        rc = ancf_fail(err, ANCF_ERR_INPUT, "%s:%d: '%s' is not a number", path,
                       lineno, tok);
        break;
      }
      t->data[(size_t)t->nrows * (size_t)t->ncols + (size_t)c] = v;
    }
    if (rc != ANCF_OK)
      break;
    if (c != t->ncols || tok) {
      rc = ancf_fail(err, ANCF_ERR_INPUT, "%s:%d: expected %d values", path,
                     lineno, t->ncols);
      break;
    }
    t->nrows++;
  }
  free(line);
  fclose(f);
  if (rc == ANCF_OK && t->ncols == 0)
    rc = ancf_fail(err, ANCF_ERR_INPUT,
                   "%s:%d: no header line: the file needs a line of column "
                   "names before its rows",
                   path, lineno > 0 ? lineno : 1);
  if (rc != ANCF_OK)
    csv_free(t);
  return rc;
}

int csv_column(const csv_table *t, const char *name) {
  for (int i = 0; i < t->ncols; i++)
    if (strcmp(t->names[i], name) == 0)
      return i;
  return -1;
}

/* Column c of table t at abscissa x (column ax), linear interpolation. */
static int interp(const csv_table *t, int ax, int c, double x, double *out) {
  const double *d = t->data;
  int nc = t->ncols;
  for (int r = 0; r < t->nrows; r++) {
    double xr = d[(size_t)r * nc + ax];
    if (fabs(xr - x) <= 1e-12 * fmax(1.0, fabs(x))) {
      *out = d[(size_t)r * nc + c];
      return 0;
    }
    if (r > 0 && xr > x) {
      double x0 = d[(size_t)(r - 1) * nc + ax];
      if (x0 > x)
        return -1;
      double s = (x - x0) / (xr - x0);
      *out = (1 - s) * d[(size_t)(r - 1) * nc + c] + s * d[(size_t)r * nc + c];
      return 0;
    }
  }
  return -1;
}

/* Value of a quantity at abscissa x. */
static int quantity(const csv_table *p, int ax, const char *q, double x,
                    double *out, ancf_error *err) {
  double sign = 1.0;
  if (*q == '-') {
    sign = -1.0;
    q++;
  }
  if (strncmp(q, "dist(", 5) == 0) {
    char a[128], b[128];
    const char *colon = strchr(q, ':'), *close = strchr(q, ')');
    if (!colon || !close || close < colon || colon - q - 5 >= 127 ||
        close - colon - 1 >= 127)
      return ancf_fail(err, ANCF_ERR_INPUT, "bad quantity '%s' (dist(P:Q))", q);
    snprintf(a, sizeof a, "%.*s", (int)(colon - q - 5), q + 5);
    snprintf(b, sizeof b, "%.*s", (int)(close - colon - 1), colon + 1);
    double d2 = 0.0;
    static const char *const xyz[3] = {"x", "y", "z"};
    for (int c = 0; c < 3; c++) {
      char na[160], nb[160];
      snprintf(na, sizeof na, "%s.%s", a, xyz[c]);
      snprintf(nb, sizeof nb, "%s.%s", b, xyz[c]);
      int ia = csv_column(p, na), ib = csv_column(p, nb);
      if (ia < 0 || ib < 0)
        return ancf_fail(err, ANCF_ERR_INPUT,
                         "quantity '%s': probes.csv has no probe %s or %s", q,
                         a, b);
      double va, vb;
      if (interp(p, ax, ia, x, &va) || interp(p, ax, ib, x, &vb))
        return ancf_fail(err, ANCF_ERR_INPUT,
                         "the run did not reach abscissa %g", x);
      d2 += (va - vb) * (va - vb);
    }
    *out = sign * sqrt(d2);
    return ANCF_OK;
  }
  int i = csv_column(p, q);
  if (i < 0)
    return ancf_fail(err, ANCF_ERR_INPUT,
                     "quantity '%s' is not a column of probes.csv "
                     "(PROBE.x|y|z|ux|uy|uz or dist(P:Q))",
                     q);
  if (interp(p, ax, i, x, out))
    return ancf_fail(err, ANCF_ERR_INPUT, "the run did not reach abscissa %g",
                     x);
  *out *= sign;
  return ANCF_OK;
}

int ancf_compare(const char *probes_csv, const char *reference_csv,
                 FILE *report, ancf_error *err) {
  double worst;
  return ancf_compare_worst(probes_csv, reference_csv, report, &worst, err);
}

/* The '#' header of a reference table (docs/reference-tables.md), with the
 * file's line of each setting (0: not given). */
#define CMP_MAX_QTOL 16
typedef struct cmp_meta {
  char abscissa[128];
  double scale, tol;
  int abscissa_line, scale_line, tol_line;
  char tol_name[CMP_MAX_QTOL][128];
  double tol_value[CMP_MAX_QTOL];
  int tol_at[CMP_MAX_QTOL];
  int ntol;
} cmp_meta;

/* The number after "# KEY:" in TEXT: strict (a whole number, nothing
 * after it), else the message names the line. */
static int meta_number(const char *path, int line, const char *key,
                       const char *text, double *v, ancf_error *err) {
  char *end;
  const char *s = text;
  while (isspace((unsigned char)*s))
    s++;
  *v = strtod(s, &end);
  while (isspace((unsigned char)*end))
    end++;
  if (end == s || *end != '\0')
    return ancf_fail(err, ANCF_ERR_INPUT,
                     "%s:%d: '# %s: %s': '%s' is not a number: give one, as "
                     "in '# %s: 0.01'",
                     path, line, key, s, s, key);
  return ANCF_OK;
}

/* A tolerance V (of KEY, at LINE) must be finite and not negative: an
 * infinite one passes any value, a NaN or negative one fails any. */
static int check_tolerance(const char *path, int line, const char *key,
                           double v, ancf_error *err) {
  if (isfinite(v) && v >= 0.0)
    return ANCF_OK;
  return ancf_fail(err, ANCF_ERR_INPUT,
                   "%s:%d: %s %g is not allowed: a tolerance must be a "
                   "finite number >= 0 (%s); give the allowed error",
                   path, line, key, v,
                   !isfinite(v) ? "an infinite one would pass any value, a "
                                  "NaN one none"
                                : "a negative one fails every value");
}

/* One '#' line S (at LINE) into M; other lines are citation text. */
static int meta_line(const char *path, int line, char *s, cmp_meta *M,
                     ancf_error *err) {
  if (strncmp(s, "abscissa:", 9) == 0) {
    snprintf(M->abscissa, sizeof M->abscissa, "%s", trim(s + 9));
    M->abscissa_line = line;
  } else if (strncmp(s, "scale:", 6) == 0) {
    ANCF_CALL(meta_number(path, line, "scale", s + 6, &M->scale, err));
    M->scale_line = line;
    if (!isfinite(M->scale) || M->scale <= 0.0)
      return ancf_fail(err, ANCF_ERR_INPUT,
                       "%s:%d: scale %g is not allowed: the scale must be a "
                       "finite number > 0 (errors are |computed - "
                       "reference| / scale); delete the line for errors "
                       "relative to |reference|",
                       path, line, M->scale);
  } else if (strncmp(s, "tolerance:", 10) == 0) {
    ANCF_CALL(meta_number(path, line, "tolerance", s + 10, &M->tol, err));
    M->tol_line = line;
    ANCF_CALL(check_tolerance(path, line, "tolerance", M->tol, err));
  } else if (strncmp(s, "tolerance ", 10) == 0 && strchr(s, ':')) {
    char *colon = strrchr(s, ':'), key[160];
    *colon = '\0';
    snprintf(key, sizeof key, "tolerance %s", trim(s + 10));
    if (M->ntol == CMP_MAX_QTOL)
      return ancf_fail(err, ANCF_ERR_INPUT,
                       "%s:%d: more than %d '# tolerance QUANTITY:' lines: "
                       "use a tolerance column instead",
                       path, line, CMP_MAX_QTOL);
    double *v = &M->tol_value[M->ntol];
    ANCF_CALL(meta_number(path, line, key, colon + 1, v, err));
    ANCF_CALL(check_tolerance(path, line, key, *v, err));
    snprintf(M->tol_name[M->ntol], 128, "%s", trim(s + 10));
    M->tol_at[M->ntol++] = line;
  }
  return ANCF_OK;
}

/* A reference value must be a number (strtod reads nan and inf), a value
 * of the tolerance column (TCOL, -1: none) a tolerance. */
static int check_values(const char *path, const csv_table *ref, int tcol,
                        ancf_error *err) {
  for (int r = 0; r < ref->nrows; r++)
    for (int k = 0; k < ref->ncols; k++) {
      double v = ref->data[(size_t)r * ref->ncols + k];
      if (k == tcol)
        ANCF_CALL(check_tolerance(path, ref->row_line[r], "tolerance", v, err));
      else if (!isfinite(v))
        return ancf_fail(err, ANCF_ERR_INPUT,
                         "%s:%d: column '%s': %g is not a finite reference "
                         "value: give a number",
                         path, ref->row_line[r], ref->names[k], v);
    }
  return ANCF_OK;
}

/* The tolerance that applies to column C: -1 if none does. */
static double column_tolerance(const cmp_meta *M, const csv_table *ref,
                               int c) {
  double allowed = M->tol;
  for (int k = 0; k < M->ntol; k++)
    if (strcmp(M->tol_name[k], ref->names[c]) == 0)
      allowed = M->tol_value[k];
  return allowed;
}

/* The table's shape: rows, quantities, and a tolerance for each one. */
static int check_table(const char *path, const csv_table *ref,
                       const cmp_meta *M, ancf_error *err) {
  int h = ref->header_line, tcol = csv_column(ref, "tolerance");
  if (tcol == 0)
    return ancf_fail(err, ANCF_ERR_INPUT,
                     "%s:%d: the first column is the abscissa, not "
                     "'tolerance': put the abscissa first",
                     path, h);
  if (ref->ncols - 1 - (tcol > 0) < 1)
    return ancf_fail(err, ANCF_ERR_INPUT,
                     "%s:%d: no quantity columns: the header names only the "
                     "abscissa '%s'%s; add the compared quantities after it "
                     "(PROBE.COMPONENT or dist(P:Q))",
                     path, h, ref->names[0],
                     tcol > 0 ? " and a tolerance column" : "");
  if (ref->nrows == 0)
    return ancf_fail(err, ANCF_ERR_INPUT,
                     "%s:%d: the table has no data rows: add the reference "
                     "values under the header, one row per abscissa value",
                     path, h);
  ANCF_CALL(check_values(path, ref, tcol, err));
  for (int k = 0; k < M->ntol; k++)
    if (csv_column(ref, M->tol_name[k]) <= 0 ||
        strcmp(M->tol_name[k], "tolerance") == 0)
      return ancf_fail(err, ANCF_ERR_INPUT,
                       "%s:%d: '# tolerance %s:' names no quantity column "
                       "of the table (header at line %d): correct the name",
                       path, M->tol_at[k], M->tol_name[k], h);
  for (int c = 1; tcol < 0 && c < ref->ncols; c++)
    if (column_tolerance(M, ref, c) < 0.0)
      return ancf_fail(err, ANCF_ERR_INPUT,
                       "%s:%d: quantity '%s' has no tolerance: add a "
                       "'# tolerance: VALUE' line (every quantity), a "
                       "'# tolerance %s: VALUE' line or a tolerance column; "
                       "see docs/reference-tables.md",
                       path, h, ref->names[c], ref->names[c]);
  return ANCF_OK;
}

/* Reads the reference table and its header lines into M, and checks
 * both. */
static int read_reference(const char *reference_csv, csv_table *ref,
                          cmp_meta *M, ancf_error *err) {
  static const int max_meta = 256;
  char (*meta)[512] = malloc((size_t)(max_meta + 1) * sizeof *meta);
  int *line = malloc((size_t)(max_meta + 1) * sizeof *line);
  int nmeta = 0, rc = ANCF_OK;
  memset(M, 0, sizeof *M);
  snprintf(M->abscissa, sizeof M->abscissa, "t");
  M->tol = -1.0;
  if (!meta || !line)
    rc = ancf_fail(err, ANCF_ERR_MEMORY, "out of memory");
  else
    rc = csv_read_lines(reference_csv, ref, meta, line, &nmeta, max_meta + 1,
                        err);
  int have_table = rc == ANCF_OK;
  if (rc == ANCF_OK && nmeta > max_meta)
    rc = ancf_fail(err, ANCF_ERR_INPUT,
                   "%s:%d: more than %d comment lines: shorten the header",
                   reference_csv, line[max_meta], max_meta);
  for (int i = 0; rc == ANCF_OK && i < nmeta; i++)
    rc = meta_line(reference_csv, line[i], meta[i], M, err);
  if (rc == ANCF_OK)
    rc = check_table(reference_csv, ref, M, err);
  if (rc != ANCF_OK && have_table)
    csv_free(ref);
  free(meta);
  free(line);
  return rc;
}

/* An abscissa "-NAME" that probes.csv lacks: the negated column NAME,
 * appended to the table. Returns its index, -1 if NAME is absent too. */
static int negated_column(csv_table *pr, const char *abscissa,
                          ancf_error *err, int *rc) {
  int src = csv_column(pr, abscissa + 1);
  if (src < 0 || pr->ncols >= CMP_MAX_COLS)
    return -1;
  int nc = pr->ncols + 1;
  double *d = malloc((size_t)(pr->nrows ? pr->nrows : 1) * (size_t)nc *
                     sizeof *d);
  char *name = malloc(strlen(abscissa) + 1);
  if (!d || !name) {
    free(d);
    free(name);
    *rc = ancf_fail(err, ANCF_ERR_MEMORY, "out of memory");
    return -1;
  }
  for (int r = 0; r < pr->nrows; r++) {
    memcpy(d + (size_t)r * nc, pr->data + (size_t)r * pr->ncols,
           (size_t)pr->ncols * sizeof *d);
    d[(size_t)r * nc + pr->ncols] = -pr->data[(size_t)r * pr->ncols + src];
  }
  free(pr->data);
  pr->data = d;
  pr->caprows = pr->nrows;
  strcpy(name, abscissa);
  pr->names[pr->ncols] = name;
  return pr->ncols++;
}

/* Turns of the abscissa along the path (limit points of a load). */
static void report_turns(const csv_table *pr, int ax, const char *abscissa,
                         FILE *report) {
  int turns = 0, dir = 0;
  for (int r = 1; r < pr->nrows; r++) {
    double dx = pr->data[(size_t)r * pr->ncols + ax] -
                pr->data[(size_t)(r - 1) * pr->ncols + ax];
    int d = (dx > 0) - (dx < 0);
    if (d != 0 && dir != 0 && d != dir)
      turns++;
    if (d != 0)
      dir = d;
  }
  if (turns)
    fprintf(report,
            "note: %s is not monotone in probes.csv (it turns %d time(s)); "
            "each row is compared at its first crossing along the path\n",
            abscissa, turns);
}

/* Every value of the reference table against probes.csv: the report's
 * rows, the number of failures and the worst errors. */
static int compare_rows(const csv_table *ref, const csv_table *pr, int ax_pr,
                        const cmp_meta *M, FILE *report, int *failures,
                        double *worst_error, double *worst_ratio,
                        ancf_error *err) {
  int ax_ref = 0, tcol = csv_column(ref, "tolerance");
  for (int r = 0; r < ref->nrows; r++) {
    double x = ref->data[(size_t)r * ref->ncols + ax_ref];
    for (int c = 1; c < ref->ncols; c++) {
      if (c == tcol)
        continue;
      double want = ref->data[(size_t)r * ref->ncols + c], got;
      ANCF_CALL(quantity(pr, ax_pr, ref->names[c], x, &got, err));
      /* an exact match is error 0, also for want = 0 (no 0/0); a value
       * that is not finite never passes */
      double e = got == want ? 0.0
                             : fabs(got - want) /
                                   (M->scale > 0.0 ? M->scale : fabs(want));
      if (!isfinite(got))
        e = INFINITY;
      double allowed = column_tolerance(M, ref, c);
      if (tcol >= 0)
        allowed = ref->data[(size_t)r * ref->ncols + tcol];
      int pass = e <= allowed;
      *worst_error = fmax(*worst_error, e);
      *failures += !pass;
      *worst_ratio = fmax(*worst_ratio, e / allowed);
      fprintf(report, "%-10.6g %-22s %14.6e %14.6e %11.3e %9.3g  %s\n", x,
              ref->names[c], want, got, e, allowed, pass ? "yes" : "NO");
    }
  }
  return ANCF_OK;
}

int ancf_compare_check_reference(const char *reference_csv,
                                 ancf_error *err) {
  csv_table ref;
  cmp_meta M;
  ANCF_CALL(read_reference(reference_csv, &ref, &M, err));
  csv_free(&ref);
  return ANCF_OK;
}

int ancf_compare_worst(const char *probes_csv, const char *reference_csv,
                       FILE *report, double *worst_error, ancf_error *err) {
  *worst_error = 0.0;
  csv_table ref, pr;
  cmp_meta M;
  ANCF_CALL(read_reference(reference_csv, &ref, &M, err));
  int rc = csv_read(probes_csv, &pr, NULL, NULL, 0, err);
  if (rc != ANCF_OK) {
    csv_free(&ref);
    return rc;
  }
  int ax_pr = csv_column(&pr, M.abscissa);
  if (ax_pr < 0 && M.abscissa[0] == '-')
    ax_pr = negated_column(&pr, M.abscissa, err, &rc);
  if (rc == ANCF_OK && ax_pr >= 0)
    report_turns(&pr, ax_pr, M.abscissa, report);
  if (rc == ANCF_OK && ax_pr < 0 && M.abscissa_line > 0)
    rc = ancf_fail(err, ANCF_ERR_INPUT,
                   "%s:%d: abscissa '%s' is not a column of %s: name one of "
                   "its columns (or -COLUMN)",
                   reference_csv, M.abscissa_line, M.abscissa, probes_csv);
  else if (rc == ANCF_OK && ax_pr < 0)
    rc = ancf_fail(err, ANCF_ERR_INPUT,
                   "%s: needs a '# abscissa: COLUMN' line naming a column of "
                   "%s (it has no column t)",
                   reference_csv, probes_csv);
  int failures = 0;
  double worst = 0.0;
  if (rc == ANCF_OK) {
    fprintf(report, "%-10s %-22s %14s %14s %11s %9s  %s\n", ref.names[0],
            "quantity", "reference", "computed", "error", "tolerance", "pass");
    rc = compare_rows(&ref, &pr, ax_pr, &M, report, &failures, worst_error,
                      &worst, err);
  }
  csv_free(&ref);
  csv_free(&pr);
  if (rc != ANCF_OK)
    return rc;
  fprintf(report, "%s: %d point(s) out of tolerance; worst error/tolerance = "
                  "%.3g (errors %s)\n",
          failures ? "FAIL" : "PASS", failures, worst,
          M.scale > 0.0 ? "relative to the stated scale"
                        : "relative to |reference|");
  if (failures)
    return ancf_fail(err, ANCF_ERR_COMPARE,
                     "%d point(s) of %s out of tolerance", failures,
                     reference_csv);
  return ANCF_OK;
}
