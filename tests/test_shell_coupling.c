/* test_shell_coupling.c - checks of the edge coupling of `bending: exact`
 * shells (elements/shell_coupling.c): the interior-penalty energy
 *   Pi = Int_edge [<m_nn> theta + (beta/2)(Db_nn/h) theta^2] ds
 * across an edge two elements share, or a clamped edge.
 *
 * Reference values: central differences of the coupling's own energy and
 * gradient; closed forms of a fold: two flat elements, the second turned
 * about the shared edge by alpha, carry no moment, so Pi = beta Db/(2 h)
 * sin^2(alpha) l (l the edge length; theta = sin(alpha) for the triple
 * product), and a smooth state (no kink) has Pi = 0 and no penalty force.
 *
 * Checks (each prints its numbers and can fail):
 *   1. reference state: Pi = 0, gradient 0;
 *   2. gradient = central FD of Pi, Hessian = central FD of the gradient
 *      (step 1e-5 of the element size for positions, 1e-5 for gradients;
 *      relative Frobenius error <= 1e-8) at random large-deformation states
 *      (a smooth map that stretches, shears, rolls and turns, plus 2% nodal
 *      noise) on eleven pairings: side by side in xi, stacked in eta, the
 *      second element turned by 180 degrees (edges running opposite ways),
 *      a cylindrical reference, a clamped edge, and side by side and
 *      stacked with the second side's own edge nodes; then parallelogram
 *      elements (gradients at 60 degrees): side by side (shared edge along
 *      g2), the same with own edge nodes, stacked with own edge nodes
 *      (shared edge along g1, g2 skewed to it), a clamped edge; Hessian
 *      symmetric;
 *   3. rigid motion: Pi unchanged (1e-12 relative), the gradient rotates;
 *   4. the fold's closed form (two angles, both signs; also on both
 *      skewed directions, where theta must still be sin(fold)), and Pi = 0
 *      on a state rolled smoothly across the edge;
 *   5. the consistency term: on a state rolled across the edge (no kink),
 *      the gradient along a turn of the second side's edge gradients
 *      equals Int <m_nn> ds / sin(gradient, edge) from the sides' own
 *      curvatures (strains op) and the edge's normal, across xi and across
 *      eta, rectangular and skewed (nu = 0.3: a wrong moment row is off by
 *      70%, a wrong share by 100%, a missing twisting term on the skewed
 *      edge by 26%, missing sines by 25%; tolerance 1e-10: rounding, and
 *      on the skewed pairings the interpolation of the roll, 1e-11).
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "elements/dense.h"
#include "elements/element.h"

extern const ancf_element_type ancf_shell_element;
static const ancf_element_type *const shell = &ancf_shell_element;

#include "test_util.h"

#define NDOF 36
#define N2 72

/* A pairing: global nodes (positions and both gradients), the two
 * elements' node lists and the coupled edges. */
typedef struct pairing {
  const char *name;
  int nnodes;
  double X[10][9];     /* reference r, r_xi, r_eta (unit) of the nodes */
  int elem[2][4];      /* global node of each local node               */
  int edge[2];         /* local edges; elem 0 unused when clamped      */
  int sides;           /* 2 or 1 (clamped edge of element 1)           */
  double size;         /* element size                                 */
} pairing;

static void set_node(pairing *P, int k, const double r[3], const double gx[3],
                     const double gy[3]) {
  for (int j = 0; j < 3; ++j) {
    P->X[k][j] = r[j];
    P->X[k][3 + j] = gx[j];
    P->X[k][6 + j] = gy[j];
  }
}

/* nodes on a 3 x 2 grid of (u, v) = (i a, j b), flat or rolled onto a
 * cylinder of radius R about y (R = 0: flat) */
static void grid(pairing *P, double a, double b, double R) {
  P->nnodes = 6;
  P->size = sqrt(a * b);
  for (int j = 0; j < 2; ++j)
    for (int i = 0; i < 3; ++i) {
      double u = i * a, v = j * b, r[3], gx[3], gy[3] = {0, 1, 0};
      if (R > 0) {
        r[0] = R * sin(u / R), r[1] = v, r[2] = R * (1 - cos(u / R));
        gx[0] = cos(u / R), gx[1] = 0, gx[2] = sin(u / R);
      } else {
        r[0] = u, r[1] = v, r[2] = 0;
        gx[0] = 1, gx[1] = 0, gx[2] = 0;
      }
      set_node(P, j * 3 + i, r, gx, gy);
    }
}

