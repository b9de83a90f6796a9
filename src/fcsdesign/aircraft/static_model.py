"""Component data for static stability (the ``static:`` section), as frozen SI objects.

Positions along the mean aerodynamic chord are fractions of c̄ aft of its leading edge
(Etkin & Reid 1996 ch. 2: h, h_n, h_ac). Arms are lengths [m] measured at the reference CG
``h_cg``: ``Surface.arm`` is signed, positive aft (a horizontal tail) and negative ahead (a
canard), so the same formulas (Phillips, *Mechanics of Flight*, 2nd ed. 2010, ch. 4) hold
for both. Angles in radians.
"""

from __future__ import annotations

from dataclasses import dataclass


@dataclass(frozen=True)
class Wing:
    """Main wing: lift slope a_w [1/rad], AC position h_ac, C_m,ac, α_L0 and incidence i_w.

    ``CL_de`` and ``Cm_ac_de`` are the elevon derivatives of a flying wing (0 otherwise).
    """

    CL_alpha: float
    h_ac: float
    Cm_ac: float = 0.0
    alpha_L0: float = 0.0
    incidence: float = 0.0
    CL_de: float = 0.0
    Cm_ac_de: float = 0.0


@dataclass(frozen=True)
class Surface:
    """A horizontal tail (``arm`` > 0) or canard (``arm`` < 0) with its elevator.

    ``flow_factor`` is dα_s/dα: 1 − dε/dα behind the wing (downwash), 1 + dε_u/dα ahead of it
    (upwash). ``angle0`` is the surface angle of attack at α = 0: i_t − ε0 (tail) or i_c + ε_u0
    (canard). ``tau`` is the elevator effectiveness ε_e = dα_s/dδe (1 for an all-moving
    surface); ``Cm_ac_de`` the moment about the surface's own AC per rad of elevator.
    """

    kind: str  # "tail" | "canard"
    S: float
    CL_alpha: float
    arm: float
    efficiency: float = 1.0
    flow_factor: float = 1.0
    angle0: float = 0.0
    tau: float = 1.0
    cbar: float = 0.0
    Cm_ac_de: float = 0.0
    downwash0: float = 0.0  # ε0 of a tail (for the zero-tail-load mounting angle)


@dataclass(frozen=True)
class Elevator:
    """Hinge-moment data: C_h = C_h0 + C_hα α_t + C_hδ δe (Etkin & Reid 1996 ch. 2).

    ``S`` and ``cbar`` are the elevator area [m²] and chord aft of the hinge [m]; ``gearing``
    G = −dδe/ds [rad/m] (stick pull s aft positive), so the pull force is F = G·H_e.
    """

    S: float
    cbar: float
    Ch_alpha: float
    Ch_de: float
    gearing: float


@dataclass(frozen=True)
class Fin:
    """Vertical tail: lift slope a_F [1/rad], area, arm ℓ_F aft and height z_F above the CG
    [m], efficiency η_F, sidewash gradient dσ/dβ and rudder effectiveness τ_r."""

    S: float
    CL_alpha: float
    arm: float
    height: float = 0.0
    efficiency: float = 1.0
    sidewash_gradient: float = 0.0
    tau: float = 0.0


@dataclass(frozen=True)
class StaticData:
    """The ``static:`` section of an aircraft file (SI, radians)."""

    configuration: str  # "wing_tail" | "canard" | "flying_wing"
    h_cg: float
    wing: Wing
    surface: Surface | None = None
    elevator: Elevator | None = None
    fin: Fin | None = None
    h_cg_range: tuple[float, ...] = ()
    CL_max: float | None = None
    delta_e_min: float | None = None
    delta_e_max: float | None = None
    propulsion: str = "jet"  # "glider" | "jet" | "propeller" (C_Tu estimate)
    sweep: float = 0.0
    CD_M: float = 0.0  # ∂C_D/∂M at the reference Mach number
    source: str = ""
