"""Dryden turbulence (MIL-F-8785C §3.7): intensities, scale lengths, spectra, shaping filters.

Spectra, MIL-F-8785C §3.7.2 (Dryden form; also MIL-STD-1797A / MIL-HDBK-1797 appendix),
frozen field crossed at true airspeed V, so the temporal frequency is omega = Omega V
(Omega spatial, rad/m) and Phi(omega) = Phi(Omega)/V:

    Phi_u(omega) = sigma_u^2 (2 L_u/(pi V)) / (1 + (L_u omega/V)^2)
    Phi_v(omega) = sigma_v^2 (L_v/(pi V)) (1 + 3 (L_v omega/V)^2) / (1 + (L_v omega/V)^2)^2
    Phi_w(omega) = sigma_w^2 (L_w/(pi V)) (1 + 3 (L_w omega/V)^2) / (1 + (L_w omega/V)^2)^2
    Phi_p(omega) = sigma_w^2/(V L_w) 0.8 (pi L_w/(4 b))^(1/3) / (1 + (4 b omega/(pi V))^2)
    Phi_q(omega) = (omega/V)^2 / (1 + (4 b omega/(pi V))^2) Phi_w(omega)
    Phi_r(omega) = (omega/V)^2 / (1 + (3 b omega/(pi V))^2) Phi_v(omega)

PSD convention (used everywhere in this module):

* ``Phi`` is the **one-sided** spectrum of MIL-F-8785C, omega in rad/s:
  sigma^2 = integral_0^inf Phi(omega) d omega (units (m/s)^2 per rad/s, or (rad/s)^2 per rad/s).
* The shaping filters are driven by **unit-intensity** continuous white noise n(t),
  E[n(t) n(t + tau)] = delta(tau), i.e. two-sided PSD S_nn = 1 with
  sigma^2 = (1/2 pi) integral_-inf^inf S d omega. A filter H therefore has
  |H(j omega)|^2 = pi Phi(omega), and the output variance is sigma^2 exactly.
* the response of an airplane to these filters' noise — exact RMS by the Lyapunov equation,
  white-noise simulation, output spectra — is :mod:`fcsdesign.analysis.stochastic`, with
  the same convention.

Rotary gusts, body axes x forward, y right, z down (the UC3M notes' gust vector, 'Gust
alleviation': p_g = dw_g/dy, r_2g = dv_g/dx): p_g = dw_g/dy, q_g = -dw_g/dx, r_g = dv_g/dx.
These are the *equivalent airframe rotations*: a wing or tail at (x, y) sees the relative air of an
airplane rotating at p - p_g, q - q_g, r - r_g, which is how ``fcsdesign.lateral`` and
``fcsdesign.longitudinal`` take their gust inputs (aero terms in v - v_g, p - p_g, r - r_g).
In a frozen field the airplane at X = V t sees d/dt = V d/dx, so q_g -> -(s/V) w_g and
r_g -> +(s/V) v_g at low frequency. MIL-F-8785C writes Phi_q = ±..., Phi_r = ∓... because
the sign depends on this definition; auto-spectra and RMS do not, the cross-correlations of
q_g with w_g and r_g with v_g do. [flag: sign convention chosen here, not read on the spec]

Intensities and scale lengths (the data below, tagged [S] = agreed by several
independent secondary sources, not read on the MIL-F-8785C document itself):

* low altitude, h <= 1000 ft (h above ground, ft): L_w = h, L_u = L_v = h/(0.177 + 0.000823 h)^1.2
  (MIL-F-8785C Fig. 10, p. 55); sigma_w = 0.1 W_20, sigma_u = sigma_v =
  sigma_w/(0.177 + 0.000823 h)^0.4 (Fig. 11, p. 56) [S: JSBSim FGWinds.cpp, MathWorks
  Aerospace Blockset Dryden block documentation and generated code]; W_20 (wind at 20 ft)
  = 15, 30, 45 kt for light, moderate, severe (§3.7.2, low-altitude model) [S];
* medium/high altitude, h >= 2000 ft: L_u = L_v = L_w = 1750 ft for the Dryden form
  (§3.7.2.1, p. 48) [S: JSBSim]; sigma_u = sigma_v = sigma_w from Fig. 7 (p. 49),
  "turbulence intensity, exceedance probability and altitude", read as the 7 x 12 table
  below [S: JSBSim, MathWorks, rotors_simulator all carry the same numbers]; light, moderate,
  severe = probability of exceedance 1e-2, 1e-3, 1e-5 [S];
* 1000 ft < h < 2000 ft: sigma and L interpolated linearly in h between the low-altitude
  values at 1000 ft and the medium/high values at 2000 ft. **Unconfirmed** [U]: the spec
  text on this band was not read; MathWorks interpolates the outputs, JSBSim the parameters
  (with a different end point). Flagged in ``TurbulenceParameters.flags``.

MIL-HDBK-1797 writes the same physical spectra with L_v, L_w halved (2 L_v, 2 L_w inside the
formulas); use the MIL-F-8785C lengths here.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass, field

import control
import numpy as np

from fcsdesign.errors import DesignError, non_negative, positive
from fcsdesign.jsonnum import json_number
from fcsdesign.units import FT, KT

__all__ = [
    "GUST_COMPONENTS",
    "NOISE_INPUTS",
    "TurbulenceParameters",
    "turbulence_parameters",
    "low_altitude_parameters",
    "high_altitude_intensity",
    "phi_u",
    "phi_v",
    "phi_w",
    "phi_p",
    "phi_q",
    "phi_r",
    "dryden_psd",
    "dryden_filter",
]

GUST_COMPONENTS = ("u_g", "v_g", "w_g", "p_g", "q_g", "r_g")
#: Unit white-noise inputs of the shaping filters; q_g shares n_w with w_g, r_g shares n_v.
NOISE_INPUTS = ("n_u", "n_v", "n_w", "n_p")
_NOISE_OF = {"u_g": "n_u", "v_g": "n_v", "w_g": "n_w", "p_g": "n_p", "q_g": "n_w", "r_g": "n_v"}

# ---------------------------------------------------------------------------- data (as printed)
SOURCE = "MIL-F-8785C (5 Nov 1980) §3.7.2, Figs. 7, 10, 11; values [S], see module docstring"
LOW_ALTITUDE_MAX_FT = 1000.0
MEDIUM_ALTITUDE_MIN_FT = 2000.0
#: Wind speed at 20 ft for the low-altitude model, kt (MIL-F-8785C §3.7.2) [S].
W20_KT = {"light": 15.0, "moderate": 30.0, "severe": 45.0}
#: Probability of exceedance for the medium/high-altitude intensities (Fig. 7) [S].
SEVERITY_POE = {"light": 1e-2, "moderate": 1e-3, "severe": 1e-5}
#: Dryden scale length above 2000 ft, ft (§3.7.2.1, p. 48) [S].
DRYDEN_L_MEDIUM_HIGH_FT = 1750.0
#: Fig. 7 (p. 49): altitude, ft (columns) ...
HIGH_ALTITUDE_FT = (500.0, 1750.0, 3750.0, 7500.0, 15000.0, 25000.0, 35000.0, 45000.0,
                    55000.0, 65000.0, 75000.0, 80000.0)
#: ... probability of exceedance (rows) ...
HIGH_ALTITUDE_POE = (2e-1, 1e-1, 1e-2, 1e-3, 1e-4, 1e-5, 1e-6)
#: ... RMS intensity sigma_u = sigma_v = sigma_w, ft/s [S: JSBSim FGWinds.cpp "Figure 7 from
#: p. 49 of MIL-F-8785C"; MathWorks Dryden block "Medium/High Altitude Intensity" table].
HIGH_ALTITUDE_SIGMA_FTPS = (
    (3.2, 2.2, 1.5, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0),
    (4.2, 3.6, 3.3, 1.6, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0),
    (6.6, 6.9, 7.4, 6.7, 4.6, 2.7, 0.4, 0.0, 0.0, 0.0, 0.0, 0.0),
    (8.6, 9.6, 10.6, 10.1, 8.0, 6.6, 5.0, 4.2, 2.7, 0.0, 0.0, 0.0),
    (11.8, 13.0, 16.0, 15.1, 11.6, 9.7, 8.1, 8.2, 7.9, 4.9, 3.2, 2.1),
    (15.6, 17.6, 23.0, 23.6, 22.1, 20.0, 16.0, 15.1, 12.1, 7.9, 6.2, 5.1),
    (18.7, 21.5, 28.4, 30.2, 30.7, 31.0, 25.2, 23.1, 17.5, 10.7, 8.4, 7.2),
)


# ---------------------------------------------------------------------------- parameters
@dataclass(frozen=True)
class TurbulenceParameters:
    """Dryden intensities sigma [m/s] and scale lengths L [m], SI.

    Build one with :func:`turbulence_parameters` (MIL-F-8785C against altitude) or directly
    for user-chosen values (``region="user"``).
    """

    sigma_u: float
    sigma_v: float
    sigma_w: float
    L_u: float
    L_v: float
    L_w: float
    altitude: float | None = None
    region: str = "user"
    severity: str | None = None
    w20: float | None = None
    probability_of_exceedance: float | None = None
    source: str = "user"
    flags: tuple[str, ...] = field(default_factory=tuple)

    def __post_init__(self) -> None:
        for k in ("sigma_u", "sigma_v", "sigma_w"):
            object.__setattr__(self, k, non_negative(getattr(self, k), k, "RMS gust velocity, m/s"))
        for k in ("L_u", "L_v", "L_w"):
            object.__setattr__(self, k, positive(getattr(self, k), k, "turbulence scale length, m"))

    def to_dict(self) -> dict:
        return {
            "sigma_u": self.sigma_u, "sigma_v": self.sigma_v, "sigma_w": self.sigma_w,
            "L_u": self.L_u, "L_v": self.L_v, "L_w": self.L_w,
            "altitude": json_number(self.altitude), "region": self.region,
            "severity": self.severity,
            "w20": json_number(self.w20),
            "probability_of_exceedance": json_number(self.probability_of_exceedance),
            "source": self.source, "flags": list(self.flags),
        }

    def __str__(self) -> str:
        where = f" at {self.altitude:.0f} m" if self.altitude is not None else ""
        sev = f" {self.severity}" if self.severity else ""
        lines = [
            f"Dryden turbulence{sev}{where} ({self.region})",
            f"  sigma_u, sigma_v, sigma_w = {self.sigma_u:.3f}, {self.sigma_v:.3f}, "
            f"{self.sigma_w:.3f} m/s",
            f"  L_u, L_v, L_w = {self.L_u:.1f}, {self.L_v:.1f}, {self.L_w:.1f} m",
            f"  source: {self.source}",
        ]
        if self.flags:
            lines.append(f"  flags: {', '.join(self.flags)}")
        return "\n".join(lines)


def _severity(severity: str) -> str:
    if severity not in W20_KT:
        raise DesignError(
            f"turbulence severity = {severity!r}; expected one of {sorted(W20_KT)}"
        )
    return severity


def high_altitude_intensity(altitude: float, probability_of_exceedance: float) -> float:
    """sigma_u = sigma_v = sigma_w [m/s] from MIL-F-8785C Fig. 7 at ``altitude`` [m].

    Linear in altitude between the tabulated points (500 to 80 000 ft); the probability of
    exceedance must be one of the tabulated curves (0.2, 0.1, 1e-2 ... 1e-6).
    """
    h_ft = positive(altitude, "altitude", "m") / FT
    lo_ft, hi_ft = HIGH_ALTITUDE_FT[0], HIGH_ALTITUDE_FT[-1]
    if not lo_ft <= h_ft <= hi_ft:
        raise DesignError(
            f"altitude = {altitude!r} m ({h_ft:.0f} ft); expected {lo_ft:.0f} to {hi_ft:.0f} ft "
            "(the range of MIL-F-8785C Fig. 7)"
        )
    poe = float(probability_of_exceedance)
    rows = [i for i, p in enumerate(HIGH_ALTITUDE_POE) if math.isclose(p, poe, rel_tol=1e-9)]
    if not rows:
        raise DesignError(
            f"probability_of_exceedance = {probability_of_exceedance!r}; expected one of "
            f"{list(HIGH_ALTITUDE_POE)} (the curves of MIL-F-8785C Fig. 7)"
        )
    sigma_ftps = float(np.interp(h_ft, HIGH_ALTITUDE_FT, HIGH_ALTITUDE_SIGMA_FTPS[rows[0]]))
    return sigma_ftps * FT


def low_altitude_parameters(
    altitude: float, severity: str = "moderate", *, w20: float | None = None
) -> TurbulenceParameters:
    """MIL-F-8785C low-altitude Dryden model (Figs. 10, 11), 0 < h <= 1000 ft above ground.

    ``altitude`` [m] above ground; ``w20`` wind speed at 20 ft [m/s], else from the severity
    (15/30/45 kt).
    """
    h_ft = positive(altitude, "altitude", "height above ground, m") / FT
    if h_ft > LOW_ALTITUDE_MAX_FT * (1 + 1e-12):
        raise DesignError(
            f"altitude = {altitude!r} m ({h_ft:.0f} ft); expected <= 1000 ft for the "
            "low-altitude model (use turbulence_parameters for any altitude)"
        )
    if w20 is None:
        w20 = W20_KT[_severity(severity)] * KT
    else:
        w20 = non_negative(w20, "w20", "wind speed at 20 ft, m/s")
    k = 0.177 + 0.000823 * h_ft
    sigma_w = 0.1 * w20
    sigma_u = sigma_w / k**0.4
    L_u = h_ft / k**1.2 * FT
    return TurbulenceParameters(
        sigma_u=sigma_u, sigma_v=sigma_u, sigma_w=sigma_w,
        L_u=L_u, L_v=L_u, L_w=h_ft * FT,
        altitude=float(altitude), region="low_altitude", severity=severity, w20=w20,
        source="MIL-F-8785C §3.7.2, Figs. 10-11 (low altitude) [S]",
    )


def _medium_high(altitude: float, severity: str, poe: float | None) -> TurbulenceParameters:
    if poe is None:
        poe = SEVERITY_POE[_severity(severity)]
    sigma = high_altitude_intensity(altitude, poe)
    L = DRYDEN_L_MEDIUM_HIGH_FT * FT
    return TurbulenceParameters(
        sigma_u=sigma, sigma_v=sigma, sigma_w=sigma, L_u=L, L_v=L, L_w=L,
        altitude=float(altitude), region="medium_high_altitude", severity=severity,
        probability_of_exceedance=poe,
        source="MIL-F-8785C §3.7.2.1 (L = 1750 ft), Fig. 7 (intensity) [S]",
    )


def turbulence_parameters(
    altitude: float,
    severity: str = "moderate",
    *,
    w20: float | None = None,
    probability_of_exceedance: float | None = None,
) -> TurbulenceParameters:
    """Dryden sigma and L at ``altitude`` [m] for light/moderate/severe turbulence.

    Below 1000 ft: low-altitude model (altitude read as height above ground; ``w20`` [m/s]
    overrides the severity's W_20). Above 2000 ft: medium/high-altitude model
    (``probability_of_exceedance`` overrides the severity's). In between: linear
    interpolation of each sigma and L in altitude (flag ``transition_interpolated``, [U]).
    """
    _severity(severity)
    h_ft = positive(altitude, "altitude", "m") / FT
    if h_ft <= LOW_ALTITUDE_MAX_FT:
        return low_altitude_parameters(altitude, severity, w20=w20)
    if h_ft >= MEDIUM_ALTITUDE_MIN_FT:
        return _medium_high(altitude, severity, probability_of_exceedance)
    low = low_altitude_parameters(LOW_ALTITUDE_MAX_FT * FT, severity, w20=w20)
    high = _medium_high(MEDIUM_ALTITUDE_MIN_FT * FT, severity, probability_of_exceedance)
    f = (h_ft - LOW_ALTITUDE_MAX_FT) / (MEDIUM_ALTITUDE_MIN_FT - LOW_ALTITUDE_MAX_FT)

    def mix(name: str) -> float:
        return (1.0 - f) * getattr(low, name) + f * getattr(high, name)

    return TurbulenceParameters(
        **{k: mix(k) for k in ("sigma_u", "sigma_v", "sigma_w", "L_u", "L_v", "L_w")},
        altitude=float(altitude), region="transition", severity=severity, w20=low.w20,
        probability_of_exceedance=high.probability_of_exceedance,
        source="linear interpolation 1000-2000 ft between the MIL-F-8785C models [U]",
        flags=("transition_interpolated",),
    )


# ---------------------------------------------------------------------------- spectra
def _check_vb(V: float, b: float | None = None) -> None:
    positive(V, "V", "true airspeed, m/s")
    if b is not None:
        positive(b, "b", "wing span, m")


def phi_u(omega, V: float, sigma_u: float, L_u: float):
    """One-sided Phi_u(omega) [(m/s)^2/(rad/s)], MIL-F-8785C §3.7.2 Dryden form."""
    _check_vb(V)
    x = L_u * np.asarray(omega, dtype=float) / V
    return sigma_u**2 * (2.0 * L_u / (math.pi * V)) / (1.0 + x**2)


def _phi_vw(omega, V: float, sigma: float, L: float):
    _check_vb(V)
    x2 = (L * np.asarray(omega, dtype=float) / V) ** 2
    return sigma**2 * (L / (math.pi * V)) * (1.0 + 3.0 * x2) / (1.0 + x2) ** 2


def phi_v(omega, V: float, sigma_v: float, L_v: float):
    """One-sided Phi_v(omega) [(m/s)^2/(rad/s)], MIL-F-8785C §3.7.2 Dryden form."""
    return _phi_vw(omega, V, sigma_v, L_v)


def phi_w(omega, V: float, sigma_w: float, L_w: float):
    """One-sided Phi_w(omega) [(m/s)^2/(rad/s)], MIL-F-8785C §3.7.2 Dryden form."""
    return _phi_vw(omega, V, sigma_w, L_w)


def phi_p(omega, V: float, sigma_w: float, L_w: float, b: float):
    """One-sided Phi_p(omega) [(rad/s)^2/(rad/s)], MIL-F-8785C §3.7.2 (b = wing span)."""
    _check_vb(V, b)
    w = np.asarray(omega, dtype=float)
    return (sigma_w**2 / (V * L_w) * 0.8 * (math.pi * L_w / (4.0 * b)) ** (1.0 / 3.0)
            / (1.0 + (4.0 * b * w / (math.pi * V)) ** 2))


def phi_q(omega, V: float, sigma_w: float, L_w: float, b: float):
    """One-sided Phi_q(omega) = (omega/V)^2/(1 + (4 b omega/(pi V))^2) Phi_w(omega)."""
    _check_vb(V, b)
    w = np.asarray(omega, dtype=float)
    return (w / V) ** 2 / (1.0 + (4.0 * b * w / (math.pi * V)) ** 2) * phi_w(w, V, sigma_w, L_w)


def phi_r(omega, V: float, sigma_v: float, L_v: float, b: float):
    """One-sided Phi_r(omega) = (omega/V)^2/(1 + (3 b omega/(pi V))^2) Phi_v(omega)."""
    _check_vb(V, b)
    w = np.asarray(omega, dtype=float)
    return (w / V) ** 2 / (1.0 + (3.0 * b * w / (math.pi * V)) ** 2) * phi_v(w, V, sigma_v, L_v)


def dryden_psd(component: str, omega, V: float, params: TurbulenceParameters, b: float):
    """One-sided Dryden spectrum of one gust component (``'u_g'`` ... ``'r_g'``)."""
    p = params
    table = {
        "u_g": lambda: phi_u(omega, V, p.sigma_u, p.L_u),
        "v_g": lambda: phi_v(omega, V, p.sigma_v, p.L_v),
        "w_g": lambda: phi_w(omega, V, p.sigma_w, p.L_w),
        "p_g": lambda: phi_p(omega, V, p.sigma_w, p.L_w, b),
        "q_g": lambda: phi_q(omega, V, p.sigma_w, p.L_w, b),
        "r_g": lambda: phi_r(omega, V, p.sigma_v, p.L_v, b),
    }
    if component not in table:
        raise DesignError(f"gust component = {component!r}; expected one of {GUST_COMPONENTS}")
    return table[component]()


# ---------------------------------------------------------------------------- filters
def dryden_filter(
    V: float,
    params: TurbulenceParameters,
    b: float,
    *,
    components: Sequence[str] = GUST_COMPONENTS,
    name: str = "dryden",
) -> control.StateSpace:
    """Dryden shaping filters as one named ``StateSpace`` driven by unit white noise.

    Inputs: the needed subset of ``n_u, n_v, n_w, n_p`` (independent, unit intensity);
    outputs: ``components`` (default ``u_g, v_g, w_g, p_g, q_g, r_g``), m/s and rad/s.
    Transfer functions (|H|^2 = pi Phi, see the module docstring), T_x = L_x/V:

        H_u = sigma_u sqrt(2 L_u/V) / (1 + T_u s)
        H_v = sigma_v sqrt(L_v/V) (1 + sqrt(3) T_v s) / (1 + T_v s)^2      (same for w)
        H_p = sigma_w sqrt(0.8 pi/V) (pi/(4 b))^(1/6) / (L_w^(1/3) (1 + 4 b s/(pi V)))
        H_q = -(s/V) / (1 + 4 b s/(pi V)) H_w        (driven by n_w, correlated with w_g)
        H_r = +(s/V) / (1 + 3 b s/(pi V)) H_v        (driven by n_v, correlated with v_g)

    The rotary signs follow q_g = -dw_g/dx, r_g = dv_g/dx (module docstring).

    ``V`` true airspeed [m/s], ``b`` wing span [m].
    """
    V = positive(V, "V", "true airspeed, m/s")
    b = positive(b, "b", "wing span, m")
    if not isinstance(params, TurbulenceParameters):
        raise DesignError(
            f"params = {type(params).__name__}; expected TurbulenceParameters "
            "(see turbulence_parameters)"
        )
    comps = tuple(components)
    bad = [c for c in comps if c not in GUST_COMPONENTS]
    if not comps or bad or len(set(comps)) != len(comps):
        raise DesignError(
            f"components = {components!r}; expected distinct names from {GUST_COMPONENTS}"
        )
    noises = [n for n in NOISE_INPUTS if any(_NOISE_OF[c] == n for c in comps)]
    need = set(comps)

    states: list[str] = []
    a_rows: dict[int, dict[int, float]] = {}
    b_rows: dict[int, dict[int, float]] = {}
    c_rows: dict[str, dict[int, float]] = {}

    def add_state(label: str) -> int:
        states.append(label)
        a_rows[len(states) - 1] = {}
        b_rows[len(states) - 1] = {}
        return len(states) - 1

    def lag_on_noise(label: str, T: float, noise: str) -> int:
        i = add_state(label)
        a_rows[i][i] = -1.0 / T
        b_rows[i][noises.index(noise)] = 1.0 / T
        return i

    def dryden2(tag: str, sigma: float, L: float, noise: str) -> dict[int, float]:
        # (1 + sqrt3 T s)/(1 + T s)^2 = sqrt3 x1 + (1 - sqrt3) x2, x1 = n/(1+Ts), x2 = x1/(1+Ts)
        T = L / V
        i1 = lag_on_noise(f"x_{tag}1", T, noise)
        i2 = add_state(f"x_{tag}2")
        a_rows[i2][i2] = -1.0 / T
        a_rows[i2][i1] = 1.0 / T
        k = sigma * math.sqrt(L / V)
        return {i1: k * math.sqrt(3.0), i2: k * (1.0 - math.sqrt(3.0))}

    def rotary(tag: str, T: float, src: dict[int, float], sign: float) -> dict[int, float]:
        # sign (s/V)/(1 + T s) y = sign/(V T) (y - x), x' = (y - x)/T
        i = add_state(f"x_{tag}")
        for j, cj in src.items():
            a_rows[i][j] = a_rows[i].get(j, 0.0) + cj / T
        a_rows[i][i] = a_rows[i].get(i, 0.0) - 1.0 / T
        out = {j: sign * cj / (V * T) for j, cj in src.items()}
        out[i] = out.get(i, 0.0) - sign / (V * T)
        return out

    p = params
    if "u_g" in need:
        i = lag_on_noise("x_ug", p.L_u / V, "n_u")
        c_rows["u_g"] = {i: p.sigma_u * math.sqrt(2.0 * p.L_u / V)}
    if need & {"v_g", "r_g"}:
        v_out = dryden2("vg", p.sigma_v, p.L_v, "n_v")
        if "v_g" in need:
            c_rows["v_g"] = v_out
        if "r_g" in need:
            c_rows["r_g"] = rotary("rg", 3.0 * b / (math.pi * V), v_out, +1.0)
    if need & {"w_g", "q_g"}:
        w_out = dryden2("wg", p.sigma_w, p.L_w, "n_w")
        if "w_g" in need:
            c_rows["w_g"] = w_out
        if "q_g" in need:
            c_rows["q_g"] = rotary("qg", 4.0 * b / (math.pi * V), w_out, -1.0)
    if "p_g" in need:
        i = lag_on_noise("x_pg", 4.0 * b / (math.pi * V), "n_p")
        k_p = (p.sigma_w * math.sqrt(0.8 * math.pi / V) * (math.pi / (4.0 * b)) ** (1.0 / 6.0)
               / p.L_w ** (1.0 / 3.0))
        c_rows["p_g"] = {i: k_p}

    n, m = len(states), len(noises)
    A = np.zeros((n, n))
    B = np.zeros((n, m))
    C = np.zeros((len(comps), n))
    for i, row in a_rows.items():
        for j, v in row.items():
            A[i, j] = v
    for i, row in b_rows.items():
        for j, v in row.items():
            B[i, j] = v
    for r, comp in enumerate(comps):
        for j, v in c_rows[comp].items():
            C[r, j] = v
    return control.ss(A, B, C, np.zeros((len(comps), m)), inputs=noises, outputs=list(comps),
                      states=states, name=name)
