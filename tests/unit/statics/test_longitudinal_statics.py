"""Longitudinal statics: each quantity checked against its defining condition.

Definitions (Etkin & Reid 1996 ch. 2-3; Phillips 2010 ch. 4): the neutral point is where
C_mα = 0; the manoeuvre point where Δδe/Δn = 0; the stick-free points where ∂F/∂V = 0 and
∂F/∂n = 0; the forward CG limit where trim at C_L,max takes the full up-elevator stop;
the zero-tail-load design trims at δe = 0 and α = 0 with no tail lift.
"""

from __future__ import annotations

import math
from dataclasses import replace

import numpy as np
import pytest

from fcsdesign.aircraft.static_model import StaticData, Surface, Wing
from fcsdesign.errors import DesignError
from fcsdesign.statics import (
    coefficients,
    from_components,
    longitudinal_statics,
    neutral_point_offset,
    pull_up,
    trim,
    trim_table,
    weight_coefficient,
)
from fcsdesign.statics.longitudinal import float_response, free, stick_forces


def test_neutral_point_is_where_cm_alpha_vanishes(navion_static):
    st = longitudinal_statics(navion_static)
    c = coefficients(navion_static)
    assert c.absolute and st.h_cg == 0.25
    assert c.at(st.h_n).Cm_alpha == pytest.approx(0.0, abs=1e-12)
    assert st.static_margin == pytest.approx(st.h_n - st.h_cg, rel=1e-12)
    # the file's own −C_mα/C_Lα is reported beside the component value
    assert st.static_margin_file == pytest.approx(0.683 / 4.44, rel=1e-9)


def test_manoeuvre_point_is_where_elevator_per_g_vanishes(navion_static):
    st = longitudinal_statics(navion_static)
    cond = navion_static.condition()
    c = coefficients(navion_static)
    assert pull_up(c.at(st.h_m), cond)[1] == pytest.approx(0.0, abs=1e-12)
    assert st.h_m > st.h_n  # "always aft of the stick-fixed NP"
    assert st.elevator_per_g < 0  # pull (trailing edge up) for more g


def test_stick_free_points_zero_the_force_gradients(navion_static):
    st = longitudinal_statics(navion_static)
    cond = navion_static.condition()
    c = coefficients(navion_static)
    f = float_response(navion_static, cond.geometry.cbar)
    assert stick_forces(c.at(st.h_n_free), cond, navion_static).dF_dV == pytest.approx(
        0.0, abs=1e-9)
    assert stick_forces(c.at(st.h_m_free), cond, navion_static).dF_dn == pytest.approx(
        0.0, abs=1e-9)
    # freeing a stick with C_hα < 0, C_hδ < 0 moves the neutral point forward
    assert st.h_n_free < st.h_n
    assert neutral_point_offset(free(c, f)) == pytest.approx(st.static_margin_free, rel=1e-12)
    # stable speed and manoeuvre force gradients at the reference CG
    sf = st.stick_forces
    assert sf.dF_dV < 0 < sf.dF_dn


def test_stick_force_gradient_against_direct_differentiation(navion_static):
    """∂F/∂V = −2 G η S_e c_e C₁ (W/S)/V_trim against F(V) from trimmed hinge moments."""
    cond = navion_static.condition()
    st = navion_static.static
    c = coefficients(navion_static)
    e, s = st.elevator, st.surface

    def Ch(V):
        a, d = trim(c, weight_coefficient(cond, V))
        return e.Ch_alpha * (s.flow_factor * a + s.angle0) + e.Ch_de * d

    k = e.gearing * s.efficiency * e.S * e.cbar
    V0 = cond.V
    tab = -Ch(V0)  # the trim tab zeroes the force at V0

    def F(V):
        return k * 0.5 * cond.rho * V**2 * (Ch(V) + tab)

    h = 1e-3
    dF = (F(V0 + h) - F(V0 - h)) / (2 * h)
    assert stick_forces(c, cond, navion_static).dF_dV == pytest.approx(dF, rel=1e-6)


def test_forward_cg_limit_takes_the_full_up_elevator(navion_static):
    st = longitudinal_statics(navion_static)
    c = coefficients(navion_static).at(st.h_forward_limit)
    _, de = trim(c, 1.6)
    assert de == pytest.approx(math.radians(-25.0), abs=1e-12)
    assert st.h_forward_limit < st.h_cg


def test_zero_tail_load_mounting_angles(navion_static):
    cond = navion_static.condition()
    m = longitudinal_statics(navion_static).mounting
    sd = navion_static.static
    sd2 = replace(sd, h_cg=m.h_cg, wing=replace(sd.wing, incidence=m.i_w),
                  surface=replace(sd.surface, angle0=m.i_t - sd.surface.downwash0,
                                  Cm_ac_de=sd.surface.Cm_ac_de))
    c = from_components(sd2, cond.geometry.cbar, cond.geometry.S)
    a, de = trim(c, weight_coefficient(cond))
    assert a == pytest.approx(0.0, abs=1e-12) and de == pytest.approx(0.0, abs=1e-12)
    assert m.i_t == pytest.approx(0.03, rel=1e-12)  # i_t = ε0


