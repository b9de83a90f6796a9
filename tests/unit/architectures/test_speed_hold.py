"""Speed-hold architectures: the UC3M closed-loop formulas, the autothrottle, the shipped design.

* ``elevator_speed``: the interconnection must reproduce eqs. (1)-(2) of the UC3M notes
  ('Speed controller'), Ĝ_uδp = G_uδp/(1 + G_uδe J) and Ĝ_γδp = G_γδp − G_γδe J Ĝ_uδp,
  computed from the plant's own transfer functions with the same (filtered) J — an
  algebraic identity, so to 1e-9 relative on a frequency grid — and its characteristic
  equation (eqs. 3-4), f D_j + N_j N_uδe = 0, must give the closed-loop poles (1e-6 relative).
* ``autothrottle``: structure, errors, and the classical first guess of
  ``controllers/speed_hold.py`` (root loci, then a grid search; the tuner's starting point)
  pinned on the B-747 and the Navion (values from that procedure's evaluation; tolerances:
  poles 1e-3 relative, margins 0.1 dB / 0.1 deg, times 0.5 s, overshoot 0.2 %-points).
"""

from __future__ import annotations

import importlib.util
from pathlib import Path

import control as ct
import numpy as np
import pytest

import fcsdesign
from fcsdesign.analysis.time import step, step_metrics
from fcsdesign.architectures.speed_hold import autothrottle, elevator_speed
from fcsdesign.design.evaluate import evaluate
from fcsdesign.errors import DesignError

ROOT = Path(__file__).resolve().parents[3]
B747 = ROOT / "aircraft_data" / "b747_cruise.yaml"
NAVION = ROOT / "aircraft_data" / "navion.yaml"


def _script(name):
    spec = importlib.util.spec_from_file_location(f"ctl_{name}", ROOT / "controllers" /
                                                  f"{name}.py")
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


def _freq(sys, inp, out, s):
    """C (sI − A)^-1 B + D of one channel at the complex frequencies ``s``."""
    i, o = list(sys.input_labels).index(inp), list(sys.output_labels).index(out)
    A, B, C, D = (np.asarray(m, float) for m in (sys.A, sys.B, sys.C, sys.D))
    n = A.shape[0]
    return np.array([C[o] @ np.linalg.solve(x * np.eye(n) - A, B[:, i]) + D[o, i] for x in s])


@pytest.fixture(scope="module", params=[B747, NAVION], ids=["b747", "navion"])
def plant(request):
    return fcsdesign.longitudinal(fcsdesign.load_aircraft(request.param))


@pytest.mark.parametrize("k1,k2,tau_f", [(0.014, 0.016, 0.05), (0.03, 0.0, 0.05),
                                         (-0.01, 0.05, 0.02)])
def test_elevator_speed_reproduces_seed_equations_1_2(plant, k1, k2, tau_f):
    cl = elevator_speed(plant, k1, k2, tau_f=tau_f).closed_loop
    s = 1j * np.logspace(-3, 1.5, 60)
    J = k1 + k2 * s / (tau_f * s + 1)
    G_ue, G_up = _freq(plant, "delta_e", "u", s), _freq(plant, "delta_t", "u", s)
    G_ge, G_gp = _freq(plant, "delta_e", "gamma", s), _freq(plant, "delta_t", "gamma", s)
    Gh_up = G_up / (1 + G_ue * J)                 # notes' eq. (1)
    Gh_gp = G_gp - G_ge * J * Gh_up               # notes' eq. (2)
    np.testing.assert_allclose(_freq(cl, "delta_t", "u", s), Gh_up, rtol=1e-9, atol=1e-14)
    np.testing.assert_allclose(_freq(cl, "delta_t", "gamma", s), Gh_gp, rtol=1e-9,
                               atol=1e-14)
    # the elevator is the feedback: delta_e = -J u
    np.testing.assert_allclose(_freq(cl, "delta_t", "delta_e", s), -J * Gh_up, rtol=1e-9,
                               atol=1e-14)


def test_elevator_speed_characteristic_equation_3_4(plant):
    """Closed-loop poles = roots of f D_j + N_j N_uδe (notes' eqs. 3-4)."""
    k1, k2, tau_f = 0.014, 0.016, 0.05
    cl = elevator_speed(plant, k1, k2, tau_f=tau_f).closed_loop
    tf = ct.ss2tf(plant[list(plant.output_labels).index("u"),
                        list(plant.input_labels).index("delta_e")])
    N_ue, f = np.atleast_1d(np.squeeze(tf.num[0][0])), np.atleast_1d(np.squeeze(tf.den[0][0]))
    N_j, D_j = np.array([k1 * tau_f + k2, k1]), np.array([tau_f, 1.0])
    char = np.polyadd(np.polymul(f, D_j), np.polymul(N_j, N_ue))
    want = np.sort_complex(np.roots(char))
    got = np.sort_complex(np.linalg.eigvals(np.asarray(cl.A, float)))
    np.testing.assert_allclose(got, want, rtol=1e-6, atol=1e-9)


def test_elevator_speed_structure(plant):
    a = elevator_speed(plant, 0.01, 0.02)
    assert a.inputs == ("delta_t",)
    assert {b.signal for b in a.loop_breaks} == {"delta_e_cmd", "u_meas"}
    assert a.gains == {"k1": 0.01, "k2": 0.02}
    assert "delta_e" in a.outputs and "gamma" in a.outputs
    # with an actuator the loop is still closed through delta_e_cmd
    assert elevator_speed(plant, 0.01, 0.02, actuator_tau=0.05).closed_loop.nstates == \
        a.closed_loop.nstates + 1


