"""Schema of the optional ``static:`` section (component data for static stability and trim).

Documented in ``docs/aircraft-data.md`` ("The static: section"). Lengths are in the file's
units (ft for ``units: US``), CG and AC positions in fractions of c̄ aft of the leading edge of
the mean aerodynamic chord, angles in rad or, with a ``_deg`` key, in degrees (one of the two).
Impossible geometry is refused with the key named, e.g. ``static.tail.arm = -12.0; expected
> 0 ...``. :func:`to_static` converts a validated section to :mod:`static_model` objects (SI).
"""

from __future__ import annotations

import math
from typing import Annotated, Literal

from pydantic import BaseModel, ConfigDict, Field, field_validator, model_validator

from fcsdesign.aircraft.static_model import Elevator, Fin, StaticData, Surface, Wing

Positive = Annotated[float, Field(gt=0)]
_ANGLES = ("alpha_L0", "incidence", "epsilon0", "delta_e_min", "delta_e_max", "sweep")


class _Strict(BaseModel):
    model_config = ConfigDict(extra="forbid", strict=True, frozen=True, allow_inf_nan=False)

    @model_validator(mode="after")
    def _one_angle_key(self):
        for a in _ANGLES:
            if getattr(self, a, None) is not None and getattr(self, a + "_deg", None) is not None:
                raise ValueError(f"at most one of {a} (rad) or {a}_deg")
        return self


def _within(lo: float | None, hi: float | None, what: str):
    """An after-validator: ``lo <= v < hi`` with a message saying why (None: unbounded)."""
    def check(v):
        if v is None:
            return v
        vals = v if isinstance(v, list) else [v]
        for x in vals:
            if (lo is not None and x < lo) or (hi is not None and x >= hi):
                lo_s = "" if lo is None else f"{lo:g} <= "
                hi_s = "" if hi is None else f" < {hi:g}"
                raise ValueError(f"{lo_s}value{hi_s} ({what})")
        return v
    return check


_POSITION = _within(-0.5, 1.5, "a position in fractions of the mean aerodynamic chord")


def _angle(blk, name: str, default: float = 0.0) -> float:
    rad, deg = getattr(blk, name, None), getattr(blk, name + "_deg", None)
    if rad is not None:
        return float(rad)
    return math.radians(deg) if deg is not None else default


class WingIn(_Strict):
    CL_alpha: Positive
    h_ac: float
    Cm_ac: float = 0.0
    alpha_L0: float | None = None
    alpha_L0_deg: float | None = None
    incidence: float | None = None
    incidence_deg: float | None = None
    CL_de: float = 0.0
    Cm_ac_de: float = 0.0
    source: str = ""

    _h_ac = field_validator("h_ac")(lambda v: _POSITION(v))


class _SurfaceIn(_Strict):
    S: Positive
    CL_alpha: Positive
    arm: float
    cbar: Positive | None = None
    efficiency: Positive = 1.0
    incidence: float | None = None
    incidence_deg: float | None = None
    elevator_effectiveness: float = 1.0
    Cm_ac_de: float = 0.0
    source: str = ""

    _tau = field_validator("elevator_effectiveness")(
        lambda v: _within(0.0, 1.5, "elevator effectiveness dalpha_t/ddelta_e")(v))


class TailIn(_SurfaceIn):
    downwash_gradient: float = 0.0
    _deda = field_validator("downwash_gradient")(
        lambda v: _within(0.0, 1.0, "downwash gradient deps/dalpha: the tail sees less "
                          "angle of attack than the wing, never more")(v))
    epsilon0: float | None = None
    epsilon0_deg: float | None = None

    @field_validator("arm")
    @classmethod
    def _aft(cls, v: float) -> float:
        if v <= 0:
            raise ValueError("> 0: the distance from the CG aft to the tail aerodynamic centre "
                             "(an aft tail lies behind the CG; a surface ahead of it is a "
                             "canard block)")
        return v


class CanardIn(_SurfaceIn):
    upwash_gradient: float = 0.0
    _up = field_validator("upwash_gradient")(
        lambda v: _within(0.0, 2.0, "upwash gradient at the canard")(v))
    epsilon0: float | None = None  # upwash at zero angle of attack
    epsilon0_deg: float | None = None

    @field_validator("arm")
    @classmethod
    def _ahead(cls, v: float) -> float:
        if v <= 0:
            raise ValueError("> 0: the distance from the canard aerodynamic centre aft to the "
                             "CG (a canard lies ahead of the CG)")
        return v


class ElevatorIn(_Strict):
    S: Positive
    cbar: Positive
    Ch_alpha: float
    Ch_de: float
    gearing: Positive  # rad of elevator per unit length of stick travel (rad/ft for US)
    source: str = ""

    @field_validator("Ch_de")
    @classmethod
    def _restoring(cls, v: float) -> float:
        if v >= 0:
            raise ValueError("< 0 (a hinge moment that opposes the deflection; C_hδ >= 0 lets "
                             "the elevator float to its stop)")
        return v


