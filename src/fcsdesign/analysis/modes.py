"""Modal analysis: eigenvalues, eigenvectors and identification of the classical modes.

Modes are identified from the participation factors p_ki = |v_ki w_ik| of the airframe
states (right eigenvector v, left eigenvector w; Pérez-Arriaga, Verghese & Schweppe, IEEE
Trans. PAS-101, 1982), not by sorting frequencies, so extra states (actuators, filters,
integrators) do not confuse the identification. Participation factors do not depend on the
units of the states. The modes of one axis are assigned together (the assignment with the
largest total participation of each mode's states), and a closed loop's modes by continuity
with the open loop's as the loop gain grows from 0 (:mod:`fcsdesign.analysis.continuation`),
so a root keeps its name when it moves past another, and the rank of the real roots names
nothing.

Modal parameters for λ = n ± iω (Etkin & Reid 1996 §6.2):
ω_n = |λ|, ζ = −n/ω_n, T = 2π/ω, t_half = ln 2/|n| (n < 0), t_double = ln 2/n (n > 0),
N_half = t_half/T. An overdamped pair of real roots is reported as an equivalent second-order
mode with ω_n = √(λ1 λ2) and ζ = −(λ1 + λ2)/(2 ω_n).
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any

import numpy as np

from fcsdesign import display, plotters
from fcsdesign.analysis.mode_identification import (
    MODE_ORDER,
    continuity_labels,
    from_labels,
    identify,
    participation,
    scores,
    units_of,
)
from fcsdesign.conventions import airframe_states
from fcsdesign.errors import DesignError

if TYPE_CHECKING:
    import control as ct

LN2 = math.log(2.0)
_LONG = {"u", "w", "alpha", "q", "theta"}
_LAT = {"v", "beta", "p", "r", "phi"}
_IMAG_TOL = 1e-9


@dataclass(frozen=True)
class Mode:
    """One mode: its eigenvalue(s) and modal parameters (SI; None where undefined).

    For lambda = n +/- i omega (Etkin & Reid 1996 §6.2): ``omega_n = |lambda|``,
    ``zeta = -n/omega_n``, ``period = 2 pi/omega``, ``t_half = ln 2/|n|`` (n < 0),
    ``t_double = ln 2/n`` (n > 0), ``n_half = t_half/period``.

    Parameters
    ----------
    name : str
        ``phugoid``, ``short_period``, ``roll``, ``spiral``, ``dutch_roll``, ``roll_spiral``
        or ``other``.
    eigenvalues : tuple of complex
        One real root, or a pair (the upper-half-plane root first) [1/s].
    omega_n : float or None
        Undamped natural frequency [rad/s] (pairs only).
    zeta : float or None
        Damping ratio [-] (negative for a divergent oscillation).
    period : float or None
        Damped period T [s] (complex pairs only).
    t_half : float or None
        Time to half amplitude [s] (stable modes).
    t_double : float or None
        Time to double amplitude [s] (unstable modes).
    n_half : float or None
        Cycles to half amplitude N_half [-].
    time_constant : float or None
        Time constant tau = -1/lambda [s] of a stable real root (roll subsidence, spiral).
    eigenvector : dict of str to complex
        Right eigenvector by state name, normalised to theta (longitudinal) or phi (lateral).
    participation : dict of str to float
        Participation factor of each state (sums to 1; Pérez-Arriaga et al. 1982).
    flags : tuple of str
        Remarks such as ``overdamped``, ``roll_spiral_coupled``, ``oscillatory_roll``.
    """

    name: str
    eigenvalues: tuple[complex, ...]
    omega_n: float | None
    zeta: float | None
    period: float | None
    t_half: float | None
    t_double: float | None
    n_half: float | None
    time_constant: float | None
    eigenvector: dict[str, complex] = field(default_factory=dict)
    participation: dict[str, float] = field(default_factory=dict)
    flags: tuple[str, ...] = ()

    @property
    def stable(self) -> bool:
        """All eigenvalues strictly in the left half plane."""
        return all(ev.real < 0 for ev in self.eigenvalues)

    def to_dict(self) -> dict:
        """JSON-safe dict (the ``fcsdesign modes --json`` mode schema)."""
        return {
            "name": self.name,
            "eigenvalues": [[float(e.real), float(e.imag)] for e in self.eigenvalues],
            "omega_n": self.omega_n,
            "zeta": self.zeta,
            "period_s": self.period,
            "t_half_s": self.t_half,
            "t_double_s": self.t_double,
            "n_half": self.n_half,
            "time_constant_s": self.time_constant,
            "flags": list(self.flags),
        }

    def __str__(self) -> str:
        ev = ", ".join(_fmt_complex(e) for e in self.eigenvalues)
        parts = [f"{self.name}: {ev}"]
        for label, val, unit in (("wn", self.omega_n, " rad/s"), ("zeta", self.zeta, ""),
                                 ("T", self.period, " s"), ("t_half", self.t_half, " s"),
                                 ("t_double", self.t_double, " s"), ("N_half", self.n_half, ""),
                                 ("tau", self.time_constant, " s")):
            if val is not None:
                parts.append(f"{label} = {val:.4g}{unit}")
        if self.flags:
            parts.append("[" + ", ".join(self.flags) + "]")
        return "; ".join(parts)


def _fmt_complex(e: complex) -> str:
    if abs(e.imag) < _IMAG_TOL:
        return f"{e.real:.6g}"
    return f"{e.real:.6g} {'+' if e.imag > 0 else '-'} {abs(e.imag):.6g}i"


@dataclass(frozen=True)
class ModeTable:
    """The modes of one system: identified modes by name, the rest in ``other``.

    The classical modes are attributes (``table.phugoid``, ``table.short_period``,
    ``table.roll``, ``table.spiral``, ``table.dutch_roll``, ``table.roll_spiral``; None when
    absent); ``str(table)`` is the terminal table and, in Jupyter, the table displays as HTML
    with units.

    Parameters
    ----------
    modes : tuple of Mode
        Every mode, identified ones first.
    eigenvalues : tuple of complex
        All eigenvalues [1/s], sorted by real part.
    states : tuple of str
        The state names of the system analysed.
    """

    modes: tuple[Mode, ...]
    eigenvalues: tuple[complex, ...]
    states: tuple[str, ...]

    def _get(self, name: str) -> Mode | None:
        return next((m for m in self.modes if m.name == name), None)

    phugoid = property(lambda self: self._get("phugoid"))
    short_period = property(lambda self: self._get("short_period"))
    roll = property(lambda self: self._get("roll"))
    spiral = property(lambda self: self._get("spiral"))
    dutch_roll = property(lambda self: self._get("dutch_roll"))
    roll_spiral = property(lambda self: self._get("roll_spiral"))

    @property
    def other(self) -> tuple[Mode, ...]:
        """Modes not identified as a classical airframe mode."""
        return tuple(m for m in self.modes if m.name == "other")

    @property
    def all(self) -> tuple[Mode, ...]:
        """Every mode, identified ones first."""
        return self.modes

    @property
    def stable(self) -> bool:
        """All eigenvalues strictly in the left half plane."""
        return all(e.real < 0 for e in self.eigenvalues)

    def to_dict(self) -> dict:
        """JSON-safe dict: eigenvalues as [re, im] pairs and the mode list."""
        return {
            "eigenvalues": [[float(e.real), float(e.imag)] for e in self.eigenvalues],
            "modes": [m.to_dict() for m in self.modes],
        }

    def eigenvector_table(self) -> str:
        """Magnitude and phase (deg) of each mode's eigenvector, normalised to θ or φ."""
        lines = []
        for m in self.modes:
            if not m.eigenvector:
                continue
            cells = ", ".join(f"{s}: {abs(v):.4g}∠{math.degrees(np.angle(v)):.1f}°"
                              for s, v in m.eigenvector.items())
            lines.append(f"{m.name:13s} {cells}")
        return "\n".join(lines)

    def __str__(self) -> str:
        head = f"{'mode':14s}{'eigenvalue(s)':>30s}{'wn rad/s':>10s}{'zeta':>9s}{'T s':>9s}" \
               f"{'t1/2 s':>9s}{'t2 s':>9s}{'N1/2':>7s}"
        rows = [head, "-" * len(head)]
        for m in self.modes:
            ev = _fmt_complex(m.eigenvalues[0])
            if len(m.eigenvalues) == 2 and abs(m.eigenvalues[0].imag) < _IMAG_TOL:
                ev += ", " + _fmt_complex(m.eigenvalues[1])
            elif len(m.eigenvalues) == 2:
                ev = ev.replace("+", "±", 1)
            name = m.name + ("*" if m.flags else "")
            rows.append(f"{name:14s}{ev:>30s}" + "".join(
                f"{'' if v is None else f'{v:.4g}':>{w}s}" for v, w in (
                    (m.omega_n, 10), (m.zeta, 9), (m.period, 9), (m.t_half, 9),
                    (m.t_double, 9), (m.n_half, 7))))
        flagged = [f"* {m.name}: {', '.join(m.flags)}" for m in self.modes if m.flags]
        return "\n".join(rows + flagged)

    def _repr_html_(self) -> str:  # Jupyter's rich display (fcsdesign.display)
        return display.mode_table_html(self)

    def plot(self, *args: Any, **kwargs: Any) -> Any:
        """The pole map of the modes, drawn by the plotting layer (:func:`fcsdesign.plotters.plot`).

        Parameters
        ----------
        *args, **kwargs
            Passed to :func:`fcsdesign.plotting.modes.plot_modes` (``title=``).

        Returns
        -------
        matplotlib.figure.Figure
            The s-plane with every mode's eigenvalues, labelled.
        """
        return plotters.plot(self, *args, **kwargs)


