"""Lateral-directional statics and steady manoeuvres from the condition's linear model.

All solves set ẋ = 0 in the plant's own equations (:mod:`fcsdesign.plant`), E ẋ = A' x + B' c,
with the nonlinear gravity and inertial terms of the steady motion added exactly:

* steady sideslip (the UC3M "Advanced Flight Mechanics" lecture notes, "Steady sideslip"):
  [[Y_δr, Y_δa, m g cos θ0], [L_δr, L_δa, 0], [N_δr, N_δa, 0]] [δr, δa, φ]ᵀ = −[Y_v, L_v, N_v]ᵀ v;
* steady coordinated turn at bank φ (Phillips 2010, Example 6.7.1): Ω = g tan φ/V,
  p = −Ω sin γ, q = Ω cos γ sin φ, r = Ω cos γ cos φ, n = 1/cos φ; the five unknowns
  Δα, β, δa, δe, δr from the side-force, rolling, pitching, normal-force and yawing equations,
  with the gravity term m g cos γ sin φ, the z-gravity change m g cos γ (cos φ − 1) and the
  inertial couples (I_z − I_y) q r − I_xz p q, (I_x − I_z) p r + I_xz (p² − r²),
  (I_y − I_x) p q + I_xz q r (Euler's equations, Etkin & Reid 1996 ch. 4) on the right-hand side;
* one-engine-out trim: an asymmetric yawing (and rolling) moment balanced wings level
  (β, δa, δr) or at zero sideslip (φ, δa, δr) (Nelson 1998 ch. 2);
* crosswind landing: the steady sideslip at β = atan(V_cw/V) (wing-low approach).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from fcsdesign.aircraft.model import Aircraft, Condition
from fcsdesign.errors import DesignError
from fcsdesign.plant._common import resolve
from fcsdesign.plant.lateral import lateral_matrices
from fcsdesign.plant.longitudinal import longitudinal_matrices

_DEG = 180.0 / math.pi


def _col(B, inputs, name):
    return B[:, list(inputs).index(name)] if name in inputs else np.zeros(B.shape[0])


def _E_lat(cond: Condition) -> np.ndarray:
    I = cond.inertia
    return np.array([[cond.mass, 0, 0], [0, I.Ix, -I.Ixz], [0, -I.Ixz, I.Iz]])


def _E_lon(cond: Condition) -> np.ndarray:
    d = cond.derivatives
    m = cond.mass
    return np.array([[m - d.get("Z_wdot", 0.0), 0.0], [-d.get("M_wdot", 0.0), cond.inertia.Iy]])


def _solve(M: np.ndarray, rhs: np.ndarray, what: str) -> np.ndarray:
    if not np.all(np.isfinite(M)) or abs(np.linalg.det(M)) < 1e-12 * np.abs(M).max() ** len(M):
        raise DesignError(f"{what}: the equations are singular (a control without effect); "
                          "expected independent control derivatives")
    return np.linalg.solve(M, rhs)


@dataclass(frozen=True)
class SteadySideslip:
    """Controls and bank angle per unit sideslip β (rad/rad), Etkin's steady sideslip."""

    delta_r_per_beta: float
    delta_a_per_beta: float
    phi_per_beta: float

    def to_dict(self) -> dict:
        return dict(self.__dict__)

    def __str__(self) -> str:
        return (f"steady sideslip per unit beta: delta_r/beta = {self.delta_r_per_beta:.4f}, "
                f"delta_a/beta = {self.delta_a_per_beta:.4f}, phi/beta = "
                f"{self.phi_per_beta:.4f}")


def _lat(cond: Condition):
    A, B, inputs, _ = lateral_matrices(cond)
    for u in ("delta_a", "delta_r"):
        if u not in inputs:
            raise DesignError(f"condition {cond.name!r}: no {u} derivatives; steady lateral "
                              "solves need aileron and rudder")
    return A, B, inputs


def steady_sideslip(aircraft: Aircraft | Condition, condition: str | None = None
                    ) -> SteadySideslip:
    """δr/β, δa/β, φ/β of a steady straight sideslip (p = r = 0)."""
    cond = resolve(aircraft, condition, "lateral")
    A, B, inputs = _lat(cond)
    V = cond.V
    # rows v, p, r of ẋ = A x + B u = 0 with x = [Vβ, 0, 0, φ]
    M = np.column_stack([_col(B, inputs, "delta_r")[:3], _col(B, inputs, "delta_a")[:3],
                         A[:3, 3]])
    x = _solve(M, -A[:3, 0] * V, "steady sideslip")
    return SteadySideslip(float(x[0]), float(x[1]), float(x[2]))


