"""Time responses for named input/output pairs and honest step metrics.

python-control computes the responses; this module picks the channel by signal name and
judges the response before measuring it.  ``step_metrics`` never raises and never returns
NaN: an unstable response is reported as ``"unstable"`` with its growth rate, an undamped one
(poles on the imaginary axis) as ``"undamped"``, an integrating one as ``"integrating"``, and a
stable one that has not entered its band by the end of the window as ``"not settled within
T"``.  Definitions (Ogata, *Modern Control Engineering*, 5th ed., sec. 5-3): rise time 10-90 %
of the steady-state value, settling time the last exit from the band ``|y - y_ss| <= band
|y_ss|``, overshoot and undershoot in percent of ``|y_ss|`` (undershoot: the initial move
opposite to ``y_ss``, as in a non-minimum-phase response).
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass, field
from typing import Any

import control as ct
import numpy as np
import scipy.linalg

from fcsdesign import display, plotters
from fcsdesign.errors import DesignError

_TOL = 1e-8


@dataclass(frozen=True)
class TimeResponse:
    """A SISO time response ``y(t)`` to input ``u(t)``; ``kind`` is step/impulse/initial/forced."""

    t: np.ndarray
    y: np.ndarray
    u: np.ndarray
    input_name: str
    output_name: str
    kind: str
    poles: tuple[complex, ...] = ()
    dc_gain: float | None = None

    def to_dict(self) -> dict:
        return {"kind": self.kind, "input": self.input_name, "output": self.output_name,
                "t": self.t.tolist(), "y": self.y.tolist()}

    def __str__(self) -> str:
        return (f"{self.kind} response {self.input_name} -> {self.output_name}: "
                f"{self.t.size} samples over {self.t[-1]:.4g} s")

    def plot(self, *args: Any, **kwargs: Any) -> Any:
        """This result's figure, drawn by the plotting layer (:func:`fcsdesign.plotters.plot`).

        Parameters
        ----------
        *args, **kwargs
            Passed to :func:`fcsdesign.plotting.plot_step`.

        Returns
        -------
        matplotlib.figure.Figure
            A headless figure (Jupyter shows it; :func:`fcsdesign.plotting.save_figure` saves
            it).
        """
        return plotters.plot(self, *args, **kwargs)


def _index(names: list[str], name: str | int | None, what: str) -> int:
    if name is None:
        if len(names) != 1:
            raise DesignError(f"time response: the system has {what}s {names}; name one")
        return 0
    if isinstance(name, int | np.integer):
        if 0 <= name < len(names):
            return int(name)
    elif name in names:
        return names.index(name)
    raise DesignError(f"time response: {what} {name!r} received; expected one of {names}")


def channel(sys: object, input: str | int | None = None,
            output: str | int | None = None) -> tuple[ct.StateSpace, str, str]:
    """The SISO state-space channel ``input -> output`` of ``sys`` and the two names."""
    if not isinstance(sys, ct.TransferFunction | ct.StateSpace):
        raise DesignError(f"time response: received {type(sys).__name__}; expected a "
                          "python-control TransferFunction or StateSpace")
    if not sys.isctime(strict=False):
        raise DesignError("time response: received a discrete-time system; expected continuous")
    i = _index(list(sys.input_labels), input, "input")
    o = _index(list(sys.output_labels), output, "output")
    ss = ct.ss(sys)
    sub = ct.ss(ss.A, ss.B[:, [i]], ss.C[[o], :], ss.D[[o]][:, [i]])
    return sub, sys.input_labels[i], sys.output_labels[o]


def _channel_poles(sub: ct.StateSpace) -> np.ndarray:
    """Poles of the channel's transfer function (uncontrollable/unobservable modes removed)."""
    if sub.nstates == 0:
        return np.zeros(0, complex)
    try:
        return np.asarray(ct.minreal(sub, verbose=False).poles(), complex)
    except Exception:  # noqa: BLE001 - fall back to all modes
        return np.asarray(sub.poles(), complex)


def _dc(sub: ct.StateSpace, poles: np.ndarray) -> float | None:
    if np.any(np.abs(poles) < 1e-9):
        return None
    try:
        with np.errstate(all="ignore"):
            g = float(np.real(ct.dcgain(sub)))
    except Exception:  # noqa: BLE001
        return None
    return g if math.isfinite(g) else None


