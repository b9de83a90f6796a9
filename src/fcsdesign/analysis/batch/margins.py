"""Batched loop margins: the scalar :func:`fcsdesign.analysis.margins.margins` for N loops.

Each loop is handled through its sensitivity ``S = 1/(1 + L) = 1 + H`` with ``H`` a SISO
channel of the closed loop (:mod:`fcsdesign.analysis.batch.modal`), so one eigendecomposition
of the closed loop serves every loop break of a diagram (and one ``1/(jw - lambda_k)`` per
grid point serves all its loops). On the imaginary axis

    |L(jw)| = 1  <=>  Re S(jw) = 1/2,        L(jw) real  <=>  Im S(jw) = 0

(as ``|L|^2 = |1 - S|^2 / |S|^2``), both smooth except at closed-loop poles, so the gain and
phase crossovers are the sign changes of ``Re S - 1/2`` and ``Im S`` along a grid, refined by
a safeguarded Newton iteration (bisection when a step leaves the bracket) to 1e-13
relative. The grid follows :func:`~fcsdesign.analysis.frequency.frequency_grid`:
log-spaced, ``POINTS_PER_DECADE`` per decade, two decades beyond the point's slowest and
fastest closed-loop poles, with points ``|Im p| + |Re p| tan(t)`` across every closed-loop
pole of damping below ``RESONANCE_ZETA``; an interval is bisected (up to 12 times) where the
phase of ``S`` turns by more than pi/8 (the scalar path's rule, which also resolves the
open-loop poles of ``L``, the zeros of ``S``) or that of ``H`` (whose zeros are those of
``L``) by more than pi/2, so that ``H`` crosses the real axis at most once per interval; and
where ``|Re S - 1/2|`` or ``|Im S|/|S|`` dips at a grid point to under half its neighbours'
values (a near-tangency), the extremum between them is found by Newton steps and, if it
crosses zero, bracketed twice. A point's grid does not depend on the other points of its
chunk, so results do not depend on chunking.

Loops of one closed loop whose ``H`` has, at a point, the same residues, feedthrough and
``L(inf)`` within the round-off of the residues (one SISO loop broken at the plant input and
at its output: ``KG = GK``) share that point's computation (:func:`twins`; per point, so a
point's margins do not depend on its chunk). A phase-crossover bracket on which
``|S - 1/2| < 1/2`` provably holds throughout (where ``Re L > 0``: never a crossover of the
negative real axis, :func:`never_accepted`) is not refined.

As in the scalar path: the phase crossovers at omega = 0 (``L(0) < 0``, by direct solves) and
omega = infinity (``L(inf) = D < 0``); a pole of ``L`` at the origin (``S(0) = 0``) starts the
contour at its indentation, omega = 1e-6; no crossover is counted on an imaginary-axis pole of
``L`` (``|S| < 1e-9``); the stability verdict comes from the closed-loop eigenvalues; the worst
margins and their ties are picked the same way. A phase crossover with ``|L| < 1e-10`` (GM
above 200 dB, where the computed phase of ``L`` is round-off) is not reported. The balanced
disk margin is ``alpha = 1 / max_w |S - 1/2|`` (Seiler, Packard & Gahinet 2020, eq. 13), every
grid local maximum within 2 % of the largest refined by Newton steps on ``d|S - 1/2|^2/dw``;
0 when the closed loop is not stable.

Known differences from the scalar path (which samples the poles and zeros of ``L`` too): a
pair of crossovers within a few per cent of a nearly cancelled, very lightly damped open-loop
pole of ``L`` can be missed (seen once in 1000 random loops with zeta = 0.005); where the
scalar's disk-margin search is bracketed by a duplicated grid point, the batched alpha is the
more accurate one.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field, fields

import numpy as np

from fcsdesign.analysis.batch.grid import (
    base_grid,
    bisect_flags,
    dense_flags,
    grid_width,
    point_grid,
)
from fcsdesign.analysis.batch.modal import Channel, modal_form
from fcsdesign.analysis.batch.result import BatchMargins, closed_loop_verdict, disk_variations
from fcsdesign.analysis.batch.roots import disk_peak, solve_roots, tangencies
from fcsdesign.analysis.frequency import INDENT
from fcsdesign.errors import DesignError
from fcsdesign.plant.stacked import StackedSS

_REFINE_ROUNDS = 12
_BLOCK = 256  # rows per dense block (stays in cache)
_NEAR_PEAK = 0.98  # local maxima of |S - 1/2| within 2 % of the largest are refined
_L_MIN = 1e-10  # smallest |L| at a reported phase crossover (GM 200 dB)
_TANGENT = 0.5  # near-tangency threshold of |Re S - 1/2| and |Im S| / |S|
_ROOM = 1e-6  # clearance of a never-accepted phase bracket from |S - 1/2| = 1/2


def dc_values(channels: list[Channel]) -> list[tuple[np.ndarray, np.ndarray]]:
    """``H(0) = dh - c A^-1 b`` and ``dH/ds(0) = -c A^-2 b`` of channels sharing one closed
    loop, by direct solves (an exact zero of ``L`` at the origin stays at round-off level);
    where A is singular (a closed-loop pole at 0), the modal sums without that pole, or
    ``H(0) = inf`` when it is seen by the channel."""
    if not channels:
        return []
    mf = channels[0].modal
    N, n = mf.A.shape[0], mf.A.shape[1]
    bad = ~np.isfinite(mf.A).reshape(N, -1).all(axis=1)  # points not evaluated: solve I x = b
    A = np.where(bad[:, None, None], np.eye(n), mf.A)
    if n == 0:
        return [(ch.dh.copy(), np.zeros(N)) for ch in channels]
    b = np.stack([ch.b for ch in channels], axis=2)
    c = np.stack([ch.c for ch in channels], axis=1)
    dh = np.stack([ch.dh for ch in channels], axis=1)
    try:
        x = np.linalg.solve(A, b)
        y = np.linalg.solve(A, x)
        H0 = dh - np.einsum("nki,nik->nk", c, x)
        dH0 = -np.einsum("nki,nik->nk", c, y)
    except np.linalg.LinAlgError:
        H0, dH0 = np.empty_like(dh), np.empty_like(dh)
        for i in range(N):
            try:
                x = np.linalg.solve(A[i], b[i])
                H0[i] = dh[i] - np.einsum("ki,ik->k", c[i], x)
                dH0[i] = -np.einsum("ki,ik->k", c[i], np.linalg.solve(A[i], x))
            except np.linalg.LinAlgError:
                lam = mf.lam[i]
                nz = np.abs(lam) > 0
                for k, ch in enumerate(channels):
                    r = ch.r[i]
                    with np.errstate(divide="ignore", invalid="ignore"):
                        H0[i, k] = (dh[i, k] - (r[nz] / lam[nz]).sum()).real
                        dH0[i, k] = (-(r[nz] / lam[nz] ** 2).sum()).real
                    if np.any(np.abs(r[~nz]) > 1e-12 * max(1.0, float(np.abs(r).max()))):
                        H0[i, k] = np.inf
    return [(H0[:, k], dH0[:, k]) for k in range(len(channels))]


def _brackets(br: list, p, a, b, Ha, Hb) -> None:
    """Append the sign changes of ``Re S - 1/2`` (kind 0) and ``Im S`` (kind 1), each as
    (kind, point, a, b, f(a), f(b), H(a), H(b))."""
    ga, gb = Ha.real + 0.5, Hb.real + 0.5
    pa, pb = Ha.imag, Hb.imag
    with np.errstate(invalid="ignore"):
        for kind_id, m, fa, fb in ((0, ga * gb < 0, ga, gb), (1, pa * pb < 0, pa, pb)):
            br.append((np.full(int(m.sum()), kind_id), p[m], a[m], b[m], fa[m], fb[m], Ha[m],
                       Hb[m]))


def never_accepted(ch: Channel, p, a, b, Ha, Hb) -> np.ndarray:
    """Phase-crossover brackets ``[a, b]`` whose root, wherever in the bracket, is provably
    not accepted: ``L = 1/S - 1`` has ``Re L > 0`` wherever ``|S - 1/2| < 1/2``, i.e.
    ``|H + 1/2| < 1/2``, and the whole curve ``H(jw)``, ``a <= w <= b``, lies in that disk
    when ``|H(a) + 1/2|`` and ``|H(b) + 1/2|`` plus ``(b - a)/2 max |H'|`` stay below 1/2 by a
    margin far above round-off (``|H(jw) - H(ja)| <= (w - a) max |H'|`` from each end's half;
    ``|H'(s)| <= sum_k |r_k| / d_k^2``, ``d_k`` the distance of ``lambda_k`` to the segment
    ``j[a, b]``). Modal points only (the bound needs the residues); unknown ends (NaN) never
    qualify. Skipping them leaves the accepted crossovers as they were (the root solver
    returns a point of its bracket, :func:`~fcsdesign.analysis.batch.roots.solve_roots`)."""
    lam, r = ch.modal.lam[p], ch.r[p]
    sig, om = lam.real, lam.imag
    aa, bb = a[:, None], b[:, None]
    dy = np.where((om >= aa) & (om <= bb), 0.0, np.minimum(np.abs(om - aa), np.abs(om - bb)))
    with np.errstate(divide="ignore", invalid="ignore"):
        d = np.sqrt(sig * sig + dy * dy)
        ar = np.abs(r)
        slope = (ar / (d * d)).sum(axis=1)  # >= |H'| on the segment
        size = np.abs(ch.dh[p]) + (ar / d).sum(axis=1)  # >= the modal terms' magnitudes
        room = 0.5 - np.maximum(np.abs(Ha + 0.5), np.abs(Hb + 0.5)) - 0.5 * (b - a) * slope
        return ~ch.modal.direct[p] & (room > _ROOM + 1e-12 * size)


def _dense_analysis(st: _Loop, rows, w, H) -> None:
    """One block of rows of one loop on its grid: collect the brackets, near-tangencies,
    intervals to bisect, the disk-margin peak on the grid and max |L| (omega = 0 test)."""
    br, tang, flagged, disk, topL, cand = st.br, st.tang, st.flagged, st.disk, st.topL, st.cand
    n, W = w.shape
    wa, wb, Ha, Hb = w[:, :-1], w[:, 1:], H[:, :-1], H[:, 1:]
    fl = dense_flags(w, H)
    nfl = ~fl
    fs = (H.real + 0.5, np.ascontiguousarray(H.imag))  # Re S - 1/2, Im S
    with np.errstate(invalid="ignore"):
        for kind_id, f in enumerate(fs):
            fa, fb = f[:, :-1], f[:, 1:]
            ii, jj = np.nonzero((fa * fb < 0) & nfl)
            br.append((np.full(ii.size, kind_id), rows[ii], wa[ii, jj], wb[ii, jj],
                       fa[ii, jj], fb[ii, jj], Ha[ii, jj], Hb[ii, jj]))
            # near-tangency: |f| at a grid point less than half that of both neighbours, of
            # the same sign, below _TANGENT (relative to |S| for Im S), the intervals either
            # side not bisected: f may dip through zero and back between the neighbours
            af = np.abs(f)
            a2 = 2.0 * af[:, 1:-1]
            ii, jj = np.nonzero((a2 < af[:, :-2]) & (a2 < af[:, 2:]))
            if ii.size:
                f0, f1, f2 = f[ii, jj], f[ii, jj + 1], f[ii, jj + 2]
                scale = 1.0 if kind_id == 0 else np.abs(1.0 + H[ii, jj + 1])
                keep = (f0 * f1 > 0) & (f1 * f2 > 0) & (np.abs(f1) < _TANGENT * scale) & \
                    nfl[ii, jj] & nfl[ii, jj + 1]
                ii, jj = ii[keep], jj[keep]
                tang.append((np.full(ii.size, kind_id), rows[ii], w[ii, jj], w[ii, jj + 1],
                             w[ii, jj + 2], f0[keep], f2[keep], np.sign(f1[keep])))
    ii, jj = np.nonzero(fl)
    flagged.append(dict(p=rows[ii], a=wa[ii, jj], b=wb[ii, jj], Ha=Ha[ii, jj], Hb=Hb[ii, jj]))
    g2 = fs[0] ** 2 + fs[1] ** 2  # |S - 1/2|^2 (NaN rows are not stable: unused)
    i = np.argmax(g2, axis=1)
    ar = np.arange(n)
    top = g2[ar, i]
    disk["peak"][rows], disk["w"][rows] = np.sqrt(top), w[ar, i]
    # every interior local maximum within 2 % of the largest is refined (near-equal peaks)
    with np.errstate(invalid="ignore"):
        lm = (g2[:, 1:-1] >= g2[:, :-2]) & (g2[:, 1:-1] > g2[:, 2:]) & \
            (g2[:, 1:-1] >= _NEAR_PEAK ** 2 * top[:, None])
    ii, jj = np.nonzero(lm)
    disk["cand"].append((rows[ii], w[ii, jj + 1], w[ii, jj], w[ii, jj + 2]))
    c = cand[rows]
    if c.any():
        with np.errstate(divide="ignore", invalid="ignore"):
            absL = np.abs(H[c]) / np.abs(1.0 + H[c])
        topL[rows[c]] = np.nanmax(np.where(np.isfinite(absL), absL, np.nan), axis=1,
                                  initial=0.0)


@dataclass(eq=False)
class _Loop:
    """Per-loop state of one chunk: the channel, the omega = 0 data and the accumulators."""

    ch: Channel
    D_L: np.ndarray
    name: str
    origin: np.ndarray
    L0: np.ndarray
    H0: np.ndarray
    eps0: np.ndarray
    cand: np.ndarray
    br: list = field(default_factory=list)
    tang: list = field(default_factory=list)
    flagged: list = field(default_factory=list)
    disk: dict = field(default_factory=dict)
    topL: np.ndarray | None = None

    @classmethod
    def start(cls, ch: Channel, D_L: np.ndarray, name: str, dc, ok: np.ndarray) -> _Loop:
        N = ok.size
        H0, dH0 = dc
        # omega = 0: L(0) = -H(0) / S(0); a pole of L at the origin makes S(0) = 0 (it
        # sits at -S(0)/S'(0): on the origin within 1e-8, as AXIS_TOL)
        S0 = 1.0 + H0
        with np.errstate(invalid="ignore"):
            origin = ok & np.isfinite(S0) & (np.abs(S0) <= np.maximum(1e-8 * np.abs(dH0),
                                                                      1e-13))
        with np.errstate(divide="ignore", invalid="ignore"):
            # S(0) infinite (a closed-loop pole at 0 seen by the loop): L(0) = -1
            L0 = np.where(origin, np.inf, np.where(np.isinf(H0), -1.0, -H0 / S0))
        # the scalar path's indentation radius (its clearance from other poles and zeros of
        # L, which are not computed here, matters only within 1e-4 of the origin)
        eps0 = np.where(origin, INDENT, np.nan)
        return cls(ch, D_L, name, origin, L0, H0, eps0, ok & ~origin & (L0 < 0),
                   disk=dict(peak=np.full(N, -np.inf), w=np.full(N, np.nan), cand=[]),
                   topL=np.zeros(N))


def _margins_chunk(ch: Channel, D_L: np.ndarray, reason: np.ndarray, name: str,
                   grid: np.ndarray | None = None,
                   dc: tuple[np.ndarray, np.ndarray] | None = None) -> BatchMargins:
    """Margins of one loop at every point of a chunk (see :func:`loops_margins`)."""
    return loops_margins([ch], [D_L], reason, [name], grid, None if dc is None else [dc])[0]


def loops_margins(chs: list[Channel], D_Ls: list[np.ndarray], reason: np.ndarray,
                  names: list[str], grid: np.ndarray | None = None,
                  dcs: list | None = None) -> list[BatchMargins]:
    """Margins of several loops of one closed loop (the channels share ``chs[0].modal``) at
    every point of a chunk: one dense grid, one ``1/(jw - lambda_k)`` per grid point for all
    loops, one computation for loops that are the same loop (:func:`twins`). ``grid``
    (:func:`point_grid`) and ``dcs`` (:func:`dc_values`, one per loop) may be precomputed."""
    mf = chs[0].modal
    N = mf.lam.shape[0]
    ok = reason == ""
    verdict = closed_loop_verdict(np.where(ok[:, None], mf.lam, np.nan))
    verdict[~ok] = "undefined"
    lam = np.where(ok[:, None], mf.lam, 0.0)
    if grid is None:
        grid = point_grid(base_grid(lam), lam)
    twin, same = twins(chs, D_Ls, ok)
    own = [j for j, t in enumerate(twin) if t == j]  # the loops computed here
    dcs = dc_values([chs[j] for j in own]) if dcs is None else [dcs[j] for j in own]
    loops = [_Loop.start(chs[j], D_Ls[j], names[j], dc, ok)
             for j, dc in zip(own, dcs, strict=True)]
    # ---- dense grid, in blocks of rows that stay in cache: rows of similar grid widths
    # together, each block without the columns that only pad all its rows (a padded
    # interval has zero width: it adds nothing, so a row's result does not depend on its block)
    width = grid_width(grid)
    order = np.argsort(width, kind="stable")
    for r0 in range(0, N, _BLOCK):
        rows = order[r0:r0 + _BLOCK]
        wc = grid[rows, :int(width[rows].max())]
        sc = 1j * wc
        with np.errstate(divide="ignore", invalid="ignore"):  # s on a pole: inf
            q = [1.0 / (sc - lam[rows, k, None]) for k in range(lam.shape[1])]
        direct = np.flatnonzero(mf.direct[rows])
        for st in loops:
            ch = st.ch
            H = np.empty((rows.size, wc.shape[1] + 1), complex)
            Hc = H[:, 1:]
            Hc[:] = ch.dh[rows, None]
            for k, qk in enumerate(q):
                Hc += ch.r[rows, k, None] * qk
            if direct.size:
                Hc[direct] = ch.dense(sc[direct], rows[direct])
            org = st.origin[rows]
            e0 = np.where(org, st.eps0[rows], 0.0)
            H[:, 0] = st.H0[rows]  # H(0), real, by direct solves
            if org.any():
                H[org, 0] = ch.flat(rows[org], 1j * e0[org])[0]
            w = np.concatenate([e0[:, None], wc], axis=1)
            clip = np.flatnonzero(org & (wc[:, 0] < e0))
            if clip.size:  # nothing below the origin indentation: clip and re-evaluate
                w[clip] = np.maximum(w[clip], e0[clip, None])
                H[clip] = ch.dense(1j * w[clip], rows[clip])
            H[~ok[rows]] = np.nan
            _dense_analysis(st, rows, w, H)
    done = dict(zip(own, (_finish(st, reason, verdict) for st in loops), strict=True))
    out = []
    for j, t in enumerate(twin):
        if t == j:
            out.append(done[j])
            continue
        pieces = [(np.flatnonzero(same[j]), done[t])]
        rest = np.flatnonzero(~same[j])
        if rest.size:  # the points where the loops differ: loop j's own margins there
            pieces.append((rest, loops_margins([chs[j].take(rest)], [D_Ls[j][rest]],
                                               reason[rest], [names[j]], grid[rest])[0]))
        out.append(_combine(names[j], N, pieces))
    return out


def twins(chs: list[Channel], D_Ls: list[np.ndarray], ok: np.ndarray
          ) -> tuple[list[int], list[np.ndarray | None]]:
    """For each loop, the first loop of ``chs`` with the same sensitivity ``S = 1 + H`` at
    some points (itself if none), and at which (N,): a point not evaluated, or where both
    are modal with the same ``L(inf)`` and the same residues and feedthrough of ``H`` (the
    poles are shared) within the round-off of the residues themselves, ``64 eps kappa(V)``
    of their scale (a SISO loop broken at the plant input and at its output: ``KG = GK``).
    There one margin computation serves both; the test is per point, so a point's margins
    do not depend on its chunk."""
    n = len(chs)
    twin, same = list(range(n)), [None] * n
    if n < 2:
        return twin, same
    mf = chs[0].modal
    tol = 64 * np.finfo(float).eps * np.maximum(mf.kappa, 1.0)
    for j in range(1, n):
        for i in (i for i in range(j) if twin[i] == i):
            m = ~ok | (~mf.direct & _same_loop(chs[i], chs[j], D_Ls[i], D_Ls[j], tol))
            if m.any():
                twin[j], same[j] = i, m
                break
    return twin, same


def _same_loop(c1: Channel, c2: Channel, D1: np.ndarray, D2: np.ndarray, tol: np.ndarray
               ) -> np.ndarray:
    """:func:`twins`' test of two loops at every point (N,)."""
    scale = np.abs(c1.dh) + np.abs(c1.r).max(axis=1, initial=0.0)
    with np.errstate(invalid="ignore"):
        return (np.abs(c1.r - c2.r).max(axis=1, initial=0.0) <= tol * scale) & \
            (np.abs(c1.dh - c2.dh) <= tol * scale) & \
            (np.abs(D1 - D2) <= tol * (np.abs(D1) + np.abs(D2)))


