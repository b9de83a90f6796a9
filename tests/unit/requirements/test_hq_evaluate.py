"""MIL-F-8785C evaluation of the B-747 cruise condition (Class III, Category B), open loop.

Reference values, derived for this project from the B-747 eigenvalues of Etkin & Reid 1996
§6.2/6.5 (Heffley & Jewell NASA CR-2144 data; also printed in the UC3M lecture notes):
short period zeta 0.3865, omega_n 0.9623 rad/s; phugoid zeta 0.0489; roll tau_R 1/0.56248 =
1.778 s; spiral stable, t_half 95 s; Dutch roll zeta 0.0349, omega_n 0.947 rad/s. The
workbench rebuilds the plant from the nondimensional derivatives, so modal values are pinned to
0.3 % (omega_sp: the printed roots' 0.9623 is 0.07 % off the rebuilt 0.9616).
"""

import math

import control as ct
import numpy as np
import pytest

from fcsdesign.aircraft import load_aircraft
from fcsdesign.plant import lateral
from fcsdesign.requirements import evaluate_condition
from fcsdesign.requirements.evaluate import n_alpha, phi_beta, roll_rate_ratio, roll_step

B747 = "aircraft_data/b747_cruise.yaml"

# A from Etkin & Reid Tables 6.1/6.5 (derived, 7 figures), stability axes, SI, states u w q theta /
# v p r phi: used as an independent cross-check of n/alpha and |phi/beta|.
A_LONG = np.array([[-6.866611e-03, 1.394304e-02, 0, -9.81],
                   [-9.050889e-02, -3.148949e-01, 2.358933e02, 0],
                   [3.891810e-04, -3.361354e-03, -4.281412e-01, 0], [0, 0, 1, 0]])
B_DE = np.array([-5.73e-5, -5.4407, -1.158, 0.0])
A_LAT = np.array([[-5.577485e-02, 0, -2.359000e02, 9.81],
                  [-1.270288e-02, -4.351077e-01, 4.143359e-01, 0],
                  [3.566569e-03, -6.056041e-03, -1.458008e-01, 0], [0, 1, 0, 0]])
V = 235.9


@pytest.fixture(scope="module")
def ev():
    return evaluate_condition(B747)


def test_b747_open_loop_pinned(ev):
    assert (ev.mil_class, ev.category, ev.closed_loop) == ("III", "B", False)
    expect = {  # id: (value, rel tol, Level)
        "short_period_damping": (0.3865, 3e-3, 1),
        "phugoid": (0.0489, 3e-3, 1),
        "dutch_roll_damping": (0.0349, 3e-3, 3),  # below Level 2: zeta < 0.05/0.947
        "dutch_roll_frequency": (0.947, 3e-3, 1),
        "roll_mode": (1.778, 3e-3, 2),  # 1.4 < tau_R <= 3.0
    }
    for rid, (value, tol, level) in expect.items():
        c = ev.check(rid)
        assert c.value == pytest.approx(value, rel=tol), rid
        assert c.level == level, rid
    spiral = ev.check("spiral")
    assert spiral.level == 1 and spiral.value is None and "stable spiral" in spiral.note
    assert spiral.inputs["t_half"] == pytest.approx(95.0, rel=5e-3)
    assert ev.measurements.sp_omega_n == pytest.approx(0.9623, rel=3e-3)
    assert ev.level == 3  # worst applicable: the Dutch roll


def test_b747_cap_and_n_alpha(ev):
    # n/alpha by the section 6.2.5 definition (constant speed, pitch-control step, Z_de kept),
    # recomputed here from these matrices: 2x2 steady state of w, q.
    Ar, br = A_LONG[1:3, 1:3], B_DE[1:3]
    w_ss, q_ss = -np.linalg.solve(Ar, br)
    na_ref = V**2 * q_ss / (9.81 * w_ss)
    assert ev.measurements.n_alpha == pytest.approx(na_ref, rel=2e-3)
    assert ev.measurements.n_alpha == pytest.approx(7.13, abs=0.01)
    # the textbook approximation -U0 Z_w/g agrees with C_L_alpha/C_L = 4.920/0.654 = 7.52 (derived)
    assert ev.extras["n_alpha_zw_approx"] == pytest.approx(7.52, rel=1e-2)
    cap = ev.check("short_period_cap")
    assert cap.value == pytest.approx(0.9616**2 / na_ref, rel=3e-3)
    assert cap.level == 1  # Cat B: 0.085 <= CAP <= 3.6
    cat_a = evaluate_condition(B747, category="A")
    # CAP 0.13 is below the Cat A Level 2/3 line 0.16 (Fig. 1): worse than Level 3. (The
    # shortcut "only Level 2 for Cat A" overlooks that the Level 2 minimum is 0.16, not 0.085.)
    assert cat_a.check("short_period_cap").level == 4
    assert cat_a.check("short_period_frequency").level == 2  # omega_sp 0.96 < 1.0 (Fig. 1)
    assert ev.check("short_period_frequency").applies is False  # Fig. 2 has no floor


