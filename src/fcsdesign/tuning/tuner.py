"""Spec-driven tuning over one or several flight conditions.

The method is CONDUIT's (Tischler et al., "CONDUIT – a new multidisciplinary integration
environment for flight control development", AIAA-97-3773, 1997; Tischler et al., *Practical
Methods for Aircraft and Rotorcraft Flight Control Design*, AIAA 2017, ch. 6): every hard
requirement is normalised to a margin that is 0 on its Level 1 (or pass/fail) boundary and
positive inside (:attr:`fcsdesign.requirements.CheckResult.margin`), at every condition.

* **Phase 1** drives the worst margin over all requirements and conditions positive:
  maximise t subject to m_ij(x) >= t.
* **Phase 2** then minimises the summed soft objectives (over-design: crossover frequency,
  control effort …) subject to m_ij(x) >= 0, so it never leaves Level 1.

Free gains have bounds and a scale (log for a gain that spans decades, linear otherwise); the
optimiser works on the unit cube. It starts from a scrambled Sobol sample of the box
(``scipy.stats.qmc``, reproducible with a seed) and refines the best starts with SLSQP
(``scipy.optimize.minimize``; Kraft, DFVLR-FB 88-28, 1988), which handles the many inequality
constraints of a multi-model problem directly. Closed-loop instability is a hard constraint
(its margin is the closed-loop decay rate, normalised).

Candidates are evaluated together (:func:`evaluate_points`): the starts in one batch, each
SLSQP iterate with its forward-difference neighbours in another, through the batched core
(:func:`fcsdesign.design.batch.evaluate_gain_sets`); the chosen gains are verified on the
scalar path (:func:`evaluate_point`, what ``fcsdesign check`` runs).
"""

from __future__ import annotations

import math
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass, field
from typing import Any

import numpy as np
import scipy.optimize
from scipy.stats import qmc

from fcsdesign.architectures.base import Architecture
from fcsdesign.design.batch import BatchDesign, evaluate_gain_sets
from fcsdesign.design.evaluate import ClosedLoop
from fcsdesign.design.model import Demonstration, Design
from fcsdesign.errors import DesignError, FcsError
from fcsdesign.plant.model import Plant
from fcsdesign.requirements.core import CheckResult
from fcsdesign.tuning.model import Candidate, Step, Tuning

#: Normalised margins are clipped to this size: a requirement far inside its region must not
#: dominate the optimiser (an infinite gain margin is simply "satisfied").
MARGIN_CAP = 2.0
#: Margin given to a failed row that has no continuous measure (e.g. "not computable").
FAILED = -1.0
#: Closed-loop decay rate [1/s] that counts as a unit stability margin.
DECAY_SCALE = 0.05
#: Floor of the stability margin of a very unstable closed loop (logarithmic below -1, so
#: phase 1 still sees which of two unstable gain sets is nearer to stable).
UNSTABLE_FLOOR = -9.0
#: Forward-difference step of the optimiser's gradients, in unit coordinates.
_FD_STEP = 1e-4
#: Phase 2 keeps every normalised margin at least this far inside its boundary, so stored
#: gains do not sit on a boundary where rounding could flip a check.
SLACK = 0.01


@dataclass(frozen=True)
class Gain:
    """A free gain: its ``name``, bounds ``lo`` < ``hi`` and ``scale`` ("linear" or "log";
    log needs bounds of one sign, e.g. a negative elevator gain in [-5, -0.05])."""

    name: str
    lo: float
    hi: float
    scale: str = "linear"
    units: str = ""

    def __post_init__(self) -> None:
        if not (math.isfinite(self.lo) and math.isfinite(self.hi) and self.lo < self.hi):
            raise DesignError(f"gain {self.name}: bounds [{self.lo!r}, {self.hi!r}]; expected "
                              "finite lo < hi")
        if self.scale not in ("linear", "log"):
            raise DesignError(f"gain {self.name}: scale {self.scale!r}; expected 'linear' or "
                              "'log'")
        if self.scale == "log" and self.lo * self.hi <= 0:
            raise DesignError(f"gain {self.name}: log scale with bounds [{self.lo:g}, "
                              f"{self.hi:g}]; expected bounds of one sign, not zero")

    def value(self, u: float) -> float:
        """The gain at unit coordinate ``u`` in [0, 1]."""
        u = min(1.0, max(0.0, float(u)))
        if self.scale == "linear":
            return self.lo + u * (self.hi - self.lo)
        s = math.copysign(1.0, self.lo)
        a, b = math.log(abs(self.lo)), math.log(abs(self.hi))
        return s * math.exp(a + u * (b - a))

    def unit(self, v: float) -> float:
        """The unit coordinate of gain value ``v`` (clipped to the bounds)."""
        if self.scale == "linear":
            u = (float(v) - self.lo) / (self.hi - self.lo)
        else:
            a, b = math.log(abs(self.lo)), math.log(abs(self.hi))
            u = (math.log(max(abs(float(v)), 1e-300)) - a) / (b - a)
        return min(1.0, max(0.0, u))


