"""Static figures: titled, labelled axes with units, one legend entry per curve."""

from __future__ import annotations

import numpy as np

import fcsdesign
from fcsdesign.plotting.static import stick_force_figure, trim_curves_figure, turn_sweep_figure
from fcsdesign.statics import coefficients, trim_table, turn_sweep
from tests.conftest import DATA


def test_trim_and_turn_figures():
    a = fcsdesign.load_aircraft(DATA / "navion.yaml")
    cond = a.condition()
    t = trim_table(coefficients(a), cond, np.linspace(0.8, 1.4, 5) * cond.V, (-0.05, 0, 0.05))
    fig = trim_curves_figure(t)
    ax1, ax2 = fig.axes
    assert "[deg]" in ax1.get_ylabel() and "[m/s]" in ax2.get_xlabel()
    assert ax1.get_title() and len(ax1.get_legend().get_texts()) == 3
    assert len(ax1.lines[0].get_xdata()) == 5
    fig = turn_sweep_figure(turn_sweep(a, phi_deg=(0, 30, 60)))
    ax = fig.axes[0]
    assert "bank angle" in ax.get_xlabel() and "[deg]" in ax.get_ylabel()
    assert len(ax.get_legend().get_texts()) == 5 and ax.get_title()


def test_stick_force_figure():
    V = np.linspace(40, 80, 9)
    fig = stick_force_figure(V, {"CG h = 0.25": 1.0 - (V / 60) ** 2}, 60.0)
    ax = fig.axes[0]
    assert "[N]" in ax.get_ylabel() and ax.get_title()
    assert len(ax.get_legend().get_texts()) == 2
