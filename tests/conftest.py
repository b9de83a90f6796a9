"""Shared fixtures: paths of the shipped data and the B-747 aircraft."""

from __future__ import annotations

import os
from pathlib import Path

import pytest

os.environ.setdefault("MPLBACKEND", "Agg")
# every test draws and prints anew (and nothing is written to the user's cache); the cache's
# own tests point FCSDESIGN_CACHE_DIR at a temporary folder
os.environ["FCSDESIGN_CACHE_DIR"] = "off"

ROOT = Path(__file__).resolve().parents[1]
DATA = ROOT / "aircraft_data"
B747 = DATA / "b747_cruise.yaml"


@pytest.fixture(scope="session")
def b747():
    import fcsdesign

    return fcsdesign.load_aircraft(B747)
