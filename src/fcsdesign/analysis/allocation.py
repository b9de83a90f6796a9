"""Control allocation by weighted least squares with position and rate limits (OSQP).

Given an effectiveness matrix B (virtual controls v, e.g. roll and yaw angular accelerations,
from surface deflections δ: v = B δ) and a commanded v, find (Härkegård, "Efficient active set
algorithms for solving constrained least squares problems in aircraft control allocation",
IEEE CDC 2002, eq. 3; Johansen & Fossen, Automatica 49(5), 2013, §2.2):

    min_δ  ‖W_v (B δ − v)‖² + ε ‖W_δ (δ − δ_pref)‖²
    s.t.   max(δ_min, δ_prev − ρ T) ≤ δ ≤ min(δ_max, δ_prev + ρ T)

so the command is met whenever the limits allow it, with the secondary objective spreading
the effort over the redundant surfaces; when the command is out of reach the moment error
is least squares.  With no limit active and ε → 0 the solution is the weighted
pseudo-inverse δ = W⁻¹Bᵀ(BW⁻¹Bᵀ)⁻¹ v, W = W_δᵀW_δ (:func:`pseudo_inverse`).
"""

from __future__ import annotations

import math
import time
from collections.abc import Sequence
from dataclasses import dataclass

import control as ct
import numpy as np
import osqp
import scipy.signal
import scipy.sparse as sp

from fcsdesign.analysis.mpc import InputLimits
from fcsdesign.errors import DesignError


@dataclass(frozen=True)
class EffectorModel:
    """Surface effectiveness: ``B[i, j]`` = virtual control ``virtual[i]`` per unit of
    ``surfaces[j]`` (SI), with each surface's position/rate limits; ``split`` documents how
    the model was built."""

    virtual: tuple[str, ...]
    surfaces: tuple[str, ...]
    B: np.ndarray
    limits: tuple[InputLimits, ...]
    split: str = ""

    def __post_init__(self) -> None:
        if self.B.shape != (len(self.virtual), len(self.surfaces)):
            raise DesignError(f"effector model: B {self.B.shape}; expected "
                              f"({len(self.virtual)}, {len(self.surfaces)}) for virtual "
                              f"{list(self.virtual)} and surfaces {list(self.surfaces)}")
        if tuple(x.name for x in self.limits) != self.surfaces:
            raise DesignError(f"effector model: limits for {[x.name for x in self.limits]}; "
                              f"expected one per surface, in order {list(self.surfaces)}")
        if np.linalg.matrix_rank(self.B) < len(self.virtual):
            raise DesignError("effector model: B has rank < number of virtual controls; the "
                              "surfaces cannot produce every commanded moment")


def lateral_three_surface(plant: ct.StateSpace, spoiler_fraction: float = 0.4,
                          limits: Sequence[InputLimits] | None = None) -> EffectorModel:
    """Aileron, spoiler and rudder effectiveness on roll and yaw acceleration (ṗ, ṙ rows of B).

    Stated split (a modelling choice, not published data): the plant's aileron column is the
    combined lateral control; the outboard ailerons give (1 − f) and the spoilers f of it
    in roll and in yaw, so δa = δsp reproduces the plant's δa column exactly. ``delta_sp`` is
    the differential spoiler command (one wing's spoilers up; the one-sided travel is not
    modelled). Default limits (typical transport values, stated not sourced): aileron ±20° at
    40°/s, differential spoiler ±15° at 60°/s, rudder ±25° at 40°/s.
    """
    if not (0.0 < spoiler_fraction < 1.0):
        raise DesignError(f"spoiler_fraction = {spoiler_fraction!r}; expected 0 < f < 1")
    ins, sts = list(plant.input_labels), list(plant.state_labels)
    for u in ("delta_a", "delta_r"):
        if u not in ins:
            raise DesignError(f"3-surface effector model: plant inputs {ins}; expected "
                              "delta_a and delta_r (a lateral plant)")
    rows = [sts.index("p"), sts.index("r")]
    B = np.asarray(plant.B, float)[rows]
    ba, br = B[:, ins.index("delta_a")], B[:, ins.index("delta_r")]
    f = spoiler_fraction
    Be = np.column_stack([(1 - f) * ba, f * ba, br])
    if limits is None:
        limits = (InputLimits("delta_a", -math.radians(20), math.radians(20), math.radians(40)),
                  InputLimits("delta_sp", -math.radians(15), math.radians(15),
                              math.radians(60)),
                  InputLimits("delta_r", -math.radians(25), math.radians(25), math.radians(40)))
    return EffectorModel(("pdot", "rdot"), ("delta_a", "delta_sp", "delta_r"), Be,
                         tuple(limits),
                         f"ailerons {1 - f:.0%} / spoilers {f:.0%} of the plant's delta_a "
                         "column (roll and yaw rows), rudder = the plant's delta_r column")


