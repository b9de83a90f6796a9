"""Stability-derivative estimates from geometry (tail-volume formulas), against the file.

Longitudinal tail terms (Etkin & Reid 1996 ch. 5; Nelson 1998 ch. 3; the UC3M lecture notes,
"Estimation of the stability derivatives": the whole airplane ≈ 1.1 × the tail):
V_H = S_t ℓ_t/(S c̄), C_Zq = −2 η a_t V_H, C_mq = −2 η a_t V_H ℓ_t/c̄,
C_Zα̇ = −2 η a_t V_H dε/dα, C_mα̇ = −2 η a_t V_H (ℓ_t/c̄) dε/dα.

Fin terms (Etkin & Reid 1996 ch. 5; the lecture notes' table of lateral tail contributions),
V_V = S_F ℓ_F/(S b), k = η_F a_F: C_Yβ = −k (S_F/S)(1 − dσ/dβ), C_nβ = k V_V (1 − dσ/dβ),
C_lβ = −k (S_F z_F/(S b))(1 − dσ/dβ), C_Yp = −k (S_F/S)(2 z_F/b), C_np = k V_V (2 z_F/b),
C_Yr = k (S_F/S)(2ℓ_F/b), C_lr = k (S_F z_F/(S b))(2ℓ_F/b), C_nr = −k V_V (2ℓ_F/b),
C_Ydr = k τ_r S_F/S, C_ndr = −k τ_r V_V, C_ldr = k τ_r S_F z_F/(S b) (rudder TE left positive).

Speed terms (Etkin & Reid 1996 ch. 5 with C_Tu: 0 gliding, −2 C_T0 jet at constant thrust,
−3 C_T0 propeller at constant power, C_T0 = C_D0 + C_W0 sin θ0; Prandtl-Glauert with sweep
for C_L(M)): C_Xu = C_Tu − M C_DM, C_Zu = −M² cos²Λ/(1 − M² cos²Λ) C_L0, C_mu = 0
(no Mach data for C_m).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from fcsdesign.aircraft.model import Aircraft
from fcsdesign.errors import DesignError
from fcsdesign.statics.coefficients import nondimensional

TAIL_FACTOR = 1.1  # whole airplane ≈ 1.1 × tail (the lecture notes, after Etkin & Reid)


@dataclass(frozen=True)
class Estimate:
    """One derivative estimate, the file's value (None if absent) and the formula used."""

    key: str
    estimate: float
    file_value: float | None
    formula: str

    @property
    def ratio(self) -> float | None:
        """estimate / file value (None when the file has none or it is zero)."""
        if self.file_value is None or self.file_value == 0:
            return None
        return self.estimate / self.file_value

    def to_dict(self) -> dict:
        return {"key": self.key, "estimate": self.estimate, "file_value": self.file_value,
                "ratio": self.ratio, "formula": self.formula}


@dataclass(frozen=True)
class EstimateTable:
    """Estimates of one condition; ``factor`` multiplies the longitudinal tail terms."""

    condition: str
    factor: float
    rows: tuple[Estimate, ...]

    def get(self, key: str) -> Estimate | None:
        return next((r for r in self.rows if r.key == key), None)

    def to_dict(self) -> dict:
        return {"condition": self.condition, "factor": self.factor,
                "rows": [r.to_dict() for r in self.rows]}

    def __str__(self) -> str:
        head = f"{'derivative':14s}{'estimate':>12s}{'file':>12s}{'ratio':>8s}  formula"
        out = [head, "-" * len(head)]
        for r in self.rows:
            fv = "-" if r.file_value is None else f"{r.file_value:.4g}"
            ra = "-" if r.ratio is None else f"{r.ratio:.2f}"
            out.append(f"{r.key:14s}{r.estimate:12.4g}{fv:>12s}{ra:>8s}  {r.formula}")
        return "\n".join(out)


def _file_lateral(cond) -> dict[str, float]:
    d = cond.derivatives
    if "L_p" not in d:
        return {}
    V, S, b, rho = cond.V, cond.geometry.S, cond.geometry.b, cond.rho
    k, kr, Q = 0.5 * rho * V * S, 0.25 * rho * V * b * S, 0.5 * rho * V**2 * S
    g = d.get
    return {"CY_beta": g("Y_v", 0) / k, "Cl_beta": g("L_v", 0) / (k * b),
            "Cn_beta": g("N_v", 0) / (k * b), "CY_p": g("Y_p", 0) / kr,
            "Cn_p": g("N_p", 0) / (kr * b), "CY_r": g("Y_r", 0) / kr,
            "Cl_r": g("L_r", 0) / (kr * b), "Cn_r": g("N_r", 0) / (kr * b),
            "CY_dr": g("Y_dr", 0) / Q, "Cl_dr": g("L_dr", 0) / (Q * b),
            "Cn_dr": g("N_dr", 0) / (Q * b)}


