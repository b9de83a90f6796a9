"""fcsdesign — an open flight-control design workbench.

Public API (stable names; see ``docs/`` and the README):

* :func:`load_aircraft` — an aircraft data file (YAML) → :class:`Aircraft`;
* :func:`longitudinal`, :func:`lateral` — named python-control ``StateSpace`` plants;
  :func:`coupled` — the 9-state [u v w p q r φ θ ψ] plant, :func:`coupled_modes` its modes;
* :mod:`fcsdesign.statics` — static stability, trim and steady manoeuvres;
* :func:`modes` — eigen-analysis with the classical modes identified → :class:`ModeTable`;
* :func:`transfer_function`, :func:`routh` and the classical mode approximations;
* :func:`margins` (every crossover, disk margins, two independent stability verdicts),
  :func:`loop_margins` / :func:`break_loop` (loop-at-a-time), :func:`root_locus`,
  :func:`bode`, :func:`nyquist`, :func:`nichols`, :func:`step_response`,
  :func:`step_metrics`;
* :func:`evaluate_condition` — MIL-F-8785C compliance of a condition or a closed loop,
  :func:`fit_loes` — equivalent low-order systems;
* the control blocks (:mod:`fcsdesign.blocks`) and Dryden turbulence
  (:mod:`fcsdesign.analysis.turbulence`).
"""

from importlib import import_module
from typing import TYPE_CHECKING, Any

from fcsdesign.errors import DataError, DesignError, FcsError, RequirementError
from fcsdesign.version import __version__

#: Public name -> (module, attribute). Imported on first use (PEP 562), so that a light
#: command (``fcsdesign modes``) does not pay for python-control and matplotlib.
_LAZY = {
    "blocks": ("fcsdesign.blocks", None),
    "Aircraft": ("fcsdesign.aircraft", "Aircraft"),
    "Condition": ("fcsdesign.aircraft", "Condition"),
    "load_aircraft": ("fcsdesign.aircraft", "load_aircraft"),
    "lateral_approximations": ("fcsdesign.analysis.approximations", "lateral_approximations"),
    "longitudinal_approximations": ("fcsdesign.analysis.approximations",
                                    "longitudinal_approximations"),
    "CoupledModeTable": ("fcsdesign.analysis.coupled_modes", "CoupledModeTable"),
    "coupled_modes": ("fcsdesign.analysis.coupled_modes", "coupled_modes"),
    "bode": ("fcsdesign.analysis.frequency", "bode"),
    "nichols": ("fcsdesign.analysis.frequency", "nichols"),
    "nyquist": ("fcsdesign.analysis.frequency", "nyquist"),
    "LoopSet": ("fcsdesign.analysis.loops", "LoopSet"),
    "break_loop": ("fcsdesign.analysis.loops", "break_loop"),
    "loop_margins": ("fcsdesign.analysis.loops", "loop_margins"),
    "multiloop_disk_margin": ("fcsdesign.analysis.loops", "multiloop_disk_margin"),
    "LoopMargins": ("fcsdesign.analysis.margins", "LoopMargins"),
    "margins": ("fcsdesign.analysis.margins", "margins"),
    "Mode": ("fcsdesign.analysis.modes", "Mode"),
    "ModeTable": ("fcsdesign.analysis.modes", "ModeTable"),
    "modes": ("fcsdesign.analysis.modes", "modes"),
    "RootLocus": ("fcsdesign.analysis.rootlocus", "RootLocus"),
    "root_locus": ("fcsdesign.analysis.rootlocus", "root_locus"),
    "RouthResult": ("fcsdesign.analysis.routh", "RouthResult"),
    "routh": ("fcsdesign.analysis.routh", "routh"),
    "StepMetrics": ("fcsdesign.analysis.time", "StepMetrics"),
    "forced": ("fcsdesign.analysis.time", "forced"),
    "impulse": ("fcsdesign.analysis.time", "impulse"),
    "initial": ("fcsdesign.analysis.time", "initial"),
    "step_metrics": ("fcsdesign.analysis.time", "step_metrics"),
    "step_response": ("fcsdesign.analysis.time", "step"),
    "TransferFunction": ("fcsdesign.analysis.transfer", "TransferFunction"),
    "transfer_function": ("fcsdesign.analysis.transfer", "transfer_function"),
    "lateral": ("fcsdesign.plant", "lateral"),
    "longitudinal": ("fcsdesign.plant", "longitudinal"),
    "coupled": ("fcsdesign.plant.coupled", "coupled"),
    "HQEvaluation": ("fcsdesign.requirements", "HQEvaluation"),
    "LOESFit": ("fcsdesign.requirements", "LOESFit"),
    "evaluate_condition": ("fcsdesign.requirements", "evaluate_condition"),
    "fit_loes": ("fcsdesign.requirements", "fit_loes"),
}


