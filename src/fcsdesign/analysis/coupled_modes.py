"""Modes of a coupled (9-state) plant: names by participation, and how coupled each one is.

The eigen-analysis and classical naming are :func:`fcsdesign.analysis.modes.modes`
(participation factors p_ki = |v_ki w_ik|, Pérez-Arriaga, Verghese & Schweppe 1982). For each
mode this adds the share of its participation in the longitudinal states (u, w, q, θ) and in
the lateral states (v, p, r, φ), and the coupling measure

    κ = 2 min(P_lon, P_lat) / (P_lon + P_lat)  ∈ [0, 1],

0 for a mode confined to one set (an airplane whose motions split), 1 for an even mix (a
helicopter's hover modes, or an airplane in a steep turn). A mode with κ < 0.2 is
``longitudinal`` or ``lateral``, else ``coupled``; one carried by ψ alone is ``heading``.
"""

from __future__ import annotations

from dataclasses import dataclass

import control as ct
import numpy as np

from fcsdesign.analysis.modes import Mode, ModeTable, modes

LONGITUDINAL_SET = ("u", "w", "alpha", "q", "theta")
LATERAL_SET = ("v", "beta", "p", "r", "phi")
COUPLED_BELOW = 0.2


def _fmt_complex(e: complex) -> str:
    if abs(e.imag) < 1e-9:
        return f"{e.real:.6g}"
    return f"{e.real:.6g} {'+' if e.imag > 0 else '-'} {abs(e.imag):.6g}i"


@dataclass(frozen=True)
class CoupledMode:
    """One mode of a coupled plant with its longitudinal/lateral participation."""

    mode: Mode
    longitudinal: float
    lateral: float
    heading: float
    coupling: float
    kind: str  # "longitudinal" | "lateral" | "coupled" | "heading" | "other"

    @property
    def name(self) -> str:
        return self.mode.name

    def to_dict(self) -> dict:
        out = self.mode.to_dict()
        out.update(longitudinal_participation=self.longitudinal,
                   lateral_participation=self.lateral, heading_participation=self.heading,
                   coupling=self.coupling, kind=self.kind)
        return out


@dataclass(frozen=True)
class CoupledModeTable:
    """The modes of a coupled plant (the :class:`ModeTable`) with coupling measures.

    Parameters
    ----------
    table : ModeTable
        The plain modal analysis (:func:`fcsdesign.modes`).
    modes : tuple of CoupledMode
        Each mode with its longitudinal, lateral and heading participation (sums of the
        normalised participation factors of u, w, q, theta; v, p, r, phi; psi) and its
        coupling kappa = 2 min(P_lon, P_lat) / (P_lon + P_lat), 0 for a pure motion and 1 for
        an even split.
    """

    table: ModeTable
    modes: tuple[CoupledMode, ...]

    @property
    def eigenvalues(self) -> tuple[complex, ...]:
        return self.table.eigenvalues

    def get(self, name: str) -> CoupledMode | None:
        return next((m for m in self.modes if m.name == name), None)

    @property
    def max_coupling(self) -> float:
        """The largest κ over the modes (0 for an airplane whose motions split)."""
        return max((m.coupling for m in self.modes if m.kind != "heading"), default=0.0)

    def to_dict(self) -> dict:
        return {"eigenvalues": [[float(e.real), float(e.imag)] for e in self.eigenvalues],
                "max_coupling": self.max_coupling, "modes": [m.to_dict() for m in self.modes]}

    def __str__(self) -> str:
        head = (f"{'mode':14s}{'kind':>13s}{'eigenvalue(s)':>30s}{'wn rad/s':>10s}{'zeta':>8s}"
                f"{'P_lon':>7s}{'P_lat':>7s}{'kappa':>7s}")
        rows = [head, "-" * len(head)]
        for cm in self.modes:
            m = cm.mode
            ev = _fmt_complex(m.eigenvalues[0])
            if len(m.eigenvalues) == 2 and abs(m.eigenvalues[0].imag) > 1e-9:
                ev = ev.replace("+", "±", 1)
            elif len(m.eigenvalues) == 2:
                ev += ", " + _fmt_complex(m.eigenvalues[1])
            wn = "" if m.omega_n is None else f"{m.omega_n:.4g}"
            z = "" if m.zeta is None else f"{m.zeta:.3f}"
            rows.append(f"{m.name:14s}{cm.kind:>13s}{ev:>30s}{wn:>10s}{z:>8s}"
                        f"{cm.longitudinal:7.2f}{cm.lateral:7.2f}{cm.coupling:7.2f}")
        rows.append(f"largest coupling kappa = {self.max_coupling:.3g}")
        return "\n".join(rows)


def coupled_modes(sys: ct.StateSpace) -> CoupledModeTable:
    """Modal analysis of a coupled plant (any named StateSpace with airframe states).

    Parameters
    ----------
    sys : control.StateSpace
        A coupled plant (:func:`fcsdesign.coupled`) or any named system with airframe states.

    Returns
    -------
    CoupledModeTable
        The modes, each classed longitudinal, lateral, coupled (kappa at least
        ``COUPLED_BELOW``), heading or other.
    """
    table = modes(sys)
    out = []
    for m in table.modes:
        part = m.participation
        lon = sum(part.get(s, 0.0) for s in LONGITUDINAL_SET)
        lat = sum(part.get(s, 0.0) for s in LATERAL_SET)
        psi = part.get("psi", 0.0)
        tot = lon + lat
        kappa = 0.0 if tot <= 0 else 2.0 * min(lon, lat) / tot
        if psi > 0.5:
            kind = "heading"
        elif tot < 0.5:
            kind = "other"
        elif kappa >= COUPLED_BELOW:
            kind = "coupled"
        else:
            kind = "longitudinal" if lon > lat else "lateral"
        out.append(CoupledMode(m, float(lon), float(lat), float(psi), float(kappa), kind))
    return CoupledModeTable(table, tuple(out))


def matched_eigenvalue_error(a, b) -> float:
    """max |λ_a − nearest λ_b| over a (eigenvalue sets compared without ordering)."""
    b = np.asarray(b, complex)
    return max((float(np.min(np.abs(b - x))) for x in np.asarray(a, complex)), default=0.0)
