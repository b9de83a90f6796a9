"""Plant signals, outputs and sign conventions (Etkin & Reid 1996 ch. 4; DESIGN conventions)."""

from __future__ import annotations

import numpy as np
import pytest

import fcsdesign


def test_named_signals(b747):
    lon = fcsdesign.longitudinal(b747, altitude=True, gusts=True)
    assert list(lon.state_labels) == ["u", "w", "q", "theta", "h"]
    assert list(lon.input_labels) == ["delta_e", "delta_t", "u_g", "w_g", "q_g"]
    assert list(lon.output_labels) == ["u", "w", "alpha", "q", "theta", "gamma", "nz",
                                       "alpha_air", "h"]
    lat = fcsdesign.lateral(b747, sideslip="beta", heading=True, gusts=True)
    assert list(lat.state_labels) == ["beta", "p", "r", "phi", "psi"]
    assert list(lat.input_labels) == ["delta_a", "delta_r", "v_g", "p_g", "r_g"]
    assert list(lat.output_labels) == ["beta", "v", "p", "r", "phi", "ay", "beta_air", "psi"]


def test_control_signs(b747):
    """Elevator TE down → nose down (q̇ < 0); aileron positive → right wing down (ṗ > 0);
    rudder TE left → nose left (ṙ < 0) and side force to the right (v̇ > 0)."""
    lon, lat = fcsdesign.longitudinal(b747), fcsdesign.lateral(b747)
    assert lon.B[2, 0] < 0
    assert lon.B[0, 1] > 0  # throttle accelerates
    assert lat.B[1, 0] > 0
    assert lat.B[2, 1] < 0 and lat.B[0, 1] > 0


def test_beta_form_is_a_similarity_transform(b747):
    v, b = fcsdesign.lateral(b747), fcsdesign.lateral(b747, sideslip="beta")
    np.testing.assert_allclose(np.sort_complex(np.linalg.eigvals(v.A)),
                               np.sort_complex(np.linalg.eigvals(b.A)), rtol=1e-12)
    V = b747.condition().V
    # β̇ = v̇/V: the r column of the β row is (Y_r/m − u0)/V = −1 for Y_r = 0 (B-747)
    assert b.A[0, 2] == pytest.approx(v.A[0, 2] / V, rel=1e-12)
    assert b.A[0, 2] == pytest.approx(-1.0, rel=1e-12)
    assert b.A[1, 0] == pytest.approx(v.A[1, 0] * V, rel=1e-12)  # L_β = V L_v
    np.testing.assert_allclose(b.C, v.C @ np.diag([V, 1, 1, 1]), rtol=1e-12)


def test_altitude_kinematics_and_gamma(b747):
    lon = fcsdesign.longitudinal(b747, altitude=True)
    V = b747.condition().V
    # ḣ = −w + u0 θ for θ0 = 0 (Etkin & Reid 1996 §4.9), γ = θ − α with α = w/V
    np.testing.assert_allclose(lon.A[4], [0, -1, 0, V, 0], atol=1e-12)
    i = list(lon.output_labels)
    np.testing.assert_allclose(lon.C[i.index("gamma")], [0, -1 / V, 0, 1, 0], rtol=1e-12)


def test_nz_is_minus_z_force_over_weight(b747):
    """Δn_z = −ΔZ/W (UC3M notes, 'Response to elevator'): for a unit elevator step at t = 0+,
    the only force change is Z_δe, so nz(0+) = −Z_δe/(m g)."""
    lon = fcsdesign.longitudinal(b747)
    c = b747.condition()
    d = lon.D[list(lon.output_labels).index("nz"), 0]
    assert d == pytest.approx(-c.derivatives["Z_de"] / (c.mass - c.derivatives["Z_wdot"])
                              / c.g, rel=1e-12)
    # an angle-of-attack increase at constant q, u, θ: nz = −Z_w w/(m g) > 0 at once
    # (lift up); per rad of α: −Z_w V/(m g) ≈ n/α (Etkin & Reid 1996 §6.3), 7.5 g/rad here
    x = np.array([0.0, c.V * 1.0, 0.0, 0.0])
    nz = lon.C[list(lon.output_labels).index("nz")] @ x
    mp = c.mass - c.derivatives["Z_wdot"]
    assert nz == pytest.approx(-c.derivatives["Z_w"] * c.V / (mp * c.g), rel=1e-12)
    assert nz == pytest.approx(7.5, rel=0.02)


