"""Longitudinal static stability, trim and manoeuvre margins (stick fixed and stick free).

* C_mα = C_Lα (h − h_n), dC_m/dC_L = C_mα/C_Lα, static margin K_n = h_n − h = −C_mα/C_Lα
  (Etkin & Reid, *Dynamics of Flight*, 3rd ed. 1996, ch. 2; Phillips 2010 ch. 4);
* trim from the 2×2 trim matrix [[C_Lα, C_Lδe], [C_mα, C_mδe]] [α, δe]ᵀ = [C_L − C_L0, −C_m0]ᵀ
  with C_L = C_W = m g cos γ/(½ρV²S) (Phillips 2010 ch. 4; Nelson 1998 ch. 2);
* steady pull-up, q = (n − 1) g/V, q̂ = q c̄/2V: the same matrix with right-hand side
  (n − 1) [C_W − C_Lq q̂₁, −C_mq q̂₁], q̂₁ = g c̄/2V², giving Δδe/Δn and the manoeuvre point
  h_m = h_n − C_mq/(2μ − C_Lq), μ = 2m/(ρ S c̄) (Etkin & Reid 1996 ch. 3 with C_Lq kept);
* stick free (Etkin & Reid 1996 chs. 2-3): the elevator floats to C_h = 0, i.e. by
  k_α = −C_hα (1 − dε/dα)/C_hδ per rad of α and k_q = −2 C_hα (ℓ_t/c̄)/C_hδ per q̂, which
  turns every coefficient C_xα into C_xα + C_xδe k_α (and C_xq likewise); h_n' and h_m' are the
  neutral and manoeuvre points of that free airplane;
* stick force F = G η ½ρV² S_e c̄_e C_h (pull positive, trimmed to zero at V_trim by the tab):
  ∂F/∂V = −2 G η S_e c̄_e C₁ (W/S)/V_trim, C₁ = (C_hα (1 − dε/dα) C_mδe − C_hδ C_mα)/Δ,
  Δ = C_Lα C_mδe − C_Lδe C_mα (Phillips 2010 ch. 4), and ∂F/∂n from the pull-up solution;
* forward CG limit: the CG at which trim at C_L,max needs the full up-elevator stop;
* mounting angles for zero tail load at the design C_W: i_w = α_L0,w + C_W/a_w, i_t = ε0,
  CG at h = h_ac − C_m,ac,w/C_W (Phillips 2010 ch. 4).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from fcsdesign.aircraft.model import Aircraft, Condition
from fcsdesign.errors import DesignError
from fcsdesign.statics.coefficients import (
    LongitudinalCoefficients,
    from_components,
    from_condition,
)

_DEG = 180.0 / math.pi


def neutral_point_offset(c: LongitudinalCoefficients) -> float:
    """Static margin K_n = h_n − h = −C_mα/C_Lα (Etkin & Reid 1996 ch. 2)."""
    if c.CL_alpha <= 0:
        raise DesignError(f"C_Lalpha = {c.CL_alpha:.6g}; expected > 0 (lift rising with alpha)")
    return -c.Cm_alpha / c.CL_alpha


def trim(c: LongitudinalCoefficients, CL: float) -> tuple[float, float]:
    """(α, δe) [rad] that trim at lift coefficient ``CL`` (the 2×2 trim matrix)."""
    M = np.array([[c.CL_alpha, c.CL_de], [c.Cm_alpha, c.Cm_de]])
    det = float(np.linalg.det(M))
    if abs(det) < 1e-12 * max(1.0, float(np.abs(M).max()) ** 2):
        raise DesignError(f"trim matrix singular (C_Lα C_mδe − C_Lδe C_mα = {det:.3g}): the "
                          "elevator cannot trim this airplane")
    a, d = np.linalg.solve(M, [CL - c.CL0, -c.Cm0])
    return float(a), float(d)


def weight_coefficient(cond: Condition, V: float | None = None, n: float = 1.0) -> float:
    """C_W = n m g cos γ/(½ρV²S) at true airspeed V (default: the condition's)."""
    V = cond.V if V is None else V
    return n * cond.mass * cond.g * math.cos(cond.theta0) / (0.5 * cond.rho * V**2
                                                             * cond.geometry.S)


def pull_up(c: LongitudinalCoefficients, cond: Condition, V: float | None = None
            ) -> tuple[float, float]:
    """(Δα, Δδe) per g of steady pull-up, q = (n − 1) g/V (stick fixed)."""
    V = cond.V if V is None else V
    CW = weight_coefficient(cond, V)
    qhat = cond.g * cond.geometry.cbar / (2.0 * V**2)
    M = np.array([[c.CL_alpha, c.CL_de], [c.Cm_alpha, c.Cm_de]])
    a, d = np.linalg.solve(M, [CW - c.CL_q * qhat, -c.Cm_q * qhat])
    return float(a), float(d)


def relative_density(cond: Condition) -> float:
    """μ = 2m/(ρ S c̄) (Etkin & Reid 1996 ch. 3)."""
    return 2.0 * cond.mass / (cond.rho * cond.geometry.S * cond.geometry.cbar)


def manoeuvre_offset(c: LongitudinalCoefficients, mu: float) -> float:
    """Stick-fixed manoeuvre margin h_m − h = K_n − C_mq/(2μ − C_Lq)."""
    return neutral_point_offset(c) - c.Cm_q / (2.0 * mu - c.CL_q)


@dataclass(frozen=True)
class Float:
    """The floating elevator: δe_float per rad of α (k_alpha) and per q̂ (k_q)."""

    k_alpha: float
    k_q: float


def free(c: LongitudinalCoefficients, f: Float) -> LongitudinalCoefficients:
    """The stick-free airplane: the elevator replaced by its floating response."""
    from dataclasses import replace

    return replace(c, CL_alpha=c.CL_alpha + c.CL_de * f.k_alpha,
                   Cm_alpha=c.Cm_alpha + c.Cm_de * f.k_alpha,
                   CL_q=c.CL_q + c.CL_de * f.k_q, Cm_q=c.Cm_q + c.Cm_de * f.k_q)


def free_manoeuvre_offset(c: LongitudinalCoefficients, f: Float, mu: float) -> float:
    """Stick-free manoeuvre margin h_m' − h: the CG shift Δh with ∂F/∂n = 0.

    Linear in Δh because C_mδe (and so the float terms) moves with the CG:
    (C_mα' + Δh C_Lα')(1 − C_Lq'/2μ) + C_Lα' (C_mq + k_q (C_mδe + Δh C_Lδe))/2μ = 0.
    """
    cf = free(c, f)
    a = 1.0 - cf.CL_q / (2.0 * mu)
    b = cf.CL_alpha / (2.0 * mu)
    num = cf.Cm_alpha * a + b * (c.Cm_q + f.k_q * c.Cm_de)
    den = cf.CL_alpha * a + b * f.k_q * c.CL_de
    return -num / den


@dataclass(frozen=True)
class StickForces:
    """Stick-force gradients (pull positive): ∂F/∂V [N/(m/s)] at V_trim, ∂F/∂n [N/g]."""

    dF_dV: float
    dF_dn: float
    V_trim: float


def stick_forces(c: LongitudinalCoefficients, cond: Condition, aircraft: Aircraft) -> StickForces:
    """Stick-force gradients at the condition's speed, tab trimmed to zero force there."""
    st = aircraft.static
    e, s = st.elevator, st.surface
    M = np.array([[c.CL_alpha, c.CL_de], [c.Cm_alpha, c.Cm_de]])
    det = float(np.linalg.det(M))
    C1 = (e.Ch_alpha * s.flow_factor * c.Cm_de - e.Ch_de * c.Cm_alpha) / det
    k = e.gearing * s.efficiency * e.S * e.cbar
    W_S = cond.mass * cond.g / cond.geometry.S
    dF_dV = -2.0 * k * C1 * W_S / cond.V
    da, dd = pull_up(c, cond)
    qhat = cond.g * cond.geometry.cbar / (2.0 * cond.V**2)
    # the tail arm, like C_mq and C_Lq, is taken at the reference CG (a first-order CG shift)
    dCh = e.Ch_alpha * (s.flow_factor * da + 2.0 * s.arm / cond.geometry.cbar * qhat) \
        + e.Ch_de * dd
    dF_dn = k * cond.dynamic_pressure * dCh
    return StickForces(dF_dV, dF_dn, cond.V)


def stick_force_curve(c: LongitudinalCoefficients, cond: Condition, aircraft: Aircraft,
                      speeds) -> np.ndarray:
    """Pull force F(V) [N], tab trimmed to zero at the condition's speed:
    F = G η S_e c̄_e C₁ (W/S)(1 − V²/V_trim²) (Etkin & Reid 1996 ch. 2; Phillips 2010 ch. 4)."""
    st = aircraft.static
    if st is None or st.elevator is None:
        raise DesignError("stick forces need the elevator hinge data (static.elevator)")
    e, s = st.elevator, st.surface
    det = c.CL_alpha * c.Cm_de - c.CL_de * c.Cm_alpha
    C1 = (e.Ch_alpha * s.flow_factor * c.Cm_de - e.Ch_de * c.Cm_alpha) / det
    k = e.gearing * s.efficiency * e.S * e.cbar
    V = np.asarray(speeds, float)
    return k * C1 * cond.mass * cond.g / cond.geometry.S * (1.0 - V**2 / cond.V**2)


def float_response(aircraft: Aircraft, cbar: float) -> Float | None:
    """The floating-elevator derivatives from the static section (None without hinge data)."""
    st = aircraft.static
    if st is None or st.elevator is None or st.surface is None:
        return None
    e, s = st.elevator, st.surface
    return Float(-e.Ch_alpha * s.flow_factor / e.Ch_de, -2.0 * e.Ch_alpha * s.arm / cbar / e.Ch_de)


def forward_cg_limit(c: LongitudinalCoefficients, CL_max: float, delta_e_min: float) -> float:
    """CG shift Δh at which trim at C_L,max needs δe = δe_min (the most forward CG)."""
    if CL_max <= 0:
        raise DesignError(f"CL_max = {CL_max}; expected > 0")
    alpha = (CL_max - c.CL0 - c.CL_de * delta_e_min) / c.CL_alpha
    return -(c.Cm0 + c.Cm_alpha * alpha + c.Cm_de * delta_e_min) / CL_max


@dataclass(frozen=True)
class MountingAngles:
    """Zero-tail-load design (Phillips 2010 ch. 4): wing and tail incidences, CG position."""

    i_w: float
    i_t: float | None
    h_cg: float


def mounting_angles(aircraft: Aircraft, cond: Condition) -> MountingAngles | None:
    """i_w = α_L0 + C_W/a_w (α = 0 at the design point), i_t = ε0, h = h_ac − C_m,ac/C_W."""
    st = aircraft.static
    if st is None:
        return None
    CW = weight_coefficient(cond)
    w = st.wing
    i_t = st.surface.downwash0 if st.surface is not None and st.surface.kind == "tail" else None
    return MountingAngles(w.alpha_L0 + CW / w.CL_alpha, i_t, w.h_ac - w.Cm_ac / CW)


@dataclass(frozen=True)
class TrimPoint:
    """One trim solution: speed [m/s], CG (fraction of c̄ or shift), C_L, α and δe [rad]."""

    V: float
    h: float
    CL: float
    alpha: float
    delta_e: float

    def to_dict(self) -> dict:
        """JSON-safe dict (angles also in degrees)."""
        return {"V_mps": self.V, "h": self.h, "CL": self.CL, "alpha_rad": self.alpha,
                "delta_e_rad": self.delta_e, "alpha_deg": self.alpha * _DEG,
                "delta_e_deg": self.delta_e * _DEG}


@dataclass(frozen=True)
class TrimTable:
    """Trim α and δe over speeds and CG positions (``h_is_shift``: h is Δh from the file CG)."""

    points: tuple[TrimPoint, ...]
    absolute: bool
    h_is_shift: bool

    def at(self, h: float) -> tuple[TrimPoint, ...]:
        """The points at one CG position, by speed."""
        return tuple(p for p in self.points if abs(p.h - h) < 1e-12)

    @property
    def cgs(self) -> tuple[float, ...]:
        return tuple(dict.fromkeys(p.h for p in self.points))

    def to_dict(self) -> dict:
        return {"absolute": self.absolute, "h_is_shift": self.h_is_shift,
                "points": [p.to_dict() for p in self.points]}

    def __str__(self) -> str:
        d = "" if self.absolute else "Δ"
        hname = "Δh" if self.h_is_shift else "h"
        rows = [f"{hname:>7s}{'V m/s':>9s}{'C_L':>8s}{d + 'alpha deg':>12s}"
                f"{d + 'delta_e deg':>14s}"]
        for p in self.points:
            rows.append(f"{p.h:7.3f}{p.V:9.2f}{p.CL:8.4f}{p.alpha * _DEG:12.3f}"
                        f"{p.delta_e * _DEG:14.3f}")
        if not self.absolute:
            rows.append("(Δ: increments from the file's reference trim; Δh: CG shift aft, "
                        "fraction of c̄)")
        return "\n".join(rows)


def trim_table(c: LongitudinalCoefficients, cond: Condition, speeds, cgs=None) -> TrimTable:
    """Trim over speeds [m/s] and CG positions (absolute h, or shifts if ``h_ref`` is None)."""
    shift = c.h_ref is None
    if cgs is None or len(cgs) == 0:
        cgs = (0.0,) if shift else (c.h_ref,)
    pts = []
    for h in cgs:
        ch = c.shifted(h) if shift else c.at(h)
        for V in speeds:
            CL = weight_coefficient(cond, V)
            a, d = trim(ch, CL)
            pts.append(TrimPoint(float(V), float(h), CL, a, d))
    return TrimTable(tuple(pts), c.absolute, shift)


@dataclass(frozen=True)
class LongitudinalStatics:
    """Static stability and manoeuvre margins of one condition (positions in c̄, SI, rad).

    ``static_margin`` K_n = h_n − h; ``static_margin_file`` is −C_mα/C_Lα of the file's
    derivatives (equal to it when the data are consistent). Stick-free and stick-force
    entries need the elevator hinge data of the ``static:`` section (None otherwise).
    """

    source: str
    CL_alpha: float
    Cm_alpha: float
    dCm_dCL: float
    static_margin: float
    static_margin_file: float | None
    h_cg: float | None
    h_n: float | None
    stable: bool
    mu: float
    manoeuvre_margin: float
    h_m: float | None
    elevator_per_g: float
    static_margin_free: float | None = None
    h_n_free: float | None = None
    manoeuvre_margin_free: float | None = None
    h_m_free: float | None = None
    stick_forces: StickForces | None = None
    h_forward_limit: float | None = None
    mounting: MountingAngles | None = None
    notes: tuple[str, ...] = field(default_factory=tuple)

    def to_dict(self) -> dict:
        """JSON-safe dict."""
        out = {k: getattr(self, k) for k in self.__dataclass_fields__}
        out["stick_forces"] = None if self.stick_forces is None else dict(
            dF_dV_N_per_mps=self.stick_forces.dF_dV, dF_dn_N_per_g=self.stick_forces.dF_dn,
            V_trim_mps=self.stick_forces.V_trim)
        out["mounting"] = None if self.mounting is None else dict(self.mounting.__dict__)
        out["elevator_per_g_deg"] = self.elevator_per_g * _DEG
        out["notes"] = list(self.notes)
        return out

    def __str__(self) -> str:
        def pos(h):
            return "-" if h is None else f"{h:.4f} c̄"

        lines = [
            f"source: {self.source}",
            f"C_Lalpha = {self.CL_alpha:.4f} /rad, C_malpha = {self.Cm_alpha:.4f} /rad, "
            f"dC_m/dC_L = {self.dCm_dCL:.4f}",
            f"stick-fixed: neutral point h_n = {pos(self.h_n)}, static margin "
            f"{self.static_margin:.4f} ({'stable' if self.stable else 'UNSTABLE: C_malpha > 0'})"
            + ("" if self.static_margin_file is None else
               f"; file -C_malpha/C_Lalpha = {self.static_margin_file:.4f}"),
            f"manoeuvre point h_m = {pos(self.h_m)}, manoeuvre margin "
            f"{self.manoeuvre_margin:.4f} (mu = {self.mu:.2f}); elevator per g "
            f"{self.elevator_per_g * _DEG:.3f} deg/g",
        ]
        if self.static_margin_free is not None:
            lines.append(f"stick-free: neutral point h_n' = {pos(self.h_n_free)}, margin "
                         f"{self.static_margin_free:.4f}; manoeuvre point h_m' = "
                         f"{pos(self.h_m_free)}, margin {self.manoeuvre_margin_free:.4f}")
        if self.stick_forces is not None:
            sf = self.stick_forces
            lines.append(f"stick-force gradients: dF/dV = {sf.dF_dV:.4g} N/(m/s) at "
                         f"{sf.V_trim:.1f} m/s, dF/dn = {sf.dF_dn:.4g} N/g (pull positive)")
        if self.h_forward_limit is not None:
            lines.append(f"forward CG limit (C_L,max with full up elevator): "
                         f"{self.h_forward_limit:.4f} c̄")
        if self.mounting is not None:
            m = self.mounting
            it = "-" if m.i_t is None else f"{m.i_t * _DEG:.3f} deg"
            lines.append(f"zero-tail-load design: i_w = {m.i_w * _DEG:.3f} deg, i_t = {it}, "
                         f"CG at {m.h_cg:.4f} c̄")
        lines += [f"note: {n}" for n in self.notes]
        return "\n".join(lines)


def coefficients(aircraft: Aircraft, condition: str | None = None) -> LongitudinalCoefficients:
    """Component build-up if the file has a ``static:`` section, else the file derivatives."""
    cond = aircraft.condition(condition)
    if aircraft.static is not None:
        return from_components(aircraft.static, cond.geometry.cbar, cond.geometry.S)
    return from_condition(aircraft, cond.name)


def longitudinal_statics(aircraft: Aircraft, condition: str | None = None) -> LongitudinalStatics:
    """Neutral points, margins, elevator per g, stick forces and CG limits of a condition."""
    cond = aircraft.condition(condition)
    c = coefficients(aircraft, cond.name)
    notes = []
    sm_file = None
    if aircraft.static is not None and (cond.derivatives or cond.longitudinal_plant):
        sm_file = neutral_point_offset(from_condition(aircraft, cond.name))
    Kn = neutral_point_offset(c)
    mu = relative_density(cond)
    Km = manoeuvre_offset(c, mu)
    _, dd = pull_up(c, cond)
    h = c.h_ref
    out = dict(source=c.source, CL_alpha=c.CL_alpha, Cm_alpha=c.Cm_alpha,
               dCm_dCL=c.Cm_alpha / c.CL_alpha, static_margin=Kn, static_margin_file=sm_file,
               h_cg=h, h_n=None if h is None else h + Kn, stable=bool(c.Cm_alpha < 0), mu=mu,
               manoeuvre_margin=Km, h_m=None if h is None else h + Km, elevator_per_g=dd)
    f = float_response(aircraft, cond.geometry.cbar)
    if f is not None:
        Kf = neutral_point_offset(free(c, f))
        Kmf = free_manoeuvre_offset(c, f, mu)
        out.update(static_margin_free=Kf, h_n_free=h + Kf, manoeuvre_margin_free=Kmf,
                   h_m_free=h + Kmf, stick_forces=stick_forces(c, cond, aircraft))
    st = aircraft.static
    if st is not None and st.CL_max is not None and st.delta_e_min is not None:
        out["h_forward_limit"] = h + forward_cg_limit(c, st.CL_max, st.delta_e_min)
    elif st is not None:
        notes.append("forward CG limit needs static.CL_max and static.delta_e_min")
    out["mounting"] = mounting_angles(aircraft, cond)
    if st is None:
        notes.append("no static: section: margins from the file's derivatives; CG position "
                     "unknown, so points are given as margins from the CG")
    if not c.absolute and cond.CD is None:
        notes.append("the condition gives no C_D: C_Lalpha taken as -C_Zalpha")
    if not c.absolute:
        notes.append("C_mq and C_Lq about the reference CG; trim angles are increments from "
                     "the file's reference trim")
    return LongitudinalStatics(**out, notes=tuple(notes))
