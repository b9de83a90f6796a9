"""Aerodynamic centre and C_m,ac of a wing-body from wind-tunnel lift and moment data.

With C_L = a (α − α_L0) and C_m,cg = C_m,ac + C_L (h − h_ac) (Nelson, *Flight Stability and
Automatic Control*, 2nd ed. 1998, ch. 2; Etkin & Reid 1996 ch. 2): two moment readings give
dC_m/dC_L = h − h_ac, so h_ac = h − dC_m/dC_L, C_m,ac = C_m,1 − C_L,1 (h − h_ac) and
C_mα = a dC_m/dC_L; C_mα > 0 is statically unstable.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from fcsdesign.errors import DesignError


@dataclass(frozen=True)
class WingBodyTest:
    """Result of the wing-body test reduction (a per rad, positions in c̄)."""

    CL_alpha: float
    dCm_dCL: float
    h_ac: float
    Cm_ac: float
    Cm_alpha: float
    stable: bool

    def to_dict(self) -> dict:
        return dict(self.__dict__)

    def __str__(self) -> str:
        verdict = "stable" if self.stable else "statically UNSTABLE (C_malpha > 0)"
        return (f"a = {self.CL_alpha:.4f} /rad, dC_m/dC_L = {self.dCm_dCL:.4f}, h_ac = "
                f"{self.h_ac:.4f}, C_m,ac = {self.Cm_ac:.4f}, C_malpha = {self.Cm_alpha:.4f} /rad "
                f"({verdict})")


def wing_body_from_test(*, alpha_L0_deg: float, alpha_deg: float, CL: float,
                        moments: tuple[tuple[float, float], tuple[float, float]],
                        h_cg: float) -> WingBodyTest:
    """Reduce test data: zero-lift angle, one (α, C_L) point and two (α, C_m,cg) readings."""
    if alpha_deg == alpha_L0_deg:
        raise DesignError("the lift reading is at the zero-lift angle; expected another angle")
    a = CL / math.radians(alpha_deg - alpha_L0_deg)
    (a1, m1), (a2, m2) = moments
    if a1 == a2:
        raise DesignError("the two moment readings are at one angle; expected two angles")
    CL1, CL2 = (a * math.radians(x - alpha_L0_deg) for x in (a1, a2))
    slope = (m2 - m1) / (CL2 - CL1)
    h_ac = h_cg - slope
    Cm_ac = m1 - CL1 * (h_cg - h_ac)
    Cma = a * slope
    return WingBodyTest(a, slope, h_ac, Cm_ac, Cma, bool(Cma < 0))
