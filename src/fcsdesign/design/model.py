"""What a design script returns: a :class:`Design` — plant, architecture, gains, method,
requirements and the demonstration manoeuvres it is judged on.

The requirements are objects implementing :class:`fcsdesign.requirements.Requirement`
(``checks(design, closed_loop)``); the shipped ones are in :mod:`fcsdesign.design.specs`.
"""

from __future__ import annotations

from collections.abc import Callable, Iterator, Mapping, Sequence
from dataclasses import dataclass, field
from typing import Any

import control as ct
import numpy as np

from fcsdesign.aircraft.model import Aircraft, Condition
from fcsdesign.architectures.base import Architecture
from fcsdesign.conventions import airframe_axis
from fcsdesign.errors import DesignError
from fcsdesign.plant.model import Plant

#: What a design is (MIL-F-8785C §3.1.12, MIL-F-9490D §1.2): a stability augmentation system
#: and a control augmentation system are judged on the pilot's input with the flying-qualities
#: Levels; an autopilot mode holds a reference and is judged by autopilot criteria.
KINDS = ("SAS", "CAS", "autopilot")


class LazyNotes(Sequence[str]):
    """A design's notes computed when first read. A script's ``notes(design)`` may build and
    tune a comparison design (the LQR's classical counterpart): the report reads the notes,
    ``fcsdesign check`` does not, so the gate does not pay for them."""

    def __init__(self, make: Callable[[], Sequence[str]]) -> None:
        self._make = make
        self._notes: tuple[str, ...] | None = None

    def _get(self) -> tuple[str, ...]:
        if self._notes is None:
            self._notes = tuple(self._make())
        return self._notes

    def __getitem__(self, i):  # type: ignore[override]
        return self._get()[i]

    def __len__(self) -> int:
        return len(self._get())

    def __iter__(self) -> Iterator[str]:
        return iter(self._get())

    def __eq__(self, other: object) -> bool:
        return tuple(self) == tuple(other) if isinstance(other, Sequence) else NotImplemented

    __hash__ = None  # type: ignore[assignment]

    def __repr__(self) -> str:
        return repr(self._get())

    def __reduce__(self):  # pickled (to a worker process) as the notes themselves
        return (tuple, (self._get(),))


@dataclass(frozen=True)
class Demonstration:
    """A manoeuvre run on the closed loop: a step of ``input`` (amplitude in SI units), or
    an initial condition ``x0`` (state name → value) with zero input.

    ``samples``: the number of uniform samples over 0..``duration`` (None: enough for the
    fastest pole of the channel, :func:`fcsdesign.analysis.time.step`).
    """

    name: str
    input: str
    outputs: tuple[str, ...]
    amplitude: float = 1.0
    duration: float = 60.0
    x0: Mapping[str, float] = field(default_factory=dict)
    description: str = ""
    samples: int | None = None

    @property
    def times(self) -> Any:
        """What the time-response functions take as ``T``: the duration or the samples."""
        if self.samples is None:
            return self.duration
        return np.linspace(0.0, self.duration, self.samples)


@dataclass(frozen=True, kw_only=True)
class Design:
    """One controller design on one flight condition (keyword arguments only).

    ``plant`` is a :class:`~fcsdesign.plant.model.Plant` (it carries the aircraft and the
    condition); a plain ``StateSpace`` is accepted together with ``aircraft`` and
    ``condition``. An ``aircraft``/``condition`` given explicitly that differ (by name) from
    the plant's label the plant with them. ``tuning`` is the record of how the gains were found (a
    :class:`fcsdesign.tuning.Tuning`), when they were tuned.
    """

    name: str
    title: str
    plant: Plant
    architecture: Architecture
    method: str
    requirements: tuple[Any, ...]
    demonstrations: tuple[Demonstration, ...] = ()
    root_locus: tuple[str, str] | None = None  # (loop-break signal, gain name) to plot
    notes: tuple[str, ...] = ()
    #: design-specific figures: called with the DesignResult, returns DesignFigure objects
    extra_figures: Callable[[Any], Any] | None = None
    tuning: Any = None
    kind: str = "SAS"
    pilot_input: str | None = None
    aircraft: Aircraft | None = None  # default: the plant's
    condition: str | None = None  # the condition's name; default: the plant's

    def __post_init__(self) -> None:
        p = self.plant
        if not isinstance(p, Plant):
            if not isinstance(p, ct.StateSpace) or self.aircraft is None:
                raise DesignError(f"design {self.name!r}: plant {type(p).__name__}; expected "
                                  "a fcsdesign Plant (fcsdesign.longitudinal/lateral), or a "
                                  "StateSpace with aircraft= and condition=")
            p = Plant.wrap(p, self.aircraft, self.condition,
                           airframe_axis(p) or "other")
            object.__setattr__(self, "plant", p)
        relabel = (self.aircraft is not None and (p.aircraft is None or
                                                  self.aircraft.name != p.aircraft.name)) or (
            self.condition is not None and self.condition != p.condition.name)
        if relabel:  # the aircraft/condition given explicitly name the plant's flight condition
            ac = self.aircraft if self.aircraft is not None else p.aircraft
            if ac is None:
                raise DesignError(f"design {self.name!r}: condition {self.condition!r} given "
                                  "without the aircraft; expected aircraft= as well")
            p = Plant.wrap(p, ac, self.condition or p.condition.name, p.axis)
            object.__setattr__(self, "plant", p)
        if self.kind not in KINDS:
            raise DesignError(f"design {self.name!r}: kind = {self.kind!r}; expected one of "
                              f"{KINDS}")
        object.__setattr__(self, "aircraft", self.aircraft or p.aircraft)
        object.__setattr__(self, "condition", p.condition.name)
        object.__setattr__(self, "requirements", tuple(self.requirements))
        object.__setattr__(self, "demonstrations", tuple(self.demonstrations))
        if not isinstance(self.notes, LazyNotes):
            object.__setattr__(self, "notes", tuple(self.notes))

    @property
    def gains(self) -> Mapping[str, float]:
        """The architecture's gains."""
        return self.architecture.gains

    @property
    def flight_condition(self) -> Condition:
        """The :class:`~fcsdesign.aircraft.model.Condition` the design is for."""
        return self.plant.condition

    @property
    def mil_class(self) -> str:
        """MIL-F-8785C class from the aircraft file."""
        return self.aircraft.mil_class

    @property
    def category(self) -> str:
        """Flight-phase category from the aircraft file."""
        return self.aircraft.category
