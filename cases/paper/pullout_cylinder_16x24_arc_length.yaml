# The pull-out cylinder of pullout_cylinder_16x24.yaml (same data, frame,
# mesh, symmetry conditions and load: see the comments there; Sze, Liu, Lo
# 2004, Finite Elem Anal Des 40:1551-1569, test 3.5; Liu, Tian, Hu 2012,
# Sect. 6.3), solved with arc-length continuation (solver.control:
# arc_length, docs/continuation.md) instead of load control, so that the
# snap between P/Pmax = 0.50 and 0.525 is followed instead of jumped.
# Other meshes: --set parameters.n_circ=12 --set parameters.n_axial=8 (8x12).
#
# Arc length: cylindrical (displacements only, arc_load_weight 0), fixed at
# 0.001 in units of the linear response to the whole load (docs/
# continuation.md). Measured (16x24): 96 increments, 240 Newton iterations,
# 0 rejected, ~30-36 s; the load factor has a maximum 0.5162 at
# -U_B = 3.76 and a minimum 0.5147 at -U_B = 3.91, then rises again: the
# free edge snaps through a shallow limit point (the load drops by 0.15% of
# Pmax over ~0.15 of -U_B) that load control jumps in one increment
# (-U_B 3.76 -> 4.0). 7 increments from t = 0.49 to 0.53 (max |d(-U_B)| per
# increment 0.079, the reference jump 0.41). 8x12: maximum 0.5162, minimum
# 0.5145, 96 increments, ~4 s.
#
# Comparison (tests/reference/sze2004_pullout_cylinder_arc_length.csv): the
# reference (ABAQUS S4R, load controlled) itself jumps: it has no point on
# the unstable branch, only rows on the stable branches, 0.50 before the
# snap and 0.525 after it. The engine's path passes the load levels
# 0.5145 ... 0.5162 three times; each reference row is compared at the
# FIRST crossing of its load factor along the path (ancf compare says so),
# which for a row below the limit load is on the primary branch and for a
# row above it on the far branch: the points load control would reach. So
# only stable-branch points are compared, the 0.525 row included (the
# engine's limit load 0.516 is below it on every mesh). That the path is
# followed through the snap, with the load going down and up again, is
# checked separately (tests/check_arc_length_path.py).
case: pullout_cylinder_16x24_arc_length
description: Pull-out of an open-ended cylinder, octant, 16x24 mesh, arc-length continuation through the snap (Sze 2004 test 3.5)
units: consistent
parameters:
  E: 10.5e6
  nu: 0.3125
  R: 4.953            # mid-surface radius
  L: 10.35            # full length of the cylinder
  h: 0.094
  Pmax: 40000         # load on the whole cylinder at t = 1
  P_octant: Pmax/4    # one quarter of one of the two forces
  n_axial: 16         # elements along y in [0, L/2]
  n_circ: 24          # elements along the 90-degree arc
materials:
  mat: {E: E, nu: nu}
bodies:
  - name: shell
    type: shell_cylinder
    material: mat
    thickness: h
    center: [0, 0, 0]
    axis: y
    radius: R
    angles_deg: [0, 90]
    length: L/2
    elements: [n_circ, n_axial]
boundary_conditions:
  - {type: fix, at: {body: shell, edge: i0}, components: [x, rx.y, rx.z, ry.x]}
  - {type: fix, at: {body: shell, edge: i1}, components: [z, rx.x, rx.y, ry.z]}
  - {type: fix, at: {body: shell, edge: j1}, components: [y, rx.y, ry.x, ry.z]}
loads:
  - {type: point_force, at: {body: shell, corner: i0j1}, value: [0, 0, P_octant], ramp: linear}
solver:
  type: static
  control: arc_length
  arc_length: 0.001       # = arc_length_max: a fixed arc length, halved only
  arc_length_max: 0.001   # on a failed increment
  max_iterations: 15
  end_load_factor: 1
output:
  vtk: false
probes:
  A: [0, L/2, R]
  B: [R, L/2, 0]
  C: [R, 0, 0]
