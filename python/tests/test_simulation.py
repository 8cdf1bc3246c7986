"""ancf.Simulation: the stepping interface (ancf_sim_*)."""
import subprocess
import sys

import numpy as np
import pytest

import ancf
from conftest import case_path, child_env

PENDULUM = case_path("cases", "benchmarks", "flexible_pendulum.yaml")
SEMICIRCLE = case_path("cases", "paper", "semicircle_beam.yaml")


@pytest.fixture(scope="module")
def pendulum_run(tmp_path_factory):
    """The pendulum run in one call, the reference of the stepped ones."""
    return ancf.run(PENDULUM, out_dir=tmp_path_factory.mktemp("pendulum"))


def final_tip(run):
    return np.array([run["probes"]["tip." + c][-1] for c in "xyz"])


def test_stepping_ends_where_run_ends(pendulum_run):
    """Advancing in pieces and single steps reaches the same final state as
    ancf.run, to probes.csv's printed precision (12 significant digits)."""
    with ancf.Simulation(PENDULUM) as sim:
        assert sim.solver == "generalized_alpha" and sim.is_dynamic
        sim.init()
        assert sim.t == 0.0 and not sim.finished
        for _ in range(3):
            sim.step()
        assert sim.steps == 3
        for t in (0.25, 0.5, 0.75):
            sim.advance(t)
            assert sim.t >= t - 1e-12
        sim.finish()
        assert sim.finished
        assert sim.t == pytest.approx(1.0)
        tip = sim.probes["tip"]
    np.testing.assert_allclose(tip[:3], final_tip(pendulum_run),
                               rtol=1e-11, atol=1e-12)


def test_state_accessors_are_consistent():
    with ancf.Simulation(PENDULUM) as sim:
        sizes = sim.sizes
        assert sizes["nodes"] == 9 and sizes["elements"] == 8
        assert sizes["coordinates"] == 6 * 9
        assert sizes["multipliers"] == 3          # the spherical pin
        assert sim.node_offset(8) == (48, 6)
        with pytest.raises(IndexError):
            sim.node_offset(9)
        sim.advance(0.1)
        q, v = sim.q, sim.v
        assert q.shape == v.shape == (54,)
        offset, _ = sim.node_offset(8)
        np.testing.assert_allclose(q[offset:offset + 3], sim.probes["tip"][:3],
                                   rtol=1e-12, atol=1e-12)
        assert sim.multipliers.shape == (3,)
        energies = sim.energies
        assert energies["total"] == pytest.approx(
            energies["kinetic"] + energies["strain"] + energies["gravity"])
        assert sim.timings["newton_iterations"] > 0


def test_zero_user_force_changes_nothing():
    calls = []

    def zero(t, q, v):
        calls.append(t)
        return np.zeros_like(q)

    with ancf.Simulation(PENDULUM) as plain:
        plain.advance(0.2)
        q_plain = plain.q
    with ancf.Simulation(PENDULUM) as forced:
        forced.add_force(zero)
        forced.advance(0.2)
        q_forced = forced.q
    assert calls
    np.testing.assert_allclose(q_forced, q_plain, rtol=1e-12, atol=1e-14)


def test_user_force_acts():
    """An upward force on the free end (with its zero Jacobian block) keeps
    the tip higher than gravity alone would."""
    with ancf.Simulation(PENDULUM) as sim:
        offset, count = sim.node_offset(8)

        def lift(t, q, v):
            Q = np.zeros_like(q)
            Q[offset + 2] = 0.5                     # N along +z
            return Q, {8: np.zeros((count, count))}
        sim.add_force(lift)
        sim.advance(0.2)
        lifted = sim.probes["tip"][2]
    with ancf.Simulation(PENDULUM) as sim:
        sim.advance(0.2)
        assert lifted > sim.probes["tip"][2]


def test_step_callback_stops_and_exceptions_propagate():
    seen = []

    def stop_at(step, t, q, v):
        seen.append((step, t))
        return t >= 0.1 - 1e-12

    with ancf.Simulation(PENDULUM) as sim:
        sim.on_step(stop_at)
        sim.finish()
        assert sim.finished
        assert sim.t == pytest.approx(0.1)
        assert seen[-1][1] == pytest.approx(0.1)

    def broken(t, q, v):
        raise ZeroDivisionError("from the user force")

    with ancf.Simulation(PENDULUM) as sim:
        sim.add_force(broken)
        with pytest.raises(ZeroDivisionError, match="from the user force"):
            sim.advance(0.01)


