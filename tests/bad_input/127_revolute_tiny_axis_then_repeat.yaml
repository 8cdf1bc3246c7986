# expect-where: 15:5
# expect: joint 'pin_again' (revolute, row 0) is redundant: its constraint is already imposed by joint 'pin' (revolute)
# The one mistake: the body pinned twice, the first time about the axis
# [0, 1e-300, 0] (the same direction as [0, 1, 0], written at a tiny scale),
# the second about [0, 1, 0]. A finite axis is normalised by its largest
# component: before, |n|^2 underflowed to 0 and the axis was refused as
# "must not be zero" at the first joint; with a correct axis
# only the repeat 'pin_again' is refused.
case: bad_input_revolute_tiny_axis
bodies:
  - {name: door, type: rigid_body, mass: 1, inertia: [1, 1, 1],
     origin: [0, 0, 0]}
joints:
  - {type: revolute, name: pin, at: {body: door, local: [0, 0, 0]}, to: ground, axis: [0, 1e-300, 0]}
  - {type: revolute, name: pin_again, at: {body: door, local: [0, 0, 0]}, to: ground, axis: [0, 1, 0]}
loads:
  - {type: gravity, value: [0, 0, -9.81], ramp: constant}
solver: {type: generalized_alpha, t_end: 0.01, output_interval: 0.01,
         generalized_alpha: {h: 1e-3}}
output: {vtk: false}
