"""The longitudinal design scripts run headless as programs and report failures (issue 4).

Each of ``controllers/pitch_attitude.py``, ``speed_hold.py`` and ``altitude_hold.py`` must exit 0
with ``--no-figures`` on its default aircraft (B-747 cruise) and on the Navion, and a
deliberately detuned variant (``--gain``) must exit 1 naming the failed requirement on stderr
(DESIGN.md, the design-script contract of ``fcsdesign.design.script.run``).
"""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[3]
NAVION = ROOT / "aircraft_data" / "navion.yaml"
SCRIPTS = ("pitch_attitude", "speed_hold", "altitude_hold")


def _run(*args: str) -> subprocess.CompletedProcess:
    env = dict(os.environ, MPLBACKEND="Agg",
               PYTHONPATH=os.pathsep.join([str(ROOT / "src"), os.environ.get("PYTHONPATH", "")]))
    return subprocess.run([sys.executable, *args], cwd=ROOT, env=env, capture_output=True,
                          text=True, timeout=300)


@pytest.mark.parametrize("name", SCRIPTS)
@pytest.mark.parametrize("aircraft", [None, NAVION], ids=["b747", "navion"])
def test_script_passes(name, aircraft):
    args = [str(ROOT / "controllers" / f"{name}.py")]
    if aircraft is not None:
        args.append(str(aircraft))
    p = _run(*args, "--no-figures")
    assert p.returncode == 0, p.stdout + p.stderr
    assert "RESULT: all requirements met" in p.stdout
    assert "loop " in p.stdout and "gains: " in p.stdout


DETUNED = {
    "pitch_attitude": (("k_p=-10",), "phase margin"),
    "speed_hold": (("k_u=1.0",), "phase margin"),
    "altitude_hold": (("k=0.0003",), "phase margin"),  # ~3x the tuned height gain
}


@pytest.mark.parametrize("name", SCRIPTS)
def test_detuned_script_fails_naming_the_requirement(name):
    gains, needle = DETUNED[name]
    args = [str(ROOT / "controllers" / f"{name}.py"), "--no-figures"]
    for g in gains:
        args += ["--gain", g]
    p = _run(*args)
    assert p.returncode == 1, p.stdout + p.stderr
    assert f"FAILED: {name}:" in p.stderr
    assert needle in p.stderr


def test_unknown_gain_is_an_error():
    p = _run(str(ROOT / "controllers" / "speed_hold.py"), "--no-figures", "--gain", "k_x=1")
    assert p.returncode == 2
    assert "k_x" in p.stderr and "expected one of" in p.stderr
