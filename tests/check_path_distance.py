#!/usr/bin/env python3
"""Compares a computed equilibrium path with a reference path point by
point when neither the load nor the displacement is monotone along it (a
snap-back): for every reference point (x_ref, t_ref) the distance to the
computed poly-line (x, t) (one vertex per converged increment) in the plane
scaled by the reference's ranges, d = min over segments of
sqrt((dx / range_x)^2 + (dt / range_t)^2), must not exceed the tolerance.
Reference: a CSV with '#' comment lines and a header `[-]COLUMN,t` naming
a probes.csv column (leading '-' negates it) and the load factor.
Usage: check_path_distance.py PROBES_CSV REFERENCE_CSV TOLERANCE"""
import csv, math, sys

probes, reference, tol = sys.argv[1], sys.argv[2], float(sys.argv[3])
lines = [l for l in open(reference) if l.strip() and not l.startswith("#")]
name_x, name_t = [s.strip() for s in lines[0].split(",")[:2]]
ref = [tuple(float(v) for v in l.split(",")[:2]) for l in lines[1:]]
sign = -1.0 if name_x.startswith("-") else 1.0
rows = list(csv.DictReader(open(probes)))
path = [(sign * float(r[name_x.lstrip("-")]), float(r[name_t])) for r in rows]
if not all(math.isfinite(a) and math.isfinite(b) for a, b in path):
    print("FAIL: a number in probes.csv is not finite")
    sys.exit(1)
rx = max(p[0] for p in ref) - min(p[0] for p in ref)
rt = max(p[1] for p in ref) - min(p[1] for p in ref)


def distance(p):
    best = math.inf
    for (ax, at), (bx, bt) in zip(path, path[1:]):
        ax, at, bx, bt = ax / rx, at / rt, bx / rx, bt / rt
        px, pt = p[0] / rx, p[1] / rt
        dx, dt = bx - ax, bt - at
        L2 = dx * dx + dt * dt
        s = 0.0 if L2 == 0 else max(0.0, min(1.0, ((px - ax) * dx + (pt - at) * dt) / L2))
        best = min(best, math.hypot(px - ax - s * dx, pt - at - s * dt))
    return best


print(f"{name_x:>10} {name_t:>10} {'distance':>10}  (scaled by ranges {rx:.4g}, {rt:.4g}; tolerance {tol})")
worst, failures = 0.0, 0
for p in ref:
    d = distance(p)
    worst = max(worst, d)
    failures += d > tol
    print(f"{p[0]:10.4g} {p[1]:10.4g} {d:10.3e}  {'yes' if d <= tol else 'NO'}")
print(f"{'FAIL' if failures else 'PASS'}: {failures} point(s) out of tolerance; worst distance {worst:.3e}")
sys.exit(1 if failures else 0)
