#!/usr/bin/env python3
"""check_beam_contact.py ANCF SRC OUT - beam against beam contact
(engine/core/contact/beam_contact.c, beam_pair.c) against closed forms:

crossed cantilevers (cases/contact/crossed_cantilevers.yaml, static, point
contact):
  1. the contact force against the series-spring closed form of the two
     Euler-Bernoulli cantilevers and the penalty (the case file gives it),
     within 1 %, at every load step (P from 0.25 to 1 N: deflections of
     4e-4 of the length, where the linear theory holds to ~1e-6);
  2. the contact force and the applied load: the lower beam's share F and
     the upper beam's tip load P - F both positive (it presses, never
     pulls).
rod rolled up past one turn (cases/contact/rod_roll_up.yaml, static,
self-contact, line contact):
  3. the rod's axis turns by more than 2 pi (it winds past one full turn);
  4. at every load step the distance between parts of the axis more than
     the self-exclusion (6 contact radii) apart along it never falls below
     2 R - p_law, p_law = f_max / k + onset / 2 the penetration the line
     law gives for the largest line load f_max of the step (the VTU's
     contact_pressure); distances from each sample point to the other
     parts' polyline of 16 samples per element (its chord error, h^2 / (8
     rho) = 1e-6 m for rho = 0.13 m, is below 1e-3 R).
"""
import glob
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from checklib import finish, run_case  # noqa: E402
from vtu_read import read_vtu  # noqa: E402

ancf, src, out = sys.argv[1:4]
cases = os.path.join(src, "cases", "contact")
fail = []

# ---- 1, 2: crossed cantilevers ----------------------------------------------
E, d = 2.1e11, 0.01
EI = E * math.pi * d ** 4 / 64
L1, xc, b, kp, onset = 0.51, 0.5, 0.5, 1e7, 1e-8
rows, _ = run_case(ancf, os.path.join(cases, "crossed_cantilevers.yaml"), out,
                   "crossed", [], fail)
for r in rows or []:
    P = float(r["t"]) * 1.0
    if P == 0:
        continue
    exact = ((P * xc ** 2 * (3 * L1 - xc) / (6 * EI) - onset / 2) /
             (xc ** 3 / (3 * EI) + b ** 3 / (3 * EI) + 1 / kp))
    F = float(r["crossing.fz"])
    e = abs(F / exact - 1)
    print(f"crossed cantilevers: P = {P:.3f} N: contact force {F:.9f} N, "
          f"closed form {exact:.9f} N, rel {e:.2e}")
    if e > 1e-2 or not 0 < F < P:
        fail.append(f"crossed cantilevers at P = {P}: F = {F}, closed form "
                    f"{exact} ({e:.2e})")

# ---- 3, 4: rod rolled up -----------------------------------------------------
R, k = 0.005, 1e9
name = "roll_up"
rows, summary = run_case(ancf, os.path.join(cases, "rod_roll_up.yaml"), out,
                         name, ["output.vtk=true", "output.vtk_samples=16",
                                "output.vtk_every=10"], fail)


def seg_dist(p, a, b):
    ab = [b[i] - a[i] for i in range(3)]
    ap = [p[i] - a[i] for i in range(3)]
    L2 = sum(v * v for v in ab)
    s = 0.0 if L2 == 0 else max(0.0, min(1.0, sum(ab[i] * ap[i]
                                                  for i in range(3)) / L2))
    return math.dist(p, [a[i] + s * ab[i] for i in range(3)])


if rows is not None:
    files = sorted(glob.glob(os.path.join(out, name, "vtk", "*.vtu")))
    worst_margin, turned = math.inf, 0.0
    for f in files[1:]:
        v = read_vtu(f)
        pts = v["arrays"]["Points"][next(iter(v["arrays"]["Points"]))][1]
        fmax = max(v["arrays"]["PointData"]["contact_pressure"][1])
        n = v["npoints"]
        P = [pts[3 * i:3 * i + 3] for i in range(n)]
        # the beam's points: 17 per element, the last of one element and
        # the first of the next coincide; keep one of each
        axis = [P[i] for i in range(n) if i % 17 != 16 or i == n - 1]
        s = [0.0]
        for i in range(1, len(axis)):
            s.append(s[-1] + math.dist(axis[i], axis[i - 1]))
        excl = 6 * R
        dmin = math.inf
        # segments bucketed on a grid of cells 4 R wide: only segments in
        # the 27 cells around a point can be closer than 2 R to it
        cell = 4 * R
        grid = {}
        for j in range(len(axis) - 1):
            key = tuple(int(math.floor(c / cell)) for c in axis[j])
            grid.setdefault(key, []).append(j)
        for i in range(len(axis)):
            ci = [int(math.floor(c / cell)) for c in axis[i]]
            for dx in (-1, 0, 1):
                for dy in (-1, 0, 1):
                    for dz in (-1, 0, 1):
                        for j in grid.get((ci[0] + dx, ci[1] + dy,
                                           ci[2] + dz), ()):
                            if min(abs(s[j] - s[i]),
                                   abs(s[j + 1] - s[i])) < excl:
                                continue
                            dmin = min(dmin, seg_dist(axis[i], axis[j],
                                                      axis[j + 1]))
        # the law's depth for the largest line load (linear branch), and
        # the end points' point loads: F / k_p + onset / 2 at most the
        # summary's largest penetration, which the margin must cover too
        p_law = fmax / k + 1e-6 / 2 if fmax > 0 else 0.0
        margin = dmin - (2 * R - p_law)
        worst_margin = min(worst_margin, margin / R)
        if margin < -1e-3 * R:
            fail.append(f"{os.path.basename(f)}: axis parts {dmin:.6e} m "
                        f"apart, below 2R - p_law = {2 * R - p_law:.6e}")
        # the turning angle of the axis, summed
        turned = 0.0
        for i in range(1, len(axis) - 1):
            a = [axis[i][c] - axis[i - 1][c] for c in range(3)]
            b2 = [axis[i + 1][c] - axis[i][c] for c in range(3)]
            turned += math.atan2(a[0] * b2[2] - a[2] * b2[0],
                                 a[0] * b2[0] + a[2] * b2[2])
    print(f"roll up: {len(files) - 1} steps; the axis turned "
          f"{abs(turned) / (2 * math.pi):.3f} turns; the distance of "
          f"non-neighbouring parts minus (2R - p_law) >= {worst_margin:.2e} R; "
          f"largest penetration {summary['contacts']['self']['largest_penetration']:.3e} m")
    if abs(turned) <= 2 * math.pi:
        fail.append(f"roll up: the axis turned only {abs(turned):.3f} rad")

finish(fail)
