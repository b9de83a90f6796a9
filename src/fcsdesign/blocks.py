"""Control blocks: named python-control systems for building architectures by signal name.

Every block returns a python-control system whose input and output carry the names given
(``inputs=``, ``outputs=``, ``name=``), so an architecture can ``control.interconnect`` it by
signal name. Linear blocks are ``control.StateSpace``; the limited actuators and the
anti-windup PID are ``control.NonlinearIOSystem`` for time simulation
(``control.input_output_response``). Each docstring gives the transfer function and how the
parameters map onto it; time constants in s, frequencies in rad/s, angles in rad.

Sign convention: a block never hides a sign. A negative gain is passed as a negative number
(the pitch-attitude PID of Etkin-style plants has k_p < 0); loop signs are written at the
summing junction by the architecture (DESIGN.md, "Conventions").

Block forms follow the textbook definitions (Franklin, Powell & Emami-Naeini, *Feedback
Control of Dynamic Systems*, 7th ed., §4.3 PID, §6.7 lead/lag; Åström & Murray, *Feedback
Systems*, 2nd ed., §11.3 derivative filter and §11.4 integrator windup) and the JSBSim
flight-control component set (``FGFilter.h``: lag, lead-lag, washout, second order).
"""

from __future__ import annotations

import math
from collections.abc import Sequence

import control
import numpy as np

from fcsdesign.errors import DesignError, finite, non_negative, positive

__all__ = [
    "gain",
    "pid",
    "pid_antiwindup",
    "lag",
    "lead_lag",
    "washout",
    "actuator_first_order",
    "actuator_second_order",
    "actuator_limited",
    "sensor",
    "delay",
]


# ---------------------------------------------------------------------------- validation
def _signal(value: str, what: str) -> str:
    if not isinstance(value, str) or not value.strip():
        raise DesignError(f"{what} = {value!r}; expected a non-empty signal name string")
    if "." in value:
        raise DesignError(
            f"{what} = {value!r}; expected a signal name without dots "
            "(python-control reserves 'system.signal')"
        )
    return value


def _limits(limits: Sequence[float] | None, what: str) -> tuple[float, float]:
    if limits is None:
        return (-math.inf, math.inf)
    try:
        lo, hi = (float(v) for v in limits)
    except (TypeError, ValueError):
        raise DesignError(f"{what} = {limits!r}; expected a pair (lower, upper)") from None
    if math.isnan(lo) or math.isnan(hi) or not lo < hi:
        raise DesignError(f"{what} = {limits!r}; expected lower < upper")
    return (lo, hi)


def _ss(a, b, c, d, inputs: str, outputs: str, states: list[str], name: str | None):
    kwargs = {"inputs": [_signal(inputs, "inputs")], "outputs": [_signal(outputs, "outputs")]}
    if name is not None:
        kwargs["name"] = _signal(name, "name")
    a = np.atleast_2d(np.asarray(a, dtype=float))
    if a.size == 0:
        return control.ss([], [], [], np.atleast_2d(float(d)), **kwargs)
    return control.ss(a, b, c, d, states=states, **kwargs)


# ---------------------------------------------------------------------------- linear blocks
def gain(k: float, *, inputs: str = "u", outputs: str = "y", name: str | None = None):
    """Static gain ``y = k u``. G(s) = k (any sign; a negative k inverts the signal).

    Parameters
    ----------
    k : float
        Gain, any sign (output unit per input unit).
    inputs, outputs : str
        Names of the input and output signals (for ``control.interconnect``).
    name : str, optional
        The block's system name.

    Returns
    -------
    control.StateSpace
        The named block (no states).
    """
    k = finite(k, "gain k")
    return _ss([], [], [], k, inputs, outputs, [], name)


