"""The batched design evaluation (fcsdesign.design.batch) equals the scalar path point by point.

The scalar reference of a point is ``fcsdesign.design.evaluate(TEMPLATE.at(plant_i, gains))``
with ``plant_i = TEMPLATE.plant(aircraft_i, condition)`` built from the perturbed condition
(``aircraft_i``: the aircraft whose condition is ``perturb(condition, samples, i)``), i.e.
what a user gets by editing the data file; the batched point is the same plant from the
stacked assembly (``perturbed_plants``, equal to the builders to 1e-12).

Every row must have the same requirement name, loop, verdict (passed) and message, and its
value, limit and normalised margin must agree to REL = 1e-6 relative (absolute floor 1e-9,
for values at zero). Why that tolerance: the batched eigenvalues come from the compiled
diagram's realisation of the same closed loop (equal to control.interconnect's to ~1e-12)
and the batched margins refine every crossover to 1e-13 relative (tests/unit/analysis/
test_batch_margins.py holds them to 1e-6 against the scalar margins()); 1e-6 leaves room for
the round-off of lightly damped roots without hiding a real difference (a misnamed mode or a
missed crossover moves a value by far more). Named modes: the batched naming (continuity
from the nominal closed loop, fcsdesign.analysis.batch.naming) gives the same Dutch roll,
roll and spiral eigenvalues as the scalar continuity naming (modes(sys, open_loop=bare
airframe)) at every point compared.

Designs: controllers/yaw_damper.py (B-747 cruise, Heffley & Jewell NASA CR-2144 data via
Etkin & Reid 1996 Table 6.5; gains k_r = 0.9219, tau_w = 2.118 s) over a Monte Carlo of the
default uncertainty; controllers/pitch_attitude.py (gains of its stored B-747 entry) at every
condition of the shipped aircraft files, nominal and perturbed; and a longitudinal SAS (the
pitch architecture judged on its short period and phugoid, MIL-F-8785C Tables I, IV) for the
batched longitudinal flying-qualities path.
"""

from __future__ import annotations

import math
from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest
from scipy.optimize import linear_sum_assignment

from fcsdesign import load_aircraft
from fcsdesign.aircraft.uncertainty import default_uncertainty, perturb
from fcsdesign.analysis.modes import modes
from fcsdesign.design import FlyingQualitiesSpec, MarginSpec, PoleSpec, evaluate
from fcsdesign.design.batch import BatchDesign, PlantGroup, evaluate_batch
from fcsdesign.design.evaluate import ClosedLoop
from fcsdesign.design.scripts import load_script
from fcsdesign.errors import DesignError
from fcsdesign.requirements.evaluate import reference_airframe

ROOT = Path(__file__).resolve().parents[3]
DATA = ROOT / "aircraft_data"
REL = 1e-6
YAW_GAINS = {"k_r": 0.9219084297671045, "tau_w": 2.118427885676545}
PITCH_GAINS = {"k_p": -1.499238917072617, "k_i": -0.2250000000002781,
               "k_q": -0.6388274195733624}


@pytest.fixture(scope="module")
def yaw():
    return load_script(ROOT / "controllers" / "yaw_damper.py").TEMPLATE


@pytest.fixture(scope="module")
def pitch():
    return load_script(ROOT / "controllers" / "pitch_attitude.py").TEMPLATE


def _close(a, b) -> bool:
    if a is None or b is None:
        return a is None and b is None
    if math.isinf(a) or math.isinf(b):
        return a == b
    return abs(a - b) <= REL * abs(b) + 1e-9


def perturbed_plant(template, ac, cond_name, samples, i):
    """The scalar reference plant: the template's plant on the perturbed condition."""
    cond = perturb(ac.condition(cond_name), samples, i)
    ac_i = replace(ac, conditions={**ac.conditions, cond_name: cond})
    return template.plant(ac_i, cond_name)


