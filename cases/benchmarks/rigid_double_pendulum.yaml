# A rigid double pendulum: two uniform rods (L = 1 m, m = 1 kg, centre of
# mass at mid-length, inertia m L^2/12 about it) joined by revolute joints
# about y, the first to ground at the origin, the second to the first's
# end; released at rest from the horizontal (both along +x) under gravity
# -z. Rigid bodies in natural coordinates (docs/mechanisms.md).
# Reference: the minimal-coordinate equations of motion (two angles; Lagrange,
# e.g. Greenwood, Principles of Dynamics, 2nd ed., 1988, sec. 6.2) integrated
# to 1e-10 by tests/rigid_mechanisms_reference.py; compared by
# tests/check_rigid_mechanisms.py (tip within 1e-6 m over 2 s, energy).
case: rigid_double_pendulum
description: Rigid double pendulum on revolute joints, released from horizontal
units: SI
parameters:
  L: 1.0
  m: 1.0
bodies:
  - name: link1
    type: rigid_body
    mass: m
    center_of_mass: [L/2, 0, 0]
    inertia: [1e-4, m*L^2/12, m*L^2/12]
    origin: [0, 0, 0]
  - name: link2
    type: rigid_body
    mass: m
    center_of_mass: [L/2, 0, 0]
    inertia: [1e-4, m*L^2/12, m*L^2/12]
    origin: [L, 0, 0]
joints:
  - {type: revolute, name: shoulder, at: {body: link1, local: [0, 0, 0]},
     to: ground, axis: [0, 1, 0]}
  - {type: revolute, name: elbow, at: {body: link2, local: [0, 0, 0]},
     to: {body: link1, local: [L, 0, 0]}, axis: [0, 1, 0]}
loads:
  - {type: gravity, value: [0, 0, -9.81], ramp: constant}
solver:
  type: generalized_alpha      # or: --set solver.type=ida
  t_end: 2.0
  output_interval: 0.01
  # h and the Newton tolerance for a tip error below 1e-6 m (measured
  # 3.3e-7 m against the reference) and an energy drift below 1e-5 of the
  # peak kinetic energy (6.1e-6) over 2 s: 40000 steps at rho_inf = 1,
  # where Newton's errors of one sign add up in the velocities
  # (docs/dynamics.md, "Newton's stopping test")
  generalized_alpha: {h: 5e-5, rho_inf: 1.0, tolerance: 1e-13}
  ida: {formulation: ggl, rtol: 1e-9}
output:
  vtk: false
probes:
  elbow: {body: link2, local: [0, 0, 0]}
  tip: {body: link2, local: [L, 0, 0]}
# `ancf bench`: every run's error against the exact reference at the output
# times (tests/reference/rigid_double_pendulum_exact.csv, written by
# tools/make_double_pendulum_reference.py from the minimal-coordinate
# equations; docs/benchmarks.md)
bench:
  reference: ../../tests/reference/rigid_double_pendulum_exact.csv