def _time(T: float | np.ndarray | None, poles: np.ndarray,
          sub: ct.StateSpace | None = None) -> np.ndarray | None:
    """Sample times: ``T`` as given, or 0..T (default: python-control's ideal final time) with
    at least 200 samples per period of the fastest pole."""
    if T is None:
        if sub is None or sub.nstates == 0:
            return None
        T = float(ct.timeresp._ideal_tfinal_and_dt(sub)[0])
    T = np.asarray(T, float)
    if T.ndim == 0:
        if not T > 0:
            raise DesignError(f"time response: T = {float(T)!r}; expected > 0 s")
        fast = np.abs(poles).max() if poles.size else 1.0
        n = int(min(50001, max(2001, 200 * float(T) * max(fast, 1e-9) / (2 * math.pi))))
        return np.linspace(0.0, float(T), n)
    return T


def _uniform(t: np.ndarray | None) -> bool:
    if t is None or t.ndim != 1 or t.size < 3 or t[0] != 0.0:
        return False
    dt = np.diff(t)
    return bool(np.all(np.abs(dt - dt[0]) <= 1e-9 * max(dt[0], 1e-300)) and dt[0] > 0)


def zoh(A: np.ndarray, B: np.ndarray, dt: float) -> tuple[np.ndarray, np.ndarray]:
    """Exact zero-order-hold discretisation (Ad, Bd) of x' = A x + B u at step ``dt``:
    [[Ad, Bd], [0, I]] = expm([[A, B], [0, 0]] dt) (Franklin, Powell & Workman, *Digital
    Control of Dynamic Systems*, 3rd ed. (1998) §4.3.3; what ``control.c2d(..., 'zoh')`` and
    ``control.forced_response`` use). The one discretisation of the package."""
    A, B = np.asarray(A, float), np.asarray(B, float)
    n, m = B.shape
    M = np.zeros((n + m, n + m))
    M[:n, :n] = A * dt
    M[:n, n:] = B * dt
    E = scipy.linalg.expm(M)
    return E[:n, :n], E[:n, n:]


