"""A divergent root sets the Level; the headline names what was not computed (issue 13, items
1 and 6).

Data: the shipped Navion (Nelson 1998 Appendix B) and B-747 (Heffley & Jewell NASA CR-2144 via
Etkin & Reid 1996) files and modified copies. Roots are recomputed with numpy from the loaded
plant; the issue's own numbers (-4.895 and +0.310 1/s for the Navion with Cm_alpha = +0.30) are
checked to 1e-3.
"""

from __future__ import annotations

import json
import math

import control as ct
import numpy as np
import pytest
import yaml

import fcsdesign
from fcsdesign.requirements import evaluate_condition
from fcsdesign.requirements.core import headline
from fcsdesign.requirements.mil_f_8785c import HQMeasurements, evaluate_measurements
from tests.conftest import B747, DATA


def _copy(tmp_path, src, name="mod.yaml", edit=None) -> str:
    raw = yaml.safe_load(src.read_text())
    edit(raw)
    path = tmp_path / name
    path.write_text(yaml.safe_dump(raw))
    return str(path)


def test_statically_unstable_navion_is_worse_than_level_3_in_text_and_json(tmp_path):
    path = _copy(tmp_path, DATA / "navion.yaml", edit=lambda r: r["conditions"][
        "sea_level_cruise"]["longitudinal"].update(Cm_alpha=0.30))
    eig = np.linalg.eigvals(fcsdesign.longitudinal(fcsdesign.load_aircraft(path)).A)
    reals = sorted(e.real for e in eig if abs(e.imag) < 1e-9)
    np.testing.assert_allclose(reals, [-4.895, 0.310], atol=1e-3)  # the roots
    ev = evaluate_condition(path)
    assert ev.level == 4
    d = ev.check("short_period_damping")
    assert d.level == 4 and "statically unstable" in d.note
    assert d.inputs["t_double"] == pytest.approx(math.log(2) / reals[1], rel=1e-9)  # 2.2 s
    assert "Level of the condition: 4 (worse than Level 3)" in str(ev)
    doc = json.loads(json.dumps(ev.to_dict(), allow_nan=False))
    assert doc["level"] == 4 and doc["headline"].startswith("Level 4 (worse than Level 3)")


def test_headline_names_what_was_not_computed(b747):
    ev = evaluate_condition(b747)  # no aileron travel in the shipped file
    assert ev.not_computed == ("roll_performance",)
    assert ev.headline == "Level 3; not computed: roll_performance"
    assert "Level of the condition: 3 (worst applicable); not computed: roll_performance" in \
        str(ev)
    doc = ev.to_dict()
    assert doc["not_computed"] == ["roll_performance"] and doc["headline"] == ev.headline


def test_unidentified_spiral_is_named_in_the_headline(tmp_path):
    """A B-747 copy whose lateral axis is a synthetic published matrix (the B-747's with the
    derivatives rescaled, L_p = -0.036 1/s): its slowest real root is dominated by r
    (participation 0.72) rather than phi, so no spiral is identified; the headline says so
    instead of dropping the requirement."""
    A = [[-2.0415e-02, 0.0, -5.7317071e+01, 9.81],
         [-5.874e-03, -3.6236e-02, 1.66104e-01, 0.0],
         [1.0061e-02, -4.591e-03, -2.88832e-01, 0.0],
         [0.0, 1.0, 0.0, 0.0]]
    states = ["v", "p", "r", "phi"]
    assert fcsdesign.modes(np.array(A), states=states).spiral is None  # the premise
    path = _copy(tmp_path, B747, edit=lambda r: r["conditions"]["cruise_40kft_M08"].update(
        lateral={"form": "matrices", "states": states, "inputs": ["delta_a"], "A": A,
                 "B": [[0.0], [0.3], [0.0], [0.0]], "source": "synthetic (test)"}))
    ev = evaluate_condition(path)
    assert ev.check("spiral").level is None and "not computable" in ev.check("spiral").note
    assert "spiral" in ev.not_computed and "spiral" in ev.headline
    assert "spiral" in str(ev).split("Level of the condition:")[1].splitlines()[0]


def test_headline_of_measurements_without_a_spiral():
    checks = evaluate_measurements(HQMeasurements(dr_zeta=0.2, dr_omega_n=1.0, roll_tau=1.0),
                                   "III", "B")
    assert "spiral" in headline(checks).split("not computed: ")[1].split(", ")


def test_lateral_only_file_gives_no_longitudinal_verdicts(tmp_path):
    path = _copy(tmp_path, B747, edit=lambda r: r["conditions"]["cruise_40kft_M08"].pop(
        "longitudinal"))
    ev = evaluate_condition(path)
    for rid in ("speed_stability", "phugoid", "short_period_damping", "short_period_cap"):
        c = ev.check(rid)
        assert c.level is None and c.applies and "no longitudinal data" in c.note, rid
        assert rid in ev.not_computed
    assert ev.level == 3  # from the lateral checks alone (the Dutch roll)


def test_phugoid_with_two_divergent_real_roots_is_judged_on_the_fastest(tmp_path):
    """B-747 longitudinal with X_u/m = +0.2 1/s (negative speed damping): the phugoid becomes
    two divergent real roots; 3.2.1.2 is judged on the time to double of the faster one,
    ln2/lambda_max, not on their mean."""
    plant = fcsdesign.longitudinal(fcsdesign.load_aircraft(B747))
    A = np.asarray(plant.A).copy()
    A[0, 0] = 0.2
    eig = np.linalg.eigvals(A)
    slow = sorted(e.real for e in eig if abs(e.imag) < 1e-9)
    assert len(slow) == 2 and min(slow) > 0
    cl = ct.ss(A, plant.B, plant.C, plant.D, states=list(plant.state_labels),
               inputs=list(plant.input_labels), outputs=list(plant.output_labels))
    assert fcsdesign.modes(cl).phugoid.eigenvalues  # identified as the phugoid
    ev = evaluate_condition(B747, closed_loop=cl)
    ph = ev.check("phugoid")
    assert ph.value == pytest.approx(math.log(2) / max(slow), rel=1e-9)
    assert ph.value < math.log(2) / np.mean(slow)  # the mean would be optimistic
    assert ph.level == 4  # T2 < 55 s


def test_divergent_roll_root_is_worse_than_level_3(b747):
    """Roll-rate feedback of the wrong sign (delta_a = +10 p): the roll root diverges (about
    +0.84 1/s); Table VII allows no divergent roll mode."""
    G = fcsdesign.lateral(b747)
    A = np.asarray(G.A) + 10.0 * np.outer(np.asarray(G.B)[:, 0], np.eye(4)[1])
    cl = ct.ss(A, G.B, G.C, G.D, states=list(G.state_labels), inputs=list(G.input_labels),
               outputs=list(G.output_labels))
    table = fcsdesign.modes(cl, open_loop=G)
    assert table.roll.eigenvalues[0].real > 0
    ev = evaluate_condition(b747, closed_loop=cl)
    r = ev.check("roll_mode")
    assert r.level == 4 and "divergent roll" in r.note
