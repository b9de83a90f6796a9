"""`fcsdesign report --all`, `list`, `hq`, JSBSim hand-off (issue 8 item 3, issue 7 item 5)."""

from __future__ import annotations

import json

import pytest

from fcsdesign.cli import main
from fcsdesign.report import weasyprint_available
from tests.conftest import B747
from tests.unit.report.report_helpers import BROKEN_SCRIPT, write_fast_script, write_script


def test_report_all_reports_errors_and_goes_on(tmp_path, capsys):
    ctl = tmp_path / "controllers"
    write_script(ctl, "a_broken", BROKEN_SCRIPT)
    write_fast_script(ctl, "b_pitch", "Pitch hold B")
    out = tmp_path / "reports"
    code = main(["report", "--all", "--controllers", str(ctl), "--out", str(out), "--no-pdf",
                 "--jobs", "1"])
    assert code == 2
    cap = capsys.readouterr()
    assert "[1/2] reporting a_broken ..." in cap.err and "[2/2] reporting b_pitch ..." in cap.err
    assert "ERROR: " in cap.err and "deliberately broken" in cap.err
    assert "Traceback" not in cap.err
    assert (out / "b_pitch" / "b_pitch.html").is_file()
    index = (out / "index.html").read_text()
    assert "ERROR" in index and "a_broken" in index and 'href="b_pitch/b_pitch.html"' in index


def test_parallel_jobs_give_the_same_reports(tmp_path, capsys):
    one, two = tmp_path / "one", tmp_path / "two"
    s1 = write_fast_script(tmp_path / "c1", "pitch_fixed")
    s2 = write_fast_script(tmp_path / "c2", "pitch_fixed")
    s3 = write_script(tmp_path / "c2", "broken", BROKEN_SCRIPT)
    assert main(["report", str(s1), "--out", str(one)]) == 0
    assert main(["report", str(s2), str(s3), "--out", str(two), "-j", "2"]) == 2
    err = capsys.readouterr().err
    assert "with 2 worker processes" in err and "[2/2] finished " in err
    pages = ["pitch_fixed/pitch_fixed.html"]
    if weasyprint_available():  # with two jobs the main process prints the PDF
        pages.append("pitch_fixed/pitch_fixed.pdf")
    for page in pages:
        assert (one / page).read_bytes() == (two / page).read_bytes(), page
    assert "deliberately broken" in (two / "index.html").read_text()


def test_parallel_jobs_fall_back_to_the_matplotlib_pdf(tmp_path, monkeypatch):
    """With two jobs the PDF is printed by the calling process; where WeasyPrint does not load
    there, the design goes back to a worker for the fallback engine (--pdf-engine auto)."""
    import fcsdesign.report.pdf as pdf

    # the one availability rule (report.pdf.engine_used); the forked workers inherit the patch
    monkeypatch.setattr(pdf, "weasyprint_available", lambda: False)
    s = write_fast_script(tmp_path / "c", "pitch_fixed")
    b = write_script(tmp_path / "c", "broken", BROKEN_SCRIPT)
    out = tmp_path / "out"
    assert main(["report", str(s), str(b), "--out", str(out), "-j", "2", "-q"]) == 2
    from pypdf import PdfReader

    meta = PdfReader(out / "pitch_fixed" / "pitch_fixed.pdf").metadata
    assert meta.producer == "fcsdesign (matplotlib)"


def test_report_needs_scripts_or_all(tmp_path, capsys):
    assert main(["report", "--out", str(tmp_path)]) == 2
    assert "expected SCRIPT" in capsys.readouterr().err
    assert main(["report", "--all", "--controllers", str(tmp_path / "none")]) == 2
    assert "no design scripts" in capsys.readouterr().err


def test_list_shows_the_catalogue(tmp_path, capsys):
    ctl = tmp_path / "controllers"
    write_fast_script(ctl, "pitch_fixed", "Pitch hold (fixed)")
    assert main(["list", "--controllers", str(ctl)]) == 0
    out = capsys.readouterr().out
    assert "[pitch_fixed]  Pitch hold (fixed)" in out
    assert "architecture pitch_attitude: " in out and "delta_e_cmd, theta_meas, q_fb" in out
    assert main(["list", "--controllers", str(ctl), "--json"]) == 0
    rows = json.loads(capsys.readouterr().out)
    assert rows[0]["design"] == "pitch_fixed" and rows[0]["gains"]["k_p"] == -1.5


def test_hq_table_and_json(capsys):
    assert main(["hq", str(B747)]) == 0
    out = capsys.readouterr().out
    assert "dutch_roll_damping" in out and "Level of the condition" in out
    assert main(["hq", str(B747), "--json", "--class", "III", "--category", "B"]) == 0
    doc = json.loads(capsys.readouterr().out)
    # issue 13 adds phase, not_computed and headline to the documented top level
    assert set(doc) == {"aircraft", "condition", "class", "category", "level", "requirements",
                        "phase", "not_computed", "headline"}
    dr = next(r for r in doc["requirements"] if r["id"] == "dutch_roll_damping")
    # B-747 cruise Dutch roll: zeta 0.0349 (Etkin & Reid 1996 §6.5), Level 3 for Class III Cat B
    assert dr["value"] == pytest.approx(0.0349, abs=5e-4) and dr["level"] == 3


def test_hq_errors(capsys, tmp_path):
    assert main(["hq", str(tmp_path / "missing.yaml")]) == 2
    err = capsys.readouterr().err
    assert err.startswith("fcsdesign hq: error: ") and "Traceback" not in err
    with pytest.raises(SystemExit) as exc:
        main(["hq", str(B747), "--class", "V"])
    assert exc.value.code == 2


def test_jsbsim_linearize_is_handed_its_arguments(capsys, monkeypatch):
    import fcsdesign.cli as cli

    seen = {}

    class FakeJsbsimCli:
        @staticmethod
        def jsbsim_linearize_main(argv):
            seen["argv"] = argv
            return 0

    monkeypatch.setattr(cli, "_jsbsim_cli", lambda: FakeJsbsimCli)
    assert main(["jsbsim-linearize", "737", "--altitude-ft", "30000", "--help"]) == 0
    assert seen["argv"] == ["737", "--altitude-ft", "30000", "--help"]


def test_jsbsim_missing_is_a_clear_error(capsys, monkeypatch):
    import builtins

    real = builtins.__import__

    def no_jsbsim(name, *a, **k):
        if name == "jsbsim":
            raise ImportError("No module named 'jsbsim'")
        return real(name, *a, **k)

    monkeypatch.setattr(builtins, "__import__", no_jsbsim)
    assert main(["jsbsim-linearize", "737"]) == 2
    err = capsys.readouterr().err
    assert "JSBSim is not installed" in err and "Traceback" not in err
