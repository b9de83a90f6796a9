"""A design script's whole recipe as one object: plant → architecture with free gains →
requirements → tuning → :class:`~fcsdesign.design.Design`.

A design script states a :class:`DesignTemplate` and exposes ``design = TEMPLATE.design``.
The template is what ``fcsdesign tune`` tunes over several conditions, what ``sweep``
evaluates over an envelope, and what ``check`` and ``report`` build at one condition:

* the gains come from, in this order, the user's ``--gain`` overrides, a gain schedule or
  gain set given with ``--gains FILE`` (:mod:`fcsdesign.tuning.stored`), the gains stored
  beside the script for this aircraft and condition, and otherwise the tuner
  (:func:`fcsdesign.tuning.tuner.tune`) — also when ``--retune`` asks for it;
* the design records where its gains came from (``Design.tuning``), and its method text
  says so.
"""

from __future__ import annotations

import contextlib
import contextvars
import os
from collections.abc import Callable, Iterator, Mapping, Sequence
from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import Any

from fcsdesign.aircraft.model import Aircraft
from fcsdesign.architectures.base import Architecture
from fcsdesign.design.model import Design, LazyNotes
from fcsdesign.design.script import resolve_aircraft
from fcsdesign.errors import DesignError
from fcsdesign.plant.model import Plant
from fcsdesign.tuning.model import Tuning, apply_overrides
from fcsdesign.tuning.stored import GainsFile, load_gains
from fcsdesign.tuning.tuner import Gain, Problem, Soft, tune

Plants = Callable[[Aircraft, str | None], Plant]


@dataclass(frozen=True)
class TuningOptions:
    """How templates find their gains in this context: ``retune`` ignores stored gains,
    ``gains`` is a gains file given by the user (``--gains``), ``seed`` the tuner's."""

    retune: bool = False
    gains: GainsFile | None = None
    seed: int = 0


_OPTIONS: contextvars.ContextVar[TuningOptions | None] = contextvars.ContextVar(
    "fcsdesign_tuning_options", default=None)


@contextlib.contextmanager
def tuning_options(retune: bool = False, gains: str | os.PathLike | GainsFile | None = None,
                   seed: int = 0) -> Iterator[TuningOptions]:
    """Within the block, templates retune (``retune``), or take their gains from ``gains``."""
    if gains is not None and not isinstance(gains, GainsFile):
        gains = load_gains(gains)
    opts = TuningOptions(retune, gains, seed)
    token = _OPTIONS.set(opts)
    try:
        yield opts
    finally:
        _OPTIONS.reset(token)


def current_options() -> TuningOptions:
    """The tuning options in force (the defaults outside :func:`tuning_options`)."""
    return _OPTIONS.get() or TuningOptions()


