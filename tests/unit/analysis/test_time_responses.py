"""Time responses for named channels and honest step metrics (Ogata sec. 5-3 definitions)."""

from __future__ import annotations

import json
import math

import control as ct
import numpy as np
import pytest

from fcsdesign.analysis.time import forced, impulse, initial, step, step_metrics
from fcsdesign.errors import DesignError

s = ct.tf("s")


def _metrics_ok(m):
    d = m.to_dict()
    json.dumps(d, allow_nan=False)
    assert str(m)


def test_unstable_first_order():
    """1/(s - 0.5): grows like exp(0.5 t): status unstable, growth rate 0.5 1/s."""
    m = step_metrics(1 / (s - 0.5))
    assert m.status == "unstable" and m.growth_rate == pytest.approx(0.5)
    assert m.steady_state is None and m.settling_time is None and m.overshoot_pct is None
    _metrics_ok(m)


def test_undamped_second_order():
    """1/(s^2 + 1): y = 1 - cos t, no steady state; peak 2 at t = pi within the window."""
    m = step_metrics(1 / (s**2 + 1), T=10.0)
    assert m.status == "undamped" and m.steady_state is None
    assert m.peak == pytest.approx(2.0, abs=1e-4) and m.peak_time == pytest.approx(math.pi,
                                                                                   abs=5e-3)
    _metrics_ok(m)


def test_non_minimum_phase_undershoot():
    """(1 - s)/(s + 1)^2: y = 1 - (1 + 2t) e^-t, minimum 1 - 2/sqrt(e) at t = 1/2
    (undershoot 21.31 %); no overshoot; 2 % settling where (1+2t) e^-t = 0.02."""
    m = step_metrics((1 - s) / (s + 1) ** 2, T=15.0)
    assert m.status == "settled" and m.steady_state == pytest.approx(1.0)
    assert m.undershoot_pct == pytest.approx(100 * (2 / math.sqrt(math.e) - 1), rel=1e-3)
    assert m.overshoot_pct == pytest.approx(0.0, abs=1e-6)
    from scipy.optimize import brentq
    ts = brentq(lambda t: (1 + 2 * t) * math.exp(-t) - 0.02, 2, 15)
    assert m.settling_time == pytest.approx(ts, abs=0.01)
    _metrics_ok(m)


def test_second_order_textbook():
    """wn = 1, zeta = 0.5: overshoot exp(-pi zeta/sqrt(1-zeta^2)) = 16.30 %, peak time
    pi/wd = 3.628 s (Ogata eq. 5-21, 5-19)."""
    m = step_metrics(1 / (s**2 + s + 1), T=30.0)
    assert m.overshoot_pct == pytest.approx(100 * math.exp(-math.pi * 0.5 / math.sqrt(0.75)),
                                            rel=1e-3)
    assert m.peak_time == pytest.approx(math.pi / math.sqrt(0.75), abs=5e-3)
    assert m.status == "settled"


def test_not_settled_and_integrating():
    m = step_metrics(1 / (10 * s + 1), T=5.0)
    assert m.status == "not settled within T" and m.settling_time is None
    assert m.steady_state == pytest.approx(1.0)
    m = step_metrics(1 / (s * (s + 1)), T=5.0)
    assert m.status == "integrating" and m.steady_state is None
    _metrics_ok(m)


def test_named_channels_and_other_responses():
    sys = ct.ss([[-1.0, 0], [0, -2.0]], [[1.0, 0], [0, 1.0]], [[1.0, 0], [0, 1.0], [1, 1]],
                0, inputs=["delta_e", "delta_t"], outputs=["q", "u", "sum"])
    r = step(sys, "delta_t", "u", T=5.0)
    np.testing.assert_allclose(r.y, (1 - np.exp(-2 * r.t)) / 2, atol=1e-6)
    assert (r.input_name, r.output_name, r.kind) == ("delta_t", "u", "step")
    r = impulse(sys, "delta_e", "q", T=5.0)
    np.testing.assert_allclose(r.y, np.exp(-r.t), atol=1e-6)
    r = initial(sys, [1.0, 2.0], "sum", T=3.0)
    np.testing.assert_allclose(r.y, np.exp(-r.t) + 2 * np.exp(-2 * r.t), atol=1e-6)
    t = np.linspace(0, 4, 401)
    r = forced(sys, t, np.sin(t), "delta_e", "q")
    ref = ct.forced_response(ct.tf(1, [1, 1]), T=t, U=np.sin(t)).outputs
    np.testing.assert_allclose(r.y, ref, atol=1e-9)
    with pytest.raises(DesignError, match="expected one of"):
        step(sys, "delta_a", "q")
    with pytest.raises(DesignError, match="name one"):
        step(sys)
    with pytest.raises(DesignError, match="x0"):
        initial(sys, [1.0], "q")
    with pytest.raises(DesignError, match="band"):
        step_metrics(1 / (s + 1), band=2)


@pytest.mark.parametrize("case", ["b747_theta", "integrator", "unstable", "nmp_with_D",
                                  "static_gain"])
def test_blocked_step_equals_python_control(case):
    """step_zoh is python-control's exact ZOH recursion evaluated in sqrt(N) blocks: it must
    give control.step_response's samples to rounding (relative 1e-9 of the peak)."""
    import control as ct

    from fcsdesign import load_aircraft, longitudinal
    from fcsdesign.analysis.time import channel, step_zoh
    from tests.conftest import B747

    s = ct.tf("s")
    systems = {
        "b747_theta": channel(longitudinal(load_aircraft(B747)), "delta_e", "theta")[0],
        "integrator": ct.ss(1 / (s * (s + 1))),
        "unstable": ct.ss(1 / (s - 0.5)),
        "nmp_with_D": ct.ss((-s + 1) * (s + 3) / ((s + 2) * (s**2 + 0.4 * s + 4))),
        "static_gain": ct.ss(ct.tf([2.5], [1])),
    }
    sub = systems[case]
    for n in (3, 1000, 12345):
        t = np.linspace(0.0, 30.0, n)
        ref = np.asarray(ct.step_response(sub, T=t).outputs).ravel()
        got = step_zoh(sub, t)
        assert got.shape == ref.shape
        assert np.max(np.abs(got - ref)) <= 1e-9 * max(1.0, np.max(np.abs(ref)))


def test_initial_matches_python_control_free_response():
    """The free response on a uniform grid is propagated like the step (exact ZOH powers of
    e^{A dt}); python-control's initial_response is the reference, to rounding."""
    A = [[-0.03, 1.2, 0.0], [-1.1, -0.4, 0.2], [0.0, -0.3, -2.0]]
    sys = ct.ss(A, [[0.0], [1.0], [0.0]], [[1.0, 0.0, 0.0], [0.0, 1.0, 1.0]], 0,
                outputs=["a", "b"])
    x0 = [0.1, -0.2, 0.05]
    r = initial(sys, x0, "b", T=60.0)
    ref = ct.initial_response(sys, T=r.t, X0=x0).outputs[1]
    np.testing.assert_allclose(r.y, ref, rtol=0, atol=1e-12)
