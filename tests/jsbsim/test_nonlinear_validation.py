"""Nonlinear validation of a linear design in JSBSim (issue 9 part 3).

Acceptance (issue 9): a pitch-attitude hold designed on the linear 737 plant
(``controllers/pitch_attitude.py`` on ``aircraft_data/b737_cruise_jsbsim.yaml``) holds a 2 deg
pitch step in JSBSim within 0.5 deg of the linear prediction at its peak and in steady state
(the value at the end of the 60 s window).
"""

from __future__ import annotations

import importlib.util
import json
import math
from pathlib import Path

import pytest

jsbsim = pytest.importorskip(
    "jsbsim", reason="needs the optional jsbsim extra (pip install 'fcsdesign[jsbsim]')"
)

from fcsdesign.errors import DesignError  # noqa: E402
from fcsdesign.validation import nonlinear_validation, split_architecture  # noqa: E402

pytestmark = pytest.mark.jsbsim
ROOT = Path(__file__).resolve().parents[2]
DEG = math.pi / 180


def _script(name: str):
    spec = importlib.util.spec_from_file_location(f"_nlv_{name}", ROOT / "controllers" /
                                                  f"{name}.py")
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


@pytest.fixture(scope="module")
def pitch_design():
    return _script("pitch_attitude").design(
        aircraft=str(ROOT / "aircraft_data" / "b737_cruise_jsbsim.yaml"))


@pytest.fixture(scope="module")
def comparison(pitch_design):
    return nonlinear_validation(pitch_design)


def test_pitch_hold_2deg_step_matches_linear_prediction(comparison) -> None:
    """Issue 9 acceptance: peak and steady state within 0.5 deg of the linear prediction."""
    run = comparison.run("theta_step")
    assert run.amplitude == pytest.approx(2 * DEG) and run.scaled  # the design's 5 deg, scaled
    assert run.design_amplitude == pytest.approx(5 * DEG)
    row = comparison.row("theta_step", "theta")
    # the step was really flown: JSBSim's attitude reached the command (not 0 = 0)
    assert 1.8 * DEG < row.peak_nonlinear < 2.6 * DEG
    assert 1.8 * DEG < row.steady_nonlinear < 2.2 * DEG
    assert abs(row.peak_difference) < 0.5 * DEG
    assert abs(row.steady_difference) < 0.5 * DEG
    # the elevator is flown through JSBSim's FCS: its first swing matches too
    e = comparison.row("theta_step", "delta_e")
    assert e.peak_nonlinear < -3 * DEG and abs(e.peak_difference) < 0.5 * DEG


def test_comparison_result_is_reported(comparison) -> None:
    d = comparison.to_dict()
    json.dumps(d, allow_nan=False)
    assert d["model"] == "737" and d["dt_s"] == pytest.approx(1 / 120)
    assert any("scaled from 5 deg to 2 deg" in n for n in comparison.notes)
    assert any("yaw damper" in n or "delta_r += 0.35" in n for n in comparison.notes)
    text = str(comparison)
    assert "theta_step" in text and "peak JSB" in text
    q = comparison.row("theta_step", "q")
    assert q.settling_linear is None  # a rate returns to zero: no settling band
    with pytest.raises(DesignError, match="no row"):
        comparison.row("theta_step", "nz")


def test_rate_limit_is_applied(pitch_design, comparison) -> None:
    """A 2 deg/s elevator rate limit (the step asks for ~100 deg/s) slows the attitude
    response visibly: the limits act on the flown surface."""
    slow = nonlinear_validation(pitch_design, duration=10.0, rate_limits={"delta_e": 2 * DEG})
    run = slow.run("theta_step")
    rate = max(abs(b - a) for a, b in zip(run.nonlinear["delta_e"][:-1],
                                          run.nonlinear["delta_e"][1:], strict=True))
    assert rate <= 2 * DEG * slow.dt * 1.0001
    fast = comparison.run("theta_step")
    k = int(round(1.0 / slow.dt))  # at 1 s
    assert run.nonlinear["theta"][k] < 0.7 * fast.nonlinear["theta"][k]


def test_split_of_the_pitch_architecture(pitch_design) -> None:
    plant, acts, ctrl, c_in, c_out = split_architecture(pitch_design.architecture)
    assert plant.name == "longitudinal"
    assert [(a.command, a.surface, a.kind) for a in acts] == [
        ("delta_e_cmd", "delta_e", "first")]
    assert acts[0].tau == pytest.approx(0.05)
    assert set(c_in) == {"theta_cmd", "theta", "q"} and c_out[0] == "delta_e_cmd"
    assert ctrl.nstates == 1  # the PI integrator


def test_non_jsbsim_aircraft_is_refused(pitch_design) -> None:
    import dataclasses

    import fcsdesign

    ac = fcsdesign.load_aircraft(ROOT / "aircraft_data" / "b747_cruise.yaml")
    b747 = dataclasses.replace(  # the same controller on the textbook B-747 file
        pitch_design, aircraft=ac, condition=ac.condition().name)
    with pytest.raises(DesignError, match="provenance.jsbsim_model"):
        nonlinear_validation(b747)
    with pytest.raises(DesignError, match="duration"):
        nonlinear_validation(pitch_design, duration=-1.0)


def test_figure(comparison) -> None:
    from fcsdesign.plotting.nonlinear import plot_nonlinear_comparison

    fig = plot_nonlinear_comparison(comparison)
    axes = fig.axes
    assert len(axes) == 3
    assert all(a.get_ylabel() and "peak diff" in a.get_title() for a in axes)
    assert axes[-1].get_xlabel() == "time (s)"
    assert "737" in fig.get_suptitle()
    assert len(fig.legends) == 1
    assert "scaled down" in fig.subfigs[0].get_suptitle()


def test_yaw_damper_sideslip_release_matches_linear() -> None:
    """Lateral path (initial sideslip through ic/beta, rudder sign through JSBSim's FCS,
    the 737's own yaw damper cancelled): the yaw damper of ``controllers/yaw_damper.py`` on
    the 737 file damps a 2 deg sideslip in JSBSim as predicted (beta within 0.1 deg, r peak
    within 0.2 deg/s over the 40 s window)."""
    design = _script("yaw_damper").design(
        aircraft=str(ROOT / "aircraft_data" / "b737_cruise_jsbsim.yaml"))
    comp = nonlinear_validation(design, demonstrations=("sideslip_2deg",))
    beta = comp.row("sideslip_2deg", "beta")
    assert beta.peak_nonlinear == pytest.approx(2 * DEG, abs=0.01 * DEG)
    assert beta.max_difference < 0.1 * DEG
    r = comp.row("sideslip_2deg", "r")
    assert r.peak_nonlinear > 1 * DEG  # the Dutch roll was excited
    assert abs(r.peak_difference) < 0.2 * DEG
    assert not comp.run("sideslip_2deg").scaled
