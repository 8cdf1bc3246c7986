#!/usr/bin/env python3
"""check_no_silent_loss.py ANCF SRC OUT - runs that lose or falsify results
must not report success (the robustness issue's reproducers, one check
each):

  1. write errors: a file-size limit (ulimit -f, SIGXFSZ ignored:
     EFBIG), probes.csv or the .pvd on /dev/full (ENOSPC): exit 4, the
     message names the file and the OS error, summary.json does not say
     "ok", and probes.csv holds whole rows only;
  2. SIGTERM (timeout -s TERM) and SIGHUP end a run as SIGINT does:
     summary.json says "interrupted", the .pvd is valid XML and its last
     dataset is the last row of probes.csv;
  3. a signal inside a long output interval (IDA, 0.5 s intervals of the
     12x8 double shell pendulum) is honoured within seconds, with a
     checkpoint of the state reached;
  4. a second run into the directory of a running one is refused (exit 4)
     and touches nothing;
  5. --restart refuses a changed case (a moved joint, a moved probe, a
     changed parameter): exit 2;
  6. a refused restart changes no file (the .pvd deleted: exit 4; t_end
     before the checkpoint: exit 2), probes.csv byte for byte the same;
  7. a checkpoint at the final time (t_end 0.5, checkpoint_every 0.25:
     the last at 0.5), from which a restart extends the run;
  8. unsafe names and paths: a case named after a file 'a"b<&.yaml', a
     case named '..', an -o path of 1100 characters: exit 2, nothing
     written;
  9. sizes refused up front: a 1e6-element beam (elements far below its
     section depth; with that check off, over limits.max_memory: refused
     before anything is allocated; the pull-out 24x36 under 400 MiB with
     the paper's measure, over it with the coupled exact one: refused
     before the solver), a shell thicker than half its radius;
     100k parameters load;
 10. `ancf check` refuses what cannot run: dynamics without rho, a joint
     repeating another, a hinge joined to itself (exit 2 with the
     position);
 11. a case file or a checkpoint that is a FIFO, and a 20 GB sparse
     checkpoint: refused at once (exit 2), nothing read whole;
 12. `ancf compare`: an exact 0 = 0 passes, a NaN reference value is
     refused, a NUL byte or bad UTF-8 in a case is reported where it is.
"""
import csv
import json
import os
import shutil
import signal
import subprocess
import sys
import time
import xml.etree.ElementTree as ET

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from checklib import finish  # noqa: E402

ancf, src, out = sys.argv[1:4]
fail = []
PENDULUM = os.path.join(src, "cases", "benchmarks", "flexible_pendulum.yaml")


def fresh(name):
    d = os.path.join(out, name)
    shutil.rmtree(d, ignore_errors=True)
    os.makedirs(d)
    return d


def run(args, shell_prefix=None):
    cmd = [ancf] + args
    if shell_prefix:
        cmd = ["bash", "-c", shell_prefix + ' exec "$@"', "bash"] + cmd
    return subprocess.run(cmd, capture_output=True, text=True)


def expect(label, r, code, needle):
    ok = r.returncode == code and needle in r.stderr
    print(f"{label}: exit {r.returncode}, "
          f"{'says' if needle in r.stderr else 'does not say'} '{needle}'")
    if not ok:
        fail.append(f"{label}: exit {r.returncode} (expected {code}), "
                    f"stderr: {r.stderr.strip()[:300]}")


def whole_rows(label, path):
    rows = list(csv.reader(open(path)))
    widths = set(len(r) for r in rows)
    if len(widths) != 1:
        fail.append(f"{label}: {path} has rows of {sorted(widths)} columns")


def not_ok(label, d):
    p = os.path.join(d, "summary.json")
    if os.path.exists(p) and json.load(open(p))["status"] == "ok":
        fail.append(f"{label}: summary.json says ok")


