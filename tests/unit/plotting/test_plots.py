"""Figures for the acceptance cases render headless to PNG/SVG, with title, labelled axes
and a legend, deterministically (same data -> same SVG bytes)."""

from __future__ import annotations

import control as ct
import numpy as np
import pytest
from matplotlib.figure import Figure

from fcsdesign.analysis.frequency import bode, nichols, nyquist
from fcsdesign.analysis.margins import margins
from fcsdesign.analysis.rootlocus import root_locus
from fcsdesign.analysis.time import step, step_metrics
from fcsdesign.plotting import (
    PoleRegion,
    plot_bode,
    plot_nichols,
    plot_nyquist,
    plot_root_locus,
    plot_step,
    save_figure,
)

s = ct.tf("s")
G = ct.tf(-(1.158 * s**2 + 0.3545 * s + 0.003873) / (
    s**4 + 0.750468 * s**3 + 0.935494 * s**2 + 9.463020e-3 * s + 4.195875e-3),
    inputs="delta_e", outputs="theta")
LOOPS = {
    "seiler1": 25 / (s**3 + 10 * s**2 + 10 * s + 10),
    "seiler2": 6.25 * (s + 3) * (s + 5) / (s * (s + 1) ** 2 * (s**2 + 0.18 * s + 100)),
    "unstable_plant": 2 / (s - 1),
    "b747_PI": ct.minreal((-0.5 - 0.5 / s) * G, verbose=False),
}


def _check(fig: Figure, path) -> None:
    assert isinstance(fig, Figure)
    axes = fig.get_axes()
    assert axes
    assert fig.get_suptitle() or any(ax.get_title() for ax in axes)
    assert all(ax.get_ylabel() for ax in axes)  # units in every label ([dB], [deg], [s] ...)
    assert any(ax.get_xlabel() for ax in axes)  # stacked panels share the bottom x label
    assert fig.legends or any(ax.get_legend() is not None for ax in axes)
    png, svg = save_figure(fig, path)
    assert png.stat().st_size > 10_000 and svg.stat().st_size > 10_000
    assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert not list(png.parent.glob(".*.tmp"))  # atomic: no temporary left behind


@pytest.mark.parametrize("name", list(LOOPS))
def test_frequency_figures(name, tmp_path):
    L = LOOPS[name]
    m = margins(L)
    _check(plot_bode(bode(L), m, title=f"Bode {name}"), tmp_path / f"{name}_bode")
    _check(plot_nyquist(nyquist(L), m, title=f"Nyquist {name}"), tmp_path / f"{name}_nyq.png")
    _check(plot_nichols(nichols(L), title=f"Nichols {name}"), tmp_path / f"{name}_nichols")


def test_root_locus_figure(tmp_path):
    rl = root_locus(G, sign=-1, gains=np.concatenate([[0], np.logspace(-3, 2, 500)]))
    fig = plot_root_locus(rl, chosen=[-0.5, -2, rl.gain_for_damping(0.5)],
                          regions=[PoleRegion("zeta >= 0.35", zeta_min=0.35)],
                          xlim=(-3, 0.5), ylim=(-3, 3), zoom=((-0.12, 0.02), (-0.25, 0.25)))
    _check(fig, tmp_path / "rlocus")


def test_step_figures(tmp_path):
    cases = []
    for lab, J in (("P -0.5", -0.5), ("PI", -0.5 - 0.5 / s), ("PID Kd -2", -0.5 - 0.5 / s - 2 * s)):
        T = ct.feedback(ct.minreal(J * G, verbose=False), 1)
        r = step(T, T=120.0)
        cases.append((lab, r, step_metrics(r)))
    _check(plot_step(cases, title="B-747 pitch attitude"), tmp_path / "b747_step")
    for name, sys in (("unstable", 1 / (s - 0.5)), ("undamped", 1 / (s**2 + 1)),
                      ("nmp", (1 - s) / (s + 1) ** 2)):
        r = step(sys)
        _check(plot_step(r, step_metrics(r), title=f"step {name}"), tmp_path / name)


def test_svg_is_deterministic(tmp_path):
    L = LOOPS["seiler1"]
    m = margins(L)
    a = save_figure(plot_bode(bode(L), m), tmp_path / "a")[1].read_bytes()
    b = save_figure(plot_bode(bode(L), m), tmp_path / "b")[1].read_bytes()
    assert a == b
    assert b"<dc:date>" not in a


def test_fixed_margins_place_the_axes_in_inches():
    from fcsdesign.plotting.style import Margins, new_figure

    m = Margins(left=0.8, right=0.2, bottom=0.5, top=0.3, wspace=0.6, hspace=0.4)
    fig, axes = new_figure(2, 2, figsize=(8.0, 6.0), margins=m)
    assert fig.get_layout_engine() is None  # laid out once, not at every draw
    w, h = fig.get_size_inches()
    (a, b), (c, _) = axes
    pa, pb, pc = (x.get_position() for x in (a, b, c))
    np.testing.assert_allclose([pa.x0 * w, (1 - pb.x1) * w, (1 - pa.y1) * h, pc.y0 * h],
                               [0.8, 0.2, 0.3, 0.5])
    np.testing.assert_allclose([(pb.x0 - pa.x1) * w, (pa.y0 - pc.y1) * h], [0.6, 0.4])


def test_log_labels_are_plain_text_with_the_decade_values():
    from fcsdesign.plotting.style import log_label, new_figure, plain_log_labels

    assert [log_label(x) for x in (1e-3, 0.01, 1.0, 10.0, 1000.0)] == [
        "0.001", "0.01", "1", "10", "1000"]
    assert [log_label(x) for x in (1e4, 1e-4, 1e-6, 2e5, 0.0, -1.0)] == [
        "10⁴", "10⁻⁴", "10⁻⁶", "2e+05", "", ""]
    fig, ax = new_figure()
    ax.loglog([0.01, 100.0], [1e-6, 1.0])
    plain_log_labels(ax.xaxis, ax.yaxis)
    fig.canvas.draw()
    shown = [t.get_text() for t in ax.get_xticklabels() if t.get_text()]
    assert {"0.01", "0.1", "1", "10", "100"} <= set(shown)
    assert not any("$" in t.get_text() for t in ax.get_xticklabels() + ax.get_yticklabels())
