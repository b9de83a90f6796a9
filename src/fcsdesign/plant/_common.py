"""Shared plumbing of the plant builders: condition lookup and named StateSpace assembly.

The builders assemble a :class:`PlantData` (numpy matrices and signal names) and wrap it into
a :class:`~fcsdesign.plant.model.Plant`, a python-control ``StateSpace``; a light command that
reads only the matrices (``fcsdesign modes``) takes the PlantData and never imports
python-control (some 2 s of start-up, with the matplotlib it imports).
"""

from __future__ import annotations

from collections.abc import Callable
from typing import TYPE_CHECKING, Any

import numpy as np

from fcsdesign.aircraft.model import CONTROL_KEYS, Aircraft, Condition
from fcsdesign.errors import DataError, DesignError, FcsError, with_context
from fcsdesign.plant.data import PlantData

if TYPE_CHECKING:
    from fcsdesign.plant.model import Plant

_CONTROL_NAMES = {"delta_e": "elevator", "delta_t": "throttle", "delta_a": "aileron",
                  "delta_r": "rudder"}
_NONDIM = {"X": "CX", "Y": "CY", "Z": "CZ", "L": "Cl", "M": "Cm", "N": "Cn"}


def resolve(aircraft: Aircraft | Condition, condition: str | None, axis: str) -> Condition:
    """The condition to build from, checking that it has data for ``axis``."""
    cond = aircraft if isinstance(aircraft, Condition) else aircraft.condition(condition)
    if not cond.has(axis):
        raise DesignError(f"{cond.where}: no {axis} data in the file")
    return cond


def plant_data(A, B, C, D, states, inputs, outputs, name: str,
               aircraft: Aircraft | Condition, cond: Condition) -> PlantData:
    """A :class:`PlantData` with named states, inputs and outputs (finite matrices); ``name``
    is also its axis."""
    A, B, C, D = (np.atleast_2d(np.asarray(M, float)) for M in (A, B, C, D))
    for label, M in (("A", A), ("B", B), ("C", C), ("D", D)):
        if not np.all(np.isfinite(M)):
            raise DesignError(f"{name} plant: {label} has non-finite entries (NaN or inf); "
                              "expected finite derivatives")
    return PlantData(A, B, C, D, tuple(states), tuple(inputs), tuple(outputs), name,
                     aircraft if isinstance(aircraft, Aircraft) else None, cond)


def named_plant(*args: Any, **kwargs: Any) -> Plant:
    """A :class:`~fcsdesign.plant.model.Plant` (arguments of :func:`plant_data`)."""
    # start-up time: python-control is imported where a StateSpace is built (module docstring)
    from fcsdesign.plant.model import Plant

    return Plant.from_data(plant_data(*args, **kwargs))


def select_inputs(B: np.ndarray, have: tuple[str, ...], want: tuple[str, ...]):
    """Columns of ``B`` for the inputs in ``want`` that the data has (in ``want`` order)."""
    names = [u for u in want if u in have]
    cols = [have.index(u) for u in names]
    return B[:, cols] if cols else np.zeros((B.shape[0], 0)), names


def require_inputs(cond: Condition, axis: str, needed: tuple[str, ...] | list[str]) -> None:
    """A DataError naming the file, the condition and the derivative keys when the data give
    no derivatives (or no published column) for a control in ``needed``."""
    have = cond.inputs(axis)
    missing = [u for u in needed if u not in have]
    if not missing:
        return
    if cond.has(axis) and (cond.longitudinal_plant if axis == "longitudinal"
                           else cond.lateral_plant) is not None:
        what = f"no {', '.join(missing)} column in the published {axis} matrices"
        expected = f"inputs {list(needed)} in conditions.{cond.name}.{axis}.inputs"
    else:
        keys = [k for u in missing for k in CONTROL_KEYS[axis][u]]
        nondim = [_NONDIM[k[0]] + k[1:] for k in keys]
        names = ", ".join(_CONTROL_NAMES.get(u, u) for u in missing)
        what = f"no {names} derivatives ({'/'.join(keys)}) in the file"
        expected = (f"{', '.join(keys)} (nondimensional: {', '.join(nondim)}) in "
                    f"conditions.{cond.name}.{axis}: the design needs the input"
                    f"{'s' if len(missing) > 1 else ''} {', '.join(missing)}")
    raise DataError(cond.path or "<aircraft data>", f"conditions.{cond.name}.{axis}", what,
                    expected)


def checked(cond: Condition, build: Callable[[], Any]) -> Any:
    """``build()`` with its errors naming the file and condition (a singular set of equations
    of motion, e.g. m = Z_wdot, as a DesignError)."""
    try:
        return build()
    except FcsError as exc:
        raise with_context(exc, cond.where, cond.path) from None
    except (np.linalg.LinAlgError, ArithmeticError) as exc:
        raise DesignError(f"{cond.where}: the equations of motion cannot be solved "
                          f"({type(exc).__name__}: {exc}); expected a regular mass matrix "
                          "(m - Z_wdot != 0, I_x I_z != I_xz^2)") from None
