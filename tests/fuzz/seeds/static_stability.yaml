# Fuzz seed: the stability check of static equilibria (solver.inertia,
# stability.require_stable) on a planar pinned pendulum with a joint.
case: seed_static_stability
units: SI
materials:
  steel: {E: 2.1e11, nu: 0.3, rho: 7850}
bodies:
  - {name: beam, type: beam_line, material: steel,
     section: {shape: square, side: 0.01}, start: [0, 0, 0], end: [0, -1, 0],
     elements: 2}
boundary_conditions:
  - {type: fix, at: {body: beam, where: {z: 0}}, components: [z, rx.z]}
joints:
  - {type: prescribed, name: pivot, at: {body: beam, node: first},
     components: [x, y], value: 0}
loads:
  - {type: gravity, value: [0, -9.81, 0]}
solver: {type: static, steps: 2, inertia: auto}
stability: {require_stable: true}
output: {vtk: false}
probes:
  tip: {body: beam, node: last}
