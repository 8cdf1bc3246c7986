#!/bin/sh
# tools/make-performance-doc.sh [BUILD_DIR] [WORK_DIR] [BASELINE_ANCF]
#
# Regenerates docs/performance.md and docs/bench/performance_scaling.{svg,png}
# (issue 7: the peer problems of Project Chrono's ANCF benchmarks): timing
# runs of cases/peers/*.yaml, `ancf bench --kernels` for the per-element
# costs, KLU, UMFPACK and CHOLMOD, the scaling series (per-step time against
# elements, log-log, fitted exponents), and the converged references by
# step and mesh refinement. Every run holds /tmp/ancf-heavy.lock (the
# machine is shared; ANCF_HEAVY_LOCK overrides the path); timings are the
# fastest of REPEATS runs (default 3). Needs python3 and gnuplot.
# The first section, the time-stepping driver's targets, comes from
# tools/stepping-targets.py (BASELINE_ANCF: a build of bc15ff5, for the
# speed-ups; without it they are not measured).
# About 20 minutes on the 2-core machine of docs/performance.md.
set -eu
SRC=$(cd "$(dirname "$0")/.." && pwd)
BUILD=${1:-$SRC/build}
WORK=${2:-$SRC/out/performance}
REPEATS=${REPEATS:-3}
LOCK=${ANCF_HEAVY_LOCK:-/tmp/ancf-heavy.lock}
mkdir -p "$WORK" "$SRC/docs/bench"
python3 "$SRC/tools/stepping-targets.py" "$BUILD/ancf" "$SRC" "$WORK" "$REPEATS" "$LOCK" "${3:-}"
exec python3 - "$BUILD/ancf" "$SRC" "$WORK" "$REPEATS" "$LOCK" <<'PY'
import json, math, os, platform, subprocess, sys, time

ancf, src, work, repeats, lock = sys.argv[1:6]
repeats = int(repeats)
peers = os.path.join(src, "cases", "peers")


def sh(args):
    if os.path.exists("/usr/bin/flock"):
        args = ["flock", lock] + args
    r = subprocess.run(args, capture_output=True, text=True)
    if r.returncode != 0:
        sys.exit("failed: %s\n%s" % (" ".join(args), r.stderr))
    return r.stdout


def run(case, name, sets=(), n=1):
    """Runs case n times; returns the summary of the fastest run."""
    best = None
    for i in range(n):
        d = os.path.join(work, name)
        args = [ancf, "run", os.path.join(peers, case), "-o", d, "--quiet"]
        for s in sets:
            args += ["--set", s]
        sh(args)
        s = json.load(open(os.path.join(d, "summary.json")))
        if best is None or s["wall_seconds"] < best["wall_seconds"]:
            best = s
    print("%-34s %8.3f ms/step" % (name, best["timings"]["ms_per_step"]),
          file=sys.stderr)
    return best


def kernels(case, sets=()):
    args = [ancf, "bench", "--kernels", os.path.join(peers, case)]
    for s in sets:
        args += ["--set", s]
    return json.loads(sh(args))


def probe(s, name):
    p = s["probes"][name]
    return (p["x"], p["y"], p["z"])


def dist(a, b):
    return math.sqrt(sum((x - y) ** 2 for x, y in zip(a, b)))


def fit(xs, ys):
    lx = [math.log(x) for x in xs]
    ly = [math.log(y) for y in ys]
    mx, my = sum(lx) / len(lx), sum(ly) / len(ly)
    return sum((a - mx) * (b - my) for a, b in zip(lx, ly)) / \
        sum((a - mx) ** 2 for a in lx)


def g(v, f="%.3g"):
    return "n/a" if v is None else f % v


