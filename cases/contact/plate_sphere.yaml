# A rigid sphere pressed into the centre of a clamped square steel plate
# (side a = 1 m, thickness t = 10 mm, E = 210 GPa, nu = 0.3: D = E t^3 /
# (12 (1 - nu^2)) = 19231 N m). The sphere (radius Rs = 0.1 m) is carried
# by a rigid body whose every coordinate but z is fixed and whose z is
# prescribed (displacement control: the body moves down by `push` with the
# load factor, so no step meets a body that floats before the contact
# closes); the joint's reaction on the body is the applied load P, and the
# contact's total force on the plate must equal it.
# Closed form (Timoshenko & Woinowsky-Krieger, Theory of Plates and
# Shells, 2nd ed., McGraw-Hill 1959, sec. 44, table 58: clamped square
# plate, central point load): w_max = 0.00560 P a^2 / D at the centre.
# The contact patch (radius c = sqrt(2 Rs p) for a penetration p, about
# 15 mm here) spreads the load; for a clamped circular plate a load spread
# uniformly over a central circle of radius c lowers the centre deflection
# by the fraction (c/a)^2 (3/4 + ln(a/c)) (superposing the point-load
# deflection P/(16 pi D) (a^2 - r^2 + 2 r^2 ln(r/a)) over the patch),
# 1e-3 here. The plate stays in the linear range: w/t about 0.01.
# Checked by tests/check_contact_dynamics.py.
case: plate_sphere
description: A rigid sphere pressed into a clamped square plate
units: SI
parameters:
  a: 1.0
  t: 0.01
  n: 20                  # elements per side (even: the centre is a node)
  Rs: 0.1
  k: 1e9                 # N/m^2 per m of depth (per unit area)
  push: 1.2e-3           # the sphere's downward travel at load factor 1
  zs: t/2 + Rs           # sphere centre: touching the plate's upper face
materials:
  steel: {E: 2.1e11, nu: 0.3, rho: 7850}
bodies:
  - name: plate
    type: shell_parallelogram
    material: steel
    thickness: t
    lengths: [a, a]
    elements: [n, n]
  - name: indenter
    type: rigid_body
    mass: 1.0
    inertia: [1e-3, 1e-3, 1e-3]
    origin: [a/2, a/2, zs]
node_sets:
  sphere: {body: indenter, node: first}
boundary_conditions:
  - {type: clamp, at: {body: plate, edge: i0}}
  - {type: clamp, at: {body: plate, edge: i1}}
  - {type: clamp, at: {body: plate, edge: j0}}
  - {type: clamp, at: {body: plate, edge: j1}}
  - {type: fix, at: sphere,
     components: [x, y, a.x, a.y, a.z, b.x, b.y, b.z, c.x, c.y, c.z]}
joints:
  - {type: prescribed, name: press, at: sphere, components: [z],
     value: [-push], ramp: linear}
contacts:
  - name: indent
    bodies: plate
    with: {sphere: {center: [a/2, a/2, zs], radius: Rs}, body: indenter}
    stiffness: k
    points: 4
solver:
  type: static
  steps: 5
output:
  vtk: false
probes:
  centre: {point: [a/2, a/2, 0], body: plate}
  load: {kind: reaction, joint: press, body: indenter}
  indent: {kind: contact, contact: indent}
