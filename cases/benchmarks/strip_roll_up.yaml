# A flat clamped strip rolled up into a full circle by a moment on its free
# edge: the classic large-rotation test of shell elements (e.g. Sze, Liu, Lo
# 2004, test 3.1, "slit annular plate" family; here the cantilever strip under
# end moment). nu = 0, so the strip bends cylindrically; an inextensible
# strip under a uniform moment m per unit width takes a constant curvature
# kappa = m / D, D = E t^3/12. With m = lambda 2 pi D / L it closes into a
# circle at lambda = 1: tip at (L sin(phi)/phi, w/2, L (1 - cos(phi))/phi),
# phi = 2 pi lambda (tests/reference/strip_roll_up_closed_form.csv).
# Small and fast (10 x 2 elements) for the test suite.
case: strip_roll_up
description: Clamped strip rolled into a circle by an edge moment (closed form)
units: SI
parameters:
  L: 1.0
  w: 0.1
  t: 0.01
  E: 1.2e7
  D: E*t^3/12
  m: 2*pi*D/L          # per unit width, closes the circle at lambda = 1
materials:
  rubber: {E: E, nu: 0}
bodies:
  - name: strip
    type: shell_parallelogram
    material: rubber
    thickness: t
    lengths: [L, w]
    elements: [10, 2]
boundary_conditions:
  - {type: clamp, at: {body: strip, edge: i0}}
loads:
  # turns the free edge's tangent (+x) towards +z: a moment along -y
  - {type: edge_moment, at: {body: strip, edge: i1}, value: [0, -m, 0]}
solver:
  type: static
  steps: 10
output:
  vtk: false
probes:
  tip: [L, w/2, 0]
