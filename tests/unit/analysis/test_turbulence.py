"""Dryden turbulence (MIL-F-8785C §3.7.2): spectra, filters, table values, Lyapunov RMS.

Sources and tolerances:
* spectra: MIL-F-8785C §3.7.2 Dryden form, re-typed below in its *spatial* form
  Phi(Omega) (rad/ft in the spec; any length unit) and converted with Phi(omega) = Phi(Omega)/V,
  so a transcription slip in the module shows up. Filters vs spectra: 1e-9 relative over
  three decades (the issue asks for 1 %; the realisation is exact, so we hold it to rounding).
* variances: sigma^2 = int_0^inf Phi d omega (the spec's one-sided normalisation), checked by
  quadrature (1e-6) and by the Lyapunov equation on the filters (1e-9).
* Lyapunov RMS: closed forms 1/(4 zeta omega^3) and k^2/(2a) (Papoulis, *Probability, Random
  Variables and Stochastic Processes*, white noise through 1st/2nd-order systems), 1e-10;
  against a long seeded simulation, 5 % (the issue's tolerance; sampling error ~1-2 % here).
* table: MIL-F-8785C Fig. 7 (p. 49) values as carried by JSBSim FGWinds.cpp and the MathWorks
  Dryden block; low-altitude formulas of Figs. 10-11; W_20 = 15/30/45 kt. Literals below were
  evaluated by hand from the printed formulas.
"""

from __future__ import annotations

import math

import control
import numpy as np
import pytest
from scipy import integrate

from fcsdesign.analysis import stochastic as st
from fcsdesign.analysis import turbulence as tb
from fcsdesign.errors import DesignError
from fcsdesign.units import FT, KT

V = 235.9  # B-747 cruise TAS, m/s (Heffley & Jewell, NASA CR-2144)
B_SPAN = 59.64  # B-747 span, m (195.7 ft, Heffley & Jewell NASA CR-2144)
HIGH = tb.turbulence_parameters(12192.0, "moderate")  # 40 000 ft
LOW = tb.turbulence_parameters(500.0 * FT, "severe")  # 500 ft AGL
OMEGA = np.logspace(-2, 1, 61)  # three decades, rad/s


def _spec_spatial(component, Om, p, b):
    """MIL-F-8785C §3.7.2 Dryden spectra in spatial frequency Omega (rad per length)."""
    if component == "u_g":
        return p.sigma_u**2 * 2 * p.L_u / math.pi / (1 + (p.L_u * Om) ** 2)
    if component in ("v_g", "w_g"):
        s, L = (p.sigma_v, p.L_v) if component == "v_g" else (p.sigma_w, p.L_w)
        return s**2 * L / math.pi * (1 + 3 * (L * Om) ** 2) / (1 + (L * Om) ** 2) ** 2
    if component == "p_g":
        return (p.sigma_w**2 / p.L_w * 0.8 * (math.pi * p.L_w / (4 * b)) ** (1 / 3)
                / (1 + (4 * b * Om / math.pi) ** 2))
    if component == "q_g":
        return Om**2 / (1 + (4 * b * Om / math.pi) ** 2) * _spec_spatial("w_g", Om, p, b)
    return Om**2 / (1 + (3 * b * Om / math.pi) ** 2) * _spec_spatial("v_g", Om, p, b)


@pytest.mark.parametrize("params", [HIGH, LOW], ids=["40000ft_moderate", "500ft_severe"])
@pytest.mark.parametrize("component", tb.GUST_COMPONENTS)
def test_module_spectra_match_spec_formulas(params, component):
    phi = tb.dryden_psd(component, OMEGA, V, params, B_SPAN)
    np.testing.assert_allclose(phi, _spec_spatial(component, OMEGA / V, params, B_SPAN) / V,
                               rtol=1e-12)


@pytest.mark.parametrize("params", [HIGH, LOW], ids=["40000ft_moderate", "500ft_severe"])
def test_filter_spectra_match_analytic_over_three_decades(params):
    f = tb.dryden_filter(V, params, B_SPAN)
    assert f.input_labels == list(tb.NOISE_INPUTS)
    assert f.output_labels == list(tb.GUST_COMPONENTS)
    H = np.asarray(f.frequency_response(OMEGA).complex)  # (6 outputs, 4 inputs, n_omega)
    for i, comp in enumerate(tb.GUST_COMPONENTS):
        # unit-intensity noise on independent inputs: two-sided S_y = sum_j |H_ij|^2 = pi Phi
        s_y = np.sum(np.abs(H[i]) ** 2, axis=0)
        np.testing.assert_allclose(s_y, math.pi * tb.dryden_psd(comp, OMEGA, V, params, B_SPAN),
                                   rtol=1e-9, err_msg=comp)
        # each component is driven by exactly one noise input
        assert np.count_nonzero(np.max(np.abs(H[i]), axis=1)) == 1


