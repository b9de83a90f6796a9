"""Content fingerprints: one SHA-256 for a value built of numbers, strings, arrays and
dataclasses, equal for equal content in any process.

:func:`fingerprint` walks the value and hashes a tagged, length-prefixed encoding of it:
scalars of the built-in types by type and exact ``repr`` (a float's ``repr`` round-trips),
NumPy arrays and scalars by dtype, shape and bytes, sequences and mappings (and named tuples)
by type and items in their order, sets sorted, enums by member, dataclasses by class and
fields, ``functools.partial`` calls and bound methods by their function and arguments,
module-level functions by module, name and source file, dataclasses and classes by name (the
files defining the functions and classes met are collected in ``sources``, for the caller to
hash). Unlike ``pickle`` it does not depend on object
identity or on the order a set of strings happens to take in one process (string hashing is
salted per process), so it can key a cache kept between runs
(:mod:`fcsdesign.report.cache`). A value it cannot encode raises :class:`Unfingerprintable`:
the caller then does the work without the cache. Subclasses of the built-in types (a masked
array, a ``defaultdict``, a float with its own ``repr``), lambdas, closures and wrapped
functions are refused rather than encoded by what they share with their base.
"""

from __future__ import annotations

import dataclasses
import enum
import functools
import hashlib
import struct
import sys
import types
from pathlib import PurePath
from typing import Any

import numpy as np


class Unfingerprintable(TypeError):
    """A value :func:`fingerprint` has no canonical encoding for."""


def fingerprint(value: Any, sources: set[str] | None = None) -> str:
    """The SHA-256 (hex) of ``value``'s canonical encoding; :class:`Unfingerprintable` for a
    value outside the types listed in the module docstring. The source file of every Python
    function met on the way is added to ``sources`` (the caller may hash those files: a
    function is encoded by its name, not its code)."""
    h = hashlib.sha256()
    _feed(h, value, 0, sources if sources is not None else set())
    return h.hexdigest()


def _tag(h: Any, tag: bytes, payload: bytes = b"") -> None:
    h.update(tag + struct.pack("<Q", len(payload)) + payload)


def _name(t: type) -> bytes:
    return f"{t.__module__}.{t.__qualname__}".encode()


def _add_module_file(t: type, sources: set[str]) -> None:
    f = getattr(sys.modules.get(t.__module__), "__file__", None)
    if f:
        sources.add(f)


_SCALARS = (type(None), bool, int, float, complex)
_CONTAINERS = {tuple: b"t", list: b"l", dict: b"m", set: b"s", frozenset: b"s"}


def _feed(h: Any, x: Any, depth: int, sources: set[str]) -> None:  # noqa: C901 - one branch per kind of value
    if depth > 64:
        raise Unfingerprintable("value nested deeper than 64 levels (a cycle?)")
    d = depth + 1
    t = type(x)
    if t is str:
        _tag(h, b"u", x.encode("utf-8", "surrogatepass"))
    elif t in _SCALARS:
        _tag(h, t.__name__.encode().ljust(8), repr(x).encode())
    elif isinstance(x, enum.Enum):  # before the scalars: an IntEnum is an int
        _tag(h, b"e", _name(t) + b"." + x.name.encode())
    elif isinstance(x, np.generic) and x.dtype != object and x.dtype.fields is None:
        _tag(h, b"g", x.dtype.str.encode() + x.tobytes())
    elif t is bytes:
        _tag(h, b"b", x)
    elif t is np.ndarray:  # not a subclass: a masked array's mask would be lost
        if x.dtype == object:
            _tag(h, b"O", repr(x.shape).encode())
            for v in x.ravel():
                _feed(h, v, d, sources)
        else:
            _tag(h, b"a", f"{x.dtype.descr}{x.shape}".encode())
            _tag(h, b"A", np.ascontiguousarray(x).tobytes())
    elif isinstance(x, PurePath):
        _tag(h, b"p", _name(t) + b":" + str(x).encode())
    elif dataclasses.is_dataclass(x) and not isinstance(x, type):
        fields = dataclasses.fields(x)
        _add_module_file(t, sources)  # its methods and properties may be drawn from
        _tag(h, b"D", _name(t) + f"/{len(fields)}".encode())
        for f in fields:
            _tag(h, b"f", f.name.encode())
            _feed(h, getattr(x, f.name), d, sources)
    elif isinstance(x, (tuple, list, dict, set, frozenset)):
        base = next(b for b in _CONTAINERS if isinstance(x, b))
        if t is not base and not (base is tuple and hasattr(t, "_fields")):
            raise Unfingerprintable(f"no canonical encoding for a {t.__qualname__} (a "
                                    f"{base.__name__} subclass)")
        _tag(h, _CONTAINERS[base], _name(t) + f"/{len(x)}".encode())
        if base is dict:
            for k, v in x.items():
                _feed(h, k, d, sources)
                _feed(h, v, d, sources)
        elif base in (set, frozenset):
            parts = []
            for v in x:
                sub = hashlib.sha256()
                _feed(sub, v, d, sources)
                parts.append(sub.hexdigest())
            _tag(h, b"S", "\n".join(sorted(parts)).encode())
        else:
            for v in x:
                _feed(h, v, d, sources)
    elif t is functools.partial:  # a deferred call: the function and its arguments
        _tag(h, b"P")
        for part in (x.func, x.args, x.keywords):
            _feed(h, part, d, sources)
    elif t is types.MethodType:  # a bound method: its function and its object
        _tag(h, b"M")
        _feed(h, x.__func__, d, sources)
        _feed(h, x.__self__, d, sources)
    elif t is types.BuiltinFunctionType:  # a C function, or a C method bound to its object
        _tag(h, b"B", f"{x.__module__}.{x.__qualname__}".encode())
        if not isinstance(x.__self__, types.ModuleType | type(None)):
            _feed(h, x.__self__, d, sources)
    elif t is types.FunctionType:
        q = x.__qualname__
        if "<" in q or x.__closure__ or hasattr(x, "__wrapped__"):
            raise Unfingerprintable(f"function {q}: a lambda, a local function, a closure or "
                                    "a wrapper has no canonical encoding")
        code = x.__code__
        sources.add(code.co_filename)
        _tag(h, b"F", f"{x.__module__}.{q}@{code.co_filename}:{code.co_firstlineno}".encode())
        if x.__defaults__ or x.__kwdefaults__:
            _feed(h, (x.__defaults__, x.__kwdefaults__), d, sources)
    elif isinstance(x, type):
        _add_module_file(x, sources)
        _tag(h, b"T", _name(x))
    else:
        raise Unfingerprintable(f"no canonical encoding for a {t.__qualname__}")


__all__ = ["Unfingerprintable", "fingerprint"]
