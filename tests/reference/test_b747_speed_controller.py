"""The B-747 elevator speed controller of the UC3M notes ('Speed controller'; Etkin Fig. 8.8).

The notes feed the speed back to the elevator, δe = −J(s) Δu with J(s) = k1 + k2 s, and shows
the response to a throttle step δp = −1/6: open loop, a lightly damped phugoid over 1500 s
(plot axis ±30); closed loop, a well-damped response settled within about 60 s (u plotted
from +0.5 to −3.5 over 60 s) with the elevator going to about 0.02-0.025 rad.

The notes give no k1, k2. **Gains chosen here**: k1 = 0.014 rad/(m/s), k2 = 0.016
rad/(m/s²) — on the grid k1 = 0.002 … 0.05 (step 0.002), k2 = 0 … 0.1 (step 0.004), the pair
with the largest minimum closed-loop damping among those settling (2 % band) within 60 s
(derivative filter τ_f = 0.05 s, perfect actuator as in the notes). Plant: the full
``b747_cruise.yaml`` model (the notes use Etkin's phugoid-approximation transfer functions,
eq. 7.7.7) with Etkin's throttle X_δp = 0.3 m g, Z_δp = M_δp = 0 (Etkin & Reid 1996 §7.7).

Units: the open-loop excursion is ±6-7 m/s, i.e. ±19-22 ft/s — the notes' ±30 axis and the
closed-loop −3.5 are in Etkin's ft/s (the m/s reading would need a 4× larger thrust
derivative). Tolerances: the derived values below are pinned to 1 % (times ±0.5 s); the notes'
comparisons use the ranges the plots allow.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

import fcsdesign
from fcsdesign.analysis.time import step, step_metrics
from fcsdesign.architectures.speed_hold import elevator_speed

B747 = Path(__file__).resolve().parents[2] / "aircraft_data" / "b747_cruise.yaml"
FT = 0.3048
DP = -1.0 / 6.0
K1, K2 = 0.014, 0.016


@pytest.fixture(scope="module")
def plant():
    return fcsdesign.longitudinal(fcsdesign.load_aircraft(B747))


@pytest.fixture(scope="module")
def closed_loop(plant):
    return elevator_speed(plant, K1, K2, tau_f=0.05).closed_loop


def test_open_loop_phugoid_speed_excursion(plant):
    t = np.linspace(0.0, 1500.0, 15001)
    u = DP * step(plant, "delta_t", "u", T=t).y
    assert 20.0 <= abs(u.min()) / FT <= 30.0  # the notes' axis, in ft/s
    assert u.min() == pytest.approx(-6.79, rel=1e-2)
    assert u.max() == pytest.approx(5.82, rel=1e-2)
    ph = fcsdesign.modes(plant).phugoid
    assert ph.zeta < 0.05  # lightly damped (the 93 s phugoid, t_half 211 s)
    assert abs(u[t > 300]).max() > 2.0  # still oscillating by more than 2 m/s after 5 min


def test_closed_loop_is_well_damped_and_settles_within_60_s(closed_loop):
    t = np.linspace(0.0, 300.0, 6001)
    r = step(closed_loop, "delta_t", "u", T=t)
    u = DP * r.y
    m = step_metrics(r, band=0.02)
    assert m.status == "settled"
    assert m.settling_time <= 60.0
    assert m.settling_time == pytest.approx(52.2, abs=0.5)
    assert u.min() == pytest.approx(-1.41, rel=1e-2)  # -4.6 ft/s (notes' plot: about -3.5)
    assert abs(u.min()) < 0.25 * 6.79  # the phugoid excursion cut by more than 4x
    poles = np.linalg.eigvals(np.asarray(closed_loop.A, float))
    zeta = -poles.real / np.abs(poles)
    assert zeta.min() == pytest.approx(0.312, abs=2e-3)
    ph = poles[np.argmin(np.abs(poles - (-0.0747 + 0.2272j)))]
    assert ph == pytest.approx(-0.0747 + 0.2272j, abs=1e-3)


def test_elevator_deflection_near_the_seed_value(closed_loop):
    t = np.linspace(0.0, 60.0, 1201)
    de = DP * step(closed_loop, "delta_t", "delta_e", T=t).y
    peak = float(np.max(np.abs(de)))
    assert 0.015 <= peak <= 0.03  # notes: "about 0.02-0.025 rad over 60 s"
    assert peak == pytest.approx(0.0208, rel=1e-2)
    assert de[np.argmax(np.abs(de))] > 0  # trailing edge down: nose down against the speed loss
