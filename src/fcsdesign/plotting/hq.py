"""MIL-F-8785C flying-qualities charts: short period, Dutch roll, roll mode and spiral.

The Level regions are drawn from the same bounds the evaluator judges with
(:mod:`fcsdesign.requirements.mil_f_8785c`), so a chart never disagrees with the table.
Aircraft points come from :class:`~fcsdesign.requirements.evaluate.HQEvaluation` objects:
open loop hollow, closed loop filled; several conditions (in the order given) form a trail.
Each chart is first reduced to an :class:`HQChart`, the small value object of everything it
shows, whose :meth:`HQChart.figure` draws it: equal charts (the bare airframe's short period
in every lateral design's report) are equal objects, which the report draws once.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence
from dataclasses import dataclass

import numpy as np
from matplotlib.figure import Figure
from matplotlib.patches import Patch

from fcsdesign.plotting.style import COLORS, Margins, new_figure, plain_log_labels
from fcsdesign.requirements.core import Interval
from fcsdesign.requirements.evaluate import HQEvaluation
from fcsdesign.requirements.mil_f_8785c import (
    check_cap,
    check_n_alpha,
    check_roll_mode,
    check_short_period_frequency,
    check_spiral,
    dutch_roll_bounds,
    normalize_category,
    normalize_class,
)

LEVEL_COLORS = {1: "#B9E4C9", 2: "#FBE3A6", 3: "#F6C2A4", 4: "#FFFFFF"}
LEVEL_EDGE = {1: "#009E73", 2: "#B07D00", 3: "#D55E00"}
LN2 = math.log(2.0)

#: Fixed layouts [in]: room for the title, the log-axis tick labels and the axis labels;
#: the roll/spiral pair also for two-line condition labels and the right panel's label.
SHORT_PERIOD_MARGINS = Margins(left=0.75, right=0.15, bottom=0.55, top=0.3)
DUTCH_ROLL_MARGINS = Margins(left=0.75, right=0.2, bottom=0.55, top=0.3)
ROLL_SPIRAL_MARGINS = Margins(left=0.75, right=0.15, bottom=0.75, top=0.55, wspace=0.8)


def _as_list(points: HQEvaluation | Sequence[HQEvaluation]) -> list[HQEvaluation]:
    pts = [points] if isinstance(points, HQEvaluation) else list(points)
    if not pts:
        raise ValueError("hq chart: got no evaluations; expected at least one HQEvaluation")
    return pts


@dataclass(frozen=True)
class ChartPoint:
    """One aircraft point of a chart: its flight condition, whether the chart's axis is
    closed loop there, and the plotted values (None: not defined)."""

    condition: str
    closed: bool
    values: tuple[float | None, ...]


@dataclass(frozen=True)
class HQChart:
    """Everything one MIL-F-8785C chart shows: its kind (``short_period``, ``dutch_roll`` or
    ``roll_spiral``), the Class, Category and flight phase of its boundaries, the |φ/β| of
    the Dutch-roll increment, the title (None: the standard one) and the aircraft points."""

    kind: str
    mil_class: str
    category: str
    points: tuple[ChartPoint, ...]
    phase: str | None = None
    phi_beta: float | None = None
    title: str | None = None

    def figure(self) -> Figure:
        """The chart drawn (a new matplotlib Figure)."""
        return _DRAW[self.kind](self)


def _class_cat(pts: list[HQEvaluation], mil_class: str | None,
               category: str | None) -> tuple[str, str]:
    return (normalize_class(mil_class or pts[0].mil_class),
            normalize_category(category or pts[0].category))


def _level_grid(value: np.ndarray, bounds: dict[int, Interval]) -> np.ndarray:
    """Vectorised Level (1-4) of ``value`` against per-Level intervals (as the evaluator)."""
    out = np.full(value.shape, 4.0)
    for lv in (3, 2, 1):
        iv = bounds.get(lv)
        if iv is None:
            continue
        ok = np.ones(value.shape, bool)
        if iv.lo is not None:
            ok &= value >= iv.lo - iv.tolerance(iv.lo)
        if iv.hi is not None:
            ok &= value <= iv.hi + iv.tolerance(iv.hi)
        out[ok] = lv
    return out


def _legend_levels(ax, extra: list | None = None, loc: str = "lower right") -> None:
    handles = [Patch(fc=LEVEL_COLORS[lv], ec=LEVEL_EDGE.get(lv, "#999999"),
                     label=f"Level {lv}") for lv in (1, 2, 3)]
    handles.append(Patch(fc="white", ec="#999999", label="worse than Level 3"))
    ax.legend(handles=handles + (extra or []), loc=loc, framealpha=0.92, fontsize=7)


def _regions(ax, X: np.ndarray, Y: np.ndarray, L: np.ndarray) -> None:
    ax.contourf(X, Y, L, levels=[0.5, 1.5, 2.5, 3.5, 4.5],
                colors=[LEVEL_COLORS[k] for k in (1, 2, 3, 4)], antialiased=False)
    ax.contour(X, Y, L, levels=[1.5, 2.5, 3.5], colors=[LEVEL_EDGE[1], LEVEL_EDGE[2],
                                                         LEVEL_EDGE[3]], linewidths=1.2)


def _trail_points(pts: list[HQEvaluation], xy: Callable[[HQEvaluation], tuple | None],
                  axis: str) -> tuple[ChartPoint, ...]:
    """The points of a trail chart: ``xy(p)`` of each evaluation where defined, closed loop
    when ``axis`` is; an evaluation whose ``axis`` was open loop counts as open loop, and
    repeated points of the same kind (e.g. the open-loop pitch of a yaw-damper evaluation)
    are kept once."""
    out, seen = [], set()
    for p in pts:
        v = xy(p)
        if v is None:
            continue
        closed = axis in p.closed_axes
        key = (closed, p.condition, round(v[0], 9), round(v[1], 9))
        if key not in seen:
            seen.add(key)
            out.append(ChartPoint(p.condition, closed, (float(v[0]), float(v[1]))))
    return tuple(out)


def _trail(ax, points: tuple[ChartPoint, ...]) -> list:
    """Plot the points (hollow open loop, filled closed loop), a trail per kind."""
    handles = []
    for closed in (False, True):
        sel = [q for q in points if q.closed == closed]
        if not sel:
            continue
        c = COLORS[1] if closed else COLORS[0]
        xs, ys = [q.values[0] for q in sel], [q.values[1] for q in sel]
        if len(sel) > 1:
            ax.plot(xs, ys, "-", color=c, lw=0.9, alpha=0.8)
        h = ax.plot(xs, ys, "o", ms=7, mec=c, mew=1.6, mfc=c if closed else "white",
                    ls="none", label="closed loop" if closed else "open loop", zorder=5)[0]
        handles.append(h)
        if len(sel) > 1:  # direction of the trail
            ax.annotate("", xy=(xs[-1], ys[-1]), xytext=(xs[-2], ys[-2]),
                        arrowprops={"arrowstyle": "->", "color": c, "lw": 1.0}, zorder=4)
        # a long trail is labelled at its ends only, so the names stay readable
        labelled = sel if len(sel) <= 2 else [sel[0], sel[-1]]
        for k, q in enumerate(labelled):
            below = len(labelled) == 2 and k == 0
            ax.annotate(q.condition, q.values, xytext=(6, -11 if below else 5),
                        textcoords="offset points", fontsize=7, color=c)
    return handles


def short_period_chart(points: HQEvaluation | Sequence[HQEvaluation],
                       mil_class: str | None = None, category: str | None = None,
                       title: str | None = None) -> HQChart:
    """The short-period chart of ``points`` (:func:`plot_short_period`) as a value."""
    pts = _as_list(points)
    cls, cat = _class_cat(pts, mil_class, category)
    trail = _trail_points(pts, lambda p: (p.measurements.n_alpha, p.measurements.sp_omega_n)
                          if p.measurements.n_alpha and p.measurements.sp_omega_n else None,
                          "longitudinal")
    return HQChart("short_period", cls, cat, trail, title=title)


def plot_short_period(points: HQEvaluation | Sequence[HQEvaluation], mil_class: str | None = None,
                      category: str | None = None, title: str | None = None) -> Figure:
    """omega_n,sp against n/alpha (log-log) with the Level regions of Figs 1-3 (§3.2.2.1.1)."""
    return short_period_chart(points, mil_class, category, title).figure()


def _draw_short_period(chart: HQChart) -> Figure:
    cls, cat, title = chart.mil_class, chart.category, chart.title
    cap_b = check_cap(1.0, 1.0, cat).bounds
    f = check_short_period_frequency(1.0, cat, cls)
    na = check_n_alpha(10.0, cat, cls)
    vals = [q.values for q in chart.points]
    x_lo, x_hi = 0.5, 200.0
    y_lo, y_hi = 0.2, 30.0
    for x, y in vals:
        x_lo, x_hi = min(x_lo, x / 2), max(x_hi, x * 2)
        y_lo, y_hi = min(y_lo, y / 2), max(y_hi, y * 2)
    x = np.logspace(math.log10(x_lo), math.log10(x_hi), 500)
    y = np.logspace(math.log10(y_lo), math.log10(y_hi), 500)
    X, Y = np.meshgrid(x, y)
    L = _level_grid(Y**2 / X, cap_b)
    if f.applies:
        L = np.maximum(L, _level_grid(Y, f.bounds))
    if na.applies:
        L = np.maximum(L, _level_grid(X, na.bounds))
    fig, ax = new_figure(1, 1, figsize=(7.0, 5.6), margins=SHORT_PERIOD_MARGINS)
    ax.set_xscale("log")
    ax.set_yscale("log")
    plain_log_labels(ax.xaxis, ax.yaxis)
    _regions(ax, X, Y, L)
    for lv in (1, 2, 3):  # label the constant-CAP lines at the right edge
        for edge in (cap_b[lv].lo, cap_b[lv].hi):
            if edge is None or (lv == 3 and edge == cap_b[2].lo):
                continue
            xx = min(x_hi, (0.8 * y_hi) ** 2 / edge)  # where the line leaves the plot
            yy = math.sqrt(edge * xx)
            if y_lo < yy < y_hi and xx > x_lo:
                ax.annotate(f"CAP {edge:g}", (xx, yy), xytext=(-4, 3),
                            textcoords="offset points", ha="right", fontsize=7,
                            color=LEVEL_EDGE[min(lv, 3)])
    for lv in (1, 2, 3):  # label the omega_n floors and n/alpha minima
        if f.applies and f.bounds[lv].lo is not None and not (
                lv == 3 and f.bounds[2].lo == f.bounds[3].lo and not f.bounds[3].lo_strict):
            fl = f.bounds[lv].lo
            x0 = na.bounds[lv].lo if na.applies and na.bounds[lv].lo else x_lo
            ax.annotate(f"ω_n {'>' if f.bounds[lv].lo_strict else '≥'} {fl:g}", (x0, fl),
                        xytext=(3, -9), textcoords="offset points", fontsize=7,
                        color=LEVEL_EDGE[lv])
        if na.applies and na.bounds[lv].lo is not None:
            v = na.bounds[lv].lo
            ax.annotate(f"n/α ≥ {v:g}", (v, y_hi), xytext=(-2, -4), textcoords="offset points",
                        fontsize=7, color=LEVEL_EDGE[lv], rotation=90, ha="right", va="top")
    handles = _trail(ax, chart.points)
    ax.set_xlim(x_lo, x_hi)
    ax.set_ylim(y_lo, y_hi)
    ax.set_xlabel("n/α [g/rad]")
    ax.set_ylabel("short-period natural frequency ω_n,sp [rad/s]")
    fig_no = {"A": 1, "B": 2, "C": 3}[cat]
    ax.set_title(title or f"Short-period frequency, MIL-F-8785C Fig. {fig_no} "
                 f"(Category {cat}, Class {cls})")
    _legend_levels(ax, handles)
    return fig


def dutch_roll_chart(points: HQEvaluation | Sequence[HQEvaluation], mil_class: str | None = None,
                     category: str | None = None, phase: str | None = None,
                     title: str | None = None) -> HQChart:
    """The Dutch-roll chart of ``points`` (:func:`plot_dutch_roll`) as a value."""
    pts = _as_list(points)
    cls, cat = _class_cat(pts, mil_class, category)
    phib = next((p.measurements.dr_phi_beta for p in pts if p.measurements.dr_phi_beta), None)
    trail = _trail_points(pts, lambda p: (p.measurements.dr_omega_n, p.measurements.dr_zeta)
                          if p.measurements.dr_omega_n and p.measurements.dr_zeta is not None
                          else None, "lateral")
    return HQChart("dutch_roll", cls, cat, trail, phase or pts[0].phase,
                   None if phib is None else float(phib), title)


def plot_dutch_roll(points: HQEvaluation | Sequence[HQEvaluation], mil_class: str | None = None,
                    category: str | None = None, phase: str | None = None,
                    title: str | None = None) -> Figure:
    """Dutch-roll zeta_d against omega_nd with the Table VI boundaries (§3.3.1.1).

    The boundaries include the larger-zeta rule (the zeta_d*omega_nd minimum as a hyperbola),
    the omega_nd minimum and, for Class III, the 0.7 cap; the |phi/beta| increment uses the
    first point's |phi/beta| (named in the title).
    """
    return dutch_roll_chart(points, mil_class, category, phase, title).figure()


def _draw_dutch_roll(chart: HQChart) -> Figure:
    cls, cat, phase, phib, title = (chart.mil_class, chart.category, chart.phase,
                                    chart.phi_beta, chart.title)
    vals = [q.values for q in chart.points]
    w_hi = max([3.0] + [1.3 * w for w, _ in vals])
    z_hi = max([0.8] + [1.2 * z for _, z in vals])
    z_lo = min([-0.05] + [z - 0.05 for _, z in vals])
    w = np.linspace(0.02, w_hi, 400)
    z = np.linspace(z_lo, z_hi, 800)
    L = np.full((len(z), len(w)), 4.0)
    req = {lv: np.empty(len(w)) for lv in (1, 2, 3)}
    for j, wj in enumerate(w):
        damp, freq = dutch_roll_bounds(float(wj), phib, cat, cls, phase)
        lv_z = _level_grid(z, damp)
        lv_w = _level_grid(np.array([wj]), freq)[0]
        L[:, j] = np.maximum(lv_z, lv_w)
        for lv in (1, 2, 3):
            req[lv][j] = damp[lv].lo
    W, Z = np.meshgrid(w, z)
    fig, ax = new_figure(1, 1, figsize=(7.0, 5.2), margins=DUTCH_ROLL_MARGINS)
    ax.contourf(W, Z, L, levels=[0.5, 1.5, 2.5, 3.5, 4.5],
                colors=[LEVEL_COLORS[k] for k in (1, 2, 3, 4)], antialiased=False)
    for lv in (1, 2, 3):  # exact boundaries: damping curve from the frequency minimum on
        wmin = dutch_roll_bounds(1.0, phib, cat, cls, phase)[1][lv].lo or 0.0
        ok = w >= wmin
        ax.plot(w[ok], req[lv][ok], color=LEVEL_EDGE[lv], lw=1.3)
        ax.plot([wmin, wmin], [req[lv][ok][0], z_hi], color=LEVEL_EDGE[lv], lw=1.3)
    for k, zw in enumerate((0.05, 0.15, 0.35)):  # reference lines of constant zeta*omega_n
        ax.plot(w, zw / w, ":", color="#777777", lw=0.7)
        zl = z_hi * (0.72 - 0.1 * k)
        ax.annotate(f"ζω_n = {zw:g}", (zw / zl, zl), fontsize=6.5, color="#555555",
                    xytext=(3, 2), textcoords="offset points")
    handles = _trail(ax, chart.points)
    ax.axhline(0.0, color="#444444", lw=0.6)
    ax.set_xlim(0.0, w_hi)
    ax.set_ylim(z_lo, z_hi)
    ax.set_xlabel("Dutch-roll natural frequency ω_nd [rad/s]")
    ax.set_ylabel("Dutch-roll damping ratio ζ_d [-]")
    pb = f", |φ/β| = {phib:.3g}" if phib else ""
    ax.set_title(title or f"Dutch roll, MIL-F-8785C Table VI (Category {cat}, Class {cls}"
                 f"{', ' + phase if phase else ''}{pb})")
    ref = [ax.plot([], [], ":", color="#777777", lw=0.7, label="constant ζω_n")[0]]
    _legend_levels(ax, handles + ref, loc="upper right")
    return fig


def roll_spiral_chart(points: HQEvaluation | Sequence[HQEvaluation],
                      mil_class: str | None = None, category: str | None = None,
                      title: str | None = None) -> HQChart:
    """The roll-mode and spiral chart of ``points`` (:func:`plot_roll_spiral`) as a value:
    per evaluation (tau_R [s], spiral root lambda_s [1/s], stable spiral's t_half [s])."""
    pts = _as_list(points)
    cls, cat = _class_cat(pts, mil_class, category)
    out = []
    for p in pts:
        m = p.measurements
        if m.spiral_stable:
            lam = -LN2 / m.spiral_t_half if m.spiral_t_half else 0.0
        elif m.spiral_t_double:
            lam = LN2 / m.spiral_t_double
        else:
            lam = None
        values = (m.roll_tau, lam, m.spiral_t_half if m.spiral_stable else None)
        out.append(ChartPoint(p.condition, "lateral" in p.closed_axes,
                              tuple(None if v is None else float(v) for v in values)))
    return HQChart("roll_spiral", cls, cat, tuple(out), title=title)


def plot_roll_spiral(points: HQEvaluation | Sequence[HQEvaluation], mil_class: str | None = None,
                     category: str | None = None, title: str | None = None) -> Figure:
    """Roll-mode tau_R (Table VII) and spiral divergence (Table VIII) against their limits.

    The spiral is drawn as its root lambda_s = ln2/T2 [1/s] so that a stable spiral (lambda_s
    < 0, always Level 1) and an unstable one share one axis; the T2 limits become
    lambda_s <= ln2/T2_min.
    """
    return roll_spiral_chart(points, mil_class, category, title).figure()


def _draw_roll_spiral(chart: HQChart) -> Figure:
    cls, cat, pts = chart.mil_class, chart.category, chart.points
    tb = check_roll_mode(1.0, cat, cls).bounds
    sb = check_spiral(100.0, cat).bounds
    fig, (ax1, ax2) = new_figure(1, 2, figsize=(8.5, 4.6), margins=ROLL_SPIRAL_MARGINS)
    n = len(pts)
    xs = np.arange(n)
    labels = [q.condition + ("\n(closed loop)" if q.closed else "") for q in pts]
    # roll mode: log tau axis, Level bands from the maxima
    t_lo, t_hi = 0.05, 30.0
    edges = [t_lo, tb[1].hi, tb[2].hi, tb[3].hi, t_hi]
    for k, lv in enumerate((1, 2, 3, 4)):
        ax1.axhspan(edges[k], edges[k + 1], color=LEVEL_COLORS[lv], zorder=0)
        if lv < 4:
            ax1.axhline(edges[k + 1], color=LEVEL_EDGE[lv], lw=1.2)
            ax1.annotate(f"Level {lv} ≤ {edges[k + 1]:g} s", (n - 0.5, edges[k + 1]),
                         xytext=(-3, -9), textcoords="offset points", ha="right", fontsize=7,
                         color=LEVEL_EDGE[lv])
    ax1.set_yscale("log")
    plain_log_labels(ax1.yaxis)
    tau = [q.values[0] for q in pts]
    # beside the points, clear of the Level labels at the right; above them in a long trail,
    # where the points stand too close for a label between them
    _points(ax1, xs, tau, pts, beside=n <= 2)
    ax1.set_ylim(t_lo, t_hi)
    ax1.set_ylabel("roll-mode time constant τ_R [s]")
    ax1.set_title(f"Roll mode, Table VII (Cat {cat}, Class {cls})")
    # spiral: root ln2/T2
    lam = [q.values[1] for q in pts]
    lim = {lv: LN2 / sb[lv].lo for lv in (1, 2, 3)}
    finite = [v for v in lam if v is not None]
    l_lo = min([-0.02] + [1.3 * v for v in finite if v < 0])
    l_hi = max([1.4 * lim[3]] + [1.3 * v for v in finite if v > 0])
    edges = [l_lo, lim[1], lim[2], lim[3], l_hi]
    for k, lv in enumerate((1, 2, 3, 4)):
        ax2.axhspan(edges[k], edges[k + 1], color=LEVEL_COLORS[lv], zorder=0)
        if lv < 4:
            ax2.axhline(edges[k + 1], color=LEVEL_EDGE[lv], lw=1.2)
            ax2.annotate(f"Level {lv}: T2 > {sb[lv].lo:g} s", (n - 0.5, edges[k + 1]),
                         xytext=(-3, -9), textcoords="offset points", ha="right", fontsize=7,
                         color=LEVEL_EDGE[lv])
    ax2.axhline(0.0, color="#444444", lw=0.8)
    ax2.annotate("stable ↓", (-0.45, 0.0), xytext=(0, -10), textcoords="offset points",
                 fontsize=7, color="#444444")
    texts = []
    for q in pts:
        v, t_half = q.values[1:]
        texts.append(None if v is None else (f"stable, t½ {t_half:.3g} s" if v < 0 and t_half
                                             else f"T2 {LN2 / v:.3g} s" if v > 0
                                             else "neutral"))
    handles = _points(ax2, xs, lam, pts, texts)
    ax2.set_ylim(l_lo, l_hi)
    ax2.set_ylabel("spiral root λ_s = ln2/T2 [1/s]")
    ax2.set_title(f"Spiral, Table VIII (Cat {cat})")
    for ax in (ax1, ax2):
        ax.set_xticks(xs, labels, fontsize=7, rotation=15 if n > 2 else 0)
        ax.set_xlim(-0.5, n - 0.5)
        ax.set_xlabel("flight condition")
        ax.grid(False, axis="x")
    _legend_levels(ax2, handles, loc="upper left")
    fig.suptitle(chart.title or "MIL-F-8785C roll mode and spiral stability", fontsize=10)
    return fig


def _points(ax, xs: np.ndarray, vals: list, pts: tuple[ChartPoint, ...],
            texts: list | None = None, beside: bool = False) -> list:
    """The points, hollow open loop and filled closed loop, each labelled with its value
    (or ``texts``) above it, or with ``beside`` to its left."""
    handles = []
    for closed in (False, True):
        idx = [i for i, q in enumerate(pts) if q.closed == closed and vals[i] is not None]
        if not idx:
            continue
        c = COLORS[1] if closed else COLORS[0]
        xv, yv = xs[idx], [vals[i] for i in idx]
        if len(idx) > 1:
            ax.plot(xv, yv, "-", color=c, lw=0.9)
        handles.append(ax.plot(xv, yv, "o", ms=7, mec=c, mew=1.6, mfc=c if closed else "white",
                               ls="none", zorder=5,
                               label="closed loop" if closed else "open loop")[0])
        for i in idx:
            ax.annotate(texts[i] if texts else f"{vals[i]:.3g} s", (xs[i], vals[i]),
                        xytext=(-8, 0) if beside else (0, 7), textcoords="offset points",
                        fontsize=7, color=c, ha="right" if beside else "center",
                        va="center" if beside else "baseline")
    return handles


_DRAW: dict[str, Callable[[HQChart], Figure]] = {
    "short_period": _draw_short_period, "dutch_roll": _draw_dutch_roll,
    "roll_spiral": _draw_roll_spiral}
