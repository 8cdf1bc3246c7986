#!/usr/bin/env python3
"""check_belt_drive.py ANCF SRC OUT - a flat-belt drive
(cases/contact/belt_drive.yaml: two pulleys, a closed ANCF belt of 46
elements with bristle friction mu = 0.3, a dead-weight tensioner F, the
driver turned by a motor joint, the driven pulley braked by a viscous
torque) against the closed forms of belt-drive theory:

  Euler-Eytelwein and the creep theory of Reynolds and Grashof (e.g.
  Johnson, Contact Mechanics, CUP 1985, sec. 10.3; Shigley's Mechanical
  Engineering Design, 9th ed., sec. 17-2): in steady running each wrap has
  an arc of adhesion where the belt enters (no slip, the tension stays at
  its entry value) and a slip arc before the exit, where the tension
  follows dT/dphi = mu (T - m' v^2) (m' v^2 the centrifugal tension of the
  belt of mass m' per length at speed v). On the driven pulley the belt
  enters from the slack span and leaves into the tight one:
      T(phi) - m'v^2 = max(T_s - m'v^2, (T_t - m'v^2) exp(-mu psi)),
  psi the angle back from the exit, and the slip arc is
  ln((T_t - m'v^2) / (T_s - m'v^2)) / mu (< the wrap pi: no gross slip).
  (Driver P1 winds in the top span, so the top is tight; the driven P2
  takes the belt from the bottom, slack, span at -90 deg and pays it out
  into the tight one at +90 deg: the slip arc ends at +90 deg.)
  This is rigid-tangent creep (the belt sticks rigidly to the pulley in
  the adhesion arc). The bristle law adds an elastic shear layer: in the
  adhesion arc T'' = (k_t / EA)(T - T_s), so the slip arc is preceded by a
  rise of length l = sqrt(EA / k_t) and starts at T_s / (1 - mu l / rho),
  not T_s; the closed form holds to mu l / rho, which the case keeps at
  2 % (k_t = 1e9) and this checker requires below the 3 % bound.

Measured on the final state (t = 0.6 s; driver at constant speed since
0.15 s), averaged over the VTU snapshots of the last 0.1 s (11 states 0.01 s
apart: the belt's elements pass the tangent points every 0.026 s, and each
passage shakes the tensions by a few N; the average is over the same
spatial positions, the steady state being steady in the frame of the
pulleys, not of the belt's material):
  1. T_t and T_s: the tensions EA eps (bending: exact, so axial_strain is
     eps = |r'| - 1 and N = EA eps) at the middle fifth of the tight (top)
     and slack (bottom) spans;
  2. transmitted torque: the brake's torque (its probe) = (T_t - T_s) rho
     within 2 % (moment balance of the driven pulley and the belt on it;
     rho the radius of the belt's axis);
  3. Euler-Eytelwein: the tension along the driven wrap against the
     profile above within 3 % at every VTU sample farther than 25 deg
     (1.5 elements) from the tangent points (there a partly wrapped
     element's cubic cannot follow the jump of curvature and its strain
     oscillates);
  4. the belt stays on: the largest penetration of both pairs (summary:
     over every accepted state) below 5 % of the contact radius; the wrap
     is in contact at every sample inside it (pressure > 0); the total
     contact force on the belt from each pulley equals the pull of its two
     spans, (T_t + T_s - 2 m' v^2) along x (the spans are parallel:
     2 T sin(wrap / 2) with wrap = pi for each), within 2 %, and the
     tensioner balance T_t + T_s - 2 m'v^2 = F within 2 %;
  5. generalized-alpha (h, h/2) and IDA (rtol, rtol/100) agree on the
     driven pulley's speed and on the force of the driven wrap at t = 0.1 s
     (tests/checklib.py `agreement`: within twice the larger of their own
     error estimates).
"""
import glob
import math
import os
import re
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from checklib import agreement, finish, run_case  # noqa: E402
from vtu_read import read_vtu  # noqa: E402

ancf, src, out = sys.argv[1:4]
case = os.path.join(src, "cases", "contact", "belt_drive.yaml")
fail = []

