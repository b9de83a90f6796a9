"""Pole map of a :class:`~fcsdesign.analysis.modes.ModeTable`: every mode's eigenvalues in the
s-plane, labelled, over constant-damping rays, with a zoom on the slow modes when the
spectrum spans more than a decade (the phugoid and spiral beside the short period and roll)."""

from __future__ import annotations

import numpy as np
from matplotlib.figure import Figure

from fcsdesign.analysis.modes import ModeTable
from fcsdesign.plotting.style import COLORS, CRITICAL, GRID, new_figure

ZETAS = (0.1, 0.2, 0.35, 0.5, 0.7)


def _panel(ax, table: ModeTable, radius: float) -> None:
    for z in ZETAS:
        th = np.arccos(z)
        for sgn in (1, -1):
            ax.plot([0, -2 * radius * np.cos(th)], [0, sgn * 2 * radius * np.sin(th)],
                    color=GRID, lw=0.6, ls=":", zorder=0)
        ax.annotate(f"ζ={z:g}", (-1.0 * radius * np.cos(th), 1.0 * radius * np.sin(th)),
                    fontsize=6.5, color="#777777", ha="center", va="center")
    for i, m in enumerate(table.modes):
        e = np.array(m.eigenvalues, complex)
        inside = np.abs(e) <= radius * 1.05
        if not inside.any():
            continue
        color = COLORS[i % len(COLORS)]
        ax.plot(e.real, e.imag, "x", color=color, ms=8, mew=1.8,
                label=m.name.replace("_", " ") if m.name != "other" else None)
        top = e[np.argmax(e.imag)]
        ax.annotate(m.name.replace("_", " "), (top.real, top.imag), xytext=(4, 4),
                    textcoords="offset points", fontsize=7.5, color=color)
    ax.axhline(0, color="#888888", lw=0.6)
    ax.axvline(0, color=CRITICAL, lw=0.8, alpha=0.6)
    ax.set_xlim(-1.1 * radius, 0.25 * radius)
    ax.set_ylim(-1.1 * radius, 1.1 * radius)
    ax.set_xlabel("Real axis σ [1/s]")
    ax.set_ylabel("Imaginary axis ω [rad/s]")


def plot_modes(table: ModeTable, title: str | None = None) -> Figure:
    """The eigenvalues of every mode in the s-plane (x marks, labelled by mode).

    Parameters
    ----------
    table : ModeTable
        The modes (:func:`fcsdesign.modes`).
    title : str, optional
        Figure title (default: the states analysed).

    Returns
    -------
    matplotlib.figure.Figure
        One panel, or two (all modes; the slow ones) when the smallest eigenvalue magnitude is
        under a tenth of the largest.
    """
    mags = np.abs(np.array(table.eigenvalues, complex))
    mags = mags[mags > 0]
    big = float(mags.max()) if mags.size else 1.0
    small = float(mags.min()) if mags.size else big
    zoom = small < 0.1 * big
    fig, axes = new_figure(1, 2 if zoom else 1, figsize=(11.0 if zoom else 6.5, 5.0),
                           squeeze=False)
    _panel(axes[0, 0], table, 1.15 * big)
    if zoom:
        slow = float(max(m for m in mags if m < 0.1 * big))
        _panel(axes[0, 1], table, 1.3 * slow)
        axes[0, 1].set_title("slow modes", fontsize=9)
    h, lab = axes[0, 0].get_legend_handles_labels()
    if h:
        axes[0, 0].legend(h, lab, loc="upper left", fontsize=7.5, framealpha=0.9)
    fig.suptitle(title or f"Modes ({', '.join(table.states)})", fontsize=10)
    return fig
