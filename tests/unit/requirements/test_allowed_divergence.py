"""The slow divergence a closed loop may keep (fcsdesign.requirements.margins.
allowed_divergence): a divergent spiral whose time to double meets MIL-F-8785C §3.3.1.3
Table VIII at Level 1 (Category A and C: 12 s; Category B: 20 s), no faster and no more such
roots than the bare airframe has."""

from __future__ import annotations

import math

import pytest

from fcsdesign.requirements.margins import allowed_divergence

LN2 = math.log(2.0)
DUTCH_ROLL = (-0.5 + 2.0j, -0.5 - 2.0j)


def test_a_slow_spiral_the_airframe_has_is_allowed():
    open_loop = (-8.4, *DUTCH_ROLL, LN2 / 105.0)
    closed = (-9.0, -7.5, -1.4 + 1.9j, -1.4 - 1.9j, -0.64, LN2 / 115.0)
    a = allowed_divergence(closed, open_loop, "B")
    assert a is not None
    assert a.t_double == pytest.approx(115.0) and a.t_double_min == 20.0  # Table VIII, Cat B
    assert a.margin == pytest.approx((115.0 - 20.0) / 20.0)
    assert "Table VIII" in str(a)


@pytest.mark.parametrize(("category", "t2", "allowed"),
                         [("A", 13.0, True), ("A", 11.0, False), ("C", 12.5, True),
                          ("B", 19.0, False), ("B", 21.0, True)])
def test_the_table_viii_level_1_boundary(category, t2, allowed):
    got = allowed_divergence((-1.0, LN2 / t2), (-1.0, 0.01), category)
    assert (got is not None) is allowed


def test_what_is_not_a_slow_spiral():
    op = (-1.0, 0.005)
    assert allowed_divergence((-1.0, -0.2), op, "B") is None  # stable: nothing to allow
    assert allowed_divergence((0.001 + 0.5j, 0.001 - 0.5j), op, "B") is None  # oscillatory
    assert allowed_divergence((0.004, 0.003), op, "B") is None  # more than the airframe has
    assert allowed_divergence((-1.0, 0.003), (-1.0, -0.005), "B") is None  # loop-made
