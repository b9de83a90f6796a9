"""The built-in examples outside a clone (issue 18 item 6): where fcsdesign finds the aircraft
files and design scripts, ``fcsdesign examples DIR``, and ``check --all`` without a
``controllers/`` folder. The wheel's contents are checked by ``.ci/check_dist.py`` in CI."""

from __future__ import annotations

from pathlib import Path

import pytest

from fcsdesign import bundled
from fcsdesign.cli import main
from fcsdesign.design.script import DEFAULT_AIRCRAFT
from tests.conftest import B747, ROOT
from tests.unit.report.report_helpers import write_fast_script


@pytest.fixture
def installed(tmp_path, monkeypatch):
    """fcsdesign as if installed from the wheel: a site-packages-like folder holding
    ``fcsdesign/examples/{aircraft_data,controllers}`` and no pyproject.toml above it."""
    pkg = tmp_path / "site-packages" / "fcsdesign"
    (pkg / "examples" / "aircraft_data").mkdir(parents=True)
    (pkg / "examples" / "aircraft_data" / "b747_cruise.yaml").write_bytes(B747.read_bytes())
    write_fast_script(pkg / "examples" / "controllers", "pitch_fixed")
    monkeypatch.setattr(bundled, "PACKAGE_DIR", pkg)
    monkeypatch.setattr(bundled, "PACKAGED", pkg / "examples")
    return pkg


def test_a_clone_uses_its_own_folders():
    assert bundled.clone_root() == ROOT
    assert bundled.examples_dir("controllers") == ROOT / "controllers"
    assert DEFAULT_AIRCRAFT == B747
    assert [p.name for p in bundled.example_files("aircraft_data")] == sorted(
        p.name for p in (ROOT / "aircraft_data").glob("*.yaml"))
    assert bundled.reports_dir() == ROOT / "reports"


def test_an_installed_package_uses_its_packaged_copies(installed):
    assert bundled.clone_root() is None
    assert bundled.aircraft_file() == installed / "examples" / "aircraft_data" / "b747_cruise.yaml"
    assert bundled.examples_dir("controllers") == installed / "examples" / "controllers"
    assert bundled.reports_dir() == Path("reports")  # never inside site-packages
    with pytest.raises(ValueError, match="expected one of"):
        bundled.examples_dir("reports")


def test_examples_copies_everything_and_never_overwrites(tmp_path, capsys):
    dest = tmp_path / "work"
    assert main(["examples", str(dest)]) == 0
    out = capsys.readouterr().out
    for folder, patterns in bundled.FOLDERS.items():
        shipped = sorted(f for p in patterns for f in (ROOT / folder).glob(p))
        assert shipped, folder
        for f in shipped:
            assert (dest / folder / f.name).read_bytes() == f.read_bytes()
    assert f"to {dest / 'controllers'}" in out and "fcsdesign report --all" in out
    edited = dest / "aircraft_data" / "b747_cruise.yaml"
    edited.write_text("# my edits\n")
    assert main(["examples", str(dest)]) == 2
    err = capsys.readouterr().err
    assert "--force to overwrite" in err and "nothing was copied" in err
    assert edited.read_text() == "# my edits\n"
    assert main(["examples", str(dest), "--force"]) == 0
    assert edited.read_bytes() == B747.read_bytes()
    assert "overwritten" in capsys.readouterr().out


def test_examples_into_a_file_is_an_error(tmp_path, capsys):
    f = tmp_path / "afile"
    f.write_text("x")
    assert main(["examples", str(f)]) == 2
    assert "is not a folder" in capsys.readouterr().err


def test_check_all_without_controllers_folder_uses_the_packaged_scripts(
        installed, tmp_path, monkeypatch, capsys):
    work = tmp_path / "elsewhere"
    work.mkdir()
    monkeypatch.chdir(work)
    assert main(["check", "--all"]) == 0
    cap = capsys.readouterr()
    assert "PASS pitch_fixed: " in cap.out
    assert "no controllers/ folder here: using the design scripts packaged" in cap.err
    # a folder named explicitly is never replaced by the packaged one
    assert main(["check", "--all", "--controllers", "missing"]) == 2
    assert "no design scripts" in capsys.readouterr().err
