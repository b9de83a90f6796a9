"""Altitude hold: the UC3M notes' elevator-plus-throttle structure, and the classical cascade.

**Lecture-notes structure** (UC3M Advanced Flight Mechanics lecture notes, 'Altitude
Controller' section, after Etkin & Reid 1996, ch. 8), plant states [Δu, w, q, θ, Δh]
(``fcsdesign.longitudinal(..., altitude=True)``)::

    h_cmd ─ F_c ─(+)─ e_h ─ k ─(+)─ e_theta ─ J_e(s) ─ delta_e_cmd ─ actuator ─ delta_e ─┐
                (−)│         (−)│                                                airframe ─ θ, h, u
                   h_meas      theta_meas                                        │
    u_cmd ─(+)─ e_u ─ C_p(s) ─ delta_t_cmd ─ J_p(s) ─ delta_t ────────────────────┘
          (−)│
             u_meas

    J_e(s) = (a0/s + a1 + a2 s)/(1 + τ_e s),   C_p(s) = b0/s + b1 + b2 s,   J_p(s) = 1/(1 + τ_p s),
    F_c(s) = 1/(1 + τ_c s) (a command prefilter; 1 in the notes).

With zero commands the elevator law is the notes' eq. (15), δe = −J_e(s)(θ + k Δh), and the
throttle law its eq. (16), δp = −C_p(s) Δu (commands added as references). Elevator trailing
edge down is positive, so a0, a1, a2 are negative (as the pitch-attitude gains); k > 0 [rad/m]
pitches the nose up below the commanded height; b0, b1, b2 > 0. C_p's derivative is realised
with a filter, b2 s/(τ_f s + 1).

**Classical cascade** (Stevens, Lewis & Johnson 2016, ch. 4, longitudinal autopilots): altitude
error → K_h(s) = k_h + k_hi/s → θ_cmd → the pitch-attitude hold of
:mod:`fcsdesign.architectures.pitch_attitude` → elevator, plus the autothrottle of
:mod:`fcsdesign.architectures.speed_hold` on the throttle.
"""

from __future__ import annotations

from collections.abc import Mapping

import control as ct

import fcsdesign.blocks as blocks
from fcsdesign.architectures.base import Architecture, LoopBreak
from fcsdesign.architectures.pitch_attitude import pitch_attitude
from fcsdesign.errors import DesignError

__all__ = ["altitude_hold", "altitude_hold_cascade", "elevator_compensator"]


def _check_plant(plant: ct.StateSpace, what: str) -> None:
    need_in, need_out = ("delta_e", "delta_t"), ("u", "theta", "h")
    missing = [s for s in need_in if s not in plant.input_labels]
    missing += [s for s in need_out if s not in plant.output_labels]
    if missing:
        raise DesignError(f"{what}: the plant lacks signals {missing}; expected "
                          "fcsdesign.longitudinal(aircraft, altitude=True) (inputs delta_e, "
                          f"delta_t; outputs u, theta, h); got inputs {plant.input_labels}, "
                          f"outputs {plant.output_labels}")


def elevator_compensator(a0: float, a1: float, a2: float, tau_e: float, *,
                         inputs: str = "e_theta", outputs: str = "delta_e_cmd",
                         name: str = "J_e") -> ct.StateSpace:
    """J_e(s) = (a0/s + a1 + a2 s)/(1 + τ_e s) = (a2 s² + a1 s + a0)/(s (τ_e s + 1)).

    Proper for τ_e > 0 (the lag makes the derivative realisable). a0 = 0 drops the integrator.
    """
    for v, what in ((a0, "a0"), (a1, "a1"), (a2, "a2")):
        if not isinstance(v, int | float) or v != v:
            raise DesignError(f"J_e {what} = {v!r}; expected a finite number")
    if not tau_e > 0:
        raise DesignError(f"J_e tau_e = {tau_e!r}; expected a lag time constant > 0 s "
                          "(J_e = (a0/s + a1 + a2 s)/(1 + tau_e s))")
    if a0 == 0 and a1 == 0 and a2 == 0:
        return blocks.gain(0.0, inputs=inputs, outputs=outputs, name=name)
    if a0 == 0:  # cancel the common s: (a2 s + a1)/(τ_e s + 1)
        g = ct.tf([a2, a1], [tau_e, 1.0])
    else:
        g = ct.tf([a2, a1, a0], [tau_e, 1.0, 0.0])
    return ct.ss(g, inputs=[inputs], outputs=[outputs], name=name)