def pid(
    k_p: float,
    k_i: float = 0.0,
    k_d: float = 0.0,
    tau_f: float | None = None,
    *,
    inputs: str = "e",
    outputs: str = "u",
    name: str | None = None,
):
    """Parallel PID with a filtered derivative (Åström & Murray §11.3).

    C(s) = k_i / s + k_p + k_d s / (tau_f s + 1)

    The UC3M notes' J(s) = k1/s + k2 + k3 s maps to ``k_i = k1, k_p = k2, k_d = k3`` with a small
    ``tau_f`` (a pure derivative is not realisable; tau_f of 1/10 to 1/20 of k_d/k_p is usual).
    Gains may be negative (Etkin sign convention for the elevator). ``tau_f`` is required when
    ``k_d != 0`` and ignored otherwise. States: ``x_int`` (integral of e, when k_i != 0) and
    ``x_filt`` (derivative low-pass, when k_d != 0); realisation
    ``x_int' = e``, ``x_filt' = (e - x_filt)/tau_f``,
    ``u = k_i x_int + (k_p + k_d/tau_f) e - (k_d/tau_f) x_filt``.

    Parameters
    ----------
    k_p : float
        Proportional gain (output unit per error unit; may be negative).
    k_i : float
        Integral gain [1/s].
    k_d : float
        Derivative gain [s].
    tau_f : float, optional
        Derivative filter time constant [s]; required when ``k_d != 0``.
    inputs, outputs : str
        Names of the input and output signals (for ``control.interconnect``).
    name : str, optional
        The block's system name.

    Returns
    -------
    control.StateSpace
        The named block.
    """
    k_p = finite(k_p, "pid k_p")
    k_i = finite(k_i, "pid k_i")
    k_d = finite(k_d, "pid k_d")
    a_diag: list[float] = []
    b: list[float] = []
    c: list[float] = []
    states: list[str] = []
    d = k_p
    if k_i != 0.0:
        a_diag.append(0.0)
        b.append(1.0)
        c.append(k_i)
        states.append("x_int")
    if k_d != 0.0:
        if tau_f is None:
            raise DesignError(
                "pid tau_f = None with k_d != 0; expected a derivative filter time constant > 0 "
                "(C(s) = k_i/s + k_p + k_d s/(tau_f s + 1))"
            )
        tau_f = positive(tau_f, "pid tau_f", "derivative filter time constant, s")
        a_diag.append(-1.0 / tau_f)
        b.append(1.0 / tau_f)
        c.append(-k_d / tau_f)
        d += k_d / tau_f
        states.append("x_filt")
    if not states:
        return _ss([], [], [], d, inputs, outputs, [], name)
    n = len(states)
    return _ss(
        np.diag(a_diag), np.reshape(b, (n, 1)), np.reshape(c, (1, n)), d,
        inputs, outputs, states, name,
    )


def lag(
    tau: float,
    k: float = 1.0,
    *,
    inputs: str = "u",
    outputs: str = "y",
    name: str | None = None,
):
    """First-order lag G(s) = k / (tau s + 1); DC gain k, corner 1/tau rad/s (JSBSim LAG).

    State ``x_lag`` (the output divided by k): ``x' = (u - x)/tau``, ``y = k x``.

    Parameters
    ----------
    tau : float
        Time constant [s] (> 0).
    k : float
        DC gain.
    inputs, outputs : str
        Names of the input and output signals (for ``control.interconnect``).
    name : str, optional
        The block's system name.

    Returns
    -------
    control.StateSpace
        The named block.
    """
    tau = positive(tau, "lag tau", "time constant, s")
    k = finite(k, "lag k")
    return _ss([[-1.0 / tau]], [[1.0 / tau]], [[k]], 0.0, inputs, outputs, ["x_lag"], name)


