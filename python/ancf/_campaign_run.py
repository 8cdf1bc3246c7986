"""One run of a campaign and its row of the table (docs/campaigns.md).

A run is the subprocess `ancf run CASE -o RUNDIR --quiet --set K=V ...`:
a crash, an out-of-memory kill or a signal ends that process only, never
the campaign. Its row is built from what the run left in RUNDIR:
summary.json (status, message, wall_seconds, the collected summary keys),
probes.csv (final values, maxima and minima of its columns) and
campaign-run.json, the record this module writes once the process has
ended (the run's identity, exit code, message and elapsed time). A run
whose record has the campaign's identity and exit code 0, and whose
summary.json says ok, is done: a resumed campaign rebuilds its row from
these files instead of running it again.

Everything here uses the standard library only, so that a Dask worker or a
Slurm task imports it cheaply, and every value is read from the same files
whatever executor ran the run: the rows of one run are the same bits on
every executor.
"""
import csv
import fcntl
import functools
import json
import math
import os
import shutil
import signal
import socket
import subprocess
import sys
import threading
import time

#: the record a finished run leaves in its folder
RECORD = "campaign-run.json"
#: the combined stdout and stderr of `ancf run`
LOG = "ancf.log"
#: how long a run stopped by SIGTERM may take to write its outputs
STOP_GRACE_SECONDS = 20.0


class RunControl:
    """Stops the runs of one process: a stop (SIGINT or SIGTERM of the
    campaign) sends SIGTERM to every running `ancf run`, which then ends at
    its last converged step with valid outputs, and no new run starts."""

    def __init__(self):
        self._stop = threading.Event()
        self._lock = threading.Lock()
        self._procs = set()

    @property
    def stopped(self):
        return self._stop.is_set()

    def stop(self):
        self._stop.set()
        with self._lock:
            procs = list(self._procs)
        for proc in procs:
            _signal(proc, signal.SIGTERM)

    def _add(self, proc):
        with self._lock:
            self._procs.add(proc)
        if self.stopped:                # a stop that came while starting
            _signal(proc, signal.SIGTERM)

    def _remove(self, proc):
        with self._lock:
            self._procs.discard(proc)


def _signal(proc, sig):
    try:
        proc.send_signal(sig)
    except (ProcessLookupError, OSError):
        pass


def resolve_executable(exe):
    """The `ancf` to run: exe if it exists here, else `ancf` on PATH (a
    worker of another machine runs its own installed engine)."""
    if exe and os.path.isfile(exe) and os.access(exe, os.X_OK):
        return exe
    return shutil.which("ancf") or exe or "ancf"


@functools.lru_cache(maxsize=8)
def engine_version(exe):
    """`ancf --version` of exe ("0.2.0"); raises OSError if it cannot run."""
    done = subprocess.run([exe, "--version"], capture_output=True, text=True,
                          timeout=60, stdin=subprocess.DEVNULL)
    words = done.stdout.split()
    if done.returncode != 0 or len(words) < 2:
        raise OSError("%s --version failed (exit %d): %s"
                      % (exe, done.returncode, done.stderr.strip()))
    return words[1]


def command(spec, exe, vtk):
    """The argument vector of one run."""
    argv = [exe, "run", spec["case"], "-o", spec["dir"], "--quiet"]
    if not vtk:
        argv += ["--set", "output.vtk=false"]
    for key, text in spec["set"]:
        argv += ["--set", "%s=%s" % (key, text)]
    return argv


def _pdeathsig_prefix():
    """setpriv --pdeathsig KILL (util-linux): the run dies with the thread
    that started it, so a campaign killed with SIGKILL leaves no orphan
    still writing into a run folder; empty where setpriv is missing."""
    setpriv = shutil.which("setpriv")
    return [setpriv, "--pdeathsig", "KILL", "--"] if setpriv else []


def _wait_for_folder(run_dir):
    """Waits until no process holds RUNDIR/.ancf-lock (an `ancf run` of an
    earlier, killed campaign still writing there), so that a new run is
    not refused for a locked folder."""
    path = os.path.join(run_dir, ".ancf-lock")
    try:
        fd = os.open(path, os.O_RDWR | os.O_CREAT, 0o644)
    except OSError:
        return
    try:
        fcntl.flock(fd, fcntl.LOCK_EX)
        fcntl.flock(fd, fcntl.LOCK_UN)
    finally:
        os.close(fd)


def write_json_atomic(path, data):
    """data as JSON into path through a temporary file, fsync and rename:
    a reader sees the old file or the new one, never a part."""
    tmp = "%s.tmp.%d.%d" % (path, os.getpid(), threading.get_ident())
    with open(tmp, "w") as f:
        json.dump(data, f, indent=1, allow_nan=True)
        f.write("\n")
        f.flush()
        os.fsync(f.fileno())
    os.replace(tmp, path)


