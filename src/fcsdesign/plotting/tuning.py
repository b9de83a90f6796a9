"""Figures of a tuning: the HQ window, the tuning history and a gain schedule.

* :func:`plot_hq_window` — CONDUIT's "HQ window" (Tischler et al., *Practical Methods for
  Aircraft and Rotorcraft Flight Control Design*, AIAA 2017, §6.3): every hard requirement at
  every condition as a bar of its normalised margin (0 on the Level 1 / pass boundary, > 0
  inside; :attr:`fcsdesign.requirements.CheckResult.margin`), against the Level 1 region;
  flying-qualities rows are coloured by the Level they attain.
* :func:`plot_tuning_history` — the worst normalised margin and the objective of every
  evaluation of the tuner (phase 1 drives the first above 0, phase 2 lowers the second).
* :func:`plot_schedule` — each gain against the scheduling variable, with its points.
"""

from __future__ import annotations

import textwrap
from collections.abc import Mapping, Sequence

import numpy as np
from matplotlib.figure import Figure
from matplotlib.patches import Patch

from fcsdesign.plotting.style import COLORS, CRITICAL, Margins, new_figure

#: Bars are clipped to this range of the normalised margin (the tuner's own cap is 2).
WINDOW = (-1.0, 2.0)
LEVEL_COLORS = {1: "#009E73", 2: "#E69F00", 3: "#D55E00", 4: "#7F0000"}
PASS, FAIL = "#0072B2", CRITICAL
#: Room for the suptitle, the tick and axis labels of the history's two panels [in].
HISTORY_MARGINS = Margins(left=0.85, right=0.15, bottom=0.5, top=0.35, hspace=0.2)


def plot_hq_window(conditions: Mapping[str, Sequence[tuple[str, float | None, bool,
                                                           int | None]]],
                   title: str = "HQ window") -> Figure:
    """One panel per condition: rows ``(label, margin, passed, level)`` as horizontal bars of
    the normalised margin (None: a row without a continuous measure, drawn at the window's edge
    on its side); ``level`` (1-4) colours a flying-qualities row, else pass/fail colours."""
    names = list(conditions)
    labels = sorted({r[0] for rows in conditions.values() for r in rows},
                    key=lambda lab: next(i for rows in conditions.values()
                                         for i, r in enumerate(rows) if r[0] == lab))
    n = max(1, len(names))
    fig, axes = new_figure(1, n, figsize=(min(3.2 * n + 3.0, 11.0), 0.32 * len(labels) + 1.6),
                           sharey=True, squeeze=False)
    y = {lab: i for i, lab in enumerate(labels)}
    lo, hi = WINDOW
    for ax, name in zip(axes[0], names, strict=True):
        ax.axvspan(0.0, hi, color="#009E73", alpha=0.10, lw=0)
        ax.axvspan(lo, 0.0, color=CRITICAL, alpha=0.07, lw=0)
        ax.axvline(0.0, color="k", lw=0.9)
        for label, margin, passed, level in conditions[name]:
            m = (hi if passed else lo) if margin is None else float(np.clip(margin, lo, hi))
            color = LEVEL_COLORS.get(level, PASS) if level is not None else (
                PASS if passed else FAIL)
            ax.barh(y[label], m, height=0.6, color=color, edgecolor="none")
            if margin is not None and not lo < margin < hi:
                ax.annotate(f"{margin:+.2g}", (m, y[label]), fontsize=6, va="center",
                            ha="right" if m > 0 else "left", xytext=(-2 if m > 0 else 2, 0),
                            textcoords="offset points", color="white")
        ax.set_xlim(lo, hi)
        ax.set_title(name, fontsize=8)
        ax.set_xlabel("normalised margin (0: Level 1 boundary)")
    axes[0][0].set_yticks(range(len(labels)), labels, fontsize=7)
    axes[0][0].invert_yaxis()
    handles = [Patch(color="#009E73", alpha=0.3, label="Level 1 / requirement met"),
               Patch(color=CRITICAL, alpha=0.2, label="outside"),
               *(Patch(color=c, label=f"FQ row at Level {k if k < 4 else '>3'}")
                 for k, c in LEVEL_COLORS.items()),
               Patch(color=PASS, label="other row, met"), Patch(color=FAIL, label="failed")]
    fig.legend(handles=handles, loc="outside lower center", ncol=4, fontsize=7, frameon=False)
    # wrapped to the figure's width (a narrow one-condition window cut a long title)
    chars = int(fig.get_figwidth() * 72 / (0.55 * 10))  # 10 pt, ~0.55 em per character
    fig.suptitle(textwrap.fill(title, chars), fontsize=10)
    return fig


