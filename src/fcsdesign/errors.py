"""Exceptions of fcsdesign. Every one is a ``ValueError`` so callers can catch broadly.

Messages say where, what was received and what was expected, e.g.
``aircraft_data/x.yaml: derivatives.Cm_q = 4.1; expected < 0 (pitch damping)``.
"""

from __future__ import annotations


class FcsError(ValueError):
    """Base class of every fcsdesign error."""


class DataError(FcsError):
    """A malformed or non-physical aircraft data file.

    The message reads ``<path>: <key> = <received>; expected <expected>``.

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
    """

    def __init__(self, path: object, key: str, received: object, expected: str) -> None:
        self.path = str(path)
        self.key = key
        self.received = received
        self.expected = expected
        where = f"{self.path}: {key}" if key else self.path
        super().__init__(f"{where} = {received!r}; expected {expected}")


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
