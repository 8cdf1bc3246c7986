"""ancf.run(): the one-call interface (ancf_run_file)."""
import math
import os
import re
import tempfile

import numpy as np
import pytest

import ancf
from conftest import case_path

SEMICIRCLE = case_path("cases", "paper", "semicircle_beam.yaml")
# Closed form of the semicircle closed by an end moment, with its tolerance
# (1% of the arc length l, "scale"): see the table's header.
SEMICIRCLE_TABLE = case_path("tests", "reference",
                             "semicircle_beam_closed_form.csv")


def read_reference_table(path):
    """The table's rows as {column: array}, and its header keys (scale, ...)."""
    keys, lines = {}, []
    with open(path) as f:
        for line in f:
            match = re.match(r"#\s*(\w+):\s*(\S+)\s*$", line)
            if match:
                keys[match.group(1)] = match.group(2)
            elif not line.startswith("#") and line.strip():
                lines.append(line.strip().split(","))
    header, rows = lines[0], np.array(lines[1:], dtype=float)
    return {name: rows[:, i] for i, name in enumerate(header)}, keys


def test_semicircle_tip_matches_closed_form(tmp_path):
    """Liu, Tian, Hu (2012) Sect. 6.2: the tip follows an arc of angle
    phi = (1 + lambda) pi, x/l = sin(phi)/phi, y/l = (1 - cos(phi))/phi
    (tests/reference/semicircle_beam_closed_form.csv, tolerance 1% of l)."""
    result = ancf.run(SEMICIRCLE, out_dir=tmp_path)
    assert result["summary"]["status"] == "ok"
    assert result["out_dir"] == os.fspath(tmp_path)

    table, keys = read_reference_table(SEMICIRCLE_TABLE)
    scale, tolerance = float(keys["scale"]), float(keys["tolerance"])
    l = math.pi * 0.5
    assert scale == pytest.approx(l)
    phi = (1 + table["t"]) * math.pi                  # the table is the formula
    assert np.allclose(table["tip.x"], l * np.sin(phi) / phi, atol=1e-9)

    probes = result["probes"]
    rows = np.searchsorted(probes["t"], table["t"] - 1e-9)
    assert np.allclose(probes["t"][rows], table["t"])
    # displacement of the tip from its initial place (0, 2R) = (0, 1)
    ux_closed, uy_closed = table["tip.x"] - 0.0, table["tip.y"] - 1.0
    error = np.hypot(probes["tip.ux"][rows] - ux_closed,
                     probes["tip.uy"][rows] - uy_closed)
    assert error.max() <= tolerance * scale
    # and the summary's final displacement is the last row's
    tip = result["summary"]["probes"]["tip"]
    assert tip["ux"] == pytest.approx(probes["tip.ux"][-1], rel=1e-11)
    assert math.hypot(tip["ux"] - ux_closed[-1],
                      tip["uy"] - uy_closed[-1]) <= tolerance * scale


def test_overrides_dict_and_list_agree(tmp_path):
    """set= as a dict (floats through repr) and as "a.b=v" strings."""
    by_dict = ancf.run(SEMICIRCLE, set={"parameters.E": 2.1e11,
                                        "solver.steps": 10},
                       out_dir=tmp_path / "dict")
    by_list = ancf.run(SEMICIRCLE, set=["parameters.E=2.1e11", "solver.steps=10"],
                       out_dir=tmp_path / "list")
    assert by_dict["summary"]["steps"] == 10
    assert np.array_equal(by_dict["probes"]["tip.x"], by_list["probes"]["tip.x"])


def test_bad_case_raises_input_error_with_position(tmp_path):
    bad = tmp_path / "bad.yaml"
    bad.write_text("case: bad\nunits: SI\nbodies:\n"
                   "  - name: b\n    type: beam_lin\n")
    with pytest.raises(ancf.AncfError) as caught:
        ancf.run(bad, out_dir=tmp_path / "out")
    assert caught.value.code == 2
    assert isinstance(caught.value, RuntimeError)
    # file:line:column of the offending value, line 5
    assert re.search(r"bad\.yaml:5:\d+", str(caught.value)), str(caught.value)
    assert "beam_lin" in str(caught.value)


def test_missing_file_raises(tmp_path):
    with pytest.raises(ancf.AncfError) as caught:
        ancf.run(tmp_path / "no_such_case.yaml", out_dir=tmp_path / "out")
    assert caught.value.code != 0
    assert "no_such_case.yaml" in str(caught.value)


def test_embedded_null_byte_is_refused(tmp_path):
    """C would run the path up to its null byte, another file: ValueError,
    as Python's open() raises; nothing is run or made."""
    for kwargs in ({"path": SEMICIRCLE + "\0junk"},
                   {"path": SEMICIRCLE, "set": {"solver.steps": "4\0junk"}},
                   {"path": SEMICIRCLE, "out_dir": str(tmp_path / "a\0b")}):
        kwargs.setdefault("out_dir", tmp_path / "out")
        with pytest.raises(ValueError, match="embedded null byte"):
            ancf.run(**kwargs)
    assert not (tmp_path / "out").exists()


def test_failed_run_leaves_no_temporary_directory(tmp_path, monkeypatch):
    """Without out_dir, a run refused before writing anything (a missing
    file, a directory, a FIFO, '') removes the directory it made."""
    temp = tmp_path / "temp"
    temp.mkdir()
    monkeypatch.setattr(tempfile, "tempdir", str(temp))
    fifo = tmp_path / "case.yaml"
    os.mkfifo(fifo)
    for path in (tmp_path / "missing.yaml", tmp_path, fifo, ""):
        with pytest.raises(ancf.AncfError) as caught:
            ancf.run(path)
        assert caught.value.code == 2 and caught.value.out_dir is None
    assert os.listdir(temp) == []
    # a run that wrote its outputs keeps them
    result = ancf.run(SEMICIRCLE, set={"solver.steps": 4})
    assert os.path.dirname(result["out_dir"]) == str(temp)
    assert os.path.exists(os.path.join(result["out_dir"], "summary.json"))