def _file_longitudinal(cond) -> dict[str, float]:
    d = cond.derivatives
    if "M_q" not in d:
        return {}
    n = nondimensional(cond)
    V, S, c, rho = cond.V, cond.geometry.S, cond.geometry.cbar, cond.rho
    kd = 0.25 * rho * c * S
    k = 0.5 * rho * V * S
    CW0 = cond.CW0
    th = cond.theta0
    return {"CZ_q": n["CZ_q"], "Cm_q": n["Cm_q"],
            "CZ_alphadot": d.get("Z_wdot", 0.0) / kd,
            "Cm_alphadot": d.get("M_wdot", 0.0) / (kd * c),
            "CX_u": (d["X_u"] - rho * V * S * CW0 * math.sin(th)) / k,
            "CZ_u": (d["Z_u"] + rho * V * S * CW0 * math.cos(th)) / k,
            "Cm_u": d["M_u"] / (k * c)}


def estimates(aircraft: Aircraft, condition: str | None = None, *,
              factor: float = TAIL_FACTOR) -> EstimateTable:
    """Tail-volume, fin and speed-derivative estimates, each beside the file's value."""
    st = aircraft.static
    if st is None:
        raise DesignError(f"{aircraft.name}: derivative estimates need the component data of "
                          "a static: section (see docs/aircraft-data.md)")
    cond = aircraft.condition(condition)
    S, c, b = cond.geometry.S, cond.geometry.cbar, cond.geometry.b
    lon, lat = _file_longitudinal(cond), _file_lateral(cond)
    rows: list[Estimate] = []

    def add(key, value, formula, file):
        rows.append(Estimate(key, float(value), file.get(key), formula))

    s = st.surface
    if s is not None and s.kind == "tail":
        k = 2.0 * s.efficiency * s.CL_alpha * s.S * s.arm / (S * c)  # 2 η a_t V_H
        deda = 1.0 - s.flow_factor
        f = f"× {factor:g}" if factor != 1 else ""
        add("CZ_q", -factor * k, f"-2 eta a_t V_H {f}", lon)
        add("Cm_q", -factor * k * s.arm / c, f"-2 eta a_t V_H l_t/cbar {f}", lon)
        add("CZ_alphadot", -k * deda, "-2 eta a_t V_H deps/dalpha", lon)
        add("Cm_alphadot", -k * deda * s.arm / c, "-2 eta a_t V_H (l_t/cbar) deps/dalpha", lon)
    F = st.fin
    if F is not None:
        k = F.efficiency * F.CL_alpha
        VV = F.S * F.arm / (S * b)
        sw = 1.0 - F.sidewash_gradient
        add("CY_beta", -k * F.S / S * sw, "-eta a_F (S_F/S)(1 - dsigma/dbeta)", lat)
        add("Cn_beta", k * VV * sw, "eta a_F V_V (1 - dsigma/dbeta)", lat)
        add("Cl_beta", -k * F.S * F.height / (S * b) * sw,
            "-eta a_F (S_F z_F/(S b))(1 - dsigma/dbeta) (fin only)", lat)
        add("CY_p", -k * F.S / S * 2 * F.height / b, "-eta a_F (S_F/S)(2 z_F/b)", lat)
        add("Cn_p", k * VV * 2 * F.height / b, "eta a_F V_V (2 z_F/b) (fin only)", lat)
        add("CY_r", k * F.S / S * 2 * F.arm / b, "eta a_F (S_F/S)(2 l_F/b)", lat)
        add("Cl_r", k * F.S * F.height / (S * b) * 2 * F.arm / b,
            "eta a_F (S_F z_F/(S b))(2 l_F/b) (fin only)", lat)
        add("Cn_r", -k * VV * 2 * F.arm / b, "-eta a_F V_V (2 l_F/b) (fin only)", lat)
        if F.tau > 0:
            add("CY_dr", k * F.tau * F.S / S, "eta a_F tau_r S_F/S", lat)
            add("Cn_dr", -k * F.tau * VV, "-eta a_F tau_r V_V", lat)
            add("Cl_dr", k * F.tau * F.S * F.height / (S * b), "eta a_F tau_r S_F z_F/(S b)",
                lat)
    if cond.CD is not None:
        CT0 = cond.CD + cond.CW0 * math.sin(cond.theta0)
        CTu = {"glider": 0.0, "jet": -2.0 * CT0, "propeller": -3.0 * CT0}[st.propulsion]
        M = cond.mach or 0.0
        add("CX_u", CTu - M * st.CD_M, f"C_Tu - M C_DM ({st.propulsion}: C_Tu = "
            f"{CTu:.4g})", lon)
        mc = (M * math.cos(st.sweep)) ** 2
        CL0 = cond.CL if cond.CL is not None else cond.CW0
        add("CZ_u", -mc / (1.0 - mc) * CL0, "-M^2 cos^2(sweep)/(1 - M^2 cos^2(sweep)) C_L0",
            lon)
    return EstimateTable(cond.name, factor, tuple(rows))
