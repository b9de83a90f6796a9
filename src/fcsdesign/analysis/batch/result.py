"""The result of the batched margins: :class:`BatchMargins`, N points of one loop as arrays.

With the small vectorised helpers shared by the batched core: the closed-loop stability
verdict (the rule of :func:`fcsdesign.analysis.margins.eigen_verdict`) and the gain and
phase variations a balanced disk margin guarantees (:func:`~fcsdesign.analysis.margins.
disk_from_alpha`).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from fcsdesign.analysis.frequency import AXIS_TOL
from fcsdesign.analysis.margins import GainCrossover, PhaseCrossover
from fcsdesign.errors import DesignError


@dataclass(frozen=True, eq=False)
class BatchMargins:
    """Margins of one loop at N points, as (N,) arrays (units as in :class:`LoopMargins`).

    ``gm_db``/``gm_low_db``: worst increasing/decreasing gain margin (``inf``/``-inf``
    without a phase crossover on that side); ``pm_deg``: the phase margin of smallest
    magnitude, signed (``inf`` without a gain crossover); ``delay_margin`` [s];
    ``disk_alpha``: balanced disk margin (0 for a closed loop that is not stable) with the
    gain and phase variations it guarantees, ``disk_gm_db`` and ``disk_pm_deg``;
    ``verdict``: ``stable``/``marginal``/``unstable`` from the closed-loop eigenvalues
    (``undefined`` where not evaluated). Every gain and phase crossover is in the flat
    arrays ``gc_*``/``pc_*`` (``gc_point[k]`` is the point of crossover k; sorted by point,
    then frequency). ``reason[i]`` is non-empty where point i could not be evaluated; its
    numbers are then NaN.
    """

    name: str
    gm_db: np.ndarray
    gm_omega: np.ndarray
    gm_low_db: np.ndarray
    gm_low_omega: np.ndarray
    pm_deg: np.ndarray
    pm_omega: np.ndarray
    delay_margin: np.ndarray
    disk_alpha: np.ndarray
    disk_omega: np.ndarray
    disk_gm_db: np.ndarray
    disk_pm_deg: np.ndarray
    verdict: np.ndarray
    gc_point: np.ndarray
    gc_omega: np.ndarray
    gc_pm_deg: np.ndarray
    gc_delay_margin: np.ndarray
    pc_point: np.ndarray
    pc_omega: np.ndarray
    pc_gm_db: np.ndarray
    reason: np.ndarray

    def __len__(self) -> int:
        return int(self.gm_db.size)

    @property
    def stable(self) -> np.ndarray:
        """(N,) bool: the closed loop is stable (eigenvalue verdict)."""
        return self.verdict == "stable"

    @property
    def valid(self) -> np.ndarray:
        """(N,) bool: the point was evaluated."""
        return self.reason == ""

    @property
    def gm_min_db(self) -> np.ndarray:
        """The gain margin both ways, ``min(gm_db, -gm_low_db)`` [dB]."""
        return np.minimum(self.gm_db, -self.gm_low_db)

    def gain_crossovers(self, i: int) -> tuple[GainCrossover, ...]:
        """The gain crossovers of point ``i`` (as the scalar path reports them)."""
        k = np.flatnonzero(self.gc_point == i)
        return tuple(GainCrossover(float(self.gc_omega[j]), float(self.gc_pm_deg[j]),
                                   float(self.gc_delay_margin[j])) for j in k)

    def phase_crossovers(self, i: int) -> tuple[PhaseCrossover, ...]:
        """The phase crossovers of point ``i`` (omega may be 0 or inf)."""
        k = np.flatnonzero(self.pc_point == i)
        return tuple(PhaseCrossover(float(self.pc_omega[j]), float(self.pc_gm_db[j]),
                                    "increasing" if self.pc_gm_db[j] > 0 else "decreasing")
                     for j in k)

    def point(self, i: int) -> dict:
        """Point ``i`` as a JSON-safe dict."""
        def num(x: float) -> float | str | None:
            x = float(x)
            if math.isnan(x):
                return None
            return ("inf" if x > 0 else "-inf") if math.isinf(x) else x

        out = {"name": self.name, "reason": str(self.reason[i]) or None,
               "verdict": str(self.verdict[i])}
        for k in ("gm_db", "gm_omega", "gm_low_db", "gm_low_omega", "pm_deg", "pm_omega",
                  "delay_margin", "disk_alpha", "disk_omega", "disk_gm_db", "disk_pm_deg"):
            out[k] = num(getattr(self, k)[i])
        out["gain_crossovers"] = [g.to_dict() for g in self.gain_crossovers(i)]
        out["phase_crossovers"] = [p.to_dict() for p in self.phase_crossovers(i)]
        return out

    def to_dict(self) -> dict:
        """JSON-safe dict: one entry per point."""
        return {"name": self.name, "points": [self.point(i) for i in range(len(self))]}

    def __str__(self) -> str:
        ok = self.valid
        n_ok = int(ok.sum())
        head = (f"Batch margins {self.name}: {len(self)} points, {n_ok} evaluated, "
                f"{int(self.stable.sum())} stable")
        if not n_ok:
            return head
        with np.errstate(invalid="ignore"):
            gm = self.gm_min_db[ok]
            pm = np.abs(self.pm_deg[ok])
            al = self.disk_alpha[ok]
        return (head + f"\n  worst GM {np.min(gm):.2f} dB, worst |PM| {np.min(pm):.2f} deg, "
                f"worst disk alpha {np.min(al):.4f}")

    @staticmethod
    def concatenate(parts: list[BatchMargins]) -> BatchMargins:
        """Join chunk results (in order) into one."""
        if not parts:
            raise DesignError("BatchMargins.concatenate: no parts")
        offs = np.cumsum([0] + [len(p) for p in parts[:-1]])
        kw = {"name": parts[0].name}
        for f in BatchMargins.__dataclass_fields__:
            if f == "name":
                continue
            vals = [getattr(p, f) for p in parts]
            if f in ("gc_point", "pc_point"):
                vals = [v + o for v, o in zip(vals, offs, strict=True)]
            kw[f] = np.concatenate(vals)
        return BatchMargins(**kw)


# ------------------------------------------------------------------------------ helpers
def closed_loop_verdict(lam: np.ndarray) -> np.ndarray:
    """``stable``/``marginal``/``unstable`` per row of eigenvalues (the scalar rule:
    Re > AXIS_TOL max(1, |lambda|) is right-half-plane, |Re| below it on the axis)."""
    tol = AXIS_TOL * np.maximum(1.0, np.abs(lam))
    with np.errstate(invalid="ignore"):
        rhp = (lam.real > tol).any(axis=1)
        axis = (np.abs(lam.real) <= tol).any(axis=1)
    out = np.where(rhp, "unstable", np.where(axis, "marginal", "stable")).astype(object)
    out[~np.isfinite(lam).all(axis=1)] = "undefined"
    return out


def disk_variations(alpha: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Balanced (sigma = 0) disk: guaranteed gain [dB] and phase [deg] variations,
    vectorised :func:`fcsdesign.analysis.margins.disk_from_alpha`."""
    a = np.maximum(np.asarray(alpha, float), 0.0)
    with np.errstate(divide="ignore", invalid="ignore"):
        den = 1.0 - 0.5 * a
        g_min = (1.0 - 0.5 * a) / (1.0 + 0.5 * a)
        g_max = np.where(den <= 0, np.inf, (1.0 + 0.5 * a) / den)
        lo = np.where(g_min <= 0, -np.inf, 20 * np.log10(np.where(g_min > 0, g_min, 1.0)))
        hi = np.where(np.isfinite(g_max), 20 * np.log10(np.where(np.isfinite(g_max), g_max,
                                                                 1.0)), np.inf)
        gm = np.minimum(-lo, hi)
        g2 = (1.0 + 0.5 * a) / den
        c = np.where(den == 0, g_min, np.where(g_min + g2 != 0, (1 + g_min * g2) / (g_min + g2),
                                               -1.0))
        pm = np.degrees(np.arccos(np.clip(c, -1.0, 1.0)))
    pm = np.where(a == 0, 0.0, pm)
    return gm, pm
