"""ancf: Python interface of libancf, flexible multibody dynamics with
gradient-deficient ANCF beams and shells described by YAML case files.

    import ancf
    result = ancf.run("cases/paper/semicircle_beam.yaml",
                      set={"parameters.E": 2.1e11})
    result["summary"]["status"], result["probes"]["tip.x"][-1]

    with ancf.Simulation("cases/benchmarks/flexible_pendulum.yaml") as sim:
        sim.advance(0.5)
        sim.probes["tip"]

The library is found through ANCF_LIBRARY, else the path recorded at
installation (ancf/_config.py), else the system's library path
(docs/python.md).
"""
from ._common import AncfError
from ._lib import LIBRARY_PATH, LIBRARY_VERSION
from ._kinds import kinds
from ._run import read_probes_csv, read_results, run
from ._simulation import Simulation

AncfError.__module__ = "ancf"          # as users name it in tracebacks
__version__ = LIBRARY_VERSION
__all__ = ["AncfError", "Simulation", "kinds", "run", "read_results",
           "read_probes_csv", "LIBRARY_PATH", "LIBRARY_VERSION"]
