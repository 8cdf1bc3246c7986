"""ancf: Python interface of libancf, flexible multibody dynamics with
gradient-deficient ANCF beams and shells described by YAML case files.

    import ancf
    result = ancf.run("cases/paper/semicircle_beam.yaml",
                      set={"parameters.E": 2.1e11})
    result["summary"]["status"], result["probes"]["tip.x"][-1]

    with ancf.Simulation("cases/benchmarks/flexible_pendulum.yaml") as sim:
        sim.advance(0.5)
        sim.probes["tip"]

    table = ancf.sweep("cases/paper/semicircle_beam.yaml",       # a study
                       grid={"bodies.0.elements": [8, 16]}, jobs=2)

The library is found through ANCF_LIBRARY, else the path recorded at
installation (ancf/_config.py), else the system's library path
(docs/python.md).
"""
from ._common import AncfError
from ._lib import LIBRARY_PATH, LIBRARY_VERSION
from ._kinds import kinds
from ._run import read_probes_csv, read_results, run
from ._simulation import Simulation


def __getattr__(name):
    """ancf.sweep and ancf.Campaign (ancf/campaign.py), imported when first
    used, so that `python3 -m ancf.campaign` runs the module only once."""
    if name in ("Campaign", "sweep"):
        from . import campaign
        return getattr(campaign, name)
    raise AttributeError("module 'ancf' has no attribute %r" % name)


AncfError.__module__ = "ancf"          # as users name it in tracebacks
__version__ = LIBRARY_VERSION
__all__ = ["AncfError", "Campaign", "Simulation", "kinds", "run",
           "read_results", "read_probes_csv", "sweep", "LIBRARY_PATH",
           "LIBRARY_VERSION"]
