# A rigid pendulum driven by a constant torque: a uniform rod (L = 1 m,
# m = 1 kg, centre of mass at mid-length, inertia m L^2/12 about it) on a
# revolute joint about z at its end, no gravity, from rest along +x, under
# a torque tau = 1 N m about z (loads.0; frame: world, or frame: body about
# the body-fixed axis c = z, the same motion) or a force F at the tip
# normal to the rod (loads.1, follow: body: the torque F L; F = 0 unless
# set). Closed form (Euler's equation about a fixed axis, e.g. Meriam &
# Kraige, Engineering Mechanics: Dynamics, sec. 6/4): I_O = m L^2/3,
# theta'' = tau / I_O = 3 rad/s^2 for all t, theta = tau t^2 / (2 I_O), and
# the kinetic energy gained equals the work tau theta (2 pi tau = 6.2832 J
# over one turn, reached at t = sqrt(4 pi I_O / tau) = 2.0466 s). Checked
# by tests/check_torque_loads.py in generalized-alpha and IDA.
case: torque_pendulum
description: A rigid pendulum spun up by a constant torque, no gravity
units: SI
parameters:
  L: 1.0
  m: 1.0
  tau: 1.0
  F: 0.0
bodies:
  - name: link
    type: rigid_body
    mass: m
    center_of_mass: [L/2, 0, 0]
    inertia: [1e-4, m*L^2/12, m*L^2/12]
    origin: [0, 0, 0]
joints:
  - {type: revolute, name: pivot, at: {body: link, local: [0, 0, 0]},
     to: ground, axis: [0, 0, 1]}
loads:
  - {type: torque, body: link, value: [0, 0, tau], frame: world,
     ramp: constant}
  - {type: point_force, point: {body: link, local: [L, 0, 0]},
     value: [0, F, 0], follow: body, ramp: constant}
solver:
  type: generalized_alpha      # or: --set solver.type=ida
  t_end: 2.1
  output_interval: 0.01
  generalized_alpha: {h: 1e-4, rho_inf: 1.0, tolerance: 1e-12}
  ida: {formulation: ggl, rtol: 1e-10}
output:
  vtk: false
probes:
  tip: {body: link, local: [L, 0, 0]}