def _combine(name: str, N: int, pieces: list[tuple[np.ndarray, BatchMargins]]
             ) -> BatchMargins:
    """One loop's margins at N points from pieces ``(idx, m)``: ``m`` gives points ``idx``
    (sorted), from its own point ``k``-th of ``idx`` or, where ``len(m) == N``, point
    ``idx[k]`` itself; every point in one piece."""
    kw: dict = {"name": name}
    flat = [f.name for f in fields(BatchMargins) if f.name.startswith(("gc_", "pc_"))]
    for f in fields(BatchMargins):
        if f.name == "name" or f.name in flat:
            continue
        v0 = getattr(pieces[0][1], f.name)
        out = np.empty(N, v0.dtype)
        for idx, m in pieces:
            v = getattr(m, f.name)
            out[idx] = v[idx] if len(m) == N else v
        kw[f.name] = out
    for pre in ("gc", "pc"):
        pts, rest = [], {k: [] for k in flat if k.startswith(pre) and k != f"{pre}_point"}
        for idx, m in pieces:
            p = getattr(m, f"{pre}_point")
            if len(m) == N:
                keep = np.zeros(N, bool)
                keep[idx] = True
                sel = keep[p]
                pts.append(p[sel])
            else:
                sel = slice(None)
                pts.append(idx[p])
            for k in rest:
                rest[k].append(getattr(m, k)[sel])
        p = np.concatenate(pts)
        o = np.argsort(p, kind="stable")  # by point; each point's entries from one piece
        kw[f"{pre}_point"] = p[o]
        kw.update({k: np.concatenate(v)[o] for k, v in rest.items()})
    return BatchMargins(**kw)


