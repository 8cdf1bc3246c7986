"""What run() and Simulation share: the error type, overrides, messages."""
from ._lib import ffi

#: the size of the buffers the library writes its messages into
MESSAGE_SIZE = 8192


class AncfError(RuntimeError):
    """A failure reported by libancf.

    str(error) is the library's message (what, where in the case file as
    file:line:column, what to try); .code is the status, the exit code the
    `ancf` command would return (1 solve, 2 input, 3 compare, 4 I/O,
    5 memory, 6 internal). .out_dir, when set, names the directory of a run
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
        self._buffers = [ffi.new("char[]", s.encode()) for s in strings]
        self.count = len(self._buffers)
        self.array = ffi.new("const char *[]", self._buffers) if self._buffers \
            else ffi.NULL


def message_text(buffer):
    """The text of a message buffer the library filled (may be empty)."""
    return ffi.string(buffer).decode(errors="replace")


def encode_path(path):
    """A path (str or os.PathLike) as the bytes the C library expects."""
    import os
    return os.fsencode(path)
