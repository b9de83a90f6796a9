"""Physical ranges of the values in an aircraft data file, each with the reason for its limits.

The schema (:mod:`fcsdesign.aircraft.schema`) checks types, signs and shapes; this module
checks that each number is one an airplane can have, so that a unit slip, a lost exponent or
a broken export (``V: 1e300``, ``b: 1e-300``) is stopped at the loader with the key and the
allowed range, instead of overflowing or dividing by zero in the analysis. The ranges are wide
on purpose: a factor of several beyond the smallest model airplane and the largest airplane
built (Antonov An-225: 640 t, 88 m span; Airbus A380: 845 m² wing; North American X-15: Mach
6.7). :func:`raw_problems` checks the file as read (in its own units);
:func:`derivative_problems` checks the dimensional derivatives, per unit mass or inertia, once
they are in SI.
"""

from __future__ import annotations

import math
from collections.abc import Iterator, Mapping
from dataclasses import dataclass
from typing import Any

from fcsdesign.aircraft.derivatives import DIM_KEYS, NONDIM_KEYS
from fcsdesign.units import FT, LBF, SLUG, SLUG_FT2, SLUG_FT3

Problem = tuple[str, Any, str]  # (key, value received, what was expected)


@dataclass(frozen=True)
class Range:
    """Allowed interval lo <= |x| <= hi (``magnitude``) or lo <= x <= hi, in SI ``unit``."""

    lo: float
    hi: float
    unit: str
    reason: str
    dimension: str = ""  # length, speed, area, density, mass, force, inertia, accel, angle
    magnitude: bool = False


#: SI value per file unit, by dimension (US customary: ft, slug, lbf; angles in rad or deg).
_US = {"length": FT, "speed": FT, "accel": FT, "area": FT**2, "density": SLUG_FT3,
       "mass": SLUG, "force": LBF, "inertia": SLUG_FT2}
_US_UNIT = {"length": "ft", "speed": "ft/s", "accel": "ft/s^2", "area": "ft^2",
            "density": "slug/ft^3", "mass": "slug", "force": "lbf", "inertia": "slug ft^2"}

_SPEED = Range(0.5, 3000.0, "m/s", "an airplane's speed in flight: 0.5 m/s to Mach 9 (the X-15 "
               "flew Mach 6.7)", "speed")
_ANGLE = Range(0.0, math.radians(85.0), "rad", "a steady reference flight: the lateral "
               "equations use tan(theta0) and sec(theta0)", "angle", magnitude=True)
_INERTIA = Range(1e-6, 1e10, "kg m^2", "a model airplane's to 100 times the B-747's "
                 "(I_z = 6.7e7 kg m^2)", "inertia")
_COEFF = Range(0.0, 100.0, "", "ten times the largest published stability or control "
               "derivative (the B-747's C_mq is -23.9)", magnitude=True)
_MATRIX = Range(0.0, 1e6, "", "an entry of a rigid-body airplane model (in SI below about "
                "1e4: U0 <= 3000 m/s, g, and derivatives per unit mass or inertia)",
                magnitude=True)
_ENVELOPE = Range(0.5, 3000.0, "m/s", "an equivalent airspeed of the flight envelope", "speed")

TOP = {
    "gravity": Range(1.0, 30.0, "m/s^2", "gravitational acceleration (9.78-9.83 m/s^2 on Earth; "
                     "beyond 30 it is probably in the other unit system)", "accel"),
}
GEOMETRY = {
    "S": Range(0.01, 5000.0, "m^2", "a wing reference area: a model airplane's to six times the "
               "A380's 845 m^2", "area"),
    "b": Range(0.1, 250.0, "m", "a wing span: a model airplane's to three times the An-225's "
               "88 m", "length"),
    "cbar": Range(0.01, 100.0, "m", "a mean aerodynamic chord: a model airplane's to ten times "
                  "the B-747's 8.3 m", "length"),
}
MASS = {
    "m": Range(0.05, 2.0e6, "kg", "a model airplane's to three times the An-225's 640 t",
               "mass"),
    "W": Range(0.5, 2.0e7, "N", "the weight of a model airplane to three times the An-225's "
               "(6.3e6 N)", "force"),
}
INERTIA = {"Ix": _INERTIA, "Iy": _INERTIA, "Iz": _INERTIA,
           "Ixz": Range(0.0, 1e10, "kg m^2", "a product of inertia no larger than the moments "
                        "(I_x I_z > I_xz^2)", "inertia", magnitude=True)}