def _finish(st: _Loop, reason: np.ndarray, verdict: np.ndarray) -> BatchMargins:
    """Refinement, roots and the worst margins of one loop."""
    ch, br, D_L, L0, origin = st.ch, st.br, st.D_L, st.L0, st.origin
    ok = reason == ""
    N = ok.size
    stable = verdict == "stable"
    tangencies(ch, st.tang, br)
    p, a, b, Ha, Hb = _by_point(*(np.concatenate([f[k] for f in st.flagged])
                                  for k in ("p", "a", "b", "Ha", "Hb")))
    mids = []
    for rnd in range(_REFINE_ROUNDS + 1):
        if p.size == 0:
            break
        m = 0.5 * (a + b)
        Hm = ch.flat(p, 1j * m)[0]
        mids.append(dict(p=p, w=m, H=Hm, a=a, b=b))
        # both halves of every interval at once: [a, m] then [m, b]
        p, a, b, Ha, Hb = (np.concatenate([p, p]), np.concatenate([a, m]),
                           np.concatenate([m, b]), np.concatenate([Ha, Hm]),
                           np.concatenate([Hm, Hb]))
        fl = bisect_flags(a, b, Ha, Hb) if rnd < _REFINE_ROUNDS else np.zeros(p.size, bool)
        leaf = ~fl
        _brackets(br, p[leaf], a[leaf], b[leaf], Ha[leaf], Hb[leaf])
        p, a, b, Ha, Hb = p[fl], a[fl], b[fl], Ha[fl], Hb[fl]
    bp, kind, ba, bb, bfa, bfb, bHa, bHb = _by_point(*(np.concatenate([x[i] for x in br])
                                                       for i in (1, 0, 2, 3, 4, 5, 6, 7)))
    ph = np.flatnonzero(kind == 1)
    live = np.ones(bp.size, bool)
    live[ph[never_accepted(ch, bp[ph], ba[ph], bb[ph], bHa[ph], bHb[ph])]] = False
    bp, kind, ba, bb, bfa, bfb = (x[live] for x in (bp, kind, ba, bb, bfa, bfb))
    roots, Hr = solve_roots(ch, bp, ba, bb, bfa, bfb, kind)
    with np.errstate(divide="ignore", invalid="ignore"):
        Lr = -Hr / (1.0 + Hr)
        # |S| below 1e-9 (|L| > 1e9): the root sits on an imaginary-axis pole of L, inside
        # the scalar path's indentation, not on the contour
        on_pole = np.abs(1.0 + Hr) < 1e-9
    keep_r = np.isfinite(roots) & ~on_pole
    g = keep_r & (kind == 0)
    gc_p, gc_w = bp[g], roots[g]
    pm = 180.0 + np.degrees(np.angle(Lr[g]))
    pm = np.where(pm > 180.0, pm - 360.0, pm)
    lag = np.where(pm > 0, np.radians(pm), np.radians(pm) + 2 * math.pi)
    with np.errstate(divide="ignore"):
        gc_dm = np.where(gc_w == 0, np.inf, lag / gc_w)
    ph = keep_r & (kind == 1)
    Lp = Lr[ph]
    # (|L| < 1e-10, GM > 200 dB: the phase of L is round-off there, no crossover reported)
    accept = (Lp.real < 0) & (np.abs(Lp.imag) <= 1e-6 * np.abs(Lp)) & (np.abs(Lp) >= _L_MIN)
    pc_p, pc_w = bp[ph][accept], roots[ph][accept]
    with np.errstate(divide="ignore"):
        pc_gm = -20 * np.log10(np.abs(Lp[accept]))
    # ---- end points: omega = 0 (no pole of L there) and omega = infinity
    zero_pc = st.cand & (np.abs(L0) > 1e-10 * np.maximum(1.0, st.topL))
    inf_pc = ok & (D_L <= -_L_MIN)
    with np.errstate(divide="ignore", invalid="ignore"):
        pc_p = np.concatenate([np.flatnonzero(zero_pc), pc_p, np.flatnonzero(inf_pc)])
        pc_w = np.concatenate([np.zeros(int(zero_pc.sum())), pc_w,
                               np.full(int(inf_pc.sum()), np.inf)])
        pc_gm = np.concatenate([-20 * np.log10(-L0[zero_pc]), pc_gm,
                                -20 * np.log10(-D_L[inf_pc])])
    og = np.lexsort((gc_w, gc_p))
    gc_p, gc_w, gc_pm, gc_dm = gc_p[og], gc_w[og], pm[og], gc_dm[og]
    op = np.lexsort((pc_w, pc_p))
    pc_p, pc_w, pc_gm = pc_p[op], pc_w[op], pc_gm[op]
    # ---- worst margins per point (ties: the lowest frequency, as the scalar path)
    up, down = pc_gm > 0, pc_gm <= 0
    gm, gm_w = _worst(N, pc_p[up], pc_w[up], pc_gm[up], pc_gm[up], np.inf)
    gml, gml_w = _worst(N, pc_p[down], pc_w[down], -pc_gm[down], pc_gm[down], -np.inf)
    pmv, pm_w = _worst(N, gc_p, gc_w, np.abs(gc_pm), gc_pm, np.inf)
    dm = np.full(N, np.inf)
    if gc_p.size:
        np.minimum.at(dm, gc_p, gc_dm)
    # ---- balanced disk margin
    alpha, alpha_w = _disk(ch, st.disk, mids, stable, origin, D_L)
    dgm, dpm = disk_variations(alpha)
    out = dict(gm_db=gm, gm_omega=gm_w, gm_low_db=gml, gm_low_omega=gml_w, pm_deg=pmv,
               pm_omega=pm_w, delay_margin=dm, disk_alpha=alpha, disk_omega=alpha_w,
               disk_gm_db=dgm, disk_pm_deg=dpm)
    for k, v in out.items():
        v = v.astype(float)
        v[~ok] = np.nan
        out[k] = v
    gsel, psel = ok[gc_p], ok[pc_p]
    return BatchMargins(
        name=st.name, **out, verdict=verdict,
        gc_point=gc_p[gsel], gc_omega=gc_w[gsel], gc_pm_deg=gc_pm[gsel],
        gc_delay_margin=gc_dm[gsel], pc_point=pc_p[psel], pc_omega=pc_w[psel],
        pc_gm_db=pc_gm[psel], reason=reason.astype(object))


