#!/usr/bin/env python3
"""check_campaign_dask.py ANCF SRC OUT - campaigns through a real Dask
scheduler (Debian's python3-distributed; docs/campaigns.md):

  1. starts `dask-scheduler` and two `dask-worker` processes (one thread
     each) on 127.0.0.1, the workers with this tree's package and library;
  2. runs the 40-run study tests/campaigns/semicircle_study.yaml through
     it (`ancf sweep --dask tcp://127.0.0.1:PORT`) and with `--jobs 1`: the
     same table, every collected value the same bits, run by both workers;
  3. ancf.sweep(..., executor=distributed.Client) of the Python API gives
     the table (a pandas DataFrame) equal to a local one, bit for bit;
  4. a scheduler that cannot be reached is a clear error (exit 4) and
     nothing is lost: running again with --jobs runs the whole campaign;
  5. stops the scheduler and the workers it started, by their PIDs.

Skipped (77) when Debian's python3 lacks distributed, numpy, cffi or yaml.
"""
import csv
import os
import shutil
import signal
import socket
import subprocess
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from checklib import finish  # noqa: E402

ancf, src, out = sys.argv[1:4]
PY = "/usr/bin/python3"
if subprocess.run([PY, "-c", "import distributed, numpy, cffi, yaml"],
                  capture_output=True).returncode != 0 or \
        not shutil.which("dask-scheduler") or not shutil.which("dask-worker"):
    print("skipped: no Dask (python3-distributed) for /usr/bin/python3")
    sys.exit(77)
fail = []
shutil.rmtree(out, ignore_errors=True)
os.makedirs(out)
study = os.path.join(src, "tests", "campaigns", "semicircle_study.yaml")
case = os.path.join(src, "cases", "paper", "semicircle_beam.yaml")
env = dict(os.environ, PYTHONPATH=os.path.join(src, "python"),
           PYTHONDONTWRITEBYTECODE="1")
env.setdefault("ANCF_LIBRARY", os.path.join(os.path.dirname(ancf),
                                            "libancf.so"))
VARYING = ("wall_seconds", "elapsed_seconds", "host")


def free_port():
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def table(folder):
    with open(os.path.join(folder, "campaign.csv"), newline="") as f:
        return list(csv.DictReader(f))


procs = []


def start(argv, log):
    procs.append(subprocess.Popen(argv, env=env, stdin=subprocess.DEVNULL,
                                  stdout=open(log, "w"),
                                  stderr=subprocess.STDOUT))
    return procs[-1]


def stop_all():
    for proc in procs:
        if proc.poll() is None:
            proc.send_signal(signal.SIGTERM)
    for proc in procs:
        try:
            proc.wait(timeout=20)
        except subprocess.TimeoutExpired:
            proc.kill()
            proc.wait()