# -- 1. write errors -------------------------------------------------------------
d = fresh("file_size_limit")
r = run(["run", PENDULUM, "-o", d, "--quiet", "--set", "output.vtk=false"],
        'trap "" XFSZ; ulimit -f 8;')
expect("file-size limit", r, 4, "probes.csv: File too large")
whole_rows("file-size limit", os.path.join(d, "probes.csv"))
not_ok("file-size limit", d)

d = fresh("probes_dev_full")
os.symlink("/dev/full", os.path.join(d, "probes.csv"))
r = run(["run", PENDULUM, "-o", d, "--quiet", "--set", "output.vtk=false"])
expect("probes.csv on /dev/full", r, 4, "probes.csv: No space left on device")
not_ok("probes.csv on /dev/full", d)

d = fresh("pvd_dev_full")
os.makedirs(os.path.join(d, "vtk"))
os.symlink("/dev/full", os.path.join(d, "vtk", "flexible_pendulum.pvd"))
r = run(["run", PENDULUM, "-o", d, "--quiet"])
expect(".pvd on /dev/full", r, 4, "flexible_pendulum.pvd: No space left on device")
not_ok(".pvd on /dev/full", d)

# -- 2. SIGTERM and SIGHUP -------------------------------------------------------
LONG = os.path.join(src, "cases", "extreme", "long_run_conservative.yaml")


def wait_for_rows(path, rows, limit=60.0):
    end = time.time() + limit
    while time.time() < end:
        if os.path.exists(path) and sum(1 for _ in open(path)) > rows:
            return True
        time.sleep(0.05)
    return False


def signalled(label, d, sig, case, sets, rows=3):
    args = [ancf, "run", case, "-o", d, "--quiet"]
    for x in sets:
        args += ["--set", x]
    p = subprocess.Popen(args, stderr=subprocess.PIPE, text=True)
    wait_for_rows(os.path.join(d, "probes.csv"), rows)
    t0 = time.time()
    p.send_signal(sig)
    try:
        _, err = p.communicate(timeout=30)
    except subprocess.TimeoutExpired:
        p.kill()
        p.communicate()
        fail.append(f"{label}: still running 30 s after the signal")
        return None, None
    return p.returncode, (err, time.time() - t0)


for sig, name in ((signal.SIGTERM, "SIGTERM"), (signal.SIGHUP, "SIGHUP")):
    d = fresh("signal_" + name)
    code, info = signalled(name, d, sig, LONG, ["output.vtk=true"])
    if code is None:
        continue
    s = json.load(open(os.path.join(d, "summary.json")))
    rows = list(csv.reader(open(os.path.join(d, "probes.csv"))))
    try:
        pvd = ET.parse(os.path.join(d, "vtk", "long_run_conservative.pvd"))
        last = pvd.getroot().find("Collection").findall("DataSet")[-1]
        pvd_t = float(last.get("timestep"))
    except (ET.ParseError, IndexError, AttributeError) as e:
        pvd_t = None
        fail.append(f"{name}: the .pvd is not valid: {e}")
    last_t = float(rows[-1][1])
    print(f"{name}: exit {code}, status {s['status']}, last row t = {last_t}, "
          f"last VTK dataset t = {pvd_t}")
    if code != 1 or s["status"] != "interrupted" or name not in info[0]:
        fail.append(f"{name}: exit {code}, status {s['status']}: {info[0]}")
    if pvd_t is not None and abs(pvd_t - last_t) > 1e-12:
        fail.append(f"{name}: the last VTK dataset ({pvd_t}) is not the last "
                    f"row ({last_t})")

# -- 3. a signal inside a long output interval --------------------------------
d = fresh("signal_in_step")
shell = os.path.join(src, "cases", "paper", "double_shell_pendulum_12x8.yaml")
p = subprocess.Popen([ancf, "run", shell, "-o", d, "--quiet", "--set",
                      "solver.type=ida", "--set", "solver.output_interval=0.5",
                      "--set", "solver.t_end=1", "--set",
                      "output.checkpoint_every=0.5", "--set",
                      "output.vtk=false"],
                     stderr=subprocess.PIPE, text=True)
