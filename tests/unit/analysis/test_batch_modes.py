"""Modal identification of stacked closed loops: fcsdesign.modes per point (the reference,
called unchanged) and the named-mode arrays a sweep stores."""

from __future__ import annotations

import numpy as np

from fcsdesign import lateral, modes
from fcsdesign.aircraft.uncertainty import default_uncertainty
from fcsdesign.analysis.batch import CompiledDiagram, StackedSS, batch_modes, mode_arrays
from fcsdesign.architectures.yaw_damper import yaw_damper
from fcsdesign.plant.perturbed import perturbed_plants


def test_batch_modes_equal_modes_per_point(b747):
    """The yaw damper's closed loops over 5 perturbed airframes: the same ModeTable as modes()
    of Architecture.closed_loop, and the Dutch-roll arrays hold its omega_n and zeta."""
    plant = lateral(b747)
    plants = perturbed_plants(plant, b747.condition(), default_uncertainty().sample(5, seed=9))
    cd = CompiledDiagram.from_architecture(yaw_damper(plant, 1.055, 3.0, actuator_tau=0.1))
    tables = batch_modes(cd.closed_loop(plants))
    dr = mode_arrays(tables, "dutch_roll")
    for i, t in enumerate(tables):
        ref = modes(yaw_damper(plants.system(i), 1.055, 3.0, actuator_tau=0.1).closed_loop)
        assert [m.name for m in t.modes] == [m.name for m in ref.modes]
        np.testing.assert_allclose(np.sort_complex(np.array(t.eigenvalues)),
                                   np.sort_complex(np.array(ref.eigenvalues)), rtol=1e-9)
        assert dr.found[i]
        assert dr.omega_n[i] == ref.dutch_roll.omega_n
        assert dr.zeta[i] == ref.dutch_roll.zeta


def test_points_with_a_reason_have_no_table(b747):
    plant = lateral(b747)
    A = np.stack([np.asarray(plant.A), np.full((4, 4), np.nan)])
    s = StackedSS(A, np.zeros((2, 4, 0)), np.zeros((2, 0, 4)), np.zeros((2, 0, 0)),
                  tuple(plant.state_labels), (), (), reason=("", "not built"))
    tables = batch_modes(s)
    assert tables[1] is None and tables[0].dutch_roll is not None
    arr = mode_arrays(tables, "dutch_roll")
    assert arr.found.tolist() == [True, False] and np.isnan(arr.zeta[1])
    assert arr.to_dict()["zeta"][1] is None