def _wing(**kw):
    return Wing(**{"CL_alpha": 4.5, "h_ac": 0.25, "Cm_ac": 0.02, **kw})


def test_flying_wing_neutral_point_is_the_wing_ac():
    sd = StaticData(configuration="flying_wing", h_cg=0.20, wing=_wing(CL_de=0.4,
                                                                         Cm_ac_de=-0.3))
    c = from_components(sd, 2.0, 20.0)
    assert neutral_point_offset(c) == pytest.approx(0.05, rel=1e-12)
    # trimming at δ = 0 needs ℓ_w = (c̄/C_L) C_m,ac: C_L = C_m,ac/(h_ac − h) = 0.4
    a, d = trim(c, 0.02 / 0.05)
    assert d == pytest.approx(0.0, abs=1e-12)


def test_canard_stability_boundary():
    """Phillips (2010) ch. 4: C_mα < 0 iff V_c < (ℓ_w/c̄) a_w/(a_c (1 + dε_u/dα))."""
    cbar, S = 2.0, 20.0
    lw = 0.3  # wing AC 0.3 c̄ aft of the CG
    a_w, a_c, up = 4.5, 4.0, 0.1
    Vc_crit = lw * a_w / (a_c * (1 + up))
    Sc = 4.0
    arm = Vc_crit * S * cbar / Sc  # |ℓ_c| on the boundary
    for scale, stable in ((0.9, True), (1.1, False)):
        canard = Surface(kind="canard", S=Sc, CL_alpha=a_c, arm=-arm * scale,
                         flow_factor=1 + up, tau=1.0)
        sd = StaticData(configuration="canard", h_cg=0.0, wing=_wing(h_ac=lw), surface=canard)
        c = from_components(sd, cbar, S)
        assert (c.Cm_alpha < 0) is stable


def test_trim_table_over_speed_and_cg(navion_static):
    cond = navion_static.condition()
    c = coefficients(navion_static)
    speeds = np.linspace(0.8, 1.4, 4) * cond.V
    t = trim_table(c, cond, speeds, (0.15, 0.25))
    assert len(t.points) == 8 and t.cgs == (0.15, 0.25) and t.absolute
    for p in t.points:
        ch = c.at(p.h)
        assert ch.CL0 + ch.CL_alpha * p.alpha + ch.CL_de * p.delta_e == pytest.approx(p.CL)
        assert ch.Cm0 + ch.Cm_alpha * p.alpha + ch.Cm_de * p.delta_e == pytest.approx(0, abs=1e-12)
    # stable airplane: more up elevator (δe decreasing) at lower speed, more at forward CG
    fwd = [p.delta_e for p in t.at(0.15)]
    assert all(np.diff(fwd) > 0)
    assert all(a < b for a, b in zip(fwd, [p.delta_e for p in t.at(0.25)], strict=True))
    assert "delta_e deg" in str(t)


def test_singular_trim_matrix_is_an_error():
    sd = StaticData(configuration="flying_wing", h_cg=0.2, wing=_wing())  # no elevon
    with pytest.raises(DesignError, match="singular"):
        trim(from_components(sd, 2.0, 20.0), 0.5)


def test_unstable_airplane_is_flagged(navion_static):
    st = longitudinal_statics(navion_static)
    sd = navion_static.static
    dh = st.h_n + 0.05 - sd.h_cg  # move the CG aft: the tail arm (from the CG) shortens
    cbar = navion_static.condition().geometry.cbar
    aft = replace(navion_static, static=replace(
        sd, h_cg=sd.h_cg + dh, surface=replace(sd.surface, arm=sd.surface.arm - dh * cbar)))
    s2 = longitudinal_statics(aft)
    assert not s2.stable and s2.static_margin == pytest.approx(-0.05, rel=1e-9)
    assert "UNSTABLE" in str(s2)
    d = s2.to_dict()
    assert d["stable"] is False and d["h_n"] == pytest.approx(st.h_n)


def test_stick_force_curve_slope_is_the_gradient(navion_static):
    from fcsdesign.statics.longitudinal import stick_force_curve

    cond = navion_static.condition()
    c = coefficients(navion_static)
    V = cond.V
    F = stick_force_curve(c, cond, navion_static, [V - 1e-3, V, V + 1e-3])
    assert F[1] == pytest.approx(0.0, abs=1e-12)
    assert (F[2] - F[0]) / 2e-3 == pytest.approx(stick_forces(c, cond, navion_static).dF_dV,
                                                 rel=1e-6)
