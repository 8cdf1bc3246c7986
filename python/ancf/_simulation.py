"""ancf.Simulation: the stepping interface (ancf_sim_* of include/ancf/ancf.h).

Python callbacks (user forces, the per-step callback) are called by the
library on its solver thread while the Python call into init/advance/step/
finish waits (cffi takes the GIL for them). An exception raised inside a
callback cannot cross the C frames: it is kept, the callback returns
non-zero (which stops the run), and the exception is raised again from the
Python call that was running.

Ctrl-C (SIGINT) during init/advance/step/finish, in the main thread, stops
the run at its last converged step as it stops `ancf run`
(ancf_sim_interrupt; with output(), the files are complete and
summary.json says "interrupted") and raises KeyboardInterrupt from the
call; the run cannot go on after it. The call runs on a helper thread
meanwhile (_common.call_interruptibly), since Python handles signals only
in the main thread, and not while that thread waits inside C.
"""
import os

import numpy as np

from ._common import (AncfError, CStrings, MESSAGE_SIZE, c_string,
                      call_interruptibly, encode_path, message_text,
                      override_strings)
from ._lib import ffi, lib

_SIZES = {
    "coordinates": "ANCF_SIZE_COORDINATES",
    "free": "ANCF_SIZE_FREE",
    "multipliers": "ANCF_SIZE_MULTIPLIERS",
    "nodes": "ANCF_SIZE_NODES",
    "elements": "ANCF_SIZE_ELEMENTS",
    "bodies": "ANCF_SIZE_BODIES",
    "probes": "ANCF_SIZE_PROBES",
    "force_elements": "ANCF_SIZE_FORCE_ELEMENTS",
    "contacts": "ANCF_SIZE_CONTACTS",
}
_ENERGIES = ("kinetic", "strain", "gravity", "total",
             "constraint_position", "constraint_velocity")
_TIMINGS = ("wall_seconds", "newton_iterations", "jacobian_evaluations",
            "residual_evaluations", "factorizations", "failed_steps",
            "assembly_seconds", "factor_seconds", "solve_seconds")


def _copy_doubles(pointer, n):
    """A NumPy copy of the C array pointer[0 .. n): the library reuses it."""
    if n == 0:
        return np.zeros(0)
    return np.frombuffer(ffi.buffer(pointer, 8 * n), dtype=np.float64).copy()


def _doubles_view(pointer, n):
    """A writable NumPy view of the C array pointer[0 .. n)."""
    return np.frombuffer(ffi.buffer(pointer, 8 * n), dtype=np.float64)


