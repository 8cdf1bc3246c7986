#!/usr/bin/env python3
"""check_campaign_slurm.py ANCF SRC OUT - a campaign through a real
single-node Slurm (Debian's slurm-wlm 22.05 and munge; docs/campaigns.md):

  1. starts, in a fresh state folder, munged (its own key and socket, as
     the munge user), slurmctld and slurmd on this host (127.0.0.1, free
     ports, no cgroups: proctrack/linuxproc, task/none), all in the
     foreground as children of this script, and waits for the node to be
     idle;
  2. runs a 10-run study (elements x load steps of the semicircle) as a
     Slurm job array, 3 runs per array task (`ancf sweep --slurm --chunk
     3`): 4 tasks, 10 ok rows, each run by a task of the array, every
     collected value equal to a local run's bit for bit;
  3. stops slurmd, slurmctld and munged by their PIDs (never by name) and
     removes the state folder.

Skipped (77) when not root, when slurm-wlm, munge or Debian's python3 with
numpy, cffi and yaml are missing (tools/install-deps.sh --test).

How a single-node Slurm starts here, step by step (what start() does):
munged needs a key (mungekey -c -k KEY, owned by munge, mode 0400) and a
socket folder the munge user owns; `munged -F --socket S --key-file KEY`
runs as munge (setpriv). slurm.conf names the host (hostname -s) with
NodeAddr 127.0.0.1 and CPUs=2, SlurmUser root, AuthType auth/munge with
AuthInfo socket=S (so that sbatch, squeue and the daemons use this munged),
the state, spool and log folders, and ProctrackType proctrack/linuxproc,
TaskPlugin task/none (no cgroups). With SLURM_CONF naming it, `slurmctld
-D` and `slurmd -D` start in the foreground; sinfo shows the node idle
within seconds.
"""
import csv
import os
import shutil
import signal
import socket
import subprocess
import sys
import tempfile
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from checklib import finish  # noqa: E402

ancf, src, out = sys.argv[1:4]
needed = ["slurmctld", "slurmd", "sbatch", "squeue", "sinfo", "munged",
          "mungekey", "setpriv"]
missing = [n for n in needed if not shutil.which(n) and
           not os.path.exists("/usr/sbin/" + n)]
if os.geteuid() != 0:
    print("skipped: the single-node Slurm needs root (slurmd runs jobs as "
          "their user)")
    sys.exit(77)
if missing:
    print("skipped: missing %s (apt-get install slurm-wlm munge; "
          "tools/install-deps.sh --test)" % ", ".join(missing))
    sys.exit(77)
if subprocess.run(["/usr/bin/python3", "-c", "import numpy, cffi, yaml"],
                  capture_output=True).returncode != 0:
    print("skipped: /usr/bin/python3 lacks numpy, cffi or yaml")
    sys.exit(77)


def exe(name):
    return shutil.which(name) or "/usr/sbin/" + name


def free_port():
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


fail = []
shutil.rmtree(out, ignore_errors=True)
os.makedirs(out)
state = tempfile.mkdtemp(prefix="ancf-slurm-")   # short: a socket path
os.chmod(state, 0o755)
for sub in ("state", "spool", "log", "munge"):
    os.makedirs(os.path.join(state, sub))
host = socket.gethostname().split(".")[0]
munge_dir = os.path.join(state, "munge")
munge_socket = os.path.join(munge_dir, "munge.socket")
conf = os.path.join(state, "slurm.conf")
with open(conf, "w") as f:
    f.write("""ClusterName=ancftest
SlurmctldHost={host}(127.0.0.1)
SlurmctldPort={ctld_port}
SlurmdPort={d_port}
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
AuthInfo=socket={socket}
StateSaveLocation={state}/state
SlurmdSpoolDir={state}/spool
SlurmctldPidFile={state}/slurmctld.pid
SlurmdPidFile={state}/slurmd.pid
SlurmctldLogFile={state}/log/slurmctld.log
SlurmdLogFile={state}/log/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SwitchType=switch/none
MpiDefault=none
SchedulerType=sched/backfill
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
ReturnToService=2
JobAcctGatherType=jobacct_gather/none
NodeName={host} NodeAddr=127.0.0.1 CPUs=2 State=UNKNOWN
PartitionName=debug Nodes={host} Default=YES MaxTime=INFINITE State=UP
""".format(host=host, ctld_port=free_port(), d_port=free_port(),
           socket=munge_socket, state=state))
env = dict(os.environ, SLURM_CONF=conf, PYTHONDONTWRITEBYTECODE="1")
env.setdefault("ANCF_LIBRARY", os.path.join(os.path.dirname(ancf),
                                            "libancf.so"))
daemons = []


def start(argv, name):
    log = open(os.path.join(state, "log", name + ".out"), "w")
    daemons.append((name, subprocess.Popen(argv, env=env, stdout=log,
                                           stderr=subprocess.STDOUT,
                                           stdin=subprocess.DEVNULL)))


