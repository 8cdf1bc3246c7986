# Cantilever natural frequencies: a straight steel beam (L = 1 m, square
# section h = 10 mm) clamped at x = 0, free at x = L, linearised about its
# straight reference state. Closed form (Euler-Bernoulli, no rotary inertia
# or shear: slenderness L/h = 100):
#   omega_n = (beta_n L)^2 sqrt(E I / (rho A L^4)),
#   beta_n L = 1.87510407, 4.69409113, 7.85475744, 10.99554073
# (roots of cos(bL) cosh(bL) = -1; Blevins, Formulas for Natural Frequency
# and Mode Shape, 1979, Table 8-1; Rao, Vibration of Continuous Systems,
# 2007, Sec. 11.5). The section is square, so every bending frequency
# appears twice (bending in y and in z); the first axial mode,
# f = (1/4L) sqrt(E/rho) = 1293 Hz, lies above the tenth bending mode here.
# tests/check_modal.py runs it at elements = 16 and 32 (--set).
case: modal_cantilever
description: Clamped-free steel beam, lowest bending frequencies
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
boundary_conditions:
  - {type: clamp, at: {point: [0, 0, 0]}}
solver:
  type: modal
  modes: 8
output:
  vtk: true
probes:
  tip: [L, 0, 0]
