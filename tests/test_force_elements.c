/* test_force_elements.c - every force-element kind of the registry
 * (engine/core/force_element.h) on a scene loaded from a case text: two
 * rigid bodies A and B with turned frames, a revolute joint between them
 * and one from A to ground, and elements of every kind between the two
 * bodies and to ground (spring_damper, rotational_spring_damper,
 * torque_motor with a prescribed torque and with a DC line, bushing with
 * full 6 x 6 stiffness and damping). For each element:
 *   1. at random states with large relative motion (each body turned by up
 *      to 2.5 rad about a random axis and moved, its frame vectors
 *      perturbed by 2 % off orthonormal - the kinds' algebra holds off the
 *      manifold of the frame constraints too - and random velocities):
 *      K = dQ/dx and C = dQ/dv against central differences of Q, in
 *      dynamics and in statics (C zero there); K symmetric where the kind
 *      says it is not unsymmetric, C zero where it is not velocity
 *      dependent; the report's power equals Q . v. The central difference
 *      of a smooth Q has error h^2 |Q'''| / 6 ~ 1e-12 relative at h = 1e-6
 *      on O(1) data, and round-off eps |Q| / h ~ 1e-10: the limit 1e-6 of
 *      the largest entry is far above both and far below any wrong term.
 *   2. the elements marked conservative (no damping, no actuator): Q =
 *      -dV/dx by central differences of the reported energy (1e-6).
 *   3. rigid motion, for the elements between the two bodies: the whole
 *      state turned and moved (velocities turned) leaves the energy
 *      unchanged and turns each 3-block of Q (1e-10 relative: round-off).
 *   4. about the revolute to ground, on the joint (A turned about the axis
 *      by alpha, spinning at omega): the spring's twist is alpha - phi0
 *      and its torque -k (alpha - phi0) - c omega + actuator for |alpha| <
 *      0.9 pi and it refuses the state beyond; the torque motor's torque
 *      is T g(t) at any alpha over three turns (no limit), its power T
 *      omega; the DC line's torque T_s (1 - omega / w_f).
 * Usage: test_force_elements (no arguments). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "engine/case/case.h"
#include "test_util.h"

#define NMAX ANCF_FORCE_MAX_COORDS

static const char scene_text[] =
    "case: force_elements_unit\n"
    "bodies:\n"
    "  - {name: A, type: rigid_body, mass: 1, inertia: [0.1, 0.12, 0.15],\n"
    "     origin: [0.1, 0.2, 0.3], axes: [[0.6, 0.8, 0], [-0.8, 0.6, 0]]}\n"
    "  - {name: B, type: rigid_body, mass: 2, inertia: [0.2, 0.15, 0.1],\n"
    "     origin: [0.6, -0.1, 0.4], axes: [[0, 0.6, 0.8], [0, -0.8, 0.6]]}\n"
    "joints:\n"
    "  - {type: revolute, name: hinge_ab, at: {body: B, local: [0.1, -0.3, "
    "-0.5]},\n"
    "     to: {body: A, local: [0, 0, 0]}, axis: [1, 2, 2]}\n"
    "  - {type: revolute, name: hinge_a, at: {body: A, local: [0, 0, 0]},\n"
    "     to: ground, axis: [0.3, -1, 0.5]}\n"
    "force_elements:\n"
    "  - {type: spring_damper, name: spring_ab, at: {body: A, local: [0.2, "
    "0.1, 0]},\n"
    "     to: {body: B, local: [0.1, 0.2, 0.3]}, stiffness: 30, damping: 2,\n"
    "     actuator: 1.5, rest_length: 0.4}\n"
    "  - {type: spring_damper, name: spring_a, at: {body: A, local: [0.2, 0, "
    "0.1]},\n"
    "     to: ground, anchor: [1, 1, 1], stiffness: 10, damping: 0.5}\n"
    "  - {type: rotational_spring_damper, name: rsd_ab, joint: hinge_ab,\n"
    "     stiffness: 3, damping: 0.5, rest_angle: 0.2, torque: 1.5,\n"
    "     ramp: [[0, 0], [1, 2]]}\n"
    "  - {type: rotational_spring_damper, name: rsd_a, joint: hinge_a,\n"
    "     stiffness: 2, damping: 0.1, rest_angle: -4, torque: 0.7}\n"
    "  - {type: rotational_spring_damper, name: cons_rsd_ab, joint: "
    "hinge_ab,\n"
    "     stiffness: 5, rest_angle: -0.4}\n"
    "  - {type: torque_motor, name: dc_ab, joint: hinge_ab, stall_torque: 4,\n"
    "     free_speed: 7}\n"
    "  - {type: torque_motor, name: motor_a, joint: hinge_a, torque: 2.5,\n"
    "     ramp: [[0, 0], [1, 2]]}\n"
    "  - {type: bushing, name: bushing_ab, at: {body: B, local: [0.1, -0.3, "
    "-0.5]},\n"
    "     to: {body: A, local: [0.05, 0, 0]},\n"
    "     stiffness: [20, 3, 1, 0, 0.5, 0.2,  3, 15, -2, -0.3, 0, 0.4,\n"
    "                 1, -2, 10, 0.1, -0.2, 0,  0, -0.3, 0.1, 1, 0.1, 0,\n"
    "                 0.5, 0, -0.2, 0.1, 2, 0.3,  0.2, 0.4, 0, 0, 0.3, 1.2],\n"
    "     damping: [2, 0.1, 0, 0, 0, 0.1,  0.1, 1, 0, 0, 0, 0,\n"
    "               0, 0, 1.5, 0, 0, 0,  0, 0, 0, 0.2, 0, 0,\n"
    "               0, 0, 0, 0, 0.3, 0,  0.1, 0, 0, 0, 0, 0.25]}\n"
    "  - {type: bushing, name: bushing_a, at: {body: A, local: [0.3, 0, 0]},\n"
    "     to: ground, stiffness: [10, 20, 30, 1, 2, 3],\n"
    "     damping: [1, 1, 1, 0.1, 0.1, 0.1]}\n"
    "  - {type: bushing, name: cons_bushing_ab, at: {body: A, local: [0, 0, "
    "0]},\n"
    "     to: {body: B, local: [0, 0, 0]}, stiffness: [5, 6, 7, 0.5, 0.6, "
    "0.7]}\n"
    "solver: {type: generalized_alpha, t_end: 1, output_interval: 1,\n"
    "         generalized_alpha: {h: 0.01}}\n"
    "output: {vtk: false}\n";

/* The time of every evaluation: the ramps [[0, 0], [1, 2]] give 1. */
#define T_EVAL 0.5

