"""Summaries of a sweep Dataset: the pass fraction of every requirement row, its worst point
(with the condition and the sampled parameters there), the Level map over the envelope, and
the one JSON object ``fcsdesign sweep --json`` prints (docs/sweep.md)."""

from __future__ import annotations

import math
from collections import Counter
from dataclasses import dataclass
from typing import Any

import numpy as np
import xarray as xr

from fcsdesign.jsonnum import json_number

POINT_DIMS = ("point", "altitude_ft", "speed_kt")


def _dims(ds: xr.Dataset) -> tuple[str, ...]:
    return tuple(d for d in (*POINT_DIMS, "sample") if d in ds["passed"].dims)


def rows_of(ds: xr.Dataset) -> list[tuple[str, str, str]]:
    """``(row prefix, requirement, loop)`` of every requirement row of ``ds``, in order."""
    out = []
    for name, v in ds.data_vars.items():
        if name.endswith(".present"):
            out.append((name[: -len(".present")], v.attrs.get("requirement", ""),
                        v.attrs.get("loop", "")))
    return out


def point_of(ds: xr.Dataset, index: dict[str, int]) -> dict[str, Any]:
    """The coordinates (condition variables, sample index and sampled parameters) of the
    point at ``index`` (dim -> position), JSON-safe."""
    out: dict[str, Any] = {}
    for name, c in ds.coords.items():
        if not set(c.dims) <= set(index):
            continue
        v = c.isel({d: index[d] for d in c.dims}).item()
        out[str(name)] = v if isinstance(v, str) else json_number(v)
    return out


@dataclass(frozen=True)
class WorstPoint:
    """The worst point of one requirement row: the smallest normalised margin, or (a row
    without margins, e.g. closed-loop stability) a failing point, the most unstable first."""

    requirement: str
    loop: str | None
    value: float | None
    limit: float | None
    margin: float | None
    passed: bool
    point: dict[str, Any]

    def to_dict(self) -> dict[str, Any]:
        return {"requirement": self.requirement, "loop": self.loop,
                "value": json_number(self.value), "limit": json_number(self.limit),
                "margin": json_number(self.margin), "passed": self.passed,
                "point": self.point}


@dataclass(frozen=True)
class RowSummary:
    """One requirement row over the sweep: points that have it, points that pass, worst."""

    name: str
    requirement: str
    loop: str | None
    present: int
    passed: int
    worst: WorstPoint | None

    @property
    def pass_fraction(self) -> float:
        return self.passed / self.present if self.present else math.nan

    def to_dict(self) -> dict[str, Any]:
        return {"row": self.name, "requirement": self.requirement, "loop": self.loop,
                "points": self.present, "passed": self.passed,
                "pass_fraction": json_number(self.pass_fraction),
                "worst": None if self.worst is None else self.worst.to_dict()}


@dataclass(frozen=True)
class SweepSummary:
    """Counts, every row's pass fraction and worst point, the reasons of the points not
    evaluated (with one such point each)."""

    design: str
    points: int
    passed: int
    failed: int
    errors: int
    unstable: int
    rows: tuple[RowSummary, ...]
    reasons: tuple[tuple[str, int, dict[str, Any]], ...]
    seconds: float | None = None

    @property
    def exit_code(self) -> int:
        """0 when every point passed, 1 otherwise (a point failed or was not evaluated)."""
        return 0 if self.passed == self.points else 1

    def to_dict(self) -> dict[str, Any]:
        """The ``fcsdesign sweep --json`` object (docs/sweep.md)."""
        return {"design": self.design, "points": self.points, "passed": self.passed,
                "failed": self.failed, "errors": self.errors,
                "worst": [r.worst.to_dict() for r in self.rows if r.worst is not None],
                "seconds": json_number(self.seconds),
                "unstable": self.unstable,
                "pass_fraction": {r.name: json_number(r.pass_fraction) for r in self.rows},
                "reasons": [{"reason": r, "points": n, "point": p} for r, n, p in self.reasons]}

    def __str__(self) -> str:
        lines = [f"Sweep of {self.design}: {self.points} points, {self.passed} pass every "
                 f"requirement, {self.failed} fail, {self.errors} not evaluated, "
                 f"{self.unstable} with an unstable closed loop"
                 + (f" ({self.seconds:.2f} s)" if self.seconds is not None else "")]
        for r in self.rows:
            w = r.worst
            where = ""
            if w is not None:
                p = w.point
                cond = p.get("condition", "")
                smp = f", sample {p['sample']}" if "sample" in p else ""
                val = "n/a" if w.value is None else f"{w.value:.4g}"
                where = f"; worst {val} at {cond}{smp}"
            lines.append(f"  {r.name}: {100 * r.pass_fraction:.1f} % of {r.present} pass"
                         + where)
        for reason, n, _ in self.reasons:
            lines.append(f"  not evaluated ({n} points): {reason}")
        return "\n".join(lines)


