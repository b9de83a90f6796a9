"""``fcsdesign sweep``: exit codes (0 every point passes, 1 a point fails, 2 an error, one line,
no traceback), the ``--json`` object (its keys and that its values are the summary of the same
sweep run through the API), ``-q`` silent on stderr, ``--out`` files. Designs: the pitch
attitude hold with its shipped gains on the B-747 cruise; the yaw damper with the tuned gains
k_r = 0.9219, tau_w = 2.118 s under the default uncertainty (Monte Carlo, seed 1).
"""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from fcsdesign.cli import main
from fcsdesign.sweep import summarize, sweep

ROOT = Path(__file__).resolve().parents[3]
YAW = str(ROOT / "controllers" / "yaw_damper.py")
PITCH = str(ROOT / "controllers" / "pitch_attitude.py")
B747 = str(ROOT / "aircraft_data" / "b747_cruise.yaml")
KEYS = {"design", "points", "passed", "failed", "errors", "worst", "seconds"}


@pytest.fixture
def yaw_gains(tmp_path) -> str:
    g = tmp_path / "yaw.gains.yaml"
    g.write_text("format: fcsdesign-gains/1\ndesign: yaw_damper\nentries:\n"
                 "- aircraft: Boeing 747 (cruise, 40 000 ft, M 0.8)\n"
                 "  conditions: [cruise_40kft_M08]\n"
                 "  gains: {k_r: 0.9219084297671045, tau_w: 2.118427885676545}\n"
                 "schedules: []\n")
    return str(g)


def test_every_point_passes_exit_0_and_quiet(capsys):
    rc = main(["sweep", PITCH, "--aircraft", B747, "-q"])
    out, err = capsys.readouterr()
    assert rc == 0, out
    assert err == ""  # -q: no progress bar, no progress lines
    assert "1 points, 1 pass every requirement" in out


def test_json_object_equals_the_summary_and_failures_exit_1(capsys, yaw_gains):
    rc = main(["sweep", YAW, "--monte-carlo", "40", "--seed", "1", "--gains", yaw_gains,
               "--json"])
    out, err = capsys.readouterr()
    assert err == ""  # --json: silent on stderr
    d = json.loads(out)  # exactly one object
    assert set(d) >= KEYS
    want = summarize(sweep(YAW, monte_carlo=40, seed=1, gains=yaw_gains)).to_dict()
    for k in ("design", "points", "passed", "failed", "errors"):
        assert d[k] == want[k], k
    assert d["design"] == "yaw_damper" and d["points"] == 40
    assert d["passed"] + d["failed"] + d["errors"] == 40
    assert rc == (0 if d["passed"] == 40 else 1)
    assert d["failed"] > 0 and rc == 1  # the Monte Carlo leaves Level 1 (Table VI) somewhere
    assert d["worst"] == want["worst"]
    for w in d["worst"]:
        assert {"requirement", "loop", "value", "limit", "point"} <= set(w)
        assert "sample" in w["point"] and "condition" in w["point"]
    gm = next(w for w in d["worst"] if w["requirement"] == "gain margin"
              and w["loop"] == "delta_r_cmd")
    assert gm["limit"] == 6.0 and isinstance(gm["value"], float)
    assert isinstance(d["seconds"], float) and d["seconds"] > 0


def test_errors_exit_2_with_one_line(capsys, tmp_path):
    assert main(["sweep", str(tmp_path / "nope.py"), "-q"]) == 2
    err = capsys.readouterr().err
    assert err.startswith("fcsdesign sweep: error:") and err.count("\n") == 1
    assert "Traceback" not in err
    assert main(["sweep", PITCH, "--jsbsim-grid", "737:high:fast", "-q"]) == 2
    err = capsys.readouterr().err
    assert "--jsbsim-grid" in err and err.count("\n") == 1
    assert main(["sweep", PITCH, "--monte-carlo", "0"]) == 2
    assert "--monte-carlo" in capsys.readouterr().err


def test_points_not_evaluated_are_reported(capsys, tmp_path, yaw_gains):
    unc = tmp_path / "bad.yaml"
    unc.write_text("format: fcsdesign-uncertainty/1\nname: bad Ixz\ndistribution: uniform\n"
                   "parameters:\n  Ixz: {absolute: 6.0e+7}\n")
    rc = main(["sweep", YAW, "--monte-carlo", "12", "--seed", "0", "--uncertainty", str(unc),
               "--gains", yaw_gains, "--json"])
    d = json.loads(capsys.readouterr().out)
    assert rc == 1 and d["errors"] > 0
    assert sum(r["points"] for r in d["reasons"]) == d["errors"]
    assert all("non-physical" in r["reason"] for r in d["reasons"])


def test_out_folder(capsys, tmp_path):
    out = tmp_path / "sw"
    assert main(["sweep", PITCH, "--aircraft", B747, "--out", str(out), "-q"]) == 0
    assert {"sweep.nc", "sweep.csv", "sweep.html"} <= {p.name for p in out.iterdir()}
    (out / "sweep.csv").write_text("mine\n")
    assert main(["sweep", PITCH, "--aircraft", B747, "--out", str(out), "-q"]) == 2
    assert "refusing to overwrite" in capsys.readouterr().err
    assert (out / "sweep.csv").read_text() == "mine\n"