def three_surface_plant(plant: ct.StateSpace, spoiler_fraction: float = 0.4) -> ct.StateSpace:
    """The lateral plant with inputs (delta_a, delta_sp, delta_r), the split of
    :func:`lateral_three_surface` applied to every state row of the δa column."""
    ins = list(plant.input_labels)
    B = np.asarray(plant.B, float)
    D = np.asarray(plant.D, float)
    ba, br = ins.index("delta_a"), ins.index("delta_r")
    sts = list(plant.state_labels)
    f = float(spoiler_fraction)
    cols_b = np.column_stack([(1 - f) * B[:, ba], f * B[:, ba], B[:, br]])
    cols_d = np.column_stack([(1 - f) * D[:, ba], f * D[:, ba], D[:, br]])
    return ct.ss(plant.A, cols_b, plant.C, cols_d, states=sts,
                 inputs=["delta_a", "delta_sp", "delta_r"],
                 outputs=list(plant.output_labels), name=f"{plant.name}_3surface")


def pseudo_inverse(B: np.ndarray, weights: Sequence[float] | None = None) -> np.ndarray:
    """Weighted pseudo-inverse M = W⁻¹Bᵀ(BW⁻¹Bᵀ)⁻¹ (δ = M v; B M = I), W = diag(weights²)."""
    B = np.asarray(B, float)
    w = np.ones(B.shape[1]) if weights is None else np.asarray(weights, float) ** 2
    if np.any(w <= 0):
        raise DesignError(f"allocation weights {weights!r}; expected all > 0")
    Wi = np.diag(1.0 / w)
    return Wi @ B.T @ np.linalg.inv(B @ Wi @ B.T)


@dataclass(frozen=True)
class Allocation:
    """One allocation: surface deflections, the virtual control achieved and its error."""

    surfaces: tuple[str, ...]
    delta: np.ndarray
    commanded: np.ndarray
    achieved: np.ndarray
    saturated: tuple[str, ...]  # surfaces on a position or rate bound
    status: str
    solve_time_s: float

    @property
    def error(self) -> float:
        """‖B δ − v‖₂ (0 when the command was reachable)."""
        return float(np.linalg.norm(self.achieved - self.commanded))

    def to_dict(self) -> dict:
        return {"surfaces": list(self.surfaces), "delta": self.delta.tolist(),
                "commanded": self.commanded.tolist(), "achieved": self.achieved.tolist(),
                "error": self.error, "saturated": list(self.saturated), "status": self.status,
                "solve_time_s": self.solve_time_s}

    def __str__(self) -> str:
        d = ", ".join(f"{s} {math.degrees(x):+.2f} deg" for s, x in zip(self.surfaces,
                                                                        self.delta,
                                                                        strict=True))
        sat = f"; on a limit: {', '.join(self.saturated)}" if self.saturated else ""
        return f"Allocation ({self.status}): {d}; moment error {self.error:.3g}{sat}"


