"""A trimmed JSBSim model read and driven in the workbench's perturbation variables.

:class:`JSBSimPlant` reads the state as fcsdesign outputs (perturbations from the trim,
stability axes, SI) and writes surface perturbations [rad] as JSBSim's normalised commands
(trim + delta / k, k the command -> radian gain measured through the model's FCS at the trim;
see :func:`fcsdesign.jsbsim.linearize.surface_gains`), cancelling the model's own FCS feedback
when the aircraft file's plant is the bare airframe. :func:`set_initial` perturbs JSBSim's
initial condition by workbench states. Used by :mod:`fcsdesign.validation` to fly a design.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from typing import Any

import numpy as np

from fcsdesign.errors import DesignError
from fcsdesign.jsbsim.model import engine_count
from fcsdesign.units import FT

#: Plant inputs driven through JSBSim: (command property, surface property or None).
SURFACE_PROPS = {
    "delta_e": ("fcs/elevator-cmd-norm", "fcs/elevator-pos-rad"),
    "delta_a": ("fcs/aileron-cmd-norm", "fcs/left-aileron-pos-rad"),
    "delta_r": ("fcs/rudder-cmd-norm", "fcs/rudder-pos-rad"),
    "delta_t": ("fcs/throttle-cmd-norm", None),
}


class JSBSimPlant:
    """A trimmed JSBSim model read and driven in workbench perturbation variables."""

    def __init__(self, fdm: Any, trim: Any, gains: Mapping[str, float], F: np.ndarray | None,
                 rate_limits: Mapping[str, float], position_limits: Mapping[str, tuple]):
        self.fdm, self.trim, self.gains, self.F = fdm, trim, dict(gains), F
        self.alpha0, self.V0 = trim.alpha, trim.V
        self.base = {k: float(fdm[k]) for k in (
            "fcs/elevator-cmd-norm", "fcs/aileron-cmd-norm", "fcs/rudder-cmd-norm",
            "fcs/throttle-cmd-norm[0]", "fcs/elevator-pos-rad", "fcs/left-aileron-pos-rad",
            "fcs/rudder-pos-rad", "attitude/theta-rad", "attitude/phi-rad", "attitude/psi-rad",
            "aero/alpha-rad", "aero/beta-rad", "flight-path/gamma-rad", "position/h-sl-ft",
            "velocities/vt-fps", "accelerations/Nz", "accelerations/Ny")}
        self.x_base = self._jsb_state()
        self.rate_limits = rate_limits
        self.position_limits = position_limits

    def _jsb_state(self) -> np.ndarray:
        f = self.fdm
        return np.array([float(f[p]) for p in (
            "velocities/vt-fps", "aero/alpha-rad", "attitude/theta-rad", "velocities/q-rad_sec",
            "aero/beta-rad", "attitude/phi-rad", "velocities/p-rad_sec", "velocities/r-rad_sec")])

    def surface_limits(self, name: str) -> tuple[float, float]:
        """Position limits of a perturbation [rad or throttle] from the trim."""
        if name in self.position_limits:
            lo, hi = self.position_limits[name]
            if name == "delta_t":
                return lo - self.base["fcs/throttle-cmd-norm[0]"], hi - self.base[
                    "fcs/throttle-cmd-norm[0]"]
            pos = self.base[SURFACE_PROPS[name][1]]
            return lo - pos, hi - pos
        if name == "delta_t":
            t0 = self.base["fcs/throttle-cmd-norm[0]"]
            return -t0, 1.0 - t0
        c0 = self._trim_norm(name)
        k = self.gains[name]
        a, b = (-1.0 - c0) * k, (1.0 - c0) * k
        return (min(a, b), max(a, b))

    def _trim_norm(self, name: str) -> float:
        cmd = SURFACE_PROPS[name][0]
        trim_prop = {"delta_e": "fcs/pitch-trim-cmd-norm", "delta_a": "fcs/roll-trim-cmd-norm",
                     "delta_r": "fcs/yaw-trim-cmd-norm"}[name]
        return self.base[cmd] + float(self.fdm[trim_prop])

    def read(self) -> dict[str, float]:
        """Workbench outputs (perturbations, stability axes, SI) of the current state."""
        f, b = self.fdm, self.base
        ca, sa = math.cos(self.alpha0), math.sin(self.alpha0)
        pb, rb = float(f["velocities/p-rad_sec"]), float(f["velocities/r-rad_sec"])
        vt = float(f["velocities/vt-fps"]) * FT
        alpha = float(f["aero/alpha-rad"]) - b["aero/alpha-rad"]
        beta = float(f["aero/beta-rad"])
        psi = float(f["attitude/psi-rad"]) - b["attitude/psi-rad"]
        g = self.trim.g
        return {
            "u": vt - b["velocities/vt-fps"] * FT,
            "w": self.V0 * alpha,
            "alpha": alpha,
            "q": float(f["velocities/q-rad_sec"]),
            "theta": float(f["attitude/theta-rad"]) - b["attitude/theta-rad"],
            "gamma": float(f["flight-path/gamma-rad"]) - b["flight-path/gamma-rad"],
            "nz": float(f["accelerations/Nz"]) - b["accelerations/Nz"],
            "h": (float(f["position/h-sl-ft"]) - b["position/h-sl-ft"]) * FT,
            "beta": beta,
            "v": vt * math.sin(beta),
            "p": ca * pb + sa * rb,
            "r": -sa * pb + ca * rb,
            "phi": float(f["attitude/phi-rad"]) - b["attitude/phi-rad"],
            "psi": math.atan2(math.sin(psi), math.cos(psi)),
            "ay": (float(f["accelerations/Ny"]) - b["accelerations/Ny"]) * g,
            "delta_e": float(f["fcs/elevator-pos-rad"]) - b["fcs/elevator-pos-rad"],
            "delta_a": float(f["fcs/left-aileron-pos-rad"]) - b["fcs/left-aileron-pos-rad"],
            "delta_r": float(f["fcs/rudder-pos-rad"]) - b["fcs/rudder-pos-rad"],
            "delta_t": float(f["fcs/throttle-cmd-norm[0]"]) - b["fcs/throttle-cmd-norm[0]"],
        }

    def command(self, deltas: Mapping[str, float]) -> None:
        """Write surface perturbations [rad] (throttle [-]) as JSBSim commands, less the
        cancelled FCS feedback."""
        f = self.fdm
        fb = np.zeros(3)
        if self.F is not None:
            fb = self.F @ (self._jsb_state() - self.x_base)  # rad of e, a, r the FCS adds
        for i, name in enumerate(("delta_e", "delta_a", "delta_r")):
            cmd = SURFACE_PROPS[name][0]
            d = deltas.get(name, 0.0) - fb[i]
            f[cmd] = self.base[cmd] + d / self.gains[name]
        if "delta_t" in deltas:
            t = min(1.0, max(0.0, self.base["fcs/throttle-cmd-norm[0]"] + deltas["delta_t"]))
            for i in range(engine_count(f)):
                f[f"fcs/throttle-cmd-norm[{i}]"] = t


def set_initial(fdm: Any, trim: Any, x0: Mapping[str, float]) -> list[str]:
    """Perturb JSBSim's initial condition by workbench states x0 (stability axes)."""
    ca, sa = math.cos(trim.alpha), math.sin(trim.alpha)
    notes = []
    ps, rs = x0.get("p", 0.0), x0.get("r", 0.0)
    for name, value in x0.items():
        if name == "v":
            fdm["ic/beta-rad"] = math.asin(max(-1.0, min(1.0, value / trim.V)))
        elif name == "beta":
            fdm["ic/beta-rad"] = value
        elif name in ("p", "r"):
            fdm["ic/p-rad_sec"] = ca * ps - sa * rs
            fdm["ic/r-rad_sec"] = sa * ps + ca * rs
        elif name == "phi":
            fdm["ic/phi-rad"] = value
        elif name == "q":
            fdm["ic/q-rad_sec"] = value
        elif name == "theta":
            fdm["ic/theta-rad"] = trim.theta + value
        elif name == "u":
            fdm["ic/vt-fps"] = (trim.V + value) / FT
        elif name in ("w", "alpha"):
            fdm["ic/alpha-rad"] = trim.alpha + (value / trim.V if name == "w" else value)
        else:
            raise DesignError(f"nonlinear validation: initial condition on {name!r}; expected "
                              "one of u, w, alpha, q, theta, v, beta, p, r, phi")
    if x0:
        fdm.run_ic()
        notes.append(f"initial condition {dict(x0)} applied through JSBSim's ic/* properties")
    return notes
