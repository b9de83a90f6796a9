"""Closed-loop and open-loop mode names by participation and by continuity (issue 13, item 5).

A closed loop's modes are named by following each root from the uncoupled airframe (the open
loop, named by participation) as the loop gain grows from 0 (eigenvalue continuation), not by
the rank of its real roots. Data: the shipped B-747 (Heffley & Jewell NASA CR-2144 via Etkin &
Reid 1996 §6.2/6.5) and Navion (Nelson 1998 Appendix B) files, modified where stated; every
expected root is recomputed here with numpy from the loaded plant (tolerances stated).
"""

from __future__ import annotations

import importlib.util
import math
from pathlib import Path

import control as ct
import numpy as np
import pytest
import yaml

import fcsdesign
from fcsdesign.analysis.continuation import follow_eigenvalues
from fcsdesign.architectures.yaw_damper import yaw_damper
from fcsdesign.requirements import evaluate_condition
from tests.conftest import B747, DATA


def _part(mode, state):
    return next(v for s, v in mode.participation.items() if s == state or s.endswith("_" + state))


def test_continuation_follows_crossing_roots_not_their_rank():
    """diag(-1 - 4t, -5 + 4t): the roots cross at t = 0.5; continuity carries -1 to -5."""
    lam = follow_eigenvalues(np.diag([-1.0, -5.0]), np.diag([-5.0, -1.0]),
                             np.array([-1.0, -5.0]))
    np.testing.assert_allclose(lam.real, [-5.0, -1.0], atol=1e-9)


def test_pure_yaw_rate_damper_roll_and_spiral_named_as_participation_says(b747):
    """B-747 + yaw-rate damper delta_r = k r, no washout, rudder servo 1/(0.1 s + 1).

    At k = 1.1 the spiral is fast (about -0.22 1/s, 30 times the open loop's -0.0073) and
    close to the roll root (about -0.39): the roll root is the real root with the larger p
    participation, the spiral the one with the larger phi participation, and the closed-loop
    HQ judge tau_R and the spiral on them (no 'not computable').
    """
    cl = yaw_damper(fcsdesign.lateral(b747), 1.1, None, actuator_tau=0.1).closed_loop
    table = fcsdesign.modes(cl, open_loop=fcsdesign.lateral(b747))
    reals = [m for m in table.all if len(m.eigenvalues) == 1
             and abs(_part(m, "p")) + abs(_part(m, "phi")) > 0.2]
    assert {m.name for m in reals} == {"roll", "spiral"}
    roll, spiral = table.roll, table.spiral
    assert _part(roll, "p") > _part(spiral, "p") and _part(spiral, "phi") > _part(roll, "phi")
    assert spiral.eigenvalues[0].real < -0.1  # the gain made the spiral fast
    # the same without the open loop: continuity from the uncoupled airframe block
    plain = fcsdesign.modes(cl)
    assert plain.roll.eigenvalues == roll.eigenvalues
    assert plain.spiral.eigenvalues == spiral.eigenvalues
    ev = evaluate_condition(b747, closed_loop=cl)
    assert ev.check("roll_mode").value == pytest.approx(-1.0 / roll.eigenvalues[0].real,
                                                        rel=1e-9)
    assert ev.check("spiral").level == 1 and "stable spiral" in ev.check("spiral").note
    assert "roll_mode" not in ev.not_computed and "spiral" not in ev.not_computed


def test_high_gain_yaw_damper_splits_dutch_roll_and_couples_roll_and_spiral(b747):
    """k = 5, no servo: the yaw rate is held, the Dutch roll splits into two real roots and
    the roll and spiral merge into a slow oscillation (the lateral phugoid). Continuity from
    the open loop names them so, and the participations agree: (v, r) dominate the real
    pair, (p, phi) the oscillation."""
    cl = yaw_damper(fcsdesign.lateral(b747), 5.0, None, actuator_tau=None).closed_loop
    table = fcsdesign.modes(cl, open_loop=fcsdesign.lateral(b747))
    dr, rs = table.dutch_roll, table.roll_spiral
    assert dr is not None and rs is not None and table.roll is None and table.spiral is None
    assert all(abs(e.imag) < 1e-9 for e in dr.eigenvalues) and "overdamped" in dr.flags
    assert _part(rs, "p") + _part(rs, "phi") > _part(rs, "v") + _part(rs, "r")
    assert np.mean([_part(dr, "v") + _part(dr, "r")]) > _part(dr, "p") + _part(dr, "phi")
    ev = evaluate_condition(b747, closed_loop=cl)
    assert ev.check("roll_spiral_coupling").applies
    assert ev.check("roll_spiral_coupling").value == pytest.approx(
        -rs.eigenvalues[0].real, rel=1e-9)


def _navion(tmp_path, **long) -> str:
    raw = yaml.safe_load((DATA / "navion.yaml").read_text())
    raw["conditions"]["sea_level_cruise"]["longitudinal"].update(long)
    path = tmp_path / "navion_mod.yaml"
    path.write_text(yaml.safe_dump(raw))
    return str(path)


