#!/usr/bin/env python3
"""A static solve that cannot go on must stop with exit code 1, a message
naming the load factor reached, and complete, readable outputs holding every
converged step (tests/cases/solve_failure_load_jump.yaml stops at 0.5).
Usage: check_solve_failure.py ANCF SOURCE_DIR OUT_DIR"""
import json, os, subprocess, sys
from checklib import finish

ancf, src, out = sys.argv[1:4]
case = os.path.join(src, "tests/cases/solve_failure_load_jump.yaml")
r = subprocess.run([ancf, "run", case, "-o", out, "--quiet"], capture_output=True, text=True)
fail = []
if r.returncode != 1:
    fail.append(f"exit code {r.returncode}, expected 1")
if "load factor 0.5 " not in r.stderr or "Try" not in r.stderr:
    fail.append("message does not name load factor 0.5 and what to try: " + r.stderr)
s = json.load(open(os.path.join(out, "summary.json")))
if s["status"] != "failed" or "load factor 0.5" not in s["message"]:
    fail.append("summary.json: " + s["status"] + " / " + s["message"])
rows = [l.strip().split(",") for l in open(os.path.join(out, "probes.csv"))][1:]
ts = [float(r[1]) for r in rows]
if ts != [0.0, 0.1, 0.2, 0.3, 0.4, 0.5] or s["steps"] != 5:
    fail.append(f"probes.csv t = {ts}, summary steps = {s['steps']}")
print(r.stderr.strip())
finish(fail)
