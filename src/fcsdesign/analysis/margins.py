"""Stability margins of a SISO loop transfer function ``L`` (negative feedback ``u = -y``).

Reports *every* gain crossover (``|L(j omega)| = 1``) with its phase margin normalised to
(-180, 180] deg, *every* phase crossover (``L(j omega)`` on the negative real axis) with its
gain margin in dB (positive: the loop gain may increase by that much; negative: it may
decrease), the worst of each, the delay margin, disk margins (Seiler, Packard & Gahinet, "An
Introduction to Disk Margins", IEEE Control Systems Magazine 40(5), 2020: balanced sigma = 0,
S-based sigma = 1 and T-based sigma = -1), and the closed-loop stability verdict twice: from
the closed-loop eigenvalues and, independently, from the Nyquist encirclement count with the
open-loop right-half-plane pole count.  A disagreement is reported, never hidden.

For a stable closed loop, ``k L`` stays stable for ``k`` between the nearest phase
crossovers either side of 1 (the point -1/k walks along the negative real axis), so the worst
increasing-gain margin is the smallest positive ``gm_db`` and the worst decreasing-gain
margin the negative one closest to 0 dB.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from functools import cached_property

import numpy as np
import scipy.optimize

from fcsdesign import display
from fcsdesign.analysis.frequency import (
    AXIS_TOL,
    SisoSS,
    as_siso,
    contour,
    evaluate,
    frequency_grid,
    nyquist_count,
)
from fcsdesign.errors import DesignError
from fcsdesign.jsonnum import json_number


@dataclass(frozen=True)
class GainCrossover:
    """``|L(j omega)| = 1`` at ``omega`` [rad/s]; ``pm_deg`` in (-180, 180]."""

    omega: float
    pm_deg: float
    delay_margin: float  # s; phase lag that, added at omega, puts L on -1

    def to_dict(self) -> dict:
        return {"omega": json_number(self.omega), "pm_deg": json_number(self.pm_deg),
                "delay_margin": json_number(self.delay_margin)}


@dataclass(frozen=True)
class PhaseCrossover:
    """``L(j omega)`` real and negative at ``omega`` [rad/s] (``inf`` allowed).

    ``gm_db = -20 log10 |L|``; ``kind`` is ``"increasing"`` (gm_db > 0) or ``"decreasing"``.
    """

    omega: float
    gm_db: float
    kind: str

    def to_dict(self) -> dict:
        return {"omega": json_number(self.omega), "gm_db": json_number(self.gm_db),
                "kind": self.kind}


@dataclass(frozen=True)
class DiskMargin:
    """Disk margin of skew ``sigma``: ``alpha`` and the gain/phase variations it guarantees.

    The loop tolerates simultaneous gain and phase variations ``f`` in the disk
    ``(1 + (1-sigma)/2 d)/(1 - (1+sigma)/2 d), |d| <= alpha`` (Seiler et al. 2020, eq. 8);
    ``gm_low_db``/``gm_high_db`` are its real-axis ends, ``gm_db`` the smaller in magnitude
    (python-control's ``disk_margins`` convention) and ``pm_deg`` its phase half-width.
    """

    sigma: float
    alpha: float
    omega: float | None
    gm_db: float
    gm_low_db: float
    gm_high_db: float
    pm_deg: float

    def to_dict(self) -> dict:
        return {k: json_number(getattr(self, k)) for k in
                ("sigma", "alpha", "omega", "gm_db", "gm_low_db", "gm_high_db", "pm_deg")}


def disk_from_alpha(alpha: float, sigma: float, omega: float | None = None) -> DiskMargin:
    """Gain and phase variations guaranteed by disk margin ``alpha`` of skew ``sigma``."""
    a = max(float(alpha), 0.0)
    den_max = 1 - 0.5 * a * (1 + sigma)
    g_min = (1 - 0.5 * a * (1 - sigma)) / (1 + 0.5 * a * (1 + sigma))
    g_max = math.inf if den_max <= 0 else (1 + 0.5 * a * (1 - sigma)) / den_max
    lo = -math.inf if g_min <= 0 else 20 * math.log10(g_min)
    hi = 20 * math.log10(g_max) if math.isfinite(g_max) else math.inf
    gm = min(-lo, hi)
    # PM = acos((1 + g1 g2)/(g1 + g2)) from the disk's real-axis ends g1, g2 (Seiler et al.
    # 2020, eq. 14), with the raw ends (g2 < 0 when the disk is the outside of a circle, g2 =
    # inf when it is a half plane: then the ratio tends to g1), clamped to [0, 180] deg.
    if a == 0.0:
        pm = 0.0
    else:
        if den_max == 0.0:
            c = g_min
        else:
            g2 = (1 + 0.5 * a * (1 - sigma)) / den_max
            c = (1 + g_min * g2) / (g_min + g2) if g_min + g2 != 0 else -1.0
        pm = math.degrees(math.acos(min(1.0, max(-1.0, c))))
    return DiskMargin(sigma=float(sigma), alpha=a, omega=omega, gm_db=gm, gm_low_db=lo,
                      gm_high_db=hi, pm_deg=pm)


@dataclass(frozen=True)
class Verdict:
    """Closed-loop stability verdict from one method: ``"stable"|"unstable"|"marginal"``."""

    method: str
    verdict: str
    detail: str

    def to_dict(self) -> dict:
        return {"method": self.method, "verdict": self.verdict, "detail": self.detail}


@dataclass(frozen=True)
class LoopMargins:
    """All margins of one loop and its closed-loop stability verdict (see module docstring).

    Convention: ``L`` is the loop transfer of negative feedback ``u = -y`` (the critical point
    is -1). Margins of an unstable closed loop describe how far it is from *becoming* stable
    and are flagged by ``stable = False``. ``gm_min_db`` (both ways) and ``pm_abs_deg`` are
    what MIL-F-9490D §3.1.3.6 (6 dB, 45 deg) is judged on.

    Parameters
    ----------
    gain_crossovers : tuple of GainCrossover
        Every ``|L(j omega)| = 1``: omega [rad/s], phase margin in (-180, 180] deg, delay
        margin [s].
    phase_crossovers : tuple of PhaseCrossover
        Every crossing of the negative real axis: omega [rad/s], gain margin [dB] (> 0: the
        gain may increase by that much; < 0: it may decrease).
    gm_db : float
        Worst increasing-gain margin [dB] (``inf`` when the gain may grow without limit).
    gm_omega : float or None
        Its frequency [rad/s].
    gm_low_db : float
        Worst decreasing-gain margin [dB], <= 0 (``-inf`` when the gain may shrink to 0).
    gm_low_omega : float or None
        Its frequency [rad/s].
    pm_deg : float
        Phase margin of smallest magnitude [deg] (``inf`` with no gain crossover).
    pm_omega : float or None
        Its gain-crossover frequency [rad/s].
    delay_margin : float
        Smallest pure time delay that destabilises [s] (``inf`` with no gain crossover).
    eigenvalue_verdict, nyquist_verdict : Verdict
        Closed-loop stability from the eigenvalues of ``A - B C/(1 + D)`` and, independently,
        from the Nyquist encirclement count ``Z = P + N``.
    closed_loop_poles : tuple of complex
        Closed-loop eigenvalues [1/s].
    open_loop_rhp_poles : int
        P, the open-loop poles with Re > 0.
    name : str
        The loop-break signal (``delta_e_cmd`` ...), or "".
    notes : tuple of str
        Disagreements and caveats, in words.

    Attributes
    ----------
    disk, disk_s, disk_t : DiskMargin
        Balanced (sigma = 0), S-based (sigma = 1) and T-based (sigma = -1) disk margins (Seiler,
        Packard & Gahinet 2020, eqs. 8-14): alpha and the simultaneous gain [dB] and phase
        [deg] variations they guarantee.
        Computed on first use.
    """

    gain_crossovers: tuple[GainCrossover, ...]
    phase_crossovers: tuple[PhaseCrossover, ...]
    gm_db: float
    gm_omega: float | None
    gm_low_db: float
    gm_low_omega: float | None
    pm_deg: float
    pm_omega: float | None
    delay_margin: float
    eigenvalue_verdict: Verdict
    nyquist_verdict: Verdict
    closed_loop_poles: tuple[complex, ...]
    open_loop_rhp_poles: int
    name: str = ""
    notes: tuple[str, ...] = field(default=())
    #: (loop, imaginary-axis frequencies) the disk margins are computed from, on first use
    _disk_basis: tuple[SisoSS, np.ndarray] | None = field(default=None, repr=False,
                                                          compare=False)

    def _disk_of(self, sigma: float) -> DiskMargin:
        if self._disk_basis is None:
            return disk_from_alpha(0.0, sigma)
        sys, axis_w = self._disk_basis
        return _disk(sys, axis_w, sigma, self.stable)

    @cached_property
    def disk(self) -> DiskMargin:
        """Balanced disk margin (skew 0; Seiler et al. 2020), computed on first use."""
        return self._disk_of(0.0)

    @cached_property
    def disk_s(self) -> DiskMargin:
        """S-based disk margin (skew 1)."""
        return self._disk_of(1.0)

    @cached_property
    def disk_t(self) -> DiskMargin:
        """T-based disk margin (skew -1)."""
        return self._disk_of(-1.0)

    @property
    def agree(self) -> bool:
        return self.eigenvalue_verdict.verdict == self.nyquist_verdict.verdict

    @property
    def stable(self) -> bool:
        return self.eigenvalue_verdict.verdict == "stable"

    @property
    def verdict(self) -> str:
        if not self.agree:
            return "disagreement"
        return self.eigenvalue_verdict.verdict

    @property
    def gm_min_db(self) -> float:
        """The gain margin both ways [dB]: the smaller of the increasing-gain margin and the
        size of the decreasing-gain one (``min(gm_db, -gm_low_db)``; inf when neither side
        has a phase crossover). MIL-F-9490D §3.1.3.6 asks for the margin in both directions."""
        return min(self.gm_db, -self.gm_low_db)

    @property
    def pm_abs_deg(self) -> float:
        """|PM| [deg]: the phase change to instability either way. A stable loop whose worst
        crossover lies past −1 the other way (a lightly damped resonance) reports a signed
        PM of −65°; its margin is 65°."""
        return abs(self.pm_deg)

    def to_dict(self) -> dict:
        return {
            "name": self.name,
            "verdict": self.verdict,
            "stable": self.stable,
            "gain_crossovers": [g.to_dict() for g in self.gain_crossovers],
            "phase_crossovers": [p.to_dict() for p in self.phase_crossovers],
            "gm_db": json_number(self.gm_db), "gm_omega": json_number(self.gm_omega),
            "gm_low_db": json_number(self.gm_low_db),
            "gm_low_omega": json_number(self.gm_low_omega),
            "pm_deg": json_number(self.pm_deg), "pm_omega": json_number(self.pm_omega),
            "delay_margin": json_number(self.delay_margin),
            "disk": self.disk.to_dict(), "disk_s": self.disk_s.to_dict(),
            "disk_t": self.disk_t.to_dict(),
            "eigenvalue_verdict": self.eigenvalue_verdict.to_dict(),
            "nyquist_verdict": self.nyquist_verdict.to_dict(),
            "closed_loop_poles": [[float(p.real), float(p.imag)] for p in self.closed_loop_poles],
            "open_loop_rhp_poles": self.open_loop_rhp_poles,
            "notes": list(self.notes),
        }

    def __str__(self) -> str:
        def f(x: float, unit: str) -> str:
            return "inf" if math.isinf(x) and x > 0 else ("-inf" if math.isinf(x) else
                                                          f"{x:.2f} {unit}")

        head = f"Loop margins{' ' + self.name if self.name else ''}: closed loop {self.verdict}"
        if not self.agree:
            head += (f" (eigenvalues: {self.eigenvalue_verdict.verdict}, "
                     f"Nyquist: {self.nyquist_verdict.verdict})")
        lines = [head]
        for g in self.gain_crossovers:
            lines.append(f"  gain crossover  {g.omega:9.4g} rad/s  PM {g.pm_deg:8.2f} deg  "
                         f"delay margin {f(g.delay_margin, 's')}")
        for p in self.phase_crossovers:
            lines.append(f"  phase crossover {p.omega:9.4g} rad/s  GM {p.gm_db:8.2f} dB ({p.kind})")
        lines.append(f"  worst: GM +{f(self.gm_db, 'dB')} / {f(self.gm_low_db, 'dB')}, "
                     f"PM {f(self.pm_deg, 'deg')}, delay {f(self.delay_margin, 's')}")
        d = self.disk
        at = "" if d.omega is None else f" at {d.omega:.4g} rad/s"
        lines.append(f"  disk (balanced): alpha {d.alpha:.4f}, GM +-{f(abs(d.gm_db), 'dB')}, "
                     f"PM +-{f(d.pm_deg, 'deg')}{at}")
        lines.extend(f"  note: {n}" for n in self.notes)
        return "\n".join(lines)

    def _repr_html_(self) -> str:  # Jupyter's rich display (fcsdesign.display)
        return display.loop_margins_html(self)


# --------------------------------------------------------------------------- computation


def closed_loop_matrix(L: SisoSS) -> np.ndarray:
    """``A - B (1 + D)^-1 C``: the state matrix of ``L`` under ``u = -y`` feedback."""
    if abs(1.0 + L.D) < 1e-12:
        raise DesignError(f"loop: received D = {L.D!r}; 1 + D = 0 makes u = -y ill-posed")
    return L.A - L.B @ L.C / (1.0 + L.D)


def eigen_verdict(L: SisoSS) -> tuple[Verdict, np.ndarray]:
    """Closed-loop verdict from the eigenvalues of :func:`closed_loop_matrix`."""
    Acl = closed_loop_matrix(L)
    lam = np.linalg.eigvals(Acl) if L.n else np.zeros(0, complex)
    tol = AXIS_TOL * np.maximum(1.0, np.abs(lam))
    n_rhp = int(np.sum(lam.real > tol))
    n_axis = int(np.sum(np.abs(lam.real) <= tol))
    mx = float(lam.real.max()) if lam.size else -math.inf
    if n_rhp:
        v = Verdict("eigenvalues", "unstable", f"{n_rhp} closed-loop poles with Re > 0 "
                    f"(max Re {mx:.4g} 1/s)")
    elif n_axis:
        v = Verdict("eigenvalues", "marginal", f"{n_axis} closed-loop poles on the imaginary axis")
    else:
        v = Verdict("eigenvalues", "stable", f"all {lam.size} closed-loop poles in Re < 0 "
                    f"(max Re {mx:.4g} 1/s)")
    return v, lam


def _roots(fun, w: np.ndarray, f: np.ndarray) -> list[float]:
    out = []
    for i in np.flatnonzero(f[:-1] * f[1:] < 0):
        try:
            out.append(scipy.optimize.brentq(fun, w[i], w[i + 1], xtol=1e-14, rtol=1e-15))
        except ValueError:
            continue
    out.extend(float(x) for x in w[1:-1][f[1:-1] == 0])
    return sorted(out)


def _crossovers(L: SisoSS, pieces) -> tuple[list[GainCrossover], list[PhaseCrossover]]:
    gcs: list[GainCrossover] = []
    pcs: list[PhaseCrossover] = []
    for kind, s, v in pieces:
        if kind != "axis" or s.size < 2:
            continue
        w = s.imag
        with np.errstate(divide="ignore"):
            lm = np.log(np.abs(v))

        def logmag(x: float) -> float:
            return float(np.log(abs(evaluate(L, 1j * x)[0])))

        def imag(x: float) -> float:
            return float(evaluate(L, 1j * x)[0].imag)

        for wc in _roots(logmag, w, lm):
            ph = math.degrees(np.angle(evaluate(L, 1j * wc)[0]))
            pm = 180.0 + ph
            pm = pm - 360.0 if pm > 180.0 else pm
            lag = math.radians(pm) if pm > 0 else math.radians(pm) + 2 * math.pi
            gcs.append(GainCrossover(omega=wc, pm_deg=pm,
                                     delay_margin=math.inf if wc == 0 else lag / wc))
        for wp in _roots(imag, w, v.imag):
            val = evaluate(L, 1j * wp)[0]
            if val.real < 0 and abs(val.imag) <= 1e-6 * abs(val):
                gm = -20 * math.log10(abs(val))
                pcs.append(PhaseCrossover(wp, gm, "increasing" if gm > 0 else "decreasing"))
    # end points: omega = 0 (if L(0) is finite) and omega = infinity (L = D)
    first = pieces[0]
    if first[0] == "axis" and first[1][0] == 0:
        l0 = first[2][0].real
        # |L(0)| at round-off level means a zero at the origin, not a phase crossover
        if l0 < 0 and abs(l0) > 1e-10 * max(1.0, float(np.abs(first[2]).max())):
            gm = -20 * math.log10(-l0)
            pcs.insert(0, PhaseCrossover(0.0, gm, "increasing" if gm > 0 else "decreasing"))
    if L.D < 0:
        gm = -20 * math.log10(-L.D)
        pcs.append(PhaseCrossover(math.inf, gm, "increasing" if gm > 0 else "decreasing"))
    return gcs, pcs


def _disk(L: SisoSS, w: np.ndarray, sigma: float, stable: bool) -> DiskMargin:
    """Disk margin ``alpha = 1 / max |S + (sigma - 1)/2|`` (Seiler et al. 2020, eq. 13)."""
    if not stable:
        return disk_from_alpha(0.0, sigma)

    def g(x):
        Lx = evaluate(L, 1j * np.atleast_1d(x))
        with np.errstate(all="ignore"):
            S = np.where(np.isfinite(Lx), 1.0 / (1.0 + Lx), 0.0)  # S = 0 at a pole of L
        return np.abs(S + (sigma - 1) / 2)

    ww = np.unique(np.concatenate([[0.0], w]))  # sorted, no repeated point: a real bracket
    ww = ww[np.concatenate([[True], np.diff(ww) > 1e-9 * ww[1:]])]  # nor a near-repeat
    vals = g(ww)
    i = int(np.argmax(vals))
    peak, wpk = float(vals[i]), float(ww[i])
    # refine the three highest sampled local maxima (two close resonances can put the true
    # peak beside the highest sample's bracket), each between its neighbours
    inner = np.flatnonzero((vals[1:-1] >= vals[:-2]) & (vals[1:-1] >= vals[2:])) + 1
    for j in inner[np.argsort(vals[inner])[::-1][:3]]:
        r = scipy.optimize.minimize_scalar(lambda x: -g(x)[0], bracket=None,
                                           bounds=(ww[j - 1], ww[j + 1]), method="bounded",
                                           options={"xatol": 1e-10 * max(1.0, ww[j])})
        if -r.fun > peak:
            peak, wpk = float(-r.fun), float(r.x)
    sinf = abs(1.0 / (1.0 + L.D) + (sigma - 1) / 2)
    if sinf > peak:
        peak, wpk = sinf, math.inf
    alpha = math.inf if peak == 0 else 1.0 / peak
    return disk_from_alpha(alpha, sigma, wpk)


def margins(L: object, name: str = "") -> LoopMargins:
    """Every gain and phase crossover, worst margins, disk margins and the stability verdict.

    Parameters
    ----------
    L : control.TransferFunction, control.StateSpace or float
        The SISO loop transfer function of the loop closed by ``u = -y`` (negative feedback;
        the sign of a positive-feedback loop belongs in ``L``). For a loop of an architecture,
        :func:`break_loop` gives it.
    name : str
        The loop's name, carried into the result (e.g. the loop-break signal).

    Returns
    -------
    LoopMargins
        Every crossover, the worst gain [dB], phase [deg] and delay [s] margins, disk margins
        and two independent closed-loop stability verdicts.

    Raises
    ------
    DesignError
        For a MIMO, improper, discrete-time or ill-posed (``1 + L(inf) = 0``) loop.

    Examples
    --------
    >>> import control as ct
    >>> import fcsdesign
    >>> m = fcsdesign.margins(ct.tf([4.0], [1.0, 2.0, 1.0]) * ct.tf([1.0], [0.1, 1.0]))
    >>> m.stable, round(m.pm_deg, 1)
    (True, 50.7)
    """
    sys = as_siso(L, what=f"margins({name or 'L'})")
    ev, lam = eigen_verdict(sys)
    w = frequency_grid(sys, extra=lam)
    pieces = contour(sys, w)
    cnt = nyquist_count(sys, pieces)
    notes: list[str] = []
    if not cnt.reliable:
        nv = Verdict("nyquist", "marginal",
                     f"P = {cnt.P}, winding {cnt.winding:.3f} not an integer or the contour "
                     f"passes within {cnt.min_distance:.2e} of -1")
    else:
        nv = Verdict("nyquist", "stable" if cnt.Z == 0 else "unstable",
                     f"P = {cnt.P} open-loop RHP poles, N = {cnt.N} clockwise encirclements "
                     f"of -1, Z = {cnt.Z}")
    if ev.verdict != nv.verdict:
        notes.append(f"verdicts disagree: eigenvalues say {ev.verdict} ({ev.detail}); "
                     f"Nyquist says {nv.verdict} ({nv.detail})")
    gcs, pcs = _crossovers(sys, pieces)
    up = [p for p in pcs if p.gm_db > 0]
    down = [p for p in pcs if p.gm_db <= 0]
    gmu = min(up, key=lambda p: p.gm_db) if up else None
    gmd = max(down, key=lambda p: p.gm_db) if down else None
    worst_pm = min(gcs, key=lambda g: abs(g.pm_deg)) if gcs else None
    delay = min((g.delay_margin for g in gcs), default=math.inf)
    stable = ev.verdict == "stable"
    if not stable:
        notes.append("closed loop not stable: margins give the distance to the stability "
                     "boundary crossed, not robustness")
    axis_w = np.concatenate([pc[1].imag for pc in pieces if pc[0] == "axis"])
    return LoopMargins(
        gain_crossovers=tuple(gcs), phase_crossovers=tuple(pcs),
        gm_db=gmu.gm_db if gmu else math.inf, gm_omega=gmu.omega if gmu else None,
        gm_low_db=gmd.gm_db if gmd else -math.inf, gm_low_omega=gmd.omega if gmd else None,
        pm_deg=worst_pm.pm_deg if worst_pm else math.inf,
        pm_omega=worst_pm.omega if worst_pm else None,
        delay_margin=delay,
        eigenvalue_verdict=ev, nyquist_verdict=nv,
        closed_loop_poles=tuple(complex(x) for x in lam),
        open_loop_rhp_poles=cnt.P, name=name, notes=tuple(notes), _disk_basis=(sys, axis_w),
    )