def test_statically_unstable_airframe_short_period_split_into_two_real_roots(tmp_path):
    """Navion with Cm_alpha = +0.1 and Cm_u = -0.1 (statically unstable): the short period
    splits into two real roots (about -4.3 and +0.33 1/s, one divergent) and the slow
    oscillation left (about -0.53 +- 0.33i) carries speed and attitude. The old rule named
    that oscillation the short period; now it is the phugoid, the real pair the short
    period (flagged aperiodic, divergent), and the HQ judge both."""
    ac = fcsdesign.load_aircraft(_navion(tmp_path, Cm_alpha=0.1, Cm_u=-0.1))
    plant = fcsdesign.longitudinal(ac)
    eig = np.linalg.eigvals(plant.A)
    reals = sorted(e.real for e in eig if abs(e.imag) < 1e-9)
    assert len(reals) == 2 and reals[0] < 0 < reals[1]
    table = fcsdesign.modes(plant)
    sp, ph = table.short_period, table.phugoid
    np.testing.assert_allclose(sorted(e.real for e in sp.eigenvalues), reals, rtol=1e-12)
    assert {"aperiodic", "divergent"} <= set(sp.flags) and "overdamped" not in sp.flags
    assert abs(ph.eigenvalues[0].imag) > 0.1
    assert _part(ph, "u") + _part(ph, "theta") > _part(ph, "w") + _part(ph, "q")
    ev = evaluate_condition(ac)
    assert ev.check("phugoid").level is not None  # judged, not "not computable"
    assert ev.check("short_period_damping").level == 4
    assert ev.level == 4


def test_transonic_tuck_is_not_labelled_phugoid(tmp_path):
    """B-747 with CZ_u = +1.5 (Z_u > 0) and Cm_u = -0.3 (M_u < 0), a tuck: the long-period
    roots are real, one divergent (lambda1 lambda2 < 0). Not a phugoid ('overdamped' was
    wrong): the divergent root is 'other' flagged speed_divergence, the phugoid requirement
    does not apply, and 3.2.1.1 judges the divergence on its time to double."""
    raw = yaml.safe_load(B747.read_text())
    raw["conditions"]["cruise_40kft_M08"]["longitudinal"].update(CZ_u=1.5, Cm_u=-0.3)
    path = tmp_path / "tuck.yaml"
    path.write_text(yaml.safe_dump(raw))
    ac = fcsdesign.load_aircraft(path)
    assert ac.condition().derivatives["Z_u"] > 0 > ac.condition().derivatives["M_u"]
    table = fcsdesign.modes(fcsdesign.longitudinal(ac))
    assert table.phugoid is None
    div = [m for m in table.other if "speed_divergence" in m.flags]
    lam = max(e.real for e in np.linalg.eigvals(fcsdesign.longitudinal(ac).A))
    assert len(div) == 1 and div[0].eigenvalues[0].real == pytest.approx(lam, rel=1e-9)
    ev = evaluate_condition(ac)
    ph, speed = ev.check("phugoid"), ev.check("speed_stability")
    assert ph.applies is False and "speed divergence" in ph.note
    assert speed.value == pytest.approx(math.log(2) / lam, rel=1e-9)
    assert speed.level == 3  # T2 = 11.5 s >= 6 s (Level 3), any divergence fails Levels 1-2


def _lqr_script():
    path = Path(__file__).resolve().parents[3] / "controllers" / "lqr.py"
    spec = importlib.util.spec_from_file_location("catalogue_lqr", path)
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


def test_lqi_closed_loop_phugoid_is_named_phugoid(b747):
    """The LQI pitch-attitude design (controllers/lqr.py, B-747): its zeta = 0.996 pair is
    where the open-loop phugoid goes as the gain grows from 0; named phugoid, not 'other'."""
    mod = _lqr_script()  # the LQI at the script's Bryson maxima (X_MAX), without tuning
    t = mod.TEMPLATE
    d = t.at(t.plant(b747, None), {"theta_max": mod.X_MAX["theta"],
                                   "xi_theta_max": mod.X_MAX["xi_theta"]})
    cl = d.architecture.closed_loop  # interconnect prefixes the states: modes() finds them
    table = fcsdesign.modes(cl, open_loop=fcsdesign.longitudinal(b747))
    ph = table.phugoid
    assert ph is not None and ph.zeta == pytest.approx(0.996, abs=2e-3)
    assert fcsdesign.modes(cl).phugoid.eigenvalues == ph.eigenvalues  # no open loop: same
    ev = evaluate_condition(b747, closed_loop=cl)
    assert ev.check("phugoid").value == pytest.approx(ph.zeta, rel=1e-9)


def test_open_loop_names_unchanged_on_the_shipped_files():
    """Every shipped airplane keeps its five classical modes (regression of the joint
    participation assignment)."""
    for path in sorted(DATA.glob("*.yaml")):
        ac = fcsdesign.load_aircraft(path)
        lon, lat = fcsdesign.modes(fcsdesign.longitudinal(ac)), fcsdesign.modes(
            fcsdesign.lateral(ac))
        for name in ("short_period", "phugoid"):
            assert getattr(lon, name) is not None, (path.name, name)
        for name in ("roll", "spiral", "dutch_roll"):
            assert getattr(lat, name) is not None, (path.name, name)


def test_unstable_controller_root_sets_level_4(b747):
    """A closed loop with a divergent controller state (an integrator with positive
    feedback): no MIL-F-8785C requirement names that mode, so the 'divergence' entry judges it
    worse than Level 3 and the condition's Level is 4."""
    G = fcsdesign.lateral(b747)
    A, B = np.asarray(G.A), np.asarray(G.B)
    Acl = np.zeros((5, 5))
    Acl[:4, :4] = A
    Acl[4, 4] = 0.05  # x' = 0.05 x + 0.01 r: diverges with T2 = 13.9 s
    Acl[4, 2] = 0.01
    Acl[:4, 4] = 0.0
    cl = ct.ss(Acl, np.vstack([B[:, :1], [[0.0]]]), np.eye(5), 0,
               states=[*G.state_labels, "x_int"], inputs=["delta_a"],
               outputs=[*G.state_labels, "x_int"])
    ev = evaluate_condition(b747, closed_loop=cl)
    div = ev.check("divergence")
    assert div.applies and div.level == 4
    assert div.value == pytest.approx(math.log(2) / 0.05, rel=1e-6)
    assert ev.level == 4