@dataclass(frozen=True)
class TurnPoint:
    """A steady coordinated turn: bank φ, load factor, rates and the five trim unknowns.

    Δα and δe are increments from the condition's straight trim; β, δa, δr absolute
    (rad; rates rad/s).
    """

    phi: float
    n: float
    p: float
    q: float
    r: float
    alpha: float
    beta: float
    delta_a: float
    delta_e: float
    delta_r: float

    def to_dict(self) -> dict:
        out = dict(self.__dict__)
        out.update({f"{k}_deg": getattr(self, k) * _DEG for k in
                    ("phi", "alpha", "beta", "delta_a", "delta_e", "delta_r")})
        return out

    def __str__(self) -> str:
        return (f"turn at phi = {self.phi * _DEG:.1f} deg (n = {self.n:.3f}): dalpha = "
                f"{self.alpha * _DEG:.3f}, beta = {self.beta * _DEG:.3f}, delta_a = "
                f"{self.delta_a * _DEG:.3f}, ddelta_e = {self.delta_e * _DEG:.3f}, delta_r = "
                f"{self.delta_r * _DEG:.3f} deg")


@dataclass(frozen=True)
class TurnSweep:
    """Steady coordinated turns over a bank-angle sweep."""

    V: float
    points: tuple[TurnPoint, ...]

    def to_dict(self) -> dict:
        return {"V_mps": self.V, "points": [p.to_dict() for p in self.points]}

    def __str__(self) -> str:
        rows = [f"{'phi deg':>8s}{'n':>7s}{'dalpha deg':>11s}{'beta deg':>10s}"
                f"{'delta_a deg':>12s}{'ddelta_e deg':>13s}{'delta_r deg':>12s}"]
        for t in self.points:
            rows.append(f"{t.phi * _DEG:8.1f}{t.n:7.3f}{t.alpha * _DEG:11.3f}"
                        f"{t.beta * _DEG:10.3f}{t.delta_a * _DEG:12.3f}"
                        f"{t.delta_e * _DEG:13.3f}{t.delta_r * _DEG:12.3f}")
        return "\n".join(rows)


def steady_turn(aircraft: Aircraft | Condition, condition: str | None = None, *,
                phi: float) -> TurnPoint:
    """The five unknowns Δα, β, δa, δe, δr of a steady coordinated turn at bank ``phi``."""
    cond = resolve(aircraft, condition, "lateral")
    resolve(cond, None, "longitudinal")
    if not abs(phi) < math.radians(85.0):
        raise DesignError(f"bank angle {math.degrees(phi):.1f} deg; expected |phi| < 85 deg")
    Alat, Blat, ilat = _lat(cond)
    Alon, Blon, ilon, _ = longitudinal_matrices(cond)
    if "delta_e" not in ilon:
        raise DesignError(f"condition {cond.name!r}: no elevator derivatives for the turn")
    V, g, gam, m, I = cond.V, cond.g, cond.theta0, cond.mass, cond.inertia
    Om = g * math.tan(phi) / V
    p, q, r = -Om * math.sin(gam), Om * math.cos(gam) * math.sin(phi), \
        Om * math.cos(gam) * math.cos(phi)
    # exact terms not in the linear model (forces per unit mass / primed moments)
    f_lat = np.linalg.solve(_E_lat(cond), [
        m * g * math.cos(gam) * math.sin(phi),
        -(I.Iz - I.Iy) * q * r + I.Ixz * p * q,
        -(I.Iy - I.Ix) * p * q - I.Ixz * q * r])
    f_lon = np.linalg.solve(_E_lon(cond), [
        m * g * math.cos(gam) * (math.cos(phi) - 1.0),
        -(I.Ix - I.Iz) * p * r - I.Ixz * (p**2 - r**2)])
    # unknowns [Δα, β, δa, δe, δr]; rows [v, p, r (lateral), w, q (longitudinal)]
    M = np.zeros((5, 5))
    rhs = np.zeros(5)
    M[:3, 1] = Alat[:3, 0] * V
    M[:3, 2] = _col(Blat, ilat, "delta_a")[:3]
    M[:3, 4] = _col(Blat, ilat, "delta_r")[:3]
    rhs[:3] = -(Alat[:3, 1] * p + Alat[:3, 2] * r) - f_lat
    M[3:, 0] = Alon[1:3, 1] * V
    M[3:, 3] = _col(Blon, ilon, "delta_e")[1:3]
    rhs[3:] = -Alon[1:3, 2] * q - f_lon
    x = _solve(M, rhs, "steady turn")
    return TurnPoint(phi, 1.0 / math.cos(phi), p, q, r, *(float(v) for v in x))


