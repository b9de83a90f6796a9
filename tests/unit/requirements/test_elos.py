"""Equivalent low-order system matches (MIL-F-8785C §3.1.12) recover known parameters.

Acceptance (issue 7): a fit of a known second-order-plus-lag system returns its parameters to
1 %. The cost is Hodgkinson's mismatch (Aircraft Handling Qualities, 1999, §3.3).
"""

import control as ct
import numpy as np
import pytest

from fcsdesign.errors import RequirementError
from fcsdesign.requirements import fit_loes
from fcsdesign.requirements.elos import pitch_loes_function

TRUE = {"K": -2.5, "inv_T_theta2": 0.6, "zeta": 0.5, "omega_n": 3.0, "tau": 0.08}


def test_pitch_fit_exact_delay_recovers_parameters_to_1_percent():
    fit = fit_loes(pitch_loes_function(**TRUE), "pitch")
    for k, v in TRUE.items():
        assert fit.params[k] == pytest.approx(v, rel=1e-2), k
    assert fit.tau_e == pytest.approx(0.08, rel=1e-2)
    assert fit.cost < 1e-6


def test_pitch_fit_of_state_space_with_pade_delay():
    num, den = ct.pade(0.08, 8)  # 8th-order Pade: phase error far below 0.1 deg up to 10 rad/s
    K, a, z, w = TRUE["K"], TRUE["inv_T_theta2"], TRUE["zeta"], TRUE["omega_n"]
    G = ct.ss(ct.tf([K, K * a], [1, 2 * z * w, w**2]) * ct.tf(num, den))
    fit = fit_loes(G, "pitch")
    for k, v in TRUE.items():
        assert fit.params[k] == pytest.approx(v, rel=1e-2), k


def test_first_order_lag_becomes_an_equivalent_delay():
    # an actuator lag 1/(0.05 s + 1) shows up as an equivalent delay of roughly its time constant
    K, a, z, w = TRUE["K"], TRUE["inv_T_theta2"], TRUE["zeta"], TRUE["omega_n"]
    G = ct.tf([K, K * a], [1, 2 * z * w, w**2]) * ct.tf([1], [0.05, 1])
    fit = fit_loes(G, "pitch")
    assert 0.03 < fit.tau_e < 0.06
    assert fit.cost < 10.0  # a "good match" in Hodgkinson's sense
    assert fit.params["omega_n"] == pytest.approx(3.0, rel=0.05)


def test_roll_and_lateral_forms():
    p = ct.tf([3.0], [1, 1 / 0.7])
    fit = fit_loes(p, "roll")
    assert 1 / fit.params["inv_tau_R"] == pytest.approx(0.7, rel=1e-3)
    assert fit.params["tau"] == pytest.approx(0.0, abs=1e-4)
    # full phi/delta_a form with an unstable spiral (1/T_s < 0)
    num = 0.2 * np.array([1, 2 * 0.1 * 0.9, 0.81])
    den = np.polymul(np.polymul([1, -0.02], [1, 1.5]), [1, 2 * 0.15 * 1.1, 1.21])
    fit = fit_loes(ct.tf(num, den), "lateral")
    assert fit.params["inv_T_s"] == pytest.approx(-0.02, rel=1e-2)
    assert fit.params["inv_tau_R"] == pytest.approx(1.5, rel=1e-2)
    assert fit.params["zeta_d"] == pytest.approx(0.15, rel=1e-2)
    assert fit.params["omega_d"] == pytest.approx(1.1, rel=1e-2)


def test_fixed_parameter_and_dict():
    fit = fit_loes(pitch_loes_function(**TRUE), "pitch", fixed={"inv_T_theta2": 0.6})
    assert fit.params["inv_T_theta2"] == 0.6 and fit.params["omega_n"] == pytest.approx(3.0, 1e-3)
    d = fit.to_dict()
    assert d["form"] == "pitch" and d["tau_e_s"] == pytest.approx(0.08, rel=1e-2)
    assert "fixed" in d["notes"][0]


def test_bad_inputs():
    with pytest.raises(RequirementError, match="expected one of"):
        fit_loes(pitch_loes_function(**TRUE), "yaw")
    with pytest.raises(RequirementError, match="input= and output="):
        fit_loes(ct.rss(3, 2, 2), "pitch")
    with pytest.raises(RequirementError, match="0 < low < high"):
        fit_loes(pitch_loes_function(**TRUE), "pitch", band=(1.0, 0.1))


@pytest.mark.parametrize("form", ["pitch", "roll", "lateral", "dutch_roll"])
def test_analytic_log_partials_equal_central_differences(form):
    """The matches use the analytic Jacobian of ln(model) (elos._log_partials); it equals a
    central difference of elos._model to 1e-6 for each parameter of each form."""
    from fcsdesign.requirements.elos import _FORMS, _log_partials, _model

    rng = np.random.default_rng(3)
    s = 1j * np.logspace(-1, 1, 41)
    names = [n for n in _FORMS[form] if n != "K"]
    p = {n: rng.uniform(0.01, 0.1) if n == "tau" else rng.uniform(0.2, 2.0) for n in names}
    p["K"] = 1.7
    d = _log_partials(form, p, s)
    assert sorted(d) == sorted(names)
    for n in names:
        h = 1e-6 * p[n]
        up, down = dict(p, **{n: p[n] + h}), dict(p, **{n: p[n] - h})
        fd = (np.log(_model(form, up, s)) - np.log(_model(form, down, s))) / (2 * h)
        assert np.allclose(d[n], fd, rtol=1e-6, atol=1e-8), n


def test_delay_on_its_bound_is_reported_as_zero():
    """A response with phase lead (a negative delay) puts tau on its bound 0, reported as 0 (not
    the solver's 1e-30 round-off) with a note."""
    fit = fit_loes(pitch_loes_function(**{**TRUE, "tau": -0.02}), "pitch")
    assert fit.tau_e == 0.0
    assert "equivalent time delay at its lower limit 0" in fit.notes


@pytest.mark.parametrize("form, target, fixed", [
    ("pitch", pitch_loes_function(**TRUE), None),
    ("pitch", pitch_loes_function(**TRUE), {"K": -2.0}),
    ("dutch_roll", ct.tf([0.4], [1, 0.3, 1.2]), None),
    ("lateral", ct.tf([1.0, 0.5, 2.0], [1, 1.6, 1.9, 1.7, 0.02]), None),
])
def test_least_squares_gets_the_jacobian_of_its_residual(monkeypatch, form, target, fixed):
    """The Jacobian handed to least_squares (the chain rule through the log parameters, a free
    K's mean term, dB and degree scales) equals a central difference of the residual it is
    handed with, at the start and at the match, to 1e-6 relative."""
    import fcsdesign.requirements.elos as elos

    seen = []
    solve = elos.least_squares

    def spy(fun, x0, jac, **kw):
        sol = solve(fun, x0, jac=jac, **kw)
        seen.append((fun, jac, np.array(x0, float), sol.x))
        return sol

    monkeypatch.setattr(elos, "least_squares", spy)
    fit_loes(target, form, fixed=fixed)
    assert seen
    fun, jac, x0, x1 = seen[0]
    for x in (x0, x1):
        J = jac(x)
        h = 1e-6
        fd = np.stack([(fun(x + h * e) - fun(x - h * e)) / (2 * h) for e in np.eye(x.size)],
                      axis=1)
        assert J.shape == fd.shape
        assert np.allclose(J, fd, rtol=1e-6, atol=1e-6 * np.abs(fd).max()), form
