#!/usr/bin/env python3
"""check_spin_up_beam.py ANCF SRC OUT [--table] - the spin-up beam of Simo &
Vu-Quoc (1986) on a motor-driven hub (cases/benchmarks/spin_up_beam.yaml),
run to t = 30 s:

  1. mesh (4, 8, 16 elements) and step (h, h/2) convergence of the tip's
     peak deflection in the rotating frame, v = -sin(theta) x + cos(theta)
     y (theta from the hub's probe): successive mesh differences shrink,
     and the step difference is below the finest mesh difference;
  2. bounded after the spin-up (t >= 16 s): |v| <= 5 % of the peak; a
     geometrically linear beam, whose bending frequency 3.8 rad/s is below
     omega_s = 6 rad/s, diverges instead (Kane, Ryan & Banerjee 1987);
  3. the centrifugal stretch at the final constant speed against the
     closed form of a rotating bar, u(L) = rho omega^2 L^3 / (3 E) (from
     E u'' = -rho omega^2 x with u(0) = 0, u'(L) = 0; the cubic ANCF
     element holds this cubic field exactly), within the shortening of
     the residual bending vibration, 2 v_max^2 / L (a cantilever's first
     mode shortens its chord by 0.69 v_tip^2 / L);
  4. the tip's history v(t), 0..30 s every 0.05 s, against
     tests/reference/spinup_beam_ws6.csv: a geometrically exact planar
     Euler-Bernoulli rod with the data of Simo & Vu-Quoc (1986) / Kane,
     Ryan & Banerjee (1987), computed by the project's maintainers with an
     independent code (not this engine, unpublished), whose stated error
     of v_tip is E_REF = 2.6e-5 m. Its set-up is the case's: root on the
     axis (zero hub radius), the root tangent's direction held by the hub
     and its stretch free (the weld of a beam node), no shear, no rotary
     inertia (the gradient-deficient beam has none), no gravity; the hub
     angle is the same closed form (checked: max |theta - theta_ref|,
     times L, below 1 % of E_REF). The run compared is `bending: exact`
     (Reissner's rod, the reference's model) with 16 elements and
     h = 5e-4 s. Bound: |v - v_ref| <= E_REF + e_mesh + e_step, with our
     error estimated from our own refinement (max over t of each
     difference):
       e_mesh = |v_16 - v_32| 2^p / (2^p - 1), p = 3.5 (16 vs 32 elements
         at h = 5e-4: Richardson for the 16-element run, at the lowest
         mesh order accepted; the observed order from 8/16/32 elements must
         be >= 3.5: cubic Hermite, 4 expected);
       e_step = |v_h - v_h/2| / (2^p - 1), p = 1.5 (h = 1e-3 vs 5e-4 at 16
         elements: Richardson for the h/2 run at the lowest step order
         accepted; the observed order from h = 2e-3/1e-3/5e-4 must lie in
         1.5..2.5: generalized-alpha is second order, Chung & Hulbert
         1993).
     The default `bending: paper` (Eq. (19) of the seed paper, whose
     curvature is the exact one times the stretch) is printed beside it
     with the same estimate and not asserted: its difference to the
     reference (2.7e-5 m) is about five times its discretisation estimate;
     it is the measure's own difference (paper - exact = 2.9e-5 m at 16
     and at 32 elements), within E_REF only because the reference's
     stated error is wide (docs/mechanisms.md, "Spin-up beam"). u(t) is
     printed too, not asserted: the reference states no error for it.
     The reference also uses 16 cubic Hermite elements (the planar
     interpolation of this beam element), so at 16 elements part of the
     mesh error is common to both; the bound does not rely on that (it
     adds both codes' errors against the continuum rod).
The published curve (Simo & Vu-Quoc 1986, Fig. 12) is not in numbers.
"""
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from checklib import finish, run_case  # noqa: E402

ancf, src, out = sys.argv[1:4]
table = "--table" in sys.argv
case = os.path.join(src, "cases", "benchmarks", "spin_up_beam.yaml")
reference = os.path.join(src, "tests", "reference", "spinup_beam_ws6.csv")
fail = []
L, E, RHO, OMEGA = 10.0, 7e10, 3000.0, 6.0
T_END = "30"        # the reference's span (the case stops at 20 s)
E_REF = 2.6e-5      # the reference's stated error of v_tip (its header)
P_MESH, P_STEP = 3.5, 1.5   # lowest orders accepted (Richardson factors)


