#!/usr/bin/env python3
"""stepping-targets.py ANCF SRC WORK REPEATS LOCK [BASELINE] - the measurements
of the time-stepping driver's targets (docs/performance.md, first section),
written as a Markdown fragment to WORK/stepping_targets.md and the figures to
docs/bench/. Called by tools/make-performance-doc.sh; every run under
`flock LOCK`, timings the fastest of REPEATS runs.

  1. per-step time against BASELINE (a build of bc15ff5, run on the reference
     BLAS it shipped with: LD_LIBRARY_PATH=/usr/lib/x86_64-linux-gnu/blas:
     /usr/lib/x86_64-linux-gnu/lapack for it only), both binaries alternating
     (tools/compare-binaries.py), on the peer problems at their fixed h;
  2. Newton iterations per step on the peer problems;
  3. threads 1 and 2 on the 32x32 plate (solver.threads);
  4. plates 16x16 ... 128x128: the steady per-step time (the time of steps
     21..60 of a run: runs of 20 and 60 steps, their difference / 40, so that
     set-up is not counted), and its exponent in the elements;
  5. adaptive against fixed-step generalized-alpha on the flexible
     slider-crank and the spin-up beam: the time to reach 1e-6 of the scene
     size in every probe's history, against a reference from h0/8 and h0/16
     (Richardson, order 2);
  6. `ancf bench` work-precision plots of both (generalized-alpha fixed and
     adaptive, IDA, explicit on one figure).
"""
import csv
import importlib.util
import json
import math
import os
import shutil
import subprocess
import sys

ancf, src, work, repeats, lock = sys.argv[1:6]
baseline = sys.argv[6] if len(sys.argv) > 6 and sys.argv[6] else None
repeats = int(repeats)
REF_BLAS = ("LD_LIBRARY_PATH=/usr/lib/x86_64-linux-gnu/blas:"
            "/usr/lib/x86_64-linux-gnu/lapack")
os.makedirs(work, exist_ok=True)
L = []
w = L.append


def sh(args, env=None):
    if os.path.exists("/usr/bin/flock"):
        args = ["flock", lock] + args
    r = subprocess.run(args, capture_output=True, text=True, env=env)
    if r.returncode != 0:
        sys.exit("failed: %s\n%s" % (" ".join(args), r.stderr))
    return r.stdout


def run(case, name, sets=(), n=1):
    best = None
    d = os.path.join(work, name)
    for _ in range(n):
        args = [ancf, "run", os.path.join(src, case), "-o", d, "--quiet",
                "--set", "output.vtk=false"]
        for s in sets:
            args += ["--set", s]
        sh(args)
        s = json.load(open(os.path.join(d, "summary.json")))
        if best is None or s["wall_seconds"] < best["wall_seconds"]:
            best = s
    best["dir"] = d
    return best


def rows(d):
    return list(csv.DictReader(open(os.path.join(d, "probes.csv"))))


def probes_of(r):
    return [c[:-2] for c in r[0] if c.endswith(".x")]


def dist(a, b):
    e = 0.0
    for x, y in zip(a, b):
        for p in probes_of(a):
            e = max(e, math.sqrt(sum((float(x[p + "." + c]) - float(y[p + "." + c])) ** 2
                                     for c in "xyz")))
    return e if len(a) == len(b) else float("inf")


def fit(xs, ys):
    lx, ly = [math.log(x) for x in xs], [math.log(y) for y in ys]
    mx, my = sum(lx) / len(lx), sum(ly) / len(ly)
    return sum((a - mx) * (b - my) for a, b in zip(lx, ly)) / sum((a - mx) ** 2 for a in lx)


targets = []
peers = ["cable_pendulum_32", "cable_pendulum_128", "cable_pendulum_512",
         "plate_gravity_16x16", "plate_gravity_32x32"]
want = {"cable_pendulum_32": 2.0, "cable_pendulum_128": 1.6, "cable_pendulum_512": 1.6,
        "plate_gravity_16x16": 2.8, "plate_gravity_32x32": 2.6}

