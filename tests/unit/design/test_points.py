"""Point sources of the batched evaluation (fcsdesign.design.points): every condition of
several aircraft files, Monte Carlo samples reproducible with a seed, corners, and the
flight-condition coordinates of a point."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from fcsdesign import lateral, load_aircraft, longitudinal
from fcsdesign.aircraft.uncertainty import default_uncertainty
from fcsdesign.design.points import (
    condition_coordinates,
    condition_names,
    condition_points,
    perturbed_groups,
    uncertainty_samples,
)
from fcsdesign.errors import DataError, DesignError

DATA = Path(__file__).resolve().parents[3] / "aircraft_data"
FILES = sorted(DATA.glob("*.yaml"))


def test_every_condition_of_several_files():
    plants, failures = condition_points(lambda ac, c: longitudinal(ac, c), FILES)
    assert not failures
    assert len(plants) == sum(len(load_aircraft(f).conditions) for f in FILES) == 4
    assert {p.aircraft.name for p in plants} == {load_aircraft(f).name for f in FILES}
    one, _ = condition_points(lambda ac, c: lateral(ac, c), [FILES[1]], "cruise_40kft_M08")
    assert [p.condition.name for p in one] == ["cruise_40kft_M08"]
    with pytest.raises(DataError, match="no_such"):
        condition_names(load_aircraft(FILES[1]), "no_such")


def test_a_plant_that_cannot_be_built_is_kept_with_its_reason():
    def plant_of(ac, name):
        if "747" in ac.name:
            raise DesignError("no plant for this one")
        return longitudinal(ac, name)

    plants, failures = condition_points(plant_of, FILES)
    assert len(plants) == 3 and len(failures) == 1
    f = failures[0]
    assert f.reason == "no plant for this one" and "747" in f.aircraft
    # B-747 cruise: 40 000 ft, M 0.8 (Heffley & Jewell, NASA CR-2144)
    assert f.coordinates["altitude_ft"] == pytest.approx(40000.0, rel=1e-6)
    assert f.coordinates["mach"] == pytest.approx(0.8, rel=1e-3)


def test_coordinates_of_a_condition():
    cond = load_aircraft(FILES[1]).condition()
    c = condition_coordinates(cond)
    assert c["V"] == pytest.approx(cond.V) and c["speed_kt"] == pytest.approx(cond.V / 0.514444,
                                                                               rel=1e-5)
    assert c["dynamic_pressure"] == pytest.approx(0.5 * cond.rho * cond.V ** 2)


def test_monte_carlo_reproducible_and_corners():
    a = uncertainty_samples(monte_carlo=50, seed=3)
    b = uncertainty_samples(monte_carlo=50, seed=3)
    c = uncertainty_samples(monte_carlo=50, seed=4)
    assert np.array_equal(a.u, b.u) and not np.array_equal(a.u, c.u)
    corners = uncertainty_samples(corners=["Cn_beta", "Cn_r"])
    assert len(corners) == 4 and corners.kind == "corners"
    both = uncertainty_samples(monte_carlo=10, seed=1, corners=True)
    assert len(both) == 2 ** len(default_uncertainty().corner_keys) + 10
    assert uncertainty_samples() is None
    # uniform +-10 % on Cn_beta (the default file): every draw within the interval
    assert np.all(np.abs(a.column("Cn_beta")) <= 0.10 + 1e-12)


def test_perturbed_groups():
    ac = load_aircraft(FILES[1])
    p = lateral(ac)
    groups = perturbed_groups([p, p], uncertainty_samples(monte_carlo=8, seed=2))
    assert [len(g) for g in groups] == [8, 8]
    assert np.array_equal(groups[0].plants.A, groups[1].plants.A)
    assert [len(g) for g in perturbed_groups([p], None)] == [1]
    assert np.isfinite(groups[0].plants.A).all()
