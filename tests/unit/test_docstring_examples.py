"""The ``Examples`` of the public docstrings run and print what they claim (doctest)."""

from __future__ import annotations

import doctest
import importlib

import pytest

MODULES = ("fcsdesign.aircraft.model", "fcsdesign.analysis.modes", "fcsdesign.analysis.margins",
           "fcsdesign.analysis.time", "fcsdesign.analysis.routh", "fcsdesign.analysis.transfer",
           "fcsdesign.plant.longitudinal", "fcsdesign.requirements.evaluate")


@pytest.mark.parametrize("name", MODULES)
def test_docstring_examples(name):
    result = doctest.testmod(importlib.import_module(name), optionflags=doctest.ELLIPSIS)
    assert result.attempted > 0, f"{name}: no example found"
    assert result.failed == 0, f"{name}: {result.failed} example(s) failed"
