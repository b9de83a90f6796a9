"""Frequency responses of a SISO loop: evaluation, an adaptive grid, Bode, Nyquist, Nichols.

python-control is the LTI engine (realisation, zeros); this module controls what it does not:
a frequency grid that resolves lightly damped poles and zeros (zeta down to 0.005) and poles on
the imaginary axis, the Nyquist contour with indentations to the right of imaginary-axis
poles, and an encirclement count by the argument principle (Ogata, *Modern Control
Engineering*, 5th ed., sec. 7-5; Franklin, Powell & Emami-Naeini, 7th ed., sec. 6.3):

    Z = P + N,

with ``P`` the open-loop poles of ``L`` in the open right half plane, ``N`` the clockwise
encirclements of -1 by ``L`` along the contour and ``Z`` the closed-loop right-half-plane
poles of ``u = -y`` feedback.  Frequencies are in rad/s, phases in radians inside (``*_deg``
fields are degrees).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

import control as ct
import numpy as np
import scipy.linalg

from fcsdesign import plotters
from fcsdesign.errors import DesignError

#: Relative distance from the imaginary axis below which a pole counts as *on* it.
AXIS_TOL = 1e-8
#: Relative radius of the indentation around an imaginary-axis pole.
INDENT = 1e-6
_MAX_STEP = math.pi / 8  # largest phase step of 1+L between neighbouring contour points


@dataclass(frozen=True)
class SisoSS:
    """A real, continuous-time, proper SISO state-space realisation ``(A, B, C, D)``."""

    A: np.ndarray
    B: np.ndarray
    C: np.ndarray
    D: float

    @property
    def n(self) -> int:
        return int(self.A.shape[0])

    def hessenberg(self) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
        """(H, Q^T B, C Q, eig(A)) with A = Q H Q^T: the form :func:`evaluate` solves on,
        computed once per realisation (a margin search evaluates L hundreds of times)."""
        cached = self.__dict__.get("_hessenberg")
        if cached is None:
            H, Q = scipy.linalg.hessenberg(self.A, calc_q=True)
            cached = (H, Q.T @ self.B[:, 0], self.C[0] @ Q, np.linalg.eigvals(H))
            object.__setattr__(self, "_hessenberg", cached)
        return cached

    def poles(self) -> np.ndarray:
        """Eigenvalues of A, with a split repeated pole at the origin snapped back to 0.

        A k-fold pole at s = 0 comes out of the eigensolver spread over a circle of radius
        ~eps^(1/k) (±3e-8 for a double pole), which would put one of them in the right half
        plane; the cluster's mean is accurate, so a cluster near 0 with a mean at round-off
        level is taken as k poles at the origin.
        """
        if not self.n:
            return np.zeros(0, complex)
        p = np.linalg.eigvals(self.A).astype(complex)
        scale = max(1.0, float(np.abs(p).max()))
        near = np.abs(p) < 1e-4 * scale
        if np.count_nonzero(near) > 1 and abs(p[near].mean()) < 1e-9 * scale:
            p[near] = 0.0
        return p

    def zeros(self) -> np.ndarray:
        if self.n == 0:
            return np.zeros(0, complex)
        z = ct.ss(self.A, self.B, self.C, self.D).zeros()
        return np.asarray(z, complex)[np.isfinite(z)]

    def factored(self) -> tuple[complex, complex, np.ndarray, np.ndarray] | None:
        """``(a, L(a), zeros, poles)`` for :func:`evaluate` near a repeated pole at ``s = 0``
        (as :meth:`poles` snaps it), or None without one (computed once per realisation):
        ``L(s) = L(a) prod((s - z)/(a - z)) prod((a - p)/(s - p))``, anchored at ``a`` just
        outside :data:`FACTORED_RADIUS`, where the solve is accurate.

        Near a k-fold pole the resolvent ``(sI - A)^-1`` grows as ``1/|s|^k``: at the
        contour's indentation (radius :data:`INDENT`) a triple integrator puts it beyond double
        precision, and the solve returns noise (a wrong encirclement count); the factors are
        exact there, and a distant pole or zero computed roughly (a Padé delay's) contributes
        a factor near 1.
        """
        if "_factored" not in self.__dict__:
            object.__setattr__(self, "_factored", _factored(self))
        return self.__dict__["_factored"]

    def __call__(self, s: np.ndarray | complex) -> np.ndarray:
        return evaluate(self, s)


#: Radius [rad/s] within which :func:`evaluate` uses the factored form around a repeated pole
#: at the origin (there the solve and the factored form agree to ~1e-9 on the B-747 altitude
#: hold's triple integrator; at the indentation, 1e-6, the solve is off by 100 %).
FACTORED_RADIUS = 1e-2


def _factored(L: SisoSS) -> tuple[complex, complex, np.ndarray, np.ndarray] | None:
    p = L.poles()
    if np.count_nonzero(p == 0.0) < 2:  # no repeated origin pole (snapped to exactly 0)
        return None
    a = complex(2.0 * FACTORED_RADIUS)
    La = complex(_solve(L, np.array([a]))[0])
    if not (np.isfinite(La) and La != 0.0):  # the anchor on a pole or zero: the solve alone
        return None
    return a, La, L.zeros(), p


def as_siso(sys: object, what: str = "L") -> SisoSS:
    """Return the SISO realisation of ``sys`` (TransferFunction, StateSpace or a number)."""
    if isinstance(sys, int | float | np.integer | np.floating):
        return SisoSS(np.zeros((0, 0)), np.zeros((0, 1)), np.zeros((1, 0)), float(sys))
    if not isinstance(sys, ct.TransferFunction | ct.StateSpace):
        raise DesignError(
            f"{what}: received {type(sys).__name__}; expected a python-control "
            "TransferFunction or StateSpace (a linear SISO loop)"
        )
    if sys.ninputs != 1 or sys.noutputs != 1:
        raise DesignError(
            f"{what}: received a {sys.noutputs}x{sys.ninputs} system; expected SISO "
            "(break a single loop with fcsdesign.analysis.loops.break_loop)"
        )
    if not sys.isctime(strict=False):
        raise DesignError(f"{what}: received a discrete-time system (dt={sys.dt}); "
                          "expected continuous time")
    if isinstance(sys, ct.TransferFunction):
        num, den = np.atleast_1d(np.squeeze(sys.num[0][0])), np.atleast_1d(
            np.squeeze(sys.den[0][0]))
        num, den = np.trim_zeros(num, "f"), np.trim_zeros(den, "f")
        if len(num) > len(den):
            raise DesignError(
                f"{what}: received an improper transfer function (numerator degree "
                f"{len(num) - 1} > denominator degree {len(den) - 1}); expected a proper loop "
                "(add a derivative filter)"
            )
        sys = ct.tf2ss(sys)
    A = np.asarray(sys.A, float).reshape(sys.nstates, sys.nstates)
    B = np.asarray(sys.B, float).reshape(sys.nstates, 1)
    C = np.asarray(sys.C, float).reshape(1, sys.nstates)
    D = float(np.asarray(sys.D, float).reshape(-1)[0])
    if not (np.all(np.isfinite(A)) and np.all(np.isfinite(B)) and np.all(np.isfinite(C))
            and math.isfinite(D)):
        raise DesignError(f"{what}: received a system with non-finite entries; expected finite")
    return SisoSS(A, B, C, D)


def evaluate(L: SisoSS, s: np.ndarray | complex) -> np.ndarray:
    """``L(s) = C (sI - A)^-1 B + D`` at the points ``s`` (batched solves on a Hessenberg form;
    within :data:`FACTORED_RADIUS` of a repeated pole at the origin, the factored form
    :meth:`SisoSS.factored`).

    A point on a pole gives ``inf``.
    """
    s = np.atleast_1d(np.asarray(s, complex))
    if L.n == 0:
        return np.full(s.shape, L.D, complex)
    out = _solve(L, s)
    f = L.factored()
    if f is not None:
        a, La, z, p = f
        flat, res = s.ravel(), out.ravel()
        near = np.flatnonzero(np.abs(flat) < FACTORED_RADIUS)
        if near.size:
            sn = flat[near, None]
            with np.errstate(divide="ignore", invalid="ignore", over="ignore"):
                v = La * np.prod((sn - z) / (a - z), axis=1) * np.prod((a - p) / (sn - p), axis=1)
            res[near] = np.where(np.isfinite(v), v, complex(math.inf, 0.0))
        out = res.reshape(s.shape)
    return out


def _solve(L: SisoSS, s: np.ndarray) -> np.ndarray:
    """``C (sI - A)^-1 B + D`` at the points ``s`` by batched solves (``inf`` on a pole)."""
    H, b, c, poles = L.hessenberg()
    eye = np.eye(L.n)
    flat = s.ravel()
    out = np.empty(flat.shape, complex)
    chunk = max(1, 200_000 // (L.n * L.n))
    for i in range(0, flat.size, chunk):
        si = flat[i:i + chunk]
        # a point on a pole (an integrator's s = 0) is inf; solve the others in one batch
        on = np.min(np.abs(si[:, None] - poles[None, :]), axis=1) <= 1e-14 * (
            1.0 + np.abs(si))
        res = np.full(si.size, complex(math.inf, 0.0))
        keep = np.flatnonzero(~on)
        try:
            M = si[keep, None, None] * eye - H
            x = np.linalg.solve(M, np.broadcast_to(b, (keep.size, L.n))[..., None])[..., 0]
            res[keep] = x @ c + L.D
        except np.linalg.LinAlgError:
            for k in keep:
                try:
                    res[k] = c @ np.linalg.solve(si[k] * eye - H, b) + L.D
                except np.linalg.LinAlgError:
                    res[k] = complex(math.inf, 0.0)
        out[i:i + chunk] = res
    return out.reshape(s.shape)


def axis_poles(L: SisoSS) -> list[tuple[float, float]]:
    """Imaginary-axis poles of ``L`` as ``(omega_0 >= 0, indentation radius)``.

    The radius is ``INDENT * max(1, omega_0)`` but at most 1 % of the distance to the nearest
    pole or zero off that point, so the indentation never swallows a nearby pole or zero.
    """
    p = L.poles()
    on = p[np.abs(p.real) <= AXIS_TOL * np.maximum(1.0, np.abs(p))]
    w = np.sort(np.abs(on.imag))
    groups: list[float] = []
    for wk in w:
        if not groups or wk - groups[-1] > 10 * INDENT * max(1.0, wk):
            groups.append(float(wk))
    feats = np.concatenate([p, L.zeros()])
    out = []
    for w0 in groups:
        d = np.abs(feats - 1j * w0)
        member = d <= 10 * AXIS_TOL * max(1.0, w0)
        eps = INDENT * max(1.0, w0)
        if np.any(~member):
            eps = min(eps, 0.01 * float(d[~member].min()))
        spread = float(d[member].max()) if np.any(member) else 0.0
        if w0 == 0.0 and L.n:  # a snapped repeated origin pole: clear its raw spread
            raw = np.abs(np.linalg.eigvals(L.A))
            close = np.abs(p) < 1e-4 * max(1.0, float(np.abs(p).max()))
            if np.all(p[close] == 0.0):  # only when snapped: never swallow a real RHP pole
                spread = max(spread, float(raw[raw < 1e-4 * max(1.0, raw.max())]
                                           .max(initial=0.0)))
        out.append((w0, max(eps, 10 * spread, 1e-300)))
    return out


def _features(L: SisoSS, extra: np.ndarray | None = None) -> np.ndarray:
    f = np.concatenate([L.poles(), L.zeros(), np.zeros(0) if extra is None else extra])
    f = f[np.isfinite(f)]
    top = np.abs(f).max() if f.size else 1.0
    return f[np.abs(f) > 1e-9 * max(1.0, top)]  # poles at the origin set no frequency


def frequency_grid(L: SisoSS, n: int = 400, extra: np.ndarray | None = None,
                   w_range: tuple[float, float] | None = None) -> np.ndarray:
    """Positive frequencies [rad/s] that resolve every pole and zero of ``L``.

    A log-spaced base grid two decades beyond the slowest and fastest dynamics, plus, for each
    pole or zero ``lambda``, points ``|Im lambda| + |Re lambda| tan(t)`` that sample its
    resonance (width ``zeta omega_n``) however lightly damped.
    """
    feats = _features(L, extra)
    mags = np.abs(feats)
    if w_range is None:
        lo = mags.min() / 100 if mags.size else 1e-2
        hi = mags.max() * 100 if mags.size else 1e2
        lo, hi = min(lo, 1e-2), max(hi, 1e1)
    else:
        lo, hi = w_range
    pts = [np.logspace(math.log10(lo), math.log10(hi), n)]
    t = np.tan(np.linspace(-1.52, 1.52, 61))
    for lam in feats:
        wc, width = abs(lam.imag), max(abs(lam.real), 1e-9 * abs(lam))
        pts.append(wc + width * t)
        pts.append(np.abs(lam) * np.logspace(-0.3, 0.3, 21))
    w = np.concatenate(pts)
    w = w[(w > 0) & (w >= lo * 0.999) & (w <= hi * 1.001)]
    return np.unique(w)


def refine(fun, t: np.ndarray, max_step: float = _MAX_STEP, max_rounds: int = 40,
           max_points: int = 200_000) -> tuple[np.ndarray, np.ndarray]:
    """Bisect ``t`` until the phase of ``fun(t)`` changes by less than ``max_step`` per step."""
    t = np.asarray(t, float)
    v = fun(t)
    for _ in range(max_rounds):
        with np.errstate(invalid="ignore", divide="ignore"):
            dphi = np.abs(np.angle(v[1:] / v[:-1]))
        bad = np.flatnonzero(~(dphi < max_step) & (np.diff(t) > 1e-14 * np.abs(t[1:])))
        if bad.size == 0 or t.size > max_points:
            break
        tm = 0.5 * (t[bad] + t[bad + 1])
        vm = fun(tm)
        t = np.insert(t, bad + 1, tm)
        v = np.insert(v, bad + 1, vm)
    return t, v


@dataclass(frozen=True)
class NyquistCount:
    """Encirclement count of -1 along the Nyquist contour (indented right of axis poles)."""

    P: int
    N: int
    Z: int
    winding: float
    reliable: bool
    min_distance: float

    @property
    def stable(self) -> bool:
        return self.Z == 0


def contour(L: SisoSS, omega: np.ndarray) -> list[tuple[str, np.ndarray, np.ndarray]]:
    """Pieces ``(kind, s, L(s))`` of the upper half of the Nyquist contour, in order.

    ``kind`` is ``"axis"`` (s = j omega) or ``"indent"`` (a small semicircle to the right of an
    imaginary-axis pole; a quarter circle at the origin).  Each piece is refined so the phase of
    ``1 + L`` changes by less than pi/8 between points.
    """
    wp = axis_poles(L)
    pieces: list[tuple[str, np.ndarray, np.ndarray]] = []
    w_hi = float(omega.max())
    # extend until L has settled at its high-frequency value D
    far = abs(1.0 + L.D)
    for _ in range(12):
        if abs(evaluate(L, 1j * w_hi)[0] - L.D) < 1e-3 * max(far, 1e-12):
            break
        w_hi *= 10
    start = 0.0
    bounds: list[tuple[float, float]] = []
    indents: list[tuple[float, float]] = []
    for w0, eps in wp:
        if w0 == 0.0 or w0 <= eps:
            indents.append((0.0, eps))
            start = eps
            continue
        bounds.append((start, w0 - eps))
        indents.append((w0, eps))
        start = w0 + eps
    bounds.append((start, w_hi))

    def seg(a: float, b: float) -> tuple[str, np.ndarray, np.ndarray]:
        w = np.unique(np.concatenate([[a, b], omega[(omega > a) & (omega < b)]]))
        w, v = refine(lambda x: 1.0 + evaluate(L, 1j * x), w)
        return "axis", 1j * w, v - 1.0

    def ind(w0: float, eps: float) -> tuple[str, np.ndarray, np.ndarray]:
        phi0 = 0.0 if w0 == 0.0 else -math.pi / 2

        def sfun(phi: np.ndarray) -> np.ndarray:
            return 1j * w0 + eps * np.exp(1j * phi)

        phi, v = refine(lambda x: 1.0 + evaluate(L, sfun(x)), np.linspace(phi0, math.pi / 2, 33))
        return "indent", sfun(phi), v - 1.0

    ii = 0
    if indents and indents[0][0] == 0.0:
        pieces.append(ind(*indents[0]))
        ii = 1
    for a, b in bounds:
        if b > a:
            pieces.append(seg(a, b))
        if ii < len(indents):
            pieces.append(ind(*indents[ii]))
            ii += 1
    return pieces


def nyquist_count(L: SisoSS, pieces: list[tuple[str, np.ndarray, np.ndarray]]) -> NyquistCount:
    """Count encirclements of -1 by ``L`` along ``pieces`` (see :func:`contour`)."""
    p = L.poles()
    P = int(np.sum(p.real > AXIS_TOL * np.maximum(1.0, np.abs(p))))
    v = np.concatenate([pc[2] for pc in pieces] + [np.array([L.D + 0j])]) + 1.0
    finite = np.isfinite(v)
    v = v[finite]
    with np.errstate(divide="ignore", invalid="ignore"):
        ratio = v[1:] / v[:-1]  # undefined where the contour passes through -1 (1 + L = 0)
    through = ~np.isfinite(ratio) | (ratio == 0)
    half = float(np.sum(np.angle(ratio[~through])))
    winding = 2.0 * half / (2 * math.pi)  # the lower half mirrors the upper half
    w_int = int(round(winding))
    mind = float(np.min(np.abs(v))) if v.size else math.inf
    reliable = (abs(winding - w_int) < 0.05 and bool(np.all(finite)) and mind > 1e-9
                and not through.any())
    N = -w_int  # clockwise encirclements of -1 by L
    return NyquistCount(P=P, N=N, Z=P + N, winding=winding, reliable=reliable,
                        min_distance=mind)


# --------------------------------------------------------------------------- results


def _phase_convention(phase: np.ndarray, wrap: str) -> np.ndarray:
    if wrap == "unwrap":
        ph = np.unwrap(phase)
        # start on the branch (-315 deg, 45 deg]: type-0 loops near 0, type-1 near -90 deg ...
        k = math.ceil((ph[0] - math.radians(45)) / (2 * math.pi)) if ph.size else 0
        return ph - 2 * math.pi * k
    if wrap == "pm180":
        return -(np.mod(-phase + math.pi, 2 * math.pi) - math.pi)
    if wrap == "0to-360":
        return -np.mod(-phase, 2 * math.pi)
    raise DesignError(f"phase wrap: received {wrap!r}; expected 'unwrap', 'pm180' or '0to-360'")


@dataclass(frozen=True)
class Bode:
    """Bode data of a SISO loop; ``wrap`` names the phase convention used for ``phase_deg``."""

    omega: np.ndarray
    mag: np.ndarray
    phase_deg: np.ndarray
    wrap: str

    @property
    def mag_db(self) -> np.ndarray:
        with np.errstate(divide="ignore"):
            return 20 * np.log10(self.mag)

    def to_dict(self) -> dict:
        return {"omega": self.omega.tolist(), "mag_db": _json(self.mag_db),
                "phase_deg": self.phase_deg.tolist(), "wrap": self.wrap}

    def __str__(self) -> str:
        return (f"Bode: {self.omega.size} points, {self.omega[0]:.3g}..{self.omega[-1]:.3g} rad/s,"
                f" phase convention {self.wrap}")

    def plot(self, *args: Any, **kwargs: Any) -> Any:
        """This result's figure, drawn by the plotting layer (:func:`fcsdesign.plotters.plot`).

        Parameters
        ----------
        *args, **kwargs
            Passed to :func:`fcsdesign.plotting.plot_bode`.

        Returns
        -------
        matplotlib.figure.Figure
            A headless figure (Jupyter shows it; :func:`fcsdesign.plotting.save_figure` saves
            it).
        """
        return plotters.plot(self, *args, **kwargs)


def _json(a: np.ndarray) -> list:
    return [None if not math.isfinite(x) else float(x) for x in np.asarray(a, float).ravel()]


def bode(sys: object, omega: np.ndarray | None = None, wrap: str = "unwrap") -> Bode:
    """Bode data of ``sys`` on ``omega`` (default: :func:`frequency_grid`, refined).

    Parameters
    ----------
    sys : control.TransferFunction, control.StateSpace or float
        A SISO system (e.g. a loop transfer ``L``).
    omega : numpy.ndarray, optional
        Frequencies [rad/s]; default an adaptive grid resolving lightly damped poles and zeros,
        refined until the phase steps by at most 3 deg.
    wrap : {"unwrap", "pm180", "0to-360"}
        Phase convention: continuous phase starting in (-315, 45] deg, phase in (-180, 180]
        deg, or phase in (-360, 0] deg.

    Returns
    -------
    Bode
        ``omega`` [rad/s], ``mag`` (absolute), ``mag_db`` [dB], ``phase_deg`` [deg];
        ``.plot(m)`` draws it with the crossovers of margins ``m``.
    """
    L = as_siso(sys)
    w = frequency_grid(L) if omega is None else np.asarray(omega, float)
    if omega is None:
        w, v = refine(lambda x: evaluate(L, 1j * x), w, max_step=math.radians(3), max_rounds=8)
    else:
        v = evaluate(L, 1j * w)
    ph = _phase_convention(np.angle(v), wrap)
    return Bode(omega=w, mag=np.abs(v), phase_deg=np.degrees(ph), wrap=wrap)


@dataclass(frozen=True)
class Nyquist:
    """Nyquist data: ``L`` along the contour for omega >= 0 (``L_pos``) and mirrored (conj).

    ``indent`` flags points on an indentation around an imaginary-axis pole.  The count uses
    the ``u = -y`` (negative feedback) convention: -1 is the critical point.
    """

    s: np.ndarray
    L_pos: np.ndarray
    indent: np.ndarray
    count: NyquistCount
    critical_point: complex = -1.0 + 0j

    @property
    def L_neg(self) -> np.ndarray:
        return np.conj(self.L_pos[::-1])

    @property
    def direction(self) -> str:
        return "increasing omega from 0+ to +inf, then the mirror image from -inf to 0-"

    def to_dict(self) -> dict:
        c = self.count
        return {"P": c.P, "N_clockwise": c.N, "Z": c.Z, "reliable": c.reliable,
                "closed_loop_stable": c.stable, "direction": self.direction,
                "min_distance_to_critical": c.min_distance}

    def __str__(self) -> str:
        c = self.count
        return (f"Nyquist: P = {c.P} open-loop RHP poles, N = {c.N} clockwise encirclements "
                f"of -1, Z = P + N = {c.Z} closed-loop RHP poles"
                + ("" if c.reliable else " (count unreliable: contour passes near -1)"))

    def plot(self, *args: Any, **kwargs: Any) -> Any:
        """This result's figure, drawn by the plotting layer (:func:`fcsdesign.plotters.plot`).

        Parameters
        ----------
        *args, **kwargs
            Passed to :func:`fcsdesign.plotting.plot_nyquist`.

        Returns
        -------
        matplotlib.figure.Figure
            A headless figure (Jupyter shows it; :func:`fcsdesign.plotting.save_figure` saves
            it).
        """
        return plotters.plot(self, *args, **kwargs)


def nyquist(sys: object, omega: np.ndarray | None = None) -> Nyquist:
    """Nyquist data and encirclement count of a SISO loop (see module docstring).

    The contour runs up the imaginary axis with small indentations to the right of
    imaginary-axis poles; the count uses the negative-feedback convention (critical point -1):
    Z = P + N closed-loop right-half-plane poles.

    Parameters
    ----------
    sys : control.TransferFunction, control.StateSpace or float
        The SISO loop transfer function.
    omega : numpy.ndarray, optional
        Frequencies [rad/s] of the axis part of the contour (default: adaptive grid).

    Returns
    -------
    Nyquist
        ``L`` along the contour and the count (P, N clockwise encirclements, Z).
    """
    L = as_siso(sys)
    w = frequency_grid(L) if omega is None else np.asarray(omega, float)
    pieces = contour(L, w)
    s = np.concatenate([p[1] for p in pieces])
    v = np.concatenate([p[2] for p in pieces])
    ind = np.concatenate([np.full(p[1].size, p[0] == "indent") for p in pieces])
    return Nyquist(s=s, L_pos=v, indent=ind, count=nyquist_count(L, pieces))


@dataclass(frozen=True)
class Nichols:
    """Nichols data (open-loop phase [deg] vs gain [dB]) with closed-loop |T| contours.

    Parameters
    ----------
    omega : numpy.ndarray
        Frequencies [rad/s].
    phase_deg : numpy.ndarray
        Open-loop phase [deg], unwrapped.
    gain_db : numpy.ndarray
        Open-loop gain [dB].
    m_contours : tuple of (float, numpy.ndarray, numpy.ndarray)
        (M [dB], phase [deg], gain [dB]) of each closed-loop ``|L/(1+L)| = M`` contour.
    """

    omega: np.ndarray
    phase_deg: np.ndarray
    gain_db: np.ndarray
    m_contours: tuple[tuple[float, np.ndarray, np.ndarray], ...]

    def to_dict(self) -> dict:
        return {"omega": self.omega.tolist(), "phase_deg": self.phase_deg.tolist(),
                "gain_db": _json(self.gain_db),
                "m_contours_db": [m for m, _, _ in self.m_contours]}

    def __str__(self) -> str:
        ms = [m for m, _, _ in self.m_contours]
        return f"Nichols: {self.omega.size} points, M contours {ms} dB"

    def plot(self, *args: Any, **kwargs: Any) -> Any:
        """This result's figure, drawn by the plotting layer (:func:`fcsdesign.plotters.plot`).

        Parameters
        ----------
        *args, **kwargs
            Passed to :func:`fcsdesign.plotting.plot_nichols`.

        Returns
        -------
        matplotlib.figure.Figure
            A headless figure (Jupyter shows it; :func:`fcsdesign.plotting.save_figure` saves
            it).
        """
        return plotters.plot(self, *args, **kwargs)


def m_contour(m_db: float, n: int = 721) -> tuple[np.ndarray, np.ndarray]:
    """Open-loop (phase [deg] in (-360, 0), gain [dB]) where ``|L/(1+L)| = 10^(m_db/20)``."""
    M = 10 ** (m_db / 20)
    phi = np.linspace(-359.5, -0.5, n)
    c = np.cos(np.radians(phi))
    # |L|^2 (1 - M^2) - 2 M^2 |L| cos(phi) - M^2 = 0  for |L| (Nichols chart)
    a = 1 - M * M
    if abs(a) < 1e-12:
        with np.errstate(divide="ignore", invalid="ignore"):
            r = np.where(c < 0, -1 / (2 * c), np.nan)
        return phi, 20 * np.log10(r)
    disc = (M * M * c) ** 2 + a * M * M
    with np.errstate(invalid="ignore", divide="ignore"):
        r1 = (M * M * c + np.sqrt(disc)) / a
        r2 = (M * M * c - np.sqrt(disc)) / a
    if M > 1:  # closed curve around -180 deg, 0 dB: both roots positive where disc >= 0
        ok = (disc >= 0) & (r1 > 0) & (r2 > 0)
        ph = np.concatenate([phi[ok], phi[ok][::-1]])
        g = np.concatenate([r1[ok], r2[ok][::-1]])
        return ph, 20 * np.log10(g)
    r = np.where(r1 > 0, r1, r2)
    return phi, 20 * np.log10(r)


def nichols(sys: object, omega: np.ndarray | None = None,
            m_db: tuple[float, ...] = (-3.0, 0.0, 1.0, 3.0, 6.0, 12.0)) -> Nichols:
    """Nichols data of a SISO loop, phase unwrapped, starting in (-315, 45] deg.

    Parameters
    ----------
    sys : control.TransferFunction, control.StateSpace or float
        The SISO loop transfer function ``L``.
    omega : numpy.ndarray, optional
        Frequencies [rad/s] (default: the adaptive grid of :func:`bode`).
    m_db : tuple of float
        Closed-loop magnitudes ``|L/(1+L)|`` [dB] of the M contours drawn.

    Returns
    -------
    Nichols
        Open-loop phase [deg] and gain [dB] against omega, and the M contours.
    """
    b = bode(sys, omega, wrap="unwrap")
    contours = tuple((float(m), *m_contour(m)) for m in m_db)
    return Nichols(omega=b.omega, phase_deg=b.phase_deg, gain_db=b.mag_db, m_contours=contours)
