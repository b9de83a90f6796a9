"""Derivative conversions into dimensional, unnormalised SI stability-axis form.

Nondimensional → dimensional: Etkin & Reid, *Dynamics of Flight* (3rd ed., 1996), Tables 4.4
(longitudinal) and 4.5 (lateral), with û = Δu/u0, α = w/u0, q̂ = q c̄/2u0, α̇̂ = α̇ c̄/2u0,
β = v/u0, p̂ = p b/2u0, r̂ = r b/2u0; control derivatives per rad (throttle per unit δt):
X_δ = C_Xδ ½ρu0²S, M_δ = C_mδ ½ρu0²S c̄, L_δ = C_lδ ½ρu0²S b.
US customary → SI: each dimensional derivative is force × length^k × time^n; only the force
(lbf) and length (ft) factors change.
"""

from __future__ import annotations

import math

from fcsdesign.units import FT, LBF

#: Nondimensional keys accepted per axis (all per rad; rates per hat-rate).
NONDIM_KEYS = {
    "longitudinal": (
        "CX_u", "CX_alpha", "CX_q", "CX_alphadot", "CZ_u", "CZ_alpha", "CZ_q", "CZ_alphadot",
        "Cm_u", "Cm_alpha", "Cm_q", "Cm_alphadot", "CX_de", "CZ_de", "Cm_de", "CX_dt", "CZ_dt",
        "Cm_dt",
    ),
    "lateral": (
        "CY_beta", "CY_p", "CY_r", "Cl_beta", "Cl_p", "Cl_r", "Cn_beta", "Cn_p", "Cn_r",
        "CY_da", "CY_dr", "Cl_da", "Cl_dr", "Cn_da", "Cn_dr",
    ),
}
NONDIM_REQUIRED = {
    "longitudinal": ("CX_u", "CX_alpha", "CZ_u", "CZ_alpha", "Cm_u", "Cm_alpha", "Cm_q"),
    "lateral": ("CY_beta", "Cl_beta", "Cl_p", "Cl_r", "Cn_beta", "Cn_p", "Cn_r"),
}

#: (SI factor per US unit) for each dimensional key: lbf^1 ft^k.
_US_FACTOR = {}
for _k in ("X_u", "X_w", "Z_u", "Z_w", "Y_v", "X_wdot", "Z_wdot"):
    _US_FACTOR[_k] = LBF / FT  # lbf/(ft/s), lbf/(ft/s^2)
for _k in ("X_q", "Z_q", "Y_p", "Y_r", "M_u", "M_w", "L_v", "N_v", "M_wdot"):
    _US_FACTOR[_k] = LBF  # lbf/(rad/s), ft lbf/(ft/s), ft lbf/(ft/s^2)
for _k in ("M_q", "L_p", "L_r", "N_p", "N_r"):
    _US_FACTOR[_k] = LBF * FT  # ft lbf/(rad/s)
for _k in ("X_de", "Z_de", "X_dt", "Z_dt", "Y_da", "Y_dr"):
    _US_FACTOR[_k] = LBF  # lbf per rad (or per unit throttle)
for _k in ("M_de", "M_dt", "L_da", "L_dr", "N_da", "N_dr"):
    _US_FACTOR[_k] = LBF * FT  # ft lbf per rad

DIM_KEYS = {
    "longitudinal": (
        "X_u", "X_w", "X_q", "X_wdot", "Z_u", "Z_w", "Z_q", "Z_wdot", "M_u", "M_w", "M_q",
        "M_wdot", "X_de", "Z_de", "M_de", "X_dt", "Z_dt", "M_dt",
    ),
    "lateral": (
        "Y_v", "Y_p", "Y_r", "L_v", "L_p", "L_r", "N_v", "N_p", "N_r", "Y_da", "Y_dr", "L_da",
        "L_dr", "N_da", "N_dr",
    ),
}
DIM_REQUIRED = {
    "longitudinal": ("X_u", "X_w", "Z_u", "Z_w", "M_u", "M_w", "M_q"),
    "lateral": ("Y_v", "L_v", "L_p", "L_r", "N_v", "N_p", "N_r"),
}


