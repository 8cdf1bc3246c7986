"""The executors of a campaign: existing engines that run the runs
(docs/campaigns.md, "Executors"). None schedules anything itself:

- LocalExecutor: Python's concurrent.futures thread pool, one thread per
  job, each waiting on its `ancf run` subprocess (the processes do the
  work; the threads only wait).
- DaskExecutor: Dask distributed, Client.submit of one task per run and
  distributed.wait for the results: each task runs `ancf run` on a worker
  (the installed engine there) and returns the run's row.
- SlurmExecutor: a Slurm job array written as an sbatch script, one array
  task per chunk of runs (`python3 -m ancf.campaign task`), submitted with
  sbatch; the rows are collected from the run folders (a file system the
  tasks and the submitting machine share) while squeue lists the job.

Every executor's run(runs, context, on_row, control) calls on_row(row) for
each run that finished (ok or not) as it finishes, and returns None; it
raises ExecutorError when its engine cannot be reached, after every row it
got has been handed on: the runs it did not finish stay missing from the
table, and running the campaign again runs them.
"""
import json
import os
import shlex
import subprocess
import sys
import time
from concurrent.futures import ThreadPoolExecutor, as_completed

from . import _campaign_run as crun


class ExecutorError(RuntimeError):
    """The executor's engine (a Dask scheduler, Slurm) cannot be reached."""


def default_jobs():
    try:
        return len(os.sched_getaffinity(0))
    except AttributeError:
        return os.cpu_count() or 1


class LocalExecutor:
    """jobs runs at a time on this machine (default: its cores)."""
    name = "local"

    def __init__(self, jobs=None):
        self.jobs = int(jobs) if jobs else default_jobs()
        if self.jobs < 1:
            raise ValueError("jobs must be at least 1")

    def describe(self):
        return "local pool of %d" % self.jobs

    def run(self, runs, context, on_row, control):
        with ThreadPoolExecutor(max_workers=self.jobs,
                                thread_name_prefix="ancf-run") as pool:
            futures = [pool.submit(crun.run_one, spec, context, control)
                       for spec in runs]
            for future in as_completed(futures):
                row = future.result()
                if row is not None:
                    on_row(row)


def _is_dask_client(obj):
    return type(obj).__name__ == "Client" and \
        type(obj).__module__.startswith("distributed")


class DaskExecutor:
    """One Dask task per run, on a distributed.Client or the scheduler at
    an address ("tcp://host:8786"). The run folders must be on a file
    system the workers share with this machine (the rows travel back as
    the tasks' results; a resume reads the folders)."""
    name = "dask"

    def __init__(self, client=None, address=None, timeout=10.0):
        if client is None and address is None:
            raise ValueError("DaskExecutor needs a client or an address")
        self.client, self.address, self.timeout = client, address, timeout

    def describe(self):
        return "Dask scheduler %s" % (self.address or getattr(
            getattr(self.client, "scheduler", None), "address", "(client)"))

    def _connect(self):
        try:
            import distributed
        except ImportError as e:
            raise ExecutorError("Dask is not installed (%s): apt-get install "
                                "python3-distributed" % e)
        if self.client is not None:
            return distributed, self.client, False
        try:
            client = distributed.Client(self.address, timeout=self.timeout,
                                        set_as_default=False)
        except (OSError, TimeoutError) as e:
            raise ExecutorError("cannot reach the Dask scheduler at %s: %s"
                                % (self.address, e))
        return distributed, client, True

    def run(self, runs, context, on_row, control):
        distributed, client, own = self._connect()
        try:
            self._run(distributed, client, runs, context, on_row, control)
        finally:
            if own:
                client.close()

    def _run(self, distributed, client, runs, context, on_row, control):
        futures = {}
        for spec in runs:
            key = "ancf-run-%s-%s" % (spec["id"], os.urandom(4).hex())
            future = client.submit(crun.run_one, spec, context, None,
                                   key=key, pure=False)
            futures[future] = spec
        waiting = distributed.as_completed(list(futures), loop=client.loop)
        pending = set(futures)
        while pending:
            if control.stopped:         # the runs started finish on the
                client.cancel(list(pending))    # workers; a resume takes them
                return
            if client.status not in ("running", "connecting",
                                     "newly-created"):
                raise ExecutorError(
                    "lost the Dask scheduler (client %s); %d runs not "
                    "finished: run the campaign again to run them"
                    % (client.status, len(pending)))
            done = waiting.next_batch(block=False) if waiting.has_ready() \
                else []
            if not done:
                time.sleep(0.05)
                continue
            for future in done:
                pending.discard(future)
                spec = futures[future]
                try:
                    row = future.result()
                except Exception as e:      # a killed worker, and the like
                    if client.status != "running":
                        raise ExecutorError(
                            "lost the Dask scheduler (%s); %d runs not "
                            "finished: run the campaign again to run them"
                            % (e, len(pending) + 1))
                    row = crun.lost_row(spec, context, "dask: %s: %s"
                                        % (type(e).__name__, e))
                on_row(row)


