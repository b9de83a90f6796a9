"""Mode names at N points by continuity from one reference point whose roots are named.

The scalar path names the modes of a closed loop by following every root from the uncoupled
airframe to the closed loop (:mod:`fcsdesign.analysis.continuation`), some 12 ms a point. A
Monte Carlo point is a small perturbation of a nominal closed loop that has been named that
way, so here each of its roots carries the origin (the continuation label) of the nominal
root it continues along ``A(t) = A0 + t (A_i - A0)``, followed for all points at once:
``steps`` equal steps, the eigenvalues of every point at a step in one batched call, each
root matched to the linear prediction of its previous position, with the acceptance rule of
the scalar continuation (every root within ``0.3`` of its distance to the nearest other root
from its prediction, and the match one-to-one). The first step predicts with the exact
first-order sensitivity of each simple root, ``dlambda_k/dt = w_k (A_i - A0) v_k`` (``w_k``
the rows of ``V0^-1``; Wilkinson, *The Algebraic Eigenvalue Problem*, 1965, §2.8), the later
ones with the secant of the step before. First in 2 steps; a point that breaks the rule is
followed again in 32 (the scalar continuation's first grid); a point that breaks it again is
reported (``ok`` False) and named by the scalar path. (A direct one-step match is not
enough: two roots that pass through each other on the path would keep their starting labels,
tests/unit/analysis/test_batch_naming.py.)

Most points need no path at all: in ``A0``'s eigenbasis (``V0`` scaled so that the rows of
``W0 = V0^-1`` have unit norm) ``A(t)`` is ``M0 + t E_i``, ``M0 = W0 A0 V0`` (diagonal up
to round-off), ``E_i = W0 (A_i - A0) V0``. For every t in [0, 1] its Gershgorin disc k
(centre ``M0_kk + t E_kk``, radius the off-diagonal row sum, at most ``R_k = sum_j |M0_kj| +
|E_kj|``) lies inside the disc of centre ``M0_kk + E_kk / 2`` and radius ``|E_kk| / 2 +
R_k``. Where these n discs are pairwise disjoint, each Gershgorin disc holds exactly one
eigenvalue at every t (Gershgorin's theorem: a component of m discs holds m eigenvalues),
which by continuity is the root that starts at ``lam0_k``: the eigenvalue of ``A_i`` in disc
k at t = 1 continues ``lam0_k``, a proof where the stepped rule is a test (roots that pass
through each other have overlapping discs). Only the other points are followed by steps.
The labels then go to
:func:`fcsdesign.analysis.modes.modes` (``labels=``), which names the modes from them exactly
as it does from its own continuation (participation breaking ties).

Both paths name a root by continuity, along different paths (coupling at fixed airframe,
airframe perturbation at fixed coupling); they agree unless roots collide in between, which
the acceptance rule guards against. The equality test (tests/unit/design/test_batch.py)
checks agreement with the scalar path point by point.
"""

from __future__ import annotations

import numpy as np

from fcsdesign.analysis.mode_identification import participation

_MOVE = 0.3  # as fcsdesign.analysis.continuation._MOVE
_STEPS = (2, 32)  # coarse path, then the scalar continuation's first grid
_KAPPA_SENS = 1e6  # above this eigenvector condition number, no certificate, no sensitivity
_CERT_SLACK = 1e-9  # relative margin of the certificate's disjointness and membership tests


def separation(lam: np.ndarray) -> np.ndarray:
    """(M, n): distance from each eigenvalue to the nearest other one of its row (floored for
    repeated roots as in the scalar continuation)."""
    n = lam.shape[1]
    if n < 2:
        return np.full(lam.shape, np.inf)
    d = np.abs(lam[:, :, None] - lam[:, None, :])
    d[:, np.arange(n), np.arange(n)] = np.inf
    return np.maximum(d.min(axis=2), 1e-9 * (1.0 + np.abs(lam)))


def _match(prev: np.ndarray, velocity: np.ndarray, h: float, new: np.ndarray
           ) -> tuple[np.ndarray, np.ndarray]:
    """``new`` reordered to follow ``prev`` (rows of points), and whether the step passes the
    acceptance rule (one-to-one nearest match within _MOVE of the separation)."""
    pred = prev + velocity * h
    D = np.abs(pred[:, :, None] - new[:, None, :])
    j = D.argmin(axis=2)
    n = prev.shape[1]
    one_to_one = (np.sort(j, axis=1) == np.arange(n)[None, :]).all(axis=1)
    miss = np.take_along_axis(D, j[:, :, None], axis=2)[:, :, 0]
    with np.errstate(invalid="ignore"):
        ok = one_to_one & (miss <= _MOVE * separation(prev)).all(axis=1) & \
            np.isfinite(new).all(axis=1)
    return np.take_along_axis(new, j, axis=1), ok


