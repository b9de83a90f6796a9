"""Repeated poles at the origin (review finding): a k-fold pole at s = 0 is split by the
eigensolver (±3e-8 for k = 2); it must still count as k poles on the axis, with no RHP pole
and no false phase crossover at ω = 0. Reference verdicts from Routh on 1 + L."""

from __future__ import annotations

import math

import control as ct
import numpy as np
import pytest

import fcsdesign


def test_double_integrator_with_lead_is_stable_for_all_gain():
    # L = 2(s + 0.5)/(s²(0.1 s + 1)): 1 + L → 0.1 s³ + s² + 2 s + 1, Routh: all positive and
    # 1·2 > 0.1·1, stable for every k > 0: no decreasing-gain limit
    m = fcsdesign.margins(ct.tf([2, 1], [0.1, 1, 0, 0]))
    assert m.open_loop_rhp_poles == 0 and m.stable and m.agree
    assert m.gm_db == math.inf and m.gm_low_db == -math.inf
    assert all(p.omega > 0 for p in m.phase_crossovers)


def test_triple_integrator_verdicts_agree():
    L = ct.tf([1, 1, 0.3], [1, 0, 0, 0]) * ct.tf([1], [0.1, 1])
    m = fcsdesign.margins(L)
    cl = np.roots(np.polyadd([0.1, 1, 0, 0, 0], [1, 1, 0.3]))
    assert m.agree and m.stable == bool(np.all(cl.real < 0))
    assert m.open_loop_rhp_poles == 0


def test_zero_at_origin_gives_no_phase_crossover_at_dc(b747):
    """q/δe has a zero at s = 0: L(0) ≈ 1e-15 is not a 300 dB phase crossover."""
    lon = fcsdesign.longitudinal(b747)
    L = -0.6 * ct.ss(lon.A, lon.B[:, :1], lon.C[[3], :], 0)  # q loop, δe = −0.6 q
    m = fcsdesign.margins(-L)
    assert all(p.omega > 0 for p in m.phase_crossovers)
    assert m.gm_db == math.inf or m.gm_db < 100


def test_disk_phase_margin_beyond_the_half_plane():
    """Seiler, Packard & Gahinet (2020) eq. 14: balanced α = 2 is a half plane (PM 90°);
    α = 3 (σ = 0) is the outside of a circle through −0.2 and −5: PM = acos(−0.3846) =
    112.6°; σ = ±1 with α = 3 contain the whole unit circle: PM 180°."""
    from fcsdesign.analysis.margins import disk_from_alpha

    assert disk_from_alpha(2.0, 0.0).pm_deg == pytest.approx(90.0)
    assert disk_from_alpha(3.0, 0.0).pm_deg == pytest.approx(112.62, abs=0.01)
    assert disk_from_alpha(3.0, 1.0).pm_deg == pytest.approx(180.0)
    assert disk_from_alpha(3.0, -1.0).pm_deg == pytest.approx(180.0)
    # the Seiler example: α = 0.4581 → ±25.80°
    assert disk_from_alpha(0.4581, 0.0).pm_deg == pytest.approx(25.80, abs=0.01)


def test_small_rhp_pole_beside_an_origin_pole_is_not_swallowed():
    """Counterexample found by the 500-loop property test: L = (s+1)/(s^4 + 0.39999 s^3 +
    3.999996 s^2 - 4e-5 s), poles 0, +1.0e-5 (RHP) and -0.2 +- 1.99j. Its closed loop is
    stable (eigenvalues, max Re -0.0697); the origin indentation must stay clear of the RHP
    pole so that Nyquist gives P = 1, N = -1, Z = 0 and the verdicts agree."""
    import control as ct

    from fcsdesign.analysis.margins import margins

    m = margins(ct.tf([1, 1], [1.0, 0.39999, 3.999996, -4.0e-05, 0.0]))
    assert m.eigenvalue_verdict.verdict == "stable"
    assert m.agree and m.nyquist_verdict.verdict == "stable"


