"""Open-loop modes of a JSBSim model over a small flight envelope (altitude x airspeed grid).

Each grid point is trimmed and linearized (:mod:`fcsdesign.jsbsim.linearize`) and the
modes of its longitudinal and lateral plants identified with :func:`fcsdesign.modes`.  A
point that cannot be trimmed is kept with its error message (``ok`` false), so one corner
of the grid beyond the thrust or lift limit does not lose the rest.
"""

from __future__ import annotations

import math
import os
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

from fcsdesign.analysis.modes import Mode, ModeTable, modes
from fcsdesign.errors import DesignError, FcsError
from fcsdesign.jsbsim.linearize import linearize_trimmed, quiet_stdout
from fcsdesign.jsbsim.model import jsbsim_version, load_fdm, resolve_model
from fcsdesign.jsbsim.trim import TrimRequest, trim

#: Modal quantities tabulated per point: (mode, attribute) in SI.
TABLE_FIELDS = (
    ("short_period", "omega_n"),
    ("short_period", "zeta"),
    ("phugoid", "omega_n"),
    ("phugoid", "zeta"),
    ("dutch_roll", "omega_n"),
    ("dutch_roll", "zeta"),
    ("roll", "time_constant"),
    ("spiral", "eigenvalue"),  # real root, 1/s: < 0 convergent, > 0 divergent
)


@dataclass(frozen=True)
class EnvelopePoint:
    """One grid point: the request, and the trim and modes when it trimmed."""

    altitude_ft: float
    speed_kt: float
    calibrated: bool
    ok: bool
    error: str | None
    V: float | None  # m/s TAS at the trim
    mach: float | None
    alpha: float | None  # rad
    throttle: float | None
    longitudinal: ModeTable | None
    lateral: ModeTable | None

    def mode(self, name: str) -> Mode | None:
        """The named mode (short_period, phugoid, dutch_roll, roll, spiral) or None."""
        for table in (self.longitudinal, self.lateral):
            if table is not None:
                m = getattr(table, name, None)
                if m is not None:
                    return m
        return None

    def value(self, mode: str, attribute: str) -> float | None:
        """A modal quantity (SI), or None; ``"eigenvalue"`` is the real part of the first root."""
        m = self.mode(mode)
        if m is not None and attribute == "eigenvalue":
            v = float(m.eigenvalues[0].real) if m.eigenvalues else None
        else:
            v = getattr(m, attribute, None) if m is not None else None
        return None if v is None or not math.isfinite(v) else float(v)

    def to_dict(self) -> dict[str, Any]:
        return {
            "altitude_ft": self.altitude_ft,
            "speed_kt": self.speed_kt,
            "calibrated": self.calibrated,
            "ok": self.ok,
            "error": self.error,
            "V": self.V,
            "mach": self.mach,
            "alpha_deg": None if self.alpha is None else math.degrees(self.alpha),
            "throttle": self.throttle,
            "longitudinal": None if self.longitudinal is None else self.longitudinal.to_dict(),
            "lateral": None if self.lateral is None else self.lateral.to_dict(),
            "table": {f"{m}.{a}": self.value(m, a) for m, a in TABLE_FIELDS},
        }