@dataclass(frozen=True)
class Soft:
    """A soft objective, minimised: ``fn(closed_loop)`` at every condition, summed with
    ``weight`` over ``scale`` (None from ``fn`` counts as ``penalty``)."""

    name: str
    fn: Callable[[ClosedLoop], float | None]
    weight: float = 1.0
    scale: float = 1.0
    penalty: float = 10.0


@dataclass(frozen=True)
class Problem:
    """What a design script asks the tuner: build the architecture for ``(plant, gains)``,
    the free ``gains``, the ``hard`` requirements (objects with ``checks``) and ``soft``
    objectives, the ``demonstrations`` they read (or a function of the plant giving them),
    at every plant of ``plants``."""

    name: str
    build: Callable[[Plant, dict[str, float]], Architecture]
    plants: tuple[Plant, ...]
    gains: tuple[Gain, ...]
    hard: tuple[Any, ...]
    soft: tuple[Soft, ...] = ()
    demonstrations: Any = ()
    fixed: Mapping[str, float] = field(default_factory=dict)

    def demos(self, plant: Plant) -> tuple[Demonstration, ...]:
        d = self.demonstrations
        return tuple(d(plant) if callable(d) else d)

    def gains_at(self, u: np.ndarray) -> dict[str, float]:
        """The gains (free and fixed) at unit coordinates ``u``."""
        return {**self.fixed, **{g.name: g.value(x) for g, x in zip(self.gains, u,
                                                                    strict=True)}}


@dataclass(frozen=True)
class Point:
    """One evaluated gain set: per plant, the hard rows, the normalised margin of each hard
    requirement (the stability margin first; see :func:`evaluate_point`) and the soft
    objective."""

    gains: Mapping[str, float]
    margins: np.ndarray  # (n_plants, 1 + n_hard), clipped to ±MARGIN_CAP
    rows: tuple[tuple[CheckResult, ...], ...]
    objective: float
    error: str | None = None

    @property
    def worst(self) -> float:
        return float(np.min(self.margins)) if self.margins.size else -math.inf

    @property
    def feasible(self) -> bool:
        return self.error is None and self.worst >= 0.0


def _margin(row: CheckResult) -> float:
    m = row.margin
    if m is None or (isinstance(m, float) and math.isnan(m)):
        return MARGIN_CAP if row.passed else FAILED
    return float(np.clip(m, -MARGIN_CAP, MARGIN_CAP))


def _decay_margin(sigma: float) -> float:
    """The normalised stability margin of a slowest decay rate ``sigma`` [1/s]:
    sigma/DECAY_SCALE, continued below -1 by -1 - ln(-sigma/DECAY_SCALE) (same value and
    slope at -1), clipped to [UNSTABLE_FLOOR, MARGIN_CAP]."""
    x = sigma / DECAY_SCALE
    if x < -1.0:
        x = -1.0 - math.log(-x)
    return float(np.clip(x, UNSTABLE_FLOOR, MARGIN_CAP))


