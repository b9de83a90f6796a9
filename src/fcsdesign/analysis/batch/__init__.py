"""Batched numerical core: N plants closed and analysed as stacked arrays.

* :class:`CompiledDiagram` — an architecture's blocks compiled once; ``closed_loop``,
  ``loop`` (the :func:`~fcsdesign.analysis.loops.break_loop` convention) and
  ``closed_loops`` (with every loop-break channel) for N plants at a time;
* :func:`evaluate` — closed-loop eigenvalues and the margins at every loop break, chunked;
* :func:`batch_margins` — the margins of N stacked SISO loops (:class:`BatchMargins`), the
  batched counterpart of :func:`fcsdesign.analysis.margins.margins`;
* :func:`batch_modes` / :func:`mode_arrays` — :func:`fcsdesign.modes` per point, collected.

The scalar path (``margins``, ``modes``, ``Architecture.closed_loop``) stays the reference.
"""

from fcsdesign.analysis.batch.diagram import ClosedLoops, CompiledDiagram
from fcsdesign.analysis.batch.evaluation import DEFAULT_CHUNK, DiagramEvaluation, evaluate
from fcsdesign.analysis.batch.margins import batch_margins
from fcsdesign.analysis.batch.modal import Channel, ModalForm, modal_form
from fcsdesign.analysis.batch.modes import ModeArrays, batch_modes, mode_arrays
from fcsdesign.analysis.batch.result import BatchMargins, closed_loop_verdict
from fcsdesign.plant.stacked import StackedSS, stack

__all__ = [
    "DEFAULT_CHUNK",
    "BatchMargins",
    "Channel",
    "ClosedLoops",
    "CompiledDiagram",
    "DiagramEvaluation",
    "ModalForm",
    "ModeArrays",
    "StackedSS",
    "batch_margins",
    "batch_modes",
    "closed_loop_verdict",
    "evaluate",
    "modal_form",
    "mode_arrays",
    "stack",
]
