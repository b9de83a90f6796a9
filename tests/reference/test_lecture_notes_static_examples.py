"""Static-stability examples of the lecture notes, reproduced from their printed inputs.

Sources (named by lecture notes and section title, as printed there):
* "Lecturenote F13" (Nelson-based lecture notes), section "Contribution of Aircraft
  Components", "Wing contribution" example:
  the wing-body wind-tunnel example — "Lift is zero at a geometric angle of attack of
  α = −1.5°. At α = 5°, C_L = 0.52. At α = 1° and 7.88°, the moment coefficients about the CG
  are −0.01 and 0.05. The CG is located at 0.35 c̄. Calculate the location of the aerodynamic
  center and C_m,ac." The printed solution lost its numbers but ends "No good!" (unstable);
  the answer h_ac = 0.241, C_m,ac = −0.0318 follows from C_m,cg = C_m,ac + C_L (h − h_ac).
* "FWD 2 – Stability & Control" slides (after Phillips, *Mechanics of Flight*, 2nd ed. 2010,
  ch. 4), section "Effect of Airspeed and CG Location on Trim": W = 2700 lb, S_w = 180 ft²,
  S_t = 36 ft², c̄_w = 5.45 ft, c̄_t = 3 ft, C_Lα,w = 4.44, C_Lα,t = 3.97, C_m,ac,t,δe = −0.55,
  η_t = 1.0, ∂ε/∂α = 0.44, ε_d,0 = 0.04041, ε_e = 0.60, α_L0,w = −2.2°, C_m,ac,w = −0.053 (the
  arms ℓ_w and ℓ_t are not printed); its trim-matrix entries C_Lα = C_Lα,w + η (S_t/S_w)
  C_Lα,t (1 − ∂ε/∂α) = 4.885 /rad and C_Lδe = η (S_t/S_w) C_Lα,t ε_e = 0.476 /rad.
"""

from __future__ import annotations

import math

import pytest

from fcsdesign.aircraft.static_model import StaticData, Surface, Wing
from fcsdesign.statics import from_components, neutral_point_offset, wing_body_from_test
from fcsdesign.units import FT


def test_wing_body_wind_tunnel_example_lecturenote_f13():
    r = wing_body_from_test(alpha_L0_deg=-1.5, alpha_deg=5.0, CL=0.52,
                            moments=((1.0, -0.01), (7.88, 0.05)), h_cg=0.35)
    assert r.CL_alpha * math.pi / 180 == pytest.approx(0.08, rel=1e-12)  # 0.08 per degree
    assert r.dCm_dCL == pytest.approx(0.1090, abs=5e-5)
    assert round(r.h_ac, 3) == 0.241  # the notes' answer, 3 printed digits
    assert round(r.Cm_ac, 4) == -0.0318
    assert r.Cm_alpha * math.pi / 180 == pytest.approx(0.00872, abs=5e-6)  # per degree
    assert r.Cm_alpha > 0 and not r.stable  # "No good!": statically unstable
    assert "UNSTABLE" in str(r)


def _phillips_2700lb(lt_ft: float, lw_ft: float) -> StaticData:
    """The 2700-lb example's components; the arms are not printed, so they are parameters."""
    cbar = 5.45
    h_cg = 0.25
    wing = Wing(CL_alpha=4.44, h_ac=h_cg + lw_ft / cbar, Cm_ac=-0.053,
                alpha_L0=math.radians(-2.2))
    tail = Surface(kind="tail", S=36.0 * FT**2, CL_alpha=3.97, arm=lt_ft * FT, efficiency=1.0,
                   flow_factor=1.0 - 0.44, angle0=-0.04041, tau=0.60, cbar=3.0 * FT,
                   Cm_ac_de=-0.55, downwash0=0.04041)
    return StaticData(configuration="wing_tail", h_cg=h_cg, wing=wing, surface=tail)


@pytest.mark.parametrize("lt_ft,lw_ft", [(14.0, 0.5), (16.0, -0.2), (12.0, 0.0)])
def test_2700lb_wing_tail_trim_matrix_fwd2_slides(lt_ft, lw_ft):
    c = from_components(_phillips_2700lb(lt_ft, lw_ft), 5.45 * FT, 180.0 * FT**2)
    assert round(c.CL_alpha, 3) == 4.885  # printed 4.885 /rad (exact 4.88464)
    assert c.CL_alpha == pytest.approx(4.88464, abs=1e-12)
    assert round(c.CL_de, 3) == 0.476  # printed 0.476 /rad (exact 0.47640)
    assert c.CL_de == pytest.approx(0.47640, abs=1e-12)
    # the moment rows do depend on the arms (Phillips eq. for C_mα and C_mδe)
    lt, lw = lt_ft / 5.45, lw_ft / 5.45
    assert c.Cm_alpha == pytest.approx(-lw * 4.44 - 0.2 * lt * 3.97 * 0.56, rel=1e-12)
    assert c.Cm_de == pytest.approx(0.2 * 3.0 / 5.45 * -0.55 - 0.2 * lt * 3.97 * 0.60, rel=1e-12)
    # stick-fixed static margin ℓ_np/c̄ with C_mα = −(ℓ_np/c̄) C_Lα (Phillips): the ratio of
    # the wing + tail pitch stiffness to the wing + tail lift slope
    lnp = (lw * 4.44 + 0.2 * lt * 3.97 * 0.56) / (4.44 + 0.2 * 3.97 * 0.56)
    assert neutral_point_offset(c) == pytest.approx(lnp, rel=1e-12)
