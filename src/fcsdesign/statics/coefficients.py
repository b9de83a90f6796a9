"""Whole-airplane longitudinal coefficients for statics, from components or from the file.

Two sources, one result type (:class:`LongitudinalCoefficients`, per rad, stability axes,
about the reference CG ``h_ref``):

* :func:`from_components` — Phillips, *Mechanics of Flight*, 2nd ed. (2010), ch. 4 (the
  wing + aft tail equations; canard and flying wing the same with a signed arm):
  C_Lα = a_w + η (S_t/S) a_t (1 − dε/dα), C_Lδe = η (S_t/S) a_t ε_e,
  C_mα = −(ℓ_w/c̄) a_w − η (S_t ℓ_t/(S c̄)) a_t (1 − dε/dα),
  C_mδe = η (S_t c̄_t/(S c̄)) C_m,ac,t,δe − η (S_t ℓ_t/(S c̄)) a_t ε_e,
  C_L0 = a_w (i_w − α_L0,w) + η (S_t/S) a_t (i_t − ε0),
  C_m0 = C_m,ac,w − (ℓ_w/c̄) a_w (i_w − α_L0,w) − η (S_t ℓ_t/(S c̄)) a_t (i_t − ε0),
  with ℓ_w = (h_ac − h) c̄ and the tail-volume rate terms C_Lq = 2 η V_H a_t, C_mq =
  −2 η V_H a_t ℓ_t/c̄ (Etkin & Reid 1996 ch. 5; V_H = S_t ℓ_t/(S c̄)).
* :func:`from_condition` — the file's derivatives, Etkin & Reid (1996) Table 4.4 inverted:
  C_Lα = −C_Zα − C_D (C_Zα = −(C_Lα + C_D)), C_mα = M_w/(½ρVS c̄), ...; α and δe are then
  increments from the file's reference trim (``C_L0`` = the reference C_L, ``C_m0`` = 0).

Moving the CG from h0 to h (Etkin & Reid 1996 ch. 2, drag and thrust offsets
neglected): C_m(h) = C_m(h0) + (h − h0) C_L, term by term; C_Lq and C_mq stay at h0.
"""

from __future__ import annotations

from dataclasses import dataclass, replace

from fcsdesign.aircraft.model import Aircraft, Condition
from fcsdesign.aircraft.static_model import StaticData
from fcsdesign.errors import DesignError


@dataclass(frozen=True)
class LongitudinalCoefficients:
    """Lift and pitching-moment coefficients of the whole airplane about the CG ``h_ref``.

    ``absolute``: α and δe are measured from the fuselage reference line and elevator zero
    (component data); otherwise they are increments from the file's reference trim.
    """

    CL0: float
    CL_alpha: float
    CL_de: float
    Cm0: float
    Cm_alpha: float
    Cm_de: float
    CL_q: float
    Cm_q: float
    h_ref: float | None
    absolute: bool
    source: str

    def at(self, h: float) -> LongitudinalCoefficients:
        """The coefficients about another CG position h (fraction of c̄)."""
        if self.h_ref is None:
            raise DesignError("the CG position is not known (no static: section with h_cg); "
                              "expected static.h_cg, or a CG shift (shifted)")
        return self.shifted(h - self.h_ref)

    def shifted(self, dh: float) -> LongitudinalCoefficients:
        """The coefficients about a CG moved aft by ``dh`` (fraction of c̄)."""
        h = None if self.h_ref is None else self.h_ref + dh
        return replace(self, Cm0=self.Cm0 + dh * self.CL0,
                       Cm_alpha=self.Cm_alpha + dh * self.CL_alpha,
                       Cm_de=self.Cm_de + dh * self.CL_de, h_ref=h)

    def to_dict(self) -> dict:
        """JSON-safe dict."""
        return dict(self.__dict__)

    def __str__(self) -> str:
        h = "?" if self.h_ref is None else f"{self.h_ref:.4f}"
        return (f"about h = {h} c̄ ({self.source}): C_L0 = {self.CL0:.4f}, C_Lalpha = "
                f"{self.CL_alpha:.4f}, C_Lde = {self.CL_de:.4f}, C_m0 = {self.Cm0:.4f}, "
                f"C_malpha = {self.Cm_alpha:.4f}, C_mde = {self.Cm_de:.4f}, C_Lq = "
                f"{self.CL_q:.4f}, C_mq = {self.Cm_q:.4f} (per rad)")


