"""The unit of work of a sweep: one flight condition and a slice of its uncertainty samples.

A :class:`Task` holds everything a worker needs (the design script's path, or the template
itself in-process; the aircraft; the condition; the gains; the samples of the slice), so
the same tasks run in this process, in local worker processes or on a dask.distributed
cluster, and give the same :class:`ChunkResult` (plain numpy arrays, no python-control
objects): the evaluation of a point does not depend on the chunk it is in.

Tasks run with one BLAS thread (:func:`fcsdesign.processes.one_blas_thread`, which says
why): the in-process sweep for its duration (:func:`fcsdesign.sweep.sweep`), a local worker
process once, when it starts; a dask worker keeps its own setting (``OPENBLAS_NUM_THREADS``),
since a limit set per task would race between the threads of a multi-threaded worker.
"""

from __future__ import annotations

import re
from collections.abc import Mapping
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from fcsdesign.aircraft.model import Aircraft
from fcsdesign.aircraft.uncertainty import Samples
from fcsdesign.design.batch import MODE_NAMES, PlantGroup, evaluate_batch
from fcsdesign.errors import FcsError

#: Margin fields stored per loop break (BatchMargins attributes; gm_min_db is derived).
MARGIN_FIELDS = ("gm_db", "gm_low_db", "gm_min_db", "pm_deg", "pm_omega", "delay_margin",
                 "disk_alpha", "disk_gm_db", "disk_pm_deg")
#: Named-mode fields stored per mode (ModeArrays attributes).
MODE_FIELDS = ("omega_n", "zeta", "period", "t_half", "t_double", "time_constant")
#: Row fields stored per requirement row.
ROW_FIELDS = ("value", "limit", "margin", "passed", "present", "level")


@dataclass(frozen=True)
class Task:
    """Point ``point`` of the sweep (a condition) and its samples ``start:stop``."""

    point: int
    start: int
    stop: int
    aircraft: Aircraft
    condition: str
    gains: Mapping[str, float]
    samples: Samples | None = None
    script: str | None = None
    template: Any = field(default=None, compare=False)

    @property
    def size(self) -> int:
        return self.stop - self.start


@dataclass(frozen=True, eq=False)
class ChunkResult:
    """The evaluation of one task: ``rows`` ((requirement, loop, source, Level row?) per row),
    arrays of shape (n, ...) for the n points of the slice."""

    point: int
    start: int
    stop: int
    rows: tuple[tuple[str, str | None, str, bool], ...]
    fields: Mapping[str, np.ndarray]  # (n, R): value, limit, margin, passed, present, level
    poles: np.ndarray  # (n, n_states) complex
    verdict: np.ndarray
    reason: np.ndarray
    margins: Mapping[str, Mapping[str, np.ndarray]]  # loop -> field -> (n,)
    margin_verdict: Mapping[str, np.ndarray]
    modes: Mapping[str, Mapping[str, np.ndarray]]  # mode -> field -> (n,) (+ found, eig)

    @property
    def size(self) -> int:
        return self.stop - self.start


def failed_chunk(task: Task, reason: str) -> ChunkResult:
    """A chunk whose points could not be evaluated at all (every point carries ``reason``)."""
    n = task.size
    return ChunkResult(task.point, task.start, task.stop, (), {}, np.full((n, 0), np.nan + 0j),
                       np.full(n, "undefined", object), np.full(n, reason, object), {}, {}, {})


_TEMPLATES: dict[str, Any] = {}


def template_of(script: str) -> Any:
    """The ``TEMPLATE`` of a design script, loaded once per process."""
    if script not in _TEMPLATES:
        from fcsdesign.design.scripts import load_script

        module = load_script(script)
        t = getattr(module, "TEMPLATE", None)
        if t is None:
            raise FcsError(f"{script}: defines no TEMPLATE (a fcsdesign.tuning.template."
                           "DesignTemplate); a sweep needs the script's plant, architecture and "
                           "requirements")
        _TEMPLATES[script] = t
    return _TEMPLATES[script]


def run_task(task: Task) -> ChunkResult:
    """Evaluate one task (in any process; see the module docstring)."""
    template = task.template if task.template is not None else template_of(task.script)
    try:
        plant = template.plant(task.aircraft, task.condition)
        group = PlantGroup(plant) if task.samples is None else PlantGroup.perturbed(
            plant, task.samples)
        res = evaluate_batch(template, group, task.gains, modes=True, messages=False)
    except FcsError as exc:
        return failed_chunk(task, str(exc))
    R = len(res.rows)
    source = [""] * R
    for k in range(R):
        hit = np.flatnonzero(res.present[:, k])
        if hit.size:
            source[k] = str(res.source[hit[0], k])
    rows = tuple((req, loop, source[k], bool(res.level_rows[k]))
                 for k, (req, loop) in enumerate(res.rows))
    fields = {"value": res.value, "limit": res.limit, "margin": res.margin,
              "passed": res.passed, "present": res.present, "level": res.level}
    margins: dict[str, dict[str, np.ndarray]] = {}
    mverdict = {}
    for loop, m in res.margins.items():
        margins[loop] = {f: np.asarray(getattr(m, f), float) for f in MARGIN_FIELDS}
        mverdict[loop] = np.asarray(m.verdict, object)
    modes: dict[str, dict[str, np.ndarray]] = {}
    for name in MODE_NAMES:
        a = res.modes.get(name)
        if a is None:
            continue
        d = {f: np.asarray(getattr(a, f), float) for f in MODE_FIELDS}
        d["eigenvalue"] = np.asarray(a.eigenvalue, complex)
        d["found"] = np.asarray(a.found, bool)
        modes[name] = d
    reason = np.array([_global_sample(str(r), task.start) if r else "" for r in res.reason],
                      object)
    return ChunkResult(task.point, task.start, task.stop, rows, fields, res.poles,
                       np.asarray(res.verdict, object), reason, margins, mverdict, modes)


_SAMPLE = re.compile(r"^uncertainty sample (\d+):")


def _global_sample(reason: str, start: int) -> str:
    """A non-physical sample's reason with the sweep's sample index (not the chunk's)."""
    return _SAMPLE.sub(lambda m: f"uncertainty sample {int(m.group(1)) + start}:", reason)
