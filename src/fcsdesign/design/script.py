"""Where a design script's aircraft comes from: a path, an Aircraft, or the built-in B-747.

The runner that makes a design script a program is :func:`fcsdesign.runner.run`.
"""

from __future__ import annotations

import os
from pathlib import Path

from fcsdesign.aircraft import Aircraft, load_aircraft

ROOT = Path(__file__).resolve().parents[3]
DEFAULT_AIRCRAFT = ROOT / "aircraft_data" / "b747_cruise.yaml"


def resolve_aircraft(aircraft: str | os.PathLike | Aircraft | None) -> Aircraft:
    """An Aircraft from a path, an Aircraft, or None (the built-in B-747 cruise file)."""
    if isinstance(aircraft, Aircraft):
        return aircraft
    return load_aircraft(aircraft if aircraft is not None else DEFAULT_AIRCRAFT)