# ---- 1. against the baseline -------------------------------------------------
w("### Per-step time against bc15ff5")
w("")
if baseline:
    spec = importlib.util.spec_from_file_location("cb", os.path.join(src, "tools", "compare-binaries.py"))
    cb = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(cb)
    cases = [(os.path.join(src, "cases", "peers", p + ".yaml"), []) for p in peers]
    if os.path.exists("/usr/bin/flock"):
        fd = os.open(lock, os.O_RDWR | os.O_CREAT)
        import fcntl
        fcntl.flock(fd, fcntl.LOCK_EX)
    cmp = cb.compare(baseline, ancf, repeats, cases, REF_BLAS)
    if os.path.exists("/usr/bin/flock"):
        fcntl.flock(fd, fcntl.LOCK_UN)
        os.close(fd)
    w("Both binaries alternating, the fastest of %d runs each (tools/compare-binaries.py);"
      " bc15ff5 on the reference BLAS it shipped with (`%s` for it only), this"
      " build on OpenBLAS with one BLAS thread and `solver.threads` at its"
      " default (2 here); ms per step = wall seconds / steps, set-up included." % (repeats, REF_BLAS))
    w("")
    w("| problem | bc15ff5 ms/step | now ms/step | speed-up | target | bc15ff5 Newton it/step | now | probe change (m) |")
    w("| --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: |")
    for r in cmp:
        so, sn = r["old_summary"], r["new_summary"]
        pc = max(math.dist([so["probes"][p][c] for c in "xyz"], [sn["probes"][p][c] for c in "xyz"])
                 for p in so["probes"])
        sp = r["old"] / r["new"]
        w("| %s | %.4g | %.4g | %.2fx | %.1fx | %.2f | %.2f | %.1e |" % (
            r["case"], r["old"], r["new"], sp, want[r["case"]],
            so["timings"]["newton_iterations_per_step"], sn["timings"]["newton_iterations_per_step"], pc))
        targets.append(("%s: speed-up >= %.1fx against bc15ff5" % (r["case"], want[r["case"]]),
                        "%.2fx" % sp, sp >= want[r["case"]]))
else:
    w("(not measured: no baseline build given; tools/make-performance-doc.sh BUILD WORK BASELINE)")
w("")

# ---- 2. Newton iterations ------------------------------------------------------
its = {}
for p in peers:
    s = run("cases/peers/%s.yaml" % p, "it_" + p)
    its[p] = s["timings"]["newton_iterations_per_step"]
mean_its = sum(its.values()) / len(its)
targets.append(("Newton iterations per step <= 3 on average on the peer problems",
                "%.2f on average (%s: %s)" % (mean_its, ", ".join(peers),
                                              ", ".join("%.2f" % its[p] for p in peers)),
                mean_its <= 3.0))

# ---- 3. threads ------------------------------------------------------------------
w("### Threads")
w("")
w("`solver.threads` on the 32x32 plate (0.1 s, 100 steps; the element loops in"
  " batches of 128 on the threads, the rest on one), the fastest of %d:" % repeats)
w("")
w("| threads | ms/step | residual assembly s | Jacobian assembly s | numeric factorizations s | solves s | other s |")
w("| ---: | ---: | ---: | ---: | ---: | ---: | ---: |")
th = {}
for t in (1, 2):
    s = run("cases/peers/plate_gravity_32x32.yaml", "threads_%d" % t, ["solver.threads=%d" % t], repeats)
    th[t] = s
    T = s["timings"]
    w("| %d | %.3g | %.3g | %.3g | %.3g | %.3g | %.3g |" % (
        t, T["ms_per_step"], T["residual_assembly"]["seconds"], T["jacobian_assembly"]["seconds"],
        T["factorization_numeric"]["seconds"], T["solves"]["seconds"], T["other_seconds"]))
same = open(os.path.join(th[1]["dir"], "probes.csv")).read() == open(os.path.join(th[2]["dir"], "probes.csv")).read()
sp2 = th[1]["timings"]["ms_per_step"] / th[2]["timings"]["ms_per_step"]
w("")
w("probes.csv of the two runs: %s." % ("identical, bit for bit" if same else "DIFFERENT"))
w("")
targets.append(("2 threads: >= 1.6x on the 32x32 plate over 1 thread", "%.2fx" % sp2, sp2 >= 1.6))

# ---- 4. plates 16x16 ... 128x128 ---------------------------------------------------
w("### Plates from 16x16 to 128x128")
w("")
w("Steady per-step time: runs of 20 and 60 steps of h = 1e-3 (one thread),"
  " (wall(60) - wall(20)) / 40, so that the set-up (pattern, symbolic analysis,"
  " initial values) is not counted; CHOLMOD.")
w("")
w("| shells | coordinates | factor entries | steady ms/step | set-up s |")
w("| --- | ---: | ---: | ---: | ---: |")
sizes, steady = [], []
for n in (16, 32, 64, 128):
    a = run("cases/peers/plate_gravity_32x32.yaml", "plate_%d_20" % n,
            ["parameters.n=%d" % n, "solver.t_end=0.02", "solver.output_interval=0.01", "solver.threads=1"],
            repeats if n < 128 else 1)
    b = run("cases/peers/plate_gravity_32x32.yaml", "plate_%d_60" % n,
            ["parameters.n=%d" % n, "solver.t_end=0.06", "solver.output_interval=0.01", "solver.threads=1"],
            repeats if n < 128 else 1)
    ms = 1e3 * (b["wall_seconds"] - a["wall_seconds"]) / 40.0
    setup = a["wall_seconds"] - 20 * ms / 1e3
    sizes.append(n * n)
    steady.append(ms)
    w("| %dx%d | %d | %.3g | %.3g | %.3g |" % (n, n, b["coordinates"], b["timings"]["factor_entries"], ms, setup))
p_plate = fit(sizes, steady)
w("")
w("Fitted exponent of the steady per-step time in the elements, 16x16 to 128x128: **%.2f**." % p_plate)
w("")
targets.append(("plates 16x16 ... 128x128: per-step exponent <= 1.15", "%.2f" % p_plate, p_plate <= 1.15))

