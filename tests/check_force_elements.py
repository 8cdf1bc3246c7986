#!/usr/bin/env python3
"""check_force_elements.py ANCF SRC OUT - the translational spring-damper
(engine/core/forces/spring_damper.c) against closed forms:

mass on a spring-damper (cases/mechanisms/spring_mass_damper.yaml: m = 1
kg, k = 100 N/m, c = 0.4 N s/m, released at rest 0.1 m from equilibrium),
in generalized-alpha and in IDA:
  1. the damped period T_d = 2 pi / (omega_n sqrt(1 - zeta^2)), omega_n =
     sqrt(k/m), zeta = c / (2 sqrt(k m)) (e.g. Meirovitch, Elements of
     Vibration Analysis, 2nd ed., 1986, sec. 1.7) within 1e-4 relative,
     from the mean spacing of the upward zero crossings of the displacement
     (linearly interpolated between outputs 1 ms apart: near a crossing the
     displacement is straight to O(zeta omega dt), far below 1e-4);
  2. the logarithmic decrement 2 pi zeta / sqrt(1 - zeta^2) within 1e-4
     relative, from the ratio of the first and fourth maxima of the
     displacement (each located by a parabola through the three outputs
     around it: error O((omega dt)^3) = 1e-6 in the amplitudes);
  3. the probe's power: the kinetic energy gained between outputs equals
     the integral of the spring-damper's power (the prismatic joint does no
     work), by the trapezoid rule (error (omega dt)^2 / 12 ~ 1e-5 of the
     energy), within 1e-4 of the initial stored energy k A^2 / 2.
hanging mass (cases/mechanisms/hanging_spring_mass.yaml, static):
  4. the spring stretches by m g / k and carries m g (Hooke) within 1e-9
     relative; the damper gives nothing in statics.
force and damping tables:
  5. a force_table that spans the motion and is the linear law (k at both
     ends) gives the linear spring's motion (within 1e-9 of the amplitude:
     only the rounding of the interpolation differs);
  6. an accepted state beyond a table's range stops the run (exit 1) with
     "beyond its force_table's range" (or damping_table's), in
     generalized-alpha, IDA and statics: the law is not known there, and
     holding the table's end value would be a silent clamp.
"""
import subprocess
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from checklib import finish, run_case  # noqa: E402

ancf, src, out = sys.argv[1:4]
cases = os.path.join(src, "cases", "mechanisms")
fail = []

m, k, c, A = 1.0, 100.0, 0.4, 0.1
wn = math.sqrt(k / m)
zeta = c / (2.0 * math.sqrt(k * m))
Td = 2.0 * math.pi / (wn * math.sqrt(1.0 - zeta * zeta))
delta = 2.0 * math.pi * zeta / math.sqrt(1.0 - zeta * zeta)


def crossings(t, x):
    return [t[i] - x[i] * (t[i + 1] - t[i]) / (x[i + 1] - x[i])
            for i in range(len(x) - 1) if x[i] < 0.0 <= x[i + 1]]


def maxima(x):
    peaks = []
    for i in range(1, len(x) - 1):
        if x[i] > x[i - 1] and x[i] >= x[i + 1] and x[i] > 0:
            a, b, cc = x[i - 1], x[i], x[i + 1]
            den = a - 2 * b + cc
            s = 0.5 * (a - cc) / den if den != 0 else 0.0
            peaks.append(b - 0.25 * (a - cc) * s)
    return peaks


for solver in ("generalized_alpha", "ida"):
    rows, _ = run_case(ancf, os.path.join(cases, "spring_mass_damper.yaml"),
                       out, "smd_" + solver, ["solver.type=" + solver], fail)
    if rows is None:
        continue
    t = [float(r["t"]) for r in rows]
    # displacement from the equilibrium at x = -0.1 (rest length 0.9 m)
    x = [float(r["x.x"]) + 0.1 for r in rows]
    z = crossings(t, x)
    T = (z[-1] - z[0]) / (len(z) - 1)
    e1 = abs(T / Td - 1.0)
    print(f"{solver}: period {T:.9f} s, closed form {Td:.9f} s, rel {e1:.2e}")
    if e1 > 1e-4:
        fail.append(f"{solver}: period off by {e1:.2e} relative")
    p = maxima(x)
    d = math.log(p[0] / p[3]) / 3.0
    e2 = abs(d / delta - 1.0)
    print(f"{solver}: log decrement {d:.9f}, closed form {delta:.9f}, "
          f"rel {e2:.2e}")
    if e2 > 1e-4:
        fail.append(f"{solver}: logarithmic decrement off by {e2:.2e}")
    kin = [float(r["energy.kinetic"]) for r in rows]
    pw = [float(r["spring.power"]) for r in rows]
    work, worst = 0.0, 0.0
    for i in range(1, len(rows)):
        work += 0.5 * (pw[i] + pw[i - 1]) * (t[i] - t[i - 1])
        worst = max(worst, abs(kin[i] - kin[0] - work))
    E0 = 0.5 * k * A * A
    print(f"{solver}: |kinetic gained - work of the power| <= "
          f"{worst / E0:.2e} of k A^2/2")
    if worst > 1e-4 * E0:
        fail.append(f"{solver}: power and kinetic energy disagree by "
                    f"{worst / E0:.2e} of the stored energy")

