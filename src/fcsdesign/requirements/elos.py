"""Equivalent low-order systems (MIL-F-8785C §3.1.12), matched in the frequency domain.

The requirements are written for classical low-order responses; an augmented (high-order)
airplane is judged on the parameters of a low-order system matched to its frequency response.
Forms (s = j omega, tau = equivalent time delay, Table XIV):

* ``pitch``:  q/delta = K (s + 1/T_theta2) e^(-tau s) / (s^2 + 2 zeta omega_n s + omega_n^2)
* ``roll``:   p/delta_a = K e^(-tau s) / (s + 1/tau_R)
* ``lateral``: phi/delta_a = K (s^2 + 2 zeta_phi omega_phi s + omega_phi^2) e^(-tau s) /
  ((s + 1/T_s)(s + 1/tau_R)(s^2 + 2 zeta_d omega_d s + omega_d^2))
* ``dutch_roll``: beta/delta_r = K e^(-tau s) / (s^2 + 2 zeta_d omega_d s + omega_d^2)

Mismatch cost (Hodgkinson, *Aircraft Handling Qualities*, 1999, §3.3; the weighting of
MIL-STD-1797A): M = (20/n) sum_i [ (dG_i)^2 + 0.01745 (dPhi_i)^2 ], dG in dB, dPhi in deg,
over n log-spaced frequencies (default 0.1-10 rad/s). M below about 10 is usually called a
good match; the procuring activity judges adequacy (§3.1.12).
"""

from __future__ import annotations

import itertools
import math
from collections.abc import Callable, Mapping
from dataclasses import dataclass, field
from typing import Any

import numpy as np
from scipy.optimize import least_squares

from fcsdesign.errors import RequirementError

PHASE_WEIGHT = 0.01745  #: deg^-2 -> dB^-2 weighting of the phase mismatch (Hodgkinson 1999)
DEFAULT_BAND = (0.1, 10.0)  #: rad/s
GOOD_MATCH = 1.0  #: a seeded match below this mismatch skips the grid of starting points

# parameter names of each form; all but _LINEAR ones are positive, fitted through their logarithm
_LINEAR = ("tau", "inv_T_s")  # the spiral may be unstable (1/T_s < 0)
_FORMS: dict[str, tuple[str, ...]] = {
    "pitch": ("K", "inv_T_theta2", "zeta", "omega_n", "tau"),
    "roll": ("K", "inv_tau_R", "tau"),
    "lateral": ("K", "zeta_phi", "omega_phi", "inv_T_s", "inv_tau_R", "zeta_d", "omega_d", "tau"),
    "dutch_roll": ("K", "zeta_d", "omega_d", "tau"),
}


def _model(form: str, p: Mapping[str, float], s: np.ndarray) -> np.ndarray:
    delay = np.exp(-p["tau"] * s)
    if form == "pitch":
        return p["K"] * (s + p["inv_T_theta2"]) * delay / (
            s**2 + 2 * p["zeta"] * p["omega_n"] * s + p["omega_n"] ** 2)
    if form == "roll":
        return p["K"] * delay / (s + p["inv_tau_R"])
    if form == "lateral":
        num = s**2 + 2 * p["zeta_phi"] * p["omega_phi"] * s + p["omega_phi"] ** 2
        den = (s + p["inv_T_s"]) * (s + p["inv_tau_R"]) * (
            s**2 + 2 * p["zeta_d"] * p["omega_d"] * s + p["omega_d"] ** 2)
        return p["K"] * num * delay / den
    return p["K"] * delay / (s**2 + 2 * p["zeta_d"] * p["omega_d"] * s + p["omega_d"] ** 2)


