"""The batched counterpart of :class:`~fcsdesign.design.evaluate.ClosedLoop` /
:func:`~fcsdesign.design.evaluate.evaluate`: one design evaluated at N plants at once.

A design is given by its pieces (:class:`BatchDesign`: ``architecture(plant, gains)``, the
requirements, the demonstrations, the kind and pilot input; :meth:`BatchDesign.from_template`
takes them from a design script's template). The points are :class:`PlantGroup` objects: a
nominal :class:`~fcsdesign.plant.model.Plant` alone (one point), or with a stack of its
perturbed plants (:func:`fcsdesign.plant.perturbed.perturbed_plants`, N points sharing the
nominal's architecture). :func:`evaluate_batch` returns, per point, the rows the scalar
``evaluate(design.at(plant, gains))`` gives (same requirement names, loops, values, limits,
verdicts, normalised margins and messages), the closed-loop eigenvalues and their verdict,
the margins at every loop break, and a reason where a point could not be evaluated.

How each requirement is evaluated:

* :class:`~fcsdesign.design.specs.MarginSpec`, :class:`~fcsdesign.design.specs.PoleSpec`:
  one :class:`~fcsdesign.analysis.batch.CompiledDiagram` per group (the architecture built at
  the group's nominal plant: a plant-dependent controller, e.g. an LQR, is rebuilt at each
  condition and shared by that condition's perturbed plants), the eigenvalues and the
  margins of every point from :func:`fcsdesign.analysis.batch.evaluate`; each spec's own
  ``checks`` is then called per point on a small context holding that point's numbers, so the
  rows come from the requirement code itself;
* :class:`~fcsdesign.design.specs.FlyingQualitiesSpec` of a ``SAS`` whose requirement ids are
  all judged from the modes of the closed-loop axis (:data:`MODE_IDS`): the modes of every
  point named by continuity (:func:`fcsdesign.analysis.batch.naming.follow_labels` from the
  nominal, named by the scalar continuation; a point the rule cannot follow is named by the
  scalar path), measured by :mod:`fcsdesign.requirements.measurements` and judged by
  :func:`fcsdesign.requirements.evaluate_measurements` — the requirement code, once per point;
* anything else (a :class:`~fcsdesign.design.specs.ResponseSpec`, a CAS judged on equivalent
  systems, a script's own requirement): the scalar :class:`ClosedLoop` of that point.

Differences from the scalar path: the batched margins have no Nyquist cross-check, so a
"closed-loop stability" row follows the eigenvalue verdict alone (the scalar also fails a
loop whose two verdicts disagree); values equal the scalar ones to about 1e-9 relative
(tests/unit/design/test_batch.py states the tolerance).
"""

from __future__ import annotations

import math
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass, field, replace
from typing import Any

import numpy as np

from fcsdesign.aircraft.uncertainty import Samples, perturb
from fcsdesign.analysis.batch import DEFAULT_CHUNK, BatchMargins, CompiledDiagram
from fcsdesign.analysis.batch import evaluate as batch_evaluate
from fcsdesign.analysis.batch.modes import (
    MODE_FIELDS,
    ModeArrays,
    mode_arrays,
    regular_mode_arrays,
    simple_naming,
)
from fcsdesign.analysis.batch.naming import follow_origins, participations
from fcsdesign.analysis.margins import GainCrossover
from fcsdesign.analysis.mode_identification import continuity_labels, participation
from fcsdesign.analysis.modes import ModeTable, modes
from fcsdesign.conventions import airframe_axis, airframe_states
from fcsdesign.design.batch_rows import VectorRows, vector_capable, vector_rows
from fcsdesign.design.evaluate import ClosedLoop
from fcsdesign.design.model import Design
from fcsdesign.design.specs import FlyingQualitiesSpec, MarginSpec, PoleSpec
from fcsdesign.errors import DesignError, FcsError
from fcsdesign.jsonnum import json_number
from fcsdesign.plant import lateral, longitudinal
from fcsdesign.plant.model import Plant
from fcsdesign.plant.perturbed import perturbed_plants
from fcsdesign.plant.stacked import StackedSS, stack
from fcsdesign.requirements.core import CheckResult
from fcsdesign.requirements.evaluate import judged_as, reference_airframe
from fcsdesign.requirements.margins import allowed_divergence, allowed_divergence_mask
from fcsdesign.requirements.measurements import (
    Measured,
    measure_lateral_modes,
    measure_longitudinal,
)
from fcsdesign.requirements.mil_f_8785c import HQMeasurements, evaluate_measurements

#: The MIL-F-8785C requirement ids judged from the modes of each closed-loop axis alone (and,
#: longitudinal, from the bare airframe's n/alpha and flight-path slope): what the batched
#: flying-qualities path evaluates. The roll-step rows (roll-rate oscillation, sideslip
#: excursions, roll performance) and the divergence row, which reads both axes, go through
#: the scalar path.
MODE_IDS = {
    "lateral": frozenset({"dutch_roll_damping", "dutch_roll_frequency", "roll_mode", "spiral",
                          "roll_spiral", "equivalent_time_delay_roll"}),
    "longitudinal": frozenset({"speed_stability", "phugoid", "flight_path_stability",
                               "short_period_damping", "short_period_cap",
                               "short_period_frequency", "short_period_n_alpha",
                               "equivalent_time_delay_pitch"}),
}

#: Named modes collected per point when ``modes=True``.
MODE_NAMES = ("short_period", "phugoid", "dutch_roll", "roll", "spiral", "roll_spiral")


# ------------------------------------------------------------------------------ inputs
def _as_callable(x: Any) -> Callable[[Plant], tuple]:
    return x if callable(x) else (lambda plant, _x=tuple(x): _x)