class Simulation:
    """One case, stepped from Python.

        with ancf.Simulation("cases/benchmarks/flexible_pendulum.yaml") as sim:
            sim.add_force(lambda t, q, v: np.zeros_like(q))
            sim.on_step(lambda step, t, q, v: t >= 0.5)   # True stops
            sim.init()
            sim.advance(0.25)
            print(sim.t, sim.probes["tip"])
            sim.finish()

    path: a case file, or text: a case's YAML (named name in messages);
    set: overrides as for ancf.run (of a file or a text). add_force,
    add_torque, add_point_force, on_step and output come
    before init(); advance, step and finish call init() first if it was
    not called. Failures raise AncfError (library message, .code status).
    """

    def __init__(self, path=None, text=None, set=None, name=None):
        if (path is None) == (text is None):
            raise ValueError("Simulation: give either path (a case file) or "
                             "text (a case's YAML), not both or neither")
        self._sim = None
        # cffi callback objects: the library holds their C pointers until
        # ancf_sim_free, so they must live as long as the simulation
        self._callbacks = []
        self._pending = None          # an exception raised in a callback
        self._in_callback = False
        self._initialised = False
        self._sim = self._load(path, text, name, override_strings(set))
        self._ncoord = self._size("coordinates")

    # ---- loading and closing ----------------------------------------------

    @staticmethod
    def _load(path, text, name, sets):
        strings = CStrings(sets)
        out = ffi.new("ancf_sim **")
        message = ffi.new("char[]", MESSAGE_SIZE)
        if path is not None:
            status = lib.ancf_sim_load_file(
                encode_path(path), strings.array, strings.count, out,
                message, MESSAGE_SIZE)
        else:
            data = text.encode()
            status = lib.ancf_sim_load_string(
                c_string(name or "<string>"), data, len(data),
                strings.array, strings.count, out, message, MESSAGE_SIZE)
        if status != 0:
            raise AncfError(message_text(message) or "loading failed", status)
        return out[0]

    def close(self):
        """Frees the library's simulation (also on `with` exit and deletion).

        Inside a callback it raises RuntimeError, as every other call does
        there (the run is still inside the callback; raising stops it);
        close the simulation once advance/step/finish returned.
        """
        if self._in_callback:
            raise RuntimeError(
                "Simulation: a callback must not close its simulation (the "
                "run is inside the callback); close it after the call "
                "returns")
        if self._sim is not None:
            lib.ancf_sim_free(self._sim)
            self._sim = None
        self._callbacks = []

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()
        return False

    def __del__(self):
        try:
            self.close()
        except Exception:
            pass

    def _handle(self):
        """The ancf_sim pointer, refused where the library forbids a call."""
        if self._sim is None:
            raise ValueError("Simulation is closed")
        if self._in_callback:
            raise RuntimeError(
                "Simulation: a callback must not call back into its "
                "simulation (use the t, q, v it is given)")
        return self._sim

    def _check(self, status):
        """Raises a callback's exception, or AncfError for a failed call."""
        pending, self._pending = self._pending, None
        if pending is not None:
            raise pending
        if status != 0:
            text = ffi.string(lib.ancf_sim_error(self._sim)).decode(
                errors="replace")
            raise AncfError(text or "ancf_sim call failed (status %d)"
                            % status, status)

    # ---- set-up (before init) ----------------------------------------------

    def add_force(self, fn):
        """Adds a user force fn(t, q, v) -> Q, or -> (Q, blocks).

        t is the time (the load factor in statics), q and v copies of the
        coordinates and velocities (v = 0 in statics); Q is an array of
        ncoord generalized forces. blocks, optional, is a dict
        {node: count x count array} of dQ/dq for that node's own
        coordinates (count from node_offset); it only speeds up Newton
        (coupling between nodes is left out of the iteration matrix, the
        residual stays exact). Raising in fn stops the run and the
        exception comes out of the advance/step/finish call.
        """
        callback = ffi.callback("ancf_user_force", self._force_trampoline(fn),
                                error=1)
        self._check(lib.ancf_sim_add_force(self._handle(), callback, ffi.NULL))
        self._callbacks.append(callback)
        return self

    def add_torque(self, body, fn, frame="world"):
        """Adds a torque fn(t, q, v) -> [Tx, Ty, Tz] on the rigid body `body`.

        frame "world": the torque's components on the world's axes; "body":
        on the body's axes a, b, c (it turns with the body). t, q, v as for
        add_force; the library makes the generalized force (1/2 tau x a_i on
        the body's frame) and its derivative. Beams and shells are refused
        (no rotation about a beam's tangent). Before init().
        """
        callback = ffi.callback("ancf_user_vector",
                                self._vector_trampoline(fn), error=1)
        self._check(lib.ancf_sim_add_torque(
            self._handle(), c_string(body), self._frame(frame), callback,
            ffi.NULL))
        self._callbacks.append(callback)
        return self

    def add_point_force(self, body, fn, local=None, element=None, xi=None,
                        frame="world"):
        """Adds a force fn(t, q, v) -> [Fx, Fy, Fz] at a point of `body`.

        The point: local=[X, Y, Z] (a rigid body's body-frame point), or
        element=K and xi=[x] (a beam) / [x, y] (a shell), in [0, 1].
        frame "body" (a rigid body's point only): the force's components on
        the body's axes, turning with it. Before init().
        """
        if (local is None) == (element is None):
            raise ValueError("add_point_force: give local=[X, Y, Z] (a "
                             "rigid body) or element= and xi= (a beam or "
                             "shell), one of the two")
        if local is not None:
            coords, k = list(local), -1
        else:
            coords, k = list(xi if xi is not None else []), int(element)
            if not 1 <= len(coords) <= 2:
                raise ValueError("add_point_force: xi must have 1 (a beam) "
                                 "or 2 (a shell) coordinates in [0, 1]")
        if len(coords) > 3:
            raise ValueError("add_point_force: local must be [X, Y, Z]")
        point = ffi.new("double[3]", [float(c) for c in coords] +
                        [0.0] * (3 - len(coords)))
        callback = ffi.callback("ancf_user_vector",
                                self._vector_trampoline(fn), error=1)
        self._check(lib.ancf_sim_add_point_force(
            self._handle(), c_string(body), k, point, self._frame(frame),
            callback, ffi.NULL))
        self._callbacks.append(callback)
        return self

    @staticmethod
    def _frame(frame):
        frames = {"world": lib.ANCF_FRAME_WORLD, "body": lib.ANCF_FRAME_BODY}
        if frame not in frames:
            raise ValueError("frame must be 'world' or 'body', got %r"
                             % (frame,))
        return frames[frame]

    def _vector_trampoline(self, fn):
        n = self._ncoord

        def write(t, q, v, out):
            vector = np.asarray(fn(t, _copy_doubles(q, n),
                                   _copy_doubles(v, n)), dtype=np.float64)
            if vector.shape != (3,):
                raise ValueError("a torque or point force returned shape "
                                 "%s; expected (3,)" % (vector.shape,))
            for k in range(3):
                out[k] = vector[k]
            return 0

        def vector_callback(user, t, q, v, out):
            return self._guarded(lambda: write(t, q, v, out))
        return vector_callback

    def on_step(self, fn):
        """Calls fn(step, t, q, v) after every converged step; True stops.

        Stopping is not a failure: the call returns and `finished` is True.
        Only one step callback: a later on_step replaces it.
        """
        n = self._ncoord

        def step_callback(user, step, t, q, v):
            return self._guarded(lambda: 1 if fn(
                step, t, _copy_doubles(q, n), _copy_doubles(v, n)) else 0)
        callback = ffi.callback("ancf_step_callback", step_callback, error=1)
        self._check(lib.ancf_sim_set_step_callback(self._handle(), callback,
                                                   ffi.NULL))
        self._callbacks.append(callback)
        return self

    def output(self, directory=None):
        """Writes probes.csv, summary.json, vtk/ into directory while stepping.

        None: the case's output.directory. Default (output never called):
        no files.
        """
        path = encode_path(directory) if directory is not None else ffi.NULL
        self._check(lib.ancf_sim_set_output(self._handle(), path))
        return self

    def _guarded(self, body):
        """Runs a callback body; an exception is kept and stops the run."""
        self._in_callback = True
        try:
            return body()
        except BaseException as e:       # re-raised by _check
            if self._pending is None:
                self._pending = e
            return 1
        finally:
            self._in_callback = False

    def _force_trampoline(self, fn):
        n = self._ncoord

        def write(t, q, v, Q, dQ_dq):
            result = fn(t, _copy_doubles(q, n), _copy_doubles(v, n))
            blocks = None
            if isinstance(result, tuple):
                result, blocks = result
            force = np.asarray(result, dtype=np.float64)
            if force.shape != (n,):
                raise ValueError("user force returned shape %s; expected "
                                 "(%d,), one entry per coordinate"
                                 % (force.shape, n))
            _doubles_view(Q, n)[:] = force
            if blocks and dQ_dq != ffi.NULL:
                for node, block in blocks.items():
                    self._write_block(dQ_dq, node, block)
            return 0

        def force_callback(user, t, q, v, Q, dQ_dq):
            return self._guarded(lambda: write(t, q, v, Q, dQ_dq))
        return force_callback

    def _write_block(self, dQ_dq, node, block):
        """Stores node's count x count block of dQ/dq column-major, as C wants."""
        offset, count = self._node_offset(node)
        block = np.asarray(block, dtype=np.float64)
        if block.shape != (count, count):
            raise ValueError("user force: the block of node %d has shape %s; "
                             "expected (%d, %d)" % (node, block.shape,
                                                    count, count))
        if dQ_dq[node] != ffi.NULL:
            _doubles_view(dQ_dq[node], count * count)[:] = block.ravel(order="F")

    # ---- running ------------------------------------------------------------

    def _call(self, function, *args):
        """function(sim, *args), a stepping call that Ctrl-C interrupts."""
        sim = self._handle()

        status = call_interruptibly(lambda: function(sim, *args),
                                    lambda: lib.ancf_sim_interrupt(sim))
        self._check(status)
        return self

    def init(self):
        """Sets the run up (initial state; an initial static solve if asked)."""
        self._call(lib.ancf_sim_init)
        self._initialised = True
        return self

    def _ensure_initialised(self):
        if not self._initialised:
            self.init()

    def advance(self, t):
        """Steps until time (load factor) t is reached or passed, or the end."""
        self._ensure_initialised()
        self._call(lib.ancf_sim_advance, float(t))
        return self

    def step(self):
        """One converged step (time step or load increment)."""
        self._ensure_initialised()
        self._call(lib.ancf_sim_step)
        return self

    def finish(self):
        """Runs to the end (solver.t_end, or load factor 1)."""
        self._ensure_initialised()
        self._call(lib.ancf_sim_finish)
        return self

    # ---- state ----------------------------------------------------------------

    @property
    def t(self):
        """Time (statics: load factor) of the last converged step."""
        return lib.ancf_sim_time(self._handle())

    @property
    def steps(self):
        return lib.ancf_sim_steps(self._handle())

    @property
    def finished(self):
        """True once the run reached its end or a step callback stopped it."""
        return bool(lib.ancf_sim_finished(self._handle()))

    def _get_vector(self, getter, n):
        out = np.zeros(n)
        if n:
            self._check(getter(self._handle(), ffi.from_buffer("double[]", out), n))
        return out

    @property
    def q(self):
        """Coordinates (a copy), node by node: see node_offset."""
        return self._get_vector(lib.ancf_sim_get_q, self._ncoord)

    @property
    def v(self):
        return self._get_vector(lib.ancf_sim_get_v, self._ncoord)

    @property
    def multipliers(self):
        """The joints' Lagrange multipliers (one per joint row)."""
        return self._get_vector(lib.ancf_sim_get_multipliers,
                                self._size("multipliers"))

    @property
    def probe_names(self):
        sim = self._handle()
        return [ffi.string(lib.ancf_sim_probe_name(sim, i)).decode()
                for i in range(self._size("probes"))]

    @property
    def probes(self):
        """{name: array [x, y, z, ux, uy, uz]}: position and displacement."""
        result = {}
        for i, name in enumerate(self.probe_names):
            out = ffi.new("double[6]")
            self._check(lib.ancf_sim_get_probe(self._handle(), i, out))
            result[name] = np.array(list(out))
        return result

    @property
    def energies(self):
        """kinetic, strain, gravity, total and constraint violations."""
        out = ffi.new("ancf_energies *")
        self._check(lib.ancf_sim_get_energies(self._handle(), out))
        return {name: getattr(out, name) for name in _ENERGIES}

    @property
    def force_elements(self):
        """{name: {force, elongation, rate, power, energy}} of the case's
        force_elements at the current state."""
        sim, result = self._handle(), {}
        for i in range(self._size("force_elements")):
            out = ffi.new("ancf_force_element_info *")
            self._check(lib.ancf_sim_get_force_element(sim, i, out))
            name = ffi.string(lib.ancf_sim_force_element_name(sim, i)).decode()
            result[name] = {k: getattr(out, k) for k in
                            ("force", "elongation", "rate", "power", "energy")}
        return result

    @property
    def contacts(self):
        """{name: {active_points, penetration, normal_force [3],
        friction_force [3], energy, dissipated}} of the case's contact
        pairs at the current state (docs/contact.md)."""
        sim, result = self._handle(), {}
        for i in range(self._size("contacts")):
            out = ffi.new("ancf_contact_info *")
            self._check(lib.ancf_sim_get_contact(sim, i, out))
            name = ffi.string(lib.ancf_sim_contact_name(sim, i)).decode()
            result[name] = {
                "active_points": out.active_points,
                "penetration": out.penetration,
                "normal_force": np.array(list(out.normal_force)),
                "friction_force": np.array(list(out.friction_force)),
                "energy": out.energy, "dissipated": out.dissipated}
        return result

    @property
    def timings(self):
        out = ffi.new("ancf_sim_timings *")
        self._check(lib.ancf_sim_get_timings(self._handle(), out))
        return {name: getattr(out, name) for name in _TIMINGS}

    def _size(self, what):
        return lib.ancf_sim_size(self._handle(), getattr(lib, _SIZES[what]))

    @property
    def sizes(self):
        """{'coordinates', 'free', 'multipliers', 'nodes', 'elements',
        'bodies', 'probes'}: counts of the loaded case."""
        return {what: self._size(what) for what in _SIZES}

    @property
    def solver(self):
        """The solver's name, one of ancf.kinds("solver")."""
        return ffi.string(lib.ancf_sim_solver(self._handle())).decode()

    @property
    def is_dynamic(self):
        """True if t is time (a dynamic solver), False if a load factor."""
        return bool(lib.ancf_sim_is_dynamic(self._handle()))

    def _node_offset(self, k):
        count = ffi.new("int *")
        offset = lib.ancf_sim_node_offset(self._sim, int(k), count)
        if offset < 0:
            raise IndexError("node %d out of range (the case has %d nodes)"
                             % (k, lib.ancf_sim_size(self._sim,
                                                     lib.ANCF_SIZE_NODES)))
        return offset, count[0]

    def node_offset(self, k):
        """(first index in q, count) of node k: 6 beam, 9 shell, 12 rigid."""
        self._handle()
        return self._node_offset(k)
