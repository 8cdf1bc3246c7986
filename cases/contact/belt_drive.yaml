# A flat-belt drive: two equal pulleys (surface radius R = 0.1 m, centre
# distance D = 0.3 m, wrap pi on each), a closed belt of 46 ANCF beam
# elements with bristle (elastic stick-slip) friction mu = 0.3,
# pre-tensioned by a dead-weight tensioner, the driver turned by a motor joint (spin-up to
# omega), the driven pulley braked by a viscous torque c omega_2.
#
# Geometry (plane xy, pulley axes z): driver P1 at the origin, driven P2 at
# (D, 0). The belt's axis runs at rho = R + rc (rc = 5 mm the belt's
# contact radius, half its thickness): counterclockwise, like the pulleys,
# it is made of four bodies whose reference is the exact belt path
#   bottom: line (0, -rho) -> (D, -rho)      (slack span: P1 pays it out)
#   wrap2:  arc about P2 from -90 to 90 deg
#   top:    line (D, rho) -> (0, rho)        (tight span: P1 winds it in)
#   wrap1:  arc about P1 from 90 to 270 deg
# The generators do not close a loop (a beam_arc of 360 deg has n + 1
# nodes, the last one at the first one's place, not joined) and no joint
# kind couples two beam nodes' gradients (hinge is for shell edges,
# spherical holds positions only). So each of the four junctions is a
# "splice": a small rigid body (1 g) to which both end nodes are welded
# (weld of a beam node: 3 position rows + 2 rows holding the direction of
# r_x in the splice's frame, its length free): the two ends share their
# position and the direction of their tangent, the belt is C1 through the
# splice (its stretch may differ on the two sides, as an element's does
# at a node). The splice's rotation about the belt's tangent is not held
# (the beam has no torsion): a free rotation that nothing drives.
# Out of the plane: the spans' nodes are held at z = 0 (z, rx.z fixed); the
# wraps' nodes are free in z and held there by the splices (a fixed z on
# both sides of a splice would make its two z rows repeat each other).
#
# Pre-tension: P2 turns on a revolute joint on a carriage that slides
# along x (prismatic to ground) and is pulled away from P1 by a constant
# force F (spring_damper actuator, ramped in over 0.03 s; its damper,
# about critical for the carriage on the belt's stiffness, only acts while
# the carriage moves). The carriage in equilibrium gives, exactly,
#   T_tight + T_slack = F + 2 m' v^2     (m' v^2: the belt's centrifugal
#                                         tension at speed v)
# so the belt starts from T0 = F/2 at rest, stress-free reference.
#
# Load: rotational_spring_damper on P2's revolute, damping c2 only (tau =
# -c2 omega_2). Chosen over a constant torque_motor torque because it
# gives no torque at rest (the belt is not yet tensioned when the run
# starts: a constant brake would slip the belt during the tension ramp),
# it rises with the spin-up by itself, and it damps the driven pulley's
# torsional vibration on the spans' stiffness; its steady torque is the
# transmitted torque M = c2 omega_2, read from its probe.
# c2 is set so that T_t / T_s = 1.8 (< exp(mu pi) = 2.57: no gross slip):
# T_t - T_s = F (1.8 - 1) / (1.8 + 1), M = (T_t - T_s) rho.
#
# Belt: EA = 5e4 N (strain 0.5 % at T_t), EI = 5e-4 N m^2 (a belt:
# EI / (T_s rho^2) = 3e-4, bending negligible), m' = 0.12 kg/m; bending:
# exact, so that axial_strain is eps = |r'| - 1 and the tension T = EA eps.
# Friction: bristle, k_t = 1e9 N/m per m. What k_t must be stiff against is
# not its elastic stretch mu p / k_t (0.5 um) but the shear layer it adds:
# in the adhesion arc the belt on the bristles obeys T'' = (k_t / EA)(T - T_s)
# (dT/ds = k_t d, d' = eps - eps_s), so the slip arc is preceded by an
# elastic rise of length l = sqrt(EA / k_t) and starts at
# T_1 = T_s / (1 - mu l / rho) instead of T_s (rigid-tangent creep theory,
# which the checker uses, is l -> 0). mu l / rho = 2.0 % here; k_t = 1e8
# gave l = 22 mm, 6.4 %: the rise began near -45 deg instead of -22 deg.
# The mesh is uniform along the loop (spans 27.3 mm, wraps 27.5 mm): the
# belt moves through the pulleys (half the loop by t = 0.6), so with 6
# elements per span the 50 mm span elements sat on the driven wrap during
# the measured window (27 deg each: the bump at 40-65 deg). The driven
# pulley's speed ripple (+-0.5 %) is the elements' passing (v / L_e =
# 38 Hz and its harmonics 76, 114, 152 Hz, near the pulley's torsional mode
# on the spans' stiffness, about 110 to 140 Hz; not the tensioner: 5 times
# its damping left it); elements 0.73 times as long (16 per wrap) cut its rms
# from 0.028 to 0.012 rad/s.
# rho_inf 0.5: the bristle law has no tangential damping, and its stick
# mode (k_t on the belt's mass, 14 kHz, omega h = 18) is far beyond what
# h resolves; with k_t = 1e8 and rho_inf 0.8 the tension along the slip arc
# stood 4 % above the profile (the points there stuck part of the time;
# h/2 did not change it), with rho_inf 0.5 0.5 %. With k_t = 1e9 the two
# differ less than the runs' scatter (rho_inf 0.8: worst 0.8 % with this
# output_interval, 2.2 % with 2e-3, which changes Newton's tolerance);
# rho_inf 0.5 also halves the failed steps.
# Regularized Coulomb (slip_speed 1e-5, 1/200 of the largest creep speed)
# made generalized-alpha halve its step 1400 times in 0.15 s (Newton's iterate leaves the band
# |v_t| ~ eps where the law's tangent holds); a contact onset of 1e-6
# (instead of the default 0.01 rc) did the same at first contact.
# linear_solver klu: `auto` picks UMFPACK here (the pulleys' columns are
# dense: every contact element touches them), 16 times slower per
# factorization for these 300 unknowns.
# Checked by tests/check_belt_drive.py (Euler-Eytelwein on the slip arc of
# the driven pulley, transmitted torque, balance of the pulley forces,
# generalized-alpha against IDA).
case: belt_drive
description: Flat-belt drive, closed pre-tensioned ANCF belt with bristle friction
units: SI
parameters:
  R: 0.1                 # pulley surface radius
  rc: 0.005              # belt contact radius (half its thickness)
  rho: R + rc            # radius of the belt's axis on the pulley
  D: 0.3                 # centre distance
  mu: 0.3
  F: 400.0               # tensioner force: T_t + T_s
  ratio: 1.8             # design T_t / T_s
  omega: 10.0            # driver speed (rad/s)
  t_spin: 0.15           # spin-up time
  c2: F*(ratio - 1)/(ratio + 1)*rho/omega   # brake: M = c2 omega_2
  E: 5e8
  A: 1e-4
  I: 1e-12
  ns: 11                 # elements per span (27 mm, as the wraps' 27.5 mm)
  nw: 12                 # elements per wrap
  ms: 1e-3               # splice mass
  kt: 1e9                # bristle stiffness (N/m per m)