def zoh_states(A: np.ndarray, b: np.ndarray, t: np.ndarray,
               x0: np.ndarray | None = None) -> np.ndarray:
    """The state trajectory (len(t), n) of x' = A x + b u for a unit step u at uniform times
    ``t`` (t[0] = 0) from the state ``x0`` (default 0), exact under the zero-order hold of
    :func:`zoh` (``b = 0``: the free response).

    Evaluated in blocks of m ~ sqrt(N) samples: with P_i = Ad^i and s_i the zero-state
    response at step i (i < m), x_{jm+i} = P_i x_{jm} + s_i, so the Python loop runs about
    2 sqrt(N) times instead of N (benchmarks/bench_step.py).
    """
    A, b = np.asarray(A, float), np.asarray(b, float).reshape(-1, 1)
    n, N = A.shape[0], t.size
    Ad, Bd = zoh(A, b, float(t[1] - t[0]))
    Bd = Bd[:, 0]
    m = max(1, math.isqrt(N))
    P = np.empty((m, n, n))  # P[i] = Ad^i
    S = np.empty((m, n))  # S[i] = zero-state state at step i
    P[0], S[0] = np.eye(n), 0.0
    for i in range(1, m):
        P[i] = Ad @ P[i - 1]
        S[i] = Ad @ S[i - 1] + Bd
    Am = Ad @ P[m - 1]  # Ad^m
    Sm = Ad @ S[m - 1] + Bd  # state at step m
    chunks = -(-N // m)
    X = np.empty((chunks * m, n))
    x = np.zeros(n) if x0 is None else np.asarray(x0, float).ravel().copy()
    with np.errstate(over="ignore", invalid="ignore"):
        for j in range(chunks):
            X[j * m:(j + 1) * m] = P @ x + S
            x = Am @ x + Sm
    return X[:N]


def step_zoh(sub: ct.StateSpace, t: np.ndarray) -> np.ndarray:
    """Unit-step response of a SISO state-space ``sub`` at uniform times ``t`` (t[0] = 0):
    the same exact zero-order-hold discretisation as ``control.forced_response``
    (:func:`zoh`), propagated in blocks (:func:`zoh_states`). Agrees with
    ``control.step_response`` to rounding (tests/unit/analysis/test_time_responses.py)."""
    A, B = np.asarray(sub.A, float), np.asarray(sub.B, float)
    C, D = np.asarray(sub.C, float), np.asarray(sub.D, float)
    if A.shape[0] == 0:
        return np.full(t.size, float(D[0, 0]))
    return zoh_states(A, B[:, 0], t) @ C[0] + D[0, 0]


def step(sys: object, input: str | int | None = None, output: str | int | None = None,
         T: float | np.ndarray | None = None) -> TimeResponse:
    """Unit-step response of ``output`` to ``input`` over ``T`` [s] (end time or samples).

    Uniform grids use :func:`step_zoh` (python-control's exact zero-order-hold discretisation,
    blocked); other grids go to ``control.step_response``.

    Parameters
    ----------
    sys : control.StateSpace or control.TransferFunction
        A continuous-time named system (a plant or closed loop).
    input : str or int, optional
        Input name (or index); may be omitted when the system has one input.
    output : str or int, optional
        Output name (or index); may be omitted when the system has one output.
    T : float or numpy.ndarray, optional
        End time [s] (sampled at >= 200 points per period of the fastest pole) or the sample
        times; default: python-control's ideal final time.

    Returns
    -------
    TimeResponse
        ``t`` [s], ``y`` (the output's SI unit, rad for angles), ``u``, the channel's names,
        poles [1/s] and, where defined, its static gain; ``.plot()`` draws it.
    """
    sub, i, o = channel(sys, input, output)
    p = _channel_poles(sub)
    t = _time(T, p, sub)
    if _uniform(t):
        y = step_zoh(sub, t)
    else:
        r = ct.step_response(sub, T=t)
        t, y = np.asarray(r.time), np.asarray(r.outputs).ravel()
    return TimeResponse(t, y, np.ones_like(t), i, o, "step", tuple(p), _dc(sub, p))


def responses(sys: object, input: str | int | None, outputs: Sequence[str | int],
              T: float | np.ndarray | None = None, x0: np.ndarray | None = None,
              amplitude: float = 1.0) -> list[TimeResponse]:
    """The step responses (``x0`` None; scaled by ``amplitude``) or free responses from
    ``x0`` of several outputs of ``sys``: the same numbers as :func:`step` /
    :func:`initial` output by output, with the state trajectory propagated once per distinct
    time grid instead of once per output."""
    cache: dict[tuple[int, float], np.ndarray] = {}
    out = []
    for o in outputs:
        if x0 is not None:
            r = _initial_shared(sys, x0, o, T, cache)
        else:
            r = _step_shared(sys, input, o, T, cache)
            if amplitude != 1.0:
                r = TimeResponse(r.t, amplitude * r.y, amplitude * r.u, r.input_name,
                                 r.output_name, r.kind, r.poles,
                                 None if r.dc_gain is None else amplitude * r.dc_gain)
        out.append(r)
    return out


def _step_shared(sys: object, input: str | int | None, output: str | int,
                 T: float | np.ndarray | None, cache: dict) -> TimeResponse:
    sub, i, o = channel(sys, input, output)
    p = _channel_poles(sub)
    t = _time(T, p, sub)
    if not _uniform(t) or sub.nstates == 0:
        return step(sys, input, output, T)
    key = (t.size, float(t[-1]))
    if key not in cache:
        cache[key] = zoh_states(np.asarray(sub.A, float), np.asarray(sub.B, float)[:, 0], t)
    y = cache[key] @ np.asarray(sub.C, float)[0] + float(np.asarray(sub.D)[0, 0])
    return TimeResponse(t, y, np.ones_like(t), i, o, "step", tuple(p), _dc(sub, p))


def _initial_shared(sys: object, x0: np.ndarray, output: str | int,
                    T: float | np.ndarray | None, cache: dict) -> TimeResponse:
    sub, _, o = channel(sys, 0, output)
    x0 = np.asarray(x0, float).ravel()
    p = np.asarray(sub.poles(), complex)
    t = _time(T, p)
    if not _uniform(t) or sub.nstates == 0 or x0.size != sub.nstates:
        return initial(sys, x0, output, T)
    key = (t.size, float(t[-1]))
    if key not in cache:
        cache[key] = zoh_states(np.asarray(sub.A, float), np.zeros(sub.nstates), t, x0)
    y = cache[key] @ np.asarray(sub.C, float)[0]
    return TimeResponse(t, y, np.zeros_like(t), "x0", o, "initial", tuple(p), None)


def impulse(sys: object, input: str | int | None = None, output: str | int | None = None,
            T: float | np.ndarray | None = None) -> TimeResponse:
    """Unit-impulse response (Dirac at t = 0) of ``output`` to ``input``.

    Parameters
    ----------
    sys : control.StateSpace or control.TransferFunction
        A continuous-time named system.
    input : str or int, optional
        Input name (or index); may be omitted when the system has one input.
    output : str or int, optional
        Output name (or index); may be omitted when the system has one output.
    T : float or numpy.ndarray, optional
        End time [s] or sample times (as :func:`step`).

    Returns
    -------
    TimeResponse
        ``t`` [s], ``y`` (the output's SI unit, rad for angles), ``u``, the channel's names,
        poles [1/s] and, where defined, its static gain; ``.plot()`` draws it.
    """
    sub, i, o = channel(sys, input, output)
    p = _channel_poles(sub)
    r = ct.impulse_response(sub, T=_time(T, p, sub))
    return TimeResponse(np.asarray(r.time), np.asarray(r.outputs).ravel(),
                        np.zeros_like(r.time), i, o, "impulse", tuple(p), None)


def initial(sys: object, x0: np.ndarray, output: str | int | None = None,
            T: float | np.ndarray | None = None) -> TimeResponse:
    """Free response of ``output`` from state ``x0`` (state order of ``sys``).

    Parameters
    ----------
    sys : control.StateSpace
        A continuous-time named system.
    x0 : numpy.ndarray
        Initial state, perturbation from trim in the state order of ``sys`` (SI: m/s, rad/s,
        rad; e.g. ``v = V sin(beta)`` for a sideslip).
    output : str or int, optional
        Output name (or index).
    T : float or numpy.ndarray, optional
        End time [s] or sample times.

    Returns
    -------
    TimeResponse
        ``t`` [s], ``y`` (the output's SI unit, rad for angles), ``u``, the channel's names,
        poles [1/s] and, where defined, its static gain; ``.plot()`` draws it.
    """
    sub, _, o = channel(sys, 0, output)
    x0 = np.asarray(x0, float).ravel()
    if x0.size != sub.nstates:
        raise DesignError(f"initial response: x0 has {x0.size} entries; expected "
                          f"{sub.nstates} (states {list(ct.ss(sys).state_labels)})")
    p = np.asarray(sub.poles(), complex)
    t = _time(T, p)
    if _uniform(t) and sub.nstates:  # the step's exact propagation with b = 0
        A = np.asarray(sub.A, float)
        X = zoh_states(A, np.zeros(sub.nstates), t, x0)
        y = X @ np.asarray(sub.C, float)[0]
    else:
        r = ct.initial_response(sub, T=t, X0=x0)
        t, y = np.asarray(r.time), np.asarray(r.outputs).ravel()
    return TimeResponse(t, y, np.zeros_like(t), "x0", o, "initial", tuple(p), None)


def forced(sys: object, T: np.ndarray, U: np.ndarray, input: str | int | None = None,
           output: str | int | None = None, x0: np.ndarray | None = None) -> TimeResponse:
    """Response of ``output`` to an arbitrary input ``U`` sampled at times ``T`` [s].

    Parameters
    ----------
    sys : control.StateSpace or control.TransferFunction
        A continuous-time named system.
    T : numpy.ndarray
        Sample times [s], 1-D.
    U : numpy.ndarray
        Input samples at ``T`` (SI: rad for a surface deflection), same shape as ``T``;
        linearly interpolated between samples (python-control's ``forced_response``).
    input : str or int, optional
        Input name (or index); may be omitted when the system has one input.
    output : str or int, optional
        Output name (or index); may be omitted when the system has one output.
    x0 : numpy.ndarray, optional
        Initial state (default: trim, zeros).

    Returns
    -------
    TimeResponse
        ``t`` [s], ``y`` (the output's SI unit, rad for angles), ``u``, the channel's names,
        poles [1/s] and, where defined, its static gain; ``.plot()`` draws it.
    """
    sub, i, o = channel(sys, input, output)
    T, U = np.asarray(T, float), np.asarray(U, float)
    if T.ndim != 1 or U.shape != T.shape:
        raise DesignError(f"forced response: T {T.shape} and U {U.shape}; expected equal 1-D")
    r = ct.forced_response(sub, T=T, U=U, X0=0 if x0 is None else x0)
    p = _channel_poles(sub)
    return TimeResponse(np.asarray(r.time), np.asarray(r.outputs).ravel(), U, i, o, "forced",
                        tuple(p), _dc(sub, p))


@dataclass(frozen=True)
class StepMetrics:
    """Step-response metrics; ``None`` where a metric is undefined, ``status`` says why.

    Definitions (Ogata, *Modern Control Engineering*, 5th ed., §5-3): rise time 10-90 % of
    y_ss, settling time the last exit from the band, overshoot and undershoot in percent of
    ``|y_ss|``.

    Parameters
    ----------
    status : str
        ``"settled"``, ``"not settled within T"``, ``"unstable"``, ``"undamped"`` or
        ``"integrating"``.
    band : float
        Settling band as a fraction of ``|y_ss|`` (0.02: 2 %).
    t_end : float
        End of the response window [s].
    steady_state : float or None
        y_ss, the static gain times the step (output unit).
    rise_time : float or None
        10-90 % rise time [s].
    settling_time : float or None
        Time after which ``|y - y_ss| <= band |y_ss|`` [s].
    overshoot_pct : float or None
        Peak beyond y_ss [% of ``|y_ss|``].
    undershoot_pct : float or None
        Initial move opposite to y_ss [% of ``|y_ss|``] (non-minimum phase).
    peak : float or None
        Peak value (output unit).
    peak_time : float or None
        Time of the peak [s].
    y_end : float
        Value at ``t_end`` (output unit).
    growth_rate : float or None
        Largest Re(pole) > 0 of an unstable response [1/s] (0 for poles on the axis).
    notes : tuple of str
        Why a metric is missing, in words.
    """

    status: str
    band: float
    t_end: float
    steady_state: float | None
    rise_time: float | None
    settling_time: float | None
    overshoot_pct: float | None
    undershoot_pct: float | None
    peak: float | None
    peak_time: float | None
    y_end: float
    growth_rate: float | None = None
    notes: tuple[str, ...] = field(default=())

    def to_dict(self) -> dict:
        d = {k: getattr(self, k) for k in (
            "status", "band", "t_end", "steady_state", "rise_time", "settling_time",
            "overshoot_pct", "undershoot_pct", "peak", "peak_time", "y_end", "growth_rate")}
        d["notes"] = list(self.notes)
        return d

    def __str__(self) -> str:
        def f(x: float | None, fmt: str = ".4g", unit: str = "") -> str:
            return "n/a" if x is None else f"{x:{fmt}}{unit}"

        s = (f"Step metrics ({self.status}; band {100 * self.band:g} %, window {self.t_end:g} s): "
             f"y_ss {f(self.steady_state)}, rise {f(self.rise_time, unit=' s')}, settling "
             f"{f(self.settling_time, unit=' s')}, overshoot {f(self.overshoot_pct, '.2f', ' %')}, "
             f"undershoot {f(self.undershoot_pct, '.2f', ' %')}, peak {f(self.peak)} at "
             f"{f(self.peak_time, unit=' s')}")
        if self.growth_rate is not None:
            s += f", growth rate {self.growth_rate:.4g} 1/s"
        return s + "".join(f"\n  note: {n}" for n in self.notes)

    def _repr_html_(self) -> str:  # Jupyter's rich display (fcsdesign.display)
        return display.step_metrics_html(self)


def _cross(t: np.ndarray, y: np.ndarray, level: float) -> float | None:
    """First time ``y`` reaches ``level`` (linear interpolation); ``y`` starts below it."""
    idx = np.flatnonzero(y >= level)
    if idx.size == 0:
        return None
    i = int(idx[0])
    if i == 0:
        return float(t[0])
    return float(t[i - 1] + (level - y[i - 1]) * (t[i] - t[i - 1]) / (y[i] - y[i - 1]))


def _first_max(y: np.ndarray) -> int:
    """Index of the first sample within 1e-6 (relative) of the maximum (the first peak of an
    undamped response, not the last)."""
    top = float(np.max(y))
    return int(np.flatnonzero(y >= top - 1e-6 * max(abs(top), 1e-300))[0])


def step_metrics(resp: TimeResponse | object, band: float = 0.02, input: str | int | None = None,
                 output: str | int | None = None, T: float | None = None) -> StepMetrics:
    """Metrics of a step response (a :class:`TimeResponse` or a system, then stepped).

    The response is judged before it is measured: never NaN, never an exception for an
    unstable or undamped response (``status`` says what it is).

    Parameters
    ----------
    resp : TimeResponse or control.StateSpace or control.TransferFunction
        A step response, or a system to step (with ``input``, ``output``, ``T``).
    band : float
        Settling band, a fraction in (0, 1) of ``|y_ss|`` (default 2 %).
    input : str or int, optional
        Input of the system to step.
    output : str or int, optional
        Output of the system to step.
    T : float, optional
        End time [s] of the step (default as :func:`step`).

    Returns
    -------
    StepMetrics
        Rise and settling times [s], overshoot and undershoot [%], peak, steady state, status.

    Examples
    --------
    >>> import control as ct
    >>> import fcsdesign
    >>> m = fcsdesign.step_metrics(ct.tf([1.0], [1.0, 1.0, 1.0]), T=20.0)
    >>> print(m.status, round(m.overshoot_pct, 1))
    settled 16.3
    """
    if not 0 < band < 1:
        raise DesignError(f"step metrics: band = {band!r}; expected a fraction in (0, 1)")
    r = resp if isinstance(resp, TimeResponse) else step(resp, input, output, T)
    t, y = r.t, r.y
    p = np.asarray(r.poles, complex)
    tol = _TOL * np.maximum(1.0, np.abs(p))
    rhp = p[p.real > tol]
    axis = p[np.abs(p.real) <= tol]
    y_end = float(y[-1])
    if rhp.size:
        g = float(rhp.real.max())
        return StepMetrics("unstable", band, float(t[-1]), None, None, None, None, None, None,
                           None, y_end, g, (f"{rhp.size} pole(s) in Re > 0; the response grows "
                                            f"like exp({g:.4g} t)",))
    if axis.size:
        kind = "integrating" if np.any(np.abs(axis) <= tol[np.abs(p.real) <= tol]) else "undamped"
        i = _first_max(np.abs(y))
        return StepMetrics(kind, band, float(t[-1]), None, None, None, None, None,
                           float(y[i]), float(t[i]), y_end, 0.0,
                           (f"poles on the imaginary axis {[complex(a) for a in axis]}: "
                            "no steady state; peak is over the window only",))
    yss = r.dc_gain if r.dc_gain is not None else y_end
    notes: list[str] = []
    scale = abs(yss)
    if scale < 1e-12:
        scale = float(np.max(np.abs(y))) or 1.0
        notes.append("steady state is zero: band and percentages relative to max |y|")
    sgn = 1.0 if yss >= 0 else -1.0
    ys = sgn * y  # response oriented so y_ss >= 0
    out = np.flatnonzero(np.abs(y - yss) > band * scale)
    if out.size == 0:
        ts, status = float(t[0]), "settled"
    elif out[-1] == t.size - 1:
        ts, status = None, "not settled within T"
        notes.append(f"|y - y_ss| > {100 * band:g} % of |y_ss| at t = {t[-1]:.4g} s")
    else:
        ts, status = float(t[out[-1] + 1]), "settled"
    if abs(yss) >= 1e-12:
        t10 = _cross(t, ys, 0.1 * abs(yss))
        t90 = _cross(t, ys, 0.9 * abs(yss))
        tr = None if t10 is None or t90 is None else t90 - t10
        i = _first_max(ys)
        over = max(0.0, 100 * (ys[i] - abs(yss)) / abs(yss))
        under = max(0.0, 100 * float(-ys.min()) / abs(yss))
    else:
        tr, over, under = None, None, None
        i = _first_max(np.abs(y))
    return StepMetrics(status, band, float(t[-1]), float(yss), tr, ts, over, under,
                       float(y[i]), float(t[i]), y_end, None, tuple(notes))
