"""Finding libancf: a bad ANCF_LIBRARY is an ImportError that says so."""
import os
import subprocess
import sys

import ancf
from conftest import REPO


def import_with(library):
    env = dict(os.environ, ANCF_LIBRARY=library,
               PYTHONPATH=os.path.join(REPO, "python"))
    return subprocess.run([sys.executable, "-c", "import ancf"], env=env,
                          capture_output=True, text=True, timeout=60)


def test_missing_library_is_a_clear_import_error(tmp_path):
    done = import_with(str(tmp_path / "libancf.so"))
    assert done.returncode != 0
    assert "ImportError" in done.stderr and "ANCF_LIBRARY" in done.stderr


def test_loaded_library_is_the_one_asked_for():
    assert ancf.LIBRARY_VERSION.startswith("0.2.")
    if os.environ.get("ANCF_LIBRARY"):
        assert ancf.LIBRARY_PATH == os.environ["ANCF_LIBRARY"]
