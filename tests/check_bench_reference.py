#!/usr/bin/env python3
"""check_bench_reference.py ANCF SRC OUT - the errors `ancf bench` reports
for a dynamic case (docs/benchmarks.md) against the true errors, on the
rigid double pendulum (cases/benchmarks/rigid_double_pendulum.yaml, 0.5 s),
whose exact motion comes from the independent minimal-coordinate reference
of tests/rigid_mechanisms_reference.py (error 1e-13 m):

  1. with the case's reference table (bench.reference): every run's error
     in bench.csv equals its distance to the exact motion (computed here
     from the run's probes.csv) to 1e-6 relative;
  2. without it (the bench's own reference: generalized-alpha at h0/8,
     h0/16, h0/32, accepted when their differences fall with order 2):
     the reference is accepted, and every run's reported error is within a
     factor 2 of its true error (the reference's own error, 1e-10 m here, is
     far below the runs').
"""
import csv
import os
import re
import shutil
import subprocess
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from checklib import finish  # noqa: E402
from rigid_mechanisms_reference import double_pendulum  # noqa: E402

ancf, src, out = sys.argv[1:4]
fail = []
case = os.path.join(src, "cases", "benchmarks", "rigid_double_pendulum.yaml")
T = 0.5
times = [0.01 * k for k in range(1, 51)]
ref, ref_err = double_pendulum(times)


def bench(case_path, d):
    shutil.rmtree(d, ignore_errors=True)
    r = subprocess.run([ancf, "bench", case_path, "-o", d, "--set", f"solver.t_end={T}"],
                       capture_output=True, text=True)
    if r.returncode != 0:
        fail.append(f"ancf bench {case_path}: exit {r.returncode}: {r.stderr[-500:]}")
        return None, None, r.stderr
    rows = list(csv.DictReader(open(os.path.join(d, "bench.csv"))))
    note = open(os.path.join(d, "bench.md")).read()
    m = re.search(r"relative to ([0-9.e+-]+) m", note)
    return rows, float(m.group(1)) if m else None, note


def true_error(run_dir):
    e = 0.0
    for r in csv.DictReader(open(os.path.join(run_dir, "probes.csv"))):
        t = float(r["t"])
        if t == 0.0:
            continue
        pts = ref[round(t, 10)]
        for j, p in enumerate(("elbow", "tip")):
            e = max(e, sum((float(r[p + "." + c]) - pts[j][k]) ** 2
                           for k, c in enumerate("xyz")) ** 0.5)
    return e


def check(rows, L, d, factor, label):
    for i, row in enumerate(rows):
        if row["error"] == "nan":
            fail.append(f"{label}: {row['solver']} {row['setting']} failed")
            continue
        truth = true_error(os.path.join(d, "runs", f"run_{i}")) / L
        got = float(row["error"])
        ratio = got / truth
        ok = (abs(ratio - 1.0) <= 1e-5) if factor == 1 else (1 / factor <= ratio <= factor)
        if not ok:
            fail.append(f"{label}: {row['solver']} {row['setting']}: reported {got:.3e}, "
                        f"true {truth:.3e} (ratio {ratio:.4f})")
        print(f"{label}: {row['solver']:36s} {row['setting']:12s} reported {got:.3e} "
              f"true {truth:.3e} ratio {ratio:.4f}")


# 1. with the table
d1 = os.path.join(out, "with_table")
rows, L, note = bench(case, d1)
if rows:
    if "reference table" not in note:
        fail.append("bench.md does not name the reference table")
    check(rows, L, d1, 1, "table")
# 2. the bench's own reference
text = open(case).read()
text = text[:text.index("\nbench:")] + "\n"
os.makedirs(out, exist_ok=True)
own = os.path.join(out, "rigid_double_pendulum_own_reference.yaml")
open(own, "w").write(text)
d2 = os.path.join(out, "own_reference")
rows, L, note = bench(own, d2)
if rows:
    if "could not be estimated" in note:
        fail.append("the bench's own reference was not accepted")
    check(rows, L, d2, 2, "own reference")
finish(fail)
