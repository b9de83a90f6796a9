"""The classical mode approximations, written literally, with their error against the exact modes.

Formulas as in the UC3M Advanced Flight Mechanics lecture notes (Sanjurjo Rivo et al.), slides
"Approximate Equations" (after Etkin & Reid 1996 §6.3 and §6.8). Lateral formulas use the
notes' "change of notation": L_v, L_p, …
denote the primed entries of the lateral A matrix and Y_r ≡ Y_r/m − u0 (= A[v, r]).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from fcsdesign.aircraft.model import Aircraft, Condition
from fcsdesign.analysis.modes import modes
from fcsdesign.plant._common import resolve
from fcsdesign.plant.lateral import lateral, lateral_matrices
from fcsdesign.plant.longitudinal import longitudinal, longitudinal_matrices


@dataclass(frozen=True)
class Approximation:
    """One approximate root (or root pair) against the exact eigenvalue it stands for."""

    name: str
    formula: str
    value: complex
    exact: complex | None

    @property
    def relative_error(self) -> float | None:
        """|approx − exact| / |exact| (None when there is no exact counterpart)."""
        if self.exact is None or self.exact == 0:
            return None
        return abs(self.value - self.exact) / abs(self.exact)

    def to_dict(self) -> dict:
        """JSON-safe dict."""
        def c(z):
            return None if z is None else [float(z.real), float(z.imag)]

        return {"name": self.name, "formula": self.formula, "value": c(self.value),
                "exact": c(self.exact), "relative_error": self.relative_error}

    def __str__(self) -> str:
        err = self.relative_error
        e = "" if err is None else f" (error {100 * err:.1f} %)"
        ex = "" if self.exact is None else f", exact {self.exact:.6g}"
        return f"{self.name}: {self.value:.6g}{ex}{e}  [{self.formula}]"


def _upper(z: np.ndarray) -> complex:
    return complex(z[np.argmax(z.imag)]) if np.any(np.iscomplex(z)) else complex(z[0])


def longitudinal_approximations(aircraft: Aircraft | Condition, condition: str | None = None
                                ) -> tuple[Approximation, ...]:
    """Lanchester, reduced phugoid and short-period approximations (Etkin & Reid 1996 §6.3).

    Parameters
    ----------
    aircraft : Aircraft or Condition
        The aircraft (with ``condition``) or one of its conditions.
    condition : str, optional
        Condition name (default: the first in the file).

    Returns
    -------
    tuple of Approximation
        Each approximate root [1/s] with its formula and the exact eigenvalue it stands for
        (``relative_error``).
    """
    cond = resolve(aircraft, condition, "longitudinal")
    table = modes(longitudinal(cond))
    ph = table.phugoid.eigenvalues[0] if table.phugoid else None
    sp = table.short_period.eigenvalues[0] if table.short_period else None
    A, _, _, _ = longitudinal_matrices(cond)
    u0, g, m = cond.V, cond.g, cond.mass
    d = cond.derivatives
    Xu_m = d["X_u"] / m if "X_u" in d else A[0, 0]
    Zu_m = d["Z_u"] / m if "Z_u" in d else A[1, 0]
    out = []
    T = math.pi * math.sqrt(2.0) * u0 / g  # Lanchester: conservative, α ≡ const, T ≡ D
    w = 2 * math.pi / T
    out.append(Approximation("phugoid (Lanchester)", "T = pi sqrt(2) u0/g", complex(0, w), ph))
    wn = math.sqrt(-g * Zu_m / u0)  # M_u = 0, q ≈ 0
    zeta = -Xu_m / (2 * wn)
    out.append(Approximation("phugoid (M_u = 0)", "wn^2 = -g Z_u/(m u0), zeta = -X_u/(2 m wn)",
                             complex(-zeta * wn, wn * math.sqrt(max(0.0, 1 - zeta**2))), ph))
    if cond.CD is not None and cond.CL:
        zeta = cond.CD / (math.sqrt(2.0) * cond.CL)
        out.append(Approximation("phugoid (C_Zu = 0)", "T Lanchester, zeta = C_D0/(sqrt2 C_L0)",
                                 complex(-zeta * w, w * math.sqrt(1 - zeta**2)), ph))
    out.append(Approximation("short period (2-DOF w, q)", "Δu = 0: A[w:q, w:q] eigenvalues",
                             _upper(np.linalg.eigvals(A[1:3, 1:3])), sp))
    return tuple(out)


def lateral_approximations(aircraft: Aircraft | Condition, condition: str | None = None
                           ) -> tuple[Approximation, ...]:
    """Spiral, roll, McRuer roll–spiral, flat Dutch roll and 'sum of dampings' (§2.4).

    Formulas as in the UC3M Advanced Flight Mechanics lecture notes, slides "Approximate
    Equations" (after Etkin & Reid 1996 §6.8), with L_v, L_p ... the primed entries of the
    lateral A matrix.

    Parameters
    ----------
    aircraft : Aircraft or Condition
        The aircraft (with ``condition``) or one of its conditions.
    condition : str, optional
        Condition name (default: the first in the file).

    Returns
    -------
    tuple of Approximation
        Each approximate root [1/s] with its formula and the exact eigenvalue it stands for.
    """
    cond = resolve(aircraft, condition, "lateral")
    table = modes(lateral(cond))
    ex = {k: (getattr(table, k).eigenvalues[0] if getattr(table, k) else None)
          for k in ("spiral", "roll", "dutch_roll")}
    A, _, _, _ = lateral_matrices(cond)
    u0, g, th = cond.V, cond.g, cond.theta0
    Yv = A[0, 0]  # Y_r ≡ Y_r/m − u0 ≈ −u0 is used in the formulas below
    Lv, Lp, Lr = A[1, 0], A[1, 1], A[1, 2]
    Nv, Np, Nr = A[2, 0], A[2, 1], A[2, 2]
    c, s = math.cos(th), math.sin(th)
    E = g * ((Lv * Nr - Lr * Nv) * c + (Lp * Nv - Lv * Np) * s)
    D = -g * (Lv * c + Nv * s) - u0 * (Lp * Nv - Lv * Np)
    out = [Approximation("spiral (D λ + E = 0)", "λ = -E/D, Y_v(...) dropped, Y_r = -u0",
                         complex(-E / D), ex["spiral"]),
           Approximation("roll (1-DOF)", "λ_R = L_p (primed)", complex(Lp), ex["roll"])]
    Cm = u0 * Nv  # McRuer: 0 = -u0 r + g φ, Y_p = Y_r = 0
    Dm = u0 * (Lv * Np - Lp * Nv) - g * Lv
    Em = g * (Lv * Nr - Lr * Nv)
    r1, r2 = sorted(np.roots([Cm, Dm, Em]).real, key=abs)
    out += [Approximation("spiral (McRuer roll-spiral)", "C λ² + D λ + E = 0, slow root",
                          complex(r1), ex["spiral"]),
            Approximation("roll (McRuer roll-spiral)", "C λ² + D λ + E = 0, fast root",
                          complex(r2), ex["roll"])]
    dr = np.roots([1.0, -(Yv + Nr), Yv * Nr + u0 * Nv])  # p = φ = 0
    out.append(Approximation("Dutch roll (flat, p = φ = 0)",
                             "λ² − (Y_v + N_r) λ + (Y_v N_r + u0 N_v) = 0", _upper(dr),
                             ex["dutch_roll"]))
    n_dr = 0.5 * (Yv + Lp + Nr + Dm / Cm)
    out.append(Approximation("Dutch roll damping (sum of dampings)",
                             "n_DR = ½ (Y_v + L_p + N_r − (λ_s + λ_R)), λ_s + λ_R = −D/C",
                             complex(n_dr), complex(ex["dutch_roll"].real) if ex["dutch_roll"]
                             else None))
    return tuple(out)
