"""`fcsdesign check` (issue 8 item 3): exit status, one line per failure, --json, --junit.

The detuned design is controllers/pitch_attitude.py with k_p = -12 (eight times the chosen
gain): loop theta_meas then has GM 4.76 dB and PM 7.97 deg, below MIL-F-9490D's 6 dB / 45 deg
(values from fcsdesign.analysis.loops.loop_margins when the test was written; the test reads
them back from the JSON and compares with the limits, not with these numbers).
"""

from __future__ import annotations

import json
import xml.etree.ElementTree as ET

import pytest

from fcsdesign.cli import main
from tests.unit.report.report_helpers import (
    BROKEN_SCRIPT,
    DETUNED_SCRIPT,
    write_fast_script,
    write_script,
)


@pytest.fixture(scope="module")
def scripts(tmp_path_factory):
    d = tmp_path_factory.mktemp("ctl")
    return {"good": write_fast_script(d), "detuned": write_script(d, "detuned", DETUNED_SCRIPT),
            "broken": write_script(d, "broken", BROKEN_SCRIPT),
            "nodesign": write_script(d, "nodesign", '"""No design here."""\nx = 1\n')}


@pytest.fixture(scope="module")
def detuned_run(scripts, tmp_path_factory):
    junit = tmp_path_factory.mktemp("junit") / "check.xml"
    capture = pytest.MonkeyPatch()
    import io
    import sys

    out, err = io.StringIO(), io.StringIO()
    capture.setattr(sys, "stdout", out)
    capture.setattr(sys, "stderr", err)
    try:
        code = main(["check", str(scripts["detuned"]), str(scripts["good"]), "--junit",
                     str(junit), "--json"])
    finally:
        capture.undo()
    return code, out.getvalue(), err.getvalue(), junit


def test_detuned_design_fails_naming_loop_and_margin(detuned_run):
    code, _, err, _ = detuned_run
    assert code == 1
    lines = [x for x in err.splitlines() if x.startswith("FAILED:")]
    assert any(x.startswith("FAILED: pitch_attitude: loop theta_meas: gain margin: ") and
               "(>= 6 dB" in x for x in lines), lines
    assert any(x.startswith("FAILED: pitch_attitude: loop theta_meas: phase margin: ")
               for x in lines)
    assert not any("pitch_fixed" in x for x in lines)


def test_check_json_schema(detuned_run):
    _, out, _, _ = detuned_run
    doc = json.loads(out)
    assert set(doc) == {"passed", "designs"} and doc["passed"] is False
    by = {d["design"]: d for d in doc["designs"]}
    assert set(by) == {"pitch_attitude", "pitch_fixed"}
    for d in doc["designs"]:
        assert set(d) == {"design", "passed", "failures", "margins"}
        for f in d["failures"]:
            assert set(f) == {"requirement", "loop", "value", "limit", "message"}
        for m in d["margins"]:
            assert set(m) == {"loop", "gm_db", "pm_deg", "disk_alpha"}
            # the one JSON-number policy (fcsdesign.jsonnum, docs/cli.md): a finite float,
            # "inf"/"-inf" for an infinite margin, null for an undefined one
            assert all(m[k] is None or isinstance(m[k], float) or m[k] in ("inf", "-inf")
                       for k in ("gm_db", "pm_deg", "disk_alpha"))
    bad = by["pitch_attitude"]
    assert bad["passed"] is False
    gm = next(f for f in bad["failures"] if f["requirement"] == "gain margin")
    assert gm["loop"] == "theta_meas" and gm["limit"] == 6.0 and gm["value"] < 6.0
    theta = next(m for m in bad["margins"] if m["loop"] == "theta_meas")
    assert theta["gm_db"] == pytest.approx(gm["value"]) and theta["pm_deg"] < 45.0
    good = by["pitch_fixed"]
    assert good["passed"] is True and good["failures"] == []
    # an infinite margin (no phase crossover at delta_e_cmd) is "inf": JSON has no Infinity
    assert next(m for m in good["margins"] if m["loop"] == "delta_e_cmd")["gm_db"] == "inf"


def test_junit_xml(detuned_run):
    _, _, _, junit = detuned_run
    root = ET.parse(junit).getroot()
    assert root.tag == "testsuites"
    suite = root.find("testsuite")
    cases = suite.findall("testcase")
    assert int(suite.get("tests")) == len(cases)
    failed = [c for c in cases if c.find("failure") is not None]
    assert int(suite.get("failures")) == len(failed) >= 2
    names = {(c.get("classname"), c.get("name")) for c in failed}
    assert ("pitch_attitude", "theta_meas: gain margin") in names
    assert all(c.get("classname") == "pitch_attitude" for c in failed)


def test_passing_design_exits_0(scripts, capsys):
    assert main(["check", str(scripts["good"])]) == 0
    out = capsys.readouterr().out
    assert out.startswith("PASS pitch_fixed: 7/7 requirements met")


def test_errors_exit_2_without_stopping_the_others(scripts, capsys):
    code = main(["check", str(scripts["broken"]), str(scripts["nodesign"]),
                 str(scripts["good"]), "--json", "-j", "1"])  # one job: prints captured here
    assert code == 2
    captured = capsys.readouterr()
    doc = json.loads(captured.out)
    by = {d["design"]: d for d in doc["designs"]}
    assert by["pitch_fixed"]["passed"] is True  # the good one still ran
    assert by["broken"]["failures"][0]["requirement"] == "design script error"
    assert "RuntimeError: deliberately broken" in by["broken"]["failures"][0]["message"]
    assert "defines no design() function" in by["nodesign"]["failures"][0]["message"]
    assert "Traceback" not in captured.err
    assert "building the broken design" in captured.err  # a script's prints go to stderr
    assert "[1/3] checking broken ..." not in captured.err  # --json: no progress lines


