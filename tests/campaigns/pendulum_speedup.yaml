# The benchmark of docs/campaigns.md (not a test): 8 runs of 1 s or more
# of the flexible pendulum (cases/benchmarks/flexible_pendulum.yaml) over
# 10 s, elements x generalized-alpha step; `ancf sweep` with --jobs 1 and
# --jobs 2 (tools: time ancf sweep tests/campaigns/pendulum_speedup.yaml
# -o DIR --jobs N).
campaign:
  case: ../../cases/benchmarks/flexible_pendulum.yaml
  set:
    solver.t_end: 10
  grid:
    bodies.0.elements: [20, 24, 28, 32]
    solver.generalized_alpha.h: [2.5e-4, 2e-4]
  collect:
    final: [tip.x, tip.z]
    min: [tip.z]
    summary: [steps, newton_iterations]