def lead_lag(
    tau_lead: float,
    tau_lag: float,
    k: float = 1.0,
    *,
    inputs: str = "u",
    outputs: str = "y",
    name: str | None = None,
):
    """Lead-lag G(s) = k (tau_lead s + 1) / (tau_lag s + 1) (JSBSim LEAD_LAG).

    Phase lead when tau_lead > tau_lag, lag otherwise; DC gain k, high-frequency gain
    k tau_lead/tau_lag. Realisation with state ``x_ll``: ``x' = (u - x)/tau_lag``,
    ``y = k (tau_lead/tau_lag) u + k (1 - tau_lead/tau_lag) x``.

    Parameters
    ----------
    tau_lead : float
        Numerator time constant [s] (>= 0).
    tau_lag : float
        Denominator time constant [s] (> 0).
    k : float
        DC gain.
    inputs, outputs : str
        Names of the input and output signals (for ``control.interconnect``).
    name : str, optional
        The block's system name.

    Returns
    -------
    control.StateSpace
        The named block.
    """
    tau_lead = non_negative(tau_lead, "lead_lag tau_lead", "numerator time constant, s")
    tau_lag = positive(tau_lag, "lead_lag tau_lag", "denominator time constant, s")
    k = finite(k, "lead_lag k")
    ratio = tau_lead / tau_lag
    return _ss(
        [[-1.0 / tau_lag]], [[1.0 / tau_lag]], [[k * (1.0 - ratio)]], k * ratio,
        inputs, outputs, ["x_ll"], name,
    )


def washout(
    tau: float,
    k: float = 1.0,
    *,
    inputs: str = "r",
    outputs: str = "r_wo",
    name: str | None = None,
):
    """Washout (high-pass) G(s) = k s / (s + 1/tau) = k tau s / (tau s + 1) (JSBSim WASHOUT).

    Passes changes, removes the steady value: zero DC gain, unit high-frequency gain times k.
    ``tau`` is the washout's tau_w. State ``x_wo`` (low-passed input): ``x' = (u - x)/tau``,
    ``y = k (u - x)``.

    Parameters
    ----------
    tau : float
        Washout time constant tau_w [s] (> 0); corner frequency 1/tau rad/s.
    k : float
        High-frequency gain.
    inputs, outputs : str
        Names of the input and output signals (for ``control.interconnect``).
    name : str, optional
        The block's system name.

    Returns
    -------
    control.StateSpace
        The named block.
    """
    tau = positive(tau, "washout tau", "time constant, s")
    k = finite(k, "washout k")
    return _ss([[-1.0 / tau]], [[1.0 / tau]], [[-k]], k, inputs, outputs, ["x_wo"], name)


def actuator_first_order(
    tau: float,
    *,
    inputs: str = "delta_cmd",
    outputs: str = "delta",
    name: str | None = None,
):
    """First-order actuator G(s) = 1/(tau s + 1) = (1/tau)/(s + 1/tau); unit DC gain.

    The UC3M notes' J_a = (1/tau_a)/(s + 1/tau_a). Bandwidth 1/tau rad/s. State ``x_act``
    (surface position).

    Parameters
    ----------
    tau : float
        Time constant [s] (> 0).
    inputs, outputs : str
        Names of the input and output signals (for ``control.interconnect``).
    name : str, optional
        The block's system name.

    Returns
    -------
    control.StateSpace
        The named block.
    """
    tau = positive(tau, "actuator tau", "time constant, s; 1/tau is the bandwidth")
    return _ss([[-1.0 / tau]], [[1.0 / tau]], [[1.0]], 0.0, inputs, outputs, ["x_act"], name)


def actuator_second_order(
    omega_n: float,
    zeta: float,
    *,
    inputs: str = "delta_cmd",
    outputs: str = "delta",
    name: str | None = None,
):
    """Second-order actuator G(s) = omega_n^2 / (s^2 + 2 zeta omega_n s + omega_n^2).

    Unit DC gain; omega_n in rad/s (> 0), zeta >= 0. States ``x_act`` (position) and
    ``x_act_rate`` (rate).

    Parameters
    ----------
    omega_n : float
        Natural frequency [rad/s] (> 0).
    zeta : float
        Damping ratio (>= 0).
    inputs, outputs : str
        Names of the input and output signals (for ``control.interconnect``).
    name : str, optional
        The block's system name.

    Returns
    -------
    control.StateSpace
        The named block.
    """
    wn = positive(omega_n, "actuator omega_n", "natural frequency, rad/s")
    zeta = non_negative(zeta, "actuator zeta", "damping ratio")
    a = [[0.0, 1.0], [-(wn**2), -2.0 * zeta * wn]]
    b = [[0.0], [wn**2]]
    c = [[1.0, 0.0]]
    return _ss(a, b, c, 0.0, inputs, outputs, ["x_act", "x_act_rate"], name)


