"""Speed hold: autothrottle, and the elevator speed controller of Etkin & Reid (1996) Fig. 8.8.

(a) **Autothrottle** (Etkin & Reid 1996, ch. 8; Stevens, Lewis & Johnson 2016, ch. 4)::

    u_cmd ─(+)─ e_u ─ C_t(s) ─ delta_t_cmd ─ engine 1/(τ_e s + 1) ─ delta_t ─ airframe ─┬─ u
          (−)│                                                                         │
             └────────────── u_meas ── sensor ──────────────────────────────────────────┘

  C_t(s) = k_i/s + k_p (throttle per m/s). A stick-fixed airplane's steady speed is set by its
  elevator (thrust changes the climb angle; u/δt has a zero near the origin), so the
  autothrottle is normally flown with an attitude hold on the elevator: ``pitch_gains`` adds
  the pitch-attitude hold of :mod:`fcsdesign.architectures.pitch_attitude` (θ_cmd = 0 held).

(b) **Elevator speed controller** of the UC3M Advanced Flight Mechanics lecture notes
  (Sanjurjo Rivo et al.), 'Speed controller' section (after Etkin & Reid 1996, ch. 8, Fig. 8.8):
  the two-input plant G(s) = [[G_uδe, G_uδp], [G_γδe, G_γδp]] with the speed fed
  back to the elevator, δe = −J(s) Δu, J(s) = k1 + k2 s, and the throttle δp the input. The
  closed loop is (the notes' eqs. 1-2)

      Ĝ_uδp = G_uδp / (1 + G_uδe J),     Ĝ_γδp = G_γδp − G_γδe J Ĝ_uδp.

  The pure derivative is realised with a filter, J(s) = k1 + k2 s/(τ_f s + 1); the
  interconnection reproduces the formulas exactly for that J. Positive δe (trailing edge down)
  pitches the nose down and speeds the airplane up, so k1 > 0 opposes a speed loss.
"""

from __future__ import annotations

from collections.abc import Mapping

import control as ct

import fcsdesign.blocks as blocks
from fcsdesign.architectures.base import Architecture, LoopBreak
from fcsdesign.architectures.pitch_attitude import pitch_attitude
from fcsdesign.errors import DesignError

__all__ = ["autothrottle", "elevator_speed"]


def _check_plant(plant: ct.StateSpace, inputs: tuple[str, ...], outputs: tuple[str, ...],
                 what: str) -> None:
    missing = [s for s in inputs if s not in plant.input_labels]
    missing += [s for s in outputs if s not in plant.output_labels]
    if missing:
        raise DesignError(f"{what}: the plant lacks signals {missing}; expected a longitudinal "
                          f"plant with inputs {list(inputs)} and outputs {list(outputs)} "
                          f"(got inputs {plant.input_labels}, outputs {plant.output_labels})")


