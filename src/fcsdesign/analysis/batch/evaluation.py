"""One call for the sweep: closed-loop eigenvalues and the margins at every loop break.

Per chunk of points: the closed loops with every loop-break channel
(:meth:`CompiledDiagram.closed_loops`), one eigendecomposition of the closed loop shared by
the stability verdict and every loop (:func:`~fcsdesign.analysis.batch.modal.modal_form`),
and per break the loop broken there (its open-loop poles and ``L(0)``) and the margins
(:mod:`fcsdesign.analysis.batch.margins`). Memory is bounded by ``chunk``.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass

import control as ct
import numpy as np

from fcsdesign.analysis.batch.diagram import CompiledDiagram
from fcsdesign.analysis.batch.grid import base_grid, point_grid
from fcsdesign.analysis.batch.margins import loops_margins
from fcsdesign.analysis.batch.modal import Channel, modal_form
from fcsdesign.analysis.batch.result import BatchMargins, closed_loop_verdict
from fcsdesign.errors import DesignError
from fcsdesign.plant.stacked import StackedSS

#: Points per chunk (some 30 MB of temporaries for a 6-state loop).
DEFAULT_CHUNK = 4096


@dataclass(frozen=True, eq=False)
class DiagramEvaluation:
    """Closed-loop eigenvalues (N, n), their verdict and the margins at every loop break.

    ``poles[i]`` are in numpy order; ``reason[i]`` is non-empty where point ``i`` could not be
    evaluated (its poles are NaN and every loop carries the same reason). ``A`` (N, n, n) are
    the closed loops and ``eigvecs`` (N, n, n) the right eigenvectors of ``poles`` (the
    decomposition the margins used, shared with the modal analysis).
    """

    states: tuple[str, ...]
    poles: np.ndarray
    verdict: np.ndarray
    loops: Mapping[str, BatchMargins]
    reason: np.ndarray
    A: np.ndarray | None = None
    eigvecs: np.ndarray | None = None

    def __len__(self) -> int:
        return int(self.verdict.size)

    @property
    def stable(self) -> np.ndarray:
        return self.verdict == "stable"

    def __getitem__(self, signal: str) -> BatchMargins:
        if signal not in self.loops:
            raise DesignError(f"loop {signal!r} received; expected one of {list(self.loops)}")
        return self.loops[signal]

    def to_dict(self) -> dict:
        return {"states": list(self.states),
                "points": [{"reason": str(self.reason[i]) or None,
                            "verdict": str(self.verdict[i]),
                            "poles": [[float(p.real), float(p.imag)] for p in self.poles[i]],
                            "loops": {k: m.point(i) for k, m in self.loops.items()}}
                           for i in range(len(self))]}

    def __str__(self) -> str:
        lines = [f"Diagram evaluation: {len(self)} points, {int(self.stable.sum())} with a "
                 f"stable closed loop, {int((self.reason != '').sum())} not evaluated"]
        lines += [str(m) for m in self.loops.values()]
        return "\n".join(lines)


def evaluate(diagram: CompiledDiagram, plants: StackedSS | ct.StateSpace,
             loops: Sequence[str] | None = None, chunk: int = DEFAULT_CHUNK,
             ) -> DiagramEvaluation:
    """Closed-loop eigenvalues and margins at ``loops`` (default: every loop break)."""
    if isinstance(plants, ct.StateSpace):
        plants = StackedSS(plants.A, plants.B, plants.C, plants.D, plants.state_labels,
                           plants.input_labels, plants.output_labels, str(plants.name))
    names = list(diagram.breaks if loops is None else loops)
    for s in names:
        if s not in diagram.breaks:
            raise DesignError(f"loop {s!r} received; expected one of {list(diagram.breaks)}")
    poles, verdicts, reasons, mats, vecs = [], [], [], [], []
    parts: dict[str, list[BatchMargins]] = {s: [] for s in names}
    for rows, P in plants.chunks(chunk):
        cl = diagram.closed_loops(P, rows=rows)
        reason = np.array(cl.reason, dtype=object)
        mf = modal_form(cl.A, reason == "")
        reason[(reason == "") & mf.failed] = "closed-loop eigenvalues did not converge"
        lam = np.where((reason == "")[:, None], mf.lam, np.nan)
        poles.append(lam)
        mats.append(cl.A)
        vecs.append(mf.V)
        v = closed_loop_verdict(lam)
        verdicts.append(v)
        reasons.append(reason)
        lam0 = np.where((reason == "")[:, None], mf.lam, 0.0)
        grid = point_grid(base_grid(lam0), lam0)  # one frequency grid for every loop
        chans = [Channel.of(mf, *cl.channel(s)) for s in names]
        with np.errstate(divide="ignore", invalid="ignore"):  # L(inf) = -H(inf)/S(inf)
            D_Ls = [np.where(reason == "", -ch.dh / (1.0 + ch.dh), np.nan) for ch in chans]
        if names:
            for s, m in zip(names, loops_margins(chans, D_Ls, reason, names, grid=grid),
                            strict=True):
                parts[s].append(m)
    return DiagramEvaluation(
        states=diagram.states, poles=np.concatenate(poles), verdict=np.concatenate(verdicts),
        loops={s: BatchMargins.concatenate(p) for s, p in parts.items()},
        reason=np.concatenate(reasons), A=np.concatenate(mats), eigvecs=np.concatenate(vecs))
