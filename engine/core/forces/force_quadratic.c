/* force_quadratic.c - quadratic functions of a force element's
 * coordinates (force_quadratic.h). For a = a0 + sum_i wa_i x[ia_i ..+3)
 * and b = b0 + sum_j wb_j x[ib_j ..+3),
 *   a . b = a0 . b0 + sum_i wa_i b0 . x_i + sum_j wb_j a0 . x_j
 *           + sum_ij wa_i wb_j x_i . x_j,
 * so g0 gains a0 . b0, l the middle terms and H the pairs (both (p, q)
 * and (q, p) of every coordinate pair p = ia_i + k, q = ib_j + k: a
 * coordinate in both vectors gets 2 wa wb on the diagonal, the second
 * derivative of wa wb x_p^2). */
#include "engine/core/forces/force_quadratic.h"

#include <stdlib.h>
#include <string.h>

int ancf_force_quadratic_init(ancf_force_quadratic *g, int n,
                              ancf_error *err) {
  g->n = n;
  g->g0 = 0.0;
  g->l = calloc((size_t)n, sizeof *g->l);
  g->H = calloc((size_t)n * (size_t)n, sizeof *g->H);
  if (!g->l || !g->H) {
    ancf_force_quadratic_free(g);
    return ancf_fail(err, ANCF_ERR_MEMORY, "out of memory");
  }
  return ANCF_OK;
}

void ancf_force_quadratic_free(ancf_force_quadratic *g) {
  free(g->l);
  free(g->H);
  g->l = g->H = NULL;
}

void ancf_force_quadratic_add_dot(ancf_force_quadratic *g, double scale,
                                  const ancf_lvec *a, const ancf_lvec *b) {
  int n = g->n;
  for (int k = 0; k < 3; k++)
    g->g0 += scale * a->v0[k] * b->v0[k];
  for (int i = 0; i < a->nblocks; i++)
    for (int k = 0; k < 3; k++)
      g->l[a->block[i] + k] += scale * a->weight[i] * b->v0[k];
  for (int j = 0; j < b->nblocks; j++)
    for (int k = 0; k < 3; k++)
      g->l[b->block[j] + k] += scale * b->weight[j] * a->v0[k];
  for (int i = 0; i < a->nblocks; i++)
    for (int j = 0; j < b->nblocks; j++)
      for (int k = 0; k < 3; k++) {
        int p = a->block[i] + k, q = b->block[j] + k;
        double w = scale * a->weight[i] * b->weight[j];
        g->H[p + n * q] += w;
        g->H[q + n * p] += w;
      }
}

double ancf_force_quadratic_eval(const ancf_force_quadratic *g,
                                 const double *x, double *grad) {
  int n = g->n;
  double value = g->g0;
  for (int i = 0; i < n; i++) {
    double hx = 0.0; /* (H x)_i; H is symmetric, so column i serves */
    for (int j = 0; j < n; j++)
      hx += g->H[j + n * i] * x[j];
    value += (g->l[i] + 0.5 * hx) * x[i];
    if (grad)
      grad[i] = g->l[i] + hx;
  }
  return value;
}

void ancf_force_quadratic_hessian_times(const ancf_force_quadratic *g,
                                        const double *y, double *out) {
  int n = g->n;
  for (int i = 0; i < n; i++) {
    out[i] = 0.0;
    for (int j = 0; j < n; j++)
      out[i] += g->H[j + n * i] * y[j];
  }
}

void ancf_force_quadratic_add_hessian(const ancf_force_quadratic *g,
                                      double scale, double *K) {
  int nn = g->n * g->n;
  if (scale != 0.0)
    for (int e = 0; e < nn; e++)
      K[e] += scale * g->H[e];
}