# ---- 5. adaptive against fixed steps ---------------------------------------------------
w("### Adaptive against fixed steps")
w("")


def study(case, name, h0, rtols, fixed_k):
    """Reference from h0/8, h0/16; the cheapest run of each family that meets
    1e-6 of the scene size in every probe's history."""
    r8 = run(case, name + "_ref8", ["solver.generalized_alpha.h=%.17g" % (h0 / 8)])
    r16 = run(case, name + "_ref16", ["solver.generalized_alpha.h=%.17g" % (h0 / 16)])
    a, b = rows(r8["dir"]), rows(r16["dir"])
    ref = []
    for x, y in zip(a, b):
        r = dict(y)
        for k in y:
            if k.endswith((".x", ".y", ".z")):
                r[k] = float(y[k]) + (float(y[k]) - float(x[k])) / 3.0
        ref.append(r)
    ref_err = dist(a, b) / 3.0
    size = max(abs(float(r[p + "." + c])) for r in ref for p in probes_of(b) for c in "xyz")
    target = 1e-6 * size
    out = []
    for k in fixed_k:
        s = run(case, "%s_h%g" % (name, k), ["solver.generalized_alpha.h=%.17g" % (h0 * k)], repeats)
        out.append(("fixed", "h = %.3g" % (h0 * k), s["wall_seconds"], dist(rows(s["dir"]), ref), s["steps"]))
    for rt in rtols:
        s = run(case, "%s_rtol%g" % (name, rt), ["solver.generalized_alpha.adaptive=true",
                                                 "solver.generalized_alpha.rtol=%g" % rt], repeats)
        out.append(("adaptive", "rtol = %g" % rt, s["wall_seconds"], dist(rows(s["dir"]), ref), s["steps"]))
    w("%s (%s): reference error %.1e m; target %.2e m (1e-6 of the largest probe"
      " coordinate, %.3g m)." % (name, case, ref_err, target, size))
    w("")
    w("| mode | setting | wall s | error (m) | steps | meets the target |")
    w("| --- | --- | ---: | ---: | ---: | --- |")
    best = {}
    for mode, setting, t, e, n in out:
        ok = e <= target
        if ok and (mode not in best or t < best[mode][0]):
            best[mode] = (t, setting)
        w("| %s | %s | %.3g | %.2e | %d | %s |" % (mode, setting, t, e, n, "yes" if ok else "no"))
    w("")
    if "fixed" in best and "adaptive" in best:
        ratio = best["adaptive"][0] / best["fixed"][0]
        targets.append(("%s: adaptive reaches 1e-6 in <= half the time of the cheapest fixed h" % name,
                        "%.2f of it (%s %.3g s, %s %.3g s)" % (ratio, best["adaptive"][1], best["adaptive"][0],
                                                              best["fixed"][1], best["fixed"][0]),
                        ratio <= 0.5))
    else:
        targets.append(("%s: adaptive reaches 1e-6 in <= half the time of the cheapest fixed h" % name,
                        "not reached by %s" % " and ".join(m for m in ("fixed", "adaptive") if m not in best),
                        False))


study("cases/benchmarks/flexible_slider_crank.yaml", "flexible_slider_crank", 8 / 150 / 8000,
      [1e-7, 1e-8, 1e-9, 1e-10], [1, 0.5, 0.25, 0.125])
study("cases/benchmarks/spin_up_beam.yaml", "spin_up_beam", 1e-3,
      [1e-6, 1e-7, 1e-8, 1e-9], [1, 0.5, 0.25, 0.125])

# ---- 6. work-precision plots ----------------------------------------------------------
w("### Work-precision (`ancf bench`)")
w("")
for case, name in (("cases/benchmarks/flexible_slider_crank.yaml", "flexible_slider_crank"),
                   ("cases/benchmarks/rigid_double_pendulum.yaml", "rigid_double_pendulum")):
    d = os.path.join(work, "bench_" + name)
    shutil.rmtree(d, ignore_errors=True)
    sh([ancf, "bench", os.path.join(src, case), "-o", d])
    for ext in ("svg", "png"):
        if os.path.exists(os.path.join(d, "bench." + ext)):
            shutil.copy(os.path.join(d, "bench." + ext), os.path.join(src, "docs", "bench", "perf_" + name + "." + ext))
    note = open(os.path.join(d, "bench.md")).read().split("\n")[2]
    w("%s: %s" % (name, note))
    w("")
    w("![work-precision: %s](bench/perf_%s.png)" % (name, name))
    w("")

# ---- the targets' table --------------------------------------------------------------
T = ["### Targets (benchmarks, never tests)", "",
     "| target | measured | met |", "| --- | --- | --- |"]
for a, b, ok in targets:
    T.append("| %s | %s | %s |" % (a, b, "yes" if ok else "**no**"))
T.append("")
T.append(open(os.path.join(src, "tools", "stepping-targets-notes.md")).read())
open(os.path.join(work, "stepping_targets.md"), "w").write("\n".join(T + L) + "\n")
print("stepping targets written", file=sys.stderr)
