#!/usr/bin/env python3
"""make_double_pendulum_reference.py - writes
tests/reference/rigid_double_pendulum_exact.csv: the elbow and tip of the
rigid double pendulum of cases/benchmarks/rigid_double_pendulum.yaml at its
output times (0 ... 2 s every 0.01 s), from the minimal-coordinate equations
of motion of tests/rigid_mechanisms_reference.py (Lagrange's equations in the
two angles, Greenwood, Principles of Dynamics, 2nd ed., 1988, sec. 6.2;
classical Runge-Kutta at h = 2.5e-4 s and h/2, the h/2 solution written, its
error estimated from the two). No ancf code is involved. The table is the
case's bench.reference: `ancf bench` measures every run's error against it
(docs/benchmarks.md).

Usage: tools/make_double_pendulum_reference.py [OUT.csv]"""
import os
import sys

here = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(here, "..", "tests"))
from rigid_mechanisms_reference import double_pendulum  # noqa: E402

out = sys.argv[1] if len(sys.argv) > 1 else os.path.join(
    here, "..", "tests", "reference", "rigid_double_pendulum_exact.csv")
times = [0.01 * k for k in range(1, 201)]
ref, err = double_pendulum(times)
with open(out, "w") as f:
    f.write("# The rigid double pendulum (cases/benchmarks/rigid_double_pendulum.yaml):\n")
    f.write("# elbow and tip positions (m) at the case's output times, from the\n")
    f.write("# minimal-coordinate equations of motion (two angles; Lagrange, Greenwood,\n")
    f.write("# Principles of Dynamics, 2nd ed., 1988, sec. 6.2) integrated by the classical\n")
    f.write("# Runge-Kutta method at h = 1.25e-4 s, checked against h = 2.5e-4 s.\n")
    f.write("# Written by tools/make_double_pendulum_reference.py\n")
    f.write(f"# estimated_error: {err:.3g}\n")
    f.write("t,elbow.x,elbow.y,elbow.z,tip.x,tip.y,tip.z\n")
    f.write("0,1,0,0,2,0,0\n")
    for t in times:
        e, tip = ref[round(t, 10)]
        f.write("%.10g,%.15g,%.15g,%.15g,%.15g,%.15g,%.15g\n"
                % (t, e[0], e[1], e[2], tip[0], tip[1], tip[2]))
print(f"{out}: {len(times) + 1} rows, estimated error {err:.3g} m")
