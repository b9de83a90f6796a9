"""The search step: try candidate gains, keep the best one that meets a requirement set.

Each candidate's architecture is evaluated like a design — the same requirement objects
(:mod:`fcsdesign.design.specs` or a script's own) on the same evaluation context
(:class:`fcsdesign.design.evaluate.ClosedLoop`) — so a search judges exactly what the design
is later checked on. The objective (a function of the context, e.g. the settling time of a
demonstration) is evaluated first; a candidate that cannot beat the best so far is not
evaluated further, and the requirements are evaluated in order, stopping at the first that
fails. Ties keep the first candidate in grid order.
"""

from __future__ import annotations

import itertools
from collections.abc import Callable, Iterable, Mapping, Sequence
from dataclasses import dataclass
from typing import Any

from fcsdesign.architectures.base import Architecture
from fcsdesign.design.evaluate import ClosedLoop
from fcsdesign.design.model import Demonstration, Design
from fcsdesign.errors import DesignError
from fcsdesign.plant.model import Plant
from fcsdesign.tuning.model import Candidate, Step

Objective = Callable[[ClosedLoop], float | None]


def grid(**axes: Sequence[float]) -> list[dict[str, float]]:
    """Every combination of the named values, the first name varying slowest."""
    names = list(axes)
    return [dict(zip(names, combo, strict=True))
            for combo in itertools.product(*(axes[n] for n in names))]


def settling_time(demonstration: str, output: str) -> Objective:
    """Objective: the 5 %-settling time of a demonstration output (None unless it settles)."""
    def objective(cl: ClosedLoop) -> float | None:
        m = cl.demo(demonstration, output).metrics
        return m.settling_time if m is not None and m.status == "settled" else None

    objective.__doc__ = f"5 % settling time of {demonstration}: {output}"
    return objective


@dataclass(frozen=True)
class Search:
    """What a search found: the best candidate and every candidate tried, in order."""

    best: Candidate | None
    candidates: tuple[Candidate, ...]

    def step(self, name: str, method: str) -> Step:
        """The search as a tuning step (its gains are the best candidate's)."""
        if self.best is None:
            raise DesignError(f"{name}: no candidate met the requirements")
        return Step(name, method, dict(self.best.gains), self.candidates)


def search(plant: Plant, candidates: Iterable[Mapping[str, float]],
           build: Callable[[dict[str, float]], Architecture | tuple[dict, Architecture]], *,
           objective: Objective, requirements: Sequence[Any] = (),
           demonstrations: Sequence[Demonstration] = (), maximize: bool = False,
           admissible: Callable[[dict[str, float]], bool] | None = None) -> Search:
    """Evaluate every candidate (see the module docstring); return the best.

    ``build(gains)`` returns the candidate's architecture, or ``(gains, architecture)`` when
    it derives further gains (a DesignError from it makes the candidate infeasible).
    ``admissible(gains)`` screens candidates before anything is built.
    """
    best: Candidate | None = None
    tried: list[Candidate] = []
    for g in candidates:
        g = dict(g)
        if admissible is not None and not admissible(g):
            tried.append(Candidate(g, False, note="not admissible"))
            continue
        try:
            built = build(g)
        except DesignError as exc:
            tried.append(Candidate(g, False, note=str(exc)))
            continue
        gains, arch = built if isinstance(built, tuple) else (g, built)
        d = Design(name="candidate", title="tuning candidate", plant=plant, architecture=arch,
                   method="candidate", requirements=tuple(requirements),
                   demonstrations=tuple(demonstrations))
        cl = ClosedLoop(d)
        value = objective(cl)
        if value is None:
            tried.append(Candidate(gains, False, None, note="objective undefined",
                                   architecture=arch))
            continue
        if best is not None and (value <= best.objective if maximize else
                                 value >= best.objective):
            tried.append(Candidate(gains, False, value, architecture=arch,
                                   note="not evaluated: an earlier candidate is as good"))
            continue
        rows: list[Any] = []
        ok = True
        for req in requirements:
            out = list(req.checks(d, cl))
            rows += out
            if not all(c.passed for c in out):
                ok = False
                break
        cand = Candidate(gains, ok, value, tuple(rows), architecture=arch,
                         note="" if ok else "requirement not met")
        tried.append(cand)
        if ok:
            best = cand
    return Search(best, tuple(tried))