class SlurmExecutor:
    """A Slurm job array: chunk runs per array task, the resources as sbatch
    options (partition, time, cpus_per_task, mem, account, and any further
    options as strings). submit=False writes the script only (submit it
    with sbatch; `ancf sweep --table DIR` collects the rows afterwards)."""
    name = "slurm"

    def __init__(self, chunk=1, partition=None, time=None, cpus_per_task=None,
                 mem=None, account=None, options=(), submit=True,
                 poll_seconds=2.0, python=None, job_name=None):
        self.chunk = int(chunk)
        if self.chunk < 1:
            raise ValueError("chunk must be at least 1")
        self.resources = [("partition", partition), ("time", time),
                          ("cpus-per-task", cpus_per_task), ("mem", mem),
                          ("account", account)]
        self.options = list(options)
        self.submit = submit
        self.poll_seconds = poll_seconds
        self.python = python or sys.executable
        self.job_name = job_name
        self.job_id = None

    def describe(self):
        return "Slurm job array (%d run%s per task)" % (
            self.chunk, "" if self.chunk == 1 else "s")

    def write_script(self, runs, context, directory):
        """DIR/slurm/array.sh and chunks.json; returns the script's path."""
        folder = os.path.join(directory, "slurm")
        os.makedirs(folder, exist_ok=True)
        chunks = [runs[i:i + self.chunk]
                  for i in range(0, len(runs), self.chunk)]
        crun.write_json_atomic(os.path.join(folder, "chunks.json"),
                               {"context": context, "chunks": chunks})
        lines = ["#!/bin/sh",
                 "# written by ancf sweep --slurm (docs/campaigns.md): one "
                 "array task per chunk of runs",
                 "#SBATCH --job-name=%s" % (self.job_name or "ancf-campaign"),
                 "#SBATCH --array=0-%d" % (len(chunks) - 1),
                 "#SBATCH --output=%s" % os.path.join(folder, "task_%a.out")]
        for option, value in self.resources:
            if value is not None:
                lines.append("#SBATCH --%s=%s" % (option, value))
        lines += ["#SBATCH %s" % option for option in self.options]
        env = []
        for name in ("PYTHONPATH", "ANCF_LIBRARY"):
            if os.environ.get(name):
                env.append("export %s=%s" % (name, shlex.quote(
                    os.environ[name])))
        lines += env
        lines.append("exec %s -m ancf.campaign task %s \"$SLURM_ARRAY_TASK_ID\""
                     % (shlex.quote(self.python),
                        shlex.quote(os.path.join(folder, "chunks.json"))))
        path = os.path.join(folder, "array.sh")
        with open(path, "w") as f:
            f.write("\n".join(lines) + "\n")
        os.chmod(path, 0o755)
        return path, chunks

    def run(self, runs, context, on_row, control, directory=None):
        script, chunks = self.write_script(runs, context, directory)
        if not self.submit:
            print("wrote %s (%d array tasks); submit it with: sbatch %s; then "
                  "collect the table with: ancf sweep --table %s"
                  % (script, len(chunks), script, directory), file=sys.stderr)
            return
        try:
            done = subprocess.run(["sbatch", "--parsable", script],
                                  capture_output=True, text=True, timeout=120)
        except (OSError, subprocess.SubprocessError) as e:
            raise ExecutorError("cannot submit to Slurm (sbatch): %s" % e)
        if done.returncode != 0:
            raise ExecutorError("sbatch refused the job array: %s"
                                % done.stderr.strip())
        self.job_id = done.stdout.strip().split(";")[0]
        print("submitted Slurm job %s (%d array tasks, %s)"
              % (self.job_id, len(chunks), script), file=sys.stderr)
        self._collect(chunks, context, on_row, control, directory)

    def _job_listed(self):
        """True while squeue lists the job; None if squeue fails."""
        try:
            done = subprocess.run(["squeue", "-h", "-j", self.job_id,
                                   "-o", "%i %t"], capture_output=True,
                                  text=True, timeout=60)
        except (OSError, subprocess.SubprocessError):
            return None
        if done.returncode != 0:
            # a finished job is no longer known to squeue: not an error
            if "Invalid job id" in done.stderr:
                return False
            return None
        return bool(done.stdout.strip())

    def _collect(self, chunks, context, on_row, control, directory):
        waiting = {spec["index"]: (k, spec) for k, chunk in enumerate(chunks)
                   for spec in chunk}
        failures_since = None
        cancelled = False
        while waiting:
            for index, (k, spec) in list(waiting.items()):
                record = crun.read_record(spec["dir"])
                if record and record.get("identity") == spec["identity"]:
                    on_row(crun.row_from_dir(spec, context, record))
                    del waiting[index]
            if not waiting:
                break
            if control.stopped and not cancelled:
                subprocess.run(["scancel", self.job_id], capture_output=True,
                               timeout=60)
                cancelled = True
            listed = self._job_listed()
            if listed is None:
                failures_since = failures_since or time.monotonic()
                if time.monotonic() - failures_since > 60:
                    raise ExecutorError(
                        "lost contact with Slurm (squeue fails); job %s may "
                        "still be running: `ancf sweep --table %s` collects "
                        "its rows later" % (self.job_id, directory))
            else:
                failures_since = None
            if listed is False:
                time.sleep(1.0)         # the last records of the last tasks
                for index, (k, spec) in list(waiting.items()):
                    record = crun.read_record(spec["dir"])
                    if record and record.get("identity") == spec["identity"]:
                        on_row(crun.row_from_dir(spec, context, record))
                    elif not cancelled:
                        out = os.path.join(directory, "slurm",
                                           "task_%d.out" % k)
                        on_row(crun.lost_row(spec, context, (
                            "Slurm task %d of job %s ended without running "
                            "it: %s" % (k, self.job_id,
                                        crun._last_line(out) or out))))
                return
            time.sleep(self.poll_seconds)


def run_task(chunks_path, task, jobs=None):
    """A Slurm array task: the runs of chunk `task`, jobs at a time
    (default: SLURM_CPUS_PER_TASK, else 1). SIGTERM (scancel, the time
    limit) stops them with valid outputs. Returns the number of runs that
    failed."""
    import signal
    with open(chunks_path) as f:
        data = json.load(f)
    runs = data["chunks"][int(task)]
    context = data["context"]
    jobs = jobs or int(os.environ.get("SLURM_CPUS_PER_TASK", "1"))
    control = crun.RunControl()
    signal.signal(signal.SIGTERM, lambda *_: control.stop())
    signal.signal(signal.SIGINT, lambda *_: control.stop())
    failed = []
    LocalExecutor(jobs).run(runs, context, lambda row: failed.append(row)
                            if row["status"] != "ok" else None, control)
    for row in failed:
        print("run %d (%s): %s, exit %s: %s" % (
            row["index"], row["id"], row["status"], row["exit_code"],
            row["message"]), file=sys.stderr)
    return len(failed)
