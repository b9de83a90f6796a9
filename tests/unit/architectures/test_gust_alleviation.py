"""Gust alleviation (UC3M notes, 'Gust alleviation') on the B-747 cruise plant in
moderate Dryden turbulence (MIL-F-8785C §3.7, 40 000 ft: sigma = 4.6 ft/s, L = 1750 ft, via
fcsdesign.analysis.turbulence).

* the interconnection equals the notes' augmented system [[A, B], [P K, -P]], [T; 0] exactly;
* the exact Lyapunov RMS of ay, p, phi, r, beta and the surfaces matches a long seeded random
  time history within 5 % (the issue's tolerance; 20 000 s, dt = 0.02 s);
* with the LQR gain of controllers/gust_alleviation.py (Bryson's rule, ay 0.03 m/s^2, phi
  5 deg, surfaces 3 deg) the RMS lateral acceleration falls by a factor >= 3 (3.44, pinned
  to 1 %); the longitudinal GLA variant (nz 0.3 g, elevator 5 deg) lowers RMS nz by >= 1.3.
No published RMS exists for this case; the numbers are the workbench's, cross-checked by
simulation.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

import fcsdesign
from fcsdesign.analysis import stochastic as st
from fcsdesign.analysis import turbulence as tb
from fcsdesign.architectures.gust_alleviation import (
    gust_alleviation,
    lateral_gust_matrix,
    longitudinal_gust_matrix,
    lqr_gain,
    seed_augmented,
)
from fcsdesign.errors import DesignError

D3 = math.radians(3.0)
TAUS = (0.1, 0.1)


@pytest.fixture(scope="module")
def setup(b747):
    cond = b747.condition()
    plant = fcsdesign.lateral(b747, gusts=True)
    params = tb.turbulence_parameters(cond.altitude, "moderate")
    filt = tb.dryden_filter(cond.V, params, cond.geometry.b, components=("v_g", "p_g", "r_g"))
    K = lqr_gain(plant, {"ay": 0.03, "phi": math.radians(5.0)}, (D3, D3))
    return plant, filt, K, params


def test_interconnection_is_the_seed_augmented_system(setup):
    plant, _, K, _ = setup
    cl = gust_alleviation(plant, K, TAUS).closed_loop
    T = lateral_gust_matrix(plant)
    Aa, Ba = seed_augmented(plant.A, np.asarray(plant.B)[:, :2], K, TAUS, T)
    assert np.max(np.abs(np.asarray(cl.A) - Aa)) <= 1e-12 * np.max(np.abs(Aa))
    # external inputs v_g, p_g, r_g = g columns v_g, p_g, r2g (r1g, from du_g/dy, not driven)
    assert np.array_equal(np.asarray(cl.B), Ba[:, [0, 1, 3]])
    Pm = np.diag([1 / t for t in TAUS])
    assert np.allclose(Aa[4:, :4], Pm @ K) and np.allclose(Aa[4:, 4:], -Pm)


def test_gust_matrices_are_the_plant_gust_columns(setup, b747):
    plant = setup[0]
    T = lateral_gust_matrix(plant)
    B = np.asarray(plant.B)
    assert T.shape == (4, 4)
    assert np.array_equal(T[:, 0], B[:, 2]) and np.array_equal(T[:, 1], B[:, 3])
    assert np.array_equal(T[:, 2], T[:, 3])
    # aero terms in v - v_g: the v_g column is minus the aerodynamic part of the v column
    assert T[1, 0] == pytest.approx(-plant.A[1, 0], rel=1e-12)
    lon = fcsdesign.longitudinal(b747, gusts=True)
    assert longitudinal_gust_matrix(lon).shape == (4, 2)
    assert longitudinal_gust_matrix(lon, rotary=True).shape == (4, 3)


def test_lyapunov_rms_matches_long_simulation(setup):
    plant, filt, K, params = setup
    assert params.sigma_v == pytest.approx(4.6 * 0.3048, rel=1e-12)
    cl = gust_alleviation(plant, K, TAUS, filt).closed_loop
    exact = st.lyapunov_rms(cl)
    sim = st.simulate_white_noise(cl, duration=20000.0, dt=0.02, seed=5)
    for name in ("ay", "p", "phi", "r", "beta", "delta_a", "delta_r"):
        assert sim.rms_of(name) == pytest.approx(exact[name], rel=0.05), name


def test_alleviation_factor_lateral(setup):
    plant, filt, K, _ = setup
    open_rms = st.lyapunov_rms(gust_alleviation(plant, None, TAUS, filt).closed_loop)
    closed = st.lyapunov_rms(gust_alleviation(plant, K, TAUS, filt).closed_loop)
    factor = open_rms["ay"] / closed["ay"]
    assert factor >= 3.0
    assert factor == pytest.approx(3.441, rel=0.01)
    assert open_rms["delta_a"] == 0.0 and closed["delta_a"] < math.radians(2.0)
    assert closed["phi"] < open_rms["phi"]
    # a tenth of the gain alleviates little (the detuned script check relies on this)
    weak = st.lyapunov_rms(gust_alleviation(plant, K, TAUS, filt, k_scale=0.1).closed_loop)
    assert open_rms["ay"] / weak["ay"] < 2.5


def test_longitudinal_gust_load_alleviation(b747):
    cond = b747.condition()
    plant = fcsdesign.longitudinal(b747, gusts=True)
    params = tb.turbulence_parameters(cond.altitude, "moderate")
    filt = tb.dryden_filter(cond.V, params, cond.geometry.b, components=("u_g", "w_g", "q_g"))
    K = lqr_gain(plant, {"nz": 0.3}, (math.radians(5.0),))
    o = st.lyapunov_rms(gust_alleviation(plant, None, (0.05,), filt).closed_loop)
    c = st.lyapunov_rms(gust_alleviation(plant, K, (0.05,), filt).closed_loop)
    assert o["nz"] / c["nz"] >= 1.3
    assert c["delta_e"] < math.radians(2.0)


def test_bad_input_is_a_clear_error(setup, b747):
    plant = setup[0]
    with pytest.raises(DesignError, match="gusts=True"):
        gust_alleviation(fcsdesign.lateral(b747), None, TAUS)
    with pytest.raises(DesignError, match="expected"):
        gust_alleviation(plant, np.zeros((1, 4)), TAUS)
    with pytest.raises(DesignError, match="time constants"):
        gust_alleviation(plant, None, (0.1,))
    with pytest.raises(DesignError, match="positive reference"):
        lqr_gain(plant, {"nz": 0.1}, (D3, D3))
