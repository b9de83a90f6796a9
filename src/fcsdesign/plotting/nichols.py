"""Nichols figure with closed-loop M contours and the 6 dB / 45 deg exclusion box."""

from __future__ import annotations

import math

import numpy as np
from matplotlib.figure import Figure
from matplotlib.patches import Rectangle

from fcsdesign.analysis.frequency import Nichols
from fcsdesign.plotting.style import COLORS, CRITICAL, GRID, Margins, new_figure

#: Room for the title, 5-character tick labels and the axis labels [in].
MARGINS = Margins(left=0.75, right=0.15, bottom=0.5, top=0.3)


def plot_nichols(n: Nichols, title: str | None = None, gm_db: float = 6.0,
                 pm_deg: float = 45.0, label: str = "L(jω)") -> Figure:
    """Open-loop gain [dB] against phase [deg]; the box ``±gm_db`` x ``±pm_deg`` around each
    critical point (−180° + 360°k, 0 dB) that a loop with those margins must avoid."""
    fig, ax = new_figure(1, 1, figsize=(7.0, 5.5), margins=MARGINS)
    ph, g = n.phase_deg, n.gain_db
    ok = np.isfinite(g)
    lo, hi = float(np.min(ph[ok])), float(np.max(ph[ok]))
    ks = range(math.floor((lo - 45) / 360), math.ceil((hi + 45) / 360) + 1)
    crit = [-180 + 360 * k for k in ks if lo - pm_deg <= -180 + 360 * k <= hi + pm_deg] or [-180]
    for k, c in enumerate(crit):
        shift = c + 180
        for j, (m_db, cp, cg) in enumerate(n.m_contours):
            line = ax.plot(cp + shift, cg, color=GRID, lw=0.7, ls="-" if m_db >= 0 else "--",
                           zorder=0, label="closed-loop |T| contours" if (j == 0 and k == 0)
                           else None)
            good = np.isfinite(cg)
            if k == 0 and np.any(good):
                i = int(np.flatnonzero(good)[np.argmax(cg[good])])
                ax.annotate(f"{m_db:g} dB", (cp[i] + shift, cg[i]), fontsize=6.5,
                            color=line[0].get_color(), ha="center", va="bottom")
        ax.add_patch(Rectangle((c - pm_deg, -gm_db), 2 * pm_deg, 2 * gm_db, fc=CRITICAL,
                               alpha=0.12, ec=CRITICAL, lw=1.0,
                               label=f"exclusion box ±{gm_db:g} dB / ±{pm_deg:g}°" if k == 0
                               else None))
        ax.plot([c], [0], "+", color=CRITICAL, ms=10, mew=2,
                label="critical point" if k == 0 else None)
    ax.plot(ph, g, color=COLORS[0], label=label)
    idx = np.linspace(0, ph.size - 1, 7).astype(int)[1:-1]
    for i in idx:
        if ok[i]:
            ax.annotate(f"{n.omega[i]:.2g}", (ph[i], g[i]), fontsize=6.5, color=COLORS[0],
                        xytext=(3, 3), textcoords="offset points")
    gmin, gmax = float(np.min(g[ok])), float(np.max(g[ok]))
    ax.set_ylim(max(gmin, -60) - 5, min(gmax, 60) + 5)
    ax.set_xlim(min(lo, crit[0] - pm_deg) - 20, max(hi, crit[-1] + pm_deg) + 20)
    ax.set_xlabel("Open-loop phase [deg]")
    ax.set_ylabel("Open-loop gain [dB]")
    ax.legend(loc="best", framealpha=0.9)
    ax.set_title(title or "Nichols chart (labels: ω in rad/s)")
    return fig
