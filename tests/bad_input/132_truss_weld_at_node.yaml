# expect-where: 22:22
# expect: a weld holds directions, and node 2 carries none
# The one mistake: a weld (which holds a node's gradients) at a node of
# a truss, which has no gradient coordinates.
case: bad_input_truss
description: A hanging bar of two trusses, the base of the truss refusals
units: SI
materials:
  steel: {E: 2.1e11, rho: 7850}
bodies:
  - name: bar
    type: beam_line
    element: truss
    material: steel
    section: {A: 1e-4}
    start: [0, 0, 0]
    end: [0, -1, 0]
    elements: 2
boundary_conditions:
  - {type: pin, at: {body: bar, node: first}}
joints:
  - {type: weld, at: {body: bar, node: last}, to: ground}
loads:
  - {type: gravity, value: [0, -9.81, 0]}
solver:
  type: static
  steps: 2
output:
  vtk: false
