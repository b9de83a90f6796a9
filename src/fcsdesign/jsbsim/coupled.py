"""JSBSim's full linearization as one coupled 9-state plant, without the lon/lat split.

From the matrices of :func:`fcsdesign.jsbsim.linearize.linearize_trimmed` (``A_used``:
FCS feedback removed unless kept): the engine-speed states are residualised and Latitude,
Longitude and Alt truncated, as in :mod:`fcsdesign.jsbsim.reduce`, but every cross term
between [Vt, Alpha, Q, Theta] and [Beta, P, R, Phi, Psi] is kept. The states are then mapped
with the transformations of that module (longitudinal and lateral blocks, stability or body
axes) plus the heading: Δψ_s = Δψ_b − (sin α0/cos γ0) Δφ_b in stability axes.
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np

from fcsdesign.conventions import COUPLED_STATES
from fcsdesign.jsbsim.linearize import JSBSimLinearization
from fcsdesign.jsbsim.reduce import (
    FAST_PREFIX,
    LAT_JSB,
    LON_JSB,
    _index,
    lateral_transform,
    longitudinal_transform,
    residualize,
)

_KEEP = LON_JSB + LAT_JSB + ("Psi",)
_MAPPED = ("u", "w", "q", "theta", "v", "p", "r", "phi", "psi")
_INPUTS = (("delta_e", "DeCmd"), ("delta_t", "ThtlCmd"), ("delta_a", "DaCmd"),
           ("delta_r", "DrCmd"))


def coupled_matrices_jsbsim(lin: JSBSimLinearization) -> tuple[np.ndarray, np.ndarray]:
    """(A, B) on :data:`COUPLED_STATES` (SI, rad) with inputs delta_e, delta_t, delta_a,
    delta_r (surfaces per rad, throttle per unit command)."""
    x = lin.x_names
    keep = _index(x, _KEEP, "coupled")
    fast = [i for i, n in enumerate(x) if n.startswith(FAST_PREFIX)]
    scale = [lin.surface_gains.get(name, 1.0) for name, _ in _INPUTS]
    Bu = lin.B_full[:, [lin.u_names.index(c) for _, c in _INPUTS]] / np.asarray(scale)
    Ar, Br = residualize(lin.A_used, Bu, keep, fast)
    tr = lin.trim
    T = np.zeros((9, 9))
    T[:4, :4] = longitudinal_transform(tr.V, tr.alpha, lin.axes)
    T[4:8, 4:8] = lateral_transform(tr.V, tr.alpha, tr.theta, "v", lin.axes)
    T[8, 8] = 1.0
    if lin.axes == "stability":
        T[8, 7] = -math.sin(tr.alpha) / math.cos(tr.theta - tr.alpha)
    A = T @ Ar @ np.linalg.inv(T)
    B = T @ Br
    order = [_MAPPED.index(s) for s in COUPLED_STATES]
    return A[np.ix_(order, order)], B[order]


def coupled_jsbsim(lin: JSBSimLinearization) -> Any:
    """The named 9-state ``control.StateSpace`` [u v w p q r phi theta psi] of a JSBSim
    linearization, every lon/lat cross term kept."""
    import control

    A, B = coupled_matrices_jsbsim(lin)
    inputs = [name for name, _ in _INPUTS]
    return control.ss(A, B, np.eye(9), np.zeros((9, 4)), states=list(COUPLED_STATES),
                      inputs=inputs, outputs=list(COUPLED_STATES), name="coupled")
