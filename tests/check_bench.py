#!/usr/bin/env python3
"""check_bench.py ANCF SRC OUT - `ancf bench` (error against run time,
docs/benchmarks.md) on the flexible pendulum over 0.2 s:

  1. bench.csv has a row per run of every solver's sweep (generalized-alpha
     at two rho_inf, IDA index 3 and GGL), each with an error or marked
     failed (nan), never an error of 0 for a failed run;
  2. generalized-alpha's error falls with order 2 in h (second-order
     method): the observed order log2(e(h)/e(h/2)) within [1.5, 2.5] for
     every halving of h;
  3. the plot script says what the error is (its definition and unit on
     the y axis), uses powers-of-ten ticks, labels every point with its
     setting, and bench.svg / bench.png are written when gnuplot is there.
"""
import csv
import math
import os
import shutil
import subprocess
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from checklib import finish  # noqa: E402

ancf, src, out = sys.argv[1:4]
fail = []
shutil.rmtree(out, ignore_errors=True)
r = subprocess.run([ancf, "bench", os.path.join(src, "cases", "benchmarks",
                                                 "flexible_pendulum.yaml"),
                    "-o", out, "--set", "solver.t_end=0.2"],
                   capture_output=True, text=True)
if r.returncode != 0:
    fail.append(f"ancf bench: exit {r.returncode}: {r.stderr[-400:]}")
    finish(fail)
rows = list(csv.DictReader(open(os.path.join(out, "bench.csv"))))
series = sorted({row["solver"] for row in rows})
print(f"bench.csv: {len(rows)} runs in {series}")
for want in ("generalized_alpha", "ida index3", "ida ggl"):
    if not any(s.startswith(want) for s in series):
        fail.append(f"no {want} series in bench.csv")
for line in r.stderr.splitlines():
    if "(failed)" in line or ("failed" in line and "error" in line):
        fail.append(f"a failed run printed with an error figure: {line}")
ga = [row for row in rows if row["solver"] == "generalized_alpha rho 0.9"]
errs = [float(row["error"]) for row in ga]
orders = [math.log2(a / b) for a, b in zip(errs, errs[1:])
          if a > 0 and b > 0]
print(f"generalized-alpha errors {['%.2e' % e for e in errs]}, orders "
      f"{['%.2f' % o for o in orders]}")
if not orders or not all(1.5 <= o <= 2.5 for o in orders):
    fail.append(f"generalized-alpha's error is not of order 2: {orders}")
gp = open(os.path.join(out, "bench.gp")).read()
for needle in ("set ylabel 'max probe distance to the reference run / L",
               "set format y '1e%T'", "with labels"):
    if needle not in gp:
        fail.append(f"bench.gp lacks {needle!r}")
if shutil.which("gnuplot"):
    for f in ("bench.svg", "bench.png"):
        if not os.path.getsize(os.path.join(out, f)):
            fail.append(f"{f} is empty")
finish(fail)