def altitude_hold(plant: ct.StateSpace, a0: float, a1: float, a2: float, k: float,
                  b0: float = 0.0, b1: float = 0.0, b2: float = 0.0, *, tau_e: float = 0.1,
                  tau_p: float = 2.0, tau_f: float = 0.1, tau_c: float = 0.0,
                  actuator_tau: float | None = None) -> Architecture:
    """The UC3M notes' altitude hold on ``plant`` = ``fcsdesign.longitudinal(ac, altitude=True)``.

    Gains: ``a0`` [1/s], ``a1`` [-], ``a2`` [s] (rad of elevator per rad of error), ``k``
    [rad/m], ``b0`` [1/(m)], ``b1`` [1/(m/s)], ``b2`` [s/(m/s)] (throttle per speed error);
    ``tau_e``, ``tau_p`` [s] as in the notes; ``actuator_tau`` None is the notes' direct
    elevator (J_e's lag plays the actuator). External inputs ``h_cmd`` [m] and ``u_cmd``
    [m/s]; loop breaks at both actuator commands and the three measurements.

    ``tau_c`` [s] > 0 passes the height command through a first-order prefilter
    1/(τ_c s + 1) before the height error (not in the notes; 0, the default, is the notes'
    law). The prefilter is outside every loop, so the margins and closed-loop poles do not
    change, but a step command no longer kicks the elevator through J_e's derivative nor
    overshoots as much (a two-degree-of-freedom structure, Åström & Murray 2008, *Feedback
    Systems*, on feedforward design).
    """
    _check_plant(plant, "altitude hold")
    if not tau_p > 0:
        raise DesignError(f"altitude hold tau_p = {tau_p!r}; expected an engine lag > 0 s")
    act = (blocks.actuator_first_order(actuator_tau, inputs="delta_e_cmd", outputs="delta_e",
                                       name="elevator_actuator") if actuator_tau else
           blocks.gain(1.0, inputs="delta_e_cmd", outputs="delta_e", name="elevator_actuator"))
    parts = [
        plant,
        blocks.sensor(0.0, inputs="h", outputs="h_meas", name="altimeter"),
        blocks.sensor(0.0, inputs="theta", outputs="theta_meas", name="vertical_gyro"),
        blocks.sensor(0.0, inputs="u", outputs="u_meas", name="airspeed_sensor"),
        ct.summing_junction(inputs=["h_ref" if tau_c else "h_cmd", "-h_meas"], output="e_h",
                            name="height_error"),
        blocks.gain(k, inputs="e_h", outputs="theta_h", name="k"),
        ct.summing_junction(inputs=["theta_h", "-theta_meas"], output="e_theta",
                            name="elevator_error"),
        elevator_compensator(a0, a1, a2, tau_e),
        act,
        ct.summing_junction(inputs=["u_cmd", "-u_meas"], output="e_u", name="speed_error"),
        blocks.pid(b1, b0, b2, tau_f if b2 else None, inputs="e_u", outputs="delta_t_cmd",
                   name="C_p"),
        blocks.lag(tau_p, inputs="delta_t_cmd", outputs="delta_t", name="J_p"),
    ]
    if tau_c:  # the command prefilter F_c; none in the notes' law
        parts.append(blocks.lag(tau_c, inputs="h_cmd", outputs="h_ref", name="command_filter"))
    breaks = (LoopBreak("delta_e_cmd", "elevator command"),
              LoopBreak("delta_t_cmd", "throttle command (engine input)"),
              LoopBreak("h_meas", "altitude measurement"),
              LoopBreak("theta_meas", "pitch-attitude measurement"),
              LoopBreak("u_meas", "airspeed measurement"))
    outputs = [o for o in ("h", "u", "theta", "gamma", "alpha", "nz")
               if o in plant.output_labels]
    return Architecture(
        name="altitude_hold", blocks=tuple(parts), inputs=("h_cmd", "u_cmd"),
        outputs=(*outputs, "delta_e", "delta_t"), loop_breaks=breaks,
        gains={"a0": a0, "a1": a1, "a2": a2, "k": k, "b0": b0, "b1": b1, "b2": b2,
               "tau_e": tau_e, "tau_p": tau_p, **({"tau_c": tau_c} if tau_c else {})},
        description="δe = J_e(s)(k(h_cmd − h) − θ), δp = J_p C_p(s)(u_cmd − u) (UC3M notes)")


