"""Yaw damper with washout on the B-747 cruise lateral plant (Etkin & Reid 1996 Tables 6.5,
7.3; UC3M Advanced Flight Mechanics notes, 'Yaw damper').

No published closed-loop numbers exist for this damper (the UC3M notes give figures only), so the
Dutch-roll damping against gain is checked two ways: against an independent hand-built
closed-loop matrix (numpy, from the plant matrices and the block equations; tolerance 1e-9)
and pinned to the values it gives (regression, 1e-4). The open-loop Dutch roll (ζ ≈ 0.035,
Level 3 for Class III Cat B, MIL-F-8785C Table VI) is the issue's number, from Etkin & Reid's roots.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

import fcsdesign
from fcsdesign.analysis.lateral_metrics import rudder_per_yaw_rate, washout_point
from fcsdesign.analysis.time import step
from fcsdesign.architectures.yaw_damper import damper_sign, yaw_damper
from fcsdesign.errors import DesignError
from fcsdesign.tuning.yaw_damper import dutch_roll_level, table_vi

TAU_W = 3.0
TAU_ACT = 0.1
#: (K_r [s], Dutch-roll zeta, omega_n [rad/s]) for tau_w = 3 s, rudder actuator 0.1 s.
PINNED = ((0.25, 0.085973, 0.922566), (0.5, 0.138284, 0.892123), (1.0, 0.240242, 0.806443),
          (1.5, 0.290857, 0.687469))


@pytest.fixture(scope="module")
def plant(b747):
    return fcsdesign.lateral(b747)


def _hand_closed_loop(plant, k_r, tau_w, tau_act):
    """x = [v, p, r, phi, x_wo, delta_r]: x_wo' = (r - x_wo)/tau_w,
    delta_r' = (k_r (r - x_wo) - delta_r)/tau_act."""
    A, B = np.asarray(plant.A), np.asarray(plant.B)
    M = np.zeros((6, 6))
    M[:4, :4] = A
    M[:4, 5] = B[:, 1]
    M[4, 2], M[4, 4] = 1 / tau_w, -1 / tau_w
    M[5, 2], M[5, 4], M[5, 5] = k_r / tau_act, -k_r / tau_act, -1 / tau_act
    return M


def _dutch_roll(eigs, near):
    up = eigs[eigs.imag > 0]
    return up[np.argmin(np.abs(up - near))]


def test_sign_follows_from_the_plant(plant):
    # N_dr < 0 on the B-747 (Cn_dr = -0.1257, Etkin & Reid Table 7.3): r/delta_r < 0 at high
    # frequency, so delta_r = +K_r r_wo with K_r > 0
    assert damper_sign(plant) == 1
    assert "positive feedback" in yaw_damper(plant, 1.0).description


def test_open_loop_dutch_roll_is_level_3(plant, b747):
    pt = dutch_roll_level(plant, b747.mil_class, b747.category, b747.condition().V)
    assert pt.zeta == pytest.approx(0.035, abs=0.001)
    assert pt.level == 3  # zeta*omega 0.033 < 0.05 (Level 2 floor)


@pytest.mark.parametrize("k_r,zeta,omega", PINNED)
def test_dutch_roll_damping_against_gain(plant, k_r, zeta, omega):
    cl = yaw_damper(plant, k_r, TAU_W, actuator_tau=TAU_ACT).closed_loop
    dr = fcsdesign.modes(cl).dutch_roll
    assert dr.zeta == pytest.approx(zeta, abs=1e-4)
    assert dr.omega_n == pytest.approx(omega, abs=1e-4)
    hand = np.linalg.eigvals(_hand_closed_loop(plant, k_r, TAU_W, TAU_ACT))
    lam = _dutch_roll(hand, complex(dr.eigenvalues[0].real, abs(dr.eigenvalues[0].imag)))
    assert abs(lam) == pytest.approx(dr.omega_n, rel=1e-9)
    assert -lam.real / abs(lam) == pytest.approx(dr.zeta, rel=1e-9)


def test_damping_grows_with_gain_and_washout_time_constant(plant):
    z = [fcsdesign.modes(yaw_damper(plant, k, TAU_W).closed_loop).dutch_roll.zeta
         for k, _, _ in PINNED]
    assert np.all(np.diff(z) > 0)
    by_tau = [fcsdesign.modes(yaw_damper(plant, 1.0, tw).closed_loop).dutch_roll.zeta
              for tw in (1.0, 2.0, 3.0, 5.0)]
    assert np.all(np.diff(by_tau) > 0)  # short washout costs damping


def test_washout_removes_the_steady_turn_opposition(plant, b747):
    cond = b747.condition()
    with_wo = yaw_damper(plant, 1.0, TAU_W)
    without = yaw_damper(plant, 1.0, None)
    assert rudder_per_yaw_rate(with_wo) == pytest.approx(0.0, abs=1e-12)
    assert rudder_per_yaw_rate(without) == pytest.approx(1.0, rel=1e-12)
    # the held-aileron steady turn: unopposed with washout, throttled without it
    a = washout_point(with_wo, plant, cond.V, cond.g)
    b = washout_point(without, plant, cond.V, cond.g)
    assert a.turn_rate_ratio == pytest.approx(1.0, abs=1e-9)
    assert b.turn_rate_ratio < 0.2
    # 30 deg bank, r = g tan(30 deg)/V: the pure damper holds K_r r of rudder
    r30 = cond.g * math.tan(math.radians(30.0)) / cond.V
    assert b.turn_rudder_deg == pytest.approx(math.degrees(r30), rel=1e-9)
    assert a.turn_rudder_deg == pytest.approx(0.0, abs=1e-9)


def test_turn_entry_rudder_command_decays_only_with_washout(plant):
    ends = {}
    for tw in (TAU_W, None):
        r = step(yaw_damper(plant, 1.0, tw).closed_loop, "delta_a", "delta_r_cmd", T=1500.0)
        ends[tw] = (float(np.max(np.abs(r.y))), float(abs(r.y[-1])))
    peak, end = ends[TAU_W]
    assert end < 1e-3 * peak  # washed out (after ~10 spiral time constants)
    peak0, end0 = ends[None]
    assert end0 > 0.3 * peak0  # a pure damper keeps opposing the turn


def test_table_vi_class_iii_cat_b_level_1():
    # MIL-F-8785C §3.3.1.1 Table VI, p. 22
    assert table_vi(1, "III", "B") == (0.08, 0.15, 0.4)
    assert table_vi(1, "I", "A") == (0.19, 0.35, 1.0)
    assert table_vi(2, "III", "B") == (0.02, 0.05, 0.4)
    with pytest.raises(DesignError, match="class"):
        table_vi(1, "V", "B")


def test_bad_input_is_a_clear_error(plant, b747):
    with pytest.raises(DesignError, match="expected output 'r'"):
        damper_sign(fcsdesign.longitudinal(b747))
    with pytest.raises(DesignError, match="k_r"):
        yaw_damper(plant, float("nan"))


def test_table_vi_helper_agrees_with_the_compliance_engine(plant, b747):
    # the helper used to select gains against fcsdesign.requirements.evaluate_condition
    from fcsdesign.requirements import evaluate_condition

    cond = b747.condition()
    for k_r in (0.25, 1.055):
        cl = yaw_damper(plant, k_r, TAU_W).closed_loop
        mine = dutch_roll_level(cl, b747.mil_class, b747.category, cond.V)
        hq = evaluate_condition(b747, closed_loop=cl)
        assert hq.check("dutch_roll_damping").level == mine.level
        assert hq.check("dutch_roll_damping").value == pytest.approx(mine.zeta, abs=1e-6)
