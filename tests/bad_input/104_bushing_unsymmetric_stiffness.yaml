# expect-where: 50:16
# expect: must be symmetric: entry (1, 2) is 0.5, (2, 1) 0
# The one mistake: a bushing whose 6 x 6 stiffness is not symmetric (entry (1, 2) differs from (2, 1)).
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
  - name: hub
    type: rigid_body
    mass: 1.0
    inertia: [1, 1, 1]
    origin: [1, 0, 0.5]
  - name: arm
    type: rigid_body
    mass: 1.0
    inertia: [1, 1, 1]
    origin: [1, 0, 0.3]
  - name: wheel
    type: rigid_body
    mass: 1.0
    inertia: [1, 1, 1]
    origin: [2, 0, 0.5]
node_sets:
  root: {point: [0, 0, 0]}
  tip: {body: beam, node: last}
joints:
  - {type: revolute, name: bearing, at: {body: hub, local: [0, 0, 0]}, to: ground, axis: [0, 0, 1]}
  - {type: spherical, name: ball, at: {body: wheel, local: [0, 0, 0]}, to: ground}
  - {type: revolute, name: pin, at: {body: beam, node: last}, to: {body: arm, local: [0, 0, -0.3]}, axis: [0, 1, 0]}
force_elements:
  - type: bushing
    name: mount
    at: {body: wheel, local: [0, 0, 0]}
    to: {body: hub, local: [1, 0, 0]}
    stiffness: [10, 0.5, 0, 0, 0, 0,
                0, 10, 0, 0, 0, 0,
                0, 0, 10, 0, 0, 0,
                0, 0, 0, 1, 0, 0,
                0, 0, 0, 0, 1, 0,
                0, 0, 0, 0, 0, 1]
boundary_conditions:
  - {type: clamp, at: root}
  - {type: fix, at: {where: {z: 0}}, components: [z, rx.z]}
loads:
  - {type: point_force, at: tip, value: [0, -P, 0], ramp: linear}
  - {type: gravity, value: [0, -9.81, 0], ramp: [[0, 0], [1, 1]]}
solver:
  type: static
  steps: 10
  max_iterations: 30
  tolerance: 1e-10
  line_search: auto
output:
  directory: out/bad_input_base
  vtk: false
probes:
  tip: [L, 0, 0]
  mid: {body: beam, node: 2}
