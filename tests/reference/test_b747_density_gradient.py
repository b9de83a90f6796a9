"""Phugoid with a vertical density gradient (UC3M notes, 'Effect of Vertical Density Gradient').

ρ = ρ0 exp(κ z_E), κ = 4.2e-5 1/ft (z_E down) adds Z_z = κ Z0 = −m g κ; with h = −z_E the
h column is [0, m g κ/(m − Z_ẇ), M_ẇ m g κ/(I_y (m − Z_ẇ)), 0]. The notes: period 93.49 s
without, 83.17 s with the gradient ("11 %"); the SI rebuild (derived) gives 83.110 s.
Tolerance 1e-2 (the notes computed from Etkin's English-unit data). The model is given as a
published 5-state matrix, so this also tests that ``altitude=True`` keeps the h coupling and
``altitude=False`` truncates it.
"""

from __future__ import annotations

import numpy as np
import pytest
import yaml

import fcsdesign


def test_density_gradient_shortens_the_phugoid(b747, tmp_path):
    c = b747.condition()
    lon = fcsdesign.longitudinal(b747, altitude=True)
    kappa = 4.2e-5 / 0.3048
    mp = c.mass - c.derivatives["Z_wdot"]
    A = np.array(lon.A)
    A[1, 4] = c.mass * c.g * kappa / mp
    A[2, 4] = c.derivatives["M_wdot"] * A[1, 4] / c.inertia.Iy
    raw = {"format": "fcsdesign-aircraft/1", "name": "B-747 with density gradient",
           "mil_class": "III", "category": "B", "units": "SI", "gravity": c.g,
           "geometry": {"S": c.geometry.S, "b": c.geometry.b, "cbar": c.geometry.cbar},
           "mass": {"m": c.mass},
           "inertia": {"Ix": c.inertia.Ix, "Iy": c.inertia.Iy, "Iz": c.inertia.Iz,
                       "Ixz": c.inertia.Ixz, "axes": "stability"},
           "conditions": {"cruise": {"altitude": c.altitude, "V": c.V, "rho": c.rho,
                                     "longitudinal": {"form": "matrices",
                                                      "states": ["u", "w", "q", "theta", "h"],
                                                      "inputs": ["delta_e"],
                                                      "A": A.tolist(),
                                                      "B": np.array(lon.B)[:, :1].tolist()}}}}
    path = tmp_path / "gradient.yaml"
    path.write_text(yaml.safe_dump(raw))
    ac = fcsdesign.load_aircraft(path)
    with_h = fcsdesign.modes(fcsdesign.longitudinal(ac, altitude=True))
    assert with_h.phugoid.period == pytest.approx(83.17, rel=1e-2)
    assert with_h.phugoid.period == pytest.approx(83.110, rel=1e-3)  # SI rebuild (derived)
    truncated = fcsdesign.modes(fcsdesign.longitudinal(ac))
    assert truncated.phugoid.period == pytest.approx(93.49, rel=1e-3)