@dataclass(frozen=True)
class BatchDesign:
    """A design as the batched evaluation takes it (see the module docstring).

    ``architecture(plant, gains)`` builds the architecture; ``requirements`` and
    ``demonstrations`` are tuples or functions of the plant; ``kind`` and ``pilot_input`` as
    in :class:`~fcsdesign.design.Design`.
    """

    name: str
    architecture: Callable[[Plant, Mapping[str, float]], Any]
    requirements: Callable[[Plant], tuple] | tuple = ()
    demonstrations: Callable[[Plant], tuple] | tuple = ()
    kind: str = "SAS"
    pilot_input: str | None = None
    title: str = ""

    @classmethod
    def from_template(cls, template: Any) -> BatchDesign:
        """The pieces of a :class:`~fcsdesign.tuning.template.DesignTemplate` (or any object
        with ``name``, ``architecture``, ``requirements``, ``demonstrations``, ``kind``,
        ``pilot_input``)."""
        return cls(str(template.name), template.architecture, template.requirements,
                   getattr(template, "demonstrations", ()), getattr(template, "kind", "SAS"),
                   getattr(template, "pilot_input", None), str(getattr(template, "title", "")))

    def at(self, plant: Plant, gains: Mapping[str, float]) -> Design:
        """The scalar :class:`~fcsdesign.design.Design` at ``plant`` with ``gains``."""
        return Design(name=self.name, title=self.title or self.name, plant=plant,
                      architecture=self.architecture(plant, dict(gains)),
                      method="gains given", requirements=_as_callable(self.requirements)(plant),
                      demonstrations=_as_callable(self.demonstrations)(plant), kind=self.kind,
                      pilot_input=self.pilot_input)


@dataclass(frozen=True, eq=False)
class PlantGroup:
    """Points that share one architecture: the ``nominal`` plant alone, or its perturbed
    ``plants`` (a :class:`~fcsdesign.plant.stacked.StackedSS` with the nominal's signals),
    with the uncertainty ``samples`` behind them when known (the scalar fallback then builds
    each point's plant from the perturbed condition, :func:`~fcsdesign.aircraft.uncertainty.
    perturb`; without them, from the nominal condition)."""

    nominal: Plant
    plants: StackedSS | None = None
    samples: Samples | None = None

    def __post_init__(self) -> None:
        if not isinstance(self.nominal, Plant):
            raise DesignError(f"PlantGroup: nominal {type(self.nominal).__name__}; expected a "
                              "fcsdesign Plant (fcsdesign.longitudinal / lateral)")
        p = self.plants
        if p is not None:
            want = (tuple(self.nominal.state_labels), tuple(self.nominal.input_labels),
                    tuple(self.nominal.output_labels))
            if (p.states, p.inputs, p.outputs) != want:
                got = (p.states, p.inputs, p.outputs)
                raise DesignError(f"PlantGroup: plants with signals {got}; expected those of "
                                  f"the nominal plant {want}")
            if self.samples is not None and len(self.samples) != len(p):
                raise DesignError(f"PlantGroup: {len(self.samples)} samples for {len(p)} "
                                  "plants")
        elif self.samples is not None:
            raise DesignError("PlantGroup: samples without their plants; use "
                              "PlantGroup.perturbed(nominal, samples)")

    @classmethod
    def perturbed(cls, nominal: Plant, samples: Samples) -> PlantGroup:
        """The nominal plant under every sample (the batched plant assembly)."""
        return cls(nominal, perturbed_plants(nominal, nominal.condition, samples), samples)

    def __len__(self) -> int:
        return 1 if self.plants is None else len(self.plants)

    @property
    def stack(self) -> StackedSS:
        """The plants of the points, stacked."""
        if self.plants is not None:
            return self.plants
        n = self.nominal
        return StackedSS(n.A, n.B, n.C, n.D, n.state_labels, n.input_labels, n.output_labels,
                         str(n.name))

    def take(self, index: slice | Sequence[int] | np.ndarray) -> PlantGroup:
        """The group of the points at ``index``."""
        if self.plants is None:
            idx = np.arange(1)[index]
            if np.atleast_1d(idx).size != 1:
                raise DesignError("PlantGroup.take: a group of one point has one point")
            return self
        return PlantGroup(self.nominal, self.plants.take(index),
                          None if self.samples is None else self.samples.take(index))

    def condition(self, i: int) -> Any:
        """The :class:`~fcsdesign.aircraft.model.Condition` of point ``i``."""
        if self.samples is None:
            return self.nominal.condition
        return perturb(self.nominal.condition, self.samples, i)

    def plant(self, i: int) -> Plant:
        """Point ``i`` as a :class:`Plant` (for the scalar path)."""
        n = self.nominal
        if self.plants is None:
            return n
        cond = self.condition(i)
        ac = n.aircraft
        if ac is not None and self.samples is not None:
            ac = replace(ac, conditions={**ac.conditions, cond.name: cond})
        return Plant.wrap(self.plants.system(i), ac, cond, n.axis, n.origin)


Points = Plant | PlantGroup | Sequence[Plant | PlantGroup]


def as_groups(points: Points) -> list[PlantGroup]:
    """Plants and groups as a list of :class:`PlantGroup`."""
    if isinstance(points, Plant | PlantGroup):
        points = [points]
    out = []
    for p in points:
        if isinstance(p, PlantGroup):
            out.append(p)
        elif isinstance(p, Plant):
            out.append(PlantGroup(p))
        else:
            raise DesignError(f"batched evaluation: point {type(p).__name__} received; "
                              "expected a Plant or a PlantGroup")
    if not out:
        raise DesignError("batched evaluation: no points")
    return out


# ------------------------------------------------------------------------------ per point
@dataclass(frozen=True)
class PointMargins:
    """One loop's margins at one point, read from the batched arrays: the attributes of
    :class:`~fcsdesign.analysis.margins.LoopMargins` the requirement code reads."""

    name: str
    verdict: str
    gm_db: float
    gm_low_db: float
    pm_deg: float
    delay_margin: float
    disk_alpha: float
    gain_crossovers: tuple[GainCrossover, ...] = ()

    agree = True  # no Nyquist cross-check in the batched core (see the module docstring)

    @property
    def stable(self) -> bool:
        return self.verdict == "stable"

    @property
    def gm_min_db(self) -> float:
        return min(self.gm_db, -self.gm_low_db)

    @property
    def pm_abs_deg(self) -> float:
        return abs(self.pm_deg)