/* nodes on an ni x nj grid i a g1 + j b g2 of unit g1, g2 in the plane
 * z = 0 (a parallelogram mesh when g1 . g2 != 0) */
static void skew_grid(pairing *P, int ni, int nj, double a, double b,
                      const double g1[3], const double g2[3]) {
  P->nnodes = ni * nj;
  P->size = sqrt(a * b);
  for (int j = 0; j < nj; ++j)
    for (int i = 0; i < ni; ++i) {
      double r[3];
      for (int q = 0; q < 3; ++q) r[q] = i * a * g1[q] + j * b * g2[q];
      set_node(P, j * ni + i, r, g1, g2);
    }
}

/* element 1 with its own copies (6, 7) of the shared nodes n1, n2, as
 * element 1's nodes e1 with the copies in place */
static void own_edge_nodes(pairing *P, int n1, int n2, const int e1[4]) {
  P->nnodes = 8;
  memcpy(P->X[6], P->X[n1], sizeof P->X[6]);
  memcpy(P->X[7], P->X[n2], sizeof P->X[7]);
  memcpy(P->elem[1], e1, 4 * sizeof *e1);
}

#define NPAIRINGS 11

static void make_pairings(pairing P[NPAIRINGS]) {
  /* 1. side by side in xi: element 0 = nodes 0 1 4 3, element 1 = 1 2 5 4 */
  memset(P, 0, NPAIRINGS * sizeof *P);
  grid(&P[0], 0.7, 0.5, 0.0);
  P[0].name = "side by side in xi";
  const int e0[4] = {0, 1, 4, 3}, e1[4] = {1, 2, 5, 4};
  memcpy(P[0].elem[0], e0, sizeof e0);
  memcpy(P[0].elem[1], e1, sizeof e1);
  P[0].edge[0] = 1, P[0].edge[1] = 3, P[0].sides = 2;
  /* 2. stacked in eta: the same grid read with x and y swapped */
  P[1].name = "stacked in eta";
  P[1].nnodes = 6;
  P[1].size = sqrt(0.7 * 0.5);
  for (int j = 0; j < 3; ++j)
    for (int i = 0; i < 2; ++i) {
      double r[3] = {0.5 * i, 0.7 * j, 0}, gx[3] = {1, 0, 0}, gy[3] = {0, 1, 0};
      set_node(&P[1], 2 * j + i, r, gx, gy);
    }
  const int s0[4] = {0, 1, 3, 2}, s1[4] = {2, 3, 5, 4};
  memcpy(P[1].elem[0], s0, sizeof s0);
  memcpy(P[1].elem[1], s1, sizeof s1);
  P[1].edge[0] = 2, P[1].edge[1] = 0, P[1].sides = 2;
  /* 3. the second element turned by 180 degrees: its node 0 at (2a, b),
   * its gradients reversed; the shared edge is its edge 1, run from (a, b)
   * to (a, 0) */
  P[2] = P[0];
  P[2].name = "second turned by 180 degrees";
  P[2].nnodes = 10; /* nodes 6..9: element 1's own copies, reversed */
  const int src[4] = {5, 4, 1, 2};
  for (int k = 0; k < 4; ++k) {
    const double *x = P[0].X[src[k]];
    double gx[3] = {-x[3], -x[4], -x[5]}, gy[3] = {-x[6], -x[7], -x[8]};
    set_node(&P[2], 6 + k, x, gx, gy);
  }
  const int t1[4] = {6, 7, 8, 9};
  memcpy(P[2].elem[1], t1, sizeof t1);
  P[2].edge[1] = 1;
  /* 4. cylindrical reference (radius 1.1) side by side */
  P[3] = P[0];
  grid(&P[3], 0.6, 0.5, 1.1);
  P[3].name = "cylindrical reference";
  /* 5. a clamped edge: element 1's edge 3 */
  P[4] = P[0];
  P[4].name = "clamped edge";
  P[4].sides = 1;
  /* 6. side by side, element 1 with its own copies (6, 7) of the edge
   * nodes 1 and 4, so that its gradients there may differ (a fold) */
  P[5] = P[0];
  P[5].name = "side by side, own edge nodes";
  P[5].nnodes = 8;
  memcpy(P[5].X[6], P[0].X[1], sizeof P[5].X[6]);
  memcpy(P[5].X[7], P[0].X[4], sizeof P[5].X[7]);
  const int f1[4] = {6, 2, 5, 7};
  memcpy(P[5].elem[1], f1, sizeof f1);
  /* 7. stacked in eta with own edge nodes (copies 6, 7 of 2, 3), the
   * layout turned by -90 degrees about z: eta along global x, xi along -y
   * (so a roll about y bends across the shared edge) */
  P[6] = P[1];
  P[6].name = "stacked in eta, own edge nodes, turned";
  P[6].nnodes = 8;
  memcpy(P[6].X[6], P[1].X[2], sizeof P[6].X[6]);
  memcpy(P[6].X[7], P[1].X[3], sizeof P[6].X[7]);
  for (int k = 0; k < 8; ++k)
    for (int b = 0; b < 3; ++b) { /* (x, y) -> (y, -x) */
      double *v = P[6].X[k] + 3 * b, x = v[0];
      v[0] = v[1];
      v[1] = -x;
    }
  const int f2[4] = {6, 7, 5, 4};
  memcpy(P[6].elem[1], f2, sizeof f2);
  /* 8-11. parallelogram elements (gradients at 60 degrees), laid out so
   * that the shared edge runs along y (a roll about y bends across it):
   * side by side in xi, the edge along g2 = y and g1 at 60 degrees to it;
   * the same with own edge nodes; stacked in eta with own edge nodes, the
   * edge along g1 = -y and g2 at 60 degrees to it; a clamped edge */
  const double al = acos(-1.0) / 3.0;
  const double u1[3] = {sin(al), cos(al), 0}, u2[3] = {0, 1, 0};
  skew_grid(&P[7], 3, 2, 0.7, 0.5, u1, u2);
  P[7].name = "skewed 60 degrees, side by side in xi";
  memcpy(P[7].elem, P[0].elem, sizeof P[7].elem);
  P[7].edge[0] = 1, P[7].edge[1] = 3, P[7].sides = 2;
  P[8] = P[7];
  P[8].name = "skewed, side by side, own edge nodes";
  own_edge_nodes(&P[8], 1, 4, f1);
  const double v1[3] = {0, -1, 0}, v2[3] = {sin(al), -cos(al), 0};
  skew_grid(&P[9], 2, 3, 0.5, 0.7, v1, v2);
  P[9].name = "skewed, stacked in eta, own edge nodes";
  memcpy(P[9].elem, P[1].elem, sizeof P[9].elem);
  P[9].edge[0] = 2, P[9].edge[1] = 0, P[9].sides = 2;
  own_edge_nodes(&P[9], 2, 3, f2);
  P[10] = P[7];
  P[10].name = "skewed, clamped edge";
  P[10].sides = 1;
}