def _log_partials(form: str, p: Mapping[str, float], s: np.ndarray) -> dict[str, np.ndarray]:
    """d ln(model)/d(parameter) at ``s`` for every parameter of ``form`` but K (the factors
    of :func:`_model`: a quadratic s^2 + 2 zeta omega s + omega^2, a first-order s + a, the
    delay e^(-tau s))."""

    def quadratic(zeta: float, omega: float) -> tuple[np.ndarray, np.ndarray]:
        q = s**2 + 2 * zeta * omega * s + omega**2
        return 2 * omega * s / q, (2 * zeta * s + 2 * omega) / q

    out = {"tau": -s}
    if form == "pitch":
        out["inv_T_theta2"] = 1 / (s + p["inv_T_theta2"])
        dz, dw = quadratic(p["zeta"], p["omega_n"])
        out["zeta"], out["omega_n"] = -dz, -dw
        return out
    if form in ("roll", "lateral"):
        out["inv_tau_R"] = -1 / (s + p["inv_tau_R"])
    if form == "roll":
        return out
    if form == "lateral":
        out["zeta_phi"], out["omega_phi"] = quadratic(p["zeta_phi"], p["omega_phi"])
        out["inv_T_s"] = -1 / (s + p["inv_T_s"])
    dz, dw = quadratic(p["zeta_d"], p["omega_d"])
    out["zeta_d"], out["omega_d"] = -dz, -dw
    return out


@dataclass(frozen=True)
class LOESFit:
    """A matched equivalent low-order system: its form, parameters (SI) and mismatch cost.

    Parameters
    ----------
    form : {"pitch", "roll", "lateral", "dutch_roll"}
        The low-order form (module docstring).
    params : mapping of str to float
        Its parameters: ``K``, frequencies [rad/s] (``omega_n``, ``omega_d`` ...), inverse
        time constants [1/s] (``inv_T_theta2``, ``inv_tau_R``, ``inv_T_s``), damping ratios,
        and the equivalent time delay ``tau`` [s].
    cost : float
        Mismatch M = (20/n) sum (dG^2 + 0.01745 dPhi^2), dG in dB, dPhi in deg (Hodgkinson
        1999 §3.3); below about 10 is usually a good match.
    band_rad_s : tuple of float
        The matched band [rad/s].
    n_points : int
        Number of log-spaced frequencies matched.
    notes : tuple of str
        Remarks on the match.
    """

    form: str
    params: Mapping[str, float]
    cost: float
    band_rad_s: tuple[float, float]
    n_points: int
    notes: tuple[str, ...] = field(default_factory=tuple)

    @property
    def tau_e(self) -> float:
        """Equivalent time delay (s), Table XIV."""
        return self.params["tau"]

    def response(self, omega: np.ndarray) -> np.ndarray:
        """Complex frequency response of the matched system at ``omega`` (rad/s)."""
        return _model(self.form, self.params, 1j * np.asarray(omega, dtype=float))

    def to_dict(self) -> dict[str, Any]:
        return {"form": self.form, "params": {k: float(v) for k, v in self.params.items()},
                "tau_e_s": float(self.tau_e), "cost": float(self.cost),
                "band_rad_s": list(self.band_rad_s), "n_points": self.n_points,
                "notes": list(self.notes)}

    def __str__(self) -> str:
        ps = ", ".join(f"{k} = {v:.4g}" for k, v in self.params.items())
        return (f"LOES ({self.form}) over {self.band_rad_s[0]:g}-{self.band_rad_s[1]:g} rad/s: "
                f"{ps}; mismatch M = {self.cost:.3g}")


def _target_response(target: Any, omega: np.ndarray, input: str | int | None,
                     output: str | int | None) -> np.ndarray:
    if callable(target) and not hasattr(target, "ninputs"):
        return np.asarray(target(omega), dtype=complex)
    if isinstance(target, tuple) and len(target) == 2:
        w, h = (np.asarray(a) for a in target)
        if w.shape != h.shape:
            raise RequirementError(f"frequency data shapes {w.shape} and {h.shape}; expected equal")
        re = np.interp(np.log(omega), np.log(w), h.real)
        im = np.interp(np.log(omega), np.log(w), h.imag)
        return re + 1j * im
    if not hasattr(target, "ninputs"):
        raise RequirementError(
            f"LOES target = {type(target).__name__}; expected a control LTI system, a callable "
            "omega -> H(j omega) or a tuple (omega, H)")
    sys = target
    if sys.ninputs > 1 or sys.noutputs > 1:
        if input is None or output is None:
            raise RequirementError(
                f"LOES target has {sys.ninputs} inputs and {sys.noutputs} outputs; "
                "expected input= and output= names")
        sys = sys[output, input]
    h = np.asarray(sys(1j * omega), dtype=complex).reshape(-1)
    return h


