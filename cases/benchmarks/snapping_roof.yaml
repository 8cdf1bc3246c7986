# Hinged cylindrical roof under a central point load (snap-through): Sze,
# Liu, Lo (2004), "Popular benchmark problems for geometric nonlinear
# analysis of shells", Finite Elem Anal Des 40:1551-1569, test 3.8
# (isotropic roof, h = 12.7); reference path in
# tests/reference/sze2004_hinged_roof_h12.7.csv.
#
# Data: R = 2540, L = 508 (length of the straight edges), half-angle
# theta = 0.1 rad (the curved edges span 2 theta), h = 12.7, E = 3102.75,
# nu = 0.3, central point load P (on the whole roof), Pmax = 3000.
# Straight edges hinged (positions fixed, free to turn about the edge),
# curved edges free.
#
# Frame: cylinder axis y, angle a measured from +z towards +x
# (p = (R sin a, y, R cos a)). Quarter model: a in [0, theta], y in [0, L/2];
# a = 0 (x = 0, edge i0) and y = L/2 (edge j1) are symmetry planes, a = theta
# (edge i1) the hinged straight edge, y = 0 (edge j0) the free curved edge.
# C = (0, L/2, R), the roof centre, carries P/4 along -z; -C.uz = W_C
# (downwards). t = P/Pmax.
#
# Symmetry (as in cases/paper/pullout_cylinder_16x24.yaml): on x = 0 fix
# [x, rx.y, rx.z, ry.x]; on y = L/2 fix [y, rx.y, ry.x, ry.z]. Hinge: the
# whole edge keeps its place, so its positions AND its along-edge gradient
# r_y are fixed (the ANCF edge curve is interpolated from both); the
# cross-edge gradient r_x stays free (rotation about the edge).
#
# Continuation: the load passes a maximum (P/Pmax ~ 0.74, W_C ~ 11) and a
# minimum (~ 0.17, W_C ~ 19.9) before it rises again: arc length
# (solver.control: arc_length, docs/continuation.md), cylindrical, fixed at
# 0.05 (units of the linear response to Pmax), from P = 0 to P = Pmax
# (end_load_factor 1).
#
# Measured (arc length 0.05; limit loads as P/Pmax at the increments):
#   mesh    max (W_C)        min (W_C)        worst rel. error   change to next mesh
#   8x8     0.7414 (10.67)   0.1708 (19.60)   0.020 (W_C 28.7)   0.0058
#   12x12   0.7416 (10.83)   0.1705 (19.43)   0.025 (W_C 15.7)   0.0022
#   16x16   0.7417 (10.79)   0.1704 (19.56)   0.027 (W_C 15.7)   0.0018
#   24x24   0.7418 (10.76)   0.1703 (19.49)   0.029 (W_C 15.7)
#   Sze 2004 (tabulated rows): max 0.7421 (11.29), min 0.1729 (19.85).
# 12x12: 124 increments, 250 Newton iterations, none rejected, ~6 s CPU.
# h = 6.35 (--set parameters.h=6.35, same Pmax): snap-through and
# snap-back (W_C turns back as well), compared by distance to the path
# (tests/reference/sze2004_hinged_roof_h6.35.csv, tests/check_path_distance.py):
# worst 0.0064 of the ranges on 12x12, 53 increments.
# The load factor turns twice; W_C grows monotonically, so the comparison
# (tests/reference/sze2004_hinged_roof_h12.7.csv) takes the load factor at
# the tabulated W_C, the unstable branch included.
case: snapping_roof
description: Hinged cylindrical roof, central point load, h = 12.7, quarter model (Sze 2004 test 3.8)
units: consistent
parameters:
  E: 3102.75
  nu: 0.3
  R: 2540
  L: 508              # length of the straight (hinged) edges
  theta: 0.1          # half-angle of the roof (rad)
  h: 12.7
  Pmax: 3000          # central load on the whole roof at t = 1
  P_quarter: Pmax/4
  n_circ: 12          # elements along the arc a in [0, theta]
  n_axial: 12         # elements along y in [0, L/2]
materials:
  mat: {E: E, nu: nu}
bodies:
  - name: roof
    type: shell_cylinder
    material: mat
    thickness: h
    center: [0, 0, 0]
    axis: y
    radius: R
    angles_deg: [0, theta*180/pi]
    length: L/2
    elements: [n_circ, n_axial]
boundary_conditions:
  - {type: fix, at: {body: roof, edge: i0}, components: [x, rx.y, rx.z, ry.x]}
  - {type: fix, at: {body: roof, edge: j1}, components: [y, rx.y, ry.x, ry.z]}
  - {type: fix, at: {body: roof, edge: i1}, components: [x, y, z, ry.x, ry.y, ry.z]}
loads:
  - {type: point_force, at: {body: roof, corner: i0j1}, value: [0, 0, -P_quarter], ramp: linear}
solver:
  type: static
  control: arc_length
  arc_length: 0.05        # = arc_length_max: fixed, halved only on a failure
  arc_length_max: 0.05
  max_iterations: 15
  arc_max_steps: 2000
output:
  vtk: false
probes:
  C: [0, L/2, R]
