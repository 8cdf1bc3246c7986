# A 40-run study of the seed paper's semicircular cantilever
# (cases/paper/semicircle_beam.yaml): Young's modulus of the material (the
# end moment stays tied to the case's parameter E, so a stiffer material
# closes less of the circle) x elements x load steps, coarse enough that
# each run takes well under a second (tests/check_campaign.py; docs/campaigns.md).
campaign:
  case: ../../cases/paper/semicircle_beam.yaml
  grid:
    materials.steel.E: [2.1e10, 3.15e10]
    bodies.0.elements: [4, 6, 8, 10]
    solver.steps: [4, 5, 6, 8, 10]
  collect:
    summary: [newton_iterations, probes.tip.ux]
    final: [tip.x, tip.y]
    max: [tip.uy]
    min: [tip.ux]