cables = [32, 128, 512]
plates = [16, 32]
chrono = {  # issue 7 (Chrono 10.0-dev, HHT, SparseLU, Jacobian every step)
    "cable_pendulum_32": ("0.392", "n/a", "0.48", "4.1 (FD)"),
    "cable_pendulum_128": ("1.48", "n/a", "0.43", "4.1 (FD)"),
    "cable_pendulum_512": ("6.08", "3.0-3.2", "0.42", "4.1 (FD)"),
    "plate_gravity_16x16": ("29.0", "5-7", "6.0", "11.1"),
    "plate_gravity_32x32": ("232", "n/a", "6.4", "11.9"),
}
names = ["cable_pendulum_%d" % n for n in cables] + \
        ["plate_gravity_%dx%d" % (n, n) for n in plates]

# ---- 1. timing runs, kernels, Jacobian every iteration ---------------------
timing, kern, every = {}, {}, {}
for nm in names:
    timing[nm] = run(nm + ".yaml", nm, n=repeats)
    kern[nm] = kernels(nm + ".yaml")
for nm in names[:4]:  # the 32x32 plate would refactor ~400 times (minutes)
    every[nm] = run(nm + ".yaml", nm + "_every", ["solver.jacobian_reuse=false"],
                    n=1)

# ---- 2. KLU, UMFPACK and CHOLMOD --------------------------------------------
# (CHOLMOD needs a symmetric iteration matrix: not the pinned cable, whose
# spherical joint borders it with multipliers)
lin = {}
for nm in ["cable_pendulum_512", "plate_gravity_16x16", "plate_gravity_32x32"]:
    kinds = ("klu", "umfpack") if nm.startswith("cable") else \
        ("klu", "umfpack", "cholmod")
    lin[nm] = {ls: run(nm + ".yaml", nm + "_" + ls,
                       ["solver.linear_solver=" + ls], n=repeats)
               for ls in kinds}

# ---- 3. scaling series ------------------------------------------------------
shell_n = [4, 8, 16, 24, 32]
beam_n = [32, 64, 128, 256, 512]
shell_ms, beam_ms, shell_fill, shell_solve = [], [], [], []
for n in shell_n:
    s = run("plate_gravity_16x16.yaml", "scale_plate_%d" % n,
            ["parameters.n=%d" % n], n=repeats)
    shell_ms.append(s["timings"]["ms_per_step"])
    shell_fill.append(s["timings"]["factor_entries"])
    sv = s["timings"]["solves"]
    shell_solve.append(1e3 * sv["seconds"] / max(1, sv["calls"]))
for n in beam_n:
    s = run("cable_pendulum_32.yaml", "scale_cable_%d" % n,
            ["bodies.0.elements=%d" % n], n=repeats)
    beam_ms.append(s["timings"]["ms_per_step"])
shell_el = [n * n for n in shell_n]
p_shell, p_beam = fit(shell_el, shell_ms), fit(beam_n, beam_ms)
p_fill, p_solve = fit(shell_el, shell_fill), fit(shell_el, shell_solve)
dat = os.path.join(work, "scaling.dat")
with open(dat, "w") as f:
    f.write("# elements ms_per_step (shell block, then beam block)\n")
    for e, t in zip(shell_el, shell_ms):
        f.write("%d %.6g\n" % (e, t))
    f.write("\n\n")
    for e, t in zip(beam_n, beam_ms):
        f.write("%d %.6g\n" % (e, t))
for term, ext in (("svg size 720,480", "svg"), ("pngcairo size 720,480", "png")):
    out = os.path.join(src, "docs", "bench", "performance_scaling." + ext)
    gp = """set terminal %s
set output '%s'
set logscale xy
set grid
set key right bottom
set xlabel 'elements'
set ylabel 'ms per step (generalized-alpha, wall clock)'
set title 'ancf per-step time (cases/peers)'
plot '%s' index 0 with linespoints pt 7 title 'thin shell, plate under gravity (exponent %.2f)', \\
     '%s' index 1 with linespoints pt 5 title 'beam, cable pendulum (exponent %.2f)'
""" % (term, out, dat, p_shell, dat, p_beam)
    subprocess.run(["gnuplot"], input=gp, text=True, check=True)

