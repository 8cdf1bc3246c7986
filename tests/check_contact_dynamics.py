#!/usr/bin/env python3
"""check_contact_dynamics.py ANCF SRC OUT [--slow] - impacts and indentation
with the penalty contact of engine/core/contact against closed forms:

drop and bounce (cases/contact/drop_beam.yaml: a steel rod, L = 1 m,
d = 10 mm, m' = rho A = 0.6165 kg/m, contact radius R = 5 mm; and
cases/contact/drop_ring.yaml: a closed ring of radius 0.2 m of the same
rod), dropped from a 5 mm gap onto the ground plane, frictionless:
  1. no contact damping, generalized-alpha with rho_inf = 1: the total
     energy (kinetic + strain, which includes the penalty energy, +
     gravity) over 4 to 5 bounces. The method is of order 2, so the energy
     error is C h^2: the runs at h and h/2 estimate the h/2 run's error by
     Richardson, |d(h) - d(h/2)| / 3, and its drift must be within twice
     that (the bound of tests/checklib.py `agreement`), i.e. the drift must
     shrink at least 2.5 times per halving (order > 1.3; a first-order
     error would shrink 2 times). Cases: the rod falling flat, the rod
     tilted 0.5 deg (one end first: rocking and bending), the ring.
  2. contact time: a rod falling flat stays rigid (the contact and the
     weight are the same uniform line load), so it is a mass m' on the
     penalty spring k per length: in the linear range beyond the onset it
     oscillates with omega = sqrt(k / m') about its rest depth, and a
     contact lasts about half a period, t_c = pi sqrt(m' / k) = 0.785 ms
     (k = 1e7 N/m^2; with the onset 5e-5 m crossed at 0.31 m/s, 0.943 ms;
     e.g. Johnson, Contact Mechanics, CUP 1985, sec. 11.4:
     a linear contact spring's impact is half a period). The exact
     duration of this one-degree-of-freedom motion (the onset and gravity
     included) is the energy integral t = 2 Int dp / v(p) (below, with the
     linear part in closed form). Measured from the rod's depth R - z
     (crossings interpolated between rows 1e-4 s apart) within 0.5 %: the
     trapezoidal rule's period error (omega h)^2 / 12 = 5.4e-4 at h = 2e-5,
     and the crossings' interpolation error below 1e-6 of t_c. The step
     must resolve the contact: at least 20 steps per contact, checked for
     the rod and the ring (the ring's contact is set by its flexibility,
     not by the penalty alone; measured, not predicted). The largest
     penetration from the same energy integral, within 0.5 % (the
     amplitude of the trapezoidal rule is exact for the linear part).
  3. with contact damping (critical for the mass on the spring, c =
     2 sqrt(k m')) the body comes to rest at the deflection of a static
     run of the same case (solver.type=static by --set; the gravity ramped
     in the load factor, and the body placed so that a contact point is
     inside the onset: otherwise the static tangent is singular in the
     vertical translation). For the rod the closed form: the line load
     w = m' g sinks it to p = w / k + onset / 2 (f = k (p - onset/2) in the
     linear range, p >= onset; k = 1e5 gives p = 8.55e-5 m against the
     onset 5e-5). Bounds: the static solve's residual 1e-10 of the load
     scale leaves a relative error of that order, so static vs closed form
     within 1e-9 of p; dynamic vs static within the generalized-alpha
     Newton tolerance (1e-9 of the element size, 0.125 m: 1.25e-10 m)
     plus what is left of the transient at t_end, estimated from the
     last output window's motion (a decaying transient moves less in
     the rest of the run than in the window before when it decays by
     more than half per window; checked).
  4. generalized-alpha against IDA on the rod's bounces (falling flat),
     positions at every 1e-3 s, within the bound of
     tests/checklib.py `agreement` (GA h vs h/2, IDA rtol 1e-8 vs 1e-10).
shell against a sphere (cases/contact/plate_sphere.yaml, static): a rigid
sphere (radius 0.1 m, on a rigid body whose z is prescribed) pressed into
a clamped square plate (a = 1 m, t = 10 mm, 24 x 24 elements):
  5. the centre deflection against the clamped-plate point-load closed
     form w = 0.00560 P a^2 / D (Timoshenko & Woinowsky-Krieger, Theory of
     Plates and Shells, 1959, table 58) within 2 % at every load step (the
     contact patch's radius c, 15 mm, changes it by (c/a)^2 (3/4 +
     ln(a/c)) = 1e-3; w/t < 0.01, so membrane stiffening is ~1e-4; the
     rest is the mesh: 0.5 % at 24 x 24, --slow runs 16, 24 and 32 and
     checks that the error falls with the mesh);
  6. the contact's total force on the plate equals the load the joint
     applies to the sphere's body (its equilibrium) within 1e-8 of P (the
     static residual tolerance 1e-10 of the load scale, with margin), and
     has no in-plane part beyond 1e-8 of P (symmetry).
"""
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from checklib import agreement, finish, run_case  # noqa: E402

