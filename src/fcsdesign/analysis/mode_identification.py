"""Names of the modes of a plant or closed loop: which roots are the phugoid, the short period,
the roll, spiral and Dutch roll (used by :func:`fcsdesign.analysis.modes.modes`).

By participation: the participation factors p_ki = |v_ki w_ik| of the airframe states (right
eigenvector v, left eigenvector w; Pérez-Arriaga, Verghese & Schweppe, IEEE Trans. PAS-101,
1982) score each root for each mode's states (short period w/alpha, q; phugoid u, theta; roll
p; spiral phi; Dutch roll v/beta, r), and the modes of one axis are assigned together: the
assignment with the largest total participation over the roots it names. By continuity: a
closed loop's roots are followed from the uncoupled airframe (named by participation) as the
coupling grows from 0 (:func:`fcsdesign.analysis.continuation.follow_eigenvalues`), each
carrying its open-loop name; where roots of two origins meet, participation decides.
"""

from __future__ import annotations

from itertools import combinations
from typing import TYPE_CHECKING

import numpy as np

from fcsdesign.analysis.continuation import follow_eigenvalues
from fcsdesign.conventions import airframe_states

if TYPE_CHECKING:
    import control as ct

_IMAG_TOL = 1e-9
_GROUPS = {
    "short_period": ("w", "alpha", "q"),
    "phugoid": ("u", "theta"),
    "roll": ("p",),
    "spiral": ("phi",),
    "dutch_roll": ("v", "beta", "r"),
}
_GROUPED = ("short_period", "phugoid", "dutch_roll")  # pair modes: complex, or two real roots
MODE_ORDER = ("short_period", "phugoid", "roll", "spiral", "dutch_roll", "roll_spiral")


def participation(V: np.ndarray) -> np.ndarray:
    """Participation factors p_ki = |v_ki w_ik|, each mode's column normalised to sum 1 (a
    defective matrix, whose eigenvectors do not invert, falls back on the pseudo-inverse)."""
    try:
        W = np.linalg.inv(V)
    except np.linalg.LinAlgError:
        W = np.linalg.pinv(V)
    P = np.nan_to_num(np.abs(V * W.T), nan=0.0, posinf=0.0)
    total = P.sum(axis=0, keepdims=True)
    return np.where(total > 0, P / np.where(total > 0, total, 1.0), 1.0 / len(P))


def scores(P: np.ndarray, units: list[list[int]], index: dict[str, int]) -> dict[str, list]:
    """Participation of each mode's state group, per unit (mean over a unit's roots)."""
    means = [(P[:, u].sum(axis=1) / len(u)).tolist() for u in units]  # mean over a unit
    score = {k: [sum(m[index[s]] for s in grp if s in index) for m in means]
             for k, grp in _GROUPS.items()}
    score["roll_spiral"] = [a + b for a, b in zip(score["roll"], score["spiral"], strict=True)]
    for s in ("psi", "h"):
        score[s] = [m[index[s]] if s in index else 0.0 for m in means]
    return score


def _pair_flags(eigs: tuple[float, float]) -> tuple[str, ...]:
    """Flags of a pair of real roots: overdamped when both converge, else aperiodic, divergent."""
    return ("overdamped",) if max(eigs) < 0 else ("aperiodic", "divergent")


def _real_pairs(units, value, reals, threshold=0.2, member=0.05):
    """(units, mean value) of each pair of real roots whose mean exceeds ``threshold``."""
    out = []
    for a, b in combinations(reals, 2):
        v = 0.5 * (value[a] + value[b])
        if v > threshold and min(value[a], value[b]) > member:
            out.append(((a, b), v))
    return out


def identify(units, score, index, lam) -> list[tuple[str, tuple[int, ...], tuple[str, ...]]]:
    """Classical modes by participation alone (open loop, or the airframe block of a loop)."""
    found: list = []
    taken: set[int] = set()
    if {"w", "alpha", "q"} & set(index):
        found += _longitudinal(units, score, lam, taken)
    if {"p", "r"} <= set(index):
        found += _lateral(units, score, lam, taken)
    return found


def _free_reals(units, score, taken):
    return [u for u in range(len(units)) if u not in taken and len(units[u]) == 1
            and score["psi"][u] < 0.5 and score["h"][u] < 0.5]


def _longitudinal(units, score, lam, taken):
    """Short period and phugoid chosen together: the assignment of complex pairs (or pairs of
    real roots) with the largest total participation of (w, q) and (u, θ)."""
    reals = _free_reals(units, score, taken)
    cands = {}
    for kind in ("short_period", "phugoid"):
        c = [((u,), score[kind][u]) for u in range(len(units))
             if u not in taken and len(units[u]) == 2 and score[kind][u] > 0.2]
        c += _real_pairs(units, score[kind], reals)
        if kind == "phugoid":  # a divergence + subsidence (tuck) is no phugoid
            c = [x for x in c if not _negative_stiffness(x[0], units, lam)]
        cands[kind] = [None, *c]
    best, best_val = (None, None), 0.0
    for sp in cands["short_period"]:
        for ph in cands["phugoid"]:
            if sp and ph and set(sp[0]) & set(ph[0]):
                continue
            val = (sp[1] if sp else 0.0) + (ph[1] if ph else 0.0)
            if val > best_val + 1e-12:
                best, best_val = (sp, ph), val
    found = []
    for kind, pick in zip(("short_period", "phugoid"), best, strict=True):
        if pick is not None:
            taken.update(pick[0])
            found.append((kind, pick[0], _unit_flags(pick[0], units, lam)))
    return found


