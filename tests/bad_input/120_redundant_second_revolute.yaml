# expect-where: 14:5
# expect: joint 'pin_again' (revolute, row 0) is redundant: its constraint is already imposed by joint 'pin' (revolute)
# The one mistake: one rigid body pinned twice by the same revolute joint
# (same point, same axis). The second joint repeats the first, so the
# message must name the second one, never 'pin', which has no joints
# before it (before, the joint blamed followed KLU's column ordering and
# was the first).
case: bad_input_second_revolute
bodies:
  - {name: door, type: rigid_body, mass: 1, inertia: [1, 1, 1],
     origin: [0, 0, 0]}
joints:
  - {type: revolute, name: pin, at: {body: door, local: [0, 0, 0]}, to: ground, axis: [0, 1, 0]}
  - {type: revolute, name: pin_again, at: {body: door, local: [0, 0, 0]}, to: ground, axis: [0, 1, 0]}
loads:
  - {type: gravity, value: [0, 0, -9.81], ramp: constant}
solver: {type: generalized_alpha, t_end: 0.01, output_interval: 0.01,
         generalized_alpha: {h: 1e-3}}
output: {vtk: false}
