#!/usr/bin/env python3
"""Exact solution of the seed paper's beam model (Eq. 19) for the semicircular
cantilever under an end moment (Sect. 6.2), written to
tests/reference/semicircle_beam_extensible.csv.

The continuum energy U = int [EA/2 eps^2 + EI/2 (lam^2 kappa - kappa0)^2] dX
(Eq. 19 with |r_xi| = lam |r0_xi|, kbar/|r0_xi|^2 = lam^2 kappa), loaded by an
end moment M = Lambda pi EI / l, is stationary at a uniform arc of stretch lam
and curvature kappa with
    EI lam (lam^2 kappa - kappa0) = M          (d/dkappa)
    EA lam (lam^2 - 1)/2 = -M kappa            (d/dlam)
so the tip sits at lam l (sin phi/phi, (1 - cos phi)/phi), phi = kappa lam l.
This differs from the inextensible closed form by the axial-bending coupling
the paper notes ("just approximates a full circle"): 0.12% of l at Lambda = 1.
Independent of ancf: two scalar equations solved by Newton here.
"""
import math

R = 0.5
l = math.pi * R
h = 0.022 * l
E = 2.1e10
EA, EI, k0 = E * h * h, E * h**4 / 12, 1 / R


def solve(Lam):
    M = Lam * math.pi * EI / l
    lam, k = 1.0, (1 + Lam) * math.pi / l
    for _ in range(100):
        f1 = EI * lam * (lam * lam * k - k0) - M
        f2 = EA * lam * (lam * lam - 1) / 2 + M * k
        a, b = EI * (3 * lam * lam * k - k0), EI * lam**3
        c, d = EA * (3 * lam * lam - 1) / 2, M
        det = a * d - b * c
        dl, dk = (d * f1 - b * f2) / det, (-c * f1 + a * f2) / det
        lam, k = lam - dl, k - dk
        if abs(dl) < 1e-16 and abs(dk) < 1e-15 * k:
            break
    phi, s = k * lam * l, lam * l
    return s * math.sin(phi) / phi, s * (1 - math.cos(phi)) / phi


with open("tests/reference/semicircle_beam_extensible.csv", "w") as f:
    f.write(
        "# Semicircular cantilever under an end moment: exact solution of the seed\n"
        "# paper's extensible beam model, Eq. (19) (Liu, Tian, Hu 2012, Nonlinear Dyn\n"
        "# 70:1903-1918, Sect. 2 and 6.2): a uniform arc whose stretch and curvature\n"
        "# solve two scalar equilibrium equations (tools/semicircle_extensible.py,\n"
        "# independent of ancf). R = 0.5 m, l = pi R, square section h = 0.022 l,\n"
        "# E = 2.1e10 Pa, M = lambda pi E I / l.\n"
        "# Case: cases/paper/semicircle_beam.yaml. Errors relative to l (scale).\n"
        "# Checked at 40 elements. Tolerance 1e-5 of l: the discretisation error\n"
        "#   measured by refinement (tests/convergence_semicircle.sh: 5/10/20/40/80\n"
        "#   elements give 1.1e-2, 5.6e-4, 3.2e-5, 2.7e-6, 1.1e-6 of l) is 2.7e-6\n"
        "#   at 40; 1e-5 is that estimate with a factor ~4 of margin.\n"
        "# abscissa: t\n"
        f"# scale: {l!r}\n"
        "# tolerance: 1e-5\n"
        "t,dist(tip:root),tip.x,tip.y\n")
    for i in range(1, 21):
        Lam = 0.05 * i
        x, y = solve(Lam)
        f.write("%.2f,%.12g,%.12g,%.12g\n" % (Lam, math.hypot(x, y), x, y))