def sensor(
    tau: float = 0.0,
    k: float = 1.0,
    *,
    inputs: str = "y",
    outputs: str = "y_meas",
    name: str | None = None,
):
    """Sensor with first-order lag G(s) = k/(tau s + 1); ``tau = 0`` gives an ideal sensor k.

    ``k`` is the sensor scale factor (e.g. 1 for SI, or a unit conversion). State ``x_sens``.

    Parameters
    ----------
    tau : float
        Lag time constant [s] (>= 0; 0: ideal).
    k : float
        Scale factor.
    inputs, outputs : str
        Names of the input and output signals (for ``control.interconnect``).
    name : str, optional
        The block's system name.

    Returns
    -------
    control.StateSpace
        The named block.
    """
    tau = non_negative(tau, "sensor tau", "time constant, s")
    k = finite(k, "sensor k")
    if tau == 0.0:
        return _ss([], [], [], k, inputs, outputs, [], name)
    return _ss([[-1.0 / tau]], [[1.0 / tau]], [[k]], 0.0, inputs, outputs, ["x_sens"], name)


def delay(
    T: float,
    order: int = 3,
    *,
    inputs: str = "u",
    outputs: str = "y",
    name: str | None = None,
):
    """Time delay e^(-T s) by its [order/order] Padé approximant (``control.pade``).

    Unit DC gain, all-pass magnitude; the phase matches -omega T to within a few degrees up to
    roughly omega T = order (Franklin et al. §5.6.3). ``T = 0`` returns a unit gain.
    States ``x_pade0 ... x_pade{order-1}``.

    Parameters
    ----------
    T : float
        Delay [s] (>= 0).
    order : int
        Padé order, 1 to 10.
    inputs, outputs : str
        Names of the input and output signals (for ``control.interconnect``).
    name : str, optional
        The block's system name.

    Returns
    -------
    control.StateSpace
        The named block.
    """
    T = non_negative(T, "delay T", "delay, s")
    if isinstance(order, bool) or not isinstance(order, (int, np.integer)) or not 1 <= order <= 10:
        raise DesignError(f"delay order = {order!r}; expected an integer from 1 to 10")
    if T == 0.0:
        return _ss([], [], [], 1.0, inputs, outputs, [], name)
    num, den = control.pade(T, int(order))
    sys = control.ss(control.tf(num, den))
    states = [f"x_pade{i}" for i in range(sys.nstates)]
    return _ss(sys.A, sys.B, sys.C, sys.D, inputs, outputs, states, name)


# ---------------------------------------------------------------------------- nonlinear
def _sat(x: float, lo: float, hi: float) -> float:
    return min(max(x, lo), hi)


