"""The requirement rows of a batched evaluation's *regular* points, on arrays.

:func:`fcsdesign.design.batch.evaluate_batch` judges each point with the requirement code
itself (one ``checks`` call per point and spec). With ``messages=False`` (a sweep: the
numbers only) the points whose rows follow one pattern are judged here instead, all at once,
by the same rules on arrays:

* :class:`~fcsdesign.design.specs.MarginSpec` — every checked loop's closed loop stable, or
  keeping only the airframe's slow divergence that MIL-F-8785C allows: the
  "gain margin" (both ways) and "phase margin" rows of
  :func:`fcsdesign.requirements.margins.loop_margin_checks`, with the pass/margin rule
  :func:`fcsdesign.requirements.core.bounded`;
* :class:`~fcsdesign.design.specs.PoleSpec` — the worst damping and decay rate of the poles;
* :class:`~fcsdesign.design.specs.FlyingQualitiesSpec` of the Dutch-roll ids
  (:data:`VECTOR_FQ_IDS`) on a lateral SAS — the Dutch roll named by continuity with the
  nominal's modes (:func:`fcsdesign.analysis.batch.modes.regular_mode_arrays`), judged by
  Table VI (:func:`fcsdesign.requirements.mil_f_8785c.dutch_roll_bound_arrays`,
  :func:`fcsdesign.requirements.core.attained_levels`) and normalised as
  :func:`fcsdesign.design.specs.level_margin`;
* a requirement that does not depend on the plant — its nominal rows, at every point.

Every other point (an unstable loop, a mode the continuity does not carry, any other kind of
requirement) keeps the per-point path. The two agree to rounding
(tests/unit/design/test_batch_rows.py).
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np

from fcsdesign.conventions import airframe_states
from fcsdesign.design.specs import FlyingQualitiesSpec, MarginSpec, PoleSpec
from fcsdesign.requirements.core import LEVELS, attained_levels, bounded
from fcsdesign.requirements.mil_f_8785c import dutch_roll_bound_arrays

#: The MIL-F-8785C ids the vector path judges (Table VI, from the Dutch roll alone).
VECTOR_FQ_IDS = ("dutch_roll_damping", "dutch_roll_frequency")


@dataclass(frozen=True, eq=False)
class VectorRows:
    """Rows of the regular points of one group: ``keys[k]`` = (spec index, requirement,
    loop, 0) of column k; (N, R) ``value``, ``limit``, ``margin`` (NaN: none), ``passed``;
    ``level_row[k]``, ``source[k]``; ``regular`` (N,): the points these rows are for."""

    keys: tuple[tuple, ...]
    value: np.ndarray
    limit: np.ndarray
    margin: np.ndarray
    passed: np.ndarray
    level_row: tuple[bool, ...]
    source: tuple[str, ...]
    regular: np.ndarray


def vector_capable(specs: Sequence[Any], kinds: Sequence[str], design_kind: str,
                   axis: str | None) -> bool:
    """Whether every requirement of a design is judged by this module."""
    for spec, kind in zip(specs, kinds, strict=True):
        if kind == "once":
            continue
        if kind == "margins" and type(spec) is MarginSpec:
            continue
        if kind == "poles" and type(spec) is PoleSpec:
            continue
        if (kind == "fq" and type(spec) is FlyingQualitiesSpec and design_kind == "SAS"
                and axis == "lateral" and spec.requirement_ids
                and set(spec.requirement_ids) <= set(VECTOR_FQ_IDS)):
            continue
        return False
    return True


def vector_rows(specs: Sequence[Any], kinds: Sequence[str], *, evaluated: np.ndarray,
                poles: np.ndarray, loops: Mapping[str, Any], once: Any,
                allowed: np.ndarray | None = None,
                dutch_roll: Any = None, judged: tuple[str, str, str | None] | None = None,
                lam: np.ndarray | None = None, V: np.ndarray | None = None,
                first: np.ndarray | None = None, states: Sequence[str] = (),
                speed: float = np.nan) -> VectorRows | None:
    """The rows of the regular points (module docstring), or None when there are none.

    ``evaluated`` (N,): no reason; ``poles`` (N, n); ``loops``: the BatchMargins of every
    loop break; ``once(k)``: the nominal rows of spec k; ``allowed`` (N,): the closed loop
    keeps only a slow divergence MIL-F-8785C allows
    (:func:`fcsdesign.requirements.margins.allowed_divergence_mask`; its loops are checked
    on their margins). For the Dutch-roll rows:
    ``dutch_roll`` (ModeArrays, found at the regular points), ``judged`` (class, category,
    phase), the eigen-decompositions ``lam`` (N, n), ``V`` (N, n, n), ``first`` (N,) the
    position of the Dutch roll's root with positive imaginary part, the closed loop's
    ``states`` and the ``speed`` V [m/s] (v → beta).
    """
    N = len(evaluated)
    regular = np.asarray(evaluated, bool).copy()
    cols: list[tuple[tuple, np.ndarray, np.ndarray, np.ndarray, np.ndarray, bool, str]] = []
    nan = np.full(N, np.nan)

    seen: dict[tuple, int] = {}

    def add(k, req, loop, value, limit, passed, margin, level_row, source):
        n = seen.get((k, req, loop), 0)  # as batch._row_key: repeated rows of one spec
        seen[(k, req, loop)] = n + 1
        cols.append(((k, req, loop, n), np.broadcast_to(np.asarray(value, float), (N,)),
                     np.broadcast_to(np.asarray(limit, float), (N,)),
                     np.broadcast_to(np.asarray(passed, bool), (N,)),
                     np.broadcast_to(np.asarray(margin, float), (N,)), level_row, source))

    for k, (spec, kind) in enumerate(zip(specs, kinds, strict=True)):
        if kind == "once":
            for r in once(k):
                add(k, r.requirement, r.loop, _f(r.value), _f(r.limit), r.passed, _f(r.margin),
                    isinstance(spec, FlyingQualitiesSpec) or r.requirement.startswith(
                        "MIL-F-8785C "), r.source)
        elif kind == "margins":
            gm_req, pm_req, src = spec.required()
            names = [s for s in loops if spec.loops is None or s in spec.loops]
            if not loops:
                return None
            for s in names:
                m = loops[s]
                kept = np.asarray(m.verdict == "unstable", bool) & (
                    allowed if allowed is not None else False)
                regular &= np.asarray(m.verdict == "stable", bool) | kept
                for req, v, lim in (("gain margin", m.gm_min_db, gm_req),
                                    ("phase margin", np.abs(m.pm_deg), pm_req)):
                    passed, margin = bounded(v, lim, None, +1)
                    add(k, req, s, v, lim, passed, margin, False, src)
        elif kind == "poles":
            p = poles
            regular &= np.isfinite(p).all(axis=1)
            with np.errstate(invalid="ignore", divide="ignore"):
                wn = np.abs(p)
                zeta = np.where(wn > 0, -p.real / np.where(wn > 0, wn, 1.0), 1.0)
            worst_z = zeta.min(axis=1) if p.shape[1] else np.ones(N)
            worst_s = (-p.real).min(axis=1) if p.shape[1] else np.full(N, np.inf)
            ok = (worst_z >= spec.min_zeta - 1e-12) & (worst_s >= spec.min_sigma - 1e-12)
            margin = np.minimum(worst_z - spec.min_zeta,
                                (worst_s - spec.min_sigma) / max(spec.min_sigma, 1e-3))
            add(k, "closed-loop poles", None, worst_z, spec.min_zeta, ok, margin, False,
                spec.source)
        elif kind == "fq":
            regular &= dutch_roll.found
            zeta, wn = dutch_roll.zeta, dutch_roll.omega_n
            regular &= np.isfinite(zeta) & np.isfinite(wn)
            pb = _phi_beta(lam, V, first, states, speed, regular)
            cls, cat, phase = judged
            damping, freq = dutch_roll_bound_arrays(np.where(regular, wn, 1.0), pb, cat, cls,
                                                    phase)
            x = {"dutch_roll_damping": (np.where(regular, zeta, 0.0), damping),
                 "dutch_roll_frequency": (np.where(regular, wn, 0.0), freq)}
            for rid in VECTOR_FQ_IDS:
                if rid not in spec.requirement_ids:
                    continue
                value, bounds = x[rid]
                level = attained_levels(value, bounds).astype(float)
                if spec.level in LEVELS:
                    iv = bounds[spec.level]
                    _, m = iv.judge(value)
                    margin = np.where(np.isfinite(m), m / iv.scale(), m)
                else:
                    margin = nan
                add(k, f"MIL-F-8785C {rid}", None, level, float(spec.level),
                    level <= spec.level, margin, True, spec.source)
        else:
            return None
    if not regular.any():
        return None
    R = len(cols)
    out = {f: np.full((N, R), np.nan) for f in ("value", "limit", "margin")}
    passed = np.zeros((N, R), bool)
    for j, (_, v, lim, ok, m, _, _) in enumerate(cols):
        out["value"][:, j], out["limit"][:, j], out["margin"][:, j] = v, lim, m
        passed[:, j] = ok
    return VectorRows(tuple(c[0] for c in cols), out["value"], out["limit"], out["margin"],
                      passed, tuple(c[5] for c in cols), tuple(c[6] for c in cols), regular)


def _f(x: float | None) -> float:
    return np.nan if x is None else float(x)


def _phi_beta(lam: np.ndarray, V: np.ndarray, first: np.ndarray, states: Sequence[str],
              speed: float, regular: np.ndarray) -> np.ndarray:
    """|phi/beta|_d of the Dutch-roll eigenvector at every point (NaN where undefined), the
    rule of :func:`fcsdesign.requirements.measurements.phi_beta`."""
    st = airframe_states(list(states))
    N = len(first)
    if "phi" not in st or not ({"beta", "v"} & set(st)):
        return np.full(N, np.nan)
    rows = np.arange(N)
    e = lam[rows, first]
    k = np.argmin(np.abs(lam - e[:, None]), axis=1)  # as phi_beta: the nearest eigenvalue
    vec = V[rows, :, k]
    beta = vec[:, st["beta"]] if "beta" in st else vec[:, st["v"]] / speed
    with np.errstate(divide="ignore", invalid="ignore"):
        pb = np.abs(vec[:, st["phi"]]) / np.abs(beta)
    return np.where(regular & (np.abs(beta) >= 1e-15), pb, np.nan)
