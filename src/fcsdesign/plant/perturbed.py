"""N perturbed plants at once: the stacked (A, B, C, D) of a plant under uncertainty samples.

The fast path of the Monte Carlo sweep: instead of building a perturbed
:class:`~fcsdesign.aircraft.model.Condition` and calling :func:`fcsdesign.longitudinal` /
:func:`fcsdesign.lateral` per sample, the equations of motion are assembled for every sample
at once, ``E x' = A' x + B' c`` (Etkin & Reid 1996 §4.9, eqs. 4.9,18-19 with the primed
inertias of eq. 4.9,20; the same equations as :mod:`fcsdesign.plant.longitudinal` and
:mod:`fcsdesign.plant.lateral`), solved with batched ``numpy.linalg.solve``. A published
(``form: matrices``) axis is perturbed entry by entry
(:func:`fcsdesign.aircraft.uncertainty.perturbed_data`).

The nominal plant supplies everything the samples do not change: the output equations, the
sideslip scaling (``beta`` states), the heading/altitude rows. Outputs built from the state
derivative (``ay = v' + U0 r - W0 p - g cos(theta0) phi``, ``nz = (U0 q - w' - g sin(theta0)
theta)/g``) follow the perturbed rows: ``C = C_0 + F (A - A_0)``, ``D = D_0 + F (B - B_0)``
with ``F`` selecting ``v'`` (times V for a ``beta`` state) or ``-w'/g``. Gust inputs are not
supported here (build those plants one by one).
"""

from __future__ import annotations

import math

import control as ct
import numpy as np

from fcsdesign.aircraft.model import Condition
from fcsdesign.aircraft.uncertainty import PerturbedData, Samples, perturbed_data
from fcsdesign.conventions import (
    LATERAL_GUSTS,
    LATERAL_INPUTS,
    LONGITUDINAL_GUSTS,
    LONGITUDINAL_INPUTS,
)
from fcsdesign.errors import DesignError
from fcsdesign.plant.stacked import StackedSS


def _axis(plant: ct.StateSpace) -> str:
    states = tuple(plant.state_labels)[:4]
    if states == ("u", "w", "q", "theta"):
        axis = "longitudinal"
    elif states in (("v", "p", "r", "phi"), ("beta", "p", "r", "phi")):
        axis = "lateral"
    else:
        raise DesignError(f"perturbed_plants: plant states {list(plant.state_labels)}; "
                          "expected a plant from fcsdesign.longitudinal (u, w, q, theta[, h]) "
                          "or fcsdesign.lateral (v|beta, p, r, phi[, psi])")
    gusts = set(LONGITUDINAL_GUSTS) | set(LATERAL_GUSTS)
    if gusts & set(plant.input_labels):
        raise DesignError(f"perturbed_plants: plant inputs {list(plant.input_labels)} include "
                          "gust inputs; expected a plant built without gusts=True")
    return axis


def _col(d, key: str, N: int) -> np.ndarray:
    return d[key] if key in d else np.zeros(N)


def _longitudinal(cond: Condition, data: PerturbedData):
    d, N = data.derivatives, len(data)
    g = {k: _col(d, k, N) for k in ("X_u", "X_w", "X_q", "X_wdot", "Z_u", "Z_w", "Z_q",
                                    "Z_wdot", "M_u", "M_w", "M_q", "M_wdot", "X_de", "Z_de",
                                    "M_de", "X_dt", "Z_dt", "M_dt")}
    m, Iy = data.mass, data.inertia[:, 1]
    th, U0, W0, grav = cond.theta0, cond.U0, cond.W0, cond.g
    E = np.zeros((N, 4, 4))
    E[:, 0, 0], E[:, 0, 1] = m, -g["X_wdot"]
    E[:, 1, 1] = m - g["Z_wdot"]
    E[:, 2, 1], E[:, 2, 2] = -g["M_wdot"], Iy
    E[:, 3, 3] = 1.0
    Ap = np.zeros((N, 4, 4))
    Ap[:, 0] = np.stack([g["X_u"], g["X_w"], g["X_q"] - m * W0, -m * grav * math.cos(th)], 1)
    Ap[:, 1] = np.stack([g["Z_u"], g["Z_w"], g["Z_q"] + m * U0, -m * grav * math.sin(th)], 1)
    Ap[:, 2, :3] = np.stack([g["M_u"], g["M_w"], g["M_q"]], 1)
    Ap[:, 3, 2] = 1.0
    Bp = np.zeros((N, 4, 2))
    Bp[:, :3, 0] = np.stack([g["X_de"], g["Z_de"], g["M_de"]], 1)
    Bp[:, :3, 1] = np.stack([g["X_dt"], g["Z_dt"], g["M_dt"]], 1)
    return np.linalg.solve(E, Ap), np.linalg.solve(E, Bp), LONGITUDINAL_INPUTS


