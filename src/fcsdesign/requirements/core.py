"""The result types of the requirement engine, and Level evaluation against per-Level bounds.

Two results with different jobs:

* :class:`LevelResult` — one MIL-F-8785C requirement at one flight condition: the measured
  value, the per-Level bounds and the Level attained (MIL-F-8785C §1.5, §3.1.10);
* :class:`CheckResult` — one requirement of a *design* checked: the value, its limit, pass or
  fail, and the normalised margin (0 on the boundary, > 0 inside) that tuning works on.

A design requirement is anything implementing :class:`Requirement`:
``checks(design, closed_loop) -> Sequence[CheckResult]``.

Level evaluation:

A requirement gives, for each Level 1, 2, 3, an interval the measured value must lie in (the
tables' "min"/"max"; ``None`` means no bound). The Level attained is the first Level whose
interval holds the value, else 4 (worse than Level 3). Intervals are nested (Level 1 inside
Level 2 inside Level 3) in every table of the specification, so the Level of a condition is the
worst Level over its requirements.

Boundaries: a value within ``tol`` of a boundary is judged as meeting it (whether the printed
wording is "at least" or "greater than") and the result is flagged ``on_boundary``, so a
rounding difference never flips a result silently. The tolerance is ``REL_TOL`` of the bound's
magnitude (0.5 %, about the reading accuracy of the figure-read values) plus ``ABS_TOL``.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from typing import Any, Protocol, runtime_checkable

from fcsdesign.errors import RequirementError
from fcsdesign.jsonnum import json_number

REL_TOL = 5e-3  #: relative width of the "on boundary" band
ABS_TOL = 1e-9  #: absolute width of the "on boundary" band (for bounds at zero)
LEVELS = (1, 2, 3)
WORSE_THAN_3 = 4


@dataclass(frozen=True)
class Interval:
    """Bounds at one Level: ``lo <= value <= hi`` (``<``/``>`` when strict). None = unbounded."""

    lo: float | None = None
    hi: float | None = None
    lo_strict: bool = False
    hi_strict: bool = False
    info: Mapping[str, Any] = field(default_factory=dict)  # supporting numbers (shown in bounds)

    def tolerance(self, bound: float) -> float:
        return REL_TOL * abs(bound) + ABS_TOL if math.isfinite(bound) else 0.0

    def check(self, x: float) -> tuple[bool, bool, float]:
        """(inside, on_boundary, margin): margin > 0 inside (distance to the nearest edge)."""
        margins: list[float] = []
        on_edge = False
        inside = True
        if self.lo is not None:
            d = x - self.lo
            on_edge |= abs(d) <= self.tolerance(self.lo)
            inside &= d > 0 or (d == 0 and not self.lo_strict) or abs(d) <= self.tolerance(self.lo)
            margins.append(d)
        if self.hi is not None:
            d = self.hi - x
            on_edge |= abs(d) <= self.tolerance(self.hi)
            inside &= d > 0 or (d == 0 and not self.hi_strict) or abs(d) <= self.tolerance(self.hi)
            margins.append(d)
        margin = min(margins) if margins else math.inf
        return inside, on_edge, margin

    def describe(self, units: str = "") -> str:
        u = f" {units}" if units else ""
        parts = []
        if self.lo is not None and math.isinf(self.lo):
            return "none allowed"
        if self.lo is not None:
            parts.append(f"{'>' if self.lo_strict else '>='} {self.lo:.4g}{u}")
        if self.hi is not None:
            parts.append(f"{'<' if self.hi_strict else '<='} {self.hi:.4g}{u}")
        return " and ".join(parts) if parts else "no bound"

    def to_dict(self) -> dict[str, Any]:
        d: dict[str, Any] = {"min": json_number(self.lo), "max": json_number(self.hi)}
        if self.lo_strict:
            d["min_strict"] = True
        if self.hi_strict:
            d["max_strict"] = True
        for k, v in self.info.items():
            d[k] = json_number(v) if isinstance(v, float) else v
        return d


@dataclass(frozen=True)
class LevelOutcome:
    """The Level a value attains, its margin and whether it sits on a boundary."""

    level: int
    margin: float | None  # distance to the edge of the attained Level's region (<0 at Level 4)
    on_boundary: bool


def attained_level(value: float, bounds: Mapping[int, Interval]) -> LevelOutcome:
    """Level 1, 2, 3 (first Level whose interval holds ``value``) or 4 (worse than Level 3)."""
    if value is None or not math.isfinite(float(value)):
        raise RequirementError(f"requirement value = {value!r}; expected a finite number")
    missing = [lv for lv in LEVELS if lv not in bounds]
    if missing:
        raise RequirementError(f"bounds lack Level(s) {missing}; expected Levels 1, 2 and 3")
    on_any = False
    for lv in LEVELS:
        inside, on_edge, margin = bounds[lv].check(float(value))
        on_any |= on_edge
        if inside:
            return LevelOutcome(lv, None if math.isinf(margin) else margin, on_any)
    _, on_edge, margin = bounds[3].check(float(value))
    return LevelOutcome(WORSE_THAN_3, margin, on_any or on_edge)


@dataclass(frozen=True)
class LevelResult:
    """One MIL-F-8785C requirement evaluated at one flight condition: the Level it attains.

    ``level`` is 1, 2, 3, 4 (worse than Level 3) or None (does not apply, or not computable:
    ``note`` says which and why). ``applies`` is False only when the requirement does not apply.
    """

    id: str
    clause: str
    source: str
    mode: str | None
    value: float | None
    units: str
    level: int | None
    applies: bool
    bounds: Mapping[int, Interval]
    note: str = ""
    margin: float | None = None
    on_boundary: bool = False
    confidence: str = "primary"
    inputs: Mapping[str, float | str | None] = field(default_factory=dict)

    @classmethod
    def evaluate(
        cls, id: str, clause: str, source: str, mode: str | None, value: float, units: str,
        bounds: Mapping[int, Interval], note: str = "", confidence: str = "primary",
        inputs: Mapping[str, float | str | None] | None = None,
    ) -> LevelResult:
        out = attained_level(value, bounds)
        if out.on_boundary:
            note = (note + "; " if note else "") + "on a boundary (within 0.5 %): judged as met"
        return cls(id, clause, source, mode, float(value), units, out.level, True, bounds, note,
                   out.margin, out.on_boundary, confidence, dict(inputs or {}))

    @classmethod
    def fixed(
        cls, id: str, clause: str, source: str, mode: str | None, level: int, units: str,
        bounds: Mapping[int, Interval], note: str, value: float | None = None,
        confidence: str = "primary", inputs: Mapping[str, float | str | None] | None = None,
    ) -> LevelResult:
        """A result whose Level follows from a condition rather than a value (e.g. stable)."""
        return cls(id, clause, source, mode, value, units, level, True, bounds, note, None,
                   False, confidence, dict(inputs or {}))

    @classmethod
    def not_applicable(
        cls, id: str, clause: str, source: str, mode: str | None, units: str, why: str,
        bounds: Mapping[int, Interval] | None = None, value: float | None = None,
        confidence: str = "primary",
    ) -> LevelResult:
        return cls(id, clause, source, mode, value, units, None, False, bounds or {},
                   f"does not apply: {why}", None, False, confidence, {})

    @classmethod
    def not_computable(
        cls, id: str, clause: str, source: str, mode: str | None, units: str, why: str,
        bounds: Mapping[int, Interval] | None = None, confidence: str = "primary",
    ) -> LevelResult:
        return cls(id, clause, source, mode, None, units, None, True, bounds or {},
                   f"not computable: {why}", None, False, confidence, {})

    def bound_text(self, level: int | None = None) -> str:
        """The bound of ``level`` (default: the Level-1 bound) as text."""
        lv = level or 1
        iv = self.bounds.get(lv)
        return iv.describe(self.units) if iv is not None else "-"

    def to_dict(self) -> dict[str, Any]:
        bounds = {f"level_{lv}": iv.to_dict() for lv, iv in sorted(self.bounds.items())}
        return {
            "id": self.id,
            "clause": self.clause,
            "source": self.source,
            "mode": self.mode,
            "value": json_number(self.value),
            "units": self.units,
            "level": self.level,
            "applies": self.applies,
            "bounds": bounds,
            "note": self.note,
            "margin": json_number(self.margin),
            "on_boundary": self.on_boundary,
            "confidence": self.confidence,
            "inputs": {k: (json_number(v) if isinstance(v, (int, float)) and not isinstance(v, bool)
                           else v) for k, v in self.inputs.items()},
        }


def worst_level(checks: tuple[LevelResult, ...] | list[LevelResult]) -> int | None:
    """Worst Level over the applicable, evaluated requirements (None if there are none)."""
    levels = [c.level for c in checks if c.applies and c.level is not None]
    return max(levels) if levels else None


# --------------------------------------------------------------------------- design checks


def fmt_value(x: float | None, unit: str) -> str:
    """A value in a check message: 2 decimals and the unit, "inf", or "n/a"."""
    if x is None:
        return "n/a"
    if math.isinf(x):
        return "inf"
    return f"{x:.2f} {unit}".strip()


@dataclass(frozen=True)
class CheckResult:
    """One requirement of a design checked: measured ``value`` against its ``limit``.

    ``margin`` is the normalised distance to the boundary, 0 on it and > 0 inside (e.g.
    (GM − 6 dB)/6 dB); None when the check has no continuous measure (a verdict only). The
    tuner drives every hard margin positive; the report and ``check --json`` show the rest.
    """

    requirement: str
    loop: str | None
    value: float | None
    limit: float | None
    passed: bool
    message: str
    source: str = ""
    margin: float | None = None

    @classmethod
    def at_least(cls, requirement: str, loop: str | None, value: float | None, limit: float,
                 message: str, source: str = "", scale: float | None = None) -> CheckResult:
        """``value >= limit`` passes (None fails); margin (value − limit)/scale, scale |limit|
        by default (1 for a zero limit)."""
        return cls._bounded(requirement, loop, value, limit, message, source, scale, +1)

    @classmethod
    def at_most(cls, requirement: str, loop: str | None, value: float | None, limit: float,
                message: str, source: str = "", scale: float | None = None) -> CheckResult:
        """``value <= limit`` passes (None fails); margin (limit − value)/scale."""
        return cls._bounded(requirement, loop, value, limit, message, source, scale, -1)

    @classmethod
    def _bounded(cls, requirement, loop, value, limit, message, source, scale, sense):
        if value is None or math.isnan(value):
            return cls(requirement, loop, value, limit, False, message, source, None)
        passed = value >= limit if sense > 0 else value <= limit
        s = scale if scale is not None else (abs(limit) if limit else 1.0)
        margin = sense * (value - limit) / s if math.isfinite(value) else sense * math.copysign(
            math.inf, value)
        return cls(requirement, loop, value, limit, passed, message, source, float(margin))

    @classmethod
    def failed(cls, requirement: str, loop: str | None, message: str,
               source: str = "") -> CheckResult:
        """A check that fails without a value (unstable, not computable, missing)."""
        return cls(requirement, loop, None, None, False, message, source, None)

    def to_dict(self) -> dict[str, Any]:
        """JSON-safe dict (the ``check --json`` failure schema; numbers as docs/cli.md says)."""
        return {"requirement": self.requirement, "loop": self.loop,
                "value": json_number(self.value), "limit": json_number(self.limit),
                "message": self.message}


@runtime_checkable
class Requirement(Protocol):
    """What every design requirement implements, the shipped specs and a script's own alike.

    ``closed_loop`` is the evaluation context of the design
    (:class:`fcsdesign.design.evaluate.ClosedLoop`): the closed-loop system and, computed once
    and shared, its loop margins, demonstrations, modes and flying-qualities evaluations.
    """

    def checks(self, design: Any, closed_loop: Any) -> Sequence[CheckResult]:
        """The rows of this requirement for ``design``."""
        ...
