#!/usr/bin/env python3
"""check_torque_loads.py ANCF SRC OUT - the torque load and point_force at
a material point against closed forms.

Torque pendulum (cases/mechanisms/torque_pendulum.yaml: a uniform rod,
I_O = m L^2/3 = 1/3 kg m^2, on a revolute joint about z, no gravity,
tau = 1 N m about z; Euler's equation about a fixed axis, e.g. Meriam &
Kraige, Engineering Mechanics: Dynamics, sec. 6/4: theta'' = tau / I_O,
theta = tau t^2 / (2 I_O), kinetic energy T = tau theta):
  1. in generalized-alpha and IDA, dead (frame: world) and follower
     (frame: body about the body-fixed z) torque: the angular acceleration
     at the start, 2 theta(t1) / t1^2 at the first output t1 = 0.01 s,
     within 1e-6 relative of tau / I_O (the exact theta is t^2 times a
     constant, so this quotient is exact at any t1; the integrators' errors
     at one output, h^2 ~ 1e-8, are far below it);
  2. work-energy over one turn: |T - tau theta| at every output up to the
     first past theta = 2 pi, within 1e-4 of tau 2 pi (index-3
     generalized-alpha's velocities drift by ~1e-4 of omega over the turn,
     measured 3e-5 in T; IDA's by its rtol);
  3. the follower torque's motion equals the dead one's (c stays z, so
     tau is the same): tips within 1e-8 m (Newton's tolerance: the
     iterations differ, the converged states agree to it);
  4. a force F = 1 N at the tip, normal to the rod and following it
     (point_force with follow: body) drives the same motion as tau = F L:
     tips within 1e-8 m of the torque run;
  5. the same force, dead (follow: world, along y): the start's angular
     acceleration F L / I_O within 1e-6 (its torque is F L cos theta,
     1 - 1e-8 at t1).

Cantilever under a force inside an element (tests/cases/
cantilever_point_in_element.yaml: point {body, element: 1, xi: [0.5]}, a
= 0.375 m of L = 1 m):
  6. the tip deflection against Euler-Bernoulli's P a^2 (3L - a)/(6 E I)
     (Roark, 7th ed., table 8.1 case 1a) within 1e-6 relative: cubic
     Hermite elements with the consistent load vector (w_j F at the
     point) give exact nodal deflections of a linear Euler-Bernoulli beam
     for any load between nodes (Tong, AIAA J 7, 1969), so what is left is
     the beam's geometric nonlinearity, (w/L)^2 ~ 4e-11, and Newton's
     tolerance.
"""
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from checklib import finish, run_case  # noqa: E402

ancf, src, out = sys.argv[1:4]
fail = []
CASE = os.path.join(src, "cases", "mechanisms", "torque_pendulum.yaml")
L, M, TAU = 1.0, 1.0, 1.0
I_O = M * L * L / 3.0
ALPHA = TAU / I_O


def angles(rows):
    """theta at each output from the tip (unwrapped), with t and T."""
    result, prev, turns = [], 0.0, 0.0
    for r in rows:
        a = math.atan2(float(r["tip.y"]), float(r["tip.x"]))
        if a < prev - math.pi:
            turns += 2.0 * math.pi
        prev = a
        result.append((float(r["t"]), a + turns, float(r["energy.kinetic"])))
    return result


def check_start(name, rows, alpha):
    t1, th1, _ = angles(rows)[1]
    rel = abs(2.0 * th1 / t1 ** 2 - alpha) / alpha
    print(f"{name}: theta''(0) = {2 * th1 / t1 ** 2:.10f} rad/s^2 against "
          f"{alpha:.10f}: {rel:.2e} relative (limit 1e-6)")
    if not rel <= 1e-6:
        fail.append(f"{name}: angular acceleration at the start off by "
                    f"{rel:.2e} relative")


def check_turn(name, rows, tau):
    worst, turned = 0.0, False
    for t, th, T in angles(rows):
        worst = max(worst, abs(T - tau * th) / (tau * 2.0 * math.pi))
        if th >= 2.0 * math.pi:
            turned = True
            print(f"{name}: one turn at t = {t:.2f} s (closed form "
                  f"{math.sqrt(4 * math.pi / ALPHA):.4f} s): T = {T:.8f} J, "
                  f"tau theta = {tau * th:.8f} J; max |T - tau theta| / "
                  f"(2 pi tau) = {worst:.2e} (limit 1e-4)")
            break
    if not turned:
        fail.append(f"{name}: the pendulum did not complete a turn")
    elif not worst <= 1e-4:
        fail.append(f"{name}: work-energy balance off by {worst:.2e}")


def tip_distance(a, b):
    return max(abs(float(x["tip." + c]) - float(y["tip." + c]))
               for x, y in zip(a, b) for c in "xyz")


runs = {}
for solver in ("generalized_alpha", "ida"):
    for frame in ("world", "body"):
        name = f"{solver}_{frame}"
        rows, _ = run_case(ancf, CASE, out, name,
                           [f"solver.type={solver}",
                            f"loads.0.frame={frame}"], fail)
        if rows:
            runs[name] = rows
            check_start(f"torque ({solver}, frame: {frame})", rows, ALPHA)
            check_turn(f"torque ({solver}, frame: {frame})", rows, TAU)
    a, b = runs.get(f"{solver}_world"), runs.get(f"{solver}_body")
    if a and b:
        d = tip_distance(a, b)
        print(f"{solver}: follower torque against dead torque: tips within "
              f"{d:.2e} m (limit 1e-8)")
        if not d <= 1e-8:
            fail.append(f"{solver}: follower and dead torque differ by {d:.2e} m")

follow, _ = run_case(ancf, CASE, out, "tip_force_follow",
                     ["parameters.tau=0", "parameters.F=1"], fail)
if follow and "generalized_alpha_world" in runs:
    check_start("tip force (follow: body)", follow, 1.0 * L / I_O)
    d = tip_distance(follow, runs["generalized_alpha_world"])
    print(f"tip force F = 1 N following the rod against tau = F L: tips "
          f"within {d:.2e} m (limit 1e-8)")
    if not d <= 1e-8:
        fail.append(f"tip force (follow: body) differs from the torque by "
                    f"{d:.2e} m")
dead, _ = run_case(ancf, CASE, out, "tip_force_dead",
                   ["parameters.tau=0", "parameters.F=1",
                    "loads.1.follow=world"], fail)
if dead:
    check_start("tip force (follow: world)", dead, 1.0 * L / I_O)

# ---- cantilever under a force inside an element -----------------------------
beam, _ = run_case(ancf, os.path.join(src, "tests", "cases",
                                      "cantilever_point_in_element.yaml"),
                   out, "cantilever_point_in_element", [], fail)
if beam:
    E, h, Lb, a = 2.1e11, 0.01, 1.0, 0.375
    I = h ** 4 / 12.0
    P = 1e-4 * E * I / Lb ** 2
    exact = P * a * a * (3 * Lb - a) / (6 * E * I)
    w = -float(beam[-1]["tip.uy"])
    rel = abs(w - exact) / exact
    print(f"cantilever, force at element 1, xi 0.5: tip deflection "
          f"{w:.9e} m against P a^2 (3L - a)/(6EI) = {exact:.9e} m: "
          f"{rel:.2e} relative (limit 1e-6)")
    if not rel <= 1e-6:
        fail.append(f"cantilever tip deflection off by {rel:.2e} relative")

finish(fail)