@dataclass(frozen=True)
class Envelope:
    """Open-loop modes over an altitude x speed grid of one JSBSim model."""

    model: str
    jsbsim_version: str
    altitudes_ft: tuple[float, ...]
    speeds_kt: tuple[float, ...]
    calibrated: bool
    fcs_feedback: str
    points: tuple[EnvelopePoint, ...]
    altitude_state: bool = True  # h kept in the longitudinal plant

    def point(self, altitude_ft: float, speed_kt: float) -> EnvelopePoint:
        for p in self.points:
            if p.altitude_ft == altitude_ft and p.speed_kt == speed_kt:
                return p
        raise DesignError(
            f"envelope of {self.model!r}: no point at {altitude_ft} ft, {speed_kt} kt; "
            f"expected altitudes {list(self.altitudes_ft)} and speeds {list(self.speeds_kt)}"
        )

    def to_dict(self) -> dict[str, Any]:
        return {
            "model": self.model,
            "jsbsim_version": self.jsbsim_version,
            "altitudes_ft": list(self.altitudes_ft),
            "speeds_kt": list(self.speeds_kt),
            "calibrated": self.calibrated,
            "fcs_feedback": self.fcs_feedback,
            "altitude_state": self.altitude_state,
            "points": [p.to_dict() for p in self.points],
        }

    def table(self) -> str:
        """Plain-text table: one row per point, modal frequency, damping, time constants."""
        kind = "CAS" if self.calibrated else "TAS"
        head = (
            f"{'h ft':>7} {'V kt ' + kind:>9} {'Mach':>6} {'sp wn':>7} {'sp zeta':>7} "
            f"{'ph wn':>7} {'ph zeta':>7} {'dr wn':>7} {'dr zeta':>7} {'roll tau':>8} "
            f"{'spiral 1/s':>10}"
        )
        lines = [head, "-" * len(head)]
        for p in self.points:
            if not p.ok:
                lines.append(f"{p.altitude_ft:7.0f} {p.speed_kt:9.1f}  no trim: {p.error}")
                continue

            def f(m: str, a: str, w: int, p: EnvelopePoint = p) -> str:
                v = p.value(m, a)
                return f"{'-':>{w}}" if v is None else f"{v:{w}.4g}"

            lines.append(
                f"{p.altitude_ft:7.0f} {p.speed_kt:9.1f} {p.mach:6.3f} "
                f"{f('short_period', 'omega_n', 7)} {f('short_period', 'zeta', 7)} "
                f"{f('phugoid', 'omega_n', 7)} {f('phugoid', 'zeta', 7)} "
                f"{f('dutch_roll', 'omega_n', 7)} {f('dutch_roll', 'zeta', 7)} "
                f"{f('roll', 'time_constant', 8)} {f('spiral', 'eigenvalue', 10)}"
            )
        return "\n".join(lines)

    def __str__(self) -> str:
        return (
            f"JSBSim {self.model!r} open-loop modes (FCS feedback {self.fcs_feedback}; "
            f"longitudinal {'with h' if self.altitude_state else '4-state, h truncated'}); "
            "wn rad/s, roll tau s, spiral root 1/s (> 0 divergent)\n" + self.table()
        )


def envelope(
    model: str,
    altitudes_ft: Sequence[float] = (5000.0, 20000.0, 35000.0),
    speeds_kt: Sequence[float] = (250.0, 300.0, 350.0, 400.0),
    *,
    calibrated: bool = False,
    gamma_deg: float = 0.0,
    aircraft_dir: str | os.PathLike[str] | None = None,
    fcs_feedback: str = "remove",
    altitude: bool = True,
) -> Envelope:
    """Trim, linearize and analyse ``model`` on the grid ``altitudes_ft x speeds_kt``.

    ``altitude`` (default) keeps h in the longitudinal plant, so the phugoid includes the
    density and thrust gradient with height (docs/jsbsim.md); False gives the 4-state
    [u, w, q, theta] modes.
    """
    if not altitudes_ft or not speeds_kt:
        raise DesignError(
            f"envelope grid altitudes_ft = {list(altitudes_ft)}, speeds_kt = {list(speeds_kt)}; "
            "expected at least one altitude and one speed"
        )
    fdm = load_fdm(model, aircraft_dir)
    name = resolve_model(model, aircraft_dir)[0]
    version = ""
    points = []
    for h in altitudes_ft:
        for v in speeds_kt:
            try:
                req = TrimRequest(float(h), float(v), float(gamma_deg), calibrated)
                with quiet_stdout():
                    t = trim(fdm, name, req)
                lin = linearize_trimmed(fdm, t, fcs_feedback=fcs_feedback, altitude=altitude)
                version = lin.jsbsim_version
                points.append(
                    EnvelopePoint(
                        float(h), float(v), calibrated, True, None, t.V, t.mach, t.alpha,
                        t.throttle, modes(lin.longitudinal), modes(lin.lateral),
                    )
                )
            except FcsError as exc:
                points.append(
                    EnvelopePoint(
                        float(h), float(v), calibrated, False, str(exc), None, None, None,
                        None, None, None,
                    )
                )
    if not version:
        version = jsbsim_version()
    return Envelope(
        model=name,
        jsbsim_version=version,
        altitudes_ft=tuple(float(h) for h in altitudes_ft),
        speeds_kt=tuple(float(v) for v in speeds_kt),
        calibrated=calibrated,
        fcs_feedback="removed" if fcs_feedback == "remove" else "kept",
        points=tuple(points),
        altitude_state=bool(altitude),
    )
