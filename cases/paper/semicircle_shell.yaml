# Liu, Tian, Hu (2012), Nonlinear Dyn 70:1903-1918, Sect. 6.2 (Fig. 8): an
# initially semicircular cantilever shell bent by a distributed moment on its
# free edge, lambda pi E I / (w l) per unit width, lambda 0 -> 1, which closes
# it into a full cylinder.
#
# Radius R = 0.5 m, width w = 0.5 m, thickness t = 0.001 m, E = 2.07e11 Pa,
# nu = 0 (as in the paper, to avoid Poisson locking), 30 x 6 shell elements
# (30 around the arc, 6 across the width: the paper's mesh).
# Frame (as the beam case): the clamped edge at y = 0 with tangent +x, the arc
# turns towards +y (axis of the cylinder along z, centre (0, R, z)), so the
# moment that increases the curvature points along +z. I = w t^3 / 12, so the
# moment per unit width is pi E t^3 / (12 l). Probes on the middle line
# z = w/2: `root` on the clamped edge, `tip` on the free edge. Closed form
# (inextensible, nu = 0, the same as the beam): the tip sits on an arc of angle
# (1 + lambda) pi (tests/reference/semicircle_shell_closed_form.csv).
case: semicircle_shell
description: Semicircular cantilever shell closed into a cylinder by an edge moment (Liu 2012, Sect. 6.2)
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
  - {type: edge_moment, at: {body: shell, edge: i1}, value: [0, 0, m], ramp: linear}
solver:
  type: static
  steps: 20
probes:
  root: [0, 0, w/2]
  tip: [0, 2*R, w/2]