ancf, src, out = sys.argv[1:4]
slow = "--slow" in sys.argv[4:]
cases = os.path.join(src, "cases", "contact")
fail = []
g = 9.81
rho, d = 7850.0, 0.01
mp = rho * math.pi * d * d / 4          # m' (kg/m)
R = d / 2                               # contact radius
GAP = 0.005


def col(rows, key):
    return [float(r[key]) for r in rows]


def run(case, name, sets):
    return run_case(ancf, os.path.join(cases, case), out, name, sets, fail)


def drift(rows):
    E = col(rows, "energy.total")
    return max(abs(e - E[0]) for e in E)


def contacts(t, depth):
    """Intervals where depth > 0, ends interpolated linearly."""
    out_, start = [], None
    for i in range(1, len(t)):
        a, b = depth[i - 1], depth[i]
        if a <= 0 < b:
            start = t[i - 1] + (t[i] - t[i - 1]) * (-a) / (b - a)
        elif a > 0 >= b and start is not None:
            out_.append((start, t[i - 1] + (t[i] - t[i - 1]) * a / (a - b)))
            start = None
    return out_


def contact_time(k, onset, v0):
    """Exact contact duration of a mass m' per length on the law
    f = k p^2/(2 onset) (p < onset), k (p - onset/2) (p >= onset), with
    gravity, entering at v0: 2 Int_0^onset dp / v(p) (Simpson) plus the
    harmonic arc in the linear range, 2 theta1 / omega."""
    def v(p):
        return math.sqrt(v0 * v0 + 2 * g * p - k * p ** 3 / (3 * onset * mp))
    n = 2000
    s = v(0) ** -1 + v(onset) ** -1
    for i in range(1, n):
        s += (4 if i % 2 else 2) / v(onset * i / n)
    t_onset = 2 * s * onset / (3 * n)
    w = math.sqrt(k / mp)
    pe = mp * g / k + onset / 2              # rest depth of the linear part
    v1 = v(onset)
    A = math.sqrt((onset - pe) ** 2 + (v1 / w) ** 2)
    theta1 = math.acos((onset - pe) / A)
    return t_onset + 2 * theta1 / w, pe + A


# ---- 1, 2: bounces without damping ---------------------------------------------
H = 2e-5
fine = ["solver.output_interval=1e-4"]
bounce = [("rod_flat", "drop_beam.yaml", ["parameters.tilt_deg=0"] + fine),
          ("rod_tilted", "drop_beam.yaml", ["parameters.tilt_deg=0.5"]),
          ("ring", "drop_ring.yaml", [])]