def test_progress_and_missing_script(scripts, capsys):
    assert main(["check", str(scripts["good"]), str(scripts["good"]), "-j", "1"]) == 0
    assert "[2/2] checking pitch_fixed ..." in capsys.readouterr().err
    assert main(["check", "nope/missing.py"]) == 2
    assert "no such design script" in capsys.readouterr().err
    assert main(["check"]) == 2
    assert "expected SCRIPT" in capsys.readouterr().err


def test_flying_quality_checks_carry_levels_as_value_and_limit():
    """MIL-F-8785C rows of a design check compare Levels: value = attained Level, limit =
    required Level (docs/cli.md); the parameter is in the message. controllers/
    yaw_damper.py (a SAS: judged on pilot-in-the-loop Levels; the pitch-attitude hold is an
    autopilot mode and is not, MIL-F-8785C §1.1) requires Level 1 lateral; its closed-loop
    Dutch roll zeta_d is 0.19 (Level 1 floor 0.08 for Class III, Category B, Table VI),
    recomputed here from the closed-loop modes."""
    from fcsdesign.report import run_script
    from tests.unit.report.report_helpers import ROOT

    o = run_script(ROOT / "controllers" / "yaw_damper.py")
    rows = {c.requirement: c for c in o.result.checks if c.requirement.startswith("MIL-F")}
    zeta = o.result.closed_loop.modes.dutch_roll.zeta
    assert zeta > 0.08
    dr = rows["MIL-F-8785C dutch_roll_damping"]
    assert (dr.value, dr.limit, dr.passed) == (1.0, 1.0, True)
    assert f"value {zeta:.2g}, Level 1" in dr.message
    assert all(c.value in (1.0, 2.0, 3.0, 4.0) and c.limit == 1.0 for c in rows.values())


def test_parallel_jobs_give_the_same_verdicts(scripts, tmp_path, capsys):
    """`check -j 2` checks in worker processes: the same stdout, failure lines, JSON and JUnit
    as one job, in script order, progress as each design comes back."""
    paths = [str(scripts[k]) for k in ("detuned", "broken", "good")]
    runs = {}
    for jobs in ("1", "2"):
        junit = tmp_path / f"j{jobs}.xml"
        text = main(["check", *paths, "-j", jobs, "--junit", str(junit)])
        cap = capsys.readouterr()
        js = main(["check", *paths, "-j", jobs, "--json"])
        runs[jobs] = (text, js, cap.out, [x for x in cap.err.splitlines()
                                          if x.startswith(("FAILED:", "ERROR:"))],
                      json.loads(capsys.readouterr().out), junit.read_bytes())
        if jobs == "2":
            assert "[3/3] finished " in cap.err
    assert runs["1"] == runs["2"]
    assert runs["2"][0] == runs["2"][1] == 2  # an error: exit 2
    assert [d["design"] for d in runs["2"][4]["designs"]] == ["pitch_attitude", "broken",
                                                              "pitch_fixed"]
    with pytest.raises(SystemExit):
        main(["check", paths[2], "-j", "x"])
    assert main(["check", *paths, "-j", "0"]) == 2
    assert "--jobs 0; expected a positive number" in capsys.readouterr().err


KILLER_SCRIPT = '''"""A design script whose design() ends its process (a crash in a worker)."""
import os


def design():
    os._exit(3)
'''


def test_a_worker_that_dies_costs_only_its_own_design(scripts, tmp_path, capsys):
    """A design that kills its worker process breaks the pool; `check -j 2` and `report -j 2`
    run the designs it had not finished again, each alone (fcsdesign.processes.map_apart), so
    only the killer is an error ("<script>: worker failed: BrokenProcessPool: ...",
    processes.worker_failed) and the designs before and after it keep their verdicts."""
    killer = tmp_path / "killer.py"
    killer.write_text(KILLER_SCRIPT)
    paths = [str(scripts["good"]), str(killer), str(scripts["detuned"]), str(scripts["good"])]
    assert main(["check", *paths, "-j", "2"]) == 2
    cap = capsys.readouterr()
    assert cap.err.count("ERROR: ") == 1, cap.err
    assert "ERROR: killer.py: worker failed: BrokenProcessPool: " in cap.err, cap.err
    assert cap.out.count("PASS pitch_fixed") == 2 and "FAIL pitch_attitude" in cap.out, cap.out
    out = tmp_path / "reports"
    assert main(["report", *paths[:3], "-j", "2", "-q", "--no-pdf", "--out", str(out)]) == 2
    cap = capsys.readouterr()
    assert cap.err.count("ERROR: ") == 1, cap.err
    assert "ERROR: killer.py: worker failed: BrokenProcessPool: " in cap.err, cap.err
    assert "PASS pitch_fixed" in cap.out and "FAIL pitch_attitude" in cap.out, cap.out
    index = (out / "index.html").read_text()
    assert "killer" in index and (out / "pitch_fixed" / "pitch_fixed.html").exists()
