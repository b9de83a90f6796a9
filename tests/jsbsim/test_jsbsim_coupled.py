"""JSBSim's full linearization as one coupled 9-state plant (no lon/lat split).

For the 737 in straight, wings-level cruise (JSBSim 1.3.3 model '737', 35 000 ft, 450 kt)
the coupled plant's modes must be the split plants' modes (issue 9's reduction keeps the
lon/lat blocks; the cross terms are Earth rotation, engine torque and gyroscopics), and the
coupling measure of every mode is small.
"""

from __future__ import annotations

import numpy as np
import pytest

pytest.importorskip("jsbsim", reason="needs the optional jsbsim extra")

import fcsdesign  # noqa: E402
from fcsdesign.analysis.coupled_modes import coupled_modes  # noqa: E402
from fcsdesign.conventions import COUPLED_STATES  # noqa: E402
from fcsdesign.jsbsim import linearize  # noqa: E402
from fcsdesign.jsbsim.coupled import coupled_jsbsim  # noqa: E402

pytestmark = pytest.mark.jsbsim


@pytest.fixture(scope="module")
def lin():
    return linearize("737", altitude_ft=35000.0, speed_kt=450.0)


def test_737_coupled_modes_match_the_split_plants(lin):
    sys = coupled_jsbsim(lin)
    assert tuple(sys.state_labels) == COUPLED_STATES
    t = coupled_modes(sys)
    for table in (fcsdesign.modes(lin.longitudinal), fcsdesign.modes(lin.lateral)):
        for m in table.modes:
            cm = t.get(m.name)
            assert cm is not None, m.name
            err = max(abs(x - y) / abs(y) for x, y in zip(cm.mode.eigenvalues, m.eigenvalues,
                                                          strict=True))
            assert err < 1e-3, (m.name, err)  # 0.1 %: the cross terms are tiny in cruise
            assert cm.coupling < 0.01
    # the split plants are the diagonal blocks of the coupled one
    lon = [COUPLED_STATES.index(s) for s in ("u", "w", "q", "theta")]
    assert np.allclose(np.asarray(sys.A)[np.ix_(lon, lon)], lin.longitudinal.A, rtol=1e-9,
                       atol=1e-12)
