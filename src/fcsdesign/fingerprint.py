"""Content fingerprints: one SHA-256 for a value built of numbers, strings, arrays and
dataclasses, equal for equal content in any process.

:func:`fingerprint` walks the value and hashes a tagged, length-prefixed encoding of it:
scalars by type and exact ``repr`` (a float's ``repr`` round-trips), NumPy arrays by dtype,
shape and bytes, sequences and mappings in their order, sets sorted, dataclasses by class and
fields, functions by module and qualified name, ``functools.partial`` calls and bound methods
by their function and arguments. Unlike ``pickle`` it does not depend on object
identity or on the order a set of strings happens to take in one process (string hashing is
salted per process), so it can key a cache kept between runs
(:mod:`fcsdesign.report.cache`). A value it cannot encode raises :class:`Unfingerprintable`:
the caller then does the work without the cache, never with a wrong key.
"""

from __future__ import annotations

import dataclasses
import enum
import functools
import hashlib
import struct
from pathlib import PurePath
from typing import Any

import numpy as np


class Unfingerprintable(TypeError):
    """A value :func:`fingerprint` has no canonical encoding for."""


def fingerprint(value: Any) -> str:
    """The SHA-256 (hex) of ``value``'s canonical encoding; :class:`Unfingerprintable` for a
    value outside the types listed in the module docstring."""
    h = hashlib.sha256()
    _feed(h, value, 0)
    return h.hexdigest()


def _tag(h: Any, tag: bytes, payload: bytes = b"") -> None:
    h.update(tag + struct.pack("<Q", len(payload)) + payload)


def _feed(h: Any, x: Any, depth: int) -> None:  # noqa: C901 - one branch per kind of value
    if depth > 64:
        raise Unfingerprintable("value nested deeper than 64 levels (a cycle?)")
    d = depth + 1
    if isinstance(x, str):
        _tag(h, b"u", x.encode("utf-8", "surrogatepass"))
    elif x is None or isinstance(x, (bool, int, float, complex)):
        _tag(h, type(x).__name__.encode()[:8].ljust(8), repr(x).encode())
    elif isinstance(x, np.generic) and x.dtype != object:
        _tag(h, b"g", x.dtype.str.encode() + x.tobytes())
    elif isinstance(x, bytes):
        _tag(h, b"b", x)
    elif isinstance(x, np.ndarray):
        if x.dtype == object:
            _tag(h, b"O", repr(x.shape).encode())
            for v in x.ravel():
                _feed(h, v, d)
        else:
            _tag(h, b"a", f"{x.dtype.str}{x.shape}".encode())
            _tag(h, b"A", np.ascontiguousarray(x).tobytes())
    elif isinstance(x, enum.Enum):
        _tag(h, b"e", f"{type(x).__module__}.{type(x).__qualname__}.{x.name}".encode())
    elif isinstance(x, PurePath):
        _tag(h, b"p", str(x).encode())
    elif dataclasses.is_dataclass(x) and not isinstance(x, type):
        fields = dataclasses.fields(x)
        _tag(h, b"D", f"{type(x).__module__}.{type(x).__qualname__}/{len(fields)}".encode())
        for f in fields:
            _tag(h, b"f", f.name.encode())
            _feed(h, getattr(x, f.name), d)
    elif isinstance(x, (tuple, list)):
        _tag(h, b"t" if isinstance(x, tuple) else b"l", str(len(x)).encode())
        for v in x:
            _feed(h, v, d)
    elif isinstance(x, dict):
        _tag(h, b"m", str(len(x)).encode())
        for k, v in x.items():
            _feed(h, k, d)
            _feed(h, v, d)
    elif isinstance(x, (set, frozenset)):
        _tag(h, b"s", "\n".join(sorted(fingerprint(v) for v in x)).encode())
    elif isinstance(x, functools.partial):  # a deferred call: the function and its arguments
        _tag(h, b"P")
        for part in (x.func, x.args, x.keywords):
            _feed(h, part, d)
    elif hasattr(x, "__self__") and hasattr(x, "__func__"):  # a bound method
        _tag(h, b"M", x.__func__.__qualname__.encode())
        _feed(h, x.__self__, d)
    elif callable(x) and hasattr(x, "__qualname__") and "<locals>" not in x.__qualname__ \
            and "<lambda>" not in x.__qualname__:
        _tag(h, b"F", f"{x.__module__}.{x.__qualname__}".encode())
    else:
        raise Unfingerprintable(f"no canonical encoding for a {type(x).__qualname__}")


__all__ = ["Unfingerprintable", "fingerprint"]
