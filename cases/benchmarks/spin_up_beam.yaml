# The spin-up beam of Simo & Vu-Quoc (1986), "On the dynamics of flexible
# beams under large overall motions - the plane case: Part II", J Appl
# Mech 53:855-863, sec. 6 (after Kane, Ryan & Banerjee 1987, J Guid
# Control Dyn 10:139-151): a beam L = 10 m, EA = 2.8e7 N, EI = 1.4e4 N m^2,
# rho A = 1.2 kg/m, clamped to a hub on the rotation axis, spun up to
# omega_s = 6 rad/s over T_s = 15 s by the prescribed angle
#   theta(t) = omega_s/T_s [t^2/2 + (T_s/(2 pi))^2 (cos(2 pi t/T_s) - 1)],
#   theta(t) = omega_s (t - T_s/2) after T_s,
# no gravity. Here: E = 7e10 Pa, A = 4e-4 m^2, I = 2e-7 m^4, rho = 3000
# kg/m^3 give those values; the hub is a rigid body on a revolute joint
# about z driven by the rotation motor (ramp spin_up: T_s), and the beam's
# root node is welded to it (position and the direction of r_x follow the
# hub; the root may stretch). Output: the tip's deflection in the rotating
# frame, v = -sin(theta) x_tip + cos(theta) y_tip (tests/
# check_spin_up_beam.py; the mesh and step study in docs/mechanisms.md).
# Reference history: tests/reference/spinup_beam_ws6.csv, a geometrically
# exact rod with the same root condition (independent code, peak lag
# -0.573786 m at 6.762 s); it is matched by `bending: exact`
# (--set bodies.1.bending=exact); the default `paper` measure lies 2.7e-5 m
# from it (its curvature carries the centrifugal stretch).
# A geometrically linear model diverges here (its first bending frequency,
# 3.8 rad/s, is below omega_s); the nonlinear beam stays bounded.
case: spin_up_beam
description: Simo-Vu-Quoc spin-up beam on a motor-driven hub
units: SI
parameters:
  L: 10
  n: 8                       # beam elements
materials:
  kane: {E: 7e10, nu: 0.3, rho: 3000}
bodies:
  - name: hub
    type: rigid_body
    mass: 1.0
    inertia: [0.01, 0.01, 0.01]
    origin: [0, 0, 0]
  - name: beam
    type: beam_line
    material: kane
    section: {A: 4e-4, I: 2e-7}
    bending: paper             # the default; exact: Reissner's rod
    start: [0, 0, 0]
    end: [L, 0, 0]
    elements: n
joints:
  - {type: revolute, name: bearing, at: {body: hub, local: [0, 0, 0]},
     to: ground, axis: [0, 0, 1]}
  - {type: motor, name: drive, at: {body: hub, local: [0, 0, 0]},
     to: ground, axis: [0, 0, 1], angle: 6, ramp: {spin_up: 15}}
  - {type: weld, name: root, at: {body: beam, node: first},
     to: {body: hub, local: [0, 0, 0]}}
solver:
  type: generalized_alpha      # or: --set solver.type=ida
  t_end: 20
  output_interval: 0.05
  generalized_alpha: {h: 1e-3, rho_inf: 0.9}
  ida: {formulation: ggl, rtol: 1e-7}
output:
  vtk: false
probes:
  tip: {body: beam, node: last}
  hub_x: {body: hub, local: [1, 0, 0]}
