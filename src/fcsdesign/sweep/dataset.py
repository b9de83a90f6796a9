"""A sweep's results as an :class:`xarray.Dataset`.

Dimensions: ``point`` (one per condition) or, for a JSBSim grid, ``altitude_ft`` x
``speed_kt``; then ``sample`` when uncertainty samples were drawn; ``pole`` for the
closed-loop eigenvalues.

Coordinates: the condition variables (``aircraft``, ``condition``, ``altitude`` [m],
``altitude_ft``, ``V`` [m/s], ``speed_kt``, ``mach``, ``dynamic_pressure`` [Pa]) and, along
``sample``, the sampled parameters ``delta_<key>`` (a fraction for a relative spread, SI for
an absolute one).

Variables (names are ``<row>.<field>``, ``<row>`` the requirement with its loop,
``gain_margin@delta_r_cmd``, spaces as underscores):

* per requirement row: ``.value``, ``.limit``, ``.margin`` (normalised, > 0 inside),
  ``.passed``, ``.present`` (the point has that row), and ``.level`` for a MIL-F-8785C row
  (the Level attained; 4 = worse than Level 3); NaN where the row has no value;
* per loop break: ``margins.<loop>.gm_db``, ``gm_low_db``, ``gm_min_db``, ``pm_deg``,
  ``pm_omega``, ``delay_margin``, ``disk_alpha``, ``disk_gm_db``, ``disk_pm_deg``,
  ``margins.<loop>.verdict``;
* per named mode: ``modes.<mode>.omega_n``, ``zeta``, ``period``, ``t_half``, ``t_double``,
  ``time_constant``, ``eigenvalue_real``, ``eigenvalue_imag``, ``found``;
* per point: ``pole_real``/``pole_imag`` (the closed-loop eigenvalues), ``verdict``
  (stable/marginal/unstable/undefined), ``max_real_pole``, ``t_double_min`` (time to double
  of the fastest divergent root; inf when none), ``level`` (worst Level over the MIL-F-8785C
  rows), ``evaluated``, ``passed`` (every row passed), ``reason`` (why a point was not
  evaluated, '' when it was);
* per condition: ``airframe_level`` (the bare airframe's worst MIL-F-8785C Level over the
  mode-based requirements of the design's axis, nominal data).

A point that could not be evaluated keeps its coordinates and its ``reason``; its numbers
are NaN and ``evaluated`` is False.
"""

from __future__ import annotations

import math
import warnings
from collections.abc import Sequence

import numpy as np
import xarray as xr

from fcsdesign.design.batch import MODE_IDS
from fcsdesign.errors import FcsError
from fcsdesign.requirements.evaluate import evaluate_condition
from fcsdesign.sweep.plan import Plan
from fcsdesign.sweep.tasks import MARGIN_FIELDS, MODE_FIELDS, ROW_FIELDS, ChunkResult
from fcsdesign.version import __version__

COORDS = ("altitude", "altitude_ft", "V", "speed_kt", "mach", "dynamic_pressure")
LN2 = math.log(2.0)


def row_id(requirement: str, loop: str | None) -> str:
    """The variable prefix of a row: ``gain_margin@delta_r_cmd``."""
    r = requirement.replace(" ", "_")
    return r if loop is None else f"{r}@{loop}"


def _airframe_level(p) -> float:
    """Worst bare-airframe Level over the mode-based requirements of the design's axis."""
    if p.aircraft is None or not p.axis or p.axis not in MODE_IDS:
        return math.nan
    try:
        ev = evaluate_condition(p.aircraft, p.condition)
    except FcsError:
        return math.nan
    lv = [c.level for c in ev.checks if c.id in MODE_IDS[p.axis] and c.applies
          and c.level is not None]
    return float(max(lv)) if lv else math.nan


