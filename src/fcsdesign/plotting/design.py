"""The standard figures of an evaluated design: root locus, Bode, Nyquist, Nichols at every
loop break, the demonstrations, and the design's own extra figures — each a
:class:`DesignFigure` carrying its metadata (kind, loop, demonstration, caption), so the report
groups and captions them without looking inside the drawing.

Everything is drawn from what the evaluation computed (the broken loops and demonstrations of
:class:`fcsdesign.design.evaluate.ClosedLoop`); nothing is broken or simulated again. The
standard figures are deferred plotting calls (``functools.partial`` of a ``plot_*`` function
and its data), drawn by :meth:`DesignFigure.draw`: ``check`` draws none of them, and the
report's figure cache (:mod:`fcsdesign.report.cache`) knows a figure by its call.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from functools import partial
from pathlib import Path

from matplotlib.figure import Figure

from fcsdesign.analysis.frequency import bode, nichols, nyquist
from fcsdesign.analysis.rootlocus import root_locus
from fcsdesign.conventions import unit
from fcsdesign.design.evaluate import DesignResult
from fcsdesign.plotting.bode import plot_bode
from fcsdesign.plotting.nichols import plot_nichols
from fcsdesign.plotting.nyquist import plot_nyquist
from fcsdesign.plotting.rootlocus import plot_root_locus
from fcsdesign.plotting.style import drawn, save_figure
from fcsdesign.plotting.time import plot_step

#: Report section of each figure kind (anything else goes with the time responses).
SECTIONS = {"root_locus": "root_locus", "bode": "frequency", "nyquist": "frequency",
            "nichols": "frequency", "hq": "hq_charts"}


@dataclass(frozen=True)
class DesignFigure:
    """One figure of a design: a unique ``name`` (its file name), the matplotlib ``figure``
    or a call that draws it (``functools.partial(plot_bode, data, …)``: :meth:`draw`), the
    ``caption`` the report prints, its ``kind`` (``root_locus``, ``bode``, ``nyquist``,
    ``nichols``, ``step``, ``time``, ``spectrum``, ``hq`` …) and what it shows (``loop``,
    ``demonstration``)."""

    name: str
    figure: Figure | Callable[[], Figure]
    caption: str
    kind: str = "time"
    loop: str | None = None
    demonstration: str | None = None

    @property
    def section(self) -> str:
        """The report section: ``root_locus``, ``frequency``, ``time`` or ``hq_charts``."""
        return SECTIONS.get(self.kind, "time")

    def draw(self) -> Figure:
        """The matplotlib Figure: ``figure`` itself, or drawn now by calling it."""
        return drawn(self.figure)


def design_figures(result: DesignResult) -> list[DesignFigure]:
    """Every figure of one evaluated design, in report order (deterministic)."""
    d = result.design
    cl = result.closed_loop
    figs: list[DesignFigure] = []
    if d.root_locus is not None:
        signal, gain_name = d.root_locus
        L = cl.loop_transfer(signal)
        k = abs(d.gains.get(gain_name, 1.0)) or 1.0
        rl = root_locus(L / k if k != 1.0 else L, sign=1)
        figs.append(DesignFigure("root_locus", partial(
            plot_root_locus, rl, chosen=[k], title=f"{d.title}: root locus at {signal} (gain "
                                                   f"{gain_name}, chosen |K| = {k:.3g})"),
            f"{d.title}: root locus of the loop broken at {signal} against the gain "
            f"{gain_name} (chosen |K| = {k:.3g})", kind="root_locus", loop=signal))
    for m in result.margins.loops if result.margins else ():
        L = cl.loop_transfer(m.name)
        figs += [
            DesignFigure(f"bode_{m.name}", partial(
                plot_bode, bode(L), m, title=f"{d.title}: Bode, loop broken at {m.name}"),
                f"Bode diagram of the loop broken at {m.name}", kind="bode", loop=m.name),
            DesignFigure(f"nyquist_{m.name}", partial(
                plot_nyquist, nyquist(L), m, title=f"{d.title}: Nyquist, loop at {m.name}"),
                f"Nyquist diagram of the loop broken at {m.name}", kind="nyquist",
                loop=m.name),
            DesignFigure(f"nichols_{m.name}", partial(
                plot_nichols, nichols(L), title=f"{d.title}: Nichols, loop at {m.name}"),
                f"Nichols chart of the loop broken at {m.name}", kind="nichols", loop=m.name),
        ]
    for r in result.demonstrations:
        demo = r.demonstration
        u = unit(r.output)
        ylabel = f"{r.output} [{u}]" if u else r.output
        title = f"{d.title}: {demo.description or demo.name}"
        figs.append(DesignFigure(
            f"demo_{demo.name}_{r.output}",
            partial(plot_step, [(f"{r.output}", r.response, r.metrics)], title=title,
                    ylabel=ylabel),
            f"{title}: {ylabel}", kind="step", demonstration=demo.name))
    if d.extra_figures is not None:
        figs += list(d.extra_figures(result))
    return figs


def write_design_figures(result: DesignResult, out_dir: str | Path,
                         formats: tuple[str, ...] = ("png", "svg")) -> list[Path]:
    """Write every figure under ``out_dir`` in ``formats``; return the paths."""
    out = Path(out_dir)
    paths: list[Path] = []
    for f in design_figures(result):
        paths += list(save_figure(f.draw(), out / f.name, formats))
    return paths
