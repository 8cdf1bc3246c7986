# Liu, Tian, Hu (2012), Nonlinear Dyn 70:1903-1918, Sect. 6.4 (Figs. 12-14):
# a double pendulum of two thin cylindrical shells joined by a hinge, under
# gravity; 6 x 4 thin shell elements per shell.
#
# Data from the text: cylinders of diameter 0.3 m with generatrices parallel
# to Y, trimmed by two parallel cutting planes I and II at an angle theta to
# the plane O-X-Z with tan(theta) = 0.5; E = 1e9 Pa, rho = 7810 kg/m^3,
# t = 0.01 m; edge AB of shell I fixed to the ground, its length 1.2 m;
# shells I and II joined by a "cylindrical joint" along edge CD; g = 9.81;
# h = 5e-4 s for the fixed-step integrator. Fig. 12 is lost; the reading here:
#   - each shell is half of a cylinder (a semicircular arc of radius 0.15 m)
#     between two generatrices, 1.2 m long along Y: shell I arches over
#     (z >= 0) from AB at x = 0 to CD at x = 0.3; shell II hangs under
#     (z <= 0) from CD at x = 0.3 to its free edge at x = 0.6 (an S-shaped
#     wave in the XZ plane, both edges AB and CD at z = 0);
#   - the cutting planes are y = 0.5 x and y = 0.5 x + 1.2 (they contain the
#     Z direction and make tan(theta) = 0.5 with the plane O-X-Z), so every
#     generatrix is 1.2 m long (AB included) and the shells' curved edges are
#     the plane sections (mesh: shell_cylinder with cut_slopes);
#   - the "cylindrical joint along CD" is a hinge: along CD the two shells
#     share positions and the gradient along CD; the gradients across CD are
#     free, so shell II turns about the line CD;
#   - AB is clamped (positions and both gradients);
#   - gravity along -Z; released from rest;
#   - "6 x 4" is read as 6 elements along the generatrix (1.2 m) and 4 along
#     the half circle (0.47 m), per shell;
#   - F is the corner of shell II's free edge on cutting plane I,
#     (0.6, 0.3, 0); the paper plots its Z-displacement (Fig. 13).
case: double_shell_pendulum_6x4
description: Double pendulum of two cylindrical shells joined by a hinge, 6 x 4 per shell (Liu 2012, Sect. 6.4)
units: SI
parameters:
  R: 0.15            # diameter 0.3 m
  L: 1.2             # length of the generatrices (edge AB)
  slope: 0.5         # tan(theta) of the cutting planes y = slope x + const
  n_gen: 6          # elements along the generatrix
  n_arc: 4          # elements along the half circle
materials:
  steel: {E: 1e9, nu: 0.3, rho: 7810}
bodies:
  - name: shell_I
    type: shell_cylinder
    material: steel
    thickness: 0.01
    axis: y              # angle measured from +z towards +x
    center: [R, slope*R, 0]
    radius: R
    angles_deg: [-90, 90]
    length: L
    cut_slopes: [0, slope]   # end planes y - c_y = slope (x - c_x)
    elements: [n_arc, n_gen]
  - name: shell_II
    type: shell_cylinder
    material: steel
    thickness: 0.01
    axis: y
    center: [3*R, 3*slope*R, 0]
    radius: R
    angles_deg: [-90, -270]
    length: L
    cut_slopes: [0, slope]
    elements: [n_arc, n_gen]
boundary_conditions:
  - {type: clamp, at: {body: shell_I, edge: i0}}        # AB
joints:
  - {type: hinge, name: CD, a: {body: shell_I, edge: i1}, b: {body: shell_II, edge: i0}}
loads:
  - {type: gravity, value: [0, 0, -9.81], ramp: constant}
solver:
  type: generalized_alpha       # or --set solver.type=ida
  t_end: 1.0
  output_interval: 0.01
  generalized_alpha: {h: 5e-4, rho_inf: 0.8}
  # IDA (measured, docs/dynamics.md): at rtol 1e-4 its BDF formulas damp
  # the shells' vibrations (12x8 over 1 s: GGL 13247 steps, -12.7% of the
  # peak kinetic energy, F.uz within 9.7e-3 m of generalized-alpha; index 3
  # 369 steps, -4.2%, 5.9e-3 m); at rtol 1e-6 over 0.1 s (6x4) both agree
  # with generalized-alpha within their error estimates (ctest
  # double_shell_pendulum_ida_vs_ga).
  ida: {formulation: ggl, rtol: 1e-4}
output:
  vtk_every: 5
probes:
  F: {body: shell_II, corner: i1j0}
  C: {body: shell_II, corner: i0j0}
# `ancf bench` (docs/benchmarks.md): the implicit methods only. The explicit
# method is stable here only below h ~ 2e-5 s (the shells' membrane and
# bending frequencies), so each of its runs takes ~4 minutes of 1e5 steps
# with the joints' matrix refactored at every stage.
bench:
  solvers: [generalized_alpha, ida]
