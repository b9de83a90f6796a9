"""Aircraft data as frozen objects: SI units and radians throughout.

An :class:`Aircraft` holds identity, geometry, mass and inertia, and one or more named
:class:`Condition` objects. A condition carries its axis data either as dimensional,
unnormalised derivatives (Etkin & Reid 1996, §4.4: X_u in N/(m/s), M_q in N m s, ...) or as a
published plant (:class:`PublishedPlant`) used exactly as printed.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, field

import numpy as np

from fcsdesign.aircraft.static_model import StaticData
from fcsdesign.errors import DataError


@dataclass(frozen=True)
class Geometry:
    """Reference area S [m^2], span b [m], mean aerodynamic chord cbar [m]."""

    S: float
    b: float
    cbar: float


@dataclass(frozen=True)
class Inertia:
    """Moments and product of inertia [kg m^2] in the axes of the condition's equations.

    ``Ixz`` is Etkin's I_zx = ∫ x z dm (the B-747 in stability axes has I_zx < 0).
    """

    Ix: float
    Iy: float
    Iz: float
    Ixz: float

    @property
    def primed(self) -> tuple[float, float, float]:
        """Etkin's primed inertias (I_x', I_z', I_zx'), Etkin & Reid (1996) eq. 4.9,20."""
        d = self.Ix * self.Iz - self.Ixz**2
        return d / self.Iz, d / self.Ix, self.Ixz / d


@dataclass(frozen=True)
class PublishedPlant:
    """A published state-space model, kept as printed and mapped to canonical states.

    ``A`` and ``B`` are in SI, in the canonical state order of the axis (u, w, q, theta[, h] or
    v, p, r, phi[, psi]); ``printed_states`` records the order and variables of the source.
    """

    axis: str
    states: tuple[str, ...]
    inputs: tuple[str, ...]
    A: np.ndarray
    B: np.ndarray
    printed_states: tuple[str, ...]
    source: str = ""


@dataclass(frozen=True)
class ControlLimit:
    """Travel and rate limit of one control surface [rad, rad/s] (``min`` < 0 < ``max``)."""

    max: float
    min: float
    rate_max: float | None = None
    source: str = ""

    @property
    def symmetric_max(self) -> float:
        """The deflection available in both directions, min(max, −min) [rad]."""
        return min(self.max, -self.min)


@dataclass(frozen=True)
class Envelope:
    """Flight-envelope speeds of a condition's configuration, equivalent airspeeds [m/s]:
    Service envelope V_min..V_max, Operational envelope Vo_min..Vo_max (MIL-F-8785C §3.1.8)."""

    V_min: float
    Vo_min: float
    Vo_max: float
    V_max: float
    source: str = ""

    def to_dict(self) -> dict[str, float]:
        """The speeds as ``evaluate_condition(envelope=...)`` takes them."""
        return {"V_min": self.V_min, "Vo_min": self.Vo_min, "Vo_max": self.Vo_max,
                "V_max": self.V_max}


@dataclass(frozen=True)
class Condition:
    """One flight condition: reference flight, mass properties and axis data (SI, rad).

    ``V`` is the true airspeed; in stability axes U0 = V and W0 = 0, in body axes
    U0 = V cos(alpha0), W0 = V sin(alpha0). ``theta0`` is the reference pitch attitude of the
    axes used (the flight-path angle in stability axes). Built by :func:`fcsdesign.load_aircraft`
    from a data file (``docs/aircraft-data.md``), never by hand in normal use.

    Altitude, mass, geometry and inertia may be absent from a file whose axes are all published
    matrices (``*_given`` is then None): reading :attr:`altitude`, :attr:`mass`,
    :attr:`geometry` or :attr:`inertia` raises a :class:`~fcsdesign.errors.DataError` naming
    the file and the missing key, so whatever needs them fails clearly. :meth:`given` asks.

    Parameters
    ----------
    name : str
        Condition name (the key under ``conditions:`` in the file).
    altitude_given : float, optional
        Altitude [m] (read it as :attr:`altitude`).
    V : float
        True airspeed [m/s].
    rho : float
        Air density [kg/m^3].
    theta0 : float
        Reference pitch attitude of the equations' axes [rad] (the flight-path angle gamma0
        in stability axes; 0 in level flight).
    alpha0 : float
        Reference angle of attack of the body x axis [rad] (0 when the data are in stability
        axes and no body-axis trim is given).
    mass_given : float, optional
        Mass [kg] (read it as :attr:`mass`).
    g : float
        Gravitational acceleration [m/s^2].
    geometry_given : Geometry, optional
        Wing area S [m^2], span b [m], mean aerodynamic chord cbar [m] (:attr:`geometry`).
    inertia_given : Inertia, optional
        Moments and product of inertia Ix, Iy, Iz, Ixz [kg m^2] in the condition's axes
        (:attr:`inertia`).
    axes : {"stability", "body"}
        Axes of the derivatives and plants (Etkin & Reid 1996 §4.2).
    mach : float, optional
        Mach number [-].
    CL, CD : float, optional
        Reference lift and drag coefficients [-].
    derivatives : mapping of str to float
        Dimensional stability and control derivatives in SI (``X_u`` [1/s], ``M_q`` [1/s],
        ``M_de`` [1/s^2] ...; Etkin & Reid 1996 Tables 4.4, 4.5), converted from the file's
        nondimensional ones when it gives those. Control signs: elevator trailing edge down,
        aileron right wing down, rudder trailing edge left positive (``M_de < 0``,
        ``N_dr < 0``).
    longitudinal_plant, lateral_plant : PublishedPlant, optional
        Published state matrices (``form: matrices``) used instead of derivatives.
    coupled_plant : PublishedPlant, optional
        A published coupled (longitudinal + lateral) state matrix.
    derived : tuple of str
        Keys the file marks as derived from other published data.
    sources : mapping of str to str
        The citation of each axis' data.
    trim : mapping of str to float
        Trim values recorded by the file (e.g. a JSBSim trim) [SI, rad].
    provenance : mapping of str to str
        Where the data came from (e.g. ``jsbsim_model`` for a JSBSim linearization).
    flight_phase : str, optional
        MIL-F-8785C flight-phase code (CR, PA ...) of the condition.
    envelope : Envelope, optional
        The operational and service flight envelope speeds of the condition's configuration.
    path : str
        The data file the condition was read from (for error messages).
    """

    name: str
    V: float
    rho: float
    theta0: float
    alpha0: float
    g: float
    altitude_given: float | None = None
    mass_given: float | None = None
    geometry_given: Geometry | None = None
    inertia_given: Inertia | None = None
    axes: str = "stability"
    mach: float | None = None
    CL: float | None = None
    CD: float | None = None
    derivatives: Mapping[str, float] = field(default_factory=dict)
    longitudinal_plant: PublishedPlant | None = None
    lateral_plant: PublishedPlant | None = None
    coupled_plant: PublishedPlant | None = None
    derived: tuple[str, ...] = ()
    sources: Mapping[str, str] = field(default_factory=dict)
    trim: Mapping[str, float] = field(default_factory=dict)
    provenance: Mapping[str, str] = field(default_factory=dict)
    flight_phase: str | None = None
    envelope: Envelope | None = None
    path: str = ""

    @property
    def where(self) -> str:
        """``file, condition 'name'``: the prefix of errors raised about this condition."""
        return f"{self.path or '<aircraft data>'}, condition {self.name!r}"

    def given(self, key: str) -> bool:
        """Whether the file gives ``altitude``, ``mass``, ``geometry`` or ``inertia``."""
        return getattr(self, f"{key}_given") is not None

    def _need(self, key: str, what: str, where: str):
        value = getattr(self, f"{key}_given")
        if value is None:
            from fcsdesign.errors import DataError

            raise DataError(self.path or "<aircraft data>", f"conditions.{self.name}.{key}",
                            "<missing>", f"{what} ({where}): this computation needs it, though "
                            "the condition's published matrices do not")
        return value

    @property
    def altitude(self) -> float:
        """Altitude [m] (raises a DataError when the file gives none)."""
        return self._need("altitude", "an altitude", "key altitude of the condition")

    @property
    def mass(self) -> float:
        """Mass [kg] (raises a DataError when the file gives none)."""
        return self._need("mass", "the mass, mass: {m: ...} or {W: ...}",
                          "at the top level or in the condition")

    @property
    def geometry(self) -> Geometry:
        """Reference geometry (raises a DataError when the file gives none)."""
        return self._need("geometry", "the reference geometry, geometry: {S, b, cbar}",
                          "at the top level")

    @property
    def inertia(self) -> Inertia:
        """Inertias in the condition's axes (raises a DataError when the file gives none)."""
        return self._need("inertia", "the inertias, inertia: {Ix, Iy, Iz, Ixz, axes}",
                          "at the top level or in the condition")

    @property
    def U0(self) -> float:
        """Reference forward speed along the x axis of the equations [m/s]."""
        return self.V * float(np.cos(self.alpha0)) if self.axes == "body" else self.V

    @property
    def W0(self) -> float:
        """Reference normal speed along the z axis of the equations [m/s]."""
        return self.V * float(np.sin(self.alpha0)) if self.axes == "body" else 0.0

    @property
    def dynamic_pressure(self) -> float:
        """Q = ½ ρ V² [Pa]."""
        return 0.5 * self.rho * self.V**2

    @property
    def equivalent_airspeed(self) -> float:
        """EAS = V √(ρ/ρ0) [m/s], ρ0 = 1.225 kg/m³ (ISA sea level)."""
        return self.V * float(np.sqrt(self.rho / 1.225))

    @property
    def CW0(self) -> float:
        """Weight coefficient C_W0 = m g / (½ ρ V² S) (Etkin & Reid 1996, §4.4)."""
        return self.mass * self.g / (self.dynamic_pressure * self.geometry.S)

    def has(self, axis: str) -> bool:
        """Whether the condition has data for ``'longitudinal'``, ``'lateral'`` or ``'coupled'``."""
        if axis == "coupled":
            return self.coupled_plant is not None
        plant = self.longitudinal_plant if axis == "longitudinal" else self.lateral_plant
        return plant is not None or any(
            k in self.derivatives for k in AXIS_KEYS[axis]["required"]
        )

    def inputs(self, axis: str) -> tuple[str, ...]:
        """The controls the data give for ``axis`` (a control the file lacks is absent)."""
        plant = self.longitudinal_plant if axis == "longitudinal" else self.lateral_plant
        if plant is not None:
            return tuple(plant.inputs)
        return tuple(u for u, keys in CONTROL_KEYS[axis].items()
                     if any(k in self.derivatives for k in keys))


