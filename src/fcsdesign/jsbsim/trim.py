"""Trim a JSBSim model in steady straight flight at an altitude, airspeed and flight-path angle.

First JSBSim's own full trim (``FGFDMExec.do_trim(1)``, ``tFull``: throttle, pitch trim,
alpha, aileron, rudder, bank to zero all six body accelerations); for a piston engine that
fails at mixture 1 the engine is leaned to best power and the trim retried.  JSBSim's trim
is brittle, so when it fails a bounded least-squares fallback
(``scipy.optimize.least_squares``, trust region reflective, at most ``max_nfev``
evaluations and ``max_seconds`` of wall time) drives the symmetric residuals
``udot, wdot, qdot`` to zero over throttle in [0, 1], pitch command in [-1, 1] and alpha in
[-10, 25] deg, wings level, theta = alpha + gamma.  A trim whose residuals stay above the
tolerances raises :class:`TrimError` with the residuals - never a hang.
"""

from __future__ import annotations

import math
import time
from dataclasses import asdict, dataclass
from typing import Any

import numpy as np
from scipy.optimize import least_squares

from fcsdesign.jsbsim.errors import TrimError
from fcsdesign.jsbsim.model import engine_count, has_piston, start_engines
from fcsdesign.units import DEG, FT, KT, SLUG_FT3

#: Converged-trim tolerances on the body accelerations (SI). JSBSim's FGTrim default is
#: 1e-3 ft/s^2 and 1e-4 rad/s^2 per axis; these are looser to admit the fallback's optimum.
TOL_LINEAR = 0.01  # m/s^2 on udot, vdot, wdot
TOL_ANGULAR = 1e-3  # rad/s^2 on pdot, qdot, rdot

_ACCEL = (
    ("udot", "accelerations/udot-ft_sec2", FT),
    ("vdot", "accelerations/vdot-ft_sec2", FT),
    ("wdot", "accelerations/wdot-ft_sec2", FT),
    ("pdot", "accelerations/pdot-rad_sec2", 1.0),
    ("qdot", "accelerations/qdot-rad_sec2", 1.0),
    ("rdot", "accelerations/rdot-rad_sec2", 1.0),
)


@dataclass(frozen=True)
class TrimRequest:
    """A requested flight condition (edge units named in the fields)."""

    altitude_ft: float
    speed_kt: float
    gamma_deg: float = 0.0
    calibrated: bool = False  # speed_kt is calibrated (CAS) rather than true (TAS)

    def __post_init__(self) -> None:
        for name in ("altitude_ft", "speed_kt", "gamma_deg"):
            value = getattr(self, name)
            if not isinstance(value, int | float) or not math.isfinite(value):
                raise TrimError(f"trim request {name} = {value!r}; expected a finite number")
        if self.speed_kt <= 0.0:
            raise TrimError(f"trim request speed_kt = {self.speed_kt!r}; expected > 0 kt")
        if not -1000.0 <= self.altitude_ft <= 100_000.0:
            raise TrimError(
                f"trim request altitude_ft = {self.altitude_ft!r}; expected -1000..100000 ft"
            )
        if abs(self.gamma_deg) >= 30.0:
            raise TrimError(f"trim request gamma_deg = {self.gamma_deg!r}; expected |gamma| < 30")

    def describe(self) -> str:
        kind = "CAS" if self.calibrated else "TAS"
        return (
            f"{self.altitude_ft:.0f} ft, {self.speed_kt:.1f} kt {kind}, "
            f"gamma {self.gamma_deg:+.1f} deg"
        )


@dataclass(frozen=True)
class TrimResult:
    """A converged trim: flight condition, trim values and residual body accelerations.

    SI and radians; ``method`` is ``"jsbsim"`` (``do_trim(1)``) or ``"least_squares"``.
    ``throttle`` is the command 0..1 of engine 0; ``pitch_cmd_norm`` the total normalised
    pitch command (``elevator-cmd-norm + pitch-trim-cmd-norm``); surfaces in rad as JSBSim's
    ``fcs/*-pos-rad`` (signs mapped to the workbench in :mod:`fcsdesign.jsbsim.linearize`).
    """

    model: str
    request: TrimRequest
    method: str
    altitude: float  # m above sea level
    V: float  # m/s true airspeed
    V_cal: float  # m/s calibrated airspeed
    mach: float
    rho: float  # kg/m^3
    g: float  # m/s^2, local gravity of JSBSim's Earth model
    alpha: float  # rad
    theta: float  # rad
    gamma: float  # rad
    phi: float  # rad
    beta: float  # rad
    throttle: float
    pitch_cmd_norm: float
    roll_cmd_norm: float
    yaw_cmd_norm: float
    elevator: float  # rad, fcs/elevator-pos-rad
    aileron: float  # rad, fcs/left-aileron-pos-rad
    rudder: float  # rad, fcs/rudder-pos-rad
    udot: float  # m/s^2 residuals (body axes)
    vdot: float
    wdot: float
    pdot: float  # rad/s^2 residuals
    qdot: float
    rdot: float
    mixture: float = 1.0  # piston mixture command used (1 for turbines)
    jsbsim_message: str = ""  # JSBSim's failure message when the fallback was used

    @property
    def residuals(self) -> dict[str, float]:
        return {k: getattr(self, k) for k, _, _ in _ACCEL}

    def to_dict(self) -> dict[str, Any]:
        d = asdict(self)
        d["request"] = asdict(self.request)
        d["alpha_deg"] = self.alpha / DEG
        d["theta_deg"] = self.theta / DEG
        d["elevator_deg"] = self.elevator / DEG
        return d

    def __str__(self) -> str:
        return (
            f"JSBSim {self.model!r} trim ({self.method}) at {self.request.describe()}: "
            f"V = {self.V:.2f} m/s TAS (M {self.mach:.3f}), alpha = {self.alpha / DEG:.3f} deg, "
            f"theta = {self.theta / DEG:.3f} deg, throttle = {self.throttle:.4f}, "
            f"elevator = {self.elevator / DEG:+.3f} deg; residuals "
            + ", ".join(f"{k} {v:+.2e}" for k, v in self.residuals.items())
        )