def test_b747_phi_beta_in_radians(ev):
    lam, vec = np.linalg.eig(A_LAT)
    k = int(np.argmax(lam.imag))
    ref = abs(vec[3, k]) / abs(vec[0, k] / V)  # beta = v/V
    assert ev.measurements.dr_phi_beta == pytest.approx(ref, rel=5e-3)
    d = ev.check("dutch_roll_damping")
    assert d.inputs["omega_n2_phi_beta"] < 20.0  # no |phi/beta| increment at this condition
    assert d.bounds[1].lo == pytest.approx(0.15 / 0.947, rel=3e-3)  # larger-zeta rule


def test_not_applicable_and_not_computable_are_separate(ev):
    fps = ev.check("flight_path_stability")
    assert fps.applies is False and fps.level is None and "PA" in fps.note
    rp = ev.check("roll_performance")
    assert rp.applies is True and rp.level is None and "not computable" in rp.note
    assert ev.check("roll_spiral_coupling").applies is False


def _yaw_damper(k_r: float, tau_wo: float = 3.0) -> ct.StateSpace:
    """B-747 with a washed-out yaw-rate damper delta_r = k_r r_wo (Cn_dr < 0: k_r > 0 damps)."""
    G = lateral(load_aircraft(B747))
    A, B = np.asarray(G.A), np.asarray(G.B)
    ir, jr = list(G.state_labels).index("r"), list(G.input_labels).index("delta_r")
    Acl = np.zeros((5, 5))
    Acl[:4, :4] = A
    Acl[4, ir], Acl[4, 4] = 1.0, -1.0 / tau_wo  # x' = r - x/tau, r_wo = r - x/tau
    Acl[:4, ir] += B[:, jr] * k_r
    Acl[:4, 4] -= B[:, jr] * k_r / tau_wo
    Bcl = np.zeros((5, 1))
    Bcl[:4, 0] = B[:, 0]
    states = [*G.state_labels, "x_wo"]
    C = np.vstack([np.eye(5)])
    return ct.ss(Acl, Bcl, C, 0, states=states, inputs=["delta_a"], outputs=states)


def test_b747_yaw_damper_brings_dutch_roll_to_level_1():
    cl = _yaw_damper(1.0)
    ev = evaluate_condition(B747, closed_loop=cl)
    assert ev.closed_loop
    d = ev.check("dutch_roll_damping")
    assert d.level == 1 and d.value > 0.15  # Level 1 needs zeta >= 0.15/omega_n here
    assert ev.check("dutch_roll_frequency").level == 1
    # same closed loop judged on the equivalent lateral system (3.1.12)
    eq = evaluate_condition(B747, closed_loop=cl, equivalent=True)
    assert eq.check("dutch_roll_damping").level == 1
    assert eq.check("equivalent_time_delay_roll").level == 1
    assert eq.loes[0].cost < 5.0


def test_roll_step_matches_first_order_roll_model():
    """Pure roll (decoupled): phi = (L_da/-L_p) [t - tau (1 - e^-t/tau)]; time to 30 deg."""
    Lp, Lda = -2.0, 1.5
    A = np.diag([-0.1, Lp, -0.5, 0.0])
    A[3, 1] = 1.0
    B = np.array([[0.0], [Lda], [0.0], [0.0]])
    sys = ct.ss(A, B, np.eye(4), 0, states=["v", "p", "r", "phi"], inputs=["delta_a"],
                outputs=["v", "p", "r", "phi"])
    step = roll_step(sys, "delta_a", V=100.0, t_final=10.0, dt=0.001)
    tau, pss = -1 / Lp, -Lda / Lp
    scale = math.radians(10.0)
    from scipy.optimize import brentq

    t30 = brentq(lambda t: scale * pss * (t - tau * (1 - math.exp(-t / tau)))
                 - math.radians(30), 0.01, 10)
    assert step.time_to_bank(math.radians(30), scale) == pytest.approx(t30, abs=2e-3)
    assert roll_rate_ratio(step) == (1.0, False)  # no oscillation, no bank reversal


def test_n_alpha_reduces_to_textbook_without_elevator_lift():
    B = B_DE.copy()
    B[1] = 0.0  # Z_de = 0: n/alpha = -U0 Z_w/g exactly
    sys = ct.ss(A_LONG, B.reshape(4, 1), np.eye(4), 0, states=["u", "w", "q", "theta"],
                inputs=["delta_e"], outputs=["u", "w", "q", "theta"])
    na, inv_t = n_alpha(sys, V, 9.81)
    assert na == pytest.approx(-V**2 * A_LONG[1, 1] / (9.81 * A_LONG[1, 2]), rel=1e-9)
    # = (U0/g)/T_theta2 up to the Z_q term: a_wq = U0 + Z_q/m = 235.8933 vs U0 = 235.9
    assert na == pytest.approx(V / 9.81 * inv_t, rel=5e-5)


def test_phi_beta_needs_sideslip_state():
    sys = ct.ss(A_LAT, np.zeros((4, 1)), np.eye(4), 0, states=["x", "p", "r", "phi"])
    with pytest.raises(ValueError, match="expected 'v' or 'beta'"):
        phi_beta(sys, complex(-0.033, 0.946), V)


