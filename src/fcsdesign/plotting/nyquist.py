"""Nyquist figure: the contour image with direction arrows, the -1 point and unit circle, and
a zoomed view near -1."""

from __future__ import annotations

import numpy as np
from matplotlib.artist import Artist
from matplotlib.figure import Figure

from fcsdesign.analysis.frequency import Nyquist
from fcsdesign.analysis.margins import LoopMargins
from fcsdesign.plotting.style import COLORS, CRITICAL, VALUE_LABEL, Margins, new_figure, unclutter

#: Room for the two title lines, 5-character tick labels, the axis labels, the legend of both
#: panels below them (two rows) and, at the right, a margin label of a crossover at the edge
#: of the zoom [in].
MARGINS = Margins(left=0.75, right=0.75, bottom=0.95, top=0.5, wspace=0.85)


def _compress(L: np.ndarray, R: float, rmax: float) -> tuple[np.ndarray, np.ndarray]:
    """Map ``R < |L| <= rmax`` logarithmically onto ``(R, 2R]`` (same angle)."""
    r = np.abs(L)
    big = r > R
    out = L.copy()
    span = max(np.log(rmax / R), 1e-12)
    with np.errstate(divide="ignore", invalid="ignore"):
        out[big] = L[big] / r[big] * R * (1 + np.log(r[big] / R) / span)
    return out, big


def _arrows(ax, z: np.ndarray, color: str, n: int = 4) -> None:
    if z.size < 3:
        return
    d = np.abs(np.diff(z))
    s = np.concatenate([[0], np.cumsum(d)])
    for f in np.linspace(0.15, 0.85, n):
        i = int(np.clip(np.searchsorted(s, f * s[-1]), 1, z.size - 2))
        ax.annotate("", xy=(z[i + 1].real, z[i + 1].imag), xytext=(z[i].real, z[i].imag),
                    arrowprops={"arrowstyle": "-|>", "color": color, "lw": 1.0,
                                "mutation_scale": 12})


def _draw(ax, ny: Nyquist, R: float | None) -> None:
    pos, neg = ny.L_pos, ny.L_neg
    if R is not None:
        fin = np.abs(ny.L_pos[np.isfinite(ny.L_pos)])
        rmax = max(float(fin.max()) if fin.size else 2 * R, 2 * R)
        pos, bigp = _compress(pos, R, rmax)
        neg, _ = _compress(neg, R, rmax)
    ax.plot(pos.real, pos.imag, color=COLORS[0], label="ω ≥ 0")
    ax.plot(neg.real, neg.imag, color=COLORS[0], ls="--", alpha=0.6, label="ω ≤ 0 (mirror)")
    if R is not None and np.any(bigp):
        ph = np.linspace(0, 2 * np.pi, 361)
        ax.plot(R * np.cos(ph), R * np.sin(ph), color="#AAAAAA", lw=0.6, ls="-.",
                label=f"|L| = {R:g}; beyond: log scale to |L| = {rmax:.2g} at {2 * R:g}")
    _arrows(ax, pos, COLORS[0])
    _arrows(ax, neg, COLORS[0], n=2)
    ph = np.linspace(0, 2 * np.pi, 361)
    ax.plot(np.cos(ph), np.sin(ph), color="#777777", lw=0.8, ls=":", label="unit circle")
    ax.plot([-1], [0], "+", color=CRITICAL, ms=12, mew=2, label="−1 (critical point)")
    ax.axhline(0, color="#888888", lw=0.5)
    ax.axvline(0, color="#888888", lw=0.5)
    ax.set_aspect("equal", adjustable="datalim")
    ax.set_xlabel("Re L(jω)")
    ax.set_ylabel("Im L(jω)")


def plot_nyquist(ny: Nyquist, m: LoopMargins | None = None, title: str | None = None,
                 radius: float | None = None) -> Figure:
    """Full Nyquist plot (magnitudes beyond ``radius`` log-compressed) and a zoom near -1."""
    fig, (ax1, ax2) = new_figure(1, 2, figsize=(10.0, 5.45), margins=MARGINS)
    axis = ny.L_pos[~ny.indent]
    finite = np.abs(axis[np.isfinite(axis)])
    if radius is None:
        top = float(finite.max()) if finite.size else 2.0
        radius = None if top <= 10 and not np.any(ny.indent) else 4.0
    _draw(ax1, ny, radius)
    _draw(ax2, ny, None)
    ax2.set_xlim(-2.2, 0.6)
    ax2.set_ylim(-1.4, 1.4)
    ax2.set_aspect("equal", adjustable="box")
    labels = []
    if m is not None:
        for i, g in enumerate(m.gain_crossovers):
            ang = np.radians(g.pm_deg) + np.pi
            ax2.plot(np.cos(ang), np.sin(ang), "o", color=COLORS[2], ms=5,
                     label="gain crossovers" if i == 0 else None)
            labels.append(ax2.annotate(f"PM {g.pm_deg:.1f}°", (np.cos(ang), np.sin(ang)),
                                       xytext=(5, 5), textcoords="offset points", fontsize=7,
                                       color=COLORS[2], **VALUE_LABEL))
        for i, p in enumerate(m.phase_crossovers):
            x = -(10 ** (-p.gm_db / 20))
            ax2.plot(x, 0, "s", color=COLORS[1], ms=5,
                     label="phase crossovers" if i == 0 else None)
            labels.append(ax2.annotate(f"GM {p.gm_db:+.1f} dB", (x, 0), xytext=(3, -12),
                                       textcoords="offset points", fontsize=7,
                                       color=COLORS[1], **VALUE_LABEL))
    c = ny.count
    ax1.set_title(f"P = {c.P}, N = {c.N} (clockwise), Z = P + N = {c.Z}", fontsize=9)
    ax2.set_title("zoom near −1", fontsize=9)
    # one legend for both panels, below them: inside an axes it would cover the contour
    # somewhere, whichever corner it took
    handles: dict[str, Artist] = {}
    for ax in (ax1, ax2):
        for h, label in zip(*ax.get_legend_handles_labels(), strict=True):
            handles.setdefault(label, h)
    fig.legend(list(handles.values()), list(handles), loc="lower center", ncols=4,
               bbox_to_anchor=(0.5, 0.0), frameon=False, fontsize=7.5)
    fig.suptitle(title or "Nyquist diagram", fontsize=10)
    unclutter(labels)  # crossovers close together: their labels stacked, not overprinted
    return fig