CONDITION = {
    "V": _SPEED,
    "mach": Range(0.01, 10.0, "", "a flight Mach number (the X-15 flew Mach 6.7)"),
    "rho": Range(1e-5, 2.0, "kg/m^3", "air density between about 80 km altitude and 1.6 times "
                 "the sea-level value", "density"),
    "altitude": Range(-1000.0, 1.0e5, "m", "an altitude between 1000 m below sea level and "
                      "100 km (the Karman line)", "length"),
    "theta0": _ANGLE, "alpha0": _ANGLE,
    "theta0_deg": Range(0.0, 85.0, "deg", _ANGLE.reason, magnitude=True),
    "alpha0_deg": Range(0.0, 85.0, "deg", "a trim angle of attack below 85 deg (steady "
                        "flight)", magnitude=True),
    "CL": Range(0.0, 10.0, "", "a trim lift coefficient (C_L,max of a high-lift wing is about "
                "3)", magnitude=True),
    "CD": Range(0.0, 5.0, "", "a trim drag coefficient (a flat plate's is about 2)",
                magnitude=True),
}
CONTROL = {
    "max_deg": Range(0.0, 90.0, "deg", "a control-surface travel"),
    "min_deg": Range(-90.0, 0.0, "deg", "a control-surface travel"),
    "rate_max_deg_s": Range(0.0, 1000.0, "deg/s", "a surface rate (fast fly-by-wire actuators "
                            "move about 100 deg/s)"),
}
ENVELOPE = {k: _ENVELOPE for k in ("V_min", "Vo_min", "Vo_max", "V_max")}
ENVELOPE_KT = {f"{k}_kt": Range(1.0, 5800.0, "kt", "an equivalent airspeed of the flight "
                                "envelope (0.5 to 3000 m/s)") for k in ENVELOPE}

#: Per-unit-mass (X, Y, Z) or per-unit-inertia (L, M, N) limits of the dimensional
#: derivatives in SI, by family: (limit, unit of the normalised value).
_NORMALISED = {
    **{k: (100.0, "1/s") for k in ("X_u", "X_w", "Z_u", "Z_w", "Y_v")},
    **{k: (1.0e4, "m/s per rad/s") for k in ("X_q", "Z_q", "Y_p", "Y_r")},
    **{k: (10.0, "") for k in ("X_wdot", "Z_wdot")},
    **{k: (10.0, "1/(m s)") for k in ("M_u", "M_w", "L_v", "N_v")},
    **{"M_wdot": (10.0, "1/m")},
    **{k: (1.0e3, "1/s") for k in ("M_q", "L_p", "L_r", "N_p", "N_r")},
    **{k: (1.0e4, "m/s^2 per rad") for k in ("X_de", "Z_de", "Y_da", "Y_dr")},
    **{k: (1.0e4, "m/s^2 per unit throttle") for k in ("X_dt", "Z_dt")},
    **{k: (1.0e4, "1/s^2 per rad") for k in ("M_de", "L_da", "L_dr", "N_da", "N_dr")},
    **{"M_dt": (1.0e4, "1/s^2 per unit throttle")},
}
_NORMALISED_REASON = ("ten times any rigid airplane's (a light airplane's L_p/I_x is about "
                      "-10 1/s, its M_de/I_y about -30 1/s^2)")


def _number(x: Any) -> bool:
    return isinstance(x, (int, float)) and not isinstance(x, bool)


def check(key: str, value: Any, rng: Range, us: bool = False) -> Problem | None:
    """The problem with ``value`` (in the file's units) against ``rng``, or None. NaN and
    non-numbers are left to the schema."""
    if not _number(value) or not math.isfinite(value):
        return None
    factor = _US.get(rng.dimension, 1.0) if us else 1.0
    if rng.lo <= (abs(value) if rng.magnitude else value) * factor <= rng.hi:
        return None
    unit = f" {_US_UNIT[rng.dimension]}" if factor != 1.0 else (f" {rng.unit}" if rng.unit
                                                                   else "")
    lo, hi = _g(rng.lo / factor), _g(rng.hi / factor)
    name = key.rsplit(".", 1)[-1]
    if rng.magnitude:
        span = f"|{name}| <= {hi}{unit}" if rng.lo == 0 else f"{lo} <= |{name}| <= {hi}{unit}"
    else:
        span = f"{lo} to {hi}{unit}"
    if factor != 1.0:
        span += f" ({_g(rng.lo)} to {_g(rng.hi)} {rng.unit})"
    return key, value, f"{span}: {rng.reason}"