# the case's parameters (read from the file, not from the engine)
R, rc, D, mu, F = 0.1, 0.005, 0.3, 0.3, 400.0
rho = R + rc
EA, m1 = 5e8 * 1e-4, 1200 * 1e-4      # E A, rho A
omega = 10.0
text = open(case).read()
for name, val in (("R", R), ("rc", rc), ("D", D), ("mu", mu), ("F", F),
                  ("omega", omega)):
    m = re.search(r"^  %s: ([0-9.e+-]+)" % name, text, re.M)
    if not m or float(m.group(1)) != val:
        fail.append(f"the case's parameter {name} is not {val}: update this "
                    "checker")
# the bristles' shear layer against the rigid-tangent closed form (above)
m = re.search(r"^  kt: ([0-9.e+-]+)", text, re.M)
shear = mu * math.sqrt(EA / float(m.group(1))) / rho if m else 1.0
print(f"bristle shear layer: mu sqrt(EA / k_t) / rho = {shear:.2e}")
if not shear < 0.03:
    fail.append(f"the bristles' shear layer mu sqrt(EA / k_t) / rho = "
                f"{shear:.2e} is not below the 3 % bound of the profile: the "
                "rigid-tangent creep profile does not apply; stiffen k_t")


def row_at(rows, t):
    return min(rows, key=lambda r: abs(float(r["t"]) - t))


def snapshot(path):
    """Beam sample points of a VTU: [(x, y, tension, pressure)], and t."""
    d = read_vtu(path)
    A = d["arrays"]
    P = list(A["Points"].values())[0][1]
    pd, cd = A["PointData"], A["CellData"]
    conn = A["Cells"]["connectivity"][1]
    offs = A["Cells"]["offsets"][1]
    etype = cd["element_type"][1]
    eps, p = pd["axial_strain"][1], pd["contact_pressure"][1]
    pts, start = set(), 0
    for c, end in enumerate(offs):
        if etype[c] == 1:
            pts.update(conn[start:end])
        start = end
    t = A["FieldData"]["TimeValue"][1][0]
    return t, [(P[3 * i], P[3 * i + 1], EA * eps[i], p[i]) for i in sorted(pts)]


def analyse(run_dir, rows):
    files = sorted(glob.glob(os.path.join(run_dir, "vtk", "*.vtu")))
    t_end = float(rows[-1]["t"])
    snaps = [snapshot(f) for f in files]
    snaps = [s for s in snaps if s[0] >= t_end - 0.1 - 1e-9]
    tight, slack, bins, empty = [], [], {}, 0
    v2 = 0.0
    for t, pts in snaps:
        r = row_at(rows, t)
        xc = float(r["carriage.x"])          # the driven pulley's centre
        v2 = m1 * (omega * rho) ** 2         # centrifugal tension m' v^2
        for x, y, T, p in pts:
            if 0.4 * xc < x < 0.6 * xc:
                (tight if y > 0 else slack).append(T)
            elif x > xc:
                phi = math.degrees(math.atan2(y, x - xc))   # -90 in, 90 out
                if abs(abs(phi) - 90.0) > 25.0:
                    bins.setdefault(round(phi / 5.0) * 5, []).append(T)
                    if p <= 0.0:
                        empty += 1
    Tt, Ts = sum(tight) / len(tight), sum(slack) / len(slack)
    prof = {k: sum(v) / len(v) for k, v in sorted(bins.items())}
    return Tt, Ts, v2, prof, empty, len(snaps)


