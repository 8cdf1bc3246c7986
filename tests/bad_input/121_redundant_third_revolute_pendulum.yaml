# expect-where: 18:5
# expect: joint 'hip' (revolute, row 0) is redundant: its constraint is already imposed by joint 'shoulder' (revolute) (the rows
# The one mistake: a double pendulum whose third revolute joint 'hip'
# pins the upper link to ground at the shoulder again. 'hip' is the one
# that repeats; 'elbow', between the two, has nothing to do with it and is
# not named.
case: bad_input_third_revolute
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
  - {type: revolute, name: hip, at: {body: upper, local: [0, 0, 0]},
     to: ground, axis: [0, 1, 0]}
loads:
  - {type: gravity, value: [0, 0, -9.81], ramp: constant}
solver: {type: generalized_alpha, t_end: 0.01, output_interval: 0.01,
         generalized_alpha: {h: 1e-3}}
output: {vtk: false}
