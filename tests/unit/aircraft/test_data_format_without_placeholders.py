"""A data format without placeholders (issue 13, item 7).

Published plants need no geometry, mass, inertia or altitude; mass and inertia may change per
condition; a control the data do not give is absent (not a zero column) and a design that
needs it fails naming the file and the derivatives; every problem of a file is reported at
once; the docs list the required keys of every form. Files: copies of the shipped B-747
(nondimensional, Heffley & Jewell via Etkin & Reid 1996) and B-737 JSBSim (published
matrices) files.
"""

from __future__ import annotations

import copy
import math
import re

import numpy as np
import pytest
import yaml

import fcsdesign
from fcsdesign.aircraft.derivatives import DIM_REQUIRED, NONDIM_REQUIRED
from fcsdesign.errors import DataError
from fcsdesign.requirements import evaluate_condition
from tests.conftest import B747, DATA, ROOT

B737 = DATA / "b737_cruise_jsbsim.yaml"


def _raw(path=B747):
    import fcsdesign.aircraft.loader as loader

    return yaml.load(path.read_bytes(), Loader=loader._Loader)


def _write(tmp_path, raw, name="a.yaml") -> str:
    p = tmp_path / name
    p.write_text(yaml.safe_dump(raw))
    return str(p)


def test_matrices_only_file_without_geometry_mass_inertia_or_altitude_loads(tmp_path):
    raw = _raw(B737)
    for k in ("geometry", "mass", "inertia"):
        raw.pop(k)
    raw["conditions"]["cruise"].pop("altitude")
    path = _write(tmp_path, raw)
    ac = fcsdesign.load_aircraft(path)
    ref = fcsdesign.load_aircraft(B737)
    for build in (fcsdesign.longitudinal, fcsdesign.lateral):
        np.testing.assert_array_equal(build(ac).A, build(ref).A)
    ev = evaluate_condition(ac)
    assert ev.level == evaluate_condition(ref).level
    cond = ac.condition()
    assert not cond.given("mass") and not cond.given("altitude")
    with pytest.raises(DataError, match=r"conditions\.cruise\.mass = '<missing>'") as info:
        _ = cond.mass  # whatever needs it fails clearly, naming the file
    assert str(info.value).startswith(path)


def test_derivative_form_names_what_it_lacks(tmp_path):
    raw = _raw()
    raw.pop("mass")
    raw.pop("inertia")
    with pytest.raises(DataError) as info:
        fcsdesign.load_aircraft(_write(tmp_path, raw))
    msg = str(info.value)
    assert "2 problems" in msg and "mass = '<missing>'" in msg and "inertia = '<missing>'" in msg
    assert "nondimensional derivatives of conditions.cruise_40kft_M08.longitudinal" in msg


def test_mass_and_inertia_per_condition(tmp_path):
    """Two weights of one airplane: the lighter condition's modes differ; the top level stays
    the default. (Heavy: the shipped 2.83e6 N; light: 80 % of it and of the inertias.)"""
    raw = _raw()
    heavy = raw["conditions"]["cruise_40kft_M08"]
    light = copy.deepcopy(heavy)
    light["mass"] = {"W": 0.8 * 2.83176e6, "source": "80 % weight (test)"}
    light["inertia"] = {"Ix": 0.8 * 0.247e8, "Iy": 0.8 * 0.449e8, "Iz": 0.8 * 0.673e8,
                        "Ixz": 0.8 * -0.212e7, "axes": "stability"}
    light["CL"] = 0.8 * 0.654
    raw["conditions"]["light"] = light
    ac = fcsdesign.load_aircraft(_write(tmp_path, raw))
    m_heavy, m_light = ac.conditions["cruise_40kft_M08"].mass, ac.conditions["light"].mass
    assert m_light == pytest.approx(0.8 * m_heavy, rel=1e-12)
    assert ac.conditions["light"].inertia.Ix == pytest.approx(0.8 * 0.247e8)
    lam_h = np.linalg.eigvals(fcsdesign.longitudinal(ac, "cruise_40kft_M08").A)
    lam_l = np.linalg.eigvals(fcsdesign.longitudinal(ac, "light").A)
    assert not np.allclose(np.sort_complex(lam_h), np.sort_complex(lam_l), rtol=1e-3)


