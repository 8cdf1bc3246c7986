"""Torques and point forces from Python (Simulation.add_torque,
add_point_force; ancf_sim_add_torque / ancf_sim_add_point_force of
include/ancf/ancf.h) against the case-file loads and closed forms, and the
flexible arm of examples/flexible_arm.py under its PD controller."""
import math
import os
import sys

import numpy as np
import pytest

import ancf
from conftest import REPO, case_path

PENDULUM = case_path("cases", "mechanisms", "torque_pendulum.yaml")
CANTILEVER = case_path("tests", "cases", "cantilever_point_in_element.yaml")
sys.path.insert(0, os.path.join(REPO, "examples"))
import flexible_arm  # noqa: E402


def tip_at(sim, t):
    sim.advance(t)
    return sim.probes["tip"][:3]


def pendulum_tip(t, sets, add=None):
    with ancf.Simulation(PENDULUM, set=sets) as sim:
        if add:
            add(sim)
        return tip_at(sim, t)


# The case's torque (tau = 1 N m, loads.0) against the same torque from a
# callback: the same Q by the same kernel (engine/core/loads/body_loads.c);
# the runs differ by Newton's tolerance only (1e-12 in the case), through
# the user force's residual scale. 1e-9 m.
@pytest.mark.parametrize("frame", ["world", "body"])
def test_torque_from_python_equals_the_case_torque(frame):
    reference = pendulum_tip(1.0, {})
    tip = pendulum_tip(1.0, {"parameters.tau": 0},
                       lambda s: s.add_torque("link", lambda t, q, v:
                                              [0.0, 0.0, 1.0], frame=frame))
    assert np.max(np.abs(tip - reference)) < 1e-9


# A force F = 1 N at the tip (L = 1 m) normal to the rod, following it: the
# torque F L = 1 N m; theta = 3 t^2 / 2 (tau / I_O = 3 rad/s^2), within
# generalized-alpha's error at h = 1e-4 (measured 3.5e-8 m): 1e-6 m.
def test_point_force_at_a_rigid_point_follows_the_body():
    tip = pendulum_tip(1.0, {"parameters.tau": 0},
                       lambda s: s.add_point_force(
                           "link", lambda t, q, v: [0.0, 1.0, 0.0],
                           local=[1.0, 0.0, 0.0], frame="body"))
    theta = 1.5
    assert abs(tip[0] - math.cos(theta)) < 1e-6
    assert abs(tip[1] - math.sin(theta)) < 1e-6


# The cantilever with a force at element 1, xi 0.5 (a = 0.375 m) from a
# callback (statics: t is the load factor, scaled by the callback): tip
# deflection P a^2 (3L - a)/(6EI) (Roark, table 8.1 case 1a); nodal values
# of Hermite elements are exact for Euler-Bernoulli, (w/L)^2 ~ 4e-11 left.
def test_point_force_inside_a_beam_element():
    E, h, L, a = 2.1e11, 0.01, 1.0, 0.375
    EI = E * h ** 4 / 12.0
    P = 1e-4 * EI / L ** 2
    with ancf.Simulation(CANTILEVER, set={"loads.0.value.1": 0}) as sim:
        sim.add_point_force("beam", lambda t, q, v: [0.0, -P * t, 0.0],
                            element=1, xi=[0.5])
        sim.finish()
        w = -sim.probes["tip"][4]
    exact = P * a * a * (3 * L - a) / (6 * EI)
    assert abs(w - exact) / exact < 1e-6


def test_bad_torques_and_points_are_refused():
    with ancf.Simulation(CANTILEVER) as sim:
        f = lambda t, q, v: [0.0, 0.0, 0.0]  # noqa: E731
        with pytest.raises(ancf.AncfError, match="no torsional degree"):
            sim.add_torque("beam", f)
        with pytest.raises(ancf.AncfError, match="no full frame"):
            sim.add_point_force("beam", f, element=0, xi=[0.5], frame="body")
        with pytest.raises(ancf.AncfError, match="no body named 'bean'"):
            sim.add_torque("bean", f)
        with pytest.raises(ancf.AncfError, match="not a point of body"):
            sim.add_point_force("beam", f, element=4, xi=[0.5])
        with pytest.raises(ValueError, match="frame must be"):
            sim.add_torque("beam", f, frame="hub")


def test_a_failing_torque_callback_stops_the_run():
    with ancf.Simulation(PENDULUM) as sim:
        def broken(t, q, v):
            raise RuntimeError("controller fault")
        sim.add_torque("link", broken)
        with pytest.raises(RuntimeError, match="controller fault"):
            sim.advance(0.1)


# The flexible arm under tau = Kp (theta_ref - theta) - Kd omega
# (examples/flexible_arm.py: the rigid loop's omega_n = 2 rad/s, zeta =
# 0.7). Tolerances from the controller:
#   - the rigid loop's step response stays within its envelope
#     theta_ref e^(-zeta omega_n t) / sqrt(1 - zeta^2) (e.g. Ogata, Modern
#     Control Engineering, 5th ed., sec. 5-3); from twice the 2 % settling
#     time t_s = 4 / (zeta omega_n), the hub angle must stay within that
#     envelope's value there (2.4e-4 rad: the beam's first mode, 10 rad/s,
#     perturbs the loop little);
#   - V = T + U + Kp (theta_ref - theta)^2 / 2 has dV/dt = -Kd omega^2: it
#     may rise only by what the damping term's lag of one step h (it uses
#     the last converged omega) gives over an output interval dt, bounded
#     by Kd |omega| |omega' h| dt <= Kd theta_ref^2 omega_n^3 h dt;
#   - the energy the step put in (max of T + U) is dissipated: T + U at
#     the end below 1e-3 of it, and the tip's vibration over the last 2 s
#     below a tenth of that over 2-4 s.
def test_flexible_arm_settles_and_dissipates():
    theta_ref, h, dt = 0.5, 1e-3, 0.01
    r = flexible_arm.simulate(theta_ref, t_end=10.0, interval=dt)
    t, theta = r["t"], r["theta"]
    wn, zeta = flexible_arm.OMEGA_N, flexible_arm.ZETA
    t_s = 4.0 / (zeta * wn)
    envelope = theta_ref * math.exp(-zeta * wn * 2 * t_s) / math.sqrt(
        1 - zeta ** 2)
    late = t >= 2 * t_s
    assert np.max(np.abs(theta[late] - theta_ref)) < envelope
    rise = np.max(np.diff(r["lyapunov"]))
    assert rise <= flexible_arm.KD * theta_ref ** 2 * wn ** 3 * h * dt
    assert r["energy"][-1] < 1e-3 * np.max(r["energy"])
    early = np.max(np.abs(r["tip"][(t >= 2) & (t < 4)]))
    last = np.max(np.abs(r["tip"][t >= 8]))
    assert last < 0.1 * early
