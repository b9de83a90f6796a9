"""Statics against the dynamics of the shipped B-747 and Navion files.

Sources of the numbers typed below: the B-747 at 40 000 ft, M 0.8 (Heffley & Jewell, NASA
CR-2144, as tabulated in Etkin & Reid, *Dynamics of Flight*, 3rd ed. 1996, Table 6.1:
C_Zα = −4.920, C_mα = −1.023, C_D = 0.043); the Navion (Nelson, *Flight Stability and
Automatic Control*, 2nd ed. 1998, Appendix B: C_Lα = 4.44, C_mα = −0.683).

1. The neutral point is found the way a flight test finds it — the CG at which the trim
   curve δe(C_L) has zero slope (Etkin & Reid 1996 ch. 2) — by a root search over CG shifts
   on :func:`trim`; its distance from the file's CG must equal −C_mα/C_Lα of the file.
2. The steady coordinated turn (five unknowns, gravity and inertial terms) at a small bank
   must agree with the steady state of the linear lateral plant, in which r = g φ/V and
   p = 0: the β, δa, δr per radian of bank of the two agree to O(φ²).
3. The steady sideslip equals the lateral plant's steady state with p = r = 0.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from scipy.optimize import brentq

import fcsdesign
from fcsdesign.statics import (
    from_condition,
    longitudinal_statics,
    steady_sideslip,
    steady_turn,
    trim,
    weight_coefficient,
)
from tests.conftest import DATA

CASES = {
    "b747": (DATA / "b747_cruise.yaml", -1.023 / (4.920 - 0.043)),  # C_Lα = −C_Zα − C_D
    "navion": (DATA / "navion.yaml", -0.683 / 4.44),
}


@pytest.mark.parametrize("name", sorted(CASES))
def test_neutral_point_from_trim_curves_gives_file_static_margin(name):
    path, dCm_dCL = CASES[name]
    a = fcsdesign.load_aircraft(path)
    cond = a.condition()
    c = from_condition(a)

    def slope(dh):  # dδe/dC_L at CG shift dh, from trims at two speeds
        ch = c.shifted(dh)
        V1, V2 = 0.9 * cond.V, 1.1 * cond.V
        CL1, CL2 = weight_coefficient(cond, V1), weight_coefficient(cond, V2)
        return (trim(ch, CL2)[1] - trim(ch, CL1)[1]) / (CL2 - CL1)

    dh_np = brentq(slope, -0.5, 1.0, xtol=1e-14)
    assert dh_np == pytest.approx(-dCm_dCL, rel=1e-9)
    st = longitudinal_statics(a)
    assert st.static_margin == pytest.approx(-dCm_dCL, rel=1e-9)
    assert st.stable and st.manoeuvre_margin > st.static_margin  # h_m aft of h_n


def _lateral_steady(plant, r, phi):
    """Steady state of the linear lateral plant: rows v, p, r = 0 with x = [v, 0, r, φ]."""
    A, B = np.asarray(plant.A), np.asarray(plant.B)
    M = np.column_stack([A[:3, 0], B[:3, 0], B[:3, 1]])
    rhs = -(A[:3, 2] * r + A[:3, 3] * phi)
    return np.linalg.solve(M, rhs)  # v, δa, δr


@pytest.mark.parametrize("name", sorted(CASES))
def test_steady_turn_matches_linear_lateral_steady_state(name):
    a = fcsdesign.load_aircraft(CASES[name][0])
    cond = a.condition()
    phi = math.radians(0.5)
    t = steady_turn(a, phi=phi)
    plant = fcsdesign.lateral(a)
    assert list(plant.input_labels) == ["delta_a", "delta_r"]
    v, da, dr = _lateral_steady(plant, cond.g * phi / cond.V, phi)
    # per radian of bank, agreement to O(φ²) (φ = 0.5°: 1e-4 relative, 1e-3 asserted)
    assert t.beta / phi == pytest.approx(v / cond.V / phi, rel=1e-3, abs=1e-6)
    assert t.delta_a / phi == pytest.approx(da / phi, rel=1e-3, abs=1e-6)
    assert t.delta_r / phi == pytest.approx(dr / phi, rel=1e-3, abs=1e-6)
    assert t.n == pytest.approx(1.0 / math.cos(phi), rel=1e-15)
    # and the longitudinal part: ΔC_L = (n − 1) C_W, tiny at 0.5°
    assert t.alpha > 0 and t.delta_e < 0


@pytest.mark.parametrize("name", sorted(CASES))
def test_steady_sideslip_is_the_plant_steady_state(name):
    a = fcsdesign.load_aircraft(CASES[name][0])
    cond = a.condition()
    s = steady_sideslip(a)
    plant = fcsdesign.lateral(a)
    A, B = np.asarray(plant.A), np.asarray(plant.B)
    beta = 0.01
    x = np.array([cond.V * beta, 0.0, 0.0, s.phi_per_beta * beta])
    u = np.array([s.delta_a_per_beta, s.delta_r_per_beta]) * beta
    assert np.max(np.abs((A @ x + B @ u)[:3])) < 1e-12
