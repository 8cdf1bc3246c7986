"""What run() and Simulation share: the error type, overrides, messages."""
import os
import threading

from ._lib import ffi

#: the size of the buffers the library writes its messages into
MESSAGE_SIZE = 8192


class AncfError(RuntimeError):
    """A failure reported by libancf.

    str(error) is the library's message (what, where in the case file as
    file:line:column, what to try); .code is the status, the exit code the
    `ancf` command would return (1 solve, 2 input, 3 out of tolerance: a
    reference table, the stability bounds or stability.require_stable,
    4 I/O, 5 memory, 6 internal). .out_dir, when set, names the directory of a run
    whose outputs hold every converged step before the failure.
    """

    def __init__(self, message, code, out_dir=None):
        super().__init__(message)
        self.code = code
        self.out_dir = out_dir


def override_strings(overrides):
    """--set overrides as "a.b=v" strings, from a dict or a list of strings.

    Floats go through repr so that no digit is lost (2e11 -> "200000000000.0",
    0.1 -> "0.1"); bools become YAML's true/false.
    """
    if overrides is None:
        return []
    if isinstance(overrides, str):
        return [overrides]
    if isinstance(overrides, dict):
        return ["%s=%s" % (key, _value_text(value))
                for key, value in overrides.items()]
    return [str(item) for item in overrides]


def _value_text(value):
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, float):
        return repr(value)
    return str(value)


class CStrings:
    """A const char *[] of Python strings, kept alive as long as this object."""

    def __init__(self, strings):
        self._buffers = [ffi.new("char[]", c_string(s)) for s in strings]
        self.count = len(self._buffers)
        self.array = ffi.new("const char *[]", self._buffers) if self._buffers \
            else ffi.NULL


def message_text(buffer):
    """The text of a message buffer the library filled (may be empty)."""
    return ffi.string(buffer).decode(errors="replace")


def _no_null(data):
    """data (bytes), refused with ValueError if C would read it truncated."""
    if b"\0" in data:
        raise ValueError("embedded null byte")      # as open() says
    return data


def c_string(text):
    """A str as the NUL-terminated bytes of a C string; ValueError
    ("embedded null byte") if it holds one, which C would cut it at."""
    return _no_null(text.encode())


def encode_path(path):
    """A path (str or os.PathLike) as the bytes the C library expects;
    ValueError ("embedded null byte") as open() for a path holding one."""
    return _no_null(os.fsencode(path))


def call_interruptibly(call, interrupt):
    """call() (a library call that releases the GIL), stoppable by Ctrl-C.

    A Python signal handler runs only in the main thread, and only between
    bytecodes: not while that thread waits inside a C call. So from the
    main thread, call() runs on a helper thread while the main thread waits
    for it; an exception raised there while waiting (KeyboardInterrupt from
    SIGINT's default handler) calls interrupt(), which makes the library
    stop at its last converged step, waits for call() to return (further
    Ctrl-C are ignored meanwhile: the run is already stopping) and is
    raised again. From other threads (which receive no signals) call() runs
    directly. Returns call()'s result.
    """
    if threading.current_thread() is not threading.main_thread():
        return call()
    outcome = {}
    # released by the helper once call() returned. Not Thread.join: in
    # Python 3.11 a join interrupted by Ctrl-C can mark a running thread
    # as stopped (the bpo-45274 handling releases its state lock).
    done = threading.Lock()
    done.acquire()

    def body():
        try:
            outcome["result"] = call()
        except BaseException as e:          # raised again in the caller
            outcome["error"] = e
        finally:
            done.release()
    threading.Thread(target=body, name="ancf-call", daemon=True).start()
    try:
        done.acquire()
    except BaseException:
        interrupt()
        while True:
            try:
                done.acquire()
                break
            except KeyboardInterrupt:
                pass
        raise
    if "error" in outcome:
        raise outcome["error"]
    return outcome["result"]
