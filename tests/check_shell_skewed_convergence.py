#!/usr/bin/env python3
"""check_shell_skewed_convergence.py ANCF SRC OUT - the edge coupling of
`bending: exact` on a skewed mesh (elements/shell_coupling.c; docs/
shell-element.md, "Skewed edges"): the clamped parallelogram plate of Liu,
Tian, Hu (2012), Nonlinear Dyn 70:1903-1918, Sect. 6.1 (sin(theta) = 0.8,
elements with gradients at 53 degrees; cases/paper/parallelogram_plate_*),
run with bending: exact and its default coupling.

Reference: the converged displacement of point C, the ABAQUS S4R 50x15 row
of the paper's Table 1 (tests/reference/liu2012_table1_plate_abaqus.csv).

Checks: on 10x3 and 20x6 (the mesh halved), each of C.ux, C.uy, C.uz
  1. converges at an observed order log2(e_10x3 / e_20x6) >= 2 (the
     incomplete bicubic on parallelograms interpolates curvature to
     O(h^2): docs/shell-element.md, "Limits"), its error e relative to the
     reference;
  2. the 20x6 error lies above the reference's print precision (else the
     order would be that of the table's rounding, not of the element).
What it sees: a coupling that stiffens, destabilises or fails on a skewed
mesh. What it does not: the coupling's own terms on skewed edges. With the
twisting moment left out of the row, or the sines out of the kink, the
plate still converges at these meshes (orders 2.6 and 3.2 in C.uy; the
error they add is below the mesh error); tests/test_shell_coupling.c,
checks 4 and 5, fails on both.
"""
import csv
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from checklib import finish, run_case  # noqa: E402

QUANTITIES = ["C.ux", "C.uy", "C.uz"]


def main():
    ancf, src, out = sys.argv[1:4]
    fail = []
    ref_path = os.path.join(src, "tests", "reference",
                            "liu2012_table1_plate_abaqus.csv")
    rows = [r for r in csv.DictReader(
        line for line in open(ref_path) if not line.startswith("#"))]
    ref = next(r for r in rows if r["nx"] == "50" and r["ny"] == "15")
    ref = {q: float(ref[q]) for q in QUANTITIES}
    # half a unit of the 4th printed digit, relative
    precision = {q: 0.5 * 10 ** (math.floor(math.log10(abs(v))) - 3) / abs(v)
                 for q, v in ref.items()}
    errs = {}
    for mesh in ("10x3", "20x6"):
        case = os.path.join(src, "cases", "paper",
                            f"parallelogram_plate_{mesh}.yaml")
        res, _ = run_case(ancf, case, out, mesh, ["bodies.0.bending=exact"],
                          fail)
        if res is None:
            continue
        last = res[-1]
        errs[mesh] = {q: abs(float(last[q]) - ref[q]) / abs(ref[q])
                      for q in QUANTITIES}
    print(f"{'quantity':>8} {'reference':>11} {'e 10x3':>9} {'e 20x6':>9} "
          f"{'order':>6} {'precision':>9}")
    for q in QUANTITIES:
        if len(errs) < 2:
            break
        e1, e2 = errs["10x3"][q], errs["20x6"][q]
        order = math.log2(e1 / e2) if e2 > 0 else float("inf")
        print(f"{q:>8} {ref[q]:11.4e} {e1:9.2e} {e2:9.2e} {order:6.2f} "
              f"{precision[q]:9.1e}")
        if not order >= 2.0:
            fail.append(f"{q}: observed order {order:.2f} < 2")
        if not e2 > precision[q]:
            fail.append(f"{q}: the 20x6 error {e2:.2e} is below the "
                        f"reference's precision {precision[q]:.1e}")
    finish(fail)


if __name__ == "__main__":
    main()
