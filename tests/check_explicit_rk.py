#!/usr/bin/env python3
"""check_explicit_rk.py ANCF SRC OUT - the explicit Runge-Kutta method
(solver.type: explicit_rk, engine/solvers/explicit_rk.c: Bogacki-Shampine
3(2) on the index-1 form with projection onto the joints) on the rigid double
pendulum (cases/benchmarks/rigid_double_pendulum.yaml, 2 s), against the
independent minimal-coordinate reference of tests/rigid_mechanisms_reference.py
(RK4 on the two angles, its own error below 1e-10 m):

  1. fixed h = 1e-3, 5e-4, 2.5e-4: elbow and tip errors fall with order 3
     (the method's; observed order between consecutive h within [2.7, 3.3]);
  2. the joints hold at every output to round-off (the projection):
     constraint.position <= 1e-12 m, constraint.velocity <= 1e-10 m/s;
  3. adaptive, rtol 1e-6 and 1e-8: the error against the reference is below
     the sum of the local tolerances the steps were allowed (steps x rtol x
     (max |x| + L), the bound of the global error by the local ones when the
     motion does not amplify them: Hairer, Norsett & Wanner, Solving ODEs I,
     Sect. II.3), and the tighter rtol is the more accurate;
  4. a restart from a checkpoint (stopped at 1 s, continued to 2 s) gives
     probes.csv byte for byte equal to the uninterrupted run.
"""
import filecmp
import os
import shutil
import subprocess
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from checklib import finish, run_case  # noqa: E402
from rigid_mechanisms_reference import double_pendulum  # noqa: E402

ancf, src, out = sys.argv[1:4]
case = os.path.join(src, "cases", "benchmarks", "rigid_double_pendulum.yaml")
fail = []
RK = "solver.type=explicit_rk"
PTS = ("elbow", "tip")
L = 1.0  # the links' length: the scene's element size


def error(rows, ref):
    e = 0.0
    for r in rows:
        t = float(r["t"])
        if t == 0.0:
            continue
        pts = ref[round(t, 10)]
        for j, p in enumerate(PTS):
            for k, c in enumerate("xyz"):
                e = max(e, abs(float(r[p + "." + c]) - pts[j][k]))
    return e


times = [0.01 * k for k in range(1, 201)]
ref, ref_err = double_pendulum(times)
if not ref_err <= 1e-10:
    fail.append(f"the reference's error {ref_err:.2e} m > 1e-10 m")

# 1, 2: fixed steps
errs = []
for h in (1e-3, 5e-4, 2.5e-4):
    rows, s = run_case(ancf, case, out, f"rk_h{h:g}", [RK, f"solver.explicit_rk.h={h}"], fail)
    if not rows:
        continue
    errs.append(error(rows, ref))
    pos = max(float(r["constraint.position"]) for r in rows)
    vel = max(float(r["constraint.velocity"]) for r in rows)
    print(f"h = {h:g}: error {errs[-1]:.3e} m, max |Phi| {pos:.1e} m, "
          f"max |Phi_q v + Phi_t| {vel:.1e} m/s, {s['steps']} steps")
    if not (pos <= 1e-12 and vel <= 1e-10):
        fail.append(f"h = {h:g}: the joints drift: |Phi| {pos:.2e}, velocity {vel:.2e}")
for a, b in zip(errs, errs[1:]):
    import math
    order = math.log(a / b) / math.log(2.0)
    print(f"observed order {order:.3f} (limits 2.7 .. 3.3)")
    if not 2.7 <= order <= 3.3:
        fail.append(f"observed order {order:.3f} outside [2.7, 3.3]")

# 3: adaptive
prev = None
for rtol in (1e-6, 1e-8):
    rows, s = run_case(ancf, case, out, f"rk_rtol{rtol:g}",
                       [RK, "solver.explicit_rk.adaptive=true", f"solver.explicit_rk.rtol={rtol}"], fail)
    if not rows:
        continue
    e = error(rows, ref)
    xmax = max(abs(float(r[p + "." + c])) for r in rows for p in PTS for c in "xyz")
    bound = s["steps"] * rtol * (xmax + L)
    print(f"adaptive rtol {rtol:g}: error {e:.3e} m, {s['steps']} steps "
          f"({s['failed_steps']} rejected), sum of local tolerances {bound:.3e} m")
    if not e <= bound:
        fail.append(f"adaptive rtol {rtol:g}: error {e:.2e} m above the sum of the local tolerances {bound:.2e} m")
    if prev is not None and not e < prev:
        fail.append(f"adaptive rtol {rtol:g}: error {e:.2e} not below the looser rtol's {prev:.2e}")
    prev = e

# 4: restart
common = [RK, "solver.explicit_rk.h=1e-3", "output.checkpoint_every=0.5"]
a, b = os.path.join(out, "rk_full"), os.path.join(out, "rk_restarted")
for d in (a, b):
    shutil.rmtree(d, ignore_errors=True)
run_case(ancf, case, out, "rk_full", common, fail)
run_case(ancf, case, out, "rk_restarted", common + ["solver.t_end=1"], fail)
r = subprocess.run([ancf, "run", case, "--quiet", "--restart", b] +
                   sum([["--set", x] for x in common], []), capture_output=True, text=True)
if r.returncode != 0:
    fail.append(f"restart: exit {r.returncode}: {r.stderr.strip()}")
elif not filecmp.cmp(os.path.join(a, "probes.csv"), os.path.join(b, "probes.csv"), shallow=False):
    fail.append("restart: probes.csv differs from the uninterrupted run")
else:
    print("restart at 1 s: probes.csv identical to the uninterrupted run")
finish(fail)
