"""Campaigns: parameter studies, Monte Carlo and convergence sweeps of one
case, each run an `ancf run` subprocess, on a local process pool, Dask or
a Slurm job array (docs/campaigns.md).

    import ancf
    table = ancf.sweep("cases/paper/semicircle_beam.yaml",
                       grid={"materials.steel.E": [2.1e10, 4.2e10],
                             "bodies.0.elements": [8, 16]},
                       collect={"final": ["tip.x", "tip.y"]},
                       out_dir="out/study", jobs=2)

    campaign = ancf.Campaign("out/study")       # resume an existing one
    campaign.run()                               # runs only what is missing
    campaign.table()

`python3 -m ancf.campaign sweep ...` is what `ancf sweep` runs; `python3
-m ancf.campaign task CHUNKS INDEX` is one Slurm array task; `python3 -m
ancf.campaign runs PLAN` runs an explicit list of runs (`ancf bench
--jobs N`).
"""
import argparse
import os
import shutil
import signal
import subprocess
import sys
import threading
import time
from concurrent.futures import ThreadPoolExecutor

import yaml

from . import _campaign_exec as cexec
from . import _campaign_run as crun
from . import _campaign_spec as cspec
from . import _campaign_table as ctable
from ._common import AncfError

PLAN = "campaign.json"
FORMAT = "ancf-campaign 1"
LocalExecutor = cexec.LocalExecutor
DaskExecutor = cexec.DaskExecutor
SlurmExecutor = cexec.SlurmExecutor
ExecutorError = cexec.ExecutorError


def find_executable(exe=None):
    """The `ancf` command the runs use: exe, else ANCF_EXECUTABLE, else the
    one beside the loaded libancf (a build tree's ancf, or PREFIX/bin/ancf
    of PREFIX/lib/libancf.so), else `ancf` on PATH."""
    candidates = [exe, os.environ.get("ANCF_EXECUTABLE")]
    try:
        from ._lib import LIBRARY_PATH
        lib_dir = os.path.dirname(os.path.realpath(LIBRARY_PATH))
        candidates += [os.path.join(lib_dir, "ancf"),
                       os.path.join(os.path.dirname(lib_dir), "bin", "ancf")]
    except ImportError:
        pass
    for path in candidates:
        if path and os.path.isfile(path) and os.access(path, os.X_OK):
            return os.path.abspath(path)
    found = shutil.which("ancf")
    if not found:
        raise AncfError("cannot find the ancf command (give exe=, or set "
                        "ANCF_EXECUTABLE, or put ancf on PATH)", 2)
    return found


# ---- checks before any run ----------------------------------------------

def _check(exe, case, sets):
    done = subprocess.run([exe, "check", case] + [
        a for key, text in sets for a in ("--set", "%s=%s" % (key, text))],
        capture_output=True, text=True, stdin=subprocess.DEVNULL, timeout=600)
    return done.returncode, done.stderr.strip() or done.stdout.strip()


def _engine_message(message, key, text):
    prefix = "--set %s=%s: " % (key, text)
    return message[len(prefix):] if message.startswith(prefix) else message


def check_overrides(exe, case, fixed, axes, jobs=None):
    """`ancf check` of the case with the fixed overrides, then with each
    distinct value of every swept key: a key the case does not have or a
    value of the wrong type is refused, before any run, at the position
    it was given (the campaign file's line:column) with the engine's
    message. Raises AncfError (code 2) listing every refusal."""
    fixed_sets = [(key, value.text) for key, value in fixed]
    rc, message = _check(exe, case, fixed_sets)
    if rc != 0:
        for key, value in fixed:
            if message.startswith("--set %s=%s:" % (key, value.text)):
                cspec.fail(value.where, "%s=%s: %s" % (
                    key, value.text, _engine_message(message, key,
                                                     value.text)))
        raise AncfError(message, rc)
    pairs = cspec.distinct_values(fixed, axes)
    with ThreadPoolExecutor(max_workers=cexec.default_jobs() * 2
                            if jobs is None else jobs) as pool:
        results = list(pool.map(lambda kv: _check(
            exe, case, fixed_sets + [(kv[0], kv[1].text)]), pairs))
    errors = ["%s: %s=%s: %s" % (value.where, key, value.text,
                                 _engine_message(message, key, value.text))
              for (key, value), (rc, message) in zip(pairs, results) if rc]
    if errors:
        raise AncfError("\n".join(errors), 2)