@dataclass(frozen=True)
class _HQ:
    checks: tuple


class _PointContext:
    """What the batched requirements read at one point (the ClosedLoop attributes computed in
    batch): ``poles``, ``loop_margins``, ``allowed_divergence``, ``flying_qualities``, and
    ``design``; with ``scalar`` (a function giving the point's scalar ClosedLoop), any other
    ClosedLoop attribute is read from that (built on first use)."""

    def __init__(self, poles: np.ndarray, loop_margins: Mapping[str, PointMargins],
                 hq: Callable[[], _HQ], allowed: Callable[[], Any], design: Design,
                 scalar: Callable[[], ClosedLoop] | None = None) -> None:
        self.poles = poles
        self.loop_margins = loop_margins
        self.design = design
        self._hq = hq
        self._allowed = allowed
        self._scalar = scalar

    def __getattr__(self, name: str) -> Any:
        scalar = self.__dict__.get("_scalar")
        # not for a batched attribute whose property raised AttributeError itself
        if scalar is None or name.startswith("_") or name in type(self).__dict__:
            raise AttributeError(name)
        return getattr(scalar(), name)

    @property
    def flying_qualities(self) -> _HQ:
        return self._hq()

    @property
    def allowed_divergence(self) -> Any:
        return self._allowed()


@dataclass(frozen=True)
class _Sys:
    """The attributes of a state-space model the measurements read (no python-control
    object per point)."""

    A: np.ndarray
    B: np.ndarray
    C: np.ndarray
    D: np.ndarray
    state_labels: tuple[str, ...]
    input_labels: tuple[str, ...]
    output_labels: tuple[str, ...]


def _row_key(spec_index: int, row: CheckResult, seen: dict) -> tuple:
    base = (spec_index, row.requirement, row.loop)
    k = seen.get(base, 0)
    seen[base] = k + 1
    return base + (k,)


def _merge_keys(order: list, index: dict, keys: list) -> None:
    """Insert the new ``keys`` of one point into ``order`` after their predecessor."""
    prev = None
    for key in keys:
        if key not in index:
            pos = 0 if prev is None else order.index(prev) + 1
            order.insert(pos, key)
            index.clear()
            index.update({k: i for i, k in enumerate(order)})
        prev = key


# ------------------------------------------------------------------------------ result
@dataclass(frozen=True, eq=False)
class BatchResult:
    """Per point of a batched evaluation (N points, R requirement rows; see the module
    docstring).

    ``rows[k]`` is the ``(requirement, loop)`` of row slot k (``row_names[k]`` the same as
    one string, ``requirement@loop``). The (N, R) arrays hold each row's ``value``,
    ``limit``, normalised ``margin`` (NaN where the scalar row has None), ``passed``, the
    MIL-F-8785C ``level`` of a flying-qualities row (NaN for other rows), ``message`` and
    ``source`` (``level_rows[k]``: row k is a Level row); ``present[i, k]`` is False where
    point i has no such row (a loop whose closed loop is unstable has one "closed-loop
    stability" row instead of its gain- and phase-margin rows) and ``position[i, k]`` is the
    row's place among point i's rows. ``poles`` (N, n) are the closed-loop eigenvalues,
    ``verdict`` their stability verdict, ``margins`` the margins at every loop break,
    ``modes`` the named modes (with ``modes=True``), ``reason[i]`` why point i could not be
    (fully) evaluated ('' when it was); ``group[i]``/``index[i]`` locate the point in the
    groups given.
    """

    design: str
    rows: tuple[tuple[str, str | None], ...]
    value: np.ndarray
    limit: np.ndarray
    margin: np.ndarray
    passed: np.ndarray
    present: np.ndarray
    position: np.ndarray
    level: np.ndarray
    message: np.ndarray
    source: np.ndarray
    poles: np.ndarray
    states: tuple[str, ...]
    verdict: np.ndarray
    margins: Mapping[str, BatchMargins]
    reason: np.ndarray
    group: np.ndarray
    index: np.ndarray
    modes: Mapping[str, ModeArrays] = field(default_factory=dict)
    level_rows: tuple[bool, ...] = ()

    def __len__(self) -> int:
        return int(self.reason.size)

    @property
    def row_names(self) -> tuple[str, ...]:
        return tuple(r if loop is None else f"{r}@{loop}" for r, loop in self.rows)

    @property
    def evaluated(self) -> np.ndarray:
        """(N,) bool: the point was fully evaluated (no reason)."""
        return self.reason == ""

    @property
    def passed_all(self) -> np.ndarray:
        """(N,) bool: evaluated, and every row of the point passed."""
        return self.evaluated & np.all(self.passed | ~self.present, axis=1)

    def row_results(self, i: int) -> tuple[CheckResult, ...]:
        """The rows of point ``i`` as :class:`CheckResult` (in the scalar path's order)."""
        out = []
        for k in sorted(np.flatnonzero(self.present[i]), key=lambda k: self.position[i, k]):
            req, loop = self.rows[k]
            out.append(CheckResult(req, loop, _none(self.value[i, k]), _none(self.limit[i, k]),
                                   bool(self.passed[i, k]), str(self.message[i, k]),
                                   str(self.source[i, k]), _none(self.margin[i, k])))
        return tuple(out)

    def point(self, i: int) -> dict:
        """Point ``i`` as a JSON-safe dict."""
        return {"group": int(self.group[i]), "index": int(self.index[i]),
                "reason": str(self.reason[i]) or None, "verdict": str(self.verdict[i]),
                "passed": bool(self.passed_all[i]),
                "poles": [[json_number(p.real), json_number(p.imag)] for p in self.poles[i]
                          if np.isfinite(p)],
                "checks": [{**c.to_dict(), "passed": c.passed, "margin": json_number(c.margin)}
                           for c in self.row_results(i)],
                "margins": {s: m.point(i) for s, m in self.margins.items()}}

    def to_dict(self) -> dict:
        """JSON-safe dict: the design, the row names and every point."""
        return {"design": self.design, "rows": list(self.row_names),
                "points": [self.point(i) for i in range(len(self))]}

    def __str__(self) -> str:
        n, ok = len(self), int(self.passed_all.sum())
        bad = int((~self.evaluated).sum())
        lines = [f"Batched evaluation of {self.design}: {n} points, {ok} pass every "
                 f"requirement, {bad} not fully evaluated"]
        for k, name in enumerate(self.row_names):
            pres = self.present[:, k]
            if pres.any():
                frac = float(self.passed[pres, k].mean())
                lines.append(f"  {name}: {100 * frac:.1f} % of {int(pres.sum())} pass")
        return "\n".join(lines)


