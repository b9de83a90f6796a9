"""The B-747 pitch-attitude controller cases of the UC3M notes ('Pitch Attitude Controller').

Plant: the notes' G_θδe = −(1.158 s² + 0.3545 s + 0.003873)/(s⁴ + 0.750468 s³ + 0.935494 s²
+ 9.463020e-3 s + 4.195875e-3) (Etkin eqs. 7.7.2, 6.2.2), and the workbench's plant from
``aircraft_data/b747_cruise.yaml`` (whose θ/δe agrees with it to ~0.1 %).
Controller J(s) = k_i/s + k_p + k_d s/(τ_f s + 1) with τ_f = 1e-4 s (the notes' pure
derivative), perfect actuator and sensor (the notes' assumption), unity feedback of θ.

Reference values: derived for this project from that TF (DC gain, peak and its time, y(120 s), 2 %
settling time, closed-loop poles; open-loop extremes). Tolerances: the notes' plant —
poles 1e-3 relative (abs 2e-4; the τ_f filter moves the fastest PID pole by 0.05 %), values
1e-3, times ±0.02 s (peak) and ±0.3 s (settling; the reference table has 0.1 s); the yaml plant —
poles 5e-3 relative (abs 1e-3), values 2e-3, times ±0.05 s / ±0.5 s.
"""

from __future__ import annotations

from pathlib import Path

import control as ct
import numpy as np
import pytest

import fcsdesign
from fcsdesign.analysis.time import step, step_metrics
from fcsdesign.architectures.pitch_attitude import pitch_attitude

B747 = Path(__file__).resolve().parents[2] / "aircraft_data" / "b747_cruise.yaml"
SEED_G = ct.tf([-1.158, -0.3545, -0.003873], [1, 0.750468, 0.935494, 9.463020e-3, 4.195875e-3])


def _seed_plant():
    return ct.ss(SEED_G, inputs=["delta_e"], outputs=["theta"], name="seed_theta_delta_e")


@pytest.fixture(scope="module", params=["seed", "yaml"])
def plant(request):
    if request.param == "seed":
        return request.param, _seed_plant()
    return request.param, fcsdesign.longitudinal(fcsdesign.load_aircraft(B747))


TOL = {"seed": {"pole_rel": 1e-3, "pole_abs": 2e-4, "val": 1e-3, "tp": 0.02, "ts": 0.3},
       "yaml": {"pole_rel": 5e-3, "pole_abs": 1e-3, "val": 2e-3, "tp": 0.05, "ts": 0.5}}

# (k_p, k_i, k_d): DC, peak, t_peak, y(120 s), 2 % settling (None: > 120 s), poles (upper half)
CASES = {
    "P -0.5": ((-0.5, 0, 0), 0.3158, 0.7968, 13.92, 0.3187, 107.4,
               [-0.3109 + 1.1548j, -0.0643 + 0.0122j]),
    "P -2": ((-2, 0, 0), 0.6486, 1.2825, 1.84, 0.6939, None,
             [-0.2607 + 1.7494j, -0.2109, -0.0181]),
    "P -4": ((-4, 0, 0), 0.7869, 1.5050, 1.37, 0.8266, None,
             [-0.2477, -0.2441 + 2.3187j, -0.0146]),
    "PI": ((-0.5, -0.5, 0), 1.0, 1.5281, 3.33, 0.9933, 51.4,
           [-0.2852 + 0.2372j, -0.0845 + 1.1248j, -0.0111]),
    "PID -0.5": ((-0.5, -0.5, -0.5), 1.0, 1.1480, 4.21, 0.9933, 23.5,
                 [-0.3696 + 0.9754j, -0.2896 + 0.2776j, -0.0111]),
    "PID -2": ((-0.5, -0.5, -2), 1.0, 1.1699, 8.37, 0.9933, 37.0,
               [-2.1977, -0.5683, -0.1447 + 0.3453j, -0.0111]),
    "PID -4": ((-0.5, -0.5, -4), 1.0, 1.1449, 10.89, 0.9934, 48.6,
               [-4.8043, -0.4203, -0.0734 + 0.2852j, -0.0111]),
}


