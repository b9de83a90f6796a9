"""The result types of the requirement engine, and Level evaluation against per-Level bounds.

Two results with different jobs:

* :class:`LevelResult` — one MIL-F-8785C requirement at one flight condition: the measured
  value, the per-Level bounds and the Level attained (MIL-F-8785C §1.5, §3.1.10);
* :class:`CheckResult` — one requirement of a *design* checked: the value, its limit, pass or
  fail, and the normalised margin (0 on the boundary, > 0 inside) that tuning works on.

A design requirement is anything implementing :class:`Requirement`:
``checks(design, closed_loop) -> Sequence[CheckResult]``.

Level evaluation of one measured value against per-Level bounds (MIL-F-8785C §1.5, §3.1.10):

A requirement gives, for each Level 1, 2, 3, an interval the measured value must lie in (the
tables' "min"/"max"; ``None`` means no bound). The Level attained is the first Level whose
interval holds the value, else 4 (worse than Level 3). Intervals are nested (Level 1 inside
Level 2 inside Level 3) in every table of the specification, so the Level of a condition is the
worst Level over its requirements.

Boundary policy (docs/hq-json.md, "Boundaries"): a value within ``tol`` of a boundary is
flagged ``on_boundary`` and the note says which bound and how it was judged, so a rounding
difference never flips a result silently. The tolerance is ``REL_TOL`` of the bound's
magnitude (0.5 %, about the reading accuracy of the figure-read values) plus ``ABS_TOL``.

* An inclusive bound (the spec's "at least", "not more than", a table's min/max) is met by a
  value within the tolerance band even if it lies just outside (judged as met).
* A strict bound (the spec's "greater than", ``strict: true`` in the data: Table VIII's time
  to double, Fig. 3's "omega_n always greater than 0.6") is met only by a value beyond it: the
  tolerance does not pass it, and a value inside the band but not beyond is judged not met.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from typing import Any, Protocol, runtime_checkable

import numpy as np

from fcsdesign.errors import RequirementError
from fcsdesign.jsonnum import json_number

REL_TOL = 5e-3  #: relative width of the "on boundary" band
ABS_TOL = 1e-9  #: absolute width of the "on boundary" band (for bounds at zero)
LEVELS = (1, 2, 3)
WORSE_THAN_3 = 4


def side_inside(d: Any, tol: Any, strict: bool) -> tuple[Any, Any]:
    """(inside, near) of one edge of an interval: ``d`` is the signed distance to the edge
    (> 0 inside) and ``tol`` the edge's tolerance band; the boundary policy of the module
    docstring. Elementwise on numpy arrays (the batched evaluation) as on floats."""
    near = abs(d) <= tol
    return (d > 0) | (((d == 0) | near) & (not strict)), near


def tolerance(bound: Any) -> Any:
    """The "on boundary" band of a bound: ``REL_TOL |bound| + ABS_TOL`` (0 for an infinite
    bound); elementwise on arrays, a float for a scalar."""
    b = np.asarray(bound, float)
    t = np.where(np.isfinite(b), REL_TOL * np.abs(b) + ABS_TOL, 0.0)
    return float(t) if t.ndim == 0 else t


@dataclass(frozen=True)
class IntervalArray:
    """The bounds of one Level at N points (:class:`Interval` with array edges; None =
    unbounded), judged elementwise by the same rule (:func:`side_inside`)."""

    lo: np.ndarray | None = None
    hi: np.ndarray | None = None
    lo_strict: bool = False
    hi_strict: bool = False

    def judge(self, x: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """(inside, margin) per point, as :meth:`Interval.check` (margin inf: unbounded)."""
        x = np.asarray(x, float)
        inside = np.ones(x.shape, bool)
        margin = np.full(x.shape, np.inf)
        for bound, sense, strict in ((self.lo, 1.0, self.lo_strict),
                                     (self.hi, -1.0, self.hi_strict)):
            if bound is None:
                continue
            b = np.broadcast_to(np.asarray(bound, float), x.shape)
            d = (x - b) if sense > 0 else (b - x)
            ok, _ = side_inside(d, tolerance(b), strict)
            inside &= ok
            margin = np.minimum(margin, d)
        return inside, margin

    def scale(self) -> np.ndarray | float:
        """The size of the boundary (the smaller finite |edge|, floored at 1e-3; 1 without a
        finite edge): the normalisation of :func:`fcsdesign.design.specs.level_margin`."""
        edges = [np.abs(np.asarray(b, float)) for b in (self.lo, self.hi) if b is not None]
        edges = [np.where(np.isfinite(e), e, np.nan) for e in edges]
        if not edges:
            return 1.0
        with np.errstate(invalid="ignore"):
            m = np.fmin.reduce(np.broadcast_arrays(*edges)) if len(edges) > 1 else edges[0]
        return np.where(np.isnan(m), 1.0, np.maximum(m, 1e-3))


def attained_levels(x: np.ndarray, bounds: Mapping[int, IntervalArray]) -> np.ndarray:
    """:func:`attained_level` at N points: the first Level whose interval holds each value,
    else 4 (``x`` finite; the batched evaluation's regular points)."""
    x = np.asarray(x, float)
    level = np.full(x.shape, WORSE_THAN_3, int)
    for lv in sorted(LEVELS, reverse=True):
        inside, _ = bounds[lv].judge(x)
        level = np.where(inside, lv, level)
    return level


@dataclass(frozen=True)
class Interval:
    """Bounds at one Level: ``lo <= value <= hi`` (``<``/``>`` when strict). None = unbounded."""

    lo: float | None = None
    hi: float | None = None
    lo_strict: bool = False
    hi_strict: bool = False
    info: Mapping[str, Any] = field(default_factory=dict)  # supporting numbers (shown in bounds)

    def tolerance(self, bound: float) -> float:
        return tolerance(bound)

    def check(self, x: float) -> tuple[bool, bool, float]:
        """(inside, on_boundary, margin): margin > 0 inside (distance to the nearest edge).

        Inclusive edges accept a value within the tolerance band; strict edges do not.
        """
        inside, on_edge, margin, _ = self.judge(x)
        return inside, on_edge, margin

    def judge(self, x: float) -> tuple[bool, bool, float, str]:
        """As :meth:`check`, plus the text of the edge the value sits on ('' if none)."""
        margins: list[float] = []
        edges: list[str] = []
        inside = True
        sides = []
        if self.lo is not None:
            sides.append((self.lo, x - self.lo, self.lo_strict, ">"))
        if self.hi is not None:
            sides.append((self.hi, self.hi - x, self.hi_strict, "<"))
        for bound, d, strict, sign in sides:
            ok, near = side_inside(d, self.tolerance(bound), strict)
            inside &= bool(ok)
            margins.append(d)
            if near:
                edges.append(f"{sign if strict else sign + '='} {bound:.4g}")
        margin = min(margins) if margins else math.inf
        return inside, bool(edges), margin, " and ".join(edges)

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
    boundary_note: str = ""  # which bound the value sits on and how it was judged


def attained_level(value: float, bounds: Mapping[int, Interval]) -> LevelOutcome:
    """Level 1, 2, 3 (first Level whose interval holds ``value``) or 4 (worse than Level 3)."""
    if value is None or not math.isfinite(float(value)):
        raise RequirementError(f"requirement value = {value!r}; expected a finite number")
    missing = [lv for lv in LEVELS if lv not in bounds]
    if missing:
        raise RequirementError(f"bounds lack Level(s) {missing}; expected Levels 1, 2 and 3")
    notes: list[str] = []
    for lv in LEVELS:
        inside, on_edge, margin, edge = bounds[lv].judge(float(value))
        if on_edge:
            strict = edge.startswith(("> ", "< "))
            notes.append(f"within 0.5 % of the Level-{lv} bound {edge}: "
                         + ("judged as met" if inside else "judged as not met (strict "
                            "bound: the tolerance does not pass it)" if strict else
                            "judged as not met"))
        if inside:
            return LevelOutcome(lv, None if math.isinf(margin) else margin, bool(notes),
                                "; ".join(dict.fromkeys(notes)))
    _, _, margin, _ = bounds[3].judge(float(value))
    return LevelOutcome(WORSE_THAN_3, margin, bool(notes), "; ".join(dict.fromkeys(notes)))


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
            note = (note + "; " if note else "") + "on a boundary: " + out.boundary_note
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


def not_computed(checks: tuple[LevelResult, ...] | list[LevelResult]) -> tuple[str, ...]:
    """Ids of the requirements that apply but could not be computed (level None)."""
    return tuple(c.id for c in checks if c.applies and c.level is None)


def headline(checks: tuple[LevelResult, ...] | list[LevelResult]) -> str:
    """``Level 3; not computed: roll_performance, spiral``: the verdict and what it lacks."""
    lv = worst_level(checks)
    text = {None: "no Level (nothing evaluated)", 4: "Level 4 (worse than Level 3)"}.get(
        lv, f"Level {lv}")
    missing = not_computed(checks)
    return text + (f"; not computed: {', '.join(missing)}" if missing else "")


# --------------------------------------------------------------------------- design checks


def fmt_value(x: float | None, unit: str) -> str:
    """A value in a check message: 2 decimals and the unit, "inf", or "n/a"."""
    if x is None:
        return "n/a"
    if math.isinf(x):
        return "inf"
    return f"{x:.2f} {unit}".strip()


def bounded(value: Any, limit: float, scale: float | None, sense: int) -> tuple[Any, Any]:
    """(passed, margin) of ``value >= limit`` (``sense`` +1) or ``value <= limit`` (-1): the
    margin is sense (value − limit)/scale, scale |limit| by default (1 for a zero limit), ±inf
    for an infinite value, NaN (not passed) for a NaN value; elementwise on arrays, Python
    scalars for a scalar (:meth:`CheckResult.at_least`, :meth:`CheckResult.at_most`)."""
    s = scale if scale is not None else (abs(limit) if limit else 1.0)
    v = np.asarray(value, float)
    with np.errstate(invalid="ignore"):
        passed = v >= limit if sense > 0 else v <= limit
        margin = np.where(np.isfinite(v), sense * (v - limit) / s, sense * np.copysign(np.inf, v))
    margin = np.where(np.isnan(v), np.nan, margin)
    return (bool(passed), float(margin)) if v.ndim == 0 else (passed, margin)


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
        passed, margin = bounded(value, limit, scale, sense)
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