# ---- 4. references by refinement -------------------------------------------
acc = {}
for n in cables:
    nm = "cable_pendulum_%d" % n
    q = [probe(timing[nm], "tip")]
    for k, h in ((2, 5e-5), (4, 2.5e-5)):
        q.append(probe(run(nm + ".yaml", "%s_h%d" % (nm, k),
                           ["solver.generalized_alpha.h=%g" % h]), "tip"))
    ref = tuple(c + (c - b) / 3 for b, c in zip(q[1], q[2]))  # Richardson, p=2
    acc[nm] = dict(ref=ref, ref_err=dist(q[2], q[1]) / 3, err=dist(q[0], ref),
                   q=q)
for n in plates:
    nm = "plate_gravity_%dx%d" % (n, n)
    q = [probe(timing[nm], "corner")]
    for k, h in ((2, 5e-4), (4, 2.5e-4)):
        q.append(probe(run(nm + ".yaml", "%s_h%d" % (nm, k),
                           ["solver.generalized_alpha.h=%g" % h]), "corner"))
    ref = tuple(c + (c - b) / 3 for b, c in zip(q[1], q[2]))
    acc[nm] = dict(ref=ref, ref_err=dist(q[2], q[1]) / 3, err=dist(q[0], ref),
                   q=q)
# mesh: 64x64 at h = 1e-3 with the 32x32 plate's step correction
p64 = probe(run("plate_gravity_32x32.yaml", "plate_gravity_64x64",
                ["parameters.n=64"]), "corner")
a32 = acc["plate_gravity_32x32"]
step_corr = tuple(r - q0 for r, q0 in zip(a32["ref"], a32["q"][0]))
ref64 = tuple(p + c for p, c in zip(p64, step_corr))
mesh_err32 = dist(a32["ref"], ref64)
mesh_err16 = dist(acc["plate_gravity_16x16"]["ref"], ref64)
order_mesh = math.log(mesh_err16 / mesh_err32, 2) if mesh_err32 > 0 else None
# the 512-element cable's reference as the mesh reference of the cables
c512 = acc["cable_pendulum_512"]["ref"]
# statics under the full weight (load ramped in 10 steps): mesh convergence
# of the same plate without time stepping
stat = {}
for n in (8, 16, 32):
    s = run("plate_gravity_16x16.yaml", "static_plate_%d" % n,
            ["parameters.n=%d" % n, "solver.type=static", "solver.steps=10",
             "loads.0.ramp=linear"])
    stat[n] = probe(s, "corner")
st_d = {n: dist(stat[n], stat[32]) for n in (8, 16)}
st_order = math.log(st_d[8] / st_d[16], 2) - 0 if st_d[16] > 0 else None

# ---- 5. write docs/performance.md ------------------------------------------
cpu = "unknown"
try:
    for l in open("/proc/cpuinfo"):
        if l.startswith("model name"):
            cpu = l.split(":", 1)[1].strip()
            break
except OSError:
    pass
L = []
w = L.append
w("# Performance: the time-stepping driver, and Project Chrono's ANCF benchmarks")
w("")
w("Regenerated by `tools/make-performance-doc.sh` on %s; machine: %d cores, %s;"
  % (time.strftime("%Y-%m-%d"), os.cpu_count() or 0, cpu))
w("every run under `flock /tmp/ancf-heavy.lock`, the fastest of %d"
  " runs (the machine is shared with other jobs that do not take the lock, so"
  " single timings scatter by up to 2x; the instruction counts quoted below"
  " are from callgrind and do not). Wall-clock ms per step = the run's"
  " `wall_seconds` / steps, set-up (pattern, symbolic analysis, initial"
  " values) included." % repeats)
