/* rigid_frame.c - the normalisation constraints of a rigid body in natural
 * coordinates (elements/rigid.c): its frame a, b, c stays orthonormal,
 *   rows 0-2: (a.a - 1)/2, (b.b - 1)/2, (c.c - 1)/2,
 *   rows 3-5: a.b, b.c, c.a,
 * quadratic in the coordinates (a nonlinear kind): Phi_q holds the vectors
 * themselves, the Hessians are constant (identity blocks). With c free the
 * six rows leave three rotations; a frame whose coordinates are partly
 * fixed (planar motion: c = e_z held) keeps only the rows that hold a free
 * coordinate.
 *
 * The case loader adds one per rigid body (keeping the rows a boundary
 * condition does not already settle); case file, for completeness:
 * {type: rigid_frame, at: NODE (a rigid body's), rows: [0, ..., 5]}. */
#include <math.h>
#include <stddef.h>
#include <stdlib.h>

#include "constraints/constraint.h"

typedef struct frame_data {
  int a;         /* first coordinate of a; b = a + 3, c = a + 6          */
  int nrows;
  int row[6];    /* which of the six rows                               */
} frame_data;

/* The two vector blocks (offsets from a) of row r: (u, v), u == v for the
 * norm rows. */
static void frame_row_vectors(int r, int *u, int *v) {
  static const int U[6] = {0, 3, 6, 0, 3, 6}, V[6] = {0, 3, 6, 3, 6, 0};
  *u = U[r];
  *v = V[r];
}

enum { FR_AT, FR_ROWS };
static const ancf_param frame_params[] = {{"at", ANCF_PARAM_NODE, 1},
                                          {"rows", ANCF_PARAM_NUMBERS, 0},
                                          {NULL, 0, 0}};

static int frame_build(ancf_constraint *c, const ancf_constraint_args *args,
                       int *bad_param, ancf_error *err) {
  const ancf_param_value *v = args->values;
  const ancf_node_ref *n = &v[FR_AT].nodes[0];
  if (n->ncoord != 12) {
    *bad_param = FR_AT;
    return ancf_fail(err, ANCF_ERR_INPUT,
                     "rigid_frame acts on a rigid body's node (12 "
                     "coordinates), not one of %d",
                     n->ncoord);
  }
  frame_data *D = calloc(1, sizeof *D);
  if (!D)
    return ancf_fail(err, ANCF_ERR_MEMORY, "out of memory");
  D->a = n->offset + 3;
  int count = v[FR_ROWS].present ? v[FR_ROWS].nnumbers : 6;
  for (int k = 0; k < count && k < 6; k++) {
    double r = v[FR_ROWS].present ? v[FR_ROWS].numbers[k] : k;
    if (!(r == floor(r) && r >= 0 && r < 6) ||
        (k > 0 && !(r > D->row[k - 1]))) {
      free(D);
      *bad_param = FR_ROWS;
      return ancf_fail(err, ANCF_ERR_INPUT,
                       "rows must be increasing indices in 0..5 (the "
                       "frame's norm rows 0-2 and orthogonality rows 3-5)");
    }
    D->row[D->nrows++] = (int)r;
  }
  if (count > 6 || D->nrows == 0) {
    free(D);
    *bad_param = FR_ROWS;
    return ancf_fail(err, ANCF_ERR_INPUT, "rows must list 1 to 6 rows");
  }
  c->nrows = D->nrows;
  c->data = D;
  return ANCF_OK;
}

static void frame_residual(const ancf_constraint *c, const double *q, double t,
                           double *phi) {
  (void)t;
  const frame_data *D = c->data;
  for (int k = 0; k < D->nrows; k++) {
    int u, v, r = D->row[k];
    frame_row_vectors(r, &u, &v);
    const double *x = q + D->a + u, *y = q + D->a + v;
    double d = x[0] * y[0] + x[1] * y[1] + x[2] * y[2];
    phi[k] = r < 3 ? 0.5 * (d - 1.0) : d;
  }
}

static int frame_jacobian_nnz(const ancf_constraint *c) {
  const frame_data *D = c->data;
  int n = 0;
  for (int k = 0; k < D->nrows; k++)
    n += D->row[k] < 3 ? 3 : 6;
  return n;
}

/* Row k: dPhi/du = v (3 entries), and for r >= 3 dPhi/dv = u. */
static void frame_jacobian_pattern(const ancf_constraint *c, int *rows,
                                   int *coords) {
  const frame_data *D = c->data;
  int e = 0;
  for (int k = 0; k < D->nrows; k++) {
    int u, v;
    frame_row_vectors(D->row[k], &u, &v);
    for (int i = 0; i < 3; i++, e++) {
      rows[e] = k;
      coords[e] = D->a + u + i;
    }
    for (int i = 0; D->row[k] >= 3 && i < 3; i++, e++) {
      rows[e] = k;
      coords[e] = D->a + v + i;
    }
  }
}

static void frame_jacobian(const ancf_constraint *c, const double *q,
                           double t, double *values) {
  (void)t;
  const frame_data *D = c->data;
  int e = 0;
  for (int k = 0; k < D->nrows; k++) {
    int u, v;
    frame_row_vectors(D->row[k], &u, &v);
    for (int i = 0; i < 3; i++)
      values[e++] = q[D->a + v + i];
    for (int i = 0; D->row[k] >= 3 && i < 3; i++)
      values[e++] = q[D->a + u + i];
  }
}

static void frame_time_derivatives(const ancf_constraint *c, const double *q,
                                   double t, double *phi_t, double *phi_tt) {
  (void)q;
  (void)t;
  for (int k = 0; k < c->nrows; k++)
    phi_t[k] = phi_tt[k] = 0.0;
}

/* Norm row: d2/du2 = I (3 entries); orthogonality row: (u, v) and (v, u)
 * identity blocks (6 entries), all of value 1. */
static int frame_hessian_nnz(const ancf_constraint *c) {
  return frame_jacobian_nnz(c);
}

static void frame_hessian_pattern(const ancf_constraint *c, int *rows,
                                  int *ci, int *cj) {
  const frame_data *D = c->data;
  int e = 0;
  for (int k = 0; k < D->nrows; k++) {
    int u, v;
    frame_row_vectors(D->row[k], &u, &v);
    for (int i = 0; i < 3; i++, e++) {
      rows[e] = k;
      ci[e] = D->a + u + i;
      cj[e] = D->a + v + i;
    }
    for (int i = 0; D->row[k] >= 3 && i < 3; i++, e++) {
      rows[e] = k;
      ci[e] = D->a + v + i;
      cj[e] = D->a + u + i;
    }
  }
}

static void frame_hessian(const ancf_constraint *c, const double *q, double t,
                          double *values) {
  (void)q;
  (void)t;
  int n = frame_hessian_nnz(c);
  for (int e = 0; e < n; e++)
    values[e] = 1.0;
}

const ancf_constraint_type ancf_rigid_frame = {
    .name = "rigid_frame",
    .linear = 0,
    .params = frame_params,
    .build = frame_build,
    .free_data = free,
    .residual = frame_residual,
    .jacobian_nnz = frame_jacobian_nnz,
    .jacobian_pattern = frame_jacobian_pattern,
    .jacobian = frame_jacobian,
    .time_derivatives = frame_time_derivatives,
    .hessian_nnz = frame_hessian_nnz,
    .hessian_pattern = frame_hessian_pattern,
    .hessian = frame_hessian};
