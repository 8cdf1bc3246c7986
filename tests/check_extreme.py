#!/usr/bin/env python3
"""The stiff and extreme suite (cases/extreme/, ctest label `extreme`).

Usage: check_extreme.py ANCF SOURCE_DIR OUT_DIR CASE

Runs the case's variants (the matrix below: solver, rho_inf, step, stiffness),
and for every run checks what the case file's header says "stable" means:
  - the exit code is one the case allows (0; for arch_snap also 1);
  - every number in probes.csv is finite, summary.json parses, its status
    matches the exit code, and probes.csv holds summary.steps + 1 rows;
  - the engine's own stability check (the case's stability: block, figures
    in summary.json "stability") passed;
  - where the case has a closed-form reference (tests/reference/), the run
    is within its tolerance (ancf compare);
  - case-specific checks (the arch's far branch, the bent beam's stop).
Prints one line of stability figures per run: exit, wall time, steps, step
size min/max, rejected steps, energy growth and drift (relative to the
largest kinetic energy), max |Phi|.
"""
import csv
import json
import math
import os
import subprocess
import sys
from checklib import finish

ancf, src, out_root, case = sys.argv[1:5]
case_file = os.path.join(src, "cases/extreme", case + ".yaml")


def ga(rho, h):
    return (f"generalized_alpha rho {rho} h {h}",
            ["solver.type=generalized_alpha",
             f"solver.generalized_alpha.rho_inf={rho}",
             f"solver.generalized_alpha.h={h}"])


def ida(rtol):
    return (f"ida ggl rtol {rtol}",
            ["solver.type=ida", "solver.ida.formulation=ggl",
             f"solver.ida.rtol={rtol}"])


def stiff(label, sets, factor):
    return (f"E x {factor}, {label}", sets + [f"parameters.stiffening={factor}"])


MATRIX = {
    # generalized-alpha at rho_inf 0, 0.5, 1 at the case's step (1e-3) and
    # 10x it; IDA at the case's rtol (1e-6) and 10x looser.
    "inextensible_pendulum": [
        stiff(*v, factor=f)
        for f in ("1e4", "1e6")
        for v in [ga(r, h) for r in ("0", "0.5", "1") for h in ("1e-3", "1e-2")]
        + [ida("1e-6"), ida("1e-5")]
    ],
    "hinge_stiffness_ratio": [ga("0.8", "5e-4"), ga("0.8", "5e-3")],
    "long_run_conservative": [
        ("generalized_alpha rho 0.5 h 1e-3 (no growth)",
         ga("0.5", "1e-3")[1] + ["stability.energy_growth=1e-3"]),
        ("generalized_alpha rho 0.9 h 1e-3 (no growth)",
         ga("0.9", "1e-3")[1] + ["stability.energy_growth=1e-3"]),
        # not energy-stable (see the case file): figures printed, finite
        # and on the constraint checked, over 200 s (its energy has left
        # any bound by 60 s)
        ("generalized_alpha rho 1 h 1e-3, 200 s (reported)",
         ga("1", "1e-3")[1] + ["solver.t_end=200"]),
        # IDA needs 11.5 million steps (150 s) for the full 2000 s at rtol
        # 1e-4 and 46 million (990 s) at 1e-6 (measured; both lose 86-92%
        # of the largest kinetic energy to BDF dissipation, never gain):
        # the suite runs it over the first 100 periods (200 s).
        ("ida ggl rtol 1e-4, 200 s (no growth)",
         ida("1e-4")[1] + ["solver.t_end=200", "stability.energy_growth=1e-3"]),
    ],
    "thin_shell_roll_up": [("static", [])],
    "shell_fold": [("static", [])],
    "arc_bent_straight": [("static", [])],
    "slack_cable": [("static", [])],
    "arch_snap": [("static, load control", [])],
}
REFERENCE = {
    "thin_shell_roll_up": "semicircle_shell_closed_form.csv",
    "shell_fold": "shell_fold_closed_form.csv",
    "slack_cable": "slack_cable_elastic_catenary.csv",
}
EXIT_OK = {"arch_snap": (0, 1), "arc_bent_straight": (1,)}


def read_probes(path):
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    header, body = rows[0], rows[1:]
    bad = [(i, c) for i, r in enumerate(body) for c, v in zip(header, r)
           if not math.isfinite(float(v))]
    return header, body, bad


fail = []
print(f"{case}: {len(MATRIX[case])} runs")
print(f"  {'variant':44s} exit  wall_s    steps  h_min      h_max      rejected"
      f"  E_growth   E_drift    |Phi|max")