/* The shared edge of the flat pairings used below runs along y: its x,
 * length and the height of element 0 across it. */
static void edge_geometry(const pairing *P, double *x_edge, double *length,
                          double *height) {
  const int *ends = ancf_surface_edge_nodes[P->edge[0]];
  const double *a = P->X[P->elem[0][ends[0]]];
  const double *b = P->X[P->elem[0][ends[1]]];
  *x_edge = a[0];
  *length = fabs(b[1] - a[1]);
  double lo = a[0];
  for (int k = 0; k < 4; ++k) lo = fmin(lo, P->X[P->elem[0][k]][0]);
  *height = a[0] - lo;
}

typedef struct fixture {
  const pairing *P;
  void *d[2];
  void *c;
  int reversed;
} fixture;

/* the element vector of element s from global node values g[node][9] */
static void gather(const pairing *P, int s, double g[][9], double *e) {
  for (int k = 0; k < 4; ++k) memcpy(e + 9 * k, g[P->elem[s][k]], 9 * sizeof *e);
}

static void fixture_init(fixture *F, const pairing *P, double t, double nu) {
  F->P = P;
  double e0[NDOF];
  for (int s = 2 - P->sides; s < 2; ++s) {
    F->d[s] = calloc(1, shell->data_size);
    gather(P, s, (double(*)[9])P->X, e0);
    shell_test_init(shell, F->d[s], e0, t, nu, 1, 1);
  }
  if (P->sides == 1) F->d[0] = NULL;
  /* reversed: the shared edge starts at different nodes */
  const int first0 = ancf_surface_edge_nodes[P->edge[0]][0];
  const int first1 = ancf_surface_edge_nodes[P->edge[1]][0];
  F->reversed = P->sides == 2 && P->elem[0][first0] != P->elem[1][first1];
  if (P->sides == 2 && F->reversed) {
    /* node 6.. are copies: compare positions instead of indices */
    const double *a = P->X[P->elem[0][first0]];
    const double *b = P->X[P->elem[1][first1]];
    F->reversed = fabs(a[0] - b[0]) + fabs(a[1] - b[1]) + fabs(a[2] - b[2]) >
                  1e-12;
  }
  F->c = calloc(1, shell->edge_coupling_size());
  ancf_error err = {0, ""};
  if (shell->edge_coupling_init(F->c, F->d[0], P->edge[0], F->d[1], P->edge[1],
                                F->reversed, &err) != ANCF_OK) {
    fprintf(stderr, "edge_coupling_init failed: %s\n", err.message);
    exit(1);
  }
}

