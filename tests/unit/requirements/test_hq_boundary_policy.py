"""The boundary policy (issue 13, item 6; docs/hq-json.md "Boundaries").

Inclusive bounds ("at least", a table's min/max) accept a value within 0.5 % of the bound;
strict bounds ("greater than": MIL-F-8785C Table VIII p.23, the spiral's time to double; the
Fig. 3 note "omega_n always greater than 0.6") do not. Every value within the band is flagged
``on_boundary`` with a note naming the bound and the judgement. Bounds typed from the research
note (Table VIII Category B: > 20 / > 8 / > 4 s; Table IV Category B Level 1: zeta >= 0.30).
"""

from __future__ import annotations

import pytest

from fcsdesign.requirements import mil_f_8785c as m
from tests.conftest import ROOT


@pytest.mark.parametrize(("t2", "level", "met"), [
    (20.0, 2, False),    # exactly on "> 20 s": not greater
    (19.95, 2, False),   # inside the 0.5 % band, below: the tolerance does not pass a strict bound
    (20.05, 1, True),    # inside the band, above: met, still flagged
    (7.99, 3, False), (8.02, 2, True),
])
def test_strict_spiral_bound_is_not_passed_by_the_tolerance(t2, level, met):
    r = m.check_spiral(t2, "B")
    assert r.level == level and r.on_boundary
    assert ("judged as met" in r.note) == met
    if not met:
        assert "strict bound" in r.note


def test_inclusive_bound_is_passed_within_the_band_and_flagged():
    r = m.check_short_period_damping(0.2995, "B")  # 0.17 % below ">= 0.30"
    assert r.level == 1 and r.on_boundary and "Level-1 bound >= 0.3: judged as met" in r.note
    far = m.check_short_period_damping(0.29, "B")  # 3.3 % below: outside the band
    assert far.level == 2 and not far.on_boundary


def test_figure_3_strict_floor():
    # Classes I, II-C, IV, Category C: Level 3 needs omega_n > 0.6 (strict); Level 2 >= 0.6
    r = m.check_short_period_frequency(0.599, "C", "IV")
    assert r.level == 2 and r.on_boundary  # the inclusive Level-2 floor accepts it
    r = m.check_short_period_frequency(0.5985, "C", "IV")
    assert r.level == 2 and "Level-2 bound >= 0.6: judged as met" in r.note


def test_policy_is_written_in_the_json_docs():
    text = (ROOT / "docs" / "hq-json.md").read_text()
    section = text.split("## Boundaries")[1].split("\n## ")[0]
    assert "0.5 %" in section and "strict" in section and "on_boundary" in section
