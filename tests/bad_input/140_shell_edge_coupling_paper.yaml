# expect-where: 17:20
# expect: edge_coupling: interior_penalty is a term of bending: exact
# The one mistake: the edge coupling asked for a shell with the paper measure, whose moments it does not have.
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
    bending: paper
    edge_coupling: interior_penalty
boundary_conditions:
  - {type: clamp, at: {body: strip, edge: i0}}
solver:
  type: static
  steps: 1
output:
  vtk: false