typedef struct eval_out {
  double Q[NMAX], K[NMAX * NMAX], C[NMAX * NMAX];
} eval_out;

/* The evaluations' buffers (too large for the stack), allocated once. */
typedef struct work {
  eval_out base, plus, minus, other;
  double Kfd[NMAX * NMAX], Cfd[NMAX * NMAX];
} work;

static int eval_at(const ancf_force_element *fe, const double *x,
                   const double *v, int statics, eval_out *o) {
  int n = fe->ncoord;
  memset(o->Q, 0, sizeof o->Q);
  memset(o->K, 0, (size_t)n * (size_t)n * sizeof(double));
  memset(o->C, 0, (size_t)n * (size_t)n * sizeof(double));
  ancf_force_eval ev = {x, v, T_EVAL, statics, o->Q, o->K, o->C, NULL, 0};
  return fe->type->eval(fe, &ev);
}

static int report_at(const ancf_force_element *fe, const double *x,
                     const double *v, int statics, ancf_force_report *r) {
  double Q[NMAX];
  ancf_force_eval ev = {x, v, T_EVAL, statics, Q, NULL, NULL, NULL, 0};
  return fe->type->report(fe, &ev, r);
}

static double max_abs(const double *a, int n) {
  double m = 0.0;
  for (int i = 0; i < n; i++)
    m = fmax(m, fabs(a[i]));
  return m;
}

