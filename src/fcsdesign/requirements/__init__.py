"""Flying-qualities and stability-margin requirements: MIL-F-8785C and MIL-F-9490D."""

from fcsdesign.requirements.core import (
    CheckResult,
    Interval,
    LevelResult,
    Requirement,
    attained_level,
    worst_level,
)
from fcsdesign.requirements.elos import LOESFit, fit_loes
from fcsdesign.requirements.evaluate import HQEvaluation, evaluate_condition, hq_report
from fcsdesign.requirements.margins import MarginCheck, check_loop_breaks, check_margins
from fcsdesign.requirements.mil_f_8785c import HQMeasurements, evaluate_measurements

__all__ = [
    "CheckResult",
    "HQEvaluation",
    "HQMeasurements",
    "Interval",
    "LOESFit",
    "LevelResult",
    "MarginCheck",
    "Requirement",
    "attained_level",
    "check_loop_breaks",
    "check_margins",
    "evaluate_condition",
    "evaluate_measurements",
    "fit_loes",
    "hq_report",
    "worst_level",
]
