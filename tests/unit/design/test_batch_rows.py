"""The rows judged on arrays (fcsdesign.design.batch_rows, ``evaluate_batch(messages=False)``,
what a sweep runs) equal the per-point requirement code (``messages=True``) row by row.

The per-point path is itself held to the scalar ``evaluate`` by tests/unit/design/test_batch.py;
here the two batched paths run the same numbers through two implementations of each rule, so
they must agree to rounding: REL = 1e-12 relative on values, limits and margins, exactly on
verdicts, Levels, presence and the named modes' parameters to 1e-12. The array kernels are
also checked one by one against their scalar rule (Level judgment with its boundary policy,
MIL-F-8785C Table VI bounds, the slow-divergence allowance, the at-least/at-most margin).

Designs: controllers/yaw_damper.py (B-747 cruise; gains k_r = 0.9219, tau_w = 2.118 s, as in
test_batch.py) over 400 points of the default uncertainty — its B-747 spiral is divergent
(Heffley & Jewell NASA CR-2144 data via Etkin & Reid 1996 Table 6.5), so a share of the points
keep an allowed slow divergence and are judged on their margins —, and a margins + poles
design on the pitch architecture (controllers/pitch_attitude.py) at the B-747 cruise.
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest

from fcsdesign import load_aircraft
from fcsdesign.aircraft.uncertainty import default_uncertainty
from fcsdesign.design import MarginSpec, PoleSpec
from fcsdesign.design.batch import BatchDesign, PlantGroup, evaluate_batch
from fcsdesign.design.scripts import load_script
from fcsdesign.requirements.core import (
    REL_TOL,
    CheckResult,
    Interval,
    IntervalArray,
    attained_level,
    attained_levels,
)
from fcsdesign.requirements.margins import allowed_divergence, allowed_divergence_mask
from fcsdesign.requirements.mil_f_8785c import dutch_roll_bound_arrays, dutch_roll_bounds

ROOT = Path(__file__).resolve().parents[3]
B747 = ROOT / "aircraft_data" / "b747_cruise.yaml"
REL = 1e-12
YAW_GAINS = {"k_r": 0.9219084297671045, "tau_w": 2.118427885676545}
PITCH_GAINS = {"k_p": -1.499238917072617, "k_i": -0.2250000000002781,
               "k_q": -0.6388274195733624}
MODE_FIELDS = ("omega_n", "zeta", "period", "t_half", "t_double", "time_constant")


def _same(a, b, what):
    """Two BatchResults: the same rows (by name), values to REL, verdicts exactly."""
    ca = {r: k for k, r in enumerate(a.rows)}
    cb = {r: k for k, r in enumerate(b.rows)}
    assert set(ca) == set(cb), what
    for r, i in ca.items():
        j = cb[r]
        for f in ("value", "limit", "margin", "level"):
            x, y = getattr(a, f)[:, i], getattr(b, f)[:, j]
            assert np.allclose(x, y, rtol=REL, atol=0.0, equal_nan=True), (what, r, f)
        for f in ("passed", "present"):
            assert np.array_equal(getattr(a, f)[:, i], getattr(b, f)[:, j]), (what, r, f)
        pa, pb = a.present[:, i], b.present[:, j]
        assert list(a.source[pa, i]) == list(b.source[pb, j]), (what, r)
    assert list(a.reason) == list(b.reason)
    assert np.array_equal(a.passed_all, b.passed_all)


@pytest.fixture(scope="module")
def yaw_results():
    t = load_script(ROOT / "controllers" / "yaw_damper.py").TEMPLATE
    ac = load_aircraft(B747)
    g = PlantGroup.perturbed(t.plant(ac, ac.condition().name),
                             default_uncertainty().sample(400, seed=7))
    return (evaluate_batch(t, g, YAW_GAINS, modes=True),
            evaluate_batch(t, g, YAW_GAINS, modes=True, messages=False))


def test_yaw_damper_rows_on_arrays_equal_the_requirement_code(yaw_results):
    per_point, arrays = yaw_results
    _same(per_point, arrays, "yaw damper")
    assert (arrays.message == "").all()
    # the rows judged: both loops' margins, the Table VI Levels and the washout row
    names = set(arrays.row_names)
    assert {"gain margin@r_meas", "phase margin@delta_r_cmd",
            "MIL-F-8785C dutch_roll_damping", "MIL-F-8785C dutch_roll_frequency"} <= names
    # not a trivial comparison: points pass and fail, and some keep the allowed spiral
    assert 0 < per_point.passed_all.sum() < len(per_point)
    kept = per_point.verdict == "unstable"
    assert kept.any() and per_point.present[kept].any()


def test_named_modes_on_arrays_equal_the_mode_tables(yaw_results):
    per_point, arrays = yaw_results
    for name in ("dutch_roll", "roll", "spiral"):
        a, b = per_point.modes[name], arrays.modes[name]
        assert np.array_equal(a.found, b.found), name
        assert a.found.mean() > 0.9, name
        assert np.allclose(a.eigenvalue, b.eigenvalue, rtol=REL, atol=0.0, equal_nan=True)
        for f in MODE_FIELDS:
            assert np.allclose(getattr(a, f), getattr(b, f), rtol=REL, atol=0.0,
                               equal_nan=True), (name, f)


def test_margins_and_poles_on_arrays():
    t = load_script(ROOT / "controllers" / "pitch_attitude.py").TEMPLATE
    ac = load_aircraft(B747)
    bd = BatchDesign("pitch margins and poles", t.architecture,
                     (MarginSpec(), PoleSpec(min_zeta=0.3, min_sigma=0.0)))
    g = PlantGroup.perturbed(t.plant(ac, ac.condition().name),
                             default_uncertainty().sample(200, seed=11))
    a = evaluate_batch(bd, g, PITCH_GAINS)
    b = evaluate_batch(bd, g, PITCH_GAINS, messages=False)
    _same(a, b, "pitch")
    assert "closed-loop poles" in b.row_names


# ------------------------------------------------------------------ the kernels, one by one
def test_attained_levels_equal_attained_level_with_the_boundary_policy():
    bounds = {1: Interval(lo=0.19, hi=1.5), 2: Interval(lo=0.02, hi=2.0, hi_strict=True),
              3: Interval(lo=0.0)}
    arr = {lv: IntervalArray(b.lo, b.hi, b.lo_strict, b.hi_strict) for lv, b in bounds.items()}
    edge = 0.19 * (1 - 0.5 * REL_TOL)  # inside the 0.5 % band of an inclusive bound: met
    x = np.array([0.5, 0.19, edge, 0.1, 0.02, 2.0, 2.0 * (1 - 0.5 * REL_TOL), -0.01, 3.0])
    want = [attained_level(v, bounds).level for v in x]
    assert attained_levels(x, arr).tolist() == want
    # the band passes 0.19 (inclusive); the strict 2.0 is not passed by it, 1.995 is inside
    assert want[2] == 1 and want[5] == 3 and want[6] == 2 and want[7] == 4


@pytest.mark.parametrize("cls,cat", [("III", "B"), ("IV", "A"), ("I", "C")])
def test_dutch_roll_bound_arrays_equal_table_vi_bounds(cls, cat):
    rng = np.random.default_rng(3)
    wn = rng.uniform(0.2, 3.0, 50)
    pb = np.where(rng.uniform(size=50) < 0.2, np.nan, rng.uniform(0.5, 20.0, 50))
    damping, freq = dutch_roll_bound_arrays(wn, pb, cat, cls)
    for i in range(50):
        d, f = dutch_roll_bounds(float(wn[i]), None if math.isnan(pb[i]) else float(pb[i]),
                                 cat, cls)
        for lv in (1, 2, 3):
            assert damping[lv].lo[i] == d[lv].lo and freq[lv].lo[i] == f[lv].lo


def test_allowed_divergence_mask_equals_the_scalar_rule():
    closed = np.array([[-1 + 1j, -1 - 1j, 0.01],    # slow real divergence, airframe has one
                       [-1 + 1j, -1 - 1j, 0.2],     # doubles in 3.5 s: not Level 1
                       [0.01 + 0.1j, 0.01 - 0.1j, -2],  # oscillatory: never allowed
                       [-1 + 1j, -1 - 1j, -2]])     # stable: nothing to allow
    opened = np.array([[0.01, -3, -4], [0.2, -3, -4], [0.01, -3, -4], [-1, -3, -4]], complex)
    mask, t2 = allowed_divergence_mask(closed, opened, "B")
    want = [allowed_divergence(c, o, "B") is not None for c, o in zip(closed, opened,
                                                                       strict=True)]
    assert mask.tolist() == want == [True, False, False, False]
    assert t2[0] == pytest.approx(math.log(2) / 0.01, rel=1e-15) and np.isnan(t2[3])


def test_bounded_margins_equal_check_result():
    from fcsdesign.requirements.core import bounded

    v = np.array([7.5, 6.0, 3.0, np.inf, -np.inf, np.nan])
    passed, margin = bounded(v, 6.0, None, +1)
    for k, x in enumerate(v):
        r = CheckResult.at_least("gain margin", "L", float(x), 6.0, "")
        assert bool(passed[k]) == r.passed
        assert (np.isnan(margin[k]) and r.margin is None) or margin[k] == r.margin
