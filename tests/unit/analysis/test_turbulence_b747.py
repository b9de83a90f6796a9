"""B-747 cruise (40 000 ft, M 0.8) open-loop lateral response to moderate Dryden turbulence.

The plant is ``fcsdesign.lateral(b747, gusts=True)`` (inputs v_g, p_g, r_g) driven by the
MIL-F-8785C §3.7.2 shaping filters of ``fcsdesign.analysis.turbulence`` (moderate = 1e-3
probability of exceedance, sigma = 4.6 ft/s, L = 1750 ft at 40 000 ft). No published RMS is
available for this case, so the exact Lyapunov RMS is checked against an independent
estimate: a 40 000 s seeded random time history (w_k ~ N(0, 1/dt), dt = 0.05 s). Tolerance
5 % (the issue's); bank angle 10 % because the near-neutral spiral (time constant ~140 s)
makes its sample RMS converge slowly (~4 % scatter over seeds at this length).
"""

from __future__ import annotations

import control
import numpy as np
import pytest

import fcsdesign
from fcsdesign.analysis import stochastic as st
from fcsdesign.analysis import turbulence as tb

OUTPUTS = ["ay", "p", "r", "beta", "phi"]


@pytest.fixture(scope="module")
def gust_loop(b747):
    cond = b747.condition()
    plant = fcsdesign.lateral(b747, gusts=True)
    params = tb.turbulence_parameters(cond.altitude, "moderate")
    filt = tb.dryden_filter(cond.V, params, cond.geometry.b, components=("v_g", "p_g", "r_g"))
    sys = control.interconnect([plant, filt], inputs=list(filt.input_labels), outputs=OUTPUTS,
                               check_unused=False)
    return sys, params


def test_b747_lateral_rms_in_moderate_turbulence_matches_simulation(gust_loop):
    sys, params = gust_loop
    assert params.sigma_v == pytest.approx(4.6 * 0.3048, rel=1e-12)
    exact = st.lyapunov_rms(sys)
    assert exact.stable and all(s == "finite" for s in exact.status)
    sim = st.simulate_white_noise(sys, duration=40000.0, dt=0.05, seed=747)
    for name in OUTPUTS:
        tol = 0.10 if name == "phi" else 0.05
        assert sim.rms_of(name) == pytest.approx(exact[name], rel=tol), name
    # the lateral specific force is dominated by the v - v_g side force: ay ~ (Y_v/m)(v - v_g)
    assert 0.0 < exact["ay"] < 9.81


def test_b747_ay_spectrum_peaks_at_dutch_roll(gust_loop, b747):
    sys, _ = gust_loop
    omega = np.logspace(-2, 1, 400)
    spec = st.output_spectrum(sys, omega)
    dutch_roll = fcsdesign.modes(fcsdesign.lateral(b747)).dutch_roll
    peak = omega[np.argmax(spec.of("ay"))]
    assert peak == pytest.approx(dutch_roll.omega_n, rel=0.05)
    # the one-sided spectrum integrates to the Lyapunov variance
    dense = np.linspace(0.0, 40.0, 200001)
    var = np.trapezoid(st.output_spectrum(sys, dense).of("ay"), dense)
    assert np.sqrt(var) == pytest.approx(st.lyapunov_rms(sys)["ay"], rel=1e-3)

