"""The aircraft data file schema (pydantic), documented in ``docs/aircraft-data.md``.

Strict: unknown keys, strings for numbers and out-of-range values are errors. Physical checks
(positive mass and inertias, I_x I_z > I_xz², matrix shapes) live here; the physical ranges of
values live in :mod:`fcsdesign.aircraft.ranges`; unit conversion and assembly live in
:mod:`fcsdesign.aircraft.loader`.
"""

from typing import Annotated, Literal

from pydantic import BaseModel, ConfigDict, Field, create_model, model_validator

from fcsdesign.aircraft.coupled_schema import CoupledMatricesIn
from fcsdesign.aircraft.derivatives import DIM_KEYS, DIM_REQUIRED, NONDIM_KEYS, NONDIM_REQUIRED
from fcsdesign.aircraft.static_schema import StaticIn
from fcsdesign.conventions import PUBLISHED_INPUTS, PUBLISHED_STATES

Positive = Annotated[float, Field(gt=0)]
MilClass = Literal["I", "II-L", "II-C", "III", "IV"]
#: MIL-F-8785C §1.4 flight phases (Category A, B, C).
FlightPhase = Literal["CO", "GA", "WD", "AR", "RC", "RR", "TF", "AS", "FF",
                      "CL", "CR", "LO", "RT", "D", "ED", "DE", "AD",
                      "TO", "CT", "PA", "WO", "L"]


class _Strict(BaseModel):
    model_config = ConfigDict(extra="forbid", strict=True, frozen=True, allow_inf_nan=False)


class GeometryIn(_Strict):
    S: Positive
    b: Positive
    cbar: Positive
    source: str = ""


class MassIn(_Strict):
    m: Positive | None = None
    W: Positive | None = None
    source: str = ""

    @model_validator(mode="after")
    def _one(self) -> "MassIn":
        if (self.m is None) == (self.W is None):
            raise ValueError("exactly one of m (mass) or W (weight)")
        return self


class InertiaIn(_Strict):
    Ix: Positive
    Iy: Positive
    Iz: Positive
    Ixz: float = 0.0
    axes: Literal["body", "stability"]
    source: str = ""

    @model_validator(mode="after")
    def _physical(self) -> "InertiaIn":
        if self.Ix * self.Iz <= self.Ixz * self.Ixz:  # products: inf, never OverflowError
            raise ValueError(
                f"Ix*Iz > Ixz^2 (a physical inertia tensor); got Ix*Iz = {self.Ix * self.Iz:.6g}"
                f" <= Ixz^2 = {self.Ixz * self.Ixz:.6g}"
            )
        return self


class ControlIn(_Strict):
    """Travel (deg) and rate (deg/s) of one control surface."""

    max_deg: Positive
    min_deg: Annotated[float, Field(lt=0)] | None = None
    rate_max_deg_s: Positive | None = None
    source: str = ""


class EnvelopeIn(_Strict):
    """Equivalent airspeeds of the Service (V_min, V_max) and Operational (Vo_min, Vo_max)
    envelopes, in the file's speed unit or, with the ``_kt`` keys, in knots."""

    V_min: Positive | None = None
    Vo_min: Positive | None = None
    Vo_max: Positive | None = None
    V_max: Positive | None = None
    V_min_kt: Positive | None = None
    Vo_min_kt: Positive | None = None
    Vo_max_kt: Positive | None = None
    V_max_kt: Positive | None = None
    source: str = ""

    @model_validator(mode="after")
    def _speeds(self) -> "EnvelopeIn":
        plain = [self.V_min, self.Vo_min, self.Vo_max, self.V_max]
        kt = [self.V_min_kt, self.Vo_min_kt, self.Vo_max_kt, self.V_max_kt]
        if not (all(v is not None for v in plain) and all(v is None for v in kt)
                or all(v is not None for v in kt) and all(v is None for v in plain)):
            raise ValueError("the four speeds V_min, Vo_min, Vo_max, V_max (file units) or "
                             "V_min_kt, Vo_min_kt, Vo_max_kt, V_max_kt (knots), equivalent "
                             "airspeeds")
        a, b, c, d = plain if plain[0] is not None else kt
        if not a <= b < c <= d:
            raise ValueError(f"V_min <= Vo_min < Vo_max <= V_max (got {a:g}, {b:g}, {c:g}, "
                             f"{d:g}): the Operational envelope lies inside the Service one")
        return self


