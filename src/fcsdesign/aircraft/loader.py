"""Load an aircraft data file (YAML) into a frozen :class:`~fcsdesign.aircraft.model.Aircraft`.

Every value is converted to SI and radians here, at the edge. A malformed file raises one
:class:`~fcsdesign.errors.DataError` naming the file, the key path, the value received and
what was expected; the loader never returns a half-filled object.
"""

from __future__ import annotations

import difflib
import hashlib
import math
import re
from pathlib import Path
from typing import Any

import numpy as np
import yaml
from pydantic import ValidationError

from fcsdesign.aircraft import schema
from fcsdesign.aircraft.atmosphere import isa, speed_of_sound
from fcsdesign.aircraft.derivatives import (
    DIM_KEYS,
    NONDIM_KEYS,
    denormalise,
    lateral_from_nondim,
    longitudinal_from_nondim,
    us_to_si,
)
from fcsdesign.aircraft.model import Aircraft, Condition, Geometry, Inertia, PublishedPlant
from fcsdesign.conventions import LATERAL_STATES, LONGITUDINAL_STATES
from fcsdesign.errors import DataError
from fcsdesign.units import FT, G0, LBF, SLUG, SLUG_FT2, SLUG_FT3

_LENGTH_STATES = {"u", "w", "v", "h"}


class _Loader(yaml.SafeLoader):
    """SafeLoader with YAML 1.2 floats: ``2.83e6`` and ``1e-3`` are numbers, not strings."""


_Loader.add_implicit_resolver(
    "tag:yaml.org,2002:float",
    re.compile(r"""^(?:[-+]?(?:[0-9][0-9_]*)\.[0-9_]*(?:[eE][-+]?[0-9]+)?
    |[-+]?(?:[0-9][0-9_]*)(?:[eE][-+]?[0-9]+)
    |\.[0-9_]+(?:[eE][-+]?[0-9]+)?
    |[-+]?\.(?:inf|Inf|INF)
    |\.(?:nan|NaN|NAN))$""", re.X),
    list("-+0123456789."),
)


def load_aircraft(path: str | Path) -> Aircraft:
    """Load and validate an aircraft data file (format: ``docs/aircraft-data.md``).

    Values are converted to SI and radians (``units: US`` files: ft, slug, lbf), derivatives
    are checked for sign and magnitude, and nondimensional derivatives are made dimensional
    (Etkin & Reid 1996 §4.4, Tables 4.4 and 4.5).

    Parameters
    ----------
    path : str or pathlib.Path
        The YAML data file, e.g. ``aircraft_data/b747_cruise.yaml``
        (:func:`fcsdesign.bundled.aircraft_file` finds the built-in ones).

    Returns
    -------
    Aircraft
        The aircraft with its named flight conditions.

    Raises
    ------
    DataError
        For an unreadable file, invalid YAML, a missing or unknown key or a non-physical
        value; the message names the file, the key, the value and what was expected.
    """
    path = Path(path)
    try:
        raw_bytes = path.read_bytes()
    except OSError as exc:
        raise DataError(path, "", None, f"a readable file ({exc.strerror})") from None
    try:
        raw = yaml.load(raw_bytes, Loader=_Loader)  # noqa: S506 (safe loader)
    except yaml.YAMLError as exc:
        mark = getattr(exc, "problem_mark", None)
        where = f"line {mark.line + 1}" if mark else "YAML"
        raise DataError(path, where, "unparsable YAML", f"valid YAML ({exc})") from None
    if not isinstance(raw, dict):
        raise DataError(
            path, "", raw, "a YAML mapping with keys format, name, mil_class, category, units, "
            "geometry, mass, inertia, conditions (see docs/aircraft-data.md)"
        )
    try:
        data = schema.AircraftIn.model_validate(raw)
    except ValidationError as exc:
        raise _data_error(path, raw, exc) from None
    return _build(path, data, hashlib.sha256(raw_bytes).hexdigest())


