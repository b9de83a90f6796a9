"""MIL-F-9490D §3.1.3.6.1 stability margins at a loop break (data in ``data/mil_f_9490d.yaml``).

Each loop is broken one at a time (at the actuator, the other loops closed); the gain margin
applies both ways (gain increase ``gm_db`` and decrease ``gm_low_db``) and the phase margin
both ways. The headline requirement is 6 dB / 45 deg. The frequency- and speed-dependent
Table III values are recalled, not read from a primary copy: a check against them is marked
``confidence = 'unconfirmed'``. MIL-F-9490D has no Levels: a loop passes or fails.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any

import numpy as np

from fcsdesign.errors import RequirementError
from fcsdesign.jsonnum import json_number
from fcsdesign.requirements.core import CheckResult, IntervalArray, fmt_value
from fcsdesign.requirements.mil_f_8785c import load_data, spiral_bounds

#: The airspeed regimes (columns) of MIL-F-9490D Table III.
SPEED_REGIMES = ("below_Vo_min", "Vo_min_to_Vo_max", "at_V_L", "at_1.15_V_L")


@dataclass(frozen=True)
class MarginCheck:
    """MIL-F-9490D margin check of one broken loop."""

    loop: str
    gm_db: float  # increasing-gain margin (inf: none)
    gm_low_db: float  # decreasing-gain margin, <= 0 (-inf: none)
    pm_deg: float  # smallest |phase margin| (inf: no gain crossover)
    stable: bool
    gm_required_db: float
    pm_required_deg: float | None
    passes: bool
    clause: str
    source: str
    confidence: str
    note: str = ""

    def to_dict(self) -> dict[str, Any]:
        return {"loop": self.loop, "gm_db": json_number(self.gm_db),
                "gm_low_db": json_number(self.gm_low_db),
                "pm_deg": json_number(self.pm_deg), "stable": self.stable,
                "gm_required_db": self.gm_required_db, "pm_required_deg": self.pm_required_deg,
                "passes": self.passes, "clause": self.clause, "source": self.source,
                "confidence": self.confidence, "note": self.note}

    def __str__(self) -> str:
        pm = "-" if self.pm_required_deg is None else f"{self.pm_required_deg:g} deg"
        verdict = "pass" if self.passes else "FAIL"
        return (f"MIL-F-9490D {self.clause} loop '{self.loop}': GM +{self.gm_db:.3g}/"
                f"{self.gm_low_db:.3g} dB, PM {self.pm_deg:.3g} deg; required +/-"
                f"{self.gm_required_db:g} dB, +/-{pm} [{self.confidence}] -> {verdict}"
                + (f" ({self.note})" if self.note else ""))


def required_margins(mode_frequency_hz: float | None = None, speed: str = "Vo_min_to_Vo_max",
                     first_ase_hz: float | None = None) -> tuple[float, float | None, str, str]:
    """(gm_db, pm_deg, band, confidence) required. Without a mode frequency: the headline."""
    d = load_data("mil_f_9490d.yaml")
    if mode_frequency_hz is None:
        h = d["headline"]
        return h["gm_db"], h["pm_deg"], "headline", h["confidence"]
    if speed not in SPEED_REGIMES:
        raise RequirementError(f"speed regime = {speed!r}; expected one of {SPEED_REGIMES}")
    bands = d["table"]["bands"]
    if mode_frequency_hz < bands[0]["f_max_hz"]:
        band = bands[0]
    elif first_ase_hz is None or mode_frequency_hz < first_ase_hz:
        band = bands[1]
    else:
        band = bands[2]
    cell = band[speed]
    return cell["gm_db"], cell["pm_deg"], band["band"], d["table"]["confidence"]


@dataclass(frozen=True)
class AllowedDivergence:
    """A closed loop whose only right-half-plane poles are slow real roots that MIL-F-8785C
    allows (see :func:`allowed_divergence`): ``roots`` [1/s], their ``t_double`` [s] and the
    Table VIII Level 1 minimum ``t_double_min`` [s]."""

    roots: tuple[float, ...]
    t_double: float
    t_double_min: float

    @property
    def margin(self) -> float:
        """Normalised margin of the slowest-doubling root: (t2 - t2_min)/t2_min."""
        return (self.t_double - self.t_double_min) / self.t_double_min

    def __str__(self) -> str:
        return (f"the airframe's slow divergence kept (root {max(self.roots):.3g} 1/s, time "
                f"to double {self.t_double:.3g} s >= {self.t_double_min:g} s, allowed by "
                "MIL-F-8785C Table VIII)")


def allowed_divergence(closed_poles: Any, open_poles: Any, category: str,
                       tol: float = 1e-9) -> AllowedDivergence | None:
    """The slow divergence a closed loop may keep, or None when its instability is not one.

    MIL-F-8785C §3.3.1.3 (Table VIII) allows a divergent spiral whose time to double is long
    enough (Level 1: 12 s in Categories A and C, 20 s in B). A closed loop is judged with that
    divergence allowed when every closed-loop pole with Re > ``tol`` is real, each doubles no
    faster than the Level 1 limit
    (:func:`~fcsdesign.requirements.mil_f_8785c.spiral_bounds`), and there are no more of
    them than the bare airframe's own real right-half-plane roots (``open_poles``): the
    loop keeps the airframe's slow spiral (e.g. a washed-out yaw damper, which cannot reach
    it), it does not create a divergence. Its margins then measure the distance to
    destabilising another mode (the Nyquist count Z = P + N stays at the airframe's P).
    """
    cp = np.asarray(closed_poles, complex).ravel()
    allowed, t2 = allowed_divergence_mask(cp[None, :], np.asarray(open_poles, complex).ravel()[
        None, :], category, tol)
    if not allowed[0]:
        return None
    rhp = cp[cp.real > tol]
    return AllowedDivergence(tuple(float(r) for r in np.sort(rhp.real)), float(t2[0]),
                             float(spiral_bounds(category)[1].lo))


def allowed_divergence_mask(closed_poles: np.ndarray, open_poles: np.ndarray, category: str,
                            tol: float = 1e-9) -> tuple[np.ndarray, np.ndarray]:
    """The rule of :func:`allowed_divergence` at N points: ``closed_poles`` (N, n) and
    ``open_poles`` (N, m) give (allowed (N,), time to double of the fastest right-half-plane
    root (N,), NaN where there is none). NaN poles count as none."""
    cp = np.asarray(closed_poles, complex)
    op = np.asarray(open_poles, complex)
    with np.errstate(invalid="ignore"):
        rhp = cp.real > tol
        cplx = rhp & (np.abs(cp.imag) > tol * np.maximum(1.0, np.abs(cp)))
        n_open = ((op.real > tol) & (np.abs(op.imag) <= tol * np.maximum(1.0, np.abs(op)))
                  ).sum(axis=1)
        n_rhp = rhp.sum(axis=1)
        fastest = np.where(rhp, cp.real, -np.inf).max(axis=1) if cp.shape[1] else \
            np.full(len(cp), -np.inf)
        t2 = np.where(n_rhp > 0, math.log(2.0) / np.where(n_rhp > 0, fastest, 1.0), np.nan)
    b = spiral_bounds(category)[1]
    level_1, _ = IntervalArray(b.lo, b.hi, b.lo_strict, b.hi_strict).judge(
        np.where(n_rhp > 0, t2, 0.0))
    return (n_rhp > 0) & ~cplx.any(axis=1) & (n_rhp <= n_open) & level_1, t2


def meets(gm_db: float, gm_low_db: float, pm_deg: float, gm_req: float,
          pm_req: float | None) -> bool:
    """The MIL-F-9490D rule: GM both ways (``min(gm_db, −gm_low_db) >= gm_req``) and |PM| >=
    ``pm_req`` (no PM row: gain only). Infinite margins pass."""
    ok = min(gm_db, -gm_low_db) >= gm_req
    return ok and (pm_req is None or abs(pm_deg) >= pm_req)


def loop_margin_checks(m: Any, gm_req: float, pm_req: float, source: str,
                       allowed: AllowedDivergence | None = None) -> list[CheckResult]:
    """The design-check rows of one broken loop (a :class:`LoopMargins`): a failed
    "closed-loop stability" row when the closed loop is not stable (or the two stability
    verdicts disagree), else a "gain margin" row (both directions, :attr:`gm_min_db`) and a
    "phase margin" row (:attr:`pm_abs_deg`), each with the normalised margin
    (value − required)/required. ``allowed``: the closed loop's slow divergence that
    MIL-F-8785C allows (:func:`allowed_divergence`); an unstable loop with it is checked on
    its margins, and the rows say so."""
    kept = allowed is not None and m.agree and m.verdict == "unstable"
    if (not m.stable or not m.agree) and not kept:
        return [CheckResult.failed("closed-loop stability", m.name,
                                   f"loop {m.name}: closed loop {m.verdict}", source)]
    gm, pm = m.gm_min_db, m.pm_abs_deg
    note = f"; with {allowed}" if kept else ""
    return [
        CheckResult.at_least("gain margin", m.name, gm, gm_req,
                             f"loop {m.name}: gain margin {fmt_value(gm, 'dB')} (>= "
                             f"{gm_req:g} dB, {source}){note}", source),
        CheckResult.at_least("phase margin", m.name, pm, pm_req,
                             f"loop {m.name}: phase margin {fmt_value(pm, 'deg')} (>= "
                             f"{pm_req:g} deg, {source}){note}", source),
    ]


def check_margins(margins: Any = None, *, loop: str | None = None, gm_db: float | None = None,
                  gm_low_db: float | None = None, pm_deg: float | None = None,
                  stable: bool | None = None, mode_frequency_hz: float | None = None,
                  speed: str = "Vo_min_to_Vo_max",
                  first_ase_hz: float | None = None) -> MarginCheck:
    """Check one loop break against MIL-F-9490D.

    ``margins``: a :class:`fcsdesign.analysis.margins.LoopMargins` (its worst ``gm_db``,
    ``gm_low_db``, ``pm_deg`` and ``stable``), or give the numbers as keywords. Gain margins
    are required both ways: gm_db >= GM and gm_low_db <= -GM (an infinite margin passes).
    """
    if margins is not None:
        gm_db, gm_low_db = margins.gm_db, margins.gm_low_db
        pm_deg, stable = margins.pm_deg, margins.stable
        loop = loop or getattr(margins, "name", "") or "loop"
    if gm_db is None or pm_deg is None:
        raise RequirementError("margins: got no gm_db/pm_deg; expected a LoopMargins or numbers")
    gm_low_db = -math.inf if gm_low_db is None else gm_low_db
    stable = True if stable is None else bool(stable)
    gm_req, pm_req, band, confidence = required_margins(mode_frequency_hz, speed, first_ase_hz)
    d = load_data("mil_f_9490d.yaml")["meta"]
    ok = stable and meets(gm_db, gm_low_db, pm_deg, gm_req, pm_req)
    note = band if band != "headline" else "headline 6 dB / 45 deg"
    if not stable:
        note += "; closed loop unstable"
    return MarginCheck(loop or "loop", float(gm_db), float(gm_low_db), float(pm_deg), stable,
                       float(gm_req), None if pm_req is None else float(pm_req), bool(ok),
                       d["clause"], f"{d['spec']} {d['source']}", confidence, note)


def check_loop_breaks(breaks: Mapping[str, Any], *, mode_frequency_hz: float | None = None,
                      speed: str = "Vo_min_to_Vo_max",
                      first_ase_hz: float | None = None) -> tuple[MarginCheck, ...]:
    """Check every loop break {name: LoopMargins} (one loop open at a time, others closed)."""
    if not breaks:
        raise RequirementError("loop breaks: got none; expected {name: LoopMargins}")
    return tuple(check_margins(lm, loop=name, mode_frequency_hz=mode_frequency_hz, speed=speed,
                               first_ase_hz=first_ase_hz) for name, lm in breaks.items())
