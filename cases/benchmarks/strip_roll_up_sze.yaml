# The cantilever strip rolled up by an end moment of Sze, Liu and Lo (2004),
# "Popular benchmark problems for geometric nonlinear analysis of shells",
# Finite Elem. Anal. Des. 40:1551-1569, test 3.2: L = 12, b = 1, t = 0.1,
# E = 1.2e6, nu = 0, a moment M on the free end up to M_max = 2 pi EI/L
# (EI = E b t^3/12 = 100, M_max = 50 pi/3), which closes the strip into a
# ring. Closed form of the inextensible strip: radius EI/M, the free end at
# x = L sin(phi)/phi, z = L (1 - cos(phi))/phi with phi = 2 pi lambda.
#
# The mesh sequences nx x 1 (4 ... 32) and nx x nx/4 (4x1 ... 32x8) with
# both bending measures are tests/check_shell_strip_convergence.py
# (docs/shell-element.md, "Strip roll-up"): `bending: exact` (with its edge
# coupling) converges to the closed form, 6.2e-6 of L at 32x1, `bending:
# paper` to the Kirchhoff-Love strip whose moment shortens it (4.6e-4 of L
# at the ring). Units: consistent (the benchmark's own, no unit system).
case: strip_roll_up_sze
description: Sze et al. 2004 test 3.2, cantilever strip rolled into a ring by an end moment
units: consistent
parameters:
  L: 12.0
  b: 1.0
  t: 0.1
  E: 1.2e6
  EI: E*b*t^3/12
  m: 2*pi*EI/(L*b)     # per unit width, closes the ring at lambda = 1
materials:
  sze: {E: E, nu: 0}
bodies:
  - name: strip
    type: shell_parallelogram
    material: sze
    thickness: t
    lengths: [L, b]
    elements: [16, 4]
boundary_conditions:
  - {type: clamp, at: {body: strip, edge: i0}}
loads:
  # turns the free edge's tangent (+x) towards +z: a moment along -y
  - {type: edge_moment, at: {body: strip, edge: i1}, value: [0, -m, 0]}
solver:
  type: static
  steps: 10
output:
  vtk: false
probes:
  tip: [L, 0, 0]
