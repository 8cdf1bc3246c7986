# A cantilever (L = 1 m, square section h = 0.01 m, E = 2.1e11 Pa) under a
# small transverse force P inside an element: loads.0 at {body: beam,
# element: 1, xi: [0.5]}, the middle of the second of 4 elements, a =
# 0.375 m from the root. Euler-Bernoulli (e.g. Roark's Formulas for Stress
# and Strain, 7th ed., table 8.1 case 1a): tip deflection
#   w_tip = P a^2 (3 L - a) / (6 E I).
# P = 1e-4 EI/L^2 keeps w/L ~ 1e-5, so the geometric nonlinearity of the
# ANCF beam is of relative size (w/L)^2 ~ 1e-10. Checked by
# tests/check_torque_loads.py.
case: cantilever_point_in_element
description: Cantilever under a force at mid-element, against P a^2 (3L - a)/(6 EI)
units: SI
parameters:
  L: 1.0
  h: 0.01
  E: 2.1e11
  I: h^4/12
  P: 1e-4*E*I/L^2
materials:
  steel: {E: E, nu: 0.3, rho: 7850}
bodies:
  - name: beam
    type: beam_line
    material: steel
    section: {shape: square, side: h}
    start: [0, 0, 0]
    end: [L, 0, 0]
    elements: 4
boundary_conditions:
  - {type: clamp, at: {point: [0, 0, 0]}}
loads:
  - {type: point_force, point: {body: beam, element: 1, xi: [0.5]},
     value: [0, -P, 0]}
solver:
  type: static
  steps: 1
output:
  vtk: false
probes:
  tip: [L, 0, 0]
  load_point: {body: beam, element: 1, xi: [0.5]}
