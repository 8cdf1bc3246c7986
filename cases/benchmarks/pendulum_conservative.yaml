# A conservative, undamped test for the integrators: a steel-like flexible
# pendulum (the Berzeri-Shabana geometry, 1.2 m, pinned by a spherical joint,
# released from horizontal under gravity) with E = 5e7 Pa: flexible enough
# to bend visibly, smooth enough for clean convergence studies, 1 s in well
# under a second. No damping: the total energy (kinetic + strain + gravity
# potential) is conserved by the exact solution; its drift measures the
# integrator (tests/check_dynamics.py).
case: pendulum_conservative
description: Undamped flexible pendulum for energy, order and agreement checks
units: SI
parameters:
  L: 1.2
materials:
  mat: {E: 5e7, nu: 0, rho: 5540}
bodies:
  - name: beam
    type: beam_line
    material: mat
    section: {A: 0.0018, I: 1.215e-8}
    start: [0, 0, 0]
    end: [L, 0, 0]
    elements: 4
joints:
  - {type: spherical, name: pin, at: {body: beam, node: first}, to: ground}
loads:
  - {type: gravity, value: [0, 0, -9.81], ramp: constant}
solver:
  type: generalized_alpha
  t_end: 1.0
  output_interval: 0.01
  generalized_alpha: {h: 1e-3, rho_inf: 1.0}
  ida: {formulation: index3, rtol: 1e-6}
output:
  vtk: false
probes:
  tip: {body: beam, node: last}
