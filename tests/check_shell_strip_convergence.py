#!/usr/bin/env python3
"""check_shell_strip_convergence.py ANCF SRC OUT - the shell's two bending
measures (elements/shell.c `paper`, elements/shell_exact.c `exact`;
docs/shell-element.md, "Strip roll-up") on the strip rolled into a ring by
an end moment of Sze, Liu, Lo (2004), Finite Elem. Anal. Des. 40:1551-1569,
test 3.2 (cases/benchmarks/strip_roll_up_sze.yaml: L = 12, b = 1, t = 0.1,
E = 1.2e6, nu = 0, M up to 2 pi EI/L).

Closed form (inextensible strip, computed here): the strip is an arc of
radius EI/M, its free corner at x = L sin(phi)/phi, z = L (1 - cos(phi))/phi,
phi = 2 pi lambda. The error of a run is the largest distance of the probe
`tip` (the corner (L, 0, 0)) from it over the ten load steps, over L.

Meshes: one element across the width, nx x 1 = 4x1, 8x1, 16x1, 32x1, and
the element shape kept, nx x nx/4 = 4x1, 8x2, 16x4, 32x8 (a/b = 3/2).
`bending: exact` includes its edge coupling (elements/shell_coupling.c,
docs/shell-element.md, "Edge coupling"); without it (edge_coupling: none)
one element across the width cups the strip and nx x 1 does not converge:
that run (32x1) is printed, not asserted.

Checks:
  1. bending: exact: on both sequences the error falls at an observed order
     log2(e_h / e_h/2) >= 2 between successive meshes (4x1 is the coarse
     start of both) and is below 1e-4 at 32x1 and at 32x8;
  2. bending: paper at 32x8 stays beside it: within 10% of the
     Kirchhoff-Love strip's own limit, computed here: an end moment M
     shortens the strip, lambda^2 - 1 = -2 M^2/(EA EI lambda^4), and turns
     its end by 2 pi/lambda^2, so the ring's corner misses the closed form
     by about |x| = rho sin(2 pi (1/lambda^2 - 1)), rho = lambda^3 L/(2 pi)
     (4.57e-4 of L), and above the exact measure's error at 32x8.
"""
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from checklib import finish, run_case  # noqa: E402

L, B, T, E = 12.0, 1.0, 0.1, 1.2e6
EI = E * B * T ** 3 / 12.0
EA = E * B * T
ALONG = [(4, 1), (8, 1), (16, 1), (32, 1)]
SHAPE = [(4, 1), (8, 2), (16, 4), (32, 8)]


def closed_form(lam):
    phi = 2.0 * math.pi * lam
    return L * math.sin(phi) / phi, L * (1.0 - math.cos(phi)) / phi


def error(rows):
    worst = 0.0
    for r in rows:
        lam = float(r["t"])
        if lam <= 0.0:
            continue
        x, z = closed_form(lam)
        worst = max(worst, math.hypot(float(r["tip.x"]) - x,
                                      float(r["tip.z"]) - z) / L)
    return worst


def kirchhoff_love_limit(lam_load):
    """The paper measure's continuum strip at load factor lam_load."""
    M = lam_load * 2.0 * math.pi * EI / L
    s2 = 1.0
    for _ in range(60):
        s2 = 1.0 - 2.0 * M * M / (EA * EI * s2 * s2)
    s = math.sqrt(s2)
    theta = L * M / (EI * s2)  # the end's rotation
    rho = s * L / theta
    x, z = rho * math.sin(theta), rho * (1.0 - math.cos(theta))
    xr, zr = closed_form(lam_load)
    return math.hypot(x - xr, z - zr) / L


def observed(fail, errs, meshes, what):
    """Prints one mesh sequence of `exact` and checks its orders."""
    print(f"exact, {what}:")
    print(f"{'mesh':>6} {'error/L':>10} {'order':>6}")
    prev = None
    for nx, ny in meshes:
        ex = errs.get(("exact", nx, ny))
        order = (math.log2(prev / ex) if prev and ex else float("nan"))
        print(f"{nx:>3}x{ny:<2} {ex if ex else float('nan'):10.3e} "
              f"{order:6.2f}")
        if prev and ex and not order >= 2.0:
            fail.append(f"exact: observed order {order:.2f} < 2 at {nx}x{ny}")
        prev = ex
    last = errs.get(("exact",) + meshes[-1])
    if last is None or not last < 1e-4:
        fail.append(f"exact: error {last} of L at "
                    f"{meshes[-1][0]}x{meshes[-1][1]}, limit 1e-4")
    return last


def main():
    ancf, src, out = sys.argv[1:4]
    case = os.path.join(src, "cases", "benchmarks", "strip_roll_up_sze.yaml")
    fail = []
    errs = {}
    runs = [("exact", m, []) for m in ALONG + SHAPE[1:]]
    runs += [("paper", m, []) for m in SHAPE[2:]]
    runs += [("uncoupled", (32, 1), ["bodies.0.edge_coupling=none"])]
    for label, (nx, ny), extra in runs:
        bending = "paper" if label == "paper" else "exact"
        rows, _ = run_case(ancf, case, out, f"{label}_{nx}x{ny}",
                           [f"bodies.0.elements.0={nx}",
                            f"bodies.0.elements.1={ny}",
                            f"bodies.0.bending={bending}"] + extra, fail)
        if rows is not None:
            errs[(label, nx, ny)] = error(rows)
    limit = max(kirchhoff_love_limit(k / 10.0) for k in range(1, 11))
    print(f"Kirchhoff-Love limit of bending: paper: {limit:.3e} of L")
    observed(fail, errs, ALONG, "one element across the width")
    ex32 = observed(fail, errs, SHAPE, "the element shape kept")
    for (label, nx, ny), e in sorted(errs.items()):
        if label != "exact":
            print(f"{label} {nx}x{ny}: {e:.3e} of L")
    pa32 = errs.get(("paper", 32, 8))
    if pa32 is None or not abs(pa32 - limit) <= 0.1 * limit:
        fail.append(f"paper at 32x8: {pa32} of L, not within 10% of the "
                    f"Kirchhoff-Love limit {limit:.3e}")
    if ex32 is not None and pa32 is not None and not pa32 > ex32:
        fail.append("paper is not beside exact at 32x8")
    finish(fail)


if __name__ == "__main__":
    main()
