"""The :class:`Plant`: a named state-space model plus the flight condition it belongs to.

A plant is a python-control ``StateSpace`` (so every python-control function takes it) that
also knows where it came from: the :class:`~fcsdesign.aircraft.model.Aircraft` and
:class:`~fcsdesign.aircraft.model.Condition` (V, ρ, g, Mach, axes, the MIL-F-8785C class and
category), its axis and its origin (``"derivatives"``, ``"matrices"`` or ``"jsbsim"``). The
design, tuning and sweep layers take Plants, never (aircraft, condition, plant) triples.

python-control operations (feedback, interconnect, indexing) return plain ``StateSpace``
objects: the flight condition belongs to the airframe model, not to what is built from it.
"""

from __future__ import annotations

import control as ct

from fcsdesign.aircraft.model import Aircraft, Condition
from fcsdesign.errors import DesignError
from fcsdesign.plant.data import PlantData, plant_origin

ORIGINS = ("derivatives", "matrices", "jsbsim")


class Plant(ct.StateSpace):
    """A named ``control.StateSpace`` with ``aircraft``, ``condition``, ``axis`` and ``origin``.

    Build one with :func:`fcsdesign.longitudinal` or :func:`fcsdesign.lateral` (or wrap a
    system with :meth:`wrap`). SI units and radians; states are perturbations from trim.
    """

    aircraft: Aircraft | None  # None when built from a bare Condition
    condition: Condition
    axis: str
    origin: str

    def __init__(self, *args, aircraft: Aircraft | None, condition: Condition, axis: str,
                 origin: str, **kwargs) -> None:
        super().__init__(*args, **kwargs)
        if origin not in ORIGINS:
            raise DesignError(f"plant origin = {origin!r}; expected one of {ORIGINS}")
        self.aircraft = aircraft
        self.condition = condition
        self.axis = axis
        self.origin = origin

    @classmethod
    def wrap(cls, sys: ct.StateSpace, aircraft: Aircraft | None,
             condition: Condition | str | None, axis: str, origin: str | None = None) -> Plant:
        """``sys`` (same matrices and signal names) as a Plant of ``aircraft``/``condition``."""
        if isinstance(condition, Condition):
            cond = condition
        elif aircraft is not None:
            cond = aircraft.condition(condition)
        else:
            raise DesignError("Plant.wrap: no aircraft and no Condition; expected one of them")
        return cls(sys.A, sys.B, sys.C, sys.D, states=list(sys.state_labels),
                   inputs=list(sys.input_labels), outputs=list(sys.output_labels),
                   name=sys.name, aircraft=aircraft, condition=cond, axis=axis,
                   origin=origin or plant_origin(cond, axis))

    @classmethod
    def from_data(cls, d: PlantData) -> Plant:
        """The Plant of a builder's :class:`~fcsdesign.plant.data.PlantData`."""
        return cls(d.A, d.B, d.C, d.D, states=list(d.states), inputs=list(d.inputs),
                   outputs=list(d.outputs), name=d.name, aircraft=d.aircraft,
                   condition=d.condition, axis=d.name, origin=d.origin)

    # -------------------------------------------------------------- the flight condition
    @property
    def V(self) -> float:
        """True airspeed [m/s]."""
        return self.condition.V

    @property
    def U0(self) -> float:
        """Reference speed along the x axis of the equations [m/s]."""
        return self.condition.U0

    @property
    def rho(self) -> float:
        """Air density [kg/m³]."""
        return self.condition.rho

    @property
    def g(self) -> float:
        """Gravity [m/s²]."""
        return self.condition.g

    @property
    def altitude(self) -> float:
        """Altitude [m]."""
        return self.condition.altitude

    @property
    def mach(self) -> float | None:
        """Mach number given by the data file (None when it gives none)."""
        return self.condition.mach

    @property
    def dynamic_pressure(self) -> float:
        """½ ρ V² [Pa]."""
        return self.condition.dynamic_pressure

    @property
    def axes(self) -> str:
        """``"stability"`` or ``"body"``: the axes of the equations."""
        return self.condition.axes

    @property
    def mil_class(self) -> str:
        """MIL-F-8785C airplane class of the aircraft file (§1.3)."""
        return self._aircraft("the airplane class").mil_class

    @property
    def category(self) -> str:
        """MIL-F-8785C flight-phase category of the aircraft file (§1.5)."""
        return self._aircraft("the flight-phase category").category

    @property
    def where(self) -> str:
        """``"<file or aircraft name>, condition '<name>'"``: where errors point to."""
        src = (self.aircraft.path or self.aircraft.name) if self.aircraft else "condition"
        return f"{src}, condition {self.condition.name!r}"

    def _aircraft(self, what: str) -> Aircraft:
        if self.aircraft is None:
            raise DesignError(f"plant of condition {self.condition.name!r} was built from a "
                              f"bare Condition; {what} needs the Aircraft (build the plant "
                              "from the aircraft)")
        return self.aircraft

    def describe(self) -> str:
        """One line: aircraft, condition, axis, origin and the reference flight."""
        name = self.aircraft.name if self.aircraft else "aircraft"
        return (f"{name}, condition {self.condition.name}: {self.axis} plant "
                f"from {self.origin} (V = {self.V:.4g} m/s, h = {self.altitude:.4g} m, "
                f"{self.axes} axes)")


