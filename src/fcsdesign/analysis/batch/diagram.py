"""A block diagram compiled once, closed around N plants at a time as stacked arrays.

The blocks are python-control systems wired by signal name, as in ``control.interconnect``
and :func:`fcsdesign.analysis.loops.break_loop`: every input named ``s`` receives the sum
of the outputs named ``s`` and of the external input ``s``. One block is the plant, whose
matrices change from point to point; all the others (sensors, filters, gains, actuators,
summing junctions) are fixed.

Compilation (once): the fixed blocks are stacked block-diagonally and their connections
written as matrices, ``u_k = M sigma`` with ``sigma = [y_k; y_p; w; d]`` (controller outputs,
plant outputs, external inputs, loop-break disturbances), and their algebraic loops are
solved, ``y_k = (I - D_k M_kk)^-1 (C_k x_k + D_k M_k,nu nu)``. That gives the fixed
controller ``K`` from ``nu = [y_p; w; d]`` to ``[u_p; z; r]`` (plant inputs, external
outputs, loop-break returns).

Per point (batched): the star product of the plant ``(A_p, B_p, C_p, D_p)`` with ``K``,

    y_p = R (C_p x_p + D_p C_Ku x_k + D_p D_Ke e),  R = (I - D_p D_Ky)^-1,

with ``e = [w; d]``, solved with numpy on (N, ...) arrays. States are ordered block by block
and named ``<block>_<state>`` as ``control.interconnect`` names them, so the closed loop of
point ``i`` equals ``Architecture.closed_loop`` for that plant.

Per-point controllers (:meth:`CompiledDiagram.stacked`): diagrams compiled from architectures
of one structure (same blocks, states and signals) but different numbers — a tuner's
candidate gain sets — give one diagram whose ``K`` is stacked (N, ...), point ``i`` closed
with controller ``i``; the same star product, batched over both.

Loop breaks: ``d_s`` is added to every consumer of signal ``s`` and ``r_s`` is the producer's
output, so ``H_s = T(d_s -> r_s)`` with every loop closed is ``-L/(1 + L)`` and the
sensitivity of the loop broken at ``s`` is ``S = 1/(1 + L) = 1 + H_s``; ``L`` itself, in the
:func:`~fcsdesign.analysis.loops.break_loop` convention ``L = -T(s_inj -> s_ret)``, is
``-H (1 + H)^-1`` (:meth:`CompiledDiagram.loop`).
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import control as ct
import numpy as np

from fcsdesign.errors import DesignError
from fcsdesign.plant.stacked import StackedSS


@dataclass(frozen=True, eq=False)
class _Block:
    name: str
    A: np.ndarray
    B: np.ndarray
    C: np.ndarray
    D: np.ndarray
    inputs: tuple[str, ...]
    outputs: tuple[str, ...]
    states: tuple[str, ...]


def _as_block(sys: object) -> _Block:
    if isinstance(sys, ct.TransferFunction):
        name = str(sys.name)
        ins, outs = list(sys.input_labels), list(sys.output_labels)
        sys = ct.ss(sys)
        sys = ct.ss(sys.A, sys.B, sys.C, sys.D, inputs=ins, outputs=outs, name=name)
    if not isinstance(sys, ct.StateSpace):
        raise DesignError(f"compiled diagram: block {sys!r} received; expected a linear "
                          "python-control system (StateSpace or TransferFunction) with named "
                          "signals")
    if not sys.isctime(strict=False):
        raise DesignError(f"compiled diagram: block {sys.name!r} is discrete-time "
                          f"(dt = {sys.dt}); expected continuous time")
    n, m, p = sys.nstates, sys.ninputs, sys.noutputs
    return _Block(str(sys.name), np.asarray(sys.A, float).reshape(n, n),
                  np.asarray(sys.B, float).reshape(n, m), np.asarray(sys.C, float).reshape(p, n),
                  np.asarray(sys.D, float).reshape(p, m), tuple(sys.input_labels),
                  tuple(sys.output_labels), tuple(sys.state_labels))


def _blockdiag(mats: list[np.ndarray], rows: int, cols: int) -> np.ndarray:
    out = np.zeros((rows, cols))
    r = c = 0
    for M in mats:
        out[r:r + M.shape[0], c:c + M.shape[1]] = M
        r, c = r + M.shape[0], c + M.shape[1]
    return out


@dataclass(frozen=True, eq=False)
class ClosedLoops:
    """The N closed loops with the loop-break channels (see module docstring).

    ``A`` (N, n, n); ``B`` (N, n, m_w + n_b) with the external inputs first, then one
    disturbance ``d_s`` per loop break; ``C`` (N, p_z + n_b, n) with the external outputs,
    then one return ``r_s`` per break; ``D`` likewise. ``reason[i]`` is non-empty where the
    point could not be closed (non-finite plant, ill-posed algebraic loop); its rows are NaN.
    """

    A: np.ndarray
    B: np.ndarray
    C: np.ndarray
    D: np.ndarray
    n_inputs: int
    n_outputs: int
    breaks: tuple[str, ...]
    reason: tuple[str, ...]

    def channel(self, signal: str) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """``(b (N, n), c (N, n), dh (N,))`` of ``H_s = T(d_s -> r_s)`` at break ``signal``."""
        if signal not in self.breaks:
            raise DesignError(f"loop break {signal!r} received; expected one of "
                              f"{list(self.breaks)}")
        k = self.breaks.index(signal)
        i, o = self.n_inputs + k, self.n_outputs + k
        return self.B[:, :, i], self.C[:, o, :], self.D[:, o, i]


class CompiledDiagram:
    """Blocks wired by signal name with one varying block, the plant (see module docstring).

    ``blocks`` are python-control systems (the plant among them), ``plant`` the name of the
    plant block, ``inputs``/``outputs`` the external signals of :meth:`closed_loop` and
    ``loop_breaks`` the signals at which :meth:`loop` and the batched margins break the loop.
    """

    def __init__(self, blocks: Sequence[object], plant: str, inputs: Sequence[str] = (),
                 outputs: Sequence[str] = (), loop_breaks: Sequence[str] = (),
                 name: str = "") -> None:
        if isinstance(inputs, str) or isinstance(outputs, str) or isinstance(loop_breaks, str):
            raise DesignError("compiled diagram: inputs, outputs and loop_breaks are lists of "
                              "signal names, not one string")
        bl = [_as_block(b) for b in blocks]
        names = [b.name for b in bl]
        if len(set(names)) != len(names):
            raise DesignError(f"compiled diagram: block names {names}; expected unique names")
        if plant not in names:
            raise DesignError(f"compiled diagram: no plant block {plant!r}; blocks are {names}")
        self.name = name
        self.plant_name = plant
        self.inputs = tuple(inputs)
        self.outputs = tuple(outputs)
        self.breaks = tuple(loop_breaks)
        ip = names.index(plant)
        self._plant = bl[ip]
        others = [b for i, b in enumerate(bl) if i != ip]
        # state order of control.interconnect: block by block, named <block>_<state>
        self.states = tuple(f"{b.name}_{s}" for b in bl for s in b.states)
        ours = [f"{self._plant.name}_{s}" for s in self._plant.states] + \
               [f"{b.name}_{s}" for b in others for s in b.states]
        self._perm = np.array([ours.index(s) for s in self.states], int)
        self._others = others
        self._K: dict[str | None, dict] = {None: self._compile(others, None)}
        self._members: tuple[CompiledDiagram, ...] = ()  # per-point controllers (stacked)

    @property
    def signature(self) -> tuple:
        """What diagrams must share to be stacked: states, plant signals and external and
        loop-break signals."""
        return (self.states, self.plant_signals, self.inputs, self.outputs, self.breaks)

    @classmethod
    def stacked(cls, diagrams: Sequence[CompiledDiagram]) -> CompiledDiagram:
        """One diagram whose point ``i`` is closed with the controller of ``diagrams[i]``
        (module docstring); its :meth:`closed_loops` take one plant per diagram."""
        diagrams = list(diagrams)
        if not diagrams:
            raise DesignError("compiled diagram: no diagrams to stack")
        first = diagrams[0]
        for d in diagrams[1:]:
            if d.signature != first.signature:
                raise DesignError(
                    f"compiled diagram: {d.name!r} (states {list(d.states)}) and "
                    f"{first.name!r} (states {list(first.states)}) differ in structure; "
                    "expected diagrams of one structure to stack")
        out = cls.__new__(cls)
        out.__dict__.update(first.__dict__)
        out._members = tuple(diagrams)
        out._K = {}
        return out

    def member(self, i: int) -> CompiledDiagram:
        """The diagram of point ``i``'s controller (itself when not stacked)."""
        return self._members[i] if self._members else self

    @property
    def per_point(self) -> int:
        """The number of stacked controllers (0: one controller for every point)."""
        return len(self._members)

    # ---------------------------------------------------------------- construction
    @classmethod
    def from_architecture(cls, arch: object, plant: str | None = None,
                          loop_breaks: Sequence[str] | None = None) -> CompiledDiagram:
        """Compile an :class:`~fcsdesign.architectures.base.Architecture` (plant: its first
        block unless named; loop breaks: the architecture's)."""
        blocks = list(arch.blocks)
        breaks = ([lb.signal for lb in arch.loop_breaks] if loop_breaks is None
                  else list(loop_breaks))
        return cls(blocks, plant or str(blocks[0].name), arch.inputs, arch.outputs, breaks,
                   name=str(arch.name))

    def _compile(self, others: list[_Block], cut: str | None) -> dict:
        """The fixed controller K; with ``cut``, the connection from the producer of that
        signal to its consumers is removed (the loop is broken there)."""
        P = self._plant
        yk_names = [o for b in others for o in b.outputs]
        uk_names = [i for b in others for i in b.inputs]
        sources = yk_names + list(P.outputs) + list(self.inputs) + list(self.breaks)
        nyk, nyp, nw, nb = len(yk_names), len(P.outputs), len(self.inputs), len(self.breaks)
        produced = yk_names + list(P.outputs)
        for s in self.breaks:
            n_prod = produced.count(s)
            n_cons = (uk_names + list(P.inputs)).count(s)
            if n_prod != 1 or n_cons == 0:
                raise DesignError(
                    f"compiled diagram: loop break {s!r} is produced by {n_prod} block "
                    f"output(s) and consumed by {n_cons} input(s); expected one producer and "
                    f"at least one consumer (block outputs: {sorted(set(produced))})")
        for s in self.outputs:
            if s not in produced:
                raise DesignError(f"compiled diagram: external output {s!r} is no block "
                                  f"output; block outputs are {sorted(set(produced))}")
        consumed = uk_names + list(P.inputs)
        for s in self.inputs:
            if s not in consumed:
                raise DesignError(f"compiled diagram: external input {s!r} feeds no block "
                                  f"input; block inputs are {sorted(set(consumed))}")

        def connect(consumers: list[str]) -> np.ndarray:
            M = np.zeros((len(consumers), len(sources)))
            for i, s in enumerate(consumers):
                for j, src in enumerate(sources):
                    if src == s and not (s == cut and j < nyk + nyp):
                        M[i, j] = 1.0
            return M

        def select(names: Sequence[str]) -> np.ndarray:
            S = np.zeros((len(names), nyk + nyp))
            for i, s in enumerate(names):
                for j, src in enumerate(produced):
                    if src == s:
                        S[i, j] = 1.0
            return S

        Mk, Mp = connect(uk_names), connect(list(P.inputs))
        nk = sum(b.A.shape[0] for b in others)
        nuk = len(uk_names)
        Ak = _blockdiag([b.A for b in others], nk, nk)
        Bk = _blockdiag([b.B for b in others], nk, nuk)
        Ck = _blockdiag([b.C for b in others], nyk, nk)
        Dk = _blockdiag([b.D for b in others], nyk, nuk)
        Mkk, Mknu = Mk[:, :nyk], Mk[:, nyk:]
        try:
            Q = np.linalg.inv(np.eye(nyk) - Dk @ Mkk) if nyk else np.zeros((0, 0))
        except np.linalg.LinAlgError:
            raise DesignError("compiled diagram: the algebraic loop through the static blocks "
                              "(gains, summing junctions) is ill-posed: I - D M is singular"
                              ) from None
        QC, QD = Q @ Ck, Q @ Dk @ Mknu
        A_K = Ak + Bk @ Mkk @ QC
        B_K = Bk @ (Mkk @ QD + Mknu)
        Gy = np.vstack([Mp[:, :nyk], select(self.outputs)[:, :nyk],
                        select(self.breaks)[:, :nyk]])
        Gnu = np.vstack([Mp[:, nyk:],
                         np.hstack([select(self.outputs)[:, nyk:], np.zeros((len(self.outputs),
                                                                              nw + nb))]),
                         np.hstack([select(self.breaks)[:, nyk:], np.zeros((nb, nw + nb))])])
        C_K = Gy @ QC
        D_K = Gy @ QD + Gnu
        mp = len(P.inputs)
        self._nk, self._nw, self._nb = nk, nw, nb
        self.plant_signals = (P.states, P.inputs, P.outputs)
        # K partitions: rows u_p | z, r; columns y_p | e = [w; d]
        return dict(A=A_K, B_y=B_K[:, :nyp], B_e=B_K[:, nyp:], C_u=C_K[:mp], C_zr=C_K[mp:],
                    D_uy=D_K[:mp, :nyp], D_ue=D_K[:mp, nyp:], D_zry=D_K[mp:, :nyp],
                    D_zre=D_K[mp:, nyp:])

    def _controller(self, cut: str | None) -> dict:
        if cut not in self._K:
            if cut is not None and cut not in self.breaks:
                raise DesignError(f"loop break {cut!r} received; expected one of "
                                  f"{list(self.breaks)}")
            if self._members:
                Ks = [d._controller(cut) for d in self._members]
                self._K[cut] = {k: np.stack([K[k] for K in Ks]) for k in Ks[0]}
            else:
                self._K[cut] = self._compile(self._others, cut)
        return self._K[cut]

    # ---------------------------------------------------------------- per point
    def _plant_arrays(self, plants: StackedSS | ct.StateSpace) -> tuple[np.ndarray, ...]:
        if isinstance(plants, ct.StateSpace):
            plants = StackedSS(plants.A, plants.B, plants.C, plants.D, plants.state_labels,
                               plants.input_labels, plants.output_labels, str(plants.name))
        if not isinstance(plants, StackedSS):
            raise DesignError(f"compiled diagram: plants {type(plants).__name__} received; "
                              "expected a StackedSS (or one StateSpace)")
        _, ins, outs = self.plant_signals
        if plants.inputs != ins or plants.outputs != outs or plants.nstates != len(
                self.plant_signals[0]):
            raise DesignError(
                f"compiled diagram {self.name!r}: plants with {plants.nstates} states, inputs "
                f"{list(plants.inputs)}, outputs {list(plants.outputs)}; expected "
                f"{len(self.plant_signals[0])} states, inputs {list(ins)}, outputs {list(outs)}"
                f" (those of block {self.plant_name!r})")
        return plants.A, plants.B, plants.C, plants.D, plants.reason

    def closed_loops(self, plants: StackedSS | ct.StateSpace, cut: str | None = None,
                     rows: slice | None = None) -> ClosedLoops:
        """The closed loops of N plants with every loop-break channel (batched); with
        ``cut``, the loop broken at that signal (every other loop closed). A stacked diagram
        takes one plant per controller, or per controller of ``rows`` (a chunk)."""
        Ap, Bp, Cp, Dp, reasons = self._plant_arrays(plants)
        K = self._controller(cut)
        N, n_p = Ap.shape[0], Ap.shape[1]
        if self._members:
            K = {k: v[slice(None) if rows is None else rows] for k, v in K.items()}
            if K["A"].shape[0] != N:
                raise DesignError(f"compiled diagram {self.name!r}: {N} plants for "
                                  f"{K['A'].shape[0]} stacked controllers; expected one each")
        n = n_p + self._nk
        reason = list(reasons)
        finite = np.isfinite(Ap).reshape(N, -1).all(1) & np.isfinite(Bp).reshape(N, -1).all(1) \
            & np.isfinite(Cp).reshape(N, -1).all(1) & np.isfinite(Dp).reshape(N, -1).all(1)
        for i in np.flatnonzero(~finite):
            reason[i] = reason[i] or "the plant has non-finite matrix entries"
        bad = np.array([bool(r) for r in reason])
        if bad.any():  # evaluate harmless numbers, then blank the rows
            Ap, Bp, Cp, Dp = (np.where(bad[:, None, None], 0.0, X) for X in (Ap, Bp, Cp, Dp))
        pp = Cp.shape[1]
        DF = Dp @ K["D_uy"]  # (N, p_p, p_p): the algebraic loop through the plant
        if np.any(DF):
            M = np.eye(pp) - DF
            det = np.linalg.det(M)
            sing = np.abs(det) < 1e-12
            for i in np.flatnonzero(sing & ~bad):
                reason[i] = ("ill-posed algebraic loop through the plant's feedthrough "
                             "(I - D_p D_K singular)")
            M[sing] = np.eye(pp)
            bad |= sing
            R = np.linalg.inv(M)
            RCp, RDp = R @ Cp, R @ Dp
        else:
            RCp, RDp = Cp, Dp
        Cy = np.concatenate([RCp, RDp @ K["C_u"]], axis=2)          # (N, p_p, n)
        Dy = RDp @ K["D_ue"]                                        # (N, p_p, n_e)
        Cu = np.concatenate([np.zeros((N, K["C_u"].shape[-2], n_p)),
                             np.broadcast_to(K["C_u"], (N,) + K["C_u"].shape[-2:])], axis=2)
        Cu = Cu + K["D_uy"] @ Cy
        Du = K["D_ue"] + K["D_uy"] @ Dy
        A = np.zeros((N, n, n))
        A[:, :n_p, :n_p] = Ap
        A[:, n_p:, n_p:] = K["A"]
        A[:, :n_p] += Bp @ Cu
        A[:, n_p:] += K["B_y"] @ Cy
        B = np.concatenate([Bp @ Du, K["B_e"] + K["B_y"] @ Dy], axis=1)
        Czr = np.concatenate([np.zeros((N, K["C_zr"].shape[-2], n_p)),
                              np.broadcast_to(K["C_zr"], (N,) + K["C_zr"].shape[-2:])], axis=2)
        C = Czr + K["D_zry"] @ Cy
        D = K["D_zre"] + K["D_zry"] @ Dy
        p = self._perm
        A, B, C = A[:, p][:, :, p], B[:, p], C[:, :, p]
        if bad.any():
            for X in (A, B, C, D):
                X[bad] = np.nan
        return ClosedLoops(A, B, C, D, self._nw, len(self.outputs), self.breaks, tuple(reason))

    def closed_loop(self, plants: StackedSS | ct.StateSpace) -> StackedSS:
        """The closed loops from the external inputs to the external outputs (stacked)."""
        cl = self.closed_loops(plants)
        w, z = cl.n_inputs, cl.n_outputs
        return StackedSS(cl.A, cl.B[:, :, :w], cl.C[:, :z], cl.D[:, :z, :w], self.states,
                         self.inputs, self.outputs, self.name or "closed_loop", cl.reason)

    def loop(self, signal: str, plants: StackedSS | ct.StateSpace) -> StackedSS:
        """SISO loop transfers ``L`` broken at ``signal`` (every other loop closed), in the
        :func:`~fcsdesign.analysis.loops.break_loop` convention ``L = -T(inj -> ret)``."""
        cl = self.closed_loops(plants, cut=signal)
        b, c, dh = cl.channel(signal)
        return StackedSS(cl.A, -b[:, :, None], c[:, None, :], -dh[:, None, None], self.states,
                         (f"{signal}_inj",), (f"{signal}_ret",), f"L_{signal}", cl.reason)
