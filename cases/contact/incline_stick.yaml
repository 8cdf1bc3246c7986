# A short steel rod at rest on an incline: cases/contact/incline_slide.yaml
# with alpha = 10 deg (tan alpha = 0.176 < mu = 0.3) and the elastic
# stick-slip (bristle) friction law: the rod must stay where it is, up to
# the bristle's elastic stretch (tests/check_contact.py).
case: incline_stick
description: A rod at rest on an incline below the friction angle
units: SI
parameters:
  s: 1.0                 # length scale of the whole case
  alpha: 10.0            # degrees: tan alpha = 0.176 < mu
  mu: 0.3
  g: 9.81
  L: 0.1 * s
  d: 0.01 * s
  # penalty: 1 kN/m per m at s = 1; the weight per length rho A g scales
  # as s^2, so k scales as s for the same penetration / radius
  k: 1e7 * s
materials:
  steel: {E: 2.1e11, nu: 0.3, rho: 7850}
bodies:
  - name: rod
    type: beam_line
    material: steel
    section: {shape: circle, diameter: d}
    start: [0, 0, d/2]
    end: [L, 0, d/2]
    elements: 2
loads:
  - {type: gravity, value: [g*sin(alpha*pi/180), 0, -g*cos(alpha*pi/180)],
     ramp: constant}
contacts:
  - name: ground
    bodies: rod
    with: {plane: {point: [0, 0, 0], normal: [0, 0, 1]}}
    stiffness: k
    # about critical damping of the rod's bounce on the penalty spring
    damping: 2000 * s^1.5
    # elastic stick-slip: a bristle of 1 GN/m per m stretches by
    # rho A g sin(alpha) / k_t = 1e-9 m under the rod's weight
    friction: {law: bristle, mu: mu, stiffness: 1e9 * s}
solver:
  type: generalized_alpha
  t_end: 0.4
  output_interval: 0.01
  generalized_alpha: {h: 1e-4, rho_inf: 0.8}
  ida: {rtol: 1e-8}
output:
  vtk: false
probes:
  end: {body: rod, node: first}
  ground: {kind: contact, contact: ground}
