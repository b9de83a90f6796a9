"""Mode approximations as the UC3M notes write them (Etkin & Reid 1996 §6.3, §6.8).

The notes' values are printed to 3 figures and were computed from Etkin's English-unit data;
tolerance rtol 1e-2 (2e-2 for the 'sum of dampings' estimate, printed to 3 figures with a
rounding-sensitive difference).
"""

from __future__ import annotations

import pytest

import fcsdesign


def _by_name(approx):
    return {a.name: a for a in approx}


def test_lateral_approximations(b747):
    a = _by_name(fcsdesign.lateral_approximations(b747))
    assert a["spiral (D λ + E = 0)"].value.real == pytest.approx(-0.00725, rel=1e-2)
    assert a["roll (1-DOF)"].value.real == pytest.approx(-0.434, rel=1e-2)
    # "23 % smaller than true value"
    assert a["roll (1-DOF)"].relative_error == pytest.approx(0.23, abs=0.01)
    assert a["spiral (McRuer roll-spiral)"].value.real == pytest.approx(-0.00734, rel=1e-2)
    assert a["roll (McRuer roll-spiral)"].value.real == pytest.approx(-0.597, rel=1e-2)
    dr = a["Dutch roll (flat, p = φ = 0)"].value
    assert dr.real == pytest.approx(-0.1008, rel=1e-2)
    assert dr.imag == pytest.approx(0.9157, rel=1e-2)
    n_dr = a["Dutch roll damping (sum of dampings)"]
    assert n_dr.value.real == pytest.approx(-0.0159, rel=2e-2)
    # "Error in 100 % (subestimated)": exact −0.0330 is about twice the estimate
    assert n_dr.exact.real / n_dr.value.real == pytest.approx(2.07, rel=2e-2)


def test_longitudinal_approximations(b747):
    a = _by_name(fcsdesign.longitudinal_approximations(b747))
    # derived with the notes' formulas: Lanchester T = 106.84 s,
    # M_u = 0 phugoid ωn = 0.06115 rad/s, ζ = 0.05615; C_Zu = 0 ζ = 0.04649;
    # short-period 2-DOF −0.371518 ± 0.888659i
    lan = a["phugoid (Lanchester)"].value
    assert 2 * 3.141592653589793 / lan.imag == pytest.approx(106.84, rel=1e-3)
    ph = a["phugoid (M_u = 0)"].value
    assert abs(ph) == pytest.approx(0.06115, rel=1e-3)
    assert -ph.real / abs(ph) == pytest.approx(0.05615, rel=1e-3)
    cz = a["phugoid (C_Zu = 0)"].value
    assert -cz.real / abs(cz) == pytest.approx(0.04649, rel=1e-3)
    sp = a["short period (2-DOF w, q)"].value
    assert sp.real == pytest.approx(-0.371518, rel=1e-4)
    assert sp.imag == pytest.approx(0.888659, rel=1e-4)