class ControlAllocator:
    """Weighted-least-squares allocator (OSQP, warm started); stateful (previous δ)."""

    def __init__(self, eff: EffectorModel, dt: float = 0.02,
                 surface_weights: Sequence[float] | None = None,
                 virtual_weights: Sequence[float] | None = None, epsilon: float = 1e-6,
                 eps: float = 1e-10) -> None:
        if not (dt > 0):
            raise DesignError(f"allocator dt = {dt!r}; expected > 0 s")
        self.eff, self.dt = eff, float(dt)
        k, s = eff.B.shape
        wu = np.ones(s) if surface_weights is None else np.asarray(surface_weights, float)
        wv = np.ones(k) if virtual_weights is None else np.asarray(virtual_weights, float)
        if wu.shape != (s,) or wv.shape != (k,) or np.any(wu <= 0) or np.any(wv <= 0):
            raise DesignError(f"allocator weights: surfaces {wu.tolist()}, virtual "
                              f"{wv.tolist()}; expected {s} and {k} positive numbers")
        # scale the virtual rows so the two objectives are comparable
        self._Wv = np.diag(wv / np.maximum(np.abs(eff.B).max(axis=1), 1e-12))
        self._Wu2 = np.diag(wu**2)
        self._eps_w = float(epsilon)
        WB = self._Wv @ eff.B
        self._H = 2.0 * (WB.T @ WB + self._eps_w * self._Wu2)
        self._lo = np.array([x.lower for x in eff.limits])
        self._hi = np.array([x.upper for x in eff.limits])
        self._rate = np.array([x.rate for x in eff.limits])
        self._solver = osqp.OSQP()
        self._solver.setup(sp.csc_matrix(np.triu(self._H)), np.zeros(s), sp.eye(s, format="csc"),
                           self._lo, self._hi, verbose=False, eps_abs=eps, eps_rel=eps,
                           polishing=False, max_iter=20000)
        self.prev: np.ndarray | None = None

    def unconstrained(self, v: Sequence[float]) -> np.ndarray:
        """The minimiser without limits, (BᵀW_v²B + εW_δ²)⁻¹ BᵀW_v² v (δ_pref = 0); it tends
        to the weighted pseudo-inverse as ε → 0, with a relative bias of order ε."""
        WB = self._Wv @ self.eff.B
        return np.linalg.solve(self._H / 2.0, WB.T @ (self._Wv @ np.asarray(v, float)))

    def bounds(self, prev: np.ndarray | None) -> tuple[np.ndarray, np.ndarray]:
        """Position limits intersected with the rate limits from ``prev`` over one dt."""
        if prev is None:
            return self._lo.copy(), self._hi.copy()
        step = np.where(np.isfinite(self._rate), self._rate * self.dt, np.inf)
        return np.maximum(self._lo, prev - step), np.minimum(self._hi, prev + step)

    def allocate(self, v: Sequence[float], prev: Sequence[float] | None = None,
                 preferred: Sequence[float] | None = None) -> Allocation:
        """Surface deflections for the virtual command ``v`` (rate limited from ``prev``,
        default the previous allocation)."""
        v = np.asarray(v, float).reshape(self.eff.B.shape[0])
        p = (np.asarray(prev, float) if prev is not None else self.prev)
        pref = np.zeros(len(self.eff.surfaces)) if preferred is None else np.asarray(
            preferred, float)
        lo, hi = self.bounds(p)
        WB = self._Wv @ self.eff.B
        q = -2.0 * (WB.T @ (self._Wv @ v) + self._eps_w * self._Wu2 @ pref)
        self._solver.update(q=q, l=lo, u=hi)
        t0 = time.perf_counter()
        res = self._solver.solve(raise_error=False)
        wall = time.perf_counter() - t0
        status = str(res.info.status)
        if res.x is None or "solved" not in status:
            raise DesignError(f"allocation: OSQP returned {status!r} for v = {v.tolist()}")
        d = np.clip(res.x, lo, hi)
        self.prev = d
        tol = 1e-8
        sat = tuple(s for s, x, a, b in zip(self.eff.surfaces, d, lo, hi, strict=True)
                    if x <= a + tol or x >= b - tol)
        return Allocation(self.eff.surfaces, d, v, self.eff.B @ d, sat, status,
                          float(res.info.solve_time) or wall)


