# expect-where: 13:5
# expect: joint 'drive' (motor, row 0) is redundant: its constraint is already imposed by joint 'hinge' (revolute)
# The one mistake: a motor that turns the body about z, after a revolute
# joint about y that already holds the rotation about z. The motor is the
# joint to remove (or to turn about y).
case: bad_input_motor_after_revolute
bodies:
  - {name: arm, type: rigid_body, mass: 1, inertia: [1, 1, 1],
     origin: [0, 0, 0]}
joints:
  - {type: revolute, name: hinge, at: {body: arm, local: [0, 0, 0]},
     to: ground, axis: [0, 1, 0]}
  - {type: motor, name: drive, at: {body: arm, local: [0, 0, 0]},
     to: ground, axis: [0, 0, 1], angle: 1}
loads:
  - {type: gravity, value: [0, 0, -9.81], ramp: constant}
solver: {type: generalized_alpha, t_end: 0.01, output_interval: 0.01,
         generalized_alpha: {h: 1e-3}}
output: {vtk: false}