def log_tail(name):
    for path in (os.path.join(state, "log", name + ".out"),
                 os.path.join(state, "log", name + ".log")):
        if os.path.exists(path):
            with open(path) as f:
                return f.read()[-600:]
    return ""


def wait_for(what, test, seconds):
    deadline = time.monotonic() + seconds
    while time.monotonic() < deadline:
        if test():
            return True
        time.sleep(0.5)
    fail.append("%s did not happen within %d s" % (what, seconds))
    return False


def node_idle():
    done = subprocess.run(["sinfo", "-h", "-o", "%t"], env=env,
                          capture_output=True, text=True)
    return done.returncode == 0 and done.stdout.strip() == "idle"


def table(folder):
    with open(os.path.join(folder, "campaign.csv"), newline="") as f:
        return list(csv.DictReader(f))


try:
    key = os.path.join(munge_dir, "munge.key")
    subprocess.run([exe("mungekey"), "-c", "-k", key], check=True,
                   capture_output=True)
    shutil.chown(munge_dir, "munge", "munge")
    shutil.chown(key, "munge", "munge")
    os.chmod(key, 0o400)
    start([exe("setpriv"), "--reuid", "munge", "--regid", "munge",
           "--clear-groups", exe("munged"), "-F", "--socket", munge_socket,
           "--key-file", key, "--pid-file", os.path.join(munge_dir, "pid"),
           "--log-file", os.path.join(munge_dir, "munged.log"),
           "--seed-file", os.path.join(munge_dir, "seed")], "munged")
    if not wait_for("munged's socket", lambda: os.path.exists(munge_socket),
                    30):
        raise RuntimeError(log_tail("munged"))
    start([exe("slurmctld"), "-D", "-f", conf], "slurmctld")
    start([exe("slurmd"), "-D", "-f", conf], "slurmd")
    if not wait_for("the node idle in sinfo", node_idle, 90):
        raise RuntimeError(log_tail("slurmctld") + log_tail("slurmd"))
    print("single-node Slurm up: %s, SLURM_CONF=%s" % (host, conf))

    case = os.path.join(src, "cases", "paper", "semicircle_beam.yaml")
    study = ["--grid", "bodies.0.elements=4,6,8,10,12",
             "--grid", "solver.steps=4,8",
             "--collect", "final:tip.x", "--collect", "final:tip.y",
             "--collect", "max:tip.uy", "--collect",
             "summary:newton_iterations"]
    t0 = time.monotonic()
    done = subprocess.run([ancf, "sweep", case, "-o",
                           os.path.join(out, "slurm"), "--slurm", "--chunk",
                           "3", "--time", "10"] + study, env=env,
                          capture_output=True, text=True, timeout=600)
    took = time.monotonic() - t0
    print(done.stderr.strip().replace("\n", "\n  "))
    local = subprocess.run([ancf, "sweep", case, "-o",
                            os.path.join(out, "local"), "--jobs", "2",
                            "--quiet"] + study, env=env, capture_output=True,
                           text=True, timeout=600)
    if done.returncode != 0 or local.returncode != 0:
        fail.append("slurm: exit %d, local: exit %d: %s %s" % (
            done.returncode, local.returncode, done.stderr[-600:],
            local.stderr[-300:]))
    else:
        rows, ref = table(os.path.join(out, "slurm")), \
            table(os.path.join(out, "local"))
        tasks = sorted({r["host"].split("slurm ")[-1] for r in rows})
        if len(rows) != 10 or any(r["status"] != "ok" for r in rows) or \
                not all("/slurm " in r["host"] for r in rows) or \
                len(tasks) != 4:
            fail.append("slurm: %d rows, statuses %s, hosts %s (expected 10 "
                        "ok rows of 4 array tasks)" % (
                            len(rows), {r["status"] for r in rows}, tasks))
        for a, b in zip(ref, rows):
            bad = [k for k in a if k not in ("wall_seconds",
                                             "elapsed_seconds", "host")
                   and a[k] != b[k]]
            if bad:
                fail.append("run %s: %s differ from the local run"
                            % (a["index"], bad))
                break
        print("10 runs in 4 Slurm array tasks (%s) in %.1f s, the same "
              "table as --jobs 2" % (", ".join(tasks), took))
        with open(os.path.join(out, "slurm", "slurm", "array.sh")) as f:
            script = f.read()
        for words in ("#SBATCH --array=0-3", "#SBATCH --time=10",
                      "-m ancf.campaign task"):
            if words not in script:
                fail.append("array.sh lacks %r" % words)
except (RuntimeError, subprocess.CalledProcessError, OSError) as e:
    fail.append("the single-node Slurm could not be started: %s" % e)
finally:
    for name, proc in reversed(daemons):
        if proc.poll() is None:
            proc.send_signal(signal.SIGTERM)
            try:
                proc.wait(timeout=30)
            except subprocess.TimeoutExpired:
                proc.kill()
                proc.wait()
    shutil.rmtree(state, ignore_errors=True)
finish(fail)
