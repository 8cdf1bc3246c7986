"""Test set-up: the package of this source tree, the repository's cases.

The tests import python/ancf (not an installed copy) and find libancf.so
through ANCF_LIBRARY, which the ctest test `python` sets to the build's
shared library (tests/CMakeLists.txt).
"""
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
REPO = os.path.dirname(os.path.dirname(HERE))
sys.path.insert(0, os.path.dirname(HERE))


def case_path(*parts):
    """A file of the repository, by its path from the root."""
    return os.path.join(REPO, *parts)


def child_env(**extra):
    """The environment of a child python3 that imports this tree's ancf."""
    import os as _os
    return dict(_os.environ, PYTHONPATH=_os.path.dirname(HERE), **extra)