for i, (label, sets) in enumerate(MATRIX[case]):
    out = os.path.join(out_root, f"run{i}")
    cmd = [ancf, "run", case_file, "-o", out, "--quiet"]
    for s in sets:
        cmd += ["--set", s]
    r = subprocess.run(cmd, capture_output=True, text=True)
    allowed = EXIT_OK.get(case, (0,))
    why = []
    if r.returncode not in allowed:
        why.append(f"exit {r.returncode} (allowed {allowed}): {r.stderr.strip()}")
    try:
        s = json.load(open(os.path.join(out, "summary.json")))
        header, body, bad = read_probes(os.path.join(out, "probes.csv"))
    except (OSError, ValueError) as e:
        fail.append(f"{label}: outputs unreadable: {e}")
        continue
    if bad:
        why.append(f"{len(bad)} non-finite values in probes.csv, first {bad[0]}")
    # statics writes every increment; dynamics every output time
    t_last = float(body[-1][header.index("t")])
    if s["solver"] == "static" and len(body) != s["steps"] + 1:
        why.append(f"probes.csv has {len(body)} rows for {s['steps']} steps")
    if abs(t_last - s["t"]) > 1e-9 * max(1.0, abs(s["t"])):
        why.append(f"probes.csv ends at t = {t_last}, summary.json at {s['t']}")
    if (s["status"] == "ok") != (r.returncode == 0):
        why.append(f"summary status {s['status']} with exit {r.returncode}")
    st = s["stability"]
    if not st["finite"] or (r.returncode == 0 and not st["pass"]):
        why.append(f"stability check: {st}")
    if r.returncode == 1 and not any(k in s["message"] for k in ("load factor", "t = ")):
        why.append(f"failure message names no load factor or time: {s['message']}")
    if case in REFERENCE and r.returncode == 0:
        c = subprocess.run([ancf, "compare", case_file,
                            os.path.join(src, "tests/reference", REFERENCE[case]),
                            "--results", out] + sum((["--set", x] for x in sets), []),
                           capture_output=True, text=True)
        worst = [l for l in c.stdout.splitlines() if "worst" in l]
        print(f"  reference {REFERENCE[case]}: {worst[0] if worst else c.stdout[-200:]}")
        if c.returncode != 0:
            why.append(f"against {REFERENCE[case]}: exit {c.returncode}")
    if case == "arch_snap" and r.returncode == 0:
        uy = float(body[-1][header.index("crown.uy")])
        rise = 10.0 * (1 - math.cos(math.radians(10)))
        print(f"  snapped through: crown uy = {uy:.4g} m against rise {rise:.4g} m")
        if not uy < -rise:
            why.append(f"converged to load factor 1 but not on the far branch (uy {uy})")
    if case == "arc_bent_straight":
        # The model's bending energy (|kappa| - kappa0)^2 has no equilibrium
        # near the straight state beyond it (see the case file): the run must
        # stop there, at load factor 1/2, having followed the closed form.
        c = subprocess.run([ancf, "compare", case_file,
                            os.path.join(src, "tests/reference/arc_bent_straight_closed_form.csv"),
                            "--results", out], capture_output=True, text=True)
        ok_rows = [l for l in c.stdout.splitlines() if l.strip().endswith("yes")]
        bad_rows = [l for l in c.stdout.splitlines() if l.strip().endswith("NO")]
        print(f"  stopped at load factor {s['t_reached']:.6g}; "
              f"{len(ok_rows)} reference values up to it within tolerance, {len(bad_rows)} not")
        # 27 = the table's rows t = 0.05 ... 0.45 (all below the stop) x 3 columns
        if not (0.499 <= s["t_reached"] <= 0.5) or bad_rows or len(ok_rows) < 27:
            why.append(f"expected a stop at load factor 1/2 on the closed form: "
                       f"reached {s['t_reached']}, {len(bad_rows)} rows out of tolerance")
    ss = s["step_size"]
    print(f"  {label:44s} {r.returncode:4d} {s['wall_seconds']:7.2f} {s['steps']:8d}"
          f"  {ss['min']:.3e}  {ss['max']:.3e} {ss['rejected']:8d}"
          f"  {st.get('energy_growth', float('nan')):.3e}  {st.get('energy_drift', float('nan')):.3e}"
          f"  {s.get('constraint_violation', {}).get('position_max', float('nan')):.3e}")
    for w in why:
        fail.append(f"{label}: {w}")
finish(fail)
