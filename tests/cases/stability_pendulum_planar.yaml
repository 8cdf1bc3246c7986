# The pendulum of stability_pendulum.yaml in the xy-plane: every node's z
# and r_x.z fixed, the pivot held in x and y by a prescribed joint (value
# 0: a pin; a joint, so the multipliers' manifold is exercised). One swing
# direction: upright 1 negative eigenvalue, hanging 0
# (tests/check_stability.py).
case: stability_pendulum_planar
description: Pinned flexible pendulum in a plane, upright or hanging
units: SI
parameters:
  L: 1.0
  h: 0.01
  g: 9.81
  up: 1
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
boundary_conditions:
  - {type: fix, at: {body: beam, where: {z: 0}}, components: [z, rx.z]}
joints:
  - {type: prescribed, name: pivot, at: {body: beam, node: first},
     components: [x, y], value: 0}
loads:
  - {type: gravity, value: [0, -g, 0]}
solver:
  type: static
  steps: 4
output:
  vtk: false
probes:
  tip: {body: beam, node: last}
