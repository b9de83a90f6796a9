"""Stacked state-space models: N linear systems with the same signals, as arrays.

A :class:`StackedSS` holds ``A (N, n, n)``, ``B (N, n, m)``, ``C (N, p, n)`` and
``D (N, p, m)`` for N systems that share their state, input and output names (N perturbed
airframes, N flight conditions of one plant, the N closed loops built from them). It is the
currency of the batched numerical core (:mod:`fcsdesign.analysis.batch`): no python-control
object per point. A point that could not be built carries a reason (``reason[i]`` non-empty)
and non-finite matrices, so it is reported, never silently evaluated.
"""

from __future__ import annotations

from collections.abc import Iterator, Sequence
from dataclasses import dataclass, field

import control as ct
import numpy as np

from fcsdesign.errors import DesignError


@dataclass(frozen=True, eq=False)
class StackedSS:
    """N continuous-time state-space systems with common signal names (SI, rad)."""

    A: np.ndarray
    B: np.ndarray
    C: np.ndarray
    D: np.ndarray
    states: tuple[str, ...]
    inputs: tuple[str, ...]
    outputs: tuple[str, ...]
    name: str = ""
    reason: tuple[str, ...] = field(default=())

    def __post_init__(self) -> None:
        A, B, C, D = (np.asarray(x, float) for x in (self.A, self.B, self.C, self.D))
        if A.ndim == 2:  # one system: a stack of one
            A, B, C, D = A[None], B[None], C[None], D[None]
        if A.ndim != 3 or B.ndim != 3 or C.ndim != 3 or D.ndim != 3:
            raise DesignError(f"StackedSS {self.name!r}: A {A.shape}, B {B.shape}, C {C.shape},"
                              f" D {D.shape}; expected 3-d arrays (N, rows, columns)")
        N, n = A.shape[0], A.shape[1]
        m, p = B.shape[2], C.shape[1]
        want = {"A": (N, n, n), "B": (N, n, m), "C": (N, p, n), "D": (N, p, m)}
        for key, arr in (("A", A), ("B", B), ("C", C), ("D", D)):
            if arr.shape != want[key]:
                raise DesignError(f"StackedSS {self.name!r}: {key} has shape {arr.shape}; "
                                  f"expected {want[key]} (N = {N}, n = {n}, m = {m}, p = {p})")
        if (len(self.states), len(self.inputs), len(self.outputs)) != (n, m, p):
            raise DesignError(f"StackedSS {self.name!r}: {len(self.states)} state, "
                              f"{len(self.inputs)} input, {len(self.outputs)} output names; "
                              f"expected {n}, {m}, {p}")
        reason = tuple(self.reason) if self.reason else ("",) * N
        if len(reason) != N:
            raise DesignError(f"StackedSS {self.name!r}: {len(reason)} reasons for {N} systems")
        object.__setattr__(self, "A", A)
        object.__setattr__(self, "B", B)
        object.__setattr__(self, "C", C)
        object.__setattr__(self, "D", D)
        object.__setattr__(self, "states", tuple(self.states))
        object.__setattr__(self, "inputs", tuple(self.inputs))
        object.__setattr__(self, "outputs", tuple(self.outputs))
        object.__setattr__(self, "reason", reason)

    # ------------------------------------------------------------------ shape and access
    def __len__(self) -> int:
        return int(self.A.shape[0])

    @property
    def nstates(self) -> int:
        return int(self.A.shape[1])

    @property
    def valid(self) -> np.ndarray:
        """(N,) bool: the point was built (no reason) and its matrices are finite."""
        ok = np.array([not r for r in self.reason], bool)
        for M in (self.A, self.B, self.C, self.D):
            ok &= np.isfinite(M).reshape(len(self), -1).all(axis=1)
        return ok

    def take(self, index: Sequence[int] | slice | np.ndarray) -> StackedSS:
        """The sub-stack at ``index`` (a slice, integer indices or a boolean mask)."""
        idx = np.arange(len(self))[index]
        reason = tuple(self.reason[index]) if isinstance(index, slice) else \
            tuple(self.reason[i] for i in np.atleast_1d(idx))  # (a slice: no loop per point)
        return StackedSS(self.A[idx], self.B[idx], self.C[idx], self.D[idx], self.states,
                         self.inputs, self.outputs, self.name, reason)

    def chunks(self, size: int) -> Iterator[tuple[slice, StackedSS]]:
        """Consecutive sub-stacks of at most ``size`` systems, with their slices."""
        if size < 1:
            raise DesignError(f"chunk size {size!r}; expected a positive integer")
        for start in range(0, len(self), size):
            sl = slice(start, min(start + size, len(self)))
            yield sl, self.take(sl)

    def system(self, i: int) -> ct.StateSpace:
        """System ``i`` as a named python-control ``StateSpace`` (for the scalar path)."""
        if self.reason[i]:
            raise DesignError(f"{self.name or 'system'} {i}: {self.reason[i]}")
        return ct.ss(self.A[i], self.B[i], self.C[i], self.D[i], states=list(self.states),
                     inputs=list(self.inputs), outputs=list(self.outputs),
                     name=self.name or None)

    def index(self, kind: str, name: str) -> int:
        """Index of the input, output or state ``name`` (``kind``: inputs|outputs|states)."""
        names = getattr(self, kind)
        if name not in names:
            raise DesignError(f"{self.name or 'StackedSS'}: no {kind[:-1]} {name!r}; "
                              f"{kind} are {list(names)}")
        return names.index(name)

    def frequency_response(self, omega: np.ndarray) -> np.ndarray:
        """``C (j omega I - A)^-1 B + D`` as an (N, p, m, W) complex array (direct solves)."""
        w = np.atleast_1d(np.asarray(omega, float))
        N, n = len(self), self.nstates
        out = np.empty((N, self.C.shape[1], self.B.shape[2], w.size), complex)
        eye = np.eye(n)
        for k, wk in enumerate(w):
            X = np.linalg.solve(1j * wk * eye - self.A, self.B.astype(complex))
            out[..., k] = self.C @ X + self.D
        return out

    def poles(self) -> np.ndarray:
        """(N, n) eigenvalues of A (numpy order)."""
        return np.linalg.eigvals(self.A)


def stack(systems: Sequence[ct.StateSpace], name: str = "") -> StackedSS:
    """Stack python-control systems with identical signal names into a :class:`StackedSS`."""
    systems = list(systems)
    if not systems:
        raise DesignError("stack: no systems received; expected at least one StateSpace")
    first = systems[0]
    labels = (tuple(first.state_labels), tuple(first.input_labels), tuple(first.output_labels))
    for i, s in enumerate(systems):
        if not isinstance(s, ct.StateSpace):
            raise DesignError(f"stack: item {i} is {type(s).__name__}; expected a StateSpace")
        got = (tuple(s.state_labels), tuple(s.input_labels), tuple(s.output_labels))
        if got != labels:
            raise DesignError(f"stack: system {i} has signals {got}; expected those of "
                              f"system 0, {labels}")
    arr = [np.stack([np.asarray(getattr(s, k), float) for s in systems]) for k in "ABCD"]
    return StackedSS(*arr, *labels, name=name or str(first.name))
