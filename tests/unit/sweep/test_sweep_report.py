"""Pictures and report of a sweep: the carpets show the Dataset's own numbers (the Level in
each cell equals :func:`fcsdesign.sweep.level_map`), every axis is labelled with its units,
the histograms carry the requirement's limit (MIL-F-9490D: 6 dB, 45 deg), the report section
holds the summary table rows of :func:`fcsdesign.sweep.summarize`, and the output folder
holds the Dataset, the CSV, the PNGs and the page, never over a user's file.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from fcsdesign.plotting.sweep import (
    plot_level_carpet,
    plot_margin_carpet,
    plot_margin_histogram,
    plot_pole_cloud,
    sweep_figures,
)
from fcsdesign.report.model import Table
from fcsdesign.report.sweep import (
    CSV,
    HTML,
    NETCDF,
    sweep_report,
    sweep_section,
    write_sweep_outputs,
)
from fcsdesign.report.writer import OutputConflict
from fcsdesign.sweep import level_map, read_netcdf, summarize, sweep

ROOT = Path(__file__).resolve().parents[3]
YAW = str(ROOT / "controllers" / "yaw_damper.py")
PITCH = str(ROOT / "controllers" / "pitch_attitude.py")
DATA = ROOT / "aircraft_data"
YAW_GAINS = {"k_r": 0.9219084297671045, "tau_w": 2.118427885676545}
PITCH_GAINS = {"k_p": -1.499238917072617, "k_i": -0.2250000000002781,
               "k_q": -0.6388274195733624}


@pytest.fixture(scope="module")
def mc():
    return sweep(YAW, monte_carlo=30, seed=3, gains=YAW_GAINS)


@pytest.fixture(scope="module")
def files():
    return sweep(PITCH, aircraft=sorted(DATA.glob("*.yaml")), gains=PITCH_GAINS,
                 monte_carlo=4, seed=1)


def _labelled(fig) -> None:
    for ax in fig.axes:
        if ax.get_label() == "<colorbar>":
            assert "[" in ax.get_ylabel(), ax.get_ylabel()
            continue
        assert "[" in ax.get_xlabel() and "[" in ax.get_ylabel(), (ax.get_xlabel(),
                                                                   ax.get_ylabel())
        assert ax.get_title(), "no title"


def test_level_carpet_cells_equal_the_level_map(files):
    fig = plot_level_carpet(files)
    ax = fig.axes[0]
    lm = level_map(files)
    drawn = {(round(t.xy[0], 6), round(t.xy[1], 3)): int(t.get_text()) for t in ax.texts
             if t.get_text().isdigit()}
    want = {(round(float(m), 6), round(float(h), 3)): int(v) for m, h, v in
            zip(files["mach"].values, files["altitude_ft"].values, lm.values, strict=True)}
    assert drawn == want and len(drawn) == 4
    assert ax.get_xlabel() == "Mach number [-]" and ax.get_ylabel() == "altitude [ft]"
    assert ax.get_legend() is not None
    _labelled(fig)


def test_margin_carpet_is_the_worst_over_the_samples(files):
    var = "margins.delta_e_cmd.pm_deg"
    fig = plot_margin_carpet(files, var, 45.0)
    worst = files[var].min("sample").values
    texts = sorted(t.get_text() for t in fig.axes[0].texts if not t.get_text().endswith("kt"))
    assert texts == sorted(f"{v:.3g}" for v in worst)
    assert "phase margin at delta_e_cmd [deg]" in fig.axes[1].get_ylabel()  # colorbar
    _labelled(fig)


def test_histogram_limit_line_and_fail_fraction(mc):
    fig = plot_margin_histogram(mc, "phase_margin@delta_r_cmd")
    ax = fig.axes[0]
    lines = [ln for ln in ax.lines if ln.get_label().startswith("required")]
    assert len(lines) == 1 and lines[0].get_xdata()[0] == pytest.approx(45.0)
    assert ax.get_xlabel() == "phase margin at delta_r_cmd [deg]"
    counts = sum(p.get_height() for p in ax.patches)
    assert counts == 30  # every sample drawn once
    fail = 1 - float(mc["phase_margin@delta_r_cmd.passed"].mean())
    assert f"{100 * fail:.1f} % fail" in ax.get_title()


def test_pole_cloud_has_the_mil_regions_and_every_pole(mc):
    fig = plot_pole_cloud(mc)
    ax = fig.axes[0]
    assert "Class III, Category B" in ax.get_title()  # the B-747 (MIL-F-8785C §3.1.1)
    assert "Dutch roll" in ax.get_title()
    labels = [t.get_text() for t in ax.get_legend().get_texts()]
    assert "Level 1" in labels and f"closed-loop poles ({30 * mc.sizes['pole']})" in labels
    assert len(ax.collections) >= 3  # regions (contourf), boundaries, poles
    _labelled(fig)


def test_every_default_figure_is_labelled(mc, files):
    names = [n for n, _, _ in sweep_figures(mc)]
    assert "pole_cloud" in names and "histogram_gain_margin@delta_r_cmd" in names
    for _, fig, caption in sweep_figures(files):
        assert caption
        _labelled(fig)


def test_section_holds_the_summary_table(mc):
    sec = sweep_section(mc, figures=False)
    s = summarize(mc)
    tab = next(b for b in sec.blocks if isinstance(b, Table) and b.id == "sweep_summary")
    assert len(tab.rows) == len(s.rows)
    by = {(r[0], r[1]): r for r in tab.rows}
    gm = next(r for r in s.rows if r.name == "gain_margin@delta_r_cmd")
    row = by[("gain margin", "delta_r_cmd")]
    assert row[2] == "30" and row[3] == f"{100 * gm.pass_fraction:.1f} %"
    assert row[4] == f"{gm.worst.value:.4g}" and row[5] == "6"
    assert f"sample {gm.worst.point['sample']}" in row[6] and "ΔCn_beta" in row[6]
    lv = next(b for b in sec.blocks if isinstance(b, Table) and b.id == "sweep_levels")
    assert lv.rows[0][-1] == str(int(level_map(mc).values[0]))


def test_report_shows_the_sweep_section(mc):
    import runpy

    from fcsdesign.design import evaluate
    from fcsdesign.report.sections import build_report

    t = runpy.run_path(YAW)["TEMPLATE"]
    result = evaluate(t.design(DATA / "b747_cruise.yaml"))
    report = build_report(result, figures=False, sweep=mc)
    assert report.section("sweep").title == "Envelope and robustness sweep"
    with pytest.raises(KeyError):
        build_report(result, figures=False).section("sweep")


def test_output_folder(mc, tmp_path):
    out = tmp_path / "out"
    written = write_sweep_outputs(mc, out)
    names = {p.name for p in written}
    assert {NETCDF, CSV, HTML, "pole_cloud.png"} <= names
    assert (out / "histogram_gain_margin_at_delta_r_cmd.png").read_bytes()[:4] == b"\x89PNG"
    back = read_netcdf(out / NETCDF)
    assert np.array_equal(back["gain_margin@delta_r_cmd.value"],
                          mc["gain_margin@delta_r_cmd.value"])
    html = (out / HTML).read_text("utf-8")
    assert "Envelope and robustness sweep" in html and "data:image/png;base64," in html
    assert "of 30 points pass every requirement" in html
    rep = sweep_report(mc, figures=False)
    assert rep.n_checks == 30
    write_sweep_outputs(mc, out)  # our own files: replaced
    (out / CSV).write_text("a user's edits\n")
    with pytest.raises(OutputConflict, match="refusing to overwrite"):
        write_sweep_outputs(mc, out)
    assert (out / CSV).read_text() == "a user's edits\n"