@dataclass(frozen=True)
class DesignTemplate:
    """A controller design as a recipe (see the module docstring).

    ``plant(aircraft, condition)`` gives the Plant; ``architecture(plant, gains)`` the
    architecture; ``gains`` the free gains (a tuple of :class:`~fcsdesign.tuning.tuner.Gain`,
    or a function of the plant when a bound depends on it, e.g. a sign); ``fixed`` further
    gains the architecture takes; ``requirements(plant)`` the hard requirements (checked by
    ``fcsdesign check``, constraints of the tuner); ``soft`` the tuner's objectives;
    ``demonstrations(plant)`` the manoeuvres; ``notes(design)`` extra notes; the rest as in
    :class:`~fcsdesign.design.Design`. ``stored``: the gains file beside the script.
    """

    name: str
    title: str
    plant: Plants
    architecture: Callable[[Plant, dict[str, float]], Architecture]
    gains: tuple[Gain, ...] | Callable[[Plant], tuple[Gain, ...]]
    requirements: Callable[[Plant], tuple[Any, ...]]
    demonstrations: Callable[[Plant], tuple[Any, ...]] = lambda plant: ()
    soft: tuple[Soft, ...] = ()
    fixed: Mapping[str, float] = field(default_factory=dict)
    initial: Callable[[Plant], Mapping[str, float]] | None = None
    description: str = ""
    root_locus: tuple[str, str] | None = None
    notes: Callable[[Design], Sequence[str]] | None = None
    extra_figures: Callable[[Any], Any] | None = None
    stored: str | os.PathLike | None = None
    overridable: Callable[[Plant], tuple[str, ...]] | None = None
    kind: str = "SAS"
    pilot_input: str | None = None

    # ------------------------------------------------------------------ the pieces
    def free_gains(self, plant: Plant) -> tuple[Gain, ...]:
        """The free gains at ``plant``."""
        return tuple(self.gains(plant) if callable(self.gains) else self.gains)

    def problem(self, plants: Sequence[Plant]) -> Problem:
        """The tuning problem over ``plants`` (one gain set for all of them)."""
        if not plants:
            raise DesignError(f"{self.name}: no condition to tune at")
        first = plants[0]
        return Problem(self.name, self.architecture, tuple(plants), self.free_gains(first),
                       self.requirements(first), self.soft, self.demonstrations,
                       dict(self.fixed))

    def tune(self, plants: Sequence[Plant], seed: int = 0) -> Tuning:
        """Run the tuner over ``plants``; the result as a :class:`Tuning`."""
        p = self.problem(plants)
        init = self.initial(plants[0]) if self.initial is not None else None
        r = tune(p, seed=seed, initial=init)
        return Tuning({**self.fixed, **r.gains}, (r.step(),), summary=r.method,
                      record=r.record(), units=self.units(plants[0]))

    def units(self, plant: Plant) -> dict[str, str]:
        """The units of the free gains at ``plant`` (the report's gains table)."""
        return {g.name: g.units for g in self.free_gains(plant) if g.units}

    def gains_for(self, plant: Plant, overrides: Mapping[str, float] | None = None
                  ) -> Tuning:
        """The gains at ``plant`` (see the module docstring for the order)."""
        opts = current_options()
        names = [g.name for g in self.free_gains(plant)] + list(self.fixed)
        tuned: Tuning | None = None
        if opts.gains is not None:
            tuned = opts.gains.tuning_for(self.name, plant, names)
        if tuned is None and not opts.retune and self.stored is not None and \
                Path(self.stored).is_file():
            tuned = load_gains(self.stored).tuning_for(self.name, plant, names,
                                                       required=False)
        if tuned is None:
            tuned = self.tune([plant], seed=opts.seed)
        extra = tuple(self.overridable(plant)) if self.overridable is not None else ()
        return apply_overrides(Tuning({**self.fixed, **tuned.gains}, tuned.steps,
                                      tuned.overrides, tuned.summary, tuned.record,
                                      tuned.schedule, self.units(plant)), overrides, extra)

    # ------------------------------------------------------------------ the design
    def at(self, plant: Plant, gains: Mapping[str, float], tuning: Tuning | None = None
           ) -> Design:
        """The Design at ``plant`` with ``gains`` (no tuning)."""
        tuning = tuning if tuning is not None else Tuning(dict(gains), summary="gains given",
                                                          units=self.units(plant))
        method = tuning.method
        d = Design(name=self.name, title=self.title, plant=plant,
                   architecture=self.architecture(plant, dict(gains)), method=method,
                   requirements=self.requirements(plant),
                   demonstrations=self.demonstrations(plant), root_locus=self.root_locus,
                   extra_figures=self.extra_figures, tuning=tuning, kind=self.kind,
                   pilot_input=self.pilot_input)
        if self.notes is not None:
            notes, base = self.notes, d
            d = replace(d, notes=LazyNotes(lambda: notes(base)))  # read by the report only
        return d

    def design(self, aircraft: str | os.PathLike | Aircraft | None = None,
               condition: str | None = None,
               gains: Mapping[str, float] | None = None) -> Design:
        """The design at ``condition`` of ``aircraft`` (default: the built-in B-747), with the
        user's ``gains`` overrides (``--gain``)."""
        plant = self.plant(resolve_aircraft(aircraft), condition)
        tuned = self.gains_for(plant, gains)
        return self.at(plant, tuned.gains, tuned)


__all__ = ["DesignTemplate", "TuningOptions", "current_options", "tuning_options"]
