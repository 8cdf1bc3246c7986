#!/usr/bin/python3
"""check_rotational_forces.py ANCF SRC OUT - the force elements that act on
rotations (engine/core/forces/: rotational_spring_damper, torque_motor,
bushing) against closed forms cited in their cases (cases/mechanisms/):

  1. torsional_pendulum.yaml: a disk on a rotational spring-damper across
     its revolute joint, I phi'' + c phi' + k (phi - phi0) = 0 (Meirovitch,
     Elements of Vibration Analysis, 2nd ed., 1986, sec. 1.7): the damped
     period T_d = 2 pi / (omega_n sqrt(1 - zeta^2)) from the zero crossings
     of phi - phi0, the logarithmic decrement from its extremes, and from
     the two omega_n = sqrt(k/I) and zeta = c / (2 sqrt(k I)), each within
     1e-4 relative, in generalized-alpha and IDA. The runs' own errors are
     far below: generalized-alpha's period error (omega h)^2 / 12 = 5e-7 at
     omega h = 2.5e-3 and its numerical damping O((omega h)^3) against
     zeta = 0.02, IDA at rtol 1e-10; the measurement's (crossings by
     linear interpolation, extremes by a parabola through three outputs,
     1 ms apart) is O((omega dt)^2 zeta) ~ 1e-6 and alike at every
     crossing, so it cancels in the differences.
  2. dc_motor_flywheel.yaml: a flywheel spun up by a DC motor, omega(t) =
     w_f (1 - exp(-t / tau_m)), tau_m = I w_f / T_s (the first-order lag of
     I omega' = T_s (1 - omega / w_f)): omega from the unwrapped angle of a
     rim point by central differences of the outputs (error w_f dt^2 /
     (6 tau_m^2) = 3e-6 rad/s at dt = 1 ms, 1.7e-7 of w_f) within 1e-4 of
     w_f at every output and within 1e-4 relative of omega(t) for t >=
     0.1 s, and the angle w_f (t - tau_m (1 - exp(-t / tau_m))) within
     1e-4 relative at the end (about 6 turns: the motor acts across
     turns), in generalized-alpha and IDA.
  3. bushing_static.yaml (solver static): the displacement u and the small
     rotation vector theta = vee(R - R^T) / 2 of two blocks on coupled 6 x 6
     bushings (to ground; to a fixed body) against [u; theta] = K^-1 [F; T]
     (the linear spring relation; F = m g + P, T = m c x g about the
     bushing point) within 1e-6 relative (the norm of the error over the
     norm of the answer, translations and rotations apart). Expected error
     O(|theta|) ~ 3e-8 (the small-rotation measure and the dead torque
     turning with the block), and round-off ~1e-9 (displacements of 1e-8
     printed to 12 digits).
"""
import math
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from checklib import finish, run_case  # noqa: E402

ancf, src, out = sys.argv[1:4]
mech = os.path.join(src, "cases", "mechanisms")
fail = []
SOLVERS = ["generalized_alpha", "ida"]


def close(what, got, want, tol):
    rel = abs(got - want) / abs(want)
    print(f"{what}: {got:.10g} against {want:.10g} (relative {rel:.1e}, "
          f"limit {tol:.0e})")
    if not rel <= tol:
        fail.append(f"{what}: {got:.10g}, expected {want:.10g} within {tol:g}")


def angles(rows, probe):
    """t and the unwrapped angle about z of a rim point (origin on the
    axis at 0, so its x, y give the angle)."""
    t = np.array([float(r["t"]) for r in rows])
    x = np.array([float(r[probe + ".x"]) for r in rows])
    y = np.array([float(r[probe + ".y"]) for r in rows])
    return t, np.unwrap(np.arctan2(y, x))


def zero_crossings(t, f):
    k = np.nonzero(np.sign(f[:-1]) * np.sign(f[1:]) < 0)[0]
    return t[k] - f[k] * (t[k + 1] - t[k]) / (f[k + 1] - f[k])


def extremes(t, f):
    """|f| at its extremes, by the parabola through three outputs."""
    k = np.nonzero((np.abs(f[1:-1]) >= np.abs(f[:-2])) &
                   (np.abs(f[1:-1]) > np.abs(f[2:])))[0] + 1
    a, b, c = f[k - 1], f[k], f[k + 1]
    return np.abs(b - 0.25 * (a - c) ** 2 / (a - 2 * b + c))


