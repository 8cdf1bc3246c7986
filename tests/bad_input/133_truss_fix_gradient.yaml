# expect-where: 19:69
# expect: unknown component 'rx.x' for a node with 3 coordinates (x, y, z, no gradients: a truss node)
# The one mistake: a gradient component on a truss node.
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
  - {type: fix, at: {body: bar, node: first}, components: [x, y, z, rx.x]}
loads:
  - {type: gravity, value: [0, -9.81, 0]}
solver:
  type: static
  steps: 2
output:
  vtk: false
