"""Gains files: tuned gains (and gain schedules) kept beside a design script, or given with
``--gains FILE``, so that ``check`` and ``report`` evaluate without re-tuning.

Format (YAML, ``format: fcsdesign-gains/1``)::

    design: pitch_attitude
    entries:                      # one gain set for one or more conditions of an aircraft
      - aircraft: Boeing 747 (cruise, 40 000 ft, M 0.8)
        conditions: [cruise_40kft_M08]
        gains: {k_p: -1.5, k_i: -0.22, k_q: -0.64}
        tuned: {seed: 0, worst_margin: 0.11, method: "..."}
    schedules:                    # gains against a scheduling variable
      - aircraft: Boeing 737 (JSBSim '737' model)
        variable: dynamic_pressure   # Pa; or mach, altitude [m], V [m/s]
        points:
          - {at: 8000.0, condition: h5000_v300, gains: {...}}

An entry applies to a plant whose aircraft name and condition name it lists. A schedule
applies to any condition of its aircraft: each gain is interpolated linearly in the variable
between the points (held at the end values outside them; Stevens & Lewis, *Aircraft Control
and Simulation*, 2nd ed. (2003) §4.10 on gain scheduling). Files are written atomically; a
file that is not a gains file is never overwritten.
"""

from __future__ import annotations

import math
import os
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
import yaml

from fcsdesign.aircraft.atmosphere import speed_of_sound
from fcsdesign.errors import DataError, DesignError
from fcsdesign.files import atomic_write, load_yaml
from fcsdesign.plant.model import Plant
from fcsdesign.tuning.model import Tuning

FORMAT = "fcsdesign-gains/1"
VARIABLES = ("dynamic_pressure", "mach", "altitude", "V")


def schedule_variable(plant: Plant, variable: str) -> float:
    """The value of a scheduling variable at ``plant``'s condition (SI; Mach from the file,
    else V over the ISA speed of sound)."""
    c = plant.condition
    if variable == "dynamic_pressure":
        return float(c.dynamic_pressure)
    if variable == "V":
        return float(c.V)
    if variable == "altitude":
        return float(c.altitude)
    if variable == "mach":
        if c.mach is not None:
            return float(c.mach)
        return float(c.V / speed_of_sound(c.altitude))
    raise DesignError(f"schedule variable {variable!r}; expected one of {VARIABLES}")


@dataclass(frozen=True)
class GainEntry:
    """One stored gain set for conditions of one aircraft."""

    aircraft: str
    conditions: tuple[str, ...]
    gains: Mapping[str, float]
    tuned: Mapping[str, Any] = field(default_factory=dict)

    def to_dict(self) -> dict[str, Any]:
        return {"aircraft": self.aircraft, "conditions": list(self.conditions),
                "gains": {k: float(v) for k, v in self.gains.items()},
                "tuned": dict(self.tuned)}


@dataclass(frozen=True)
class Schedule:
    """Gains against a scheduling variable, interpolated linearly (see module docstring)."""

    aircraft: str
    variable: str
    at: tuple[float, ...]
    gains: tuple[Mapping[str, float], ...]
    conditions: tuple[str, ...] = ()

    def __post_init__(self) -> None:
        if self.variable not in VARIABLES:
            raise DesignError(f"schedule variable {self.variable!r}; expected one of "
                              f"{VARIABLES}")
        if len(self.at) != len(self.gains) or not self.at:
            raise DesignError("schedule: expected as many points as gain sets, at least one")
        if any(b <= a for a, b in zip(self.at, self.at[1:], strict=False)):
            raise DesignError(f"schedule on {self.variable}: points {self.at}; expected "
                              "strictly increasing values")

    def gains_at(self, x: float) -> dict[str, float]:
        """Every gain at variable value ``x``."""
        names = list(self.gains[0])
        return {n: float(np.interp(x, self.at, [g[n] for g in self.gains])) for n in names}

    def to_dict(self) -> dict[str, Any]:
        return {"aircraft": self.aircraft, "variable": self.variable,
                "points": [{"at": float(a), "condition": c, "gains":
                            {k: float(v) for k, v in g.items()}}
                           for a, c, g in zip(self.at, self.conditions or ("",) * len(self.at),
                                              self.gains, strict=True)]}


