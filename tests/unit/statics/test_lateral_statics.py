"""Lateral-directional steady flight: each solve satisfies the equations it claims.

Steady turn (Phillips 2010 Example 6.7.1): Ω = g tan φ/V, p = −Ω sin γ, q = Ω cos γ sin φ,
r = Ω cos γ cos φ, n = 1/cos φ; steady sideslip (the UC3M "Advanced Flight Mechanics" lecture
notes, "Steady sideslip"); one-engine-out trim (Nelson 1998 ch. 2).
"""

from __future__ import annotations

import math

import pytest

import fcsdesign
from fcsdesign.errors import DesignError
from fcsdesign.statics import (
    crosswind_landing,
    engine_out_trim,
    steady_sideslip,
    steady_turn,
    turn_sweep,
)
from tests.conftest import DATA


@pytest.fixture(scope="module")
def navion():
    return fcsdesign.load_aircraft(DATA / "navion.yaml")


def test_turn_kinematics_and_symmetry(navion):
    cond = navion.condition()
    t = steady_turn(navion, phi=math.radians(45))
    Om = cond.g / cond.V  # tan 45° = 1
    assert t.n == pytest.approx(math.sqrt(2), rel=1e-12)
    assert t.q == pytest.approx(Om * math.sin(math.radians(45)), rel=1e-12)
    assert t.r == pytest.approx(Om * math.cos(math.radians(45)), rel=1e-12)
    assert t.p == 0.0  # level turn
    left = steady_turn(navion, phi=math.radians(-45))
    # mirror image: lateral unknowns change sign, longitudinal ones do not
    for k in ("beta", "delta_a", "delta_r"):
        assert getattr(left, k) == pytest.approx(-getattr(t, k), rel=1e-9)
    for k in ("alpha", "delta_e"):
        assert getattr(left, k) == pytest.approx(getattr(t, k), rel=1e-9)


def test_turn_lift_increment_is_n_minus_one_weights(navion):
    """Normal-force balance: ΔZ = Z_w w + Z_q q + Z_δe δe = −m g (n − 1) (Z_ẇ = 0 here)."""
    cond = navion.condition()
    d = cond.derivatives
    t = steady_turn(navion, phi=math.radians(60))
    dZ = d["Z_w"] * cond.V * t.alpha + d["Z_q"] * t.q + d["Z_de"] * t.delta_e
    assert dZ == pytest.approx(-cond.mass * cond.g * (t.n - 1.0), rel=1e-9)


def test_turn_sweep_table(navion):
    sw = turn_sweep(navion, phi_deg=(0, 30, 60))
    assert [round(math.degrees(p.phi)) for p in sw.points] == [0, 30, 60]
    assert sw.points[0].alpha == pytest.approx(0.0, abs=1e-15)
    assert sw.points[2].delta_e < sw.points[1].delta_e < 0  # more pull at higher bank
    assert "phi deg" in str(sw) and len(sw.to_dict()["points"]) == 3


def test_bank_angle_limit(navion):
    with pytest.raises(DesignError, match="bank angle"):
        steady_turn(navion, phi=math.radians(89))


def test_sideslip_signs_navion(navion):
    """Positive β (wind from the right): directional stability C_nβ > 0 yaws the nose right,
    so the rudder holds it with trailing edge left (δr > 0 here); the dihedral effect
    C_lβ < 0 rolls left, held by right-wing-down aileron (δa > 0); the side force is
    balanced by banking into the wind (φ > 0)."""
    s = steady_sideslip(navion)
    assert s.delta_r_per_beta > 0 and s.delta_a_per_beta > 0 and s.phi_per_beta > 0


def test_crosswind_is_the_sideslip_at_the_crosswind_angle(navion):
    cond = navion.condition()
    s = steady_sideslip(navion)
    cw = crosswind_landing(navion, crosswind=10.0)
    beta = math.atan(10.0 / cond.V)
    assert cw.beta == pytest.approx(beta)
    assert cw.delta_r == pytest.approx(s.delta_r_per_beta * beta)
    assert cw.phi == pytest.approx(s.phi_per_beta * beta)


@pytest.mark.parametrize("mode", ["wings_level", "zero_sideslip"])
def test_engine_out_trim_balances_the_moment(navion, mode):
    cond = navion.condition()
    d = cond.derivatives
    N_T = 2000.0
    e = engine_out_trim(navion, yawing_moment=N_T, mode=mode)
    v = cond.V * e.beta
    Y = d["Y_v"] * v + d["Y_da"] * e.delta_a + d["Y_dr"] * e.delta_r \
        + cond.mass * cond.g * e.phi
    L = d["L_v"] * v + d["L_da"] * e.delta_a + d["L_dr"] * e.delta_r
    N = d["N_v"] * v + d["N_da"] * e.delta_a + d["N_dr"] * e.delta_r + N_T
    assert max(abs(Y), abs(L), abs(N)) < 1e-6
    assert (e.phi == 0.0) if mode == "wings_level" else (e.beta == 0.0)
    # nose-right engine moment: left pedal (rudder trailing edge left, δr > 0)
    assert e.delta_r > 0
    with pytest.raises(DesignError, match="mode"):
        engine_out_trim(navion, yawing_moment=N_T, mode="crabbed")


def test_results_print_and_serialise(navion):
    from fcsdesign.statics import coefficients

    t = steady_turn(navion, phi=math.radians(30))
    assert "phi = 30.0 deg" in str(t) and t.to_dict()["phi_deg"] == pytest.approx(30.0)
    assert "C_Lalpha = 4.4400" in str(coefficients(navion))
