# expect-where: 10:5
# expect: body 'block': row 0 of its frame constraints (rigid_frame) is redundant: the body's boundary conditions fix part of a direction vector
# The one mistake: a boundary condition that fixes two of the three
# components of the rigid body's direction a. The loader's frame row
# |a| = 1 then holds only a.z, where its gradient 2 a.z is 0: the body's
# own constraint is dependent. The message names the body at its line, not
# a constraint 'block.frame' the user never wrote at 1:1 (before).
case: bad_input_rigid_frame_partly_fixed
bodies:
  - {name: block, type: rigid_body, mass: 1, inertia: [1, 1, 1],
     origin: [0, 0, 0]}
boundary_conditions:
  - {type: fix, at: {body: block, node: first}, components: [a.x, a.y]}
joints:
  - {type: spherical, name: ball, at: {body: block, local: [0, 0, 0]},
     to: ground}
loads:
  - {type: gravity, value: [0, 0, -9.81], ramp: constant}
solver: {type: generalized_alpha, t_end: 0.01, output_interval: 0.01,
         generalized_alpha: {h: 1e-3}}
output: {vtk: false}