def test_gust_is_minus_relative_wind(b747):
    """A head-on gust u_g acts like −Δu on the aerodynamics: B[:, u_g] = −A[:, u]."""
    lon = fcsdesign.longitudinal(b747, gusts=True)
    np.testing.assert_allclose(lon.B[:, 2], -lon.A[:, 0], rtol=1e-12)
    lat = fcsdesign.lateral(b747, gusts=True)
    np.testing.assert_allclose(lat.B[:, 2], -lat.A[:, 0], rtol=1e-12)
    # rotary p_g: minus the aerodynamic part of the p column (φ̇ = p kinematics excluded)
    np.testing.assert_allclose(lat.B[:3, 3], -lat.A[:3, 1], rtol=1e-12, atol=1e-15)
    assert lat.B[3, 3] == 0.0


def test_body_axes_inertia_rotation_round_trip():
    from fcsdesign.aircraft import loader
    from fcsdesign.aircraft.schema import InertiaIn

    i = InertiaIn(Ix=2.0e7, Iy=4.0e7, Iz=6.0e7, Ixz=-1.0e6, axes="body")
    s = loader._inertia(i, 1.0, "stability", 0.1, "f", "k")
    back = loader._inertia(InertiaIn(Ix=s.Ix, Iy=s.Iy, Iz=s.Iz, Ixz=s.Ixz, axes="stability"),
                           1.0, "body", 0.1, "f", "k")
    np.testing.assert_allclose([back.Ix, back.Iz, back.Ixz], [2.0e7, 6.0e7, -1.0e6], rtol=1e-9)
    # the trace is invariant under the rotation
    assert s.Ix + s.Iz == pytest.approx(8.0e7)


def test_climbing_reference_flight_theta0_terms(b747, tmp_path):
    """θ0 ≠ 0 (Etkin & Reid 1996 eq. 4.9,18 and Table 4.4): A[u, θ] = −g cos θ0,
    A[w, θ] = −m g sin θ0/(m − Z_ẇ), X_u gains ρ u0 S C_W0 sin θ0, and φ̇ = p + r tan θ0."""
    import yaml

    import fcsdesign.aircraft.loader as loader
    from tests.conftest import B747

    raw = yaml.load(B747.read_bytes(), Loader=loader._Loader)
    th = 0.1
    raw["conditions"]["cruise_40kft_M08"]["theta0"] = th
    path = tmp_path / "climb.yaml"
    path.write_text(yaml.safe_dump(raw))
    ac = fcsdesign.load_aircraft(path)
    c = ac.condition()
    lon, lat = fcsdesign.longitudinal(ac), fcsdesign.lateral(ac)
    mp = c.mass - c.derivatives["Z_wdot"]
    assert lon.A[0, 3] == pytest.approx(-c.g * np.cos(th), rel=1e-12)
    assert lon.A[1, 3] == pytest.approx(-c.mass * c.g * np.sin(th) / mp, rel=1e-12)
    level = b747.condition().derivatives["X_u"]
    extra = c.rho * c.V * c.geometry.S * c.CW0 * np.sin(th)
    assert c.derivatives["X_u"] == pytest.approx(level + extra, rel=1e-12)
    assert lat.A[3, 2] == pytest.approx(np.tan(th), rel=1e-12)
    assert lat.A[0, 3] == pytest.approx(c.g * np.cos(th), rel=1e-12)
    h = fcsdesign.longitudinal(ac, altitude=True)
    np.testing.assert_allclose(h.A[4, :4], [np.sin(th), -np.cos(th), 0, c.V * np.cos(th)],
                               rtol=1e-12)


def test_vane_angles_with_gusts(b747):
    """alpha_air = (w − w_g)/V, beta_air = (v − v_g)/V (stability axes): a 1 m/s w_g jumps
    the vane angle by −1/V at once, the inertial α not at all."""
    V = b747.condition().V
    lon = fcsdesign.longitudinal(b747, gusts=True)
    o, i = list(lon.output_labels), list(lon.input_labels)
    assert lon.D[o.index("alpha_air"), i.index("w_g")] == pytest.approx(-1 / V)
    assert lon.D[o.index("alpha"), i.index("w_g")] == 0.0
    lat = fcsdesign.lateral(b747, gusts=True, sideslip="beta")
    o, i = list(lat.output_labels), list(lat.input_labels)
    assert lat.D[o.index("beta_air"), i.index("v_g")] == pytest.approx(-1 / V)
    np.testing.assert_allclose(lat.C[o.index("beta_air")], lat.C[o.index("beta")])
