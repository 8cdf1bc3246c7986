#!/usr/bin/env python3
"""Exact elastic catenary for cases/extreme/slack_cable.yaml, with the
axial law of the seed paper's beam.

A cable of unstretched length L0 = span L, weight q per unstretched length,
ends pinned at the same height, no bending stiffness (Irvine, Cable
Structures, MIT Press 1981, Sect. 2.2). With s the unstretched arc length
from mid-span, the horizontal tension H is constant, the vertical force is
V = q s, the tension T = sqrt(H^2 + V^2), and
    dx/ds = lam(T) H / T,   dz/ds = lam(T) V / T,
lam the stretch. Irvine's linear law is lam = 1 + T/EA; the seed paper's beam
(Liu, Tian, Hu 2012, Eqs. (6), (19)) stores the Green-Lagrange axial strain,
U = 1/2 EA eps_G^2 with eps_G = (lam^2 - 1)/2, so its tension is
T = dU/dlam = EA lam (lam^2 - 1)/2; lam(T) is solved by Newton. H is found by
bisection on the span condition x(L0/2) = L/2, the sag is z(L0/2); the
integrals by composite Simpson with 4000 panels (converged to 1e-12).
Both laws are printed to stderr (their sags differ by ~0.4% here).
Writes the reference table:
  tools/elastic_catenary.py > tests/reference/slack_cable_elastic_catenary.csv
"""
import math
import sys

L, EA, q_full = 10.0, 1e5, 17.0666666667
N = 4000


def stretch_green(T):
    lam = 1.0 + T / EA
    for _ in range(50):
        g = EA * lam * (lam * lam - 1) / 2 - T
        lam -= g / (EA * (3 * lam * lam - 1) / 2)
    return lam


def stretch_linear(T):
    return 1.0 + T / EA


def ends(H, q, law):
    h = (L / 2) / N
    sx = sz = 0.0
    for i in range(N + 1):
        s = i * h
        V = q * s
        T = math.hypot(H, V)
        lam = law(T)
        w = 1 if i in (0, N) else (4 if i % 2 else 2)
        sx += w * lam * H / T
        sz += w * lam * V / T
    return sx * h / 3, sz * h / 3


def sag(q, law):
    lo, hi = 1e-3, 1e7
    for _ in range(200):
        H = math.sqrt(lo * hi)
        if ends(H, q, law)[0] > L / 2:
            hi = H
        else:
            lo = H
    return ends(math.sqrt(lo * hi), q, law)[1]


rows = [(i / 10, sag(i / 10 * q_full, stretch_green)) for i in range(1, 11)]
f_full = rows[-1][1]
print(f"linear law sag at full load {sag(q_full, stretch_linear):.9g} m, "
      f"Green-Lagrange law {f_full:.9g} m", file=sys.stderr)
print(f"""# Taut cable sagging under its own weight: exact elastic catenary.
# Source: Irvine, H.M. (1981), Cable Structures, MIT Press, Sect. 2.2 (the
#   elastic catenary, supports at the same level), with the axial law of the
#   seed paper's beam (Green-Lagrange strain, Liu, Tian, Hu 2012, Eqs. (6),
#   (19): tension T = EA lam (lam^2 - 1)/2, lam the stretch) instead of
#   Irvine's lam = 1 + T/EA; no bending stiffness.
# L = L0 = 10 m, EA = 1e5 N, q = lambda x 17.0666666667 N/m (gravity ramped).
# Values computed by tools/elastic_catenary.py (bisection on H, Simpson
#   quadrature of the catenary equations), not by ancf.
#   Case: cases/extreme/slack_cable.yaml (probe mid).
# Scale: the full-load sag f(1) = {f_full:.9g} m. Tolerance 1e-4 of it: the
#   catenary has EI = 0; with pinned ends the case's EI = 0.1 N m^2 changes
#   the sag by O(EI/(H L^2)) = 2e-6, and 10 and 20 elements differ by 1e-7
#   of f (measured); 1e-4 still rejects a 0.03% change of EA (f ~ EA^-1/3).
# abscissa: t
# scale: {f_full!r}
# tolerance: 1e-4
t,mid.uz,mid.ux""")
for lam, f in rows:
    print(f"{lam:.1f},{-f:.12g},0")