materials:
  belt: {E: E, nu: 0.3, rho: 1200}
bodies:
  - {name: bottom, type: beam_line, material: belt, section: {A: A, I: I},
     bending: exact, start: [0, -rho, 0], end: [D, -rho, 0], elements: ns}
  - {name: wrap2, type: beam_arc, material: belt, section: {A: A, I: I},
     bending: exact, center: [D, 0, 0], radius: rho, angles_deg: [-90, 90],
     elements: nw}
  - {name: top, type: beam_line, material: belt, section: {A: A, I: I},
     bending: exact, start: [D, rho, 0], end: [0, rho, 0], elements: ns}
  - {name: wrap1, type: beam_arc, material: belt, section: {A: A, I: I},
     bending: exact, center: [0, 0, 0], radius: rho, angles_deg: [90, 270],
     elements: nw}
  - {name: P1, type: rigid_body, mass: 1.0, inertia: [3e-3, 3e-3, 5e-3],
     origin: [0, 0, 0]}
  - {name: P2, type: rigid_body, mass: 1.0, inertia: [3e-3, 3e-3, 5e-3],
     origin: [D, 0, 0]}
  - {name: carriage, type: rigid_body, mass: 1.0, inertia: [1e-3, 1e-3, 1e-3],
     origin: [D, 0, 0]}
  - {name: s1, type: rigid_body, mass: ms, inertia: [1e-8, 1e-8, 1e-8],
     origin: [0, -rho, 0]}
  - {name: s2, type: rigid_body, mass: ms, inertia: [1e-8, 1e-8, 1e-8],
     origin: [D, -rho, 0]}
  - {name: s3, type: rigid_body, mass: ms, inertia: [1e-8, 1e-8, 1e-8],
     origin: [D, rho, 0]}
  - {name: s4, type: rigid_body, mass: ms, inertia: [1e-8, 1e-8, 1e-8],
     origin: [0, rho, 0]}
