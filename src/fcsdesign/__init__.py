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

from fcsdesign import blocks
from fcsdesign.aircraft import Aircraft, Condition, load_aircraft
from fcsdesign.analysis.approximations import lateral_approximations, longitudinal_approximations
from fcsdesign.analysis.coupled_modes import CoupledModeTable, coupled_modes
from fcsdesign.analysis.frequency import bode, nichols, nyquist
from fcsdesign.analysis.loops import LoopSet, break_loop, loop_margins, multiloop_disk_margin
from fcsdesign.analysis.margins import LoopMargins, margins
from fcsdesign.analysis.modes import Mode, ModeTable, modes
from fcsdesign.analysis.rootlocus import RootLocus, root_locus
from fcsdesign.analysis.routh import RouthResult, routh
from fcsdesign.analysis.time import StepMetrics, forced, impulse, initial, step_metrics
from fcsdesign.analysis.time import step as step_response
from fcsdesign.analysis.transfer import TransferFunction, transfer_function
from fcsdesign.errors import DataError, DesignError, FcsError, RequirementError
from fcsdesign.plant import lateral, longitudinal
from fcsdesign.plant.coupled import coupled
from fcsdesign.requirements import HQEvaluation, LOESFit, evaluate_condition, fit_loes
from fcsdesign.version import __version__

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