/* Turns the 3-blocks of one rigid node (r, a, b, c at x) by Rm
 * (row-major) about the point p and moves them by t (r only). */
static void move_node(double *x, const double *Rm, const double *p,
                      const double *t) {
  for (int b = 0; b < 4; b++) {
    double y[3], *xb = x + 3 * b;
    for (int i = 0; i < 3; i++)
      y[i] = b ? xb[i] : xb[i] - p[i];
    for (int i = 0; i < 3; i++) {
      xb[i] = Rm[3 * i] * y[0] + Rm[3 * i + 1] * y[1] + Rm[3 * i + 2] * y[2];
      if (!b)
        xb[i] += p[i] + t[i];
    }
  }
}

/* A random state of the element's nodes (all rigid: 12 coordinates). */
static void random_state(prng *g, const double *x0, int n, double *x,
                         double *v) {
  memcpy(x, x0, (size_t)n * sizeof *x);
  for (int node = 0; node < n / 12; node++) {
    double axis[3] = {prng_uniform(g), prng_uniform(g), prng_uniform(g)};
    double Rm[9], zero[3] = {0, 0, 0};
    double t[3] = {0.3 * prng_uniform(g), 0.3 * prng_uniform(g),
                   0.3 * prng_uniform(g)};
    rotation(axis, 2.5 * prng_uniform(g), Rm);
    move_node(x + 12 * node, Rm, zero, t);
    for (int i = 3; i < 12; i++)
      x[12 * node + i] += 0.02 * prng_uniform(g);
  }
  for (int i = 0; i < n; i++)
    v[i] = prng_uniform(g);
}

/* max |A - B| / max |A| over n entries (max |A| floored at 1e-300) */
static double rel_diff(const double *A, const double *B, int n) {
  double d = 0.0;
  for (int i = 0; i < n; i++)
    d = fmax(d, fabs(A[i] - B[i]));
  return d / fmax(max_abs(A, n), 1e-300);
}

/* K and C against central differences of Q at (x, v); returns the worse
 * relative error of the two into *ek, *ec. */
static int fd_check(work *W, const ancf_force_element *fe, double *x,
                    double *v, int statics, double *ek, double *ec) {
  eval_out *base = &W->base, *plus = &W->plus, *minus = &W->minus;
  double *Kfd = W->Kfd, *Cfd = W->Cfd;
  int n = fe->ncoord;
  const double h = 1e-6;
  if (eval_at(fe, x, v, statics, base) != 0)
    return -1;
  for (int j = 0; j < n; j++) {
    for (int pass = 0; pass < 2; pass++) {
      double *z = pass ? v : x, keep = z[j];
      z[j] = keep + h;
      int rc = eval_at(fe, x, v, statics, plus);
      z[j] = keep - h;
      rc |= eval_at(fe, x, v, statics, minus);
      z[j] = keep;
      if (rc)
        return -1;
      double *col = (pass ? Cfd : Kfd) + n * j;
      for (int i = 0; i < n; i++)
        col[i] = statics && pass ? 0.0 : (plus->Q[i] - minus->Q[i]) / (2 * h);
    }
  }
  *ek = rel_diff(base->K, Kfd, n * n);
  *ec = max_abs(base->C, n * n) == 0.0 && max_abs(Cfd, n * n) == 0.0
            ? 0.0
            : rel_diff(base->C, Cfd, n * n);
  if (statics) /* C must vanish in statics */
    *ec = max_abs(base->C, n * n);
  return 0;
}

/* The element's coordinates at the reference state. */
static void reference_x(const ancf_scene *s, const ancf_force_element *fe,
                        double *x) {
  int pos = 0;
  for (int k = 0; k < fe->nnodes; k++) {
    int nc = s->node_ncoord[fe->node[k]];
    memcpy(x + pos, s->q_ref + s->node_offset[fe->node[k]],
           (size_t)nc * sizeof *x);
    pos += nc;
  }
}

