#!/usr/bin/env python3
"""check_extensible_elastica.py ANCF SRC OUT - `bending: exact` of the beam
(elements/beam.c, docs/beam-element.md) against an independent solution of
Reissner's extensible elastica.

Problem: a straight cantilever of length L along x, clamped at S = 0 (its
position and the direction of its tangent fixed, the stretch at the root
free), a dead tip force F = (0, -P, 0). EI = 1, EA = 1e3 (EA L^2 / EI = 1e3:
slender, but soft in tension, so that the axial strain N / EA ~ 2e-3 moves
the tip by ~1e-3 L), P L^2 / EI = 3 (tip rotation 0.99 rad).

Independent solution (no ANCF): the planar extensible elastica without
shear (Reissner, E., "On one-dimensional finite-strain beam theory: the
plane problem", ZAMP 23 (1972) 795-804, with the shear strain set to zero;
Antman, Nonlinear Problems of Elasticity, Ch. 4), S the reference arc
length, t = (cos theta, sin theta):
    theta' = M / EI,   x' = (1 + eps) cos theta,   y' = (1 + eps) sin theta,
    eps = N / EA,  N = F . t (the internal force along the tangent; the
    force in the section is F itself, a dead tip load),
    M' = -(1 + eps) (t x F)_z   (moment equilibrium, M(S) = ((r(L) - r(S)) x F)_z),
with theta(0) = x(0) = y(0) = 0 and M(L) = 0. Shooting on the unknown root
moment M(0) by the secant method until |M(L)| <= 1e-13 P L, each shot an RK4
integration with n steps; n = 4000 and 8000 are compared (Richardson: the
error of the finer one is ~|difference| / 15) and must agree to 1e-11 L.

The energy this is the Euler-Lagrange system of, Int EA/2 eps^2 + EI/2
theta'^2 dS, is the `bending: exact` energy (kappa = |r' x r''| / |r'|^2 =
theta' in the plane).

Checks (ANCF: beam_line, 16, 32 and 64 elements, default 5 Gauss points,
static solver, 10 load steps, tolerance 1e-12; the root as a `fix` of
x, y, z, rx.y, rx.z, so that |r_x| at the root is free like the elastica's
stretch; probes.csv prints 12 significant digits):
  1. bending: exact: the relative tip-position error |r - r_ref| / |r_ref|
     is <= 1e-6 at 64 elements and falls from 16 to 32 to 64 elements
     (or is at the 12-digit print floor, 1e-11);
  2. bending: paper (Eq. (19) of Liu et al. 2012: Green strain and
     |r_X x r_XX| / |r_X|) differs from the reference by a mesh-independent
     amount (printed), which must exceed the exact option's error at 64
     elements.
The case file is written into OUT.
"""
import csv
import math
import os
import subprocess
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from checklib import finish  # noqa: E402

ancf, src, out = sys.argv[1:4]
os.makedirs(out, exist_ok=True)
fail = []

L, EI, EA, P = 1.0, 1.0, 1000.0, 3.0
F = (0.0, -P)


# -- the independent solution: shooting on Reissner's extensible elastica -----
def rhs(state, ea):
    theta, M, _x, _y = state
    c, s = math.cos(theta), math.sin(theta)
    stretch = 1.0 + (F[0] * c + F[1] * s) / ea       # 1 + eps, eps = N/EA
    return (M / EI,                                   # theta' = M/EI
            -stretch * (c * F[1] - s * F[0]),         # M' = -(1+eps)(t x F)_z
            stretch * c, stretch * s)                 # r' = (1+eps) t


def integrate(m0, n, ea=EA):
    """RK4 from S = 0 (theta = 0, M = m0, r = 0) to S = L in n steps."""
    state, h = (0.0, m0, 0.0, 0.0), L / n
    for _ in range(n):
        k1 = rhs(state, ea)
        k2 = rhs(tuple(a + 0.5 * h * b for a, b in zip(state, k1)), ea)
        k3 = rhs(tuple(a + 0.5 * h * b for a, b in zip(state, k2)), ea)
        k4 = rhs(tuple(a + h * b for a, b in zip(state, k3)), ea)
        state = tuple(a + h / 6.0 * (b1 + 2.0 * b2 + 2.0 * b3 + b4)
                      for a, b1, b2, b3, b4 in zip(state, k1, k2, k3, k4))
    return state


def shoot(n, ea=EA):
    """Secant on the root moment m0 for M(L) = 0; returns the tip state."""
    a, b = -P * L, -0.8 * P * L          # the linear root moment is -P L
    fa, fb = integrate(a, n, ea)[1], integrate(b, n, ea)[1]
    for _ in range(50):
        if abs(fb) <= 1e-13 * P * L:
            return b, integrate(b, n, ea)
        c = b - fb * (b - a) / (fb - fa)
        a, fa, b, fb = b, fb, c, integrate(c, n, ea)[1]
    fail.append(f"shooting with {n} RK4 steps did not converge: M(L) = {fb:.3e}")
    return b, integrate(b, n, ea)


