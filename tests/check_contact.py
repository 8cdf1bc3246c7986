#!/usr/bin/env python3
"""check_contact.py ANCF SRC OUT - contact of beams with rigid primitives
(engine/core/contact) against closed forms (docs/contact.md):

sliding on an incline (cases/contact/incline_slide.yaml: a rod on a plane,
gravity tilted by alpha = 30 deg, regularized Coulomb mu = 0.3):
  1. the acceleration g (sin alpha - mu cos alpha) (a block on an incline,
     e.g. Meriam & Kraige, Engineering Mechanics: Dynamics, sec. 3/4)
     within 0.5 %, from the second difference of the rod's position over
     the last 0.2 s (exact for a constant acceleration; the regularization
     changes the friction by (eps / v)^2 / 2 < 1e-6 there), in
     generalized-alpha and in IDA, and with every length scaled by 0.1
     and by 10 (the same dimensionless a / g);
  2. the energy balance: kinetic + gravity + penalty energy + the friction
     work (the contact probe's `dissipated`) stays at its initial value
     within 1e-3 of the work friction does (the normal damper's work, the
     only other loss, is below that once the rod has settled);
  3. at rest when tan alpha < mu (cases/contact/incline_stick.yaml: alpha
     = 10 deg, bristle friction): once the rod has sunk to its penetration
     (it is placed touching the plane without a normal force, so it slips
     while the normal force builds up: 1.7 um, 3e-4 of the radius, in the
     first 2 ms), it moves less than 1e-9 of the radius from t = 0.05 s to
     0.4 s (the bristle's elastic stretch rho A g sin(alpha) / k_t = 1e-9 m
     is reached within the settling already), and the settling slip stays
     below 1e-3 of the radius.
capstan (cases/contact/capstan.yaml, static, bristle friction), for mu in
{0.1, 0.3, 0.5} and theta in {90, 180} deg:
  4. at gross slip (the largest pull force along the load path) T2 = T1
     exp(mu theta) (Euler-Eytelwein; Johnson, Contact Mechanics, 1985,
     sec. 10.3) within 1 %; the pull force must have stopped rising (the
     last load steps slide);
  5. at that state, for mu = 0.3, theta = 180: the normal line load p =
     T1 exp(mu phi) / R (R the rope axis' radius; per reference length,
     which differs by the rope strain, < 0.5 %) within 2 % at every VTU
     sample point farther than theta / 10 from the ends of the wrap.
bodies through each other:
  7. the incline with a penalty 1e4 times too soft for the rod's weight
     and no damper (the rod would sink 1 radius): the run stops with exit 1 at the first
     step beyond max_penetration, with a message that names the contact
     and says to raise the stiffness, and summary.json says failed.
restart mid-slip (the incline with bristle friction at alpha = 30 deg, the
rod sliding, generalized-alpha):
  6. a run to 0.4 s and a run stopped at 0.2 s (its checkpoint holds the
     bristles' anchors and the friction work) and restarted with --restart:
     probes.csv byte for byte equal.
"""
import filecmp
import glob
import math
import os
import shutil
import subprocess
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from checklib import finish, run_case  # noqa: E402
from vtu_read import read_vtu  # noqa: E402

ancf, src, out = sys.argv[1:4]
cases = os.path.join(src, "cases", "contact")
fail = []
g = 9.81


def column(rows, key):
    return [float(r[key]) for r in rows]


# ---- 1, 2: sliding ------------------------------------------------------------
alpha, mu = math.radians(30.0), 0.3
a_exact = g * (math.sin(alpha) - mu * math.cos(alpha))
for name, sets in (("ga", []), ("ida", ["solver.type=ida"]),
                   ("ga_s0.1", ["parameters.s=0.1"]),
                   ("ga_s10", ["parameters.s=10"])):
    rows, summary = run_case(ancf, os.path.join(cases, "incline_slide.yaml"),
                             out, "incline_" + name, sets, fail)
    if rows is None:
        continue
    t, x = column(rows, "t"), column(rows, "end.x")
    i3 = len(t) - 1
    i1 = min(range(len(t)), key=lambda i: abs(t[i] - (t[i3] - 0.2)))
    i2 = (i1 + i3) // 2
    h = t[i2] - t[i1]
    a = (x[i3] - 2 * x[i2] + x[i1]) / (h * h)
    e = abs(a / a_exact - 1)
    print(f"incline {name}: a = {a:.6f} m/s^2, closed form {a_exact:.6f}, "
          f"rel {e:.2e}")
    if e > 5e-3:
        fail.append(f"incline {name}: acceleration off by {e:.2e}")
    if name == "ga":
        E = [float(r["energy.kinetic"]) + float(r["energy.gravity"]) +
             float(r["energy.strain"]) + float(r["ground.dissipated"])
             for r in rows]
        D = float(rows[-1]["ground.dissipated"])
        drift = max(abs(v - E[0]) for v in E)
        print(f"incline {name}: energy balance within {drift:.3e} J, "
              f"friction work {D:.4e} J ({drift / D:.2e})")
        if not D > 0 or drift > 1e-3 * D:
            fail.append(f"incline: energy balance off by {drift:.3e} J "
                        f"(friction work {D:.3e} J)")

# ---- 3: sticking -------------------------------------------------------------
rows, summary = run_case(ancf, os.path.join(cases, "incline_stick.yaml"),
                         out, "incline_stick", [], fail)
