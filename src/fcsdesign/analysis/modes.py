"""Modal analysis: eigenvalues, eigenvectors and identification of the classical modes.

Modes are identified from the participation factors p_ki = |v_ki w_ik| of the airframe
states (right eigenvector v, left eigenvector w; Pérez-Arriaga, Verghese & Schweppe, IEEE
Trans. PAS-101, 1982), not by sorting frequencies, so extra states (actuators, filters,
integrators) do not confuse the identification. Participation factors do not depend on the
units of the states. The modes of one axis are assigned together (the assignment with the
largest total participation of each mode's states), and a closed loop's modes by continuity
with the open loop's as the loop gain grows from 0 (:mod:`fcsdesign.analysis.continuation`),
so a root keeps its name when it moves past another, and the rank of the real roots names
nothing.

Modal parameters for λ = n ± iω (seeds-digest §5.8; Etkin & Reid 1996 §6.2):
ω_n = |λ|, ζ = −n/ω_n, T = 2π/ω, t_half = ln 2/|n| (n < 0), t_double = ln 2/n (n > 0),
N_half = t_half/T. An overdamped pair of real roots is reported as an equivalent second-order
mode with ω_n = √(λ1 λ2) and ζ = −(λ1 + λ2)/(2 ω_n).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from itertools import combinations

import control as ct
import numpy as np
from scipy.optimize import linear_sum_assignment

from fcsdesign.analysis.continuation import follow_eigenvalues

LN2 = math.log(2.0)
_GROUPS = {
    "short_period": ("w", "alpha", "q"),
    "phugoid": ("u", "theta"),
    "roll": ("p",),
    "spiral": ("phi",),
    "dutch_roll": ("v", "beta", "r"),
}
_LONG = {"u", "w", "alpha", "q", "theta"}
_LAT = {"v", "beta", "p", "r", "phi"}
_IMAG_TOL = 1e-9


@dataclass(frozen=True)
class Mode:
    """One mode: its eigenvalue(s) and modal parameters (SI; None where undefined)."""

    name: str
    eigenvalues: tuple[complex, ...]
    omega_n: float | None
    zeta: float | None
    period: float | None
    t_half: float | None
    t_double: float | None
    n_half: float | None
    time_constant: float | None
    eigenvector: dict[str, complex] = field(default_factory=dict)
    participation: dict[str, float] = field(default_factory=dict)
    flags: tuple[str, ...] = ()

    @property
    def stable(self) -> bool:
        """All eigenvalues strictly in the left half plane."""
        return all(ev.real < 0 for ev in self.eigenvalues)

    def to_dict(self) -> dict:
        """JSON-safe dict (the ``fcsdesign modes --json`` mode schema)."""
        return {
            "name": self.name,
            "eigenvalues": [[float(e.real), float(e.imag)] for e in self.eigenvalues],
            "omega_n": self.omega_n,
            "zeta": self.zeta,
            "period_s": self.period,
            "t_half_s": self.t_half,
            "t_double_s": self.t_double,
            "n_half": self.n_half,
            "time_constant_s": self.time_constant,
            "flags": list(self.flags),
        }

    def __str__(self) -> str:
        ev = ", ".join(_fmt_complex(e) for e in self.eigenvalues)
        parts = [f"{self.name}: {ev}"]
        for label, val, unit in (("wn", self.omega_n, " rad/s"), ("zeta", self.zeta, ""),
                                 ("T", self.period, " s"), ("t_half", self.t_half, " s"),
                                 ("t_double", self.t_double, " s"), ("N_half", self.n_half, ""),
                                 ("tau", self.time_constant, " s")):
            if val is not None:
                parts.append(f"{label} = {val:.4g}{unit}")
        if self.flags:
            parts.append("[" + ", ".join(self.flags) + "]")
        return "; ".join(parts)


def _fmt_complex(e: complex) -> str:
    if abs(e.imag) < _IMAG_TOL:
        return f"{e.real:.6g}"
    return f"{e.real:.6g} {'+' if e.imag > 0 else '-'} {abs(e.imag):.6g}i"


@dataclass(frozen=True)
class ModeTable:
    """The modes of one system: identified modes by name, the rest in ``other``."""

    modes: tuple[Mode, ...]
    eigenvalues: tuple[complex, ...]
    states: tuple[str, ...]

    def _get(self, name: str) -> Mode | None:
        return next((m for m in self.modes if m.name == name), None)

    phugoid = property(lambda self: self._get("phugoid"))
    short_period = property(lambda self: self._get("short_period"))
    roll = property(lambda self: self._get("roll"))
    spiral = property(lambda self: self._get("spiral"))
    dutch_roll = property(lambda self: self._get("dutch_roll"))
    roll_spiral = property(lambda self: self._get("roll_spiral"))

    @property
    def other(self) -> tuple[Mode, ...]:
        """Modes not identified as a classical airframe mode."""
        return tuple(m for m in self.modes if m.name == "other")

    @property
    def all(self) -> tuple[Mode, ...]:
        """Every mode, identified ones first."""
        return self.modes

    @property
    def stable(self) -> bool:
        """All eigenvalues strictly in the left half plane."""
        return all(e.real < 0 for e in self.eigenvalues)

    def to_dict(self) -> dict:
        """JSON-safe dict: eigenvalues as [re, im] pairs and the mode list."""
        return {
            "eigenvalues": [[float(e.real), float(e.imag)] for e in self.eigenvalues],
            "modes": [m.to_dict() for m in self.modes],
        }

    def eigenvector_table(self) -> str:
        """Magnitude and phase (deg) of each mode's eigenvector, normalised to θ or φ."""
        lines = []
        for m in self.modes:
            if not m.eigenvector:
                continue
            cells = ", ".join(f"{s}: {abs(v):.4g}∠{math.degrees(np.angle(v)):.1f}°"
                              for s, v in m.eigenvector.items())
            lines.append(f"{m.name:13s} {cells}")
        return "\n".join(lines)

    def __str__(self) -> str:
        head = f"{'mode':14s}{'eigenvalue(s)':>30s}{'wn rad/s':>10s}{'zeta':>9s}{'T s':>9s}" \
               f"{'t1/2 s':>9s}{'t2 s':>9s}{'N1/2':>7s}"
        rows = [head, "-" * len(head)]
        for m in self.modes:
            ev = _fmt_complex(m.eigenvalues[0])
            if len(m.eigenvalues) == 2 and abs(m.eigenvalues[0].imag) < _IMAG_TOL:
                ev += ", " + _fmt_complex(m.eigenvalues[1])
            elif len(m.eigenvalues) == 2:
                ev = ev.replace("+", "±", 1)
            name = m.name + ("*" if m.flags else "")
            rows.append(f"{name:14s}{ev:>30s}" + "".join(
                f"{'' if v is None else f'{v:.4g}':>{w}s}" for v, w in (
                    (m.omega_n, 10), (m.zeta, 9), (m.period, 9), (m.t_half, 9),
                    (m.t_double, 9), (m.n_half, 7))))
        flagged = [f"* {m.name}: {', '.join(m.flags)}" for m in self.modes if m.flags]
        return "\n".join(rows + flagged)