def _read_json(path):
    try:
        with open(path) as f:
            return json.load(f)
    except (OSError, ValueError):
        return None


def read_record(run_dir):
    """The record of a finished run (a dict), or None."""
    record = _read_json(os.path.join(run_dir, RECORD))
    return record if isinstance(record, dict) else None


def is_done(spec):
    """The run finished ok with this identity: its record says exit 0 with
    spec's identity and its summary.json says ok."""
    record = read_record(spec["dir"])
    if not record or record.get("identity") != spec["identity"] or \
            record.get("exit_code") != 0:
        return False
    summary = _read_json(os.path.join(spec["dir"], "summary.json"))
    return isinstance(summary, dict) and summary.get("status") == "ok"


def _last_line(path, limit=600):
    """The last non-empty line of a text file ('' if none)."""
    try:
        with open(path, "rb") as f:
            f.seek(0, os.SEEK_END)
            f.seek(max(0, f.tell() - 65536))
            lines = f.read().decode(errors="replace").splitlines()
    except OSError:
        return ""
    lines = [line.strip() for line in lines if line.strip() and
             not line.startswith("results up to the last converged step")]
    return lines[-1][:limit] if lines else ""


def _signal_name(number):
    try:
        return signal.Signals(number).name
    except ValueError:
        return "signal %d" % number


def _host():
    """This machine's name, and the Dask worker's or the Slurm array task's
    when one runs the run."""
    host = socket.gethostname()
    if os.environ.get("SLURM_ARRAY_TASK_ID"):
        return "%s/slurm %s_%s" % (host, os.environ.get("SLURM_ARRAY_JOB_ID"),
                                   os.environ["SLURM_ARRAY_TASK_ID"])
    if "distributed" in sys.modules:
        try:
            return "%s/%s" % (host, sys.modules["distributed"].get_worker().name)
        except (ValueError, AttributeError):
            pass
    return host


def run_one(spec, context, control=None):
    """Runs one spec and returns its row; None if a stop came before it
    started. context: exe, collect, vtk, timeout (s or None), version (the
    campaign's ancf version; a worker whose engine reports another one
    does not run and says so)."""
    if control is not None and control.stopped:
        return None
    run_dir = spec["dir"]
    os.makedirs(run_dir, exist_ok=True)
    _wait_for_folder(run_dir)
    for name in (RECORD, "summary.json", "probes.csv"):   # no stale outputs
        try:
            os.remove(os.path.join(run_dir, name))
        except FileNotFoundError:
            pass
    exe = resolve_executable(context["exe"])
    host = _host()
    started = time.monotonic()
    record = {"identity": spec["identity"], "host": host, "ancf": exe}
    try:
        version = engine_version(exe)
    except (OSError, subprocess.SubprocessError) as e:
        version = None
        record.update(exit_code=None, status="failed",
                      message="cannot run the engine on %s: %s" % (host, e))
    if version is not None and version != context["version"]:
        record.update(exit_code=None, status="failed", message=(
            "the engine on %s is ancf %s, the campaign's is %s: not run"
            % (host, version, context["version"])))
    if "status" not in record:
        record.update(_execute(spec, context, exe, control))
    record["ancf_version"] = version
    record["elapsed_seconds"] = time.monotonic() - started
    write_json_atomic(os.path.join(run_dir, RECORD), record)
    return row_from_dir(spec, context, record)


def _execute(spec, context, exe, control):
    """The process of one run: its exit code, status and message."""
    argv = _pdeathsig_prefix() + command(spec, exe, context.get("vtk", False))
    timeout = context.get("timeout")
    with open(os.path.join(spec["dir"], LOG), "wb") as log:
        try:
            proc = subprocess.Popen(argv, stdout=log, stderr=subprocess.STDOUT,
                                    stdin=subprocess.DEVNULL,
                                    start_new_session=True)
        except OSError as e:
            return {"exit_code": None, "status": "failed",
                    "message": "cannot start %s: %s" % (exe, e)}
        if control is not None:
            control._add(proc)
        try:
            rc, why = _wait(proc, timeout, control)
        finally:
            if control is not None:
                control._remove(proc)
    if rc != 0 and why is None and control is not None and control.stopped:
        why = "stop"            # it ended on the stop's SIGTERM at once
    summary = _read_json(os.path.join(spec["dir"], "summary.json"))
    message = summary.get("message") if isinstance(summary, dict) else ""
    message = message or _last_line(os.path.join(spec["dir"], LOG))
    if rc < 0:
        sig = -rc
        message = "killed by %s%s%s" % (
            _signal_name(sig),
            " (out of memory?)" if sig == signal.SIGKILL and not why else "",
            ": " + message if message else "")
        rc = 128 + sig
    if why == "timeout":
        message = "stopped after the timeout of %g s: %s" % (timeout, message)
    status = "ok" if rc == 0 else "interrupted" if why == "stop" else "failed"
    return {"exit_code": rc, "status": status, "message": message or ""}


