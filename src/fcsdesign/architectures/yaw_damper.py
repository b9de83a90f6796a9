"""Yaw damper with washout (Etkin & Reid 1996 §8.8; UC3M Advanced Flight Mechanics notes).

    delta_r_pilot ─(+)─ delta_r_cmd ─ rudder actuator ─ delta_r ─ airframe ─┬─ r
                (+)│                                                      │
                   └─ K_r ── r_wo ── washout s/(s + 1/τw) ── r_meas ── sensor ─┘

δr_cmd = δr_pilot + K_r·w(s)·r. The washout passes the Dutch-roll yaw rate and removes the
steady yaw rate of a turn, which a pure r → δr damper would oppose (turn coordination, Etkin &
Reid 1996 eqs. 7.8.12-13; UC3M notes, 'Why yaw damper?'). **Sign:** rudder trailing edge left
is positive and N_δr < 0, so r/δr < 0 (high-frequency gain) and the damper closes with K_r > 0
on δr = +K_r r_wo: *positive* feedback in the usual u = −K y convention (K = −K_r on r/δr).
:func:`damper_sign` derives the sign from the plant. Loop breaks: the rudder command
``delta_r_cmd`` and the yaw-rate measurement ``r_meas``.

The gains are tuned in :mod:`fcsdesign.tuning.yaw_damper` (root locus of K_r for each τw,
judged by the MIL-F-8785C compliance engine).
"""

from __future__ import annotations

import control as ct
import numpy as np

import fcsdesign.blocks as blocks
from fcsdesign.architectures.base import Architecture, LoopBreak
from fcsdesign.errors import DesignError, finite


def damper_sign(plant: ct.StateSpace) -> int:
    """+1 when r/δr has a negative high-frequency gain (N_δr < 0, a conventional rudder), so
    the damper closes on δr = +K_r r_wo with K_r > 0; −1 otherwise."""
    try:
        i = list(plant.output_labels).index("r")
        j = list(plant.input_labels).index("delta_r")
    except ValueError:
        raise DesignError(f"yaw damper: plant outputs {list(plant.output_labels)} and inputs "
                          f"{list(plant.input_labels)}; expected output 'r' and input "
                          "'delta_r'") from None
    hf = float((np.asarray(plant.C) @ np.asarray(plant.B))[i, j])
    if hf == 0.0:
        raise DesignError("yaw damper: r/delta_r has zero high-frequency gain (N_dr = 0?); "
                          "expected a rudder that yaws the airplane")
    return 1 if hf < 0 else -1


def yaw_damper(plant: ct.StateSpace, k_r: float, tau_w: float | None = 3.0, *,
               actuator_tau: float | None = 0.1, sensor_tau: float = 0.0,
               name: str = "yaw_damper") -> Architecture:
    """Yaw damper around a lateral ``plant`` (inputs delta_a, delta_r; output r).

    ``k_r`` [rad per rad/s] multiplies the washed-out yaw rate: δr_cmd = δr_pilot + k_r r_wo
    (k_r > 0 damps a conventional airplane, see :func:`damper_sign`). ``tau_w`` [s] is the
    washout time constant (None: no washout, a pure r → δr damper); ``actuator_tau`` the
    rudder servo lag (None: perfect). External inputs ``delta_a`` and ``delta_r_pilot``;
    outputs beta, p, r, phi, ay, delta_r, delta_r_cmd, r_wo.
    """
    k_r = finite(k_r, "k_r")
    parts = [
        plant,
        blocks.sensor(sensor_tau, inputs="r", outputs="r_meas", name="yaw_rate_sensor"),
        (blocks.washout(tau_w, inputs="r_meas", outputs="r_wo", name="washout") if tau_w
         is not None else blocks.gain(1.0, inputs="r_meas", outputs="r_wo", name="washout")),
        blocks.gain(k_r, inputs="r_wo", outputs="delta_r_yd", name="K_r"),
        ct.summing_junction(inputs=["delta_r_pilot", "delta_r_yd"], output="delta_r_cmd",
                            name="rudder_sum"),
        (blocks.actuator_first_order(actuator_tau, inputs="delta_r_cmd", outputs="delta_r",
                                     name="rudder_actuator") if actuator_tau else
         blocks.gain(1.0, inputs="delta_r_cmd", outputs="delta_r", name="rudder_actuator")),
    ]
    gains = {"k_r": k_r}
    if tau_w is not None:
        gains["tau_w"] = float(tau_w)
    outputs = [o for o in ("beta", "p", "r", "phi", "ay", "psi") if o in plant.output_labels]
    sign = "positive" if damper_sign(plant) * (1 if k_r >= 0 else -1) > 0 else "negative"
    wo = f"washout tau_w = {tau_w:g} s" if tau_w is not None else "no washout"
    return Architecture(
        name=name, blocks=tuple(parts), inputs=("delta_a", "delta_r_pilot"),
        outputs=tuple(outputs + ["delta_r", "delta_r_cmd", "r_wo"]),
        loop_breaks=(LoopBreak("delta_r_cmd", "rudder actuator command"),
                     LoopBreak("r_meas", "yaw-rate measurement")),
        gains=gains,
        description=(f"r → {wo} → K_r → rudder actuator; delta_r = +K_r r_wo, {sign} feedback "
                     "in the u = -K y convention (r/delta_r < 0 on a conventional airplane)"))
