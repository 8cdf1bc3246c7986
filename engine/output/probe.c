/* probe.c - the values of a probe (see probe.h). */
#include "engine/output/probe.h"

#include "engine/core/contact/contact.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

const char *const *ancf_probe_columns(int kind, int *ncols) {
  static const char *const position[] = {"x", "y", "z", "ux", "uy", "uz"};
  static const char *const tangent[] = {"tx", "ty", "tz"};
  static const char *const normal[] = {"nx", "ny", "nz"};
  static const char *const reaction[] = {"fx", "fy", "fz"};
  static const char *const force[] = {"force", "elongation", "rate", "power",
                                      "energy"};
  static const char *const contact[] = {"fx",     "fy",     "fz",
                                        "penetration", "energy",
                                        "dissipated"};
  if (kind == ANCF_PROBE_CONTACT) {
    *ncols = 6;
    return contact;
  }
  *ncols = kind == ANCF_PROBE_POSITION        ? 6
           : kind == ANCF_PROBE_FORCE_ELEMENT ? 5
                                              : 3;
  return kind == ANCF_PROBE_TANGENT          ? tangent
         : kind == ANCF_PROBE_NORMAL         ? normal
         : kind == ANCF_PROBE_REACTION       ? reaction
         : kind == ANCF_PROBE_FORCE_ELEMENT ? force
                                             : position;
}

size_t ancf_probe_scratch_size(const ancf_case *cs) {
  /* a force element's x, v and Q */
  size_t n = 3 * ANCF_FORCE_MAX_COORDS + 1;
  for (int p = 0; p < cs->nprobes; p++)
    if (cs->probes[p].kind == ANCF_PROBE_REACTION) {
      const ancf_constraint *c = &cs->scene->constraints[cs->probes[p].joint];
      size_t nnz = (size_t)c->type->jacobian_nnz(c);
      n = nnz + 1 > n ? nnz + 1 : n;
    }
  return n;
}

static void unit(double v[3]) {
  double s = sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
  for (int k = 0; k < 3; k++)
    v[k] = s > 0.0 ? v[k] / s : NAN; /* a zero gradient has no direction */
}

/* -Phi_q^T lambda of joint pr->joint on the positions of body pr->body's
 * nodes, summed. The pattern is the probe's (pr->rows, pr->coords). */
static void reaction(const ancf_case *cs, const ancf_probe *pr,
                     const double *q, const double *lambda, double t,
                     double *vals, double f[3]) {
  const ancf_scene *m = cs->scene;
  const ancf_constraint *c = &m->constraints[pr->joint];
  f[0] = f[1] = f[2] = 0.0;
  if (!lambda)
    return;
  c->type->jacobian(c, q, t, vals);
  for (int e = 0; e < pr->nnz; e++) {
    int coord = pr->coords[e], node = m->coord_node[coord];
    int k = coord - m->node_offset[node];
    if (m->node_body[node] == pr->body && k < 3)
      f[k] -= vals[e] * lambda[pr->row0 + pr->rows[e]];
  }
}

int ancf_probe_force_element(const ancf_case *cs, int f, const double *q,
                             const double *v, double t, int statics,
                             double *scratch, ancf_force_report *out) {
  const ancf_scene *m = cs->scene;
  const ancf_force_element *fe = &m->forces[f];
  double *x = scratch, *xv = x + ANCF_FORCE_MAX_COORDS;
  double *Q = xv + ANCF_FORCE_MAX_COORDS;
  int pos = 0;
  for (int k = 0; k < fe->nnodes; k++) {
    int off = m->node_offset[fe->node[k]];
    for (int c = 0; c < m->node_ncoord[fe->node[k]]; c++, pos++) {
      x[pos] = q[off + c];
      xv[pos] = v ? v[off + c] : 0.0;
    }
  }
  ancf_force_eval ev = {x, xv, t, statics, Q, NULL, NULL, NULL, 0};
  return fe->type->report(fe, &ev, out);
}

int ancf_probe_values(const ancf_case *cs, int p, const double *q,
                      const double *v, const double *lambda, double t,
                      double *scratch, double *out) {
  const ancf_probe *pr = &cs->probes[p];
  int n;
  ancf_probe_columns(pr->kind, &n);
  double a[3], b[3];
  switch (pr->kind) {
  case ANCF_PROBE_TANGENT:
    ancf_point_position(&pr->d1, q, out);
    unit(out);
    break;
  case ANCF_PROBE_NORMAL:
    ancf_point_position(&pr->d1, q, a);
    ancf_point_position(&pr->d2, q, b);
    out[0] = a[1] * b[2] - a[2] * b[1];
    out[1] = a[2] * b[0] - a[0] * b[2];
    out[2] = a[0] * b[1] - a[1] * b[0];
    unit(out);
    break;
  case ANCF_PROBE_REACTION:
    reaction(cs, pr, q, lambda, t, scratch, out);
    break;
  case ANCF_PROBE_CONTACT: {
    ancf_contact_totals T;
    ancf_contact_pair_totals(cs->scene, pr->force, q, v, &T);
    for (int k = 0; k < 3; k++)
      out[k] = T.normal[k] + T.tangential[k];
    out[3] = T.max_penetration;
    out[4] = T.energy;
    out[5] = cs->scene->contacts[pr->force].dissipated;
    break;
  }
  case ANCF_PROBE_FORCE_ELEMENT: {
    ancf_force_report r;
    if (ancf_probe_force_element(cs, pr->force, q, v, t, v == NULL, scratch,
                                 &r) != 0)
      r.force = r.elongation = r.rate = r.power = r.energy = NAN;
    out[0] = r.force, out[1] = r.elongation, out[2] = r.rate;
    out[3] = r.power, out[4] = r.energy;
    break;
  }
  default:
    ancf_point_position(&pr->point, q, out);
    for (int k = 0; k < 3; k++)
      out[3 + k] = out[k] - pr->point.p0[k];
  }
  return n;
}
