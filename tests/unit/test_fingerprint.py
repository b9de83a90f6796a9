"""fcsdesign.fingerprint: equal content gives equal keys in any process; any change, a new key."""

from __future__ import annotations

import collections
import dataclasses
import enum
import functools
import os
import subprocess
import sys
from functools import partial

import numpy as np
import pytest

from fcsdesign.fingerprint import Unfingerprintable, fingerprint
from tests.conftest import ROOT


@dataclasses.dataclass(frozen=True)
class _Point:
    x: float
    tags: tuple[str, ...] = ()

    def scaled(self, k: float) -> float:
        return k * self.x


def _draw(*args, **kwargs):  # a module-level function: fingerprinted by its name
    return args, kwargs


def test_equal_content_equal_key_and_every_change_a_new_one():
    a = {"w": np.linspace(0.1, 10.0, 50), "p": _Point(1.0, ("a", "b")), "s": "x", "n": None}
    b = {"w": np.linspace(0.1, 10.0, 50), "p": _Point(1.0, ("a", "b")), "s": "x", "n": None}
    assert fingerprint(a) == fingerprint(b)
    w = a["w"].copy()
    w[17] = np.nextafter(w[17], 11.0)  # one ulp
    changed = [
        {**a, "w": w},
        {**a, "w": a["w"].astype(np.float32)},  # the same values, another dtype
        {**a, "w": a["w"].reshape(5, 10)},
        {**a, "p": _Point(1.0 + 1e-15, ("a", "b"))},
        {**a, "p": _Point(1.0, ("b", "a"))},
        {**a, "s": "y"},
        {**a, "n": 0},
        {"p": a["p"], "w": a["w"], "s": "x", "n": None},  # the same items in another order
    ]
    keys = {fingerprint(c) for c in changed}
    assert fingerprint(a) not in keys and len(keys) == len(changed)


def test_scalars_keep_their_type_and_sign():
    keys = [fingerprint(v) for v in (1, 1.0, True, "1", b"1", 0.0, -0.0, 1 + 0j, np.int64(1),
                                     np.float64(1.0), None, (1,), [1])]
    assert len(set(keys)) == len(keys)


def test_partial_calls_by_function_and_arguments():
    p = partial(_draw, np.arange(3.0), title="t")
    assert fingerprint(p) == fingerprint(partial(_draw, np.arange(3.0), title="t"))
    assert fingerprint(p) != fingerprint(partial(_draw, np.arange(3.0), title="u"))
    assert fingerprint(p) != fingerprint(partial(_Point, np.arange(3.0), title="t"))


def test_bound_methods_carry_their_object():
    """A method bound to an object (a C method such as str.format too) is that object's."""
    assert fingerprint("{:.1f} dB".format) != fingerprint("{:.3f} s".format)
    assert fingerprint(np.arange(3).mean) != fingerprint(np.ones(5).mean)
    assert fingerprint(_Point(1.0).scaled) != fingerprint(_Point(2.0).scaled)


class _Mode(enum.StrEnum):
    A = "a"


def test_lookalikes_of_other_types_get_other_keys():
    pair = collections.namedtuple("pair", "x y")
    assert fingerprint(_Mode.A) != fingerprint("a")
    assert fingerprint(pair(1, 2)) != fingerprint((1, 2))
    s1 = np.zeros(2, dtype=[("a", "f4"), ("b", "f4")])
    s2 = np.zeros(2, dtype=[("c", "f4"), ("d", "f4")])
    assert fingerprint(s1) != fingerprint(s2)


def _closure(k):
    def inner():
        return k
    return inner


@functools.wraps(_draw)
def _wrapped(*args, **kwargs):
    return _draw(*args, **kwargs)


@pytest.mark.parametrize("value", [
    lambda: 1, object(), {1: {2: [lambda: 1]}}, np.ma.masked_array([1.0, 2.0], [0, 1]),
    collections.defaultdict(list), _closure(1), _wrapped, np.sqrt, {frozenset({lambda: 1})}],
    ids=["lambda", "object", "nested lambda", "masked array", "defaultdict", "closure",
         "wrapper", "ufunc", "set of a lambda"])
def test_values_without_a_canonical_encoding_are_refused(value):
    with pytest.raises(Unfingerprintable):
        fingerprint(value)


def test_the_files_of_functions_and_classes_are_collected():
    sources: set[str] = set()
    fingerprint(partial(_draw, [_Point(1.0)], key=dataclasses.asdict), sources)
    assert sources == {__file__, dataclasses.__file__}


_CHILD = """
import numpy as np
from fcsdesign.analysis.frequency import bode
from fcsdesign.analysis.margins import margins
from fcsdesign.fingerprint import fingerprint
import control as ct
L = ct.tf([2.0, 1.0], [1.0, 1.4, 1.0, 0.0]) * ct.tf([1.0], [0.05, 1.0])
print(fingerprint(({"beta", "phi", "p", "r", "delta_a"}, bode(L), margins(L, "L"))))
"""


def test_the_same_analysis_gives_the_same_key_in_another_process():
    """String hashing is salted per process (PYTHONHASHSEED): a set of names, a Bode and the
    margins of one loop must still give one key, or the report cache would miss every run."""
    def key(seed: str) -> str:
        env = {**os.environ, "PYTHONHASHSEED": seed, "PYTHONPATH": str(ROOT / "src")}
        r = subprocess.run([sys.executable, "-c", _CHILD], env=env, capture_output=True,
                           text=True, check=True)
        return r.stdout.strip()

    a, b = key("1"), key("2")
    assert len(a) == 64 and a == b
