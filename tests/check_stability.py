#!/usr/bin/env python3
"""check_stability.py ANCF SRC OUT WHICH - the stability of static
equilibria (solver.inertia, probes.csv stability.*, summary.json
"stability", stability.require_stable; docs/continuation.md "Stability"):

  pendulum  tests/cases/stability_pendulum.yaml (spherical pivot) and
            stability_pendulum_planar.yaml (prescribed pivot, in a plane):
            a rod's potential +-(W L/2) cos(theta) per swing plane gives
            upright 2 (planar 1) negative eigenvalues at every converged
            step, hanging 0; by both methods (ldlt exactly; shift_invert
            at least 1 of the double negative eigenvalue and at most 2:
            a Krylov method may count a multiple eigenvalue once,
            counted() below);
            stability.require_stable: exit 3 upright (every row still
            written), exit 0 hanging.
  column    tests/cases/stability_column.yaml: Euler's clamped-free column,
            P_cr = pi^2 E I / (4 L^2), loaded to 1.5 P_cr: 0 negative below
            t = 2/3, 2 above (both methods, and with a clamp for the weld:
            the joint-free path), and the zero of the eigenvalue nearest 0,
            interpolated between the two steps around it, within 1e-3 of
            2/3.
  roof      cases/benchmarks/snapping_roof.yaml (8x8, arc length): the count
            goes 0 -> 1 -> 0, each change within one step of an extremum of
            the load factor along the path (the limit points: the load
            maximum and minimum, located from the run's own path, which is
            a quantity independent of the tangent's inertia), and
            summary.json agrees with probes.csv.
  follower  cases/benchmarks/strip_roll_up.yaml (an edge moment: an
            unsymmetric tangent once loaded): shift_invert (ldlt on the
            unloaded row 0: "mixed"), stable up to half the load
            (near the unloaded state the tangent is the elastic stiffness,
            positive definite on the clamped strip), and solver.inertia:
            ldlt refused with exit 2. (Further on, at t ~ 0.94, a real
            eigenvalue of the unsymmetric tangent crosses zero, on 20x4 and
            40x2 meshes alike: docs/continuation.md, "Stability"; not
            asserted here.)
"""
import csv
import json
import os
import subprocess
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from checklib import finish  # noqa: E402

ancf, src, out, which = sys.argv[1:5]
fail = []


def run(case, name, sets=(), code=0):
    d = os.path.join(out, name)
    args = [ancf, "run", case, "-o", d, "--quiet"]
    for s in sets:
        args += ["--set", s]
    r = subprocess.run(args, capture_output=True, text=True, timeout=900)
    if r.returncode != code:
        fail.append(f"{name}: exit {r.returncode}, expected {code}: "
                    f"{r.stderr.strip()[:400]}")
    rows = list(csv.DictReader(open(os.path.join(d, "probes.csv"))))
    summary = json.load(open(os.path.join(d, "summary.json")))
    return rows, summary, r


def ldlt_built():
    """0 in a build without CHOLMOD (solver.inertia: ldlt refused)."""
    r = subprocess.run([ancf, "run", os.path.join(src, "tests", "cases",
                                                  "stability_column.yaml"),
                        "-o", os.path.join(out, "ldlt_probe"), "--quiet",
                        "--set", "solver.inertia=ldlt", "--set",
                        "solver.steps=1"], capture_output=True, text=True,
                       timeout=300)
    if "needs a build with CHOLMOD" in r.stderr:
        print("skip ldlt: this build has no CHOLMOD (shift_invert only)")
        return 0
    return 1


METHODS = ("ldlt", "shift_invert") if ldlt_built() else ("shift_invert",)


def counts(rows):
    return [int(r["stability.negative_eigenvalues"]) for r in rows]


def counted(c, want, method):
    """A count as the method can give it: ldlt the exact inertia (Sylvester);
    shift_invert at least one of a multiple negative eigenvalue (a Krylov
    space from one start vector holds one direction of each eigenspace in
    exact arithmetic; rounding usually, not always, reveals the others), so
    a count in [1, want] where want > 0, and 0 where want is 0: the verdict
    stable/unstable is exact either way."""
    if method == "shift_invert" and want > 0:
        return 1 <= c <= want
    return c == want


def check_rows(name, rows, want, what, method="ldlt"):
    got = counts(rows)[1:]  # row 0: the unloaded reference (not judged)
    stable = [int(r["stability.stable"]) for r in rows][1:]
    ok = all(counted(c, want, method) for c in got) and \
        all(s == (want == 0) for s in stable)
    print(f"{'ok  ' if ok else 'FAIL'} {name}: {what}: counts {got} "
          f"(want {want} at every converged step)")
    if not ok:
        fail.append(f"{name}: counts {got}, want {want}")


def pendulum():
    cases = os.path.join(src, "tests", "cases")
    for case, upright in (("stability_pendulum.yaml", 2),
                          ("stability_pendulum_planar.yaml", 1)):
        path = os.path.join(cases, case)
        for method in METHODS:
            for up, want in (("1", upright), ("-1", 0)):
                name = f"{case[:-5]}_{method}_up{up}"
                rows, s, _ = run(path, name, [f"parameters.up={up}",
                                              f"solver.inertia={method}"])
                check_rows(name, rows, want, "upright" if up == "1"
                           else "hanging", method)
                st = s["stability"]
                if st["inertia_method"] != method or \
                        st["stable"] != (want == 0) or \
                        st["unstable_steps"] != (s["steps"] if want else 0):
                    fail.append(f"{name}: summary.json stability {st}")
        rows_free, _, _ = run(path, case[:-5] + "_free", ["parameters.up=1"])
        rows, s, r = run(path, case[:-5] + "_require_up",
                         ["parameters.up=1", "stability.require_stable=true"],
                         code=3)
        if len(rows) != len(rows_free) or "require_stable" not in r.stderr \
                or s["stability"]["pass"] is not False:
            fail.append(f"{case}: require_stable upright: {len(rows)} rows "
                        f"(want {len(rows_free)}), stderr {r.stderr[:300]}")
        else:
            print(f"ok   {case}: require_stable upright exits 3, "
                  f"{len(rows)} rows written: {r.stderr.strip()[:160]}")
        run(path, case[:-5] + "_require_hang",
            ["parameters.up=-1", "stability.require_stable=true"], code=0)


