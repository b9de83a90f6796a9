"""The flight loop: a design's controller flown around JSBSim, and the same demonstration
flown linearly on the design's closed loop (same time grid).

The controller is discretised at JSBSim's step (``control.c2d``, zero-order hold); the
actuators are flown as rate- and position-limited lags; each step reads JSBSim's state, runs
the controller and the actuators and writes the commands (:class:`~fcsdesign.jsbsim.driver.
JSBSimPlant`).
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from typing import Any

import control as ct
import numpy as np

from fcsdesign.design.evaluate import state_index
from fcsdesign.errors import DesignError
from fcsdesign.jsbsim.driver import SURFACE_PROPS, JSBSimPlant
from fcsdesign.units import DEG
from fcsdesign.validation.split import Actuator

#: Excursions beyond which a run is flagged as outside the small-perturbation range
#: (rad; u as a fraction of V).
EXCURSIONS = {"phi": 30 * DEG, "theta": 10 * DEG, "alpha": 3 * DEG, "beta": 5 * DEG,
              "u": 0.1}
#: Drift of the axis the design does not control (bank/sideslip for a longitudinal design,
#: pitch/alpha for a lateral one) that is reported [rad].
UNCONTROLLED_AXIS_DRIFT = 5 * DEG


class LimitedActuator:
    """A rate- and position-limited actuator stepped at the flight loop's dt."""

    def __init__(self, spec: Actuator, dt: float, limits: tuple[float, float], rate: float):
        self.s, self.dt, self.lo, self.hi, self.rate = spec, dt, limits[0], limits[1], rate
        self.x = 0.0
        self.v = 0.0
        self.n = self.n_position = self.n_rate = 0
        self.a1 = 1.0 - math.exp(-dt / spec.tau) if spec.kind == "first" else 1.0

    def step(self, c: float) -> float:
        """Advance one dt with command c; return the surface at the new time."""
        self.n += 1
        if not self.lo <= c <= self.hi:
            self.n_position += 1
        c = min(self.hi, max(self.lo, c))
        dmax = self.rate * self.dt
        if self.s.kind in ("perfect", "first"):
            dx = self.a1 * (c - self.x)
            if abs(dx) > dmax:
                self.n_rate += 1
            self.x += min(dmax, max(-dmax, dx))
        else:  # second order, semi-implicit Euler, rate state limited
            wn, z = self.s.omega_n, self.s.zeta
            self.v += self.dt * (wn * wn * (c - self.x) - 2 * z * wn * self.v)
            if abs(self.v) > self.rate:
                self.n_rate += 1
            self.v = min(self.rate, max(-self.rate, self.v))
            self.x = min(self.hi, max(self.lo, self.x + self.dt * self.v))
        return self.x


def fly_linear(design: Any, demo: Any, amplitude: float, t: np.ndarray,
            outputs: list[str]) -> dict[str, np.ndarray]:
    cl = design.architecture.closed_loop
    labels = list(cl.output_labels)
    missing = [o for o in outputs if o not in labels]
    if missing:
        raise DesignError(f"nonlinear validation: demonstration {demo.name!r} outputs {missing} "
                          f"are not closed-loop outputs {labels}")
    x0 = np.zeros(cl.nstates)
    if demo.x0:
        for name, value in demo.x0.items():
            x0[state_index(cl, name)] = value
        U = np.zeros((cl.ninputs, t.size))
    else:
        U = np.zeros((cl.ninputs, t.size))
        U[list(cl.input_labels).index(demo.input)] = amplitude
    res = ct.forced_response(cl, T=t, U=U, X0=x0)
    y = np.atleast_2d(res.outputs)
    return {o: np.asarray(y[labels.index(o)], float) for o in outputs}


