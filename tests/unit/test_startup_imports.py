"""Start-up: the light commands import only what they use (the main-job speed issue: heavy
dependencies stay out of ``check`` and ``modes``). Checked by the modules a command leaves
in ``sys.modules``, not by timing (the benchmark, benchmarks/bench_main_job.py, times them).

* ``fcsdesign modes FILE`` builds no python-control system: python-control (and the
  matplotlib it imports), scipy.optimize and the plotting layer stay out;
* ``fcsdesign check SCRIPT`` evaluates without the report: no fcsdesign.report or
  fcsdesign.plotting, no WeasyPrint, cvxpy, JSBSim or xarray (python-control itself imports
  matplotlib; the check draws nothing).
"""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
PROBE = """
import json, sys
from fcsdesign.cli import main
code = main({argv!r})
print(json.dumps({{"code": code, "modules": sorted(sys.modules)}}))
"""


def _modules(argv: list[str]) -> set[str]:
    out = subprocess.run([sys.executable, "-c", PROBE.format(argv=argv)], cwd=ROOT,
                         capture_output=True, text=True, check=True,
                         env={"PYTHONPATH": str(ROOT / "src"), "MPLBACKEND": "Agg",
                              "PATH": "/usr/bin:/bin"})
    got = json.loads(out.stdout.strip().splitlines()[-1])
    assert got["code"] == 0, out.stderr
    return set(got["modules"])


def _top(mods: set[str]) -> set[str]:
    return {m.split(".")[0] for m in mods}


def test_modes_imports_no_python_control_and_no_plotting():
    mods = _modules(["modes", str(ROOT / "aircraft_data" / "b747_cruise.yaml")])
    assert "fcsdesign.analysis.modes" in mods  # the probe ran the command
    assert not {"control", "matplotlib", "cvxpy", "weasyprint", "jsbsim"} & _top(mods)
    assert not {"scipy.optimize", "scipy.signal", "fcsdesign.plotting",
                "fcsdesign.report"} & mods


def test_check_imports_no_report_and_no_optional_extras():
    mods = _modules(["check", "-q", str(ROOT / "controllers" / "yaw_damper.py")])
    assert "fcsdesign.design.evaluate" in mods
    assert not {"cvxpy", "weasyprint", "jsbsim", "xarray"} & _top(mods)
    assert not {m for m in mods if m.startswith(("fcsdesign.report", "fcsdesign.plotting"))}
