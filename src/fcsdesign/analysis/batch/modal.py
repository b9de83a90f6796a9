"""Batched eigendecomposition and frequency responses of stacked closed loops.

Once ``A = V diag(lambda) V^-1`` is known, a SISO channel ``H(s) = c (sI - A)^-1 b + dh`` is
the partial-fraction sum

    H(s) = dh + sum_k r_k / (s - lambda_k),   r_k = (c V)_k (V^-1 b)_k,

(Kailath, *Linear Systems*, 1980, §2.6) — O(n) per frequency instead of an O(n^3) solve. Its
round-off grows with the condition number of the eigenvector matrix, so a point whose
``kappa(V) = |V|_F |V^-1|_F`` exceeds ``KAPPA_MAX`` (a near-defective A, e.g. a repeated
pole) is evaluated by direct complex solves instead, as is a point whose decomposition
failed. ``dH/ds = -sum_k r_k / (s - lambda_k)^2`` feeds the Newton refinements.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

#: Eigenvector-matrix condition number above which a point uses direct solves.
KAPPA_MAX = 1e6
#: Flat evaluations per block (bounds the (M, n) temporaries).
_FLAT_BLOCK = 100_000


@dataclass(frozen=True, eq=False)
class ModalForm:
    """Eigendecomposition of N stacked matrices ``A`` (N, n, n).

    ``lam`` (N, n) eigenvalues, ``V`` right eigenvectors, ``W = V^-1``; ``direct[i]`` marks a
    point evaluated by direct solves (ill-conditioned or failed decomposition); ``failed[i]``
    a point whose eigenvalues could not be computed at all (NaN).
    """

    A: np.ndarray
    lam: np.ndarray
    V: np.ndarray
    W: np.ndarray
    kappa: np.ndarray
    direct: np.ndarray
    failed: np.ndarray

    def take(self, idx: np.ndarray) -> ModalForm:
        """The points ``idx``."""
        return ModalForm(*(getattr(self, k)[idx] for k in
                           ("A", "lam", "V", "W", "kappa", "direct", "failed")))


def modal_form(A: np.ndarray, usable: np.ndarray | None = None,
               kappa_max: float = KAPPA_MAX) -> ModalForm:
    """Batched ``numpy.linalg.eig`` and ``inv`` with per-point fallbacks (see module doc)."""
    A = np.asarray(A, float)
    N, n = A.shape[0], A.shape[1]
    usable = np.isfinite(A).reshape(N, -1).all(1) if usable is None else usable & np.isfinite(
        A).reshape(N, -1).all(1)
    A0 = np.where(usable[:, None, None], A, 0.0)
    failed = ~usable
    try:
        lam, V = np.linalg.eig(A0)
    except np.linalg.LinAlgError:
        lam = np.full((N, n), np.nan, complex)
        V = np.zeros((N, n, n), complex)
        for i in range(N):
            try:
                lam[i], V[i] = np.linalg.eig(A0[i])
            except np.linalg.LinAlgError:
                failed[i] = True
    lam = lam.astype(complex, copy=False)
    V = V.astype(complex, copy=False)
    try:
        W = np.linalg.inv(V)
    except np.linalg.LinAlgError:
        W = np.zeros_like(V)
        for i in range(N):
            try:
                W[i] = np.linalg.inv(V[i])
            except np.linalg.LinAlgError:
                W[i] = np.nan
    with np.errstate(invalid="ignore", over="ignore"):
        kappa = _frobenius(V) * _frobenius(W)
    direct = ~(kappa <= kappa_max) | failed
    lam[failed] = np.nan
    return ModalForm(A, lam, V, W, kappa, direct, failed)


def _frobenius(X: np.ndarray) -> np.ndarray:
    """(N,) Frobenius norms of N complex matrices (einsum: cheaper than ``linalg.norm``)."""
    return np.sqrt(np.einsum("nij,nij->n", X.real, X.real) +
                   np.einsum("nij,nij->n", X.imag, X.imag))


def _rowsum(x: np.ndarray) -> np.ndarray:
    """``x.sum(axis=1)`` of an (M, n) array with a short n (einsum: no slow short-axis
    reduction)."""
    return np.einsum("mk->m", x)


def _rowdot(x: np.ndarray, y: np.ndarray) -> np.ndarray:
    """``(x * y).sum(axis=1)`` without the temporary."""
    return np.einsum("mk,mk->m", x, y)


@dataclass(frozen=True, eq=False)
class Channel:
    """One SISO channel ``H = c (sI - A)^-1 b + dh`` of every point, with its residues."""

    modal: ModalForm
    b: np.ndarray
    c: np.ndarray
    dh: np.ndarray
    r: np.ndarray

    @classmethod
    def of(cls, modal: ModalForm, b: np.ndarray, c: np.ndarray, dh: np.ndarray) -> Channel:
        b, c = np.nan_to_num(np.asarray(b, float)), np.nan_to_num(np.asarray(c, float))
        dh = np.nan_to_num(np.asarray(dh, float))
        cv = (c[:, None, :] @ modal.V)[:, 0]  # batched matmul: cheaper than einsum here
        wb = (modal.W @ b[:, :, None])[:, :, 0]
        r = cv * wb
        r[modal.direct] = 0.0
        return cls(modal, b, c, dh, r)

    def take(self, idx: np.ndarray) -> Channel:
        """The points ``idx``."""
        return Channel(self.modal.take(idx), self.b[idx], self.c[idx], self.dh[idx],
                       self.r[idx])

    # -------------------------------------------------------------- evaluation
    def dense(self, s: np.ndarray, rows: np.ndarray | None = None) -> np.ndarray:
        """``H`` at complex frequencies ``s`` (n_rows, W): row k at point ``rows[k]``
        (default: every point, in order)."""
        rows = np.arange(s.shape[0]) if rows is None else np.asarray(rows)
        lam, r = self.modal.lam[rows], self.r[rows]
        H = np.repeat(self.dh[rows, None], s.shape[1], axis=1).astype(complex)
        direct = self.modal.direct[rows]
        with np.errstate(divide="ignore", invalid="ignore"):  # s on a pole: inf
            for k in range(lam.shape[1]):
                H += r[:, k, None] / (s - lam[:, k, None])
        d = np.flatnonzero(direct)
        if d.size:
            idx = np.repeat(rows[d], s.shape[1])
            H[d] = self._direct(idx, s[d].ravel(), False)[0].reshape(d.size, -1)
        return H

    def flat(self, idx: np.ndarray, s: np.ndarray, deriv: bool = False
             ) -> tuple[np.ndarray, np.ndarray | None]:
        """``H`` (and ``dH/ds``) at points ``idx`` and complex frequencies ``s`` (flat)."""
        H = np.empty(idx.size, complex)
        dH = np.empty(idx.size, complex) if deriv else None
        for lo in range(0, idx.size, _FLAT_BLOCK):
            sl = slice(lo, lo + _FLAT_BLOCK)
            i, si = idx[sl], s[sl]
            with np.errstate(divide="ignore", invalid="ignore"):
                q = 1.0 / (si[:, None] - self.modal.lam[i])
                rq = self.r[i] * q
                H[sl] = self.dh[i] + _rowsum(rq)
                if deriv:
                    dH[sl] = -_rowdot(rq, q)
        d = self.modal.direct[idx]
        if d.any():
            Hd, dHd = self._direct(idx[d], s[d], deriv)
            H[d] = Hd
            if deriv:
                dH[d] = dHd
        return H, dH

    def flat2(self, idx: np.ndarray, s: np.ndarray
              ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """``H``, ``dH/ds`` and ``d2H/ds2`` (modal sums; direct points by finite
        differences of the exact derivative)."""
        with np.errstate(divide="ignore", invalid="ignore"):
            q = 1.0 / (s[:, None] - self.modal.lam[idx])
            rq = self.r[idx] * q
            H = self.dh[idx] + _rowsum(rq)
            rq2 = rq * q
            d1 = -_rowsum(rq2)
            d2 = 2.0 * _rowdot(rq2, q)
        d = self.modal.direct[idx]
        if d.any():
            h = 1e-6 * np.maximum(1.0, np.abs(s[d]))
            Hd, d1d = self._direct(idx[d], s[d], True)
            d1p = self._direct(idx[d], s[d] + h, True)[1]
            H[d], d1[d], d2[d] = Hd, d1d, (d1p - d1d) / h
        return H, d1, d2

    def _direct(self, idx: np.ndarray, s: np.ndarray, deriv: bool
                ) -> tuple[np.ndarray, np.ndarray | None]:
        """Direct solves ``(sI - A) x = b`` (and ``(sI - A)^T y = c`` for the derivative)."""
        n = self.modal.A.shape[1]
        H = np.full(idx.size, np.nan + 0j)
        dH = np.full(idx.size, np.nan + 0j) if deriv else None
        if n == 0:
            H[:] = self.dh[idx]
            if deriv:
                dH[:] = 0.0
            return H, dH
        eye = np.eye(n)
        A = np.nan_to_num(self.modal.A)
        for lo in range(0, idx.size, 20_000):
            sl = slice(lo, lo + 20_000)
            i = idx[sl]
            M = s[sl, None, None] * eye - A[i]
            try:
                x = np.linalg.solve(M, self.b[i][..., None].astype(complex))[..., 0]
                H[sl] = np.einsum("mi,mi->m", self.c[i], x) + self.dh[i]
                if deriv:
                    y = np.linalg.solve(np.swapaxes(M, 1, 2),
                                        self.c[i][..., None].astype(complex))[..., 0]
                    dH[sl] = -np.einsum("mi,mi->m", y, x)
            except np.linalg.LinAlgError:  # a frequency on a pole: one at a time
                for j, (ij, Mj) in enumerate(zip(i, M, strict=True)):
                    try:
                        x = np.linalg.solve(Mj, self.b[ij].astype(complex))
                        H[lo + j] = self.c[ij] @ x + self.dh[ij]
                        if deriv:
                            y = np.linalg.solve(Mj.T, self.c[ij].astype(complex))
                            dH[lo + j] = -(y @ x)
                    except np.linalg.LinAlgError:
                        H[lo + j] = complex(np.inf, 0.0)
                        if deriv:
                            dH[lo + j] = complex(np.inf, 0.0)
        return H, dH
