"""examples/param_study_semicircle.py runs and reports every E."""
import os
import subprocess
import sys

from conftest import REPO, case_path


def test_param_study_runs(tmp_path):
    env = dict(os.environ, MPLBACKEND="Agg",
               PYTHONPATH=os.path.join(REPO, "python"))
    png = tmp_path / "tip.png"
    done = subprocess.run(
        [sys.executable, case_path("examples", "param_study_semicircle.py"),
         str(tmp_path)], cwd=REPO, env=env, capture_output=True, text=True,
        timeout=300)
    assert done.returncode == 0, done.stderr
    lines = [l for l in done.stdout.splitlines() if l.strip()]
    assert lines[0].split()[0] == "E"
    assert len(lines) >= 1 + 4                     # a header, a row per E
    try:
        import matplotlib  # noqa: F401
    except ImportError:
        return
    assert png.exists() and png.stat().st_size > 0