def _case_probes(case):
    """The probe names of the case file (None if it cannot tell)."""
    try:
        with open(case) as f:
            data = yaml.safe_load(f)
        probes = data.get("probes") or {}
        return set(probes) if isinstance(probes, dict) else None
    except (OSError, yaml.YAMLError, AttributeError):
        return None


def check_collect(case, collect, keys):
    """Refuses a collected probe column whose probe the case lacks."""
    probes = _case_probes(case)
    if probes is None or any(k.startswith("probes.") for k in keys):
        return
    known = probes | {"energy", "constraint", "t", "step"}
    for kind, name, where in collect:
        if kind != "summary" and name.split(".")[0] not in known:
            cspec.fail(where, "%s: the case has no probe '%s' (its probes: "
                       "%s)" % (name, name.split(".")[0],
                                ", ".join(sorted(probes)) or "none"))


def default_collect(case):
    """Without collect: the final position of every probe of the case."""
    return [("final", "%s.%s" % (p, c), "collect") for p in
            sorted(_case_probes(case) or ()) for c in "xyz"]


# ---- the campaign ---------------------------------------------------------

class Campaign:
    """A campaign folder: its plan (campaign.json), its run folders
    (runs/ID/) and its table (campaign.csv, campaign.jsonl).

    Campaign(directory) opens an existing one; run() runs what is missing
    (the runs without an ok summary of the same identity) and keeps the
    table; table() gives it as a pandas DataFrame or NumPy arrays."""

    def __init__(self, directory):
        self.directory = os.path.abspath(directory)
        path = os.path.join(self.directory, PLAN)
        try:
            plan = crun._read_json(path)
        except OSError:
            plan = None
        if not isinstance(plan, dict) or plan.get("format") != FORMAT:
            raise AncfError("%s: not a campaign (no %s of format %s)"
                            % (self.directory, PLAN, FORMAT), 2)
        self.plan = plan
        self.executor = None
        self.result = None

    @classmethod
    def create(cls, directory, case, fixed, axes, collect=None, exe=None,
               vtk=False, timeout=None, name=None, check=True):
        """Checks a campaign (case, overrides, collect) and writes its plan
        into directory; nothing runs. Raises AncfError (code 2) on bad
        input, with the position of the mistake."""
        exe = find_executable(exe)
        if not os.path.isfile(case):
            cspec.fail(case, "no such case file")
        case = os.path.abspath(case)
        try:
            version = crun.engine_version(exe)
        except (OSError, subprocess.SubprocessError) as e:
            raise AncfError("cannot run %s: %s" % (exe, e), 2)
        directory = os.path.abspath(directory)
        runs = cspec.make_runs(case, fixed, axes, directory, version, vtk)
        keys = [key for key, _ in fixed] + [k for a in axes for k in a.keys]
        collect = list(collect) if collect else default_collect(case)
        check_collect(case, collect, keys)
        if check:
            check_overrides(exe, case, fixed, axes)
        os.makedirs(directory, exist_ok=True)
        plan = {"format": FORMAT, "name": name or os.path.splitext(
                    os.path.basename(case))[0],
                "case": case, "case_sha256": runs[0]["case_sha256"],
                "ancf": exe, "ancf_version": version, "vtk": bool(vtk),
                "timeout": timeout,
                "collect": [[kind, nm] for kind, nm, _ in collect],
                "override_keys": keys,
                "axes": [a.keys for a in axes], "runs": runs}
        crun.write_json_atomic(os.path.join(directory, PLAN), plan)
        return cls(directory)

    # the plan
    @property
    def runs(self):
        return self.plan["runs"]

    @property
    def collect(self):
        return [tuple(pair) for pair in self.plan["collect"]]

    @property
    def override_keys(self):
        return self.plan["override_keys"]

    def context(self):
        """What every run needs, handed to the executors."""
        return {"exe": self.plan["ancf"], "collect": self.collect,
                "vtk": self.plan["vtk"], "timeout": self.plan["timeout"],
                "version": self.plan["ancf_version"]}

    def rows(self):
        """The rows of the runs that have finished (from their folders)."""
        rows = []
        context = self.context()
        for spec in self.runs:
            record = crun.read_record(spec["dir"])
            if record and record.get("identity") == spec["identity"]:
                rows.append(crun.row_from_dir(spec, context, record))
        return rows

    def missing(self):
        """The runs still to run: no ok summary with the run's identity."""
        return [spec for spec in self.runs if not crun.is_done(spec)]

    def table(self, pandas=None):
        """The table: a pandas DataFrame (with python3-pandas; pandas=False
        for NumPy arrays), else {column: NumPy array}."""
        return ctable.as_table(self.rows(), self.override_keys, self.collect,
                               pandas)

    def write_table(self, rows=None):
        ctable.write(self.directory, self.rows() if rows is None else rows,
                     self.override_keys, self.collect)

    def run(self, executor=None, progress=True, plot=True):
        """Runs the missing runs with executor (default: a local pool of
        every core), writing the table after each; returns a
        CampaignResult. SIGINT or SIGTERM stops the runs (each at its last
        converged step), keeps the finished ones and a valid table."""
        executor = as_executor(executor)
        self.executor = executor
        todo = self.missing()
        todo_ids = {spec["index"] for spec in todo}
        rows = {row["index"]: row for row in self.rows()
                if row["index"] not in todo_ids}
        self.write_table(list(rows.values()))
        control = crun.RunControl()
        meter = Progress(self.plan["name"], len(self.runs), len(rows),
                         len(todo), progress)
        meter.start(executor.describe())

        def on_row(row):
            rows[row["index"]] = row
            self.write_table(list(rows.values()))
            meter.update(row)
        stop = _StopSignals(control)
        error = None
        try:
            if isinstance(executor, cexec.SlurmExecutor):
                executor.run(todo, self.context(), on_row, control,
                             self.directory)
            else:
                executor.run(todo, self.context(), on_row, control)
        except cexec.ExecutorError as e:
            error = str(e)
        finally:
            stop.restore()
            self.write_table(list(rows.values()))
        meter.finish()
        if plot:
            from ._campaign_plot import plot_campaign
            plot_campaign(self, list(rows.values()))
        self.result = CampaignResult(self, rows, stop.signal, error,
                                     submitted=not isinstance(
                                         executor, cexec.SlurmExecutor)
                                     or executor.submit)
        return self.result

    resume = run