def from_components(static: StaticData, cbar: float, S: float) -> LongitudinalCoefficients:
    """Phillips (2010) ch. 4 build-up about ``static.h_cg`` (see the module docstring)."""
    w, s = static.wing, static.surface
    lw = (w.h_ac - static.h_cg) * cbar
    aw0 = w.incidence - w.alpha_L0
    CL0, CLa, CLde = w.CL_alpha * aw0, w.CL_alpha, w.CL_de
    Cm0 = w.Cm_ac - lw / cbar * w.CL_alpha * aw0
    Cma = -lw / cbar * w.CL_alpha
    Cmde = w.Cm_ac_de - lw / cbar * w.CL_de
    CLq = Cmq = 0.0
    if s is not None:
        k = s.efficiency * s.S / S * s.CL_alpha  # η (S_t/S) a_t
        VH = s.S * s.arm / (S * cbar)
        CL0 += k * s.angle0
        CLa += k * s.flow_factor
        CLde += k * s.tau
        Cm0 -= k * s.arm / cbar * s.angle0
        Cma -= k * s.arm / cbar * s.flow_factor
        Cmde += s.efficiency * s.S * s.cbar / (S * cbar) * s.Cm_ac_de - k * s.arm / cbar * s.tau
        CLq = 2.0 * s.efficiency * VH * s.CL_alpha
        Cmq = -2.0 * s.efficiency * VH * s.CL_alpha * s.arm / cbar
    return LongitudinalCoefficients(CL0, CLa, CLde, Cm0, Cma, Cmde, CLq, Cmq, static.h_cg, True,
                                    "component build-up (static: section)")


def nondimensional(cond: Condition) -> dict[str, float]:
    """The condition's longitudinal derivatives as Etkin coefficients (Table 4.4 inverted).

    From a published matrix the dimensional derivatives are read off A and B with Z_ẇ = 0
    (so M_ẇ Z_w/I_y stays folded into M_w); stability axes only.
    """
    if cond.axes != "stability":
        raise DesignError(f"condition {cond.name!r}: statics need stability-axis data; "
                          f"got {cond.axes} axes")
    d = cond.derivatives
    m, Iy, V = cond.mass, cond.inertia.Iy, cond.V
    if "Z_w" not in d:
        p = cond.longitudinal_plant
        if p is None:
            raise DesignError(f"condition {cond.name!r}: no longitudinal data")
        A, B = p.A, p.B
        de = p.inputs.index("delta_e") if "delta_e" in p.inputs else None
        d = {"Z_w": m * A[1, 1], "Z_q": m * (A[1, 2] - cond.U0), "M_w": Iy * A[2, 1],
             "M_q": Iy * A[2, 2], "Z_de": m * B[1, de] if de is not None else 0.0,
             "M_de": Iy * B[2, de] if de is not None else 0.0}
    k = 0.5 * cond.rho * V * cond.geometry.S
    kq = 0.25 * cond.rho * V * cond.geometry.S * cond.geometry.cbar
    Q = 0.5 * cond.rho * V**2 * cond.geometry.S
    c = cond.geometry.cbar
    g = d.get
    return {"CZ_alpha": g("Z_w", 0.0) / k, "Cm_alpha": g("M_w", 0.0) / (k * c),
            "CZ_q": g("Z_q", 0.0) / kq, "Cm_q": g("M_q", 0.0) / (kq * c),
            "CZ_de": g("Z_de", 0.0) / Q, "Cm_de": g("M_de", 0.0) / (Q * c)}


def from_condition(aircraft: Aircraft | Condition, condition: str | None = None, *,
                   h_ref: float | None = None) -> LongitudinalCoefficients:
    """Whole-airplane coefficients from the file's derivatives (increments from its trim)."""
    cond = aircraft if isinstance(aircraft, Condition) else aircraft.condition(condition)
    if h_ref is None and isinstance(aircraft, Aircraft) and aircraft.static is not None:
        h_ref = aircraft.static.h_cg
    n = nondimensional(cond)
    CD = cond.CD or 0.0
    CL_ref = cond.CL if cond.CL is not None else cond.CW0
    return LongitudinalCoefficients(
        CL0=CL_ref, CL_alpha=-n["CZ_alpha"] - CD, CL_de=-n["CZ_de"], Cm0=0.0,
        Cm_alpha=n["Cm_alpha"], Cm_de=n["Cm_de"], CL_q=-n["CZ_q"], Cm_q=n["Cm_q"], h_ref=h_ref,
        absolute=False, source=f"file derivatives of condition {cond.name!r} (Etkin & Reid "
        "1996 Table 4.4 inverted)")