boundary_conditions:
  - {type: fix, at: {body: bottom, where: {z: 0}}, components: [z, rx.z]}
  - {type: fix, at: {body: top, where: {z: 0}}, components: [z, rx.z]}
joints:
  # the splices: the loop closed at the four tangent points
  - {type: weld, at: {body: wrap1, node: last}, to: {body: s1, local: [0, 0, 0]}}
  - {type: weld, at: {body: bottom, node: first}, to: {body: s1, local: [0, 0, 0]}}
  - {type: weld, at: {body: bottom, node: last}, to: {body: s2, local: [0, 0, 0]}}
  - {type: weld, at: {body: wrap2, node: first}, to: {body: s2, local: [0, 0, 0]}}
  - {type: weld, at: {body: wrap2, node: last}, to: {body: s3, local: [0, 0, 0]}}
  - {type: weld, at: {body: top, node: first}, to: {body: s3, local: [0, 0, 0]}}
  - {type: weld, at: {body: top, node: last}, to: {body: s4, local: [0, 0, 0]}}
  - {type: weld, at: {body: wrap1, node: first}, to: {body: s4, local: [0, 0, 0]}}
  # the pulleys
  - {type: revolute, name: axle1, at: {body: P1, local: [0, 0, 0]}, to: ground,
     axis: [0, 0, 1]}
  - {type: motor, name: drive, at: {body: P1, local: [0, 0, 0]}, to: ground,
     axis: [0, 0, 1], angle: omega, ramp: {spin_up: t_spin}}
  - {type: revolute, name: axle2, at: {body: P2, local: [0, 0, 0]},
     to: {body: carriage, local: [0, 0, 0]}, axis: [0, 0, 1]}
  - {type: prismatic, name: slide, at: {body: carriage, local: [0, 0, 0]},
     to: ground, axis: [1, 0, 0]}
force_elements:
  - {type: rotational_spring_damper, name: brake, joint: axle2, damping: c2}
  - {type: spring_damper, name: tensioner, at: {body: carriage, local: [0, 0, 0]},
     to: ground, anchor: [D + 1, 0, 0], damping: 1000, actuator: F,
     ramp: [[0, 0], [0.03, 1]]}
contacts:
  - name: driver
    bodies: [bottom, wrap2, top, wrap1]
    radius: rc
    with: {cylinder: {point: [0, 0, 0], axis: [0, 0, 1], radius: R}, body: P1}
    stiffness: 1e8       # p = T / rho = 1.4 to 2.5 kN/m sinks 14 to 25 um
    damping: 1000        # 0.15 of critical for m' on k
    onset: 5e-5
    friction: {law: bristle, mu: mu, stiffness: kt}
  - name: driven
    bodies: [bottom, wrap2, top, wrap1]
    radius: rc
    with: {cylinder: {point: [D, 0, 0], axis: [0, 0, 1], radius: R}, body: P2}
    stiffness: 1e8
    damping: 1000
    onset: 5e-5
    friction: {law: bristle, mu: mu, stiffness: kt}
solver:
  type: generalized_alpha
  t_end: 0.6
  output_interval: 0.01
  generalized_alpha: {h: 2e-4, rho_inf: 0.5}
  ida: {rtol: 1e-6}
  linear_solver: klu
output:
  vtk: true
  vtk_every: 1
probes:
  brake: {kind: force_element, force: brake}
  tensioner: {kind: force_element, force: tensioner}
  driver: {kind: contact, contact: driver}
  driven: {kind: contact, contact: driven}
  axle2: {kind: reaction, joint: axle2, body: P2}
  carriage: {body: carriage, local: [0, 0, 0]}