def pid_antiwindup(
    k_p: float,
    k_i: float,
    k_d: float = 0.0,
    tau_f: float | None = None,
    *,
    output_limits: Sequence[float],
    method: str = "back_calculation",
    t_track: float | None = None,
    inputs: str = "e",
    outputs: str = "u",
    name: str | None = None,
):
    """PID with output saturation and integrator anti-windup (Åström & Murray §11.4).

    Linear part as :func:`pid`: v = I + k_p e + k_d s/(tau_f s + 1) e, output
    u = sat(v, output_limits). The integral term I (state ``x_int``, in output units) obeys

    * ``method="back_calculation"``: I' = k_i e + (u - v)/t_track. The default tracking time
      is t_track = sqrt(T_i T_d) with T_i = k_p/k_i, T_d = k_d/k_p when both are positive,
      else T_i when positive, else ``1/|k_i|`` (Åström & Hägglund's rule of thumb);
    * ``method="clamping"`` (conditional integration): I' = k_i e, except I' = 0 while the
      output is saturated and k_i e would drive it further into the limit.

    Inside the limits both reduce to :func:`pid`. Returns a ``control.NonlinearIOSystem`` with
    states ``x_int`` (+ ``x_filt``) for ``control.input_output_response``.

    Parameters
    ----------
    k_p : float
        Proportional gain (may be negative).
    k_i : float
        Integral gain [1/s] (nonzero).
    k_d : float
        Derivative gain [s].
    tau_f : float, optional
        Derivative filter time constant [s]; required when ``k_d != 0``.
    output_limits : sequence of float
        (lower, upper) output saturation, in output units (rad for a surface command).
    method : {"back_calculation", "clamping"}
        Anti-windup scheme.
    t_track : float, optional
        Back-calculation tracking time [s] (default: the rule above).
    inputs, outputs : str
        Names of the input and output signals (for ``control.interconnect``).
    name : str, optional
        The block's system name.

    Returns
    -------
    control.NonlinearIOSystem
        The named block.
    """
    k_p = finite(k_p, "pid k_p")
    k_i = finite(k_i, "pid k_i")
    k_d = finite(k_d, "pid k_d")
    if k_i == 0.0:
        raise DesignError("pid_antiwindup k_i = 0; expected k_i != 0 (no integrator, no windup)")
    lo, hi = _limits(output_limits, "pid_antiwindup output_limits")
    if method not in ("back_calculation", "clamping"):
        raise DesignError(
            f"pid_antiwindup method = {method!r}; expected 'back_calculation' or 'clamping'"
        )
    has_d = k_d != 0.0
    if has_d:
        if tau_f is None:
            raise DesignError(
                "pid_antiwindup tau_f = None with k_d != 0; expected a derivative filter "
                "time constant > 0"
            )
        tau_f = positive(tau_f, "pid_antiwindup tau_f", "derivative filter time constant, s")
    if t_track is None:
        t_i = k_p / k_i
        t_d = k_d / k_p if k_p != 0.0 else 0.0
        if t_i > 0.0 and t_d > 0.0:
            t_track = math.sqrt(t_i * t_d)
        elif t_i > 0.0:
            t_track = t_i
        else:
            t_track = 1.0 / abs(k_i)
    t_track = positive(t_track, "pid_antiwindup t_track", "anti-windup tracking time, s")
    tau = float(tau_f) if has_d else 1.0

    def unsat(x, e):
        v = x[0] + k_p * e
        if has_d:
            v += (k_d / tau) * (e - x[1])
        return v

    def updfcn(t, x, u, params):
        e = float(u[0])
        v = unsat(x, e)
        us = _sat(v, lo, hi)
        if method == "back_calculation":
            di = k_i * e + (us - v) / t_track
        else:
            pushing_out = (v >= hi and k_i * e > 0.0) or (v <= lo and k_i * e < 0.0)
            di = 0.0 if pushing_out else k_i * e
        if has_d:
            return np.array([di, (e - x[1]) / tau])
        return np.array([di])

    def outfcn(t, x, u, params):
        return np.array([_sat(unsat(x, float(u[0])), lo, hi)])

    states = ["x_int", "x_filt"] if has_d else ["x_int"]
    kwargs = {}
    if name is not None:
        kwargs["name"] = _signal(name, "name")
    return control.NonlinearIOSystem(
        updfcn, outfcn,
        inputs=[_signal(inputs, "inputs")], outputs=[_signal(outputs, "outputs")],
        states=states, **kwargs,
    )


