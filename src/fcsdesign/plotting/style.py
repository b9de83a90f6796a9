"""The project's figure style, headless figure creation and atomic, deterministic saving.

Figures are :class:`matplotlib.figure.Figure` objects with an Agg canvas, never pyplot global
state, so plotting works without a display and in threads.  ``save_figure`` writes PNG and
SVG with fixed metadata (no dates) and a fixed ``svg.hashsalt``, so the same data give the
same files.
"""

from __future__ import annotations

import math
import os
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import matplotlib
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.figure import Figure
from matplotlib.ticker import FuncFormatter

from fcsdesign.files import atomic_write

#: Colours (colour-blind-safe Okabe-Ito palette) used across the figures.
COLORS = ("#0072B2", "#D55E00", "#009E73", "#CC79A7", "#E69F00", "#56B4E9", "#F0E442",
          "#000000")
GRID = "#BBBBBB"
CRITICAL = "#D00000"
REQUIREMENT = "#009E73"
#: A value label drawn over curves and grid lines (``ax.annotate(..., **VALUE_LABEL)``): on a
#: translucent white ground, above the curves, arrows and crossover lines.
VALUE_LABEL = {"bbox": {"boxstyle": "square,pad=0.15", "fc": "white", "ec": "none",
                        "alpha": 0.65}, "zorder": 5}

RC = {
    "font.family": "DejaVu Sans",
    "axes.unicode_minus": True,
    "font.size": 9,
    "axes.titlesize": 10,
    "axes.labelsize": 9,
    "legend.fontsize": 8,
    "axes.grid": True,
    "grid.color": "#DDDDDD",
    "grid.linewidth": 0.6,
    "lines.linewidth": 1.4,
    "svg.hashsalt": "fcsdesign",
    "svg.fonttype": "path",
    "path.simplify": False,
    # titles at the top of their axes (the figures put nothing above an axes), not placed by
    # measuring every tick label at each draw (a tenth of a figure's drawing); tick labels
    # as the values themselves, never as an offset ("+2.5e2") that a title could meet
    "axes.titley": 1.0,
    "axes.formatter.useoffset": False,
}


@dataclass(frozen=True)
class Margins:
    """A fixed figure layout [in]: the space outside the grid of axes (for the tick labels,
    axis labels and titles) and between its columns and rows.

    For a figure kind whose decorations have a known extent; the figure is then laid out
    once, when it is created, instead of by constrained layout at every draw (two extra
    measuring passes over every text: a quarter of a report figure's drawing time).
    """

    left: float
    right: float
    bottom: float
    top: float
    wspace: float = 0.0
    hspace: float = 0.0

    def gridspec(self, figsize: tuple[float, float], nrows: int, ncols: int) -> dict[str, float]:
        """The ``GridSpec`` parameters (fractions of the figure and of the mean axes)."""
        w, h = figsize
        aw = (w - self.left - self.right - (ncols - 1) * self.wspace) / ncols
        ah = (h - self.bottom - self.top - (nrows - 1) * self.hspace) / nrows
        return {"left": self.left / w, "right": 1 - self.right / w, "bottom": self.bottom / h,
                "top": 1 - self.top / h, "wspace": self.wspace / aw, "hspace": self.hspace / ah}


def new_figure(nrows: int = 1, ncols: int = 1, figsize: tuple[float, float] = (7.0, 4.5),
               margins: Margins | None = None, **kw) -> tuple[Figure, object]:
    """A headless figure and its axes (``Figure.subplots`` arguments), in the project style:
    laid out by ``margins`` when given, else by constrained layout."""
    with matplotlib.rc_context(RC):
        fig = Figure(figsize=figsize, layout=None if margins else "constrained")
        FigureCanvasAgg(fig)
        if margins is not None:
            kw["gridspec_kw"] = {**margins.gridspec(figsize, nrows, ncols),
                                 **kw.get("gridspec_kw", {})}
        axes = fig.subplots(nrows, ncols, **kw)
    return fig, axes


_SUPERSCRIPT = str.maketrans("-0123456789", "⁻⁰¹²³⁴⁵⁶⁷⁸⁹")


