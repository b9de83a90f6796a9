"""The flight phase: in the data file, on the command line and in the evaluation (issue 13,
item 2).

Rows: MIL-F-8785C §1.4 (phase codes and Categories), §3.2.1.3 (flight-path stability, PA
only) and Table VI p.22 (the Class IV CO/GA Level-1 row: zeta_d >= 0.4, no zeta_d omega_d
minimum; otherwise Category A: zeta_d >= 0.19 and zeta_d omega_d >= 0.35 rad/s), typed from
the research note, not read back from the package data. Airplane: the shipped B-747.
"""

from __future__ import annotations

import json

import pytest
import yaml

from fcsdesign.cli import main
from fcsdesign.errors import RequirementError
from fcsdesign.requirements import evaluate_condition
from tests.conftest import B747


def _with_phase(tmp_path, phase: str) -> str:
    raw = yaml.safe_load(B747.read_text())
    raw["conditions"]["cruise_40kft_M08"]["flight_phase"] = phase
    path = tmp_path / f"b747_{phase}.yaml"
    path.write_text(yaml.safe_dump(raw))
    return str(path)


def test_phase_co_applies_the_co_ga_row_of_table_vi():
    co = evaluate_condition(B747, mil_class="IV", phase="CO")
    wd = evaluate_condition(B747, mil_class="IV", phase="WD")  # another Category A phase
    assert (co.category, co.phase) == ("A", "CO")
    omega = co.check("dutch_roll_damping").inputs["omega_n"]
    assert co.check("dutch_roll_damping").bounds[1].lo == pytest.approx(0.4)
    assert wd.check("dutch_roll_damping").bounds[1].lo == pytest.approx(max(0.19, 0.35 / omega))
    assert co.check("dutch_roll_damping").bounds[1].info["zeta_wn_min"] is None


def test_cli_phase_co_json(capsys):
    assert main(["hq", str(B747), "--class", "IV", "--phase", "CO", "--json"]) == 0
    doc = json.loads(capsys.readouterr().out)
    assert (doc["category"], doc["phase"]) == ("A", "CO")
    dr = next(r for r in doc["requirements"] if r["id"] == "dutch_roll_damping")
    assert dr["bounds"]["level_1"]["min"] == pytest.approx(0.4)


def test_phase_from_the_data_file_sets_category_and_flight_path_stability(tmp_path):
    ev = evaluate_condition(_with_phase(tmp_path, "PA"))
    assert (ev.phase, ev.category) == ("PA", "C")
    fps = ev.check("flight_path_stability")
    assert fps.applies and fps.level is not None  # dgamma/dV of the B-747: 0.005 deg/kt
    assert any("flight phase PA" in n for n in ev.notes)


def test_missing_phase_says_phase_not_given():
    """Category C without a phase: 3.2.1.3 may apply (PA is a Category C phase), so it is
    "not computable: phase not given" and named in the headline, not "does not apply"."""
    ev = evaluate_condition(B747, category="C")
    fps = ev.check("flight_path_stability")
    assert fps.applies and fps.level is None and "phase not given" in fps.note
    assert "flight_path_stability" in ev.not_computed
    assert "phase not given" in str(ev).splitlines()[0]
    assert any(n.startswith("flight phase not given") for n in ev.notes)
    co_ga = evaluate_condition(B747, mil_class="IV", category="A").check("dutch_roll_damping")
    assert "phase not given" in co_ga.note  # the CO/GA row could not be chosen
    cruise = evaluate_condition(B747).check("flight_path_stability")  # Category B: no PA phase
    assert cruise.applies is False and "PA" in cruise.note


def test_phase_and_category_must_agree(tmp_path):
    with pytest.raises(RequirementError, match="phase CO is a Category A phase"):
        evaluate_condition(B747, category="B", phase="CO")
    with pytest.raises(RequirementError, match="expected one of CO, GA"):
        evaluate_condition(B747, phase="XX")
    # an explicit category other than the file's phase's: the phase is dropped, with a note
    ev = evaluate_condition(_with_phase(tmp_path, "CR"), category="C")
    assert ev.phase is None and any("the file's phase CR" in n for n in ev.notes)


def test_unknown_phase_in_the_file_is_a_data_error(tmp_path):
    from fcsdesign import load_aircraft
    from fcsdesign.errors import DataError

    with pytest.raises(DataError, match="flight_phase"):
        load_aircraft(_with_phase(tmp_path, "cruise"))
