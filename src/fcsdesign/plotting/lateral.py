"""Lateral-directional figures: yaw-damper root loci for a τw family, the washout trade,
turn-entry rudder histories and output spectra with and without gust alleviation."""

from __future__ import annotations

import math
from collections.abc import Sequence

import numpy as np
from matplotlib.figure import Figure

from fcsdesign.analysis.rootlocus import RootLocus
from fcsdesign.plotting.style import COLORS, REQUIREMENT, Margins, new_figure, plain_log_labels

#: Room for the title, the log-axis tick labels and the axis labels of the spectra [in].
SPECTRA_MARGINS = Margins(left=0.85, right=0.15, bottom=0.55, top=0.5)


def plot_washout_root_loci(loci: Sequence[tuple[str, RootLocus, float | None]],
                           title: str = "Yaw damper: system poles for varying washout time "
                                        "constant",
                           zeta_min: float | None = None, sigma_min: float | None = None,
                           xlim: tuple[float, float] = (-1.6, 0.2),
                           ylim: tuple[float, float] = (-0.05, 1.5)) -> Figure:
    """Root loci against the damper gain, one per τw (``(label, locus, chosen K)``), zoomed
    on the Dutch roll, with the Dutch-roll requirement lines (ζ ≥ ``zeta_min``,
    ζω ≥ ``sigma_min``)."""
    fig, ax = new_figure(figsize=(7.5, 5.5))
    for i, (label, rl, chosen) in enumerate(loci):
        c = COLORS[i % len(COLORS)]
        br = rl.branches
        for b in range(br.shape[1]):
            ax.plot(br[:, b].real, br[:, b].imag, color=c, lw=1.2,
                    label=label if b == 0 else None)
        p = np.asarray(rl.poles)
        ax.plot(p.real, p.imag, "x", color=c, ms=7, mew=1.5)
        z = np.asarray(rl.zeros)
        if z.size:
            ax.plot(z.real, z.imag, "o", color=c, ms=6, mfc="none", mew=1.2)
        if chosen is not None:
            s = rl.poles_at(chosen)
            ax.plot(s.real, s.imag, "s", color=c, ms=6,
                    label=f"{label}: chosen K = {chosen:.3g}")
    if zeta_min is not None:
        y = np.array([0.0, ylim[1]])
        ax.plot(-y * zeta_min / math.sqrt(1 - zeta_min**2), y, "--", color="0.25",
                label=f"zeta = {zeta_min:g} (requirement)")
    if sigma_min is not None:
        ax.axvline(-sigma_min, ls=":", color="0.25",
                   label=f"zeta*omega_n = {sigma_min:g} rad/s (requirement)")
    ax.axvline(0.0, color="k", lw=0.6)
    ax.set_xlim(*xlim)
    ax.set_ylim(*ylim)
    ax.set_xlabel("real part [1/s]")
    ax.set_ylabel("imaginary part [rad/s]")
    ax.set_title(title)
    ax.legend(loc="upper left", fontsize=7)
    return fig


def plot_washout_trade(tau_w: Sequence[float], zeta_d: Sequence[float | None],
                       turn_rudder_deg: Sequence[float], no_washout_rudder_deg: float,
                       zeta_required: float | None = None, bank_deg: float = 30.0,
                       title: str = "Yaw damper: Dutch-roll damping vs steady-turn "
                                    "opposition") -> Figure:
    """ζ_d against τw, and the steady rudder the damper holds in a turn (washout: 0)."""
    fig, (a1, a2) = new_figure(1, 2, figsize=(9.0, 4.0))
    z = [np.nan if v is None else v for v in zeta_d]
    a1.plot(tau_w, z, "o-", color=COLORS[0], label="Dutch-roll zeta (same K_r)")
    if zeta_required is not None:
        a1.axhline(zeta_required, ls="--", color=REQUIREMENT, label="Level 1 minimum")
    a1.set_xlabel("washout time constant tau_w [s]")
    a1.set_ylabel("Dutch-roll damping ratio [-]")
    a1.set_title("damping")
    a1.legend()
    a2.plot(tau_w, turn_rudder_deg, "o-", color=COLORS[1], label="with washout")
    a2.axhline(no_washout_rudder_deg, ls="--", color=COLORS[3], label="without washout")
    a2.set_xlabel("washout time constant tau_w [s]")
    a2.set_ylabel(f"steady rudder in a {bank_deg:g} deg turn [deg]")
    a2.set_title("steady-turn opposition")
    a2.legend()
    fig.suptitle(title)
    return fig


def plot_time_histories(t: np.ndarray, rows: Sequence[tuple[str, np.ndarray]], title: str,
                        ylabel: str, xlabel: str = "time [s]",
                        band: float | None = None) -> Figure:
    """Several time histories on one axis (``(label, y)``), optional ±``band`` lines."""
    fig, ax = new_figure()
    for i, (label, y) in enumerate(rows):
        ax.plot(t, y, color=COLORS[i % len(COLORS)], label=label)
    if band is not None:
        ax.axhline(band, ls="--", color=REQUIREMENT, label=f"+-{band:g}")
        ax.axhline(-band, ls="--", color=REQUIREMENT)
    ax.axhline(0.0, color="k", lw=0.6)
    ax.set_xlabel(xlabel)
    ax.set_ylabel(ylabel)
    ax.set_title(title)
    ax.legend()
    return fig


def plot_spectra(omega: np.ndarray, rows: Sequence[tuple[str, np.ndarray]], title: str,
                 ylabel: str, marks: Sequence[tuple[str, float]] = ()) -> Figure:
    """One-sided spectra Φ(ω) on log-log axes (``(label, phi)``), optional frequency marks."""
    fig, ax = new_figure(margins=SPECTRA_MARGINS)
    for i, (label, phi) in enumerate(rows):
        ax.loglog(omega, np.maximum(phi, 1e-300), color=COLORS[i % len(COLORS)], label=label)
    plain_log_labels(ax.xaxis, ax.yaxis)
    for j, (label, w) in enumerate(marks):
        ax.axvline(w, ls=":", color=COLORS[(j + 4) % len(COLORS)], label=label)
    ax.set_xlabel("frequency omega [rad/s]")
    ax.set_ylabel(ylabel)
    ax.set_title(title)
    ax.legend()
    return fig