class CampaignResult:
    """How a run of a campaign ended: ok, failed rows, missing runs."""

    def __init__(self, campaign, rows, signal_number, error, submitted=True):
        self.campaign = campaign
        self.rows = [rows[k] for k in sorted(rows)]
        self.failed = [r for r in self.rows if r["status"] != "ok"]
        self.missing = len(campaign.runs) - len(self.rows)
        self.signal = signal_number
        self.error = error
        self.submitted = submitted

    @property
    def ok(self):
        return not self.failed and not self.missing and not self.error

    @property
    def exit_code(self):
        """0 every run ok; 1 a run failed, was interrupted or is missing;
        4 the executor could not be reached (docs/campaigns.md)."""
        if self.error:
            return 4
        return 0 if self.ok or not self.submitted else 1


class _StopSignals:
    """SIGINT and SIGTERM stop the campaign's runs (main thread only)."""

    def __init__(self, control):
        self.signal = None
        self.saved = {}
        if threading.current_thread() is not threading.main_thread():
            return

        def handler(number, frame):
            self.signal = self.signal or number
            control.stop()
        for number in (signal.SIGINT, signal.SIGTERM):
            self.saved[number] = signal.signal(number, handler)

    def restore(self):
        for number, previous in self.saved.items():
            signal.signal(number, previous)


