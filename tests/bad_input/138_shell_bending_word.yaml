# expect-where: 16:14
# expect: unknown bending 'exakt' (paper: the curvature change b_ab - B_ab
# The one mistake: a misspelt bending measure of a shell body (paper or exact).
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
    bending: exakt
boundary_conditions:
  - {type: clamp, at: {body: strip, edge: i0}}
solver:
  type: static
  steps: 1
output:
  vtk: false
