"""``fcsdesign tune`` as a user runs it: the gains file it writes (one entry with the tuner's
record, read back by ``check --gains``), its ``--json`` object, and exit 1 with nothing written
when the tuner cannot reach Level 1.

Airplane: the shipped Navion (Nelson 1998 App. B; its bare Dutch roll is already Level 1 for
Class I, so the yaw damper's least over-design sits at the gains' lower bounds). The case the
tuner cannot bring into Level 1 is the yaw damper asked for closed-loop decay rates > 100 1/s."""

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


UNREACHABLE = """
import dataclasses, importlib.util
from fcsdesign.design import PoleSpec

spec = importlib.util.spec_from_file_location("yaw_damper", {path!r})
yd = importlib.util.module_from_spec(spec)
spec.loader.exec_module(yd)
TEMPLATE = dataclasses.replace(
    yd.TEMPLATE, name="yaw_damper_zeta", stored=None,
    requirements=lambda plant: (PoleSpec(min_sigma=100.0, source="unreachable"),))
design = TEMPLATE.design
"""


def test_tune_short_of_level_1_exits_1_and_writes_nothing(tmp_path, capsys):
    """A requirement no gain meets: every closed-loop pole of the yaw damper decaying faster
    than 100 1/s (the spiral and the washout stay slow whatever the gains)."""
    script = tmp_path / "yaw_damper_zeta.py"
    script.write_text(UNREACHABLE.format(path=YAW))
    out = tmp_path / "yd.gains.yaml"
    code = main(["tune", str(script), "--aircraft", NAVION, "-o", str(out), "-q"])
    err = capsys.readouterr().err
    assert code == 1 and not out.exists()
    assert "FAILED: tune: Navion" in err and "outside Level 1" in err
    assert "not written" in err
