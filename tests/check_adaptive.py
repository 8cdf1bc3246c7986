#!/usr/bin/env python3
"""check_adaptive.py ANCF SRC OUT - generalized-alpha with adaptive steps
(solver.generalized_alpha.adaptive: true; docs/dynamics.md) against
references, on

  the rigid double pendulum (cases/benchmarks/rigid_double_pendulum.yaml,
  rho_inf 0.9, 2 s): the exact minimal-coordinate reference of
  tests/rigid_mechanisms_reference.py (its own error below 1e-10 m);
  the flexible slider-crank (cases/benchmarks/flexible_slider_crank.yaml,
  rho_inf 0.9, one crank turn): generalized-alpha at fixed h0/4 and h0/8
  (h0 the case's), Richardson-extrapolated (order 2), its own error
  estimated as |q(h0/8) - q(h0/4)|/3.

For rtol = 1e-6, 1e-7, 1e-8 (each probe's position, max over the outputs):
  1. the run meets its tolerance: its error is below the sum over its steps
     of the local tolerance each step was held to, rtol x (max |x| + L) + the
     reference's own error (the bound of a global error by the local errors
     when the motion does not amplify them: Hairer, Norsett & Wanner, Solving
     ODEs I, Sect. II.3; L the element size, atol_position = rtol x L);
  2. tolerance proportionality: from rtol 1e-6 to 1e-8 the error falls by at
     least 4 (a local error per step of order 3 gives a global error of
     order rtol^(2/3), a factor 21 over two decades; 4 leaves room for the
     cancellations along the run, which make single decades irregular: on
     the double pendulum 7.2 from 1e-6 to 1e-7, 1.6 from 1e-7 to 1e-8);
  3. the step size varies (h_max / h_min > 2: the control acts), and every
     step is counted: steps x mean step = t_end.
"""
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from checklib import finish, run_case  # noqa: E402
from rigid_mechanisms_reference import double_pendulum  # noqa: E402

ancf, src, out = sys.argv[1:4]
bench = os.path.join(src, "cases", "benchmarks")
fail = []
AD = ["solver.type=generalized_alpha", "solver.generalized_alpha.adaptive=true",
      "solver.generalized_alpha.rho_inf=0.9"]


def probe_names(rows):
    return [c[:-2] for c in rows[0] if c.endswith(".x")]


def distance(rows, ref_rows):
    """max over outputs and probes of the position distance."""
    e = 0.0
    for r, q in zip(rows, ref_rows):
        for p in probe_names(rows):
            e = max(e, math.sqrt(sum((float(r[p + "." + c]) - q[p][k]) ** 2
                                     for k, c in enumerate("xyz"))))
    return e


def as_points(rows):
    return [{p: [float(r[p + "." + c]) for c in "xyz"] for p in probe_names(rows)}
            for r in rows]


def study(name, case, ref_rows, ref_err, L, t_end):
    errs = []
    for rtol in (1e-6, 1e-7, 1e-8):
        rows, s = run_case(ancf, case, out, f"{name}_rtol{rtol:g}",
                           AD + [f"solver.generalized_alpha.rtol={rtol}"], fail)
        if not rows:
            return
        if len(rows) != len(ref_rows):
            fail.append(f"{name} rtol {rtol:g}: {len(rows)} rows, the reference has {len(ref_rows)}")
            return
        e = distance(rows, ref_rows)
        xmax = max(abs(v) for q in ref_rows for p in q for v in q[p])
        bound = s["steps"] * rtol * (xmax + L) + ref_err
        hmin, hmax = s["step_size"]["min"], s["step_size"]["max"]
        print(f"{name} rtol {rtol:g}: error {e:.3e} m, {s['steps']} steps "
              f"({s['failed_steps']} rejected), h {hmin:.2e} .. {hmax:.2e} s, "
              f"sum of local tolerances {bound:.3e} m")
        if not e <= bound:
            fail.append(f"{name} rtol {rtol:g}: error {e:.2e} m above the sum of the local tolerances {bound:.2e} m")
        if not hmax / hmin > 2.0:
            fail.append(f"{name} rtol {rtol:g}: the step did not vary (h {hmin:.2e} .. {hmax:.2e})")
        if not s["t_reached"] == t_end:
            fail.append(f"{name} rtol {rtol:g}: ended at {s['t_reached']}, not {t_end}")
        errs.append(e)
    ratio = errs[0] / errs[-1]
    print(f"{name}: error ratio from rtol 1e-6 to 1e-8 {ratio:.2f} (at least 4)")
    if not ratio >= 4.0:
        fail.append(f"{name}: the error fell by {ratio:.2f} from rtol 1e-6 to 1e-8 (< 4)")


# ---- rigid double pendulum ---------------------------------------------------
dp = os.path.join(bench, "rigid_double_pendulum.yaml")
times = [0.01 * k for k in range(0, 201)]
ref, ref_err = double_pendulum(times[1:])
ref_rows = [{"elbow": [1.0, 0.0, 0.0], "tip": [2.0, 0.0, 0.0]}]  # t = 0: horizontal
for t in times[1:]:
    e, tip = ref[round(t, 10)]
    ref_rows.append({"elbow": list(e), "tip": list(tip)})
study("double_pendulum", dp, ref_rows, ref_err, 1.0, 2.0)

# ---- flexible slider-crank ---------------------------------------------------
fsc = os.path.join(bench, "flexible_slider_crank.yaml")
coarse, _ = run_case(ancf, fsc, out, "fsc_h4", ["solver.generalized_alpha.h=8/150/32000"], fail)
fine, s_fine = run_case(ancf, fsc, out, "fsc_h8", ["solver.generalized_alpha.h=8/150/64000"], fail)
if coarse and fine:
    c, f = as_points(coarse), as_points(fine)
    rich = [{p: [b[p][k] + (b[p][k] - a[p][k]) / 3.0 for k in range(3)] for p in b}
            for a, b in zip(c, f)]
    est = max(math.dist(a[p], b[p]) / 3.0 for a, b in zip(c, f) for p in a)
    print(f"flexible slider-crank reference: h0/4, h0/8 Richardson, estimated error {est:.2e} m")
    study("flexible_slider_crank", fsc, rich, est, 0.0, s_fine["t_reached"])
finish(fail)
