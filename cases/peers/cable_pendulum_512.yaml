# Peer problem of issue 7 (Project Chrono's ANCF cable benchmark, run there
# with 512 ChElementCableANCF, HHT alpha = -0.2, h = 1e-4): a cable pendulum
# pinned at one end by a spherical joint, started with the rigid rotation
# 4 rad/s about y (v_z = -4 x) under gravity along -y.
#   L = 1 m, d = 10 sqrt(1e-6/pi) m (A = 1e-4 m^2), I = pi d^4/64,
#   E = 1.6e6 Pa, rho = 320 kg/m^3, g = 9.81 m/s^2.
# Our element is the gradient-deficient ANCF beam of docs/beam-element.md
# (same kinematics as ChElementCableANCF: r and r_x per node, axial and
# bending energy, no torsion). HHT alpha = -0.2 is generalized-alpha with
# rho_inf = (1 + alpha)/(1 - alpha) = 2/3 (Chung-Hulbert family).
# t_end = 0.05 s (500 steps) is a timing run (docs/performance.md); the
# accuracy is compared with the converged reference of docs/performance.md
# (tip position at t = 0.05 s from a step refinement of this mesh).
case: cable_pendulum_512
description: Chrono's ANCF cable pendulum, 512 beam elements (issue 7)
units: SI
parameters:
  L: 1.0
  d: 10*sqrt(1e-6/pi)
materials:
  cable: {E: 1.6e6, nu: 0, rho: 320}
bodies:
  - name: cable
    type: beam_line
    material: cable
    section: {shape: circle, diameter: d}
    start: [0, 0, 0]
    end: [L, 0, 0]
    elements: 512
joints:
  - {type: spherical, name: pin, at: {body: cable, node: first}, to: ground}
initial_conditions:
  - {body: cable, velocity: [0, 0, 0], angular_velocity: [0, 4, 0], center: [0, 0, 0]}
loads:
  - {type: gravity, value: [0, -9.81, 0], ramp: constant}
solver:
  type: generalized_alpha
  t_end: 0.05
  output_interval: 0.01
  generalized_alpha: {h: 1e-4, rho_inf: 2/3}
output:
  vtk: false
probes:
  tip: {body: cable, node: last}
  mid: {point: [0.5, 0, 0], body: cable}