static void fixture_free(fixture *F) {
  free(F->d[0]);
  free(F->d[1]);
  free(F->c);
}

static double energy(const fixture *F, const double *E) {
  double U, f[N2];
  if (shell->edge_coupling_eval(F->c, F->P->sides == 2 ? E : NULL,
                                E + NDOF, &U, f, NULL) != ANCF_OK) {
    fprintf(stderr, "edge_coupling_eval failed\n");
    exit(1);
  }
  return U;
}

static void gradient(const fixture *F, const double *E, double *f, double *K) {
  double U;
  if (shell->edge_coupling_eval(F->c, F->P->sides == 2 ? E : NULL, E + NDOF,
                                &U, f, K) != ANCF_OK) {
    fprintf(stderr, "edge_coupling_eval failed\n");
    exit(1);
  }
}

/* The nodes deformed by test_util.h's map. */
static void deformed_nodes(const pairing *P, const shell_deformation *m,
                           double g[][9]) {
  for (int k = 0; k < P->nnodes; ++k) shell_deform_node(m, P->X[k], g[k]);
}

static void large_state(prng *r, const pairing *P, double *E) {
  shell_deformation m;
  shell_random_deformation(r, P->size, &m);
  double g[10][9];
  deformed_nodes(P, &m, g);
  /* noise per global node (shared nodes stay shared); the reversed copies
   * get their originals' noise, gradients negated */
  double noise[10][9];
  for (int k = 0; k < P->nnodes; ++k)
    for (int i = 0; i < 9; ++i)
      noise[k][i] = 0.02 * (i < 3 ? P->size : 1.0) * prng_uniform(r);
  if (P->nnodes == 10) {
    const int src[4] = {5, 4, 1, 2};
    for (int k = 0; k < 4; ++k)
      for (int i = 0; i < 9; ++i)
        noise[6 + k][i] = (i < 3 ? 1.0 : -1.0) * noise[src[k]][i];
  }
  for (int k = 0; k < P->nnodes; ++k)
    for (int i = 0; i < 9; ++i) g[k][i] += noise[k][i];
  memset(E, 0, N2 * sizeof *E);
  for (int s = 2 - P->sides; s < 2; ++s) gather(P, s, g, E + s * NDOF);
}

static double step(const pairing *P, int i) {
  return 1e-5 * ((i % 9) < 3 ? P->size : 1.0);
}

static void test_reference(const fixture *F, int *failures) {
  double E[N2] = {0}, f[N2];
  for (int s = 2 - F->P->sides; s < 2; ++s)
    gather(F->P, s, (double(*)[9])F->P->X, E + s * NDOF);
  double U = energy(F, E);
  gradient(F, E, f, NULL);
  check(failures, "reference: |Pi|", fabs(U), 1e-14);
  check(failures, "reference: |gradient|", norm(f, N2), 1e-12);
}