def assemble(plan: Plan, chunks: Sequence[ChunkResult], seconds: float | None = None
             ) -> xr.Dataset:
    """The Dataset of a plan's chunk results (see the module docstring)."""
    P, S = len(plan.points), plan.n_samples
    rows: dict[tuple[str, str | None], dict] = {}
    loops: dict[str, None] = {}
    mode_names: dict[str, None] = {}
    n_pole = 0
    for c in chunks:
        for req, loop, source, is_level in c.rows:
            meta = rows.setdefault((req, loop), {"source": source, "level": False})
            meta["level"] |= is_level
            meta["source"] = meta["source"] or source
        loops.update(dict.fromkeys(c.margins))
        mode_names.update(dict.fromkeys(c.modes))
        n_pole = max(n_pole, c.poles.shape[1])
    keys = list(rows)
    col = {k: j for j, k in enumerate(keys)}
    R = len(keys)
    nan = np.full((P, S), np.nan)
    f = {k: np.full((P, S, R), np.nan) for k in ("value", "limit", "margin", "level")}
    f["passed"] = np.zeros((P, S, R), bool)
    f["present"] = np.zeros((P, S, R), bool)
    poles = np.full((P, S, n_pole), np.nan + 0j)
    verdict = np.full((P, S), "undefined", object)
    reason = np.full((P, S), "", object)
    for k, p in enumerate(plan.points):
        if p.reason:
            reason[k, :] = p.reason
    marg = {loop: {m: nan.copy() for m in MARGIN_FIELDS} for loop in loops}
    mverd = {loop: np.full((P, S), "undefined", object) for loop in loops}
    modes = {m: {x: nan.copy() for x in (*MODE_FIELDS, "eigenvalue_real", "eigenvalue_imag")}
             for m in mode_names}
    found = {m: np.zeros((P, S), bool) for m in mode_names}
    for c in chunks:
        k, sl = c.point, slice(c.start, c.stop)
        reason[k, sl] = c.reason
        verdict[k, sl] = c.verdict
        if c.poles.shape[1]:
            poles[k, sl, :c.poles.shape[1]] = c.poles
        if c.rows:
            j = [col[(r[0], r[1])] for r in c.rows]
            for name in ROW_FIELDS:
                f[name][k][sl, j] = c.fields[name]
        for loop, d in c.margins.items():
            for m, a in d.items():
                marg[loop][m][k, sl] = a
            mverd[loop][k, sl] = c.margin_verdict[loop]
        for m, d in c.modes.items():
            for x in MODE_FIELDS:
                modes[m][x][k, sl] = d[x]
            modes[m]["eigenvalue_real"][k, sl] = d["eigenvalue"].real
            modes[m]["eigenvalue_imag"][k, sl] = d["eigenvalue"].imag
            found[m][k, sl] = d["found"]
    evaluated = reason == ""
    for name in ("value", "limit", "margin", "level"):
        f[name][~f["present"]] = np.nan
    passed = evaluated & np.all(f["passed"] | ~f["present"], axis=2)
    with np.errstate(invalid="ignore"):
        max_re = np.where(np.isfinite(poles).any(axis=2),
                          np.nanmax(np.where(np.isfinite(poles), poles.real, -np.inf), axis=2),
                          np.nan)
        t_double = np.where(max_re > 0, LN2 / np.where(max_re > 0, max_re, 1.0), np.inf)
        t_double = np.where(np.isnan(max_re), np.nan, t_double)
    level_cols = [j for j, key in enumerate(keys) if rows[key]["level"]]
    with warnings.catch_warnings():  # a point without Level rows: NaN, not a warning
        warnings.simplefilter("ignore", RuntimeWarning)
        level = (np.nanmax(f["level"][:, :, level_cols], axis=2) if level_cols
                 else nan.copy())

    pd = _point_dims(plan)
    sd = ("sample",) if plan.samples is not None else ()
    dims = pd + sd

    def shape(a: np.ndarray) -> np.ndarray:
        """(P, S, ...) -> the point dims (grid reshaped) and the sample dim (if any)."""
        if plan.grid is not None:
            a = a.reshape((len(plan.grid[0]), len(plan.grid[1])) + a.shape[1:])
        if plan.samples is None:
            a = a[(slice(None),) * len(pd) + (0,)]
        return a

    data: dict[str, tuple] = {}
    for (req, loop), j in col.items():
        rid = row_id(req, loop)
        attrs = {"requirement": req, "loop": loop or "", "source": rows[(req, loop)]["source"]}
        for name in ("value", "limit", "margin", "passed", "present"):
            data[f"{rid}.{name}"] = (dims, shape(f[name][:, :, j]), attrs)
        if rows[(req, loop)]["level"]:
            data[f"{rid}.level"] = (dims, shape(f["level"][:, :, j]), attrs)
    for loop in loops:
        for m in MARGIN_FIELDS:
            data[f"margins.{loop}.{m}"] = (dims, shape(marg[loop][m]), {"loop": loop})
        data[f"margins.{loop}.verdict"] = (dims, shape(mverd[loop].astype(str)),
                                           {"loop": loop})
    for m in mode_names:
        for x, a in modes[m].items():
            data[f"modes.{m}.{x}"] = (dims, shape(a), {"mode": m})
        data[f"modes.{m}.found"] = (dims, shape(found[m]), {"mode": m})
    data["pole_real"] = (dims + ("pole",), shape(poles.real), {"units": "1/s"})
    data["pole_imag"] = (dims + ("pole",), shape(poles.imag), {"units": "rad/s"})
    data["verdict"] = (dims, shape(verdict.astype(str)), {})
    data["max_real_pole"] = (dims, shape(max_re), {"units": "1/s"})
    data["t_double_min"] = (dims, shape(t_double), {"units": "s", "description": (
        "time to double of the fastest divergent closed-loop root (inf: none)")})
    data["level"] = (dims, shape(level), {"description": "worst MIL-F-8785C Level over the "
                                          "design's Level rows (4: worse than Level 3)"})
    data["evaluated"] = (dims, shape(evaluated), {})
    data["passed"] = (dims, shape(passed), {"description": "every requirement row passed"})
    data["reason"] = (dims, shape(reason.astype(str)), {"description": (
        "why the point was not (fully) evaluated; '' when it was")})
    air = np.array([_airframe_level(p) for p in plan.points])
    if plan.grid is not None:
        air = air.reshape(len(plan.grid[0]), len(plan.grid[1]))
    data["airframe_level"] = (pd, air, {
        "description": "bare airframe's worst MIL-F-8785C Level (mode-based requirements of "
                       "the design's axis, nominal data)"})
    ds = xr.Dataset({k: xr.Variable(*v) for k, v in data.items()}, coords=_coords(plan, pd))
    ds.attrs.update(_attrs(plan, seconds))
    return ds


