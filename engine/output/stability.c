/* stability.c - the stability of a static run's states in its outputs
 * (output.h, ancf_stability_track): the inertia the solver reports for
 * each row (io->inertia, engine/solvers/static_stability.c), the
 * probes.csv columns
 *   stability.negative_eigenvalues  negative eigenvalues of the tangent on
 *                                   the joints' manifold (-1: unknown)
 *   stability.singular              1 if one is within the zero tolerance
 *   stability.stable                1 if neither: none negative, none zero
 *   stability.nearest_eigenvalue    the eigenvalue nearest zero, of the
 *                                   equilibrated tangent (dimensionless:
 *                                   its sign and zero crossings matter)
 * and summary.json's figures in its "stability" object, with the verdict
 * of `stability: {require_stable: true}` (docs/case-format.md).
 * Row 0 is the reference state (an equilibrium only where the loads start
 * at 0): written, but the counts and the verdict cover the converged
 * steps 1, 2, ... only.
 */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "engine/output/output.h"

static int row_stable(const ancf_inertia_result *r) {
  return r->method != ANCF_INERTIA_NONE && r->negative == 0 && !r->singular;
}

void ancf_output_inertia(void *ctx, long step, double t,
                         const ancf_inertia_result *r) {
  (void)t;
  ancf_output *out = ctx;
  out->stab.last = *r;
  out->stab.step = step;
  out->stab.given = 1;
}

void ancf_output_stability_header(FILE *f, const ancf_case *cs) {
  if (cs->solver->reports_inertia &&
      cs->solver->reports_inertia(cs->solver_config))
    fprintf(f, ",stability.negative_eigenvalues,stability.singular,"
               "stability.stable,stability.nearest_eigenvalue");
}

/* The counts of summary.json over the converged steps. */
static void track(ancf_stability_track *T, long step, double t,
                  const ancf_inertia_result *r) {
  if (T->rows > 0 && r->negative != T->prev_negative) {
    if (T->nchanges < ANCF_STABILITY_CHANGES) {
      int k = T->nchanges++;
      T->change_step[k] = step;
      T->change_t[k] = t;
      T->change_from[k] = T->prev_negative;
      T->change_to[k] = r->negative;
    }
    T->changes_total++;
  }
  T->prev_negative = r->negative;
  T->rows++;
  T->methods |= 1 << r->method;
  if (r->note[0] && !T->note[0])
    snprintf(T->note, sizeof T->note, "%s", r->note);
  if (step < 1)
    return;
  T->checked++;
  T->unstable += r->negative > 0;
  T->singular += r->singular != 0;
  T->unknown += r->method == ANCF_INERTIA_NONE || r->negative < 0;
  T->lower_bound += r->lower_bound != 0;
  if (r->negative > T->max_negative)
    T->max_negative = r->negative;
  if (!row_stable(r) && T->first_bad_step < 0) {
    T->first_bad_step = step;
    T->first_bad_t = t;
    T->first_bad_negative = r->negative;
    T->first_bad_singular = r->singular;
  }
}

void ancf_output_stability_row(ancf_output *out, long step, double t) {
  ancf_stability_track *T = &out->stab;
  if (!T->columns)
    return;
  ancf_inertia_result r;
  if (T->given && T->step == step) {
    r = T->last;
  } else { /* not reported for this row (it cannot be computed) */
    memset(&r, 0, sizeof r);
    r.negative = -1;
    r.nearest = NAN;
  }
  T->given = 0;
  T->last = r; /* the last row's, for summary.json */
  fprintf(out->probes, ",%ld,%d,%d,%.6g", r.negative, r.singular ? 1 : 0,
          row_stable(&r), r.nearest);
  track(T, step, t, &r);
}

static void json_value(FILE *f, double t) {
  if (isfinite(t))
    fprintf(f, "%.12g", t);
  else
    fputs("null", f);
}

/* "count_changes": [{"step", "t", "from", "to"}, ...] */
static void write_changes(FILE *f, const ancf_stability_track *T) {
  fprintf(f, ", \"count_changes\": [");
  for (int k = 0; k < T->nchanges; k++) {
    fprintf(f, "%s{\"step\": %ld, \"t\": ", k ? ", " : "", T->change_step[k]);
    json_value(f, T->change_t[k]);
    fprintf(f, ", \"from\": %ld, \"to\": %ld}", T->change_from[k],
            T->change_to[k]);
  }
  fprintf(f, "], \"count_changes_total\": %ld", T->changes_total);
}

void ancf_output_stability_summary(FILE *f, const ancf_output *out, char *msg,
                                   size_t size, size_t *used) {
  const ancf_stability_track *T = &out->stab;
  if (!T->columns)
    return;
  const ancf_inertia_result *r = &T->last;
  int have = T->rows > 0;
  const char *method = T->methods == (1 << ANCF_INERTIA_LDLT) ? "ldlt"
                       : T->methods == (1 << ANCF_INERTIA_SHIFT_INVERT)
                           ? "shift_invert"
                       : T->methods ? "mixed"
                                    : "none";
  fprintf(f, ", \"stable\": %s, \"singular\": %s, \"negative_eigenvalues\": ",
          have && row_stable(r) ? "true" : "false",
          have && r->singular ? "true" : "false");
  if (have)
    fprintf(f, "%ld", r->negative);
  else
    fputs("null", f);
  fprintf(f, ", \"nearest_eigenvalue\": ");
  json_value(f, have ? r->nearest : NAN);
  fprintf(f, ", \"inertia_method\": \"%s\", \"steps_checked\": %ld, "
             "\"unstable_steps\": %ld, \"singular_steps\": %ld, "
             "\"unknown_steps\": %ld, \"lower_bound_steps\": %ld, "
             "\"max_negative_eigenvalues\": %ld, \"first_unstable_step\": ",
          method, T->checked, T->unstable, T->singular, T->unknown,
          T->lower_bound, T->max_negative);
  int bad = T->first_bad_step >= 1;
  if (bad)
    fprintf(f, "%ld, \"first_unstable_t\": ", T->first_bad_step);
  else
    fputs("null, \"first_unstable_t\": ", f);
  json_value(f, bad ? T->first_bad_t : NAN);
  write_changes(f, T);
  if (T->note[0]) {
    fputs(", \"inertia_note\": \"", f);
    for (const char *p = T->note; *p; p++)
      fputc(*p == '"' || *p == '\\' ? '\'' : *p, f);
    fputc('"', f);
  }
  int require = out->cs->stability.require_stable;
  fprintf(f, ", \"require_stable\": %s", require ? "true" : "false");
  if (require && bad && *used < size)
    *used += (size_t)snprintf(
        msg + *used, size - *used,
        "stability.require_stable: step %ld (load factor %.6g) is not "
        "stable: %s%ld negative eigenvalue(s) of the tangent on the joints' "
        "manifold (%ld of %ld converged steps unstable, %ld singular, %ld "
        "unknown); ",
        T->first_bad_step, T->first_bad_t,
        T->first_bad_singular ? "singular, " : "", T->first_bad_negative,
        T->unstable, T->checked, T->singular, T->unknown);
}
