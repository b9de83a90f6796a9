"""Eigenvalue continuation: follow each eigenvalue of A(t) = A0 + t (A1 − A0) from t = 0 to 1.

:func:`fcsdesign.analysis.modes.modes` uses it to name the modes of a closed loop by continuity
with those of the open loop as the loop gain grows from 0 (A0: the airframe and the controller
uncoupled, A1: the closed loop). The path is followed in adaptive steps. At each step the new
eigenvalues are matched to a linear prediction of the previous ones (so roots that cross keep
their identity) by a minimum-cost assignment (the Hungarian algorithm,
``scipy.optimize.linear_sum_assignment``), and a step is halved while any eigenvalue lands
farther from its prediction than a third of its distance to the nearest other one, so
neighbouring roots are not swapped. Where two real roots meet and leave the real axis as a
complex pair, each takes one member of the pair: the pair then carries both origins, which the
caller resolves.
"""

from __future__ import annotations

import numpy as np
from scipy.optimize import linear_sum_assignment

_FIRST_STEP = 0.02
_MAX_STEP = 0.05
_MIN_STEP = 1e-6
_MOVE = 0.3  # largest move per step, as a fraction of the distance to the nearest eigenvalue


def follow_eigenvalues(A0: np.ndarray, A1: np.ndarray, lam0: np.ndarray, *,
                       max_steps: int = 3000) -> np.ndarray | None:
    """The eigenvalues of ``A1``, in the order of the eigenvalues ``lam0`` of ``A0`` they
    continue along A(t) = A0 + t (A1 − A0); None when the path needs more than ``max_steps``
    steps (the caller then names the modes without continuity)."""
    A0, A1 = np.asarray(A0, float), np.asarray(A1, float)
    lam = np.asarray(lam0, complex).copy()
    D = A1 - A0
    if not np.any(D):
        return _match(lam, np.linalg.eigvals(A1))
    t, dt = 0.0, _FIRST_STEP
    velocity = np.zeros_like(lam)
    for _ in range(max_steps):
        if t >= 1.0:
            return lam
        h = min(dt, 1.0 - t)
        eig = np.linalg.eigvals(A0 + (t + h) * D)
        if not np.all(np.isfinite(eig)):
            return None
        predicted = lam + velocity * h
        new = _match(predicted, eig)
        if h > _MIN_STEP and np.any(np.abs(new - predicted) > _MOVE * _separation(lam)):
            dt = h / 2.0
            continue
        velocity = (new - lam) / h
        lam, t = new, t + h
        dt = min(1.5 * h, _MAX_STEP)
    return lam if t >= 1.0 else None


def _match(ref: np.ndarray, new: np.ndarray) -> np.ndarray:
    """``new`` reordered so that ``new[k]`` is the eigenvalue nearest ``ref[k]`` (jointly)."""
    rows, cols = linear_sum_assignment(np.abs(ref[:, None] - new[None, :]))
    out = np.empty_like(ref)
    out[rows] = new[cols]
    return out


def _separation(lam: np.ndarray) -> np.ndarray:
    """Distance from each eigenvalue to the nearest other one (floored for repeated roots)."""
    if len(lam) < 2:
        return np.full(len(lam), np.inf)
    d = np.abs(lam[:, None] - lam[None, :])
    np.fill_diagonal(d, np.inf)
    return np.maximum(d.min(axis=1), 1e-9 * (1.0 + np.abs(lam)))
