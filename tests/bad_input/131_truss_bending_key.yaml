# expect-where: 19:5
# expect: unknown key 'bending' in a beam_line body of truss elements (expected one of: name, type, material, element, elements, start, end, section)
# The one mistake: a beam's key on a body of truss elements (the truss
# declares section only).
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
    bending: exact
boundary_conditions:
  - {type: pin, at: {body: bar, node: first}}
loads:
  - {type: gravity, value: [0, -9.81, 0]}
solver:
  type: static
  steps: 2
output:
  vtk: false