def stability_row(cl: ClosedLoop) -> CheckResult:
    """The implicit hard requirement: every closed-loop pole in the left half plane, margin
    the slowest decay rate over :data:`DECAY_SCALE` — except the bare airframe's slow
    divergence that MIL-F-8785C allows (a divergent spiral, :attr:`ClosedLoop.
    allowed_divergence`), whose margin is then its time to double against the Table VIII
    limit."""
    p = cl.poles
    allowed = cl.allowed_divergence
    if allowed is not None:
        rest = p[p.real <= 1e-9]
        sigma = float(-np.max(rest.real)) if rest.size else math.inf
        m = min(_decay_margin(sigma), allowed.margin)
        return CheckResult("closed-loop stability", None, sigma, 0.0, sigma > 0.0,
                           f"slowest closed-loop decay rate {sigma:.4g} 1/s (> 0), with "
                           f"{allowed}", "stability", float(np.clip(m, UNSTABLE_FLOOR,
                                                                    MARGIN_CAP)))
    sigma = float(-np.max(p.real)) if p.size else math.inf
    return CheckResult("closed-loop stability", None, sigma, 0.0, sigma > 0.0,
                       f"slowest closed-loop decay rate {sigma:.4g} 1/s (> 0)",
                       "stability", _decay_margin(sigma))


def _at_condition(problem: Problem, cl: Any, hard_rows: Callable[[], list[list[CheckResult]]]
                  ) -> tuple[np.ndarray, list[CheckResult], float]:
    """One condition of a point: its row of the margin array (the stability margin, then
    each hard requirement's smallest row margin), its rows and its soft objective, from the
    ClosedLoop(-like) ``cl`` and ``hard_rows()`` (the rows of each hard requirement, read
    only when the loop is stable). Errors propagate as FcsError."""
    m = np.full(1 + len(problem.hard), FAILED)
    stab = stability_row(cl)
    rows = [stab]
    m[0] = float(stab.margin)  # already normalised and clipped (_decay_margin)
    if not stab.passed:
        # not evaluated on an unstable loop: below the stability margin, so the worst margin
        # (phase 1) rises as the loop nears stability instead of a flat FAILED
        m[1:] = FAILED + min(0.0, m[0])
        return m, rows, sum(s.weight * s.penalty for s in problem.soft)
    for j, out in enumerate(hard_rows(), start=1):
        rows += out
        m[j] = min((_margin(r) for r in out), default=MARGIN_CAP)
    objective = 0.0
    for s in problem.soft:
        v = s.fn(cl)
        objective += s.weight * (s.penalty if v is None else v / s.scale)
    return m, rows, objective


def _point(problem: Problem, gains: Mapping[str, float],
           conditions: Sequence[Callable[[], tuple[np.ndarray, list[CheckResult], float]]]
           ) -> Point:
    """The point of ``gains`` from its conditions (each a call of :func:`_at_condition`); the
    first FcsError makes it an error point."""
    shape = (len(problem.plants), 1 + len(problem.hard))
    M = np.full(shape, FAILED)
    rows_all: list[tuple[CheckResult, ...]] = []
    objective = 0.0
    try:
        for i, at in enumerate(conditions):
            M[i], rows, obj = at()
            rows_all.append(tuple(rows))
            objective += obj
    except FcsError as exc:
        return Point(dict(gains), np.full(shape, FAILED), (), math.inf, str(exc))
    return Point(dict(gains), M, tuple(rows_all), float(objective))


def evaluate_point(problem: Problem, gains: Mapping[str, float]) -> Point:
    """Every hard requirement and soft objective at every plant, for one gain set, on the
    scalar path (the reference of :func:`evaluate_points`).

    The margins form a fixed (n_plants, 1 + n_hard) array, the same shape at every gain set
    (what the optimiser's constraint vector needs): the stability margin, then for each hard
    requirement the smallest margin of its rows (:data:`MARGIN_CAP` when it gives none,
    :data:`FAILED` plus the stability margin when the closed loop is unstable and it was not
    evaluated)."""
    def at(plant: Plant) -> Callable[[], tuple[np.ndarray, list[CheckResult], float]]:
        def run() -> tuple[np.ndarray, list[CheckResult], float]:
            d = Design(name=problem.name, title="tuning candidate", plant=plant,
                       architecture=problem.build(plant, dict(gains)), method="tuning",
                       requirements=problem.hard, demonstrations=problem.demos(plant))
            cl = ClosedLoop(d)
            return _at_condition(problem, cl, lambda: [list(req.checks(d, cl))
                                                       for req in problem.hard])
        return run

    return _point(problem, gains, [at(p) for p in problem.plants])


