# A benchmark of contact cost (docs/performance.md, "Contact"): a
# 1000-element steel cable (d = 10 mm) lying once around a fixed drum
# (radius 0.5 m, axis y) under gravity, every element in contact over
# part of the wrap, with bristle friction; 20 generalized-alpha steps.
# summary.json timings.force_elements_and_contact against the wall time
# is the contact's share of the step. Not a test: a measurement.
case: cable_on_drum
description: A 1000-element cable lying on a drum (contact cost)
units: SI
parameters:
  R: 0.5
  rc: 0.005
materials:
  steel: {E: 2.1e11, nu: 0.3, rho: 7850}
bodies:
  - name: cable
    type: beam_arc
    material: steel
    section: {shape: circle, diameter: 2*rc}
    center: [0, 0, 0]
    radius: R + rc
    angles_deg: [-80, 260]
    plane: zx
    elements: 1000
boundary_conditions:
  - {type: fix, at: {body: cable, where: {y: 0}}, components: [y, rx.y]}
  - {type: pin, at: {body: cable, node: first}}
  - {type: pin, at: {body: cable, node: last}}
loads:
  - {type: gravity, value: [0, 0, -9.81], ramp: constant}
contacts:
  - name: drum
    bodies: cable
    with: {cylinder: {point: [0, 0, 0], axis: [0, 1, 0], radius: R}}
    stiffness: 1e7
    damping: 1e3
    friction: {law: bristle, mu: 0.3, stiffness: 1e7}
solver:
  type: generalized_alpha
  t_end: 0.002
  output_interval: 0.001
  generalized_alpha: {h: 1e-4, rho_inf: 0.8}
output:
  vtk: false