w("")
w("## The time-stepping driver: targets and measurements")
w("")
w(open(os.path.join(work, "stepping_targets.md")).read())
w("## Project Chrono's ANCF benchmarks")
w("")
w("The problems (cases/peers/, data from issue 7): the cable pendulum (L = 1 m,"
  " pinned, v_z = -4 x, g along -y; E = 1.6e6 Pa, rho = 320 kg/m^3,"
  " d = 10 sqrt(1e-6/pi) m) with 32/128/512 of our beams, 0.05 s at"
  " h = 1e-4; the plate 1 m x 1 m x 0.01 m clamped along x = 0 under gravity"
  " (E = 2.1e8 Pa, nu = 0.3, rho = 500 kg/m^3) with 16x16/32x32 of our thin"
  " shells, 0.1 s at h = 1e-3. Generalized-alpha with rho_inf = 2/3, the"
  " member of the family equivalent to Chrono's HHT alpha = -0.2. Our shell"
  " is not Chrono's ChElementShellANCF_3423: it is gradient-deficient (r, r_x,"
  " r_y per node: 9 coordinates, 36 per element, 9504 dofs on 32x32) with"
  " Kirchhoff-Love kinematics, where 3423 carries r and the transverse"
  " gradient r_z (6 per node, 24 per element, 6336 dofs) with thickness"
  " integration; our beam has the kinematics of ChElementCableANCF.")
w("")
w("## ancf next to Chrono")
w("")
w("Chrono: issue 7 (Chrono 10.0-dev, Release, -march=native, HHT alpha = -0.2,"
  " SparseLU with a locked pattern, Jacobian every step, 1 thread, a 2-core"
  " machine). ancf: generalized-alpha with its default Jacobian reuse (the"
  " factorization is kept across iterations and steps while each correction"
  " is below 0.5 of the one before) and the default `solver.linear_solver: auto`"
  " (KLU for the cables, CHOLMOD on OpenBLAS with one BLAS thread for the"
  " plates), the element loops on `solver.threads` (2 here); the column"
  " 'every iteration' is the"
  " same run with `solver.jacobian_reuse: false` (a new Jacobian and"
  " factorization at every Newton iteration, more than Chrono's every step)."
  " Force / Jacobian us per element call: `ancf bench --kernels` (element"
  " loop of the assembly with gather and scatter, fastest of 7 batches at a"
  " perturbed reference state); in-run: summary.json's"
  " `timings.us_per_element_*` of the timing run.")
w("")
w("| problem | dofs | Chrono ms/step | ancf ms/step | ancf ms/step, Jacobian every iteration | Chrono Newton it/step | ancf Newton it/step | ancf Jacobians/step | Chrono force / Jacobian us | ancf force / Jacobian us (bench) | ancf in-run force / Jacobian us | ancf FD Jacobian us | FD / analytic | peak memory MB |")
w("| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |")
for nm in names:
    s, t, k = timing[nm], timing[nm]["timings"], kern[nm]
    c = chrono[nm]
    ev = every.get(nm)
    w("| %s | %d | %s | %.3g | %s | %s | %.2f | %.3f | %s / %s | %.3g / %.3g | %.3g / %.3g | %.3g | %.1f | %.0f |" % (
        nm, s["dofs"], c[0], t["ms_per_step"],
        g(ev["timings"]["ms_per_step"]) if ev else "not run (minutes)",
        c[1], t["newton_iterations_per_step"], t["jacobians_per_step"],
        c[2], c[3], k["us_per_element_force"], k["us_per_element_jacobian"],
        t["us_per_element_force"], t["us_per_element_jacobian"],
        k["us_per_element_jacobian_fd"], k["fd_over_analytic"],
        t["peak_resident_mb"]))
w("")
w("Where the time of a step goes (timing runs, seconds over the run):")
w("")
w("| problem | steps | residual assembly | Jacobian assembly | symbolic | numeric factorizations (count) | solves (count) | other |")
w("| --- | --- | --- | --- | --- | --- | --- | --- |")
for nm in names:
    s, t = timing[nm], timing[nm]["timings"]
    w("| %s | %d | %.3g | %.3g | %.3g | %.3g (%d) | %.3g (%d) | %.3g |" % (
        nm, s["steps"], t["residual_assembly"]["seconds"],
        t["jacobian_assembly"]["seconds"], t["factorization_symbolic"]["seconds"],
        t["factorization_numeric"]["seconds"], t["factorization_numeric"]["calls"],
        t["solves"]["seconds"], t["solves"]["calls"], t["other_seconds"]))
w("")
w("'other': the rest of the wall time (mass and pattern set-up, M a and"
  " Phi products, constraint evaluation, monitors and output).")