def evaluate_points(problem: Problem, gain_sets: Sequence[Mapping[str, float]]
                    ) -> list[Point]:
    """:func:`evaluate_point` for several gain sets at once, through the batched core: at each
    plant, every gain set's closed loop, eigenvalues and loop margins as one stack
    (:func:`fcsdesign.design.batch.evaluate_gain_sets`), the other requirements and the soft
    objectives per gain set. The same margins as :func:`evaluate_point`
    (tests/unit/tuning/test_batched_candidates.py)."""
    bd = BatchDesign(problem.name, problem.build, problem.hard, problem.demonstrations,
                     title="tuning candidate")
    sets = [dict(g) for g in gain_sets]
    at_plant = [evaluate_gain_sets(bd, plant, sets) for plant in problem.plants]

    def at(pt: Any) -> Callable[[], tuple[np.ndarray, list[CheckResult], float]]:
        def hard_rows() -> list[list[CheckResult]]:
            got = pt.rows()
            if pt.error:
                raise DesignError(pt.error)
            return [[r for k, r in got if k == j] for j in range(len(problem.hard))]

        def run() -> tuple[np.ndarray, list[CheckResult], float]:
            if pt.error:
                raise DesignError(pt.error)
            return _at_condition(problem, pt.context, hard_rows)
        return run

    return [_point(problem, g, [at(points[c]) for points in at_plant])
            for c, g in enumerate(sets)]


@dataclass
class _Cache:
    """Every evaluated point by its unit coordinates, and the history in evaluation order;
    new points are evaluated together (:func:`evaluate_points`)."""

    problem: Problem
    points: dict[tuple[float, ...], Point] = field(default_factory=dict)
    history: list[Point] = field(default_factory=list)

    @staticmethod
    def key(u: np.ndarray) -> tuple[float, ...]:
        return tuple(np.round(np.clip(u, 0.0, 1.0), 12))

    def many(self, us: Sequence[np.ndarray]) -> list[Point]:
        keys = [self.key(u) for u in us]
        new = list(dict.fromkeys(k for k in keys if k not in self.points))
        if new:
            got = evaluate_points(self.problem,
                                  [self.problem.gains_at(np.array(k)) for k in new])
            for k, p in zip(new, got, strict=True):
                self.points[k] = p
                self.history.append(p)
        return [self.points[k] for k in keys]

    def at(self, u: np.ndarray) -> Point:
        return self.many([u])[0]

    def jacobian(self, u: np.ndarray, h: float = _FD_STEP) -> tuple[np.ndarray, np.ndarray]:
        """Forward differences of the margins (n_margins, d) and of the objective (d,) at
        ``u``, the d shifted points evaluated together (a step that would leave the unit box
        is taken backwards, as scipy's ``approx_derivative`` does with bounds)."""
        u = np.clip(np.asarray(u, float), 0.0, 1.0)
        steps = np.where(u + h <= 1.0, h, -h)
        shifted = [u + steps[i] * np.eye(u.size)[i] for i in range(u.size)]
        p0, *ps = self.many([u, *shifted])
        m0 = p0.margins.ravel()
        J = np.stack([(p.margins.ravel() - m0) / st for p, st in zip(ps, steps, strict=True)],
                     axis=1)
        with np.errstate(invalid="ignore"):
            g = np.array([(p.objective - p0.objective) / st
                          for p, st in zip(ps, steps, strict=True)])
        return J, g


def row_label(row: CheckResult) -> str:
    """``requirement (loop)``: the name of a requirement row in records and charts."""
    return f"{row.requirement} ({row.loop})" if row.loop else row.requirement


def _round(x: float, digits: int = 4) -> float | None:
    if x is None or not math.isfinite(x):
        return None
    return float(f"{x:.{digits}g}")


