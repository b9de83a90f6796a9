"""Mode labels carried from a named reference point to N points (analysis.batch.naming): a
point equal to the reference keeps its labels, a small perturbation carries each root's label
along, and a path on which two roots meet is refused (the caller then names that point by
the scalar continuation)."""

from __future__ import annotations

import numpy as np

from fcsdesign.analysis.batch.naming import _follow, certified, eigenbasis, follow_labels


def _diag(*lam: float) -> np.ndarray:
    return np.diag(np.asarray(lam, float))


def test_labels_follow_small_perturbations():
    A0 = _diag(-1.0, -2.0, -5.0)
    lam0 = np.linalg.eigvals(A0)
    labels0 = [{-1.0: "spiral", -2.0: "roll", -5.0: None}[x.real] for x in lam0]
    A = np.stack([A0, _diag(-1.1, -1.9, -5.2), _diag(-0.9, -2.2, -4.5)])
    lam = np.linalg.eigvals(A)
    labels, ok = follow_labels(A0, lam0, labels0, A, lam)
    assert ok.all()
    for i in range(3):
        got = dict(zip(np.round(lam[i].real, 6), labels[i], strict=True))
        want = dict(zip(np.round(np.diag(A[i]), 6), ["spiral", "roll", None], strict=True))
        assert got == want


def test_colliding_roots_are_refused():
    """Roots -1 and -2 exchanged on the straight path (they pass through each other): the
    acceptance rule cannot tell which is which, so the point is not labelled."""
    A0 = _diag(-1.0, -2.0)
    lam0 = np.linalg.eigvals(A0)
    A = _diag(-2.0, -1.0)[None]
    labels, ok = follow_labels(A0, lam0, ["a", "b"], A, np.linalg.eigvals(A))
    assert not ok[0] and labels[0] is None


def test_non_finite_points_are_not_followed():
    A0 = _diag(-1.0, -3.0)
    A = np.stack([A0, np.full((2, 2), np.nan)])
    lam = np.stack([np.linalg.eigvals(A0), np.full(2, np.nan + 0j)])
    labels, ok = follow_labels(A0, np.linalg.eigvals(A0), ["a", "b"], A, lam)
    assert ok.tolist() == [True, False] and labels[1] is None


def _certify(A0: np.ndarray, A: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    lam0 = np.linalg.eigvals(A0)
    V0, W0 = eigenbasis(A0, lam0)
    E = W0 @ (A - A0[None]) @ V0
    origin, ok = certified(W0 @ A0 @ V0, E, np.linalg.eigvals(A))
    return origin, ok, np.einsum("nkk->nk", E)


def test_certificate_agrees_with_the_stepped_path():
    """The Gershgorin certificate proves most small perturbations of a non-normal matrix,
    and where it does, the 32-step path carries the same origins."""
    rng = np.random.default_rng(3)
    S = np.eye(5) + 0.5 * rng.normal(size=(5, 5))
    J = np.zeros((5, 5))
    J[0, 0], J[1, 1], J[2, 2] = -0.02, -0.6, -9.0
    J[3:, 3:] = [[-0.2, 0.9], [-0.9, -0.2]]
    A0 = S @ J @ np.linalg.inv(S)
    A = A0 + 0.003 * rng.normal(size=(300, 5, 5)) * np.abs(A0).max()
    origin, ok, vel0 = _certify(A0, A)
    stepped, good = _follow(A0, np.linalg.eigvals(A0), A, np.linalg.eigvals(A), 32, vel0)
    assert ok.mean() > 0.8 and (ok & good).sum() >= ok.sum() - 3
    assert (origin[ok & good] == stepped[ok & good]).all()
    assert (origin[~ok] == -1).all()


def test_roots_passing_through_each_other_are_not_certified():
    A0 = _diag(-1.0, -2.0)
    origin, ok, _ = _certify(A0, _diag(-2.0, -1.0)[None])
    assert not ok[0] and (origin[0] == -1).all()
    origin, ok, _ = _certify(A0, _diag(-1.1, -2.05)[None])  # apart: proved, in order
    assert ok[0] and origin[0].tolist() == [0, 1]