w("")
w("## Accuracy: converged references")
w("")
w("Each reference comes from a refinement study, never from the timing run"
  " itself. Time: the same mesh at h/2 and h/4; generalized-alpha is second"
  " order in positions (Arnold & Bruls 2007), so the Richardson value"
  " q* = q(h/4) + (q(h/4) - q(h/2))/3 is the reference and |q(h/4) - q(h/2)|/3"
  " its estimated error. Mesh: the plate on 64x64 shells at h = 1e-3 plus the"
  " step correction measured on 32x32 (q*_32 - q_32(h)); the cables against"
  " the 512-element reference. Probe: cable tip (x, y, z) at t = 0.05 s; plate"
  " corner (1, 0, 0) at t = 0.1 s.")
w("")
w("| problem | timing run probe (m) | step-converged reference (m) | its estimated error (m) | timing run error vs it (m) | mesh error of the reference (m) |")
w("| --- | --- | --- | --- | --- | --- |")
for nm in names:
    a = acc[nm]
    if nm.startswith("cable"):
        me = dist(a["ref"], c512) if nm != "cable_pendulum_512" else None
        mes = g(me, "%.2e") if me is not None else "(the mesh reference)"
    else:
        me = mesh_err16 if "16x16" in nm else mesh_err32
        mes = "%.2e (vs 64x64)" % me
    w("| %s | (%.9f, %.9f, %.9f) | (%.9f, %.9f, %.9f) | %.1e | %.2e | %s |" % (
        nm, *a["q"][0], *a["ref"], a["ref_err"], a["err"], mes))
w("")
w("Plate mesh convergence: the corner of the 16x16 and 32x32 references lies"
  " %.2e m and %.2e m from the 64x64 one (observed order %s). Static check"
  " (the same plate under its full weight, load ramped in 10 increments,"
  " KINSOL): corner deflection z = %.6f m (8x8), %.6f m (16x16), %.6f m"
  " (32x32); the 8x8 and 16x16 lie %.2e m and %.2e m from 32x32 (observed"
  " order %s). The static deflection is large (~0.3 m, a third of the span:"
  " geometrically nonlinear), so it checks the mesh convergence of the"
  " element, not a closed form." % (
      mesh_err16, mesh_err32, g(order_mesh, "%.2f"), stat[8][2], stat[16][2],
      stat[32][2], st_d[8], st_d[16], g(st_order, "%.2f")))
w("")
w("## KLU, UMFPACK and CHOLMOD")
w("")
w("`solver.linear_solver` (docs/case-format.md) on the same runs (CHOLMOD:"
  " supernodal Cholesky, for symmetric iteration matrices only, so not on"
  " the jointed cable):")
w("")
w("| problem | solver | ms/step | numeric factorization s (count) | solves s (count) | peak MB |")
w("| --- | --- | --- | --- | --- | --- |")
for nm, d in lin.items():
    for ls, r in d.items():
        t = r["timings"]
        w("| %s | %s | %.3g | %.3g (%d) | %.3g (%d) | %.0f |" % (
            nm, ls, t["ms_per_step"],
            t["factorization_numeric"]["seconds"],
            t["factorization_numeric"]["calls"],
            t["solves"]["seconds"], t["solves"]["calls"],
            t["peak_resident_mb"]))
w("")
w("@@LINEAR_NOTES@@")
w("")
w("## Scaling")
w("")
w("![per-step time against elements](bench/performance_scaling.png)")
w("")
w("| shells (plate) | %s |" % " | ".join("%dx%d = %d" % (n, n, n * n) for n in shell_n))
w("| --- |%s" % (" --- |" * len(shell_n)))
w("| ms/step | %s |" % " | ".join("%.3g" % t for t in shell_ms))
w("")
w("| beams (cable) | %s |" % " | ".join(str(n) for n in beam_n))
w("| --- |%s" % (" --- |" * len(beam_n)))
w("| ms/step | %s |" % " | ".join("%.3g" % t for t in beam_ms))
w("")
w("Fitted exponents (least squares of log ms/step against log elements):"
  " shells %d..%d: **%.2f**; beams %d..%d: **%.2f**." % (
      shell_el[0], shell_el[-1], p_shell, beam_n[0], beam_n[-1], p_beam))