/* Checks 1 and 2 at a number of random states. */
static void check_derivatives(int *failures, work *W, const ancf_scene *s,
                              const ancf_force_element *fe, prng *g) {
  eval_out *o = &W->other;
  int n = fe->ncoord, states = 0, tries = 0;
  double x0[NMAX], x[NMAX], v[NMAX], worst[6] = {0, 0, 0, 0, 0, 0};
  reference_x(s, fe, x0);
  while (states < 20 && tries < 400) {
    tries++;
    random_state(g, x0, n, x, v);
    double ek, ec, eks, ecs;
    if (fd_check(W, fe, x, v, 0, &ek, &ec) != 0 ||
        fd_check(W, fe, x, v, 1, &eks, &ecs) != 0)
      continue; /* a spring beyond its range: another state */
    states++;
    worst[0] = fmax(worst[0], fmax(ek, eks));
    worst[1] = fmax(worst[1], fmax(ec, ecs));
    eval_at(fe, x, v, 0, o);
    double sym = 0.0;
    for (int i = 0; i < n; i++)
      for (int j = 0; j < n; j++)
        sym = fmax(sym, fabs(o->K[i + n * j] - o->K[j + n * i]));
    if (!fe->type->unsymmetric(fe))
      worst[2] = fmax(worst[2], sym / max_abs(o->K, n * n));
    if (!fe->type->velocity_dependent(fe))
      worst[3] = fmax(worst[3], max_abs(o->C, n * n));
    ancf_force_report r;
    report_at(fe, x, v, 0, &r);
    double qv = 0.0, scale = 1e-300; /* relative to the sum's terms */
    for (int i = 0; i < n; i++) {
      qv += o->Q[i] * v[i];
      scale += fabs(o->Q[i] * v[i]);
    }
    worst[4] = fmax(worst[4], fabs(r.power - qv) / scale);
    if (strncmp(fe->name, "cons_", 5) == 0) { /* Q = -dV/dx */
      double zero[NMAX] = {0}, dV[NMAX];
      eval_at(fe, x, zero, 1, o);
      for (int j = 0; j < n; j++) {
        ancf_force_report rp, rm;
        double keep = x[j];
        x[j] = keep + 1e-6;
        report_at(fe, x, zero, 1, &rp);
        x[j] = keep - 1e-6;
        report_at(fe, x, zero, 1, &rm);
        x[j] = keep;
        dV[j] = -(rp.energy - rm.energy) / 2e-6;
      }
      worst[5] = fmax(worst[5], rel_diff(o->Q, dV, n));
    }
  }
  char what[160];
  snprintf(what, sizeof what, "%s: %d random states (of %d tried)", fe->name,
           states, tries);
  check_true(failures, what, states == 20);
  const char *names[6] = {"K = dQ/dx vs central differences",
                          "C = dQ/dv vs central differences (0 in statics)",
                          "K symmetric if the kind says so",
                          "C = 0 if not velocity dependent",
                          "report power = Q . v",
                          "Q = -dV/dx (cons_ elements)"};
  const double tol[6] = {1e-6, 1e-6, 1e-9, 0.0, 1e-12, 1e-6};
  for (int k = 0; k < 6; k++) {
    snprintf(what, sizeof what, "%s: %s", fe->name, names[k]);
    check(failures, what, worst[k], tol[k]);
  }
}

