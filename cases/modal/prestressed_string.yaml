# Prestressed string: a thin steel wire (d = 2 mm, L = 1 m) pinned at
# x = 0 and held transversely at x = L, pulled along its axis by a dead
# end force T = 100 N. `about: static` runs the static solver first and
# linearises about the tensioned equilibrium, so the tangent stiffness
# carries the prestress.
# Closed form: a pinned-pinned Euler-Bernoulli beam under a constant axial
# tension T (Blevins, Formulas for Natural Frequency and Mode Shape, 1979,
# Table 8-8, case "pinned-pinned with axial load"; exact for this case):
#   f_n = (n / (2 L)) sqrt(T / (rho A)) sqrt(1 + n^2 pi^2 E I / (T L^2)).
# With n^2 pi^2 E I / (T L^2) = 0.0155 n^2 the bending correction of the
# taut-string value f_1 = (1/(2L)) sqrt(T/(rho A)) = 31.84 Hz is +0.77%.
# The axial stretch T/(E A) = 1.6e-4 lengthens the wire (and thins its
# mass per length) by that much: its effect on f_1 is below 1e-4.
# Every transverse frequency appears twice (y and z).
# `--set solver.about=reference` gives the untensioned wire:
# f_1 = (pi / (2 L^2)) sqrt(E I / (rho A)) = 3.96 Hz.
case: modal_prestressed_string
description: Tensioned pinned-pinned wire, transverse frequencies about the static state
units: SI
parameters:
  L: 1.0
  d: 0.002
  E: 2.0e11
  T: 100
materials:
  steel: {E: E, nu: 0.3, rho: 7850}
bodies:
  - name: wire
    type: beam_line
    material: steel
    section: {shape: circle, diameter: d}
    start: [0, 0, 0]
    end: [L, 0, 0]
    elements: 32
boundary_conditions:
  - {type: pin, at: {point: [0, 0, 0]}}
  - {type: fix, at: {point: [L, 0, 0]}, components: [y, z]}
loads:
  - {type: point_force, at: {point: [L, 0, 0]}, value: [T, 0, 0]}
solver:
  type: modal
  modes: 4
  about: static
  steps: 2
output:
  vtk: false
probes:
  end: [L, 0, 0]