class Progress:
    """The progress line: done, failed, remaining and the ETA; in place on
    a terminal, else a line every 5 s; each failure on its own line."""

    def __init__(self, name, total, resumed, todo, enabled):
        self.name, self.total, self.enabled = name, total, enabled
        self.resumed, self.todo = resumed, todo
        self.done = self.failed = 0
        self.t0 = time.monotonic()
        self.last = 0.0
        self.tty = enabled and sys.stderr.isatty()

    def start(self, executor):
        if self.enabled:
            print("campaign %s: %d runs, %d already done, %d to run on %s"
                  % (self.name, self.total, self.resumed, self.todo,
                     executor), file=sys.stderr)

    def line(self):
        elapsed = time.monotonic() - self.t0
        left = self.todo - self.done
        eta = "%d:%02d:%02d" % _hms(elapsed / self.done * left) \
            if self.done else "?"
        return ("campaign %s: %d/%d done, %d failed, %d remaining, ETA %s"
                % (self.name, self.resumed + self.done, self.total,
                   self.failed, left, eta))

    def update(self, row):
        self.done += 1
        if row["status"] != "ok":
            self.failed += 1
        if not self.enabled:
            return
        if row["status"] != "ok":
            print("%srun %d (%s) %s, exit %s: %s" % (
                "\r\033[K" if self.tty else "", row["index"], row["id"],
                row["status"], row["exit_code"], row["message"]),
                file=sys.stderr)
        now = time.monotonic()
        if self.tty:
            print("\r\033[K" + self.line(), end="", file=sys.stderr,
                  flush=True)
        elif now - self.last >= 5.0 or self.done == self.todo:
            print(self.line(), file=sys.stderr)
            self.last = now

    def finish(self):
        if self.tty:
            print(file=sys.stderr)


def _hms(seconds):
    seconds = int(round(seconds))
    return seconds // 3600, seconds // 60 % 60, seconds % 60


def as_executor(executor=None, jobs=None):
    """An executor from what sweep() takes: None or "local" (a pool of jobs,
    default every core), a number (jobs), a distributed.Client, an address
    "tcp://host:port", "slurm", or an executor object."""
    if executor is None or executor == "local":
        return cexec.LocalExecutor(jobs)
    if isinstance(executor, int) and not isinstance(executor, bool):
        return cexec.LocalExecutor(executor)
    if cexec._is_dask_client(executor):
        return cexec.DaskExecutor(client=executor)
    if isinstance(executor, str):
        if executor == "slurm":
            return cexec.SlurmExecutor()
        if "://" in executor:
            return cexec.DaskExecutor(address=executor)
        raise AncfError("unknown executor %r (local, slurm, a Dask address "
                        "tcp://host:port or client)" % executor, 2)
    if hasattr(executor, "run") and hasattr(executor, "describe"):
        return executor
    raise AncfError("unknown executor %r" % (executor,), 2)


