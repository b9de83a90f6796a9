"""What a sweep evaluates: the design, its points (conditions x samples), the gains at each
condition, split into tasks.

The conditions are every condition (or the named ones) of the aircraft files given (default:
the design's default aircraft, the built-in B-747), or the points of one JSBSim
trim-and-linearize grid (:class:`GridSpec`, dims altitude x speed); the samples are Monte
Carlo draws and/or corners of an uncertainty model (:func:`fcsdesign.design.points.
uncertainty_samples`). The gains at each condition are the design's own
(``TEMPLATE.gains_for``: given ``--gains`` file or schedule, the gains stored beside the
script, else the tuner), or one fixed gain set. A condition whose plant cannot be built, or
that has no gains, stays in the plan with its reason.
"""

from __future__ import annotations

import os
import sys
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from fcsdesign.aircraft.atmosphere import isa, speed_of_sound
from fcsdesign.aircraft.model import Aircraft
from fcsdesign.aircraft.uncertainty import Samples
from fcsdesign.design.points import as_aircraft, condition_coordinates, condition_names
from fcsdesign.design.script import DEFAULT_AIRCRAFT
from fcsdesign.errors import DesignError, FcsError
from fcsdesign.sweep.tasks import Task, template_of
from fcsdesign.tuning.stored import GainsFile
from fcsdesign.tuning.template import tuning_options
from fcsdesign.units import FT, KT

#: Points per task (a task is one condition and a slice of its samples).
DEFAULT_CHUNK = 4096


@dataclass(frozen=True)
class GridSpec:
    """A JSBSim trim-and-linearize grid: ``model`` at ``altitudes_ft`` x ``speeds_kt``
    (true airspeeds; calibrated with ``calibrated``)."""

    model: str
    altitudes_ft: tuple[float, ...]
    speeds_kt: tuple[float, ...]
    calibrated: bool = False
    mil_class: str | None = None

    @classmethod
    def parse(cls, text: str) -> GridSpec:
        """``MODEL:ALT,ALT,...:SPEED,SPEED,...`` (feet, knots TAS), e.g.
        ``737:5000,20000,35000:250,350,400,450``; a trailing ``:cas`` takes calibrated
        airspeeds."""
        parts = text.split(":")
        cal = len(parts) == 4 and parts[3].strip().lower() == "cas"
        if len(parts) not in (3, 4) or (len(parts) == 4 and not cal):
            raise DesignError(f"--jsbsim-grid {text!r}; expected MODEL:ALTS_FT:SPEEDS_KT[:cas], "
                              "e.g. 737:5000,20000,35000:250,350,400,450")
        try:
            alts = tuple(float(x) for x in parts[1].split(",") if x.strip())
            speeds = tuple(float(x) for x in parts[2].split(",") if x.strip())
        except ValueError:
            raise DesignError(f"--jsbsim-grid {text!r}: altitudes and speeds are "
                              "comma-separated numbers (ft, kt)") from None
        if not alts or not speeds or not parts[0].strip():
            raise DesignError(f"--jsbsim-grid {text!r}; expected a model, at least one "
                              "altitude and one speed")
        return cls(parts[0].strip(), alts, speeds, cal)

    def trimmed(self) -> tuple[Aircraft, list]:
        """The grid trimmed and linearised by JSBSim
        (:func:`fcsdesign.jsbsim.grid.grid_aircraft`): the aircraft of the points that trim,
        and the failures of the others (optional extra ``jsbsim``)."""
        from fcsdesign.jsbsim.grid import grid_aircraft

        return grid_aircraft(self.model, self.altitudes_ft, self.speeds_kt,
                             mil_class=self.mil_class, calibrated=self.calibrated)


@dataclass(frozen=True)
class PlanPoint:
    """One condition of the sweep: its aircraft, name, coordinates and gains, or the reason
    it cannot be evaluated."""

    aircraft: Aircraft | None
    condition: str
    coordinates: Mapping[str, float | str]
    gains: Mapping[str, float] | None = None
    reason: str = ""
    axis: str = ""


@dataclass(frozen=True)
class Plan:
    """A sweep's points and how to evaluate them (see the module docstring)."""

    design: str
    title: str
    points: tuple[PlanPoint, ...]
    samples: Samples | None
    script: str | None = None
    template: Any = field(default=None, compare=False, repr=False)
    grid: tuple[tuple[float, ...], tuple[float, ...]] | None = None
    chunk: int = DEFAULT_CHUNK
    notes: tuple[str, ...] = ()

    @property
    def n_samples(self) -> int:
        return 1 if self.samples is None else len(self.samples)

    @property
    def size(self) -> int:
        """Points evaluated: conditions x samples."""
        return len(self.points) * self.n_samples

    def tasks(self, portable: bool = False) -> list[Task]:
        """The tasks of every evaluable condition; ``portable``: without the template object
        (workers load the script; needs ``script``)."""
        if portable and self.script is None:
            raise DesignError(f"{self.design}: worker processes and dask load the design "
                              "script by its path; this sweep was given a template object "
                              "(use workers=1, or pass the script path)")
        out = []
        for k, p in enumerate(self.points):
            if p.reason:
                continue
            for start in range(0, self.n_samples, self.chunk):
                stop = min(start + self.chunk, self.n_samples)
                smp = None if self.samples is None else self.samples.take(slice(start, stop))
                out.append(Task(k, start, stop, p.aircraft, p.condition, dict(p.gains), smp,
                                self.script, None if portable else self.template))
        return out


