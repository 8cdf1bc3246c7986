# A straight steel rod (L = 1 m, circular section d = 10 mm, contact
# radius R = 5 mm, m' = rho A = 0.6165 kg/m) dropped onto the ground plane
# z = 0 under gravity from a gap `gap` (its lowest point), tilted by `tilt`
# about y (one end first: the impact also excites bending). Frictionless
# penalty contact (k per unit length and depth, onset depth `onset`).
#   Contact time of the linear penalty (a rod falling flat): half a period
#   of its mass on the spring, t_c = pi sqrt(m'/k) = 0.78 ms at k = 1e7
#   N/m^2 (39 steps of h = 2e-5 s).
#   Rest penetration for the line load w = m' g (flat, damped, or static):
#   f = k (p - onset/2) = w  ->  p = w/k + onset/2 (when w/k >= onset/2).
# Checked by tests/check_contact_dynamics.py (energy conservation over
# several bounces without damping, rho_inf = 1; the damped rest against a
# static run and the closed form; generalized-alpha against IDA).
# The rigid motions a frictionless plane does not resist (which would
# leave a static run singular) are held by boundary conditions: y and
# r_x.y of every node (the motion stays in the plane xz) and x of the
# middle node (a vertical guide there: by symmetry it carries no load when
# the rod falls flat; tilted, its reaction does no work, a fixed
# coordinate does not move, so the system stays conservative).
case: drop_beam
description: A rod dropped onto the ground plane (bounce, rest)
units: SI
parameters:
  L: 1.0
  d: 0.01
  gap: 0.005             # initial height of the lowest point above contact
  tilt_deg: 0.5          # about y: the end x = L starts lower
  k: 1e7                 # N/m per m of length
  onset: 5e-5            # m (0.01 of the contact radius)
  c: 0.0                 # contact damping, N s/m per m of length
  z0: d/2 + gap
materials:
  steel: {E: 2.1e11, nu: 0.3, rho: 7850}
bodies:
  - name: rod
    type: beam_line
    material: steel
    section: {shape: circle, diameter: d}
    start: [0, 0, z0 + L*sin(tilt_deg*pi/180)]
    end: [L*cos(tilt_deg*pi/180), 0, z0]
    elements: 8
boundary_conditions:
  - {type: fix, at: {body: rod, where: {y: 0}}, components: [y, rx.y]}
  - {type: fix, at: {body: rod, node: 4}, components: [x]}
loads:
  - {type: gravity, value: [0, 0, -9.81], ramp: constant}
contacts:
  - name: ground
    bodies: rod
    with: {plane: {point: [0, 0, 0], normal: [0, 0, 1]}}
    stiffness: k
    onset: onset
    damping: c
solver:
  type: generalized_alpha
  t_end: 0.3
  output_interval: 1e-3
  generalized_alpha: {h: 2e-5, rho_inf: 1.0}
  ida: {rtol: 1e-6}
  steps: 10
output:
  vtk: false
probes:
  left: {body: rod, node: first}
  mid: {body: rod, node: 4}
  right: {body: rod, node: last}
  ground: {kind: contact, contact: ground}
