"""Margins of SISO loops: every crossover, normalised phase margins, decreasing-gain margins,
the two stability verdicts, JSON safety, errors.  Hand-derived values are stated inline."""

from __future__ import annotations

import cmath
import json
import math

import control as ct
import numpy as np
import pytest
from hypothesis import HealthCheck, assume, given, settings
from hypothesis import strategies as st

from fcsdesign.analysis.frequency import as_siso, evaluate
from fcsdesign.analysis.margins import disk_from_alpha, margins
from fcsdesign.errors import DesignError, FcsError

s = ct.tf("s")


def _cl_poles(L):
    return np.asarray(ct.feedback(ct.ss(L), 1).poles())


def test_four_gain_crossovers_around_lightly_damped_modes():
    """Two lightly damped modes (zeta 0.01) split by a zero pair: |L| crosses 1 four times.
    Interlaced poles and zeros keep the phase within (-180, 0) deg, so the loop is stable."""
    z = 0.01
    L = 0.5 * (s**2 + 2 * z * 1.05 * s + 1.05**2) / (
        (s**2 + 2 * z * s + 1) * (s**2 + 2 * z * 1.1 * s + 1.21))
    m = margins(L)
    assert len(m.gain_crossovers) == 4
    for g in m.gain_crossovers:
        assert -180 < g.pm_deg <= 180
        assert abs(evaluate(as_siso(L), 1j * g.omega)[0]) == pytest.approx(1, rel=1e-9)
        # PM is the angle from -1 to L(j w_c): L(j w_c) = -exp(j PM)
        Lc = evaluate(as_siso(L), 1j * g.omega)[0]
        assert cmath.isclose(Lc, -cmath.exp(1j * math.radians(g.pm_deg)), rel_tol=1e-7)
    assert m.stable and m.agree and m.verdict == "stable"
    assert np.all(_cl_poles(L).real < 0)
    # python-control finds the same four crossovers
    ct_w = ct.stability_margins(L, returnall=True)[4]
    np.testing.assert_allclose([g.omega for g in m.gain_crossovers], np.sort(ct_w), rtol=1e-6)
    assert m.pm_deg == pytest.approx(3.2525, abs=1e-3)


def test_open_loop_unstable_plant_stabilised():
    """L = 2/(s - 1): P = 1, one counter-clockwise encirclement, closed-loop pole at -1.
    L(0) = -2 lies on the negative real axis: the gain may fall by 6.02 dB (k > 1/2)."""
    m = margins(2 / (s - 1))
    assert m.open_loop_rhp_poles == 1
    assert m.stable and m.agree
    assert m.gm_low_db == pytest.approx(-20 * math.log10(2), rel=1e-9)
    assert m.gm_low_omega == 0.0
    assert m.gm_db == math.inf  # any gain increase is fine
    assert m.phase_crossovers[0].kind == "decreasing"
    # |L| = 1 at w = sqrt(3), phase -120 deg -> PM 60 deg
    assert m.pm_omega == pytest.approx(math.sqrt(3), rel=1e-9)
    assert m.pm_deg == pytest.approx(60.0, rel=1e-9)


def test_conditionally_stable_loop_both_margins():
    """L = K (s+1)^2 / s^3 with K = 2 (a conditionally stable loop, Franklin et al. 6.4):
    closed loop s^3 + 2 s^2 + 4 s + 2 is stable; the gain may fall to k = 1/2 (Routh:
    char. poly s^3 + 2k s^2 + 4k s + 2k needs 8k^2 > 2k, k > 1/4... per unit K=2 -> k > 1/4)."""
    m = margins(2 * (s + 1) ** 2 / s**3)
    assert m.stable and m.agree
    # Routh for s^3 + 2k s^2 + 4k s + 2k: stable iff 2k * 4k > 2k, i.e. k > 1/4
    assert 10 ** (m.gm_low_db / 20) == pytest.approx(0.25, rel=1e-6)
    assert m.gm_db == math.inf


def test_unstable_closed_loop_reported():
    """L = 10/(s(s+1)(s+2)): Routh gives stability for K < 6; at K = 10 two RHP poles."""
    m = margins(10 / (s * (s + 1) * (s + 2)))
    assert not m.stable and m.agree and m.verdict == "unstable"
    assert "Z = 2" in m.nyquist_verdict.detail
    # the gain must fall by 20 log10(10/6) dB to restore stability
    assert m.gm_low_db == pytest.approx(-20 * math.log10(10 / 6), rel=1e-6)
    assert m.disk.alpha == 0.0


def test_delay_margin_puts_loop_on_minus_one():
    """At tau = delay margin, L(j w_c) exp(-j w_c tau) = -1 at the worst crossover."""
    L = 25 / (s**3 + 10 * s**2 + 10 * s + 10)
    m = margins(L)
    g = m.gain_crossovers[0]
    v = evaluate(as_siso(L), 1j * g.omega)[0] * cmath.exp(-1j * g.omega * m.delay_margin)
    assert v == pytest.approx(-1, abs=1e-9)


def test_no_crossovers_are_explicitly_infinite_and_json_safe():
    m = margins(0.5 / (s + 1))
    assert m.gain_crossovers == () and m.phase_crossovers == ()
    assert m.gm_db == math.inf and m.pm_deg == math.inf and m.delay_margin == math.inf
    d = m.to_dict()
    text = json.dumps(d, allow_nan=False)
    assert '"gm_db": "inf"' in text and '"gm_low_db": "-inf"' in text
    assert "closed loop stable" in str(m)