def test_control_without_derivatives_is_absent_from_the_plant(tmp_path):
    raw = _raw()
    lon = raw["conditions"]["cruise_40kft_M08"]["longitudinal"]
    for k in ("CX_dt", "CZ_dt", "Cm_dt"):
        lon.pop(k)
    lon["derived"] = [k for k in lon["derived"] if k != "CX_dt"]
    path = _write(tmp_path, raw)
    ac = fcsdesign.load_aircraft(path)
    assert ac.condition().inputs("longitudinal") == ("delta_e",)
    assert list(fcsdesign.longitudinal(ac).input_labels) == ["delta_e"]
    assert "X_dt" not in ac.condition().derivatives
    with pytest.raises(DataError) as info:
        fcsdesign.longitudinal(ac, needs=("delta_e", "delta_t"))
    msg = str(info.value)
    assert msg.startswith(path) and "no throttle derivatives (X_dt/Z_dt/M_dt) in the file" in msg
    # an explicit zero is data: the control is then present
    lon.update(CX_dt=0.0)
    ac = fcsdesign.load_aircraft(_write(tmp_path, raw, "zero.yaml"))
    assert ac.condition().inputs("longitudinal") == ("delta_e", "delta_t")


def test_a_file_with_three_problems_reports_all_three(tmp_path):
    raw = _raw()
    c = raw["conditions"]["cruise_40kft_M08"]
    c["longitudinal"]["Cm_qq"] = -23.9          # misspelt key
    raw["geometry"]["S"] = -511.0               # negative area
    c["V"] = 1e300                              # absurd speed (physical range)
    path = _write(tmp_path, raw)
    with pytest.raises(DataError) as info:
        fcsdesign.load_aircraft(path)
    err = info.value
    assert len(err.problems) == 3
    msg = str(err)
    assert msg.startswith(path + ": 3 problems: (1) ")
    for key in ("longitudinal.Cm_qq", "geometry.S", "conditions.cruise_40kft_M08.V"):
        assert key in msg


def test_docs_list_the_required_keys_of_every_form():
    text = (ROOT / "docs" / "aircraft-data.md").read_text()
    table = text.split("### Required keys of each form")[1].split("\n### ")[0]
    rows = {}
    for line in table.splitlines():
        cells = [c.strip() for c in line.strip().strip("|").split("|")]
        if len(cells) >= 3 and cells[0] in ("nondimensional", "dimensional", "matrices"):
            rows[(cells[0], cells[1])] = set(re.findall(r"`([^`]+)`", cells[2]))
    for axis in ("longitudinal", "lateral"):
        assert rows[("nondimensional", axis)] >= set(NONDIM_REQUIRED[axis])
        assert rows[("dimensional", axis)] >= set(DIM_REQUIRED[axis])
        assert rows[("matrices", axis)] >= {"states", "A"}


def test_controls_and_envelope_are_converted_to_si(tmp_path):
    raw = _raw()
    raw["controls"] = {"delta_a": {"max_deg": 20.0, "min_deg": -15.0, "rate_max_deg_s": 40.0}}
    raw["conditions"]["cruise_40kft_M08"]["envelope"] = {
        "V_min_kt": 146.0, "Vo_min_kt": 175.0, "Vo_max_kt": 360.0, "V_max_kt": 408.0}
    ac = fcsdesign.load_aircraft(_write(tmp_path, raw))
    a = ac.controls["delta_a"]
    assert (a.max, a.min, a.rate_max) == pytest.approx(
        (math.radians(20), math.radians(-15), math.radians(40)))
    assert a.symmetric_max == pytest.approx(math.radians(15))
    env = ac.condition().envelope
    assert env.V_min == pytest.approx(146.0 * 1852 / 3600) and env.V_max > env.Vo_max
    raw["conditions"]["cruise_40kft_M08"]["envelope"]["Vo_min_kt"] = 500.0
    with pytest.raises(DataError, match="V_min <= Vo_min < Vo_max <= V_max"):
        fcsdesign.load_aircraft(_write(tmp_path, raw, "bad_env.yaml"))