/* Check 3: the whole state turned by Rm and moved by t. */
static void check_rigid_motion(int *failures, work *W, const ancf_scene *s,
                               const ancf_force_element *fe, prng *g) {
  eval_out *o1 = &W->base, *o2 = &W->other;
  int n = fe->ncoord;
  double x0[NMAX], x[NMAX], v[NMAX], y[NMAX], w[NMAX], e_energy = 0.0,
                                                        e_force = 0.0;
  reference_x(s, fe, x0);
  for (int trial = 0, done = 0; trial < 100 && done < 10; trial++) {
    random_state(g, x0, n, x, v);
    double axis[3] = {prng_uniform(g), prng_uniform(g), prng_uniform(g)};
    double Rm[9], zero[3] = {0, 0, 0}, t[3] = {1.0, -2.0, 0.5};
    rotation(axis, 3.0 * prng_uniform(g), Rm);
    memcpy(y, x, sizeof y);
    memcpy(w, v, sizeof w);
    for (int node = 0; node < n / 12; node++) {
      move_node(y + 12 * node, Rm, zero, t);
      move_node(w + 12 * node, Rm, zero, zero); /* velocities turn */
    }
    ancf_force_report r1, r2;
    if (eval_at(fe, x, v, 0, o1) || eval_at(fe, y, w, 0, o2) ||
        report_at(fe, x, v, 0, &r1) || report_at(fe, y, w, 0, &r2))
      continue;
    done++;
    e_energy = fmax(e_energy, fabs(r1.energy - r2.energy) /
                                  fmax(fabs(r1.energy), 1e-300));
    double turned[NMAX];
    for (int b = 0; b < n / 3; b++)
      for (int i = 0; i < 3; i++)
        turned[3 * b + i] = Rm[3 * i] * o1->Q[3 * b] +
                            Rm[3 * i + 1] * o1->Q[3 * b + 1] +
                            Rm[3 * i + 2] * o1->Q[3 * b + 2];
    e_force = fmax(e_force, rel_diff(turned, o2->Q, n));
  }
  char what[160];
  snprintf(what, sizeof what, "%s: rigid motion leaves the energy", fe->name);
  check(failures, what, e_energy, 1e-10);
  snprintf(what, sizeof what, "%s: rigid motion turns Q", fe->name);
  check(failures, what, e_force, 1e-10);
}

/* A's state turned about the ground revolute (point p, unit axis n) by
 * alpha, spinning at omega: x = A's 12 coordinates, v their rates. */
static void on_hinge(const double *x0, const double *p, const double *n,
                     double alpha, double omega, double *x, double *v) {
  double Rm[9], zero[3] = {0, 0, 0};
  memcpy(x, x0, 12 * sizeof *x);
  rotation(n, alpha, Rm);
  move_node(x, Rm, p, zero);
  for (int b = 0; b < 4; b++) { /* v = omega n x (r - p), omega n x a ... */
    double d[3];
    for (int i = 0; i < 3; i++)
      d[i] = x[3 * b + i] - (b ? 0.0 : p[i]);
    v[3 * b] = omega * (n[1] * d[2] - n[2] * d[1]);
    v[3 * b + 1] = omega * (n[2] * d[0] - n[0] * d[2]);
    v[3 * b + 2] = omega * (n[0] * d[1] - n[1] * d[0]);
  }
}

static const ancf_force_element *find(const ancf_scene *s, const char *name) {
  for (int f = 0; f < s->nforces; f++)
    if (strcmp(s->forces[f].name, name) == 0)
      return &s->forces[f];
  return NULL;
}

/* Check 4, with the numbers of scene_text: rsd_a (k 2, c 0.1, phi0 -4,
 * torque 0.7), motor_a (2.5 g(t), g(0.5) = 1), hinge_a at A's origin
 * about (0.3, -1, 0.5); dc_ab's line on hinge_ab (T_s 4, w_f 7). */
