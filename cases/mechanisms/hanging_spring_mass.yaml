# A mass hanging on a spring, in statics: a rigid body (m = 2 kg) on a
# prismatic joint along z, tied to a ground anchor 1 m above it by a
# spring of k = 500 N/m with rest length 1 m (unstretched in the reference
# state), under gravity -z. Equilibrium (Hooke): the spring stretches by
# m g / k = 0.03924 m and carries m g = 19.62 N; checked by
# tests/check_force_elements.py. The damper (c = 3 N s/m) gives nothing in
# statics.
case: hanging_spring_mass
description: A mass hanging on a spring-damper, static equilibrium
units: SI
parameters:
  m: 2.0
  k: 500.0
  g: 9.81
bodies:
  - name: mass
    type: rigid_body
    mass: m
    center_of_mass: [0, 0, 0]
    inertia: [1e-3, 1e-3, 1e-3]
    origin: [0, 0, 0]
joints:
  - {type: prismatic, name: slide, at: {body: mass, local: [0, 0, 0]},
     to: ground, axis: [0, 0, 1]}
force_elements:
  - {type: spring_damper, name: spring, at: {body: mass, local: [0, 0, 0]},
     to: ground, anchor: [0, 0, 1], stiffness: k, damping: 3.0}
loads:
  - {type: gravity, value: [0, 0, -g]}
solver:
  type: static
  steps: 2
output:
  vtk: false
probes:
  z: {body: mass, local: [0, 0, 0]}
  spring: {kind: force_element, force: spring}
