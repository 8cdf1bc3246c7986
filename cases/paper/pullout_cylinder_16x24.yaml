# Liu, Tian, Hu (2012), Nonlinear Dyn 70:1903-1918, Sect. 6.3: pull-out of an
# open-ended cylinder, the benchmark of Sze, Liu, Lo (2004), "Popular
# benchmark problems for geometric nonlinear analysis of shells", Finite Elem
# Anal Des 40:1551-1569, test 3.5 (reference: ABAQUS S4R, 24x36 mesh on an
# octant, as transcribed in MBDyn tests/plates/sze2004/sze35/sze35_ref.dat;
# tests/reference/sze2004_pullout_cylinder.csv).
#
# Data: E = 10.5e6, nu = 0.3125, R = 4.953, L = 10.35, h = 0.094, two opposite
# radial point forces P at mid-length, Pmax = 40000 (consistent units).
# Radius: the MID-SURFACE is put at R = 4.953, as in the reference (Sze et al.
# and MBDyn's sze35.awk place the shell nodes at R); the seed paper calls R
# the inner radius, a difference of h/(2R) ~ 1% in radius.
#
# Frame: cylinder axis y. Octant model: angle theta in [0, 90 deg], measured
# from +z towards +x (p = (R sin theta, y, R cos theta)); y in [0, L/2], y = 0
# the free end, y = L/2 the mid-length symmetry plane. A = (0, L/2, R) under
# the load, B = (R, L/2, 0), C = (R, 0, 0). W_A = A.uz (outward), U_B = B.ux,
# U_C = C.ux (the reference tabulates -U_B, -U_C: inward).
#
# Mesh: Sze et al.'s "24x36" is read as 24 elements along the axis (L/2) by
# 36 along the 90-degree arc: MBDyn's sze35.awk (the reference's transcriber)
# parses "16x24" / "24x36" as N_Y x N_C (axial x circumferential), and that
# reading gives square elements (pi R/2 / 36 = 0.216 = (L/2)/24). This file is
# the "16x24" mesh: elements [n_circ, n_axial] = [24, 16]
# (also pullout_cylinder_8x12.yaml [12, 8], pullout_cylinder_24x36.yaml [36, 24]).
#
# Symmetry (node coordinates [r, r_x, r_y], r_x along increasing theta, r_y
# along +y). Mirror symmetry about a plane with unit normal n (the image
# point's position is the mirror image of the position) makes, on the plane:
# the n-component of the position zero, the in-plane gradient equal to its
# own mirror image (no n-component), the cross-plane gradient equal to minus
# its mirror image (parallel to n, its two other components zero):
#   x = 0   (edge i0, r_x = +x across): fix [x, rx.y, rx.z, ry.x]
#   z = 0   (edge i1, r_x = -z across): fix [z, rx.x, rx.y, ry.z]
#   y = L/2 (edge j1, r_y = +y across): fix [y, rx.y, ry.x, ry.z]
# Every fixed value is zero (or L/2) in the reference state, which the
# elimination keeps. The three planes remove all rigid-body motions; the free
# end y = 0 (edge j0) is free.
#
# Load: the tabulated P is the load on the whole cylinder (two forces P); the
# octant carries P/4 at A along +z (outward), a dead force with a linear ramp,
# so t = P/Pmax, in 100 equal increments.
#
# Snap: between P/Pmax = 0.50 and 0.525 the reference path jumps: the load
# passes a limit point and the free edge snaps through. The solve is load
# controlled (no arc length), so the engine passes it as a jump too: the
# default static solver (Newton + KLU, line search only on a failed
# increment, no predictor) converges, within the one increment that crosses
# the limit load, onto the far stable branch, with no cut-back and no
# rejected increment. Measured: the jump lies between t = 0.51 and 0.52
# (8x12, 16x24 and 24x36 meshes, 100 steps); on 8x12 with 1000 steps it is
# between t = 0.516 and 0.517 (-U_B 3.762 -> 4.003), a true discontinuity of
# the load-controlled path, not a steep stretch. 100 steps, ~4 Newton
# iterations per step, t = 1 reached (16x24: 404 iterations, ~51 s).
# The states inside the jump are not on the computed path; the reference row
# 0.525 is not compared (tests/reference/sze2004_pullout_cylinder.csv).
case: pullout_cylinder_16x24
description: Pull-out of an open-ended cylinder, octant, 16x24 mesh (Liu 2012 Sect. 6.3; Sze 2004 test 3.5)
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
  steps: 100
output:
  vtk: false
probes:
  A: [0, L/2, R]
  B: [R, L/2, 0]
  C: [R, 0, 0]
# `ancf bench` on this case: the mesh sequence against Sze et al. (2004), and
# the number of load increments on this mesh (docs/benchmarks.md).
bench:
  meshes:
    - {case: pullout_cylinder_8x12.yaml, reference: ../../tests/reference/sze2004_pullout_cylinder.csv}
    - {case: pullout_cylinder_16x24.yaml, reference: ../../tests/reference/sze2004_pullout_cylinder.csv}
    - {case: pullout_cylinder_24x36.yaml, reference: ../../tests/reference/sze2004_pullout_cylinder.csv}
  reference: ../../tests/reference/sze2004_pullout_cylinder.csv
  steps: [40, 100, 200]