flat_runs = {}
for name, case, sets in bounce:
    hs = [H, H / 2] + ([H / 4] if slow else [])
    runs, sums = [], []
    for h in hs:
        rows, summ = run(case, f"bounce_{name}_h{h:g}",
                         sets + [f"solver.generalized_alpha.h={h}"])
        runs.append(rows)
        sums.append(summ)
    if any(r is None for r in runs):
        continue
    if name == "rod_flat":
        flat_runs = {"h": runs[0], "h2": runs[1]}
    mass = mp * (1.0 if name.startswith("rod") else 2 * math.pi * 0.2)
    scale = mass * g * GAP                   # kinetic energy at impact
    ds = [drift(r) for r in runs]
    for i in range(len(ds) - 1):
        est = abs(ds[i] - ds[i + 1]) / 3     # Richardson: error of h/2^(i+1)
        print(f"bounce {name}: energy drift {ds[i]:.3e} J at h = "
              f"{hs[i]:g}, {ds[i + 1]:.3e} J at h/2 (ratio "
              f"{ds[i] / ds[i + 1]:.2f}; impact energy {scale:.3e} J, "
              f"{ds[i + 1] / scale:.1e} of it); bound 2 x {est:.3e}")
        if not ds[i + 1] <= 2 * est:
            fail.append(f"bounce {name}: energy drift {ds[i + 1]:.3e} J at "
                        f"h = {hs[i + 1]:g} beyond twice its Richardson "
                        f"estimate {est:.3e} (ratio {ds[i] / ds[i + 1]:.2f})")
    rows = runs[0]
    t = col(rows, "t")
    if name == "ring":
        depth = [R - z for z in col(rows, "bottom.z")]
    else:
        depth = [R - min(float(r["left.z"]), float(r["mid.z"]),
                         float(r["right.z"])) for r in rows]
    iv = contacts(t, depth)
    if name == "rod_tilted":
        continue                             # rocking: many short contacts
    if len(iv) < 4:
        fail.append(f"bounce {name}: {len(iv)} contacts, expected >= 4")
        continue
    durs = [b - a for a, b in iv]
    steps = min(durs) / H
    print(f"bounce {name}: {len(iv)} contacts, durations "
          f"{min(durs) * 1e3:.4f} .. {max(durs) * 1e3:.4f} ms "
          f"({steps:.0f} steps of h = {H:g})")
    if steps < 20:
        fail.append(f"bounce {name}: a contact lasts only {steps:.1f} steps")
    if name == "rod_flat":
        tc, pmax = contact_time(1e7, 5e-5, math.sqrt(2 * g * GAP))
        # the largest over the accepted steps (summary.json): sampled every
        # h, so short of the peak by at most (omega h / 2)^2 / 2 = 8e-4
        got = sums[0]["contacts"]["ground"]["largest_penetration"]
        ep = abs(got / pmax - 1)
        print(f"bounce {name}: largest penetration {got:.6e} m, closed "
              f"form (the same energy integral) {pmax:.6e}, rel {ep:.1e}")
        if ep > 5e-3:
            fail.append(f"bounce {name}: largest penetration off by {ep:.2e}")
        tc0 = math.pi * math.sqrt(mp / 1e7)
        e = max(abs(x / tc - 1) for x in durs)
        print(f"bounce {name}: contact time closed form {tc * 1e3:.4f} ms "
              f"(pi sqrt(m'/k) = {tc0 * 1e3:.4f} ms without onset and "
              f"gravity); worst rel {e:.2e}")
        if e > 5e-3:
            fail.append(f"bounce {name}: contact time off by {e:.2e}")

# ---- 3: damped rest against statics ------------------------------------------
def rest(name, case, sets, probes, static_gap, tail_window):
    dyn, _ = run(case, f"rest_{name}_dynamic", sets + [
        "parameters.gap=1e-3"])
    sta, _ = run(case, f"rest_{name}_static", sets + [
        f"parameters.gap={static_gap}", "solver.type=static",
        "loads.0.ramp=linear"])
    if dyn is None or sta is None:
        return None
    n = len(dyn) - 1
    i1, i2 = n - tail_window, n - 2 * tail_window
    last = max(abs(float(dyn[n][p]) - float(dyn[i1][p])) for p in probes)
    before = max(abs(float(dyn[i1][p]) - float(dyn[i2][p])) for p in probes)
    diff = max(abs(float(dyn[n][p]) - float(sta[-1][p])) for p in probes)
    bound = 2 * 1.25e-10 + last
    print(f"rest {name}: dynamic vs static {diff:.3e} m (bound {bound:.3e}: "
          f"Newton 2.5e-10 + the last window's motion {last:.3e}, the one "
          f"before {before:.3e})")
    if not last <= 0.5 * before + 1e-12:
        fail.append(f"rest {name}: the transient does not decay by half a "
                    f"window ({before:.3e} then {last:.3e}): run longer")
    if diff > bound:
        fail.append(f"rest {name}: dynamic rest {diff:.3e} m from statics")
    return sta


k_rest, onset = 1e5, 5e-5
sets = ["parameters.tilt_deg=0", f"parameters.k={k_rest}",
        f"parameters.c={2 * math.sqrt(k_rest * mp)}",
        "solver.generalized_alpha.rho_inf=0.9"]
sta = rest("rod", "drop_beam.yaml", sets, ["left.z", "mid.z", "right.z"],
           -onset / 2, 50)