def eigenbasis(A0: np.ndarray, lam0: np.ndarray) -> tuple[np.ndarray, np.ndarray] | None:
    """``V0`` and ``W0 = V0^-1`` of ``A0``, columns in ``lam0``'s order, the rows of ``W0`` of
    unit norm (module docstring); None when ``A0``'s eigenvectors are ill-conditioned (a
    repeated root has no first-order sensitivity)."""
    n = A0.shape[0]
    try:
        lam_e, V0 = np.linalg.eig(A0)
        W0 = np.linalg.inv(V0)
    except np.linalg.LinAlgError:
        return None
    order = np.abs(lam0[:, None] - lam_e[None, :]).argmin(axis=1)  # lam0's order
    if n and (np.sort(order) != np.arange(n)).any() or \
            not np.linalg.norm(V0) * np.linalg.norm(W0) <= _KAPPA_SENS:
        return None
    V0, W0 = V0[:, order], W0[order]
    scale = np.linalg.norm(W0, axis=1)
    return V0 * scale[None, :], W0 / scale[:, None]


def _dist2(x: np.ndarray, y: np.ndarray) -> np.ndarray:
    """(N, n, m): ``|x_k - y_j|^2`` of the rows of x (N, n) and y (N, m)."""
    return (x.real[:, :, None] - y.real[:, None, :]) ** 2 + \
        (x.imag[:, :, None] - y.imag[:, None, :]) ** 2


