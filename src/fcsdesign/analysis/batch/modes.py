"""Modal identification of stacked closed loops: :func:`fcsdesign.modes` point by point.

The identification (participation factors of the airframe states, Pérez-Arriaga, Verghese &
Schweppe 1982, and the naming rules) stays in :mod:`fcsdesign.analysis.modes`, the one
reference; this wrapper only feeds it each point's matrix and collects named modal
parameters into arrays for a sweep. Its cost is that of ``modes()`` itself, a few
milliseconds per point (``benchmarks/bench_batch_margins.py`` measures it): run it over
the points that need named modes, or in the sweep's worker processes.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from fcsdesign.analysis.modes import ModeTable, modes
from fcsdesign.errors import DesignError
from fcsdesign.plant.stacked import StackedSS

#: Modal parameters collected by :func:`mode_arrays` (attributes of ``Mode``).
MODE_FIELDS = ("omega_n", "zeta", "period", "t_half", "t_double", "time_constant")


def batch_modes(systems: StackedSS, points: Sequence[int] | None = None
                ) -> tuple[ModeTable | None, ...]:
    """``modes()`` of each system (state names from the stack); None where a point carries
    a reason (not evaluated)."""
    if not isinstance(systems, StackedSS):
        raise DesignError(f"batch_modes: received {type(systems).__name__}; expected a "
                          "StackedSS (e.g. CompiledDiagram.closed_loop(plants))")
    idx = range(len(systems)) if points is None else points
    states = list(systems.states)
    return tuple(None if systems.reason[i] else modes(systems.A[i], states) for i in idx)


@dataclass(frozen=True, eq=False)
class ModeArrays:
    """One named mode across N points: its first eigenvalue and modal parameters as (N,)
    arrays, NaN where the mode was not identified (``found[i]`` False)."""

    name: str
    found: np.ndarray
    eigenvalue: np.ndarray
    omega_n: np.ndarray
    zeta: np.ndarray
    period: np.ndarray
    t_half: np.ndarray
    t_double: np.ndarray
    time_constant: np.ndarray

    def to_dict(self) -> dict:
        def lst(a):
            return [None if not np.isfinite(x) else float(x) for x in a]

        return {"name": self.name, "found": self.found.tolist(),
                "eigenvalue": [[float(e.real), float(e.imag)] if np.isfinite(e) else None
                               for e in self.eigenvalue],
                **{k: lst(getattr(self, k)) for k in MODE_FIELDS}}


def mode_arrays(tables: Sequence[ModeTable | None], name: str) -> ModeArrays:
    """Collect mode ``name`` (``dutch_roll``, ``short_period``, ``phugoid``, ``roll``,
    ``spiral``, ``roll_spiral`` …) of every table into arrays."""
    N = len(tables)
    found = np.zeros(N, bool)
    eig = np.full(N, np.nan + 0j)
    vals = {k: np.full(N, np.nan) for k in MODE_FIELDS}
    for i, t in enumerate(tables):
        m = None if t is None else next((m for m in t.modes if m.name == name), None)
        if m is None:
            continue
        found[i] = True
        eig[i] = complex(m.eigenvalues[0])
        for k in MODE_FIELDS:
            v = getattr(m, k)
            if v is not None:
                vals[k][i] = float(v)
    return ModeArrays(name, found, eig, **vals)