def _none(x: float) -> float | None:
    return None if math.isnan(x) else float(x)


# ------------------------------------------------------------------------------ evaluation
def _batched_kind(spec: Any, design: Design, axis: str | None) -> str:
    """How ``spec`` is evaluated: 'margins', 'poles', 'fq', 'once' or 'scalar'."""
    if getattr(spec, "depends_on_plant", True) is False:
        return "once"
    if type(spec) is MarginSpec:
        return "margins"
    if type(spec) is PoleSpec:
        return "poles"
    if (type(spec) is FlyingQualitiesSpec and design.kind == "SAS" and axis is not None
            and spec.requirement_ids and set(spec.requirement_ids) <= MODE_IDS[axis]):
        return "fq"
    return "scalar"


class _GroupEvaluation:
    """One group: its nominal design, compiled diagram, batched core and per-point rows."""

    def __init__(self, bd: BatchDesign, group: PlantGroup, gains: Mapping[str, float],
                 chunk: int, want_modes: bool, messages: bool = True,
                 designs: Sequence[Design] | None = None,
                 diagram: CompiledDiagram | None = None) -> None:
        self.bd, self.group, self.gains = bd, group, gains
        self.n = len(group)
        # ``designs``: one design per point, all at the group's one plant (a tuner's
        # candidates, with their stacked ``diagram``); else the nominal's, for every point
        self.designs = None if designs is None else list(designs)
        self.design = bd.at(group.nominal, gains) if designs is None else self.designs[0]
        arch = self.design.architecture
        self.cd = diagram or CompiledDiagram.from_architecture(arch)
        _check_plant_block(arch, group.nominal)
        self.ev = batch_evaluate(self.cd, group.stack, chunk=chunk)
        self.names = list(self.cd.states)
        self.axis = airframe_axis(self.names)
        self.kinds = [_batched_kind(s, self.design, self.axis) for s in self.design.requirements]
        if self.designs is not None:  # a controller-only requirement differs per point
            self.kinds = ["scalar" if k == "once" else k for k in self.kinds]
        self.want_modes = want_modes
        self.tables: list[ModeTable | None] = [None] * self.n
        self._named: list[int] = []  # the points whose table is built
        self._hq: dict[int, _HQ] = {}
        self._scalar: dict[int | str, ClosedLoop] = {}
        self._once: dict[int, list[CheckResult]] = {}
        self.reason = [str(r) for r in self.ev.reason]
        self.vector = not messages and vector_capable(self.design.requirements, self.kinds,
                                                      self.design.kind, self.axis)
        self.mode_vec: tuple[np.ndarray, dict[str, ModeArrays], dict[str, np.ndarray]] | None
        self.mode_vec = None
        self.vrows: VectorRows | None = None
        if want_modes or "fq" in self.kinds:
            self._name_modes()
        if self.vector:
            self.vrows = self._vector_rows()
        if self.mode_vec is not None:  # the per-point modes of the points judged per point
            need = ~self.mode_vec[0] & (np.array(self.reason, object) == "")
            if self.vrows is not None:
                need &= ~self.vrows.regular
            for i in np.flatnonzero(need):
                self._table(int(i))

    # -------------------------------------------------------------- modes
    def _name_modes(self) -> None:
        """Named modes of every evaluated point (module docstring: by continuity). On the
        vector path the points whose modes follow from the nominal's are named on arrays
        (:func:`fcsdesign.analysis.batch.modes.regular_mode_arrays`); the others, and every
        point otherwise, get their :class:`ModeTable` (``_table``)."""
        ok = np.array([not r for r in self.reason])
        if not ok.any():
            return
        A = self.ev.A  # the closed loops and their eigendecomposition, shared with the margins
        n = A.shape[1]
        lam = np.where(ok[:, None], self.ev.poles, 0.0)
        V = np.where(ok[:, None, None], self.ev.eigvecs, np.eye(n))
        index = airframe_states(self.names)
        self._A, self._lam, self._V = A, lam, V
        self._origin: np.ndarray | None = None  # (N, n) origins of the roots in labels0
        self._labels0: list[str | None] | None = None
        if self.designs is not None:  # gains differ per point: each named as the scalar path,
            return  # on demand (hq): a candidate with an unstable loop is never named
        if self.group.plants is None:  # the point is the nominal: the scalar continuation
            self._labels0 = continuity_labels(A[0], self.names, index, lam[0],
                                              self._reference(0))
            self._origin = np.arange(A.shape[1])[None, :]
        else:
            A0 = self.cd.closed_loop(self.group.nominal).A[0]
            lam0, V0 = np.linalg.eig(A0)
            labels0 = continuity_labels(A0, self.names, index, lam0, self._reference(None))
            if labels0 is not None:
                origin, good = follow_origins(A0, lam0, A, lam)
                self._labels0, self._origin = labels0, np.where(good[:, None], origin, -1)
                naming = simple_naming(lam0, labels0, participation(V0), index) \
                    if self.vector else None
                if naming is not None:
                    self.mode_vec = regular_mode_arrays(lam, origin, good & ok, naming, lam0)
        if self.mode_vec is None:
            for i in np.flatnonzero(ok):
                self._table(i)

    def _table(self, i: int) -> ModeTable | None:
        """The :class:`ModeTable` of point ``i`` (its labels carried from the nominal, else
        the scalar continuation); a failure becomes the point's reason."""
        if self.tables[i] is not None or self.reason[i]:
            return self.tables[i]
        lab = None
        if self._labels0 is not None and self._origin[i, 0] >= 0:
            lab = [self._labels0[o] for o in self._origin[i]]
        if lab is None:
            lab = continuity_labels(self._A[i], self.names, airframe_states(self.names),
                                    self._lam[i], self._reference(i))
        try:
            P = participations(self._V[i:i + 1])[0]
            self.tables[i] = modes(self._A[i], self.names, labels=lab,
                                   eigen=(self._lam[i], self._V[i], P), vectors=False) \
                if lab is not None else modes(self._A[i], self.names, vectors=False)
        except (FcsError, ArithmeticError, np.linalg.LinAlgError, ValueError) as exc:
            self.reason[i] = f"modes: {exc}"
        if self.tables[i] is not None:
            self._named.append(i)
        return self.tables[i]

    def _vector_rows(self) -> VectorRows | None:
        """The rows of the regular points on arrays (:mod:`fcsdesign.design.batch_rows`)."""
        ev = self.ev
        kw: dict[str, Any] = {}
        if "fq" in self.kinds:
            if self.mode_vec is None:
                return None
            reg, arrays, first = self.mode_vec
            judged = judged_as(self.group.nominal.aircraft, self.group.nominal.condition)
            kw = dict(dutch_roll=arrays["dutch_roll"], judged=judged, lam=self._lam,
                      V=self._V, first=first.get("dutch_roll", np.zeros(self.n, int)),
                      states=self.names, speed=float(self.group.nominal.condition.V))
        if "margins" in self.kinds:  # the bare plant's roots matter only where the loop diverges
            with np.errstate(invalid="ignore"):
                rhp = (ev.poles.real > 0).any(axis=1)
            kw["allowed"] = allowed_divergence_mask(ev.poles, self.open_poles(rhp),
                                                    self.design.plant.category)[0]
        return vector_rows(self.design.requirements, self.kinds,
                           evaluated=np.array([not r for r in self.reason]), poles=ev.poles,
                           loops=ev.loops, once=self.nominal_rows, **kw)

    def mode_arrays(self, name: str) -> ModeArrays:
        """Mode ``name`` at every point of the group (arrays where named on arrays)."""
        a = mode_arrays(self.tables, name, self._named)
        if self.mode_vec is None:
            return a
        reg, arrays, _ = self.mode_vec
        v = arrays[name]
        pick = {k: np.where(reg, getattr(v, k), getattr(a, k))
                for k in ("found", "eigenvalue", *MODE_FIELDS)}
        return ModeArrays(name, **pick)

    def _reference(self, i: int | None) -> Any:
        """The bare airframe the scalar path names the modes of point ``i`` (None: the
        nominal) by continuity with."""
        cond = self.group.nominal.condition if i is None else self.group.condition(i)
        sys = _Sys(np.zeros((0, 0)), np.zeros((0, 0)), np.zeros((0, 0)), np.zeros((0, 0)),
                   tuple(self.names), (), ())
        try:
            return reference_airframe(cond, sys)
        except FcsError:
            return None

    # -------------------------------------------------------------- flying qualities
    def _airframes(self) -> StackedSS | None:
        """The default-option bare airframe of every point (n/alpha, flight-path slope)."""
        if not hasattr(self, "_air"):
            cond = self.group.nominal.condition
            air = longitudinal(cond) if self.axis == "longitudinal" else lateral(cond)
            if self.group.samples is not None:
                self._air = perturbed_plants(air, cond, self.group.samples)
            else:
                self._air = StackedSS(air.A, air.B, air.C, air.D, air.state_labels,
                                      air.input_labels, air.output_labels)
                if self.n > 1:  # perturbed plants without their samples: the nominal's
                    self._air = StackedSS(*(np.repeat(getattr(self._air, k), self.n, axis=0)
                                            for k in "ABCD"), self._air.states,
                                          self._air.inputs, self._air.outputs)
            ac = self.group.nominal.aircraft
            self._judged = judged_as(ac, cond)
        return self._air

    def hq(self, i: int) -> _HQ:
        """The MIL-F-8785C rows of point ``i`` judged from its modes (requirement code)."""
        if i in self._hq:
            return self._hq[i]
        table = self._table(i) if hasattr(self, "_A") else None
        if table is None:
            raise DesignError(self.reason[i] or "modes not named")
        air = self._airframes()
        cls, cat, phase = self._judged
        cond = self.group.nominal.condition
        none = np.zeros((0, 0))
        sys = _Sys(self._A[i], none, none, none, tuple(self.names), (), ())
        acc = Measured()
        if self.axis == "lateral":
            measure_lateral_modes(acc, sys, cond.V, False, None, table=table,
                                  eigen=(self._lam[i], self._V[i]))
        else:
            a = _Sys(air.A[i], air.B[i], air.C[i], air.D[i], air.states, air.inputs,
                     air.outputs)
            measure_longitudinal(acc, sys, a, cond.U0, cond.g, False, self.design.pilot_input,
                                 None, table=table)
        acc.m["divergent_roots"] = tuple(acc.divergent)
        meas = HQMeasurements(**acc.m, longitudinal=cond.has("longitudinal"),
                              lateral=cond.has("lateral"))
        out = _HQ(evaluate_measurements(meas, cls, cat, phase, None, axes=(self.axis,)))
        self._hq[i] = out
        return out

    # -------------------------------------------------------------- rows
    def allowed(self, i: int) -> Any:
        """The slow airframe divergence point ``i``'s closed loop keeps and MIL-F-8785C
        allows (:func:`fcsdesign.requirements.margins.allowed_divergence`, as
        ``ClosedLoop.allowed_divergence``), or None."""
        return allowed_divergence(self.ev.poles[i], self.open_poles(np.arange(self.n) == i)[i],
                                  self.design.plant.category)

    def open_poles(self, need: np.ndarray) -> np.ndarray:
        """(N, n_plant) eigenvalues of the bare plant at the points ``need`` (N,) marks, NaN
        at the others and where non-finite."""
        A = self.group.stack.A
        ok = np.isfinite(A).reshape(len(A), -1).all(axis=1) & need
        out = np.full(A.shape[:2], np.nan + 0j)
        if ok.any():
            out[ok] = np.linalg.eigvals(A[ok])
        return out

    def scalar(self, i: int) -> tuple[Design, ClosedLoop]:
        """The scalar design and evaluation context of point ``i``: the nominal design with
        point ``i``'s plant in the plant block (the controller built at the nominal, as in the
        batched core), or point ``i``'s own design; its closed loop taken from the compiled
        diagram."""
        if self.designs is not None:
            if i not in self._scalar:
                cl = ClosedLoop(self.designs[i])
                cl.__dict__["sys"] = self.cd.member(i).closed_loop(
                    self.group.stack.take([i])).system(0)
                self._scalar[i] = cl
            cl = self._scalar[i]
            return cl.design, cl
        if self.group.plants is None:
            if "nominal" not in self._scalar:
                self._scalar["nominal"] = ClosedLoop(self.design)
            cl = self._scalar["nominal"]
            return cl.design, cl
        if i not in self._scalar:
            plant = self.group.plant(i)
            arch = self.design.architecture
            arch = replace(arch, blocks=(plant,) + tuple(arch.blocks[1:]))
            d = replace(self.design, plant=plant, architecture=arch, aircraft=plant.aircraft,
                        condition=None)
            cl = ClosedLoop(d)
            cl.__dict__["sys"] = self.cd.closed_loop(self.group.stack.take([i])).system(0)
            self._scalar[i] = cl
        cl = self._scalar[i]
        return cl.design, cl

    def nominal_rows(self, k: int) -> list[CheckResult]:
        """The rows of requirement ``k`` at the nominal design (a requirement whose rows do
        not depend on the plant, ``depends_on_plant = False``: evaluated once per group)."""
        if k not in self._once:
            if "nominal" not in self._scalar:
                self._scalar["nominal"] = ClosedLoop(self.design)
            spec = self.design.requirements[k]
            self._once[k] = list(spec.checks(self.design, self._scalar["nominal"]))
        return self._once[k]

    def point_margins(self, i: int) -> dict[str, PointMargins]:
        out = {}
        for s, m in self.ev.loops.items():
            lo, hi = np.searchsorted(m.gc_point, [i, i + 1])  # sorted by point, then omega
            gcs = tuple(GainCrossover(float(w), float(p), float(t)) for w, p, t in zip(
                m.gc_omega[lo:hi], m.gc_pm_deg[lo:hi], m.gc_delay_margin[lo:hi], strict=True))
            out[s] = PointMargins(s, str(m.verdict[i]), float(m.gm_db[i]),
                                  float(m.gm_low_db[i]), float(m.pm_deg[i]),
                                  float(m.delay_margin[i]), float(m.disk_alpha[i]), gcs)
        return out

    def context(self, i: int) -> _PointContext:
        """Point ``i`` as the ClosedLoop-like object the requirement code reads (batched
        numbers; anything else from the point's scalar ClosedLoop)."""
        design = self.design if self.designs is None else self.designs[i]
        return _PointContext(self.ev.poles[i], self.point_margins(i), lambda: self.hq(i),
                             lambda: self.allowed(i), design, lambda: self.scalar(i)[1])

    def rows(self, i: int) -> list[tuple[int, CheckResult]]:
        """Every requirement row of point ``i`` (spec index, row); errors become its reason."""
        if self.reason[i]:
            return []
        ctx = self.context(i)
        out: list[tuple[int, CheckResult]] = []
        errors = []
        for k, (spec, kind) in enumerate(zip(self.design.requirements, self.kinds,
                                             strict=True)):
            try:
                if kind == "once":
                    got = self.nominal_rows(k)
                elif kind == "scalar":
                    d, cl = self.scalar(i)
                    got = spec.checks(d, cl)
                else:
                    got = spec.checks(ctx.design, ctx)
            except (FcsError, ArithmeticError, np.linalg.LinAlgError, ValueError) as exc:
                errors.append(f"{type(spec).__name__}: {exc}")
                continue
            out += [(k, r) for r in got]
        if errors:
            self.reason[i] = "; ".join(errors)
        if self.designs is None:
            self._scalar.pop(i, None)
        return out