# ---- the final state (generalized-alpha) -------------------------------------
rows, summary = run_case(ancf, case, out, "ga", [], fail)
if rows is not None:
    Tt, Ts, c2, prof, empty, ns = analyse(os.path.join(out, "ga"), rows)
    M = -sum(float(r["brake.force"]) for r in rows[-11:]) / 11
    fx2 = sum(float(r["driven.fx"]) for r in rows[-11:]) / 11
    fx1 = sum(float(r["driver.fx"]) for r in rows[-11:]) / 11
    print(f"{ns} snapshots: T_t = {Tt:.3f} N, T_s = {Ts:.3f} N, "
          f"T_t/T_s = {Tt / Ts:.4f} (exp(mu pi) = {math.exp(mu * math.pi):.3f}),"
          f" m'v^2 = {c2:.4f} N")
    # 2. torque
    Mexp = (Tt - Ts) * rho
    e = abs(M / Mexp - 1)
    print(f"torque: brake {M:.4f} N m, (T_t - T_s) rho = {Mexp:.4f} N m, "
          f"error {e:.2e}")
    if not e < 0.02:
        fail.append(f"transmitted torque {M} vs (T_t - T_s) rho = {Mexp}: "
                    f"{e:.2e} > 2 %")
    # 3. Euler-Eytelwein along the driven wrap
    slip = math.log((Tt - c2) / (Ts - c2)) / mu
    print(f"slip arc on the driven pulley: {math.degrees(slip):.1f} deg of 180")
    worst = 0.0
    for phi, T in prof.items():
        psi = math.radians(90.0 - phi)
        Tp = c2 + max(Ts - c2, (Tt - c2) * math.exp(-mu * psi))
        e = abs(T / Tp - 1)
        worst = max(worst, e)
        print(f"  phi {phi:4d} deg: T = {T:8.3f}, creep theory {Tp:8.3f}, "
              f"error {e:.2e}")
    if not worst < 0.03:
        fail.append(f"tension along the driven wrap off the Euler-Eytelwein "
                    f"creep profile by {worst:.2e} > 3 %")
    # 4. the belt stays on
    for name in ("driver", "driven"):
        c = summary["contacts"][name]
        pen = c["largest_penetration"] / rc
        print(f"{name}: largest penetration {pen:.4f} of the radius")
        if not pen < 0.05:
            fail.append(f"{name}: penetration {pen} of the radius >= 5 %")
    if empty:
        fail.append(f"{empty} samples inside the driven wrap out of contact")
    pull = Tt + Ts - 2 * c2
    for name, f in (("driven", fx2), ("driver", -fx1)):
        e = abs(f / pull - 1)
        print(f"{name}: contact force on the belt {f:.3f} N along x, spans "
              f"T_t + T_s - 2 m'v^2 = {pull:.3f} N, error {e:.2e}")
        if not e < 0.02:
            fail.append(f"{name} wrap force {f} vs the spans' {pull}")
    e = abs(pull / F - 1)
    print(f"tensioner: T_t + T_s - 2 m'v^2 = {pull:.3f} N vs F = {F}, "
          f"error {e:.2e}")
    if not e < 0.02:
        fail.append(f"tensioner balance {pull} vs F = {F}")

# ---- 5. generalized-alpha against IDA ---------------------------------------
t_cmp = 0.1
runs = {}
for name, sets in (("ga_h", []), ("ga_h2", ["solver.generalized_alpha.h=1e-4"]),
                   ("ida", ["solver.type=ida", "solver.ida.rtol=1e-4"]),
                   ("ida_tight", ["solver.type=ida", "solver.ida.rtol=1e-6"])):
    r, _ = run_case(ancf, case, out, "cmp_" + name,
                    sets + [f"solver.t_end={t_cmp}", "output.vtk=false"], fail)
    runs[name] = r[-1] if r else None
if all(runs.values()):
    for key in ("brake.rate", "driven.fx"):
        def dist(a, b):
            return abs(float(a[key]) - float(b[key]))
        d, ega, eida, bound = agreement(runs["ga_h"], runs["ga_h2"],
                                        runs["ida"], runs["ida_tight"], dist)
        print(f"{key} at t = {t_cmp}: GA {float(runs['ga_h'][key]):.6g}, IDA "
              f"{float(runs['ida'][key]):.6g}: difference {d:.3e}, estimates "
              f"GA {ega:.3e}, IDA {eida:.3e}")
        if not d <= bound:
            fail.append(f"{key}: GA and IDA differ by {d:.3e} > {bound:.3e}")
finish(fail)