def us_to_si(key: str, value: float) -> float:
    """Convert one unnormalised dimensional derivative from US customary to SI."""
    return value * _US_FACTOR[key]


def denormalise(key: str, value: float, m: float, Ix: float, Iy: float, Iz: float) -> float:
    """Nelson/McRuer normalised derivative (per unit mass or inertia) → unnormalised."""
    scale = {"X": m, "Y": m, "Z": m, "L": Ix, "M": Iy, "N": Iz}[key[0]]
    return value * scale


def longitudinal_from_nondim(
    c: dict[str, float], rho: float, u0: float, S: float, cbar: float, CW0: float, theta0: float
) -> dict[str, float]:
    """Etkin & Reid (1996) Table 4.4: nondimensional → dimensional longitudinal derivatives."""
    g = c.get
    k = 0.5 * rho * u0 * S
    kq = 0.25 * rho * u0 * cbar * S
    kd = 0.25 * rho * cbar * S
    Q = 0.5 * rho * u0**2 * S
    return {
        "X_u": rho * u0 * S * CW0 * math.sin(theta0) + k * g("CX_u", 0.0),
        "Z_u": -rho * u0 * S * CW0 * math.cos(theta0) + k * g("CZ_u", 0.0),
        "M_u": k * cbar * g("Cm_u", 0.0),
        "X_w": k * g("CX_alpha", 0.0),
        "Z_w": k * g("CZ_alpha", 0.0),
        "M_w": k * cbar * g("Cm_alpha", 0.0),
        "X_q": kq * g("CX_q", 0.0),
        "Z_q": kq * g("CZ_q", 0.0),
        "M_q": kq * cbar * g("Cm_q", 0.0),
        "X_wdot": kd * g("CX_alphadot", 0.0),
        "Z_wdot": kd * g("CZ_alphadot", 0.0),
        "M_wdot": kd * cbar * g("Cm_alphadot", 0.0),
        "X_de": Q * g("CX_de", 0.0),
        "Z_de": Q * g("CZ_de", 0.0),
        "M_de": Q * cbar * g("Cm_de", 0.0),
        "X_dt": Q * g("CX_dt", 0.0),
        "Z_dt": Q * g("CZ_dt", 0.0),
        "M_dt": Q * cbar * g("Cm_dt", 0.0),
    }


def lateral_from_nondim(c: dict[str, float], rho: float, u0: float, S: float, b: float
                        ) -> dict[str, float]:
    """Etkin & Reid (1996) Table 4.5: nondimensional → dimensional lateral derivatives."""
    g = c.get
    k = 0.5 * rho * u0 * S
    kr = 0.25 * rho * u0 * b * S
    Q = 0.5 * rho * u0**2 * S
    return {
        "Y_v": k * g("CY_beta", 0.0),
        "L_v": k * b * g("Cl_beta", 0.0),
        "N_v": k * b * g("Cn_beta", 0.0),
        "Y_p": kr * g("CY_p", 0.0),
        "L_p": kr * b * g("Cl_p", 0.0),
        "N_p": kr * b * g("Cn_p", 0.0),
        "Y_r": kr * g("CY_r", 0.0),
        "L_r": kr * b * g("Cl_r", 0.0),
        "N_r": kr * b * g("Cn_r", 0.0),
        "Y_da": Q * g("CY_da", 0.0),
        "Y_dr": Q * g("CY_dr", 0.0),
        "L_da": Q * b * g("Cl_da", 0.0),
        "L_dr": Q * b * g("Cl_dr", 0.0),
        "N_da": Q * b * g("Cn_da", 0.0),
        "N_dr": Q * b * g("Cn_dr", 0.0),
    }