def __getattr__(name: str) -> Any:
    if name not in _LAZY:
        raise AttributeError(f"module 'fcsdesign' has no attribute {name!r}")
    module, attr = _LAZY[name]
    value = import_module(module) if attr is None else getattr(import_module(module), attr)
    globals()[name] = value
    return value


def __dir__() -> list[str]:
    return sorted(set(globals()) | set(_LAZY))


if TYPE_CHECKING:  # the names for type checkers and IDEs
    from fcsdesign import blocks  # noqa: F401
    from fcsdesign.aircraft import Aircraft, Condition, load_aircraft  # noqa: F401
    from fcsdesign.analysis.approximations import (  # noqa: F401
        lateral_approximations,
        longitudinal_approximations,
    )
    from fcsdesign.analysis.coupled_modes import CoupledModeTable, coupled_modes  # noqa: F401
    from fcsdesign.analysis.frequency import bode, nichols, nyquist  # noqa: F401
    from fcsdesign.analysis.loops import (  # noqa: F401
        LoopSet,
        break_loop,
        loop_margins,
        multiloop_disk_margin,
    )
    from fcsdesign.analysis.margins import LoopMargins, margins  # noqa: F401
    from fcsdesign.analysis.modes import Mode, ModeTable, modes  # noqa: F401
    from fcsdesign.analysis.rootlocus import RootLocus, root_locus  # noqa: F401
    from fcsdesign.analysis.routh import RouthResult, routh  # noqa: F401
    from fcsdesign.analysis.time import (  # noqa: F401
        StepMetrics,
        forced,
        impulse,
        initial,
        step_metrics,
    )
    from fcsdesign.analysis.time import step as step_response  # noqa: F401
    from fcsdesign.analysis.transfer import TransferFunction, transfer_function  # noqa: F401
    from fcsdesign.plant import lateral, longitudinal  # noqa: F401
    from fcsdesign.plant.coupled import coupled  # noqa: F401
    from fcsdesign.requirements import (  # noqa: F401
        HQEvaluation,
        LOESFit,
        evaluate_condition,
        fit_loes,
    )

__all__ = [
    "Aircraft",
    "HQEvaluation",
    "LOESFit",
    "LoopMargins",
    "LoopSet",
    "RootLocus",
    "StepMetrics",
    "Condition",
    "CoupledModeTable",
    "DataError",
    "DesignError",
    "FcsError",
    "Mode",
    "ModeTable",
    "RequirementError",
    "RouthResult",
    "TransferFunction",
    "__version__",
    "blocks",
    "bode",
    "break_loop",
    "coupled",
    "coupled_modes",
    "evaluate_condition",
    "fit_loes",
    "forced",
    "impulse",
    "initial",
    "lateral",
    "lateral_approximations",
    "load_aircraft",
    "longitudinal",
    "longitudinal_approximations",
    "loop_margins",
    "margins",
    "modes",
    "multiloop_disk_margin",
    "nichols",
    "nyquist",
    "root_locus",
    "routh",
    "step_metrics",
    "step_response",
    "transfer_function",
]