def _check_plant_block(arch: Any, plant: Plant) -> None:
    """The architecture's first block must be the plant (the block the points replace)."""
    b = arch.blocks[0] if arch.blocks else None
    same = b is not None and (tuple(b.input_labels), tuple(b.output_labels),
                              tuple(b.state_labels)) == (tuple(plant.input_labels),
                                                         tuple(plant.output_labels),
                                                         tuple(plant.state_labels))
    if same:
        same = all(np.array_equal(np.asarray(getattr(b, k), float),
                                  np.asarray(getattr(plant, k), float)) for k in "ABCD")
    if not same:
        raise DesignError(f"{arch.name}: the architecture's first block is not the plant it "
                          "was built with; the batched evaluation replaces that block by each "
                          "point's plant (expected blocks[0] to be the Plant)")


def _as_gains(gains: Mapping[str, float] | Sequence[Mapping[str, float]], n: int
              ) -> list[Mapping[str, float]]:
    if isinstance(gains, Mapping):
        return [gains] * n
    gains = list(gains)
    if len(gains) != n:
        raise DesignError(f"batched evaluation: {len(gains)} gain sets for {n} groups; expected "
                          "one gain set, or one per group")
    return gains


def evaluate_batch(design: BatchDesign | Any, points: Points,
                   gains: Mapping[str, float] | Sequence[Mapping[str, float]], *,
                   chunk: int = DEFAULT_CHUNK, modes: bool = False,
                   messages: bool = True) -> BatchResult:
    """Evaluate ``design`` (a :class:`BatchDesign`, or a template) at every point.

    Parameters
    ----------
    design : BatchDesign or DesignTemplate
        The design's pieces.
    points : Plant, PlantGroup or sequence of them
        The points: each Plant is one point, each group its nominal or its perturbed plants.
    gains : mapping or sequence of mappings
        One gain set for every group, or one per group (a schedule evaluated at each).
    chunk : int
        Points per batched chunk (bounds the memory of the numerical core).
    modes : bool
        Also collect the named modes of every point (``BatchResult.modes``).
    messages : bool
        Keep each row's message (True). False (a sweep, which stores the numbers only): no
        messages (every ``message`` is ''), and the points whose rows follow one pattern are
        judged on arrays (:mod:`fcsdesign.design.batch_rows`), the same numbers faster.

    Returns
    -------
    BatchResult
        Rows, eigenvalues, verdicts, margins and reasons, point by point, in the order of the
        groups given.
    """
    bd = design if isinstance(design, BatchDesign) else BatchDesign.from_template(design)
    groups = as_groups(points)
    gain_sets = _as_gains(gains, len(groups))
    order: list = []
    index: dict = {}
    per_point: list[list[tuple[tuple, CheckResult, bool]]] = []
    evs = []
    reasons: list[str] = []
    group_of, index_in = [], []
    for gi, (g, gs) in enumerate(zip(groups, gain_sets, strict=True)):
        try:
            ge = _GroupEvaluation(bd, g, gs, chunk, modes, messages)
        except FcsError as exc:
            msg = f"{g.nominal.where}: {exc}" if g.nominal.where not in str(exc) else str(exc)
            evs.append((None, len(g)))
            reasons += [msg] * len(g)
            per_point += [[] for _ in range(len(g))]
            group_of += [gi] * len(g)
            index_in += list(range(len(g)))
            continue
        fq_spec = [isinstance(s, FlyingQualitiesSpec) for s in ge.design.requirements]
        fq_spec = [f or None for f in fq_spec]  # None: decided by the row's name
        regular = ge.vrows.regular if ge.vrows is not None else np.zeros(ge.n, bool)
        if ge.vrows is not None:
            _merge_keys(order, index, list(ge.vrows.keys))
        group_of += [gi] * ge.n
        index_in += range(ge.n)
        first = len(per_point)
        per_point += [None] * ge.n  # None: a regular point, judged on arrays (ge.vrows)
        for i in np.flatnonzero(~regular).tolist():
            seen: dict = {}
            rows = [(_row_key(k, r, seen), r, _is_level_row(fq_spec[k], r))
                    for k, r in ge.rows(i)]
            _merge_keys(order, index, [key for key, _, _ in rows])
            per_point[first + i] = rows
        evs.append((ge, ge.n))
        reasons += ge.reason
    return _assemble(bd.name, order, per_point, evs, reasons, group_of, index_in,
                     modes, messages)