def _by_point(p: np.ndarray, *arrays: np.ndarray) -> tuple[np.ndarray, ...]:
    """``p`` and ``arrays`` reordered by point (the dense blocks run in grid-width order; in
    point order the modal gathers of the refinements stay local in memory)."""
    o = np.argsort(p, kind="stable")
    return tuple(x[o] for x in (p, *arrays))


def _worst(N: int, pts, omega, key, value, empty: float):
    """Per point, ``value`` and ``omega`` of the entry with the smallest ``key`` (NaN keys
    last; the first in frequency on ties); ``empty`` and NaN where a point has no entry.
    ``pts`` sorted, ``omega`` ascending within each point (as :func:`_finish` orders them):
    the first entry of a point at its smallest key, no sort needed."""
    best = np.full(N, empty)
    best_w = np.full(N, np.nan)
    if pts.size:
        starts = np.flatnonzero(np.r_[True, pts[1:] != pts[:-1]])
        size = np.diff(np.r_[starts, pts.size])
        low = np.fmin.reduceat(key, starts)  # NaN only where all of a point's keys are NaN
        hit = np.flatnonzero((key == np.repeat(low, size)) | np.repeat(np.isnan(low), size))
        sel = hit[np.r_[True, pts[hit][1:] != pts[hit][:-1]]]
        best[pts[sel]] = value[sel]
        best_w[pts[sel]] = omega[sel]
    return best, best_w