def modal_parameters(eigs: tuple[complex, ...]) -> dict:
    """ω_n, ζ, period, t_half, t_double, N_half, time constant of one or two eigenvalues."""
    out = dict(omega_n=None, zeta=None, period=None, t_half=None, t_double=None, n_half=None,
               time_constant=None)
    if len(eigs) == 1:
        lam = eigs[0].real
        if lam != 0.0:
            out["time_constant"] = -1.0 / lam if lam < 0 else None
            out["t_half" if lam < 0 else "t_double"] = LN2 / abs(lam)
        return _finite(out)
    l1, l2 = eigs
    if abs(l1.imag) > _IMAG_TOL:
        n, w = l1.real, abs(l1.imag)
        wn = math.hypot(n, w)
        out.update(omega_n=wn, zeta=-n / wn, period=2 * math.pi / w)
        if n < 0:
            out["t_half"] = LN2 / -n
            out["n_half"] = out["t_half"] / out["period"]
        elif n > 0:
            out["t_double"] = LN2 / n
        return _finite(out)
    a, b = sorted((l1.real, l2.real), key=abs)  # a: slower root
    prod = a * b
    if prod > 0:
        wn = math.sqrt(prod)
        out.update(omega_n=wn, zeta=-(a + b) / (2 * wn))
    if a < 0 and b < 0:
        out["t_half"] = LN2 / -a
    elif max(a, b) > 0:
        out["t_double"] = LN2 / max(a, b)
    return _finite(out)


