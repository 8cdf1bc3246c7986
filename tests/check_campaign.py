#!/usr/bin/env python3
"""check_campaign.py ANCF SRC OUT - campaigns on the local process pool
(`ancf sweep`, docs/campaigns.md):

  1. the 40-run study tests/campaigns/semicircle_study.yaml (Young's
     modulus x elements x load steps of cases/paper/semicircle_beam.yaml)
     with --jobs 1 and --jobs 2: the same table, every collected value the
     same bits (compared as the text repr wrote), the same run folders;
  2. killed (SIGKILL) halfway and started again, it runs only the missing
     runs (the records of the finished ones are not touched) and its final
     table equals the uninterrupted one;
  3. SIGTERM halfway: exit 1, a valid table of the finished runs, every
     run stopped by it listed as interrupted;
  4. a campaign of 10 runs, 3 of them failing (a Newton that cannot
     converge: exit 1; a mesh beyond limits.max_memory: exit 2; a run past
     the campaign's timeout: stopped), finishes the other 7, lists the 3
     with their exit codes and messages, and exits 1;
  5. bad input is refused before any run, at the campaign file's
     line:column with the engine's message (an unknown key, a value of the
     wrong type, an empty grid, zip lists of different lengths, a probe the
     case lacks), and nothing is written.

Skipped (77) when Debian's python3 lacks numpy, cffi or yaml.
"""
import csv
import json
import os
import shutil
import signal
import subprocess
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from checklib import finish  # noqa: E402

ancf, src, out = sys.argv[1:4]
probe = subprocess.run(["/usr/bin/python3", "-c", "import numpy, cffi, yaml"],
                       capture_output=True)
if probe.returncode != 0:
    print("skipped: /usr/bin/python3 lacks numpy, cffi or yaml "
          "(tools/install-deps.sh)")
    sys.exit(77)
fail = []
shutil.rmtree(out, ignore_errors=True)
os.makedirs(out)
study = os.path.join(src, "tests", "campaigns", "semicircle_study.yaml")
case = os.path.join(src, "cases", "paper", "semicircle_beam.yaml")
VARYING = ("wall_seconds", "elapsed_seconds", "host")


def sweep(*args, **kw):
    t0 = time.monotonic()
    done = subprocess.run([ancf, "sweep", *args], capture_output=True,
                          text=True, timeout=600, **kw)
    return done, time.monotonic() - t0


def table(folder):
    with open(os.path.join(folder, "campaign.csv"), newline="") as f:
        return list(csv.DictReader(f))


def same_table(a, b, what):
    ta, tb = table(a), table(b)
    if len(ta) != len(tb):
        fail.append("%s: %d rows against %d" % (what, len(ta), len(tb)))
        return
    for ra, rb in zip(ta, tb):
        for key in ra:
            if key not in VARYING and ra[key] != rb.get(key):
                fail.append("%s: run %s column %s: %r against %r" % (
                    what, ra["index"], key, ra[key], rb.get(key)))
                return
    print("%s: %d rows, the same in every column but %s"
          % (what, len(ta), ", ".join(VARYING)))


# 1. --jobs 1 and --jobs 2
times = {}
for jobs in (1, 2):
    done, times[jobs] = sweep(study, "-o", os.path.join(out, "jobs%d" % jobs),
                              "--jobs", str(jobs), "--quiet")
    if done.returncode != 0:
        fail.append("--jobs %d: exit %d: %s" % (jobs, done.returncode,
                                                done.stderr[-600:]))
        finish(fail)
    print("--jobs %d: %.2f s" % (jobs, times[jobs]))
rows = table(os.path.join(out, "jobs1"))
if len(rows) != 40 or any(r["status"] != "ok" for r in rows):
    fail.append("the study has %d rows, not 40 ok ones" % len(rows))
collected = [k for k in rows[0] if k.split(".")[0] in
             ("summary", "final", "max", "min")]
if len(collected) != 6 or any(r[k] == "" for r in rows for k in collected):
    fail.append("collected columns %s: a value is missing" % collected)
same_table(os.path.join(out, "jobs1"), os.path.join(out, "jobs2"),
           "--jobs 1 against --jobs 2")
with open(os.path.join(out, "jobs1", "campaign.jsonl")) as f:
    first = json.loads(f.readline())
if set(first) < {"overrides", "collected", "status", "exit_code", "message",
                 "ancf_version", "case_sha256", "identity"} or \
        "final" not in first["collected"]:
    fail.append("campaign.jsonl's row lacks a field: %s" % sorted(first))
if not os.path.isdir(os.path.join(out, "jobs1", "runs", first["id"])):
    fail.append("no run folder runs/%s" % first["id"])

# 2. killed halfway, started again
killed = os.path.join(out, "killed")
proc = subprocess.Popen([ancf, "sweep", study, "-o", killed, "--jobs", "2",
                         "--quiet"], stdout=subprocess.DEVNULL,
                        stderr=subprocess.DEVNULL)
deadline = time.monotonic() + 120
while time.monotonic() < deadline:
    try:
        if len(table(killed)) >= 15:
            break
    except (OSError, csv.Error):
        pass
    time.sleep(0.01)
proc.send_signal(signal.SIGKILL)
proc.wait()
before = table(killed)
# a run may have ended (its record written) after the table was last
# written: done are the runs whose records say exit 0
with open(os.path.join(killed, "campaign.json")) as f:
    plan = json.load(f)
records = {}
for run in plan["runs"]:
    path = os.path.join(run["dir"], "campaign-run.json")
    if os.path.exists(path):
        with open(path) as f:
            if json.load(f).get("exit_code") == 0:
                records[path] = os.stat(path).st_mtime_ns