def plot_tuning_history(worst: Sequence[float | None], objective: Sequence[float | None],
                        title: str = "Tuning history") -> Figure:
    """The worst normalised margin and the soft objective (feasible evaluations) against the
    evaluation number."""
    fig, (a1, a2) = new_figure(2, 1, figsize=(7.0, 4.6), margins=HISTORY_MARGINS,
                             sharex=True)
    k = np.arange(1, len(worst) + 1)
    w = np.array([np.nan if v is None else v for v in worst], float)
    o = np.array([np.nan if v is None else v for v in objective], float)
    a1.plot(k, np.clip(w, *WINDOW), ".", ms=3, color=COLORS[0], label="each evaluation")
    a1.plot(k, np.fmax.accumulate(np.nan_to_num(w, nan=-np.inf)), "-", color=COLORS[1],
            lw=1.0, label="best so far")
    a1.axhline(0.0, color="k", lw=0.9)
    a1.set_ylabel("worst normalised margin")
    a1.legend(loc="lower right")
    if np.isfinite(o).any():
        a2.plot(k, o, ".", ms=3, color=COLORS[2], label="feasible evaluations")
        best = np.fmin.accumulate(np.nan_to_num(o, nan=np.inf))
        a2.plot(k[np.isfinite(best)], best[np.isfinite(best)], "-", color=COLORS[1], lw=1.0,
                label="best feasible so far")
        a2.legend(loc="upper right")
    else:
        a2.text(0.5, 0.5, "no feasible evaluation", ha="center", va="center",
                transform=a2.transAxes)
    a2.set_ylabel("soft objective [-]")
    a2.set_xlabel("evaluation")
    fig.suptitle(title, fontsize=10)
    return fig


def plot_schedule(variable: str, unit: str, at: Sequence[float],
                  gains: Sequence[Mapping[str, float]], units: Mapping[str, str] | None = None,
                  current: float | None = None, title: str = "Gain schedule") -> Figure:
    """Each gain against the scheduling variable: the tuned points and the linear
    interpolation between them (held at the ends); ``current`` marks the design's condition."""
    names = list(gains[0]) if gains else []
    n = max(1, len(names))
    fig, axes = new_figure(n, 1, figsize=(6.5, 1.7 * n + 0.8), sharex=True, squeeze=False)
    x = np.asarray(at, float)
    span = (x.max() - x.min()) or max(abs(x.max()), 1.0)
    xs = np.linspace(x.min() - 0.1 * span, x.max() + 0.1 * span, 200)
    for ax, name in zip(axes[:, 0], names, strict=True):
        g = np.array([p[name] for p in gains], float)
        ax.plot(xs, np.interp(xs, x, g), "-", color=COLORS[0], lw=1.0)
        ax.plot(x, g, "o", color=COLORS[0], ms=4, label="tuned points")
        if current is not None:
            ax.axvline(current, color=COLORS[1], lw=0.9, ls="--", label="this condition")
        u = (units or {}).get(name, "")
        ax.set_ylabel(f"{name} [{u}]" if u else name, fontsize=8)
    axes[-1, 0].set_xlabel(f"{variable} [{unit}]" if unit else variable)
    axes[0, 0].legend(loc="best", fontsize=7)
    fig.suptitle(title, fontsize=10)
    return fig


__all__ = ["plot_hq_window", "plot_schedule", "plot_tuning_history"]
