# expect-where: 37:18
# expect: cholmod needs a symmetric matrix, and this scene has joint multipliers
# The one mistake: solver.linear_solver: cholmod on a scene with a joint
# (its multipliers make the iteration matrix a saddle point, not SPD).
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
joints:
  - {type: spherical, name: pin, at: root, to: ground}
loads:
  - {type: point_force, at: tip, value: [0, -P, 0], ramp: linear}
  - {type: gravity, value: [0, -9.81, 0], ramp: [[0, 0], [1, 1]]}
solver:
  type: generalized_alpha
  t_end: 0.01
  output_interval: 0.005
  generalized_alpha: {h: 1e-3}
  linear_solver: cholmod
output:
  directory: out/bad_input_base
  vtk: false
probes:
  tip: [L, 0, 0]
  mid: {body: beam, node: 2}
