# EXTREME: a very thin shell, t/R = 1e-4. The semicircular cantilever shell
# of the seed paper (cases/paper/semicircle_shell.yaml; Liu, Tian, Hu 2012,
# Sect. 6.2: R = 0.5 m, w = 0.5 m, E = 2.07e11 Pa, nu = 0, 30 x 6 elements,
# edge moment lambda pi E t^3/(12 l) per unit width, lambda 0 -> 1 closes it
# into a cylinder) with t = 5e-5 m instead of 1e-3 m.
#
# What it stresses: the membrane stiffness is 12 R^2/t^2 = 1.2e9 times the
# bending stiffness, so the tangent is very ill-conditioned while the
# deformation is pure bending with a 360-degree rotation of the free edge.
#
# What "stable" means here: the run converges to lambda = 1 with every output
# finite, and the tip follows the inextensible closed form (the thinner the
# shell, the closer the model is to it) within the paper case's 1% of l:
# tests/reference/semicircle_shell_closed_form.csv (tests/check_extreme.py
# compares it).
case: thin_shell_roll_up
description: Semicircular cantilever shell at t/R = 1e-4 closed into a cylinder
units: SI
parameters:
  R: 0.5
  l: pi*R            # arc length
  w: 0.5             # width
  t: 1e-4*R          # t/R = 1e-4
  E: 2.07e11
  m: pi*E*t^3/(12*l) # moment per unit width at lambda = 1 (= pi E I/(w l))
materials:
  steel: {E: E, nu: 0}
bodies:
  - name: shell
    type: shell_cylinder
    material: steel
    thickness: t
    center: [0, R, 0]
    axis: z
    radius: R
    angles_deg: [-90, 90]
    length: w
    elements: [30, 6]
boundary_conditions:
  - {type: clamp, at: {body: shell, edge: i0}}
loads:
  - {type: edge_moment, at: {body: shell, edge: i1}, value: [0, 0, m], ramp: linear}
solver:
  type: static
  steps: 20
  # The default tolerance 1e-10 is below the round-off floor of this
  # tangent (membrane/bending stiffness ratio 12 R^2/t^2 = 1.2e9): Newton
  # stalls at a scaled residual of 3.2e-6 at load factor 0.1375. 1e-7 is
  # met in 10 iterations per step; 1e-8 stalls again.
  tolerance: 1e-7
probes:
  root: [0, 0, w/2]
  tip: [0, 2*R, w/2]
stability: {}
# ancf bench: error against run time over the number of load increments
bench:
  reference: ../../tests/reference/semicircle_shell_closed_form.csv
  steps: [20, 40]
