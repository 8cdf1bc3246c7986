# Free-free beam natural frequencies: the steel beam of cantilever.yaml
# (L = 1 m, square section h = 10 mm) with no support, linearised about
# its straight reference state. The gradient-deficient beam (positions
# and the tangent r_x per node) has no rotation about its own axis, so
# the rigid-body modes are five: three translations and the two rotations
# about the transverse axes, all at frequency 0 (reported as 0 below the
# threshold of docs/modal.md). Then the flexible modes, in pairs (square
# section); Euler-Bernoulli closed form
#   omega_n = (beta_n L)^2 sqrt(E I / (rho A L^4)),
#   beta_n L = 4.73004074, 7.85320462, 10.9956078
# (roots of cos(bL) cosh(bL) = 1; Blevins, Formulas for Natural Frequency
# and Mode Shape, 1979, Table 8-1).
case: modal_free_free_beam
description: Free-free steel beam, rigid-body modes and the first bending pair
units: SI
parameters:
  L: 1.0
  h: 0.01
  E: 2.1e11
materials:
  steel: {E: E, nu: 0.3, rho: 7850}
bodies:
  - name: beam
    type: beam_line
    material: steel
    section: {shape: square, side: h}
    start: [0, 0, 0]
    end: [L, 0, 0]
    elements: 16
solver:
  type: modal
  modes: 9
output:
  vtk: false
probes:
  tip: [L, 0, 0]
