"""The record of a tuning: the gains found, the steps that found them and the candidates each
step explored, kept as data (root loci included) so that figures and reports reuse them."""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, field, replace
from typing import Any

from fcsdesign.errors import DesignError


@dataclass(frozen=True)
class Candidate:
    """One point a tuning step tried: its gains, whether it met the step's requirements, the
    objective, the requirement rows and (root-locus steps) the locus it was read from."""

    gains: Mapping[str, float]
    feasible: bool
    objective: float | None = None
    checks: tuple[Any, ...] = ()
    locus: Any = None  # fcsdesign.analysis.rootlocus.RootLocus
    branch: int | None = None
    note: str = ""
    architecture: Any = field(default=None, compare=False, repr=False)

    def to_dict(self) -> dict[str, Any]:
        return {"gains": {k: float(v) for k, v in self.gains.items()},
                "feasible": self.feasible, "objective": self.objective, "note": self.note}


@dataclass(frozen=True)
class Step:
    """One tuning step: what it set (``gains``), how (``method``) and what it explored."""

    name: str
    method: str
    gains: Mapping[str, float]
    candidates: tuple[Candidate, ...] = ()

    @property
    def chosen(self) -> Candidate | None:
        """The candidate whose gains the step kept (None when it explored none)."""
        for c in self.candidates:
            if c.feasible and all(c.gains.get(k) == v for k, v in self.gains.items()):
                return c
        return None


@dataclass(frozen=True)
class Tuning:
    """The gains of a design and how they were found, step by step."""

    gains: Mapping[str, float]
    steps: tuple[Step, ...] = ()
    overrides: Mapping[str, float] = field(default_factory=dict)
    summary: str = ""  # a one-paragraph method text, when the steps' own are not enough
    #: the tuner's record (TuneResult.record(): history, margins per condition), as tuned or
    #: as stored in a gains file; empty for gains given by hand
    record: Mapping[str, Any] = field(default_factory=dict)
    #: the gain schedule the gains were interpolated from (fcsdesign.tuning.stored.Schedule)
    schedule: Any = None
    #: units of the gains, by name (from the template's free gains)
    units: Mapping[str, str] = field(default_factory=dict)

    @property
    def method(self) -> str:
        """The method text of the report and the summary."""
        text = self.summary or "; ".join(s.method for s in self.steps)
        if self.overrides:
            text += f"; overridden by the user: {dict(self.overrides)}"
        return text

    def step(self, name: str) -> Step:
        """The step called ``name``."""
        for s in self.steps:
            if s.name == name:
                return s
        raise DesignError(f"tuning: no step {name!r}; steps are {[s.name for s in self.steps]}")

    def with_overrides(self, overrides: Mapping[str, float] | None) -> Tuning:
        """The tuning with the user's ``--gain`` values applied (see :func:`apply_overrides`)."""
        return apply_overrides(self, overrides)


def apply_overrides(tuning: Tuning, overrides: Mapping[str, float] | None,
                    allowed: tuple[str, ...] = ()) -> Tuning:
    """The one place ``--gain NAME=VALUE`` overrides are checked and applied: every name must
    be one of the tuned gains or of ``allowed`` (e.g. the entries of an LQR gain matrix; a
    DesignError lists them), the values replace the tuned ones and the method says so."""
    if not overrides:
        return tuning
    names = sorted(set(tuning.gains) | set(allowed))
    unknown = set(overrides) - set(names)
    if unknown:
        raise DesignError(f"--gain {sorted(unknown)}; expected one of {names}")
    return replace(tuning, gains={**tuning.gains, **overrides},
                   overrides={**tuning.overrides, **overrides})
