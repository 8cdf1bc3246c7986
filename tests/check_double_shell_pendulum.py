#!/usr/bin/env python3
"""check_double_shell_pendulum.py ANCF SRC OUT - the double shell pendulum
of Liu 2012 Sect. 6.4 (cases/paper/double_shell_pendulum_6x4.yaml: the
reading of its lost Fig. 13 is written in the case), 6 x 4 elements per
shell, over its first 0.1 s (a short span, so that the Release pass of CI
runs it in seconds):

  1. IDA (GGL and index 3) against generalized-alpha on the probes F and
     C, within twice the larger of the runs' own error estimates
     (checklib.agreement: generalized-alpha from h and h/2 by Richardson,
     order 2; IDA from rtol 1e-6 and 1e-8);
  2. the energy balance (kinetic + strain + gravity, probes.csv
     energy.total) of generalized-alpha with rho_inf = 1 (no numerical
     dissipation): its drift over the span, relative to the peak kinetic
     energy, falls with order 2 in h (h = 5e-4, 2.5e-4, 1.25e-4 s: the
     observed order log2(drift(h)/drift(h/2)) within [1.5, 2.5]) and its
     Richardson extrapolation to h = 0 is below 10% of the finest drift:
     the energy is conserved up to the O(h^2) error of the method;
  3. IDA's energy change (BDF damps) over the span is the integrator's,
     not the model's: it falls with the tolerance, |dE(1e-8)| <=
     0.5 |dE(1e-6)| (a physical loss would not).
     Measured (docs/dynamics.md): GGL 1.9e-8 and 6.4e-10, index 3 1.5e-3
     and 8.1e-8 of the peak kinetic energy.
"""
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from checklib import agreement, finish, run_case  # noqa: E402

ancf, src, out = sys.argv[1:4]
case = os.path.join(src, "cases", "paper", "double_shell_pendulum_6x4.yaml")
fail = []
SPAN = ["solver.t_end=0.1", "output.vtk=false"]


def run(name, *sets):
    rows, _ = run_case(ancf, case, out, name, SPAN + list(sets), fail)
    return rows


def dist(a, b):
    return max(abs(float(x[p + "." + c]) - float(y[p + "." + c]))
               for x, y in zip(a, b) for p in ("F", "C") for c in "xyz")


def energy_change(rows):
    """(largest |E(t) - E(0)|, E(end) - E(0)) / peak kinetic energy"""
    e = [float(r["energy.total"]) for r in rows]
    k = max(float(r["energy.kinetic"]) for r in rows)
    return max(abs(x - e[0]) for x in e) / k, (e[-1] - e[0]) / k


# -- 1. IDA against generalized-alpha -------------------------------------------
ga = run("ga", "solver.generalized_alpha.h=5e-4")
gah = run("ga_half", "solver.generalized_alpha.h=2.5e-4")
ida_runs = {}
for form in ("ggl", "index3"):
    sets = ["solver.type=ida", f"solver.ida.formulation={form}"]
    ida = run(f"ida_{form}", *sets, "solver.ida.rtol=1e-6")
    tight = run(f"ida_{form}_tight", *sets, "solver.ida.rtol=1e-8")
    ida_runs[form] = (ida, tight)
    if ga and gah and ida and tight:
        d, eg, ei, bound = agreement(ga, gah, ida, tight, dist)
        print(f"IDA {form}: |GA - IDA| {d:.2e} m <= {bound:.2e} (GA est. "
              f"{eg:.2e}, IDA est. {ei:.2e})")
        if not d <= bound:
            fail.append(f"IDA {form} and generalized-alpha differ by {d:.2e} "
                        f"m > {bound:.2e}")

# -- 2. energy balance of generalized-alpha, rho_inf = 1 ---------------------------
drifts = []
for h in ("5e-4", "2.5e-4", "1.25e-4"):
    rows = run(f"ga_rho1_{h}", "solver.generalized_alpha.rho_inf=1",
               f"solver.generalized_alpha.h={h}")
    if rows:
        drifts.append(energy_change(rows)[0])
if len(drifts) == 3:
    orders = [math.log2(drifts[i] / drifts[i + 1]) for i in range(2)]
    limit = drifts[2] - (drifts[1] - drifts[2]) / 3.0
    print(f"generalized-alpha rho_inf = 1: energy drift / peak kinetic "
          f"{drifts[0]:.2e}, {drifts[1]:.2e}, {drifts[2]:.2e} (orders "
          f"{orders[0]:.2f}, {orders[1]:.2f}); extrapolated to h = 0: "
          f"{limit:.1e}")
    if not all(1.5 <= o <= 2.5 for o in orders):
        fail.append(f"energy drift of generalized-alpha is not of order 2 in "
                    f"h: {orders}")
    if not abs(limit) <= 0.1 * drifts[2]:
        fail.append(f"energy drift does not vanish as h -> 0: {limit:.2e}")

# -- 3. IDA's energy change ------------------------------------------------------------
for form, (ida, tight) in ida_runs.items():
    if ida and tight:
        _, de = energy_change(ida)
        _, de_t = energy_change(tight)
        print(f"IDA {form}: energy change / peak kinetic {de:.2e} (rtol "
              f"1e-6), {de_t:.2e} (1e-8)")
        if not abs(de_t) <= 0.5 * abs(de):
            fail.append(f"IDA {form}: the energy change does not fall with "
                        f"rtol ({de:.2e}, {de_t:.2e}): not the integrator's")

finish(fail)