if rows is not None:
    t, x = column(rows, "t"), column(rows, "end.x")
    i0 = min(range(len(t)), key=lambda i: abs(t[i] - 0.05))
    settle = abs(x[i0] - x[0])
    moved = max(abs(v - x[i0]) for v in x[i0:])
    print(f"incline stick: settling slip {settle:.3e} m, then moved "
          f"{moved:.3e} m (radius 5e-3 m)")
    if settle > 1e-3 * 0.005 or moved > 1e-9 * 0.005:
        fail.append(f"incline stick: the rod slipped {settle:.3e} m while "
                    f"settling, then moved {moved:.3e} m")

# ---- 4, 5: capstan -----------------------------------------------------------
T1, R = 1000.0, 0.505
for mu in (0.1, 0.3, 0.5):
    for th in (90, 180):
        name = f"capstan_mu{mu}_th{th}"
        sets = [f"parameters.mu={mu}", f"parameters.theta_deg={th}",
                "parameters.pull=0.012"]
        vtk = mu == 0.3 and th == 180
        if vtk:
            sets.append("output.vtk=true")
        rows, _ = run_case(ancf, os.path.join(cases, "capstan.yaml"), out,
                           name, sets, fail)
        if rows is None:
            continue
        a1 = math.radians(90 - th)
        # the pull force along the pulled end's tangent
        T2 = [float(r["pulled.fx"]) * -math.cos(a1) +
              float(r["pulled.fz"]) * math.sin(a1) for r in rows]
        k = max(range(len(T2)), key=lambda i: T2[i])
        exact = T1 * math.exp(mu * math.radians(th))
        e = abs(T2[k] / exact - 1)
        print(f"{name}: T2 = {T2[k]:.3f} N at step {k}, T1 exp(mu theta) = "
              f"{exact:.3f} N, rel {e:.2e}; last {T2[-1]:.3f}")
        if e > 1e-2:
            fail.append(f"{name}: T2/T1 off by {e:.2e}")
        if k == len(T2) - 1 or T2[-1] < 0.99 * T2[k]:
            fail.append(f"{name}: no gross slip plateau (max at step {k}, "
                        f"last {T2[-1]:.3f})")
        if not vtk:
            continue
        files = sorted(glob.glob(os.path.join(out, name, "vtk", "*.vtu")))
        d = read_vtu(files[k])
        P = d["arrays"]["Points"][next(iter(d["arrays"]["Points"]))][1]
        p = d["arrays"]["PointData"]["contact_pressure"][1]
        worst, n = 0.0, 0
        for i in range(d["npoints"]):
            x, _, z = P[3 * i:3 * i + 3]
            phi = math.pi / 2 - math.atan2(x, z)
            if 0.1 * math.radians(th) < phi < 0.9 * math.radians(th):
                worst = max(worst, abs(p[i] / (T1 * math.exp(mu * phi) / R)
                                       - 1))
                n += 1
        print(f"{name}: line load p against T/R at {n} points: worst rel "
              f"{worst:.2e}")
        if n < 50 or worst > 2e-2:
            fail.append(f"{name}: line load off by {worst:.2e} ({n} points)")

# ---- 6: restart mid-slip -----------------------------------------------------
sets = ["output.checkpoint_every=0.1", "output.vtk=false"]
case = os.path.join(cases, "incline_stick.yaml")
full, cut = os.path.join(out, "slip_full"), os.path.join(out, "slip_cut")
for d in (full, cut):
    shutil.rmtree(d, ignore_errors=True)
base = ["--quiet", "--set", "parameters.alpha=30"]
for s in sets:
    base += ["--set", s]
runs = [[ancf, "run", case, "-o", full] + base,
        [ancf, "run", case, "-o", cut, "--set", "solver.t_end=0.2"] + base,
        [ancf, "run", case, "--restart", cut, "--set", "solver.t_end=0.4"] +
        base]
for cmd in runs:
    r = subprocess.run(cmd, capture_output=True, text=True)
    if r.returncode != 0:
        fail.append(f"restart mid-slip: {' '.join(cmd[2:])}: exit "
                    f"{r.returncode}: {r.stderr.strip()}")
        break
else:
    same = filecmp.cmp(os.path.join(full, "probes.csv"),
                       os.path.join(cut, "probes.csv"), shallow=False)
    slid = 0.0
    with open(os.path.join(full, "probes.csv")) as f:
        lines = f.read().splitlines()
        slid = float(lines[-1].split(",")[2])
    print(f"restart mid-slip (the rod slid {slid:.3f} m): probes.csv "
          f"identical: {'yes' if same else 'no'}")
    if not same or slid < 0.05:
        fail.append("restart mid-slip: probes.csv differs from the "
                    "uninterrupted run")

# ---- 7: through each other ----------------------------------------------------
d7 = os.path.join(out, "through")
r = subprocess.run([ancf, "run", os.path.join(cases, "incline_slide.yaml"),
                    "-o", d7, "--quiet", "--set", "parameters.k=1e3",
                    "--set", "contacts.0.damping=0"],
                   capture_output=True, text=True)
status = None
if os.path.exists(os.path.join(d7, "summary.json")):
    import json
    status = json.load(open(os.path.join(d7, "summary.json")))["status"]
print(f"through each other: exit {r.returncode}, status {status}: "
      f"{r.stderr.strip().splitlines()[0] if r.stderr.strip() else ''}")
if (r.returncode != 1 or "contact 'ground'" not in r.stderr or
        "raise the contact stiffness" not in r.stderr or status != "failed"):
    fail.append(f"bodies through each other: exit {r.returncode}, status "
                f"{status}, message {r.stderr.strip()!r}")

finish(fail)
