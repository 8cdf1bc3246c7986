# A mass on a spring-damper: a rigid body (m = 1 kg) on a prismatic joint
# along x, tied to a ground anchor 1 m away by a spring of k = 100 N/m and
# c = 0.4 N s/m with rest length 0.9 m, released at rest 0.1 m beyond it.
# Closed form (e.g. Meirovitch, Elements of Vibration Analysis, 2nd ed.,
# 1986, sec. 1.7): omega_n = sqrt(k/m) = 10 rad/s, zeta = c / (2 sqrt(k m))
# = 0.02, damped period T_d = 2 pi / (omega_n sqrt(1 - zeta^2)), logarithmic
# decrement 2 pi zeta / sqrt(1 - zeta^2); checked by
# tests/check_force_elements.py in generalized-alpha and IDA.
case: spring_mass_damper
description: A mass on a spring-damper, free damped vibration
units: SI
parameters:
  m: 1.0
  k: 100.0
  c: 0.4
bodies:
  - name: mass
    type: rigid_body
    mass: m
    center_of_mass: [0, 0, 0]
    inertia: [1e-3, 1e-3, 1e-3]
    origin: [0, 0, 0]
joints:
  - {type: prismatic, name: slide, at: {body: mass, local: [0, 0, 0]},
     to: ground, axis: [1, 0, 0]}
force_elements:
  - {type: spring_damper, name: spring, at: {body: mass, local: [0, 0, 0]},
     to: ground, anchor: [-1, 0, 0], stiffness: k, damping: c,
     rest_length: 0.9}
solver:
  type: generalized_alpha
  t_end: 3.0
  output_interval: 0.001
  generalized_alpha: {h: 1e-4, rho_inf: 1.0, tolerance: 1e-12}
  ida: {rtol: 1e-10}
output:
  vtk: false
probes:
  x: {body: mass, local: [0, 0, 0]}
  spring: {kind: force_element, force: spring}
