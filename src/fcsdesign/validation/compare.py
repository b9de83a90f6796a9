"""Linear against nonlinear: the results of a design flown in JSBSim and linearly.

Each demonstration output is compared by its peak, 5 % settling time and steady state (the
value at the end of the window), measured the same way for both runs (:func:`measure`).
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from fcsdesign.analysis.time import StepMetrics, TimeResponse, step_metrics
from fcsdesign.errors import DesignError
from fcsdesign.units import DEG

_ANGULAR = {"theta", "q", "phi", "p", "r", "psi", "alpha", "beta", "gamma", "delta_e",
            "delta_a", "delta_r"}


@dataclass(frozen=True)
class ComparisonRow:
    """One output of one demonstration: linear vs nonlinear (SI, rad)."""

    demonstration: str
    output: str
    peak_linear: float
    peak_nonlinear: float
    settling_linear: float | None  # s, 5 % band; None if not settled in the window
    settling_nonlinear: float | None
    steady_linear: float  # value at the end of the window
    steady_nonlinear: float
    max_difference: float  # max |y_nl - y_lin| over the window

    @property
    def peak_difference(self) -> float:
        return self.peak_nonlinear - self.peak_linear

    @property
    def steady_difference(self) -> float:
        return self.steady_nonlinear - self.steady_linear

    @property
    def settling_difference(self) -> float | None:
        if self.settling_linear is None or self.settling_nonlinear is None:
            return None
        return self.settling_nonlinear - self.settling_linear

    def to_dict(self) -> dict[str, Any]:
        return {"demonstration": self.demonstration, "output": self.output,
                "peak_linear": self.peak_linear, "peak_nonlinear": self.peak_nonlinear,
                "peak_difference": self.peak_difference,
                "settling_linear_s": self.settling_linear,
                "settling_nonlinear_s": self.settling_nonlinear,
                "settling_difference_s": self.settling_difference,
                "steady_linear": self.steady_linear, "steady_nonlinear": self.steady_nonlinear,
                "steady_difference": self.steady_difference,
                "max_difference": self.max_difference}


@dataclass(frozen=True)
class DemoRun:
    """Time histories of one demonstration flown linearly and in JSBSim (SI, rad)."""

    name: str
    description: str
    input: str
    amplitude: float  # flown (after scaling)
    design_amplitude: float
    t: np.ndarray = field(repr=False)
    linear: Mapping[str, np.ndarray] = field(repr=False)
    nonlinear: Mapping[str, np.ndarray] = field(repr=False)
    x0: Mapping[str, float] = field(default_factory=dict)  # an initial-condition run

    @property
    def scaled(self) -> bool:
        return not self.x0 and self.amplitude != self.design_amplitude


@dataclass(frozen=True)
class NonlinearComparison:
    """A design flown in JSBSim and linearly through its demonstrations."""

    design: str
    aircraft: str
    model: str
    jsbsim_version: str
    dt: float  # s, JSBSim and controller step
    runs: tuple[DemoRun, ...]
    rows: tuple[ComparisonRow, ...]
    notes: tuple[str, ...] = ()

    def row(self, demonstration: str, output: str) -> ComparisonRow:
        for r in self.rows:
            if r.demonstration == demonstration and r.output == output:
                return r
        raise DesignError(f"nonlinear comparison: no row ({demonstration!r}, {output!r}); rows "
                          f"are {[(r.demonstration, r.output) for r in self.rows]}")

    def run(self, name: str) -> DemoRun:
        for r in self.runs:
            if r.name == name:
                return r
        raise DesignError(f"nonlinear comparison: no demonstration {name!r}; expected one of "
                          f"{[r.name for r in self.runs]}")

    def table(self) -> str:
        def f(x: float | None, out: str, fmt: str = "9.3f") -> str:
            if x is None:
                return f"{'n/a':>9}"
            return format(x / DEG if _base(out) in _ANGULAR else x, fmt)

        head = (f"{'demonstration':<16} {'output':<18} {'peak lin':>9} {'peak JSB':>9} "
                f"{'d peak':>9} {'ts lin':>7} {'ts JSB':>7} {'ss lin':>9} {'ss JSB':>9} "
                f"{'d ss':>9} {'max |d|':>9}")
        lines = [head, "-" * len(head)]
        for r in self.rows:
            b = _base(r.output)
            unit = " (deg/s)" if b in ("q", "p", "r") else (" (deg)" if b in _ANGULAR else "")
            ts = ["    n/a" if x is None else f"{x:7.2f}"
                  for x in (r.settling_linear, r.settling_nonlinear)]
            lines.append(
                f"{r.demonstration:<16} {(r.output + unit):<18} {f(r.peak_linear, r.output)} "
                f"{f(r.peak_nonlinear, r.output)} {f(r.peak_difference, r.output)} {ts[0]} "
                f"{ts[1]} {f(r.steady_linear, r.output)} {f(r.steady_nonlinear, r.output)} "
                f"{f(r.steady_difference, r.output)} {f(r.max_difference, r.output)}")
        return "\n".join(lines)

    def to_dict(self) -> dict[str, Any]:
        return {"design": self.design, "aircraft": self.aircraft, "model": self.model,
                "jsbsim_version": self.jsbsim_version, "dt_s": self.dt,
                "demonstrations": [{"name": r.name, "input": r.input, "amplitude": r.amplitude,
                                    "design_amplitude": r.design_amplitude,
                                    "x0": {k: float(v) for k, v in r.x0.items()},
                                    "scaled": r.scaled} for r in self.runs],
                "rows": [r.to_dict() for r in self.rows], "notes": list(self.notes)}

    def __str__(self) -> str:
        head = (f"Nonlinear validation of {self.design!r} on {self.aircraft} in JSBSim "
                f"{self.jsbsim_version} model {self.model!r} (dt {self.dt:.4g} s); angles in "
                "deg, times in s, ts = 5 % settling, ss = value at the end of the window")
        return "\n".join([head, self.table(), *(f"note: {n}" for n in self.notes)])


def measure(t: np.ndarray, y: np.ndarray, name: str) -> tuple[float, float | None, float]:
    """(peak, 5 % settling time, steady state) of a response, the same way for both runs.

    Peak: the signed value of largest magnitude.  Steady state: the value at the end of the
    window.  Settling: the last exit from the band 5 % of |steady state| around it
    (:func:`fcsdesign.analysis.time.step_metrics`), None when not settled in the window or
    when the output returns to zero (|steady state| < 5 % of |peak|, e.g. a rate).
    """
    i = int(np.argmax(np.abs(y)))
    peak, end = float(y[i]), float(y[-1])
    ts = None
    if abs(end) >= 0.05 * abs(peak) and abs(end) > 0.0:
        m: StepMetrics = step_metrics(
            TimeResponse(t, y, np.zeros_like(y), "demo", name, "step"), band=0.05)
        ts = m.settling_time
    return peak, ts, end


def _base(signal: str) -> str:
    """The physical quantity of a signal name (``delta_e_cmd`` -> ``delta_e``)."""
    for suffix in ("_cmd", "_meas", "_fb"):
        signal = signal.removesuffix(suffix)
    return signal


def show(x: float, signal: str) -> str:
    return f"{x / DEG:.3g} deg" if _base(signal) in _ANGULAR else f"{x:.3g}"