def requested_coordinates(altitude_ft: float, speed_kt: float, calibrated: bool = False
                          ) -> dict[str, float]:
    """The coordinates of a grid point that could not be trimmed, from its request: the ISA
    (ICAO Doc 7488) speed of sound and density at the altitude; for a calibrated-airspeed
    request, only the altitude and the speed asked for (the true airspeed needs the trim)."""
    alt = altitude_ft * FT
    out = {"altitude": alt, "altitude_ft": float(altitude_ft), "speed_kt": float(speed_kt)}
    if calibrated:
        return out
    V = speed_kt * KT
    try:
        rho = isa(alt)[2]
        out.update(V=V, mach=V / speed_of_sound(alt), dynamic_pressure=0.5 * rho * V * V)
    except ValueError:  # outside the tabulated ISA: the request's coordinates only
        out["V"] = V
    return out


def _design(design: Any) -> tuple[Any, str | None]:
    if isinstance(design, str | os.PathLike):
        path = str(Path(design))
        return template_of(path), path
    return design, None


def _gains_at(template: Any, plant: Any, gains: Any) -> Mapping[str, float]:
    if isinstance(gains, Mapping):
        return dict(gains)
    if gains is None:
        return dict(template.gains_for(plant).gains)
    with tuning_options(gains=gains):
        return dict(template.gains_for(plant).gains)


def _point(template: Any, ac: Aircraft, name: str, coords: Mapping, gains: Any,
           quiet: bool) -> PlanPoint:
    try:
        plant = template.plant(ac, name)
    except FcsError as exc:
        return PlanPoint(ac, name, coords, None, str(exc))
    try:
        if not quiet and gains is None:
            print(f"sweep: gains of {template.name} at {ac.name}, {name} ...", file=sys.stderr,
                  flush=True)
        g = _gains_at(template, plant, gains)
    except FcsError as exc:
        return PlanPoint(ac, name, coords, None, f"gains: {exc}", plant.axis)
    return PlanPoint(ac, name, coords, g, "", plant.axis)


def plan(design: Any, aircraft: Sequence[Aircraft | str | os.PathLike] | None = None,
         conditions: str | Sequence[str] | None = None, grid: GridSpec | None = None,
         samples: Samples | None = None,
         gains: Mapping[str, float] | str | os.PathLike | GainsFile | None = None,
         chunk: int = DEFAULT_CHUNK, quiet: bool = True) -> Plan:
    """The plan of a sweep of ``design`` (a script path or a template).

    Parameters
    ----------
    design : str, os.PathLike or DesignTemplate
        The design script (its ``TEMPLATE``), or a template object.
    aircraft : sequence of paths or Aircraft, optional
        The aircraft whose conditions are swept (default: the built-in B-747).
    conditions : str or sequence of str, optional
        ``"all"`` (default) or the condition names (a comma-separated string or a list).
    grid : GridSpec, optional
        A JSBSim grid instead of aircraft files (needs the jsbsim extra).
    samples : Samples, optional
        Uncertainty samples applied at every condition.
    gains : mapping, path or GainsFile, optional
        One fixed gain set; or a gains file / schedule (``--gains``); default: the design's
        own gains at each condition (stored beside the script, else tuned).
    chunk : int
        Points per task.
    quiet : bool
        No progress lines on stderr while the gains are found.

    Returns
    -------
    Plan
        The points, gains and samples, ready to run.
    """
    template, script = _design(design)
    if chunk < 1:
        raise DesignError(f"sweep chunk {chunk!r}; expected a positive number of points")
    if grid is not None and aircraft:
        raise DesignError("a sweep takes either aircraft files (--aircraft) or a JSBSim grid "
                          "(--jsbsim-grid), not both")
    points: list[PlanPoint] = []
    notes: list[str] = []
    axes = None
    if grid is not None:
        from fcsdesign.jsbsim.grid import point_name

        ac, failures = grid.trimmed()
        failed = {f.name: f for f in failures}
        for h in grid.altitudes_ft:
            for v in grid.speeds_kt:
                name = point_name(h, v, grid.calibrated)
                if name in failed:
                    coords = requested_coordinates(h, v, grid.calibrated)
                    points.append(PlanPoint(ac, name, coords, None, failed[name].reason))
                    continue
                points.append(_point(template, ac, name, condition_coordinates(
                    ac.conditions[name]), gains, quiet))
        axes = (tuple(grid.altitudes_ft), tuple(grid.speeds_kt))
        notes.append(f"JSBSim grid {ac.path}")
    else:
        for a in aircraft or [DEFAULT_AIRCRAFT]:
            ac = as_aircraft(a)
            for name in condition_names(ac, conditions):
                points.append(_point(template, ac, name, condition_coordinates(
                    ac.conditions[name]), gains, quiet))
    if not points:
        raise DesignError(f"{template.name}: no condition to sweep")
    return Plan(str(template.name), str(getattr(template, "title", template.name)),
                tuple(points), samples, script, template, axes, chunk, tuple(notes))


__all__ = ["DEFAULT_CHUNK", "GridSpec", "Plan", "PlanPoint", "plan"]
