# Fuzz seed (tests/fuzz/run.sh): spring_dampers between points of bodies
# (a beam node, a point inside a beam element, a rigid body's point, the
# nearest point of a beam), static.
case: seed_spring_damper_points
materials:
  steel: {E: 2.1e11, nu: 0.3, rho: 7850}
bodies:
  - {name: beam, type: beam_line, material: steel,
     section: {shape: square, side: 0.01}, start: [0, 0, 0], end: [1, 0, 0],
     elements: 4}
  - {name: block, type: rigid_body, mass: 1.0, inertia: [0.01, 0.01, 0.01],
     origin: [1, -0.5, 0]}
boundary_conditions:
  - {type: clamp, at: {body: beam, node: first}}
  - {type: fix, at: {body: block, node: first},
     components: [x, y, z, a.x, a.y, a.z, b.x, b.y, b.z, c.x, c.y, c.z]}
force_elements:
  - {type: spring_damper, name: tip, at: {body: beam, node: last},
     to: {body: block, local: [0, 0, 0]}, stiffness: 500, damping: 2,
     rest_length: 0.4}
  - {type: spring_damper, name: mid, at: {body: beam, element: 1, xi: [0.5]},
     to: {body: block, local: [-0.5, 0, 0]}, stiffness: -10,
     allow_negative: true}
  - {type: spring_damper, name: near, at: {body: beam, nearest: [0.8, 0.01, 0]},
     to: ground, anchor: [0.8, -0.3, 0], stiffness: 50, actuator: -1}
solver: {type: static, steps: 2}
output: {vtk: false}
probes:
  tip: {body: beam, node: last}
  f_tip: {kind: force_element, force: tip}
