# A flexible arm: a rigid hub on a revolute joint about z to ground, with an
# ANCF beam (L = 1 m, an aluminium strip 50 x 2 mm: E = 7e10 Pa, rho =
# 2700 kg/m^3, EI = 2.33 N m^2 in the plane of motion, rho A = 0.27 kg/m)
# welded to it at its root, no gravity. The hub is driven by a torque from
# a program: examples/flexible_arm.py closes a PD loop tau = Kp (theta_ref
# - theta) - Kd omega on the hub's angle through ancf.Simulation's
# add_torque (include/ancf/ancf.h, ancf_sim_add_torque). Without a
# controller (this file alone) nothing moves.
# Sizes: the arm's inertia about the axis J = J_hub + rho A L^3/3 = 0.1
# kg m^2; the clamped beam's first bending frequency 1.875^2 sqrt(EI /
# (rho A L^4)) = 10.3 rad/s (e.g. Meirovitch, Elements of Vibration
# Analysis, 2nd ed., sec. 5.10), above the loop's 2 rad/s.
case: flexible_arm
description: A beam welded to a hub on a revolute joint, for a hub torque controller
units: SI
parameters:
  L: 1.0
  n: 8                       # beam elements
materials:
  aluminium: {E: 7e10, nu: 0.33, rho: 2700}
bodies:
  - name: hub
    type: rigid_body
    mass: 1.0
    inertia: [0.01, 0.01, 0.01]
    origin: [0, 0, 0]
  - name: beam
    type: beam_line
    material: aluminium
    section: {A: 1e-4, I: 0.05*0.002^3/12}
    start: [0, 0, 0]
    end: [L, 0, 0]
    elements: n
joints:
  - {type: revolute, name: bearing, at: {body: hub, local: [0, 0, 0]},
     to: ground, axis: [0, 0, 1]}
  - {type: weld, name: root, at: {body: beam, node: first},
     to: {body: hub, local: [0, 0, 0]}}
solver:
  type: generalized_alpha
  t_end: 10
  output_interval: 0.01
  generalized_alpha: {h: 1e-3, rho_inf: 0.9}
  ida: {formulation: ggl, rtol: 1e-8}
output:
  vtk: false
probes:
  tip: {body: beam, node: last}
