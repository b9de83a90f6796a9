"""A plant's matrices and signal names before they become a python-control system.

:class:`PlantData` is what the plant builders assemble (:mod:`fcsdesign.plant._common`) and
:meth:`fcsdesign.plant.model.Plant.from_data` wraps; a light command that reads only the
matrices (``fcsdesign modes``) takes it without importing python-control.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from fcsdesign.aircraft.model import Aircraft, Condition


@dataclass(frozen=True, eq=False)
class PlantData:
    """A plant's matrices and signal names with its condition, before it becomes a
    python-control system (:meth:`fcsdesign.plant.model.Plant.from_data`)."""

    A: np.ndarray
    B: np.ndarray
    C: np.ndarray
    D: np.ndarray
    states: tuple[str, ...]
    inputs: tuple[str, ...]
    outputs: tuple[str, ...]
    name: str
    aircraft: Aircraft | None
    condition: Condition

    @property
    def state_labels(self) -> list[str]:
        return list(self.states)

    @property
    def origin(self) -> str:
        return plant_origin(self.condition, self.name)


def plant_origin(cond: Condition, axis: str) -> str:
    """How the condition's ``axis`` data were given: derivatives, matrices or a JSBSim export."""
    published = cond.longitudinal_plant if axis == "longitudinal" else cond.lateral_plant
    if published is None:
        return "derivatives"
    return "jsbsim" if cond.provenance.get("jsbsim_model") else "matrices"