def _closed_loop(p, gains):
    k_p, k_i, k_d = gains
    return pitch_attitude(p, k_p, k_i, k_d, actuator_tau=None, tau_f=1e-4).closed_loop


def test_open_loop_theta_step_is_the_93_s_phugoid(plant):
    """θ after δe = 1 rad (derived): min −6.1449 rad at 22.6 s, max 3.5550 at 69.3 s,
    θ(1500 s) = −0.9358 creeping to the DC gain −0.92305; the oscillation is the 93 s
    phugoid."""
    kind, p = plant
    tol = TOL[kind]
    t = np.linspace(0.0, 1500.0, 150001)
    r = step(p, "delta_e", "theta", T=t)
    i, j = int(np.argmin(r.y)), int(np.argmax(r.y))
    assert r.y[i] == pytest.approx(-6.1449, rel=tol["val"])
    assert t[i] == pytest.approx(22.6, abs=0.1)
    assert r.y[j] == pytest.approx(3.5550, rel=tol["val"])
    assert t[j] == pytest.approx(69.3, abs=0.1)
    assert r.y[-1] == pytest.approx(-0.9358, rel=tol["val"])
    assert r.dc_gain == pytest.approx(-0.92305, rel=tol["val"])
    ph = fcsdesign.modes(p).phugoid if kind == "yaml" else None
    if ph is not None:
        assert ph.period == pytest.approx(93.4, rel=1e-2)


@pytest.mark.parametrize("case", list(CASES))
def test_closed_loop_case(plant, case):
    kind, p = plant
    tol = TOL[kind]
    gains, dc, peak, t_peak, y120, ts, poles = CASES[case]
    cl = _closed_loop(p, gains)
    T = np.linspace(0.0, 400.0, 40001)
    r = step(cl, "theta_cmd", "theta", T=T)
    k = int(np.argmax(r.y))
    assert r.dc_gain == pytest.approx(dc, rel=tol["val"])
    assert r.y[k] == pytest.approx(peak, rel=tol["val"])
    assert T[k] == pytest.approx(t_peak, abs=tol["tp"])
    assert r.y[12000] == pytest.approx(y120, rel=tol["val"])  # t = 120 s
    m = step_metrics(r, band=0.02)
    if ts is None:
        assert m.settling_time > 120.0
    else:
        assert m.settling_time == pytest.approx(ts, abs=tol["ts"])
    got = np.linalg.eigvals(np.asarray(cl.A, float))
    got = got[np.abs(got) < 100.0]  # drop the 1/tau_f derivative-filter pole
    want = [z for w in poles for z in ((w, np.conj(w)) if np.iscomplex(w) else (w,))]
    assert got.size == len(want)
    for w in want:
        nearest = got[np.argmin(np.abs(got - w))]
        assert abs(nearest - w) <= tol["pole_abs"] + tol["pole_rel"] * abs(w), (case, w, got)


def test_proportional_gain_trend(plant):
    """The notes' narrative: larger |K_p| is faster and has a smaller steady-state error."""
    _, p = plant
    dc = [step(_closed_loop(p, (kp, 0, 0)), "theta_cmd", "theta", T=50.0).dc_gain
          for kp in (-0.5, -2, -4)]
    assert dc[0] < dc[1] < dc[2] < 1.0
    tpk = [step_metrics(step(_closed_loop(p, (kp, 0, 0)), "theta_cmd", "theta", T=50.0)
                        ).peak_time for kp in (-0.5, -2, -4)]
    assert tpk[0] > tpk[1] > tpk[2]


def test_integral_action_removes_the_error(plant):
    _, p = plant
    assert step(_closed_loop(p, (-0.5, -0.5, 0)), "theta_cmd", "theta",
                T=50.0).dc_gain == pytest.approx(1.0, abs=1e-9)