static void check_on_joint(int *failures, const ancf_scene *s) {
  const ancf_force_element *rsd = find(s, "rsd_a"), *mot = find(s, "motor_a");
  double x0[12], x[12], v[12], p[3] = {0.1, 0.2, 0.3}, n[3] = {0.3, -1, 0.5};
  double len = norm(n, 3), omega = 1.7;
  for (int k = 0; k < 3; k++)
    n[k] /= len;
  reference_x(s, rsd, x0);
  double e_spring = 0.0, e_motor = 0.0;
  int refused_ok = 1, motor_ok = 1;
  for (double alpha = -3 * M_PI; alpha <= 3 * M_PI; alpha += 0.05 * M_PI) {
    ancf_force_report r;
    on_hinge(x0, p, n, alpha, omega, x, v);
    int inside = fabs(alpha) < 0.9 * M_PI - 1e-9;
    int rc = report_at(rsd, x, v, 0, &r);
    if (inside && rc == 0) {
      double want = -2.0 * (alpha + 4.0) - 0.1 * omega + 0.7;
      e_spring = fmax(e_spring, fabs(r.force - want) / fabs(want));
      e_spring = fmax(e_spring, fabs(r.elongation - (alpha + 4.0)));
    } else if (inside || (fabs(alpha) > 0.9 * M_PI + 1e-9 && rc == 0 &&
                          fabs(alpha) < 1.1 * M_PI)) {
      refused_ok = 0;
    }
    if (report_at(mot, x, v, 0, &r) != 0) {
      motor_ok = 0;
      continue;
    }
    e_motor = fmax(e_motor, fabs(r.force - 2.5) / 2.5);
    e_motor = fmax(e_motor, fabs(r.power - 2.5 * omega) / (2.5 * omega));
  }
  check(failures, "rsd_a on its joint: torque -k (alpha - phi0) - c omega + "
                  "tau_a, twist", e_spring, 1e-12);
  check_true(failures, "rsd_a: evaluates for |alpha| < 0.9 pi, refuses "
                       "beyond (up to 1.1 pi)", refused_ok);
  check_true(failures, "motor_a: evaluates over three turns", motor_ok);
  check(failures, "motor_a: torque T g(t) and power T omega at any angle",
        e_motor, 1e-12);
  /* the DC line on hinge_ab: B spun about the joint relative to a resting
   * A; by the rigid-motion check the angle's rate is the relative one */
  const ancf_force_element *dc = find(s, "dc_ab");
  double xb[24], vb[24], pj[3] = {0.1, 0.2, 0.3}, nj[3] = {1, 2, 2};
  for (int k = 0; k < 3; k++)
    nj[k] /= 3.0;
  reference_x(s, dc, xb);
  memset(vb, 0, sizeof vb);
  double xB[12], vB[12];
  on_hinge(xb, pj, nj, 1.0, 3.0, xB, vB); /* the first node is B (at) */
  memcpy(xb, xB, sizeof xB);
  memcpy(vb, vB, sizeof vB);
  ancf_force_report r;
  int rc = report_at(dc, xb, vb, 0, &r);
  double want = 4.0 * (1.0 - 3.0 / 7.0);
  check(failures, "dc_ab: torque T_s (1 - omega / w_f)",
        rc ? INFINITY : fabs(r.force - want) / want, 1e-12);
  rc = report_at(dc, xb, vb, 1, &r);
  check(failures, "dc_ab: stall torque in statics",
        rc ? INFINITY : fabs(r.force - 4.0) / 4.0, 1e-12);
}

int main(void) {
  ancf_case *c;
  ancf_error err;
  int failures = 0;
  if (ancf_case_load_text("force_elements_unit.yaml", scene_text,
                          strlen(scene_text), &c, &err) != ANCF_OK) {
    printf("case: %s\n", err.message);
    return 1;
  }
  const ancf_scene *s = c->scene;
  work *W = malloc(sizeof *W);
  if (!W) {
    ancf_case_free(c);
    return 1;
  }
  prng g = {20261221u};
  printf("test_force_elements: %d force elements\n", s->nforces);
  for (int f = 0; f < s->nforces; f++) {
    const ancf_force_element *fe = &s->forces[f];
    printf("%s (%s), %d coordinates\n", fe->name, fe->type->name,
           fe->ncoord);
    check_derivatives(&failures, W, s, fe, &g);
    if (fe->nnodes == 2)
      check_rigid_motion(&failures, W, s, fe, &g);
  }
  printf("on the joints\n");
  check_on_joint(&failures, s);
  free(W);
  ancf_case_free(c);
  printf("%s (%d failed)\n", failures ? "FAIL" : "PASS", failures);
  return failures ? 1 : 0;
}
