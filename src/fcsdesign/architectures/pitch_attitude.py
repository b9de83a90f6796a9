"""Pitch-attitude hold (Etkin & Reid 1996 §8.3, Fig. 8.5; UC3M Advanced Flight Mechanics notes).

    θ_cmd ─(+)─ e_theta ─ J(s) ─ u_pid ─(+)─ delta_e_cmd ─ actuator ─ delta_e ─ airframe ─┬─ θ
          (−)│                         (−)│                                              │
             └──── theta_meas ── sensor ─┼──────────────────────────────────────────────┘
                                         └─ K_q · q   (optional pitch-rate damper)

J(s) = k_i/s + k_p + k_d s/(τ_f s + 1) (the UC3M notes' k1/s + k2 + k3 s). Elevator trailing edge
down is positive and θ/δe < 0, so the gains are negative (the notes' K_p = −0.5, −2, −4 …);
the damper closes δe_cmd = u_pid − K_q q with K_q < 0 as well. Loop breaks: the actuator
command ``delta_e_cmd``, the attitude measurement ``theta_meas`` and, with the damper,
``q_fb``.
"""

from __future__ import annotations

import control as ct

import fcsdesign.blocks as blocks
from fcsdesign.architectures.base import Architecture, LoopBreak


def pitch_attitude(plant: ct.StateSpace, k_p: float, k_i: float = 0.0, k_d: float = 0.0, *,
                   tau_f: float = 0.02, k_q: float = 0.0, actuator_tau: float | None = 0.05,
                   sensor_tau: float = 0.0) -> Architecture:
    """Pitch-attitude hold around a longitudinal ``plant`` (inputs delta_e[, delta_t]).

    ``actuator_tau`` None gives a perfect actuator (the notes' assumption); ``k_q`` 0 omits the
    pitch-rate damper. External input ``theta_cmd`` [rad]; outputs theta, q, alpha, nz,
    delta_e and delta_e_cmd.
    """
    act = (blocks.actuator_first_order(actuator_tau, inputs="delta_e_cmd", outputs="delta_e",
                                       name="elevator_actuator") if actuator_tau else
           blocks.gain(1.0, inputs="delta_e_cmd", outputs="delta_e", name="elevator_actuator"))
    parts = [
        plant,
        ct.summing_junction(inputs=["theta_cmd", "-theta_meas"], output="e_theta",
                            name="theta_error"),
        blocks.pid(k_p, k_i, k_d, tau_f if k_d else None, inputs="e_theta", outputs="u_pid",
                   name="J"),
        blocks.sensor(sensor_tau, inputs="theta", outputs="theta_meas", name="theta_sensor"),
        act,
    ]
    breaks = [LoopBreak("delta_e_cmd", "elevator actuator command"),
              LoopBreak("theta_meas", "pitch-attitude measurement")]
    if k_q:
        parts += [blocks.gain(k_q, inputs="q", outputs="q_fb", name="pitch_damper"),
                  ct.summing_junction(inputs=["u_pid", "-q_fb"], output="delta_e_cmd",
                                      name="damper_sum")]
        breaks.append(LoopBreak("q_fb", "pitch-rate damper feedback"))
    else:
        parts.append(blocks.gain(1.0, inputs="u_pid", outputs="delta_e_cmd", name="damper_sum"))
    gains = {"k_p": k_p, "k_i": k_i, "k_d": k_d}
    if k_q:
        gains["k_q"] = k_q
    outputs = [o for o in ("theta", "q", "alpha", "nz", "u", "delta_e", "delta_e_cmd")
               if o in plant.output_labels or o.startswith("delta_e")]
    return Architecture(
        name="pitch_attitude", blocks=tuple(parts), inputs=("theta_cmd",),
        outputs=tuple(outputs), loop_breaks=tuple(breaks), gains=gains,
        description="θ_cmd → PID J(s) → elevator actuator → airframe, optional q damper")