def read_residuals(fdm: Any) -> dict[str, float]:
    """Body accelerations of the current JSBSim state, SI (m/s^2, rad/s^2)."""
    return {name: float(fdm[prop]) * scale for name, prop, scale in _ACCEL}


def _converged(res: dict[str, float], symmetric_only: bool = False) -> bool:
    lin = ("udot", "wdot") if symmetric_only else ("udot", "vdot", "wdot")
    ang = ("qdot",) if symmetric_only else ("pdot", "qdot", "rdot")
    return all(abs(res[k]) <= TOL_LINEAR for k in lin) and all(
        abs(res[k]) <= TOL_ANGULAR for k in ang
    )


def set_condition(fdm: Any, req: TrimRequest) -> None:
    """Write the requested condition into JSBSim's initial conditions (wings level, no rates)."""
    fdm["ic/h-sl-ft"] = req.altitude_ft
    if req.calibrated:
        fdm["ic/vc-kts"] = req.speed_kt
    else:
        fdm["ic/vt-kts"] = req.speed_kt
    fdm["ic/gamma-deg"] = req.gamma_deg
    for prop in ("ic/beta-deg", "ic/phi-deg", "ic/p-rad_sec", "ic/q-rad_sec", "ic/r-rad_sec"):
        fdm[prop] = 0.0
    fdm["ic/psi-true-deg"] = 0.0


def _set_throttle(fdm: Any, value: float) -> None:
    for i in range(engine_count(fdm)):
        fdm[f"fcs/throttle-cmd-norm[{i}]"] = value


def _result(
    fdm: Any, model: str, req: TrimRequest, method: str, message: str, mixture: float
) -> TrimResult:
    res = read_residuals(fdm)
    return TrimResult(
        model=model,
        request=req,
        method=method,
        altitude=float(fdm["position/h-sl-ft"]) * FT,
        V=float(fdm["velocities/vt-fps"]) * FT,
        V_cal=float(fdm["velocities/vc-kts"]) * KT,
        mach=float(fdm["velocities/mach"]),
        rho=float(fdm["atmosphere/rho-slugs_ft3"]) * SLUG_FT3,
        g=float(fdm["accelerations/gravity-ft_sec2"]) * FT,
        alpha=float(fdm["aero/alpha-rad"]),
        theta=float(fdm["attitude/theta-rad"]),
        gamma=float(fdm["flight-path/gamma-rad"]),
        phi=float(fdm["attitude/phi-rad"]),
        beta=float(fdm["aero/beta-rad"]),
        throttle=float(fdm["fcs/throttle-cmd-norm[0]"]),
        pitch_cmd_norm=float(fdm["fcs/elevator-cmd-norm"]) + float(fdm["fcs/pitch-trim-cmd-norm"]),
        roll_cmd_norm=float(fdm["fcs/aileron-cmd-norm"]) + float(fdm["fcs/roll-trim-cmd-norm"]),
        yaw_cmd_norm=float(fdm["fcs/rudder-cmd-norm"]) + float(fdm["fcs/yaw-trim-cmd-norm"]),
        elevator=float(fdm["fcs/elevator-pos-rad"]),
        aileron=float(fdm["fcs/left-aileron-pos-rad"]),
        rudder=float(fdm["fcs/rudder-pos-rad"]),
        mixture=mixture,
        jsbsim_message=message,
        **res,
    )


def _jsbsim_trim(fdm: Any) -> str:
    """Run ``do_trim(1)``; return '' on success or JSBSim's failure message."""
    try:
        fdm.do_trim(1)
    except Exception as exc:  # jsbsim.TrimFailureError (a RuntimeError)
        return str(exc).strip() or type(exc).__name__
    if not _converged(read_residuals(fdm)):
        return "do_trim(1) returned with residuals above tolerance"
    return ""