rows, summary = run_case(ancf, os.path.join(cases, "hanging_spring_mass.yaml"),
                         out, "hanging", [], fail)
if rows is not None:
    mh, kh, g = 2.0, 500.0, 9.81
    last = rows[-1]
    de = float(last["spring.elongation"])
    f = float(last["spring.force"])
    uz = float(last["z.uz"])
    e4 = max(abs(de / (mh * g / kh) - 1), abs(f / (mh * g) - 1),
             abs(-uz / (mh * g / kh) - 1))
    print(f"hanging: elongation {de:.12g} m (m g / k = {mh * g / kh:.12g}), "
          f"force {f:.12g} N, rel {e4:.2e}")
    if e4 > 1e-9:
        fail.append(f"hanging: static spring off by {e4:.2e} relative")
    fe = summary.get("force_elements", {}).get("spring", {})
    if abs(fe.get("force", 0.0) / (mh * g) - 1) > 1e-9:
        fail.append(f"hanging: summary.json force_elements.spring {fe}")

# 5. and 6. tables
with open(os.path.join(cases, "spring_mass_damper.yaml")) as f:
    smd = f.read()
with open(os.path.join(cases, "hanging_spring_mass.yaml")) as f:
    hang = f.read()
LINEAR = "stiffness: k, damping: c,"
assert LINEAR in smd and "stiffness: k, damping: 3.0}" in hang


def write_case(name, text):
    os.makedirs(out, exist_ok=True)
    path = os.path.join(out, name + ".yaml")
    with open(path, "w") as f:
        f.write(text)
    return path


wide = write_case("table_wide", smd.replace(
    LINEAR, "force_table: [[-0.2, -0.2*k], [0.2, 0.2*k]], damping: c,"))
lin_rows, _ = run_case(ancf, os.path.join(cases, "spring_mass_damper.yaml"),
                       out, "table_linear", ["solver.t_end=0.5"], fail)
tab_rows, _ = run_case(ancf, wide, out, "table_wide", ["solver.t_end=0.5"],
                       fail)
if lin_rows and tab_rows:
    d = max(abs(float(a["x.x"]) - float(b["x.x"]))
            for a, b in zip(lin_rows, tab_rows))
    print(f"linear force table vs stiffness: max |dx| = {d:.2e} m")
    if len(lin_rows) != len(tab_rows) or d > 1e-9 * A:
        fail.append(f"a linear force_table differs from stiffness by {d:.2e}")

narrow = {
    "force_table": (smd.replace(LINEAR, "force_table: [[-0.05, -0.05*k], "
                                "[0.05, 0.05*k]], damping: c,"), []),
    "damping_table": (smd.replace(LINEAR, "stiffness: k, damping_table: "
                                  "[[-0.1, -0.1*c], [0.1, 0.1*c]],"), []),
}
narrow["force_table_ida"] = (narrow["force_table"][0], ["solver.type=ida"])
narrow["force_table_static"] = (hang.replace(
    "stiffness: k, damping: 3.0}",
    "force_table: [[-0.01, -0.01*k], [0.01, 0.01*k]], damping: 3.0}"), [])
for name, (text, sets) in narrow.items():
    path = write_case("beyond_" + name, text)
    args = [ancf, "run", path, "-o", os.path.join(out, "beyond_" + name),
            "--quiet"]
    for x in sets:
        args += ["--set", x]
    r = subprocess.run(args, capture_output=True, text=True)
    table = name.replace("_ida", "").replace("_static", "")
    want = f"beyond its {table}'s range"
    print(f"beyond the {name}: exit {r.returncode}: {r.stderr.strip()[:150]}")
    if r.returncode != 1 or want not in r.stderr:
        fail.append(f"beyond the {name}: exit {r.returncode}, expected 1 "
                    f"with '{want}': {r.stderr.strip()}")

finish(fail)
