# Peer problem of issue 7 (Project Chrono's ANCF shell benchmark, run there
# with 16x16 ChElementShellANCF_3423, HHT alpha = -0.2, h = 1e-3): a square
# plate clamped along the edge x = 0, released from rest under gravity
# along -z.  1 m x 1 m x 0.01 m, rho = 500 kg/m^3, E = 2.1e8 Pa, nu = 0.3.
# Our element is the gradient-deficient thin shell of docs/shell-element.md
# (9 coordinates per node: r, r_x, r_y; Kirchhoff-Love membrane and
# curvature energy). It differs from Chrono's ChElementShellANCF_3423 in
# kinematics: 3423 is a fully parameterized 4-node element with r and the
# transverse gradient r_z per node (6 coordinates per node, 6336 dofs on
# 32x32 against our 9504) and thickness integration with EAS/ANS; the two
# therefore converge to the same plate but not element by element.
# HHT alpha = -0.2 is generalized-alpha with rho_inf = 2/3.
# t_end = 0.1 s (100 steps) is a timing run (docs/performance.md); the
# accuracy is compared with the converged reference of docs/performance.md
# (corner deflection at t = 0.1 s from step and mesh refinement).
case: plate_gravity_16x16
description: Chrono's clamped ANCF plate under gravity, 16x16 thin shells (issue 7)
units: SI
parameters:
  n: 16
materials:
  plate: {E: 2.1e8, nu: 0.3, rho: 500}
bodies:
  - name: plate
    type: shell_parallelogram
    material: plate
    thickness: 0.01
    lengths: [1, 1]
    elements: [n, n]
boundary_conditions:
  - {type: clamp, at: {body: plate, edge: i0}}
loads:
  - {type: gravity, value: [0, 0, -9.81], ramp: constant}
solver:
  type: generalized_alpha
  t_end: 0.1
  output_interval: 0.01
  generalized_alpha: {h: 1e-3, rho_inf: 2/3}
output:
  vtk: false
probes:
  corner: {body: plate, corner: i1j0}
  mid_edge: {point: [1, 0.5, 0], body: plate}
