"""The lateral design scripts (controllers/yaw_damper.py, roll_controller.py,
gust_alleviation.py) follow the design-script pattern: exit 0 when their requirements hold on
the B-747, 1 with the failed requirement named on stderr for a detuned gain, 2 for a bad
--gain; all three also pass on a second aircraft (aircraft_data/navion.yaml, Nelson 1998
App. B, Class I) with the gains the tuner stored for it.
"""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import pytest

from fcsdesign.tuning.stored import load_gains

ROOT = Path(__file__).resolve().parents[3]
NAVION = ROOT / "aircraft_data" / "navion.yaml"


def _run(script: str, *args: str) -> subprocess.CompletedProcess:
    env = {**os.environ, "PYTHONPATH": str(ROOT / "src"), "MPLBACKEND": "Agg"}
    return subprocess.run([sys.executable, str(ROOT / "controllers" / f"{script}.py"),
                           "--no-figures", *args], env=env, capture_output=True, text=True,
                          timeout=180)


@pytest.mark.parametrize("script", ["yaw_damper", "roll_controller", "gust_alleviation"])
def test_script_passes_on_the_b747(script):
    r = _run(script)
    assert r.returncode == 0, r.stdout + r.stderr
    assert "RESULT: all requirements met" in r.stdout


def test_yaw_damper_states_sign_and_level():
    r = _run("yaw_damper")
    assert "positive feedback" in r.stdout
    assert "[PASS] dutch_roll_damping (3.3.1.1)" in r.stdout  # MIL-F-8785C engine, Level 1
    # the gains are the ones stored beside the script for the B-747 (fcsdesign tune)
    gf = load_gains(ROOT / "controllers" / "yaw_damper.gains.yaml")
    stored = next(e.gains for e in gf.entries if e.aircraft.startswith("Boeing 747"))
    assert f"tau_w = {stored['tau_w']:.4g}" in r.stdout and "gains stored in" in r.stdout


@pytest.mark.parametrize("script,gain,reason", [
    ("yaw_damper", "k_r=0.2", "FAILED: yaw_damper: dutch_roll_damping (3.3.1.1)"),
    ("roll_controller", "k_phi=0.3", "FAILED: roll_controller: bank_recovery: phi: settling"),
    ("gust_alleviation", "k_scale=0.01", "FAILED: gust_alleviation: RMS ay"),
])
def test_detuned_variant_exits_1_with_a_reason(script, gain, reason):
    r = _run(script, "--gain", gain)
    assert r.returncode == 1, r.stdout + r.stderr
    assert reason in r.stderr


def test_unknown_gain_is_an_error():
    r = _run("yaw_damper", "--gain", "k_x=1")
    assert r.returncode == 2
    assert "expected one of" in r.stderr


@pytest.mark.skipif(not NAVION.exists(), reason="second aircraft file not present")
@pytest.mark.parametrize("script", ["yaw_damper", "roll_controller", "gust_alleviation"])
def test_works_on_a_second_aircraft(script):
    r = _run(script, str(NAVION))
    assert r.returncode == 0, r.stdout + r.stderr
    assert "Navion" in r.stdout and "RESULT: all requirements met" in r.stdout
    if script != "gust_alleviation":
        assert "[PASS] dutch_roll_damping" in r.stdout