@dataclass(frozen=True, eq=False)
class GainSetPoint:
    """One gain set of :func:`evaluate_gain_sets`: its design, the ClosedLoop-like
    ``context`` the requirement code reads (batched poles and margins; anything else from the
    scalar ClosedLoop, built on first use), and its requirement rows on demand. ``error`` is
    non-empty where the point could not be evaluated (the design did not build, the closed
    loop is not finite, or a requirement raised)."""

    design: Design | None
    failure: str = ""
    _ge: _GroupEvaluation | None = None
    _i: int = 0

    @property
    def error(self) -> str:
        return self.failure or (self._ge.reason[self._i] if self._ge is not None else "")

    @property
    def context(self) -> _PointContext:
        if self._ge is None:
            raise DesignError(f"gain set not evaluated: {self.failure}")
        return self._ge.context(self._i)

    def rows(self) -> list[tuple[int, CheckResult]]:
        """Every requirement row (spec index, row), as :meth:`_GroupEvaluation.rows`."""
        return self._ge.rows(self._i) if self._ge is not None and not self.error else []


def evaluate_gain_sets(design: BatchDesign | Any, plant: Plant,
                       gain_sets: Sequence[Mapping[str, float]], *,
                       chunk: int = DEFAULT_CHUNK) -> list[GainSetPoint]:
    """``design`` at one ``plant`` under each of ``gain_sets`` (a tuner's candidates).

    The gain sets whose architectures share one structure (blocks, states, signals) are
    closed and analysed as one stack with a controller per point
    (:meth:`~fcsdesign.analysis.batch.CompiledDiagram.stacked`): eigenvalues and the margins
    at every loop break batched; the modes of each point named by the scalar continuation
    (the gains differ too much for the perturbation path of a sweep); requirements that read
    anything else, and the controller-only ones, on the point's scalar ClosedLoop. The rows
    equal ``evaluate(design.at(plant, gains))``'s (tests/unit/tuning/test_batched_candidates.py).
    As every batched evaluation, it needs the plant as the architecture's first block (the
    block whose matrices the stack replaces); a design built otherwise gets that error.
    """
    bd = design if isinstance(design, BatchDesign) else BatchDesign.from_template(design)
    out: list[GainSetPoint | None] = [None] * len(gain_sets)
    built: dict[tuple, list[tuple[int, Design, CompiledDiagram]]] = {}
    for i, gains in enumerate(gain_sets):
        try:
            d = bd.at(plant, gains)
            _check_plant_block(d.architecture, plant)
            cd = CompiledDiagram.from_architecture(d.architecture)
        except FcsError as exc:
            out[i] = GainSetPoint(None, str(exc))
            continue
        built.setdefault(cd.signature, []).append((i, d, cd))
    for members in built.values():
        idx, designs, cds = zip(*members, strict=True)
        group = PlantGroup(plant, stack([plant] * len(idx)))
        try:
            ge = _GroupEvaluation(bd, group, designs[0].gains, chunk, False, True,
                                  designs=designs, diagram=CompiledDiagram.stacked(cds))
        except FcsError as exc:
            for i, d in zip(idx, designs, strict=True):
                out[i] = GainSetPoint(d, str(exc))
            continue
        for j, (i, d) in enumerate(zip(idx, designs, strict=True)):
            out[i] = GainSetPoint(d, "", ge, j)
    return out  # type: ignore[return-value]


