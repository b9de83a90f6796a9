"""The tuner's batched candidates (fcsdesign.tuning.tuner.evaluate_points, through
fcsdesign.design.batch.evaluate_gain_sets and per-point controllers in the compiled diagram)
against the scalar path (evaluate_point: one ClosedLoop per candidate), on shipped designs.

Reference: evaluate_point, the path ``fcsdesign check`` runs. The normalised margins of every
requirement and the soft objective must agree to 1e-9 (the same requirement code on batched
eigenvalues and margins, which equal the scalar ones to round-off; seen: 1e-12). The gain
sets: the middle of the box and 3 scrambled Sobol points (seed 5), as the tuner's starts.
"""

from __future__ import annotations

import runpy
from pathlib import Path

import numpy as np
import pytest
from scipy.stats import qmc

from fcsdesign.aircraft import load_aircraft
from fcsdesign.bundled import aircraft_file
from fcsdesign.tuning.tuner import evaluate_point, evaluate_points

ROOT = Path(__file__).resolve().parents[3]


@pytest.mark.parametrize("script", ["yaw_damper", "pitch_attitude", "roll_controller"])
def test_batched_candidates_equal_the_scalar_path(script):
    template = runpy.run_path(str(ROOT / "controllers" / f"{script}.py"))["TEMPLATE"]
    ac = load_aircraft(aircraft_file("b747_cruise.yaml"))
    problem = template.problem([template.plant(ac, None)])
    d = len(problem.gains)
    units = [np.full(d, 0.5), *qmc.Sobol(d, scramble=True, seed=5).random_base2(2)[:3]]
    gain_sets = [problem.gains_at(u) for u in units]
    batched = evaluate_points(problem, gain_sets)
    assert len(batched) == len(gain_sets)
    for g, got in zip(gain_sets, batched, strict=True):
        ref = evaluate_point(problem, g)
        assert got.gains == ref.gains and got.error == ref.error
        np.testing.assert_allclose(got.margins, ref.margins, rtol=0, atol=1e-9)
        assert got.objective == pytest.approx(ref.objective, rel=1e-9, abs=1e-12)
        for rows, ref_rows in zip(got.rows, ref.rows, strict=True):
            assert [(r.requirement, r.loop, r.passed) for r in rows] == \
                [(r.requirement, r.loop, r.passed) for r in ref_rows]


def test_one_stack_per_structure_and_a_failed_build_is_reported():
    """Gain sets whose architectures differ in structure are evaluated as separate stacks
    (the altitude hold's command prefilter exists only for tau_c > 0), and a gain set whose
    architecture does not build gets its error, not a crash."""
    template = runpy.run_path(str(ROOT / "controllers" / "altitude_hold.py"))["TEMPLATE"]
    ac = load_aircraft(aircraft_file("b747_cruise.yaml"))
    problem = template.problem([template.plant(ac, None)])
    mid = problem.gains_at(np.full(len(problem.gains), 0.5))
    sets = [mid, {**mid, "tau_c": 0.0}, {**mid, "tau_c": float("nan")}]
    got = evaluate_points(problem, sets)
    for g, p in zip(sets[:2], got[:2], strict=True):
        ref = evaluate_point(problem, g)
        np.testing.assert_allclose(p.margins, ref.margins, rtol=0, atol=1e-9)
    assert got[2].error and not got[2].feasible
