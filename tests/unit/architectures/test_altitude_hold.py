"""Altitude-hold architectures: the UC3M notes' control laws, the cascade, the shipped design.

* The notes' structure's controller, cut from the plant, must be their eqs. (15)-(16)
  (UC3M notes, 'Altitude Controller'): δe = J_e(s)(k(h_cmd − h) − θ), δp = J_p(s) C_p(s)
  (u_cmd − u), with J_e = (a0/s + a1 + a2 s)/(1 + τ_e s), C_p = b0/s + b1 + b2 s/(τ_f s + 1),
  J_p = 1/(1 + τ_p s) — checked on a frequency grid to 1e-9 relative (an identity).
* The command prefilter F_c = 1/(1 + τ_c s) (not in the notes) changes the command path only.
* The cascade (altitude → θ_cmd → pitch-attitude hold, plus autothrottle) closes and tracks on
  both aircraft files.
* The classical design of ``controllers/altitude_hold.py`` (its ``classical``, the tuner's
  first guess) pinned on the B-747 and the Navion (values from that procedure's evaluation;
  tolerances: poles 1e-3 relative, margins 0.1 dB / 0.1 deg, settling 0.5 s, overshoot
  0.2 %-points).
"""

from __future__ import annotations

import importlib.util
from pathlib import Path

import control as ct
import numpy as np
import pytest

import fcsdesign
from fcsdesign.analysis.loops import loop_margins
from fcsdesign.analysis.time import step
from fcsdesign.architectures.altitude_hold import (
    altitude_hold,
    altitude_hold_cascade,
    elevator_compensator,
)
from fcsdesign.design.evaluate import evaluate
from fcsdesign.errors import DesignError

ROOT = Path(__file__).resolve().parents[3]
B747 = ROOT / "aircraft_data" / "b747_cruise.yaml"
NAVION = ROOT / "aircraft_data" / "navion.yaml"
S = 1j * np.logspace(-3, 1.5, 40)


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
    return fcsdesign.longitudinal(fcsdesign.load_aircraft(request.param), altitude=True)


@pytest.mark.parametrize("a0", [0.0, -0.03])
def test_elevator_compensator_transfer_function(a0):
    a1, a2, tau_e = -0.25, -0.6, 0.1
    Je = elevator_compensator(a0, a1, a2, tau_e)
    want = (a0 / S + a1 + a2 * S) / (1 + tau_e * S)
    np.testing.assert_allclose(_freq(Je, "e_theta", "delta_e_cmd", S), want, rtol=1e-9)
    with pytest.raises(DesignError, match="tau_e"):
        elevator_compensator(a0, a1, a2, 0.0)


def test_seed_control_laws_15_16(plant):
    g = {"a0": -0.02, "a1": -0.25, "a2": -0.6, "k": 2e-4, "b0": 0.005, "b1": 0.05, "b2": 0.02}
    tau_e, tau_p, tau_f = 0.1, 2.0, 0.1
    arch = altitude_hold(plant, **g, tau_e=tau_e, tau_p=tau_p, tau_f=tau_f)
    ctrl = ct.interconnect([b for b in arch.blocks if b is not plant],
                           inplist=["h", "theta", "u", "h_cmd", "u_cmd"],
                           inputs=["h", "theta", "u", "h_cmd", "u_cmd"],
                           outlist=["delta_e", "delta_t"], outputs=["delta_e", "delta_t"],
                           check_unused=False)
    ctrl = ctrl if isinstance(ctrl, ct.StateSpace) else ct.ss(ctrl)
    Je = (g["a0"] / S + g["a1"] + g["a2"] * S) / (1 + tau_e * S)
    Cp = g["b0"] / S + g["b1"] + g["b2"] * S / (tau_f * S + 1)
    Jp = 1 / (1 + tau_p * S)
    # eq. (15): delta_e = -J_e (theta + k h) with zero commands; h_cmd enters as -h does
    np.testing.assert_allclose(_freq(ctrl, "theta", "delta_e", S), -Je, rtol=1e-9)
    np.testing.assert_allclose(_freq(ctrl, "h", "delta_e", S), -Je * g["k"], rtol=1e-9)
    np.testing.assert_allclose(_freq(ctrl, "h_cmd", "delta_e", S), Je * g["k"], rtol=1e-9)
    # eq. (16)-(12): delta_p = -J_p C_p u
    np.testing.assert_allclose(_freq(ctrl, "u", "delta_t", S), -Jp * Cp, rtol=1e-9)
    np.testing.assert_allclose(_freq(ctrl, "u_cmd", "delta_t", S), Jp * Cp, rtol=1e-9)
    assert np.all(np.abs(_freq(ctrl, "u", "delta_e", S)) == 0)
    assert {b.signal for b in arch.loop_breaks} == {"delta_e_cmd", "delta_t_cmd", "h_meas",
                                                    "theta_meas", "u_meas"}
    assert arch.inputs == ("h_cmd", "u_cmd")