wait_for_rows(os.path.join(d, "probes.csv"), 1)
time.sleep(1.0)
t0 = time.time()
p.send_signal(signal.SIGINT)
try:
    _, err = p.communicate(timeout=20)
    took = time.time() - t0
    s = json.load(open(os.path.join(d, "summary.json")))
    has_ck = os.path.exists(os.path.join(d, "checkpoint.bin"))
    print(f"SIGINT inside an output interval: exit {p.returncode} after "
          f"{took:.2f} s, status {s['status']}, checkpoint "
          f"{'written' if has_ck else 'missing'}")
    if p.returncode != 1 or s["status"] != "interrupted" or not has_ck:
        fail.append(f"SIGINT inside an output interval: exit {p.returncode}, "
                    f"status {s['status']}, checkpoint {has_ck}: {err}")
except subprocess.TimeoutExpired:
    p.kill()
    p.communicate()
    fail.append("SIGINT inside an output interval: not honoured within 20 s")

# -- 4. two runs into one directory ------------------------------------------
d = fresh("two_runs")
first = subprocess.Popen([ancf, "run", LONG, "-o", d, "--quiet", "--set",
                          "output.vtk=false"], stderr=subprocess.PIPE, text=True)
wait_for_rows(os.path.join(d, "probes.csv"), 2)
head = open(os.path.join(d, "probes.csv")).readline()
r = run(["run", PENDULUM, "-o", d, "--quiet", "--set", "output.vtk=false"])
first.send_signal(signal.SIGTERM)
first.communicate(timeout=30)
expect("a second run into a running one's directory", r, 4,
       "another run is writing into this directory")
if open(os.path.join(d, "probes.csv")).readline() != head:
    fail.append("the second run touched the first one's probes.csv")
whole_rows("two runs", os.path.join(d, "probes.csv"))

# -- 5., 6., 7. restarts ---------------------------------------------------------
d = fresh("restart")
CK = ["--set", "solver.t_end=0.5", "--set", "output.checkpoint_every=0.25"]
r = run(["run", PENDULUM, "-o", d, "--quiet"] + CK)
s = json.load(open(os.path.join(d, "summary.json")))
last = s.get("checkpoints", {}).get("last_t")
print(f"checkpoints of a run to 0.5 every 0.25: last at {last}")
if last != 0.5:
    fail.append(f"the last checkpoint is at {last}, not at t_end = 0.5")
probes = os.path.join(d, "probes.csv")
before = open(probes, "rb").read()


def restart(label, sets, code, needle):
    args = ["run", PENDULUM, "-o", d, "--quiet", "--restart", d] + CK
    for x in sets:
        args += ["--set", x]
    expect(label, run(args), code, needle)
    if open(probes, "rb").read() != before:
        fail.append(f"{label}: the refused restart changed probes.csv")


restart("restart with a moved joint", ["joints.0.at.node=last"], 2,
        "written for a different case or settings")
restart("restart with a moved probe", ["probes.tip.node=4"], 2,
        "written for a different case or settings")
restart("restart with another material", ["parameters.E=0.71e6"], 2,
        "written for a different case or settings")
restart("restart with t_end before the checkpoint", ["solver.t_end=0.2"], 2,
        "is before the checkpoint's time")
pvd = os.path.join(d, "vtk", "flexible_pendulum.pvd")
os.rename(pvd, pvd + ".away")
restart("restart without the .pvd", ["solver.t_end=0.8"], 4,
        "nothing was changed")
os.rename(pvd + ".away", pvd)
r = run(["run", PENDULUM, "-o", d, "--quiet", "--restart", d] + CK +
        ["--set", "solver.t_end=0.8"])
rows = list(csv.reader(open(probes)))
print(f"restart from the final checkpoint to 0.8: exit {r.returncode}, last "
      f"row t = {rows[-1][1]}")
