"""Property (issue 13, item 8): a shipped data file with one number changed, as a careless
user or a broken export would, either loads and evaluates, or fails with an fcsdesign error
that names the file; never an OverflowError, ZeroDivisionError, LinAlgError or a message that
names no file.

Each example mutates one numeric value of one of ``aircraft_data/*.yaml`` to 1e300, 1e-300,
its negative, NaN, zero or a factor of it, then loads the file, builds both plants, runs
:func:`fcsdesign.modes` on them and :func:`fcsdesign.evaluate_condition` on every condition.
"""

from __future__ import annotations

import copy
import math
from functools import cache

import pytest
import yaml
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

import fcsdesign
from fcsdesign.errors import FcsError
from tests.conftest import DATA

FILES = sorted(DATA.glob("*.yaml"))


def _leaves(d, path=()):
    if isinstance(d, dict):
        for k, v in d.items():
            yield from _leaves(v, (*path, k))
    elif isinstance(d, list):
        for i, v in enumerate(d):
            yield from _leaves(v, (*path, i))
    elif isinstance(d, (int, float)) and not isinstance(d, bool):
        yield path, float(d)


@cache
def _raw(name: str):
    import fcsdesign.aircraft.loader as loader

    raw = yaml.load((DATA / name).read_bytes(), Loader=loader._Loader)
    return raw, tuple(_leaves(raw))


def _replacement(value: float, kind: str) -> float:
    return {"huge": 1e300, "tiny": 1e-300, "negative": -value, "nan": math.nan, "zero": 0.0,
            "x10": 10.0 * value, "x1e-3": 1e-3 * value, "minus_huge": -1e300}[kind]


@settings(max_examples=40, deadline=None, derandomize=True,
          suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(data=st.data())
def test_one_mutated_value_loads_or_fails_with_an_error_naming_the_file(tmp_path, data):
    name = data.draw(st.sampled_from([f.name for f in FILES]), label="file")
    raw, leaves = _raw(name)
    where, value = data.draw(st.sampled_from(leaves), label="value")
    kind = data.draw(st.sampled_from(["huge", "tiny", "negative", "nan", "zero", "x10",
                                      "x1e-3", "minus_huge"]), label="replacement")
    mutated = copy.deepcopy(raw)
    d = mutated
    for k in where[:-1]:
        d = d[k]
    d[where[-1]] = _replacement(value, kind)
    path = tmp_path / name
    path.write_text(yaml.safe_dump(mutated))
    try:
        ac = fcsdesign.load_aircraft(path)
        for cname, cond in ac.conditions.items():
            for axis, build in (("longitudinal", fcsdesign.longitudinal),
                                ("lateral", fcsdesign.lateral)):
                if cond.has(axis):
                    fcsdesign.modes(build(ac, cname))
            fcsdesign.evaluate_condition(ac, cname)
    except FcsError as exc:
        assert str(path) in str(exc), (where, kind, str(exc))
    except Exception as exc:  # noqa: BLE001 - the property: nothing else reaches the caller
        pytest.fail(f"{name} {where} -> {kind}: {type(exc).__name__}: {exc}")
