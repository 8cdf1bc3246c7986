"""ancf.kinds: the names a case file may use, from the engine's registries
(ancf_kinds in include/ancf/ancf.h; the same as `ancf kinds`)."""
from ._common import AncfError
from ._lib import ffi, lib

_SIZE = 4096


def _names(category):
    buf = ffi.new("char[]", _SIZE)
    rc = lib.ancf_kinds(ffi.NULL if category is None else category.encode(),
                        buf, _SIZE)
    text = ffi.string(buf).decode()
    if rc != 0:
        raise AncfError(text, rc)
    return [n.strip() for n in text.split(",") if n.strip()]


def kinds(category=None):
    """The names of one category of kinds a case may use, as a list, e.g.
    kinds("joint") -> ["spherical", "hinge", ...], from the registries of
    the library that is loaded; categories: "element", "body", "joint",
    "load", "force_element", "friction", "contact_primitive", "solver",
    "probe". Without a category: {category: [names]} of all of them.
    An unknown category raises AncfError (status 2) listing the known."""
    if category is not None:
        return _names(category)
    return {c: _names(c) for c in _names(None)}