static void test_fd(const fixture *F, int *failures) {
  prng r = {9173};
  static double K[N2 * N2], Kfd[N2 * N2];
  double wf = 0, wk = 0, asym = 0;
  const int lo = F->P->sides == 2 ? 0 : NDOF;
  for (int it = 0; it < 6; ++it) {
    double E[N2], f[N2], fd[N2], Ep[N2], fp[N2], fm[N2];
    large_state(&r, F->P, E);
    gradient(F, E, f, K);
    memset(fd, 0, sizeof fd);
    memset(Kfd, 0, sizeof Kfd);
    for (int i = lo; i < N2; ++i) {
      const double h = step(F->P, i);
      memcpy(Ep, E, sizeof Ep);
      Ep[i] = E[i] + h;
      const double Up = energy(F, Ep);
      gradient(F, Ep, fp, NULL);
      Ep[i] = E[i] - h;
      const double Um = energy(F, Ep);
      gradient(F, Ep, fm, NULL);
      fd[i] = (Up - Um) / (2 * h);
      for (int k = 0; k < N2; ++k) Kfd[k + N2 * i] = (fp[k] - fm[k]) / (2 * h);
    }
    wf = fmax(wf, diff_norm(f, fd, N2) / norm(f, N2));
    wk = fmax(wk, diff_norm(K, Kfd, N2 * N2) / norm(K, N2 * N2));
    double a = 0;
    for (int i = 0; i < N2; ++i)
      for (int j = 0; j < N2; ++j)
        a = fmax(a, fabs(K[i + N2 * j] - K[j + N2 * i]));
    double kmax = 0;
    for (int i = 0; i < N2 * N2; ++i) kmax = fmax(kmax, fabs(K[i]));
    asym = fmax(asym, a / kmax);
  }
  check(failures, "max |f - FD(Pi)| / |f| (6 states)", wf, 1e-8);
  check(failures, "max |K - FD(f)| / |K| (6 states)", wk, 1e-8);
  check(failures, "max |K - K^T| / max |K|", asym, 1e-12);
}

static void test_rigid(const fixture *F, int *failures) {
  prng r = {31};
  double E[N2], Eq[N2], f[N2], fq[N2], Qf[N2];
  large_state(&r, F->P, E);
  const double axis[3] = {0.3, -1.0, 0.5}, c[3] = {1.5, -2.0, 0.7};
  double Q[9];
  rotation(axis, 2.5, Q);
  turn_blocks(Q, E, N2 / 3, Eq);
  for (int b = 0; b < N2 / 3; b += 3) /* the nodes' positions move by c */
    if (F->P->sides == 2 || b >= 12)
      for (int i = 0; i < 3; ++i) Eq[3 * b + i] += c[i];
  const double U = energy(F, E), Uq = energy(F, Eq);
  gradient(F, E, f, NULL);
  gradient(F, Eq, fq, NULL);
  turn_blocks(Q, f, N2 / 3, Qf);
  check(failures, "rigid motion: |Pi(QE + c) - Pi(E)| / |Pi|",
        fabs(Uq - U) / fabs(U), 1e-12);
  check(failures, "rigid motion: |f(QE + c) - Q f(E)| / |f|",
        diff_norm(fq, Qf, N2) / norm(f, N2), 1e-11);
}

/* Turns element 1 (its own nodes) about the shared edge (the line x = a,
 * z = 0 of a flat pairing) by alpha towards +z. */
static void fold(const pairing *P, double alpha, double *E) {
  double g[10][9], a, l, h;
  memcpy(g, P->X, sizeof g[0] * (size_t)P->nnodes);
  edge_geometry(P, &a, &l, &h);
  const double ca = cos(alpha), sa = sin(alpha);
  for (int k = 0; k < P->nnodes; ++k) {
    int mine = 0;
    for (int j = 0; j < 4; ++j) mine |= P->elem[1][j] == k;
    if (!mine) continue;
    double *x = g[k];
    const double dx = x[0] - a, dz = x[2];
    x[0] = a + ca * dx - sa * dz;
    x[2] = sa * dx + ca * dz;
    for (int gd = 1; gd <= 2; ++gd) {
      double *v = x + 3 * gd, vx = v[0], vz = v[2];
      v[0] = ca * vx - sa * vz;
      v[2] = sa * vx + ca * vz;
    }
  }
  memset(E, 0, N2 * sizeof *E);
  for (int s = 0; s < 2; ++s) gather(P, s, g, E + s * NDOF);
}

