# expect-where: 29:6
# expect: a tangent needs a beam or shell node (this one is of a truss body)
# The one mistake: a tangent probe at a node that carries no gradient
# (inside a truss element it works: {body, element, xi}).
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
loads:
  - {type: gravity, value: [0, -9.81, 0]}
solver:
  type: static
  steps: 2
output:
  vtk: false
probes:
  t: {kind: tangent, body: bar, node: last}
