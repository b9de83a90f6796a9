"""Issue 13, defect 4: a design declares its kind (SAS, CAS or autopilot mode) and its pilot
input; an autopilot mode is not judged by pilot-in-the-loop Levels (MIL-F-8785C §1.1), and an
equivalent system matched to a command, or poorly determined by its data, is flagged
(MIL-F-8785C §3.1.12; "good match" M < 10, MIL-STD-1797A).

The designs are built at their classical first-guess gains (TEMPLATE.at, no tuning)."""

from __future__ import annotations

import importlib.util

import pytest

from fcsdesign.design import FlyingQualitiesSpec, evaluate
from fcsdesign.errors import DesignError, RequirementError
from fcsdesign.requirements.elos import determinacy, fit_loes
from fcsdesign.requirements.measurements import constant_speed
from tests.conftest import ROOT


def _script(name: str):
    spec = importlib.util.spec_from_file_location(f"kinds_{name}",
                                                  ROOT / "controllers" / f"{name}.py")
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


def _at_classical(mod, aircraft):
    t = mod.TEMPLATE
    plant = t.plant(aircraft, None)
    return t.at(plant, {**t.fixed, **mod.classical(plant)})


def test_lqi_is_an_autopilot_mode_without_pilot_in_the_loop_levels(b747):
    """The LQI pitch-attitude command is an autopilot mode: no closed-loop MIL-F-8785C
    evaluation (which once fitted q/theta_cmd and reported a 0.154 s Level 2 delay)."""
    mod = _script("lqr")
    t = mod.TEMPLATE
    d = t.at(t.plant(b747, None), {"theta_max": mod.X_MAX["theta"],
                                   "xi_theta_max": mod.X_MAX["xi_theta"]})
    assert d.kind == "autopilot"
    r = evaluate(d)
    with pytest.raises(RequirementError, match="autopilot"):
        _ = r.flying_qualities
    assert r.closed_loop.equivalent_systems == ()
    # the match that produced the spurious delay is flagged as degenerate (1/T_theta2 -> 0)
    target = constant_speed(r.closed_loop.sys)
    fit = fit_loes(target, "pitch", input="theta_cmd", output="q")
    warnings = determinacy(target, fit, input="theta_cmd", output="q")
    assert any("inv_T_theta2" in w and "degenerate" in w for w in warnings), (fit, warnings)


def test_roll_controller_is_an_autopilot_mode(b747):
    """The bank-angle hold is reported as an autopilot mode; asking for pilot-in-the-loop
    Levels of it is a clear error."""
    d = _at_classical(_script("roll_controller"), b747)
    assert d.kind == "autopilot" and d.pilot_input is None
    r = evaluate(d)
    assert r.passed, r.summary()
    with pytest.raises(DesignError, match="autopilot"):
        FlyingQualitiesSpec(level=1).checks(d, r.closed_loop)


def test_yaw_damper_equivalent_system_on_the_aileron_warns_when_poorly_determined(b747):
    """The yaw damper is a SAS judged on its modes; its lateral equivalent system matched to
    the pilot's aileron is reported with the parameters the data do not pin down (the issue's
    example: the roll time constant, which fits with M < 10 well away from its best value)."""
    d = _at_classical(_script("yaw_damper"), b747)
    assert d.kind == "SAS" and d.pilot_input == "delta_a"
    r = evaluate(d)
    assert r.passed, r.summary()
    ((fit, warnings),) = r.closed_loop.equivalent_systems
    assert fit.form == "lateral" and fit.cost < 10.0
    assert any(w.startswith("inv_tau_R poorly determined") for w in warnings), warnings