@dataclass(frozen=True)
class Aircraft:
    """An aircraft data file, loaded: identity and named flight conditions.

    Parameters
    ----------
    name : str
        Aircraft name from the file.
    mil_class : {"I", "II-L", "II-C", "III", "IV"}
        MIL-F-8785C airplane class (§1.3).
    category : {"A", "B", "C"}
        MIL-F-8785C flight-phase category (§1.4) of the conditions.
    conditions : mapping of str to Condition
        The flight conditions by name, in file order (:meth:`condition` picks one).
    source : str
        The file's citation of its data.
    path : str
        The file the data were read from.
    sha256 : str
        SHA-256 of the file's bytes (reports record it for reproducibility).
    controls : mapping of str to ControlLimit
        Control travel and rate limits by control name (``delta_a`` ...), when the file
        gives them (``controls:``).
    static : StaticData, optional
        Component data for the static-stability and trim analyses (``static:``;
        :mod:`fcsdesign.statics`).

    Examples
    --------
    >>> import fcsdesign
    >>> from fcsdesign.bundled import aircraft_file
    >>> b747 = fcsdesign.load_aircraft(aircraft_file("b747_cruise.yaml"))
    >>> b747.mil_class, b747.category
    ('III', 'B')
    """

    name: str
    mil_class: str
    category: str
    conditions: Mapping[str, Condition]
    source: str = ""
    path: str = ""
    sha256: str = ""
    controls: Mapping[str, ControlLimit] = field(default_factory=dict)
    static: StaticData | None = None

    def condition(self, name: str | None = None) -> Condition:
        """The named condition, or the first one in the file when ``name`` is None."""
        if name is None:
            return next(iter(self.conditions.values()))
        if name not in self.conditions:
            raise DataError(
                self.path or self.name, "conditions", name, f"one of {sorted(self.conditions)}"
            )
        return self.conditions[name]


#: Dimensional derivative keys per axis (Etkin & Reid 1996, §4.4, Tables 4.4 and 4.5).
AXIS_KEYS = {
    "longitudinal": {
        "required": ("X_u", "X_w", "Z_u", "Z_w", "M_u", "M_w", "M_q"),
        "optional": ("X_q", "X_wdot", "Z_q", "Z_wdot", "M_wdot"),
        "controls": ("X_de", "Z_de", "M_de", "X_dt", "Z_dt", "M_dt"),
    },
    "lateral": {
        "required": ("Y_v", "L_v", "L_p", "L_r", "N_v", "N_p", "N_r"),
        "optional": ("Y_p", "Y_r"),
        "controls": ("Y_da", "L_da", "N_da", "Y_dr", "L_dr", "N_dr"),
    },
}

#: The dimensional derivatives of each control, per axis (a control is given when any is).
CONTROL_KEYS = {
    "longitudinal": {"delta_e": ("X_de", "Z_de", "M_de"), "delta_t": ("X_dt", "Z_dt", "M_dt")},
    "lateral": {"delta_a": ("Y_da", "L_da", "N_da"), "delta_r": ("Y_dr", "L_dr", "N_dr")},
}