def _wait(proc, timeout, control):
    """Waits for the run; SIGTERM on a stop or at the timeout, SIGKILL if it
    has not ended STOP_GRACE_SECONDS later. Returns (returncode, why):
    why is None, "stop" or "timeout"."""
    deadline = time.monotonic() + timeout if timeout else None
    why, kill_at = None, None
    while True:
        try:
            return proc.wait(timeout=0.1), why
        except subprocess.TimeoutExpired:
            pass
        now = time.monotonic()
        if why is None and control is not None and control.stopped:
            why = "stop"
        elif why is None and deadline is not None and now > deadline:
            why = "timeout"
        if why is not None and kill_at is None:
            _signal(proc, signal.SIGTERM)
            kill_at = now + STOP_GRACE_SECONDS
        elif kill_at is not None and now > kill_at:
            _signal(proc, signal.SIGKILL)


def _dig(data, dotted):
    """summary.json's value at a dotted path ("probes.tip.ux",
    "timings.ms_per_step"); list items by index. KeyError if absent."""
    for part in dotted.split("."):
        if isinstance(data, list):
            data = data[int(part)] if part.isdigit() and \
                int(part) < len(data) else {}[part]
        elif isinstance(data, dict):
            data = data[part]
        else:
            raise KeyError(part)
    return data


def _number(text):
    try:
        return float(text)
    except ValueError:
        return None


def probe_columns(path, names):
    """{name: [values of the column in probes.csv]} for the names present."""
    with open(path, newline="") as f:
        rows = [row for row in csv.reader(f) if row]
    if not rows:
        return {}
    header = rows[0]
    out = {}
    for name in names:
        if name in header:
            i = header.index(name)
            out[name] = [_number(row[i]) for row in rows[1:] if i < len(row)]
    return out


def collect_values(run_dir, summary, collect):
    """The collected values of a run: {kind: {name: value}} for the
    (kind, name) pairs of collect (kinds summary, final, max, min), and
    notes on what could not be found. max and min skip NaN."""
    values = {}
    notes = []
    wanted = [name for kind, name in collect if kind != "summary"]
    probes_csv = os.path.join(run_dir, "probes.csv")
    columns = {}
    if wanted and os.path.exists(probes_csv):
        try:
            columns = probe_columns(probes_csv, wanted)
        except OSError as e:
            notes.append("probes.csv: %s" % e)
    for kind, name in collect:
        value = None
        if kind == "summary":
            try:
                value = _dig(summary or {}, name)
            except (KeyError, IndexError, ValueError):
                if summary is not None:
                    notes.append("no summary key %s" % name)
        elif name in columns:
            finite = [v for v in columns[name]
                      if v is not None and not math.isnan(v)]
            if kind == "final":
                value = columns[name][-1] if columns[name] else None
            elif finite:
                value = max(finite) if kind == "max" else min(finite)
        elif os.path.exists(probes_csv):
            notes.append("no column %s in probes.csv" % name)
        values.setdefault(kind, {})[name] = value
    return values, notes


def row_from_dir(spec, context, record):
    """The table row of a finished run, from its folder and record."""
    collect = context.get("collect", [])
    summary = None
    if record.get("exit_code") == 0:
        summary = _read_json(os.path.join(spec["dir"], "summary.json"))
    if isinstance(summary, dict):
        collected, notes = collect_values(spec["dir"], summary, collect)
    else:               # a failed run: its partial outputs are not collected
        summary, notes, collected = None, [], {}
        for kind, name in collect:
            collected.setdefault(kind, {})[name] = None
    message = record.get("message") or ""
    if notes and record.get("exit_code") == 0:
        message = "collect: " + "; ".join(notes)
    return {
        "index": spec["index"],
        "id": spec["id"],
        "overrides": dict(spec["set"]),
        "status": record.get("status", "failed"),
        "exit_code": record.get("exit_code"),
        "message": message,
        "wall_seconds": summary.get("wall_seconds") if summary else None,
        "elapsed_seconds": record.get("elapsed_seconds"),
        "collected": collected,
        "ancf_version": record.get("ancf_version"),
        "case_sha256": spec["case_sha256"],
        "identity": spec["identity"],
        "host": record.get("host"),
    }


def lost_row(spec, context, message):
    """The row of a run that the executor lost (a worker killed, a Slurm
    task that ended before it): failed, no exit code, nothing collected."""
    return row_from_dir(spec, context, {"status": "failed",
                                        "exit_code": None,
                                        "message": message})
