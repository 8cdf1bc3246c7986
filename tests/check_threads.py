#!/usr/bin/env python3
"""check_threads.py ANCF SRC OUT - solver.threads (the element loops of the
assembly and the edge couplings on several threads, engine/core/assembly.c,
force_assembly.c) gives the same bits as
one thread: probes.csv byte for byte equal for threads = 1, 2 and 3, and
summary.json's counters equal, on

  the 16x16 plate of cases/peers (256 shells, generalized-alpha, 0.03 s),
  the 128-element cable of cases/peers (jointed, 0.005 s),
  the pull-out cylinder of 16x8 shells (128: one batch of the loops;
  statics, KINSOL, 5 load steps), and the same with bending: exact, whose
  232 edge couplings run in batches of 32 on the threads too;

each evaluates its elements in batches on the threads and scatters them in
element order (docs/performance.md). Also: summary.json names the BLAS in
use and its threads (solver.blas_threads, default 1), and says how many
threads the run had.
"""
import filecmp
import json
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from checklib import finish, run_case  # noqa: E402

ancf, src, out = sys.argv[1:4]
fail = []
CASES = [
    ("cases/peers/plate_gravity_16x16.yaml", ["solver.t_end=0.03"]),
    ("cases/peers/cable_pendulum_128.yaml", ["solver.t_end=0.005", "solver.output_interval=0.001"]),
    ("cases/paper/pullout_cylinder_8x12.yaml", ["solver.steps=5", "bodies.0.elements.0=16"]),
    # the same with bending: exact: its 232 edge couplings also run in
    # batches on the threads (engine/core/force_assembly.c)
    ("cases/paper/pullout_cylinder_8x12.yaml", ["solver.steps=5", "bodies.0.elements.0=16",
                                                "bodies.0.bending=exact"]),
]
COUNTERS = ["steps", "failed_steps", "newton_iterations", "jacobian_evaluations",
            "residual_evaluations", "factorizations", "probes"]
for case, sets in CASES:
    name = os.path.basename(case)[:-5] + ("_exact" if any("bending" in x for x in sets) else "")
    runs = {}
    for t in (1, 2, 3):
        rows, s = run_case(ancf, os.path.join(src, case), out, f"{name}_t{t}",
                           sets + [f"solver.threads={t}", "output.vtk=false"], fail)
        if s is None:
            continue
        runs[t] = s
        if s["timings"]["threads"] != t:
            fail.append(f"{name}: summary.json says {s['timings']['threads']} threads, not {t}")
        blas = s["timings"]["blas"]
        if not blas["library"] or blas["threads"] != 1:
            fail.append(f"{name}: summary.json blas {blas}")
    for t in (2, 3):
        if t not in runs or 1 not in runs:
            continue
        same = filecmp.cmp(os.path.join(out, f"{name}_t1", "probes.csv"),
                           os.path.join(out, f"{name}_t{t}", "probes.csv"), shallow=False)
        diff = [k for k in COUNTERS if runs[1].get(k) != runs[t].get(k)]
        print(f"{name}: threads {t} against 1: probes.csv {'identical' if same else 'DIFFERENT'}, "
              f"counters {'equal' if not diff else diff}")
        if not same or diff:
            fail.append(f"{name}: threads = {t} differs from threads = 1 ({diff})")
    if 1 in runs:
        print(f"{name}: BLAS {runs[1]['timings']['blas']}")
finish(fail)