m_coarse, tip_coarse = shoot(4000)
m_ref, tip_ref = shoot(8000)
ref = (tip_ref[2], tip_ref[3])
richardson = math.hypot(tip_ref[2] - tip_coarse[2],
                        tip_ref[3] - tip_coarse[3]) / 15.0
print(f"elastica (EA L^2/EI = {EA * L * L / EI:g}, P L^2/EI = {P * L * L / EI:g}):"
      f" root moment {m_ref:.15g}, tip ({ref[0]:.15g}, {ref[1]:.15g}), "
      f"tip rotation {tip_ref[0]:.12g} rad")
print(f"  RK4 4000 vs 8000 steps: Richardson error estimate {richardson:.2e} L "
      f"(bound 1e-11)")
if not richardson <= 1e-11:
    fail.append(f"RK4 reference not converged: {richardson:.2e}")
_, tip_inext = shoot(8000, ea=math.inf)   # eps = 0: the inextensible elastica
print(f"  extensibility moves the tip by "
      f"{math.hypot(tip_inext[2] - ref[0], tip_inext[3] - ref[1]) / math.hypot(*ref):.3e}"
      f" |r_ref| (inextensible tip ({tip_inext[2]:.12g}, {tip_inext[3]:.12g}))")

CASE = """case: extensible_cantilever
description: cantilever under a dead tip force, extensible (EA L^2/EI = 1e3)
units: SI
parameters:
  L: {L!r}
  EI: {EI!r}
  EA: {EA!r}
  P: {P!r}
materials:
  soft: {{E: 1.0, nu: 0.3}}
bodies:
  - name: beam
    type: beam_line
    material: soft
    section: {{A: EA, I: EI}}
    start: [0, 0, 0]
    end: [L, 0, 0]
    elements: {n}
    bending: {bending}
boundary_conditions:
  # position and the tangent's direction; |r_x| (the root's stretch) free
  - {{type: fix, at: {{body: beam, node: first}}, components: [x, y, z, rx.y, rx.z]}}
loads:
  - {{type: point_force, at: {{body: beam, node: last}}, value: [0, -P, 0]}}
solver:
  type: static
  steps: 10
  tolerance: 1e-12
output:
  vtk: false
probes:
  tip: {{body: beam, node: last}}
"""


def tip_error(bending, n):
    name = f"{bending}_{n}"
    path = os.path.join(out, name + ".yaml")
    with open(path, "w") as f:
        f.write(CASE.format(L=L, EI=EI, EA=EA, P=P, n=n, bending=bending))
    d = os.path.join(out, name)
    r = subprocess.run([ancf, "run", path, "-o", d, "--quiet"],
                       capture_output=True, text=True)
    if r.returncode != 0:
        fail.append(f"{name}: exit {r.returncode}: {r.stderr.strip()[:300]}")
        return math.nan
    rows = list(csv.DictReader(open(os.path.join(d, "probes.csv"))))
    last = rows[-1]
    if abs(float(last["t"]) - 1.0) > 1e-12:
        fail.append(f"{name}: last row at load factor {last['t']}, not 1")
    tip = (float(last["tip.x"]), float(last["tip.y"]))
    return math.hypot(tip[0] - ref[0], tip[1] - ref[1]) / math.hypot(*ref)


meshes = (16, 32, 64)
errors = {b: [tip_error(b, n) for n in meshes] for b in ("exact", "paper")}
print("  elements   |r_tip - r_ref| / |r_ref|")
print("             bending: exact   bending: paper")
for i, n in enumerate(meshes):
    print(f"  {n:8d}   {errors['exact'][i]:.3e}        {errors['paper'][i]:.3e}")
ex, pa = errors["exact"], errors["paper"]
floor = 1e-11   # probes.csv: 12 significant digits
if not ex[-1] <= 1e-6:
    fail.append(f"bending: exact at 64 elements: {ex[-1]:.3e} > 1e-6")
for i in range(len(meshes) - 1):
    if not (ex[i + 1] < ex[i] or ex[i + 1] <= floor):
        fail.append(f"bending: exact does not converge: {ex[i]:.3e} at "
                    f"{meshes[i]}, {ex[i + 1]:.3e} at {meshes[i + 1]}")
spread = (max(pa) - min(pa)) / max(pa) if all(map(math.isfinite, pa)) else math.nan
print(f"  bending: paper vs the elastica: {pa[-1]:.3e} at 64 elements, "
      f"spread over the meshes {spread:.1e} of it (mesh independent: the "
      f"measure's own difference, not a discretisation error)")
if not pa[-1] > ex[-1]:
    fail.append(f"bending: paper ({pa[-1]:.3e}) is not farther from the "
                f"elastica than bending: exact ({ex[-1]:.3e}) at 64 elements")
finish(fail)
