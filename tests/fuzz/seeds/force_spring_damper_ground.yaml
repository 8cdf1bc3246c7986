# Fuzz seed (tests/fuzz/run.sh): a spring_damper to a ground anchor with a
# force table, a damping table and a ramped actuator.
case: seed_spring_damper_ground
parameters:
  k: 100.0
bodies:
  - {name: mass, type: rigid_body, mass: 1.0, inertia: [1e-3, 1e-3, 1e-3],
     origin: [0, 0, 0]}
joints:
  - {type: prismatic, name: slide, at: {body: mass, local: [0, 0, 0]},
     to: ground, axis: [1, 0, 0]}
force_elements:
  - type: spring_damper
    name: spring
    at: {body: mass, local: [0, 0, 0]}
    to: ground
    anchor: [-1, 0, 0]
    rest_length: 0.9
    force_table: [[-0.2, -2*k*0.2], [0, 0], [0.2, k*0.2]]
    damping_table: [[-1, -0.4], [1, 0.4]]
    actuator: 2.0
    ramp: [[0, 0], [0.5, 1]]
solver: {type: generalized_alpha, t_end: 0.05, output_interval: 0.01,
         generalized_alpha: {h: 1e-3, rho_inf: 0.9}}
output: {vtk: false}
probes:
  x: {body: mass, local: [0, 0, 0]}
  spring: {kind: force_element, force: spring}
