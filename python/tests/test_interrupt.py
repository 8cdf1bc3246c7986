"""Ctrl-C during a library call stops the run as it stops `ancf run`.

The library call waits in C, where Python runs no signal handler; the
package runs it on a helper thread and, on KeyboardInterrupt, asks the
library to stop (ancf_run_file_interruptible, ancf_sim_interrupt). Each
case runs in a child process sent SIGINT while it computes: the child must
raise KeyboardInterrupt, with summary.json "interrupted" well before the
case's end time (the timeout only catches a hang).
"""
import json
import os
import signal
import subprocess
import sys

import pytest

from conftest import case_path, child_env

# 2000 s of a pendulum: about 40 s of computing, far beyond the signal
LONG = case_path("cases", "extreme", "long_run_conservative.yaml")
T_END = 2000.0

CHILD = """
import signal, sys
signal.signal(signal.SIGINT, signal.default_int_handler)  # not inherited
import ancf
how, path, out = sys.argv[1:]
print("running", flush=True)
try:
    if how == "run":
        ancf.run(path, out_dir=out)
    else:
        sim = ancf.Simulation(path)
        sim.output(out)
        sim.advance(1e9) if how == "advance" else sim.finish()
    print("returned")
except KeyboardInterrupt:
    print("KeyboardInterrupt")
"""


@pytest.mark.parametrize("how", ["run", "finish", "advance"])
def test_sigint_stops_the_run(tmp_path, how):
    out = tmp_path / "out"
    child = subprocess.Popen([sys.executable, "-c", CHILD, how, LONG,
                              str(out)], env=child_env(),
                             stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                             text=True)
    try:
        assert child.stdout.readline().strip() == "running"
        # until the run has begun writing, then a moment more
        for _ in range(600):
            if (out / "probes.csv").exists():
                break
            try:
                child.wait(timeout=0.05)
                break
            except subprocess.TimeoutExpired:
                pass
        try:
            child.wait(timeout=1.0)
        except subprocess.TimeoutExpired:
            pass
        child.send_signal(signal.SIGINT)
        stdout, stderr = child.communicate(timeout=300)
    finally:
        if child.poll() is None:
            child.kill()
            child.wait()
    assert child.returncode == 0, (child.returncode, stderr)
    assert stdout.split() == ["KeyboardInterrupt"], (stdout, stderr)
    with open(out / "summary.json") as f:
        summary = json.load(f)
    assert summary["status"] == "interrupted", summary
    assert "interrupted" in summary["message"]
    # stopped where the signal came, and the outputs are whole up to there
    with open(out / "probes.csv") as f:
        rows = [line for line in f.read().splitlines() if line]
    t_last = float(rows[-1].split(",")[rows[0].split(",").index("t")])
    assert 0.0 < t_last < 0.5 * T_END
