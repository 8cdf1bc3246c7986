#!/usr/bin/env python3
"""A flexible arm under a PD controller on its hub torque
(cases/mechanisms/flexible_arm.yaml: a rigid hub on a revolute joint, an
ANCF beam welded to it).

The controller tau = Kp (theta_ref - theta) - Kd omega acts on the hub
through ancf.Simulation.add_torque; theta and omega come from the hub's
frame a = (cos theta, sin theta, 0) in q and its rate in v:
theta = atan2(a_y, a_x), omega = a_x a_y' - a_y a_x'. The gains place the
rigid arm's closed loop J theta'' + Kd theta' + Kp theta = Kp theta_ref
(J = 0.1 kg m^2, the arm's inertia about the axis) at omega_n = 2 rad/s
and damping ratio zeta = 0.7: Kp = J omega_n^2, Kd = 2 zeta omega_n J.
Along the motion V = T + U + Kp (theta_ref - theta)^2 / 2 (kinetic, strain
and the controller's spring energy) has dV/dt = -Kd omega^2 <= 0: the
controller dissipates, the tip's vibration decays.

    /usr/bin/python3 examples/flexible_arm.py [theta_ref]

Prints the hub angle, the tip's deflection from the hub's line and V at
each second.
"""
import math
import os
import sys

import numpy as np

import ancf

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
CASE = os.path.join(ROOT, "cases", "mechanisms", "flexible_arm.yaml")
J = 0.01 + 2700 * 1e-4 * 1.0 ** 3 / 3.0     # hub + rho A L^3 / 3, kg m^2
OMEGA_N, ZETA = 2.0, 0.7
KP, KD = J * OMEGA_N ** 2, 2.0 * ZETA * OMEGA_N * J


def hub_angle(q, v, offset):
    """theta and omega of the hub (its node's a at offset + 3)."""
    a, ad = q[offset + 3:offset + 6], v[offset + 3:offset + 6]
    return math.atan2(a[1], a[0]), a[0] * ad[1] - a[1] * ad[0]


def simulate(theta_ref=0.5, t_end=10.0, interval=0.01, kp=KP, kd=KD,
             overrides=None):
    """Runs the arm under the PD loop; returns a dict of arrays: t, theta,
    omega, tip (deflection normal to the hub's line), energy (T + U) and
    lyapunov (T + U + Kp (theta_ref - theta)^2 / 2)."""
    sets = {"solver.t_end": t_end, "solver.output_interval": interval}
    sets.update(overrides or {})
    rows = []
    with ancf.Simulation(CASE, set=sets) as sim:
        offset, count = sim.node_offset(0)          # the hub: body 0
        assert count == 12, "the first node is the hub's (rigid, 12)"

        def torque(t, q, v):
            theta, omega = hub_angle(q, v, offset)
            return [0.0, 0.0, kp * (theta_ref - theta) - kd * omega]
        sim.add_torque("hub", torque)
        sim.init()
        while True:
            q, v = sim.q, sim.v
            theta, omega = hub_angle(q, v, offset)
            tip = sim.probes["tip"]
            deflection = -math.sin(theta) * tip[0] + math.cos(theta) * tip[1]
            e = sim.energies
            energy = e["kinetic"] + e["strain"]
            rows.append((sim.t, theta, omega, deflection, energy,
                         energy + 0.5 * kp * (theta_ref - theta) ** 2))
            if sim.finished:
                break
            sim.advance(sim.t + interval)
    names = ("t", "theta", "omega", "tip", "energy", "lyapunov")
    return {n: np.array([r[i] for r in rows]) for i, n in enumerate(names)}


def main():
    theta_ref = float(sys.argv[1]) if len(sys.argv) > 1 else 0.5
    r = simulate(theta_ref)
    print(f"Kp = {KP:.4g} N m/rad, Kd = {KD:.4g} N m s/rad, "
          f"theta_ref = {theta_ref} rad")
    print(f"{'t':>5} {'theta':>12} {'tip':>12} {'V':>12}")
    for k in range(0, len(r["t"]), 100):
        print(f"{r['t'][k]:5.1f} {r['theta'][k]:12.8f} {r['tip'][k]:12.4e} "
              f"{r['lyapunov'][k]:12.6e}")


if __name__ == "__main__":
    main()
