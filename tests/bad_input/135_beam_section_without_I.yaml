# expect-where: 14:14
# expect: a beam's section needs I, its second moment of area
# The one mistake: a beam body's section of A alone (the truss's form).
case: bad_input_truss
description: A hanging beam whose section lacks I
units: SI
materials:
  steel: {E: 2.1e11, rho: 7850}
bodies:
  - name: bar
    type: beam_line
    element: beam
    material: steel
    section: {A: 1e-4}
    start: [0, 0, 0]
    end: [0, -1, 0]
    elements: 2
boundary_conditions:
  - {type: clamp, at: {body: bar, node: first}}
loads:
  - {type: gravity, value: [0, -9.81, 0]}
solver:
  type: static
  steps: 2
output:
  vtk: false
