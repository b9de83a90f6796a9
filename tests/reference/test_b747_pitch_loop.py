"""B-747 pitch-attitude loop of the UC3M Advanced Flight Mechanics lecture notes ('Pitch
Attitude Controller'; Etkin & Reid Fig. 8.5), plant from the notes' slide:

    G_theta_de = -(1.158 s^2 + 0.3545 s + 0.003873) /
                 (s^4 + 0.750468 s^3 + 0.935494 s^2 + 9.463020e-3 s + 4.195875e-3),

unity feedback e = theta_c - theta, delta_e = J(s) e, J = Ki/s + Kp + Kd s (all gains
negative because G(0) = -0.923).  Closed-loop poles, DC value, peak, y(120 s) and 2 %
settling time are values derived for this project from the notes' TF (4-5
figures): tolerances 1e-3 relative on values, 0.05 s on peak times, 0.5 % on settling
times.  The notes print no margins: the margin pins below are this workbench's values,
cross-checked against python-control's stability_margins (same crossovers, 1e-6).
"""

from __future__ import annotations

import control as ct
import numpy as np
import pytest

from fcsdesign.analysis.margins import margins
from fcsdesign.analysis.rootlocus import root_locus
from fcsdesign.analysis.time import step, step_metrics

s = ct.tf("s")
G = ct.tf(-(1.158 * s**2 + 0.3545 * s + 0.003873) / (
    s**4 + 0.750468 * s**3 + 0.935494 * s**2 + 9.463020e-3 * s + 4.195875e-3),
    inputs="delta_e", outputs="theta")

# case: (J, DC, peak, t_peak, y(120), ts_2% or None (> 120 s), closed-loop poles)
CASES = {
    "P -0.5": (-0.5 + 0 * s, 0.3158, 0.7968, 13.92, 0.3187, 107.4,
               [-0.3109 + 1.1548j, -0.0643 + 0.0122j]),
    "P -2": (-2 + 0 * s, 0.6486, 1.2825, 1.84, 0.6939, None,
             [-0.2607 + 1.7494j, -0.2109, -0.0181]),
    "P -4": (-4 + 0 * s, 0.7869, 1.5050, 1.37, 0.8266, None,
             [-0.2477, -0.2441 + 2.3187j, -0.0146]),
    "PI -0.5/-0.5": (-0.5 - 0.5 / s, 1.0, 1.5281, 3.33, 0.9933, 51.4,
                     [-0.2852 + 0.2372j, -0.0845 + 1.1248j, -0.0111]),
    "PID Kd -0.5": (-0.5 - 0.5 / s - 0.5 * s, 1.0, 1.1480, 4.21, 0.9933, 23.5,
                    [-0.3696 + 0.9754j, -0.2896 + 0.2776j, -0.0111]),
    "PID Kd -2": (-0.5 - 0.5 / s - 2 * s, 1.0, 1.1699, 8.37, 0.9933, 37.0,
                  [-2.1977, -0.5683, -0.1447 + 0.3453j, -0.0111]),
    "PID Kd -4": (-0.5 - 0.5 / s - 4 * s, 1.0, 1.1449, 10.89, 0.9934, 48.6,
                  [-4.8043, -0.4203, -0.0734 + 0.2852j, -0.0111]),
}

# workbench margins: (gain crossovers [(w rad/s, PM deg)], phase crossovers [(w, GM dB)],
# balanced disk alpha)
MARGINS = {
    "P -0.5": ([(0.01942, -119.18), (0.29263, 119.408)], [], 0.9781),
    "P -2": ([(1.70556, 22.648)], [], 0.3846),
    "P -4": ([(2.29708, 14.012)], [], 0.2428),
    "PI -0.5/-0.5": ([(1.0699, 15.917)], [(1.32823, 4.815)], 0.2304),
    "PID Kd -0.5": ([(0.82884, 70.601)], [], 1.2762),
    "PID Kd -2": ([(0.43996, 94.339), (0.56515, 143.416), (2.49687, 96.488)], [], 1.2816),
    "PID Kd -4": ([(0.33293, 102.016), (0.38346, 146.35), (4.75232, 94.148)], [], 1.2862),
}


