"""Evaluate a :class:`~fcsdesign.design.model.Design` against its requirements.

:class:`ClosedLoop` is the evaluation context: the closed loop of the design's architecture
and everything computed from it — the broken loop at every loop-break point and its margins
(:mod:`fcsdesign.analysis.loops`), the demonstrations, the open- and closed-loop modes and
flying-qualities evaluations — each computed on first use and then shared by every
requirement, the report and the figures. :func:`evaluate` asks each requirement for its
rows (``requirement.checks(design, closed_loop)``, the one protocol) and returns a
:class:`DesignResult`. An unstable loop is reported as such, never as a crash or a NaN.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass, field
from functools import cached_property
from typing import Any

import control as ct
import numpy as np

from fcsdesign import display, plotters
from fcsdesign.analysis.batch.diagram import CompiledDiagram
from fcsdesign.analysis.loops import LoopSet, break_loop, multiloop_disk_margin
from fcsdesign.analysis.margins import LoopMargins, margins
from fcsdesign.analysis.modes import ModeTable, modes
from fcsdesign.analysis.time import StepMetrics, TimeResponse, responses, step_metrics
from fcsdesign.conventions import airframe_axis, airframe_states
from fcsdesign.design.model import Demonstration, Design
from fcsdesign.errors import DesignError, RequirementError
from fcsdesign.jsonnum import json_number
from fcsdesign.requirements import HQEvaluation, evaluate_condition
from fcsdesign.requirements.core import CheckResult, fmt_value
from fcsdesign.requirements.elos import LOESFit, determinacy, fit_loes
from fcsdesign.requirements.margins import AllowedDivergence, allowed_divergence
from fcsdesign.requirements.measurements import constant_speed


@dataclass(frozen=True)
class DemoResult:
    """One demonstration output: its response and metrics (None for a free response)."""

    demonstration: Demonstration
    output: str
    response: TimeResponse
    metrics: StepMetrics | None


def state_index(sys: Any, name: str) -> int:
    """Index of state ``name`` in ``sys`` (an airframe state found by
    :func:`fcsdesign.conventions.airframe_states`, or the one state named or suffixed so)."""
    labels = list(sys.state_labels)
    ix = airframe_states(labels)
    if name in ix:
        return ix[name]
    hits = [i for i, s in enumerate(labels) if s == name or s.endswith("_" + name)]
    if len(hits) != 1:
        raise DesignError(f"initial condition on {name!r}: expected one state of that name "
                          f"among {labels}")
    return hits[0]


def simulate(sys: ct.StateSpace, demo: Demonstration) -> tuple[DemoResult, ...]:
    """The responses of ``demo`` on the closed loop ``sys``: scaled steps with their metrics
    (5 % band), or free responses from ``demo.x0`` (the state trajectory computed once for
    all outputs, :func:`fcsdesign.analysis.time.responses`)."""
    if demo.x0:
        x0 = np.zeros(sys.nstates)
        for name, value in demo.x0.items():
            x0[state_index(sys, name)] = value
        rs = responses(sys, 0, demo.outputs, T=demo.times, x0=x0)
        return tuple(DemoResult(demo, o, r, None) for o, r in zip(demo.outputs, rs,
                                                                  strict=True))
    rs = responses(sys, demo.input, demo.outputs, T=demo.times, amplitude=demo.amplitude)
    return tuple(DemoResult(demo, o, r, step_metrics(r, band=0.05))
                 for o, r in zip(demo.outputs, rs, strict=True))


class ClosedLoop:
    """The evaluation context of one design (see the module docstring).

    Attributes are computed once, on first use: a requirement that needs only the poles
    costs no loop break, and the report reuses what the requirements computed.
    """

    def __init__(self, design: Design) -> None:
        self.design = design

    @cached_property
    def sys(self) -> ct.StateSpace:
        """The closed loop from the architecture's external inputs to its outputs."""
        return self.design.architecture.closed_loop

    @cached_property
    def poles(self) -> np.ndarray:
        """Closed-loop eigenvalues [1/s]."""
        A = np.asarray(self.sys.A, float)
        return np.linalg.eigvals(A) if A.size else np.zeros(0, complex)

    @cached_property
    def diagram(self) -> CompiledDiagram | None:
        """The architecture compiled once (:class:`~fcsdesign.analysis.batch.CompiledDiagram`),
        or None when it cannot be (then every loop is broken by ``control.interconnect``)."""
        try:
            return CompiledDiagram.from_architecture(self.design.architecture)
        except DesignError:
            return None

    @cached_property
    def allowed_divergence(self) -> AllowedDivergence | None:
        """The slow divergence of the bare airframe the closed loop keeps and MIL-F-8785C
        allows (a divergent spiral with a long enough time to double,
        :func:`fcsdesign.requirements.margins.allowed_divergence`), or None."""
        d = self.design
        return allowed_divergence(self.poles, np.linalg.eigvals(np.asarray(d.plant.A, float)),
                                  d.plant.category)

    @cached_property
    def loop_transfers(self) -> Mapping[str, ct.StateSpace]:
        """The loop transfer L at each loop-break point, all other loops closed, in the
        :func:`fcsdesign.analysis.loops.break_loop` convention: from the compiled diagram
        (:meth:`CompiledDiagram.loop`, the same realisation without an ``interconnect`` per
        break), else from ``break_loop``."""
        arch = self.design.architecture
        return {b.signal: self._broken(b.signal) for b in arch.loop_breaks}

    def _broken(self, signal: str) -> ct.StateSpace:
        arch, d = self.design.architecture, self.diagram
        if d is not None:
            try:
                return d.loop(signal, arch.blocks[0]).system(0)
            except DesignError:
                pass  # e.g. an ill-posed loop: break_loop says why
        return break_loop(list(arch.blocks), signal)

    def loop_transfer(self, signal: str) -> ct.StateSpace:
        """L at ``signal``: a declared loop break (shared), or broken here."""
        if signal in self.loop_transfers:
            return self.loop_transfers[signal]
        return break_loop(list(self.design.architecture.blocks), signal)

    @cached_property
    def loop_margins(self) -> Mapping[str, LoopMargins]:
        """Loop-at-a-time margins at every break (:func:`fcsdesign.analysis.margins.margins`
        of each :attr:`loop_transfers` entry), by signal."""
        return {s: margins(L, name=s) for s, L in self.loop_transfers.items()}

    @cached_property
    def loops(self) -> LoopSet | None:
        """Loop-at-a-time margins at every break, and the simultaneous (MIMO) disk margin
        over the actuator-command breaks only (``*_cmd``): mixing input- and output-side
        breaks of the same loop would put two perturbations in series and understate it."""
        if not self.loop_transfers:
            return None
        single = tuple(self.loop_margins.values())
        inputs = [s for s in self.loop_transfers if s.endswith("_cmd")]
        ml = (multiloop_disk_margin(list(self.design.architecture.blocks), inputs)
              if len(inputs) > 1 else None)
        return LoopSet(single, ml)

    @cached_property
    def demonstrations(self) -> tuple[DemoResult, ...]:
        """Every demonstration of the design, simulated on the closed loop."""
        return tuple(r for demo in self.design.demonstrations for r in simulate(self.sys, demo))

    def demo(self, name: str, output: str) -> DemoResult:
        """One demonstration output."""
        for d in self.demonstrations:
            if d.demonstration.name == name and d.output == output:
                return d
        raise DesignError(f"requirement on {name}/{output}: no such demonstration output")

    @cached_property
    def modes(self) -> ModeTable:
        """Closed-loop modes."""
        return modes(self.sys)

    @cached_property
    def open_loop_modes(self) -> ModeTable:
        """Modes of the bare airframe (the design's plant)."""
        return modes(self.design.plant)

    @cached_property
    def flying_qualities(self) -> HQEvaluation:
        """MIL-F-8785C evaluation of the augmented airplane (the other axis open loop).

        MIL-F-8785C judges the piloted airplane (§1.1), so an ``autopilot`` design has none (a
        RequirementError says so; it is judged by its own requirements). A ``CAS`` design is
        judged on equivalent low-order systems matched to its pilot input (§3.1.12); a
        ``SAS``, whose classical modes stay distinct, on its modes."""
        d = self.design
        if d.kind == "autopilot":
            raise RequirementError(
                f"{d.name} is an autopilot mode: MIL-F-8785C judges the piloted airplane "
                "(§1.1), not an autopilot's response to its command; it is judged by its own "
                "requirements")
        equivalent = d.kind == "CAS"
        return evaluate_condition(d.aircraft, d.condition, closed_loop=self.sys,
                                  equivalent=equivalent,
                                  pitch_input=d.pilot_input if equivalent else None)

    @cached_property
    def equivalent_systems(self) -> tuple[tuple[LOESFit, tuple[str, ...]], ...]:
        """The equivalent low-order systems (MIL-F-8785C §3.1.12) matched to the pilot input
        of a SAS or CAS design, each with the warnings of
        :func:`fcsdesign.requirements.elos.determinacy` (a poorly determined parameter is no
        sound basis for a Level). Empty for an autopilot or without a pilot input."""
        d = self.design
        if d.kind == "autopilot" or d.pilot_input is None:
            return ()
        axis = airframe_axis(self.sys)
        if axis == "longitudinal" and "q" in self.sys.output_labels:
            target, form, out = constant_speed(self.sys), "pitch", "q"
        elif axis == "lateral" and "phi" in self.sys.output_labels:
            target, form, out = self.sys, "lateral", "phi"
        else:
            return ()
        fit = fit_loes(target, form, input=d.pilot_input, output=out)
        return ((fit, determinacy(target, fit, input=d.pilot_input, output=out)),)

    @cached_property
    def open_loop_flying_qualities(self) -> HQEvaluation:
        """MIL-F-8785C evaluation of the bare airframe at the design's condition."""
        d = self.design
        return evaluate_condition(d.aircraft, d.condition)