def autothrottle(plant: ct.StateSpace, k_p: float, k_i: float = 0.0, *,
                 engine_tau: float = 1.0, sensor_tau: float = 0.0,
                 pitch_gains: Mapping[str, float] | None = None,
                 actuator_tau: float | None = 0.05) -> Architecture:
    """Autothrottle around a longitudinal ``plant`` (inputs delta_e, delta_t; output u).

    ``k_p`` [1/(m/s)] and ``k_i`` [1/m] map the speed error to the throttle command (fraction
    of full thrust). ``engine_tau`` [s] is the engine lag 1/(τ_e s + 1). ``pitch_gains``
    (``k_p``, ``k_i``, ``k_d``, ``k_q``, as in :func:`pitch_attitude`) adds an attitude hold on
    the elevator with θ_cmd an external input (0 by default); None leaves the elevator fixed.
    External input ``u_cmd`` [m/s] (+ ``theta_cmd`` with the attitude hold); loop breaks
    ``delta_t_cmd`` and ``u_meas`` (+ those of the attitude hold).
    """
    _check_plant(plant, ("delta_e", "delta_t"), ("u",), "autothrottle")
    if engine_tau <= 0:
        raise DesignError(f"autothrottle engine_tau = {engine_tau!r}; expected a time "
                          "constant > 0 s")
    throttle = [
        ct.summing_junction(inputs=["u_cmd", "-u_meas"], output="e_u", name="speed_error"),
        blocks.pid(k_p, k_i, inputs="e_u", outputs="delta_t_cmd", name="C_t"),
        blocks.lag(engine_tau, inputs="delta_t_cmd", outputs="delta_t", name="engine"),
        blocks.sensor(sensor_tau, inputs="u", outputs="u_meas", name="speed_sensor"),
    ]
    breaks = [LoopBreak("delta_t_cmd", "throttle command (engine input)"),
              LoopBreak("u_meas", "airspeed measurement")]
    gains = {"k_u": k_p, "k_ui": k_i}
    inputs: tuple[str, ...] = ("u_cmd",)
    outputs = ["u", "gamma", "theta", "delta_t", "delta_t_cmd"]
    if pitch_gains is not None:
        pg = dict(pitch_gains)
        unknown = set(pg) - {"k_p", "k_i", "k_d", "k_q", "tau_f"}
        if unknown:
            raise DesignError(f"autothrottle pitch_gains {sorted(unknown)}; expected k_p, k_i, "
                              "k_d, k_q, tau_f")
        inner = pitch_attitude(plant, pg.get("k_p", 0.0), pg.get("k_i", 0.0),
                               pg.get("k_d", 0.0), tau_f=pg.get("tau_f", 0.02),
                               k_q=pg.get("k_q", 0.0), actuator_tau=actuator_tau)
        parts = list(inner.blocks) + throttle
        breaks = list(inner.loop_breaks) + breaks
        gains.update({f"theta_{k}": v for k, v in inner.gains.items()})
        inputs = ("u_cmd", "theta_cmd")
        outputs += ["delta_e"]
        description = "u_cmd → PI → engine lag → throttle, with a pitch-attitude hold"
    else:
        parts = [plant, *throttle]
        description = "u_cmd → PI → engine lag → throttle (elevator fixed)"
    outputs = [o for o in outputs if o in plant.output_labels or o.startswith("delta")]
    return Architecture(name="autothrottle", blocks=tuple(parts), inputs=inputs,
                        outputs=tuple(outputs), loop_breaks=tuple(breaks), gains=gains,
                        description=description)


def elevator_speed(plant: ct.StateSpace, k1: float, k2: float = 0.0, *, tau_f: float = 0.05,
                   actuator_tau: float | None = None) -> Architecture:
    """The UC3M notes' speed-to-elevator feedback δe = −J(s) Δu, J(s) = k1 + k2 s/(τ_f s + 1).

    ``k1`` [rad/(m/s)], ``k2`` [rad/(m/s²)]. The throttle ``delta_t`` (the notes' δp) is the
    external input; outputs u, gamma, theta, delta_e. ``actuator_tau`` None is the notes'
    perfect actuator. Loop breaks ``delta_e_cmd`` and ``u_meas``.
    """
    _check_plant(plant, ("delta_e", "delta_t"), ("u", "gamma"), "elevator speed controller")
    act = (blocks.actuator_first_order(actuator_tau, inputs="delta_e_cmd", outputs="delta_e",
                                       name="elevator_actuator") if actuator_tau else
           blocks.gain(1.0, inputs="delta_e_cmd", outputs="delta_e", name="elevator_actuator"))
    parts = [
        plant,
        blocks.sensor(0.0, inputs="u", outputs="u_meas", name="speed_sensor"),
        # δe_cmd = −J(s) u_meas: the sign is written here, J keeps the notes' k1, k2
        ct.summing_junction(inputs=["-u_meas"], output="e_u", name="speed_error"),
        blocks.pid(k1, 0.0, k2, tau_f if k2 else None, inputs="e_u", outputs="delta_e_cmd",
                   name="J"),
        act,
    ]
    outputs = [o for o in ("u", "gamma", "theta", "alpha") if o in plant.output_labels]
    return Architecture(
        name="elevator_speed", blocks=tuple(parts), inputs=("delta_t",),
        outputs=(*outputs, "delta_e"),
        loop_breaks=(LoopBreak("delta_e_cmd", "elevator command"),
                     LoopBreak("u_meas", "airspeed measurement")),
        gains={"k1": k1, "k2": k2},
        description="δe = −(k1 + k2 s) Δu, throttle δp the input (UC3M notes eqs. 1-4)")
