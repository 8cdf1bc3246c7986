#!/usr/bin/env python3
"""check_truss.py ANCF SRC OUT - the truss element (elements/truss.c) in a
whole run: cases/benchmarks/von_mises_truss.yaml, the von Mises truss
(two bars, apex load, snap-through by arc length), against its closed form

    P(w) = EA / L0^3 w (w - h) (w - 2 h),  L0^2 = a^2 + h^2

(the apex moved down by w; Green's strain, derived in the case file, as in
Crisfield, Non-linear Finite Element Analysis of Solids and Structures,
Vol. 1 (1991), Ch. 1, there with the shallow approximation).

1. every converged increment: |t Pref - P(w)| <= 1e-9 Pmax (the model is
   this one degree of freedom exactly; what remains is the Newton
   tolerance);
2. the path passes both limit points: a maximum of P within 1e-3 of Pmax
   = 2 EA h^3 / (3 sqrt(3) L0^3) near w = h (1 - 1/sqrt(3)), a minimum
   within 1e-3 of -Pmax, and ends at t = 1 beyond w = 2 h;
3. the node layout: 3 nodes of 3 coordinates (summary.json: coordinates 9,
   dofs 1): a truss carries no gradient coordinates;
4. the VTU output (--set output.vtk=true, up to t = 0.3): line cells
   only, 2 x vtk_samples of them, element_type 4 (the truss's place in the
   registry), and the axial_strain field equal to eps = (l^2 - L0^2) /
   (2 L0^2) of the last increment.
"""
import glob
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from checklib import finish, run_case  # noqa: E402
from vtu_read import read_vtu  # noqa: E402

ancf, src, out = sys.argv[1:4]
case = os.path.join(src, "cases", "benchmarks", "von_mises_truss.yaml")
fail = []

E, A, a, h = 2.1e11, 1e-4, 1.0, 0.1
EA, L0 = E * A, math.sqrt(a * a + h * h)
Pmax = 2.0 * EA * h ** 3 / (3.0 * math.sqrt(3.0) * L0 ** 3)
Pref = 2.0 * Pmax


def P(w):
    return EA / L0 ** 3 * w * (w - h) * (w - 2.0 * h)


rows, summary = run_case(ancf, case, out, "von_mises_truss", [], fail)
if rows:
    w = [-float(r["apex.uy"]) for r in rows]
    Pc = [float(r["t"]) * Pref for r in rows]
    worst = max(abs(p - P(x)) / Pmax for x, p in zip(w, Pc))
    print(f"1. {len(rows)} increments: worst |t Pref - P(w)| / Pmax = "
          f"{worst:.3e} (tolerance 1e-9)")
    if not worst <= 1e-9:
        fail.append(f"the path is {worst:.3e} Pmax off the closed form")
    imax = next((i for i in range(1, len(Pc) - 1)
                 if Pc[i] >= Pc[i - 1] and Pc[i] >= Pc[i + 1]), None)
    imin = next((i for i in range(1, len(Pc) - 1)
                 if Pc[i] <= Pc[i - 1] and Pc[i] <= Pc[i + 1]), None)
    if imax is None or imin is None:
        fail.append("the load has no maximum and minimum: the limit points "
                    "were not followed")
    else:
        print(f"2. maximum P/Pmax = {Pc[imax] / Pmax:.6f} at w/h = "
              f"{w[imax] / h:.4f} (closed form 1 at "
              f"{1 - 1 / math.sqrt(3):.4f}); minimum {Pc[imin] / Pmax:.6f} "
              f"at w/h = {w[imin] / h:.4f} (-1 at "
              f"{1 + 1 / math.sqrt(3):.4f}); last t = "
              f"{float(rows[-1]['t']):.6g} at w/h = {w[-1] / h:.4f}")
        if not (abs(Pc[imax] / Pmax - 1) <= 1e-3 and
                abs(Pc[imin] / Pmax + 1) <= 1e-3):
            fail.append("the limit loads are not +-Pmax within 1e-3")
        if not (abs(float(rows[-1]["t"]) - 1.0) <= 1e-12 and w[-1] > 2 * h):
            fail.append("the path does not end at t = 1 beyond w = 2 h")
    print(f"3. coordinates {summary['coordinates']}, dofs {summary['dofs']}, "
          f"nodes {summary['nodes']}")
    if (summary["coordinates"], summary["dofs"], summary["nodes"]) != (9, 1, 3):
        fail.append("the scene is not 3 nodes of 3 coordinates with 1 dof")

rows, _ = run_case(ancf, case, out, "von_mises_truss_vtk",
                   ["output.vtk=true", "output.vtk_format=ascii",
                    "solver.end_load_factor=0.3"], fail)
if rows:
    files = sorted(glob.glob(os.path.join(out, "von_mises_truss_vtk", "vtk",
                                          "*.vtu")))
    if not files:
        fail.append("no VTU file written")
    else:
        v = read_vtu(files[-1])
        types = v["arrays"]["Cells"]["types"][1]
        etype = v["arrays"]["CellData"]["element_type"][1]
        strain = v["arrays"]["PointData"]["axial_strain"][1]
        pts = v["arrays"]["Points"]["Points"][1]
        apex = [float(rows[-1][f"apex.{c}"]) for c in "xyz"]
        l2 = a * a + apex[1] ** 2
        eps = (l2 - L0 ** 2) / (2 * L0 ** 2)
        werr = max(abs(s - eps) for s in strain)
        print(f"4. {os.path.basename(files[-1])}: {v['ncells']} cells "
              f"(types {sorted(set(types))}), {v['npoints']} points, "
              f"element_type {sorted(set(etype))}, |axial_strain - eps| <= "
              f"{werr:.2e} (eps {eps:.6g})")
        if set(types) != {3} or v["ncells"] != 16 or set(etype) != {4}:
            fail.append("the VTU cells are not 16 lines of element_type 4")
        if not werr <= 1e-9 * max(1.0, abs(eps)) or len(pts) != 3 * 18:
            fail.append("the VTU axial_strain is not the bars' eps")
finish(fail)
