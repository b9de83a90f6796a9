"""Aircraft data files written from JSBSim: round trip through fcsdesign.load_aircraft, the
CLI's exit codes, and the shipped aircraft_data/*_jsbsim.yaml files."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

jsbsim = pytest.importorskip(
    "jsbsim", reason="needs the optional jsbsim extra (pip install 'fcsdesign[jsbsim]')"
)

import fcsdesign  # noqa: E402
from fcsdesign.cli.jsbsim import jsbsim_linearize_main  # noqa: E402
from fcsdesign.jsbsim import OutputExistsError, linearize, write_aircraft_file  # noqa: E402

pytestmark = pytest.mark.jsbsim
ROOT = Path(__file__).resolve().parents[2]


@pytest.fixture(scope="module")
def b737():
    return linearize("737", altitude_ft=35000.0, speed_kt=450.0)


def test_written_file_round_trips_through_loader(b737, tmp_path) -> None:
    path = write_aircraft_file(b737, tmp_path / "b737.yaml", mil_class="III")
    ac = fcsdesign.load_aircraft(path)
    assert ac.mil_class == "III" and ac.category == "B"
    cond = ac.condition("cruise")
    assert cond.V == pytest.approx(b737.trim.V, rel=1e-9)
    assert cond.provenance["jsbsim_model"] == "737"
    assert cond.provenance["jsbsim_version"] == jsbsim.__version__
    assert cond.trim["throttle"] == pytest.approx(b737.trim.throttle, rel=1e-9)
    lon, lat = fcsdesign.longitudinal(ac), fcsdesign.lateral(ac)
    np.testing.assert_allclose(lon.A, b737.longitudinal.A, rtol=1e-8, atol=1e-12)
    np.testing.assert_allclose(lon.B, b737.longitudinal.B, rtol=1e-8, atol=1e-12)
    np.testing.assert_allclose(lat.A, b737.lateral.A, rtol=1e-8, atol=1e-12)
    np.testing.assert_allclose(lat.B, b737.lateral.B, rtol=1e-8, atol=1e-12)
    # geometry/mass/inertia from the FDM: 737.xml wing area 1171 ft^2, span 94.7 ft
    assert ac.condition().geometry.S == pytest.approx(1171 * 0.3048**2, rel=1e-9)
    assert ac.condition().geometry.b == pytest.approx(94.7 * 0.3048, rel=1e-9)
    m = fcsdesign.modes(lat)
    assert m.dutch_roll is not None and m.roll is not None and m.spiral is not None


def test_writer_never_overwrites_without_flag(b737, tmp_path) -> None:
    path = tmp_path / "x.yaml"
    path.write_text("keep me")
    with pytest.raises(OutputExistsError, match="file exists"):
        write_aircraft_file(b737, path, mil_class="III")
    assert path.read_text() == "keep me"
    write_aircraft_file(b737, path, mil_class="III", overwrite=True)
    assert path.read_text().startswith("# fcsdesign aircraft data file")
    assert not list(tmp_path.glob(".*.tmp"))  # the temp file was moved into place


def test_cli_exit_codes(tmp_path, capsys) -> None:
    out = tmp_path / "c172.yaml"
    argv = ["c172p", "--altitude-ft", "4000", "--speed-kt", "110", "-o", str(out)]
    assert jsbsim_linearize_main(argv) == 0
    assert fcsdesign.load_aircraft(out).mil_class == "I"
    capsys.readouterr()
    assert jsbsim_linearize_main(argv) == 2  # exists, no --force
    err = capsys.readouterr().err.strip()
    assert "file exists" in err and len(err.splitlines()) == 1
    assert jsbsim_linearize_main(argv + ["--force"]) == 0
    bad = ["c172p", "--altitude-ft", "4000", "--speed-kt", "250", "-o", str(tmp_path / "y")]
    capsys.readouterr()
    assert jsbsim_linearize_main(bad) == 2
    err = capsys.readouterr().err.strip()
    assert "cannot be trimmed" in err and "residuals" in err and "Traceback" not in err
    assert len(err.splitlines()) == 1
    assert jsbsim_linearize_main(["737", "--speed-kt", "450", "-o", "z"]) == 2  # usage error


@pytest.mark.parametrize(
    ("fname", "model", "altitude_ft", "speed_kt", "mil_class"),
    [("b737_cruise_jsbsim.yaml", "737", 35000.0, 450.0, "III"),
     ("c172p_cruise_jsbsim.yaml", "c172p", 4000.0, 110.0, "I")],
)
def test_shipped_files_match_a_fresh_linearization(fname, model, altitude_ft, speed_kt,
                                                   mil_class) -> None:
    """The shipped files are what the code produces now (regenerate when this fails).

    1e-4: fuel burnt while the engines start changes the mass in the 6th digit.
    """
    ac = fcsdesign.load_aircraft(ROOT / "aircraft_data" / fname)
    assert ac.mil_class == mil_class and ac.category == "B"
    lin = linearize(model, altitude_ft=altitude_ft, speed_kt=speed_kt, altitude=True)
    cond = ac.condition()
    assert cond.longitudinal_plant.states == ("u", "w", "q", "theta", "h")  # --altitude-state
    assert cond.theta0 == pytest.approx(0.0, abs=1e-9)  # level flight, stability axes
    assert cond.trim["theta_deg"] == pytest.approx(np.degrees(lin.trim.theta), abs=1e-6)
    for plant, ref in ((fcsdesign.longitudinal(ac, altitude=True), lin.longitudinal),
                       (fcsdesign.lateral(ac), lin.lateral)):
        np.testing.assert_allclose(np.sort_complex(np.linalg.eigvals(plant.A)),
                                   np.sort_complex(np.linalg.eigvals(np.asarray(ref.A))),
                                   rtol=1e-4)


def test_stability_axis_theta0_is_flight_path_angle(tmp_path) -> None:
    """Stability axes: theta0 = gamma0 (Etkin & Reid 1996, sec. 4.9: x_s along the trim
    velocity), alpha0 kept for the inertia rotation, the body pitch alpha0 + gamma0 recorded
    in ``trim``; body axes: theta0 = body pitch.  A 2 deg descent tells the two apart."""
    lin = linearize("737", altitude_ft=35000.0, speed_kt=450.0, gamma_deg=-2.0)
    assert lin.trim.gamma == pytest.approx(np.radians(-2.0), abs=1e-6)
    cond = fcsdesign.load_aircraft(
        write_aircraft_file(lin, tmp_path / "climb.yaml", mil_class="III")).condition()
    assert cond.theta0 == pytest.approx(np.radians(-2.0), abs=1e-6)
    assert cond.alpha0 == pytest.approx(lin.trim.alpha, abs=1e-9)
    assert np.radians(cond.trim["theta_deg"]) == pytest.approx(lin.trim.alpha + lin.trim.gamma,
                                                               abs=1e-6)
    # independent check: the h row the loader builds from theta0 for a 4-state file
    # (h_dot = sin th0 u - cos th0 w + V cos th0 theta) equals JSBSim's own linearized h row
    jsb = linearize("737", altitude_ft=35000.0, speed_kt=450.0, gamma_deg=-2.0, altitude=True)
    h_row = np.asarray(fcsdesign.longitudinal(cond, altitude=True).A)[4, :4]
    np.testing.assert_allclose(h_row, np.asarray(jsb.longitudinal.A)[4, :4], rtol=1e-4,
                               atol=1e-6)
    body = linearize("737", altitude_ft=35000.0, speed_kt=450.0, gamma_deg=-2.0, axes="body")
    bcond = fcsdesign.load_aircraft(
        write_aircraft_file(body, tmp_path / "body.yaml", mil_class="III")).condition()
    assert bcond.theta0 == pytest.approx(body.trim.theta, abs=1e-9)