def test_state_space_and_static_input():
    L = ct.ss(25 / (s**3 + 10 * s**2 + 10 * s + 10))
    assert margins(L).pm_deg == pytest.approx(29.11, rel=1e-3)
    m = margins(-0.5)  # static u = -(-0.5) y: no dynamics, gain may double
    assert m.gm_db == pytest.approx(20 * math.log10(2))


def test_disk_from_alpha_formulas():
    """Balanced disk (sigma = 0): gain (1 +- a/2)/(1 -+ a/2), phase 2 atan(a/2)
    (Seiler et al. 2020, eq. 19)."""
    d = disk_from_alpha(0.5, 0.0)
    assert d.gm_high_db == pytest.approx(20 * math.log10(1.25 / 0.75))
    assert d.gm_low_db == pytest.approx(-d.gm_high_db)
    assert d.pm_deg == pytest.approx(math.degrees(2 * math.atan(0.25)))
    assert disk_from_alpha(2.5, 0.0).gm_db == math.inf


@pytest.mark.parametrize("bad, msg", [
    (ct.tf([[[1], [1]]], [[[1, 1], [1, 2]]]), "SISO"),
    (s + 1, "improper"),
    (ct.tf(1, [1, 0.5], dt=0.1), "discrete"),
    ("L", "TransferFunction"),
    (ct.ss([[-1.0]], [[1.0]], [[1.0]], [[-1.0]]), "ill-posed"),
])
def test_bad_input_errors(bad, msg):
    with pytest.raises(FcsError, match=msg):
        margins(bad)
    assert issubclass(DesignError, ValueError)


# ---------------------------------------------------------------- property test (500 loops)

@st.composite
def loops(draw):
    n_real = draw(st.integers(0, 3))
    n_cplx = draw(st.integers(0 if n_real else 1, 2))
    poles = [draw(st.floats(-5, 3)) for _ in range(n_real)]
    for _ in range(n_cplx):
        wn = draw(st.floats(0.05, 20))
        zeta = draw(st.sampled_from([-0.3, -0.02, 0.005, 0.02, 0.1, 0.4, 0.8]))
        poles += [complex(-zeta * wn, wn * math.sqrt(1 - zeta**2)),
                  complex(-zeta * wn, -wn * math.sqrt(1 - zeta**2))]
    if draw(st.booleans()) and draw(st.booleans()):
        poles.append(0.0)  # an integrator
    n = len(poles)
    nz = draw(st.integers(0, n - 1))
    zeros = [draw(st.floats(-8, 4)) for _ in range(nz)]
    k = draw(st.floats(-3, 3)) if True else 0
    gain = math.copysign(10 ** draw(st.floats(-2, 2)), k if k != 0 else 1.0)
    num = gain * np.real(np.poly(zeros)) if zeros else np.array([gain])
    den = np.real(np.poly(poles))
    return ct.tf(num, den)


# derandomize: the same 500 loops every run, so a red CI is reproducible (a counterexample
# found by random search is kept in test_margins_repeated_poles.py)
@settings(max_examples=500, deadline=None, derandomize=True,
          suppress_health_check=[HealthCheck.too_slow])
@given(loops())
def test_property_nyquist_verdict_equals_eigenvalue_verdict(L):
    """Over random loops (RHP poles, integrators, zeta down to 0.005, NMP zeros): the
    Nyquist verdict equals the eigenvalue verdict; margins are finite or +-inf, never NaN."""
    Ls = as_siso(L)
    Acl = Ls.A - Ls.B @ Ls.C / (1 + Ls.D)
    lam = np.linalg.eigvals(Acl)
    # exclude loops whose closed loop is (numerically) on the stability boundary
    assume(np.all(np.abs(lam.real) > 1e-5 * np.maximum(1, np.abs(lam))))
    m = margins(L)
    assert m.eigenvalue_verdict.verdict == m.nyquist_verdict.verdict, str(m)
    assert m.agree and not any("disagree" in n for n in m.notes)
    vals = [m.gm_db, m.gm_low_db, m.pm_deg, m.delay_margin, m.disk.alpha, m.disk.gm_db,
            m.disk.pm_deg, m.disk_s.alpha, m.disk_t.alpha]
    vals += [g.pm_deg for g in m.gain_crossovers] + [p.gm_db for p in m.phase_crossovers]
    assert not any(math.isnan(v) for v in vals)
    assert all(-180 < g.pm_deg <= 180 for g in m.gain_crossovers)
    json.dumps(m.to_dict(), allow_nan=False)


def test_a_nyquist_contour_through_minus_one_is_marginal_not_a_crash():
    """L = 1/s^2 passes exactly through -1 at omega = 1 (closed loop s^2 + 1: poles +-j):
    the encirclement count is undefined there, so both verdicts say marginal and the gain
    margin is 0 dB (the gain is on the boundary), not a ValueError from a NaN winding."""
    m = margins(1 / ct.tf("s") ** 2)
    assert m.eigenvalue_verdict.verdict == "marginal"
    assert m.nyquist_verdict.verdict == "marginal"
    assert not m.stable
    assert abs(m.gm_db) < 1e-9 and abs(m.pm_deg) < 1e-9