class FinIn(_Strict):
    S: Positive
    CL_alpha: Positive
    arm: Positive
    height: float = 0.0
    efficiency: Positive = 1.0
    sidewash_gradient: float = 0.0
    rudder_effectiveness: float = 0.0
    source: str = ""

    _sig = field_validator("sidewash_gradient")(
        lambda v: _within(-1.0, 1.0, "sidewash gradient dsigma/dbeta")(v))
    _taur = field_validator("rudder_effectiveness")(
        lambda v: _within(0.0, 1.5, "rudder effectiveness")(v))


class StaticIn(_Strict):
    configuration: Literal["wing_tail", "canard", "flying_wing"]
    h_cg: float
    h_cg_range: list[float] = []
    CL_max: Positive | None = None
    delta_e_min: float | None = None
    delta_e_min_deg: float | None = None
    delta_e_max: float | None = None
    delta_e_max_deg: float | None = None
    propulsion: Literal["glider", "jet", "propeller"] = "jet"
    sweep: float | None = None
    sweep_deg: float | None = None
    CD_M: float = 0.0
    wing: WingIn
    tail: TailIn | None = None
    canard: CanardIn | None = None
    elevator: ElevatorIn | None = None
    fin: FinIn | None = None
    source: str = ""

    _h = field_validator("h_cg", "h_cg_range")(lambda v: _POSITION(v))

    @model_validator(mode="after")
    def _configuration(self) -> StaticIn:
        need = {"wing_tail": "tail", "canard": "canard", "flying_wing": None}[self.configuration]
        for blk in ("tail", "canard"):
            if getattr(self, blk) is not None and blk != need:
                raise ValueError(f"no {blk} block for configuration {self.configuration}")
        if need and getattr(self, need) is None:
            raise ValueError(f"a {need} block for configuration {self.configuration}")
        if self.elevator is not None and self.configuration != "wing_tail":
            raise ValueError("elevator hinge data only for a wing_tail configuration")
        lo, hi = _angle(self, "delta_e_min", None), _angle(self, "delta_e_max", None)
        if lo is not None and hi is not None and lo >= hi:
            raise ValueError("delta_e_min < delta_e_max (elevator stops, trailing edge down "
                             "positive)")
        return self


_BLOCKS = {"wing": WingIn, "tail": TailIn, "canard": CanardIn, "elevator": ElevatorIn,
           "fin": FinIn}


def allowed_keys(loc: list[str]) -> list[str]:
    """Keys accepted at ``loc`` (``['static']`` or ``['static', block]``), for 'did you mean'."""
    if len(loc) == 1:
        return list(StaticIn.model_fields)
    model = _BLOCKS.get(loc[1]) if len(loc) == 2 else None
    return list(model.model_fields) if model else []


def to_static(s: StaticIn, L: float) -> StaticData:
    """Convert a validated section to SI (``L`` = metres per file length unit)."""
    w = s.wing
    wing = Wing(CL_alpha=w.CL_alpha, h_ac=w.h_ac, Cm_ac=w.Cm_ac,
                alpha_L0=_angle(w, "alpha_L0"), incidence=_angle(w, "incidence"),
                CL_de=w.CL_de, Cm_ac_de=w.Cm_ac_de)
    surface = None
    blk = s.tail if s.tail is not None else s.canard
    if blk is not None:
        tail = s.tail is not None
        eps0 = _angle(blk, "epsilon0")
        inc = _angle(blk, "incidence")
        surface = Surface(
            kind="tail" if tail else "canard", S=blk.S * L**2, CL_alpha=blk.CL_alpha,
            arm=blk.arm * L if tail else -blk.arm * L, efficiency=blk.efficiency,
            flow_factor=(1.0 - blk.downwash_gradient) if tail else (1.0 + blk.upwash_gradient),
            angle0=(inc - eps0) if tail else (inc + eps0), tau=blk.elevator_effectiveness,
            cbar=(blk.cbar or 0.0) * L, Cm_ac_de=blk.Cm_ac_de, downwash0=eps0 if tail else 0.0)
    e = s.elevator
    elevator = None if e is None else Elevator(S=e.S * L**2, cbar=e.cbar * L,
                                               Ch_alpha=e.Ch_alpha, Ch_de=e.Ch_de,
                                               gearing=e.gearing / L)
    f = s.fin
    fin = None if f is None else Fin(S=f.S * L**2, CL_alpha=f.CL_alpha, arm=f.arm * L,
                                     height=f.height * L, efficiency=f.efficiency,
                                     sidewash_gradient=f.sidewash_gradient,
                                     tau=f.rudder_effectiveness)
    return StaticData(
        configuration=s.configuration, h_cg=s.h_cg, wing=wing, surface=surface,
        elevator=elevator, fin=fin, h_cg_range=tuple(s.h_cg_range), CL_max=s.CL_max,
        delta_e_min=_angle(s, "delta_e_min", None), delta_e_max=_angle(s, "delta_e_max", None),
        propulsion=s.propulsion, sweep=_angle(s, "sweep"), CD_M=s.CD_M, source=s.source)
