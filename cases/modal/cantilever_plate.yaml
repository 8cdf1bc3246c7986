# A square cantilever plate (clamped along one edge, the other three free):
# its lowest natural frequencies, lambda = omega a^2 sqrt(rho h / D),
# D = E h^3 / (12 (1 - nu^2)), against converged Rayleigh-Ritz values
# (tests/reference/cfff_plate_ritz.csv, independent code, correct to about
# 1e-5): 3.471003, 8.506216, 21.283944, 27.198699, 30.954306 (nu = 0.3).
# Leissa, Vibration of Plates, NASA SP-160 (1969), Table 4.20 (a/b = 1,
# few-term Ritz, upper bounds) gives 3.492, 8.525, 21.43, 27.33, 31.11
# (tests/reference/leissa1969_cantilever_plate.csv), 0.2-0.7 % above.
# 1 m x 1 m steel, h = 1 cm: thin (a/h = 100), so Kirchhoff's theory, which
# the thin shell element implements, applies; membrane modes lie far above.
case: modal_cantilever_plate
description: Square cantilever plate, lowest natural frequencies (Leissa 1969)
units: SI
parameters:
  a: 1.0
  h: 0.01
  n: 16
materials:
  steel: {E: 2.1e11, nu: 0.3, rho: 7850}
bodies:
  - name: plate
    type: shell_parallelogram
    material: steel
    thickness: h
    lengths: [a, a]
    elements: [n, n]
boundary_conditions:
  - {type: clamp, at: {body: plate, edge: i0}}
solver:
  type: modal
  modes: 5
output:
  vtk: false
probes:
  corner: {body: plate, corner: i1j0}
