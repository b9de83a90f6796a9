"""The static: section of an aircraft file: units, and clear errors naming the key."""

from __future__ import annotations

import copy
import math

import pytest

import fcsdesign
from fcsdesign.errors import DataError
from fcsdesign.units import FT
from tests.unit.statics.conftest import STATIC, write_with_static


def test_loaded_in_si(navion_static):
    s = navion_static.static
    assert s.surface.S == pytest.approx(43.0 * FT**2) and s.surface.arm == pytest.approx(16 * FT)
    assert s.wing.alpha_L0 == pytest.approx(math.radians(-2.0))
    assert s.surface.angle0 == pytest.approx(math.radians(-1.0) - 0.03)
    assert s.surface.flow_factor == pytest.approx(0.6)
    assert s.elevator.gearing == pytest.approx(1.5 / FT)
    assert s.delta_e_min == pytest.approx(math.radians(-25))


def _bad(tmp_path, edit):
    st = copy.deepcopy(STATIC)
    edit(st)
    with pytest.raises(DataError) as e:
        fcsdesign.load_aircraft(write_with_static(tmp_path, st))
    return e.value


def test_negative_tail_arm_names_the_key(tmp_path):
    e = _bad(tmp_path, lambda s: s["tail"].update(arm=-16.0))
    assert e.key == "static.tail.arm" and e.received == -16.0
    assert "aft of the CG" in e.expected or "behind the CG" in e.expected
    assert "navion_static.yaml: static.tail.arm = -16.0" in str(e)


@pytest.mark.parametrize("edit,key,text", [
    (lambda s: s["tail"].update(downwash_gradient=1.2), "static.tail.downwash_gradient",
     "value < 1"),
    (lambda s: s["wing"].update(CL_alpha=-4.0), "static.wing.CL_alpha", "> 0"),
    (lambda s: s["elevator"].update(Ch_de=0.2), "static.elevator.Ch_de", "< 0"),
    (lambda s: s.pop("tail"), "static", "a tail block"),
    (lambda s: s.update(configuration="biplane"), "static.configuration", "wing_tail"),
    (lambda s: s["wing"].update(Cm_acc=0.1), "static.wing.Cm_acc", "did you mean"),
    (lambda s: s.update(delta_e_min_deg=20.0), "static", "delta_e_min < delta_e_max"),
    (lambda s: s["wing"].update(alpha_L0=-0.03), "static.wing", "at most one of alpha_L0"),
])
def test_bad_static_sections(tmp_path, edit, key, text):
    e = _bad(tmp_path, edit)
    assert e.key == key
    assert text in e.expected


def test_canard_arm_must_be_ahead(tmp_path):
    def edit(s):
        s["configuration"] = "canard"
        s["canard"] = {"S": 20.0, "CL_alpha": 4.0, "arm": -10.0}
        s.pop("tail")
        s.pop("elevator")
    e = _bad(tmp_path, edit)
    assert e.key == "static.canard.arm" and "ahead of the CG" in e.expected
