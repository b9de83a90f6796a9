"""Routh array of the general-aviation airplane ("2025 PPTX" slides, 'Routh's Criterion').

0.3739λ⁴ + 1.9002λ³ + 4.9935λ² + 0.1642λ + 0.2296: the slides' array has first column
0.3739, 1.9002, 4.9612, 0.0763, 0.2296 — all positive, "the given system is stable" — and
Routh's discriminant R = D(BC − AD) − B²E = 0.71892 (derived). Tolerance: the slides' 4-5
printed figures.
"""

from __future__ import annotations

import numpy as np
import pytest

import fcsdesign


def test_general_aviation_routh_array():
    r = fcsdesign.routh([0.3739, 1.9002, 4.9935, 0.1642, 0.2296])
    # printed to 4 decimal places: half a unit of the last printed digit
    np.testing.assert_allclose(r.first_column, [0.3739, 1.9002, 4.9612, 0.0763, 0.2296],
                               rtol=0, atol=5e-5)
    assert r.stable and r.sign_changes == 0
    assert r.discriminant == pytest.approx(0.71892, rel=1e-4)


def test_b747_routh_discriminant():
    # UC3M notes, 'B-747 Longitudinal Stability': "E > 0 and R > 0 — No unstable modes";
    # R = 0.0041909 from the printed polynomial (derived)
    r = fcsdesign.routh([1, 0.750468, 0.935494, 0.0094630, 0.0041959])
    assert r.discriminant == pytest.approx(0.0041909, rel=1e-3)
    assert r.stable


def test_unstable_polynomials_counted():
    # (s − 1)(s + 2)(s² + s + 1): one RHP root
    r = fcsdesign.routh(np.poly([1, -2, -0.5 + 0.866j, -0.5 - 0.866j]).real)
    assert not r.stable and r.sign_changes == 1
    # s⁴ + s³ + 2s² + 2s + 3: zero in the first column (ε method), two RHP roots
    r = fcsdesign.routh([1, 1, 2, 2, 3])
    assert not r.stable and r.sign_changes == 2 and r.epsilon_used
    assert np.sum(np.roots([1, 1, 2, 2, 3]).real > 0) == 2
