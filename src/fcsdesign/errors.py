"""Exceptions of fcsdesign. Every one is a ``ValueError`` so callers can catch broadly.

Messages say where, what was received and what was expected, e.g.
``aircraft_data/x.yaml: derivatives.Cm_q = 4.1; expected < 0 (pitch damping)``.
"""

from __future__ import annotations


class FcsError(ValueError):
    """Base class of every fcsdesign error."""


class DataError(FcsError):
    """A malformed or non-physical aircraft data file.

    One problem reads ``<path>: <key> = <received>; expected <expected>``. The loader reports
    every problem of a file at once: ``more`` holds the others as (key, received, expected)
    triples, and the message numbers them all. ``problems`` lists every triple, the first one
    included.

    Parameters
    ----------
    path : object
        The data file (any path-like; kept as ``str``).
    key : str
        The dotted key in the file (``conditions.cruise.longitudinal.Cm_q``), or "" for the
        whole file.
    received : object
        The value found.
    expected : str
        What was expected, in words (``"< 0 (pitch damping)"``).
    more : tuple of (str, object, str)
        Further problems of the same file, as (key, received, expected).
    """

    def __init__(self, path: object, key: str, received: object, expected: str, *,
                 more: tuple[tuple[str, object, str], ...] = ()) -> None:
        self.path = str(path)
        self.key = key
        self.received = received
        self.expected = expected
        self.problems = ((key, received, expected), *more)
        if not more:
            where = f"{self.path}: {key}" if key else self.path
            super().__init__(f"{where} = {received!r}; expected {expected}")
            return
        items = "; ".join(f"({i}) {k or '<top level>'} = {r!r}; expected {e}"
                          for i, (k, r, e) in enumerate(self.problems, 1))
        super().__init__(f"{self.path}: {len(self.problems)} problems: {items}")


class DesignError(FcsError):
    """An ill-posed controller design or interconnection."""


class RequirementError(FcsError):
    """A requirement that cannot be evaluated as asked."""


def finite(value: object, what: str) -> float:
    """``value`` as a finite float, else a DesignError naming ``what``."""
    try:
        x = float(value)  # type: ignore[arg-type]
    except (TypeError, ValueError):
        raise DesignError(f"{what} = {value!r}; expected a real number") from None
    if x != x or x in (float("inf"), float("-inf")):
        raise DesignError(f"{what} = {value!r}; expected a finite real number")
    return x


def positive(value: object, what: str, meaning: str) -> float:
    """``value`` as a finite float > 0, else a DesignError naming ``what`` and ``meaning``."""
    x = finite(value, what)
    if x <= 0.0:
        raise DesignError(f"{what} = {value!r}; expected > 0 ({meaning})")
    return x


def non_negative(value: object, what: str, meaning: str) -> float:
    """``value`` as a finite float >= 0, else a DesignError naming ``what`` and ``meaning``."""
    x = finite(value, what)
    if x < 0.0:
        raise DesignError(f"{what} = {value!r}; expected >= 0 ({meaning})")
    return x


def with_context(exc: FcsError, where: str, path: str = "") -> FcsError:
    """``exc`` with ``where`` (e.g. ``file, condition 'cruise'``) prefixed to its message, same
    class and attributes; unchanged when the message already names ``where`` (or starts with
    the file ``path``)."""
    text = str(exc)
    if not where or where in text or (path and text.startswith(path)):
        return exc
    new = type(exc).__new__(type(exc))
    new.__dict__.update(exc.__dict__)
    Exception.__init__(new, f"{where}: {text}")
    return new


def message(exc: BaseException) -> str:
    """An error as a user reads it: an fcsdesign error's own message (it names the file, the
    key and what was expected), any other exception prefixed with its type."""
    return str(exc) if isinstance(exc, FcsError) else f"{type(exc).__name__}: {exc}"
