"""Absurd values are stopped by the loader with the key and the allowed range (issue 13,
item 8), and errors raised later name the file and the condition.

Each value the issue lists (``V: 1e300``, ``V: 1e-300``, ``cbar: 1e300``, ``b: 1e-300``,
``S: 1e300``, ``CY_beta: 1e300``, ``rho: 1e-300``) is put into a copy of the shipped B-747
file; the ranges are those of :mod:`fcsdesign.aircraft.ranges` (typed here independently).
"""

from __future__ import annotations

import pytest
import yaml

import fcsdesign
from fcsdesign.errors import DataError, FcsError
from tests.conftest import B747, DATA

C = ("conditions", "cruise_40kft_M08")
ISSUE_VALUES = [
    (C + ("V",), 1e300, "conditions.cruise_40kft_M08.V", "0.5 to 3000 m/s"),
    (C + ("V",), 1e-300, "conditions.cruise_40kft_M08.V", "0.5 to 3000 m/s"),
    (("geometry", "cbar"), 1e300, "geometry.cbar", "0.01 to 100 m"),
    (("geometry", "b"), 1e-300, "geometry.b", "0.1 to 250 m"),
    (("geometry", "S"), 1e300, "geometry.S", "0.01 to 5000 m^2"),
    (C + ("lateral", "CY_beta"), 1e300, "lateral.CY_beta", "|CY_beta| <= 100"),
    (C + ("rho",), 1e-300, "conditions.cruise_40kft_M08.rho", "1e-05 to 2 kg/m^3"),
]


def _mutated(tmp_path, path_keys, value, src=B747) -> str:
    raw = yaml.safe_load(src.read_text())
    d = raw
    for k in path_keys[:-1]:
        d = d[k]
    d[path_keys[-1]] = value
    p = tmp_path / "mutated.yaml"
    p.write_text(yaml.safe_dump(raw))
    return str(p)


@pytest.mark.parametrize(("keys", "value", "key", "allowed"), ISSUE_VALUES,
                         ids=[f"{k[-1]}={v:g}" for k, v, _, _ in ISSUE_VALUES])
def test_issue_values_give_a_loader_error_with_key_and_range(tmp_path, keys, value, key,
                                                             allowed):
    path = _mutated(tmp_path, keys, value)
    with pytest.raises(DataError) as info:
        fcsdesign.load_aircraft(path)
    msg = str(info.value)
    assert msg.startswith(path + ": ") and key in msg and allowed in msg
    reason = msg.split(allowed, 1)[1]
    assert reason.startswith(": ") and len(reason) > 20  # the range's reason follows it


def test_us_file_states_the_range_in_its_own_units(tmp_path):
    path = _mutated(tmp_path, ("conditions", "sea_level_cruise", "V"), 1e300,
                    DATA / "navion.yaml")
    with pytest.raises(DataError, match=r"1\.64 to 9843 ft/s \(0\.5 to 3000 m/s\)"):
        fcsdesign.load_aircraft(path)


def test_gravity_in_the_wrong_unit_system(tmp_path):
    path = _mutated(tmp_path, ("gravity",), 32.2)  # ft/s^2 in an SI file
    with pytest.raises(DataError, match="gravity = 32.2; expected 1 to 30 m/s"):
        fcsdesign.load_aircraft(path)


def test_dimensional_derivative_magnitude_per_unit_mass(tmp_path):
    from tests.unit.aircraft.test_forms_equivalence import _dimensional_file

    raw = _dimensional_file(fcsdesign.load_aircraft(B747), "SI")
    raw["conditions"]["cruise"]["longitudinal"]["Z_w"] = -1e12  # |Z_w/m| = 3.5e6 1/s
    p = tmp_path / "dim.yaml"
    p.write_text(yaml.safe_dump(raw))
    with pytest.raises(DataError, match=r"longitudinal\.Z_w = -1000000000000\.0; expected "
                                        r"\|Z_w/m\| <= 100 1/s"):
        fcsdesign.load_aircraft(p)


def test_later_errors_name_the_file_and_condition(tmp_path):
    """A loadable but degenerate file (pitch control with no effect, Cm_de = CZ_de = CX_de =
    1e-300): the evaluation reports what it cannot compute instead of failing; a plant error
    names the file and the condition."""
    path = _mutated(tmp_path, C + ("longitudinal", "Cm_de"), 1e-300)
    raw = yaml.safe_load(open(path).read())
    raw["conditions"]["cruise_40kft_M08"]["longitudinal"].update(CZ_de=1e-300, CX_de=1e-300)
    open(path, "w").write(yaml.safe_dump(raw))
    from fcsdesign.requirements import evaluate_condition

    ev = evaluate_condition(path)
    assert "short_period_cap" in ev.not_computed
    assert "n/alpha undefined" in ev.check("short_period_cap").note
    ac = fcsdesign.load_aircraft(path)
    with pytest.raises(FcsError) as info:
        fcsdesign.lateral(ac, sideslip="gamma")  # a bad argument: DesignError
    assert "sideslip" in str(info.value)
    cond = ac.condition()
    with pytest.raises(FcsError, match=rf"^{path}, condition 'cruise_40kft_M08': .*"):
        from fcsdesign.plant._common import checked

        def boom():
            raise fcsdesign.errors.DesignError("longitudinal plant: A has non-finite entries")

        checked(cond, boom)
