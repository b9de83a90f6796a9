"""A sweep of controllers/pitch_attitude.py over the JSBSim 737 grid (3 altitudes x 4 true
airspeeds, as tests/jsbsim/test_jsbsim_grid.py) with one fixed gain set (the tuned B-747
cruise gains: the fixed-gain check of the design over this envelope): the Level carpet has
dims altitude_ft x speed_kt, 12 cells, each a Level 1..4 or not evaluated with its explicit
reason (the untrimmable corner FL350 / 250 kt TAS), the carpet figure draws exactly those
Levels, and the report shows the sweep section with the Level table and the carpet.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

pytest.importorskip("jsbsim", reason="needs the optional jsbsim extra "
                    "(pip install 'fcsdesign[jsbsim]')")

from fcsdesign.plotting.sweep import plot_level_carpet  # noqa: E402
from fcsdesign.report.model import FigureBlock, Table  # noqa: E402
from fcsdesign.report.sweep import sweep_section  # noqa: E402
from fcsdesign.sweep import level_map, sweep  # noqa: E402

pytestmark = [pytest.mark.jsbsim, pytest.mark.slow]  # 12 JSBSim trims: ~10 s here

ROOT = Path(__file__).resolve().parents[2]
PITCH = str(ROOT / "controllers" / "pitch_attitude.py")
GRID = "737:5000,20000,35000:250,350,400,450"
PITCH_GAINS = {"k_p": -1.499238917072617, "k_i": -0.2250000000002781,
               "k_q": -0.6388274195733624}


@pytest.fixture(scope="module")
def ds():
    return sweep(PITCH, grid=GRID, gains=PITCH_GAINS)


def test_level_carpet_over_the_737_grid(ds):
    lm = level_map(ds)
    assert lm.dims == ("altitude_ft", "speed_kt") and lm.size == 12
    assert ds["altitude_ft"].values.tolist() == [5000.0, 20000.0, 35000.0]
    assert ds["speed_kt"].values.tolist() == [250.0, 350.0, 400.0, 450.0]
    reason = ds["reason"].values
    for i in range(3):
        for j in range(4):
            v = float(lm.values[i, j])
            if np.isfinite(v):
                assert v in (1.0, 2.0, 3.0, 4.0) and reason[i, j] == ""
            else:
                assert reason[i, j], (i, j)  # never a silent NaN
    assert "cannot be trimmed" in reason[2, 0] and not np.isfinite(lm.values[2, 0])
    assert int(np.isfinite(lm.values).sum()) == 11
    # the untrimmable point keeps its requested coordinates (ISA Mach: 250 kt at FL350)
    assert float(ds["mach"][2, 0]) == pytest.approx(250 * 1852 / 3600 / 296.54, rel=2e-3)
    fig = plot_level_carpet(ds)
    drawn = sorted(int(t.get_text()) for t in fig.axes[0].texts if t.get_text().isdigit())
    assert drawn == sorted(int(v) for v in lm.values.ravel() if np.isfinite(v))


def test_report_shows_the_carpet(ds):
    sec = sweep_section(ds)
    lv = next(b for b in sec.blocks if isinstance(b, Table) and b.id == "sweep_levels")
    assert lv.header == ("altitude [ft]", "250 kt", "350 kt", "400 kt", "450 kt")
    assert [r[0] for r in lv.rows] == ["5000", "20000", "35000"]
    assert lv.rows[2][1] == "—"  # the untrimmable corner
    lm = level_map(ds).values
    assert lv.rows[0][1:] == tuple(str(int(v)) for v in lm[0])
    figs = {b.name for b in sec.blocks if isinstance(b, FigureBlock)}
    assert "sweep_level_carpet" in figs
    reasons = next(b for b in sec.blocks if isinstance(b, Table) and b.id == "sweep_reasons")
    assert reasons.rows[0][1] == "1" and "cannot be trimmed" in reasons.rows[0][0]


def test_design_report_with_the_sweep(ds):
    import runpy

    from fcsdesign.design import evaluate
    from fcsdesign.report.sections import build_report

    t = runpy.run_path(PITCH)["TEMPLATE"]
    result = evaluate(t.design(ROOT / "aircraft_data" / "b737_cruise_jsbsim.yaml",
                               gains=PITCH_GAINS))
    sec = build_report(result, figures=False, sweep=ds).section("sweep")
    assert any(isinstance(b, Table) and b.id == "sweep_levels" and len(b.rows) == 3
               for b in sec.blocks)
