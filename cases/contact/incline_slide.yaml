# A short steel rod sliding down an incline: the rod (L = 0.1 m, circular
# section d = 10 mm, contact radius 5 mm) lies on the plane z = 0; gravity
# is tilted by alpha = 30 deg (the same as a plane tilted by alpha under
# vertical gravity). Regularized Coulomb friction mu = 0.3 (slip speed
# 1e-4 m/s). Closed form (a rigid block on an incline, e.g. Meriam &
# Kraige, Engineering Mechanics: Dynamics, sec. 3/4): the rod slides with
# a = g (sin alpha - mu cos alpha) = 2.3563 m/s^2 when tan alpha > mu;
# checked by tests/check_contact.py, also with every length scaled by 0.1
# and by 10 (--set parameters.s=...).
case: incline_slide
description: A rod sliding down an incline with Coulomb friction
units: SI
parameters:
  s: 1.0                 # length scale of the whole case
  alpha: 30.0            # degrees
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
    friction: {law: coulomb, mu: mu, slip_speed: 1e-4 * s}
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
