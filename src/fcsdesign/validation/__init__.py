"""Nonlinear validation of a design: its controller flown around the JSBSim model and compared
with the linear closed loop (see :mod:`fcsdesign.validation.nonlinear`)."""

from fcsdesign.validation.compare import ComparisonRow, DemoRun, NonlinearComparison
from fcsdesign.validation.nonlinear import (
    DEFAULT_RATE_LIMITS,
    MAX_AMPLITUDES,
    nonlinear_validation,
)
from fcsdesign.validation.split import split_architecture

__all__ = [
    "DEFAULT_RATE_LIMITS",
    "MAX_AMPLITUDES",
    "ComparisonRow",
    "DemoRun",
    "NonlinearComparison",
    "nonlinear_validation",
    "split_architecture",
]