def actuator_limited(
    tau: float | None = None,
    *,
    omega_n: float | None = None,
    zeta: float | None = None,
    position_limits: Sequence[float] | None = None,
    rate_limit: float | None = None,
    inputs: str = "delta_cmd",
    outputs: str = "delta",
    name: str | None = None,
):
    """Actuator with position and rate limits (nonlinear, for time simulation).

    First order (give ``tau``): delta' = sat((sat(c, position_limits) - delta)/tau,
    ±rate_limit). The commanded position is clipped to the stops, so delta stays inside them;
    for small signals this is 1/(tau s + 1).

    Second order (give ``omega_n``, ``zeta``): the rate state v obeys
    v' = omega_n^2 (sat(c) - delta) - 2 zeta omega_n v and delta' = sat(v, ±rate_limit), with
    hard stops (delta' = 0 pushing outward at a stop) and v held while it pushes past either
    limit; for small signals omega_n^2/(s^2 + 2 zeta omega_n s + omega_n^2).

    ``rate_limit`` in units/s (> 0), ``position_limits`` (lower, upper); either may be None
    (no limit). States ``x_act`` (+ ``x_act_rate``). Returns a ``control.NonlinearIOSystem``.

    Parameters
    ----------
    tau : float, optional
        First-order time constant [s].
    omega_n : float, optional
        Second-order natural frequency [rad/s] (with ``zeta``).
    zeta : float, optional
        Second-order damping ratio.
    position_limits : sequence of float, optional
        (lower, upper) surface stops [rad] (None: no stops).
    rate_limit : float, optional
        Rate limit [units/s] (None: none).
    inputs, outputs : str
        Names of the input and output signals (for ``control.interconnect``).
    name : str, optional
        The block's system name.

    Returns
    -------
    control.NonlinearIOSystem
        The named block.
    """
    lo, hi = _limits(position_limits, "actuator position_limits")
    rmax = math.inf if rate_limit is None else positive(rate_limit, "actuator rate_limit",
                                                          "surface rate limit, units/s")
    kwargs = {}
    if name is not None:
        kwargs["name"] = _signal(name, "name")
    io = {"inputs": [_signal(inputs, "inputs")], "outputs": [_signal(outputs, "outputs")]}

    if tau is not None:
        if omega_n is not None or zeta is not None:
            raise DesignError(
                "actuator_limited got tau and omega_n/zeta; expected tau (first order) "
                "or omega_n and zeta (second order)"
            )
        tau = positive(tau, "actuator tau", "time constant, s; 1/tau is the bandwidth")

        def upd1(t, x, u, params):
            c = _sat(float(u[0]), lo, hi)
            return np.array([_sat((c - x[0]) / tau, -rmax, rmax)])

        return control.NonlinearIOSystem(
            upd1, lambda t, x, u, params: np.array([x[0]]),
            states=["x_act"], **io, **kwargs,
        )

    if omega_n is None or zeta is None:
        raise DesignError(
            "actuator_limited got neither tau nor (omega_n, zeta); expected tau for a first-order "
            "or omega_n and zeta for a second-order actuator"
        )
    wn = positive(omega_n, "actuator omega_n", "natural frequency, rad/s")
    zeta = non_negative(zeta, "actuator zeta", "damping ratio")

    def upd2(t, x, u, params):
        pos, v = float(x[0]), float(x[1])
        c = _sat(float(u[0]), lo, hi)
        dv = wn**2 * (c - pos) - 2.0 * zeta * wn * v
        dpos = _sat(v, -rmax, rmax)
        if (pos >= hi and dpos > 0.0) or (pos <= lo and dpos < 0.0):
            dpos = 0.0
        if (v >= rmax and dv > 0.0) or (v <= -rmax and dv < 0.0):
            dv = 0.0
        if (pos >= hi and v > 0.0 and dv > 0.0) or (pos <= lo and v < 0.0 and dv < 0.0):
            dv = 0.0
        return np.array([dpos, dv])

    return control.NonlinearIOSystem(
        upd2, lambda t, x, u, params: np.array([x[0]]),
        states=["x_act", "x_act_rate"], **io, **kwargs,
    )