def test_command_prefilter_shapes_the_command_only(plant):
    """tau_c > 0: h_cmd reaches the elevator through F_c = 1/(1 + tau_c s); the feedback paths
    (so every loop transfer and margin) are those of tau_c = 0 (an identity, 1e-9)."""
    g = {"a0": -0.02, "a1": -0.25, "a2": -0.6, "k": 2e-4, "b0": 0.005, "b1": 0.05}
    tau_c = 4.0

    def controller(arch):
        c = ct.interconnect([b for b in arch.blocks if b is not plant],
                            inplist=["h", "theta", "h_cmd"], inputs=["h", "theta", "h_cmd"],
                            outlist=["delta_e"], outputs=["delta_e"], check_unused=False)
        return c if isinstance(c, ct.StateSpace) else ct.ss(c)

    plain, shaped = (controller(altitude_hold(plant, **g, tau_c=t)) for t in (0.0, tau_c))
    for fb in ("h", "theta"):
        np.testing.assert_allclose(_freq(shaped, fb, "delta_e", S),
                                   _freq(plain, fb, "delta_e", S), rtol=1e-9)
    np.testing.assert_allclose(_freq(shaped, "h_cmd", "delta_e", S),
                               _freq(plain, "h_cmd", "delta_e", S) / (1 + tau_c * S),
                               rtol=1e-9)


def test_plant_without_altitude_is_rejected():
    p = fcsdesign.longitudinal(fcsdesign.load_aircraft(NAVION))
    with pytest.raises(DesignError, match="altitude=True"):
        altitude_hold(p, -0.02, -0.2, -0.5, 1e-4)
    with pytest.raises(DesignError, match="altitude=True"):
        altitude_hold_cascade(p, 0.001, pitch_gains={"k_p": -1.0})


def test_cascade_tracks_altitude_and_speed(plant):
    arch = altitude_hold_cascade(plant, 0.002, 0.0001,
                                 pitch_gains={"k_p": -1.0, "k_i": -0.2, "k_q": -0.5},
                                 k_u=0.05, k_ui=0.005)
    assert arch.inputs == ("h_cmd", "u_cmd")
    assert {"h_meas", "theta_meas", "delta_e_cmd", "q_fb", "delta_t_cmd", "u_meas"} == \
        {b.signal for b in arch.loop_breaks}
    cl = arch.closed_loop
    assert np.all(np.linalg.eigvals(np.asarray(cl.A, float)).real < 0)
    assert step(cl, "h_cmd", "h", T=300.0).dc_gain == pytest.approx(1.0, abs=1e-9)
    assert step(cl, "u_cmd", "u", T=300.0).dc_gain == pytest.approx(1.0, abs=1e-9)
    assert abs(step(cl, "h_cmd", "u", T=300.0).dc_gain) < 1e-9
    lset = loop_margins(list(arch.blocks), ["h_meas", "u_meas"])
    assert all(m.stable for m in lset.loops)


def test_cascade_without_autothrottle_has_no_speed_input(plant):
    arch = altitude_hold_cascade(plant, 0.002, pitch_gains={"k_p": -1.0, "k_q": -0.5})
    assert arch.inputs == ("h_cmd",)
    assert "delta_t_cmd" not in {b.signal for b in arch.loop_breaks}
    with pytest.raises(DesignError, match="pitch_gains"):
        altitude_hold_cascade(plant, 0.002, pitch_gains={"kq": -0.5})


SHIPPED = {
    "b747": (B747, {"a1": -0.24778, "a2": -0.62349, "k": 1.5669e-4, "b0": 0.0025, "b1": 0.05},
             [-9.22083, -0.71926 + 0.94231j, -0.30077, -0.10222 + 0.10349j, -0.03278,
              -0.02628 + 0.06022j],
             {"delta_e_cmd": (13.63, 74.03), "delta_t_cmd": (36.40, 62.88),
              "h_meas": (42.35, 67.27), "theta_meas": (9.53, 72.46), "u_meas": (36.40, 62.88)},
             (2.52, 47.69)),
    "navion": (NAVION, {"a1": -0.14657, "a2": -0.0013001, "k": 7.4108e-4, "b0": 0.01,
                        "b1": 0.1},
               [-10.19068, -2.27466 + 2.74671j, -0.38274, -0.15681 + 0.33733j, -0.03372,
                -0.02888 + 0.06617j],
               {"delta_e_cmd": (14.97, 80.29), "delta_t_cmd": (np.inf, 58.04),
                "h_meas": (32.69, 72.86), "theta_meas": (12.19, 77.42),
                "u_meas": (np.inf, 58.04)},
               (0.17, 47.02)),
}


@pytest.mark.parametrize("which", list(SHIPPED))
def test_shipped_altitude_hold_design(which):
    path, gains, poles, margins, (os_pct, ts) = SHIPPED[which]
    mod = _script("altitude_hold")
    plant = mod.TEMPLATE.plant(fcsdesign.load_aircraft(path), None)
    d = mod.TEMPLATE.at(plant, mod.classical(plant))  # the classical first guess, pinned
    for k, v in gains.items():
        assert d.gains[k] == pytest.approx(v, rel=1e-3)
    assert d.gains["a0"] == pytest.approx(0.1 * d.gains["a1"], rel=1e-12)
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
    h = r.demo("altitude_step", "h")
    assert h.metrics.overshoot_pct == pytest.approx(os_pct, abs=0.2)
    assert h.metrics.settling_time == pytest.approx(ts, abs=0.5)
    assert h.metrics.steady_state == pytest.approx(30.0, rel=1e-6)
