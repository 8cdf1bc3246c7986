# EXTREME: a nearly inextensible pendulum. The Berzeri-Shabana flexible
# pendulum (cases/benchmarks/flexible_pendulum.yaml: L = 1.2 m,
# A = 0.0018 m^2, I = 1.215e-8 m^4, rho = 5540 kg/m^3, pinned by a spherical
# joint, released from horizontal under gravity) with E raised by `stiffening`
# (1e4 and 1e6 in the suite, E = 7e9 and 7e11 Pa).
#
# What it stresses: the axial modes. The lowest axial frequency of the
# pinned-free bar is (pi/2L) sqrt(E/rho) = 1.5e3 rad/s at 1e4 and 1.5e4 rad/s
# at 1e6, i.e. periods of 4.2e-3 s and 4.2e-4 s against the output interval
# of 1e-2 s and steps of 1e-3 s and 1e-2 s (h omega up to 150): the axial
# stiffness makes the problem stiff while the motion is nearly rigid.
#
# What "stable" means here (the stability: block below, checked by the
# engine and by tests/check_extreme.py, which runs generalized-alpha with
# rho_inf 0, 0.5 and 1 at h = 1e-3 and 1e-2 and IDA):
#   - every output finite, the run reaches t_end;
#   - the joint holds: |Phi| <= 1e-8 m at every output (the index-3
#     integrators enforce Phi = 0 to the Newton tolerance);
#   - the total energy never grows by more than 1% of the largest kinetic
#     energy (no damping: the exact solution conserves it; numerical
#     dissipation may only remove energy, and the 1% allows for the
#     O(h^2) energy error of a second-order method at h = 1e-2 on a swing of
#     period ~2 s, which can be of either sign while it oscillates).
case: inextensible_pendulum
description: Flexible pendulum with E raised 1e4..1e6 (stiff axial modes)
units: SI
parameters:
  L: 1.2
  stiffening: 1e4
materials:
  stiff: {E: 0.7e6*stiffening, nu: 0, rho: 5540}
bodies:
  - name: beam
    type: beam_line
    material: stiff
    section: {A: 0.0018, I: 1.215e-8}
    start: [0, 0, 0]
    end: [L, 0, 0]
    elements: 8
joints:
  - {type: spherical, name: pin, at: {body: beam, node: first}, to: ground}
loads:
  - {type: gravity, value: [0, 0, -9.81], ramp: constant}
solver:
  type: generalized_alpha
  t_end: 1.0
  output_interval: 0.01
  generalized_alpha: {h: 1e-3, rho_inf: 0.5}
  ida: {formulation: ggl, rtol: 1e-6}
output:
  vtk: false
probes:
  tip: {body: beam, node: last}
stability:
  energy_growth: 0.01
  constraint_position: 1e-8
