"""Root locus of a SISO loop: closed-loop poles of ``1 + K L(s) = 0`` as the gain varies.

Convention (stated in every result): the controller gain is ``K = sign * k`` with ``k >= 0``
and negative feedback ``u = K (r - y)``, so the closed-loop poles are the eigenvalues of

    A - K/(1 + K D) B C.

``sign = +1`` with a positive high-frequency gain of ``L`` is the classical 180-deg locus;
``sign = -1`` is the negative-gain (0-deg) locus used, for example, for the B-747 pitch
attitude loop whose ``G_theta_de(0) < 0``.  The eigenvalues for all gains come from one batched
LAPACK call (``numpy.linalg.eigvals`` on a stack); branches are tracked between neighbouring
gains by minimum-distance assignment.  Departure/arrival angles and break-away points follow
Ogata, *Modern Control Engineering* (5th ed.), sec. 6-2 and 6-3.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

import control as ct
import numpy as np
import scipy.optimize

from fcsdesign import plotters
from fcsdesign.analysis.frequency import SisoSS, as_siso, evaluate
from fcsdesign.errors import DesignError

_STAB_TOL = 1e-9


def closed_loop_poles(L: SisoSS, K: np.ndarray) -> np.ndarray:
    """Closed-loop poles for every gain in ``K`` (shape ``(len(K), n)``), one batched call."""
    K = np.atleast_1d(np.asarray(K, float))
    den = 1.0 + K * L.D
    if np.any(np.abs(den) < 1e-14):
        raise DesignError(f"root locus: gain K = {K[np.argmin(np.abs(den))]:.6g} makes "
                          f"1 + K D = 0 (D = {L.D:.6g}); the loop is ill-posed there")
    g = K / den
    M = L.A[None, :, :] - g[:, None, None] * (L.B @ L.C)[None, :, :]
    return np.linalg.eigvals(M)


def track(P: np.ndarray) -> np.ndarray:
    """Reorder each row of ``P`` so column ``j`` follows one continuous branch."""
    out = P.copy()
    n = P.shape[1]
    if n < 2:
        return out
    for i in range(1, P.shape[0]):
        prev, cur = out[i - 1], P[i]
        d = np.abs(prev[:, None] - cur[None, :])
        j = np.argmin(d, axis=1)
        if np.bincount(j, minlength=n).max() > 1:
            j = scipy.optimize.linear_sum_assignment(d)[1]
        out[i] = cur[j]
    return out


def _zeta(lam: np.ndarray) -> np.ndarray:
    with np.errstate(invalid="ignore", divide="ignore"):
        return np.where(np.abs(lam) > 0, -lam.real / np.abs(lam), 1.0)


@dataclass(frozen=True)
class GainPoint:
    """A chosen gain ``K`` [loop units] on a branch, with all closed-loop poles there."""

    K: float
    branch: int
    pole: complex
    zeta: float
    omega_n: float
    poles: tuple[complex, ...]

    def to_dict(self) -> dict:
        return {"K": self.K, "branch": self.branch, "pole": [self.pole.real, self.pole.imag],
                "zeta": self.zeta, "omega_n": self.omega_n,
                "poles": [[p.real, p.imag] for p in self.poles]}


@dataclass(frozen=True)
class RootLocus:
    """Root-locus data; ``gains`` are ``k >= 0`` and the controller gain is ``K = sign * k``.

    Convention: closed-loop poles of ``1 + K L(s) = 0`` with ``u = K (r - y)``. Angles and
    break-away points follow Ogata, *Modern Control Engineering*, 5th ed., §6-2, §6-3.

    Parameters
    ----------
    system : SisoSS
        The loop ``L`` as a SISO state space.
    sign : {1, -1}
        Gain sign: +1 the classical 180-deg locus, -1 the 0-deg (negative gain) locus.
    gains : numpy.ndarray
        The gains k >= 0 computed, ascending.
    branches : numpy.ndarray
        Closed-loop poles [1/s], shape (len(gains), n), tracked branch by branch.
    poles, zeros : tuple of complex
        Open-loop poles and zeros of ``L`` [1/s].
    stable_ranges : tuple of (float, float)
        Intervals (k_lo, k_hi) of closed-loop stability, ends refined by bisection; ``k_hi =
        inf``: stable at every gain computed above ``k_lo``.
    departure_deg, arrival_deg : tuple of (complex, float)
        Departure angle at each complex pole and arrival angle at each complex zero [deg,
        in [-180, 180)].
    breakaway : tuple of (float, float)
        Real break-away or break-in points (s [1/s], K).
    asymptote_centroid : float or None
        Centroid of the asymptotes [1/s].
    asymptote_angles_deg : tuple of float
        Asymptote angles [deg].
    """

    system: SisoSS
    sign: int
    gains: np.ndarray
    branches: np.ndarray
    poles: tuple[complex, ...]
    zeros: tuple[complex, ...]
    stable_ranges: tuple[tuple[float, float], ...]
    departure_deg: tuple[tuple[complex, float], ...]
    arrival_deg: tuple[tuple[complex, float], ...]
    breakaway: tuple[tuple[float, float], ...]
    asymptote_centroid: float | None
    asymptote_angles_deg: tuple[float, ...]

    @property
    def convention(self) -> str:
        return (f"closed-loop poles of 1 + K L(s) = 0, u = K (r - y), K = {self.sign:+d} * k, "
                "k >= 0")

    @property
    def K(self) -> np.ndarray:
        return self.sign * self.gains

    def poles_at(self, K: float) -> np.ndarray:
        """Closed-loop poles at controller gain ``K``."""
        return np.sort_complex(closed_loop_poles(self.system, np.array([K]))[0])

    def plot(self, *args: Any, **kwargs: Any) -> Any:
        """This result's figure, drawn by the plotting layer (:func:`fcsdesign.plotters.plot`).

        Parameters
        ----------
        *args, **kwargs
            Passed to :func:`fcsdesign.plotting.plot_root_locus`.

        Returns
        -------
        matplotlib.figure.Figure
            A headless figure (Jupyter shows it; :func:`fcsdesign.plotting.save_figure` saves
            it).
        """
        return plotters.plot(self, *args, **kwargs)

    def _branch_at(self, b: int, k: float) -> complex:
        i = int(np.clip(np.searchsorted(self.gains, k), 1, self.gains.size - 1))
        k0, k1 = self.gains[i - 1], self.gains[i]
        t = 0.0 if k1 == k0 else (k - k0) / (k1 - k0)
        guess = self.branches[i - 1, b] * (1 - t) + self.branches[i, b] * t
        lam = closed_loop_poles(self.system, np.array([self.sign * k]))[0]
        return complex(lam[np.argmin(np.abs(lam - guess))])

    def _point(self, b: int, k: float) -> GainPoint:
        p = self._branch_at(b, k)
        poles = tuple(complex(x) for x in self.poles_at(self.sign * k))
        return GainPoint(K=float(self.sign * k), branch=b, pole=p,
                         zeta=float(_zeta(np.array(p))), omega_n=abs(p), poles=poles)

    def _check_branch(self, branch: int) -> None:
        if not 0 <= branch < self.branches.shape[1]:
            raise DesignError(f"root locus: branch {branch} received; expected 0.."
                              f"{self.branches.shape[1] - 1}")

    def gain_for_damping(self, zeta: float, branch: int | None = None) -> GainPoint | None:
        """Smallest ``k`` at which a complex branch (upper half plane) reaches damping ``zeta``.

        ``branch=None`` searches every branch.  ``None`` when no branch reaches ``zeta``.
        """
        if not 0 <= zeta <= 1:
            raise DesignError(f"root locus: zeta = {zeta!r}; expected 0 <= zeta <= 1")
        cols = range(self.branches.shape[1]) if branch is None else [branch]
        best: tuple[float, int] | None = None
        for b in cols:
            self._check_branch(b)
            lam = self.branches[:, b]
            z = _zeta(lam) - zeta
            ok = lam.imag > 1e-9 * np.maximum(1, np.abs(lam))
            idx = np.flatnonzero(ok[:-1] & ok[1:] & (z[:-1] * z[1:] <= 0))
            if idx.size == 0:
                continue
            i = idx[0]
            f = lambda k, b=b: float(_zeta(np.array(self._branch_at(b, k))) - zeta)  # noqa: E731
            try:
                k = scipy.optimize.brentq(f, self.gains[i], self.gains[i + 1], xtol=1e-12)
            except ValueError:
                k = float(self.gains[i])
            if best is None or k < best[0]:
                best = (k, b)
        return None if best is None else self._point(best[1], best[0])

    def max_damping(self, branch: int) -> GainPoint:
        """Gain at which ``branch`` has its largest damping ratio (refined on the grid)."""
        self._check_branch(branch)
        z = _zeta(self.branches[:, branch])
        i = int(np.nanargmax(z))
        lo, hi = self.gains[max(i - 1, 0)], self.gains[min(i + 1, self.gains.size - 1)]
        if hi > lo:
            r = scipy.optimize.minimize_scalar(
                lambda k: -float(_zeta(np.array(self._branch_at(branch, k)))),
                bounds=(lo, hi), method="bounded", options={"xatol": 1e-12 * max(1, hi)})
            k = float(r.x) if -r.fun >= z[i] else float(self.gains[i])
        else:
            k = float(self.gains[i])
        return self._point(branch, k)

    def to_dict(self) -> dict:
        def c(z: complex) -> list[float]:
            return [float(z.real), float(z.imag)]

        def num(x: float) -> float | str:
            return ("inf" if x > 0 else "-inf") if math.isinf(x) else float(x)

        return {
            "convention": self.convention, "sign": self.sign,
            "poles": [c(p) for p in self.poles], "zeros": [c(z) for z in self.zeros],
            "stable_K_ranges": [[num(x) for x in sorted((self.sign * a, self.sign * b))]
                                for a, b in self.stable_ranges],
            "departure_deg": [[c(p), a] for p, a in self.departure_deg],
            "arrival_deg": [[c(z), a] for z, a in self.arrival_deg],
            "breakaway": [[s, K] for s, K in self.breakaway],
            "asymptote_centroid": self.asymptote_centroid,
            "asymptote_angles_deg": list(self.asymptote_angles_deg),
        }

    def __str__(self) -> str:
        def rng(a: float, b: float) -> str:
            if math.isinf(b):
                end = self.sign * self.gains[-1]
                if self.sign > 0:
                    return f"K > {a:.4g} (computed up to K = {end:.4g})"
                return f"K < {0.0 - a:.4g} (computed down to K = {end:.4g})"
            x, y = sorted((self.sign * a, self.sign * b))
            return f"{x:.4g} < K < {y:.4g}"

        lines = [f"Root locus ({self.convention})",
                 "  stable for " + (", ".join(rng(a, b) for a, b in self.stable_ranges) or
                                    "no gain in the range computed")]
        for p, a in self.departure_deg:
            lines.append(f"  departure from pole {p:.4g}: {a:.1f} deg")
        for z, a in self.arrival_deg:
            lines.append(f"  arrival at zero {z:.4g}: {a:.1f} deg")
        for s, K in self.breakaway:
            lines.append(f"  break-away/in at s = {s:.4g} (K = {K:.4g})")
        return "\n".join(lines)


def _angles(poles: np.ndarray, zeros: np.ndarray, eff_sign: int) -> tuple[list, list]:
    """Departure angles at simple complex poles and arrival angles at simple complex zeros."""
    base = 180.0 if eff_sign > 0 else 0.0
    dep, arr = [], []
    for i, p in enumerate(poles):
        if p.imag <= 1e-9 * max(1, abs(p)) or np.sum(np.abs(poles - p) < 1e-8 * max(1, abs(p))) > 1:
            continue
        a = base + np.degrees(np.sum(np.angle(p - zeros))) - np.degrees(
            np.sum(np.angle(p - np.delete(poles, i))))
        dep.append((complex(p), float((a + 180) % 360 - 180)))
    for i, z in enumerate(zeros):
        if z.imag <= 1e-9 * max(1, abs(z)) or np.sum(np.abs(zeros - z) < 1e-8 * max(1, abs(z))) > 1:
            continue
        a = base - np.degrees(np.sum(np.angle(z - np.delete(zeros, i)))) + np.degrees(
            np.sum(np.angle(z - poles)))
        arr.append((complex(z), float((a + 180) % 360 - 180)))
    return dep, arr


def _stable_ranges(L: SisoSS, sign: int, k: np.ndarray, br: np.ndarray) -> list:
    mx = br.real.max(axis=1) if br.shape[1] else np.full(k.size, -1.0)

    def f(x: float) -> float:
        return float(closed_loop_poles(L, np.array([sign * x]))[0].real.max())

    def edge(a: float, b: float) -> float:
        """Gain between ``a`` and ``b`` where max Re crosses 0 (or -tol, if it only nears 0)."""
        try:
            return scipy.optimize.brentq(f, a, b, xtol=1e-14, rtol=1e-15)
        except ValueError:
            return scipy.optimize.brentq(lambda x: f(x) + _STAB_TOL, a, b, xtol=1e-14)

    st = mx < 0.0
    out = []
    i = 0
    while i < k.size:
        if not st[i]:
            i += 1
            continue
        j = i
        while j + 1 < k.size and st[j + 1]:
            j += 1
        a = k[i] if i == 0 else edge(k[i - 1], k[i])
        b = math.inf if j == k.size - 1 else edge(k[j], k[j + 1])
        out.append((float(a), float(b)))
        i = j + 1
    return out


def _default_gains(L: SisoSS, n: int) -> np.ndarray:
    feats = np.concatenate([L.poles(), L.zeros()])
    feats = feats[np.abs(feats) > 0]
    w = math.exp(np.mean(np.log(np.abs(feats)))) if feats.size else 1.0
    mag = abs(evaluate(L, 1j * w)[0])
    scale = 1.0 / mag if mag > 0 and math.isfinite(mag) else 1.0
    return np.concatenate([[0.0], scale * np.logspace(-4, 4, n - 1)])


def root_locus(L: object, gains: np.ndarray | None = None, sign: int = 1,
               n: int = 1000) -> RootLocus:
    """Root locus of ``1 + K L(s) = 0`` for ``K = sign * k``, ``k`` in ``gains`` (>= 0).

    Parameters
    ----------
    L : control.TransferFunction, control.StateSpace
        The SISO loop transfer function (the gain ``K`` is factored out).
    gains : numpy.ndarray, optional
        Gains k >= 0; default 0 and ``n - 1`` log-spaced gains four decades either side of
        ``1/|L(j omega_0)|`` (``omega_0`` the geometric mean of the pole/zero magnitudes).
    sign : {1, -1}
        ``K = sign * k``: +1 the 180-deg locus, -1 the 0-deg locus (e.g. the B-747 pitch loop,
        whose ``theta/delta_e(0) < 0`` with elevator trailing edge down positive).
    n : int
        Number of default gains.

    Returns
    -------
    RootLocus
        Branches [1/s], stability ranges of the gain, angles and break-away points.
    """
    if sign not in (1, -1):
        raise DesignError(f"root locus: sign = {sign!r}; expected +1 or -1")
    sys = as_siso(L, what="root_locus(L)")
    if sys.n == 0:
        raise DesignError("root locus: received a static gain (no states); expected dynamics")
    k = _default_gains(sys, n) if gains is None else np.sort(np.abs(np.asarray(gains, float)))
    if k.size < 2 or not np.all(np.isfinite(k)):
        raise DesignError("root locus: gains must be at least two finite values")
    br = track(closed_loop_poles(sys, sign * k))
    poles, zeros = sys.poles(), sys.zeros()
    tf = ct.ss2tf(sys.A, sys.B, sys.C, np.array([[sys.D]]))
    num = np.trim_zeros(np.atleast_1d(np.squeeze(tf.num[0][0])).astype(float), "f")
    den = np.atleast_1d(np.squeeze(tf.den[0][0])).astype(float)
    if num.size == 0:
        raise DesignError("root locus: received L = 0; expected a nonzero loop")
    num, den = num / den[0], den / den[0]
    rel = sys.n - zeros.size
    eff = sign * (1 if num[0] > 0 else -1)
    dep, arr = _angles(poles, zeros, eff)
    # break-away/in points: real roots of d/ds [1/L(s)] = 0 with K = -1/L(s) of the right sign
    brk = []
    q = np.polysub(np.polymul(np.polyder(num), den), np.polymul(num, np.polyder(den)))
    q = np.atleast_1d(q)
    while q.size > 1 and abs(q[0]) <= 1e-10 * np.abs(q).max():
        q = q[1:]
    for r in np.roots(q) if np.size(q) > 1 else []:
        if abs(r.imag) > 1e-7 * max(1, abs(r)):
            continue
        x = float(r.real)
        Ls = np.polyval(num, x) / np.polyval(den, x)
        if Ls != 0 and math.isfinite(Ls):
            K = -1.0 / Ls
            if K * sign > 0:
                brk.append((x, float(K)))
    cen = float(np.real(np.sum(poles) - np.sum(zeros)) / rel) if rel > 0 else None
    base = 180.0 if eff > 0 else 0.0
    ang = tuple(float((base + 360.0 * i) / rel) for i in range(rel)) if rel > 0 else ()
    return RootLocus(system=sys, sign=sign, gains=k, branches=br,
                     poles=tuple(complex(p) for p in poles), zeros=tuple(complex(z) for z in zeros),
                     stable_ranges=tuple(_stable_ranges(sys, sign, k, br)),
                     departure_deg=tuple(dep), arrival_deg=tuple(arr),
                     breakaway=tuple(sorted(brk)), asymptote_centroid=cen,
                     asymptote_angles_deg=ang)
