# Euler's column: a straight steel column welded to ground at its base (a
# weld joint, 5 rows: the root's position and the direction of its
# tangent), compressed by a dead tip load P up to 1.5 P_cr with
#   P_cr = pi^2 E I / (4 L^2)
# (clamped-free, Timoshenko & Gere, Theory of Elastic Stability, 2nd ed.
# 1961, Sec. 2.1). Load control keeps the straight state; its tangent on
# the joint's manifold has 0 negative eigenvalues below P_cr and 2 above
# (the square section buckles alike in both planes), so the count changes
# at load factor t = P_cr / (1.5 P_cr) = 2/3, between the steps 0.65 and
# 0.70 of 20 equal increments; the eigenvalue nearest zero passes zero
# there (linear in P: its interpolated zero within 1e-3 of 2/3; 8 cubic
# elements give P_cr to ~1e-6, the shortening P/EA ~ 1e-6 too).
# tests/check_stability.py.
case: stability_column
description: Welded column under a tip load through Euler's buckling load
units: SI
parameters:
  L: 1.0
  h: 0.01
  E: 2.1e11
  I: h^4/12
  P_cr: pi^2*E*I/(4*L^2)
  P: 1.5*P_cr
materials:
  steel: {E: E, nu: 0.3, rho: 7850}
bodies:
  - name: column
    type: beam_line
    material: steel
    section: {shape: square, side: h}
    start: [0, 0, 0]
    end: [0, L, 0]
    elements: 8
joints:
  - {type: weld, name: base, at: {body: column, node: first}, to: ground}
loads:
  - {type: point_force, at: {body: column, node: last}, value: [0, -P, 0]}
solver:
  type: static
  steps: 20
output:
  vtk: false
probes:
  tip: {body: column, node: last}