def test_rotary_signs_are_frozen_field_gradients():
    # q_g = -dw_g/dx -> -(s/V) w_g and r_g = dv_g/dx -> +(s/V) v_g well below pi V/(4 b).
    f = tb.dryden_filter(V, HIGH, B_SPAN)
    w = np.array([1e-3, 3e-3])
    H = np.asarray(f.frequency_response(w).complex)
    i = {c: k for k, c in enumerate(f.output_labels)}
    nv, nw = f.input_labels.index("n_v"), f.input_labels.index("n_w")
    np.testing.assert_allclose(H[i["q_g"], nw] / H[i["w_g"], nw], -1j * w / V, rtol=1e-3)
    np.testing.assert_allclose(H[i["r_g"], nv] / H[i["v_g"], nv], 1j * w / V, rtol=1e-3)


@pytest.mark.parametrize("params", [HIGH, LOW], ids=["40000ft_moderate", "500ft_severe"])
def test_filter_variances_equal_integral_of_spectrum(params):
    rms = st.lyapunov_rms(tb.dryden_filter(V, params, B_SPAN))
    assert rms.stable
    # translational components: exactly sigma (int_0^inf Phi d omega = sigma^2)
    assert rms["u_g"] == pytest.approx(params.sigma_u, rel=1e-9)
    assert rms["v_g"] == pytest.approx(params.sigma_v, rel=1e-9)
    assert rms["w_g"] == pytest.approx(params.sigma_w, rel=1e-9)
    # p_g closed form: sigma_w^2 0.8 (pi L_w/4b)^(1/3) pi^2/(8 b L_w)
    var_p = params.sigma_w**2 * 0.8 * (math.pi * params.L_w / (4 * B_SPAN)) ** (1 / 3) \
        * math.pi**2 / (8 * B_SPAN * params.L_w)
    assert rms["p_g"] ** 2 == pytest.approx(var_p, rel=1e-9)
    # every component against quadrature of its analytic spectrum
    for comp in tb.GUST_COMPONENTS:
        var, _ = integrate.quad(lambda x, c=comp: float(tb.dryden_psd(c, x, V, params, B_SPAN)),
                                0.0, np.inf, limit=400, epsabs=0.0, epsrel=1e-10)
        assert rms[comp] ** 2 == pytest.approx(var, rel=1e-6), comp


def test_filter_subset_has_only_needed_states():
    f = tb.dryden_filter(V, HIGH, B_SPAN, components=("v_g", "p_g", "r_g"))
    assert f.input_labels == ["n_v", "n_p"] and f.output_labels == ["v_g", "p_g", "r_g"]
    assert f.nstates == 4  # v (2), r (1), p (1)
    full = st.lyapunov_rms(tb.dryden_filter(V, HIGH, B_SPAN))
    sub = st.lyapunov_rms(f)
    for c in ("v_g", "p_g", "r_g"):
        assert sub[c] == pytest.approx(full[c], rel=1e-12)


# ---------------------------------------------------------------------------- tables
def test_high_altitude_table_points():
    # Fig. 7 printed points (ft/s): severe (1e-5) at 3750 ft = 23.0, moderate (1e-3) at
    # 15 000 ft = 8.0, light (1e-2) at 25 000 ft = 2.7, 1e-6 at 80 000 ft = 7.2.
    assert tb.high_altitude_intensity(3750 * FT, 1e-5) == pytest.approx(23.0 * FT, rel=1e-12)
    assert tb.high_altitude_intensity(15000 * FT, 1e-3) == pytest.approx(8.0 * FT, rel=1e-12)
    assert tb.high_altitude_intensity(25000 * FT, 1e-2) == pytest.approx(2.7 * FT, rel=1e-12)
    assert tb.high_altitude_intensity(80000 * FT, 1e-6) == pytest.approx(7.2 * FT, rel=1e-12)


def test_b747_cruise_moderate_turbulence_parameters():
    # 40 000 ft moderate: between 35 000 ft (5.0 ft/s) and 45 000 ft (4.2 ft/s) -> 4.6 ft/s;
    # Dryden L = 1750 ft = 533.4 m above 2000 ft.
    p = HIGH
    assert p.region == "medium_high_altitude" and p.probability_of_exceedance == 1e-3
    for s in (p.sigma_u, p.sigma_v, p.sigma_w):
        assert s == pytest.approx(4.6 * FT, rel=1e-12)  # 1.40208 m/s
    for L in (p.L_u, p.L_v, p.L_w):
        assert L == pytest.approx(533.4, rel=1e-12)
    sev = tb.turbulence_parameters(12192.0, "severe")
    assert sev.sigma_w == pytest.approx(15.55 * FT, rel=1e-12)  # (16.0 + 15.1)/2


