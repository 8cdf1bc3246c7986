# Cantilever under its own weight, small deflection: checks the consistent
# gravity load of the beam element. Closed form (Euler-Bernoulli):
# tip deflection q L^4/(8 E I), q = rho A g
# (tests/reference/cantilever_self_weight_closed_form.csv). Cubic Hermite
# elements with consistent loads give exact nodal deflections of the linear
# Euler-Bernoulli beam, so 4 elements suffice; tip deflection 5.5e-3 L makes
# the geometric nonlinearity ~ (delta/L)^2 ~ 3e-5 relative, below the 0.1%
# tolerance.
case: cantilever_self_weight
description: Straight steel cantilever bending under gravity, against q L^4/(8 E I)
units: SI
parameters:
  L: 1.0
  h: 0.01
materials:
  steel: {E: 2.1e11, nu: 0.3, rho: 7850}
bodies:
  - name: beam
    type: beam_line
    material: steel
    section: {shape: square, side: h}
    start: [0, 0, 0]
    end: [L, 0, 0]
    elements: 4
boundary_conditions:
  - {type: clamp, at: {body: beam, node: first}}
loads:
  - {type: gravity, value: [0, -9.81, 0]}
solver:
  type: static
  steps: 2
output:
  vtk: false
probes:
  tip: {body: beam, node: last}
