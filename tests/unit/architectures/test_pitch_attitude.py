"""Pitch-attitude hold architecture and the classical design of ``controllers/pitch_attitude.py``.

Architecture: the controller cut from the plant must be δe_cmd = J(s)(θ_cmd − θ) − K_q q with
J(s) = k_i/s + k_p + k_d s/(τ_f s + 1) (UC3M notes, 'Pitch Attitude Controller'), to 1e-9 on
a frequency grid.
Classical design (the script's ``classical``: root loci, then a grid search; the tuner's
first guess): gains, closed-loop poles, margins at every loop break and θ-step metrics on
the B-747 and the Navion, from that procedure's evaluation (tolerances: poles 1e-3 relative,
margins 0.1 dB / 0.1 deg, settling 0.5 s, overshoot 0.2 %-points).
"""

from __future__ import annotations

import importlib.util
from pathlib import Path

import control as ct
import numpy as np
import pytest

import fcsdesign
from fcsdesign.analysis.time import step
from fcsdesign.architectures.pitch_attitude import pitch_attitude
from fcsdesign.design.evaluate import evaluate

ROOT = Path(__file__).resolve().parents[3]
B747 = ROOT / "aircraft_data" / "b747_cruise.yaml"
NAVION = ROOT / "aircraft_data" / "navion.yaml"
S = 1j * np.logspace(-3, 2, 40)


def _script(name):
    spec = importlib.util.spec_from_file_location(f"ctl_{name}", ROOT / "controllers" /
                                                  f"{name}.py")
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


def _freq(sys, inp, out, s):
    i, o = list(sys.input_labels).index(inp), list(sys.output_labels).index(out)
    A, B, C, D = (np.asarray(m, float) for m in (sys.A, sys.B, sys.C, sys.D))
    n = A.shape[0]
    return np.array([C[o] @ np.linalg.solve(x * np.eye(n) - A, B[:, i]) + D[o, i]
                     if n else D[o, i] for x in s])


@pytest.fixture(scope="module", params=[B747, NAVION], ids=["b747", "navion"])
def plant(request):
    return fcsdesign.longitudinal(fcsdesign.load_aircraft(request.param))


def test_control_law(plant):
    k_p, k_i, k_d, k_q, tau_f = -1.2, -0.3, -0.4, -0.5, 0.02
    arch = pitch_attitude(plant, k_p, k_i, k_d, tau_f=tau_f, k_q=k_q, actuator_tau=None)
    ctrl = ct.interconnect([b for b in arch.blocks if b is not plant],
                           inplist=["theta_cmd", "theta", "q"],
                           inputs=["theta_cmd", "theta", "q"], outlist=["delta_e"],
                           outputs=["delta_e"], check_unused=False)
    ctrl = ctrl if isinstance(ctrl, ct.StateSpace) else ct.ss(ctrl)
    J = k_i / S + k_p + k_d * S / (tau_f * S + 1)
    np.testing.assert_allclose(_freq(ctrl, "theta_cmd", "delta_e", S), J, rtol=1e-9)
    np.testing.assert_allclose(_freq(ctrl, "theta", "delta_e", S), -J, rtol=1e-9)
    np.testing.assert_allclose(_freq(ctrl, "q", "delta_e", S), -k_q * np.ones_like(S),
                               rtol=1e-9)


def test_structure_and_loop_breaks(plant):
    a = pitch_attitude(plant, -1.0, -0.1)
    assert a.inputs == ("theta_cmd",)
    assert {b.signal for b in a.loop_breaks} == {"delta_e_cmd", "theta_meas"}
    assert "k_q" not in a.gains
    b = pitch_attitude(plant, -1.0, -0.1, k_q=-0.5)
    assert {x.signal for x in b.loop_breaks} == {"delta_e_cmd", "theta_meas", "q_fb"}
    assert b.gains["k_q"] == -0.5
    # the actuator adds one state; the integrator removes the steady-state error
    assert a.closed_loop.nstates == pitch_attitude(plant, -1.0, -0.1,
                                                   actuator_tau=None).closed_loop.nstates + 1
    assert step(b.closed_loop, "theta_cmd", "theta", T=300.0).dc_gain == \
        pytest.approx(1.0, abs=1e-9)


SHIPPED = {
    "b747": (B747, {"k_p": -1.5, "k_i": -0.225, "k_q": -0.63883},
             [-19.31198, -0.56623 + 1.50195j, -0.14738 + 0.10495j, -0.01069],
             {"delta_e_cmd": (np.inf, 51.19), "theta_meas": (21.82, 57.00),
              "q_fb": (np.inf, 112.88)},
             (5.96, 11.32)),
    "navion": (NAVION, {"k_p": -1.0, "k_i": -0.3, "k_q": -0.0012022},
               [-20.61031, -1.5278 + 3.97742j, -0.83775, -0.47696, -0.04722],
               {"delta_e_cmd": (15.63, 62.85), "theta_meas": (15.44, 62.87),
                "q_fb": (np.inf, np.inf)},
               (9.00, 11.19)),
}


@pytest.mark.parametrize("which", list(SHIPPED))
def test_shipped_pitch_attitude_design(which):
    path, gains, poles, margins, (os_pct, ts) = SHIPPED[which]
    mod = _script("pitch_attitude")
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
    assert r.passed, r.summary()
    rows = {row["loop"]: row for row in r.margin_rows()}
    assert set(rows) == set(margins)
    for loop, (gm, pm) in margins.items():
        assert rows[loop]["gm_db"] == pytest.approx(gm, abs=0.1)
        assert abs(rows[loop]["pm_deg"]) == pytest.approx(pm, abs=0.1)
    th = r.demo("theta_step", "theta")
    assert th.metrics.overshoot_pct == pytest.approx(os_pct, abs=0.2)
    assert th.metrics.settling_time == pytest.approx(ts, abs=0.5)
