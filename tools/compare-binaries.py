#!/usr/bin/env python3
"""compare-binaries.py OLD_ANCF NEW_ANCF [REPEATS] - the per-step time of two
builds of `ancf` on the same cases, measured side by side: the runs of the
two binaries alternate (old, new, old, new, ...) so that both see the same
machine load, and the fastest of REPEATS runs of each (default 5) is kept.
Prints one Markdown row per case: ms per step of each, their ratio
new/old, and the run-to-run scatter of each (largest / fastest - 1), and
says whether both wrote the same probes.csv (a refactor must not change the
numbers). Cases: the peer problems of cases/peers/ and two paper cases
(statics and dynamics). Run it from the source tree.
OLD_ENV (e.g. "LD_LIBRARY_PATH=/usr/lib/x86_64-linux-gnu/blas:/usr/lib/x86_64-linux-gnu/lapack"
to run the old binary on the reference BLAS it shipped with) is added to
the old binary's environment only. As a module: compare(old, new, repeats,
cases, old_env) returns the rows as dicts."""
import json
import os
import subprocess
import sys
import tempfile

CASES = [
    ("cases/peers/cable_pendulum_32.yaml", []),
    ("cases/peers/cable_pendulum_128.yaml", []),
    ("cases/peers/cable_pendulum_512.yaml", []),
    ("cases/peers/plate_gravity_16x16.yaml", []),
    ("cases/peers/plate_gravity_32x32.yaml", []),
    ("cases/paper/pullout_cylinder_8x12.yaml", []),
    ("cases/paper/double_shell_pendulum_6x4.yaml", []),
    ("cases/benchmarks/pendulum_conservative.yaml", ["solver.type=ida"]),
]


def run(ancf, case, sets, out, env=None):
    args = [ancf, "run", case, "-o", out, "--quiet", "--set", "output.vtk=false"]
    for s in sets:
        args += ["--set", s]
    r = subprocess.run(args, capture_output=True, text=True, env=env)
    if r.returncode != 0:
        sys.exit(f"{' '.join(args)}: exit {r.returncode}\n{r.stderr}")
    s = json.load(open(os.path.join(out, "summary.json")))
    return s, open(os.path.join(out, "probes.csv")).read()


def env_with(assignments):
    env = dict(os.environ)
    for a in assignments.split():
        k, _, v = a.partition("=")
        env[k] = v
    return env


def compare(old, new, repeats, cases=CASES, old_env=""):
    work = tempfile.mkdtemp(prefix="ancf-compare-")
    envs = {old: env_with(old_env) if old_env else None, new: None}
    rows = []
    for case, sets in cases:
        t = {old: [], new: []}
        probes, summ = {}, {}
        for _ in range(repeats):
            for b in (old, new):
                s, p = run(b, case, sets, os.path.join(work, "a" if b == old else "b"), envs[b])
                t[b].append(s["timings"]["ms_per_step"])
                probes[b], summ[b] = p, s
        lo, ln = min(t[old]), min(t[new])
        rows.append(dict(case=os.path.basename(case)[:-5], sets=sets, old=lo, new=ln,
                         ratio=ln / lo, scatter_old=max(t[old]) / lo - 1,
                         scatter_new=max(t[new]) / ln - 1,
                         same=probes[old] == probes[new], old_summary=summ[old],
                         new_summary=summ[new]))
    return rows


def main():
    old, new = sys.argv[1], sys.argv[2]
    repeats = int(sys.argv[3]) if len(sys.argv) > 3 else 5
    print("| case | old ms/step | new ms/step | new/old | scatter old | scatter new | probes |")
    print("| --- | ---: | ---: | ---: | ---: | ---: | --- |")
    rows = compare(old, new, repeats, CASES, os.environ.get("OLD_ENV", ""))
    for r in rows:
        name = r["case"] + (" (" + ", ".join(r["sets"]) + ")" if r["sets"] else "")
        print(f"| {name} | {r['old']:.4g} | {r['new']:.4g} | {r['ratio']:.3f} | "
              f"{r['scatter_old']:.1%} | {r['scatter_new']:.1%} | "
              f"{'identical' if r['same'] else 'different'} |")
    ratios = [r["ratio"] for r in rows]
    print(f"\nratio new/old: {min(ratios):.3f} ... {max(ratios):.3f}")


if __name__ == "__main__":
    main()