def _least_squares_trim(
    fdm: Any, req: TrimRequest, x0: np.ndarray, max_nfev: int, max_seconds: float
) -> tuple[np.ndarray, dict[str, float]]:
    """Bounded least squares on (udot, wdot, qdot) over (throttle, pitch cmd, alpha)."""
    t_end = time.monotonic() + max_seconds
    g = 9.80665

    class _Timeout(Exception):
        pass

    def evaluate(x: np.ndarray) -> dict[str, float]:
        throttle, pitch, alpha = (float(v) for v in x)
        set_condition(fdm, req)
        fdm["ic/alpha-rad"] = alpha
        fdm["ic/gamma-deg"] = req.gamma_deg  # keep gamma: theta = alpha + gamma
        _set_throttle(fdm, throttle)
        fdm["fcs/elevator-cmd-norm"] = 0.0
        fdm["fcs/pitch-trim-cmd-norm"] = pitch
        for prop in ("fcs/aileron-cmd-norm", "fcs/roll-trim-cmd-norm"):
            fdm[prop] = 0.0
        for prop in ("fcs/rudder-cmd-norm", "fcs/yaw-trim-cmd-norm"):
            fdm[prop] = 0.0
        fdm.run_ic()
        fdm.get_propulsion().get_steady_state()
        fdm.run_ic()
        return read_residuals(fdm)

    def fun(x: np.ndarray) -> np.ndarray:
        if time.monotonic() > t_end:
            raise _Timeout
        r = evaluate(x)
        return np.array([r["udot"] / g, r["wdot"] / g, r["qdot"]])

    steps = np.array([1e-3, 1e-3, 1e-4])  # absolute: throttle, pitch cmd, alpha [rad]

    def jac(x: np.ndarray) -> np.ndarray:
        f0 = fun(x)
        cols = []
        for i, h in enumerate(steps):
            xp = x.copy()
            # step inwards at an upper bound so the evaluation stays inside the box
            xp[i] = x[i] + h if x[i] + h <= hi[i] else x[i] - h
            cols.append((fun(xp) - f0) / (xp[i] - x[i]))
        return np.column_stack(cols)

    lo = np.array([0.0, -1.0, -10.0 * DEG])
    hi = np.array([1.0, 1.0, 25.0 * DEG])
    x0 = np.clip(x0, lo + 1e-6, hi - 1e-6)
    best = x0
    try:
        sol = least_squares(
            fun, x0, jac=jac, bounds=(lo, hi), method="trf", max_nfev=max_nfev,
            x_scale=np.array([0.1, 0.1, 0.05]), xtol=1e-12, ftol=1e-12, gtol=1e-12,
        )
        best = sol.x
    except _Timeout:
        pass
    return best, evaluate(best)


def trim(
    fdm: Any,
    model: str,
    request: TrimRequest,
    *,
    method: str = "auto",
    max_nfev: int = 300,
    max_seconds: float = 20.0,
) -> TrimResult:
    """Trim ``fdm`` (a loaded ``FGFDMExec``) at ``request``; leave it in the trimmed state.

    ``method``: ``"auto"`` (JSBSim, then the least-squares fallback), ``"jsbsim"`` or
    ``"least_squares"``.  Raises :class:`TrimError` (with the residuals) when no method
    reaches the tolerances :data:`TOL_LINEAR`, :data:`TOL_ANGULAR`.
    """
    if method not in ("auto", "jsbsim", "least_squares"):
        raise TrimError(f"trim method = {method!r}; expected 'auto', 'jsbsim' or 'least_squares'")
    set_condition(fdm, request)
    fdm["ic/alpha-deg"] = 2.0
    _set_throttle(fdm, 0.7)
    fdm.run_ic()
    mixture = start_engines(fdm)
    message = ""
    if method in ("auto", "jsbsim"):
        set_condition(fdm, request)
        message = _jsbsim_trim(fdm)
        if message and mixture == 1.0 and has_piston(fdm):
            # a rich piston engine at altitude may lack power: lean to best power, retry
            set_condition(fdm, request)
            fdm.run_ic()
            mixture = start_engines(fdm, lean=True)
            set_condition(fdm, request)
            message = _jsbsim_trim(fdm)
        if not message:
            return _result(fdm, model, request, "jsbsim", "", mixture)
        if method == "jsbsim":
            raise TrimError(
                f"JSBSim model {model!r}: do_trim(1) failed at {request.describe()}: {message}",
                read_residuals(fdm),
            )
    x0 = np.array([0.7, 0.0, 2.0 * DEG])
    x, res = _least_squares_trim(fdm, request, x0, max_nfev, max_seconds)
    if not _converged(res, symmetric_only=True):
        why = f"JSBSim do_trim(1): {message}; " if message else ""
        raise TrimError(
            f"JSBSim model {model!r} cannot be trimmed at {request.describe()} "
            f"({why}least-squares fallback stopped at throttle {x[0]:.3f}, "
            f"pitch cmd {x[1]:+.3f}, alpha {x[2] / DEG:.2f} deg)",
            res,
        )
    return _result(fdm, model, request, "least_squares", message, mixture)
