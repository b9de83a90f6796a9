"""The coupled 6-DoF small-perturbation plant, x = [u v w p q r φ θ ψ] (9 states).

From, in this order of preference:

1. a published coupled matrix in the data file (a condition's ``coupled:`` block,
   ``form: matrices``), e.g. a rotorcraft hover model with inputs θ₀, θ₁c, θ₁s, θ_t
   (Padfield, *Helicopter Flight Dynamics*, 2nd ed. 2007, ch. 4);
2. the condition's longitudinal and lateral data, assembled block-diagonally with the heading
   kinematics ψ̇ = r sec θ0 (Etkin & Reid 1996 eq. 4.9,19): an airplane whose motions split,
   so its coupled modes are exactly the longitudinal and lateral ones.

A JSBSim linearization without the lon/lat split is :func:`fcsdesign.jsbsim.coupled.coupled_jsbsim`.
Outputs are the states. SI, rad.
"""

from __future__ import annotations

import numpy as np

from fcsdesign.aircraft.model import Aircraft, Condition
from fcsdesign.conventions import COUPLED_INPUTS, COUPLED_STATES
from fcsdesign.errors import DesignError
from fcsdesign.plant._common import select_inputs
from fcsdesign.plant.lateral import lateral_matrices
from fcsdesign.plant.longitudinal import longitudinal_matrices
from fcsdesign.plant.model import Plant, plant_origin

_LON = ("u", "w", "q", "theta")
_LAT = ("v", "p", "r", "phi")


def coupled_matrices(cond: Condition) -> tuple[np.ndarray, np.ndarray, tuple[str, ...]]:
    """(A, B, input names) on :data:`COUPLED_STATES`."""
    if cond.coupled_plant is not None:
        p = cond.coupled_plant
        return p.A, p.B, p.inputs
    if not (cond.has("longitudinal") and cond.has("lateral")):
        raise DesignError(f"condition {cond.name!r}: a coupled plant needs a coupled: block, "
                          "or both longitudinal and lateral data")
    Alon, Blon, ilon, _ = longitudinal_matrices(cond)
    Alat, Blat, ilat, _ = lateral_matrices(cond)
    idx = {s: COUPLED_STATES.index(s) for s in COUPLED_STATES}
    inputs = tuple(u for u in COUPLED_INPUTS if u in ilon or u in ilat)
    A = np.zeros((9, 9))
    B = np.zeros((9, len(inputs)))
    for states, Ax, Bx, ix in ((_LON, Alon, Blon, ilon), (_LAT, Alat, Blat, ilat)):
        rows = [idx[s] for s in states]
        A[np.ix_(rows, rows)] = Ax[:4, :4]
        for j, u in enumerate(ix):
            B[rows, inputs.index(u)] = Bx[:4, j]
    A[idx["psi"], idx["r"]] = 1.0 / np.cos(cond.theta0)
    return A, B, inputs


def coupled(aircraft: Aircraft | Condition, condition: str | None = None) -> Plant:
    """Named 9-state :class:`~fcsdesign.plant.model.Plant` [u v w p q r phi theta psi] of one
    condition (SI, rad), axis ``"coupled"``.

    Inputs are those the data has, in the order delta_e, delta_t, delta_a, delta_r, theta_0,
    theta_1c, theta_1s, theta_t; outputs equal the states. The equations are Etkin & Reid
    (1996) §4.9 without the longitudinal/lateral split (eq. 4.9,18-19 with the cross
    derivatives kept), or the file's published coupled matrix (``coupled: form: matrices``).

    Parameters
    ----------
    aircraft : Aircraft or Condition
        The aircraft (with ``condition``) or one of its conditions.
    condition : str, optional
        Condition name (default: the first in the file).

    Returns
    -------
    Plant
        States u, v, w [m/s], p, q, r [rad/s], phi, theta, psi [rad]; outputs the states.

    Raises
    ------
    DesignError
        When the matrices have non-finite entries.
    """
    cond = aircraft if isinstance(aircraft, Condition) else aircraft.condition(condition)
    A, B, have = coupled_matrices(cond)
    B, inputs = select_inputs(B, tuple(have), COUPLED_INPUTS)
    if not (np.all(np.isfinite(A)) and np.all(np.isfinite(B))):
        raise DesignError(f"coupled plant of condition {cond.name!r}: non-finite entries; "
                          "expected finite derivatives")
    n = len(COUPLED_STATES)
    origin = "matrices" if cond.coupled_plant is not None else plant_origin(cond, "longitudinal")
    return Plant(A, B, np.eye(n), np.zeros((n, B.shape[1])), states=list(COUPLED_STATES),
                 inputs=list(inputs), outputs=list(COUPLED_STATES), name="coupled",
                 aircraft=aircraft if isinstance(aircraft, Aircraft) else None, condition=cond,
                 axis="coupled", origin=origin)