def _point_dims(plan: Plan) -> tuple[str, ...]:
    return ("altitude_ft", "speed_kt") if plan.grid is not None else ("point",)


def _coords(plan: Plan, pd: tuple[str, ...]) -> dict:
    pts = plan.points
    vals = {k: np.array([float(p.coordinates.get(k, math.nan)) for p in pts]) for k in COORDS}
    names = np.array([p.condition for p in pts], dtype=str)
    acs = np.array([p.aircraft.name if p.aircraft is not None else "" for p in pts], dtype=str)
    coords: dict = {}
    if plan.grid is not None:
        alts, speeds = plan.grid
        shp = (len(alts), len(speeds))
        coords["altitude_ft"] = ("altitude_ft", np.array(alts, float), {"units": "ft"})
        coords["speed_kt"] = ("speed_kt", np.array(speeds, float), {"units": "kt"})
        for k in ("altitude", "V", "mach", "dynamic_pressure"):
            coords[k] = (pd, vals[k].reshape(shp), _COORD_ATTRS[k])
        coords["condition"] = (pd, names.reshape(shp), {})
        coords["aircraft"] = (pd, acs.reshape(shp), {})
    else:
        coords["point"] = ("point", np.arange(len(pts)), {})
        for k in COORDS:
            coords[k] = ("point", vals[k], _COORD_ATTRS[k])
        coords["condition"] = ("point", names, {})
        coords["aircraft"] = ("point", acs, {})
    if plan.samples is not None:
        s = plan.samples
        coords["sample"] = ("sample", np.arange(len(s)), {})
        d = s.deltas
        for i, sp in enumerate(s.model.spreads):
            coords[f"delta_{sp.key}"] = ("sample", d[:, i], {
                "parameter": sp.key, "kind": sp.kind, "distribution": sp.distribution,
                "description": (f"relative change of {sp.key} (0.1 = +10 %)" if
                                sp.kind == "relative" else f"absolute change of {sp.key} (SI)")})
    return coords


_COORD_ATTRS = {"altitude": {"units": "m"}, "altitude_ft": {"units": "ft"},
                "V": {"units": "m/s", "description": "true airspeed"},
                "speed_kt": {"units": "kt"}, "mach": {"units": "1"},
                "dynamic_pressure": {"units": "Pa"}}


def _attrs(plan: Plan, seconds: float | None) -> dict:
    ac = next((p.aircraft for p in plan.points if p.aircraft is not None), None)
    out = {"design": plan.design, "title": plan.title, "script": plan.script or "",
           "mil_class": ac.mil_class if ac is not None else "",
           "category": ac.category if ac is not None else "",
           "fcsdesign_version": __version__, "points": plan.size,
           "conditions": len(plan.points), "notes": "; ".join(plan.notes)}
    if plan.samples is not None:
        s = plan.samples
        out.update(uncertainty=s.model.name, uncertainty_source=s.model.source,
                   uncertainty_path=s.model.path, samples_kind=s.kind,
                   seed=-1 if s.seed is None else int(s.seed))
    if seconds is not None:
        out["seconds"] = float(seconds)
    return out


__all__ = ["assemble", "row_id"]