def test_wrong_force_shape_is_reported():
    with ancf.Simulation(PENDULUM) as sim:
        sim.add_force(lambda t, q, v: np.zeros(3))
        with pytest.raises(ValueError, match="expected \\(54,\\)"):
            sim.step()


def test_static_case_from_text_and_output(tmp_path):
    """A case given as text, with an override, writing its outputs."""
    with open(SEMICIRCLE) as f:
        text = f.read()
    with ancf.Simulation(text=text, name="semicircle.yaml",
                         set={"solver.steps": 4}) as sim:
        assert sim.solver == "static" and not sim.is_dynamic
        sim.output(tmp_path)
        sim.advance(0.5)
        assert sim.t == pytest.approx(0.5) and sim.steps == 2
        sim.finish()
        assert sim.t == pytest.approx(1.0)
        tip = sim.probes["tip"]
    written = ancf.read_results(tmp_path)
    assert written["summary"]["status"] == "ok"
    assert tip[3] == pytest.approx(written["probes"]["tip.ux"][-1], rel=1e-11)


def test_overrides_of_a_file():
    with ancf.Simulation(SEMICIRCLE, set={"solver.steps": 5}) as sim:
        sim.step()
        assert sim.t == pytest.approx(0.2)


def test_bad_text_raises_with_position():
    with pytest.raises(ancf.AncfError) as caught:
        ancf.Simulation(text="case: bad\nunits: [SI\n", name="inline.yaml")
    assert caught.value.code == 2
    assert "inline.yaml:" in str(caught.value)


def test_closed_simulation_refuses_calls():
    sim = ancf.Simulation(SEMICIRCLE)
    sim.close()
    with pytest.raises(ValueError, match="closed"):
        sim.step()


CLOSE_IN_CALLBACK = """
import ancf, sys
sim = ancf.Simulation(sys.argv[1])
sim.on_step(lambda step, t, q, v: sim.close())
for call in (sim.init, lambda: sim.advance(0.1)):
    try:
        call()
        print("returned")
    except RuntimeError as e:
        print("RuntimeError", e)
    except Exception as e:
        print(type(e).__name__, e)
sim.close()
print("closed")
"""


def test_close_inside_a_callback_is_refused():
    """close() from a step callback would free the simulation while its
    solver thread is inside the callback (a crash or a hang at exit): it
    raises RuntimeError like every other call there, the run goes on being
    usable and closes normally afterwards. In a child process, so that a
    crash or a hang fails this test only."""
    done = subprocess.run([sys.executable, "-c", CLOSE_IN_CALLBACK, PENDULUM],
                          env=child_env(), capture_output=True, text=True,
                          timeout=120)
    assert done.returncode == 0, (done.returncode, done.stdout, done.stderr)
    lines = done.stdout.splitlines()
    assert lines[0].startswith("RuntimeError") and "close" in lines[0], lines
    assert lines[-1] == "closed", lines
    assert "Simulation is closed" not in done.stdout


def test_embedded_null_bytes_are_refused():
    """C would read a string only up to its null byte (another file, another
    body): ValueError, as Python's open() raises."""
    with pytest.raises(ValueError, match="embedded null byte"):
        ancf.Simulation(PENDULUM + "\0junk")
    with pytest.raises(ValueError, match="embedded null byte"):
        ancf.Simulation(PENDULUM, set=["solver.t_end=0.1\0junk"])
    with pytest.raises(ValueError, match="embedded null byte"):
        ancf.Simulation(text="case: x\n", name="a\0b")
    with ancf.Simulation(case_path("cases", "mechanisms",
                                   "flexible_arm.yaml")) as sim:
        with pytest.raises(ValueError, match="embedded null byte"):
            sim.add_torque("hub\0x", lambda t, q, v: [0, 0, 0])
        with pytest.raises(ValueError, match="embedded null byte"):
            sim.output("out\0x")
