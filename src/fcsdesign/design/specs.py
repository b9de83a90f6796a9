"""The shipped design requirements. Each implements
:class:`fcsdesign.requirements.Requirement`: ``checks(design, closed_loop)`` returns
:class:`~fcsdesign.requirements.CheckResult` rows, reading what it needs from the evaluation
context ``closed_loop`` (:class:`fcsdesign.design.evaluate.ClosedLoop`), which computes every
loop break, demonstration and flying-qualities evaluation once.

* :class:`MarginSpec` — gain and phase margins at every loop break, MIL-F-9490D §3.1.3.6.1
  (the data-driven table of :mod:`fcsdesign.requirements.margins`);
* :class:`ResponseSpec` — a demonstration's step metrics and peak magnitudes;
* :class:`PoleSpec` — every closed-loop pole with ζ ≥ ζmin and Re ≤ −σmin;
* :class:`FlyingQualitiesSpec` — MIL-F-8785C Levels of the augmented airplane, from the
  compliance engine (:func:`fcsdesign.requirements.evaluate_condition`).

A script's own requirement is any object with the same ``checks`` method.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

import numpy as np

from fcsdesign.analysis.time import step_metrics
from fcsdesign.errors import DesignError
from fcsdesign.requirements.core import CheckResult
from fcsdesign.requirements.core import fmt_value as fmt
from fcsdesign.requirements.margins import SPEED_REGIMES, loop_margin_checks, required_margins


@dataclass(frozen=True)
class MarginSpec:
    """Gain margin [dB] (both directions) and phase margin [deg] at each loop break.

    By default the values come from MIL-F-9490D §3.1.3.6.1 Table III through
    :func:`fcsdesign.requirements.margins.required_margins`: without ``mode_frequency_hz`` the
    headline 6 dB / 45°; with it, the row of that mode frequency and the column ``speed`` (the
    airspeed regime). Give ``gm_db`` / ``pm_deg`` to require other values (e.g. the LQR
    guarantee) and ``source`` to say why. ``loops``: the breaks checked (None: all). The
    table's loop type is "broken at the actuator, the other loops closed"; the sensor-side
    breaks an architecture declares are checked against the same values.
    """

    gm_db: float | None = None
    pm_deg: float | None = None
    loops: tuple[str, ...] | None = None
    source: str = ""
    mode_frequency_hz: float | None = None
    speed: str = "Vo_min_to_Vo_max"

    def __post_init__(self) -> None:
        if self.speed not in SPEED_REGIMES:
            raise DesignError(f"MarginSpec speed = {self.speed!r}; expected one of "
                              f"{SPEED_REGIMES}")

    def required(self) -> tuple[float, float, str]:
        """(GM [dB], PM [deg], source) this spec asks for."""
        gm, pm, band, _ = required_margins(self.mode_frequency_hz, self.speed)
        gm = self.gm_db if self.gm_db is not None else gm
        pm = self.pm_deg if self.pm_deg is not None else (pm if pm is not None else 0.0)
        src = self.source or f"MIL-F-9490D §3.1.3.6 ({gm:g} dB / {pm:g}°)"
        return float(gm), float(pm), src

    def checks(self, design: Any, closed_loop: Any) -> list[CheckResult]:
        gm, pm, src = self.required()
        loops = closed_loop.loop_margins
        if not loops:
            return [CheckResult.failed("loop margins", None, "no loop break to check the "
                                       "margins at (the architecture declares none)", src)]
        out: list[CheckResult] = []
        for name, m in loops.items():
            if self.loops is None or name in self.loops:
                out += loop_margin_checks(m, gm, pm, src, closed_loop.allowed_divergence)
        return out


@dataclass(frozen=True)
class ResponseSpec:
    """Requirements on one output of a demonstration (None = not required)."""

    demonstration: str
    output: str
    max_overshoot_pct: float | None = None
    max_settling_time: float | None = None
    settling_band: float = 0.05
    max_steady_state_error: float | None = None  # |y_ss − amplitude| / |amplitude|
    max_abs: float | None = None  # e.g. a surface limit, in the output's SI unit
    source: str = ""

    def checks(self, design: Any, closed_loop: Any) -> list[CheckResult]:
        d = closed_loop.demo(self.demonstration, self.output)
        where = f"{self.demonstration}: {self.output}"
        y, t = d.response.y, d.response.t
        m = step_metrics(d.response, band=self.settling_band) if d.metrics is not None else None
        if m is not None and m.status == "unstable":
            return [CheckResult.failed("response", self.output, f"{where}: unstable response",
                                       self.source)]
        out = []
        if self.max_overshoot_pct is not None:
            v = m.overshoot_pct if m else None
            out.append(CheckResult.at_most(
                "overshoot", self.output, v, self.max_overshoot_pct,
                f"{where}: overshoot {fmt(v, '%')} (<= {self.max_overshoot_pct:g} %)",
                self.source, scale=max(self.max_overshoot_pct, 1.0)))
        if self.max_settling_time is not None:
            if m is not None:
                v = m.settling_time
            else:  # free response: last time outside the band around 0
                ref = float(np.max(np.abs(y))) or 1.0
                outside = np.flatnonzero(np.abs(y) > self.settling_band * ref)
                v = None if outside.size and outside[-1] == y.size - 1 else (
                    float(t[outside[-1] + 1]) if outside.size else 0.0)
            band = f"{100 * self.settling_band:g} % band"
            out.append(CheckResult.at_most(
                "settling time", self.output, v, self.max_settling_time,
                f"{where}: settling time ({band}) {fmt(v, 's')} (<= "
                f"{self.max_settling_time:g} s)", self.source))
        if self.max_steady_state_error is not None:
            a = d.demonstration.amplitude
            yss = m.steady_state if m else float(y[-1])
            v = None if yss is None else abs(yss - a) / abs(a)
            out.append(CheckResult.at_most(
                "steady-state error", self.output, v, self.max_steady_state_error,
                f"{where}: steady-state error {fmt(v, '')} of the command (<= "
                f"{self.max_steady_state_error:g})", self.source,
                scale=max(self.max_steady_state_error, 0.01)))
        if self.max_abs is not None:
            v = float(np.max(np.abs(y)))
            out.append(CheckResult.at_most(
                "peak magnitude", self.output, v, self.max_abs,
                f"{where}: max |{self.output}| = {v:.4g} (<= {self.max_abs:g})", self.source))
        return out


@dataclass(frozen=True)
class PoleSpec:
    """Every closed-loop pole with ζ ≥ ``min_zeta`` and real part ≤ −``min_sigma``."""

    min_zeta: float = 0.0
    min_sigma: float = 0.0
    description: str = ""
    source: str = ""

    def checks(self, design: Any, closed_loop: Any) -> list[CheckResult]:
        p = closed_loop.poles
        wn = np.abs(p)
        zeta = np.where(wn > 0, -p.real / np.where(wn > 0, wn, 1.0), 1.0)
        worst_z = float(zeta.min()) if p.size else 1.0
        worst_s = float((-p.real).min()) if p.size else math.inf
        ok = worst_z >= self.min_zeta - 1e-12 and worst_s >= self.min_sigma - 1e-12
        margin = min(worst_z - self.min_zeta, (worst_s - self.min_sigma) /
                     max(self.min_sigma, 1e-3))
        what = self.description or "closed-loop poles"
        return [CheckResult("closed-loop poles", None, worst_z, self.min_zeta, ok,
                            f"{what}: min zeta {worst_z:.3f} (>= {self.min_zeta:g}), min decay "
                            f"rate {worst_s:.4g} 1/s (>= {self.min_sigma:g})", self.source,
                            float(margin))]


#: The modes of each axis a FlyingQualitiesSpec without ids looks at.
AXIS_MODES = {"longitudinal": {"short_period", "phugoid"},
              "lateral": {"dutch_roll", "roll", "spiral", "roll_spiral"}}


@dataclass(frozen=True)
class FlyingQualitiesSpec:
    """MIL-F-8785C Level required of the augmented airplane for the listed requirement ids
    (empty: every applicable requirement of the axis), judged by the compliance engine on the
    closed loop (:attr:`fcsdesign.design.evaluate.ClosedLoop.flying_qualities`). Each row's
    value and limit are Levels (attained, required; 4 = worse than Level 3); the measured
    parameter is in the message, and the margin is the engine's normalised margin."""

    level: int = 1
    requirement_ids: tuple[str, ...] = ()
    axis: str = "lateral"
    source: str = "MIL-F-8785C"

    def checks(self, design: Any, closed_loop: Any) -> list[CheckResult]:
        if design.kind == "autopilot":
            raise DesignError(f"{design.name}: FlyingQualitiesSpec on an autopilot mode; "
                              "MIL-F-8785C judges the piloted airplane (§1.1): give the design "
                              "kind='SAS' or 'CAS' with its pilot_input, or judge the autopilot "
                              "by its response requirements")
        hq = closed_loop.flying_qualities
        modes_of_axis = AXIS_MODES.get(self.axis, set())
        rows: list[CheckResult] = []
        for r in hq.checks:
            if self.requirement_ids and r.id not in self.requirement_ids:
                continue
            if r.applies and r.level is None and self.requirement_ids:
                rows.append(CheckResult(f"MIL-F-8785C {r.id}", None, None, float(self.level),
                                        False, f"{r.id} ({r.clause}): not computable "
                                        f"({r.note})", self.source))
                continue
            if not r.applies or r.level is None:
                continue
            if not self.requirement_ids and r.mode not in modes_of_axis:
                continue
            rows.append(CheckResult(
                f"MIL-F-8785C {r.id}", None, float(r.level), float(self.level),
                r.level <= self.level,
                f"{r.id} ({r.clause}): value {fmt(r.value, r.units)}, Level "
                f"{r.level if r.level <= 3 else 'worse than 3'} (Level {self.level} "
                f"required)", self.source, level_margin(r, self.level)))
        return rows


def level_margin(r: Any, level: int) -> float | None:
    """Normalised margin of a LevelResult against Level ``level``: the distance to that
    Level's boundary over the boundary's size (> 0 inside), None without a measured value."""
    iv = r.bounds.get(level)
    if iv is None or r.value is None:
        return None
    _, _, margin = iv.check(float(r.value))
    edges = [abs(b) for b in (iv.lo, iv.hi) if b is not None and math.isfinite(b)]
    scale = max(min(edges), 1e-3) if edges else 1.0
    return float(margin / scale) if math.isfinite(margin) else margin
