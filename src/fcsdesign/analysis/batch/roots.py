"""Root and extremum searches of the batched margins, vectorised over flat lists.

Safeguarded Newton iterations (a step that leaves its bracket is replaced by bisection) on
the modal form of a channel ``H`` (:class:`~fcsdesign.analysis.batch.modal.Channel`), with
``' = d/dw`` and ``H' = dH/ds``: ``d/dw H(jw) = j H'``, ``d2/dw2 H(jw) = -H''``.
"""

from __future__ import annotations

import numpy as np

from fcsdesign.analysis.batch.modal import Channel

_PEAK_STEPS = 10


def solve_roots(ch: Channel, pidx, a, b, fa, fb, kind) -> tuple[np.ndarray, np.ndarray]:
    """Safeguarded Newton on ``Re S(jw) - 1/2`` (kind 0) or ``Im S(jw)`` (kind 1): the roots
    and ``H`` there (a root is the last point evaluated, the next Newton step being below
    1e-13 relative, or its bracket that small). The unconverged brackets shrink away."""
    x = np.where(fb != fa, a - fa * (b - a) / (fb - fa), 0.5 * (a + b))
    x = np.clip(x, a, b)
    root, H_root = x.copy(), np.full(x.size, np.nan + 0j)
    ia, p, g0 = np.arange(x.size), pidx, kind == 0
    for _ in range(60):
        if not ia.size:
            break
        H, dH = ch.flat(p, 1j * x, deriv=True)
        f = np.where(g0, H.real + 0.5, H.imag)  # Re S - 1/2 = Re H + 1/2; Im S = Im H
        df = np.where(g0, -dH.imag, dH.real)  # d/dw: dS/dw = j dH/ds
        same = np.sign(f) == np.sign(fa)
        a = np.where(same, x, a)
        fa = np.where(same, f, fa)
        b = np.where(same, b, x)
        with np.errstate(divide="ignore", invalid="ignore"):
            xn = x - f / df
        # converged: a Newton step below 1e-13 relative, or the bracket that small
        done = (np.abs(xn - x) <= 1e-13 * np.abs(x)) | (f == 0) | ((b - a) <= 1e-13 * np.abs(b))
        bad = ~np.isfinite(xn) | (xn <= a) | (xn >= b)
        xn = np.where(bad, 0.5 * (a + b), xn)
        if not done.any():
            x = xn
            continue
        root[ia[done]], H_root[ia[done]] = x[done], H[done]
        live = ~done
        ia, p, g0, x, a, b, fa = (v[live] for v in (ia, p, g0, xn, a, b, fa))
    if ia.size:
        root[ia], H_root[ia] = x, ch.flat(p, 1j * x)[0]
    return root, H_root


def tangencies(ch: Channel, tang: list, br: list) -> None:
    """For each near-tangency, the extremum of f (``Re S - 1/2`` or ``Im S``) between the
    grid neighbours by safeguarded Newton on f' (``flat2``); where it has the other sign, two
    brackets (appended to ``br`` as (kind, point, a, b, f(a), f(b), H(a), H(b)), NaN where H
    is not known). ``' = d/dw``: ``(Re H)' = -Im H'(s)``, ``(Re H)'' = -Re H''``, ``(Im H)' =
    Re H'``, ``(Im H)'' = -Im H''``."""
    if not tang:
        return
    kind, p, a, x, b, fa, fb, sg = (np.concatenate([t[k] for t in tang]) for k in range(8))
    a0, b0 = a.copy(), b.copy()
    g = kind == 0
    for _ in range(_PEAK_STEPS):
        H, d1, d2 = ch.flat2(p, 1j * x)
        f1 = np.where(g, -d1.imag, d1.real) * sg  # derivative of sg * f (minimised)
        f2 = np.where(g, -d2.real, -d2.imag) * sg
        a = np.where(f1 < 0, x, a)  # the minimum of sg * f lies downhill
        b = np.where(f1 < 0, b, x)
        with np.errstate(divide="ignore", invalid="ignore"):
            xn = x - f1 / f2
        ok = np.isfinite(xn) & (f2 > 0) & (xn > a) & (xn < b)
        x = np.where(ok, xn, 0.5 * (a + b))
    H = ch.flat(p, 1j * x)[0]
    fx = np.where(g, H.real + 0.5, H.imag)
    hit = np.flatnonzero(fx * sg < 0)
    unknown = np.full(hit.size, np.nan + 0j)  # H at the grid neighbours (not kept)
    for lo, hi, flo, fhi, Hlo, Hhi in ((a0, x, fa, fx, unknown, H[hit]),
                                       (x, b0, fx, fb, H[hit], unknown)):
        br.append((kind[hit], p[hit], lo[hit], hi[hit], flo[hit], fhi[hit], Hlo, Hhi))


def disk_peak(ch: Channel, pts, x, a, b):
    """Local maximum of ``|S(jw) - 1/2|`` in ``[a, b]`` from the sample ``x``: safeguarded
    Newton on the derivative of ``g = |F|^2``, ``F = S - 1/2`` (``' = d/dw``:
    ``g' = 2 Re(conj F F')``, ``g'' = 2 Re(conj F F'') + 2 |F'|^2``, ``F' = j dH/ds``,
    ``F'' = -d2H/ds2``), bisecting the bracket when a step leaves it."""
    best_x = x.copy()
    best_g = np.full(x.size, -np.inf)
    live = np.arange(x.size)
    for _ in range(_PEAK_STEPS):
        xi, ai, bi = x[live], a[live], b[live]
        H, d1, d2 = ch.flat2(pts[live], 1j * xi)
        F, F1, F2 = H + 0.5, 1j * d1, -d2
        g = np.abs(F)
        up = g > best_g[live]
        best_x[live[up]], best_g[live[up]] = xi[up], g[up]
        g1 = 2 * (F.conj() * F1).real
        g2 = 2 * ((F.conj() * F2).real + np.abs(F1) ** 2)
        ai = np.where(g1 > 0, xi, ai)  # the maximum lies uphill
        bi = np.where(g1 > 0, bi, xi)
        with np.errstate(divide="ignore", invalid="ignore"):
            xn = xi - g1 / g2
        newton = np.isfinite(xn) & (g2 < 0) & (xn > ai) & (xn < bi)
        # converged: a Newton step below 1e-9 relative (the peak value is then exact to
        # ~1e-18), or the bracket that small
        done = ((g2 < 0) & (np.abs(xn - xi) <= 1e-9 * np.abs(xi))) | (bi - ai <= 1e-9 * bi)
        x[live], a[live], b[live] = np.where(newton, xn, 0.5 * (ai + bi)), ai, bi
        live = live[~done]
        if not live.size:
            break
    if live.size:
        g = np.abs(ch.flat(pts[live], 1j * x[live])[0] + 0.5)
        up = g > best_g[live]
        best_x[live[up]], best_g[live[up]] = x[live][up], g[up]
    return best_x, best_g