def _data_error(path: Path, raw: Any, exc: ValidationError) -> DataError:
    errors = exc.errors(include_url=False)
    err = errors[0]
    tags = {"nondimensional", "dimensional", "matrices", "function-after", "list", "dict"}
    loc = [str(p) for p in err["loc"] if str(p) not in tags and not str(p).startswith("function")]
    key = ".".join(loc)
    kind = err["type"]
    received = err.get("input")
    if kind == "extra_forbidden":
        allowed = _allowed_keys(raw, loc[:-1])
        close = difflib.get_close_matches(loc[-1], allowed, n=1)
        hint = f"did you mean {close[0]!r}? " if close else ""
        expected = f"a known key ({hint}allowed here: {', '.join(sorted(allowed))})"
        received = loc[-1]
        key = ".".join(loc[:-1] + [loc[-1]])
    elif kind == "missing":
        expected, received = "this key to be present", "<missing>"
    elif kind.startswith("literal_error"):
        expected = "one of " + err["ctx"]["expected"]
    elif kind in ("float_type", "int_type", "float_parsing"):
        expected = "a number"
    elif kind == "greater_than":
        expected = f"> {err['ctx']['gt']} (a physical value)"
    elif kind == "finite_number":
        expected = "a finite number (not NaN or infinity)"
    elif kind == "union_tag_not_found":
        expected = "a key form: nondimensional, dimensional or matrices"
        received = "<missing>"
        key = key + ".form"
    elif kind == "union_tag_invalid":
        expected = "form: nondimensional, dimensional or matrices"
        received = err["ctx"].get("tag")
        key = key + ".form"
    elif kind == "value_error":
        expected = str(err["ctx"]["error"])
        received = _short(received)
    else:
        expected = err["msg"]
    more = len(errors) - 1
    if more:
        expected += f" [and {more} more problem{'s' if more > 1 else ''} in this file]"
    return DataError(path, key or "<top level>", received, expected)


def _short(value: Any) -> Any:
    if isinstance(value, dict):
        return "{" + ", ".join(f"{k}: ..." for k in list(value)[:6]) + "}"
    return value


def _allowed_keys(raw: Any, loc: list[str]) -> list[str]:
    """The keys accepted at ``loc`` (the parent of the unknown key), for 'did you mean'."""
    models = {"geometry": schema.GeometryIn, "mass": schema.MassIn, "inertia": schema.InertiaIn}
    if not loc:
        return list(schema.AircraftIn.model_fields)
    if len(loc) == 1 and loc[0] in models:
        return list(models[loc[0]].model_fields)
    if loc[0] == "conditions" and len(loc) == 2:
        return list(schema.ConditionIn.model_fields)
    if loc[0] == "conditions" and len(loc) == 3 and loc[2] in ("longitudinal", "lateral"):
        try:
            form = raw["conditions"][loc[1]][loc[2]]["form"]
        except (KeyError, TypeError):
            return []
        axis = loc[2]
        if form == "nondimensional":
            keys = list(NONDIM_KEYS[axis])
        elif form == "dimensional":
            keys = list(DIM_KEYS[axis]) + ["normalised"]
        else:
            keys = ["states", "inputs", "A", "B"]
        return keys + ["form", "axes", "source", "derived"]
    return []


def _build(path: Path, d: schema.AircraftIn, sha: str) -> Aircraft:
    us = d.units == "US"
    L = FT if us else 1.0
    g = d.gravity * L if d.gravity else G0
    mass = d.mass.m * (SLUG if us else 1.0) if d.mass.m else d.mass.W * (LBF if us else 1.0) / g
    inertia_scale = SLUG_FT2 if us else 1.0
    geometry = Geometry(S=d.geometry.S * L**2, b=d.geometry.b * L, cbar=d.geometry.cbar * L)
    conditions = {}
    for name, c in d.conditions.items():
        conditions[name] = _condition(path, d, name, c, L, g, mass, geometry, inertia_scale)
    return Aircraft(
        name=d.name, mil_class=d.mil_class, category=d.category, conditions=conditions,
        source=d.source, path=str(path), sha256=sha,
    )


