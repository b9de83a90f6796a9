"""The gains files beside the shipped design scripts (written by ``fcsdesign tune``): an entry
for the script's default airplane (the built-in B-747; issue 15), every stored entry carrying
the tuner's record with every hard requirement in Level 1 (worst normalised margin >= 0), and
the report's tuning section drawn from it (the HQ window per condition, the history, the gains
with their units). On an airplane without a stored entry, ``check`` and ``report`` tune."""

from __future__ import annotations

import runpy

import pytest

from fcsdesign.aircraft import load_aircraft
from fcsdesign.design import evaluate
from fcsdesign.report.model import FigureBlock, Table
from fcsdesign.report.sections import build_report
from fcsdesign.tuning.stored import load_gains
from tests.conftest import ROOT

SCRIPTS = sorted(p for p in (ROOT / "controllers").glob("*.py") if not p.name.startswith("_"))
AIRCRAFT = sorted((ROOT / "aircraft_data").glob("*.yaml"))


@pytest.mark.parametrize("script", SCRIPTS, ids=lambda p: p.stem)
def test_stored_gains_with_a_record(script):
    t = runpy.run_path(str(script))["TEMPLATE"]
    gf = load_gains(t.stored)
    stored = {e.aircraft for e in gf.entries}
    default = load_aircraft(ROOT / "aircraft_data" / "b747_cruise.yaml")
    assert default.name in stored, script.stem
    checked = 0
    for f in AIRCRAFT:
        ac = load_aircraft(f)
        if ac.name not in stored:
            continue
        plant = t.plant(ac, None)
        names = [g.name for g in t.free_gains(plant)] + list(t.fixed)
        tuned = gf.tuning_for(t.name, plant, names)
        rec = tuned.record
        assert rec["evaluations"] == len(rec["history"]["worst"]) > 0, (script.stem, ac.name)
        assert rec["worst_margin"] >= 0.0, (script.stem, ac.name)  # tuned into Level 1
        assert plant.condition.name in rec["margins"]
        checked += 1
    assert checked == len(gf.entries)


def test_report_tuning_section_from_the_stored_record():
    t = runpy.run_path(str(ROOT / "controllers" / "yaw_damper.py"))["TEMPLATE"]
    result = evaluate(t.design(ROOT / "aircraft_data" / "navion.yaml"))
    report = build_report(result, figures=True)
    sec = next(s for s in report.sections if s.id == "tuning")
    gains = next(b for b in sec.blocks if isinstance(b, Table) and b.id == "tuned_gains")
    assert {r[0]: r[2] for r in gains.rows} == {"k_r": "rad/(rad/s)", "tau_w": "s"}
    figs = {b.name: b for b in sec.blocks if isinstance(b, FigureBlock)}
    assert {"hq_window", "tuning_history"} <= set(figs)
    # the window's bars are the evaluated rows: one y tick per requirement row
    ax = figs["hq_window"].vector_figure().axes[0]
    labels = [tk.get_text() for tk in ax.get_yticklabels()]
    assert "gain margin (delta_r_cmd)" in labels
    assert len(labels) == len(result.checks)
