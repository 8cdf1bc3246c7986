# expect-where: 17:20
# expect: unknown edge_coupling 'dg' (interior_penalty
# The one mistake: a misspelt edge coupling of a bending: exact shell (interior_penalty or none).
case: bad_input_shell_bending
description: A clamped strip, the base of the shell refusals
units: SI
materials:
  rubber: {E: 1.2e6, nu: 0}
bodies:
  - name: strip
    type: shell_parallelogram
    material: rubber
    thickness: 0.1
    lengths: [12, 1]
    elements: [4, 1]
    bending: exact
    edge_coupling: dg
boundary_conditions:
  - {type: clamp, at: {body: strip, edge: i0}}
solver:
  type: static
  steps: 1
output:
  vtk: false
