"""Nonlinear validation: a design's controller flown in closed loop around the JSBSim model.

The architecture is split (:mod:`.split`) into the plant, replaced by JSBSim, the actuators,
flown as rate- and position-limited lags (position limits the JSBSim surface travel unless
given, rate limits :data:`DEFAULT_RATE_LIMITS` unless given) and the controller, discretised at
JSBSim's step (:mod:`.flight`). Each demonstration is flown nonlinearly and linearly and the
two are compared (:mod:`.compare`). Demonstrations larger than :data:`MAX_AMPLITUDES` are
scaled down (small-perturbation validity) and the result says so. Needs the optional
``jsbsim`` extra: this package imports JSBSim only when a model is loaded.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from typing import Any

import numpy as np

from fcsdesign.errors import DesignError
from fcsdesign.jsbsim.driver import JSBSimPlant, set_initial
from fcsdesign.jsbsim.linearize import fcs_feedback_matrix, quiet_stdout, surface_gains
from fcsdesign.jsbsim.model import jsbsim_version, load_fdm
from fcsdesign.jsbsim.trim import TrimRequest, trim
from fcsdesign.units import DEG, FT, KT
from fcsdesign.validation.compare import ComparisonRow, DemoRun, NonlinearComparison, measure, show
from fcsdesign.validation.flight import fly_jsbsim, fly_linear
from fcsdesign.validation.split import Actuator, split_architecture

#: Assumed actuator rate limits [rad/s, throttle 1/s] when none are given: 40 deg/s for
#: the surfaces (a typical transport hydraulic actuator; the JSBSim 737 FCS itself has no
#: rate limit), a full throttle travel in 2 s.  Override with ``rate_limits=``.
DEFAULT_RATE_LIMITS = {"delta_e": 40 * DEG, "delta_a": 40 * DEG, "delta_r": 40 * DEG,
                       "delta_t": 0.5}

#: Largest demonstration amplitudes flown (SI); larger ones are scaled down to these so the
#: comparison stays in the small-perturbation range the linear plant is valid in.
MAX_AMPLITUDES = {"theta_cmd": 2 * DEG, "phi_cmd": 10 * DEG, "psi_cmd": 10 * DEG,
                  "h_cmd": 30.0, "u_cmd": 5.0, "V_cmd": 5.0, "beta_cmd": 2 * DEG,
                  "delta_e": 1 * DEG, "delta_a": 2 * DEG, "delta_r": 2 * DEG}


def nonlinear_validation(design: Any, duration: float | None = None, *,
                         rate_limits: Mapping[str, float] | None = None,
                         position_limits: Mapping[str, tuple[float, float]] | None = None,
                         max_amplitudes: Mapping[str, float] | None = None,
                         demonstrations: tuple[str, ...] | None = None) -> NonlinearComparison:
    """Fly ``design``'s demonstrations in JSBSim and linearly; compare (module docstring).

    ``design.aircraft`` must come from a JSBSim-generated file (``provenance.jsbsim_model``);
    the model is re-trimmed at the file's condition.  ``duration`` [s] overrides every
    demonstration's window; ``rate_limits`` [rad/s] and ``position_limits`` (absolute surface
    deflections [rad], throttle 0..1) override the defaults; ``demonstrations`` selects by
    name.
    """
    cond = design.aircraft.condition(design.condition)
    model = dict(cond.provenance).get("jsbsim_model")
    if not model:
        raise DesignError(f"nonlinear validation of {design.name!r}: aircraft "
                          f"{design.aircraft.name!r} condition {cond.name!r} has no "
                          "provenance.jsbsim_model; expected a file written by "
                          "`fcsdesign jsbsim-linearize`")
    if duration is not None and not (isinstance(duration, int | float) and duration > 0):
        raise DesignError(f"nonlinear validation: duration = {duration!r}; expected > 0 s")
    demos = [d for d in design.demonstrations
             if demonstrations is None or d.name in demonstrations]
    if not demos:
        raise DesignError(f"nonlinear validation of {design.name!r}: no demonstrations "
                          f"{'named ' + str(demonstrations) if demonstrations else ''}; the "
                          f"design has {[d.name for d in design.demonstrations]}")
    split = split_architecture(design.architecture)
    rates = {**DEFAULT_RATE_LIMITS, **(rate_limits or {})}
    caps = {**MAX_AMPLITUDES, **(max_amplitudes or {})}
    gamma_deg = float(dict(cond.trim).get("gamma_deg", 0.0))
    request = TrimRequest(cond.altitude / FT, cond.V / KT, round(gamma_deg, 9))
    notes: list[str] = []
    runs, rows = [], []
    removed = str(dict(cond.provenance).get("fcs_feedback", "")).startswith("removed")
    # Surface gains and FCS feedback are measured on a separate instance: they re-run the
    # initial condition (run_ic), after which JSBSim's alphadot is stale for a step and the
    # 737 gets a spurious pitch kick (qdot 0.04 rad/s^2); each demonstration is flown from
    # a fresh do_trim(1) instead.
    probe = load_fdm(model)
    with quiet_stdout():
        tr = trim(probe, model, request)
        gains = surface_gains(probe)
        F = fcs_feedback_matrix(probe) if removed else None
    dt = float(probe.get_delta_t())
    alpha_file = dict(cond.trim).get("alpha_deg")
    if alpha_file is not None and abs(tr.alpha / DEG - alpha_file) > 0.05:
        notes.append(f"re-trimmed alpha {tr.alpha / DEG:.3f} deg differs from the file's "
                     f"{alpha_file:.3f} deg")
    notes.append(f"JSBSim re-trimmed ({tr.method}) at {request.describe()}: alpha "
                 f"{tr.alpha / DEG:.3f} deg, throttle {tr.throttle:.4f}; surface gains "
                 + ", ".join(f"{k} {v:.4g} rad/norm" for k, v in gains.items()))
    if F is not None and np.any(F):
        notes.append("the model's FCS feedback was cancelled in the commands (the file's "
                     "plant is the bare airframe): " + str(cond.provenance["fcs_feedback"]))
    for demo in demos:
        fdm = load_fdm(model)
        with quiet_stdout():
            tr = trim(fdm, model, request)
        plant = JSBSimPlant(fdm, tr, gains, F, rates, dict(position_limits or {}))
        notes += set_initial(fdm, tr, demo.x0)
        T = float(duration if duration is not None else demo.duration)
        t = np.arange(int(round(T / dt)) + 1) * dt
        amp = float(demo.amplitude)
        cap = caps.get(demo.input)
        if not demo.x0 and cap is not None and abs(amp) > cap:
            scaled = math.copysign(cap, amp)
            notes.append(f"{demo.name}: amplitude scaled from {show(amp, demo.input)} to "
                         f"{show(scaled, demo.input)} (small-perturbation range; "
                         "responses compared at the flown amplitude)")
            amp = scaled
        outputs = list(demo.outputs)
        lin = fly_linear(design, demo, amp, t, outputs)
        nl, fly_notes = fly_jsbsim(design, demo, amp, t, plant, split, rates)
        notes += fly_notes
        runs.append(DemoRun(demo.name, demo.description, demo.input, amp, float(demo.amplitude),
                            t, lin, nl, dict(demo.x0)))
        for o in outputs:
            (pl, tl, sl), (pn, tn, sn) = measure(t, lin[o], o), measure(t, nl[o], o)
            rows.append(ComparisonRow(demo.name, o, pl, pn, tl, tn, sl, sn,
                                      float(np.max(np.abs(nl[o] - lin[o])))))
    notes.append(f"actuator rate limits {_rates(rates, split[1])}; position limits: "
                 + ("given" if position_limits else "JSBSim surface travel"))
    return NonlinearComparison(design.name, design.aircraft.name, model, jsbsim_version(),
                               float(dt), tuple(runs), tuple(rows), tuple(notes))


def _rates(rates: Mapping[str, float], acts: list[Actuator]) -> str:
    parts = []
    for a in acts:
        r = rates.get(a.surface, math.inf)
        parts.append(f"{a.surface} {r / DEG:.0f} deg/s" if a.surface != "delta_t"
                     else f"{a.surface} {r:.2f} /s")
    return ", ".join(parts) or "none (no actuator blocks)"
