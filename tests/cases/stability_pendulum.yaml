# A flexible pendulum at rest under gravity, pinned at its pivot by a
# spherical joint to ground: upright (up: 1, the beam above the pivot) and
# hanging (up: -1). The steel beam (EI = 175 N m^2) is stiff against its
# own weight (W = 7.7 N: W L^2 / EI = 0.044, far below a column's
# buckling), so it stays straight and the pendulum is a rigid rod for its
# stability: its potential about the pivot is +-(W L / 2) cos(theta) for a
# swing theta in each of the two planes through the vertical, a maximum
# upright (2 negative eigenvalues of the tangent on the joint's manifold:
# the two swings) and a minimum hanging (0). The gradient-deficient beam
# has no rotation about its own axis, so nothing else is free. Row 0 (the
# unloaded reference) is neutral: the swings have no stiffness there.
# Checked by tests/check_stability.py (docs/continuation.md, "Stability").
case: stability_pendulum
description: Pinned flexible pendulum, upright (unstable) or hanging (stable)
units: SI
parameters:
  L: 1.0
  h: 0.01
  g: 9.81
  up: 1               # 1: above the pivot; -1: hanging below it
materials:
  steel: {E: 2.1e11, nu: 0.3, rho: 7850}
bodies:
  - name: beam
    type: beam_line
    material: steel
    section: {shape: square, side: h}
    start: [0, 0, 0]
    end: [0, up*L, 0]
    elements: 8
joints:
  - {type: spherical, name: pivot, at: {body: beam, node: first}, to: ground}
loads:
  - {type: gravity, value: [0, -g, 0]}
solver:
  type: static
  steps: 4
output:
  vtk: false
probes:
  tip: {body: beam, node: last}