def frame(r):
    return float(r["hub_x.x"]), float(r["hub_x.y"])


def deflection(r):
    c, s = frame(r)
    return -s * float(r["tip.x"]) + c * float(r["tip.y"])


def stretch(r):
    c, s = frame(r)
    return c * float(r["tip.x"]) + s * float(r["tip.y"]) - L


def peak(rows):
    return min(((float(r["t"]), deflection(r)) for r in rows),
               key=lambda x: x[1])


def key(t):
    return round(float(t), 6)


def history(rows):
    """{t: (theta, u, v)} of a run."""
    h = {}
    for r in rows:
        c, s = frame(r)
        h[key(r["t"])] = (math.atan2(s, c), stretch(r), deflection(r))
    return h


def dist(a, b, k):
    """max over the common output times of |a - b| in component k."""
    return max(abs(a[t][k] - b[t][k]) for t in a if t in b)


ref = {}
with open(reference) as f:
    lines = [ln for ln in f if not ln.startswith("#")]
cols = lines[0].strip().split(",")
for ln in lines[1:]:
    r = dict(zip(cols, ln.strip().split(",")))
    ref[key(r["t"])] = (float(r["theta"]), float(r["u_tip"]),
                        float(r["v_tip"]))


def run(name, n, h, bending=None):
    sets = [f"parameters.n={n}", f"solver.generalized_alpha.h={h}",
            f"solver.t_end={T_END}"]
    if bending:
        sets.append(f"bodies.1.bending={bending}")
    return run_case(ancf, case, out, name, sets, fail)


# 1.-3. on the case as it is (bending: paper)
results = []
for n, h in ((4, "1e-3"), (8, "1e-3"), (16, "1e-3"), (8, "5e-4")):
    rows, s = run(f"n{n}_h{h}", n, h)
    if rows:
        results.append((n, h, rows, s))
if len(results) == 4:
    pk = [peak(r[2]) for r in results]
    for (n, h, _, _), (t, v) in zip(results, pk):
        print(f"n = {n:2d}, h = {h}: peak tip deflection {v:.6f} m at "
              f"t = {t:.2f} s")
    d_mesh = [abs(pk[1][1] - pk[0][1]), abs(pk[2][1] - pk[1][1])]
    d_step = abs(pk[3][1] - pk[1][1])
    print(f"mesh differences {d_mesh[0]:.2e}, {d_mesh[1]:.2e}; step "
          f"difference {d_step:.2e}")
    if not d_mesh[1] < d_mesh[0]:
        fail.append(f"the peak deflection does not converge with the mesh "
                    f"({d_mesh[0]:.2e}, {d_mesh[1]:.2e})")
    if not d_step < d_mesh[0]:
        fail.append(f"the step changes the peak by {d_step:.2e} m, more than "
                    f"the mesh does ({d_mesh[0]:.2e})")
    rows = results[1][2]
    late = [r for r in rows if float(r["t"]) >= 16.0]
    v_late = max(abs(deflection(r)) for r in late)
    print(f"after the spin-up: |v| <= {v_late:.2e} m = "
          f"{v_late / abs(pk[1][1]):.2%} of the peak (limit 5 %)")
    if not v_late <= 0.05 * abs(pk[1][1]):
        fail.append(f"the tip deflection after the spin-up reaches "
                    f"{v_late:.3e} m, more than 5 % of the peak")
    u_exact = RHO * OMEGA ** 2 * L ** 3 / (3.0 * E)
    bound = 2.0 * v_late ** 2 / L
    du = max(abs(stretch(r) - u_exact) for r in late)
    print(f"centrifugal stretch: closed form {u_exact:.6e} m, ours within "
          f"{du:.2e} <= {bound:.2e}")
    if not du <= bound:
        fail.append(f"the centrifugal stretch is {du:.2e} m off the closed "
                    f"form (> {bound:.2e})")
    if table:
        print("| beam elements | h (s) | peak tip deflection (m) | at t (s) | tip deflection at 15 s (m) | run time (s) |")
        print("| --- | --- | --- | --- | --- | --- |")
        for (n, h, rows, s), (t, v) in zip(results, pk):
            v15 = [deflection(r) for r in rows if abs(float(r["t"]) - 15) < 1e-9]
            print(f"| {n} | {h} | {v:.6f} | {t:.2f} | {v15[0]:.6f} | "
                  f"{s['wall_seconds']:.3g} |")