@dataclass(frozen=True)
class GainsFile:
    """A parsed gains file (see the module docstring)."""

    path: str
    design: str
    entries: tuple[GainEntry, ...] = ()
    schedules: tuple[Schedule, ...] = ()

    def tuning_for(self, design: str, plant: Plant, names: Sequence[str],
                   required: bool = True) -> Tuning | None:
        """The stored gains for ``design`` at ``plant`` (None, or a DesignError when
        ``required``, if the file has none); ``names`` are the gains the design needs."""
        if design != self.design:
            if required:
                raise DesignError(f"{self.path}: gains of design {self.design!r}; expected "
                                  f"{design!r}")
            return None
        ac = plant.aircraft.name if plant.aircraft is not None else ""
        cond = plant.condition.name
        for e in self.entries:
            if e.aircraft == ac and cond in e.conditions:
                self._complete(e.gains, names)
                how = (f"gains stored in {Path(self.path).name} for {ac}, {cond}"
                       + (f" ({e.tuned['method']})" if e.tuned.get("method") else ""))
                return Tuning(dict(e.gains), summary=how, record=dict(e.tuned))
        for s in self.schedules:
            if s.aircraft == ac:
                x = schedule_variable(plant, s.variable)
                g = s.gains_at(x)
                self._complete(g, names)
                return Tuning(g, summary=f"gain schedule on {s.variable} from "
                                         f"{Path(self.path).name}, interpolated at "
                                         f"{s.variable} = {x:.6g}",
                              schedule=s)
        if required:
            raise DesignError(f"{self.path}: no gains for design {design!r} on {ac!r}, "
                              f"condition {cond!r}; the file has "
                              f"{[(e.aircraft, list(e.conditions)) for e in self.entries]}")
        return None

    def _complete(self, gains: Mapping[str, float], names: Sequence[str]) -> None:
        missing = [n for n in names if n not in gains]
        if missing:
            raise DesignError(f"{self.path}: stored gains {sorted(gains)} lack {missing}; "
                              "re-tune (fcsdesign tune) or give them")

    def with_entry(self, entry: GainEntry) -> GainsFile:
        """This file with ``entry`` replacing any entry of the same aircraft and conditions."""
        keep = tuple(e for e in self.entries
                     if not (e.aircraft == entry.aircraft and
                             set(e.conditions) & set(entry.conditions)))
        return GainsFile(self.path, self.design, keep + (entry,), self.schedules)

    def with_schedule(self, schedule: Schedule) -> GainsFile:
        keep = tuple(s for s in self.schedules if s.aircraft != schedule.aircraft)
        return GainsFile(self.path, self.design, self.entries, keep + (schedule,))

    def to_dict(self) -> dict[str, Any]:
        return {"format": FORMAT, "design": self.design,
                "entries": [e.to_dict() for e in self.entries],
                "schedules": [s.to_dict() for s in self.schedules]}

    def text(self) -> str:
        head = ("# Tuned gains written by `fcsdesign tune` (fcsdesign.tuning.stored); "
                "`check` and `report`\n# use them instead of re-tuning. Re-tune with "
                "`fcsdesign tune` or `--retune`.\n")
        return head + yaml.dump(self.to_dict(), Dumper=_Dumper, sort_keys=False,
                                allow_unicode=True, width=100)


class _Dumper(yaml.SafeDumper):
    """Safe YAML with lists of numbers on one (wrapped) line: a tuning history stays short."""


def _flow_numbers(dumper: yaml.SafeDumper, data: list) -> yaml.Node:
    flow = all(x is None or (isinstance(x, int | float) and not isinstance(x, bool))
               for x in data)
    return dumper.represent_sequence("tag:yaml.org,2002:seq", data, flow_style=flow)


_Dumper.add_representer(list, _flow_numbers)


def _num(path: str, key: str, v: Any) -> float:
    if isinstance(v, bool) or not isinstance(v, int | float) or not math.isfinite(float(v)):
        raise DataError(path, key, v, "a finite number")
    return float(v)


def _gains(path: str, key: str, d: Any) -> dict[str, float]:
    if not isinstance(d, Mapping) or not d:
        raise DataError(path, key, d, "a mapping of gain names to numbers")
    return {str(k): _num(path, f"{key}.{k}", v) for k, v in d.items()}


def load_gains(path: str | os.PathLike) -> GainsFile:
    """Read and check a gains file; errors name the file and the key."""
    p = Path(path)
    try:
        raw = load_yaml(p.read_text("utf-8"))
    except OSError as exc:
        raise DataError(p, "", str(exc), "a readable gains file") from None
    except yaml.YAMLError as exc:
        raise DataError(p, "", str(exc).splitlines()[0], "valid YAML") from None
    if not isinstance(raw, Mapping) or raw.get("format") != FORMAT:
        raise DataError(p, "format", raw.get("format") if isinstance(raw, Mapping) else raw,
                        f"{FORMAT!r} (a file written by `fcsdesign tune`)")
    s = str(p)
    entries = []
    for i, e in enumerate(raw.get("entries") or []):
        k = f"entries[{i}]"
        if not isinstance(e, Mapping) or not isinstance(e.get("aircraft"), str):
            raise DataError(p, f"{k}.aircraft", e, "the aircraft name")
        conds = e.get("conditions")
        if not isinstance(conds, list) or not conds:
            raise DataError(p, f"{k}.conditions", conds, "a list of condition names")
        entries.append(GainEntry(e["aircraft"], tuple(map(str, conds)),
                                 _gains(s, f"{k}.gains", e.get("gains")),
                                 dict(e.get("tuned") or {})))
    schedules = []
    for i, sc in enumerate(raw.get("schedules") or []):
        k = f"schedules[{i}]"
        pts = sc.get("points") if isinstance(sc, Mapping) else None
        if not isinstance(pts, list) or not pts:
            raise DataError(p, f"{k}.points", pts, "a list of {at, gains} points")
        schedules.append(Schedule(
            str(sc.get("aircraft")), str(sc.get("variable")),
            tuple(_num(s, f"{k}.points[{j}].at", q.get("at")) for j, q in enumerate(pts)),
            tuple(_gains(s, f"{k}.points[{j}].gains", q.get("gains"))
                  for j, q in enumerate(pts)),
            tuple(str(q.get("condition", "")) for q in pts)))
    return GainsFile(s, str(raw.get("design", "")), tuple(entries), tuple(schedules))


def save_gains(gains: GainsFile, path: str | os.PathLike | None = None,
               force: bool = False) -> Path:
    """Write ``gains`` atomically to ``path`` (default: its own). An existing file that is not
    a gains file is not overwritten unless ``force``."""
    p = Path(path or gains.path)
    if p.exists() and not force:
        try:
            load_gains(p)
        except DataError:
            raise DesignError(f"{p}: exists and is not a gains file; expected a new path "
                              "(or --force)") from None
    return atomic_write(p, gains.text())