def _negative_stiffness(us, units, lam) -> bool:
    return len(us) == 2 and float(lam[units[us[0]][0]].real * lam[units[us[1]][0]].real) < 0


def _unit_flags(us, units, lam) -> tuple[str, ...]:
    if len(us) == 2:
        return _pair_flags((float(lam[units[us[0]][0]].real), float(lam[units[us[1]][0]].real)))
    return ()


def _lateral(units, score, lam, taken):
    """Roll, spiral and Dutch roll (or a coupled roll-spiral pair and the Dutch roll) chosen
    together: the assignment with the largest total participation of p, φ and (v, r) over
    the roots assigned; then a roll root paired with a compensator pole, if any."""
    reals = _free_reals(units, score, taken)
    rolls = [None] + [u for u in reals if score["roll"][u] > 0.05
                      and score["roll"][u] > 0.5 * score["dutch_roll"][u]]
    spirals = [None] + [u for u in reals if score["spiral"][u] > 0.05
                        and score["spiral"][u] > 0.5 * score["dutch_roll"][u]]
    cpx = [u for u in range(len(units)) if u not in taken and len(units[u]) == 2]
    drs = [None] + [((u,), score["dutch_roll"][u]) for u in cpx if score["dutch_roll"][u] > 0.1]
    drs += _real_pairs(units, score["dutch_roll"], reals)
    blocks: list = [("rs", (r, s)) for r in rolls for s in spirals if r is None or r != s]
    blocks += [("coupled", u) for u in cpx if score["roll_spiral"][u] > 0.3]
    best, best_val = None, 0.0
    for kind, b in blocks:
        used = {b} if kind == "coupled" else {x for x in b if x is not None}
        val = (2 * score["roll_spiral"][b] if kind == "coupled" else sum(
            score[k][x] for k, x in zip(("roll", "spiral"), b, strict=True) if x is not None))
        for d in drs:
            if d and set(d[0]) & used:
                continue
            total = val + (2 * d[1] if d else 0.0)  # each root of a pair counts
            if total > best_val + 1e-12:
                best, best_val = (kind, b, d), total
    found: list = []
    if best is None:
        return found
    kind, b, d = best
    if kind == "coupled":
        taken.add(b)
        found.append(("roll_spiral", (b,), ("roll_spiral_coupled",)))
    else:
        for name, u in zip(("roll", "spiral"), b, strict=True):
            if u is not None:
                taken.add(u)
                found.append((name, (u,), ()))
    if d is not None:
        taken.update(d[0])
        found.append(("dutch_roll", d[0], _unit_flags(d[0], units, lam)))
    pairs = [u for u in cpx if u not in taken]
    if pairs and kind == "rs" and b[0] is None and b[1] is not None:
        # the roll subsidence merged with a compensator pole (e.g. a washout)
        u = max(pairs, key=lambda k: score["roll"][k])
        if score["roll"][u] > max(0.1, score["dutch_roll"][u] * 0.5):
            taken.add(u)
            found.append(("roll", (u,), ("oscillatory_roll",)))
    return found


_LABELS_CACHE: dict[tuple, list[str | None] | None] = {}
_LABELS_CACHE_SIZE = 8


def continuity_labels(A, names, index, lam, open_loop) -> list[str | None] | None:
    """Each eigenvalue's mode name, carried from the uncoupled airframe by continuity (None:
    a controller root); None when there is nothing to continue from (an open loop).

    A pure function of its arguments, remembered for the last few distinct ones (the batched
    sweep names every chunk of a group from the same nominal closed loop)."""
    A, lam = np.asarray(A, float), np.asarray(lam, complex)
    if open_loop is None:
        ref = None
    else:
        A_ol = np.asarray(open_loop.A, float)
        ref = (tuple(open_loop.state_labels), A_ol.shape, A_ol.tobytes())
    key = (A.shape, A.tobytes(), tuple(names), tuple(index.items()), lam.tobytes(), ref)
    if key not in _LABELS_CACHE:
        if len(_LABELS_CACHE) >= _LABELS_CACHE_SIZE:
            _LABELS_CACHE.pop(next(iter(_LABELS_CACHE)))
        _LABELS_CACHE[key] = _continuity_labels(A, names, index, lam, open_loop)
    out = _LABELS_CACHE[key]
    return None if out is None else list(out)