def modal_parameters(eigs: tuple[complex, ...]) -> dict:
    """ω_n, ζ, period, t_half, t_double, N_half, time constant of one or two eigenvalues."""
    out = dict(omega_n=None, zeta=None, period=None, t_half=None, t_double=None, n_half=None,
               time_constant=None)
    if len(eigs) == 1:
        lam = eigs[0].real
        if lam != 0.0:
            out["time_constant"] = -1.0 / lam if lam < 0 else None
            out["t_half" if lam < 0 else "t_double"] = LN2 / abs(lam)
        return _finite(out)
    l1, l2 = eigs
    if abs(l1.imag) > _IMAG_TOL:
        n, w = l1.real, abs(l1.imag)
        wn = math.hypot(n, w)
        out.update(omega_n=wn, zeta=-n / wn, period=2 * math.pi / w)
        if n < 0:
            out["t_half"] = LN2 / -n
            out["n_half"] = out["t_half"] / out["period"]
        elif n > 0:
            out["t_double"] = LN2 / n
        return _finite(out)
    a, b = sorted((l1.real, l2.real), key=abs)  # a: slower root
    prod = a * b
    if prod > 0:
        wn = math.sqrt(prod)
        out.update(omega_n=wn, zeta=-(a + b) / (2 * wn))
    if a < 0 and b < 0:
        out["t_half"] = LN2 / -a
    elif max(a, b) > 0:
        out["t_double"] = LN2 / max(a, b)
    return _finite(out)


