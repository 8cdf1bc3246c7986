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
# What "stable" means here (tests/check_extreme.py):
#   - every run: every output finite, t_end reached, |Phi| <= 1e-8 m (below);
#   - generalized-alpha with rho_inf 0.5 and 0.9 at the case's step
#     h = 1e-3 (2 million steps, none rejected): the energy must not grow:
#     at most 1e-3 of the largest kinetic energy above its initial value (the
#     test adds --set stability.energy_growth=1e-3; numerical dissipation
#     removes energy, the margin covers the oscillation of the computed
#     energy within a swing). Measured: growth 0 for both, the energy decays
#     by 82% of the largest kinetic energy over 2000 s;
#   - IDA (GGL, rtol 1e-4, over the first 200 s: the full 2000 s take 11.5
#     million steps, 150 s): bounded, no growth beyond 1e-3 either.
# Measured and NOT bounded:
#   - generalized-alpha with rho_inf = 1 (and 0.99). Its energy stays within
#     3% for the first 20 s, then grows: 1.2 times the largest initial
#     kinetic energy within 60 s at h = 1e-3; over 2000 s at h = 5e-3 the
#     kinetic energy reaches 19 times its initial maximum (rho_inf = 0.99:
#     growth 0.46). The same happens with the pin as a boundary condition
#     (no multipliers), so it is not the index-3 constraint but the known
#     energy instability of the trapezoidal rule (the rho_inf = 1 limit) on
#     geometrically nonlinear elastodynamics with stiff axial modes (Simo &
#     Tarnow 1992, ZAMP 43:757-792; Crisfield & Shi 1994, IJNME
#     37:1897-1913; Kuhl & Crisfield 1999, IJNME 45:569-599), which only
#     energy-conserving or energy-decaying schemes avoid. The suite runs
#     rho_inf = 1 over 200 s and prints its figures, checking only that it
#     stays finite and on the constraint.
#   - rho_inf = 0.9 at h = 2.5e-3 and 5e-3: Newton fails on 5e4 to 1.3e5
#     steps, each retried with halved steps, and the energy gains 0.8% to
#     19% through these step changes (at 1e-3: no failure, no gain).
# Use rho_inf <= 0.9 at a step that Newton meets without halving (or IDA)
# for long runs.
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
  generalized_alpha: {h: 1e-3, rho_inf: 0.5}
  ida: {formulation: ggl, rtol: 1e-6}
output:
  vtk: false
probes:
  tip: {body: beam, node: last}
stability:
  constraint_position: 1e-8