def _pair(lam: complex) -> tuple[float, float]:
    wn = abs(lam)
    return -lam.real / wn, wn


def _seed(target: Any, form: str, input: str | int | None, output: str | int | None,
          band: tuple[float, float]) -> dict[str, float]:
    """Starting values from the poles and zeros of an LTI target (a heuristic; may be empty)."""
    if not hasattr(target, "ninputs"):
        return {}
    sys = target[output, input] if (target.ninputs > 1 or target.noutputs > 1) else target
    try:
        poles = [complex(p) for p in np.atleast_1d(sys.poles())]
        zeros = [complex(z) for z in np.atleast_1d(sys.zeros())]
    except (ValueError, NotImplementedError, ImportError, np.linalg.LinAlgError):  # optional
        return {}
    lo, hi = band
    cplx = [p for p in poles if p.imag > 1e-9 and lo / 3 < abs(p) < hi * 3]
    real = sorted((p.real for p in poles if abs(p.imag) <= 1e-9 and p.real < 0
                   and abs(p.real) < hi * 3), key=abs)
    out: dict[str, float] = {}
    if form == "pitch" and cplx:
        out["zeta"], out["omega_n"] = _pair(max(cplx, key=lambda p: -p.real / abs(p)))
        rz = sorted((-z.real for z in zeros if abs(z.imag) <= 1e-9 and z.real < 0), key=abs)
        if rz:
            out["inv_T_theta2"] = rz[0]
    elif form == "roll" and real:
        out["inv_tau_R"] = -real[-1]
    elif form in ("lateral", "dutch_roll") and cplx:
        out["zeta_d"], out["omega_d"] = _pair(min(cplx, key=lambda p: -p.real / abs(p)))
        if form == "lateral":
            zc = [z for z in zeros if z.imag > 1e-9]
            if zc:
                out["zeta_phi"], out["omega_phi"] = _pair(min(zc, key=lambda z: abs(z)))
            allreal = sorted((p.real for p in poles if abs(p.imag) <= 1e-9), key=abs)
            if len(allreal) >= 2:
                out["inv_T_s"], out["inv_tau_R"] = -allreal[0], -allreal[-1]
    return {k: v for k, v in out.items() if math.isfinite(v) and (k == "inv_T_s" or v > 0)}