def _worst(ds: xr.Dataset, prefix: str, req: str, loop: str, dims) -> WorstPoint | None:
    pres = ds[f"{prefix}.present"].transpose(*dims).values
    if not pres.any():
        return None
    margin = ds[f"{prefix}.margin"].transpose(*dims).values
    passed = ds[f"{prefix}.passed"].transpose(*dims).values
    finite = pres & np.isfinite(margin)
    failing_blind = pres & ~passed & ~np.isfinite(margin)
    if failing_blind.any():  # failures without a margin (closed-loop stability): most unstable
        re = ds["max_real_pole"].transpose(*dims).values
        score = np.where(failing_blind, np.nan_to_num(re, nan=-np.inf), -np.inf)
        flat = int(np.argmax(score))
    elif finite.any():
        flat = int(np.argmin(np.where(finite, margin, np.inf)))
    else:
        flat = int(np.argmax(pres))
    idx = dict(zip(dims, np.unravel_index(flat, pres.shape), strict=True))
    idx = {k: int(v) for k, v in idx.items()}

    def val(name: str) -> float | None:
        x = float(ds[f"{prefix}.{name}"].isel(idx).item())
        return None if math.isnan(x) else x

    return WorstPoint(req, loop or None, val("value"), val("limit"), val("margin"),
                      bool(ds[f"{prefix}.passed"].isel(idx).item()), point_of(ds, idx))


def summarize(ds: xr.Dataset) -> SweepSummary:
    """The summary of a sweep Dataset."""
    dims = _dims(ds)
    evaluated = ds["evaluated"].transpose(*dims).values
    passed = ds["passed"].transpose(*dims).values
    verdict = ds["verdict"].transpose(*dims).values
    rows = []
    for prefix, req, loop in rows_of(ds):
        pres = ds[f"{prefix}.present"].values
        ok = ds[f"{prefix}.passed"].values & pres
        rows.append(RowSummary(prefix, req, loop or None, int(pres.sum()), int(ok.sum()),
                               _worst(ds, prefix, req, loop, dims)))
    reason = ds["reason"].transpose(*dims).values
    counts = Counter(str(r) for r in reason.ravel() if r)
    reasons = []
    for r, n in counts.most_common():
        flat = int(np.flatnonzero(reason.ravel() == r)[0])
        idx = {k: int(v) for k, v in zip(dims, np.unravel_index(flat, reason.shape),
                                         strict=True)}
        reasons.append((r, n, point_of(ds, idx)))
    n = int(passed.size)
    seconds = ds.attrs.get("seconds")
    return SweepSummary(str(ds.attrs.get("design", "")), n, int(passed.sum()),
                        int((evaluated & ~passed).sum()), int((~evaluated).sum()),
                        int((evaluated & (verdict == "unstable")).sum()), tuple(rows),
                        tuple(reasons), None if seconds is None else float(seconds))


def pass_fraction(ds: xr.Dataset) -> dict[str, float]:
    """The pass fraction of every requirement row (over the points that have it)."""
    return {r.name: r.pass_fraction for r in summarize(ds).rows}


def level_map(ds: xr.Dataset) -> xr.DataArray:
    """The Level map over the envelope: per condition, the worst MIL-F-8785C Level over the
    design's Level rows and every sample; for a design without Level rows (an autopilot
    judged by its own requirements), the bare airframe's Level (``airframe_level``), named
    so in the result's ``kind`` attribute."""
    lv = ds["level"]
    if "sample" in lv.dims:
        lv = lv.max("sample", skipna=True)
    if bool(np.isfinite(lv.values).any()):
        out = lv.rename("level")
        out.attrs = {"kind": "design", "description": "worst MIL-F-8785C Level of the design's "
                     "flying-qualities rows over the samples"}
        return out
    out = ds["airframe_level"].rename("level")
    out.attrs = {"kind": "airframe", "description": "bare airframe's worst MIL-F-8785C Level "
                 "(the design has no flying-qualities rows)"}
    return out


def pass_map(ds: xr.Dataset) -> xr.DataArray:
    """Per condition, the fraction of its samples that pass every requirement (NaN where
    the condition was not evaluated)."""
    p = ds["passed"].astype(float).where(ds["evaluated"])
    return (p.mean("sample", skipna=True) if "sample" in p.dims else p).rename("pass_fraction")


__all__ = ["RowSummary", "SweepSummary", "WorstPoint", "level_map", "pass_fraction",
           "pass_map", "point_of", "rows_of", "summarize"]
