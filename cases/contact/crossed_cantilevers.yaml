# Two crossed cantilevers: beam 1 along x (clamped at x = 0, L1 = 0.51 m)
# lies on beam 2 along y (clamped at y = -b, b = 0.5 m, 0.01 m beyond the
# crossing), touching it at x_c = 0.5 m; a tip force P pushes beam 1 onto
# beam 2 (steel, d = 10 mm, contact radii 5 mm). Point contact (the axes
# cross at 90 deg). Closed form (Euler-Bernoulli cantilevers as springs in
# series with the penalty, e.g. Timoshenko & Gere, Mechanics of Materials,
# deflections of cantilevers): the deflection of beam 1 at x_c under P at
# its tip and -F at x_c, less that of beam 2 under F at b, equals the
# penetration F / k_p + onset / 2 of the contact law:
#   F = (P x_c^2 (3 L1 - x_c) / (6 EI) - onset / 2)
#       / (x_c^3 / (3 EI) + b^3 / (3 EI) + 1 / k_p)
# checked within 1 % by tests/check_beam_contact.py.
case: crossed_cantilevers
description: Crossed cantilevers, the tip of one pushed onto the other
units: SI
parameters:
  P: 1.0
  d: 0.01
  L1: 0.51
  xc: 0.5
  b: 0.5
  over: 0.01
materials:
  steel: {E: 2.1e11, nu: 0.3, rho: 7850}
bodies:
  - name: upper
    type: beam_line
    material: steel
    section: {shape: circle, diameter: d}
    start: [0, 0, d]
    end: [L1, 0, d]
    elements: 10
  - name: lower
    type: beam_line
    material: steel
    section: {shape: circle, diameter: d}
    start: [xc, -b, 0]
    end: [xc, over, 0]
    elements: 10
node_sets:
  upper_root: {body: upper, node: first}
  lower_root: {body: lower, node: first}
  upper_tip: {body: upper, node: last}
boundary_conditions:
  - {type: clamp, at: upper_root}
  - {type: clamp, at: lower_root}
loads:
  - {type: point_force, at: upper_tip, value: [0, 0, -P], ramp: linear}
contacts:
  - name: crossing
    bodies: upper
    with: {bodies: lower}
    stiffness: 1e9           # N/m per m (line contact, near-parallel axes)
    point_stiffness: 1e7     # N/m (point contact: these axes cross)
    onset: 1e-8
solver:
  type: static
  steps: 4
output:
  vtk: false
probes:
  crossing: {kind: contact, contact: crossing}
  tip: {body: upper, node: last}
