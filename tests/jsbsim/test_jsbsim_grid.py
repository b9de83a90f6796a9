"""A JSBSim trim-and-linearize grid as an in-memory aircraft (fcsdesign.jsbsim.grid): the
737 grid of tests/jsbsim/test_jsbsim_envelope.py (3 altitudes x 4 TAS), each trimmed point a
condition equal to a single linearization written by the writer, the untrimmable corner
(FL350, 250 kt) kept with its reason."""

from __future__ import annotations

import pytest

jsbsim = pytest.importorskip(
    "jsbsim", reason="needs the optional jsbsim extra (pip install 'fcsdesign[jsbsim]')"
)

from fcsdesign import lateral, longitudinal, modes  # noqa: E402
from fcsdesign.design.points import condition_coordinates  # noqa: E402
from fcsdesign.jsbsim import linearize  # noqa: E402
from fcsdesign.jsbsim.grid import grid_aircraft, grid_coordinates  # noqa: E402

pytestmark = pytest.mark.jsbsim

ALTITUDES = (5000.0, 20000.0, 35000.0)
SPEEDS = (250.0, 350.0, 400.0, 450.0)


@pytest.fixture(scope="module")
def grid737():
    return grid_aircraft("737", ALTITUDES, SPEEDS)


def test_grid_conditions_and_failures(grid737):
    ac, failures = grid737
    assert ac.mil_class == "III" and "737" in ac.name
    assert len(ac.conditions) == 11 and len(failures) == 1
    f = failures[0]
    assert (f.name, f.altitude_ft, f.speed_kt) == ("h35000ft_v250kt", 35000.0, 250.0)
    assert "cannot be trimmed" in f.reason
    c = ac.conditions["h20000ft_v350kt"]
    g = grid_coordinates(c)
    assert (g["altitude_ft"], g["speed_kt"], g["speed"]) == (20000.0, 350.0, "TAS")
    assert g["V"] == pytest.approx(350.0 * 1852 / 3600, rel=1e-6)
    assert 0.5 < g["mach"] < 0.6  # 350 kt TAS at 20 000 ft (ISA a = 316 m/s)
    assert condition_coordinates(c)["altitude_ft"] == 20000.0


def test_a_grid_condition_equals_a_single_linearization(grid737):
    """As the envelope's points (tests/jsbsim/test_jsbsim_envelope.py): the trims of one model
    in sequence and of a fresh model agree to ~1e-5, so the modes agree to 1e-4."""
    ac, _ = grid737
    lin = linearize("737", altitude_ft=35000.0, speed_kt=450.0, altitude=True)
    for build, ref, mode in ((longitudinal, lin.longitudinal, "short_period"),
                             (lateral, lin.lateral, "dutch_roll")):
        got = getattr(modes(build(ac, "h35000ft_v450kt")), mode)
        want = getattr(modes(ref), mode)
        assert got.omega_n == pytest.approx(want.omega_n, rel=1e-4)
        assert got.zeta == pytest.approx(want.zeta, rel=1e-4)
