"""Modal identification of stacked closed loops: :func:`fcsdesign.modes` point by point.

The identification (participation factors of the airframe states, Pérez-Arriaga, Verghese &
Schweppe 1982, and the naming rules) stays in :mod:`fcsdesign.analysis.modes`, the one
reference; this wrapper only feeds it each point's matrix and collects named modal
parameters into arrays for a sweep. Its cost is that of ``modes()`` itself, a few
milliseconds per point (``benchmarks/bench_batch_margins.py`` measures it): run it over
the points that need named modes, or in the sweep's worker processes.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass

import numpy as np

from fcsdesign.analysis.mode_identification import (
    _GROUPED,
    _IMAG_TOL,
    from_labels,
    scores,
    units_of,
)
from fcsdesign.analysis.modes import LN2, ModeTable, modes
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


def mode_arrays(tables: Sequence[ModeTable | None], name: str,
                named: Sequence[int] | None = None) -> ModeArrays:
    """Collect mode ``name`` (``dutch_roll``, ``short_period``, ``phugoid``, ``roll``,
    ``spiral``, ``roll_spiral`` …) of every table into arrays; ``named``: the indices of
    the tables that are not None, when known (a sweep: few of many)."""
    N = len(tables)
    found = np.zeros(N, bool)
    eig = np.full(N, np.nan + 0j)
    vals = {k: np.full(N, np.nan) for k in MODE_FIELDS}
    if named is None:
        named = [i for i, t in enumerate(tables) if t is not None]
    for i in named:
        m = next((m for m in tables[i].modes if m.name == name), None)
        if m is None:
            continue
        found[i] = True
        eig[i] = complex(m.eigenvalues[0])
        for k in MODE_FIELDS:
            v = getattr(m, k)
            if v is not None:
                vals[k][i] = float(v)
    return ModeArrays(name, found, eig, **vals)


# ------------------------------------------------------------------ regular points, on arrays
def simple_naming(lam0: np.ndarray, labels0: Sequence[str | None], P0: np.ndarray,
                  index: dict[str, int]) -> dict[str, tuple[int, ...]] | None:
    """The named modes of the reference point as ``{mode: roots}`` (indices into ``lam0``; a
    complex pair's root with positive imaginary part first), when the naming from labels
    (:func:`fcsdesign.analysis.mode_identification.from_labels`) follows from the labels
    alone: every labelled unit (a conjugate pair or a real root) carries one mode name, no
    two units carry the same one, and no mode is made of two real roots. Then a point whose
    roots continue the reference's with the same units (:func:`regular_mode_arrays`) has the
    same modes, participation breaking no tie. None otherwise (the caller names each point
    with :func:`fcsdesign.analysis.modes.modes`)."""
    units = units_of(lam0)
    kinds: dict[str, tuple[int, ...]] = {}
    for members in units:
        labs = {labels0[i] for i in members} - {None}
        if not labs:
            continue
        if len(labs) > 1:
            return None
        (kind,) = labs
        if kind in kinds or (len(members) == 1 and kind in (*_GROUPED, "roll_spiral")):
            return None
        kinds[kind] = tuple(members)
    found = from_labels(units, list(labels0), scores(P0, units, index), lam0)
    got = {kind: tuple(units[us[0]]) for kind, us, _ in found if len(us) == 1}
    if len(got) != len(found) or got != kinds:
        return None
    return got


def regular_mode_arrays(lam: np.ndarray, origin: np.ndarray, ok: np.ndarray,
                        naming: Mapping[str, tuple[int, ...]], lam0: np.ndarray
                        ) -> tuple[np.ndarray, dict[str, ModeArrays], dict[str, np.ndarray]]:
    """The named modes of N points on arrays, where they follow from the reference's
    (:func:`simple_naming`): ``regular`` (N,) — the point's roots were followed (``ok``,
    ``origin`` from :func:`fcsdesign.analysis.batch.naming.follow_origins`) and keep the
    reference's units (each pair still a pair, each real root real) —, the
    :class:`ModeArrays` of every mode (found at the regular points only), and the position in
    ``lam[i]`` of each mode's first eigenvalue. The modal parameters are those of
    :func:`fcsdesign.analysis.modes.modal_parameters`, on arrays."""
    N, n = lam.shape
    pos = np.zeros((N, n), int)  # pos[i, k]: where in lam[i] the root continuing lam0[k] is
    rows = np.repeat(np.arange(N), n)
    pos[rows, np.where(origin >= 0, origin, 0).ravel()] = np.tile(np.arange(n), N)
    lam_s = np.take_along_axis(lam, pos, axis=1)
    regular = ok.copy()
    mag = np.maximum(1.0, np.abs(lam_s))
    for k in range(n):
        if abs(lam0[k].imag) > _IMAG_TOL * max(1.0, abs(lam0[k])):
            regular &= (np.abs(lam_s[:, k].imag) > _IMAG_TOL * mag[:, k])
        else:
            regular &= lam_s[:, k].imag == 0.0
    for members in naming.values():
        if len(members) == 2:
            a, b = members
            regular &= lam_s[:, a] == np.conj(lam_s[:, b])
    out: dict[str, ModeArrays] = {}
    first: dict[str, np.ndarray] = {}
    nan = np.full(N, np.nan)
    for kind, members in naming.items():
        if len(members) == 2:
            a, b = members
            up = lam_s[:, a].imag > 0
            e = np.where(up, lam_s[:, a], lam_s[:, b])
            first[kind] = np.where(up, pos[:, a], pos[:, b])
            par = _pair_parameters(e)
        else:
            e = lam_s[:, members[0]].real.astype(complex)
            first[kind] = pos[:, members[0]]
            par = _real_parameters(e.real)
        par = {k: np.where(regular & np.isfinite(v), v, np.nan) for k, v in par.items()}
        out[kind] = ModeArrays(kind, regular.copy(), np.where(regular, e, np.nan + 0j), **par)
    for kind in ("short_period", "phugoid", "dutch_roll", "roll", "spiral", "roll_spiral"):
        if kind not in out:
            out[kind] = ModeArrays(kind, np.zeros(N, bool), np.full(N, np.nan + 0j),
                                   **{k: nan.copy() for k in MODE_FIELDS})
    return regular, out, first


def _pair_parameters(e: np.ndarray) -> dict[str, np.ndarray]:
    """``modal_parameters`` of complex pairs (``e``: the roots with positive imaginary part)."""
    s, w = e.real, np.abs(e.imag)
    with np.errstate(divide="ignore", invalid="ignore"):
        wn = np.hypot(s, w)
        return {"omega_n": wn, "zeta": -s / wn, "period": 2 * math.pi / w,
                "t_half": np.where(s < 0, LN2 / -s, np.nan),
                "t_double": np.where(s > 0, LN2 / s, np.nan),
                "time_constant": np.full(e.shape, np.nan)}


def _real_parameters(s: np.ndarray) -> dict[str, np.ndarray]:
    """``modal_parameters`` of single real roots."""
    nan = np.full(s.shape, np.nan)
    with np.errstate(divide="ignore", invalid="ignore"):
        return {"omega_n": nan, "zeta": nan.copy(), "period": nan.copy(),
                "t_half": np.where(s < 0, LN2 / np.abs(s), np.nan),
                "t_double": np.where(s > 0, LN2 / np.abs(s), np.nan),
                "time_constant": np.where(s < 0, -1.0 / s, np.nan)}
