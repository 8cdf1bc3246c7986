#!/usr/bin/env python3
"""Joint axes at any finite scale, and the message of a static solve of a
rigid mechanism.

1. A rigid double pendulum whose shoulder's revolute axis is [0, 1, 0],
   [0, 1e300, 0] or [0, 1e-300, 0] (the same direction): all three run
   (exit 0) and give the same tip trajectory (the axis is normalised by
   its largest component; before, |n|^2 overflowed to a zero axis and the
   joint was called redundant, or underflowed and the axis was refused as
   zero). The same for a motor about [0, 1e300, 0] driving the shoulder,
   and a prismatic slider along [1e300, 0, 0].
2. The same pendulum with initial_state: static, and with solver.type:
   static: a mechanism has no static equilibrium under gravity (exit 1),
   and the message explains a rigid body's free rotation, not a beam's
   torsion (the scene has no beam).
Usage: check_joint_axes_rigid_static.py ANCF OUT_DIR"""
import os, subprocess, sys
from checklib import finish, run_case

ancf, out = sys.argv[1:3]
os.makedirs(out, exist_ok=True)
fail = []

PENDULUM = """case: axes
bodies:
  - {name: upper, type: rigid_body, mass: 1, center_of_mass: [0.5, 0, 0],
     inertia: [1e-4, 0.0833, 0.0833], origin: [0, 0, 0]}
  - {name: lower, type: rigid_body, mass: 1, center_of_mass: [0.5, 0, 0],
     inertia: [1e-4, 0.0833, 0.0833], origin: [1, 0, 0]}
joints:
  - {type: revolute, name: shoulder, at: {body: upper, local: [0, 0, 0]},
     to: ground, axis: AXIS}
  - {type: revolute, name: elbow, at: {body: lower, local: [0, 0, 0]},
     to: {body: upper, local: [1, 0, 0]}, axis: [0, 1, 0]}
EXTRA
loads:
  - {type: gravity, value: [0, 0, -9.81], ramp: constant}
INITIAL
solver: {type: generalized_alpha, t_end: 0.2, output_interval: 0.05,
         generalized_alpha: {h: 1e-3, rho_inf: 0.9}}
output: {vtk: false}
probes:
  tip: {body: lower, local: [1, 0, 0]}
"""
MOTOR = ("  - {type: motor, name: drive, at: {body: upper, local: [0, 0, 0]},\n"
         "     to: ground, axis: MAXIS, angle: 2, ramp: {spin_up: 0.1}}")
SLIDER = """case: slider
bodies:
  - {name: block, type: rigid_body, mass: 1, inertia: [1, 1, 1],
     origin: [0, 0, 0]}
joints:
  - {type: prismatic, name: rail, at: {body: block, local: [0, 0, 0]},
     to: ground, axis: AXIS}
loads:
  - {type: gravity, value: [3, 0, -9.81], ramp: constant}
solver: {type: generalized_alpha, t_end: 0.2, output_interval: 0.05,
         generalized_alpha: {h: 1e-3, rho_inf: 0.9}}
output: {vtk: false}
probes:
  tip: {body: block, local: [0, 0, 0]}
"""


def write(name, text):
    path = os.path.join(out, name + ".yaml")
    with open(path, "w") as f:
        f.write(text)
    return path


def pendulum(axis, extra="", initial="", maxis="[0, 0, 1]"):
    return (PENDULUM.replace("AXIS", axis).replace("EXTRA", extra)
            .replace("INITIAL", initial).replace("MAXIS", maxis))


def same_tips(label, variants):
    """Runs each (name, text); all must give the first one's tip rows."""
    ref = None
    for name, text in variants:
        rows, _ = run_case(ancf, write(name, text), out, name, [], fail)
        if rows is None:
            continue
        tips = [[float(r["tip." + c]) for c in "xyz"] for r in rows]
        if ref is None:
            ref = tips
            moved = max(abs(t[0] - tips[0][0]) for t in tips)
            if moved < 1e-3:
                fail.append(f"{label}: {name} does not move ({moved:g} m)")
        elif len(tips) != len(ref) or any(
                abs(a - b) > 1e-9 for ta, tb in zip(tips, ref)
                for a, b in zip(ta, tb)):
            fail.append(f"{label}: {name} differs from {variants[0][0]}")
    print(f"{label}: {len(variants)} axis scales, same tip rows")


same_tips("revolute", [(f"revolute_{k}", pendulum(a)) for k, a in
                       (("unit", "[0, 1, 0]"), ("huge", "[0, 1e300, 0]"),
                        ("tiny", "[0, 1e-300, 0]"))])
same_tips("motor", [(f"motor_{k}", pendulum("[0, 1, 0]", MOTOR, maxis=a))
                    for k, a in (("unit", "[0, 1, 0]"), ("huge", "[0, 1e300, 0]"),
                                 ("tiny", "[0, 1e-300, 0]"))])
same_tips("prismatic", [(f"prismatic_{k}", SLIDER.replace("AXIS", a)) for k, a in
                        (("unit", "[1, 0, 0]"), ("huge", "[1e300, 0, 0]"),
                         ("tiny", "[1e-300, 0, 0]"))])

initial_static = write("rigid_initial_static", pendulum(
    "[0, 1, 0]", initial="initial_state:\n  static: {steps: 5}"))
dynamic = write("rigid_dynamic", pendulum("[0, 1, 0]"))
for name, static_case, sets in (
        ("initial_state_static", initial_static, []),
        ("solver_static", dynamic, ["--set", "solver.type=static"])):
    d = os.path.join(out, name)
    r = subprocess.run([ancf, "run", static_case, "-o", d, "--quiet"] + sets,
                       capture_output=True, text=True)
    if r.returncode != 1:
        fail.append(f"{name}: exit {r.returncode}, expected 1: {r.stderr}")
    if "beam" in r.stderr or "torsional" in r.stderr:
        fail.append(f"{name}: a scene without a beam, but: {r.stderr.strip()}")
    for w in ("rigid bodies only", "free", "motor"):
        if w not in r.stderr:
            fail.append(f"{name}: message lacks '{w}': {r.stderr.strip()}")
    print(f"{name}: exit {r.returncode}: {r.stderr.strip()[:160]}...")
finish(fail)