if r.returncode != 0 or abs(float(rows[-1][1]) - 0.8) > 1e-12:
    fail.append(f"restart from the final checkpoint: exit {r.returncode}, "
                f"last row {rows[-1][:2]}: {r.stderr.strip()}")

# -- 8. names and paths ------------------------------------------------------
base = open(os.path.join(src, "tests", "bad_input", "valid_base.yaml")).read()
d = fresh("names")
bad = os.path.join(d, 'a"b<&.yaml')
open(bad, "w").write(base.replace("case: bad_input_base\n", ""))
r = run(["run", bad, "-o", os.path.join(d, "o1"), "--quiet"])
expect("a case named after the file 'a\"b<&'", r, 2, "give case: NAME")
r = run(["run", os.path.join(src, "tests", "bad_input", "valid_base.yaml"),
         "-o", os.path.join(d, "o2"), "--quiet", "--set", "case=.."])
expect("case: ..", r, 2, "neither '.' nor '..'")
long_dir = os.path.join(d, "x" * 1100)
r = run(["run", os.path.join(src, "tests", "bad_input", "valid_base.yaml"),
         "-o", long_dir, "--quiet"])
expect("an -o path of 1100 characters", r, 2, "characters long")
if os.path.exists(long_dir) or os.path.exists(os.path.join(d, "o1")) or \
        os.path.exists(os.path.join(d, "o2")):
    fail.append("a refused name or path still wrote a directory")

# -- 9. sizes refused up front -------------------------------------------------
SEMI = os.path.join(src, "cases", "paper", "semicircle_beam.yaml")
d = fresh("sizes")
big = ["--set", "bodies.0.elements=1000000"]
r = run(["check", SEMI] + big)
expect("a 1e6-element beam (elements 1/22000 of its depth)", r, 2,
       "100 times the elements' size")
t0 = time.time()
r = run(["run", SEMI, "-o", os.path.join(d, "o"), "--quiet"] + big +
        ["--set", "limits.check_geometry=false",
         "--set", "limits.max_memory=2 GiB"])
print(f"  (refused after {time.time() - t0:.2f} s)")
expect("a 1e6-element beam over limits.max_memory", r, 2,
       "more than 2.0 GiB allows (limits.max_memory); nothing was allocated")
if os.path.exists(os.path.join(d, "o")):
    fail.append("a run refused for its memory estimate wrote its directory")
# the edge couplings of bending: exact (found after the boundary
# conditions) are in the estimate: the pull-out's 24x36 mesh needs 185 MiB
# by it with the paper's measure, 603 MiB with the coupled exact one (its
# peak, 491 MiB, in docs/case-format.md)
PULL = os.path.join(src, "cases", "paper", "pullout_cylinder_24x36.yaml")
lim = ["--set", "limits.max_memory=400 MiB"]
r = run(["check", PULL] + lim)
print(f"the pull-out 24x36, paper measure, under 400 MiB: exit {r.returncode}")
if r.returncode != 0:
    fail.append(f"the paper-measure pull-out under 400 MiB: {r.stderr[:300]}")
r = run(["run", PULL, "-o", os.path.join(d, "p"), "--quiet"] + lim +
        ["--set", "bodies.0.bending=exact"])
expect("the pull-out 24x36, coupled exact measure, over 400 MiB", r, 2,
       "with the edge couplings of bending: exact) needs an estimated")
expect("  ... refused before the solver", r, 2,
       "more than 400 MiB allows (limits.max_memory); no solver matrix")
if os.path.exists(os.path.join(d, "p")):
    fail.append("a run refused for its memory estimate wrote its directory")
r = run(["check", SEMI, "--set", "limits.max_memory=lots"])
expect("limits.max_memory that is not a size", r, 2, "must be a size")
r = run(["check", os.path.join(src, "cases", "paper", "semicircle_shell.yaml"),
         "--set", "parameters.t=0.6"])
