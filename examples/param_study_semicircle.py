#!/usr/bin/env python3
"""Parameter study: Young's modulus E of the semicircular cantilever
(cases/paper/semicircle_beam.yaml, Liu, Tian, Hu 2012, Sect. 6.2).

The end moment is held at its nominal value M0 = pi E0 I / l (the case ties
M to E, which would make every run the same): a stiffer beam then bends
less, to lambda = E0 / E of the full circle, and the tip sits at
l (sin(phi)/phi, (1 - cos(phi))/phi) with phi = (1 + lambda) pi, the closed
form drawn for comparison.

    /usr/bin/python3 examples/param_study_semicircle.py [DIR]

Prints the table and, if matplotlib is installed, plots the tip
displacement against E into DIR/tip.png; the runs' outputs go to DIR/E0,
DIR/E1, ... (DIR: out/param_study_semicircle).
"""
import math
import os
import sys

import ancf

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
CASE = os.path.join(ROOT, "cases", "paper", "semicircle_beam.yaml")
OUT = sys.argv[1] if len(sys.argv) > 1 else \
    os.path.join(ROOT, "out", "param_study_semicircle")
E0 = 2.1e10                                # the case's E
L = math.pi * 0.5                          # arc length l = pi R


def closed_form_displacement(E):
    """Tip displacement (ux, uy) of the inextensible beam; tip starts at (0, 1)."""
    phi = (1 + E0 / E) * math.pi
    return L * math.sin(phi) / phi, L * (1 - math.cos(phi)) / phi - 1.0


moduli = [E0 * f for f in (1.0, 1.25, 1.5, 2.0, 3.0, 4.0)]
rows = []
for i, E in enumerate(moduli):
    result = ancf.run(CASE, set={"parameters.E": E,
                                 "parameters.M": "pi*%r*I/l" % E0},
                      out_dir=os.path.join(OUT, "E%d" % i))
    tip = result["summary"]["probes"]["tip"]
    rows.append((E, tip["ux"], tip["uy"], *closed_form_displacement(E)))

print("%-10s %12s %12s %12s %12s" % ("E", "ux", "uy", "ux_closed", "uy_closed"))
for row in rows:
    print("%-10.4g %12.6f %12.6f %12.6f %12.6f" % row)

try:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
except ImportError:
    sys.exit(0)
E, ux, uy = [column for column in zip(*rows)][:3]
dense = [moduli[0] + (moduli[-1] - moduli[0]) * k / 200 for k in range(201)]
ux_c, uy_c = zip(*map(closed_form_displacement, dense))
fig, ax = plt.subplots(figsize=(6, 4))
ax.plot(E, ux, "o", label="ancf $u_x$")
ax.plot(E, uy, "s", label="ancf $u_y$")
ax.plot(dense, ux_c, "-", color="C0", label="closed form $u_x$")
ax.plot(dense, uy_c, "-", color="C1", label="closed form $u_y$")
ax.set_xlabel("Young's modulus E (Pa), end moment fixed at $\\pi E_0 I / l$")
ax.set_ylabel("tip displacement (m)")
ax.set_title("Semicircular cantilever under an end moment")
ax.legend()
fig.tight_layout()
png = os.path.join(OUT, "tip.png")
fig.savefig(png, dpi=100)
print("plot:", png)
