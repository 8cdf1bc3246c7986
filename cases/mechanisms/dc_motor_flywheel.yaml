# A flywheel (Izz = 0.5 kg m^2 about its axle) on a revolute joint about z,
# spun up from rest by a DC motor across the joint: stall torque T_s = 10
# N m, free speed w_f = 20 rad/s, tau = T_s (1 - omega / w_f). Closed form
# of I omega' = T_s (1 - omega / w_f), omega(0) = 0 (the first-order
# response of a DC motor at constant voltage with an inertia load, e.g.
# Hughes & Drury, Electric Motors and Drives, 4th ed., 2013, ch. 3 and 4):
#   omega(t) = w_f (1 - exp(-t / tau_m)),  tau_m = I w_f / T_s = 1 s,
#   angle(t) = w_f (t - tau_m (1 - exp(-t / tau_m))).
# The flywheel turns about 6 times in 3 s: the motor torque acts across
# turns. Checked by tests/check_rotational_forces.py in generalized-alpha
# and IDA.
# rho_inf 0.9: at 1 the index-3 generalized-alpha lets the violation of a
# spinning rigid body's velocity constraints grow (here from 1e-6 to 1e1
# in 1.4 s at 20 rad/s, also without any force element).
case: dc_motor_flywheel
description: A flywheel spun up by a DC motor across its axle
units: SI
parameters:
  I: 0.5
  T_s: 10.0
  w_f: 20.0
bodies:
  - name: flywheel
    type: rigid_body
    mass: 4.0
    center_of_mass: [0, 0, 0]
    inertia: [0.3, 0.3, I]
    origin: [0, 0, 0]
joints:
  - {type: revolute, name: axle, at: {body: flywheel, local: [0, 0, 0]},
     to: ground, axis: [0, 0, 1]}
force_elements:
  - {type: torque_motor, name: motor, joint: axle, stall_torque: T_s,
     free_speed: w_f}
solver:
  type: generalized_alpha
  t_end: 3.0
  output_interval: 0.001
  generalized_alpha: {h: 5e-4, rho_inf: 0.9, tolerance: 1e-12}
  ida: {rtol: 1e-10}
output:
  vtk: false
probes:
  rim: {body: flywheel, local: [1, 0, 0]}
