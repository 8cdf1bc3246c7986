# Fuzz seed (tests/fuzz/run.sh): torque_motors, one with a prescribed
# torque and a ramp table, one with a DC motor's line.
case: seed_torque_motor
bodies:
  - {name: wheel, type: rigid_body, mass: 4.0, inertia: [0.3, 0.3, 0.5],
     origin: [0, 0, 0]}
  - {name: rotor, type: rigid_body,
     shape: {cylinder: {radius: 0.05, length: 0.02, axis: x}},
     density: 7800, origin: [0, 0, 0.5]}
joints:
  - {type: revolute, name: axle, at: {body: wheel, local: [0, 0, 0]},
     to: ground, axis: [0, 0, 1]}
  - {type: revolute, name: shaft, at: {body: rotor, local: [0, 0, 0]},
     to: {body: wheel, local: [0, 0, 0.5]}, axis: [1, 0, 0]}
force_elements:
  - {type: torque_motor, name: drive, joint: axle, torque: 2.0,
     ramp: [[0, 0], [0.1, 1], [1, 1]]}
  - {type: torque_motor, name: dc, joint: shaft, stall_torque: -0.5,
     free_speed: -100}
solver: {type: generalized_alpha, t_end: 0.05, output_interval: 0.01,
         generalized_alpha: {h: 1e-3, rho_inf: 0.9}}
output: {vtk: false}
probes:
  rim: {body: wheel, local: [1, 0, 0]}
  dc: {kind: force_element, force: dc}
