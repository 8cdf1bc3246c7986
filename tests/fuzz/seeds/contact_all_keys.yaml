# A small case with every contact key: a beam and a shell against ground
# primitives and a primitive on a rigid body, beams against beams and
# themselves (a seed of the case-loader fuzzer).
case: contact_all_keys
materials:
  steel: {E: 2.1e11, nu: 0.3, rho: 7850}
bodies:
  - {name: rod, type: beam_line, material: steel,
     section: {shape: circle, diameter: 0.01},
     start: [0, 0, 0.006], end: [1, 0, 0.006], elements: 4}
  - {name: bar, type: beam_line, material: steel, section: {A: 1e-4, I: 1e-9},
     start: [0.5, -0.5, 0.05], end: [0.5, 0.5, 0.05], elements: 4}
  - {name: sheet, type: shell_parallelogram, material: steel, thickness: 0.002,
     lengths: [0.5, 0.5], origin: [0, 1, 0.002], elements: [2, 2]}
  - {name: hub, type: rigid_body, mass: 1, inertia: [0.01, 0.01, 0.01],
     origin: [0, 0, 1]}
contacts:
  - name: floor
    bodies: [rod]
    with: {plane: {point: [0, 0, 0], normal: [0, 0, 1]}}
    stiffness: 1e7
    damping: 10
    onset: 1e-5
    points: 5
    max_penetration: 0.4
    initial_penetration: refused
    friction: {law: coulomb, mu: 0.3, slip_speed: 1e-3}
  - name: ball
    bodies: sheet
    offset: 0.001
    with: {sphere: {center: [0.25, 1.25, 0.2], radius: 0.1}}
    stiffness: 1e8
    friction: {law: bristle, mu: 0.2, stiffness: 1e8}
  - name: drum
    bodies: rod
    radius: 0.005
    with: {cylinder: {point: [0, 0, 1], axis: [0, 1, 0], radius: 0.2,
                      length: 0.1}, body: hub}
    stiffness: 1e7
  - name: cross
    bodies: rod
    with: {bodies: bar, radius: 0.005}
    stiffness: 1e8
    point_stiffness: 1e6
  - name: coil
    bodies: rod
    self: true
    stiffness: 1e8
    self_exclusion: 0.05
solver:
  type: generalized_alpha
  t_end: 0.001
  output_interval: 0.001
probes:
  floor: {kind: contact, contact: floor}