#: Gain sets (a0, a1, a2, k, b0, b1, tau_c) of the B-747 altitude hold, drawn log-uniformly in
#: controllers/altitude_hold.py's bounds: each loop at delta_e_cmd has a triple pole at s = 0
#: (the altitude, the elevator PI's and the throttle PI's integrators) in a 10-state
#: realisation whose resolvent near s = 0 is beyond double precision at the contour's
#: indentation. Before the factored evaluation (analysis.frequency.SisoSS.factored) the
#: Nyquist count gave Z = -2, -1 and 1 here against the eigenvalues' 0, 0 and 2.
ALTITUDE_HOLD_GAINS = (
    (-1.31789, -3.83575, -3.91242, 0.00188, 0.00015, 0.00105, 7.0333),
    (-0.37897, -3.2115, -0.0426, 0.00038, 0.00562, 0.26011, 25.85369),
    (-0.05575, -7.10217, -0.01496, 0.03634, 0.00022, 0.01862, 14.81666),
)


@pytest.mark.parametrize("gains", ALTITUDE_HOLD_GAINS)
def test_triple_integrator_in_an_ill_conditioned_loop_counts_right(b747, gains):
    """The Nyquist count agrees with the closed-loop eigenvalues (Z = P + N >= 0, and Z the
    eigenvalues' right-half-plane count) at every loop break of the altitude hold."""
    from fcsdesign.analysis.frequency import FACTORED_RADIUS, as_siso, evaluate
    from fcsdesign.analysis.loops import break_loop
    from fcsdesign.architectures.altitude_hold import altitude_hold

    *g, tau_c = gains
    arch = altitude_hold(fcsdesign.longitudinal(b747, altitude=True), *g, tau_e=0.1,
                         tau_p=2.0, tau_c=tau_c)
    for lb in arch.loop_breaks:
        L = break_loop(arch.blocks, lb.signal)
        m = fcsdesign.margins(L, lb.signal)
        assert m.agree, (lb.signal, m.notes)
        rhp = sum(p.real > 0 for p in m.closed_loop_poles)
        assert m.nyquist_verdict.detail.endswith(f"Z = {rhp}"), m.nyquist_verdict.detail
    # on the indentation (radius 1e-6) L behaves as c/s^3: s^3 L(s) varies by the next Laurent
    # term only, |sum 1/z - sum 1/p| |s| (up to 2.8e-4 for these gains); the solve alone was
    # off by 100 % there. Across the factored form's radius L is continuous (the solve is
    # accurate there).
    S = as_siso(break_loop(arch.blocks, "delta_e_cmd"))
    s = 1e-6 * np.exp(1j * np.linspace(0.0, np.pi / 2, 9))
    c = s**3 * evaluate(S, s)
    assert np.max(np.abs(c / c[0] - 1.0)) < 1e-3
    r = FACTORED_RADIUS * np.array([1 - 1e-9, 1 + 1e-9]) * 1j
    inside, outside = evaluate(S, r)
    assert abs(inside / outside - 1.0) < 1e-6


@pytest.mark.parametrize("order", [8, 10])
def test_triple_integrator_with_a_pade_delay_counts_right(order):
    """A Padé delay (fcsdesign.blocks.delay, T = 5 ms) behind a triple integrator with lead:
    the zeros computed for it are rough (some missing, the rest misplaced), which must not
    spoil L near the origin (the factored form is anchored there, so those zeros contribute
    factors near 1; fitted at a distant point instead, the count was not an integer)."""
    import fcsdesign.blocks as blocks

    i = ct.ss(0.0, 1.0, 1.0, 0.0)
    d = blocks.delay(0.005, order)
    L = ct.series(i, i, i, ct.ss(ct.tf([2.0, 1.0], [0.1, 1.0])), ct.ss(d.A, d.B, d.C, d.D))
    m = fcsdesign.margins(L)
    assert m.agree, m.notes