def _continuity_labels(A, names, index, lam, open_loop) -> list[str | None] | None:
    """:func:`continuity_labels`, computed."""
    air = sorted(index.values())
    ctrl = [i for i in range(A.shape[0]) if i not in set(air)]
    canon = {i: s for s, i in index.items()}
    A_air = A[np.ix_(air, air)]
    if open_loop is not None:
        ref = _reference_block(open_loop, [canon[i] for i in air])
        if ref is not None:
            A_air = ref
        elif not ctrl:
            return None
    elif not ctrl or not air:
        return None
    air_names = [canon[i] for i in air]
    lam_a, V_a = np.linalg.eig(A_air)
    units_a = units_of(lam_a)
    index_a = {s: k for k, s in enumerate(air_names)}
    found_a = identify(units_a, scores(participation(V_a), units_a, index_a), index_a, lam_a)
    lab_a: list[str | None] = [None] * len(lam_a)
    for kind, us, _ in found_a:
        for u in us:
            for i in units_a[u]:
                lab_a[i] = kind
    A0 = np.zeros_like(A)
    A0[np.ix_(air, air)] = A_air
    A0[np.ix_(ctrl, ctrl)] = A[np.ix_(ctrl, ctrl)]
    lam_c = np.linalg.eigvals(A[np.ix_(ctrl, ctrl)]) if ctrl else np.zeros(0, complex)
    lam0 = np.concatenate([lam_a, lam_c])
    lam1 = follow_eigenvalues(A0, A, lam0)
    if lam1 is None:
        return None
    labels0 = lab_a + [None] * len(lam_c)
    # start-up time: scipy.optimize (0.9 s) is imported by the closed loops that use it
    from scipy.optimize import linear_sum_assignment

    rows, cols = linear_sum_assignment(np.abs(lam1[:, None] - lam[None, :]))
    labels: list[str | None] = [None] * len(lam)
    for r, c in zip(rows, cols, strict=True):
        labels[c] = labels0[r]
    return labels


def _reference_block(open_loop: ct.StateSpace, air_names: list[str]) -> np.ndarray | None:
    """The open loop's A in the closed loop's airframe-state order (None if the states differ)."""
    ol_names = list(open_loop.state_labels)
    ol_index = airframe_states(ol_names)
    if set(ol_index) != set(air_names) or len(ol_names) != len(air_names):
        return None
    order = [ol_index[s] for s in air_names]
    return np.asarray(open_loop.A, float)[np.ix_(order, order)]


def from_labels(units, labels, score, lam):
    """Name each unit from the origins of its roots (continuity), participation breaking ties."""
    proposals: dict[str, list] = {}
    halves: dict[str, list[int]] = {}
    for u, members in enumerate(units):
        labs = [labels[i] for i in members]
        kinds = {x for x in labs if x}
        if not kinds:
            continue
        if len(members) == 1:
            kind = labs[0]
            if kind in (*_GROUPED, "roll_spiral"):
                halves.setdefault(kind, []).append(u)
            else:
                proposals.setdefault(kind, []).append((1, score[kind][u], (u,), ()))
            continue
        if kinds >= {"roll", "spiral"} or kinds == {"roll_spiral"}:
            kind = "roll_spiral"
        else:
            kind = max(kinds, key=lambda k: (labs.count(k), score[k][u]))
        flags: tuple[str, ...] = ()
        if kind == "roll_spiral":
            flags = ("roll_spiral_coupled",)
        elif kind in ("roll", "spiral"):
            flags = (f"oscillatory_{kind}",)
        proposals.setdefault(kind, []).append((labs.count(kind) or 1, score[kind][u], (u,),
                                               flags))
    for kind, us in halves.items():
        if len(us) < 2:
            continue
        a, b = sorted(us, key=lambda k: -score[kind][k])[:2]
        if kind == "roll_spiral":  # a coupled pair split again: p-richer root is the roll
            r, s = (a, b) if score["roll"][a] >= score["roll"][b] else (b, a)
            proposals.setdefault("roll", []).append((1, score["roll"][r], (r,), ()))
            proposals.setdefault("spiral", []).append((1, score["spiral"][s], (s,), ()))
            continue
        proposals.setdefault(kind, []).append(
            (2, 0.5 * (score[kind][a] + score[kind][b]), (a, b), _unit_flags((a, b), units, lam)))
    found = []
    taken: set[int] = set()
    for kind in MODE_ORDER:
        cands = [c for c in proposals.get(kind, []) if not set(c[2]) & taken]
        if kind == "phugoid":
            cands = [c for c in cands if not _negative_stiffness(c[2], units, lam)]
        if not cands:
            continue
        strength, _, us, flags = max(cands, key=lambda c: (c[0], c[1]))
        taken.update(us)
        found.append((kind, us, flags))
    return found


def units_of(lam: np.ndarray) -> list[list[int]]:
    """Group eigenvalue indices: conjugate pairs together, real roots alone."""
    used: set[int] = set()
    units = []
    for i in np.argsort(-np.abs(lam)):
        if i in used:
            continue
        used.add(i)
        if abs(lam[i].imag) > _IMAG_TOL * max(1.0, abs(lam[i])):
            j = min((k for k in range(len(lam)) if k not in used),
                    key=lambda k: abs(lam[k] - np.conj(lam[i])))
            used.add(j)
            units.append([int(i), int(j)] if lam[i].imag > 0 else [int(j), int(i)])
        else:
            units.append([int(i)])
    return units


