# Fuzz seed (tests/fuzz/run.sh): rotational_spring_dampers about revolutes
# (a rigid body to ground, and between two rigid bodies) with a ramped
# actuator torque.
case: seed_rotational_spring_damper
bodies:
  - {name: link1, type: rigid_body, mass: 1.0, center_of_mass: [0.5, 0, 0],
     inertia: [1e-4, 0.0833, 0.0833], origin: [0, 0, 0]}
  - {name: link2, type: rigid_body, mass: 1.0, center_of_mass: [0.5, 0, 0],
     inertia: [1e-4, 0.0833, 0.0833], origin: [1, 0, 0]}
joints:
  - {type: revolute, name: shoulder, at: {body: link1, local: [0, 0, 0]},
     to: ground, axis: [0, 0, 1]}
  - {type: revolute, name: elbow, at: {body: link2, local: [0, 0, 0]},
     to: {body: link1, local: [1, 0, 0]}, axis: [0, 0, 1]}
force_elements:
  - {type: rotational_spring_damper, name: hip_spring, joint: shoulder,
     stiffness: 50, damping: 0.5, rest_angle: 0.2}
  - {type: rotational_spring_damper, name: elbow_drive, joint: elbow,
     damping: 0.1, torque: 1.5, ramp: {spin_up: 0.5}}
loads:
  - {type: gravity, value: [0, -9.81, 0]}
solver: {type: generalized_alpha, t_end: 0.05, output_interval: 0.01,
         generalized_alpha: {h: 1e-3, rho_inf: 0.9}}
output: {vtk: false}
probes:
  tip: {body: link2, local: [1, 0, 0]}
  elbow: {kind: force_element, force: elbow_drive}
