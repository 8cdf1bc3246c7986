# EXTREME: a load beyond the structure's limit point, under load control. A
# shallow circular arch (radius 10 m, opening angle 20 degrees: span 3.47 m,
# rise 0.152 m; square section 0.05 m, E = 2e11 Pa), pinned at both ends and
# kept in its plane, under a downward point load P at the crown, ramped to
# P_end in 40 increments. P_end is above the arch's limit load.
#
# What it stresses: the tangent stiffness goes singular at the limit point;
# load control cannot follow the unstable branch, so Newton has to find the
# far (inverted) equilibrium after the limit point or stop.
#
# What "stable" means here (tests/check_extreme.py): either the run snaps to
# the far branch and converges to load factor 1 (exit 0, the crown below the
# chord: uy < -rise), or it stops with exit 1 and a message that names the
# load factor and says that load control cannot pass a limit point (with
# solver.control: arc_length the way through); in both cases every output
# finite and probes.csv/summary.json complete up to the last converged step.
case: arch_snap
description: Shallow pinned arch loaded past its limit point under load control
units: SI
parameters:
  R: 10.0
  P_end: 2e5
materials:
  steel: {E: 2e11, nu: 0.3}
bodies:
  - name: arch
    type: beam_arc
    material: steel
    section: {shape: square, side: 0.05}
    center: [0, 0, 0]
    radius: R
    angles_deg: [80, 100]
    elements: 20
boundary_conditions:
  - {type: pin, at: {body: arch, node: first}}
  - {type: pin, at: {body: arch, node: last}}
  - {type: fix, at: {where: {z: 0}}, components: [z, rx.z]}
loads:
  - {type: point_force, at: {point: [0, R, 0]}, value: [0, -P_end, 0], ramp: linear}
solver:
  type: static
  steps: 40
output:
  vtk: false
probes:
  crown: [0, R, 0]
stability: {}