@dataclass(frozen=True)
class DesignResult:
    """Everything evaluated for one design: the requirement rows and the shared context
    (margins, demonstrations, modes, flying qualities) the report displays."""

    design: Design
    checks: tuple[CheckResult, ...]
    closed_loop: ClosedLoop = field(compare=False, repr=False)

    @property
    def passed(self) -> bool:
        """True when every requirement passed."""
        return all(c.passed for c in self.checks)

    @property
    def failures(self) -> tuple[CheckResult, ...]:
        """The requirements that failed."""
        return tuple(c for c in self.checks if not c.passed)

    @property
    def margins(self) -> LoopSet | None:
        """Margins at every loop break (None: the architecture declares none)."""
        return self.closed_loop.loops

    @property
    def demonstrations(self) -> tuple[DemoResult, ...]:
        return self.closed_loop.demonstrations

    @property
    def closed_loop_modes(self) -> ModeTable:
        return self.closed_loop.modes

    @property
    def open_loop_modes(self) -> ModeTable:
        return self.closed_loop.open_loop_modes

    @property
    def flying_qualities(self) -> HQEvaluation:
        """The closed-loop (augmented airplane) MIL-F-8785C evaluation."""
        return self.closed_loop.flying_qualities

    @property
    def open_loop_flying_qualities(self) -> HQEvaluation:
        """The bare airframe's MIL-F-8785C evaluation."""
        return self.closed_loop.open_loop_flying_qualities

    def demo(self, name: str, output: str) -> DemoResult:
        """The result of one demonstration output."""
        try:
            return self.closed_loop.demo(name, output)
        except DesignError:
            raise DesignError(f"{self.design.name}: no demonstration {name!r} output "
                              f"{output!r}") from None

    def margin_rows(self) -> list[dict]:
        """``[{loop, gm_db, pm_deg, disk_alpha}]``: GM both ways and |PM| (floats, inf kept)."""
        rows = []
        for m in self.margins.loops if self.margins else ():
            rows.append({"loop": m.name, "gm_db": _finite_or_inf(m.gm_min_db),
                         "pm_deg": _finite_or_inf(m.pm_abs_deg),
                         "disk_alpha": _finite_or_inf(m.disk.alpha)})
        return rows

    def to_dict(self) -> dict:
        """The ``fcsdesign check --json`` entry of this design (numbers: docs/cli.md)."""
        return {"design": self.design.name, "passed": self.passed,
                "failures": [c.to_dict() for c in self.failures],
                "margins": [{k: v if k == "loop" else json_number(v) for k, v in r.items()}
                            for r in self.margin_rows()]}

    def summary(self) -> str:
        """A readable multi-line summary: gains, margins and every check."""
        d = self.design
        lines = [f"{d.title} — {d.aircraft.name}, condition {d.condition}",
                 f"method: {d.method}",
                 "gains: " + ", ".join(f"{k} = {v:.4g}" for k, v in d.gains.items())]
        if getattr(d.architecture, "description", ""):  # the structure and its signs
            lines.insert(2, f"architecture: {d.architecture.description}")
        for r in self.margin_rows():
            lines.append(f"loop {r['loop']}: GM {fmt_value(r['gm_db'], 'dB')}, PM "
                         f"{fmt_value(r['pm_deg'], 'deg')}, disk alpha "
                         f"{fmt_value(r['disk_alpha'], '')}")
        for c in self.checks:
            lines.append(f"[{'PASS' if c.passed else 'FAIL'}] {c.message}")
        lines += [f"note: {n}" for n in d.notes]
        lines.append("RESULT: " + ("all requirements met" if self.passed else
                                   f"{len(self.failures)} requirement(s) failed"))
        return "\n".join(lines)

    def __str__(self) -> str:  # print(result): the summary, not the dataclass repr
        return self.summary()

    def _repr_html_(self) -> str:  # Jupyter's rich display (fcsdesign.display)
        return display.design_result_html(self)

    def plot(self, *args: Any, **kwargs: Any) -> Any:
        """This result's figure, drawn by the plotting layer (:func:`fcsdesign.plotters.plot`).

        Parameters
        ----------
        *args, **kwargs
            Passed to :func:`fcsdesign.plotting.results.plot_design` (``name=`` one figure).

        Returns
        -------
        matplotlib.figure.Figure or list of DesignFigure
            The named figure, or every figure of the design with its caption.
        """
        return plotters.plot(self, *args, **kwargs)


def _finite_or_inf(x: float | None) -> float | None:
    """None for a missing or NaN value; a float (±inf kept) otherwise."""
    if x is None or math.isnan(x):
        return None
    return float(x)


def evaluate(design: Design, requirements: tuple[Any, ...] | None = None) -> DesignResult:
    """Every requirement of ``design`` (or the given ``requirements``) on one shared
    :class:`ClosedLoop` context."""
    cl = ClosedLoop(design)
    rows: list[CheckResult] = []
    for req in design.requirements if requirements is None else requirements:
        fn = getattr(req, "checks", None)
        if not callable(fn):
            raise DesignError(f"{design.name}: requirement {req!r} has no checks(design, "
                              "closed_loop) method (fcsdesign.requirements.Requirement)")
        rows += list(fn(design, cl))
    return DesignResult(design, tuple(rows), cl)
