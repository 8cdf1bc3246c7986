# The capstan (Euler-Eytelwein): a rope over a fixed drum (radius 0.5 m,
# axis y) wrapped by theta, held at one end by a dead force T1 = 1 kN
# along its free end and pulled at the other end, by a prescribed motion
# along its tangent, until the whole wrap slides. At gross slip the
# tension grows along the wrap as T(phi) = T1 exp(mu phi) (Euler 1762;
# e.g. Johnson, Contact Mechanics, CUP 1985, sec. 10.3), so the pulling
# force is T2 = T1 exp(mu theta) and the normal line load p = T / R. The
# rope: EA = 1e6 N, EI = 1e-4 N m^2 (a rope: bending is negligible, EI /
# (T1 R^2) = 5e-7), contact radius 5 mm; bristle friction (static, so the
# elastic stick-slip law carries the tangential state from load step to
# load step). Checked by tests/check_contact.py for mu in {0.1, 0.3, 0.5}
# and theta in {90, 180} deg (--set parameters.mu=..., .theta_deg=...).
case: capstan
description: Rope over a fixed drum pulled to gross slip (capstan equation)
units: SI
parameters:
  mu: 0.3
  theta_deg: 180.0
  T1: 1000.0
  R: 0.5                 # drum radius
  rc: 0.005              # rope contact radius
  a1: 90 - theta_deg     # the pulled end's angle on the arc (plane zx)
  pull: 0.04             # how far the pulled end moves along its tangent
materials:
  rope: {E: 1.2732395447e10, nu: 0.3, rho: 1000}
bodies:
  - name: rope
    type: beam_arc
    material: rope
    section: {A: 7.853981634e-5, I: 7.853981634e-15}
    center: [0, 0, 0]
    radius: R + rc
    angles_deg: [90, a1]
    plane: zx
    elements: 48
node_sets:
  held: {body: rope, node: first}
  pulled: {body: rope, node: last}
boundary_conditions:
  - {type: fix, at: {body: rope, where: {y: 0}}, components: [y, rx.y]}
loads:
  - {type: point_force, at: held, value: [0, 0, -T1], ramp: constant}
joints:
  - {type: prescribed, name: pull, at: pulled, components: [x, z],
     value: [-pull*cos(a1*pi/180), pull*sin(a1*pi/180)], ramp: linear}
contacts:
  - name: drum
    bodies: rope
    radius: rc
    with: {cylinder: {point: [0, 0, 0], axis: [0, 1, 0], radius: R}}
    stiffness: 1e9       # N/m per m: p = T/R = 2 to 10 kN/m sinks 2 to 10 um
    onset: 1e-6
    friction: {law: bristle, mu: mu, stiffness: 1e9}
solver:
  type: static
  steps: 40
  max_iterations: 40
output:
  vtk: false
probes:
  pulled: {kind: reaction, joint: pull, body: rope}
  drum: {kind: contact, contact: drum}
