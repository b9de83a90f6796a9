"""Where the points of a batched evaluation come from: flight conditions and uncertainty.

* :func:`condition_points` — every condition (or the named ones) of one or more aircraft
  (data files, or in-memory aircraft such as :func:`fcsdesign.jsbsim.grid.grid_aircraft`'s),
  each built into a :class:`~fcsdesign.plant.model.Plant` by the design's own plant function;
  a condition whose plant cannot be built is kept as a :class:`PointFailure` with its reason;
* :func:`uncertainty_samples` — Monte Carlo samples (reproducible with a seed) and/or the
  corners of chosen parameters, from :mod:`fcsdesign.aircraft.uncertainty`;
* :func:`perturbed_groups` — the nominal plants under those samples
  (:class:`~fcsdesign.design.batch.PlantGroup`);
* :func:`condition_coordinates` — the flight-condition variables of a point (the sweep's
  coordinates): altitude, true airspeed, Mach, dynamic pressure, and the grid request of a
  JSBSim grid point.
"""

from __future__ import annotations

import math
import os
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np

from fcsdesign.aircraft.atmosphere import speed_of_sound
from fcsdesign.aircraft.loader import load_aircraft
from fcsdesign.aircraft.model import Aircraft, Condition
from fcsdesign.aircraft.uncertainty import (
    Samples,
    UncertaintyModel,
    default_uncertainty,
    load_uncertainty,
)
from fcsdesign.design.batch import PlantGroup
from fcsdesign.errors import DataError, DesignError, FcsError
from fcsdesign.plant.model import Plant
from fcsdesign.units import FT, KT


@dataclass(frozen=True)
class PointFailure:
    """A point whose plant could not be built (an untrimmable JSBSim grid point, a
    condition without the design's axis), with the reason and its coordinates."""

    aircraft: str
    condition: str
    reason: str
    coordinates: Mapping[str, float | str]

    def to_dict(self) -> dict[str, Any]:
        return {"aircraft": self.aircraft, "condition": self.condition, "reason": self.reason,
                "coordinates": dict(self.coordinates)}


def as_aircraft(aircraft: Aircraft | str | os.PathLike) -> Aircraft:
    """An :class:`Aircraft`, loading a data-file path."""
    return aircraft if isinstance(aircraft, Aircraft) else load_aircraft(aircraft)


def condition_names(aircraft: Aircraft, conditions: str | Sequence[str] | None = None
                    ) -> list[str]:
    """The names of ``conditions`` (``None`` or ``"all"``: every condition, in file order;
    a comma-separated string or a list of names), each checked to exist."""
    if conditions is None or conditions == "all":
        return list(aircraft.conditions)
    names = [c.strip() for c in conditions.split(",")] if isinstance(conditions, str) else \
        list(conditions)
    for n in names:
        if n not in aircraft.conditions:
            raise DataError(aircraft.path or aircraft.name, "conditions", n,
                            f"one of {list(aircraft.conditions)}")
    return names


def condition_coordinates(cond: Condition) -> dict[str, float | str]:
    """The flight condition of a point: ``altitude`` [m], ``altitude_ft``, ``V`` [m/s],
    ``speed_kt`` (true airspeed unless the grid gave CAS), ``mach`` (the file's, the trim's,
    or V over the ISA speed of sound), ``dynamic_pressure`` [Pa]; NaN where the file gives no
    altitude."""
    alt = float(cond.altitude) if cond.given("altitude") else math.nan
    mach = cond.mach if cond.mach is not None else cond.trim.get("mach")
    if mach is None:
        try:
            mach = cond.V / speed_of_sound(alt) if math.isfinite(alt) else math.nan
        except ValueError:
            mach = math.nan
    out: dict[str, float | str] = {
        "altitude": alt, "altitude_ft": alt / FT, "V": float(cond.V),
        "speed_kt": float(cond.V) / KT, "mach": float(mach),
        "dynamic_pressure": float(cond.dynamic_pressure)}
    prov = cond.provenance
    if "grid_altitude_ft" in prov:  # a JSBSim grid point: its request, exactly
        out["altitude_ft"] = float(prov["grid_altitude_ft"])
        out["speed_kt"] = float(prov["grid_speed_kt"])
    return out


def condition_points(plant_of: Callable[[Aircraft, str], Plant],
                     aircraft: Sequence[Aircraft | str | os.PathLike],
                     conditions: str | Sequence[str] | None = None
                     ) -> tuple[list[Plant], list[PointFailure]]:
    """The plant of every condition of every aircraft (``plant_of(aircraft, name)``, e.g. a
    template's ``plant``), in order; conditions whose plant cannot be built as failures."""
    plants: list[Plant] = []
    failures: list[PointFailure] = []
    for a in aircraft:
        ac = as_aircraft(a)
        for name in condition_names(ac, conditions):
            try:
                plants.append(plant_of(ac, name))
            except FcsError as exc:
                failures.append(PointFailure(ac.name, name, str(exc), condition_coordinates(
                    ac.conditions[name])))
    return plants, failures


def uncertainty_samples(model: UncertaintyModel | str | os.PathLike | None = None,
                        monte_carlo: int | None = None, seed: int | None = None,
                        corners: Sequence[str] | bool | None = None, level: float = 1.0
                        ) -> Samples | None:
    """Samples of ``model`` (default: :func:`~fcsdesign.aircraft.uncertainty.
    default_uncertainty`; a path: its file): ``monte_carlo`` random draws (reproducible with
    ``seed``), the ``2^k`` corners of the ``corners`` parameters (True: the model's own corner
    list) at ``level`` spreads, or both (corners first). None when neither is asked."""
    if not monte_carlo and not corners:
        return None
    if model is None:
        model = default_uncertainty()
    elif not isinstance(model, UncertaintyModel):
        model = load_uncertainty(model)
    parts: list[Samples] = []
    if corners:
        parts.append(model.corners(None if corners is True else list(corners), level))
    if monte_carlo:
        parts.append(model.sample(int(monte_carlo), seed=seed))
    if len(parts) == 1:
        return parts[0]
    return Samples(model, np.concatenate([p.u for p in parts]), "corners+monte_carlo", seed)


def perturbed_groups(plants: Sequence[Plant], samples: Samples | None) -> list[PlantGroup]:
    """One group per plant: the plant alone without samples, else its perturbed plants."""
    if samples is None:
        return [PlantGroup(p) for p in plants]
    if not len(samples):
        raise DesignError("uncertainty samples: none drawn; expected at least one")
    return [PlantGroup.perturbed(p, samples) for p in plants]


__all__ = ["PointFailure", "as_aircraft", "condition_coordinates", "condition_names",
           "condition_points", "perturbed_groups", "uncertainty_samples"]