def _disk(ch: Channel, disk: dict, mids, stable, origin, D_L):
    """``alpha = 1 / max |S - 1/2|`` per stable point; 0 for the others."""
    peak, wpk = disk["peak"].copy(), disk["w"].copy()
    z = origin & (peak < 0.5)  # L(0) infinite: S(0) = 0, |S - 1/2| = 1/2 at omega = 0
    peak, wpk = np.where(z, 0.5, peak), np.where(z, 0.0, wpk)
    cands = list(disk["cand"])
    if mids:  # bisection midpoints near the largest value, bracketed by their interval
        mp = np.concatenate([m["p"] for m in mids])
        mg = np.abs(np.concatenate([m["H"] for m in mids]) + 0.5)
        sel = np.flatnonzero(stable[mp] & (mg >= _NEAR_PEAK * peak[mp]))
        best = np.full(peak.size, -np.inf)
        np.maximum.at(best, mp[sel], mg[sel])
        sel = sel[mg[sel] == best[mp[sel]]]
        cands.append((mp[sel], np.concatenate([m["w"] for m in mids])[sel],
                      np.concatenate([m["a"] for m in mids])[sel],
                      np.concatenate([m["b"] for m in mids])[sel]))
    cp, cx, ca, cb = (np.concatenate([c[k] for c in cands]) for k in range(4))
    keep = stable[cp]
    cp, cx, ca, cb = cp[keep], cx[keep], ca[keep], cb[keep]
    if cp.size:
        x, gx = disk_peak(ch, cp, cx, ca, cb)
        best = np.full(peak.size, -np.inf)
        np.maximum.at(best, cp, gx)
        q = np.flatnonzero((gx == best[cp]) & (gx > peak[cp]))
        peak[cp[q]], wpk[cp[q]] = gx[q], x[q]
    with np.errstate(divide="ignore", invalid="ignore"):
        sinf = np.abs(1.0 / (1.0 + D_L) - 0.5)
    up = sinf > peak
    peak, wpk = np.where(up, sinf, peak), np.where(up, np.inf, wpk)
    with np.errstate(divide="ignore"):
        alpha = np.where(peak == 0, np.inf, 1.0 / peak)
    alpha = np.where(stable, alpha, 0.0)
    wpk = np.where(stable, wpk, np.nan)
    return alpha, wpk


