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

_GRID = 32  # first pass: the eigenvalues at 32 equal steps, in one batched call
_MIN_STEP = 1e-6
_MOVE = 0.3  # largest miss of a prediction, as a fraction of the distance to the nearest root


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
    grid = np.linspace(0.0, 1.0, _GRID + 1)
    eig_grid = np.linalg.eigvals(A0[None] + grid[1:, None, None] * D[None])
    if not np.all(np.isfinite(eig_grid)):
        return None
    velocity = np.zeros_like(lam)
    budget = [max_steps]
    for t0, t1, eig1 in zip(grid[:-1], grid[1:], eig_grid, strict=True):
        step = _advance(A0, D, lam, velocity, t0, t1, eig1, budget)
        if step is None:
            return None
        lam, velocity = step
    return lam


def _advance(A0, D, lam, velocity, t0, t1, eig1, budget):
    """(eigenvalues, velocity) at ``t1`` from ``t0``: one step when the eigenvalues ``eig1``
    at ``t1`` match the prediction, else halved steps (None when the budget runs out)."""
    t, h = t0, t1 - t0
    while t < t1:
        budget[0] -= 1
        if budget[0] < 0:
            return None
        h = min(h, t1 - t)
        end = t + h >= t1
        eig = eig1 if end else np.linalg.eigvals(A0 + (t + h) * D)
        if not np.all(np.isfinite(eig)):
            return None
        predicted = lam + velocity * h
        new = _match(predicted, eig)
        if h > _MIN_STEP and np.any(np.abs(new - predicted) > _MOVE * _separation(lam)):
            h /= 2.0
            continue
        velocity = (new - lam) / h
        lam, t = new, t1 if end else t + h
        h *= 2.0
    return lam, velocity


def _match(ref: np.ndarray, new: np.ndarray) -> np.ndarray:
    """``new`` reordered so that ``new[k]`` is the eigenvalue nearest ``ref[k]`` (jointly)."""
    # start-up time: scipy.optimize (0.9 s) only where a closed loop is followed
    from scipy.optimize import linear_sum_assignment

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
