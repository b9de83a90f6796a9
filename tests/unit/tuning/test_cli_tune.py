"""``fcsdesign tune`` as a user runs it: the gains file it writes (one entry with the tuner's
record, read back by ``check --gains``), its ``--json`` object, and exit 1 with nothing written
when the tuner cannot reach Level 1.

Airplanes: the shipped Navion (Nelson 1998 App. B; its bare Dutch roll is already Level 1 for
Class I, so the yaw damper's least over-design sits at the gains' lower bounds) and the
shipped JSBSim 737 (the altitude hold, which the tuner does not bring into Level 1 there)."""

from __future__ import annotations

import json

import pytest

from fcsdesign.cli import main
from fcsdesign.tuning.stored import load_gains
from tests.conftest import ROOT

YAW = str(ROOT / "controllers" / "yaw_damper.py")
NAVION = str(ROOT / "aircraft_data" / "navion.yaml")


def test_tune_writes_a_gains_file_that_check_reads(tmp_path, capsys):
    out = tmp_path / "yd.gains.yaml"
    assert main(["tune", YAW, "--aircraft", NAVION, "-o", str(out), "--json"]) == 0
    d = json.loads(capsys.readouterr().out)
    assert set(d) == {"design", "gains_file", "conditions", "seconds"}
    assert d["design"] == "yaw_damper" and d["conditions"][0]["condition"] == "sea_level_cruise"
    gf = load_gains(out)
    (entry,) = gf.entries
    assert entry.aircraft.startswith("Navion") and entry.tuned["worst_margin"] >= 0.0
    assert entry.gains == pytest.approx(d["conditions"][0]["gains"])
    assert main(["check", YAW, "--aircraft", NAVION, "--gains", str(out), "-q"]) == 0


@pytest.mark.slow
@pytest.mark.jsbsim
def test_tune_short_of_level_1_exits_1_and_writes_nothing(tmp_path, capsys):
    out = tmp_path / "alt.gains.yaml"
    code = main(["tune", str(ROOT / "controllers" / "altitude_hold.py"), "--aircraft",
                 str(ROOT / "aircraft_data" / "b737_cruise_jsbsim.yaml"), "-o", str(out), "-q"])
    err = capsys.readouterr().err
    assert code == 1 and not out.exists()
    assert "FAILED: tune: Boeing 737" in err and "outside Level 1" in err
    assert "not written" in err
