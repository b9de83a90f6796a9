"""plotting.style.unclutter: margin labels at crossovers close together are kept apart.

The altitude hold's h_meas loop (controllers/altitude_hold.py on the B-747) has three phase
crossovers within a decade (0.088, 0.21 and 0.88 rad/s); their GM labels in the Bode and
Nyquist figures overprinted one another before.
"""

from __future__ import annotations

import itertools

from fcsdesign.plotting.style import new_figure, unclutter


def _boxes(ax):
    """The labels' extents as drawn (after the draw's autoscaling and aspect)."""
    ax.figure.canvas.draw()
    r = ax.figure.canvas.get_renderer()
    return [t.get_window_extent(r) for t in ax.texts if t.get_text()]


def test_overlapping_labels_are_stacked_inside_the_axes_and_lone_ones_stay():
    fig, ax = new_figure(1, 1, figsize=(4.0, 3.0))
    ax.set_xlim(0, 10)
    ax.set_ylim(0, 10)
    crowd = [ax.annotate(f"GM +{k}.0 dB", (5.0 + 0.1 * k, 5.0), xytext=(4, 0),
                         textcoords="offset points", fontsize=7) for k in range(3)]
    lone = ax.annotate("PM 45°", (1.0, 9.0), xytext=(4, 0), textcoords="offset points",
                       fontsize=7)
    unclutter([*crowd, lone])
    boxes = _boxes(ax)
    assert len(boxes) == 4
    for a, b in itertools.combinations(boxes, 2):
        assert not a.overlaps(b), (a, b)
    assert crowd[0].xyann == (4, 0) and lone.xyann == (4, 0)  # nothing to avoid: unmoved
    assert all(t.xyann[0] == 4 and t.xyann[1] != 0 for t in crowd[1:])  # moved up or down
    frame = ax.bbox
    assert all(frame.y0 <= b.y0 and b.y1 <= frame.y1 for b in boxes)


def test_labels_stay_inside_an_equal_aspect_axes_as_drawn():
    """An equal-aspect axes shrinks at the draw (the Nyquist zoom): the labels are placed in
    its drawn frame, not in the frame it had before."""
    fig, ax = new_figure(1, 1, figsize=(3.0, 5.0))  # a tall axes: the box shrinks in height
    ax.set_xlim(-2.2, 0.6)
    ax.set_ylim(-1.4, 1.4)
    ax.set_aspect("equal", adjustable="box")
    crowd = [ax.annotate(f"GM +{k}.0 dB", (-0.1 * k, 1.2), xytext=(3, -12),
                         textcoords="offset points", fontsize=7) for k in range(4)]
    unclutter(crowd)
    boxes = _boxes(ax)
    for a, b in itertools.combinations(boxes, 2):
        assert not a.overlaps(b), (a, b)
    frame = ax.bbox
    assert all(frame.y0 <= b.y0 and b.y1 <= frame.y1 for b in boxes)


def test_altitude_hold_h_meas_margin_labels_do_not_overprint():
    from pathlib import Path

    from fcsdesign.design.evaluate import evaluate
    from fcsdesign.design.scripts import build_design, load_script
    from fcsdesign.plotting.design import design_figures

    path = Path(__file__).resolve().parents[3] / "controllers" / "altitude_hold.py"
    figs = {f.name: f.draw() for f in design_figures(evaluate(build_design(load_script(path),
                                                                           path)))}
    for name, panel in (("bode_h_meas", 0), ("nyquist_h_meas", 1)):
        ax = figs[name].axes[panel]
        labels = [t for t in ax.texts if t.get_text().startswith("GM")]
        assert len(labels) == 3, name
        for a, b in itertools.combinations(_boxes(ax), 2):
            assert not a.overlaps(b), (name, a, b)
