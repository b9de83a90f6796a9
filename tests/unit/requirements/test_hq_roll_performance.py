"""Roll performance (MIL-F-8785C §3.3.4, Table IXf) from the data file's aileron travel and
flight envelope (issue 13, item 3).

B-747 cruise (the shipped file) with 20 deg of aileron: the issue reports 8.6 s to a 30 deg
bank change; checked here to 2 % and against an independent python-control ``forced_response``
(lsim) of the same plant (to 0.3 %: the engine interpolates a 0.01 s exact-ZOH simulation).
Table IXf, Class III, Category B, a 30 deg bank change: range L 2.3 / 3.9 / 5.0 s at Levels
1 / 2 / 3 (p. 30). The envelope speeds are illustrative (not published): V_min 146 kt is
about the B-747's clean 1-g stall speed at this weight (C_L,max 1.4), so the cruise EAS of 229
kt is below 1.8 V_min = 263 kt: range L at every Level.
"""

from __future__ import annotations

import math

import control as ct
import numpy as np
import pytest
import yaml

import fcsdesign
from fcsdesign.requirements import evaluate_condition
from tests.conftest import B747

ENVELOPE_KT = {"V_min_kt": 146.0, "Vo_min_kt": 175.0, "Vo_max_kt": 360.0, "V_max_kt": 408.0}


def _b747(tmp_path, aileron: dict | None) -> str:
    raw = yaml.safe_load(B747.read_text())
    if aileron is not None:
        raw["controls"] = {"delta_a": aileron}
    raw["conditions"]["cruise_40kft_M08"]["envelope"] = dict(ENVELOPE_KT)
    path = tmp_path / "b747_roll.yaml"
    path.write_text(yaml.safe_dump(raw))
    return str(path)


def _lsim_time_to_bank(plant, u_of_t, bank_deg: float, t_end: float = 20.0) -> float:
    t = np.linspace(0.0, t_end, 20001)
    u = np.zeros((plant.ninputs, t.size))
    u[list(plant.input_labels).index("delta_a")] = u_of_t(t)
    phi = ct.forced_response(plant, T=t, U=u).outputs[list(plant.output_labels).index("phi")]
    k = int(np.argmax(phi >= math.radians(bank_deg)))
    return float(np.interp(math.radians(bank_deg), phi[k - 1:k + 1], t[k - 1:k + 1]))


def test_b747_twenty_degree_aileron_needs_8_6_s_to_30_deg_worse_than_level_3(tmp_path):
    path = _b747(tmp_path, {"max_deg": 20.0})
    ev = evaluate_condition(path)
    rp = ev.check("roll_performance")
    plant = fcsdesign.lateral(fcsdesign.load_aircraft(path))
    ref = _lsim_time_to_bank(plant, lambda t: np.full(t.shape, math.radians(20.0)), 30.0)
    assert rp.value == pytest.approx(8.6, rel=0.02)  # the number
    assert rp.value == pytest.approx(ref, rel=3e-3)  # our own lsim
    assert rp.inputs["speed_range"] == "L" and rp.bounds[3].hi == 5.0
    assert rp.level == 4 and ev.level == 4
    assert "roll_performance" not in ev.not_computed


def test_aileron_rate_limit_ramps_the_input(tmp_path):
    """20 deg at 10 deg/s: the aileron ramps for 2 s; the engine's superposition of the step
    response equals an lsim of the ramp-and-hold input."""
    ev = evaluate_condition(_b747(tmp_path, {"max_deg": 20.0, "rate_max_deg_s": 10.0}))
    plant = fcsdesign.lateral(fcsdesign.load_aircraft(_b747(tmp_path, {"max_deg": 20.0})))
    ref = _lsim_time_to_bank(plant, lambda t: np.radians(np.minimum(10.0 * t, 20.0)), 30.0)
    rp = ev.check("roll_performance")
    assert rp.value == pytest.approx(ref, rel=3e-3)
    assert rp.value > 8.6  # slower than the abrupt input
    assert any("10 deg/s" in n for n in ev.notes)


def test_asymmetric_travel_uses_the_smaller_side(tmp_path):
    full = evaluate_condition(_b747(tmp_path, {"max_deg": 20.0})).check("roll_performance")
    asym = evaluate_condition(_b747(tmp_path, {"max_deg": 25.0, "min_deg": -20.0}))
    assert asym.check("roll_performance").value == pytest.approx(full.value, rel=1e-12)


def test_without_aileron_travel_roll_performance_is_named_not_computed(tmp_path):
    ev = evaluate_condition(_b747(tmp_path, None))
    rp = ev.check("roll_performance")
    assert rp.level is None and "no aileron travel" in rp.note
    assert ev.headline.endswith("not computed: roll_performance")
