"""The plot of each result type, registered for ``result.plot()`` (:mod:`fcsdesign.plotters`).

Imported by :func:`fcsdesign.plotters.plot` on first use. Each entry maps a result class to
the plotting function that draws it; keyword arguments pass through (``title=`` …).
"""

from __future__ import annotations

from typing import Any

from matplotlib.figure import Figure

from fcsdesign.analysis.frequency import Bode, Nichols, Nyquist
from fcsdesign.analysis.modes import ModeTable
from fcsdesign.analysis.rootlocus import RootLocus
from fcsdesign.analysis.time import TimeResponse
from fcsdesign.design.evaluate import DesignResult
from fcsdesign.errors import FcsError
from fcsdesign.plotters import register
from fcsdesign.plotting.bode import plot_bode
from fcsdesign.plotting.design import design_figures
from fcsdesign.plotting.hq import plot_dutch_roll, plot_roll_spiral, plot_short_period
from fcsdesign.plotting.modes import plot_modes
from fcsdesign.plotting.nichols import plot_nichols
from fcsdesign.plotting.nyquist import plot_nyquist
from fcsdesign.plotting.rootlocus import plot_root_locus
from fcsdesign.plotting.time import plot_step
from fcsdesign.requirements import HQEvaluation

HQ_CHARTS = {"dutch_roll": plot_dutch_roll, "roll_spiral": plot_roll_spiral,
             "short_period": plot_short_period}


def plot_hq(ev: HQEvaluation, chart: str | None = None, **kwargs: Any) -> Figure:
    """The MIL-F-8785C chart of an evaluation.

    Parameters
    ----------
    ev : HQEvaluation
        One condition's evaluation.
    chart : {"dutch_roll", "roll_spiral", "short_period"}, optional
        Which chart; default: the Dutch-roll chart when the lateral modes were measured,
        else the short-period chart.
    **kwargs
        Passed to the chart function (``title=`` …).

    Returns
    -------
    matplotlib.figure.Figure
        The chart with the Level regions.
    """
    if chart is None:
        chart = "dutch_roll" if ev.measurements.dr_zeta is not None else "short_period"
    if chart not in HQ_CHARTS:
        raise FcsError(f"chart = {chart!r}; expected one of {sorted(HQ_CHARTS)}")
    return HQ_CHARTS[chart](ev, **kwargs)


def plot_design(result: DesignResult, name: str | None = None) -> Any:
    """The figures of an evaluated design (:func:`fcsdesign.plotting.design.design_figures`).

    Parameters
    ----------
    result : DesignResult
        The evaluated design.
    name : str, optional
        One figure by its name (``"root_locus"``, ``"bode_<loop>"``, ``"demo_<demo>_<output>"``
        …); default: all of them.

    Returns
    -------
    matplotlib.figure.Figure or list of DesignFigure
        The named figure, or every :class:`~fcsdesign.plotting.design.DesignFigure` (its
        ``draw()`` gives the Figure).
    """
    figs = design_figures(result)
    if name is None:
        return figs
    for f in figs:
        if f.name == name:
            return f.draw()
    raise FcsError(f"{result.design.name}: no figure {name!r}; expected one of "
                   f"{[f.name for f in figs]}")


def _step(r: TimeResponse, *args: Any, **kwargs: Any) -> Figure:
    return plot_step(r, *args, **kwargs)


register(ModeTable, plot_modes)
register(RootLocus, plot_root_locus)
register(Bode, plot_bode)
register(Nyquist, plot_nyquist)
register(Nichols, plot_nichols)
register(TimeResponse, _step)
register(HQEvaluation, plot_hq)
register(DesignResult, plot_design)

__all__ = ["HQ_CHARTS", "plot_design", "plot_hq"]