def test_low_altitude_formula_points():
    # 500 ft, moderate (W_20 = 30 kt): sigma_w = 3 kt = 1.54333 m/s;
    # 0.177 + 0.000823*500 = 0.5885; sigma_u = sigma_w/0.5885^0.4 = 1.90792 m/s;
    # L_u = 500/0.5885^1.2 = 944.66 ft = 287.93 m; L_w = 500 ft.
    p = tb.turbulence_parameters(500 * FT, "moderate")
    assert p.region == "low_altitude" and p.w20 == pytest.approx(30 * KT)
    assert p.sigma_w == pytest.approx(1.54333, rel=1e-5)
    assert p.sigma_u == pytest.approx(1.90792, rel=1e-5) and p.sigma_v == p.sigma_u
    assert p.L_u == pytest.approx(287.93, rel=1e-4) and p.L_v == p.L_u
    assert p.L_w == pytest.approx(500 * FT, rel=1e-12)
    light = tb.turbulence_parameters(500 * FT, "light")
    severe = tb.turbulence_parameters(500 * FT, "severe")
    assert light.sigma_w == pytest.approx(1.5 * KT) and severe.sigma_w == pytest.approx(4.5 * KT)


def test_low_altitude_model_is_isotropic_at_1000ft_and_transition_interpolates():
    at_1000 = tb.turbulence_parameters(1000 * FT, "moderate")
    assert at_1000.L_u == pytest.approx(1000 * FT) and at_1000.L_w == pytest.approx(1000 * FT)
    assert at_1000.sigma_u == pytest.approx(at_1000.sigma_w)
    mid = tb.turbulence_parameters(1500 * FT, "moderate")
    assert mid.region == "transition" and "transition_interpolated" in mid.flags
    # midway between 3 kt (5.0634 ft/s) at 1000 ft and Fig. 7 at 2000 ft (9.725 ft/s)
    assert mid.sigma_w == pytest.approx(7.39421 * FT, rel=1e-5)
    assert mid.L_w == pytest.approx(1375 * FT, rel=1e-12)


@pytest.mark.parametrize(
    "call,fragment",
    [
        (lambda: tb.turbulence_parameters(1000.0, "extreme"), "severity = 'extreme'"),
        (lambda: tb.turbulence_parameters(-5.0), "altitude = -5.0"),
        (lambda: tb.turbulence_parameters(30000.0), "80000 ft"),
        (lambda: tb.high_altitude_intensity(5000.0, 0.5), "probability_of_exceedance = 0.5"),
        (lambda: tb.low_altitude_parameters(1000.0), "<= 1000 ft"),
        (lambda: tb.dryden_filter(0.0, HIGH, B_SPAN), "V = 0.0"),
        (lambda: tb.dryden_filter(V, HIGH, -1.0), "b = -1.0"),
        (lambda: tb.dryden_filter(V, HIGH, B_SPAN, components=("x_g",)), "components"),
        (lambda: tb.TurbulenceParameters(1, 1, 1, 100, -1, 100), "L_v = -1"),
        (lambda: st.lyapunov_rms(control.ss(-1, 1, 1, 0, dt=0.1)), "continuous-time"),
        (lambda: st.lyapunov_rms(control.ss(-1, 1, 1, 0), [1.0, 2.0]), "expected 1"),
        (lambda: st.lyapunov_rms(control.ss(-1, 1, 1, 0), -1.0), "negative eigenvalue"),
    ],
)
def test_bad_input_raises(call, fragment):
    with pytest.raises(DesignError) as err:
        call()
    assert fragment in str(err.value)


# ---------------------------------------------------------------------------- Lyapunov RMS
def test_lyapunov_second_order_closed_form():
    wn, zeta, q = 2.0, 0.15, 3.0
    g = control.ss(control.tf([1.0], [1.0, 2 * zeta * wn, wn**2]))
    r = st.lyapunov_rms(g, q)
    assert r["y[0]"] == pytest.approx(math.sqrt(q / (4 * zeta * wn**3)), rel=1e-10)


def test_lyapunov_first_order_and_matrix_intensity():
    # y = k1/(s+a1) n1 + k2/(s+a2) n2 with E[n n^T] = W delta, W = [[2, .5], [.5, 1]]:
    # var = W11 k1^2/(2 a1) + W22 k2^2/(2 a2) + 2 W12 k1 k2/(a1 + a2)
    k1, a1, k2, a2 = 1.5, 0.5, -2.0, 3.0
    sys = control.ss([[-a1, 0], [0, -a2]], [[1, 0], [0, 1]], [[k1, k2]], [[0, 0]],
                     inputs=["n1", "n2"], outputs=["y"])
    W = np.array([[2.0, 0.5], [0.5, 1.0]])
    r = st.lyapunov_rms(sys, W)
    var = 2 * k1**2 / (2 * a1) + 1 * k2**2 / (2 * a2) + 2 * 0.5 * k1 * k2 / (a1 + a2)
    assert r["y"] == pytest.approx(math.sqrt(var), rel=1e-10)
    d = r.to_dict()
    assert d["rms"]["y"] == pytest.approx(math.sqrt(var)) and d["stable"] is True


