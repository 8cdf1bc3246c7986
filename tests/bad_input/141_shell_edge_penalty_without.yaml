# expect-where: 18:19
# expect: edge_penalty is read only with the edge coupling
# The one mistake: an edge penalty with the coupling turned off (it would be ignored).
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
    edge_coupling: none
    edge_penalty: 5
boundary_conditions:
  - {type: clamp, at: {body: strip, edge: i0}}
solver:
  type: static
  steps: 1
output:
  vtk: false