def _loop(J):
    return ct.minreal(ct.tf(J) * ct.tf(G), verbose=False)


@pytest.mark.parametrize("name", list(CASES))
def test_closed_loop_step_metrics(name):
    J, dc, peak, tp, y120, ts, poles = CASES[name]
    T = ct.feedback(_loop(J), 1)
    cl = np.sort_complex(np.asarray(T.poles()))
    for p in poles:
        assert np.min(np.abs(cl - p)) < 2e-4, (p, cl)
    r = step(T, T=120.0)
    m = step_metrics(r, band=0.02)
    assert m.steady_state == pytest.approx(dc, rel=1e-3)
    assert m.peak == pytest.approx(peak, rel=1e-3)
    assert m.peak_time == pytest.approx(tp, abs=0.05)
    assert m.y_end == pytest.approx(y120, rel=1e-3)
    if ts is None:
        assert m.status == "not settled within T" and m.settling_time is None
    else:
        assert m.status == "settled"
        assert m.settling_time == pytest.approx(ts, rel=5e-3)


@pytest.mark.parametrize("name", list(MARGINS))
def test_margins_pinned_and_cross_checked(name):
    J = CASES[name][0]
    L = _loop(J)
    m = margins(L)
    gcs, pcs, alpha = MARGINS[name]
    assert m.stable and m.agree
    assert [round(g.omega, 4) for g in m.gain_crossovers] == pytest.approx(
        [w for w, _ in gcs], abs=2e-4)
    assert [g.pm_deg for g in m.gain_crossovers] == pytest.approx([p for _, p in gcs], abs=2e-3)
    assert [p.gm_db for p in m.phase_crossovers] == pytest.approx([g for _, g in pcs], abs=2e-3)
    assert m.disk.alpha == pytest.approx(alpha, abs=2e-4)
    _, pm, _, _, wpc, _ = ct.stability_margins(L, returnall=True)
    np.testing.assert_allclose(sorted(wpc), [g.omega for g in m.gain_crossovers], rtol=1e-6)
    np.testing.assert_allclose(np.sort(pm), np.sort([g.pm_deg for g in m.gain_crossovers]),
                               atol=1e-6)


def test_root_locus_negative_gain():
    """theta/delta_e locus for K < 0: the phugoid pair (-0.00329 +- 0.0672j) meets on the
    real axis near s = -0.065 (break-in, K = -0.514) and one branch ends on the N_theta zero
    -0.0113; the short period pair rises towards the zero-free asymptotes; stable for every
    negative gain examined; K = -0.5, -2, -4 reproduce the derived poles."""
    rl = root_locus(G, sign=-1, gains=np.concatenate([[0], np.logspace(-3, 2, 2000)]))
    assert "K = -1 * k" in rl.convention
    (lo, hi), = rl.stable_ranges
    assert lo == 0.0 and hi == float("inf")
    assert rl.breakaway[0][0] == pytest.approx(-0.06542, abs=1e-4)
    assert rl.breakaway[0][1] == pytest.approx(-0.5144, abs=1e-3)
    for K, name in ((-0.5, "P -0.5"), (-2, "P -2"), (-4, "P -4")):
        cl = rl.poles_at(K)
        for p in CASES[name][6]:
            assert np.min(np.abs(cl - p)) < 2e-4
    zeros = np.sort(np.real(rl.zeros))
    np.testing.assert_allclose(zeros, [-0.294786, -0.011346], rtol=1e-3)
    # the slow real branch ends on the -0.011346 zero at large |K|
    assert np.min(np.abs(rl.branches[-1] - (-0.011346))) < 1e-3