def sweep(case, grid=None, zip=None, samples=None, collect=None, set=None,
          out_dir=None, executor=None, jobs=None, timeout=None, vtk=False,
          exe=None, progress=False, plot=False, pandas=None):
    """Runs a study of case and returns its table (a pandas DataFrame with
    python3-pandas, else {column: NumPy array}).

    grid: {key: [values]}, the product of the lists; zip: {key: [values]},
    the lists taken together; samples: {"count": n, "seed": s, "draw":
    {key: ("normal", mean, std)}} (uniform low high, normal mean std,
    lognormal mean sigma, integers low high, choice values...); the runs
    are the product of these axes. set: {key: value} for every run.
    collect: {"summary": [keys of summary.json], "final": [probe columns],
    "max": [...], "min": [...]}, or "KIND:NAME" strings. out_dir: the
    campaign folder (a new temporary one if None; a folder of an earlier
    campaign is resumed: its finished runs are not run again). executor:
    None (a local pool of jobs processes, default every core), a
    distributed.Client or an address tcp://host:port, "slurm" or an
    executor object. Bad input raises AncfError (code 2) before any run;
    failed runs are rows with their status, exit code and message. Ctrl-C
    stops the runs, writes the table and raises KeyboardInterrupt."""
    import tempfile
    if out_dir is None:
        out_dir = tempfile.mkdtemp(prefix="ancf-campaign-")
    fixed = [(key, cspec.Value(cspec.value_text(value), "set[%r]" % key))
             for key, value in (set or {}).items()]
    axes = cspec.python_axes(grid, zip, samples)
    campaign = Campaign.create(out_dir, os.fspath(case), fixed, axes,
                               cspec.collect_pairs(collect), exe=exe,
                               vtk=vtk, timeout=timeout)
    result = campaign.run(as_executor(executor, jobs), progress=progress,
                          plot=plot)
    if result.signal == signal.SIGINT:
        raise KeyboardInterrupt("campaign interrupted; the table of the "
                                "finished runs is in %s" % out_dir)
    if result.error:
        raise AncfError(result.error, 4)
    return campaign.table(pandas)


# ---- the command line (`ancf sweep` runs `python3 -m ancf.campaign sweep`)

SWEEP_HELP = """Runs a campaign: a case plus sets of overrides, each run an
`ancf run` subprocess in DIR/runs/ID/ (ID: a hash of its overrides), the
results in one table DIR/campaign.csv and DIR/campaign.jsonl. Running it
again runs only what is missing. docs/campaigns.md."""


def _parser():
    p = argparse.ArgumentParser(prog="ancf sweep", description=SWEEP_HELP)
    p.add_argument("file", nargs="?", help="a case file, or a campaign file "
                   "(campaign: {case:, grid:, zip:, samples:, collect:})")
    p.add_argument("--grid", action="append", default=[], metavar="KEY=A,B",
                   help="an axis of the product (repeatable)")
    p.add_argument("--zip", action="append", default=[], metavar="KEY=A,B",
                   help="lists taken together: one axis (repeatable)")
    p.add_argument("--sample", action="append", default=[],
                   metavar="KEY=DIST:P1,P2", help="a drawn key: uniform:low,"
                   "high normal:mean,std lognormal:mean,sigma integers:low,"
                   "high choice:a,b,...")
    p.add_argument("--samples", type=int, help="how many draws")
    p.add_argument("--seed", type=int, default=0, help="the draws' seed")
    p.add_argument("--set", action="append", default=[], metavar="KEY=V",
                   help="an override of every run")
    p.add_argument("--collect", action="append", default=[],
                   metavar="KIND:NAME", help="summary:KEY, final:COLUMN, "
                   "max:COLUMN, min:COLUMN (default: the final position of "
                   "every probe)")
    p.add_argument("-o", "--output", metavar="DIR",
                   help="the campaign folder (default out/campaign_NAME)")
    p.add_argument("--resume", metavar="DIR", help="run what is missing of "
                   "the campaign in DIR (its own plan)")
    p.add_argument("--table", metavar="DIR", help="only collect the table "
                   "of the campaign in DIR from its run folders")
    p.add_argument("--jobs", "-j", type=int, help="local runs at a time "
                   "(default: the cores)")
    p.add_argument("--dask", metavar="ADDRESS", help="a Dask scheduler, "
                   "tcp://host:8786")
    p.add_argument("--connect-timeout", type=float, default=10.0,
                   metavar="S", help="seconds to reach the Dask scheduler")
    p.add_argument("--slurm", action="store_true", help="a Slurm job array")
    p.add_argument("--chunk", type=int, default=1, help="runs per Slurm "
                   "array task")
    p.add_argument("--partition")
    p.add_argument("--time", metavar="LIMIT", help="sbatch --time")
    p.add_argument("--cpus-per-task", type=int)
    p.add_argument("--mem")
    p.add_argument("--account")
    p.add_argument("--sbatch-option", action="append", default=[],
                   metavar="OPT", help="a further #SBATCH option")
    p.add_argument("--no-submit", action="store_true", help="write the "
                   "sbatch script only")
    p.add_argument("--timeout", type=float, help="seconds per run")
    p.add_argument("--vtk", action="store_true", help="let runs write VTK")
    p.add_argument("--no-plot", action="store_true")
    p.add_argument("--quiet", "-q", action="store_true")
    p.add_argument("--ancf", help=argparse.SUPPRESS)
    return p