def column():
    path = os.path.join(src, "tests", "cases", "stability_column.yaml")
    for name, sets in (("column_" + m, ["solver.inertia=" + m])
                       for m in METHODS + ("clamped",)):
        if name == "column_clamped":  # no joint: the Cholesky path
            d = os.path.join(out, "column_clamped.yaml")
            text = open(path).read().replace(
                "joints:\n  - {type: weld, name: base, at: {body: column, "
                "node: first}, to: ground}",
                "boundary_conditions:\n  - {type: clamp, at: {body: column, "
                "node: first}}")
            os.makedirs(out, exist_ok=True)
            open(d, "w").write(text)
            rows, s, _ = run(d, name)
        else:
            rows, s, _ = run(path, name, sets)
        t = [float(r["t"]) for r in rows]
        c = counts(rows)
        lam = [float(r["stability.nearest_eigenvalue"]) for r in rows]
        want = [0 if ti < 2 / 3 else 2 for ti in t]
        k = next((i for i in range(1, len(t)) if lam[i - 1] > 0 >= lam[i]),
                 None)
        t0 = None if k is None else \
            t[k - 1] + (t[k] - t[k - 1]) * lam[k - 1] / (lam[k - 1] - lam[k])
        method = sets[0].split("=")[1] if sets else "ldlt"
        ok = all(counted(ci, wi, method) for ci, wi in zip(c, want)) and \
            len(c) == len(want) and t0 is not None and abs(t0 - 2 / 3) < 1e-3
        print(f"{'ok  ' if ok else 'FAIL'} {name}: counts change 0 -> 2 "
              f"between t = {t[k - 1] if k else None} and "
              f"{t[k] if k else None}; nearest eigenvalue zero at t = {t0} "
              f"(Euler: 2/3 = {2 / 3:.6f})")
        if not ok:
            fail.append(f"{name}: counts {c} (want {want}), zero at {t0}")


def extrema(t):
    """Indices of the interior local extrema of the load factor."""
    return [i for i in range(1, len(t) - 1)
            if (t[i] - t[i - 1]) * (t[i + 1] - t[i]) < 0]


def roof():
    path = os.path.join(src, "cases", "benchmarks", "snapping_roof.yaml")
    rows, s, _ = run(path, "roof_8x8",
                     ["parameters.n_circ=8", "parameters.n_axial=8"])
    t = [float(r["t"]) for r in rows]
    c = counts(rows)
    ext = extrema(t)
    changes = [i for i in range(1, len(c)) if c[i] != c[i - 1]]
    print(f"     roof: {len(rows)} rows, load-factor extrema at rows {ext} "
          f"(t = {[round(t[i], 5) for i in ext]}), count changes at rows "
          f"{changes} ({[(c[i - 1], c[i]) for i in changes]})")
    ok = len(ext) == 2 and len(changes) == 2 and \
        [c[i] for i in changes] == [1, 0] and c[0] == 0 and \
        all(e <= ch <= e + 1 for e, ch in zip(ext, changes))
    print(f"{'ok  ' if ok else 'FAIL'} roof: 0 -> 1 at the load maximum "
          f"(t {t[ext[0]] if ext else None}), 1 -> 0 at the minimum "
          f"(t {t[ext[1]] if len(ext) > 1 else None}), each within one step")
    if not ok:
        fail.append(f"roof: extrema {ext}, changes {changes}, counts {c}")
    st = s["stability"]
    summary_changes = [(x["step"], x["from"], x["to"])
                       for x in st["count_changes"]]
    steps = [int(rows[i]["step"]) for i in changes]
    if summary_changes != [(steps[k], c[changes[k] - 1], c[changes[k]])
                           for k in range(len(changes))] or \
            st["unstable_steps"] != sum(1 for x in c[1:] if x > 0) or \
            st["first_unstable_step"] != (steps[0] if steps else None):
        fail.append(f"roof: summary.json {st} disagrees with probes.csv")


def follower():
    path = os.path.join(src, "cases", "benchmarks", "strip_roll_up.yaml")
    rows, s, _ = run(path, "strip_follower")
    check_rows("strip_roll_up", [r for r in rows if float(r["t"]) <= 0.5], 0,
               "edge moment (unsymmetric), t <= 0.5")
    # row 0 (no load: a symmetric tangent) by ldlt, the loaded rows by
    # shift_invert: "mixed"
    if s["stability"]["inertia_method"] != "mixed":
        fail.append(f"strip: method {s['stability']['inertia_method']}")
    r = subprocess.run([ancf, "run", path, "-o",
                        os.path.join(out, "strip_ldlt"), "--quiet", "--set",
                        "solver.inertia=ldlt"], capture_output=True,
                       text=True, timeout=300)
    if r.returncode != 2 or "symmetric" not in r.stderr:
        fail.append(f"strip: inertia ldlt: exit {r.returncode}: "
                    f"{r.stderr[:200]}")
    else:
        print(f"ok   strip: solver.inertia=ldlt refused: "
              f"{r.stderr.strip()[:120]}")


{"pendulum": pendulum, "column": column, "roof": roof,
 "follower": follower}[which]()
finish(fail)
