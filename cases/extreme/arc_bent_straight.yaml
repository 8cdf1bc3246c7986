# EXTREME: an initially curved beam bent straight and beyond. The
# semicircular cantilever of the seed paper (cases/paper/semicircle_beam.yaml;
# Liu, Tian, Hu 2012, Sect. 6.2: R = 0.5 m, square section h/l = 0.022,
# E = 2.1e10 Pa, 10 elements) under the opposite end moment -2 pi E I/l: at
# load factor 1/2 the beam is straight, at 1 a half circle curved the other
# way.
#
# What it stresses: the beam's bending energy depends on |r_x x r_xx|, which
# has a cone-shaped kink where the curvature vanishes; the element
# regularises it (docs/beam-element.md, delta = 1e-6 of the reference
# curvature) so that the straight state has a finite tangent. Every Gauss
# point crosses zero curvature at load factor 1/2.
#
# What the model does there (measured, and derived): the gradient-deficient
# beam has no material frame, so its bending energy is written in the
# curvature magnitude, 1/2 EI (|kappa| - kappa0)^2 (Eq. 19). In the plane,
# with signed curvature k, equilibrium under the moment M = -2 lambda pi EI/l
# is EI (|k| - kappa0) sign(k) = M: k = (1 - 2 lambda) kappa0 while k > 0,
# i.e. up to the straight state at lambda = 1/2; for k < 0 the only solution
# is k = -(1 + 2 lambda) kappa0, |k| >= 2 kappa0. There is no equilibrium
# near the straight state beyond it: the model (not the solver) jumps, here
# to a full circle the other way. A beam with a material frame (signed,
# vector curvature) would continue smoothly; the shell does
# (cases/extreme/shell_fold.yaml), because its curvatures r_,ij . n are
# signed.
#
# What "stable" means here: the run follows the closed form
# phi = (1 - 2 lambda) pi up to the straight state
# (tests/reference/arc_bent_straight_closed_form.csv, 1% of l, as the paper's
# case) and then stops cleanly at load factor 1/2 (exit 1, the load factor in
# the message, every output finite and complete), instead of producing a
# wrong or non-finite state (tests/check_extreme.py).
case: arc_bent_straight
description: Semicircular beam bent straight and beyond, to a half circle the other way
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
  - {type: end_moment, at: tip, value: [0, 0, -2*M], ramp: linear}
solver:
  type: static
  steps: 40
probes:
  root: [0, 0, 0]
  tip: [0, 2*R, 0]
stability: {}
