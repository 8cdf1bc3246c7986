#!/usr/bin/env python3
"""Ctrl-C ends a run cleanly: SIGINT during a dynamic run must give exit
code 1, a message naming the time reached, a summary.json that parses and
says failed, and a probes.csv whose every row is complete (consecutive
output times from 0). Usage: check_sigint.py ANCF SOURCE_DIR OUT_DIR"""
import json, os, signal, subprocess, sys, time

ancf, src, out = sys.argv[1:4]
case = os.path.join(src, "cases/paper/double_shell_pendulum_6x4.yaml")
probes = os.path.join(out, "probes.csv")
if os.path.exists(probes):
    os.remove(probes)
p = subprocess.Popen([ancf, "run", case, "-o", out, "--quiet", "--set", "output.vtk=false"],
                     stderr=subprocess.PIPE, text=True)
deadline = time.time() + 60
while time.time() < deadline:
    time.sleep(0.05)
    if os.path.exists(probes) and sum(1 for _ in open(probes)) > 5:
        break
p.send_signal(signal.SIGINT)
_, err = p.communicate(timeout=120)
fail = []
if p.returncode != 1:
    fail.append(f"exit code {p.returncode}, expected 1")
if "interrupted (SIGINT) at t = " not in err:
    fail.append("message: " + err)
s = json.load(open(os.path.join(out, "summary.json")))
if s["status"] != "failed" or "SIGINT" not in s["message"]:
    fail.append(f"summary: {s['status']} {s['message']}")
rows = [l.rstrip("\n").split(",") for l in open(probes)]
head, data = rows[0], rows[1:]
ts = [float(r[1]) for r in data]
if any(len(r) != len(head) for r in data) or any(abs(t - 0.01 * k) > 1e-9 for k, t in enumerate(ts)):
    fail.append(f"probes.csv rows incomplete or not consecutive: {ts[:3]} ... {ts[-3:]}")
print(err.strip())
print(f"{len(data)} complete rows up to t = {ts[-1] if ts else None}")
for f in fail:
    print("FAIL:", f)
print("PASS" if not fail else "FAIL")
sys.exit(1 if fail else 0)
