# Liu, Tian, Hu (2012), Nonlinear Dyn 70:1903-1918, Sect. 6.1 (Fig. 6, Table 1):
# a thin cantilever parallelogram plate under two concentrated forces, 20 x 6
# thin shell elements. Reference: tests/reference/liu2012_table1_plate_20x6.csv.
#
# Data from the text: L = 0.5 m, W = 0.15 m, t = 0.001 m, sin(theta) = 0.8,
# cos(theta) = 0.6, E = 2.07e11 Pa, F = 20 N "at points B and C".
# Missing from the text (Fig. 6 is lost, nu is not given). The reading used
# here, and why:
#   - the long edges (L) run along x; the short edges (W) are inclined at
#     theta to them (cos 0.6: the free edge is shifted by +0.09 m in x);
#   - the plate is clamped along the short edge at the origin (grid edge i0,
#     from (0,0,0) to (0.09,0.12,0)); B and C are the two corners of the free
#     short edge, B = (0.5, 0, 0), C = (0.59, 0.12, 0);
#   - the forces are normal to the plate (+z), F = 20 N in total, 10 N at each
#     of B and C (dead loads);
#   - nu = 0.3 (steel).
#   The load split (F/2 at each corner) and nu = 0.3 are not in the text:
#   they were chosen because they fit Table 1 (the other readings tried,
#   below, do not), so they are a fit, not data.
#   Quadrature: 5 x 5 Gauss points for the stiffness (gauss_points: 5;
#   5 and 6 differ by < 1.3e-6 relative). With it this reading reproduces
#   the paper's ANCF values of Table 1 at all three meshes within their
#   print precision (4 digits); with the element's default 3 x 3 it differs
#   by up to 0.56% (10x3 ux), 0.087% (20x6 uy), 0.024% (50x15 uy): the
#   paper's integration was evidently the finer one.
#   Readings tried and rejected: 20 N at each
#   corner (uz(C) 0.357 m at 20x6 against 0.268), nu = 0 (uz 0.279), the long
#   edges inclined instead of the short ones (uy of the wrong sign and size),
#   cos(theta) = -0.6 (B and C swap roles; uy negative).
case: parallelogram_plate_20x6
description: Clamped thin parallelogram plate under two corner forces, 20 x 6 (Liu 2012, Sect. 6.1, Table 1)
units: SI
parameters:
  L: 0.5
  W: 0.15
  t: 0.001
  cos_theta: 0.6
  E: 2.07e11
  F: 20              # total; F/2 at each of B and C
materials:
  steel: {E: E, nu: 0.3}
bodies:
  - name: plate
    type: shell_parallelogram
    material: steel
    thickness: t
    lengths: [L, W]
    angle_deg: acos(cos_theta)*180/pi
    elements: [20, 6]
    gauss_points: 5    # the stiffness integrated to convergence: see the top
node_sets:
  B: {body: plate, corner: i1j0}
  C: {body: plate, corner: i1j1}
boundary_conditions:
  - {type: clamp, at: {body: plate, edge: i0}}
loads:
  - {type: point_force, at: B, value: [0, 0, F/2]}
  - {type: point_force, at: C, value: [0, 0, F/2]}
solver:
  type: static
  steps: 10
probes:
  B: {body: plate, corner: i1j0}
  C: {body: plate, corner: i1j1}
# `ancf bench` on this case: the mesh sequence against Table 1, and the
# number of load increments on this mesh (docs/benchmarks.md).
bench:
  meshes:
    - {case: parallelogram_plate_10x3.yaml, reference: ../../tests/reference/liu2012_table1_plate_10x3.csv}
    - {case: parallelogram_plate_20x6.yaml, reference: ../../tests/reference/liu2012_table1_plate_20x6.csv}
    - {case: parallelogram_plate_50x15.yaml, reference: ../../tests/reference/liu2012_table1_plate_50x15.csv}
  reference: ../../tests/reference/liu2012_table1_plate_20x6.csv
  steps: [2, 5, 10, 20]
