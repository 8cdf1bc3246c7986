"""ancf.kinds: the registries' names through the C API, the same as the
`ancf kinds` command prints, and an unknown category is a clear error."""
import os
import subprocess

import pytest

import ancf
from conftest import REPO


def test_categories_and_names():
    every = ancf.kinds()
    assert set(every) == {"element", "body", "joint", "load", "force_element",
                          "friction", "contact_primitive", "solver", "probe"}
    assert "revolute" in every["joint"] and "explicit_rk" in every["solver"]
    assert ancf.kinds("joint") == every["joint"]


def test_same_as_the_command():
    exe = os.path.join(os.path.dirname(os.environ.get("ANCF_LIBRARY", "")),
                       "ancf")
    if not os.path.exists(exe):
        exe = os.path.join(REPO, "build", "ancf")
    if not os.path.exists(exe):
        pytest.skip("no ancf executable next to the library")
    out = subprocess.run([exe, "kinds"], capture_output=True, text=True,
                         check=True).stdout
    cli = {c.strip(): [n.strip() for n in names.split(",")]
           for c, names in (line.split(":", 1) for line in out.splitlines())}
    assert cli == ancf.kinds()


def test_unknown_category():
    with pytest.raises(ancf.AncfError) as e:
        ancf.kinds("jiont")
    assert e.value.code == 2 and "joint" in str(e.value)
