# Fuzz seed (tests/fuzz/run.sh): point_force at material points of a beam
# and of a shell (inside an element, and the nearest point), static.
case: seed_point_force_in_element
materials:
  steel: {E: 2.1e11, nu: 0.3, rho: 7850}
bodies:
  - {name: beam, type: beam_line, material: steel,
     section: {shape: square, side: 0.01}, start: [0, 0, 0], end: [1, 0, 0],
     elements: 4}
  - {name: plate, type: shell_parallelogram, material: steel, thickness: 0.01,
     lengths: [1, 0.5], elements: [4, 2], origin: [0, 1, 0]}
boundary_conditions:
  - {type: clamp, at: {point: [0, 0, 0]}}
  - {type: clamp, at: {body: plate, edge: i0}}
loads:
  - {type: point_force, point: {body: beam, element: 1, xi: [0.5]},
     value: [0, -1, 0]}
  - {type: point_force, point: {body: beam, nearest: [0.9, 0, 0]},
     value: [0, 0, -1], ramp: linear}
  - {type: point_force, point: {body: plate, element: 5, xi: [0.3, 0.6]},
     value: [0, 0, -10]}
solver: {type: static, steps: 1}
output: {vtk: false}
probes:
  tip: [1, 0, 0]
  p: {body: plate, element: 5, xi: [0.3, 0.6]}