@dataclass(frozen=True)
class AllocatedRun:
    """A sampled closed loop flown through the allocator: time [s], states, surfaces, and
    the virtual controls commanded and achieved."""

    t: np.ndarray
    x: np.ndarray  # (steps + 1, n)
    delta: np.ndarray  # (steps, surfaces)
    commanded: np.ndarray  # (steps, virtual)
    achieved: np.ndarray
    surfaces: tuple[str, ...]
    limits: tuple[InputLimits, ...]
    solve_times: np.ndarray

    @property
    def limits_held(self) -> bool:
        """Every surface within its position limits and, from 0, its rate limits."""
        dt = float(self.t[1] - self.t[0])
        d = np.vstack([np.zeros((1, self.delta.shape[1])), self.delta])
        rate = np.abs(np.diff(d, axis=0))
        for j, lim in enumerate(self.limits):
            if np.any(d[:, j] > lim.upper + 1e-9) or np.any(d[:, j] < lim.lower - 1e-9):
                return False
            if math.isfinite(lim.rate) and np.any(rate[:, j] > lim.rate * dt + 1e-9):
                return False
        return True

    def peak(self, surface: str) -> float:
        return float(np.max(np.abs(self.delta[:, self.surfaces.index(surface)])))

    def to_dict(self) -> dict:
        return {"steps": int(self.delta.shape[0]), "surfaces": list(self.surfaces),
                "limits_held": self.limits_held,
                "peak": {s: self.peak(s) for s in self.surfaces},
                "max_moment_error": float(np.max(np.linalg.norm(
                    self.achieved - self.commanded, axis=1))),
                "mean_solve_time_s": float(self.solve_times.mean())}

    def __str__(self) -> str:
        pk = ", ".join(f"max|{s}| {math.degrees(self.peak(s)):.2f} deg" for s in self.surfaces)
        return (f"Allocated closed loop: {self.delta.shape[0]} steps of "
                f"{self.t[1] - self.t[0]:g} s, {pk}; limits "
                f"{'held' if self.limits_held else 'EXCEEDED'}; OSQP "
                f"{1e3 * self.solve_times.mean():.3f} ms/step mean")


def simulate_allocated(A: np.ndarray, B_surfaces: np.ndarray, E_ref: np.ndarray,
                       K: np.ndarray, allocator: ControlAllocator, x0: Sequence[float],
                       r: Sequence[float], steps: int, integrators: Sequence[int] = ()
                       ) -> AllocatedRun:
    """ẋ = A x + B_δ δ + E r with v = −K x allocated by OSQP each sample (ZOH, the
    allocator's dt); x may include integrator states (E carries the reference into them).

    ``integrators``: indices of integrator states, held (conditional integration, Åström &
    Murray, *Feedback Systems*, 2nd ed., §11.4 anti-windup) in every sample where the
    allocator cannot deliver the commanded virtual control (error > 1e-3 of |v|; the ε
    regularisation alone leaves ~1e-6).
    """
    dt = allocator.dt
    A = np.asarray(A, float)
    n = A.shape[0]
    Bs, E = np.asarray(B_surfaces, float), np.asarray(E_ref, float).reshape(n, -1)
    Bfull = np.hstack([Bs, E])
    Ad, Bd, *_ = scipy.signal.cont2discrete((A, Bfull, np.eye(n), np.zeros((n, Bfull.shape[1]))),
                                            dt, method="zoh")
    ns = Bs.shape[1]
    x = np.asarray(x0, float).reshape(n)
    rr = np.asarray(r, float).reshape(E.shape[1])
    X, D, V, VA, T = [x], [], [], [], []
    prev = np.zeros(ns)
    for _ in range(int(steps)):
        v = -np.asarray(K, float) @ x
        a = allocator.allocate(v, prev=prev)
        prev = a.delta
        D.append(a.delta)
        V.append(v)
        VA.append(a.achieved)
        T.append(a.solve_time_s)
        xn = Ad @ x + Bd[:, :ns] @ a.delta + Bd[:, ns:] @ rr
        if integrators and a.error > 1e-3 * max(float(np.linalg.norm(v)), 1e-12):
            idx = list(integrators)
            xn[idx] = x[idx]
        x = xn
        X.append(x)
    return AllocatedRun(dt * np.arange(int(steps) + 1), np.array(X), np.array(D), np.array(V),
                        np.array(VA), allocator.eff.surfaces, allocator.eff.limits, np.array(T))
