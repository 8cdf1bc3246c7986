# EXTREME: a very thick-to-thin stiffness ratio across a hinge. The double
# shell pendulum of the seed paper (cases/paper/double_shell_pendulum_6x4.yaml,
# Liu, Tian, Hu 2012, Sect. 6.4: two half-cylinders R = 0.15 m, L = 1.2 m
# joined by a hinge, the first clamped, released under gravity) with shell I
# made 100 times stiffer (E = 1e11 Pa, t = 0.01 m) and shell II 10 times
# thinner (E = 1e9 Pa, t = 0.001 m): bending stiffness E t^3 differs by 1e5,
# membrane stiffness E t by 1e3, across the hinge's multipliers.
#
# What it stresses: the conditioning of the iteration matrix (stiff and soft
# blocks coupled through Phi_q), the flexible shell's large flapping, and the
# step control of generalized-alpha (tests/check_extreme.py runs rho_inf 0.8
# at h = 5e-4 and 5e-3).
#
# What "stable" means here: every output finite, t_end reached; the hinge
# holds (|Phi| <= 1e-8 m: the constraints are linear in the coordinates and
# are solved with the Newton iterate); no damping and the clamp does no work,
# so the total energy may not grow by more than 1% of the largest kinetic
# energy (the integrator dissipates through rho_inf < 1, never creates).
case: hinge_stiffness_ratio
description: Double shell pendulum, a stiff shell hinged to a very flexible one (bending stiffness ratio 1e5)
units: SI
parameters:
  R: 0.15            # diameter 0.3 m
  L: 1.2             # length of the generatrices (edge AB)
  slope: 0.5         # tan(theta) of the cutting planes y = slope x + const
  n_gen: 6          # elements along the generatrix
  n_arc: 4          # elements along the half circle
  thin: 0.001        # thickness of shell_II
materials:
  stiff: {E: 1e11, nu: 0.3, rho: 7810}
  soft: {E: 1e9, nu: 0.3, rho: 7810}
bodies:
  - name: shell_I
    type: shell_cylinder
    material: stiff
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
    material: soft
    thickness: thin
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
  t_end: 0.5
  output_interval: 0.01
  generalized_alpha: {h: 5e-4, rho_inf: 0.8}
  ida: {formulation: ggl, rtol: 1e-4}
output:
  vtk: false
probes:
  F: {body: shell_II, corner: i1j0}
  C: {body: shell_II, corner: i0j0}
stability:
  energy_growth: 0.01
  constraint_position: 1e-8
