# expect-where: 45:29
# expect: require_stable is for a solver of static equilibria
# The one mistake: stability.require_stable with a dynamic solver (it has no static equilibria to judge)
# valid_base.yaml: a straight steel cantilever, clamped at x = 0, tip force.
# Every NN_*.yaml here is this file with exactly one mistake (see its header).
case: bad_input_base
description: Straight cantilever, the base of the malformed-input tests
units: SI
parameters:
  L: 1.0
  h: 0.01
  E: 2.1e11
  P: 10
materials:
  steel: {E: E, nu: 0.3, rho: 7850}
bodies:
  - name: beam
    type: beam_line
    material: steel
    section: {shape: square, side: h}
    start: [0, 0, 0]
    end: [L, 0, 0]
    elements: 4
    gauss_points: 5
node_sets:
  root: {point: [0, 0, 0]}
  tip: {body: beam, node: last}
boundary_conditions:
  - {type: clamp, at: root}
  - {type: fix, at: {where: {z: 0}}, components: [z, rx.z]}
loads:
  - {type: point_force, at: tip, value: [0, -P, 0], ramp: linear}
  - {type: gravity, value: [0, -9.81, 0], ramp: [[0, 0], [1, 1]]}
solver:
  type: generalized_alpha
  t_end: 0.01
  output_interval: 0.01
  generalized_alpha: {h: 1e-3}
output:
  directory: out/bad_input_base
  vtk: false
probes:
  tip: [L, 0, 0]
  mid: {body: beam, node: 2}
stability: {require_stable: true}
