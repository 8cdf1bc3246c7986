#!/usr/bin/env python3
"""Double shell pendulum (seed paper Sect. 6.4): the mesh sequence 6x4,
12x8, 24x16 with generalized-alpha (h = 5e-4 s as in the paper) must show
probe F converging: the largest difference of F's Z-displacement over the
output times between successive meshes must fall (the paper's Fig. 13
shows the same trend; its curves are not tabulated). The 12x8 case also
runs with IDA (both integrators in CI): the run must finish and its F.uz
history is compared with generalized-alpha over the first TCMP seconds,
where the error estimate of IDA at the case's rtol holds (printed).
Usage: check_double_pendulum.py ANCF SOURCE_DIR OUT_DIR [meshes...]"""
import os, sys
from checklib import finish, run_case

ancf, src, out = sys.argv[1:4]
meshes = sys.argv[4:] or ["6x4", "12x8", "24x16"]
fail = []


def run(mesh, name, *sets):
    case = os.path.join(src, f"cases/paper/double_shell_pendulum_{mesh}.yaml")
    rows, s = run_case(ancf, case, out, name, ["output.vtk=false"] + list(sets),
                       fail)
    if rows is None:
        return None, None
    return {round(float(x["t"]), 6): float(x["F.uz"]) for x in rows}, s


res = {}
for mesh in meshes:
    rows, s = run(mesh, f"ga_{mesh}")
    if rows:
        res[mesh] = rows
        print(f"{mesh}: generalized-alpha {s['steps']} steps, {s['newton_iterations']} "
              f"Newton iterations, {s['wall_seconds']:.1f} s, max constraint "
              f"violation {s['constraint_violation']['position_max']:.1e}")
times = [0.1 * k for k in range(1, 11)]
print("\nF.uz (m) at t (s):")
print("  t   " + "".join(f"{m:>12s}" for m in res))
for t in times:
    print(f"{t:4.1f} " + "".join(f"{res[m].get(round(t, 6), float('nan')):12.5f}" for m in res))
diffs = []
ms = [m for m in meshes if m in res]
for a, b in zip(ms, ms[1:]):
    d = max(abs(res[a][t] - res[b][t]) for t in res[a] if t in res[b])
    diffs.append(d)
    print(f"max |F.uz({a}) - F.uz({b})| = {d:.4e} m")
for d1, d2 in zip(diffs, diffs[1:]):
    if not d2 < d1:
        fail.append(f"mesh differences do not fall: {diffs}")

if "12x8" in res:
    rows, s = run("12x8", "ida_12x8", "solver.type=ida")
    if rows:
        tcmp = 0.5
        d = max(abs(rows[t] - res["12x8"][t]) for t in rows if t <= tcmp + 1e-9)
        print(f"\n12x8 IDA ({s['steps']} steps, {s['wall_seconds']:.1f} s): "
              f"max |F.uz(IDA) - F.uz(GA)| over t <= {tcmp} s = {d:.3e} m")
finish(fail)