expect("a shell thicker than its radius", r, 2, "more than half the radius")
r = run(["check", os.path.join(src, "cases", "paper", "semicircle_shell.yaml"),
         "--set", "parameters.t=0.6", "--set", "limits.check_geometry=false"])
expect("... with limits.check_geometry: false", r, 0, "")
# the loader is linear (hash maps): 100k parameters, node sets and probes
# load (their time is a benchmark figure, not checked here)
many = os.path.join(d, "many.yaml")
with open(many, "w") as f:
    text = base.replace("parameters:\n", "parameters:\n" + "".join(
        f"  p{i}: {i}\n" for i in range(100000)), 1)
    f.write(text)
t0 = time.time()
r = run(["check", many])
print(f"  (100k parameters: ancf check {time.time() - t0:.2f} s)")
expect("100k parameters", r, 0, "")

# -- 10. ancf check ----------------------------------------------------------
shell6 = os.path.join(src, "cases", "paper", "double_shell_pendulum_6x4.yaml")
r = run(["check", shell6, "--set", "joints.0.b.body=shell_I", "--set",
         "joints.0.b.edge=i1"])
expect("check: a hinge joined to itself", r, 2, "to itself")
for f, needle in (("65_dynamic_without_rho.yaml", "has no density rho"),
                  ("63_redundant_joints.yaml", "is redundant")):
    r = run(["check", os.path.join(src, "tests", "bad_input", f)])
    expect(f"check: {f}", r, 2, needle)

# -- 11. FIFOs and huge files ------------------------------------------------
d = fresh("fifo")
fifo = os.path.join(d, "case.yaml")
os.mkfifo(fifo)
try:
    r = subprocess.run([ancf, "check", fifo], capture_output=True, text=True,
                       timeout=10)
    expect("a case file that is a FIFO", r, 2, "not a regular file")
except subprocess.TimeoutExpired:
    fail.append("a case file that is a FIFO: blocked")
ck = fresh("huge_checkpoint")
with open(os.path.join(ck, "checkpoint.bin"), "wb") as f:
    f.truncate(20 << 30)
os.mkfifo(os.path.join(ck, "checkpoint.prev.bin"))
try:
    r = subprocess.run([ancf, "run", PENDULUM, "--restart", ck, "-o", ck,
                        "--quiet"], capture_output=True, text=True, timeout=20)
    expect("a 20 GB sparse checkpoint and a FIFO backup", r, 2,
           "more than the")
except subprocess.TimeoutExpired:
    fail.append("a 20 GB checkpoint or a FIFO backup: not refused in 20 s")

# -- 12. compare and encodings -----------------------------------------------
d = fresh("compare")
tip = os.path.join(src, "cases", "benchmarks", "cantilever_tip_load.yaml")
r = run(["run", tip, "-o", d, "--quiet"])
zero = os.path.join(d, "zero.csv")
open(zero, "w").write("# abscissa: t\n# tolerance: 1e-9\nt,tip.uz\n1,0\n")
r = run(["compare", tip, zero, "--results", d])
expect("compare: an exact 0 = 0", r, 0, "")
nan = os.path.join(d, "nan.csv")
open(nan, "w").write("# abscissa: t\n# tolerance: 1e-3\nt,tip.uy\n1,nan\n")
r = run(["compare", tip, nan, "--results", d])
expect("compare: a NaN reference value", r, 2, "not a finite reference value")
for label, junk, where in (("a NUL byte", b"x\x00y: 1\n", ":13:2:"),
                           ("bad UTF-8", b"bad: \xff\xfe\n", ":13:6:")):
    raw = base.encode()
    i = raw.index(b"bodies:")
    f = os.path.join(d, "enc.yaml")
    open(f, "wb").write(raw[:i] + junk + raw[i:])
    r = run(["check", f])
    expect(f"{label} in a case", r, 2, where)

finish(fail)