def _executor_from(args):
    chosen = [name for name, given in (("--jobs", args.jobs is not None),
                                       ("--dask", args.dask),
                                       ("--slurm", args.slurm)) if given]
    if len(chosen) > 1:
        raise AncfError("ancf sweep: %s: choose one executor" % " and ".join(
            chosen), 2)
    if args.dask:
        return cexec.DaskExecutor(address=args.dask,
                                  timeout=args.connect_timeout)
    if args.slurm:
        return cexec.SlurmExecutor(
            chunk=args.chunk, partition=args.partition, time=args.time,
            cpus_per_task=args.cpus_per_task, mem=args.mem,
            account=args.account, options=args.sbatch_option,
            submit=not args.no_submit)
    if args.jobs is not None and args.jobs < 1:
        raise AncfError("ancf sweep: --jobs must be at least 1", 2)
    return cexec.LocalExecutor(args.jobs)


def _campaign_from(args):
    if args.table or args.resume:
        return Campaign(args.table or args.resume)
    if not args.file:
        raise AncfError("ancf sweep: a case or campaign file is needed "
                        "(ancf sweep --help)", 2)
    spec = {"case": args.file, "axes": [], "fixed": [], "collect": []}
    is_campaign = False
    try:
        with open(args.file) as f:
            root = yaml.compose(f.read())
        is_campaign = isinstance(root, yaml.MappingNode) and any(
            k.value == "campaign" for k, _ in root.value)
    except OSError as e:
        cspec.fail(args.file, "cannot read: %s" % e.strerror)
    except yaml.YAMLError:
        pass                        # a case file: the engine reports it
    if is_campaign:
        spec = cspec.load_campaign_file(args.file)
    for text in args.set:
        key, sep, value = text.partition("=")
        if not sep or not key:
            cspec.fail("--set %s" % text, "expected --set KEY=VALUE")
        spec["fixed"].append((key, cspec.Value(value, "--set %s" % text)))
    spec["axes"] += cspec.command_line_axes(args.grid, args.zip, args.sample,
                                            args.samples, args.seed)
    collect = spec["collect"] + cspec.collect_pairs(args.collect,
                                                    "--collect")
    name = spec.get("name") or os.path.splitext(os.path.basename(
        args.file))[0]
    out = args.output or os.path.join("out", "campaign_%s" % name)
    return Campaign.create(out, spec["case"], spec["fixed"], spec["axes"],
                           collect, exe=args.ancf,
                           vtk=args.vtk or spec.get("vtk", False),
                           timeout=args.timeout or spec.get("timeout"),
                           name=name)


def _summary(result, quiet):
    campaign = result.campaign
    if result.failed:
        print("%d of %d runs failed:" % (len(result.failed),
                                          len(campaign.runs)),
              file=sys.stderr)
        for row in result.failed:
            print("  run %d (%s) %s, exit %s: %s" % (
                row["index"], row["id"], row["status"], row["exit_code"],
                row["message"]), file=sys.stderr)
    if result.error:
        print("ancf sweep: %s" % result.error, file=sys.stderr)
    if result.missing and result.submitted:
        print("%d runs not run: run the same command again (or ancf sweep "
              "--resume %s) to run them" % (result.missing,
                                            campaign.directory),
              file=sys.stderr)
    if not quiet:
        print("table: %s/campaign.csv (%d rows)" % (campaign.directory,
                                                     len(result.rows)),
              file=sys.stderr)


