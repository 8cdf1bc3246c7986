# A closed steel ring (ring radius Rr = 0.2 m, circular section d = 10 mm,
# contact radius 5 mm, m' = rho A = 0.6165 kg/m) dropped onto the ground
# plane z = 0 under gravity from a gap `gap` (its lowest point above
# contact), frictionless penalty contact (k per unit length and depth).
# Checked by tests/check_contact_dynamics.py (energy conservation over
# several bounces without damping, rho_inf = 1).
#
# Closing the ring: beam_arc with angles_deg [0, 360] makes n + 1 nodes,
# the first and the last at the same place (the top, angle 0 in the plane
# zx is +z) but NOT joined: two free ends. They are joined by a spherical
# joint (positions, 3 rows); there is no joint that couples two beam
# nodes' gradients, so the slope is closed by the motion's mirror symmetry
# about the vertical plane x = 0 through the seam: the tangent at the top
# stays horizontal, so r_x.z = 0 is fixed at both end nodes (each r_x's
# length is free, equal at the two ends by the symmetry). The fixed
# coordinates do not move, so they do no work: the closed system stays
# conservative. r_x.y of every node and y of the bottom node (node n/2)
# keep the motion in the plane xz (not y of every node: the seam joint's
# y row would then act only on fixed coordinates, which is refused; the
# nodes' y is held by the bending stiffness, and nothing loads it); x of
# the bottom node holds the horizontal rigid translation a frictionless
# plane does not resist (zero by symmetry: no load on it).
case: drop_ring
description: A closed ring dropped onto the ground plane
units: SI
parameters:
  Rr: 0.2
  d: 0.01
  n: 24                  # elements (even: node n/2 is the bottom)
  gap: 0.005
  k: 1e7
  onset: 5e-5
  c: 0.0
  zc: Rr + d/2 + gap
materials:
  steel: {E: 2.1e11, nu: 0.3, rho: 7850}
bodies:
  - name: ring
    type: beam_arc
    material: steel
    section: {shape: circle, diameter: d}
    center: [0, 0, zc]
    radius: Rr
    angles_deg: [0, 360]
    plane: zx
    elements: n
node_sets:
  seam_a: {body: ring, node: first}
  seam_b: {body: ring, node: last}
  bottom: {body: ring, node: n/2}
boundary_conditions:
  - {type: fix, at: {body: ring, where: {y: 0}}, components: [rx.y]}
  - {type: fix, at: seam_a, components: [rx.z]}
  - {type: fix, at: seam_b, components: [rx.z]}
  - {type: fix, at: bottom, components: [x, y]}
joints:
  - {type: spherical, name: seam, at: seam_a, to: seam_b}
loads:
  - {type: gravity, value: [0, 0, -9.81], ramp: constant}
contacts:
  - name: ground
    bodies: ring
    with: {plane: {point: [0, 0, 0], normal: [0, 0, 1]}}
    stiffness: k
    onset: onset
    damping: c
solver:
  type: generalized_alpha
  t_end: 0.3
  output_interval: 1e-4
  generalized_alpha: {h: 2e-5, rho_inf: 1.0}
  ida: {rtol: 1e-6}
  steps: 10
output:
  vtk: false
probes:
  top: seam_a
  bottom: bottom
  ground: {kind: contact, contact: ground}