/* The consistency term on a bent state without kinks: the gradient of Pi
 * along a turn of the second side's cross-edge gradients c at its own edge
 * nodes towards the normal by |c| is Int <m_nn> ds / sin(c, edge), the
 * mean moment across the edge times the turn of the surface about the
 * edge (theta' = 1/sin(c, edge) at every edge point: the rolled state has
 * no bubbles in the cross-edge gradient, and a roll keeps angles). m_nn =
 * n^T M n with M = Db [[k11 + nu k22, (1 - nu) k12], [., nu k11 + k22]]
 * from each side's curvature at the edge points (its strains op), n the
 * edge's unit in-plane normal in the strains' frame (e1 = r_xi/|r_xi|,
 * e2 = e3 x e1). Checks which moment row, share and weights the coupling
 * uses; the pairing P is flat with its shared edge along y, rolled here
 * onto radius R about y. */
static void test_consistency(const pairing *P, int across_xi, int *failures) {
  const double t = 0.05, E = 2.0e3, nu = 0.3, R = 1.7;
  fixture F;
  fixture_init(&F, P, t, nu);
  shell_deformation m = {1.0, 1.0, 0.0, R, {1, 0, 0, 0, 1, 0, 0, 0, 1},
                         {0, 0, 0}};
  double g[10][9], Es[N2] = {0}, V[N2] = {0}, f[N2];
  deformed_nodes(P, &m, g);
  for (int s = 0; s < 2; ++s) gather(P, s, g, Es + s * NDOF);
  /* the turn: side 2's own edge nodes (not in side 1), cross gradient
   * (block 1: r_xi across xi, block 2: r_eta across eta) towards n */
  const int block = across_xi ? 1 : 2;
  double x_edge, l, h;
  edge_geometry(P, &x_edge, &l, &h);
  const double *X0 = P->X[P->elem[0][0]];
  const double len1 = norm(X0 + 3, 3), *c = X0 + 3 * block;
  /* the edge normal x in the frame (e1, e2 = z x e1), and the turn of the
   * surface about the edge (y) per unit turn of c */
  const double n1 = X0[3] / len1, n2 = -X0[4] / len1;
  const double turn = norm(c, 3) / sqrt(c[0] * c[0] + c[2] * c[2]);
  for (int k = 0; k < 4; ++k) {
    const int node = P->elem[1][k];
    int shared_pos = 0;
    for (int j = 0; j < 4; ++j)
      shared_pos |= fabs(P->X[node][0] - P->X[P->elem[0][j]][0]) +
                        fabs(P->X[node][1] - P->X[P->elem[0][j]][1]) <
                    1e-12;
    if (!shared_pos) continue;
    const double *x = Es + NDOF + 9 * k;
    double n[3], len = norm(x + 3 * block, 3);
    const double gx[3] = {x[3], x[4], x[5]}, gy[3] = {x[6], x[7], x[8]};
    n[0] = gx[1] * gy[2] - gx[2] * gy[1];
    n[1] = gx[2] * gy[0] - gx[0] * gy[2];
    n[2] = gx[0] * gy[1] - gx[1] * gy[0];
    const double ln = norm(n, 3);
    for (int q = 0; q < 3; ++q) V[NDOF + 9 * k + 3 * block + q] = len * n[q] / ln;
  }
  gradient(&F, Es, f, NULL);
  double fV = 0.0;
  for (int i = 0; i < N2; ++i) fV += f[i] * V[i];
  /* Int <m_nn> ds by the 4-point Gauss rule on [0, 1] (closed form) */
  const double r = 2.0 / 7.0 * sqrt(6.0 / 5.0);
  const double xg[4] = {0.5 * (1 - sqrt(3.0 / 7 + r)), 0.5 * (1 - sqrt(3.0 / 7 - r)),
                        0.5 * (1 + sqrt(3.0 / 7 - r)), 0.5 * (1 + sqrt(3.0 / 7 + r))};
  const double wg[4] = {(18 - sqrt(30.0)) / 72, (18 + sqrt(30.0)) / 72,
                        (18 + sqrt(30.0)) / 72, (18 - sqrt(30.0)) / 72};
  const double Db = E / (1 - nu * nu) * t * t * t / 12.0;
  double want = 0.0;
  for (int p = 0; p < 4; ++p) {
    double mean = 0.0;
    for (int s = 0; s < 2; ++s) {
      /* side 1 at its far edge (xi or eta = 1), side 2 at its near one */
      const double xi[2] = {across_xi ? (s == 0 ? 1.0 : 0.0) : xg[p],
                            across_xi ? xg[p] : (s == 0 ? 1.0 : 0.0)};
      double out[6], density;
      if (shell->strains(F.d[s], Es + s * NDOF, xi, out, &density) != ANCF_OK) {
        fprintf(stderr, "strains failed\n");
        exit(1);
      }
      const double k11 = out[3], k22 = out[4], k12 = out[5];
      mean += 0.5 * Db *
              (n1 * n1 * (k11 + nu * k22) + n2 * n2 * (nu * k11 + k22) +
               2.0 * n1 * n2 * (1.0 - nu) * k12);
    }
    want += wg[p] * l * mean * turn;
  }
  printf("  Int <m_nn> ds = %.12e (|k| R = %.4f)\n", want,
         fabs(want) / (Db * l) * R);
  check(failures, "consistency: |f.V - Int <m_nn> ds| / |Int <m_nn> ds|",
        fabs(fV - want) / fabs(want), 1e-10);
  fixture_free(&F);
}

