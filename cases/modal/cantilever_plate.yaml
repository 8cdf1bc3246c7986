# A square cantilever plate (clamped along one edge, the other three free):
# its lowest natural frequencies against Leissa, Vibration of Plates, NASA
# SP-160 (1969), Table 4.20 (a/b = 1, nu = 0.3, Ritz solution):
#   lambda = omega a^2 sqrt(rho h / D) = 3.492, 8.525, 21.43, 27.33, 31.11,
# D = E h^3 / (12 (1 - nu^2)) (tests/reference/leissa1969_cantilever_plate.csv).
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
