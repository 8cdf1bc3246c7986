# expect-where: 13:5
# expect: joint 'clamp' (weld, row 0) is redundant: its constraint is already imposed by joint 'hinge' (revolute)
# The one mistake: a body on a revolute joint to ground, then welded to
# ground at the same point: the weld's point rows repeat the revolute's.
# The weld came later and is named.
case: bad_input_weld_after_revolute
bodies:
  - {name: arm, type: rigid_body, mass: 1, inertia: [1, 1, 1],
     origin: [0, 0, 0]}
joints:
  - {type: revolute, name: hinge, at: {body: arm, local: [0, 0, 0]},
     to: ground, axis: [0, 1, 0]}
  - {type: weld, name: clamp, at: {body: arm, local: [0, 0, 0]},
     to: ground}
loads:
  - {type: gravity, value: [0, 0, -9.81], ramp: constant}
solver: {type: generalized_alpha, t_end: 0.01, output_interval: 0.01,
         generalized_alpha: {h: 1e-3}}
output: {vtk: false}