def _g(x: float) -> str:
    return f"{x:.4g}"


def raw_problems(raw: Mapping[str, Any]) -> list[Problem]:
    """Every out-of-range number of a file as read (its ``units``), by key path."""
    if not isinstance(raw, Mapping):
        return []
    us = raw.get("units") == "US"
    out: list[Problem] = []
    out += _section(raw, "", TOP, us)
    for name, table in (("geometry", GEOMETRY), ("mass", MASS), ("inertia", INERTIA),
                        ("envelope", {**ENVELOPE, **ENVELOPE_KT})):
        out += _section(raw.get(name), f"{name}.", table, us)
    controls = raw.get("controls")
    if isinstance(controls, Mapping):
        for surface, limits in controls.items():
            out += _section(limits, f"controls.{surface}.", CONTROL, us)
    conditions = raw.get("conditions")
    if isinstance(conditions, Mapping):
        for name, c in conditions.items():
            out += _condition(c, f"conditions.{name}.", us)
    return out


def _section(d: Any, prefix: str, table: Mapping[str, Range], us: bool) -> list[Problem]:
    if not isinstance(d, Mapping):
        return []
    return [p for k, rng in table.items() if (p := check(prefix + k, d.get(k), rng, us))]


def _condition(c: Any, prefix: str, us: bool) -> list[Problem]:
    if not isinstance(c, Mapping):
        return []
    out = _section(c, prefix, CONDITION, us)
    for name, table in (("mass", MASS), ("inertia", INERTIA),
                        ("envelope", {**ENVELOPE, **ENVELOPE_KT})):
        out += _section(c.get(name), f"{prefix}{name}.", table, us)
    for axis in ("longitudinal", "lateral"):
        blk = c.get(axis)
        if not isinstance(blk, Mapping):
            continue
        key = f"{prefix}{axis}."
        if blk.get("form") == "nondimensional":
            out += [p for k in NONDIM_KEYS[axis] if (p := check(key + k, blk.get(k), _COEFF))]
        elif blk.get("form") == "matrices":
            out += list(_matrix(blk, key))
    return out


def _matrix(blk: Mapping[str, Any], key: str) -> Iterator[Problem]:
    for name in ("A", "B"):
        rows = blk.get(name)
        if not isinstance(rows, list):
            continue
        for i, row in enumerate(rows):
            if not isinstance(row, list):
                continue
            for j, x in enumerate(row):
                p = check(f"{key}{name}[{i}][{j}]", x, _MATRIX)
                if p:
                    yield p


def derivative_problems(derivatives: Mapping[str, float], mass: float, inertia: Any,
                        key: str, axis: str, derived: bool) -> list[Problem]:
    """Dimensional derivatives (SI, unnormalised) beyond the per-unit-mass or per-unit-inertia
    limits of their family. ``key`` is the axis block's key path; ``derived`` says the values
    were converted from nondimensional coefficients (the message then names them so)."""
    scale = {"X": mass, "Y": mass, "Z": mass, "L": inertia.Ix, "M": inertia.Iy, "N": inertia.Iz}
    per = {"X": "m", "Y": "m", "Z": "m", "L": "I_x", "M": "I_y", "N": "I_z"}
    out = []
    for k in DIM_KEYS[axis]:
        if k not in derivatives:
            continue
        limit, unit = _NORMALISED[k]
        v = derivatives[k] / scale[k[0]]
        if math.isfinite(v) and abs(v) <= limit:
            continue
        where = f"{key} (derived {k})" if derived else f"{key}.{k}"
        out.append((where, float(derivatives[k]), f"|{k}/{per[k[0]]}| <= {limit:g} {unit} in "
                    f"SI (got {v:.4g}): {_NORMALISED_REASON}"))
    return out