# ------------------------------------------------------------------------------ public
def batch_margins(loops: StackedSS, name: str = "", chunk: int = 2048) -> BatchMargins:
    """Margins of N stacked SISO loop transfers ``L`` (negative feedback ``u = -y``).

    The batched counterpart of :func:`fcsdesign.analysis.margins.margins` (equal to it to
    1e-6 relative on GM, PM, disk alpha and the stability verdict). A point whose loop is
    ill-posed (``1 + L(inf) = 0``) or non-finite gets a reason instead of numbers.
    """
    if not isinstance(loops, StackedSS):
        raise DesignError(f"batch_margins: received {type(loops).__name__}; expected a "
                          "StackedSS of SISO loops (fcsdesign.plant.stacked.stack)")
    if loops.B.shape[2] != 1 or loops.C.shape[1] != 1:
        raise DesignError(f"batch_margins: {loops.C.shape[1]}x{loops.B.shape[2]} systems "
                          "received; expected SISO loops (break one loop per stack)")
    parts = []
    for _, L in loops.chunks(chunk):
        parts.append(_loop_chunk(L, name or L.name))
    return BatchMargins.concatenate(parts)


def _loop_chunk(L: StackedSS, name: str) -> BatchMargins:
    A, B, C = L.A, L.B[:, :, 0], L.C[:, 0, :]
    D = L.D[:, 0, 0]
    reason = np.array(L.reason, dtype=object)
    fin = L.valid
    reason[~fin & (reason == "")] = "non-finite loop matrices"
    k = 1.0 + D
    ill = fin & (np.abs(k) < 1e-12)
    reason[ill] = "1 + L(inf) = 0: u = -y feedback is ill-posed"
    ok = reason == ""
    kk = np.where(ok, k, 1.0)
    Acl = A - (B / kk[:, None])[:, :, None] * C[:, None, :]
    mf = modal_form(Acl, ok)
    reason[ok & mf.failed] = "closed-loop eigenvalues did not converge"
    ch = Channel.of(mf, -B / kk[:, None], C / kk[:, None], -D / kk)
    return _margins_chunk(ch, np.where(ok, D, np.nan), reason, name)
