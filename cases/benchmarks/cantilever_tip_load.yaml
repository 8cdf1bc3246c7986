# Small-load cantilever: a straight beam clamped at x = 0 with a transverse
# tip force P, small enough that the response is linear. Closed form
# (Euler-Bernoulli): tip deflection P L^3 / (3 E I)
# (tests/reference/cantilever_tip_load_closed_form.csv). With P L^2/(E I) =
# 3e-4 the geometric nonlinearity changes the deflection by ~1e-8 relative,
# far below the 0.1% tolerance; cubic Hermite elements are exact for the
# cubic deflection line at the nodes, so 4 elements suffice.
case: cantilever_tip_load
description: Straight cantilever under a small tip force, against P L^3/(3 E I)
units: SI
parameters:
  L: 1.0
  h: 0.01             # square section side
  E: 2.1e11
  I: h^4/12
  P: 1e-4*E*I/L^2     # small: tip deflection P L^3/(3EI) = 3.3e-5 L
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
  - {type: point_force, at: {point: [L, 0, 0]}, value: [0, -P, 0]}
solver:
  type: static
  steps: 1
output:
  vtk: false
probes:
  tip: [L, 0, 0]