@dataclass(frozen=True)
class TuneResult:
    """The tuner's answer: the gains, the final point (margins at every condition), the
    history of every evaluation, and the counts."""

    gains: Mapping[str, float]
    final: Point
    history: tuple[Point, ...]
    starts: int
    method: str
    conditions: tuple[str, ...] = ()
    seed: int = 0

    def record(self) -> dict[str, Any]:
        """What a gains file keeps of the tuning (:mod:`fcsdesign.tuning.stored`) and the
        report's tuning section shows: the seed, the method, the number of evaluations, the
        worst normalised margin, the history (per evaluation: the worst margin, and the
        objective where feasible) and the final normalised margin of every requirement row at
        every condition (4 significant digits)."""
        margins = {}
        for name, rows in zip(self.conditions, self.final.rows, strict=False):
            margins[name] = {row_label(r): _round(_margin(r)) for r in rows}
        return {"seed": self.seed, "method": self.method, "evaluations": len(self.history),
                "worst_margin": _round(self.final.worst),
                "history": {"worst": [_round(p.worst) for p in self.history],
                            "objective": [_round(p.objective) if p.feasible else None
                                          for p in self.history]},
                "margins": margins}

    def step(self) -> Step:
        """The tuning as one :class:`~fcsdesign.tuning.model.Step` (candidates: history)."""
        cands = tuple(Candidate(p.gains, p.feasible, p.objective, p.rows[0] if p.rows else (),
                                note=p.error or f"worst margin {p.worst:+.3f}")
                      for p in self.history)
        return Step("tuner", self.method, dict(self.gains), cands)

    def tuning(self) -> Tuning:
        return Tuning(dict(self.gains), (self.step(),))


def _better(a: Point, b: Point | None) -> bool:
    """Feasible beats infeasible; among feasible, one with the SLACK beats one without, then
    the lower objective; else the larger worst margin."""
    if b is None:
        return True
    if a.feasible != b.feasible:
        return a.feasible
    if a.feasible:
        sa, sb = a.worst >= SLACK, b.worst >= SLACK
        if sa != sb:
            return sa
        return a.objective < b.objective - 1e-12
    return a.worst > b.worst + 1e-12


def tune(problem: Problem, *, seed: int = 0, starts: int = 16, refine: int = 3,
         initial: Mapping[str, float] | None = None, maxiter: int = 40) -> TuneResult:
    """Tune ``problem`` (see the module docstring); deterministic for a given ``seed``.

    ``starts`` Sobol points (rounded up to a power of two) plus ``initial`` (e.g. a classical
    first guess) are evaluated; the ``refine`` best go through phase 1 (when infeasible) and
    phase 2 (SLSQP, ``maxiter`` iterations each).
    """
    d = len(problem.gains)
    cache = _Cache(problem)
    if d == 0:
        p = _verified(problem, cache.at(np.zeros(0)), cache.history)
        return TuneResult(p.gains, p, tuple(cache.history), 0, "no free gains",
                          _names(problem), seed)
    m = max(1, int(math.ceil(math.log2(max(starts, 1)))))
    U = qmc.Sobol(d, scramble=True, seed=seed).random_base2(m)
    pts = [U[i] for i in range(U.shape[0])]
    if initial is not None:
        pts.insert(0, np.array([g.unit(initial.get(g.name, g.value(0.5)))
                                for g in problem.gains]))
    evaluated = list(zip(pts, cache.many(pts), strict=True))
    order = sorted(range(len(evaluated)), key=lambda i: (
        not evaluated[i][1].feasible, evaluated[i][1].objective if evaluated[i][1].feasible
        else -evaluated[i][1].worst))
    best: Point | None = None
    bounds = [(0.0, 1.0)] * d
    for i in order[:max(1, refine)]:
        u0 = evaluated[i][0]
        if not cache.at(u0).feasible:
            u0 = _phase1(cache, u0, bounds, maxiter)
        if cache.at(u0).feasible and problem.soft:
            u0 = _phase2(cache, u0, bounds, maxiter)
        p = cache.at(u0)
        if _better(p, best):
            best = p
    for p in cache.history:  # any evaluated point may be better than the refined ones
        if _better(p, best):
            best = p
    assert best is not None
    best = _verified(problem, best, cache.history)
    method = (f"spec-driven tuning (CONDUIT phases: Level 1 first, then the soft objectives) "
              f"of {', '.join(g.name for g in problem.gains)} over {len(problem.plants)} "
              f"condition(s): {2 ** m} Sobol starts (seed {seed}), SLSQP refinement of the "
              f"{min(refine, len(order))} best; {len(cache.history)} evaluations; worst "
              f"normalised margin {best.worst:+.3f}")
    return TuneResult(dict(best.gains), best, tuple(cache.history), 2 ** m, method,
                      _names(problem), seed)


