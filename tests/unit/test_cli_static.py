"""`fcsdesign static` and `fcsdesign modes --coupled` (issue 16, item 5)."""

from __future__ import annotations

import json

import pytest

from fcsdesign.cli import main
from tests.conftest import B747, DATA
from tests.unit.statics.conftest import write_with_static


def test_static_table_b747(capsys):
    assert main(["static", str(B747)]) == 0
    out = capsys.readouterr().out
    for text in ("static margin 0.2098", "Trim (level flight", "Steady sideslip",
                 "Steady coordinated turns", "Crosswind approach"):
        assert text in out


def test_static_json_and_figures(tmp_path, capsys):
    path = write_with_static(tmp_path)
    figs = tmp_path / "figs"
    assert main(["static", str(path), "--json", "--figures", str(figs)]) == 0
    doc = json.loads(capsys.readouterr().out)
    assert set(doc) >= {"longitudinal", "trim", "sideslip", "turn", "crosswind", "estimates",
                        "figures"}
    lon = doc["longitudinal"]
    assert lon["h_n"] - lon["h_cg"] == pytest.approx(lon["static_margin"])
    assert lon["static_margin_file"] == pytest.approx(0.683 / 4.44, rel=1e-9)
    assert lon["stick_forces"]["dF_dV_N_per_mps"] < 0
    assert len(doc["trim"]["points"]) == 18 and doc["trim"]["absolute"] is True
    assert sorted(p.rsplit("/", 1)[-1] for p in doc["figures"]) == [
        "stick_force.png", "trim_curves.png", "turn_trim.png"]
    for p in doc["figures"]:
        assert (figs / p.rsplit("/", 1)[-1]).read_bytes()[:4] == b"\x89PNG"


def test_static_bad_file_is_one_line_error(tmp_path, capsys):
    p = tmp_path / "bad.yaml"
    p.write_text((DATA / "navion.yaml").read_text() + "\nstatic: {configuration: wing_tail, "
                 "h_cg: 0.25, wing: {CL_alpha: 4.3, h_ac: 0.24}, tail: {S: 43, CL_alpha: 4.0, "
                 "arm: -16.0}}\n")
    assert main(["static", str(p)]) == 2
    err = capsys.readouterr().err
    assert "static.tail.arm = -16.0" in err and len(err.strip().splitlines()) == 1


def test_modes_coupled(capsys):
    assert main(["modes", str(DATA / "navion.yaml"), "--coupled"]) == 0
    out = capsys.readouterr().out
    assert "coupled modes" in out and "kappa" in out and "dutch_roll" in out
    assert main(["modes", str(DATA / "navion.yaml"), "--coupled", "--json"]) == 0
    doc = json.loads(capsys.readouterr().out)
    kinds = {m["name"]: m["kind"] for m in doc["coupled"]["modes"]}
    assert kinds["short_period"] == "longitudinal" and kinds["roll"] == "lateral"
    assert doc["coupled"]["max_coupling"] < 1e-9
