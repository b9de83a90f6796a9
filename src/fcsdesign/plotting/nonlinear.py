"""Figure of a nonlinear validation (:class:`fcsdesign.validation.NonlinearComparison`).

One column per demonstration, one row per output: the linear closed-loop prediction and the
JSBSim response on the same axes (angles in deg, rates in deg/s, other signals in SI), with
the peaks marked and the peak / final differences in each panel's title.
"""

from __future__ import annotations

import math
from typing import Any

import matplotlib
import numpy as np
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.figure import Figure

from fcsdesign.plotting.style import COLORS, RC

#: Samples drawn per line at most (the runs are at JSBSim's 120 Hz).
MAX_POINTS = 1500

_DEG = {"theta", "phi", "psi", "alpha", "beta", "gamma", "delta_e", "delta_a", "delta_r"}
_RATE = {"q", "p", "r"}
_SI = {"u": "m/s", "w": "m/s", "v": "m/s", "h": "m", "nz": "g", "ay": "m/s$^2$",
       "delta_t": "fraction"}


def _scale(name: str) -> tuple[float, str]:
    for suffix in ("_cmd", "_meas", "_fb"):
        name = name.removesuffix(suffix)
    if name in _DEG:
        return 180.0 / math.pi, "deg"
    if name in _RATE:
        return 180.0 / math.pi, "deg/s"
    return 1.0, _SI.get(name, "SI")


def _fmt(value: float, name: str) -> str:
    k, unit = _scale(name)
    return f"{k * value:.3g} {unit}"


def _heading(run: Any) -> str:
    if run.x0:
        x0 = ", ".join(f"{s} = {_fmt(v, s)}" for s, v in run.x0.items())
        return f"{run.name}: initial {x0}"
    text = f"{run.name}: {run.input} = {_fmt(run.amplitude, run.input)} step"
    if run.scaled:
        text += f"\n(scaled down from the design's {_fmt(run.design_amplitude, run.input)})"
    return text


def plot_nonlinear_comparison(comp: Any, title: str | None = None) -> Figure:
    """Linear vs JSBSim time histories of every demonstration output.

    One column (sub-figure) per demonstration headed by the manoeuvre; each panel's title
    gives the peak and final differences (JSBSim - linear); one legend for the figure.
    """
    runs = list(comp.runs)
    nrows = max(len(r.linear) for r in runs)
    with matplotlib.rc_context(RC):
        fig = Figure(figsize=(max(7.0, 4.6 * len(runs)), 2.1 * nrows + 1.4),
                     layout="constrained")
        FigureCanvasAgg(fig)
        subs = fig.subfigures(1, len(runs), squeeze=False)[0]
        handles = []
        for sub, run in zip(subs, runs, strict=True):
            outs = list(run.linear)
            axes = sub.subplots(len(outs), 1, squeeze=False)[:, 0]
            sub.suptitle(_heading(run), fontsize=10)
            for ax, o in zip(axes, outs, strict=True):
                k, unit = _scale(o)
                yl, yn = k * np.asarray(run.linear[o]), k * np.asarray(run.nonlinear[o])
                row = comp.row(run.name, o)
                j = slice(None, None, max(1, run.t.size // MAX_POINTS))  # keep files small
                h1 = ax.plot(run.t[j], yl[j], color=COLORS[0], linestyle="--",
                             label="linear closed loop (design plant)")[0]
                h2 = ax.plot(run.t[j], yn[j], color=COLORS[1],
                             label="JSBSim closed loop (nonlinear 6-DoF)")[0]
                h3 = None
                for y, c in ((yl, COLORS[0]), (yn, COLORS[1])):
                    n = int(np.argmax(np.abs(y)))
                    h3 = ax.plot(run.t[n], y[n], marker="o", color=c, markersize=4,
                                 linestyle="none", label="peak")[0]
                if not handles:
                    handles = [h1, h2, h3]
                ax.set_title(f"{o}: peak diff {k * row.peak_difference:+.3g} {unit}, final "
                             f"diff {k * row.steady_difference:+.3g} {unit}", fontsize=8)
                ax.set_ylabel(f"{o} ({unit})")
            axes[-1].set_xlabel("time (s)")
        fig.legend(handles=handles, labels=[h.get_label() for h in handles],
                   loc="outside lower center", ncols=3)
        fig.suptitle((title or f"Nonlinear validation: {comp.design} in JSBSim "
                      f"'{comp.model}'") + f"\nJSBSim {comp.jsbsim_version}, controller and "
                     f"model at dt = {comp.dt:.4g} s")
    return fig


__all__ = ["plot_nonlinear_comparison"]