def _finite(out: dict) -> dict:
    """None for a parameter that overflowed (a root within 1e-308 of zero)."""
    return {k: (v if v is None or math.isfinite(v) else None) for k, v in out.items()}


def modes(sys: ct.StateSpace | np.ndarray, states: list[str] | None = None, *,
          open_loop: ct.StateSpace | None = None) -> ModeTable:
    """Eigen-analysis of a plant or closed loop, with the classical modes identified.

    ``sys`` is a named ``control.StateSpace`` (or an A matrix with ``states``); airframe states
    are recognised by name (u, w/alpha, q, theta; v/beta, p, r, phi). Any other states are
    allowed. Phugoid, short period, roll, spiral and Dutch roll are assigned by participation;
    a complex pair dominated by p and φ is reported as ``roll_spiral`` (coupled roll-spiral
    oscillation, MIL-F-8785C §3.3.1.4) with the flag ``roll_spiral_coupled``.

    A closed loop (states other than the airframe's) is named by continuity: the modes of the
    airframe block (or of ``open_loop``, the bare airframe, when given: then static feedback is
    undone too) are named by participation, and each root is followed as the coupling grows
    from 0 to the closed loop (:func:`fcsdesign.analysis.continuation.follow_eigenvalues`).
    Where roots of two origins meet (a real roll root and a washout pole become one complex
    pair: ``oscillatory_roll``; roll and spiral: ``roll_spiral``) participation decides.
    A pair of real roots is a mode's ``overdamped`` form when both converge; with a divergent
    root it is flagged ``aperiodic``, ``divergent``. A long-period pair split into a divergence
    and a subsidence (λ1 λ2 < 0: the transonic "tuck", M_u < 0) is no phugoid: its divergent
    root is ``other``, flagged ``speed_divergence``.
    """
    if isinstance(sys, ct.StateSpace):
        A = np.asarray(sys.A, float)
        names = list(sys.state_labels)
    else:
        A = np.atleast_2d(np.asarray(sys, float))
        names = list(states or [f"x[{i}]" for i in range(A.shape[0])])
    if A.size == 0:
        return ModeTable((), (), tuple(names))
    lam, V = np.linalg.eig(A)
    P = _participation(V)
    units = _units(lam)
    index = _airframe_index(names)
    score = _scores(P, units, index)
    labels = _continuity_labels(A, names, index, lam, open_loop)
    if labels is None:
        found = _identify(units, score, index, lam)
    else:
        found = _from_labels(units, labels, score, lam)
    taken = {u for _, us, _ in found for u in us}
    ref = index.get("theta", index.get("phi"))
    result = [_mode(kind, [i for u in us for i in units[u]], lam, V, P, names, ref, flags)
              for kind, us, flags in sorted(found, key=lambda f: _ORDER.index(f[0]))]
    for u, idx in enumerate(units):
        if u not in taken:
            part = P[:, idx].mean(axis=1)
            flags = [f"{s}_mode" for s in ("h", "psi") if s in index and part[index[s]] > 0.5]
            if (len(idx) == 1 and lam[idx[0]].real > 0 and {"w", "alpha", "q"} & set(index)
                    and score["phugoid"][u] > 0.5):
                flags.append("speed_divergence")
            result.append(_mode("other", idx, lam, V, P, names, ref, tuple(flags)))
    order = sorted(range(len(lam)), key=lambda i: (lam[i].real, -lam[i].imag))
    return ModeTable(tuple(result), tuple(complex(lam[i]) for i in order), tuple(names))


_GROUPED = ("short_period", "phugoid", "dutch_roll")  # pair modes: complex, or two real roots
_ORDER = ("short_period", "phugoid", "roll", "spiral", "dutch_roll", "roll_spiral")


def _participation(V: np.ndarray) -> np.ndarray:
    """Participation factors p_ki = |v_ki w_ik|, each mode's column normalised to sum 1 (a
    defective matrix, whose eigenvectors do not invert, falls back on the pseudo-inverse)."""
    try:
        W = np.linalg.inv(V)
    except np.linalg.LinAlgError:
        W = np.linalg.pinv(V)
    P = np.nan_to_num(np.abs(V * W.T), nan=0.0, posinf=0.0)
    total = P.sum(axis=0, keepdims=True)
    return np.where(total > 0, P / np.where(total > 0, total, 1.0), 1.0 / len(P))


