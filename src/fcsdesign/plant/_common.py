"""Shared plumbing of the plant builders: condition lookup and named StateSpace assembly."""

from __future__ import annotations

import numpy as np

from fcsdesign.aircraft.model import Aircraft, Condition
from fcsdesign.errors import DesignError
from fcsdesign.plant.model import Plant, plant_origin


def resolve(aircraft: Aircraft | Condition, condition: str | None, axis: str) -> Condition:
    """The condition to build from, checking that it has data for ``axis``."""
    cond = aircraft if isinstance(aircraft, Condition) else aircraft.condition(condition)
    if not cond.has(axis):
        name = aircraft.name if isinstance(aircraft, Aircraft) else cond.name
        raise DesignError(f"{name}, condition {cond.name!r}: no {axis} data in the file")
    return cond


def named_plant(A, B, C, D, states, inputs, outputs, name: str,
                aircraft: Aircraft | Condition, cond: Condition) -> Plant:
    """A :class:`~fcsdesign.plant.model.Plant` with named states, inputs and outputs; ``name``
    is also its axis."""
    A, B, C, D = (np.atleast_2d(np.asarray(M, float)) for M in (A, B, C, D))
    for label, M in (("A", A), ("B", B), ("C", C), ("D", D)):
        if not np.all(np.isfinite(M)):
            raise DesignError(f"{name} plant: {label} has non-finite entries (NaN or inf); "
                              "expected finite derivatives")
    return Plant(A, B, C, D, states=list(states), inputs=list(inputs), outputs=list(outputs),
                 name=name, aircraft=aircraft if isinstance(aircraft, Aircraft) else None,
                 condition=cond, axis=name, origin=plant_origin(cond, name))


def select_inputs(B: np.ndarray, have: tuple[str, ...], want: tuple[str, ...]):
    """Columns of ``B`` for the inputs in ``want`` that the data has (in ``want`` order)."""
    names = [u for u in want if u in have]
    cols = [have.index(u) for u in names]
    return B[:, cols] if cols else np.zeros((B.shape[0], 0)), names
