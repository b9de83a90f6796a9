"""The frequency grid of the batched margins and the rule that bisects it.

Per point: log-spaced frequencies two decades beyond its slowest and fastest closed-loop
poles, ``POINTS_PER_DECADE`` per decade, and points ``|Im p| + |Re p| tan(t)`` across every
closed-loop pole of damping below ``RESONANCE_ZETA`` (as
:func:`fcsdesign.analysis.frequency.frequency_grid`). An interval is bisected where the phase
of ``S = 1 + H`` turns by more than pi/8 (the scalar path's rule) or that of ``H`` by more
than pi/2. A point's grid does not depend on the other points of its chunk.
"""

from __future__ import annotations

import math

import numpy as np

#: Base grid density [points per decade] and resonance points per lightly damped pole.
POINTS_PER_DECADE = 10
RESONANCE_POINTS = 7
RESONANCE_ZETA = 0.3
_MAX_STEP = math.pi / 8


def base_grid(lam: np.ndarray) -> np.ndarray:
    """(N, nb) log-spaced frequencies per point, two decades beyond its slowest and fastest
    closed-loop poles (at least 1e-2 .. 1e1 rad/s, as ``frequency_grid``),
    ``POINTS_PER_DECADE`` per decade; rows padded with their last value so that a point's grid
    does not depend on the other points of its chunk."""
    mags = np.abs(np.where(np.isfinite(lam), lam, 0.0))
    top = mags.max(axis=1, initial=0.0)
    use = mags > 1e-9 * np.maximum(1.0, top)[:, None]
    lo = np.minimum(np.where(use, mags, np.inf).min(axis=1, initial=np.inf) / 100, 1e-2)
    hi = np.maximum(np.where(use, mags, 0.0).max(axis=1, initial=0.0) * 100, 1e1)
    lo = np.where(np.isfinite(lo), lo, 1e-2)
    nb = np.maximum(40, np.ceil(POINTS_PER_DECADE * np.log10(hi / lo))).astype(int)
    k = np.minimum(np.arange(int(nb.max(initial=40)), dtype=float)[None, :], (nb - 1.0)[:, None])
    x = (np.log(hi / lo) / (nb - 1))[:, None] * k  # natural-log spacing: exp is cheaper than 10**
    x += np.log(lo)[:, None]
    return np.exp(x, out=x)


def point_grid(base: np.ndarray, lam: np.ndarray) -> np.ndarray:
    """(N, W) sorted positive frequencies per point: the base grid and points
    ``|Im p| + |Re p| tan(t)`` across each lightly damped closed-loop pole ``p`` (as
    :func:`~fcsdesign.analysis.frequency.frequency_grid` does for every pole and zero)."""
    N = lam.shape[0]
    f = np.where(np.isfinite(lam), lam, 0.0)
    mags = np.abs(f)
    res = (f.imag > 0) & (np.abs(f.real) < RESONANCE_ZETA * mags)
    nq = int(res.sum(axis=1).max(initial=0))
    if not nq:
        return base.copy()
    T = np.tan(np.linspace(-1.3, 1.3, RESONANCE_POINTS))
    order = np.argsort(~res, axis=1, kind="stable")[:, :nq]
    fq = np.take_along_axis(f, order, axis=1)
    rq = np.take_along_axis(res, order, axis=1)
    width = np.maximum(np.abs(fq.real), 1e-9 * np.abs(fq))
    pts = np.abs(fq.imag)[:, :, None] + width[:, :, None] * T[None, None, :]
    pts = np.where(rq[:, :, None] & (pts > 0), pts, base[:, :1, None])
    w = np.concatenate([base, pts.reshape(N, -1)], axis=1)
    w.sort(axis=1)
    return w


def grid_width(w: np.ndarray) -> np.ndarray:
    """(N,) columns of each row of ``w`` (N, W) up to its trailing padding (the repeats of its
    last value, :func:`base_grid`)."""
    if w.shape[1] < 2:
        return np.full(w.shape[0], w.shape[1])
    up = w[:, 1:] > w[:, :-1]
    return np.where(up.any(axis=1), w.shape[1] - np.argmax(up[:, ::-1], axis=1), 1)


_TAN2 = math.tan(_MAX_STEP) ** 2


def turned(z: np.ndarray) -> np.ndarray:
    """True where ``z = y conj(x)`` means y turned from x by more than pi/8 (or either is
    zero or undefined)."""
    zr = z.real
    with np.errstate(invalid="ignore", over="ignore"):
        return ~((zr > 0) & (z.imag * z.imag <= _TAN2 * (zr * zr)))


def bisect_flags(wa, wb, Ha, Hb) -> np.ndarray:
    """Intervals to bisect: the phase of S = 1 + H turns by more than pi/8, or that of H by
    more than pi/2 (H then crosses the real axis at most once per interval)."""
    with np.errstate(invalid="ignore", over="ignore"):
        ok = np.isfinite(Ha.real) & np.isfinite(Hb.real) & ((wb - wa) > 1e-14 * np.abs(wb))
        turn = turned((1.0 + Hb) * (1.0 + Ha).conj())
        turn |= ~((Hb * Ha.conj()).real > 0) & (wa > 0)
    return ok & turn


def dense_flags(w: np.ndarray, H: np.ndarray) -> np.ndarray:
    """:func:`bisect_flags` for the intervals of a dense (n, W) grid."""
    S = 1.0 + H
    with np.errstate(invalid="ignore", over="ignore"):
        turn = turned(S[:, 1:] * S[:, :-1].conj())
        th = ~((H[:, 1:] * H[:, :-1].conj()).real > 0)
        th[:, 0] &= w[:, 0] > 0
        fin = np.isfinite(H.real)
        ok = fin[:, :-1] & fin[:, 1:] & ((w[:, 1:] - w[:, :-1]) > 1e-14 * w[:, 1:])
    return ok & (turn | th)