port = free_port()
address = "tcp://127.0.0.1:%d" % port
try:
    start(["dask-scheduler", "--host", "127.0.0.1", "--port", str(port),
           "--no-dashboard"], os.path.join(out, "scheduler.log"))
    for k in range(2):
        start(["dask-worker", address, "--nthreads", "1", "--nworkers", "1",
               "--no-nanny", "--no-dashboard", "--host", "127.0.0.1",
               "--name", "worker%d" % k, "--local-directory",
               os.path.join(out, "worker%d" % k)],
              os.path.join(out, "worker%d.log" % k))
    waiter = subprocess.run([PY, "-c", (
        "import distributed, sys\n"
        "c = distributed.Client(sys.argv[1], timeout=60)\n"
        "c.wait_for_workers(2, timeout=60)\n"
        "print(len(c.scheduler_info()['workers']))\n"), address],
        env=env, capture_output=True, text=True, timeout=150)
    if waiter.returncode != 0 or waiter.stdout.strip() != "2":
        fail.append("the scheduler and two workers did not start: %s"
                    % waiter.stderr[-800:])
        finish(fail)
    print("Dask scheduler %s with 2 workers" % address)

    # 2. the study through Dask and with --jobs 1
    times = {}
    for name, executor in (("dask", ["--dask", address]),
                           ("jobs1", ["--jobs", "1"])):
        t0 = time.monotonic()
        done = subprocess.run([ancf, "sweep", study, "-o",
                               os.path.join(out, name), "--quiet"] + executor,
                              env=env, capture_output=True, text=True,
                              timeout=600)
        times[name] = time.monotonic() - t0
        if done.returncode != 0:
            fail.append("%s: exit %d: %s" % (name, done.returncode,
                                             done.stderr[-800:]))
            finish(fail)
        print("%s: %.2f s" % (name, times[name]))
    dask_rows, local_rows = table(os.path.join(out, "dask")), \
        table(os.path.join(out, "jobs1"))
    if len(dask_rows) != 40 or len(local_rows) != 40:
        fail.append("%d rows through Dask, %d locally (expected 40)"
                    % (len(dask_rows), len(local_rows)))
    for a, b in zip(local_rows, dask_rows):
        bad = [k for k in a if k not in VARYING and a[k] != b[k]]
        if bad:
            fail.append("run %s: %s differ through Dask (%r against %r)"
                        % (a["index"], bad, a[bad[0]], b[bad[0]]))
            break
    else:
        print("Dask against --jobs 1: 40 rows, every collected value the same")
    hosts = sorted({r["host"] for r in dask_rows})
    if len(hosts) != 2 or not all(h.endswith(("/worker0", "/worker1"))
                                  for h in hosts):
        fail.append("the runs were not shared by the two workers: %s" % hosts)
    else:
        print("runs per worker: %s" % {h: sum(r["host"] == h for r in
                                              dask_rows) for h in hosts})

    # 3. the Python API with a distributed.Client
    api = subprocess.run([PY, "-c", (
        "import sys, distributed, ancf\n"
        "client = distributed.Client(sys.argv[1], timeout=30)\n"
        "kw = dict(grid={'bodies.0.elements': [4, 8], 'solver.steps': [4, 6]},"
        " collect={'final': ['tip.x', 'tip.y'], 'summary': ['newton_iterations']})\n"
        "d = ancf.sweep(sys.argv[2], out_dir=sys.argv[3], executor=client, **kw)\n"
        "l = ancf.sweep(sys.argv[2], out_dir=sys.argv[4], jobs=1, **kw)\n"
        "print(type(d).__name__, len(d))\n"
        "cols = ['final.tip.x', 'final.tip.y', 'summary.newton_iterations']\n"
        "same = all(repr(a) == repr(b) for c in cols for a, b in zip(d[c], l[c]))\n"
        "print('same' if same and list(d['status']) == ['ok'] * 4 else 'differ')\n"
        "print(sorted(set(ancf.Campaign(sys.argv[3]).table()['host'])))\n"),
        address, case, os.path.join(out, "api_dask"),
        os.path.join(out, "api_local")],
        env=env, capture_output=True, text=True, timeout=300)
    lines = api.stdout.split("\n")
    if api.returncode != 0 or lines[:2] != ["DataFrame 4", "same"]:
        fail.append("ancf.sweep with a distributed.Client: exit %d, %r: %s"
                    % (api.returncode, api.stdout, api.stderr[-800:]))
    else:
        print("ancf.sweep(executor=distributed.Client): a DataFrame of 4 "
              "rows, equal to a local sweep")
finally:
    stop_all()
for proc in procs:
    if proc.poll() is None:
        fail.append("process %d still running" % proc.pid)

# 4. a scheduler that cannot be reached
gone = os.path.join(out, "unreachable")
done = subprocess.run([ancf, "sweep", study, "-o", gone, "--dask",
                       "tcp://127.0.0.1:%d" % free_port(),
                       "--connect-timeout", "3"],
                      env=env, capture_output=True, text=True, timeout=300)
if done.returncode != 4 or "cannot reach the Dask scheduler" not in \
        done.stderr or "run the same command again" not in done.stderr:
    fail.append("unreachable scheduler: exit %d: %s"
                % (done.returncode, done.stderr[-600:]))
else:
    print("unreachable scheduler: exit 4, %s" % [
        s for s in done.stderr.splitlines() if "cannot reach" in s][0][:100])
done = subprocess.run([ancf, "sweep", study, "-o", gone, "--jobs", "2",
                       "--quiet"], env=env, capture_output=True, text=True,
                      timeout=600)
if done.returncode != 0 or len(table(gone)) != 40:
    fail.append("after the unreachable scheduler, --jobs 2: exit %d"
                % done.returncode)
finish(fail)