def _condition(path, d, name, c, L, g, mass, geometry, inertia_scale) -> Condition:
    us = d.units == "US"
    key = f"conditions.{name}"
    altitude = c.altitude * L
    if c.rho is not None:
        rho = c.rho * (SLUG_FT3 if us else 1.0)
    else:
        try:
            rho = isa(altitude)[2]
        except ValueError:
            raise DataError(path, f"{key}.altitude", c.altitude, "an ISA altitude (-1000..32000 "
                            f"m{', -3281..104987 ft' if us else ''}) or an explicit rho") from None
    if c.V is not None:
        V = c.V * L
    else:
        try:
            V = c.mach * speed_of_sound(altitude)
        except ValueError:
            raise DataError(path, f"{key}.altitude", c.altitude, "an ISA altitude (-1000..32000 "
                            f"m{', -3281..104987 ft' if us else ''}) to convert mach, or a true "
                            "airspeed V") from None
    mach = c.mach if c.mach is not None else None
    theta0 = c.theta0 if c.theta0 is not None else math.radians(c.theta0_deg or 0.0)
    alpha0 = c.alpha0 if c.alpha0 is not None else math.radians(c.alpha0_deg or 0.0)
    axes = {blk.axes for blk in (c.longitudinal, c.lateral) if blk is not None}
    if len(axes) > 1:
        raise DataError(path, f"{key}.lateral.axes", sorted(axes)[1],
                        "the same axes for the longitudinal and lateral blocks")
    axes_used = axes.pop()
    if axes_used == "body" and c.alpha0 is None and c.alpha0_deg is None:
        raise DataError(path, f"{key}.alpha0_deg", "<missing>", "the trim angle of attack for "
                        "body-axis data (U0 = V cos alpha0, W0 = V sin alpha0)")
    if d.inertia.axes != axes_used and c.alpha0 is None and c.alpha0_deg is None:
        raise DataError(path, f"{key}.alpha0_deg", "<missing>", f"the trim angle of attack to "
                        f"rotate the {d.inertia.axes}-axis inertias into {axes_used} axes")
    inertia = _inertia(d.inertia, inertia_scale, axes_used, alpha0, path, key)
    base = dict(
        name=name, altitude=altitude, V=V, rho=rho, theta0=theta0, alpha0=alpha0, mass=mass,
        g=g, geometry=geometry, inertia=inertia, axes=axes_used, mach=mach, CL=c.CL, CD=c.CD,
    )
    probe = Condition(**base)
    derivatives: dict[str, float] = {}
    plants: dict[str, PublishedPlant] = {}
    derived: list[str] = []
    sources = {"aircraft": d.source, "geometry": d.geometry.source, "mass": d.mass.source,
               "inertia": d.inertia.source, "condition": c.source}
    for axis in ("longitudinal", "lateral"):
        blk = getattr(c, axis)
        if blk is None:
            continue
        sources[axis] = blk.source
        derived += [f"{axis}.{k}" for k in blk.derived]
        if blk.form == "matrices":
            plants[axis] = _published(path, f"{key}.{axis}", axis, blk, L, probe)
            continue
        if blk.form == "nondimensional":
            if blk.axes == "body":
                raise DataError(path, f"{key}.{axis}.axes", "body", "stability axes for "
                                "nondimensional derivatives (Etkin Table 4.4 assumes W0 = 0); "
                                "give body-axis data in dimensional form")
            vals = blk.model_dump(exclude={"form", "axes", "source", "derived"})
            if axis == "longitudinal":
                derivatives.update(longitudinal_from_nondim(
                    vals, rho, V, geometry.S, geometry.cbar, probe.CW0, theta0))
            else:
                derivatives.update(lateral_from_nondim(vals, rho, V, geometry.S, geometry.b))
        else:
            vals = blk.model_dump(exclude={"form", "axes", "source", "derived", "normalised"})
            for k in DIM_KEYS[axis]:
                v = vals[k]
                if blk.normalised:
                    # per unit mass / inertia in the file's own units, then to SI below
                    v = denormalise(k, v, mass / (SLUG if us else 1.0),
                                    d.inertia.Ix, d.inertia.Iy, d.inertia.Iz)
                derivatives[k] = us_to_si(k, v) if us else v
    if d.aileron_sign == "etkin":
        for k in ("Y_da", "L_da", "N_da"):
            if k in derivatives:
                derivatives[k] = -derivatives[k]
        if "lateral" in plants:
            p = plants["lateral"]
            if "delta_a" in p.inputs:
                B = p.B.copy()
                B[:, p.inputs.index("delta_a")] *= -1.0
                plants["lateral"] = PublishedPlant(**{**p.__dict__, "B": B})
    _check_signs(path, key, derivatives)
    return Condition(
        **base, derivatives=derivatives, longitudinal_plant=plants.get("longitudinal"),
        lateral_plant=plants.get("lateral"), derived=tuple(derived), sources=sources,
        trim=dict(c.trim), provenance=dict(c.provenance),
    )


def _check_signs(path: Path, key: str, der: dict[str, float]) -> None:
    """Physical sanity checks that catch sign typos (Etkin & Reid 1996, ch. 5)."""
    checks = (("M_q", "< 0 (pitch damping)"), ("L_p", "< 0 (roll damping)"),
              ("N_r", "< 0 (yaw damping)"))
    for k, expected in checks:
        if k in der and der[k] > 0:
            raise DataError(path, f"{key}: derived {k}", der[k], expected)


