# Test case (not a benchmark): the semicircular cantilever of
# cases/paper/semicircle_beam.yaml whose end moment jumps from 0.5 to 40 times
# pi EI/l between load factors 0.5 and 0.55 (ramp table), with only 2
# cut-backs allowed: the static solve must stop at load factor 0.5 with exit
# code 1, a message naming it, and every converged step in the outputs.

# Liu, Tian, Hu (2012), Nonlinear Dyn 70:1903-1918, Sect. 6.2 (Fig. 7):
# an initially semicircular cantilever beam bent by an end moment
# M = lambda pi E I / l, lambda 0 -> 1, which closes it into a full circle.
#
# Geometry: radius R = 0.5 m, arc length l = pi R. Square section with
# h / L = 0.022 (L = l, the beam's length), E = 2.1e10 Pa, nu = 0, 10 spatial
# curved slender-beam elements (the paper's mesh).
# Frame: the clamp ("root") at the origin with tangent +x; the arc turns
# towards +y (centre (0, R, 0)), so the moment that increases the curvature
# points along +z. Closed form (inextensible Euler-Bernoulli): the tip sits on
# an arc of angle phi = (1 + lambda) pi: x/l = sin(phi)/phi,
# y/l = (1 - cos(phi))/phi (tests/reference/semicircle_beam_closed_form.csv).
case: solve_failure_load_jump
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
  - {type: end_moment, at: tip, value: [0, 0, M], ramp: [[0, 0], [0.5, 0.5], [0.55, 40]]}
solver:
  type: static
  steps: 10
  max_cutbacks: 2
  max_iterations: 8
probes:
  root: [0, 0, 0]
  tip: [0, 2*R, 0]