def _finite(out: dict) -> dict:
    """None for a parameter that overflowed (a root within 1e-308 of zero)."""
    return {k: (v if v is None or math.isfinite(v) else None) for k, v in out.items()}


def modes(sys: ct.StateSpace | np.ndarray, states: list[str] | None = None, *,
          open_loop: ct.StateSpace | None = None,
          labels: Sequence[str | None] | None = None,
          eigen: tuple[np.ndarray, ...] | None = None, vectors: bool = True) -> ModeTable:
    """Eigen-analysis of a plant or closed loop, with the classical modes identified.

    Airframe states are recognised by name (u, w/alpha, q, theta; v/beta, p, r, phi), also
    when ``control.interconnect`` prefixed them (``lateral_v``); any other states (actuators,
    filters, integrators) are allowed. Phugoid, short period, roll, spiral and Dutch roll are
    assigned by participation factors, not by frequency (module docstring); a complex pair
    dominated by p and phi is reported as ``roll_spiral`` (coupled roll-spiral oscillation,
    MIL-F-8785C §3.3.1.4) with the flag ``roll_spiral_coupled``.

    A closed loop (states other than the airframe's) is named by continuity: the modes of the
    airframe block (or of ``open_loop``, the bare airframe, when given: then static feedback is
    undone too) are named by participation, and each root is followed as the coupling grows
    from 0 to the closed loop (:func:`fcsdesign.analysis.continuation.follow_eigenvalues`).
    Where roots of two origins meet (a real roll root and a washout pole become one complex
    pair: ``oscillatory_roll``; roll and spiral: ``roll_spiral``) participation decides.
    A pair of real roots is a mode's ``overdamped`` form when both converge; with a divergent
    root it is flagged ``aperiodic``, ``divergent``. A long-period pair split into a divergence
    and a subsidence (λ1 λ2 < 0: the transonic "tuck", M_u < 0) is no phugoid: its divergent
    root is ``other``, flagged ``speed_divergence``.

    Parameters
    ----------
    sys : control.StateSpace or numpy.ndarray
        A named plant or closed loop, or a state matrix A [1/s].
    states : list of str, optional
        State names when ``sys`` is a matrix (default ``x[0]``, ``x[1]`` ...).
    open_loop : control.StateSpace, optional
        The bare airframe of a closed loop: its modes, named by participation, are followed to
        the closed loop by continuity (static feedback undone too); see above.
    labels : sequence of str or None, optional
        The origin of each eigenvalue (a mode name, None for a controller root), in the order
        of ``eigen`` (or of ``numpy.linalg.eig(A)``), as the continuation would give it: the
        modes are then named from these labels without a continuation of their own (the
        batched evaluation carries them from a reference point,
        :func:`fcsdesign.analysis.batch.naming.follow_labels`).
    eigen : (eigenvalues, right eigenvectors[, participation factors]), optional
        ``numpy.linalg.eig(A)`` when already computed (e.g. in one batched call), and the
        participation factors of those eigenvectors
        (:func:`fcsdesign.analysis.mode_identification.participation`) if known.
    vectors : bool
        Fill each mode's ``eigenvector`` and ``participation`` (False: left empty, for a
        batched evaluation that reads only the eigenvalues, modal parameters and names).

    Returns
    -------
    ModeTable
        The modes with omega_n [rad/s], zeta, period, t_half, t_double [s], N_half.

    Examples
    --------
    >>> import fcsdesign
    >>> from fcsdesign.bundled import aircraft_file
    >>> b747 = fcsdesign.load_aircraft(aircraft_file())
    >>> round(fcsdesign.modes(fcsdesign.lateral(b747)).dutch_roll.zeta, 3)
    0.035
    """
    if hasattr(sys, "A") and hasattr(sys, "state_labels"):  # a named system (no
        # python-control import here: `fcsdesign modes` reads plant data without it)
        A = np.asarray(sys.A, float)
        names = list(sys.state_labels)
    else:
        A = np.atleast_2d(np.asarray(sys, float))
        names = list(states or [f"x[{i}]" for i in range(A.shape[0])])
    if A.size == 0:
        return ModeTable((), (), tuple(names))
    lam, V = np.linalg.eig(A) if eigen is None else (np.asarray(eigen[0]),
                                                      np.asarray(eigen[1]))
    P = participation(V) if eigen is None or len(eigen) < 3 else np.asarray(eigen[2])
    units = units_of(lam)
    index = airframe_states(names)
    score = scores(P, units, index)
    if labels is None:
        labels = continuity_labels(A, names, index, lam, open_loop)
    elif len(labels) != len(lam):
        raise DesignError(f"modes: {len(labels)} labels for {len(lam)} eigenvalues; expected "
                          "one label per eigenvalue")
    if labels is None:
        found = identify(units, score, index, lam)
    else:
        found = from_labels(units, labels, score, lam)
    taken = {u for _, us, _ in found for u in us}
    ref = index.get("theta", index.get("phi"))
    result = [_mode(kind, [i for u in us for i in units[u]], lam, V, P, names, ref, flags,
                    vectors)
              for kind, us, flags in sorted(found, key=lambda f: MODE_ORDER.index(f[0]))]
    for u, idx in enumerate(units):
        if u not in taken:
            part = P[:, idx].mean(axis=1)
            flags = [f"{s}_mode" for s in ("h", "psi") if s in index and part[index[s]] > 0.5]
            if (len(idx) == 1 and lam[idx[0]].real > 0 and {"w", "alpha", "q"} & set(index)
                    and score["phugoid"][u] > 0.5):
                flags.append("speed_divergence")
            result.append(_mode("other", idx, lam, V, P, names, ref, tuple(flags), vectors))
    order = sorted(range(len(lam)), key=lambda i: (lam[i].real, -lam[i].imag))
    return ModeTable(tuple(result), tuple(complex(lam[i]) for i in order), tuple(names))


def _mode(kind, idx, lam, V, P, names, ref, flags, vectors=True) -> Mode:
    eigs = tuple(complex(lam[i]) if abs(lam[i].imag) > _IMAG_TOL else complex(lam[i].real)
                 for i in idx)
    if not vectors:
        return Mode(name=kind, eigenvalues=eigs, **modal_parameters(eigs), flags=tuple(flags))
    vec = V[:, idx[0]]
    if ref is not None and abs(vec[ref]) > 1e-12:
        vec = vec / vec[ref]
    else:
        vec = vec / vec[np.argmax(np.abs(vec))]
    part = P[:, idx].sum(axis=1) / len(idx)  # the mean (as fast for one or two roots)
    return Mode(
        name=kind, eigenvalues=eigs, **modal_parameters(eigs),
        eigenvector=dict(zip(names, vec.tolist(), strict=True)),
        participation=dict(zip(names, part.tolist(), strict=True)),
        flags=tuple(flags),
    )