def turn_sweep(aircraft: Aircraft | Condition, condition: str | None = None, *,
               phi_deg=(-60, -45, -30, -15, 0, 15, 30, 45, 60)) -> TurnSweep:
    """Steady turns over bank angles in degrees (Phillips 2010 Example 6.7.1 sweep)."""
    cond = resolve(aircraft, condition, "lateral")
    return TurnSweep(cond.V, tuple(steady_turn(cond, phi=math.radians(b)) for b in phi_deg))


@dataclass(frozen=True)
class EngineOutTrim:
    """Trim with an asymmetric moment: β, φ, δa, δr [rad] (one of β, φ fixed at 0)."""

    mode: str
    yawing_moment: float
    rolling_moment: float
    beta: float
    phi: float
    delta_a: float
    delta_r: float

    def to_dict(self) -> dict:
        out = dict(self.__dict__)
        out.update({f"{k}_deg": getattr(self, k) * _DEG for k in
                    ("beta", "phi", "delta_a", "delta_r")})
        return out

    def __str__(self) -> str:
        return (f"engine-out trim ({self.mode}, N = {self.yawing_moment:.4g} N m): beta = "
                f"{self.beta * _DEG:.3f} deg, phi = {self.phi * _DEG:.3f} deg, delta_a = "
                f"{self.delta_a * _DEG:.3f} deg, delta_r = {self.delta_r * _DEG:.3f} deg")


def engine_out_trim(aircraft: Aircraft | Condition, condition: str | None = None, *,
                    yawing_moment: float, rolling_moment: float = 0.0,
                    mode: str = "wings_level") -> EngineOutTrim:
    """Straight flight with an external yawing moment N_T [N m] (nose right positive), e.g.
    N_T = T y_T of the failed engine's opposite thrust; ``mode`` ``'wings_level'`` (φ = 0,
    unknowns β, δa, δr) or ``'zero_sideslip'`` (β = 0, unknowns φ, δa, δr)."""
    cond = resolve(aircraft, condition, "lateral")
    A, B, inputs = _lat(cond)
    f = np.linalg.solve(_E_lat(cond), [0.0, rolling_moment, yawing_moment])
    da, dr = _col(B, inputs, "delta_a")[:3], _col(B, inputs, "delta_r")[:3]
    if mode == "wings_level":
        x = _solve(np.column_stack([A[:3, 0] * cond.V, da, dr]), -f, "engine-out trim")
        beta, phi, a, r = x[0], 0.0, x[1], x[2]
    elif mode == "zero_sideslip":
        x = _solve(np.column_stack([A[:3, 3], da, dr]), -f, "engine-out trim")
        beta, phi, a, r = 0.0, x[0], x[1], x[2]
    else:
        raise DesignError(f"mode = {mode!r}; expected 'wings_level' or 'zero_sideslip'")
    return EngineOutTrim(mode, yawing_moment, rolling_moment, float(beta), float(phi),
                         float(a), float(r))


@dataclass(frozen=True)
class CrosswindLanding:
    """Wing-low crosswind approach: sideslip β = atan(V_cw/V), and δr, δa, φ to hold it."""

    crosswind: float
    V: float
    beta: float
    delta_r: float
    delta_a: float
    phi: float

    def to_dict(self) -> dict:
        out = dict(self.__dict__)
        out.update({f"{k}_deg": getattr(self, k) * _DEG for k in
                    ("beta", "delta_r", "delta_a", "phi")})
        return out

    def __str__(self) -> str:
        return (f"crosswind {self.crosswind:.2f} m/s at {self.V:.1f} m/s: beta = "
                f"{self.beta * _DEG:.2f} deg, delta_r = {self.delta_r * _DEG:.2f} deg, "
                f"delta_a = {self.delta_a * _DEG:.2f} deg, phi = {self.phi * _DEG:.2f} deg")


def crosswind_landing(aircraft: Aircraft | Condition, condition: str | None = None, *,
                      crosswind: float) -> CrosswindLanding:
    """Rudder and aileron for a wing-low approach in a crosswind [m/s] from the right."""
    cond = resolve(aircraft, condition, "lateral")
    s = steady_sideslip(cond)
    beta = math.atan2(crosswind, cond.V)
    return CrosswindLanding(crosswind, cond.V, beta, s.delta_r_per_beta * beta,
                            s.delta_a_per_beta * beta, s.phi_per_beta * beta)
