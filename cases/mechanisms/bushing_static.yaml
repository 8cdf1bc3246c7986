# Two rigid blocks, each held by a bushing with the same coupled 6 x 6
# stiffness K (symmetric positive definite; the translations in N/m, the
# coupling in N/rad, the rotations in N m/rad): `block` to ground at its
# origin, `block2` to the origin of a fixed body `base` elsewhere (the
# bushing's rest offset). Each block carries a dead force and torque about
# its bushing point: gravity g on its mass m at the centre of mass c (off
# the origin: a force m g and a torque m (R0 c) x g) and a point force P at
# its origin. Closed form of a linear spring of stiffness K (e.g.
# Przemieniecki, Theory of Matrix Structural Analysis, 1968, ch. 2: the
# stiffness relation f = K d), for both blocks:
#   [u; theta] = K^-1 [m g + P; m (R0 c) x g],
# u the bushing point's displacement, theta the small rotation vector
# vee(R - R^T) / 2 of the block, both in world axes (the bushing frame at
# the reference state). The loads are small (|theta| ~ 3e-8 rad): the
# bushing's small-rotation measure and the dead torque's turning with the
# body move the answer by O(|theta|) relative, under 1e-7. Checked by
# tests/check_rotational_forces.py (solver static) within 1e-6.
case: bushing_static
description: Rigid blocks on coupled 6 x 6 bushings under a force and a torque
units: SI
parameters:
  m: 2.0
bodies:
  - name: block
    type: rigid_body
    mass: m
    center_of_mass: [0.1, 0.05, -0.08]
    inertia: [0.01, 0.012, 0.015]
    origin: [0.3, -0.2, 0.5]
    rotation: {axis: [1, 1, 0], angle_deg: 40}
  - name: block2
    type: rigid_body
    mass: m
    center_of_mass: [0.1, 0.05, -0.08]
    inertia: [0.01, 0.012, 0.015]
    origin: [2.0, 1.0, 0.0]
    rotation: {axis: [1, 1, 0], angle_deg: 40}
  - name: base
    type: rigid_body
    mass: 1.0
    inertia: [0.01, 0.01, 0.01]
    origin: [2.5, 0.5, 0.2]
    rotation: {axis: [0, 1, 2], angle_deg: 70}
boundary_conditions:
  - {type: fix, at: {body: base, node: first},
     components: [x, y, z, a.x, a.y, a.z, b.x, b.y, b.z, c.x, c.y, c.z]}
force_elements:
  - type: bushing
    name: mount
    at: {body: block, local: [0, 0, 0]}
    to: ground
    stiffness: &K [2e+09, 3e+08, 1e+08, 0, 5e+07, 2e+07,
                   3e+08, 1.5e+09, -2e+08, -3e+07, 0, 4e+07,
                   1e+08, -2e+08, 1e+09, 1e+07, -2e+07, 0,
                   0, -3e+07, 1e+07, 1e+08, 1e+07, 0,
                   5e+07, 0, -2e+07, 1e+07, 2e+08, 3e+07,
                   2e+07, 4e+07, 0, 0, 3e+07, 1.2e+08]
  - type: bushing
    name: mount2
    at: {body: block2, local: [0, 0, 0]}
    to: {body: base, local: [0, 0, 0]}
    stiffness: *K
loads:
  - {type: gravity, value: [1.0, -9.81, 2.0]}
  - {type: point_force, at: {body: block, node: first}, value: [3, 1, -2]}
  - {type: point_force, at: {body: block2, node: first}, value: [3, 1, -2]}
solver:
  type: static
  steps: 1
  tolerance: 1e-12
output:
  vtk: false
probes:
  o: {body: block, local: [0, 0, 0]}
  ax: {body: block, local: [1, 0, 0]}
  ay: {body: block, local: [0, 1, 0]}
  az: {body: block, local: [0, 0, 1]}
  o2: {body: block2, local: [0, 0, 0]}
  ax2: {body: block2, local: [1, 0, 0]}
  ay2: {body: block2, local: [0, 1, 0]}
  az2: {body: block2, local: [0, 0, 1]}