def _lateral(cond: Condition, data: PerturbedData):
    d, N = data.derivatives, len(data)
    g = {k: _col(d, k, N) for k in ("Y_v", "Y_p", "Y_r", "L_v", "L_p", "L_r", "N_v", "N_p",
                                    "N_r", "Y_da", "Y_dr", "L_da", "L_dr", "N_da", "N_dr")}
    m = data.mass
    Ix, Iz, Ixz = data.inertia[:, 0], data.inertia[:, 2], data.inertia[:, 3]
    U0, W0, th, grav = cond.U0, cond.W0, cond.theta0, cond.g
    kin = np.zeros((4, 4))
    kin[0, 1], kin[0, 2], kin[0, 3] = W0, -U0, grav * math.cos(th)
    kin[3, 1], kin[3, 2] = 1.0, math.tan(th)
    E = np.zeros((N, 4, 4))
    E[:, 0, 0], E[:, 1, 1], E[:, 1, 2] = m, Ix, -Ixz
    E[:, 2, 1], E[:, 2, 2], E[:, 3, 3] = -Ixz, Iz, 1.0
    Ap = E @ kin
    Ap[:, 0, :3] += np.stack([g["Y_v"], g["Y_p"], g["Y_r"]], 1)
    Ap[:, 1, :3] += np.stack([g["L_v"], g["L_p"], g["L_r"]], 1)
    Ap[:, 2, :3] += np.stack([g["N_v"], g["N_p"], g["N_r"]], 1)
    Bp = np.zeros((N, 4, 2))
    Bp[:, :3, 0] = np.stack([g["Y_da"], g["L_da"], g["N_da"]], 1)
    Bp[:, :3, 1] = np.stack([g["Y_dr"], g["L_dr"], g["N_dr"]], 1)
    return np.linalg.solve(E, Ap), np.linalg.solve(E, Bp), LATERAL_INPUTS


def airframe_matrices(cond: Condition, data: PerturbedData, axis: str
                      ) -> tuple[np.ndarray, np.ndarray, tuple[str, ...]]:
    """Stacked 4-state ``(A (N, 4, 4), B (N, 4, m), input names)`` of ``axis``: the batched
    counterpart of ``longitudinal_matrices`` / ``lateral_matrices``."""
    if axis in data.published:
        A, B = data.published[axis]
        p = cond.longitudinal_plant if axis == "longitudinal" else cond.lateral_plant
        return A[:, :4, :4], B[:, :4], tuple(p.inputs)
    if not cond.has(axis):
        raise DesignError(f"condition {cond.name!r}: no {axis} data")
    return _longitudinal(cond, data) if axis == "longitudinal" else _lateral(cond, data)


def perturbed_plants(plant: ct.StateSpace, condition: Condition, samples: Samples
                     ) -> StackedSS:
    """The plant under every sample, stacked; ``plant`` is the nominal plant built by
    :func:`fcsdesign.longitudinal` or :func:`fcsdesign.lateral` from ``condition`` (options
    ``sideslip``, ``heading``, ``altitude`` are read from its states). Each sample equals
    building the plant from ``perturb(condition, samples, i)``; a non-physical sample has
    NaN matrices and its reason."""
    axis = _axis(plant)
    data = perturbed_data(condition, samples)
    nominal = perturbed_data(condition, samples.model.nominal())
    A4n, _, _ = airframe_matrices(condition, nominal, axis)
    A0, B0 = np.asarray(plant.A, float), np.asarray(plant.B, float)
    C0, D0 = np.asarray(plant.C, float), np.asarray(plant.D, float)
    states, inputs, outputs = (tuple(plant.state_labels), tuple(plant.input_labels),
                               tuple(plant.output_labels))
    V = condition.V
    T = np.ones(4)
    if states[0] == "beta":
        T[0] = 1.0 / V
    if not np.allclose((T[:, None] * A4n[0]) / T[None, :], A0[:4, :4], rtol=1e-9,
                       atol=1e-12 * max(1.0, float(np.abs(A0).max()))):
        raise DesignError(f"perturbed_plants: the plant does not match condition "
                          f"{condition.name!r} (its A differs from the condition's "
                          f"{axis} equations); expected the nominal plant of that condition")
    N = len(samples)
    bad = np.array([bool(r) for r in data.reason])
    A4, B4, have = airframe_matrices(condition, data, axis)
    cols = [have.index(u) for u in inputs if u in have]
    if len(cols) != len(inputs):
        raise DesignError(f"perturbed_plants: plant inputs {list(inputs)}; the condition's "
                          f"{axis} data has {list(have)}")
    A = np.broadcast_to(A0, (N,) + A0.shape).copy()
    B = np.broadcast_to(B0, (N,) + B0.shape).copy()
    A[:, :4, :4] = (T[None, :, None] * A4) / T[None, None, :]
    B[:, :4, :] = T[None, :, None] * B4[:, :, cols]
    F = np.zeros((len(outputs), len(states)))
    if "ay" in outputs:  # ay = v' + ...; v = V beta
        F[outputs.index("ay"), 0] = V if states[0] == "beta" else 1.0
    if "nz" in outputs:  # nz = (U0 q - w' - g sin(theta0) theta) / g
        F[outputs.index("nz"), 1] = -1.0 / condition.g
    C = C0[None] + F[None] @ (A - A0[None])
    D = D0[None] + F[None] @ (B - B0[None])
    if bad.any():
        for X in (A, B, C, D):
            X[bad] = np.nan
    return StackedSS(A, B, C, D, states, inputs, outputs, name=str(plant.name),
                     reason=data.reason)
