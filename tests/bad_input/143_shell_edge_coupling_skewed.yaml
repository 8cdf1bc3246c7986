# expect-where: 10:5
# expect: the edge coupling of bending: exact needs elements whose edges meet at right angles
# The one mistake: bending: exact (with its edge coupling, the default) on a skewed mesh.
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
    angle_deg: 60
    elements: [4, 1]
    bending: exact
boundary_conditions:
  - {type: clamp, at: {body: strip, edge: i0}}
solver:
  type: static
  steps: 1
output:
  vtk: false
