"""Where a design script's aircraft comes from: a path, an Aircraft, or the built-in B-747.

The runner that makes a design script a program is :func:`fcsdesign.runner.run`.
"""

from __future__ import annotations

import os

from fcsdesign.aircraft import Aircraft, load_aircraft
from fcsdesign.bundled import aircraft_file, reports_dir

#: The built-in B-747 cruise file: the clone's ``aircraft_data/`` copy, else the one packaged
#: in the wheel (:mod:`fcsdesign.bundled`).
DEFAULT_AIRCRAFT = aircraft_file("b747_cruise.yaml")
#: Default output folder of ``python controllers/x.py``: the clone's ``reports/``, else
#: ``./reports``.
DEFAULT_REPORTS = reports_dir()


def resolve_aircraft(aircraft: str | os.PathLike | Aircraft | None) -> Aircraft:
    """An Aircraft from a path, an Aircraft, or None (the built-in B-747 cruise file)."""
    if isinstance(aircraft, Aircraft):
        return aircraft
    return load_aircraft(aircraft if aircraft is not None else DEFAULT_AIRCRAFT)
