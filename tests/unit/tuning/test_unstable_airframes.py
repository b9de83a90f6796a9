"""The tuner on airframes the classical procedures cannot handle, as a user meets them: variants
of the shipped Navion (Nelson 1998 App. B) written to a data file and checked with
``fcsdesign check SCRIPT --aircraft F`` (no stored gains: the tuner runs).

* Statically unstable: C_m_alpha = +0.1 instead of -0.683; the short period splits into real
  roots -4.30 and +0.124 1/s (time to double 5.6 s). Pitch hold must stabilise it.
* Divergent spiral: C_l_beta = -0.05 instead of -0.074, so L_beta N_r - L_r N_beta < 0
  (Etkin & Reid 1996 §6.8, eq. 6.8,12): spiral root +0.0066 1/s, time to double 105 s, which
  MIL-F-8785C Table VIII accepts (Category B, Level 1: 20 s). The washed-out yaw damper keeps
  it (allowed, not failed); the bank hold stabilises it.
* A design that cannot apply (no rudder derivatives) says what is missing, exit 2.
"""

from __future__ import annotations

import copy
import math

import pytest
import yaml

import fcsdesign
from fcsdesign.cli import main
from tests.conftest import ROOT

NAVION = ROOT / "aircraft_data" / "navion.yaml"


def _variant(tmp_path, name: str, axis: str, changes: dict, drop: tuple[str, ...] = ()):
    data = yaml.safe_load(NAVION.read_text())
    v = copy.deepcopy(data)
    v["name"] = f"Navion ({name})"
    d = v["conditions"]["sea_level_cruise"][axis]
    d.update(changes)
    for k in drop:
        d.pop(k, None)
    d["derived"] = [k for k in d.get("derived", []) if k not in drop]
    path = tmp_path / f"navion_{name.replace(' ', '_')}.yaml"
    path.write_text(yaml.safe_dump(v, sort_keys=False))
    return path


def test_the_variants_are_what_they_claim(tmp_path):
    unstable = fcsdesign.load_aircraft(_variant(tmp_path, "Cm_alpha +0.1", "longitudinal",
                                                {"Cm_alpha": 0.1}))
    ev = fcsdesign.modes(fcsdesign.longitudinal(unstable)).eigenvalues
    assert max(e.real for e in ev) == pytest.approx(0.1239, abs=1e-3)
    spiral = fcsdesign.load_aircraft(_variant(tmp_path, "Cl_beta -0.05", "lateral",
                                              {"Cl_beta": -0.05}))
    sp = fcsdesign.modes(fcsdesign.lateral(spiral)).spiral
    assert sp.t_double == pytest.approx(math.log(2) / 0.006618, rel=1e-3)


@pytest.mark.slow
@pytest.mark.parametrize(("script", "axis", "changes"), [
    ("pitch_attitude", "longitudinal", {"Cm_alpha": 0.1}),
    ("yaw_damper", "lateral", {"Cl_beta": -0.05}),
    ("roll_controller", "lateral", {"Cl_beta": -0.05}),
])
def test_tuned_designs_pass_on_unstable_variants(tmp_path, capsys, script, axis, changes):
    f = _variant(tmp_path, "unstable variant", axis, changes)
    code = main(["check", str(ROOT / "controllers" / f"{script}.py"), "--aircraft", str(f)])
    out, err = capsys.readouterr()
    assert code == 0, out + err
    assert f"PASS {script}" in out


def test_a_design_that_cannot_apply_names_what_is_missing(tmp_path, capsys):
    f = _variant(tmp_path, "no rudder", "lateral", {},
                 drop=("CY_dr", "Cl_dr", "Cn_dr"))
    code = main(["check", str(ROOT / "controllers" / "yaw_damper.py"), "--aircraft", str(f)])
    err = capsys.readouterr().err
    assert code == 2
    assert "delta_r" in err and str(f.name) in err
