#!/usr/bin/env python3
"""Checks that a static run followed its path through a snap instead of
jumping it: the load factor t has a maximum inside the band [lo, hi], comes
down, and rises past hi again; from the last row with t <= lo before that
maximum to the first row with t >= hi after it, the path quantity Q changes
by at most max_jump per increment (the reference jumps by much more there)
in at least min_increments increments; every number is finite.
Pull-out cylinder (Sze, Liu, Lo 2004, test 3.5): the reference (ABAQUS S4R,
tests/reference/sze2004_pullout_cylinder.csv) jumps between t = 0.50 and
0.525 with -U_B 3.653 -> 4.061 (0.41); max_jump 0.1 is a quarter of it.
Usage: check_arc_length_path.py PROBES_CSV [-]COLUMN LO HI MAX_JUMP MIN_INCREMENTS"""
import csv, math, sys

path, column, lo, hi, max_jump, min_inc = sys.argv[1:7]
lo, hi, max_jump, min_inc = float(lo), float(hi), float(max_jump), int(min_inc)
sign = -1.0 if column.startswith("-") else 1.0
rows = list(csv.DictReader(open(path)))
t = [float(r["t"]) for r in rows]
q = [sign * float(r[column.lstrip("-")]) for r in rows]
fail = []
if not all(math.isfinite(v) for r in rows for v in map(float, r.values())):
    fail.append("a number in probes.csv is not finite")
# first local maximum of t inside the band
imax = next((i for i in range(1, len(t) - 1)
             if lo < t[i] < hi and t[i] > t[i - 1] and t[i] >= t[i + 1]), None)
if imax is None:
    fail.append(f"t has no maximum inside [{lo}, {hi}]: the limit point was "
                "not followed (t monotone there)")
else:
    imin = next((i for i in range(imax + 1, len(t) - 1)
                 if t[i] <= t[i - 1] and t[i] < t[i + 1]), None)
    if imin is None:
        fail.append("t does not come down after its maximum")
    else:
        a = max(i for i in range(imax + 1) if t[i] <= lo)
        b = next((i for i in range(imin, len(t)) if t[i] >= hi), None)
        if b is None:
            fail.append(f"t never rises past {hi} after the snap")
        else:
            jumps = [abs(q[i + 1] - q[i]) for i in range(a, b)]
            print(f"limit point: t max {t[imax]:.6g} at {column} = {q[imax]:.6g}, "
                  f"min {t[imin]:.6g} at {q[imin]:.6g}; rows {a}..{b} "
                  f"(t {t[a]:.4g} -> {t[b]:.4g}, {column} {q[a]:.4g} -> {q[b]:.4g}): "
                  f"{b - a} increments, largest |d{column}| {max(jumps):.4g} "
                  f"(allowed {max_jump})")
            if max(jumps) > max_jump:
                fail.append(f"an increment moves {column} by {max(jumps):.4g} > {max_jump}")
            if b - a < min_inc:
                fail.append(f"only {b - a} increments through the band, need {min_inc}")
print("FAIL: " + "; ".join(fail) if fail else "PASS")
sys.exit(1 if fail else 0)
