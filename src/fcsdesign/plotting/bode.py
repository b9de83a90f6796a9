"""Bode figure with every gain and phase crossover and its margin annotated."""

from __future__ import annotations

import math

import numpy as np
from matplotlib.figure import Figure
from matplotlib.ticker import NullLocator

from fcsdesign.analysis.frequency import Bode
from fcsdesign.analysis.margins import LoopMargins
from fcsdesign.plotting.style import (
    COLORS,
    CRITICAL,
    VALUE_LABEL,
    Margins,
    new_figure,
    plain_log_labels,
    unclutter,
)

#: Room for the title, 5-character tick labels and the axis labels [in].
MARGINS = Margins(left=0.8, right=0.15, bottom=0.5, top=0.3, hspace=0.15)


def plot_bode(b: Bode, m: LoopMargins | None = None, title: str | None = None,
              label: str = "L(jω)") -> Figure:
    """Magnitude [dB] and phase [deg] of ``b``; crossovers and margins from ``m`` annotated."""
    summary = None
    fig, (ax1, ax2) = new_figure(2, 1, figsize=(7.5, 6.0), margins=MARGINS,
                                 sharex=True)
    ax1.semilogx(b.omega, b.mag_db, color=COLORS[0], label=label)
    ax2.semilogx(b.omega, b.phase_deg, color=COLORS[0], label=label)
    plain_log_labels(ax1.xaxis, ax2.xaxis)
    ax1.axhline(0, color="k", lw=0.8, label="0 dB")
    lo, hi = np.nanmin(b.phase_deg), np.nanmax(b.phase_deg)
    crit = {-180 + 360 * k for k in range(math.floor((lo + 180) / 360) - 1,
                                          math.ceil((hi + 180) / 360) + 2)
            if lo - 30 <= -180 + 360 * k <= hi + 30}
    phases = {}
    pm_labels, gm_labels = [], []
    if m is not None:  # each PM is measured from its own critical line ph - PM = -180 + 360 k
        for g in m.gain_crossovers:
            ph = float(np.interp(math.log(g.omega), np.log(b.omega), b.phase_deg))
            phases[g.omega] = ph
            crit.add(360 * round((ph - g.pm_deg + 180) / 360) - 180)
    crit = sorted(crit) or [-180]
    for i, c in enumerate(crit):
        ax2.axhline(c, color=CRITICAL, lw=0.8, ls="--", label="−180° (+360°k)" if i == 0 else None)
    if m is not None:
        for i, g in enumerate(m.gain_crossovers):
            ph = phases[g.omega]
            lab = "gain crossover (PM)" if i == 0 else None
            for ax in (ax1, ax2):
                ax.axvline(g.omega, color=COLORS[2], lw=0.8, ls=":", label=lab if ax is ax1
                           else None)
            base = 360 * round((ph - g.pm_deg + 180) / 360) - 180
            ax2.annotate("", xy=(g.omega, ph), xytext=(g.omega, base),
                         arrowprops={"arrowstyle": "<->", "color": COLORS[2], "lw": 1.0})
            pm_labels.append(ax2.annotate(
                f"PM {g.pm_deg:.1f}°\n@{g.omega:.3g} rad/s", (g.omega, 0.5 * (ph + base)),
                xytext=(4, 0), textcoords="offset points", fontsize=7, color=COLORS[2],
                va="center", **VALUE_LABEL))
        for i, p in enumerate(m.phase_crossovers):
            if not math.isfinite(p.omega) or p.omega <= 0:
                continue
            mag = float(np.interp(math.log(p.omega), np.log(b.omega), b.mag_db))
            lab = "phase crossover (GM)" if i == 0 else None
            for ax in (ax1, ax2):
                ax.axvline(p.omega, color=COLORS[1], lw=0.8, ls=":", label=lab if ax is ax1
                           else None)
            ax1.annotate("", xy=(p.omega, mag), xytext=(p.omega, 0.0),
                         arrowprops={"arrowstyle": "<->", "color": COLORS[1], "lw": 1.0})
            gm_labels.append(ax1.annotate(
                f"GM {p.gm_db:+.1f} dB\n@{p.omega:.3g} rad/s", (p.omega, 0.5 * mag),
                xytext=(4, 0), textcoords="offset points", fontsize=7, color=COLORS[1],
                va="center", **VALUE_LABEL))
        zero_w = [p for p in m.phase_crossovers if p.omega == 0]
        extra = "".join(f", GM {p.gm_db:+.1f} dB at ω = 0" for p in zero_w)
        d = m.disk
        summary = (f"closed loop {m.verdict}; GM up {_gm(m.gm_db)}, down {_gm(m.gm_low_db)}; "
                   f"worst PM {_f(m.pm_deg)}°{extra}\n"
                   f"disk margin α = {d.alpha:.3f}: ±{_f(d.gm_db)} dB, ±{_f(d.pm_deg)}°")
    ax1.set_ylabel("Magnitude [dB]")
    ax2.set_ylabel(f"Phase [deg] ({b.wrap})")
    ax2.set_xlabel("Frequency ω [rad/s]")
    # the margin summary heads the legend: one box, placed clear of the curve and annotations
    ax1.legend(loc="best", framealpha=0.9, title=summary, title_fontsize=7.5,
               alignment="left")
    ax2.legend(loc="best", framealpha=0.9)
    ax1.set_title(title or "Bode diagram")
    if b.omega.size and b.omega[-1] > 1e4 * b.omega[0]:
        # beyond four decades the minor ticks (8 a decade, grid lines on the majors only) are
        # clutter, and they are a third of the figure's drawing time
        ax2.xaxis.set_minor_locator(NullLocator())
    unclutter(gm_labels)  # crossovers close together: their labels stacked, not overprinted
    unclutter(pm_labels)
    return fig


def _gm(x: float) -> str:
    """A gain margin in dB; "none" when that gain direction never destabilises the loop."""
    return "none" if math.isinf(x) else f"{x:+.2f} dB"


def _f(x: float) -> str:
    if math.isinf(x):
        return "∞" if x > 0 else "−∞"
    return f"{x:.2f}"
