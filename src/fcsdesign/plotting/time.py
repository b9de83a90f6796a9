"""Time-response figure with the step metrics annotated."""

from __future__ import annotations

import math
from collections.abc import Sequence

import numpy as np
from matplotlib.figure import Figure

from fcsdesign.analysis.time import StepMetrics, TimeResponse
from fcsdesign.conventions import unit
from fcsdesign.plotting.style import COLORS, Margins, new_figure

#: Room for the title, 8-character tick labels (e.g. −0.00025) and the axis labels [in].
MARGINS = Margins(left=1.0, right=0.15, bottom=0.5, top=0.3)


def _fmt(x: float | None, u: str = "") -> str:
    return "n/a" if x is None else f"{x:.3g}{u}"


def plot_step(responses: TimeResponse | Sequence[tuple[str, TimeResponse, StepMetrics | None]],
              metrics: StepMetrics | None = None, title: str | None = None,
              ylabel: str | None = None) -> Figure:
    """One response (with ``metrics``) or several ``(label, response, metrics)`` overlaid.

    Marked: steady state and settling band, peak, rise and settling times; a text box lists
    the metrics (status first, e.g. "unstable" or "not settled within T").
    """
    if isinstance(responses, TimeResponse):
        responses = [(f"{responses.input_name} → {responses.output_name}", responses, metrics)]
    fig, ax = new_figure(1, 1, figsize=(7.5, 4.8), margins=MARGINS)
    lines = []
    for k, (lab, r, m) in enumerate(responses):
        c = COLORS[k % len(COLORS)]
        ax.plot(r.t, r.y, color=c, label=lab)
        if m is None:
            continue
        if m.steady_state is not None:
            yss = m.steady_state
            ax.axhline(yss, color=c, lw=0.7, ls="--")
            scale = abs(yss) if abs(yss) > 1e-12 else float(np.max(np.abs(r.y)))
            ax.axhspan(yss - m.band * scale, yss + m.band * scale, color=c, alpha=0.08)
        if m.peak is not None and m.peak_time is not None:
            ax.plot([m.peak_time], [m.peak], "v", color=c, ms=6)
        if m.settling_time is not None:
            ax.axvline(m.settling_time, color=c, lw=0.7, ls=":")
        if m.status == "unstable" and m.growth_rate:
            lines.append(f"{lab}: UNSTABLE, grows like exp({m.growth_rate:.3g} t) (doubling "
                         f"time {math.log(2) / m.growth_rate:.3g} s); no steady state")
        elif m.steady_state is None:
            lines.append(f"{lab}: {m.status}, no steady state; largest |y| in the window "
                         f"{_fmt(m.peak)} @ {_fmt(m.peak_time, ' s')}")
        else:
            lines.append(f"{lab}: {m.status}; peak {_fmt(m.peak)} @ {_fmt(m.peak_time, ' s')}, "
                         f"OS {_fmt(m.overshoot_pct, '%')}, US {_fmt(m.undershoot_pct, '%')}, "
                         f"tr {_fmt(m.rise_time, ' s')}, ts({100 * m.band:g}%) "
                         f"{_fmt(m.settling_time, ' s')}, y_ss {_fmt(m.steady_state)}")
    if lines:
        ax.text(0.99, 0.02, "\n".join(lines), transform=ax.transAxes, ha="right", va="bottom",
                fontsize=6.5, bbox={"boxstyle": "round", "fc": "white", "ec": "#999999",
                                    "alpha": 0.9})
    first = responses[0][1]
    u = unit(first.output_name)
    ax.set_xlabel("Time t [s]")
    ax.set_ylabel(ylabel or (f"{first.output_name} [{u}]" if u else first.output_name))
    ax.plot([], [], "kv", ms=5, label="peak")
    ax.plot([], [], "k:", lw=0.7, label="settling time")
    ax.legend(loc="upper right", framealpha=0.9)
    ax.set_title(title or f"{first.kind.capitalize()} response")
    return fig
