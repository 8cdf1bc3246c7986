# EXTREME: a shell folded by 180 degrees through a flat, zero-curvature
# state. The semicircular cantilever shell of the seed paper
# (cases/paper/semicircle_shell.yaml; Liu, Tian, Hu 2012, Sect. 6.2) under the
# opposite edge moment, -2 pi E t^3/(12 l) per unit width: at load factor 1/2
# the shell is flat (its reference curvature undone), at 1 it is a half
# cylinder curved the other way, its free edge turned by 360 degrees
# relative to the initial one.
#
# What it stresses: the curvature passes zero where the shell's bending
# energy, written in the curvature change from a curved reference, is
# evaluated through a flat state; the free edge turns by 2 pi.
#
# What "stable" means here: converged to load factor 1 with every output
# finite, and the tip on the inextensible closed form, arc angle
# phi = (1 - 2 lambda) pi, within 1% of l (as the paper case;
# tests/reference/shell_fold_closed_form.csv, compared by
# tests/check_extreme.py).
case: shell_fold
description: Semicircular shell unrolled flat and folded 180 degrees the other way
units: SI
parameters:
  R: 0.5
  l: pi*R            # arc length
  w: 0.5             # width
  t: 0.001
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
  - {type: edge_moment, at: {body: shell, edge: i1}, value: [0, 0, -2*m], ramp: linear}
solver:
  type: static
  steps: 40
probes:
  root: [0, 0, w/2]
  tip: [0, 2*R, w/2]
stability: {}
# ancf bench: error against run time over the number of load increments
bench:
  reference: ../../tests/reference/shell_fold_closed_form.csv
  steps: [40, 80]