def _pitch_damper(k_q: float, t_act: float) -> ct.StateSpace:
    """B-747 with a pitch-rate damper through a first-order actuator (Cm_de < 0: k_q > 0)."""
    from fcsdesign.plant import longitudinal

    G = longitudinal(load_aircraft(B747))
    A, B = np.asarray(G.A), np.asarray(G.B)
    je, iq = list(G.input_labels).index("delta_e"), list(G.state_labels).index("q")
    Acl = np.zeros((5, 5))
    Acl[:4, :4], Acl[:4, 4] = A, B[:, je]
    Acl[4, 4], Acl[4, iq] = -1.0 / t_act, k_q / t_act  # delta_e' = (cmd + k_q q - delta_e)/T
    Bcl = np.zeros((5, 1))
    Bcl[4, 0] = 1.0 / t_act
    states = [*G.state_labels, "delta_e"]
    return ct.ss(Acl, Bcl, np.eye(5), 0, states=states, inputs=["delta_e_cmd"], outputs=states)


def test_pitch_equivalent_system_of_a_fast_loop_matches_its_modes():
    # with a very fast actuator the closed loop is low order: the match must return the
    # closed-loop short period itself (to 1 %) and a negligible equivalent delay
    from fcsdesign.analysis.modes import modes

    cl = _pitch_damper(1.0, 0.002)
    sp = modes(cl).short_period
    ev = evaluate_condition(B747, closed_loop=cl, equivalent=True)
    assert ev.measurements.sp_zeta == pytest.approx(sp.zeta, rel=1e-2)
    assert ev.measurements.sp_omega_n == pytest.approx(sp.omega_n, rel=1e-2)
    assert ev.check("equivalent_time_delay_pitch").value < 0.005
    assert ev.closed_axes == ("longitudinal",)


def test_pitch_equivalent_delay_of_an_actuator_lag():
    # a 0.1 s actuator appears as an equivalent delay a little under its time constant
    ev = evaluate_condition(B747, closed_loop=_pitch_damper(1.0, 0.1), equivalent=True)
    tau = ev.check("equivalent_time_delay_pitch")
    assert 0.06 < tau.value < 0.1 and tau.level == 1
    assert ev.loes[0].cost < 10.0  # a good match (Hodgkinson)


def test_roll_performance_wiring_with_envelope():
    # speeds are illustrative (not published): they only exercise the range selection
    env = {"V_min": 60.0, "V_max": 200.0, "Vo_min": 70.0, "Vo_max": 150.0}
    small = evaluate_condition(B747, roll_input_max=math.radians(10), envelope=env)
    big = evaluate_condition(B747, roll_input_max=math.radians(20), envelope=env)
    r1, r2 = small.check("roll_performance"), big.check("roll_performance")
    assert r1.bounds[1].info["bank_deg"] == 30.0  # Table IXf: 30 deg for Class III
    assert r2.value < r1.value  # twice the aileron reaches 30 deg sooner
    for r in (r1, r2):  # the Level agrees with the Table IXf Cat B times of its range
        assert r.level == next(lv for lv in (1, 2, 3, 4)
                               if lv == 4 or r.value <= r.bounds[lv].hi * 1.005)
    # EAS = 235.9 sqrt(0.3045/1.225) = 117.6 m/s: 1.8 V_min = 108 <= V < 0.7 V_max = 140: M
    assert r1.inputs["speed_range"] == "M"


def test_dgamma_dV_units_deg_per_kt():
    from fcsdesign.requirements.evaluate import dgamma_dV

    # steady state x_ss = B for A = -I (theta' = q - theta): u = 1 m/s, alpha = 2/100 rad,
    # theta = 0.5 rad -> gamma = 0.48 rad per m/s = 0.48 * 57.29578 * 0.514444 deg/kt
    A = -np.eye(4)
    A[3, 2] = 1.0
    sys = ct.ss(A, np.array([[1.0], [2.0], [0.5], [0.0]]), np.eye(4), 0,
                states=["u", "w", "q", "theta"], inputs=["delta_e"])
    assert dgamma_dV(sys, 100.0) == pytest.approx(0.48 * math.degrees(1) * 1852 / 3600, rel=1e-9)


def test_catalogue_yaw_damper_design_brings_dutch_roll_to_level_1():
    """Issue 7 acceptance: the lateral catalogue's yaw damper (controllers/yaw_damper.py)."""
    import importlib.util
    from pathlib import Path

    path = Path(__file__).resolve().parents[3] / "controllers" / "yaw_damper.py"
    if not path.exists():
        pytest.skip("controllers/yaw_damper.py not present")
    spec = importlib.util.spec_from_file_location("catalogue_yaw_damper", path)
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    cl = mod.design(B747).architecture.closed_loop  # states are prefixed: lateral_v, ...
    ev = evaluate_condition(B747, closed_loop=cl)
    assert ev.check("dutch_roll_damping").level == 1
    assert ev.check("dutch_roll_frequency").level == 1
    assert evaluate_condition(B747).check("dutch_roll_damping").level == 3  # open loop