# 4. the history against the independent reference
hist = {("paper", n, h): history(rows) for n, h, rows, _ in results}
for bending, n, h in (("exact", 8, "5e-4"), ("exact", 16, "2e-3"),
                      ("exact", 16, "1e-3"), ("exact", 16, "5e-4"),
                      ("exact", 32, "5e-4"), ("paper", 16, "5e-4"),
                      ("paper", 32, "5e-4")):
    rows, _ = run(f"{bending}_n{n}_h{h}", n, h, bending)
    if rows:
        hist[(bending, n, h)] = history(rows)
if len(hist) == 11:
    for k, h in hist.items():
        if not all(t in h for t in ref):
            fail.append(f"{k}: the run does not give every reference time")
    if fail:
        finish(fail)
    best = hist[("exact", 16, "5e-4")]
    dth = max(abs(math.remainder(best[t][0] - ref[t][0], 2 * math.pi))
              for t in ref)
    print(f"hub angle: max |theta - theta_ref| = {dth:.1e} rad "
          f"(x L = {dth * L:.1e} m, limit {0.01 * E_REF:.1e})")
    if not dth * L <= 0.01 * E_REF:
        fail.append(f"the hub angle differs from the reference's by "
                    f"{dth:.2e} rad: not the same drive")
    print("| bending | elements | h (s) | max abs(v - v_ref) (m) | "
          "max abs(u - u_ref) (m) |")
    print("| --- | --- | --- | --- | --- |")
    for (b, n, h), hh in sorted(hist.items()):
        print(f"| {b} | {n} | {h} | {dist(hh, ref, 2):.2e} | "
              f"{dist(hh, ref, 1):.2e} |")

    def estimate(bending):
        H = lambda n, h: hist[(bending, n, h)]  # noqa: E731
        d_mesh = dist(H(16, "5e-4"), H(32, "5e-4"), 2)
        d_step = dist(H(16, "1e-3"), H(16, "5e-4"), 2)
        e_mesh = d_mesh * 2 ** P_MESH / (2 ** P_MESH - 1)
        e_step = d_step / (2 ** P_STEP - 1)
        return e_mesh, e_step

    H = lambda n, h: hist[("exact", n, h)]  # noqa: E731
    p_mesh = math.log2(dist(H(8, "5e-4"), H(16, "5e-4"), 2)
                       / dist(H(16, "5e-4"), H(32, "5e-4"), 2))
    p_step = math.log2(dist(H(16, "2e-3"), H(16, "1e-3"), 2)
                       / dist(H(16, "1e-3"), H(16, "5e-4"), 2))
    print(f"exact: observed orders, mesh {p_mesh:.2f} (>= {P_MESH}), "
          f"step {p_step:.2f} ({P_STEP}..2.5)")
    if not p_mesh >= P_MESH:
        fail.append(f"mesh order {p_mesh:.2f} < {P_MESH}: the Richardson "
                    f"factor of the bound does not hold")
    if not P_STEP <= p_step <= 2.5:
        fail.append(f"step order {p_step:.2f} outside {P_STEP}..2.5: the "
                    f"Richardson factor of the bound does not hold")
    for bending in ("exact", "paper"):
        e_mesh, e_step = estimate(bending)
        bound = E_REF + e_mesh + e_step
        dv = dist(hist[(bending, 16, "5e-4")], ref, 2)
        print(f"{bending}, 16 elements, h = 5e-4: max |v - v_ref| = "
              f"{dv:.2e} m; bound {bound:.2e} = reference {E_REF:.1e} + "
              f"mesh {e_mesh:.1e} + step {e_step:.1e}"
              + ("" if bending == "exact" else " (printed, not asserted)"))
        if bending == "exact" and not dv <= bound:
            fail.append(f"bending: exact: the tip's v(t) is {dv:.2e} m off "
                        f"the reference (bound {bound:.2e})")
    for n in (16, 32):
        d = dist(hist[("paper", n, "5e-4")], hist[("exact", n, "5e-4")], 2)
        print(f"paper - exact, {n} elements, h = 5e-4: max |dv| = {d:.2e} m")
else:
    fail.append("not every run of the reference comparison finished")
finish(fail)
