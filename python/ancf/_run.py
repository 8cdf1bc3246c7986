"""ancf.run(): one whole run of a case file, as `ancf run CASE -o DIR`."""
import csv
import json
import os
import signal
import tempfile

import numpy as np

from ._common import (AncfError, CStrings, MESSAGE_SIZE, call_interruptibly,
                      encode_path, message_text, override_strings)
from ._lib import ffi, lib


def run(path, set=None, out_dir=None):
    """Runs the case file at path and returns its results as a dict.

    set: overrides as `ancf run --set` takes them, a dict
    {"parameters.E": 2e11, "solver.steps": 40} or a list of "a.b=v" strings.
    out_dir: where probes.csv, summary.json and vtk/ go; None makes a new
    temporary directory (so that runs never share or lock one directory),
    which the caller may delete; it is removed again if the run fails
    before writing anything into it (a missing case file, say).

    Returns {'summary': summary.json as a dict, 'probes': {column name of
    probes.csv: NumPy array}, 'out_dir': the directory}. Raises AncfError
    (message and .code from the library) if the run fails; after a failed
    solve (code 1) .out_dir holds the outputs of every converged step.
    Ctrl-C (SIGINT, in the main thread) stops the run as it stops
    `ancf run`: at the last converged step, with valid outputs and
    summary.json "status": "interrupted"; then KeyboardInterrupt is raised
    (its .out_dir names the directory). A string holding a null byte
    (path, out_dir, set) raises ValueError("embedded null byte").
    """
    c_path = encode_path(path)
    sets = CStrings(override_strings(set))
    made_dir = out_dir is None
    if made_dir:
        stem = os.path.splitext(os.path.basename(os.fspath(path)))[0]
        out_dir = tempfile.mkdtemp(prefix="ancf-%s-" % stem)
    out_dir = os.fspath(out_dir)
    c_out_dir = encode_path(out_dir)
    message = ffi.new("char[]", MESSAGE_SIZE)
    interrupt = ffi.new("sig_atomic_t *", 0)

    def stop():                 # the signal's number, as `ancf run` has it
        interrupt[0] = signal.SIGINT
    try:
        status = call_interruptibly(
            lambda: lib.ancf_run_file_interruptible(
                c_path, sets.array, sets.count, c_out_dir, interrupt,
                message, MESSAGE_SIZE), stop)
    except KeyboardInterrupt as e:
        _remove_if_empty(out_dir, made_dir)
        e.out_dir = out_dir if os.path.isdir(out_dir) else None
        raise
    if status != 0:
        _remove_if_empty(out_dir, made_dir)
        written = os.path.exists(os.path.join(out_dir, "summary.json"))
        raise AncfError(message_text(message) or "ancf_run_file failed",
                        status, out_dir if written else None)
    return read_results(out_dir)


def _remove_if_empty(out_dir, made_dir):
    """Removes the temporary directory run() made if nothing was written."""
    if made_dir:
        try:
            os.rmdir(out_dir)           # only succeeds if it is empty
        except OSError:
            pass


def read_results(out_dir):
    """The results of a run written into out_dir (summary, probes, out_dir)."""
    with open(os.path.join(out_dir, "summary.json")) as f:
        summary = json.load(f)
    probes_csv = os.path.join(out_dir, "probes.csv")
    probes = read_probes_csv(probes_csv) if os.path.exists(probes_csv) else {}
    return {"summary": summary, "probes": probes, "out_dir": out_dir}


def read_probes_csv(path):
    """probes.csv as {column name: float64 array}, one entry per row.

    The file is written with full precision ("%.12g"); non-finite values
    ("nan", "inf") parse as such. `step` is returned as an integer array.
    """
    with open(path, newline="") as f:
        rows = [row for row in csv.reader(f) if row]
    if not rows:
        return {}
    header, body = rows[0], rows[1:]
    columns = {}
    for i, name in enumerate(header):
        values = np.array([float(row[i]) for row in body], dtype=np.float64)
        columns[name] = values.astype(np.int64) if name == "step" else values
    return columns
