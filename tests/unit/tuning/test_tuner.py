"""The spec-driven tuner (fcsdesign.tuning.tuner) on a problem with a known answer, its
determinism, and the gains file it writes.

The analytic problem: a first-order plant y' = -a y + u under u = K (r - y) has the one
closed-loop pole s = -(a + K). A PoleSpec asking for a decay rate of at least sigma_min is met
for K >= sigma_min - a, and the soft objective K (CONDUIT's "least over-design") is least
there; phase 2 keeps the normalised margin (sigma - sigma_min)/sigma_min >= SLACK, so the
tuner's answer is K* = sigma_min (1 + SLACK) - a exactly, to SLSQP's tolerance.
"""

from __future__ import annotations

import math

import control as ct
import pytest

from fcsdesign.aircraft import load_aircraft
from fcsdesign.architectures.base import Architecture, LoopBreak
from fcsdesign.bundled import aircraft_file
from fcsdesign.design import PoleSpec
from fcsdesign.errors import DesignError
from fcsdesign.plant.model import Plant
from fcsdesign.tuning.stored import GainEntry, GainsFile, load_gains, save_gains
from fcsdesign.tuning.tuner import (
    DECAY_SCALE,
    FAILED,
    SLACK,
    Gain,
    Problem,
    Soft,
    evaluate_point,
    tune,
)

A_POLE, SIGMA_MIN = 0.1, 0.5


def _first_order() -> Plant:
    ac = load_aircraft(aircraft_file("navion.yaml"))  # only for the condition's label
    sys = ct.ss([[-A_POLE]], [[1.0]], [[1.0]], [[0.0]], inputs=["u"], outputs=["y"],
                states=["x"], name="plant")
    return Plant.wrap(sys, ac, None, "other")


def _build(plant, g):
    err = ct.summing_junction(["r", "-y"], "e", name="sum")
    k = ct.ss([], [], [], [[g["K"]]], inputs=["e"], outputs=["u"], name="gain")
    return Architecture("p_loop", (plant, err, k), ("r",), ("y",),
                        (LoopBreak("u", "plant input"),), gains=dict(g))


def _problem(**kw) -> Problem:
    return Problem("first_order", _build, (_first_order(),),
                   (Gain("K", 0.01, 5.0, "log", "-"),),
                   (PoleSpec(min_sigma=SIGMA_MIN),),
                   (Soft("gain", lambda cl: cl.design.gains["K"]),), **kw)


def test_gain_scales_and_bounds():
    g = Gain("k", -5.0, -0.05, "log")
    assert g.value(0.0) == pytest.approx(-5.0) and g.value(1.0) == pytest.approx(-0.05)
    assert g.value(0.5) == pytest.approx(-0.5)  # geometric mean
    assert g.unit(g.value(0.3)) == pytest.approx(0.3)
    with pytest.raises(DesignError, match="one sign"):
        Gain("k", -1.0, 1.0, "log")
    with pytest.raises(DesignError, match="finite lo < hi"):
        Gain("k", 1.0, 1.0)


def test_fixed_shape_margins_and_an_unstable_candidate():
    """The constraint vector has the same shape at every gain set; an unstable closed loop
    (K < -a) fails the stability row and is not evaluated further."""
    p = _problem()
    ok, bad = evaluate_point(p, {"K": 0.6}), evaluate_point(p, {"K": 0.2})
    assert ok.margins.shape == bad.margins.shape == (1, 2)
    assert ok.feasible and ok.margins[0, 1] == pytest.approx((0.7 - SIGMA_MIN) / SIGMA_MIN)
    assert not bad.feasible and bad.margins[0, 1] == pytest.approx((0.3 - SIGMA_MIN) / SIGMA_MIN)
    q = Problem("first_order", _build, (_first_order(),), (Gain("K", -1.0, 1.0),),
                (PoleSpec(min_sigma=SIGMA_MIN),))
    u = evaluate_point(q, {"K": -0.5})
    assert u.margins[0, 0] < 0 and not u.feasible  # pole at +0.4: unstable


def test_unstable_margins_still_rank_the_candidates():
    """Pole at s = -(a + K): the stability margin is sigma/DECAY_SCALE down to -1, then
    -1 - ln(-sigma/DECAY_SCALE) (continuous, never flat), and the rows not evaluated on an
    unstable loop sit at FAILED + that margin, so phase 1 sees the nearer-to-stable candidate
    as better."""
    q = Problem("first_order", _build, (_first_order(),), (Gain("K", -2.0, 1.0),),
                (PoleSpec(min_sigma=SIGMA_MIN),))
    near, far = evaluate_point(q, {"K": -0.12}), evaluate_point(q, {"K": -1.1})
    # poles at +0.02 and +1.0 1/s: slowest decay rates -0.02 and -1.0 1/s
    assert near.margins[0, 0] == pytest.approx(-(0.12 - A_POLE) / DECAY_SCALE)  # -0.4
    assert far.margins[0, 0] == pytest.approx(-1.0 - math.log((1.1 - A_POLE) / DECAY_SCALE))
    assert far.margins[0, 1] == pytest.approx(FAILED + far.margins[0, 0])
    assert near.worst > far.worst


def test_tuner_finds_the_analytic_optimum():
    r = tune(_problem(), seed=3)
    k_star = SIGMA_MIN * (1.0 + SLACK) - A_POLE
    assert r.final.feasible and r.final.worst >= SLACK - 1e-6
    assert r.gains["K"] == pytest.approx(k_star, rel=2e-3)  # SLSQP ftol 1e-6, FD step 1e-4
    rec = r.record()
    assert rec["evaluations"] == len(r.history) and len(rec["history"]["worst"]) == len(
        r.history)
    assert set(rec["margins"]) == {"sea_level_cruise"}
    assert rec["margins"]["sea_level_cruise"]["closed-loop poles"] >= SLACK - 1e-4


def test_same_seed_same_gains_other_seed_same_optimum():
    a, b = tune(_problem(), seed=7), tune(_problem(), seed=7)
    assert a.gains == b.gains and len(a.history) == len(b.history)
    c = tune(_problem(), seed=8)
    assert c.gains["K"] == pytest.approx(a.gains["K"], rel=5e-3)


def test_record_round_trips_through_a_gains_file(tmp_path):
    r = tune(_problem(), seed=1)
    gf = GainsFile(str(tmp_path / "g.yaml"), "first_order").with_entry(
        GainEntry("Navion (sea level, 176 ft/s)", ("sea_level_cruise",), dict(r.gains),
                  r.record()))
    path = save_gains(gf)
    text = path.read_text()
    assert "worst: [" in text  # the history on flow-style lines, not one number per line
    back = load_gains(path).tuning_for("first_order", _first_order(), ["K"])
    assert back.gains == pytest.approx(r.gains)
    assert back.record["history"]["worst"] == r.record()["history"]["worst"]