def certified(M0: np.ndarray, E: np.ndarray, lam: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """The Gershgorin certificate (module docstring) of N points: the index into ``lam0`` of
    the root each of ``lam`` (N, n) continues, and whether the discs proved it (rows where
    not: -1)."""
    N, n = lam.shape
    origin = np.full((N, n), -1, int)
    if n == 0:
        return origin, np.ones(N, bool)
    eye = np.eye(n, dtype=bool)
    m0 = np.diag(M0)
    e = np.einsum("nkk->nk", E)
    aE = np.abs(E)
    ae = np.einsum("nkk->nk", aE)
    R = np.abs(np.where(eye, 0.0, M0)).sum(axis=1)[None, :] + aE.sum(axis=2) - ae
    c, rho = m0 + 0.5 * e, 0.5 * ae + R
    # pairwise disjoint, with a margin far above the round-off of the computed basis
    ac = np.abs(c)
    need = rho[:, :, None] + rho[:, None, :] + \
        _CERT_SLACK * (1.0 + ac[:, :, None] + ac[:, None, :])
    ok = ((_dist2(c, c) > need * need) | eye).all(axis=(1, 2))
    # t = 1: disc k (centre M0_kk + E_kk, radius at most R_k, inside the disc above) holds
    # the root nearest its centre, up to round-off
    c1 = m0 + e
    d2 = _dist2(c1, lam)  # (N, disc, root)
    j = d2.argmin(axis=2)
    reach = R + _CERT_SLACK * (1.0 + np.abs(c1))
    inside = np.take_along_axis(d2, j[:, :, None], axis=2)[:, :, 0] <= reach * reach
    ok &= inside.all(axis=1) & (np.sort(j, axis=1) == np.arange(n)[None, :]).all(axis=1)
    rows = np.repeat(np.flatnonzero(ok), n)
    origin[rows, j[ok].ravel()] = np.tile(np.arange(n), int(ok.sum()))
    return origin, ok


def _follow(A0: np.ndarray, lam0: np.ndarray, A: np.ndarray, lam: np.ndarray, steps: int,
            vel0: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """For each point: the index into ``lam0`` of the root each of ``lam[i]`` continues, and
    whether the path passed the acceptance rule at every step (``vel0``: the first step's
    prediction, :func:`sensitivities`)."""
    N, n = lam.shape
    cur = np.broadcast_to(lam0, (N, n)).astype(complex)
    vel = vel0
    ok = np.ones(N, bool)
    D = A - A0[None]
    h = 1.0 / steps
    for k in range(1, steps + 1):
        if k < steps:
            with np.errstate(all="ignore"):
                new = np.linalg.eigvals(A0[None] + (k * h) * D)
        else:
            new = lam
        nxt, good = _match(cur, vel, h, new)
        ok &= good
        vel = (nxt - cur) / h
        cur = nxt
    # cur[i, k] continues lam0[k]; invert to: which lam0 root each lam[i, j] continues
    origin = np.full((N, n), -1, int)
    D2 = np.abs(cur[:, :, None] - lam[:, None, :])
    j = D2.argmin(axis=2)  # position in lam[i] of cur[i, k] (exact copies)
    rows = np.repeat(np.arange(N), n)
    origin[rows, j.ravel()] = np.tile(np.arange(n), N)
    ok &= (origin >= 0).all(axis=1)
    return origin, ok


def follow_origins(A0: np.ndarray, lam0: np.ndarray, A: np.ndarray, lam: np.ndarray
                   ) -> tuple[np.ndarray, np.ndarray]:
    """For each of N closed loops ``A`` (N, n, n) with eigenvalues ``lam`` (N, n): the index
    into ``lam0`` (the eigenvalues of the reference ``A0``) of the root each eigenvalue
    continues, (N, n) (-1 where not followed), and ``ok`` (N,): the path was followed
    faithfully (module docstring). Rows with non-finite matrices are not followed."""
    A0 = np.asarray(A0, float)
    N, n = lam.shape
    origin = np.full((N, n), -1, int)
    ok = np.zeros(N, bool)
    finite = np.isfinite(A).reshape(N, -1).all(axis=1) & np.isfinite(lam).all(axis=1)
    idx = np.flatnonzero(finite)
    if not idx.size:
        return origin, ok
    lam0 = np.asarray(lam0, complex)
    basis = eigenbasis(A0, lam0)
    if basis is None:  # no certificate, and the first step predicts no move
        o, good = np.full((idx.size, n), -1, int), np.zeros(idx.size, bool)
        vel0 = np.zeros((idx.size, n), complex)
    else:
        V0, W0 = basis
        E = W0 @ (A[idx] - A0[None]) @ V0
        o, good = certified(W0 @ A0 @ V0, E, lam[idx])
        vel0 = np.einsum("nkk->nk", E)  # dlambda_k/dt = w_k (A_i - A0) v_k
    for steps in _STEPS:
        redo = np.flatnonzero(~good)
        if not redo.size:
            break
        o2, g2 = _follow(A0, lam0, A[idx[redo]], lam[idx[redo]], steps, vel0[redo])
        o[redo], good[redo] = o2, g2
    origin[idx[good]] = o[good]
    ok[idx] = good
    return origin, ok


def follow_labels(A0: np.ndarray, lam0: np.ndarray, labels0: list[str | None],
                  A: np.ndarray, lam: np.ndarray) -> tuple[list[list[str | None] | None],
                                                            np.ndarray]:
    """The continuation labels of the eigenvalues ``lam`` (N, n) of the closed loops ``A``
    (N, n, n), carried from the reference ``A0`` whose eigenvalues ``lam0`` carry
    ``labels0`` (:func:`follow_origins`); None (and ``ok[i]`` False) where the path could not
    be followed faithfully."""
    origin, ok = follow_origins(A0, lam0, A, lam)
    out: list[list[str | None] | None] = [None] * len(ok)
    for i in np.flatnonzero(ok):
        out[i] = [labels0[o] for o in origin[i]]
    return out, ok


def participations(V: np.ndarray) -> np.ndarray:
    """(N, n, n) participation factors of N eigenvector matrices at once (the rule of
    :func:`fcsdesign.analysis.mode_identification.participation`; a point whose eigenvectors
    do not invert takes that function's pseudo-inverse)."""
    try:
        W = np.linalg.inv(V)
    except np.linalg.LinAlgError:
        return np.stack([participation(v) for v in V]) if len(V) else np.zeros(V.shape)
    P = np.nan_to_num(np.abs(V * np.swapaxes(W, 1, 2)), nan=0.0, posinf=0.0)
    total = P.sum(axis=1, keepdims=True)
    n = V.shape[1]
    return np.where(total > 0, P / np.where(total > 0, total, 1.0), 1.0 / max(n, 1))
