"""MIL-F-8785C charts: regions agree with the evaluator, points sit where the numbers are."""

import dataclasses
import io

import numpy as np
import pytest

from fcsdesign.plotting.hq import (
    _level_grid,
    dutch_roll_chart,
    plot_dutch_roll,
    plot_roll_spiral,
    plot_short_period,
    roll_spiral_chart,
    short_period_chart,
)
from fcsdesign.requirements import evaluate_condition
from fcsdesign.requirements import mil_f_8785c as m

B747 = "aircraft_data/b747_cruise.yaml"


@pytest.fixture(scope="module")
def ev():
    return evaluate_condition(B747)


def _marker_xy(ax):
    return [tuple(np.asarray(ln.get_xydata())[0]) for ln in ax.lines if ln.get_marker() == "o"]


def test_short_period_chart(ev):
    fig = plot_short_period(ev)
    ax = fig.axes[0]
    assert "Fig. 2" in ax.get_title() and "Category B" in ax.get_title()
    assert "n/α [g/rad]" in ax.get_xlabel() and "[rad/s]" in ax.get_ylabel()
    assert ax.get_xscale() == "log" and ax.get_yscale() == "log"
    assert ax.get_legend() is not None
    x, y = _marker_xy(ax)[0]
    assert x == pytest.approx(ev.measurements.n_alpha) and y == pytest.approx(0.9616, rel=1e-3)


def test_level_grid_matches_evaluator():
    # the chart's vectorised Level equals the evaluator's Level at random points
    rng = np.random.default_rng(7)
    na = 10 ** rng.uniform(-0.3, 2.3, 200)
    wn = 10 ** rng.uniform(-0.7, 1.5, 200)
    for cat, cls in (("A", "IV"), ("C", "I"), ("C", "III"), ("B", "II-L")):
        grid = _level_grid(wn**2 / na, m.check_cap(1.0, 1.0, cat).bounds)
        f = m.check_short_period_frequency(1.0, cat, cls)
        if f.applies:
            grid = np.maximum(grid, _level_grid(wn, f.bounds))
        n = m.check_n_alpha(10.0, cat, cls)
        if n.applies:
            grid = np.maximum(grid, _level_grid(na, n.bounds))
        for k in range(len(na)):
            checks = [m.check_cap(wn[k], na[k], cat),
                      m.check_short_period_frequency(wn[k], cat, cls),
                      m.check_n_alpha(na[k], cat, cls)]
            assert grid[k] == max(c.level for c in checks if c.applies), (cat, cls, na[k], wn[k])


def test_dutch_roll_chart(ev):
    fig = plot_dutch_roll(ev)
    ax = fig.axes[0]
    assert "Table VI" in ax.get_title() and "|φ/β| = 3.06" in ax.get_title()
    assert "[rad/s]" in ax.get_xlabel() and "ζ_d" in ax.get_ylabel()
    x, y = _marker_xy(ax)[0]
    assert x == pytest.approx(0.9474, rel=1e-3) and y == pytest.approx(0.0349, rel=3e-3)


def test_roll_spiral_chart_and_determinism(ev):
    fig = plot_roll_spiral([ev, ev])
    ax1, ax2 = fig.axes[:2]
    assert "Table VII" in ax1.get_title() and "Table VIII" in ax2.get_title()
    assert "τ_R [s]" in ax1.get_ylabel() and "[1/s]" in ax2.get_ylabel()
    tau = [pt[1] for pt in _marker_xy(ax1)]
    assert tau[0] == pytest.approx(1.776, rel=1e-3)
    lam = [pt[1] for pt in _marker_xy(ax2)]
    assert lam[0] == pytest.approx(-np.log(2) / 95.25, rel=1e-3)  # stable spiral below 0
    pngs = []
    for _ in range(2):
        buf = io.BytesIO()
        plot_roll_spiral(ev).savefig(buf, format="png", metadata={"Software": None})
        pngs.append(buf.getvalue())
    assert pngs[0] == pngs[1]


def test_empty_points_rejected():
    with pytest.raises(ValueError, match="expected at least one"):
        plot_short_period([])


def test_charts_are_values_drawn_once_per_process(ev):
    """A chart is the value of what it shows (plotting.hq.HQChart): an evaluation closed on the
    lateral axis adds nothing to the short-period chart of the bare airframe, so the two charts
    are equal and report.content.hq_png draws the PNG once, the same bytes as a fresh drawing;
    the lateral charts gain the closed-loop point and differ."""
    from fcsdesign.report.content import hq_png
    from fcsdesign.report.raster import figure_png

    lat = dataclasses.replace(ev, closed_axes=("lateral",))
    assert short_period_chart([ev, lat]) == short_period_chart(ev)
    assert dutch_roll_chart([ev, lat]) != dutch_roll_chart(ev)
    assert [q.closed for q in dutch_roll_chart([ev, lat]).points] == [False, True]
    assert roll_spiral_chart([ev, lat]) != roll_spiral_chart([ev, ev])
    hq_png.cache_clear()
    first = hq_png(short_period_chart(ev))
    again = hq_png(short_period_chart([ev, lat]))
    assert again is first and hq_png.cache_info().hits == 1
    assert first == figure_png(plot_short_period(ev))


def test_roll_mode_value_labels_clear_the_level_labels(ev):
    """A closed-loop tau_R just under a Level boundary (2.44 s under the Level 2 limit 3 s, as
    the B-747 gust alleviator's) keeps its value label off the boundary line and apart from
    the boundary's label: the texts of the roll-mode panel keep 3 px between them."""
    closed = dataclasses.replace(ev, closed_axes=("lateral",), measurements=dataclasses.replace(
        ev.measurements, roll_tau=2.44))
    fig = plot_roll_spiral([ev, closed])
    ax = fig.axes[0]
    r = fig.canvas.get_renderer()
    texts = [t for t in ax.texts if t.get_text()]
    values = [t.get_window_extent(r) for t in texts if t.get_text().endswith(" s")
              and not t.get_text().startswith("Level")]
    assert len(values) == 2 and len(texts) == 5
    boxes = [t.get_window_extent(r).expanded(1.0, 1.0).padded(1.5) for t in texts]
    for i, a in enumerate(boxes):
        for b in boxes[i + 1:]:
            assert not a.overlaps(b), (a, b)
    for y in (1.4, 3.0, 10.0):  # the Level boundaries [s]
        py = ax.transData.transform((0.0, y))[1]
        assert all(not (v.y0 < py < v.y1) for v in values), y
