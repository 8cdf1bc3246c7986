#!/usr/bin/env python3
"""check_bench_jobs.py ANCF SRC OUT - `ancf bench --jobs 2` (its runs
through the campaign runner, two `ancf run` processes at a time;
docs/campaigns.md) gives the errors of `ancf bench --jobs 1` (the runs one
after the other in one process) to the last bit, with the same steps,
Newton iterations, Jacobians and sizes, on the flexible pendulum over
0.2 s (every dynamic solver's sweep and its reference candidates) and on
the semicircle's static bench (tests/campaigns/semicircle_bench.yaml:
load increments against the closed form);
bench.md says how each measured its times.

Skipped (77) when Debian's python3 lacks numpy, cffi or yaml.
"""
import csv
import os
import shutil
import subprocess
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from checklib import finish  # noqa: E402

ancf, src, out = sys.argv[1:4]
if subprocess.run(["/usr/bin/python3", "-c", "import numpy, cffi, yaml"],
                  capture_output=True).returncode != 0:
    print("skipped: /usr/bin/python3 lacks numpy, cffi or yaml")
    sys.exit(77)
fail = []
shutil.rmtree(out, ignore_errors=True)
benches = [("flexible_pendulum", os.path.join(src, "cases", "benchmarks",
                                              "flexible_pendulum.yaml"),
            ["--set", "solver.t_end=0.2"]),
           ("semicircle_bench", os.path.join(src, "tests", "campaigns",
                                             "semicircle_bench.yaml"), [])]
for name, case, extra in benches:
    tables = {}
    for jobs in (1, 2):
        folder = os.path.join(out, "%s_jobs%d" % (name, jobs))
        done = subprocess.run([ancf, "bench", case, "-o", folder, "--jobs",
                               str(jobs)] + extra, capture_output=True,
                              text=True, timeout=900)
        if done.returncode != 0:
            fail.append("%s --jobs %d: exit %d: %s" % (
                name, jobs, done.returncode, done.stderr[-600:]))
            finish(fail)
        with open(os.path.join(folder, "bench.csv"), newline="") as f:
            tables[jobs] = list(csv.DictReader(f))
        with open(os.path.join(folder, "bench.md")) as f:
            md = f.read()
        words = "CPU seconds of each run" if jobs == 1 else \
            "wall seconds of each run measured inside it"
        if words not in md:
            fail.append("%s --jobs %d: bench.md does not say '%s'"
                        % (name, jobs, words))
    one, two = tables[1], tables[2]
    if len(one) != len(two) or not one:
        fail.append("%s: %d runs with --jobs 1, %d with --jobs 2"
                    % (name, len(one), len(two)))
        continue
    differ = [(a["solver"], a["setting"], k, a[k], b[k])
              for a, b in zip(one, two) for k in a
              if k != "cpu_seconds" and a[k] != b[k]]
    if differ:
        fail.append("%s: --jobs 2 differs from --jobs 1: %s"
                    % (name, differ[:3]))
    else:
        print("%s: %d runs, errors (%%.17g), steps, Newton, Jacobians and dofs "
              "the same with --jobs 1 and --jobs 2" % (name, len(one)))
finish(fail)