def fly_jsbsim(design: Any, demo: Any, amplitude: float, t: np.ndarray, plant: JSBSimPlant,
         split: tuple, rate_limits: Mapping[str, float]
         ) -> tuple[dict[str, np.ndarray], list[str]]:
    _, actuators, ctrl, c_in, c_out = split
    dt = t[1] - t[0]
    arch = design.architecture
    if ctrl is not None:
        cd = ct.c2d(ctrl, dt, method="zoh")
        Ad, Bd, Cd, Dd = (np.asarray(m, float) for m in (cd.A, cd.B, cd.C, cd.D))
        xc = np.zeros(Ad.shape[0])
    acts = {a.surface: LimitedActuator(a, dt, plant.surface_limits(a.surface),
                                        rate_limits.get(a.surface, math.inf))
            for a in actuators}
    direct = demo.input if (not demo.x0 and demo.input in SURFACE_PROPS
                            and demo.input not in acts) else None
    out: dict[str, list[float]] = {o: [] for o in demo.outputs}
    surf = {s: 0.0 for s in acts}
    big = {k: 0.0 for k in EXCURSIONS}  # largest |excursion| of each (u relative to V)
    for _k in range(t.size):
        y = plant.read()
        if not all(math.isfinite(v) for v in y.values()):
            raise DesignError(f"nonlinear validation of {design.name!r}: JSBSim's state became "
                              f"non-finite at t = {t[_k]:.2f} s in {demo.name!r}; expected a "
                              "bounded response (is the loop unstable in the nonlinear model?)")
        for k in big:
            big[k] = max(big[k], abs(y[k]) / (plant.V0 if k == "u" else 1.0))
        ext = {s: (amplitude if (s == demo.input and not demo.x0) else 0.0)
               for s in arch.inputs}
        # surfaces: the actuator states (what is being applied during this step); a pilot
        # step on a plant input without actuator (e.g. an aileron step) adds to it directly
        sig = {**y, **ext, **{s: surf[s] for s in acts}}
        if ctrl is not None:
            uc = np.array([sig[s] for s in c_in])
            yc = Cd @ xc + Dd @ uc
            sig.update(dict(zip(c_out, yc, strict=True)))
            xc = Ad @ xc + Bd @ uc
        for o in demo.outputs:
            if o not in sig:
                raise DesignError(f"nonlinear validation: demonstration {demo.name!r} output "
                                  f"{o!r} is not available; expected one of {sorted(sig)}")
            out[o].append(float(sig[o]))
        deltas = {}
        for s, act in acts.items():
            deltas[s] = surf[s]
            surf[s] = act.step(sig.get(act.s.command, 0.0))
        if direct is not None:
            deltas[direct] = deltas.get(direct, 0.0) + amplitude
        plant.command(deltas)
        plant.fdm.run()
    notes = []
    for s, act in acts.items():
        if act.n_position or act.n_rate:
            notes.append(f"{demo.name}: {s} command beyond its position limit "
                         f"{100 * act.n_position / act.n:.1f} % and rate-limited "
                         f"{100 * act.n_rate / act.n:.1f} % of the time")
    left = [f"|{k}| {big[k] / DEG:.1f} deg" if k != "u" else f"|u|/V {big[k]:.2f}"
            for k, lim in EXCURSIONS.items() if big[k] > lim]
    if left:
        notes.append(f"{demo.name}: JSBSim left the small-perturbation range ("
                     + ", ".join(left) + "): differences there are nonlinear flight, not a "
                     "linearization error")
    free = {"longitudinal": ("phi", "beta"), "lateral": ("theta", "alpha")}[split[0].name]
    drift = [f"|{k}| {big[k] / DEG:.1f} deg" for k in free
             if UNCONTROLLED_AXIS_DRIFT < big[k] <= EXCURSIONS[k]]  # else reported above
    if drift:
        notes.append(f"{demo.name}: the axis this design does not control drifted in JSBSim ("
                     + ", ".join(drift) + ", e.g. propeller torque or coupling); the linear "
                     f"{split[0].name} prediction does not include it")
    return {o: np.asarray(v) for o, v in out.items()}, notes
