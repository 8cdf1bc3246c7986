# The von Mises truss: two bars from the supports (-a, 0) and (a, 0) to the
# apex (0, h), a vertical load P on the apex, snap-through. The classic
# one-degree-of-freedom example of geometric non-linearity (Crisfield,
# "Non-linear Finite Element Analysis of Solids and Structures", Vol. 1,
# Wiley 1991, Ch. 1, there with the shallow approximation); here with the
# truss element's Green strain (elements/truss.c, docs/truss-element.md)
# and no approximation:
#   the apex moved down by w: l^2 = a^2 + (h - w)^2, L0^2 = a^2 + h^2,
#   eps = (l^2 - L0^2) / (2 L0^2) = (w^2 - 2 h w) / (2 L0^2),
#   Pi(w) = 2 EA L0 / 2 eps^2 - P w,  dPi/dw = 0:
#     P(w) = EA / L0^3 w (w - h) (w - 2 h).
# The load has a maximum Pmax = 2 EA h^3 / (3 sqrt(3) L0^3) at w = h (1 -
# 1/sqrt(3)) and a minimum -Pmax at w = h (1 + 1/sqrt(3)); P = 0 again at
# w = h (bars horizontal) and w = 2 h (the mirrored arch). The model is this
# one degree of freedom exactly (the apex's x and z are held: symmetry, a
# plane problem), so the computed path is the closed form to the Newton
# tolerance at every increment (tests/check_truss.py), and
# tests/reference/von_mises_truss_closed_form.csv tabulates P(w) / Pref.
#
# The mesh: a beam_arc of two elements through the supports and the apex
# (its nodes are the arc's ends and midpoint: the two chords are the bars;
# R = (a^2 + h^2) / (2 h), half-angle asin(a / R)), with element: truss,
# whose nodes keep their positions only (3 coordinates: the scene has 9).
# Continuation: arc length from P = 0 to P = Pref = 2 Pmax (end_load_factor
# 1), past both limit points.
case: von_mises_truss
description: Von Mises truss (two bars, apex load), snap-through by arc length; truss element against the closed form
units: SI
parameters:
  a: 1.0              # half span (m)
  h: 0.1              # rise (m)
  E: 2.1e11
  A: 1e-4             # bar section (m^2)
  L0: sqrt(a^2 + h^2)
  Pmax: 2*E*A*h^3/(3*sqrt(3)*L0^3)
  Pref: 2*Pmax
  R: (a^2 + h^2)/(2*h)
  half_deg: asin(a/R)*180/pi
materials:
  steel: {E: E, nu: 0.3}
bodies:
  - name: arch
    type: beam_arc
    element: truss
    material: steel
    section: {A: A}
    center: [0, h - R, 0]
    radius: R
    angles_deg: [90 + half_deg, 90 - half_deg]
    elements: 2
node_sets:
  supports: {where: {y: 0}, body: arch}
  apex: {body: arch, node: 1}
boundary_conditions:
  - {type: pin, at: supports}
  - {type: fix, at: apex, components: [x, z]}
loads:
  - {type: point_force, at: apex, value: [0, -Pref, 0], ramp: linear}
solver:
  type: static
  control: arc_length
  arc_length: 0.05
  arc_length_max: 0.05
  max_iterations: 20
  tolerance: 1e-12
  arc_max_steps: 2000
output:
  vtk: false
probes:
  apex: {body: arch, node: 1}