# 1. torsional pendulum
I, k, c, phi0 = 1.0, 100.0, 0.4, -0.3
wn, zeta = math.sqrt(k / I), c / (2 * math.sqrt(k * I))
Td = 2 * math.pi / (wn * math.sqrt(1 - zeta ** 2))
dec = 2 * math.pi * zeta / math.sqrt(1 - zeta ** 2)
for solver in SOLVERS:
    rows, _ = run_case(ancf, os.path.join(mech, "torsional_pendulum.yaml"),
                       out, "torsional_" + solver, [f"solver.type={solver}"],
                       fail)
    if not rows:
        continue
    t, phi = angles(rows, "rim")
    twist = phi - phi0
    z = zero_crossings(t, twist)
    peaks = extremes(t, twist)
    if len(z) < 6 or len(peaks) < 6:
        fail.append(f"{solver}: {len(z)} crossings, {len(peaks)} extremes")
        continue
    Td_run = 2 * (z[-1] - z[0]) / (len(z) - 1)
    dec_run = 2 * math.log(peaks[0] / peaks[-1]) / (len(peaks) - 1)
    zeta_run = dec_run / math.sqrt(4 * math.pi ** 2 + dec_run ** 2)
    wn_run = 2 * math.pi / (Td_run * math.sqrt(1 - zeta_run ** 2))
    close(f"torsional pendulum ({solver}): damped period T_d", Td_run, Td, 1e-4)
    close(f"torsional pendulum ({solver}): log decrement", dec_run, dec, 1e-4)
    close(f"torsional pendulum ({solver}): omega_n = sqrt(k/I)", wn_run, wn, 1e-4)
    close(f"torsional pendulum ({solver}): zeta = c/(2 sqrt(k I))", zeta_run,
          zeta, 1e-4)

# 2. DC-motor flywheel
I, Ts, wf = 0.5, 10.0, 20.0
tau = I * wf / Ts
for solver in SOLVERS:
    rows, _ = run_case(ancf, os.path.join(mech, "dc_motor_flywheel.yaml"),
                       out, "flywheel_" + solver, [f"solver.type={solver}"],
                       fail)
    if not rows:
        continue
    t, th = angles(rows, "rim")
    w = (th[2:] - th[:-2]) / (t[2:] - t[:-2])
    tm = t[1:-1]
    w_exact = wf * (1 - np.exp(-tm / tau))
    err_free = np.max(np.abs(w - w_exact)) / wf
    late = tm >= 0.1
    err_rel = np.max(np.abs(w[late] - w_exact[late]) / w_exact[late])
    print(f"flywheel ({solver}): max |omega - omega(t)| / w_f = {err_free:.1e}, "
          f"max relative for t >= 0.1 s = {err_rel:.1e} (limit 1e-04)")
    if not (err_free <= 1e-4 and err_rel <= 1e-4):
        fail.append(f"flywheel ({solver}): omega off by {err_free:.2e} of w_f, "
                    f"{err_rel:.2e} relative")
    close(f"flywheel ({solver}): angle at t = {t[-1]:g} s", th[-1],
          wf * (t[-1] - tau * (1 - math.exp(-t[-1] / tau))), 1e-4)

# 3. bushings in statics
K = np.array([
    [2e9, 3e8, 1e8, 0, 5e7, 2e7],
    [3e8, 1.5e9, -2e8, -3e7, 0, 4e7],
    [1e8, -2e8, 1e9, 1e7, -2e7, 0],
    [0, -3e7, 1e7, 1e8, 1e7, 0],
    [5e7, 0, -2e7, 1e7, 2e8, 3e7],
    [2e7, 4e7, 0, 0, 3e7, 1.2e8]])
m, c_body = 2.0, np.array([0.1, 0.05, -0.08])
g, P = np.array([1.0, -9.81, 2.0]), np.array([3.0, 1.0, -2.0])
rows, _ = run_case(ancf, os.path.join(mech, "bushing_static.yaml"), out,
                   "bushing_static", [], fail)
if rows:
    last = rows[-1]

    def col(probe, kind):
        return np.array([float(last[f"{probe}.{kind}{a}"]) for a in "xyz"])

    for tag, what in (("", "to ground"), ("2", "to a fixed body")):
        u0 = col("o" + tag, "u")
        # the frame at the reference (columns a0, b0, c0) and the change
        # R - I = W R0^T, W the displacements of the axis points minus u0
        R0 = np.column_stack([(col(p + tag, "") - col(p + tag, "u")) -
                              (col("o" + tag, "") - u0)
                              for p in ("ax", "ay", "az")])
        W = np.column_stack([col(p + tag, "u") - u0 for p in ("ax", "ay", "az")])
        S = W @ R0.T
        theta = 0.5 * np.array([S[2, 1] - S[1, 2], S[0, 2] - S[2, 0],
                                S[1, 0] - S[0, 1]])
        F = m * g + P
        T = m * np.cross(R0 @ c_body, g)
        want = np.linalg.solve(K, np.concatenate([F, T]))
        for name, got, exp in (("displacement u", u0, want[:3]),
                               ("rotation theta", theta, want[3:])):
            rel = np.linalg.norm(got - exp) / np.linalg.norm(exp)
            print(f"bushing {what}: {name} = {got} against K^-1 [F; T] = "
                  f"{exp} (relative {rel:.1e}, limit 1e-06)")
            if not rel <= 1e-6:
                fail.append(f"bushing {what}: {name} off by {rel:.2e} relative")

finish(fail)