def log_label(x: float, pos: int | None = None) -> str:
    """A log-axis tick label in plain text: 0.001 … 1000 as decimals, other decades as 10⁴,
    10⁻⁴ (Unicode superscripts, no wider than the decimals), anything else as 2e+04."""
    if not x > 0:
        return ""
    if 1e-3 <= x < 1e4:
        return f"{x:g}"
    e = round(math.log10(x))
    return "10" + str(e).translate(_SUPERSCRIPT) if math.isclose(x, 10.0**e) else f"{x:.0e}"


def plain_log_labels(*axes) -> None:
    """Label the major ticks of the given log-scale axes (``ax.xaxis``, ``ax.yaxis``) with
    :func:`log_label`, after the scale is set: the same values as matplotlib's default
    ``10^k`` labels without typesetting each one as mathtext (a tenth of a Bode figure's
    drawing time)."""
    for axis in axes:
        axis.set_major_formatter(FuncFormatter(log_label))


def drawn(figure: Any) -> Any:
    """``figure`` itself (a matplotlib Figure), or the Figure it draws now when it is a
    deferred plotting call (``functools.partial(plot_bode, …)``)."""
    return figure() if callable(figure) else figure


def unclutter(labels, pad_pt: float = 2.0, max_moves: int = 6) -> None:
    """Keep annotations apart: each label of ``labels`` (``Annotation`` objects placed in
    offset points, in order) that overlaps one placed before it moves by its own height, down
    or up (the nearest free place first, inside its axes), at most ``max_moves`` heights.
    Labels that overlap nothing stay where they are. Call it once the axes are complete
    (their limits decide where the labels fall)."""
    labels = [t for t in labels if t.get_text()]
    if len(labels) < 2:
        return
    fig = labels[0].figure
    renderer = fig.canvas.get_renderer()
    to_pt = 72.0 / fig.dpi
    for ax in {id(t.axes): t.axes for t in labels if t.axes is not None}.values():
        ax.viewLim  # noqa: B018 - autoscaled now, as at the draw (a property with that effect)
        ax.apply_aspect()  # an equal-aspect axes takes its drawn size

    def box(t):
        return t.get_window_extent(renderer).padded(pad_pt / to_pt / 2)

    placed = []
    for t in labels:
        x0, y0 = t.xyann
        b = box(t)
        frame = t.axes.bbox if t.axes is not None else fig.bbox
        if any(b.overlaps(p) for p in placed):
            step = b.height * to_pt
            for k in range(1, 2 * max_moves + 1):
                t.xyann = (x0, y0 + (k + 1) // 2 * step * (-1 if k % 2 else 1))  # -1, +1, -2 ..
                b = box(t)
                if frame.y0 <= b.y0 and b.y1 <= frame.y1 and not any(b.overlaps(p)
                                                                     for p in placed):
                    break
            else:
                t.xyann = (x0, y0)  # no free place: where it was
                b = box(t)
        placed.append(b)


def style_axes(ax) -> None:
    """Apply the grid and tick style (axes created inside ``new_figure`` already have it)."""
    ax.grid(True, color="#DDDDDD", linewidth=0.6)
    ax.tick_params(labelsize=8)


def save_figure(fig: Figure, path: str | os.PathLike, formats: tuple[str, ...] = ("png", "svg"),
                dpi: int = 150) -> tuple[Path, ...]:
    """Write ``fig`` as ``<path stem>.png`` and ``.svg`` atomically; return the paths.

    Each file is written to a temporary file in the same directory and moved into place
    with ``os.replace``, so a reader never sees a half-written figure.
    """
    p = Path(path)
    stem = p.with_suffix("") if p.suffix.lower() in {".png", ".svg", ".pdf"} else p
    stem.parent.mkdir(parents=True, exist_ok=True)
    written = []
    engine = fig.get_layout_engine()
    meta = {"png": {"Software": "fcsdesign"}, "svg": {"Date": None, "Creator": "fcsdesign"},
            "pdf": {"CreationDate": None, "ModDate": None, "Creator": "fcsdesign"}}
    for fmt in formats:
        target = stem.with_suffix(f".{fmt}")
        def draw(fh, fmt=fmt):
            with matplotlib.rc_context(RC):
                fig.savefig(fh, format=fmt, dpi=dpi, metadata=meta.get(fmt))

        try:
            atomic_write(target, draw)
        except BaseException:
            fig.set_layout_engine(engine)
            raise
        written.append(target)
        if engine is not None and fig.get_layout_engine() is engine:
            fig.set_layout_engine("none")  # the first format laid it out: keep those positions
    fig.set_layout_engine(engine)
    return tuple(written)
