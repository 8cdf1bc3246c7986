# A torsional pendulum: a disk (Izz = 1 kg m^2 about its axle) on a
# revolute joint about z, twisted by a rotational spring-damper across the
# joint (k = 100 N m/rad, c = 0.4 N m s/rad) whose rest angle is -0.3 rad:
# released at rest at the joint's reference angle, 0.3 rad from the rest.
# Closed form of the free damped vibration of one degree of freedom (e.g.
# Meirovitch, Elements of Vibration Analysis, 2nd ed., 1986, sec. 1.7;
# for a torsional one, I phi'' + c phi' + k phi = 0: Thomson & Dahleh,
# Theory of Vibration with Applications, 5th ed., 1998, sec. 2.1):
#   omega_n = sqrt(k / I) = 10 rad/s, zeta = c / (2 sqrt(k I)) = 0.02,
#   damped period T_d = 2 pi / (omega_n sqrt(1 - zeta^2)),
#   logarithmic decrement delta = 2 pi zeta / sqrt(1 - zeta^2).
# Checked by tests/check_rotational_forces.py in generalized-alpha and IDA.
# rho_inf 0.9: at 1 the index-3 generalized-alpha lets the violation of a
# spinning rigid body's velocity constraints grow (here from 1e-6 to 1e1
# in 1.4 s at 20 rad/s, also without any force element).
case: torsional_pendulum
description: A disk on a torsional spring-damper across its axle
units: SI
parameters:
  I: 1.0
  k: 100.0
  c: 0.4
bodies:
  - name: disk
    type: rigid_body
    mass: 2.0
    center_of_mass: [0, 0, 0]
    inertia: [0.6, 0.6, I]
    origin: [0, 0, 0]
joints:
  - {type: revolute, name: axle, at: {body: disk, local: [0, 0, 0]},
     to: ground, axis: [0, 0, 1]}
force_elements:
  - {type: rotational_spring_damper, name: torsion, joint: axle,
     stiffness: k, damping: c, rest_angle: -0.3}
solver:
  type: generalized_alpha
  t_end: 3.0
  output_interval: 0.001
  generalized_alpha: {h: 2.5e-4, rho_inf: 0.9, tolerance: 1e-12}
  ida: {rtol: 1e-10}
output:
  vtk: false
probes:
  rim: {body: disk, local: [1, 0, 0]}
