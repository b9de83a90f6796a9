"""B-747 cruise modes against Etkin & Reid 1996 §6.2, §6.5, as printed in the UC3M notes.

Source values: the UC3M Advanced Flight Mechanics lecture notes (Sanjurjo Rivo et al.), slides
"B-747 Longitudinal Stability" and "B-747 Lateral Stability". They were computed from Etkin's
English-unit matrices; this workbench rebuilds the plant from the rounded SI nondimensional
data, which moves the eigenvalues by up to ~0.5 % (checked for this project). Tolerance: rtol
1e-2 on eigenvalues and modal parameters, tighter (2e-3) where the rebuild agrees that well
(short period, phugoid frequency).
"""

from __future__ import annotations

import numpy as np
import pytest

import fcsdesign

RTOL = 1e-2


def test_longitudinal_eigenvalues(b747):
    table = fcsdesign.modes(fcsdesign.longitudinal(b747))
    ph, sp = table.phugoid.eigenvalues[0], table.short_period.eigenvalues[0]
    assert ph.real == pytest.approx(-0.003289, rel=RTOL)
    assert ph.imag == pytest.approx(0.06723, rel=2e-3)
    assert sp.real == pytest.approx(-0.3719, rel=2e-3)
    assert sp.imag == pytest.approx(0.8875, rel=2e-3)


def test_longitudinal_modal_table(b747):
    table = fcsdesign.modes(fcsdesign.longitudinal(b747))
    ph, sp = table.phugoid, table.short_period
    # modal table as printed: phugoid 93.4 s, 211 s, 2.25; short period 7.08 s, 1.86 s, 0.26
    assert ph.period == pytest.approx(93.4, rel=RTOL)
    assert ph.t_half == pytest.approx(211, rel=RTOL)
    assert ph.n_half == pytest.approx(2.25, rel=RTOL)
    assert sp.period == pytest.approx(7.08, rel=RTOL)
    assert sp.t_half == pytest.approx(1.86, rel=RTOL)
    assert sp.n_half == pytest.approx(0.26, rel=2e-2)  # printed to 2 figures (0.2633)


def test_longitudinal_characteristic_polynomial(b747):
    # as printed: λ⁴ + 0.750468 λ³ + 0.935494 λ² + 0.0094630 λ + 0.0041959
    poly = np.poly(fcsdesign.longitudinal(b747).A)
    np.testing.assert_allclose(poly, [1, 0.750468, 0.935494, 0.0094630, 0.0041959], rtol=RTOL)


def test_longitudinal_matrix_matches_digest_rebuild(b747):
    # the SI A matrix rebuilt from Etkin & Reid Table 6.1 (derived, 7 figures)
    A = np.array([[-6.866611e-03, 1.394304e-02, 0, -9.81],
                  [-9.050889e-02, -3.148949e-01, 2.358933e+02, 0],
                  [3.891810e-04, -3.361354e-03, -4.281412e-01, 0],
                  [0, 0, 1, 0]])
    np.testing.assert_allclose(fcsdesign.longitudinal(b747).A, A, rtol=1e-6, atol=1e-12)


def test_lateral_eigenvalues_and_modes(b747):
    table = fcsdesign.modes(fcsdesign.lateral(b747))
    assert table.spiral.eigenvalues[0].real == pytest.approx(-0.0072973, rel=RTOL)
    assert table.roll.eigenvalues[0].real == pytest.approx(-0.56248, rel=RTOL)
    dr = table.dutch_roll.eigenvalues[0]
    assert dr.real == pytest.approx(-0.033011, rel=RTOL)
    assert dr.imag == pytest.approx(0.94655, rel=2e-3)
    # modal table as printed: spiral t½ 95 s, roll t½ 1.23 s, Dutch roll 6.64 s, 21 s, 3.16
    assert table.spiral.t_half == pytest.approx(95, rel=RTOL)
    assert table.roll.t_half == pytest.approx(1.23, rel=RTOL)
    assert table.dutch_roll.period == pytest.approx(6.64, rel=RTOL)
    assert table.dutch_roll.t_half == pytest.approx(21, rel=RTOL)
    assert table.dutch_roll.n_half == pytest.approx(3.16, rel=RTOL)


def test_lateral_is_not_the_corrupt_printed_matrix(b747):
    """The lateral matrix printed in the UC3M notes (rows 3-4 copied from the longitudinal one)
    has an unstable spiral +0.0309; the plant rebuilt from Table 6.5 must be stable."""
    assert fcsdesign.modes(fcsdesign.lateral(b747)).stable


def test_theta_delta_e_transfer_function(b747):
    # UC3M notes (Etkin eqs. 7.7.2, 6.2.2):
    # G_θδe = −(1.158 s² + 0.3545 s + 0.003873)/(s⁴ + 0.750468 s³ + …)
    tf = fcsdesign.transfer_function(fcsdesign.longitudinal(b747), "delta_e", "theta")
    np.testing.assert_allclose(tf.num, [-1.158, -0.3545, -0.003873], rtol=RTOL)
    np.testing.assert_allclose(tf.den, [1, 0.750468, 0.935494, 9.463020e-3, 4.195875e-3],
                               rtol=RTOL)
    # derived: DC gain −0.92305 rad/rad, zeros −0.294786 and −0.011346
    assert tf.dc_gain == pytest.approx(-0.92305, rel=RTOL)
    np.testing.assert_allclose(sorted(tf.zeros.real), [-0.294786, -0.011346], rtol=RTOL)


def test_u_delta_e_numerator_in_si(b747):
    # UC3M notes (English units, ft/s per rad): −1.88e-4 s³ − 0.2491 s² + 24.68 s
    # + 11.16; in SI multiply by 0.3048
    tf = fcsdesign.transfer_function(fcsdesign.longitudinal(b747), "delta_e", "u")
    np.testing.assert_allclose(tf.num, np.array([-1.88e-4, -0.2491, 24.68, 11.16]) * 0.3048,
                               rtol=RTOL)
