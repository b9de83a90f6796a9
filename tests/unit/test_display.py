"""Rich displays (issue 18 item 5): ``_repr_html_`` tables with units and Level colours, and
``result.plot()`` through the plotting layer's registry.

Reference values: the B-747 cruise lateral modes of Heffley & Jewell, NASA CR-2144 (1972), as
reproduced by Etkin & Reid (1996) §6.9 (Dutch roll -0.0330 ± 0.9465i 1/s, zeta 0.035: Level 3
for Class III, Category B, MIL-F-8785C §3.3.1.1 Table VI); tests/reference checks the values,
these tests check that the tables show them.
"""

from __future__ import annotations

import re
import xml.etree.ElementTree as ET

import numpy as np
import pytest
from matplotlib.figure import Figure

import fcsdesign
from fcsdesign import display, plotters
from fcsdesign.design.scripts import run_script
from fcsdesign.errors import FcsError
from tests.conftest import ROOT
from tests.unit.report.report_helpers import write_fast_script


def _parse(html: str) -> ET.Element:
    """The HTML parsed as XML: valid markup (balanced tags, quoted attributes, escaped text)."""
    return ET.fromstring(html)


def _cells(root: ET.Element) -> list[str]:
    return ["".join(td.itertext()) for td in root.iter("td")]


@pytest.fixture(scope="module")
def lat(b747):
    return fcsdesign.lateral(b747)


def test_mode_table_shows_eigenvalues_and_units(lat):
    table = fcsdesign.modes(lat)
    root = _parse(table._repr_html_())
    heads = ["".join(th.itertext()) for th in root.iter("th")]
    assert "eigenvalue(s) [1/s]" in heads and "ω_n [rad/s]" in heads and "T [s]" in heads
    cells = _cells(root)
    assert "dutch roll" in cells and "roll" in cells and "spiral" in cells
    dr = next(c for c in cells if "±" in c)
    re_, im = re.match(r"−([\d.]+) ± ([\d.]+)i", dr).groups()
    assert float(re_) == pytest.approx(0.0330, rel=2e-3)
    assert float(im) == pytest.approx(0.9465, rel=2e-3)
    assert "0.03489" in cells  # zeta of the Dutch roll, 4 significant digits


def test_unstable_mode_row_is_coloured_and_text_is_escaped():
    A = np.array([[0.5, 0.0], [0.0, -2.0]])
    root = _parse(fcsdesign.modes(A, states=["<x>", "y&z"])._repr_html_())
    caption = "".join(root.find(".//caption").itertext())
    assert "unstable" in caption and "<x>, y&z" in caption  # escaped in the markup, intact here
    rows = [list(tr.iter("td")) for tr in root.iter("tr")][1:]
    by_eig = {"".join(r[1].itertext()): r for r in rows}
    assert display.FAIL_BG in by_eig["0.5"][1].get("style")  # Re > 0: the failure colour
    assert display.FAIL_BG not in by_eig["−2"][1].get("style")


def test_hq_evaluation_colours_levels_as_the_report(b747):
    ev = fcsdesign.evaluate_condition(b747)
    root = _parse(ev._repr_html_())
    rows = {r[0]: r for r in ([("".join(td.itertext()), td.get("style")) for td in tr.iter("td")]
                              for tr in root.iter("tr")) if r}
    rows = {k[0]: v for k, v in rows.items()}
    level = {name: cells[4] for name, cells in rows.items()}
    assert level["dutch_roll_damping"][0] == "3"
    assert display.WARN_BG in level["dutch_roll_damping"][1]
    assert level["phugoid"][0] == "1" and display.PASS in level["phugoid"][1]
    assert "Class III, Category B" in "".join(root.find(".//caption").itertext())


def test_report_colours_are_the_report_stylesheet():
    css = (ROOT / "src/fcsdesign/report/templates/style.css").read_text()
    assert re.search(r"--pass:\s*(#\w+)", css).group(1) == display.PASS
    assert re.search(r"--fail:\s*(#\w+)", css).group(1) == display.FAIL
    assert re.search(r"--rule:\s*(#\w+)", css).group(1) == display.RULE
    assert f"tr.warn td {{ background: {display.WARN_BG}; }}" in css
    assert f"tr.fail td {{ background: {display.FAIL_BG}; }}" in css


def test_loop_margins_and_step_metrics_tables(lat):
    m = fcsdesign.margins(-1.0 * _tf(lat), name="r")
    root = _parse(m._repr_html_())
    cells = _cells(root)
    assert "phase margin" in cells and "delay margin" in cells
    assert any(c.endswith(" deg") for c in cells) and any(c.endswith(" dB") or c == "∞"
                                                          for c in cells)
    lon = fcsdesign.longitudinal(fcsdesign.load_aircraft(ROOT / "aircraft_data/b747_cruise.yaml"))
    s = fcsdesign.step_metrics(lon, input="delta_e", output="theta", T=600.0)
    cells = _cells(_parse(s._repr_html_()))
    assert cells[:2] == ["status", s.status] and "s" in cells and "% of |y_ss|" in cells


def _tf(lat):
    """r/delta_r of the lateral plant (a rudder-to-yaw-rate loop, for the margin tables)."""
    return fcsdesign.transfer_function(lat, "delta_r", "r").to_control()


def test_design_result_display_and_plot(tmp_path):
    o = run_script(write_fast_script(tmp_path, "pitch_fixed", "Pitch hold (fixed)"))
    assert o.ok, o.error
    root = _parse(o.result._repr_html_())
    text = "".join(root.itertext())
    assert "PASS: all requirements met" in text and "k_p" in text and "theta_meas" in text
    fig = o.result.plot(name="root_locus")
    assert isinstance(fig, Figure)
    with pytest.raises(FcsError, match="no figure 'nope'"):
        o.result.plot(name="nope")


def test_plot_dispatches_through_the_plotting_layer(lat, b747):
    L = -1.0 * _tf(lat)
    assert isinstance(fcsdesign.root_locus(L).plot(), Figure)
    assert isinstance(fcsdesign.bode(L).plot(title="Bode"), Figure)
    assert isinstance(fcsdesign.nyquist(L).plot(), Figure)
    ev = fcsdesign.evaluate_condition(b747)
    assert isinstance(ev.plot(), Figure) and isinstance(ev.plot(chart="short_period"), Figure)
    with pytest.raises(FcsError, match="expected one of"):
        ev.plot(chart="cap")
    fig = fcsdesign.modes(fcsdesign.longitudinal(b747)).plot()
    assert isinstance(fig, Figure) and len(fig.axes) == 2  # phugoid 0.067 vs short period 0.96
    labels = {t.get_text() for ax in fig.axes for t in ax.texts}
    assert {"phugoid", "short period"} <= labels
    with pytest.raises(FcsError, match="no plot for a LoopMargins"):
        plotters.plot(fcsdesign.margins(L))
