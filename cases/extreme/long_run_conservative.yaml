# EXTREME: a long run of the undamped conservative case. The flexible
# pendulum of cases/benchmarks/pendulum_conservative.yaml (Berzeri-Shabana
# geometry, L = 1.2 m, E = 5e7 Pa, 4 elements, pinned by a spherical joint,
# released from horizontal under gravity, no damping) for 2000 s: about 1000
# periods of its lowest mode, the large-amplitude swing (period 1.9-2.0 s,
# measured from the tip's crossings of x = 0 over the first 20 s; the
# flexible modes exchange energy with it, so it is not exactly periodic).
#
# What it stresses: the long-time behaviour of the integrators on a
# Hamiltonian system with constraints: energy drift accumulates over 1e5 to
# 1e6 steps.
#
# What "stable" means here (tests/check_extreme.py runs generalized-alpha
# with rho_inf 0.5 and 1 at h = 5e-3, and IDA):
#   - every output finite and t_end reached; |Phi| <= 1e-8 m (below);
#   - rho_inf < 1: the energy must not grow: at most 1e-3 of the largest
#     kinetic energy above its initial value (the test adds
#     --set stability.energy_growth=1e-3; numerical dissipation removes
#     energy, the margin covers the oscillation of the computed energy
#     within a swing);
#   - rho_inf = 1 and IDA: the energy stays bounded: no secular growth, the
#     largest excess over the initial energy in the second half of the run
#     at most 1% (of the largest kinetic energy) above that of the first
#     half. Measured: generalized-alpha with rho_inf = 1 gains 13-16% in the
#     first 5 s (the first swings, with Newton failures and step halvings at
#     the bottom of the swing) and then stays within 8-16% for 2000 s: the
#     trapezoidal limit of generalized-alpha conserves energy only for
#     linear systems (Simo & Tarnow 1992, ZAMP 43:757-792; Kuhl & Crisfield
#     1999, IJNME 45:569-599), so bounded is what it promises here, not
#     conserved.
case: long_run_conservative
description: Undamped flexible pendulum for 2000 s (about 1000 swings)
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
  t_end: 2000
  output_interval: 0.5
  generalized_alpha: {h: 5e-3, rho_inf: 0.5}
  ida: {formulation: ggl, rtol: 1e-6}
output:
  vtk: false
probes:
  tip: {body: beam, node: last}
stability:
  constraint_position: 1e-8
