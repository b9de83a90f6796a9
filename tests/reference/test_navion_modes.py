"""Navion (aircraft_data/navion.yaml) modes and matrices against Nelson (1998).

Source: R. C. Nelson, *Flight Stability and Automatic Control*, 2nd ed. (1998): Example 4.3
(p. 158) gives the longitudinal roots of the Navion, short period -2.50 ± 2.59i and phugoid
-0.0171 ± 0.213i 1/s, and prints the A matrix in ft, s, rad; Example 5.3 (pp. 199-200) gives the
lateral roots, Dutch roll -0.487 ± 2.335i, roll -8.435 and spiral -0.00877 1/s, and prints the
[beta, p, r, phi] A matrix. (Roots and matrices as transcribed in public course material
— the book itself was not at hand; the transcriptions agree with each other and with the
digits of Jackson's independent Navion model, see aircraft_data/navion.yaml.)

Tolerances: Nelson drops Z_q (it moves A[w, q] by 2.8 % here) and rounds his dimensional
derivatives to 3-4 figures, so the eigenvalues are pinned to rtol 2e-2 (short period, phugoid,
Dutch roll), 2e-3 for the roll root, and 5e-2 for the spiral root (the small difference of two
products, most sensitive to rounding); the printed matrix entries to rtol 1e-2.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

import fcsdesign

FT = 0.3048
NAVION = Path(__file__).resolve().parents[2] / "aircraft_data" / "navion.yaml"


@pytest.fixture(scope="module")
def navion():
    return fcsdesign.load_aircraft(NAVION)


def test_longitudinal_roots(navion):
    table = fcsdesign.modes(fcsdesign.longitudinal(navion))
    sp, ph = table.short_period.eigenvalues[0], table.phugoid.eigenvalues[0]
    assert sp.real == pytest.approx(-2.50, rel=2e-2)
    assert abs(sp.imag) == pytest.approx(2.59, rel=2e-2)
    assert ph.real == pytest.approx(-0.0171, rel=2e-2)
    assert abs(ph.imag) == pytest.approx(0.213, rel=2e-2)


def test_lateral_roots(navion):
    table = fcsdesign.modes(fcsdesign.lateral(navion))
    dr = table.dutch_roll.eigenvalues[0]
    assert dr.real == pytest.approx(-0.487, rel=2e-2)
    assert abs(dr.imag) == pytest.approx(2.335, rel=2e-2)
    assert table.roll.eigenvalues[0].real == pytest.approx(-8.435, rel=2e-3)
    assert table.spiral.eigenvalues[0].real == pytest.approx(-0.00877, rel=5e-2)


def test_longitudinal_matrix_against_nelson_p158(navion):
    """Nelson's printed A (ft/s, rad): rows u, w, q; the w-row q entry is u0 = 176 ft/s there."""
    A = fcsdesign.longitudinal(navion).A
    printed = np.array([[-0.045, 0.036, 0.0, -32.2],
                        [-0.369, -2.02, 176.0, 0.0],
                        [0.0019, -0.0396, -2.948, 0.0]])
    # SI -> ft: force rows per (m/s) are unit-free; the q row per (m/s) scales by FT; g by 1/FT
    ours = np.array([[A[0, 0], A[0, 1], 0.0, A[0, 3] / FT],
                     [A[1, 0], A[1, 1], 176.0, 0.0],
                     [A[2, 0] * FT, A[2, 1] * FT, A[2, 2], 0.0]])
    np.testing.assert_allclose(ours, printed, rtol=1e-2, atol=1e-4)
    # Z_q is kept here (Nelson neglects it): A[w, q] = u0 + Z_q/m, 2.8 % below u0
    assert A[1, 2] == pytest.approx(176.0 * FT * (1 - 0.0277), rel=2e-3)


def test_lateral_matrix_against_nelson_p199(navion):
    A = fcsdesign.lateral(navion, sideslip="beta").A
    printed = np.array([[-0.254, 0.0, -1.0, 0.182],
                        [-16.02, -8.40, 2.19, 0.0],
                        [4.488, -0.350, -0.760, 0.0],
                        [0.0, 1.0, 0.0, 0.0]])
    np.testing.assert_allclose(A, printed, rtol=1e-2, atol=1e-4)


def test_control_derivatives_match_jackson_dimensional_model(navion):
    """Jackson's LaRCsim Navion (after Cannon, Stanford AA271): Z_de = -28.17 ft/s^2,
    L_da = 28.984, N_da = -0.2218, N_dr = -4.597 1/s^2 per rad (right-wing-down aileron)."""
    c = navion.condition()
    d, m = c.derivatives, c.mass
    assert d["Z_de"] / m / FT == pytest.approx(-28.17, rel=2e-3)
    assert d["L_da"] / c.inertia.Ix == pytest.approx(28.984, rel=5e-3)
    assert d["N_da"] / c.inertia.Iz == pytest.approx(-0.2218, rel=2e-2)
    assert d["N_dr"] / c.inertia.Iz == pytest.approx(-4.597, rel=5e-3)


def test_lateral_roots_against_the_seed_general_aviation_airplane(navion):
    """The general-aviation airplane (Nelson's Navion) of the "2025 PPTX" stability and control
    lecture slides prints lateral roots spiral -0.0087, Dutch roll -0.4897 ± 2.3468i and roll
    -8.4804 from slightly different rounding (S = 180 ft², U0 = 54 m/s); rtol 1e-2 (2e-2 for
    the spiral). Its longitudinal polynomial (phugoid -0.0077 ± 0.2153i) rests on different
    drag data and is not compared."""
    table = fcsdesign.modes(fcsdesign.lateral(navion))
    dr = table.dutch_roll.eigenvalues[0]
    assert table.spiral.eigenvalues[0].real == pytest.approx(-0.0087, rel=2e-2)
    assert dr.real == pytest.approx(-0.4897, rel=1e-2)
    assert abs(dr.imag) == pytest.approx(2.3468, rel=1e-2)
    assert table.roll.eigenvalues[0].real == pytest.approx(-8.4804, rel=1e-2)
