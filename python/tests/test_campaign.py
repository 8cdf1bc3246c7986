"""ancf.sweep and ancf.Campaign (docs/campaigns.md): the table as NumPy
arrays, a resumed campaign runs nothing again, bad input before any run."""
import os

import numpy as np
import pytest

import ancf
from conftest import case_path

CASE = case_path("cases", "paper", "semicircle_beam.yaml")
GRID = {"bodies.0.elements": [4, 8], "solver.steps": [4, 6]}
COLLECT = {"final": ["tip.x"], "summary": ["newton_iterations"]}


def test_sweep_gives_numpy_columns_and_resumes(tmp_path):
    out = str(tmp_path / "study")
    table = ancf.sweep(CASE, grid=GRID, collect=COLLECT, out_dir=out, jobs=2,
                       pandas=False)
    assert list(table["status"]) == ["ok"] * 4
    assert table["bodies.0.elements"].dtype == np.int64
    assert table["final.tip.x"].dtype == np.float64
    assert np.all(np.isfinite(table["final.tip.x"]))
    assert table["summary.newton_iterations"].dtype == np.int64
    record = os.path.join(out, "runs", table["id"][0], "campaign-run.json")
    before = os.stat(record).st_mtime_ns
    campaign = ancf.Campaign(out)
    assert campaign.missing() == []
    result = campaign.run(progress=False, plot=False)
    assert result.exit_code == 0 and os.stat(record).st_mtime_ns == before
    again = campaign.table(pandas=False)
    assert [repr(x) for x in again["final.tip.x"]] == \
        [repr(x) for x in table["final.tip.x"]]


def test_bad_key_is_refused_before_any_run(tmp_path):
    out = tmp_path / "bad"
    with pytest.raises(ancf.AncfError) as e:
        ancf.sweep(CASE, grid={"bodies.0.elementz": [4]}, out_dir=str(out))
    assert e.value.code == 2 and "grid['bodies.0.elementz']" in str(e.value)
    assert "unknown key 'elementz'" in str(e.value)
    assert not (out / "campaign.json").exists()


def test_samples_are_seeded(tmp_path):
    kw = dict(samples={"count": 3, "seed": 5,
                       "draw": {"materials.steel.E": ("uniform", 2e10, 3e10)}},
              collect=COLLECT, jobs=1, pandas=False)
    a = ancf.sweep(CASE, out_dir=str(tmp_path / "a"), **kw)
    b = ancf.sweep(CASE, out_dir=str(tmp_path / "b"), **kw)
    assert list(a["materials.steel.E"]) == list(b["materials.steel.E"])
    assert len(set(a["materials.steel.E"])) == 3
