"""The ``coupled:`` block of a condition: a published 9-state small-perturbation model.

x = [u, v, w, p, q, r, φ, θ, ψ] in any printed order (all nine once), with fixed-wing inputs
δe, δa, δr, δt or rotorcraft inputs θ₀, θ₁c, θ₁s, θ_t (Padfield, *Helicopter Flight
Dynamics*, 2nd ed. 2007, ch. 4). Velocities in the file's units (ft/s for ``units: US``),
angles in rad, rates in rad/s. :func:`published_coupled` maps it onto the canonical order in SI.
"""

from __future__ import annotations

from typing import Literal

import numpy as np
from pydantic import BaseModel, ConfigDict, model_validator

from fcsdesign.aircraft.model import PublishedPlant
from fcsdesign.conventions import COUPLED_INPUTS, COUPLED_STATES
from fcsdesign.errors import DataError

_VELOCITIES = {"u", "v", "w"}


class CoupledMatricesIn(BaseModel):
    model_config = ConfigDict(extra="forbid", strict=True, frozen=True, allow_inf_nan=False)

    form: Literal["matrices"]
    axes: Literal["body", "stability"] = "body"
    states: list[Literal[COUPLED_STATES]]  # type: ignore[valid-type]
    inputs: list[Literal[COUPLED_INPUTS]] = []  # type: ignore[valid-type]
    A: list[list[float]]
    B: list[list[float]] = []
    source: str = ""
    derived: list[str] = []

    @model_validator(mode="after")
    def _shapes(self) -> CoupledMatricesIn:
        n, m = len(self.states), len(self.inputs)
        if sorted(self.states) != sorted(COUPLED_STATES):
            raise ValueError(f"each of {list(COUPLED_STATES)} once")
        if len(set(self.inputs)) != m:
            raise ValueError("inputs without repeats")
        if len(self.A) != n or any(len(row) != n for row in self.A):
            raise ValueError(f"A of shape {n}x{n} (one row and column per state)")
        if m and (len(self.B) != n or any(len(row) != m for row in self.B)):
            raise ValueError(f"B of shape {n}x{m} (one row per state, column per input)")
        if not m and self.B:
            raise ValueError("no B without inputs")
        return self


def published_coupled(path, key: str, blk: CoupledMatricesIn, L: float, *,
                      flip_aileron: bool = False) -> PublishedPlant:
    """The printed (A, B) reordered to :data:`COUPLED_STATES` and converted to SI
    (``flip_aileron``: the file's ``aileron_sign: etkin``, δa column negated)."""
    printed = tuple(blk.states)
    n = len(printed)
    A_p = np.asarray(blk.A, float)
    B_p = np.asarray(blk.B, float).reshape(n, len(blk.inputs))
    s = np.array([L if x in _VELOCITIES else 1.0 for x in printed])
    A_p = (s[:, None] * A_p) / s[None, :]
    B_p = s[:, None] * B_p
    order = [printed.index(x) for x in COUPLED_STATES]
    A = A_p[np.ix_(order, order)]
    inputs = tuple(u for u in COUPLED_INPUTS if u in blk.inputs)
    B = B_p[order][:, [list(blk.inputs).index(u) for u in inputs]] if inputs else B_p[order]
    if flip_aileron and "delta_a" in inputs:
        B = B.copy()
        B[:, inputs.index("delta_a")] *= -1.0
    if not (np.all(np.isfinite(A)) and np.all(np.isfinite(B))):
        raise DataError(path, f"{key}.A", "non-finite entries", "finite numbers")
    return PublishedPlant(axis="coupled", states=COUPLED_STATES, inputs=inputs, A=A, B=B,
                          printed_states=printed, source=blk.source)