def test_lyapunov_flags_unstable_and_feedthrough():
    unstable = st.lyapunov_rms(control.ss([[0.1]], [[1]], [[1]], [[0]]))
    assert not unstable.stable and unstable.rms == (None,) and unstable.status == ("unstable",)
    assert unstable.to_dict()["rms"] == {"y[0]": None}
    feed = st.lyapunov_rms(control.ss([[-1.0]], [[1.0]], [[1.0], [1.0]], [[0.0], [1.0]]))
    assert feed.status == ("finite", "infinite") and feed.rms[1] is None
    assert feed.rms[0] == pytest.approx(math.sqrt(0.5))
    assert "infinite" in str(feed)


def test_lyapunov_matches_long_simulation_within_5_percent():
    f = tb.dryden_filter(V, HIGH, B_SPAN)
    exact = st.lyapunov_rms(f)
    sim = st.simulate_white_noise(f, duration=20000.0, dt=0.02, seed=20261212)
    assert sim.noise_variance[0][0] == pytest.approx(1.0 / 0.02)  # W/dt, stated convention
    for comp in tb.GUST_COMPONENTS:
        assert sim.rms_of(comp) == pytest.approx(exact[comp], rel=0.05), comp


def test_simulation_is_deterministic_and_second_order_rms():
    g = control.ss(control.tf([1.0], [1.0, 2 * 0.3 * 1.5, 1.5**2]))
    a = st.simulate_white_noise(g, 4000.0, 0.01, 2.0, seed=7)
    b = st.simulate_white_noise(g, 4000.0, 0.01, 2.0, seed=7)
    np.testing.assert_array_equal(a.y, b.y)
    assert a.rms[0] == pytest.approx(st.lyapunov_rms(g, 2.0).rms[0], rel=0.05)
    with pytest.raises(DesignError, match="stable"):
        st.simulate_white_noise(control.ss([[0.0]], [[1]], [[1]], [[0]]), 10.0, 0.1)


def test_welch_spectrum_matches_analytic_dryden_spectrum():
    f = tb.dryden_filter(V, HIGH, B_SPAN, components=("w_g", "r_g"))
    sim = st.simulate_white_noise(f, duration=40000.0, dt=0.02, seed=3)
    est = st.welch_spectrum(sim, nperseg=8192)
    ana = st.output_spectrum(f, est.omega[1:])
    for comp in ("w_g", "r_g"):
        np.testing.assert_allclose(ana.of(comp), tb.dryden_psd(comp, est.omega[1:], V, HIGH,
                                                               B_SPAN), rtol=1e-9)
        # band-averaged Welch vs analytic over 0.1-10 rad/s: within 15 % per band (a few bins
        # per low band, ~5 % sampling scatter each; a convention slip would be a factor 2 or pi)
        edges = np.logspace(-1, 1, 9)
        for lo, hi in zip(edges[:-1], edges[1:], strict=True):
            m = (est.omega >= lo) & (est.omega < hi)
            ratio = np.mean(est.of(comp)[m]) / np.mean(
                tb.dryden_psd(comp, est.omega[m], V, HIGH, B_SPAN))
            assert ratio == pytest.approx(1.0, abs=0.15), (comp, lo)
        # and the estimate integrates to the variance (one-sided convention), within 5 %
        assert np.trapezoid(est.of(comp), est.omega) == pytest.approx(
            sim.rms_of(comp) ** 2, rel=0.05)


def test_results_are_json_safe_and_readable():
    import json

    f = tb.dryden_filter(V, HIGH, B_SPAN, components=("u_g",))
    sim = st.simulate_white_noise(f, 200.0, 0.05, seed=1)
    for result in (HIGH, st.lyapunov_rms(f), sim, st.welch_spectrum(sim),
                   st.output_spectrum(f, OMEGA)):
        text = json.dumps(result.to_dict(), allow_nan=False)
        assert "u_g" in text or "sigma_u" in text
        assert str(result)
    # a singular (rank-one) intensity matrix is accepted by the simulator
    two = tb.dryden_filter(V, HIGH, B_SPAN, components=("u_g", "v_g"))
    sim2 = st.simulate_white_noise(two, 200.0, 0.05, [[1.0, 1.0], [1.0, 1.0]], seed=2)
    assert np.all(np.isfinite(sim2.y))
