"""Roll controller (Etkin & Reid eq. 8.8.12; UC3M notes, 'Roll Controller') on the B-747 plant.

The interconnection must reproduce the notes' augmented P and Q exactly (up to the state map
z = T x; tolerance 1e-12 relative to the largest entry). The demonstrations are the notes'
(recovery from phi = 15 deg with phi_c = 0; a phi_c = 15 deg command) with the gains of
controllers/roll_controller.py on the B-747 (K_phi = 1.3, k_i = 0.026, yaw damper K_r = 1.055 s,
tau_w = 3 s): bank back within 1 deg in 15 s; phi settles at phi_c with no steady-state error
(integral action, exact DC gain 1).
"""

from __future__ import annotations

import math

import control as ct
import numpy as np
import pytest

import fcsdesign
from fcsdesign.analysis.time import initial, step
from fcsdesign.architectures.roll_controller import (
    roll_controller,
    seed_matrices,
    seed_state_map,
)
from fcsdesign.errors import DesignError

GAINS = {"k_phi": 1.3, "k_i": 0.026, "k_r": 1.055, "tau_w": 3.0}
BANK = math.radians(15.0)


@pytest.fixture(scope="module")
def plant(b747):
    return fcsdesign.lateral(b747)


@pytest.fixture(scope="module")
def arch(plant):
    return roll_controller(plant, GAINS["k_phi"], GAINS["k_r"], k_i=GAINS["k_i"],
                           tau_w=GAINS["tau_w"])


@pytest.mark.parametrize("k_a,k_phi,k_r,tau_a,tau_r,tau_w", [
    (1.0, 1.0, 1.055, 0.1, 0.1, 3.0), (1.5, 0.8, 1.2, 0.15, 0.2, 2.5)])
def test_interconnection_reproduces_seed_P_and_Q(plant, k_a, k_phi, k_r, tau_a, tau_r, tau_w):
    a = roll_controller(plant, k_phi, k_r, k_a=k_a, tau_a=tau_a, tau_r=tau_r, tau_w=tau_w)
    cl = a.closed_loop
    T = seed_state_map(cl, a.gains)
    P, Q = seed_matrices(plant.A, plant.B, k_a, k_phi, k_r, tau_a, tau_r, tau_w)
    got_P = T @ np.asarray(cl.A) @ np.linalg.inv(T)
    scale = np.max(np.abs(P))
    assert np.max(np.abs(got_P - P)) <= 1e-12 * scale
    assert np.max(np.abs(T @ np.asarray(cl.B) - Q)) <= 1e-12 * np.max(np.abs(Q))
    # entries as printed in the UC3M notes (eq. 8.8.12)
    A, B = np.asarray(plant.A), np.asarray(plant.B)
    assert P[4, 3] == pytest.approx(-k_a * k_phi / tau_a)
    assert P[6, 5] == pytest.approx(k_r / tau_r * B[2, 1] - 1 / (tau_r * tau_w))
    assert P[6, 6] == pytest.approx(-(1 / tau_r + 1 / tau_w))
    assert P[6, 0] == pytest.approx(k_r / tau_r * A[2, 0])
    assert P[0, 3] == pytest.approx(9.81, rel=1e-3)  # g cos(theta0), theta0 = 0
    assert Q[4, 0] == pytest.approx(k_a * k_phi / tau_a)


def test_recovery_from_15_deg_bank(arch):
    cl = arch.closed_loop
    x0 = np.zeros(cl.nstates)
    x0[list(cl.state_labels).index("lateral_phi")] = BANK
    r = initial(cl, x0, output="phi", T=40.0)
    outside = np.flatnonzero(np.abs(r.y) > math.radians(1.0))
    t_back = r.t[outside[-1] + 1]
    assert t_back <= 15.0
    assert t_back == pytest.approx(13.9, abs=0.3)  # pinned (controllers/roll_controller.py)


def test_bank_command_settles_without_steady_state_error(arch):
    cl = arch.closed_loop
    i, j = list(cl.output_labels).index("phi"), list(cl.input_labels).index("phi_cmd")
    assert np.asarray(ct.dcgain(cl))[i, j] == pytest.approx(1.0, abs=1e-9)
    r = step(cl, "phi_cmd", "phi", T=300.0)
    assert np.max(r.y) <= 1.05  # overshoot <= 5 %
    assert np.all(np.abs(r.y[r.t >= 15.0] - 1.0) <= 0.05)  # within 5 % after 15 s
    assert r.y[-1] == pytest.approx(1.0, abs=0.005)  # the integrator's slow creep is done


def test_type_0_loop_leaves_an_error(plant):
    cl = roll_controller(plant, 1.3, 1.055).closed_loop  # the notes' structure, no integral
    i, j = list(cl.output_labels).index("phi"), list(cl.input_labels).index("phi_cmd")
    dc = float(np.asarray(ct.dcgain(cl))[i, j])
    assert 0.95 < dc < 0.99


def test_heading_hold_tracks_the_heading(b747):
    p = fcsdesign.lateral(b747, heading=True)
    a = roll_controller(p, 1.3, 1.055, k_i=0.026, k_psi=0.5)
    cl = a.closed_loop
    assert np.max(np.linalg.eigvals(np.asarray(cl.A)).real) < 0
    i, j = list(cl.output_labels).index("psi"), list(cl.input_labels).index("psi_cmd")
    assert np.asarray(ct.dcgain(cl))[i, j] == pytest.approx(1.0, abs=1e-9)
    assert "psi_meas" in [b.signal for b in a.loop_breaks]


def test_turn_coordination_reduces_sideslip(plant):
    peaks = []
    for k_beta in (0.0, 2.0):
        cl = roll_controller(plant, 1.3, 1.055, k_i=0.026, k_beta=k_beta).closed_loop
        peaks.append(float(np.max(np.abs(step(cl, "phi_cmd", "beta", T=60.0).y))))
    assert peaks[1] < 0.8 * peaks[0]


def test_bad_input_is_a_clear_error(plant, b747):
    with pytest.raises(DesignError, match="heading=True"):
        roll_controller(plant, 1.0, 1.0, k_psi=0.5)
    with pytest.raises(DesignError, match="expected"):
        seed_matrices(np.zeros((5, 5)), np.zeros((5, 2)), 1, 1, 1, 0.1, 0.1, 3)
    a = roll_controller(plant, 1.0, 1.0, k_pr=0.5)
    with pytest.raises(DesignError, match="k_pr"):
        seed_state_map(a.closed_loop, a.gains)
