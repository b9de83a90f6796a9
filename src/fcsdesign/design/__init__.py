"""Designs: the object a design script returns, its requirements and its evaluation."""

from fcsdesign.design.evaluate import ClosedLoop, DemoResult, DesignResult, evaluate
from fcsdesign.design.model import Demonstration, Design
from fcsdesign.design.script import DEFAULT_AIRCRAFT, resolve_aircraft
from fcsdesign.design.specs import FlyingQualitiesSpec, MarginSpec, PoleSpec, ResponseSpec
from fcsdesign.requirements.core import CheckResult, Requirement

__all__ = [
    "DEFAULT_AIRCRAFT",
    "CheckResult",
    "ClosedLoop",
    "DemoResult",
    "Demonstration",
    "Design",
    "DesignResult",
    "FlyingQualitiesSpec",
    "MarginSpec",
    "PoleSpec",
    "Requirement",
    "ResponseSpec",
    "evaluate",
    "resolve_aircraft",
]
