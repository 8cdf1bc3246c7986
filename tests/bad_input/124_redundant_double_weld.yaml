# expect-where: 13:5
# expect: joint 'clamp' (weld, row 0) is redundant: its constraint is already imposed by joint 'base' (weld)
# The one mistake: a body welded to ground twice at the same point (the
# second weld, 'clamp', repeats every row of the first, 'base').
# The later weld is named, not the original.
case: bad_input_double_weld
bodies:
  - {name: arm, type: rigid_body, mass: 1, inertia: [1, 1, 1],
     origin: [0, 0, 0]}
joints:
  - {type: weld, name: base, at: {body: arm, local: [0, 0, 0]},
     to: ground}
  - {type: weld, name: clamp, at: {body: arm, local: [0, 0, 0]},
     to: ground}
loads:
  - {type: gravity, value: [0, 0, -9.81], ramp: constant}
solver: {type: generalized_alpha, t_end: 0.01, output_interval: 0.01,
         generalized_alpha: {h: 1e-3}}
output: {vtk: false}