if sta is not None:
    w = mp * g
    p = w / k_rest + onset / 2
    got = R - float(sta[-1]["mid.z"])
    e = abs(got / p - 1)
    F = float(sta[-1]["ground.fz"])
    print(f"rest rod: static penetration {got:.10e} m, closed form w/k + "
          f"onset/2 = {p:.10e} (rel {e:.1e}); contact force {F:.8f} N, "
          f"weight {w * 1.0:.8f} N")
    if e > 1e-9 or abs(F / w - 1) > 1e-9:
        fail.append(f"rest rod: penetration off by {e:.2e} or the contact "
                    f"force {F} is not the weight {w}")
k_ring = 1e7
rest("ring", "drop_ring.yaml",
     [f"parameters.c={2 * math.sqrt(k_ring * mp)}", "solver.t_end=0.5",
      "solver.output_interval=1e-3", "solver.generalized_alpha.rho_inf=0.9"],
     ["top.z", "bottom.z"], -1e-4, 50)

# ---- 4: generalized-alpha against IDA ----------------------------------------
ida = []
# at the case's output interval, 1e-3 s (IDA's default velocity tolerance
# is atol_position / output_interval: the finer rows of the GA runs would
# loosen it); the GA rows are taken at the same times
for rtol in (1e-8, 1e-10):
    rows, _ = run("drop_beam.yaml", f"bounce_rod_flat_ida{rtol:g}",
                  ["parameters.tilt_deg=0", "solver.type=ida",
                   f"solver.ida.rtol={rtol}"])
    ida.append(rows)
if flat_runs and None not in ida:
    def dist(a, b):
        tb = {round(float(y["t"]), 9): y for y in b}
        pairs = [(x, tb[round(float(x["t"]), 9)]) for x in a
                 if round(float(x["t"]), 9) in tb]
        if len(pairs) < 300:
            fail.append(f"GA vs IDA: only {len(pairs)} common rows")
        return max(abs(float(x[k]) - float(y[k])) for x, y in pairs
                   for k in ("left.z", "mid.z", "right.z"))
    diff, e_ga, e_ida, bound = agreement(flat_runs["h"], flat_runs["h2"],
                                         ida[0], ida[1], dist)
    print(f"GA vs IDA (rod bounces): {diff:.3e} m, GA estimate {e_ga:.3e}, "
          f"IDA estimate {e_ida:.3e}, bound {bound:.3e}")
    if diff > bound:
        fail.append(f"GA vs IDA: {diff:.3e} m beyond {bound:.3e}")

# ---- 5, 6: a sphere pressed into a clamped plate -----------------------------
E, nu, t, a = 2.1e11, 0.3, 0.01, 1.0
D = E * t ** 3 / (12 * (1 - nu * nu))
errs = []
for n in ((16, 24, 32) if slow else (24,)):
    rows, _ = run("plate_sphere.yaml", f"plate_sphere_n{n}",
                  [f"parameters.n={n}"])
    if rows is None:
        continue
    worst = 0.0
    for r in rows[1:]:
        P = -float(r["indent.fz"])
        load = -float(r["load.fz"])
        w = -float(r["centre.uz"])
        exact = 0.00560 * P * a * a / D
        worst = max(worst, abs(w / exact - 1))
        side = math.hypot(float(r["indent.fx"]), float(r["indent.fy"]))
        if abs(P - load) > 1e-8 * P or side > 1e-8 * P:
            fail.append(f"plate n={n} t={r['t']}: contact force {P} N, "
                        f"applied {load} N, in-plane {side:.2e} N")
    r = rows[-1]
    P, w = -float(r["indent.fz"]), -float(r["centre.uz"])
    c = math.sqrt(2 * 0.1 * float(r["indent.penetration"]))
    print(f"plate n={n}: P = {P:.4f} N (applied {-float(r['load.fz']):.4f}),"
          f" w = {w:.6e} m, 0.00560 P a^2/D = "
          f"{0.00560 * P * a * a / D:.6e}; worst rel over the steps "
          f"{worst:.2e}; w/t = {w / t:.4f}, patch radius ~{c * 1e3:.1f} mm "
          f"(its effect {(c / a) ** 2 * (0.75 + math.log(a / c)):.1e})")
    errs.append(worst)
    if worst > 2e-2:
        fail.append(f"plate n={n}: deflection off by {worst:.2e}")
if slow and len(errs) == 3 and not errs[0] > errs[1] > errs[2]:
    fail.append(f"plate: the error does not fall with the mesh: {errs}")

finish(fail)