w("")
w("What a plate step cannot avoid: every Newton iteration solves with the kept"
  " factorization, which reads all its entries (summary.json"
  " `timings.factor_entries`, the same runs):")
w("")
w("| shells (plate) | %s |" % " | ".join("%d" % e for e in shell_el))
w("| --- |%s" % (" --- |" * len(shell_n)))
w("| factor entries | %s |" % " | ".join("%.3g" % v for v in shell_fill))
w("| ms per solve | %s |" % " | ".join("%.3g" % v for v in shell_solve))
w("")
w("Fitted exponents: factor entries **%.2f**, time per solve **%.2f**." % (
    p_fill, p_solve))
w("")
w("## Targets of issue 7, the peer comparison (benchmarks, never tests)")
w("")
t512 = timing["cable_pendulum_512"]["timings"]
k512 = kern["cable_pendulum_512"]
targets = [
    ("cable 512, GA h = 1e-4: <= 2.0 ms/step", "%.3g" % t512["ms_per_step"],
     t512["ms_per_step"] <= 2.0),
    ("beam analytic Jacobian <= 1.5 us/element/call", "%.3g" % k512["us_per_element_jacobian"],
     k512["us_per_element_jacobian"] <= 1.5),
    ("beam force <= 0.45 us/element/call", "%.3g" % k512["us_per_element_force"],
     k512["us_per_element_force"] <= 0.45),
    ("plate 32x32 h = 1e-3: <= 100 ms/step", "%.3g" % timing["plate_gravity_32x32"]["timings"]["ms_per_step"],
     timing["plate_gravity_32x32"]["timings"]["ms_per_step"] <= 100),
    ("plate 16x16: <= 12 ms/step", "%.3g" % timing["plate_gravity_16x16"]["timings"]["ms_per_step"],
     timing["plate_gravity_16x16"]["timings"]["ms_per_step"] <= 12),
    ("shell exponent 16..1024 elements <= 1.15", "%.2f" % p_shell, p_shell <= 1.15),
    ("beam exponent 32..512 elements <= 1.15", "%.2f" % p_beam, p_beam <= 1.15),
    ("analytic Jacobian >= 10x faster than FD (beam)", "%.1fx" % k512["fd_over_analytic"],
     k512["fd_over_analytic"] >= 10),
    ("analytic Jacobian >= 10x faster than FD (shell)", "%.1fx" % kern["plate_gravity_32x32"]["fd_over_analytic"],
     kern["plate_gravity_32x32"]["fd_over_analytic"] >= 10),
    ("plate 32x32 peak memory < 150 MB", "%.0f MB" % timing["plate_gravity_32x32"]["timings"]["peak_resident_mb"],
     timing["plate_gravity_32x32"]["timings"]["peak_resident_mb"] < 150),
]
w("| target | measured | met |")
w("| --- | --- | --- |")
for a, b, ok in targets:
    w("| %s | %s | %s |" % (a, b, "yes" if ok else "**no**"))
w("")
w("@@NOTES@@")
text = "\n".join(L) + "\n"
notes_path = os.path.join(src, "tools", "performance-notes.md")
notes = open(notes_path).read() if os.path.exists(notes_path) else ""
parts = notes.split("@@LINEAR_NOTES@@\n")
lin_notes = parts[1].strip() if len(parts) > 1 else ""
text = text.replace("@@LINEAR_NOTES@@", lin_notes)
text = text.replace("@@NOTES@@", parts[0].strip())
open(os.path.join(src, "docs", "performance.md"), "w").write(text)
json.dump(dict(timing=timing, kernels=kern, every=every, scaling=dict(
    shell=list(zip(shell_el, shell_ms)), beam=list(zip(beam_n, beam_ms)),
    p_shell=p_shell, p_beam=p_beam)), open(os.path.join(work, "all.json"), "w"),
    indent=1)
print("docs/performance.md written", file=sys.stderr)
PY