def _inertia(i: schema.InertiaIn, scale: float, axes: str, alpha0: float, path, key) -> Inertia:
    Ix, Iy, Iz, Ixz = (v * scale for v in (i.Ix, i.Iy, i.Iz, i.Ixz))
    if i.axes == axes:
        return Inertia(Ix, Iy, Iz, Ixz)
    # Rotation about y by the trim angle of attack, body → stability (or back):
    # I_x' = I_x cos²ε + I_z sin²ε − I_zx sin 2ε, I_z' = I_x sin²ε + I_z cos²ε + I_zx sin 2ε,
    # I_zx' = I_zx cos 2ε + ½ (I_x − I_z) sin 2ε, with ε = α0 (body→stability) or −α0.
    eps = alpha0 if i.axes == "body" else -alpha0
    c2, s2, s2e, c2e = math.cos(eps) ** 2, math.sin(eps) ** 2, math.sin(2 * eps), math.cos(2 * eps)
    return Inertia(
        Ix * c2 + Iz * s2 - Ixz * s2e, Iy, Ix * s2 + Iz * c2 + Ixz * s2e,
        Ixz * c2e + 0.5 * (Ix - Iz) * s2e,
    )


def _published(path, key, axis, blk, L, cond: Condition) -> PublishedPlant:
    """Map a printed (A, B) onto the canonical states in SI (x_c = M x_p)."""
    printed = tuple(blk.states)
    canonical = LONGITUDINAL_STATES if axis == "longitudinal" else LATERAL_STATES
    extra = "h" if axis == "longitudinal" else "psi"
    alias = {"alpha": "w", "beta": "v"}
    mapped = [alias.get(s, s) for s in printed]
    core = [s for s in mapped if s != extra]
    if sorted(core) != sorted(canonical) or len(core) != len(canonical):
        raise DataError(path, f"{key}.states", list(printed), f"each of {list(canonical)} once "
                        "(w may be given as alpha, v as beta), optionally " + extra)
    order = list(canonical) + ([extra] if extra in mapped else [])
    n = len(order)
    A_p = np.asarray(blk.A, float)
    B_p = np.asarray(blk.B, float).reshape(n, len(blk.inputs))
    # US → SI on the printed states (velocities and heights in ft → m).
    s_units = np.array([L if s in _LENGTH_STATES else 1.0 for s in printed])
    A_p = (s_units[:, None] * A_p) / s_units[None, :]
    B_p = s_units[:, None] * B_p
    M = np.zeros((n, n))
    for j, s in enumerate(printed):
        i = order.index(alias.get(s, s))
        if s == "alpha":  # w = (V²/U0) Δα + (W0/U0) Δu   (linearised α = atan(w/u))
            M[i, j] = cond.V**2 / cond.U0
        elif s == "beta":  # v = V β (Etkin & Reid 1996, eq. 4.3,3, linearised)
            M[i, j] = cond.V
        else:
            M[i, j] = 1.0
    if "alpha" in printed and cond.W0 != 0.0:
        M[order.index("w"), printed.index("u")] = cond.W0 / cond.U0
    A = M @ A_p @ np.linalg.inv(M)
    B = M @ B_p
    inputs_canon = [u for u in ("delta_e", "delta_t", "delta_a", "delta_r") if u in blk.inputs]
    B = B[:, [list(blk.inputs).index(u) for u in inputs_canon]] if inputs_canon else B
    if not np.all(np.isfinite(A)) or not np.all(np.isfinite(B)):
        raise DataError(path, f"{key}.A", "non-finite entries", "finite numbers")
    if axis == "longitudinal":  # the printed gravity column must match g and theta0
        for row, want in (("u", -cond.g * np.cos(cond.theta0)),
                          ("w", -cond.g * np.sin(cond.theta0))):
            got = A[order.index(row), order.index("theta")]
            if abs(got - want) > 0.02 * cond.g:  # 2 %: room for X_wdot, Z_wdot/m terms
                raise DataError(path, f"{key}.A[{row}, theta]", round(float(got), 6),
                                f"{want:.6g} m/s^2 = -g {'cos' if row == 'u' else 'sin'}"
                                "(theta0) (the printed matrix and the condition's theta0 / "
                                "gravity disagree; in stability axes theta0 is the flight-path "
                                "angle)")
    return PublishedPlant(axis=axis, states=tuple(order), inputs=tuple(inputs_canon), A=A, B=B,
                          printed_states=printed, source=blk.source)
