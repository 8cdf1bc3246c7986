# Fuzz seed (tests/fuzz/run.sh): the torque load (dead and about body
# axes) and point_force at a rigid body's point following the body.
case: seed_torque_point_force
bodies:
  - {name: link, type: rigid_body, mass: 1.0, center_of_mass: [0.5, 0, 0],
     inertia: [1e-4, 0.0833, 0.0833], origin: [0, 0, 0]}
joints:
  - {type: revolute, name: pivot, at: {body: link, local: [0, 0, 0]},
     to: ground, axis: [0, 0, 1]}
loads:
  - {type: torque, body: link, value: [0, 0, 1.0], frame: world,
     ramp: constant}
  - {type: torque, body: link, value: [0, 0, 0.5], frame: body,
     ramp: [[0, 0], [1, 1]]}
  - {type: point_force, point: {body: link, local: [1, 0, 0]},
     value: [0, 1, 0], follow: body, ramp: constant}
  - {type: point_force, point: {body: link, node: first}, value: [1, 0, 0],
     follow: world}
solver: {type: generalized_alpha, t_end: 0.05, output_interval: 0.01,
         generalized_alpha: {h: 1e-3, rho_inf: 0.9}}
output: {vtk: false}
probes:
  tip: {body: link, local: [1, 0, 0]}