def _verified(problem: Problem, best: Point, history: Sequence[Point], tries: int = 8
              ) -> Point:
    """``best`` re-evaluated on the scalar path (:func:`evaluate_point`, what ``check``
    runs). The batched core has no Nyquist cross-check, so where the scalar path's two
    stability verdicts disagree it can fail a point the batch passed: then the next feasible
    points of the history (SLACK first, then by objective), up to ``tries``."""
    final = evaluate_point(problem, best.gains)
    if final.feasible or not best.feasible:
        return final
    ranked = sorted((p for p in history if p.feasible and p is not best),
                    key=lambda p: (p.worst < SLACK, p.objective))
    for p in ranked[:tries]:
        q = evaluate_point(problem, p.gains)
        if q.feasible:
            return q
    return final


def _names(problem: Problem) -> tuple[str, ...]:
    return tuple(p.condition.name for p in problem.plants)


def _phase1(cache: _Cache, u0: np.ndarray, bounds, maxiter: int) -> np.ndarray:
    """Maximise t subject to m_ij(u) >= t (variables u and t)."""
    def margins(z):
        return cache.at(z[:-1]).margins.ravel() - z[-1]

    def margins_jac(z):
        J = cache.jacobian(z[:-1])[0]
        return np.hstack([J, -np.ones((J.shape[0], 1))])

    z0 = np.append(u0, cache.at(u0).worst)
    d = len(u0)
    res = scipy.optimize.minimize(
        lambda z: -z[-1], z0, method="SLSQP", jac=lambda z: -np.eye(d + 1)[d],
        bounds=[*bounds, (-10.0, MARGIN_CAP)],
        constraints=[{"type": "ineq", "fun": margins, "jac": margins_jac}],
        options={"maxiter": maxiter, "ftol": 1e-6})
    u = np.clip(res.x[:-1], 0.0, 1.0)
    return u if cache.at(u).worst >= cache.at(u0).worst else u0


def _phase2(cache: _Cache, u0: np.ndarray, bounds, maxiter: int) -> np.ndarray:
    """Minimise the soft objective subject to m_ij(u) >= SLACK (kept only when the result
    stays at least as far inside as the start, up to SLACK)."""
    res = scipy.optimize.minimize(
        lambda u: cache.at(u).objective, u0, method="SLSQP", bounds=bounds,
        jac=lambda u: cache.jacobian(u)[1],
        constraints=[{"type": "ineq", "fun": lambda u: cache.at(u).margins.ravel() - SLACK,
                      "jac": lambda u: cache.jacobian(u)[0]}],
        options={"maxiter": maxiter, "ftol": 1e-6})
    u = np.clip(res.x, 0.0, 1.0)
    p, p0 = cache.at(u), cache.at(u0)
    inside = p.worst >= min(SLACK, p0.worst) - 1e-12
    return u if p.feasible and inside and p.objective <= p0.objective else u0


def free(*gains: Gain) -> tuple[Gain, ...]:
    """The free gains of a problem (sugar: ``free(Gain(...), Gain(...))``)."""
    names = [g.name for g in gains]
    if len(set(names)) != len(names):
        raise DesignError(f"free gains {names}: a name given twice")
    return tuple(gains)


__all__ = ["Gain", "Point", "Problem", "Soft", "TuneResult", "crossover_frequency",
           "evaluate_point", "evaluate_points", "free", "row_label", "stability_row", "tune"]


def crossover_frequency(signal: str) -> Callable[[ClosedLoop], float | None]:
    """Soft objective: the highest gain-crossover frequency [rad/s] of the loop broken at
    ``signal`` (0 with no crossover): the bandwidth a design spends, CONDUIT's measure of
    over-design (Tischler et al. 2017 §6.4)."""
    def objective(cl: ClosedLoop) -> float | None:
        m = cl.loop_margins.get(signal)
        if m is None:
            return None
        return max((g.omega for g in m.gain_crossovers if math.isfinite(g.omega)), default=0.0)

    objective.__doc__ = f"highest gain-crossover frequency at {signal} [rad/s]"
    return objective
