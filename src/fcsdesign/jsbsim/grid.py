"""A JSBSim trim-and-linearize grid (altitude x airspeed) as an in-memory aircraft.

Each grid point is trimmed and linearized exactly as :func:`fcsdesign.jsbsim.envelope` does
(:func:`~fcsdesign.jsbsim.trim.trim`, :func:`~fcsdesign.jsbsim.linearize.linearize_trimmed`)
and turned into an aircraft-file condition by :func:`~fcsdesign.jsbsim.writer.
aircraft_document` (the document ``fcsdesign jsbsim-linearize`` writes, validated by the same
loader), so a grid condition is what a data file written at that point would hold. The
conditions are named ``h<altitude>ft_v<speed>kt`` (``...kcas`` for calibrated speeds) and
record the grid request in their ``provenance`` (``grid_altitude_ft``, ``grid_speed_kt``,
``grid_speed``), which :func:`grid_coordinates` reads back with the trimmed Mach, true
airspeed and dynamic pressure. A point that cannot be trimmed or linearized is not lost: it
is returned as a :class:`GridFailure` with its reason.
"""

from __future__ import annotations

import os
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from typing import Any

from fcsdesign.aircraft.loader import aircraft_from_document
from fcsdesign.aircraft.model import Aircraft, Condition
from fcsdesign.errors import DesignError, FcsError
from fcsdesign.jsbsim.linearize import linearize_trimmed, quiet_stdout
from fcsdesign.jsbsim.model import load_fdm, resolve_model
from fcsdesign.jsbsim.trim import TrimRequest, trim
from fcsdesign.jsbsim.writer import aircraft_document

#: MIL-F-8785C classes of the JSBSim models whose data files ship with fcsdesign (as those
#: files classify them); any other model needs ``mil_class``.
KNOWN_CLASSES = {"737": "III", "c172p": "I"}


@dataclass(frozen=True)
class GridFailure:
    """A grid point that could not be trimmed or linearized, with the reason."""

    name: str
    altitude_ft: float
    speed_kt: float
    calibrated: bool
    reason: str

    def to_dict(self) -> dict[str, Any]:
        return {"name": self.name, "altitude_ft": self.altitude_ft, "speed_kt": self.speed_kt,
                "calibrated": self.calibrated, "reason": self.reason}


def point_name(altitude_ft: float, speed_kt: float, calibrated: bool = False) -> str:
    """``h20000ft_v350kt`` (``h20000ft_v350kcas`` for a calibrated airspeed)."""
    return f"h{altitude_ft:g}ft_v{speed_kt:g}{'kcas' if calibrated else 'kt'}"


def grid_aircraft(model: str, altitudes_ft: Sequence[float], speeds_kt: Sequence[float], *,
                  mil_class: str | None = None, category: str = "B",
                  calibrated: bool = False, gamma_deg: float = 0.0,
                  aircraft_dir: str | os.PathLike[str] | None = None,
                  fcs_feedback: str = "remove", altitude: bool = True
                  ) -> tuple[Aircraft, tuple[GridFailure, ...]]:
    """Trim and linearize ``model`` at every altitude x speed; the trimmed points as the
    conditions of one :class:`~fcsdesign.aircraft.model.Aircraft` (see the module docstring),
    and the points that failed.

    ``mil_class`` defaults to the class of the shipped data files for the 737 and c172p
    models; the options are those of :func:`fcsdesign.jsbsim.envelope` (``altitude``: keep h
    in the longitudinal plant; ``fcs_feedback``: remove the model's own stability
    augmentation, as the shipped 737 file does). Raises a DesignError when no point trims.
    """
    if not altitudes_ft or not speeds_kt:
        raise DesignError(f"JSBSim grid altitudes_ft = {list(altitudes_ft)}, speeds_kt = "
                          f"{list(speeds_kt)}; expected at least one altitude and one speed")
    name = resolve_model(model, aircraft_dir)[0]
    cls = mil_class or KNOWN_CLASSES.get(name)
    if cls is None:
        raise DesignError(f"JSBSim grid of model {name!r}: no MIL-F-8785C class known; give "
                          f"mil_class (one of I, II-L, II-C, III, IV); known: {KNOWN_CLASSES}")
    fdm = load_fdm(model, aircraft_dir)
    conditions: dict[str, Condition] = {}
    failures: list[GridFailure] = []
    first: Aircraft | None = None
    for h in altitudes_ft:
        for v in speeds_kt:
            cname = point_name(float(h), float(v), calibrated)
            try:
                req = TrimRequest(float(h), float(v), float(gamma_deg), calibrated)
                with quiet_stdout():
                    t = trim(fdm, name, req)
                lin = linearize_trimmed(fdm, t, fcs_feedback=fcs_feedback, altitude=altitude)
                doc = aircraft_document(lin, mil_class=cls, category=category,
                                        condition=cname,
                                        command="fcsdesign.jsbsim.grid.grid_aircraft")
                prov = doc["conditions"][cname]["provenance"]
                prov.update(grid_altitude_ft=f"{float(h):g}", grid_speed_kt=f"{float(v):g}",
                            grid_speed="CAS" if calibrated else "TAS")
                ac = aircraft_from_document(doc, f"<JSBSim '{name}' grid, {cname}>")
            except FcsError as exc:
                failures.append(GridFailure(cname, float(h), float(v), calibrated, str(exc)))
                continue
            first = first or ac
            conditions[cname] = ac.condition(cname)
    if first is None:
        raise DesignError(f"JSBSim grid of model {name!r}: no point trimmed ("
                          + "; ".join(f"{f.name}: {f.reason}" for f in failures) + ")")
    kind = "CAS" if calibrated else "TAS"
    grid = (f"{', '.join(f'{h:g}' for h in altitudes_ft)} ft x "
            f"{', '.join(f'{v:g}' for v in speeds_kt)} kt {kind}")
    aircraft = Aircraft(name=first.name, mil_class=first.mil_class, category=first.category,
                        conditions=conditions,
                        source=f"{first.source}; trimmed and linearized on the grid {grid}",
                        path=f"<JSBSim '{name}' grid {grid}>", controls=first.controls)
    return aircraft, tuple(failures)


def grid_coordinates(cond: Condition) -> Mapping[str, float | str] | None:
    """The grid request and trimmed flight condition of a grid condition: altitude_ft,
    speed_kt, speed (TAS/CAS), altitude [m], V [m/s], mach, dynamic_pressure [Pa]; None for a
    condition that is no grid point."""
    prov = cond.provenance
    if "grid_altitude_ft" not in prov:
        return None
    mach = cond.trim.get("mach")
    return {"altitude_ft": float(prov["grid_altitude_ft"]),
            "speed_kt": float(prov["grid_speed_kt"]), "speed": prov.get("grid_speed", "TAS"),
            "altitude": float(cond.altitude), "V": float(cond.V),
            "mach": float(mach) if mach is not None else float("nan"),
            "dynamic_pressure": float(cond.dynamic_pressure)}


__all__ = ["KNOWN_CLASSES", "GridFailure", "grid_aircraft", "grid_coordinates",
           "point_name"]