def sweep_main(argv):
    args = _parser().parse_args(argv)
    try:
        executor = _executor_from(args)
        campaign = _campaign_from(args)
        if args.table:
            campaign.write_table()
            rows = campaign.rows()
            print("table: %s/campaign.csv (%d of %d runs)" % (
                campaign.directory, len(rows), len(campaign.runs)),
                file=sys.stderr)
            return 0 if len(rows) == len(campaign.runs) and all(
                r["status"] == "ok" for r in rows) else 1
        result = campaign.run(executor, progress=not args.quiet,
                              plot=not args.no_plot)
    except AncfError as e:
        print(str(e), file=sys.stderr)
        return e.code
    except (ValueError, OSError) as e:
        print("ancf sweep: %s" % e, file=sys.stderr)
        return 2 if isinstance(e, ValueError) else 4
    _summary(result, args.quiet)
    return result.exit_code


def runs_main(argv):
    """`runs PLAN.json --jobs N`: an explicit list of runs (ancf bench
    --jobs): PLAN {"runs": [{"case", "set": [[k, v]], "dir"}], "collect":
    [[kind, name]], "ancf": exe, "table": path}: every run is run (no
    resume), then `table` gets one numeric CSV line per run: index,
    exit_code, wall_seconds and the collected values (NaN if missing)."""
    p = argparse.ArgumentParser(prog="python3 -m ancf.campaign runs")
    p.add_argument("plan")
    p.add_argument("--jobs", type=int)
    p.add_argument("--ancf")
    args = p.parse_args(argv)
    data = crun._read_json(args.plan)
    exe = find_executable(args.ancf or data.get("ancf"))
    version = crun.engine_version(exe)
    runs = []
    for index, run in enumerate(data["runs"]):
        sets = [tuple(kv) for kv in run["set"]]
        sha = cspec.sha256_file(run["case"])
        runs.append({"index": index, "id": cspec.overrides_id(sets),
                     "case": os.path.abspath(run["case"]),
                     "case_sha256": sha, "set": sets,
                     "dir": os.path.abspath(run["dir"]),
                     "identity": cspec.identity(sha, sets, version,
                                                data.get("vtk", False))})
    collect = [tuple(pair) for pair in data.get("collect", [])]
    context = {"exe": exe, "collect": collect, "vtk": data.get("vtk", False),
               "timeout": None, "version": version}
    rows = {}
    control = crun.RunControl()
    stop = _StopSignals(control)
    try:
        cexec.LocalExecutor(args.jobs).run(
            runs, context, lambda row: rows.__setitem__(row["index"], row),
            control)
    finally:
        stop.restore()
    lines = ["index,exit_code,wall_seconds," + ",".join(
        "%s.%s" % pair for pair in collect)]
    for index in sorted(rows):
        row = rows[index]
        values = [row["exit_code"], row["wall_seconds"]] + [
            row["collected"].get(kind, {}).get(name) for kind, name in collect]
        lines.append(",".join([str(index)] + [
            "nan" if v is None else repr(float(v)) for v in values]))
    ctable._write_atomic(data["table"], "\n".join(lines) + "\n")
    return 1 if stop.signal else 0


def main(argv=None):
    argv = sys.argv[1:] if argv is None else argv
    if argv and argv[0] == "sweep":
        return sweep_main(argv[1:])
    if argv and argv[0] == "task" and len(argv) in (3, 4):
        return 1 if cexec.run_task(argv[1], argv[2], int(argv[3])
                                   if len(argv) == 4 else None) else 0
    if argv and argv[0] == "runs":
        return runs_main(argv[1:])
    print("usage: python3 -m ancf.campaign sweep ARGS (as ancf sweep) | "
          "task CHUNKS.json INDEX [JOBS] | runs PLAN.json [--jobs N]",
          file=sys.stderr)
    return 2


if __name__ == "__main__":
    sys.exit(main())
