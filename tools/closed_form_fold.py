#!/usr/bin/env python3
"""Closed-form tip positions of an inextensible semicircular cantilever
(radius R = 0.5 m, arc length l = pi R) under an end moment that changes its
curvature uniformly: the arc angle is phi = (1 + k lambda) pi for the moment
k lambda pi E I / l (k = -2: bent straight at lambda = 1/2, a half circle the
other way at 1). Tip - root = l (sin(phi)/phi, (1 - cos(phi))/phi) in axes
(initial tangent at the clamp = +x, initial inward normal = +y); phi -> 0 is
the straight beam (l, 0). Writes the reference tables of the extreme suite:
  tools/closed_form_fold.py beam  > tests/reference/arc_bent_straight_closed_form.csv
  tools/closed_form_fold.py shell > tests/reference/shell_fold_closed_form.csv
"""
import math
import sys

what = sys.argv[1] if len(sys.argv) > 1 else "beam"
R = 0.5
l = math.pi * R
case = {"beam": "cases/extreme/arc_bent_straight.yaml (10 beam elements; probes root, tip)",
        "shell": "cases/extreme/shell_fold.yaml (30 x 6 shells; probes root, tip on the middle line z = w/2)"}[what]
print(f"""# Semicircular cantilever {'beam' if what == 'beam' else 'shell'} bent straight and on to a half circle the other way: closed form.
# Source: exact inextensible Euler-Bernoulli solution (the seed paper's
#   Sect. 6.2 test, Liu, Tian, Hu 2012, Nonlinear Dyn 70:1903-1918, with the
#   end moment reversed and doubled: M = -2 lambda pi E I / l). A uniform
#   moment changes the curvature uniformly by M/(EI), so the arc angle is
#   phi = (1 - 2 lambda) pi and tip - root = l (sin(phi)/phi, (1 - cos(phi))/phi, 0)
#   in axes (initial tangent at the clamp = +x, initial inward normal = +y);
#   lambda = 1/2 is the straight state (l, 0).
# Values computed from that formula by tools/closed_form_fold.py (python,
#   math library), not by ancf.
# Case: {case}.
# Errors are relative to the arc length l (scale).
# Tolerance 1% of l: the acceptance criterion of the paper's case (beam and
#   shell issues), kept unchanged for the reversed moment.
# abscissa: t
# scale: {l!r}
# tolerance: 0.01
t,dist(tip:root),tip.x,tip.y""")
for i in range(1, 21):
    lam = i / 20
    phi = (1 - 2 * lam) * math.pi
    if abs(phi) < 1e-12:
        x, y = l, 0.0
    else:
        x, y = l * math.sin(phi) / phi, l * (1 - math.cos(phi)) / phi
    print(f"{lam:.2f},{math.hypot(x, y):.12g},{x:.12g},{y:.12g}")
