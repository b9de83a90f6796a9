"""Tuning over several flight conditions of the JSBSim Boeing 737 (JSBSim's '737' model,
trimmed and linearized on an altitude x airspeed grid by :func:`fcsdesign.jsbsim.grid.
grid_aircraft`; issue 15 acceptance):

* one yaw-damper gain set tuned jointly for three conditions (20 000 ft at 250, 350 and
  450 kt TAS) meets, at each, the MIL-F-8785C Level 1 Dutch roll (Table VI, Class III,
  Category B: zeta_d >= 0.08, zeta_d omega_d >= 0.15 rad/s, omega_d >= 0.4 rad/s) and the
  MIL-F-9490D §3.1.3.6 Table I margins (6 dB, 45 deg), and the report's HQ window has one
  panel per condition;
* a pitch-attitude hold tuned per condition at four grid points spanning the dynamic
  pressure and scheduled on it (linear interpolation; the schedule stored in
  controllers/pitch_attitude.gains.yaml) meets its requirements over the grid and at
  intermediate points it was not tuned at, checked by :func:`fcsdesign.sweep.sweep`.
"""

from __future__ import annotations

import runpy

import pytest

from fcsdesign.design import evaluate
from fcsdesign.report.model import FigureBlock
from fcsdesign.report.sections import build_report
from fcsdesign.tuning.stored import load_gains
from tests.conftest import ROOT

jsbsim = pytest.importorskip("jsbsim")

pytestmark = [pytest.mark.jsbsim, pytest.mark.slow]


def _template(script: str):
    return runpy.run_path(str(ROOT / "controllers" / f"{script}.py"))["TEMPLATE"]


def _grid(altitudes_ft, speeds_kt):
    from fcsdesign.jsbsim.grid import grid_aircraft

    ac, failures = grid_aircraft("737", altitudes_ft, speeds_kt)
    assert not failures, failures
    return ac


def test_yaw_damper_tuned_jointly_for_three_737_conditions():
    t = _template("yaw_damper")
    ac = _grid([20000], [250, 350, 450])
    plants = [t.plant(ac, n) for n in ac.conditions]
    tuning = t.tune(plants, seed=0)
    assert set(tuning.record["margins"]) == set(ac.conditions)
    for plant in plants:
        result = evaluate(t.at(plant, tuning.gains, tuning))
        rows = {(c.requirement, c.loop): c for c in result.checks}
        assert result.passed, (plant.condition.name, [str(c) for c in result.failed])
        dutch = [c for c in result.checks if "dutch_roll" in c.requirement]
        assert len(dutch) == 2 and all(c.passed and c.value == 1 for c in dutch)  # Level 1
        dr = result.closed_loop.modes.dutch_roll
        assert dr.zeta >= 0.08 and dr.zeta * dr.omega_n >= 0.15 and dr.omega_n >= 0.4
        gm = [c for k, c in rows.items() if k[0] == "gain margin"]
        pm = [c for k, c in rows.items() if k[0] == "phase margin"]
        assert gm and pm
        assert all(c.value >= 6.0 for c in gm) and all(c.value >= 45.0 for c in pm)
    # the report's HQ window: one panel per condition of the joint tuning
    report = build_report(evaluate(t.at(plants[0], tuning.gains, tuning)), figures=True)
    sec = next(s for s in report.sections if s.id == "tuning")
    fig = next(b for b in sec.blocks if isinstance(b, FigureBlock) and b.name == "hq_window")
    titles = [ax.get_title() for ax in fig.vector_figure().axes]
    assert len(titles) == 3
    assert all(any(n in title for title in titles) for n in ac.conditions)


def test_pitch_hold_scheduled_on_dynamic_pressure_737():
    """The schedule stored beside the script meets the requirements over the 737 grid
    5000/20000/35000 ft x 250/350/400/450 kt and at points between, which ``sweep`` evaluates
    with the gains interpolated on dynamic pressure. The schedule: ``fcsdesign tune
    controllers/pitch_attitude.py --jsbsim-grid 737:5000,35000:350,450 --schedule
    dynamic_pressure`` (each condition tuned alone), plus the point 20 000 ft / 450 kt
    (q = 17.5 kPa) tuned the same way after this sweep found the four-point schedule short
    there (phugoid zeta 0.289 < 0.3: at nearly the q of 5000 ft / 350 kt the airframe differs,
    so q alone interpolates badly between those two)."""
    from fcsdesign.sweep import sweep

    gf = load_gains(ROOT / "controllers" / "pitch_attitude.gains.yaml")
    sched = next(s for s in gf.schedules if s.variable == "dynamic_pressure")
    assert len(sched.at) == 5 and sched.aircraft.startswith("737")
    # the gains change with dynamic pressure (a schedule, not one gain set)
    assert len({round(g["k_p"], 6) for g in sched.gains}) > 1
    for grid in ("737:5000,20000,35000:250,350,400,450", "737:12500,27500:300,425"):
        ds = sweep(str(ROOT / "controllers" / "pitch_attitude.py"), grid=grid)
        ok = ds["reason"].values == ""
        # every trimmed point evaluated and passed; a point JSBSim cannot trim keeps its reason
        assert ok.sum() >= 4, ds["reason"].to_series().to_dict()
        assert "cannot be trimmed" in " ".join(ds["reason"].values[~ok].ravel()) or ok.all()
        assert ds["passed"].values[ok].all(), ds["passed"].to_series().to_dict()
