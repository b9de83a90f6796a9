"""Load an aircraft data file (YAML) into a frozen :class:`~fcsdesign.aircraft.model.Aircraft`.

Every value is converted to SI and radians here, at the edge. A malformed file raises one
:class:`~fcsdesign.errors.DataError` naming the file and, for every problem found in it (the
schema's, the physical ranges' of :mod:`fcsdesign.aircraft.ranges`, and the assembly's), the
key path, the value received and what was expected; the loader never returns a half-filled
object. A control the file gives no derivative for is absent from the condition (not zero).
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

from fcsdesign.aircraft import ranges, schema
from fcsdesign.aircraft.atmosphere import isa, speed_of_sound
from fcsdesign.aircraft.coupled_schema import published_coupled
from fcsdesign.aircraft.derivatives import (
    DIM_KEYS,
    NONDIM_KEYS,
    denormalise,
    lateral_from_nondim,
    longitudinal_from_nondim,
    us_to_si,
)
from fcsdesign.aircraft.model import (
    Aircraft,
    Condition,
    ControlLimit,
    Envelope,
    Geometry,
    Inertia,
    PublishedPlant,
)
from fcsdesign.aircraft.static_schema import allowed_keys as static_allowed_keys
from fcsdesign.aircraft.static_schema import to_static
from fcsdesign.conventions import LATERAL_STATES, LONGITUDINAL_STATES
from fcsdesign.errors import DataError
from fcsdesign.files import SAFE_LOADER
from fcsdesign.units import FT, G0, KT, LBF, SLUG, SLUG_FT2, SLUG_FT3

_LENGTH_STATES = {"u", "w", "v", "h"}


class _Loader(SAFE_LOADER):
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
    return _validated(raw, path, hashlib.sha256(raw_bytes).hexdigest())


def aircraft_from_document(raw: Any, where: str = "<aircraft document>") -> Aircraft:
    """An :class:`Aircraft` from a parsed aircraft document (the dict a data file holds,
    e.g. :func:`fcsdesign.jsbsim.aircraft_document`), validated as :func:`load_aircraft`
    validates a file; ``where`` names it in errors and becomes ``Aircraft.path``."""
    return _validated(raw, Path(where), "")


def _validated(raw: Any, path: Path, sha: str) -> Aircraft:
    if not isinstance(raw, dict):
        raise DataError(
            path, "", raw, "a YAML mapping with keys format, name, mil_class, category, units, "
            "geometry, mass, inertia, conditions (see docs/aircraft-data.md)"
        )
    problems: list[ranges.Problem] = []
    data = None
    try:
        data = schema.AircraftIn.model_validate(raw)
    except ValidationError as exc:
        problems += [_problem(raw, err) for err in exc.errors(include_url=False)]
    seen = {p[0] for p in problems}
    problems += [p for p in ranges.raw_problems(raw) if p[0] not in seen]
    if problems or data is None:
        raise _error(path, problems)
    return _build(path, data, sha)


def _error(path: Path, problems: list[ranges.Problem]) -> DataError:
    """One DataError for every problem of the file (the first one as its key, value, expected)."""
    unique = list(dict.fromkeys((k, repr(r), e) for k, r, e in problems))
    first = next(p for p in problems if (p[0], repr(p[1]), p[2]) == unique[0])
    more = tuple(next(p for p in problems if (p[0], repr(p[1]), p[2]) == u) for u in unique[1:])
    return DataError(path, first[0] or "<top level>", first[1], first[2], more=more)


def _problem(raw: Any, err: Any) -> ranges.Problem:
    """(key path, value received, expected) of one schema validation error."""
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
    return key or "<top level>", received, expected


def _short(value: Any) -> Any:
    if isinstance(value, dict):
        return "{" + ", ".join(f"{k}: ..." for k in list(value)[:6]) + "}"
    return value


def _allowed_keys(raw: Any, loc: list[str]) -> list[str]:
    """The keys accepted at ``loc`` (the parent of the unknown key), for 'did you mean'."""
    models = {"geometry": schema.GeometryIn, "mass": schema.MassIn, "inertia": schema.InertiaIn,
              "envelope": schema.EnvelopeIn}
    if not loc:
        return list(schema.AircraftIn.model_fields)
    if loc[0] == "static":
        return static_allowed_keys(loc)
    if len(loc) == 1 and loc[0] in models:
        return list(models[loc[0]].model_fields)
    if loc[0] == "conditions" and len(loc) == 2:
        return list(schema.ConditionIn.model_fields)
    if loc[0] == "conditions" and len(loc) == 3 and loc[2] in models:
        return list(models[loc[2]].model_fields)
    if loc[0] == "controls" and len(loc) == 2:
        return list(schema.ControlIn.model_fields)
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
    problems: list[ranges.Problem] = []
    conditions = {}
    for name, c in d.conditions.items():
        cond = _condition(path, d, name, c, L, g, problems)
        if cond is not None:
            conditions[name] = cond
    if problems:
        raise _error(path, problems)
    controls = {k: ControlLimit(max=math.radians(v.max_deg),
                                min=math.radians(v.min_deg if v.min_deg is not None
                                                 else -v.max_deg),
                                rate_max=(math.radians(v.rate_max_deg_s)
                                          if v.rate_max_deg_s is not None else None),
                                source=v.source)
                for k, v in d.controls.items()}
    return Aircraft(
        name=d.name, mil_class=d.mil_class, category=d.category, conditions=conditions,
        source=d.source, path=str(path), sha256=sha, controls=controls,
        static=to_static(d.static, L) if d.static is not None else None,
    )


def _mass(m: schema.MassIn | None, us: bool, g: float) -> float | None:
    if m is None:
        return None
    return m.m * (SLUG if us else 1.0) if m.m else m.W * (LBF if us else 1.0) / g


def _envelope(e: schema.EnvelopeIn | None, L: float) -> Envelope | None:
    if e is None:
        return None
    if e.V_min is not None:
        return Envelope(e.V_min * L, e.Vo_min * L, e.Vo_max * L, e.V_max * L, e.source)
    return Envelope(e.V_min_kt * KT, e.Vo_min_kt * KT, e.Vo_max_kt * KT, e.V_max_kt * KT,
                    e.source)


#: What each derivative form needs besides its own block (and why).
_NEEDS = {"nondimensional": (("geometry", "the nondimensional derivatives are scaled by S, b "
                              "and cbar"), ("mass", "C_W0 and the equations of motion"),
                             ("inertia", "the moment equations")),
          "dimensional": (("mass", "the force equations"), ("inertia", "the moment equations"))}

_NEED_KEYS = {"geometry": "geometry: {S, b, cbar}", "mass": "mass: {m: ...} or {W: ...}",
              "inertia": "inertia: {Ix, Iy, Iz, Ixz, axes}"}

#: Control derivative keys per control, nondimensional and dimensional.
_CONTROL_KEYS = {
    "longitudinal": {"delta_e": ("CX_de", "CZ_de", "Cm_de", "X_de", "Z_de", "M_de"),
                     "delta_t": ("CX_dt", "CZ_dt", "Cm_dt", "X_dt", "Z_dt", "M_dt")},
    "lateral": {"delta_a": ("CY_da", "Cl_da", "Cn_da", "Y_da", "L_da", "N_da"),
                "delta_r": ("CY_dr", "Cl_dr", "Cn_dr", "Y_dr", "L_dr", "N_dr")},
}


def _condition(path, d, name, c, L, g, problems) -> Condition | None:
    """One condition, its problems appended to ``problems`` (None when it cannot be built)."""
    us = d.units == "US"
    key = f"conditions.{name}"
    n0 = len(problems)

    def bad(k: str, received: Any, expected: str) -> None:
        problems.append((k, received, expected))

    isa_range = f"-1000..32000 m{', -3281..104987 ft' if us else ''}"
    altitude = c.altitude * L if c.altitude is not None else None
    rho = V = None
    if c.rho is not None:
        rho = c.rho * (SLUG_FT3 if us else 1.0)
    elif altitude is None:
        bad(f"{key}.rho", "<missing>", "a density rho, or an altitude for the ISA density")
    else:
        try:
            rho = isa(altitude)[2]
        except ValueError:
            bad(f"{key}.altitude", c.altitude, f"an ISA altitude ({isa_range}) or an explicit "
                "rho")
    if c.V is not None:
        V = c.V * L
    elif altitude is None:
        bad(f"{key}.altitude", "<missing>", "an altitude to convert mach to a true airspeed, "
            "or a true airspeed V")
    else:
        try:
            V = c.mach * speed_of_sound(altitude)
        except ValueError:
            bad(f"{key}.altitude", c.altitude, f"an ISA altitude ({isa_range}) to convert mach, "
                "or a true airspeed V")
    theta0 = c.theta0 if c.theta0 is not None else math.radians(c.theta0_deg or 0.0)
    alpha0 = c.alpha0 if c.alpha0 is not None else math.radians(c.alpha0_deg or 0.0)
    axes = {blk.axes for blk in (c.longitudinal, c.lateral, c.coupled) if blk is not None}
    if len(axes) > 1:
        bad(f"{key}.lateral.axes", sorted(axes)[1],
            "the same axes for the longitudinal and lateral blocks")
        return None
    axes_used = axes.pop()
    has_alpha0 = c.alpha0 is not None or c.alpha0_deg is not None
    if axes_used == "body" and not has_alpha0:
        bad(f"{key}.alpha0_deg", "<missing>", "the trim angle of attack for body-axis data "
            "(U0 = V cos alpha0, W0 = V sin alpha0)")
    mass_in = c.mass if c.mass is not None else d.mass
    inertia_in = c.inertia if c.inertia is not None else d.inertia
    mass = _mass(mass_in, us, g)
    if mass is not None:
        p = ranges.check(f"{key}.mass" if c.mass is not None else "mass", mass,
                         ranges.MASS["m"])
        if p:
            bad(*p)
    inertia = None
    if inertia_in is not None:
        if inertia_in.axes != axes_used and not has_alpha0:
            bad(f"{key}.alpha0_deg", "<missing>", f"the trim angle of attack to rotate the "
                f"{inertia_in.axes}-axis inertias into {axes_used} axes")
        else:
            inertia = _inertia(inertia_in, SLUG_FT2 if us else 1.0, axes_used, alpha0, path, key)
    geometry = None
    if d.geometry is not None:
        geometry = Geometry(S=d.geometry.S * L**2, b=d.geometry.b * L, cbar=d.geometry.cbar * L)
    given = {"geometry": geometry, "mass": mass, "inertia": inertia}
    needed: dict[str, list[str]] = {}
    for axis in ("longitudinal", "lateral"):
        blk = getattr(c, axis)
        for need, why in _NEEDS.get(blk.form if blk is not None else "", ()):
            if given[need] is None:
                needed.setdefault(need, []).append(f"the {blk.form} derivatives of "
                                                   f"{key}.{axis} ({why})")
    for need, users in needed.items():
        where = "the top level" if need == "geometry" else "the top level or the condition"
        bad(need, "<missing>", f"{_NEED_KEYS[need]} at {where}: needed by "
            + " and ".join(users))
    if len(problems) > n0 or V is None or rho is None:
        return None
    base = dict(
        name=name, altitude_given=altitude, V=V, rho=rho, theta0=theta0, alpha0=alpha0,
        mass_given=mass, g=g, geometry_given=geometry, inertia_given=inertia, axes=axes_used,
        mach=c.mach, CL=c.CL, CD=c.CD, flight_phase=c.flight_phase,
        envelope=_envelope(c.envelope if c.envelope is not None else d.envelope, L),
        path=str(path),
    )
    probe = Condition(**base)
    derivatives: dict[str, float] = {}
    plants: dict[str, PublishedPlant] = {}
    derived: list[str] = []
    sources = {"aircraft": d.source, "condition": c.source}
    for item, blk_src in (("geometry", d.geometry), ("mass", mass_in), ("inertia", inertia_in)):
        if blk_src is not None:
            sources[item] = blk_src.source
    for axis in ("longitudinal", "lateral"):
        blk = getattr(c, axis)
        if blk is None:
            continue
        sources[axis] = blk.source
        derived += [f"{axis}.{k}" for k in blk.derived]
        if blk.form == "matrices":
            try:
                plants[axis] = _published(path, f"{key}.{axis}", axis, blk, L, probe)
            except DataError as exc:
                bad(exc.key, exc.received, exc.expected)
            continue
        axis_der: dict[str, float] = {}
        if blk.form == "nondimensional":
            if blk.axes == "body":
                bad(f"{key}.{axis}.axes", "body", "stability axes for nondimensional "
                    "derivatives (Etkin Table 4.4 assumes W0 = 0); give body-axis data in "
                    "dimensional form")
                continue
            vals = blk.model_dump(exclude={"form", "axes", "source", "derived"})
            if axis == "longitudinal":
                axis_der.update(longitudinal_from_nondim(
                    vals, rho, V, geometry.S, geometry.cbar, probe.CW0, theta0))
            else:
                axis_der.update(lateral_from_nondim(vals, rho, V, geometry.S, geometry.b))
        else:
            vals = blk.model_dump(exclude={"form", "axes", "source", "derived", "normalised"})
            for k in DIM_KEYS[axis]:
                v = vals[k]
                if blk.normalised:
                    # per unit mass / inertia in the file's own units, then to SI below
                    v = denormalise(k, v, mass / (SLUG if us else 1.0),
                                    inertia_in.Ix, inertia_in.Iy, inertia_in.Iz)
                axis_der[k] = us_to_si(k, v) if us else v
        for keys in _CONTROL_KEYS[axis].values():  # a control the file lacks is absent
            if not set(keys) & blk.model_fields_set:
                for k in keys[3:]:
                    axis_der.pop(k, None)
        problems.extend(ranges.derivative_problems(axis_der, mass, inertia, f"{key}.{axis}",
                                                   axis, blk.form == "nondimensional"))
        derivatives.update(axis_der)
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
    problems.extend(_sign_problems(key, derivatives))
    if len(problems) > n0:
        return None
    if c.coupled is not None:
        sources["coupled"] = c.coupled.source
        derived += [f"coupled.{k}" for k in c.coupled.derived]
        plants["coupled"] = published_coupled(path, f"{key}.coupled", c.coupled, L,
                                              flip_aileron=d.aileron_sign == "etkin")
    return Condition(
        **base, derivatives=derivatives, longitudinal_plant=plants.get("longitudinal"),
        lateral_plant=plants.get("lateral"), coupled_plant=plants.get("coupled"),
        derived=tuple(derived), sources=sources,
        trim=dict(c.trim), provenance=dict(c.provenance),
    )


def _sign_problems(key: str, der: dict[str, float]) -> list[ranges.Problem]:
    """Physical sanity checks that catch sign typos (Etkin & Reid 1996, ch. 5)."""
    checks = (("M_q", "< 0 (pitch damping)"), ("L_p", "< 0 (roll damping)"),
              ("N_r", "< 0 (yaw damping)"))
    return [(f"{key}: derived {k}", der[k], expected) for k, expected in checks
            if k in der and der[k] > 0]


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
