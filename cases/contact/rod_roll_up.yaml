# A rod rolled up by an end moment past one full turn: a steel rod (d = 10
# mm, EI = 103.1 N m^2) clamped at x = 0, with a free rear part from x =
# -0.3 m and a front part of L = 1 m under an end moment about -y that
# rises to 1.2 x 2 pi EI / L (alone, the front part would close one circle
# at 1 and overlap itself beyond it: Euler's elastica of constant
# curvature M / EI). With self-contact the tip comes round onto the rear
# part and winds on along it, pressing it down: the turns touch but do
# not pass through each other (line contact: the parts are parallel).
# Planar: y and rx.y are fixed. Checked by
# tests/check_beam_contact.py: the distance between non-neighbouring parts
# of the axis never falls below 2 R minus the penetration the contact law
# gives for the largest line load.
case: rod_roll_up
description: A rod rolled past one turn by an end moment, with self-contact
units: SI
parameters:
  L: 1.0
  d: 0.01
  EI: 2.1e11*pi*d^4/64
  M: 2*pi*EI/L
  f: 1.2              # the final moment over the one that closes a circle
materials:
  steel: {E: 2.1e11, nu: 0.3, rho: 7850}
bodies:
  - name: rod
    type: beam_line
    material: steel
    section: {shape: circle, diameter: d}
    start: [-0.3, 0, 0]
    end: [L, 0, 0]
    elements: 78
    bending: exact
node_sets:
  root: {point: [0, 0, 0]}
  tip: {body: rod, node: last}
boundary_conditions:
  - {type: clamp, at: root}
  - {type: fix, at: {body: rod, where: {y: 0}}, components: [y, rx.y]}
loads:
  # fast to 0.8 of the moment (the rod closes 0.96 of a circle, no
  # contact yet), then slowly, so that the tip moves less than the contact
  # radius per load step once it is in contact (2 pi 0.24 m / 720 = 2 mm)
  - {type: end_moment, at: tip, value: [0, -f*M, 0],
     ramp: [[0, 0], [0.1, 0.8], [1, 1]]}
contacts:
  - name: self
    bodies: rod
    self: true
    stiffness: 1e9        # N/m per m: 1 um sinks under 1 kN/m
    onset: 1e-6
    points: 4
solver:
  type: static
  steps: 800
  max_iterations: 50
  # the penalty (1e9 N/m per m) times the coordinates' round-off (1e-16 m)
  # floors the residual at ~1e-7 N/m, 1e-10 of the load scale (~1e3)
  tolerance: 1e-8
output:
  vtk: false
probes:
  self: {kind: contact, contact: self}
  tip: tip