static void test_closed_forms(const pairing *P, const pairing *Pfold,
                              int *failures) {
  const double t = 0.05, E = 2.0e3, nu = 0.3, beta = 10.0;
  fixture F;
  fixture_init(&F, Pfold, t, nu);
  const double Db = E / (1 - nu * nu) * t * t * t / 12.0;
  double x_edge, l, h; /* h: the height across the edge, l: its length */
  edge_geometry(Pfold, &x_edge, &l, &h);
  double worst = 0.0;
  const double alphas[4] = {0.3, -0.3, 1.2, -1.2};
  for (int k = 0; k < 4; ++k) {
    double Ev[N2];
    fold(Pfold, alphas[k], Ev);
    const double U = energy(&F, Ev);
    const double s = sin(alphas[k]);
    const double want = 0.5 * beta * Db / h * s * s * l;
    worst = fmax(worst, fabs(U - want) / want);
  }
  check(failures, "fold: Pi = beta Db/(2h) sin^2(alpha) l (4 angles)", worst,
        1e-12);
  fixture_free(&F);
  fixture_init(&F, P, t, nu);
  /* rolled smoothly across the edge (the same map on both sides, no
   * noise): no kink, so Pi = 0 */
  shell_deformation m = {1.0, 1.0, 0.0, 1.3, {1, 0, 0, 0, 1, 0, 0, 0, 1},
                         {0, 0, 0}};
  double g[10][9], Es[N2] = {0};
  deformed_nodes(P, &m, g);
  for (int s = 0; s < 2; ++s) gather(P, s, g, Es + s * NDOF);
  const double Us = energy(&F, Es);
  check(failures, "rolled smoothly across the edge: |Pi| / (Db l / h)",
        fabs(Us) / (Db * l / h), 1e-9);
  (void)x_edge;
  fixture_free(&F);
}

int main(void) {
  int failures = 0;
  pairing P[NPAIRINGS];
  make_pairings(P);
  for (int k = 0; k < NPAIRINGS; ++k) {
    printf("%d. %s\n", k + 1, P[k].name);
    fixture F;
    fixture_init(&F, &P[k], 0.05 * P[k].size, 0.3);
    test_reference(&F, &failures);
    test_fd(&F, &failures);
    test_rigid(&F, &failures);
    fixture_free(&F);
  }
  printf("12. closed forms: fold of pairing 6, smooth roll of 1; skewed: "
         "fold and roll of 9, of 10\n");
  test_closed_forms(&P[0], &P[5], &failures);
  test_closed_forms(&P[8], &P[8], &failures);
  test_closed_forms(&P[9], &P[9], &failures);
  printf("13. consistency term across xi (pairing 6) and across eta (7); "
         "skewed: 9, 10\n");
  test_consistency(&P[5], 1, &failures);
  test_consistency(&P[6], 0, &failures);
  test_consistency(&P[8], 1, &failures);
  test_consistency(&P[9], 0, &failures);
  printf("%s: %d failure(s)\n", failures ? "FAILED" : "passed", failures);
  return failures ? 1 : 0;
}
