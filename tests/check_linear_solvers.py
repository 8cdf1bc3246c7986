#!/usr/bin/env python3
"""solver.linear_solver: klu, umfpack, cholmod and auto give the same answer.

The linear solver only computes Newton's increments; the converged state is
fixed by the residual and the stopping test. As in check_jacobian_options.py
(the bound is derived there): generalized-alpha stops when the position
increment is <= tolerance x element size L_e, the remaining error of a step
is below 2.4 tolerance L_e, and over N steps two runs may differ by at most
2 x 2.4 N tolerance L_e. Different factorizations only change the
increments by round-off, so this bound is generous.
Scene: the clamped plate of cases/peers/ on 4x4 shells (symmetric
iteration matrix: no multipliers), 20 steps of h = 1e-3.
Also:
  - auto picks cholmod for this plate (symmetric, >= 40 entries per
    column; umfpack, else klu, in builds without it) and summary.json's
    timings.linear_solver names each choice;
  - cholmod on a scene with a joint (the pinned cable: a saddle-point
    matrix) stops with exit 2 and a message naming cholmod;
  - cholmod with ida (whose matrix dG/dy + cj dG/dy' is not symmetric) is
    an input error (exit 2). The static solver's back ends are checked by the reference
    tests run with each of them (tests/CMakeLists.txt).
Usage: check_linear_solvers.py ANCF SOURCE_DIR OUT_DIR"""
import os, subprocess, sys
from checklib import finish, run_case

ancf, src, out = sys.argv[1:4]
fail = []
plate = os.path.join(src, "cases/peers/plate_gravity_16x16.yaml")
sets = ["parameters.n=4", "solver.t_end=0.02", "solver.output_interval=0.005"]
N = 20               # steps of h = 1e-3
tolerance = 1e-9     # generalized_alpha's default
L_e = 1.0 / 4        # element size
bound = 2 * 2.4 * N * tolerance * L_e


def run(name, *extra):
    return run_case(ancf, plate, out, name, sets + list(extra), fail)


def built_in(ls):
    """False if this build leaves the back end out (-DANCF_WITH_...=OFF):
    `ancf check` says so with exit 2."""
    r = subprocess.run([ancf, "check", plate, "--set", "solver.linear_solver=" + ls],
                       capture_output=True, text=True)
    if r.returncode == 2 and "not in this build" in r.stderr:
        print(f"{ls}: not in this build, skipped")
        return False
    return True


available = [ls for ls in ("klu", "umfpack", "cholmod") if built_in(ls)]
auto_choice = "cholmod" if "cholmod" in available else \
    "umfpack" if "umfpack" in available else "klu"
results = {}
for ls in available + ["auto"]:
    rows, summary = run(ls, "solver.linear_solver=" + ls)
    if rows is None:
        continue
    results[ls] = (rows, summary)
    named = summary["timings"]["linear_solver"]
    want = auto_choice if ls == "auto" else ls
    if named != want:
        fail.append(f"{ls}: timings.linear_solver is '{named}', want '{want}'")

ref = results.get("klu")
for ls, (rows, _) in results.items():
    if ls == "klu" or ref is None:
        continue
    if len(rows) != len(ref[0]):
        fail.append(f"{ls}: {len(rows)} output rows, klu {len(ref[0])}")
        continue
    diff = 0.0
    for ra, rk in zip(rows, ref[0]):
        for p in ("corner", "mid_edge"):
            for c in "xyz":
                diff = max(diff, abs(float(ra[f"{p}.{c}"]) - float(rk[f"{p}.{c}"])))
    print(f"max probe difference {ls} vs klu: {diff:.3e} m (bound {bound:.3e} m)")
    if not diff <= bound:
        fail.append(f"{ls}: probe difference {diff:.3e} > {bound:.3e}")

cable = os.path.join(src, "cases/peers/cable_pendulum_32.yaml")
r = None if "cholmod" not in available else subprocess.run([ancf, "run", cable, "-o", os.path.join(out, "cable_cholmod"),
                    "--quiet", "--set", "solver.t_end=0.001",
                    "--set", "solver.output_interval=0.0005",
                    "--set", "solver.linear_solver=cholmod"],
                   capture_output=True, text=True)
if r and (r.returncode != 2 or "cholmod" not in r.stderr or
          "multipliers" not in r.stderr):
    fail.append(f"cholmod with a joint: exit {r.returncode}, message "
                f"'{r.stderr.strip()}' (want exit 2 naming cholmod and the "
                f"multipliers)")
pend = os.path.join(src, "cases/benchmarks/flexible_pendulum.yaml")
r = subprocess.run([ancf, "check", pend, "--set", "solver.type=ida",
                    "--set", "solver.linear_solver=cholmod"],
                   capture_output=True, text=True)
want = "symmetric" if "cholmod" in available else "not in this build"
if r.returncode != 2 or want not in r.stderr:
    fail.append(f"cholmod with ida: exit {r.returncode}, message "
                f"'{r.stderr.strip()}' (want exit 2)")
finish(fail)