def altitude_hold_cascade(plant: ct.StateSpace, k_h: float, k_hi: float = 0.0, *,
                          pitch_gains: Mapping[str, float], k_u: float = 0.0,
                          k_ui: float = 0.0, engine_tau: float = 2.0,
                          actuator_tau: float | None = 0.05) -> Architecture:
    """Classical cascade: θ_cmd = (k_h + k_hi/s)(h_cmd − h) into a pitch-attitude hold.

    ``pitch_gains``: ``k_p``, ``k_i``, ``k_d``, ``k_q``, ``tau_f`` of
    :func:`~fcsdesign.architectures.pitch_attitude.pitch_attitude`. ``k_u``, ``k_ui`` close an
    autothrottle (PI on u_cmd − u, engine lag ``engine_tau``); both 0 leave the throttle
    fixed (no ``u_cmd`` input). ``k_h`` [rad/m] > 0.
    """
    _check_plant(plant, "altitude hold (cascade)")
    pg = dict(pitch_gains)
    unknown = set(pg) - {"k_p", "k_i", "k_d", "k_q", "tau_f"}
    if unknown:
        raise DesignError(f"altitude hold pitch_gains {sorted(unknown)}; expected k_p, k_i, "
                          "k_d, k_q, tau_f")
    inner = pitch_attitude(plant, pg.get("k_p", 0.0), pg.get("k_i", 0.0), pg.get("k_d", 0.0),
                           tau_f=pg.get("tau_f", 0.02), k_q=pg.get("k_q", 0.0),
                           actuator_tau=actuator_tau)
    parts = list(inner.blocks) + [
        blocks.sensor(0.0, inputs="h", outputs="h_meas", name="altimeter"),
        ct.summing_junction(inputs=["h_cmd", "-h_meas"], output="e_h", name="height_error"),
        blocks.pid(k_h, k_hi, inputs="e_h", outputs="theta_cmd", name="K_h"),
    ]
    breaks = list(inner.loop_breaks) + [LoopBreak("h_meas", "altitude measurement")]
    gains = {"k_h": k_h, "k_hi": k_hi, **{f"theta_{n}": v for n, v in inner.gains.items()}}
    inputs: tuple[str, ...] = ("h_cmd",)
    if k_u or k_ui:
        parts += [
            blocks.sensor(0.0, inputs="u", outputs="u_meas", name="airspeed_sensor"),
            ct.summing_junction(inputs=["u_cmd", "-u_meas"], output="e_u", name="speed_error"),
            blocks.pid(k_u, k_ui, inputs="e_u", outputs="delta_t_cmd", name="C_t"),
            blocks.lag(engine_tau, inputs="delta_t_cmd", outputs="delta_t", name="engine"),
        ]
        breaks += [LoopBreak("delta_t_cmd", "throttle command (engine input)"),
                   LoopBreak("u_meas", "airspeed measurement")]
        gains.update({"k_u": k_u, "k_ui": k_ui})
        inputs = ("h_cmd", "u_cmd")
    outputs = [o for o in ("h", "u", "theta", "gamma", "alpha", "nz")
               if o in plant.output_labels]
    outputs += ["delta_e"] + (["delta_t"] if (k_u or k_ui) else [])
    return Architecture(
        name="altitude_hold_cascade", blocks=tuple(parts), inputs=inputs,
        outputs=tuple(outputs), loop_breaks=tuple(breaks), gains=gains,
        description="h error → PI → θ_cmd → pitch-attitude hold; autothrottle on u")
