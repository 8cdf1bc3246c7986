#!/usr/bin/env python3
"""solver.jacobian: analytic and finite_difference give the same answer.

The element Jacobian only steers Newton; the converged state is fixed by the
residual and the stopping test. Generalized-alpha stops when the position
increment is <= tolerance x element size L_e (docs/case-format.md), and with
the step's contraction (ratio < 0.7, generalized_alpha.c) the remaining error
of a step is below 0.7/(1 - 0.7) x tolerance x L_e < 2.4 tolerance L_e. Over
N steps of a stable integrator these add at most linearly, so the probe
positions of the two runs may differ by at most 2 x 2.4 N tolerance L_e
(both runs carry such an error). The finite-difference Jacobian itself is
~1e-10 relative (cbrt(eps) steps, engine/assembly.c), far inside Newton's
tolerance of Jacobian errors; test_assembly checks it against a global
difference quotient (tests/CMakeLists.txt).
Also: summary.json names the option and counts the element Jacobians, and
an unknown value is an input error (exit 2) naming the key.
Usage: check_jacobian_options.py ANCF SOURCE_DIR OUT_DIR"""
import os, subprocess, sys
from checklib import finish, run_case

ancf, src, out = sys.argv[1:4]
fail = []
case = os.path.join(src, "cases/peers/cable_pendulum_32.yaml")
sets = ["solver.t_end=0.01", "solver.output_interval=0.002"]
N = 100              # steps of h = 1e-4 to t = 0.01
tolerance = 1e-9     # generalized_alpha's default
L_e = 1.0 / 32       # element size
bound = 2 * 2.4 * N * tolerance * L_e


def run(name, *extra):
    return run_case(ancf, case, out, name, sets + list(extra), fail)


an, s_an = run("analytic", "solver.jacobian=analytic")
fd, s_fd = run("finite_difference", "solver.jacobian=finite_difference")
if an and fd:
    if len(an) != len(fd):
        fail.append(f"different numbers of outputs: {len(an)} vs {len(fd)}")
    diff = 0.0
    for ra, rf in zip(an, fd):
        for p in ("tip", "mid"):
            for c in "xyz":
                diff = max(diff, abs(float(ra[f"{p}.{c}"]) - float(rf[f"{p}.{c}"])))
    print(f"max probe difference analytic vs finite_difference: {diff:.3e} m "
          f"(bound {bound:.3e} m)")
    if not diff <= bound:
        fail.append(f"probe difference {diff:.3e} > {bound:.3e}")
    if s_an["timings"]["jacobian"] != "analytic" or \
       s_fd["timings"]["jacobian"] != "finite_difference":
        fail.append("summary.json timings.jacobian does not name the option")
    if not s_fd["timings"]["element_jacobians"]["calls"] > 0:
        fail.append("finite_difference run evaluated no element Jacobians")

r = subprocess.run([ancf, "check", case, "--set", "solver.jacobian=numerical"],
                   capture_output=True, text=True)
if r.returncode != 2 or "solver.jacobian" not in r.stderr:
    fail.append(f"solver.jacobian=numerical: exit {r.returncode}, "
                f"message '{r.stderr.strip()}' (want exit 2 naming the key)")
finish(fail)