def assert_point_equal(res, i, scalar):
    """Rows, poles and margins of batched point ``i`` against a scalar DesignResult."""
    got, want = res.row_results(i), scalar.checks
    assert [(c.requirement, c.loop) for c in got] == [(c.requirement, c.loop) for c in want]
    for b, s in zip(got, want, strict=True):
        where = f"point {i}, {s.requirement} {s.loop}"
        assert b.passed == s.passed, where
        assert _close(b.value, s.value), (where, b.value, s.value)
        assert _close(b.limit, s.limit), (where, b.limit, s.limit)
        assert _close(b.margin, s.margin), (where, b.margin, s.margin)
        assert b.message == s.message, where
        assert b.source == s.source, where
    p_s = np.asarray(scalar.closed_loop.poles)
    p_b = res.poles[i][np.isfinite(res.poles[i])]
    r, c = linear_sum_assignment(np.abs(p_b[:, None] - p_s[None, :]))
    assert np.all(np.abs(p_b[r] - p_s[c]) <= 1e-8 * np.maximum(1.0, np.abs(p_s[c])))
    for sig, m in scalar.closed_loop.loop_margins.items():
        bm = res.margins[sig]
        assert bm.verdict[i] == m.eigenvalue_verdict.verdict
        for key in ("gm_db", "gm_low_db", "pm_deg", "delay_margin"):
            assert _close(float(getattr(bm, key)[i]), getattr(m, key)), (i, sig, key)


def test_yaw_damper_monte_carlo_rows_equal_the_scalar_path(yaw):
    """A random subset of a 300-point Monte Carlo (quick; the 200-point one is marked slow)."""
    _yaw_damper_subset(yaw, 300, 24)


@pytest.mark.slow
def test_yaw_damper_monte_carlo_200_points(yaw):
    _yaw_damper_subset(yaw, 2000, 200)


def _yaw_damper_subset(yaw, n, k):
    ac = load_aircraft(DATA / "b747_cruise.yaml")
    name = ac.condition().name
    samples = default_uncertainty().sample(n, seed=7)
    nominal = yaw.plant(ac, name)
    res = evaluate_batch(yaw, PlantGroup.perturbed(nominal, samples), YAW_GAINS, modes=True)
    assert len(res) == n and (res.reason == "").all()
    # the default uncertainty makes some closed loops unstable (a slow divergent spiral):
    # they are reported as such, with their verdict, and compared like the others
    unstable = np.flatnonzero(res.verdict != "stable")
    assert unstable.size > 0
    rng = np.random.default_rng(3)
    pick = sorted(set(rng.choice(n, size=k - 2, replace=False)) | set(unstable[:2]))
    for i in pick:
        plant = perturbed_plant(yaw, ac, name, samples, i)
        scalar = evaluate(yaw.at(plant, YAW_GAINS))
        assert_point_equal(res, i, scalar)
        # mode naming: the scalar continuity naming with the point's bare airframe
        sys = scalar.closed_loop.sys
        table = modes(sys, open_loop=reference_airframe(plant.condition, sys))
        for mode in ("dutch_roll", "roll", "spiral"):
            m = getattr(table, mode)
            arr = res.modes[mode]
            assert bool(arr.found[i]) == (m is not None), (i, mode)
            if m is not None:
                assert abs(arr.eigenvalue[i] - m.eigenvalues[0]) <= 1e-8 * abs(
                    m.eigenvalues[0]), (i, mode)


def _pitch_points(pitch, n_samples):
    groups, refs = [], []
    samples = default_uncertainty().sample(n_samples, seed=11)
    for path in sorted(DATA.glob("*.yaml")):
        ac = load_aircraft(path)
        for name, cond in ac.conditions.items():
            if not cond.has("longitudinal"):
                continue
            nominal = pitch.plant(ac, name)
            groups.append(PlantGroup(nominal))
            refs.append(nominal)
            groups.append(PlantGroup.perturbed(nominal, samples))
            refs += [perturbed_plant(pitch, ac, name, samples, i) for i in range(n_samples)]
    return groups, refs


@pytest.mark.parametrize("n_samples", [pytest.param(2, id="quick"),
                                       pytest.param(12, id="slow", marks=pytest.mark.slow)])