def fit_loes(target: Any, form: str = "pitch", *, input: str | int | None = None,
             output: str | int | None = None, band: tuple[float, float] = DEFAULT_BAND,
             n_points: int = 41, fixed: Mapping[str, float] | None = None,
             x0: Mapping[str, float] | None = None) -> LOESFit:
    """Match the equivalent system ``form`` to ``target`` over ``band`` (rad/s).

    MIL-F-8785C §3.1.12: a high-order (augmented) response is judged on the parameters of a
    low-order system matched to its frequency response by least squares on the mismatch M.

    Parameters
    ----------
    target : control LTI system or callable or tuple
        A SISO LTI (or MIMO with ``input``/``output`` names), a callable omega -> H(j omega),
        or ``(omega, H)`` data (omega in rad/s).
    form : {"pitch", "roll", "lateral", "dutch_roll"}
        The equivalent-system form (module docstring).
    input, output : str or int, optional
        The channel of a MIMO target.
    band : tuple of float
        Matched band [rad/s] (default 0.1-10).
    n_points : int
        Log-spaced frequencies in the band.
    fixed : mapping of str to float, optional
        Parameters kept at given values (e.g. ``inv_T_theta2`` from the airframe, common
        practice for the pitch form).
    x0 : mapping of str to float, optional
        Seeds of the search; a small grid of starts is always tried as well, and the best
        match kept.

    Returns
    -------
    LOESFit
        The parameters, the equivalent time delay ``tau_e`` [s] and the mismatch M.
    """
    if form not in _FORMS:
        raise RequirementError(f"LOES form = {form!r}; expected one of {sorted(_FORMS)}")
    lo, hi = band
    if not (0 < lo < hi):
        raise RequirementError(f"LOES band = {band!r} rad/s; expected 0 < low < high")
    omega = np.logspace(math.log10(lo), math.log10(hi), n_points)
    h = _target_response(target, omega, input, output)
    if not np.all(np.isfinite(h)) or np.any(h == 0):
        raise RequirementError("target frequency response is zero or not finite in the band")
    fixed = dict(fixed or {})
    if not x0:
        x0 = _seed(target, form, input, output, band)
    names = [n for n in _FORMS[form] if n not in fixed and n != "K"]
    s = 1j * omega
    wsc = math.sqrt(20.0 / n_points)

    def ratio_of(x: np.ndarray) -> tuple[dict[str, float], np.ndarray]:
        """(parameters, model/target): a free K is the optimal complex-log gain, the mean
        log-magnitude ratio of the unit-gain model, its sign from the phase."""
        p = dict(fixed)
        for n, v in zip(names, x, strict=True):
            p[n] = float(v) if n in _LINEAR else float(math.exp(v))
        if "K" in fixed:
            return p, _model(form, p, s) / h
        p["K"] = 1.0
        ratio = _model(form, p, s) / h
        sign = 1.0 if np.mean(np.cos(np.angle(ratio))) >= 0 else -1.0
        p["K"] = sign * float(np.exp(-np.mean(np.log(np.abs(ratio)))))
        return p, ratio * p["K"]

    def resid(x: np.ndarray) -> np.ndarray:
        ratio = ratio_of(x)[1]
        dg = 20.0 * np.log10(np.abs(ratio))
        dp = np.degrees(np.angle(ratio))
        return wsc * np.concatenate([dg, math.sqrt(PHASE_WEIGHT) * dp])

    def jac(x: np.ndarray) -> np.ndarray:
        """d resid/dx: dG and dPhi are the real and imaginary parts of ln(model/target),
        a free K takes away the mean of each column's real part (ln|K| = -mean ln|ratio|)."""
        p = ratio_of(x)[0]
        d = _log_partials(form, p, s)
        g = np.stack([d[n] * (1.0 if n in _LINEAR else p[n]) for n in names], axis=1)
        if "K" not in fixed:
            g = g - np.mean(g.real, axis=0)
        return wsc * np.concatenate([20.0 / math.log(10.0) * g.real,
                                     math.sqrt(PHASE_WEIGHT) * np.degrees(g.imag)])

    grids = {"zeta": (0.3, 0.8), "zeta_d": (0.1, 0.5), "zeta_phi": (0.1, 0.5),
             "omega_n": (0.7, 2.0, 5.0), "omega_d": (0.7, 2.0), "omega_phi": (0.7, 2.0),
             "inv_T_theta2": (0.3, 1.0), "inv_tau_R": (0.5, 2.0), "inv_T_s": (0.01,),
             "tau": (0.02,)}
    starts = list(itertools.product(*(grids[n] for n in names)))
    if x0:  # a seed is tried first, the grid still guards against a poor local minimum
        starts.insert(0, tuple(x0.get(n, grids[n][0]) for n in names))
    seeded = bool(x0)
    lower = [0.0 if n == "tau" else -np.inf for n in names]  # a delay cannot be negative
    upper = [1.0 if n == "tau" else np.inf for n in names]
    best = None
    for i, st in enumerate(starts):
        if i > 0 and seeded and best is not None and float(np.sum(best.fun**2)) < GOOD_MATCH:
            break  # the seeded match is already good: skip the grid
        xs = np.array([v if n in _LINEAR else math.log(v) for n, v in zip(names, st, strict=True)])
        try:
            sol = least_squares(resid, xs, jac=jac, bounds=(lower, upper), xtol=1e-12,
                                ftol=1e-12, gtol=1e-12, max_nfev=2000)
        except (ValueError, FloatingPointError):
            continue
        if best is None or sol.cost < best.cost:
            best = sol
    if best is None:
        raise RequirementError(f"LOES {form} match failed from every starting point")
    p = ratio_of(best.x)[0]
    cost = float(np.sum(resid(best.x) ** 2))
    notes = []
    if fixed:
        notes.append("fixed: " + ", ".join(f"{k} = {v:.4g}" for k, v in fixed.items()))
    if "tau" in names and p["tau"] <= 1e-9:
        p["tau"] = 0.0  # on its bound: what the solver leaves there (1e-30 s) is round-off
        notes.append("equivalent time delay at its lower limit 0")
    ordered = {n: p[n] for n in _FORMS[form]}
    return LOESFit(form, ordered, cost, (float(lo), float(hi)), n_points, tuple(notes))


