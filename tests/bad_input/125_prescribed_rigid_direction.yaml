# expect-where: 19:5
# expect: joint 'tilt' (prescribed, row 0) is redundant: its constraint is already imposed by the frame constraints of the rigid bodies it acts on
# The one mistake: a prescribed motion of a.x, a component of a rigid
# body's direction vector a, which the body's own frame constraints
# (|a| = 1 and right angles, added by the loader) already hold at the
# reference. The message names the user's joint at its line; never the
# loader's 'lower.frame' at 1:1 (before).
case: bad_input_prescribed_rigid_direction
bodies:
  - {name: upper, type: rigid_body, mass: 1, center_of_mass: [0.5, 0, 0],
     inertia: [1e-4, 0.0833, 0.0833], origin: [0, 0, 0]}
  - {name: lower, type: rigid_body, mass: 1, center_of_mass: [0.5, 0, 0],
     inertia: [1e-4, 0.0833, 0.0833], origin: [1, 0, 0]}
joints:
  - {type: revolute, name: shoulder, at: {body: upper, local: [0, 0, 0]},
     to: ground, axis: [0, 1, 0]}
  - {type: revolute, name: elbow, at: {body: lower, local: [0, 0, 0]},
     to: {body: upper, local: [1, 0, 0]}, axis: [0, 1, 0]}
  - {type: prescribed, name: tilt, at: {body: lower, node: first},
     components: [a.x], value: 0.5}
loads:
  - {type: gravity, value: [0, 0, -9.81], ramp: constant}
solver: {type: generalized_alpha, t_end: 0.01, output_interval: 0.01,
         generalized_alpha: {h: 1e-3}}
output: {vtk: false}