def _scores(P: np.ndarray, units: list[list[int]], index: dict[str, int]) -> dict[str, list]:
    """Participation of each mode's state group, per unit (mean over a unit's roots)."""
    score = {k: [sum(P[index[s], u].mean() for s in grp if s in index) for u in units]
             for k, grp in _GROUPS.items()}
    score["roll_spiral"] = [a + b for a, b in zip(score["roll"], score["spiral"], strict=True)]
    for s in ("psi", "h"):
        score[s] = [P[index[s], u].mean() if s in index else 0.0 for u in units]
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


def _identify(units, score, index, lam) -> list[tuple[str, tuple[int, ...], tuple[str, ...]]]:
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


def _continuity_labels(A, names, index, lam, open_loop) -> list[str | None] | None:
    """Each eigenvalue's mode name, carried from the uncoupled airframe by continuity (None:
    a controller root); None when there is nothing to continue from (an open loop)."""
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
    units_a = _units(lam_a)
    index_a = {s: k for k, s in enumerate(air_names)}
    found_a = _identify(units_a, _scores(_participation(V_a), units_a, index_a), index_a, lam_a)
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
    rows, cols = linear_sum_assignment(np.abs(lam1[:, None] - lam[None, :]))
    labels: list[str | None] = [None] * len(lam)
    for r, c in zip(rows, cols, strict=True):
        labels[c] = labels0[r]
    return labels


def _reference_block(open_loop: ct.StateSpace, air_names: list[str]) -> np.ndarray | None:
    """The open loop's A in the closed loop's airframe-state order (None if the states differ)."""
    ol_names = list(open_loop.state_labels)
    ol_index = _airframe_index(ol_names)
    if set(ol_index) != set(air_names) or len(ol_names) != len(air_names):
        return None
    order = [ol_index[s] for s in air_names]
    return np.asarray(open_loop.A, float)[np.ix_(order, order)]


def _from_labels(units, labels, score, lam):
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
    for kind in _ORDER:
        cands = [c for c in proposals.get(kind, []) if not set(c[2]) & taken]
        if kind == "phugoid":
            cands = [c for c in cands if not _negative_stiffness(c[2], units, lam)]
        if not cands:
            continue
        strength, _, us, flags = max(cands, key=lambda c: (c[0], c[1]))
        taken.update(us)
        found.append((kind, us, flags))
    return found


_PREFIXES = ("lateral", "longitudinal", "plant", "airframe", "aircraft")
_CANONICAL = ("u", "w", "alpha", "q", "theta", "h", "v", "beta", "p", "r", "phi", "psi")


def _airframe_index(names: list[str]) -> dict[str, int]:
    """Index of each airframe state, also when ``interconnect`` prefixed it (``lateral_v``)."""
    index = {s: i for i, s in enumerate(names) if s in _CANONICAL}
    for s in _CANONICAL:
        if s in index:
            continue
        hits = [i for i, n in enumerate(names) if n.endswith("_" + s)]
        known = [i for i in hits if names[i][: -len(s) - 1] in _PREFIXES]
        if len(known) == 1 or (not known and len(hits) == 1):
            index[s] = (known or hits)[0]
    return index


def _units(lam: np.ndarray) -> list[list[int]]:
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


def _mode(kind, idx, lam, V, P, names, ref, flags) -> Mode:
    eigs = tuple(complex(lam[i]) if abs(lam[i].imag) > _IMAG_TOL else complex(lam[i].real)
                 for i in idx)
    vec = V[:, idx[0]]
    if ref is not None and abs(vec[ref]) > 1e-12:
        vec = vec / vec[ref]
    else:
        vec = vec / vec[np.argmax(np.abs(vec))]
    part = P[:, idx].mean(axis=1)
    return Mode(
        name=kind, eigenvalues=eigs, **modal_parameters(eigs),
        eigenvector={s: complex(v) for s, v in zip(names, vec, strict=True)},
        participation={s: float(p) for s, p in zip(names, part, strict=True)},
        flags=tuple(flags),
    )