def _matrices_model(axis: str) -> type[BaseModel]:
    StateName = Literal[PUBLISHED_STATES[axis]]  # type: ignore[valid-type]
    InputName = Literal[PUBLISHED_INPUTS[axis]]  # type: ignore[valid-type]

    class MatricesIn(_Strict):
        form: Literal["matrices"]
        axes: Literal["body", "stability"] = "stability"
        states: list[StateName]  # type: ignore[valid-type]
        inputs: list[InputName] = []  # type: ignore[valid-type]
        A: list[list[float]]
        B: list[list[float]] = []
        source: str = ""
        derived: list[str] = []

        @model_validator(mode="after")
        def _shapes(self) -> "MatricesIn":
            n, m = len(self.states), len(self.inputs)
            if len(set(self.states)) != n or len(set(self.inputs)) != m:
                raise ValueError("states and inputs without repeats")
            if len(self.A) != n or any(len(row) != n for row in self.A):
                raise ValueError(f"A of shape {n}x{n} (one row and column per state)")
            if m and (len(self.B) != n or any(len(row) != m for row in self.B)):
                raise ValueError(f"B of shape {n}x{m} (one row per state, column per input)")
            if not m and self.B:
                raise ValueError("no B without inputs")
            return self

    MatricesIn.__name__ = f"{axis.capitalize()}MatricesIn"
    return MatricesIn


def _derivative_model(axis: str, form: str) -> type[BaseModel]:
    keys = NONDIM_KEYS[axis] if form == "nondimensional" else DIM_KEYS[axis]
    required = NONDIM_REQUIRED[axis] if form == "nondimensional" else DIM_REQUIRED[axis]
    fields: dict = {k: ((float, ...) if k in required else (float, 0.0)) for k in keys}
    fields["form"] = (Literal[form], ...)
    fields["axes"] = (Literal["body", "stability"], "stability")
    fields["source"] = (str, "")
    fields["derived"] = (list[str], [])
    if form == "dimensional":
        fields["normalised"] = (bool, False)
    name = f"{axis.capitalize()}{form.capitalize()}In"
    return create_model(name, __base__=_Strict, **fields)


def _axis_union(axis: str):
    return Annotated[
        _derivative_model(axis, "nondimensional")
        | _derivative_model(axis, "dimensional")
        | _matrices_model(axis),
        Field(discriminator="form"),
    ]


LongitudinalIn = _axis_union("longitudinal")
LateralIn = _axis_union("lateral")


class ConditionIn(_Strict):
    altitude: Annotated[float, Field(ge=-1000.0)] | None = None
    V: Positive | None = None
    mach: Positive | None = None
    rho: Positive | None = None
    theta0: float | None = None
    theta0_deg: float | None = None
    alpha0: float | None = None
    alpha0_deg: float | None = None
    CL: float | None = None
    CD: float | None = None
    source: str = ""
    trim: dict[str, float] = {}
    provenance: dict[str, str] = {}
    longitudinal: LongitudinalIn | None = None  # type: ignore[valid-type]
    lateral: LateralIn | None = None  # type: ignore[valid-type]
    mass: MassIn | None = None
    inertia: InertiaIn | None = None
    flight_phase: FlightPhase | None = None
    envelope: EnvelopeIn | None = None
    coupled: CoupledMatricesIn | None = None

    @model_validator(mode="after")
    def _choices(self) -> "ConditionIn":
        if (self.V is None) == (self.mach is None):
            raise ValueError("exactly one of V (true airspeed) or mach")
        if self.theta0 is not None and self.theta0_deg is not None:
            raise ValueError("at most one of theta0 (rad) or theta0_deg")
        if self.alpha0 is not None and self.alpha0_deg is not None:
            raise ValueError("at most one of alpha0 (rad) or alpha0_deg")
        if self.longitudinal is None and self.lateral is None and self.coupled is None:
            raise ValueError("a longitudinal or a lateral block (or both), or a coupled block")
        return self


class AircraftIn(_Strict):
    format: Literal["fcsdesign-aircraft/1"]
    name: str = Field(min_length=1)
    mil_class: MilClass
    category: Literal["A", "B", "C"]
    units: Literal["SI", "US"]
    source: str = ""
    aileron_sign: Literal["workbench", "etkin"] = "workbench"
    gravity: Positive | None = None
    geometry: GeometryIn | None = None
    mass: MassIn | None = None
    inertia: InertiaIn | None = None
    controls: dict[Literal["delta_e", "delta_a", "delta_r"], ControlIn] = {}
    envelope: EnvelopeIn | None = None
    conditions: dict[str, ConditionIn] = Field(min_length=1)
    static: StaticIn | None = None