def pitch_loes_function(K: float, inv_T_theta2: float, zeta: float, omega_n: float,
                        tau: float) -> Callable[[np.ndarray], np.ndarray]:
    """The pitch form as a callable omega -> q/delta(j omega) (for tests and overlays)."""
    p = {"K": K, "inv_T_theta2": inv_T_theta2, "zeta": zeta, "omega_n": omega_n, "tau": tau}
    return lambda w: _model("pitch", p, 1j * np.asarray(w, dtype=float))


#: Mismatch below which a match is usually called good (MIL-STD-1797A; Hodgkinson 1999 §3.3).
GOOD_MISMATCH = 10.0
#: The parameters whose determinacy is checked, per form.
KEY_PARAMS = {"pitch": ("zeta", "omega_n", "inv_T_theta2", "tau"),
              "roll": ("inv_tau_R", "tau"),
              "lateral": ("inv_tau_R", "zeta_d", "omega_d", "tau"),
              "dutch_roll": ("zeta_d", "omega_d", "tau")}


def determinacy(target: Any, fit: LOESFit, *, input: str | int | None = None,
                output: str | int | None = None, factor: float = 1.5,
                good: float = GOOD_MISMATCH) -> tuple[str, ...]:
    """Warnings for the parameters of ``fit`` the data do not determine: a parameter is poorly
    determined when, fixed at ``factor`` times (or over ``factor`` times) its fitted value and
    the others matched again, the mismatch stays below ``good`` (a good match by the usual
    rule, MIL-STD-1797A); a parameter run to a bound (a vanishing 1/T or a zero delay at its
    limit) is reported as degenerate. The fit is then not a sound basis for a Level."""
    notes = []
    base = dict(fit.params)
    for name in KEY_PARAMS.get(fit.form, ()):
        v = base.get(name)
        if v is None:
            continue
        if name != "tau" and abs(v) < 1e-6 * max(1.0, abs(base.get("omega_n", 1.0))):
            notes.append(f"{name} = {v:.3g} runs to its bound: a degenerate match")
            continue
        if name == "tau":  # a delay is judged against its Table XIV limits, not by ratio
            continue
        for f in (factor, 1.0 / factor):
            try:
                refit = fit_loes(target, fit.form, input=input, output=output,
                                 band=fit.band_rad_s, n_points=fit.n_points,
                                 fixed={name: v * f},
                                 x0={k: w for k, w in base.items() if k not in ("K", name)})
            except RequirementError:
                continue
            if refit.cost < good:
                notes.append(f"{name} poorly determined: fixed at {v * f:.4g} (x{f:.3g} of "
                             f"{v:.4g}) the match still has M = {refit.cost:.3g} (< {good:g})")
                break
    return tuple(notes)