def test_autothrottle_tracks_speed_with_attitude_hold(plant):
    a = autothrottle(plant, 0.05, 0.005, engine_tau=2.0,
                     pitch_gains={"k_p": -0.3, "k_q": -0.5})
    assert a.inputs == ("u_cmd", "theta_cmd")
    assert {"delta_t_cmd", "u_meas", "delta_e_cmd", "theta_meas", "q_fb"} == \
        {b.signal for b in a.loop_breaks}
    r = step(a.closed_loop, "u_cmd", "u", T=400.0)
    assert r.dc_gain == pytest.approx(1.0, abs=1e-9)  # the integrator removes the error
    assert fcsdesign.modes(plant).stable


def test_autothrottle_alone_cannot_hold_speed(plant):
    """Elevator fixed: the steady speed is set by the elevator, u/δt has a zero at the origin
    (M_δt = 0), so the speed loop gives no DC gain — why the design adds an attitude hold."""
    a = autothrottle(plant, 0.05, 0.0)
    assert a.inputs == ("u_cmd",)
    assert abs(step(a.closed_loop, "u_cmd", "u", T=100.0).dc_gain) < 1e-6


def test_autothrottle_errors(plant):
    with pytest.raises(DesignError, match="engine_tau"):
        autothrottle(plant, 0.05, engine_tau=0.0)
    with pytest.raises(DesignError, match="pitch_gains"):
        autothrottle(plant, 0.05, pitch_gains={"kp": -1.0})
    lat = fcsdesign.lateral(fcsdesign.load_aircraft(NAVION))
    with pytest.raises(DesignError, match="lacks signals"):
        autothrottle(lat, 0.05)
    with pytest.raises(DesignError, match="lacks signals"):
        elevator_speed(lat, 0.01)


# shipped design (controllers/speed_hold.py): gains, closed-loop poles (upper half plane),
# margins (worst-direction GM dB, |PM| deg) at every break, speed-step metrics
SHIPPED = {
    "b747": (B747, {"k_u": 0.04, "k_ui": 0.002, "theta_k_p": -0.26662, "theta_k_i": -0.0026662,
                    "theta_k_q": -0.63883},
             [-19.23129, -0.7213 + 0.9423j, -0.36142, -0.08941 + 0.0961j,
              -0.01789 + 0.00148j],
             {"delta_e_cmd": (np.inf, 117.95), "theta_meas": (37.89, 112.81),
              "q_fb": (np.inf, 135.49), "delta_t_cmd": (np.inf, 62.62),
              "u_meas": (np.inf, 62.62)},
             (4.4, 13.88, 0.20244), True),
    "navion": (NAVION, {"k_u": 0.06, "k_ui": 0.012, "theta_k_p": -0.14749,
                        "theta_k_i": -0.0014749, "theta_k_q": -0.0012022},
               [-20.08276, -2.32802 + 2.77257j, -0.45335, -0.13218 + 0.26572j, -0.05963,
                -0.0117],
               {"delta_e_cmd": (34.57, 94.02), "theta_meas": (32.87, 93.86),
                "q_fb": (np.inf, np.inf), "delta_t_cmd": (np.inf, 92.69),
                "u_meas": (np.inf, 92.69)},
               (5.16, 80.67, 0.14543), False),  # 5 % settling 80.7 s > 60 s: the tuner's job
}

@pytest.mark.parametrize("which", list(SHIPPED))
def test_shipped_speed_hold_design(which):
    path, gains, poles, margins, (os_pct, ts, dt_max), passes = SHIPPED[which]
    mod = _script("speed_hold")
    plant = mod.TEMPLATE.plant(fcsdesign.load_aircraft(path), None)
    d = mod.TEMPLATE.at(plant, mod.classical(plant))  # the classical first guess, pinned
    for k, v in gains.items():
        assert d.gains[k] == pytest.approx(v, rel=1e-3)
    got = np.linalg.eigvals(np.asarray(d.architecture.closed_loop.A, float))
    want = [z for w in poles for z in ((w, np.conj(w)) if np.iscomplex(w) else (w,))]
    assert got.size == len(want)
    for w in want:
        assert np.min(np.abs(got - w)) <= 1e-3 * abs(w)
    r = evaluate(d)
    assert r.passed is passes, r.summary()
    rows = {row["loop"]: row for row in r.margin_rows()}
    assert set(rows) == set(margins)
    for loop, (gm, pm) in margins.items():
        assert rows[loop]["gm_db"] == pytest.approx(gm, abs=0.1)
        assert abs(rows[loop]["pm_deg"]) == pytest.approx(pm, abs=0.1)
    u = r.demo("speed_step", "u")
    assert u.metrics.overshoot_pct == pytest.approx(os_pct, abs=0.2)
    assert u.metrics.settling_time == pytest.approx(ts, abs=0.5)
    assert np.max(np.abs(r.demo("speed_step", "delta_t").response.y)) == \
        pytest.approx(dt_max, rel=1e-3)
    m = step_metrics(u.response, band=0.05)
    assert m.steady_state == pytest.approx(0.025 * d.aircraft.condition().V, rel=1e-3)
