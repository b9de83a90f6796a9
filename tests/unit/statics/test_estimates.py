"""Tail-volume estimates (Etkin & Reid 1996 ch. 5) evaluated by hand for the test geometry."""

from __future__ import annotations

import pytest

import fcsdesign
from fcsdesign.errors import DesignError
from fcsdesign.statics import estimates
from tests.conftest import DATA


def test_tail_volume_estimates(navion_static):
    t = estimates(navion_static)
    S, c, b = 184.0, 5.7, 33.4  # Navion ft (Nelson 1998 Appendix B)
    VH = 43.0 * 16.0 / (S * c)
    k = 2 * 0.9 * 4.0 * VH
    assert t.get("CZ_q").estimate == pytest.approx(-1.1 * k, rel=1e-12)
    assert t.get("Cm_q").estimate == pytest.approx(-1.1 * k * 16.0 / c, rel=1e-12)
    assert t.get("CZ_alphadot").estimate == pytest.approx(-k * 0.4, rel=1e-12)
    assert t.get("Cm_alphadot").estimate == pytest.approx(-k * 0.4 * 16.0 / c, rel=1e-12)
    VV = 14.7 * 16.0 / (S * b)
    kf = 0.95 * 3.0
    assert t.get("Cn_beta").estimate == pytest.approx(kf * VV * 0.9, rel=1e-12)
    assert t.get("Cn_r").estimate == pytest.approx(-kf * VV * 2 * 16.0 / b, rel=1e-12)
    assert t.get("Cn_dr").estimate == pytest.approx(-kf * 0.5 * VV, rel=1e-12)
    # beside the file's values (Nelson Appendix B: C_mq = -9.96, C_Zq = -C_Lq = -3.8)
    assert t.get("Cm_q").file_value == pytest.approx(-9.96, rel=1e-9)
    assert t.get("CZ_q").file_value == pytest.approx(-3.8, rel=1e-9)
    assert t.get("Cn_beta").file_value == pytest.approx(0.0701, rel=1e-9)
    assert t.get("CX_u").file_value == pytest.approx(-0.10, rel=1e-9)
    # propeller at constant power: C_Tu = -3 C_T0, C_T0 = C_D0 (level), no Mach term
    assert t.get("CX_u").estimate == pytest.approx(-3 * 0.05, rel=1e-12)
    assert t.get("Cm_q").ratio == pytest.approx(t.get("Cm_q").estimate / -9.96)
    assert "Cm_q" in str(t) and t.to_dict()["rows"]


def test_estimates_need_a_static_section():
    with pytest.raises(DesignError, match="static: section"):
        estimates(fcsdesign.load_aircraft(DATA / "navion.yaml"))
