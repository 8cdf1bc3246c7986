# The cantilever of cantilever.yaml released from a small static tip
# deflection (tip force P, deflection P L^3/(3 E I) = 1e-4 L: linear), then
# vibrating freely under generalized-alpha (no damping). Its tip
# displacement is dominated by the first bending mode (in y); the period
# measured from the zero crossings (tests/check_modal.py) is compared with
# the modal solver's first frequency of the same mesh.
case: modal_cantilever_release
description: Free vibration of the cantilever after a released tip load
units: SI
parameters:
  L: 1.0
  h: 0.01
  E: 2.1e11
  I: h^4/12
  P: 3e-4*E*I/L^2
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
loads:
  # the pre-load of the static solve, dropped by the dynamics
  - {type: point_force, at: {point: [L, 0, 0]}, value: [0, -P, 0], ramp: [[0, 0]]}
initial_state:
  static: {loads: [0], steps: 1}
solver:
  type: generalized_alpha
  t_end: 1.25
  output_interval: 5e-4
  generalized_alpha: {h: 2.5e-4, rho_inf: 0.8}
output:
  vtk: false
probes:
  tip: [L, 0, 0]