def _is_level_row(fq_spec: bool | None, row: CheckResult) -> bool:
    """A row whose value is a MIL-F-8785C Level: a FlyingQualitiesSpec row, or any row named
    ``MIL-F-8785C <id>`` (the package's convention for Level rows)."""
    return bool(fq_spec) or row.requirement.startswith("MIL-F-8785C ")


def _assemble(name, order, per_point, evs, reasons, group_of, index_in, want_modes,
              messages=True) -> BatchResult:
    N, R = len(per_point), len(order)
    col = {k: j for j, k in enumerate(order)}
    value = np.full((N, R), np.nan)
    limit, margin, level = value.copy(), value.copy(), value.copy()
    passed = np.zeros((N, R), bool)
    present = np.zeros((N, R), bool)
    message = np.full((N, R), "", dtype=object)
    source = message.copy()
    position = np.full((N, R), -1, np.int32)
    level_rows = np.zeros(R, bool)
    for i in [i for i, rows in enumerate(per_point) if rows is not None]:
        rows = per_point[i]  # (the regular points of a group judged on arrays: filled below)
        for pos, (key, r, is_fq) in enumerate(rows):
            j = col[key]
            level_rows[j] |= is_fq
            present[i, j] = True
            position[i, j] = pos
            passed[i, j] = bool(r.passed)
            for arr, x in ((value, r.value), (limit, r.limit), (margin, r.margin)):
                if x is not None:
                    arr[i, j] = float(x)
            if is_fq and r.value is not None:
                level[i, j] = float(r.value)
            message[i, j] = r.message if messages else ""
            source[i, j] = r.source
    start = 0
    for ge, n in evs:
        vr = ge.vrows if ge is not None else None
        if vr is not None:
            rows_i = start + np.flatnonzero(vr.regular)
            cols = np.array([col[k] for k in vr.keys], int)
            sub = np.ix_(rows_i, cols)
            reg = vr.regular
            value[sub], limit[sub], margin[sub] = vr.value[reg], vr.limit[reg], vr.margin[reg]
            passed[sub] = vr.passed[reg]
            present[sub] = True
            position[sub] = np.arange(len(cols), dtype=np.int32)[None, :]
            lv = np.array(vr.level_row, bool)
            level_rows[cols] |= lv
            level[np.ix_(rows_i, cols[lv])] = vr.value[reg][:, lv]
            source[sub] = np.array(vr.source, dtype=object)[None, :]
        start += n
    ok = [ge for ge, _ in evs if ge is not None]
    n_states = max((len(ge.names) for ge in ok), default=0)
    states = tuple(ok[0].names) if ok else ()
    poles = np.full((N, n_states), np.nan + 0j)
    verdict = np.full(N, "undefined", dtype=object)
    loops = list(dict.fromkeys(s for ge in ok for s in ge.ev.loops))
    parts: dict[str, list[BatchMargins]] = {s: [] for s in loops}
    start = 0
    for ge, n in evs:
        sl = slice(start, start + n)
        if ge is not None:
            p = ge.ev.poles
            poles[sl, :p.shape[1]] = p
            verdict[sl] = ge.ev.verdict
        for s in loops:
            m = ge.ev.loops.get(s) if ge is not None else None
            parts[s].append(m if m is not None else _undefined_margins(s, reasons[sl]))
        start += n
    margins = {s: BatchMargins.concatenate(p) for s, p in parts.items()}
    mode_map = {k: _concat_modes(k, [ge.mode_arrays(k) if ge is not None else
                                     mode_arrays([None] * n, k) for ge, n in evs])
                for k in MODE_NAMES} if want_modes else {}
    return BatchResult(name, tuple((k[1], k[2]) for k in order), value, limit, margin, passed,
                       present, position, level, message, source, poles, states, verdict,
                       margins,
                       np.array(reasons, dtype=object), np.array(group_of, int),
                       np.array(index_in, int), mode_map, tuple(level_rows.tolist()))


def _concat_modes(name: str, parts: list[ModeArrays]) -> ModeArrays:
    return ModeArrays(name, **{k: np.concatenate([getattr(p, k) for p in parts])
                               for k in ("found", "eigenvalue", *MODE_FIELDS)})


def _undefined_margins(name: str, reasons: Sequence[str]) -> BatchMargins:
    n = len(reasons)
    nan = np.full(n, np.nan)
    empty = np.zeros(0)
    return BatchMargins(name, nan, nan, nan, nan, nan, nan, nan, nan, nan, nan, nan,
                        np.full(n, "undefined", dtype=object), empty.astype(int), empty, empty,
                        empty, empty.astype(int), empty, empty,
                        np.array([r or "loop not in this group's architecture"
                                  for r in reasons], dtype=object))


__all__ = ["MODE_IDS", "BatchDesign", "BatchResult", "GainSetPoint", "PlantGroup",
           "PointMargins", "as_groups", "evaluate_batch", "evaluate_gain_sets"]