def test_pitch_attitude_over_the_shipped_conditions(pitch, n_samples):
    """Every condition of the shipped files, nominal and perturbed: MarginSpec and PoleSpec
    batched, the ResponseSpec rows through the scalar fallback."""
    groups, refs = _pitch_points(pitch, n_samples)
    res = evaluate_batch(pitch, groups, PITCH_GAINS)
    assert len(res) == len(refs) and (res.reason == "").all()
    assert len(set(res.group)) == len(groups)
    for i, plant in enumerate(refs):
        assert_point_equal(res, i, evaluate(pitch.at(plant, PITCH_GAINS)))


def test_longitudinal_flying_qualities_batched(pitch):
    """The longitudinal batched FQ path (short period, CAP, phugoid of a SAS from its
    modes; n/alpha from each point's bare airframe) against the scalar compliance engine."""
    ids = ("short_period_damping", "short_period_frequency", "short_period_cap",
           "short_period_n_alpha", "phugoid", "speed_stability")
    bd = BatchDesign("pitch_sas", pitch.architecture,
                     (FlyingQualitiesSpec(level=1, requirement_ids=ids, axis="longitudinal"),
                      PoleSpec(min_zeta=0.3), MarginSpec()), kind="SAS", pilot_input="theta_cmd")
    ac = load_aircraft(DATA / "b747_cruise.yaml")
    name = ac.condition().name
    samples = default_uncertainty().sample(16, seed=5)
    nominal = pitch.plant(ac, name)
    res = evaluate_batch(bd, [nominal, PlantGroup.perturbed(nominal, samples)], PITCH_GAINS)
    assert (res.reason == "").all()
    assert any(r.startswith("MIL-F-8785C short_period") for r, _ in res.rows)
    for i in range(len(res)):
        plant = nominal if i == 0 else perturbed_plant(pitch, ac, name, samples, i - 1)
        assert_point_equal(res, i, evaluate(bd.at(plant, PITCH_GAINS)))


def test_unevaluable_points_keep_their_reason(yaw):
    """A non-physical sample (an inertia tensor with Ixz^2 > Ix Iz) is reported with its
    reason, never NaN silently, never dropped; a group whose architecture cannot be built
    carries the error as the reason of each of its points."""
    from fcsdesign.aircraft.uncertainty import Spread, UncertaintyModel

    ac = load_aircraft(DATA / "b747_cruise.yaml")
    nominal = yaw.plant(ac, None)
    model = UncertaintyModel("bad Ixz", (Spread("Ixz", "absolute", 1e9, "uniform"),))
    samples = model.corners(["Ixz"])
    res = evaluate_batch(yaw, PlantGroup.perturbed(nominal, samples), YAW_GAINS)
    assert len(res) == 2
    bad = [i for i in range(2) if "non-physical" in res.reason[i]]
    assert bad and all(not res.present[i].any() for i in bad)
    assert res.to_dict()["points"][bad[0]]["reason"].startswith("uncertainty sample")

    def broken(plant, gains):
        raise DesignError("no architecture here")

    bd = replace(BatchDesign.from_template(yaw), architecture=broken)
    res = evaluate_batch(bd, [nominal, nominal], YAW_GAINS)
    assert list(res.reason) == [res.reason[0]] * 2 and "no architecture here" in res.reason[0]
    assert not res.passed_all.any()


def test_one_gain_set_per_group_and_errors(yaw):
    ac = load_aircraft(DATA / "b747_cruise.yaml")
    nominal = yaw.plant(ac, None)
    lo = {**YAW_GAINS, "k_r": 0.05}
    res = evaluate_batch(yaw, [nominal, nominal], [YAW_GAINS, lo])
    i_dr = res.row_names.index("MIL-F-8785C dutch_roll_damping")
    assert res.passed[0, i_dr] and not res.passed[1, i_dr]  # a weak damper misses Level 1
    with pytest.raises(DesignError, match="gain sets"):
        evaluate_batch(yaw, [nominal, nominal], [YAW_GAINS])
    assert ClosedLoop  # the scalar context stays the reference (imported for the docs)
