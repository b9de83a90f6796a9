"""A Navion condition with a synthetic static: section (identities, not published values)."""

from __future__ import annotations

import copy

import pytest
import yaml

import fcsdesign
from tests.conftest import DATA

STATIC = {
    "configuration": "wing_tail",
    "h_cg": 0.25,
    "CL_max": 1.6,
    "delta_e_min_deg": -25.0,
    "delta_e_max_deg": 15.0,
    "propulsion": "propeller",
    "source": "synthetic test geometry",
    "wing": {"CL_alpha": 4.3, "h_ac": 0.24, "Cm_ac": -0.05, "alpha_L0_deg": -2.0,
             "incidence_deg": 1.0},
    "tail": {"S": 43.0, "CL_alpha": 4.0, "arm": 16.0, "cbar": 3.0, "efficiency": 0.9,
             "downwash_gradient": 0.4, "epsilon0": 0.03, "incidence_deg": -1.0,
             "elevator_effectiveness": 0.5, "Cm_ac_de": -0.4},
    "elevator": {"S": 13.0, "cbar": 1.2, "Ch_alpha": -0.1, "Ch_de": -0.3, "gearing": 1.5},
    "fin": {"S": 14.7, "CL_alpha": 3.0, "arm": 16.0, "height": 2.5, "efficiency": 0.95,
            "sidewash_gradient": 0.1, "rudder_effectiveness": 0.5},
}


def write_with_static(tmp_path, static=STATIC, name="navion_static.yaml"):
    raw = yaml.safe_load((DATA / "navion.yaml").read_text())
    raw["static"] = copy.deepcopy(static)
    p = tmp_path / name
    p.write_text(yaml.safe_dump(raw, sort_keys=False))
    return p


@pytest.fixture()
def navion_static(tmp_path):
    return fcsdesign.load_aircraft(write_with_static(tmp_path))
