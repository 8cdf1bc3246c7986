# The semicircular cantilever of cases/paper/semicircle_beam.yaml with a
# static bench: load increments against the closed form (tests/check_bench_jobs.py).
case: semicircle_bench
description: Semicircular cantilever closed into a circle by an end moment (Liu 2012, Sect. 6.2)
units: SI
parameters:
  R: 0.5
  l: pi*R             # arc length of the semicircle
  h: 0.022*l          # side of the square section, h/L = 0.022
  E: 2.1e10
  I: h^4/12
  M: pi*E*I/l         # end moment at lambda = 1
materials:
  steel: {E: E, nu: 0}
bodies:
  - name: beam
    type: beam_arc
    material: steel
    section: {shape: square, side: h}
    center: [0, R, 0]
    radius: R
    angles_deg: [-90, 90]
    elements: 10
node_sets:
  root: {point: [0, 0, 0]}
  tip: {point: [0, 2*R, 0]}
boundary_conditions:
  - {type: clamp, at: root}
  # The gradient-deficient beam has no torsional stiffness (Sect. 2: the
  # energy holds only stretch and |curvature|), so a curved cantilever can
  # turn freely, as a rigid body, about the clamp's tangent: the tangent
  # stiffness is singular. The paper's test is planar: keep every node in the
  # plane z = 0 (position z and gradient z fixed).
  - {type: fix, at: {where: {z: 0}}, components: [z, rx.z]}
loads:
  - {type: end_moment, at: tip, value: [0, 0, M], ramp: linear}
solver:
  type: static
  steps: 20
probes:
  root: [0, 0, 0]
  tip: [0, 2*R, 0]
bench:
  reference: ../reference/semicircle_beam_closed_form.csv
  steps: [5, 10, 20, 40]