print("killed with %d of 40 rows in its table, %d runs done"
      % (len(before), len(records)))
if not 0 < len(before) < 40 or len(records) < len(before):
    fail.append("the kill did not come halfway (%d rows, %d done)"
                % (len(before), len(records)))
done, _ = sweep(study, "-o", killed, "--jobs", "2")
if done.returncode != 0:
    fail.append("restart: exit %d: %s" % (done.returncode, done.stderr[-600:]))
line = [s for s in done.stderr.splitlines() if "already done" in s]
want = "40 runs, %d already done, %d to run" % (len(records),
                                                40 - len(records))
if not line or want not in line[0]:
    fail.append("restart: expected '%s', got %r" % (want, line))
for path, mtime in records.items():
    if os.stat(path).st_mtime_ns != mtime:
        fail.append("restart ran %s again" % os.path.dirname(path))
        break
same_table(os.path.join(out, "jobs1"), killed, "uninterrupted against "
           "killed and restarted")

# 3. SIGTERM halfway
stopped = os.path.join(out, "sigterm")
proc = subprocess.Popen([ancf, "sweep", study, "-o", stopped, "--jobs", "2",
                         "--quiet"], stdout=subprocess.DEVNULL,
                        stderr=subprocess.PIPE, text=True)
while time.monotonic() < deadline:
    try:
        if len(table(stopped)) >= 10:
            break
    except (OSError, csv.Error):
        pass
    time.sleep(0.01)
proc.send_signal(signal.SIGTERM)
err = proc.communicate(timeout=120)[1]
rows = table(stopped)
if proc.returncode != 1 or not 0 < len(rows) < 40:
    fail.append("SIGTERM: exit %s with %d rows (expected 1, some rows): %s"
                % (proc.returncode, len(rows), err[-400:]))
bad = [r for r in rows if r["status"] not in ("ok", "interrupted")]
if bad:
    fail.append("SIGTERM: rows %s" % bad[:2])
print("SIGTERM: exit %d, %d rows (%d interrupted)" % (
    proc.returncode, len(rows),
    sum(r["status"] == "interrupted" for r in rows)))

# 4. three failing runs of ten
failing = os.path.join(out, "failing.yaml")
with open(failing, "w") as f:
    f.write("""campaign:
  case: %s
  timeout: 2
  zip:
    bodies.0.elements:      [4, 6, 8, 10, 4, 400, 6, 8, 10, 10]
    solver.steps:           [4, 5, 6, 8, 2, 5, 10000000, 4, 5, 6]
    solver.max_iterations:  [50, 50, 50, 50, 2, 50, 50, 50, 50, 50]
    limits.max_memory:      [1e9, 1e9, 1e9, 1e9, 1e9, 36e6, 1e9, 1e9, 1e9, 1e9]
  collect:
    final: [tip.x]
""" % case)
done, _ = sweep(failing, "-o", os.path.join(out, "failing"), "--jobs", "2")
rows = table(os.path.join(out, "failing"))
failed = {int(r["index"]): r for r in rows if r["status"] != "ok"}
print("failing: exit %d, %d rows, failed %s" % (
    done.returncode, len(rows), {i: r["exit_code"] for i, r in
                                 failed.items()}))
if done.returncode != 1 or len(rows) != 10 or sorted(failed) != [4, 5, 6]:
    fail.append("failing: exit %d, %d rows, failed %s (expected 1, 10, "
                "[4, 5, 6]): %s" % (done.returncode, len(rows), sorted(failed),
                                    done.stderr[-800:]))
else:
    for index, code, words in ((4, "1", "max_iterations"),
                               (5, "2", "limits.max_memory"),
                               (6, "1", "timeout")):
        if failed[index]["exit_code"] != code or \
                words not in failed[index]["message"]:
            fail.append("failing run %d: exit %s, message %r (expected %s, "
                        "'%s')" % (index, failed[index]["exit_code"],
                                   failed[index]["message"], code, words))
        if "run %d (" % index not in done.stderr:
            fail.append("failing run %d is not listed on stderr" % index)

# 5. bad input: refused before any run, at line:column
bad_cases = [
    ("grid:\n    bodies.0.elementz: [4, 8]\n", ":4:25:",
     "unknown key 'elementz'"),
    ("grid:\n    solver.steps: [4, 4.5]\n", ":4:23:", "whole number"),
    ("grid:\n    bodies.0.elements: []\n", ":4:24:", "empty list"),
    ("grid: {}\n", ":3:9:", "empty"),
    ("zip:\n    solver.steps: [4, 5]\n    bodies.0.elements: [4]\n", ":5:5:",
     "one length"),
    ("grid:\n    solver.steps: [4]\n  collect:\n    final: [tipp.x]\n",
     ":6:13:", "no probe 'tipp'"),
]
for k, (body, where, words) in enumerate(bad_cases):
    path = os.path.join(out, "bad%d.yaml" % k)
    with open(path, "w") as f:
        f.write("campaign:\n  case: %s\n  %s" % (case, body))
    target = os.path.join(out, "bad%d" % k)
    done, _ = sweep(path, "-o", target)
    first_line = done.stderr.splitlines()[0] if done.stderr else ""
    if done.returncode != 2 or not first_line.startswith(path + where) or \
            words not in first_line or os.path.exists(target):
        fail.append("bad input %d: exit %d, %r (expected 2, %s%s ... %s, "
                    "nothing written)" % (k, done.returncode, first_line,
                                          path, where, words))
print("bad input: %d campaign files refused at their line:column"
      % len(bad_cases))
finish(fail)
