"""MIL-F-8785C evaluation of one flight condition, open loop or augmented (closed loop).

Measured quantities (all from the linear model, controls fixed):

* modes from :func:`fcsdesign.analysis.modes.modes` (eigenvector-based identification);
* n/alpha from the constant-speed short-period model (§6.2.5 definition: steady normal
  acceleration per unit angle of attack for a pitch-control step at constant speed). With
  u = 0 and theta dropped (it does not feed w or q in level flight), the states w, q obey
  x' = A_r x + b_r delta_e; the steady state is x_ss = -A_r^-1 b_r. At steady state w' = 0, so
  the normal load factor is n = (U0 q - w')/g = U0 q_ss/g, and alpha_ss = w_ss/U0, giving
  ``n/alpha = U0^2 q_ss / (g w_ss)`` [g/rad]. With Z_de = 0 this reduces to the textbook
  n/alpha = -U0 Z_w/g = (U0/g)/T_theta2 (Etkin & Reid 1996 §6.6; MIL-F-8785C guide,
  AFWAL-TR-81-3109); the steady-state form keeps the tail-lift (Z_de) contribution.
  n/alpha is an airframe property; for an augmented airplane it is taken from the bare airframe.
* CAP = omega_sp^2/(n/alpha) (Figs 1-3);
* |phi/beta|_d = |phi|/|beta| of the Dutch-roll eigenvector, beta = v/V in radians;
* roll-rate oscillation, sideslip excursion and time-to-bank from an exact (zero-order-hold)
  simulation of a step roll command, rudder fixed (a linear model has no pedal-free
  dynamics; "pedals free" is represented by pedals fixed at trim);
* flight-path stability dgamma/dV from the throttle-fixed steady state of a pitch-control step.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass, field
from typing import Any

import numpy as np
from scipy.linalg import expm

from fcsdesign import display, plotters
from fcsdesign.errors import RequirementError
from fcsdesign.requirements.core import LevelResult, worst_level
from fcsdesign.requirements.elos import LOESFit, fit_loes
from fcsdesign.requirements.mil_f_8785c import (
    HQMeasurements,
    evaluate_measurements,
    normalize_category,
    normalize_class,
    roll_performance_cells,
    roll_speed_range,
)

LN2 = math.log(2.0)
KT = 1852.0 / 3600.0  # m/s per knot
RHO_SL = 1.225  # kg/m^3, ISA sea level (equivalent airspeed)
_ROLL_INPUTS = ("delta_a_cmd", "delta_a", "p_cmd", "phi_cmd", "lateral_stick")
_PITCH_INPUTS = ("delta_e_cmd", "delta_e", "q_cmd", "theta_cmd", "nz_cmd", "pitch_stick")


def _labels(sys: Any, kind: str) -> list[str]:
    return list(getattr(sys, f"{kind}_labels", []) or [])


_PREFIXES = ("lateral", "longitudinal", "plant", "airframe", "aircraft")
_AIRFRAME = ("u", "w", "alpha", "q", "theta", "h", "v", "beta", "p", "r", "phi", "psi")


def _states(sys: Any) -> dict[str, int]:
    """Index of each airframe state by its canonical name, also when ``control.interconnect``
    prefixed it (``lateral_v``); the same rule as :func:`fcsdesign.analysis.modes.modes`."""
    names = _labels(sys, "state")
    index = {s: i for i, s in enumerate(names) if s in _AIRFRAME}
    for s in _AIRFRAME:
        if s in index:
            continue
        hits = [i for i, n in enumerate(names) if n.endswith("_" + s)]
        known = [i for i in hits if names[i][: -len(s) - 1] in _PREFIXES]
        if len(known) == 1 or (not known and len(hits) == 1):
            index[s] = (known or hits)[0]
    return index


def _axis(sys: Any) -> str:
    st = set(_states(sys))
    if {"p", "r", "phi"} <= st:
        return "lateral"
    if "q" in st and ({"w"} <= st or {"alpha"} <= st):
        return "longitudinal"
    raise RequirementError(
        f"closed loop with states {sorted(st)}; expected the airframe states "
        "(u, w, q, theta) or (v|beta, p, r, phi) among them")


def n_alpha(long_sys: Any, U0: float, g: float) -> tuple[float, float | None]:
    """(n/alpha [g/rad], 1/T_theta2 [1/s]) of the constant-speed short-period model.

    See the module docstring for the formula. ``long_sys`` has states w (or alpha), q and an
    input ``delta_e`` (or the first input).
    """
    st, ins = _states(long_sys), _labels(long_sys, "input")
    A, B = np.asarray(long_sys.A), np.asarray(long_sys.B)
    kw = st["w"] if "w" in st else st["alpha"]
    kq = st["q"]
    j = ins.index("delta_e") if "delta_e" in ins else 0
    idx = [kw, kq]
    Ar, br = A[np.ix_(idx, idx)], B[idx, j]
    if abs(np.linalg.det(Ar)) < 1e-14:
        raise RequirementError("constant-speed short-period matrix is singular; n/alpha undefined")
    w_ss, q_ss = -np.linalg.solve(Ar, br)
    alpha_ss = w_ss / U0 if "w" in st else w_ss
    if abs(alpha_ss) < 1e-15:
        raise RequirementError("steady angle of attack is zero for a pitch-control step")
    na = U0 * q_ss / (g * alpha_ss)
    # zero of q/delta_e in the same model: q/de = (b_q s + (a_qw b_w - a_ww b_q)) / det
    bw, bq = br
    inv_t = (Ar[1, 0] * bw - Ar[0, 0] * bq) / bq if abs(bq) > 1e-15 else None
    return float(na), (float(inv_t) if inv_t is not None else None)


def phi_beta(lat_sys: Any, eigenvalue: complex, V: float) -> float:
    """|phi/beta|_d: |phi|/|beta| of the Dutch-roll eigenvector (beta in rad)."""
    st = _states(lat_sys)
    A = np.asarray(lat_sys.A)
    lam, vecs = np.linalg.eig(A)
    k = int(np.argmin(np.abs(lam - eigenvalue)))
    vec = vecs[:, k]
    if "beta" in st:
        beta = vec[st["beta"]]
    elif "v" in st:
        beta = vec[st["v"]] / V
    else:
        raise RequirementError(f"lateral states {_labels(lat_sys, 'state')}; "
                               "expected 'v' or 'beta'")
    if abs(beta) < 1e-15:
        raise RequirementError("Dutch-roll eigenvector has no sideslip component")
    return float(abs(vec[st["phi"]]) / abs(beta))


def dgamma_dV(long_sys: Any, U0: float) -> float | None:
    """Throttle-fixed steady dgamma/dV for a pitch-control step, in deg/kt (§3.2.1.3)."""
    st, ins = _states(long_sys), _labels(long_sys, "input")
    if not {"u", "q", "theta"} <= set(st):
        return None
    A, B = np.asarray(long_sys.A), np.asarray(long_sys.B)
    j = ins.index("delta_e") if "delta_e" in ins else 0
    try:
        x = -np.linalg.solve(A, B[:, j])
    except np.linalg.LinAlgError:
        return None
    u = x[st["u"]]
    alpha = x[st["w"]] / U0 if "w" in st else x[st["alpha"]]
    gamma = x[st["theta"]] - alpha
    if abs(u) < 1e-15:
        return None
    return float(math.degrees(gamma / u) * KT)


def constant_speed(sys: Any) -> Any:
    """``sys`` with the speed state ``u`` (and altitude ``h``) held at zero (rows/columns removed).

    The short-term pitch response at constant speed, as used for the pitch equivalent system:
    the phugoid is removed, so it does not corrupt the match near 0.1 rad/s.
    """
    import control as ct

    st = _labels(sys, "state")
    ix = _states(sys)
    drop = {ix[k] for k in ("u", "h") if k in ix}
    keep = [i for i in range(len(st)) if i not in drop]
    if len(keep) == len(st):
        return sys
    A, B, C, D = (np.asarray(x, float) for x in (sys.A, sys.B, sys.C, sys.D))
    return ct.ss(A[np.ix_(keep, keep)], B[keep], C[:, keep], D, states=[st[i] for i in keep],
                 inputs=_labels(sys, "input"), outputs=_labels(sys, "output"))


@dataclass(frozen=True)
class RollStep:
    """Response to a unit step of a roll input (per unit input, SI, rad)."""

    t: np.ndarray
    p: np.ndarray
    phi: np.ndarray
    beta: np.ndarray
    sign: float  # +1 when the unit input rolls right

    def time_to_bank(self, bank_rad: float, scale: float = 1.0) -> float | None:
        """First time the bank change reaches ``bank_rad`` for an input of size ``scale``."""
        y = self.sign * scale * self.phi
        k = np.nonzero(y >= bank_rad)[0]
        if len(k) == 0:
            return None
        i = int(k[0])
        if i == 0:
            return 0.0
        t0, t1, y0, y1 = self.t[i - 1], self.t[i], y[i - 1], y[i]
        return float(t0 + (bank_rad - y0) * (t1 - t0) / (y1 - y0))


def roll_step(lat_sys: Any, input: str, V: float, t_final: float = 30.0,
              dt: float = 0.01) -> RollStep:
    """Exact ZOH simulation of a unit step on ``input``; reads p, phi, beta from the states."""
    st, ins = _states(lat_sys), _labels(lat_sys, "input")
    A, B = np.asarray(lat_sys.A, float), np.asarray(lat_sys.B, float)
    n = A.shape[0]
    j = ins.index(input)
    M = np.zeros((n + 1, n + 1))
    M[:n, :n], M[:n, n] = A * dt, B[:, j] * dt
    E = expm(M)
    Ad, bd = E[:n, :n], E[:n, n]
    steps = int(round(t_final / dt))
    X = np.zeros((steps + 1, n))
    for k in range(steps):
        X[k + 1] = Ad @ X[k] + bd
    t = np.arange(steps + 1) * dt
    p, phi = X[:, st["p"]], X[:, st["phi"]]
    beta = X[:, st["beta"]] if "beta" in st else X[:, st["v"]] / V
    big = np.nonzero(np.abs(p) > 1e-3 * np.max(np.abs(p)))[0]
    sign = float(np.sign(p[big[0]])) if len(big) else 1.0
    return RollStep(t, p, phi, beta, sign or 1.0)


def roll_rate_ratio(step: RollStep) -> tuple[float, bool]:
    """(p at the first minimum after the first peak / p at the first peak, bank reversed?)."""
    pp = step.sign * step.p
    reversed_ = bool(np.min(step.sign * step.phi) < -1e-6 * np.max(np.abs(step.phi)))
    d = np.diff(pp)
    peaks = np.nonzero((d[:-1] > 0) & (d[1:] <= 0))[0]
    if len(peaks) == 0:
        return 1.0, reversed_  # monotonic roll rate: no oscillation
    k = int(peaks[0]) + 1
    mins = np.nonzero((d[k:-1] < 0) & (d[k + 1:] >= 0))[0]
    m = k + int(mins[0]) + 1 if len(mins) else len(pp) - 1
    return float(pp[m] / pp[k]), reversed_


@dataclass(frozen=True)
class HQEvaluation:
    """MIL-F-8785C evaluation of one flight condition (see :func:`evaluate_condition`).

    ``ev.check("dutch_roll_damping")`` gives one requirement's row; in Jupyter the evaluation
    displays as the reports' compliance table, and ``ev.plot()`` draws its chart.

    Parameters
    ----------
    aircraft : str
        Aircraft name.
    condition : str
        Condition name.
    mil_class : {"I", "II-L", "II-C", "III", "IV"}
        Airplane class judged (§1.3).
    category : {"A", "B", "C"}
        Flight-phase category judged (§1.4).
    phase : str or None
        Flight-phase code (PA, CO, CR ...) for the phase-dependent rows.
    closed_loop : bool
        True when an augmented (closed-loop) system was judged.
    checks : tuple of LevelResult
        One row per requirement: id, clause, value and unit, Level (1, 2, 3, 4 = worse than
        Level 3, None = not evaluated), per-Level bounds, note.
    measurements : HQMeasurements
        The measured quantities (damping ratios, frequencies [rad/s], n/alpha [g/rad], time
        constants [s] ...).
    notes : tuple of str
        How each quantity was measured, in words.
    loes : tuple of LOESFit
        The equivalent-system matches used (``equivalent=True``).
    extras : dict of str to float or None
        Supporting numbers (1/T_theta2 [1/s], the Z_w approximation of n/alpha ...).
    closed_axes : tuple of str
        The axes judged closed loop.
    """

    aircraft: str
    condition: str
    mil_class: str
    category: str
    phase: str | None
    closed_loop: bool
    checks: tuple[LevelResult, ...]
    measurements: HQMeasurements
    notes: tuple[str, ...] = ()
    loes: tuple[LOESFit, ...] = ()
    extras: dict[str, float | None] = field(default_factory=dict)
    closed_axes: tuple[str, ...] = ()  # which axes were judged closed loop

    @property
    def level(self) -> int | None:
        """Worst Level over the applicable, evaluated requirements (4 = worse than Level 3)."""
        return worst_level(self.checks)

    def check(self, id: str) -> LevelResult:
        for c in self.checks:
            if c.id == id:
                return c
        raise RequirementError(f"requirement id = {id!r}; expected one of "
                               f"{[c.id for c in self.checks]}")

    def to_dict(self) -> dict[str, Any]:
        return {"aircraft": self.aircraft, "condition": self.condition, "class": self.mil_class,
                "category": self.category, "level": self.level,
                "requirements": [c.to_dict() for c in self.checks]}

    def __str__(self) -> str:
        lv = {None: "-", 4: ">3"}
        head = (f"MIL-F-8785C: {self.aircraft}, {self.condition} "
                f"({'closed' if self.closed_loop else 'open'} loop), Class {self.mil_class}, "
                f"Category {self.category}{', phase ' + self.phase if self.phase else ''}")
        rows = [("requirement", "clause", "value", "Level", "Level-1 bound", "note")]
        for c in self.checks:
            val = "-" if c.value is None else f"{c.value:.4g} {c.units}".strip()
            level = lv.get(c.level, str(c.level)) if c.applies else "n/a"
            rows.append((c.id, c.clause, val, level, c.bound_text(1) if c.applies else "-",
                         (c.note[:60] + "...") if len(c.note) > 63 else c.note))
        w = [max(len(r[i]) for r in rows) for i in range(5)]
        lines = [head]
        for i, r in enumerate(rows):
            lines.append("  ".join(x.ljust(w[k]) for k, x in enumerate(r[:5])) + "  " + r[5])
            if i == 0:
                lines.append("  ".join("-" * x for x in w))
        overall = self.level
        lines.append(f"Level of the condition: {lv.get(overall, overall)} (worst applicable)")
        lines += [f"note: {n}" for n in self.notes]
        return "\n".join(lines)

    def _repr_html_(self) -> str:  # Jupyter's rich display (fcsdesign.display)
        return display.hq_evaluation_html(self)

    def plot(self, *args: Any, **kwargs: Any) -> Any:
        """This result's figure, drawn by the plotting layer (:func:`fcsdesign.plotters.plot`).

        Parameters
        ----------
        *args, **kwargs
            Passed to :func:`fcsdesign.plotting.results.plot_hq` (``chart="dutch_roll"``,
            ``"roll_spiral"`` or ``"short_period"``; default from the axis).

        Returns
        -------
        matplotlib.figure.Figure
            A headless figure (Jupyter shows it; :func:`fcsdesign.plotting.save_figure` saves
            it).
        """
        return plotters.plot(self, *args, **kwargs)


def _modes(sys: Any) -> Any:
    from fcsdesign.analysis.modes import modes  # the foundation's identification

    return modes(sys)


def _real_roots(mode: Any) -> list[float]:
    return [float(e.real) for e in (mode.eigenvalues if mode else ()) if abs(e.imag) < 1e-12]


def _coupled_mode(table: Any) -> Any:
    for m in table.all:
        if "roll_spiral_coupled" in m.flags:
            return m
    return None


@dataclass
class _Acc:
    """Measurements, notes and matches gathered while evaluating one condition."""

    m: dict[str, Any] = field(default_factory=dict)
    extras: dict[str, float | None] = field(default_factory=dict)
    notes: list[str] = field(default_factory=list)
    loes: list[LOESFit] = field(default_factory=list)


def _measure_longitudinal(acc: _Acc, sys: Any, airframe: Any, U0: float, g: float,
                          equivalent: bool, pitch_input: str | None) -> None:
    m, extras = acc.m, acc.extras
    t = _modes(sys)
    sp, ph = t.short_period, t.phugoid
    if sp is not None:
        m["sp_zeta"], m["sp_omega_n"] = sp.zeta, sp.omega_n
    if ph is not None:
        roots = _real_roots(ph)
        if len(roots) == 2 and roots[0] * roots[1] < 0:
            m["ph_t_double"] = LN2 / max(roots)
        else:
            m["ph_zeta"], m["ph_omega_n"] = ph.zeta, ph.omega_n
    divergent = [r for mm in t.all if mm is not t.short_period for r in _real_roots(mm)
                 if r > 1e-9]
    if divergent:
        m["speed_stable"] = False
        m["speed_t_double"] = LN2 / max(divergent)
    if airframe is not None:
        na, inv_t = n_alpha(airframe, U0, g)
        m["n_alpha"] = na
        extras["inv_T_theta2"] = inv_t
        st = _states(airframe)
        if "w" in st:  # textbook approximation n/alpha = -U0 Z_w/g (Z_de neglected)
            kw = st["w"]
            extras["n_alpha_zw_approx"] = float(-U0 * np.asarray(airframe.A)[kw, kw] / g)
        m["dgamma_dV_deg_per_kt"] = dgamma_dV(airframe, U0)
    if not equivalent:
        return
    ins = _labels(sys, "input")
    pin = pitch_input or next((i for i in _PITCH_INPUTS if i in ins), None)
    if pin is None or "q" not in _labels(sys, "output"):
        raise RequirementError(f"closed loop inputs {ins}; expected a pitch input "
                               f"({', '.join(_PITCH_INPUTS)}) and an output 'q'")
    x0 = {"zeta": m.get("sp_zeta") or 0.5, "omega_n": m.get("sp_omega_n") or 1.0,
          "inv_T_theta2": extras.get("inv_T_theta2") or 0.5, "tau": 0.02}
    fit = fit_loes(constant_speed(sys), "pitch", input=pin, output="q", x0=x0)
    acc.loes.append(fit)
    m["sp_zeta"], m["sp_omega_n"] = fit.params["zeta"], fit.params["omega_n"]
    m["tau_e"] = fit.tau_e
    acc.notes.append("short period judged on the equivalent system (3.1.12), matched to q/"
                     f"{pin} at constant speed (u held): {fit}")


def _measure_lateral_modes(acc: _Acc, sys: Any, V: float, equivalent: bool) -> Any:
    """Dutch roll, roll, spiral (or roll-spiral) from the modes; returns the Dutch-roll Mode."""
    m = acc.m
    t = _modes(sys)
    dr = t.dutch_roll
    if dr is not None:
        m["dr_zeta"], m["dr_omega_n"] = dr.zeta, dr.omega_n
        m["dr_phi_beta"] = phi_beta(sys, dr.eigenvalues[0], V)
    coupled = _coupled_mode(t)
    if coupled is not None and t.spiral is None:
        m["roll_spiral_coupled"] = True
        m["roll_spiral_zeta_omega_n"] = coupled.zeta * coupled.omega_n
        return dr
    roll = t.roll if t.roll is not None else coupled
    if roll is not None and roll.time_constant is not None:
        m["roll_tau"] = roll.time_constant
    elif roll is not None and roll.zeta and roll.omega_n:
        # roll root paired with a controller state (spiral intact): envelope time constant
        m["roll_tau"] = 1.0 / (roll.zeta * roll.omega_n)
        if not equivalent:
            acc.notes.append("roll root is paired with a controller state (a complex pair "
                             f"{roll.eigenvalues[0]:.4g}) while the spiral is separate: tau_R "
                             "taken as 1/(zeta omega_n) of that pair; use equivalent=True for "
                             "the 3.1.12 equivalent-system value")
    if t.spiral is not None:
        lam = _real_roots(t.spiral)
        if lam and lam[0] > 1e-12:
            m["spiral_stable"] = False
            m["spiral_t_double"] = LN2 / lam[0]
        else:
            m["spiral_stable"] = True
            m["spiral_t_half"] = LN2 / -lam[0] if lam and lam[0] < 0 else None
    return dr


def _lateral_equivalent(acc: _Acc, sys: Any, rin: str | None) -> None:
    m = acc.m
    if rin is None or "phi" not in _labels(sys, "output"):
        raise RequirementError(f"closed loop inputs {_labels(sys, 'input')}; expected a roll "
                               f"input ({', '.join(_ROLL_INPUTS)}) and an output 'phi'")
    seed = {"zeta_d": m.get("dr_zeta"), "omega_d": m.get("dr_omega_n"),
            "inv_tau_R": 1 / m["roll_tau"] if m.get("roll_tau") else None,
            "zeta_phi": m.get("dr_zeta"), "omega_phi": m.get("dr_omega_n"), "inv_T_s": 0.01}
    fit = fit_loes(sys, "lateral", input=rin, output="phi",
                   x0={k: v for k, v in seed.items() if v and v > 0} | {"tau": 0.0})
    acc.loes.append(fit)
    q = fit.params
    m.update(dr_zeta=q["zeta_d"], dr_omega_n=q["omega_d"], roll_tau=1 / q["inv_tau_R"],
             roll_spiral_coupled=False, roll_spiral_zeta_omega_n=None, tau_e_roll=q["tau"],
             spiral_t_double=LN2 / -q["inv_T_s"] if q["inv_T_s"] < 0 else None,
             spiral_t_half=LN2 / q["inv_T_s"] if q["inv_T_s"] > 0 else None,
             spiral_stable=q["inv_T_s"] >= 0)
    acc.extras["lateral_loes_cost"] = fit.cost
    acc.notes.append(f"lateral modes judged on the equivalent system (3.1.12): {fit}")


def _measure_roll_step(acc: _Acc, sys: Any, rin: str, V: float, dr: Any, cls: str, cat: str,
                       speed_range: str | dict[int, str] | None,
                       roll_input_max: float | None) -> None:
    """Roll-rate oscillation, sideslip excursion and time to bank from a step roll command."""
    m = acc.m
    td = 2 * math.pi / (dr.omega_n * math.sqrt(1 - dr.zeta**2)) if (
        dr is not None and dr.omega_n and dr.zeta is not None and dr.zeta < 1) else 0.0
    step = roll_step(sys, rin, V, t_final=max(30.0, 3 * td))
    m["roll_rate_ratio"], m["roll_reversal"] = roll_rate_ratio(step)
    cells = roll_performance_cells(
        cls, cat, speed_range[1] if isinstance(speed_range, dict) else speed_range)
    key = min(cells, key=lambda k: cells[k]["level_1"] / cells[k]["bank_deg"])
    c1 = cells[key]
    phi_t = step.sign * float(np.interp(c1["level_1"], step.t, step.phi))
    # k: roll performance per unit input over the Level-1 requirement (3.3.2.4)
    k_ratio = phi_t / math.radians(c1["bank_deg"])
    win = step.t <= max(2.0, td / 2)  # 2 s or half a Dutch-roll period, whichever is greater
    b = step.sign * step.beta[win]
    m["sideslip_adverse_deg"] = abs(math.degrees(max(float(np.max(b)), 0.0)) / k_ratio)
    m["sideslip_proverse_deg"] = abs(math.degrees(max(float(-np.min(b)), 0.0)) / k_ratio)
    acc.extras["sideslip_k_per_unit_input"] = float(k_ratio)
    if roll_input_max is not None:
        banks = {float(c["bank_deg"]) for c in roll_performance_cells(cls, cat).values()}
        m["bank_times_s"] = {bk: step.time_to_bank(math.radians(bk), roll_input_max)
                             for bk in sorted(banks)}
    acc.notes.append(f"roll step on '{rin}', rudder fixed; sideslip normalised by k for "
                     f"{c1['bank_deg']:g} deg in {c1['level_1']:g} s (Level 1, range {key})")


def evaluate_condition(aircraft: Any, condition: str | None = None, mil_class: str | None = None,
                       category: str | None = None, closed_loop: Any = None, *,
                       phase: str | None = None, speed_range: str | None = None,
                       envelope: dict[str, float] | None = None,
                       roll_input_max: float | None = None, equivalent: bool = False,
                       pitch_input: str | None = None) -> HQEvaluation:
    """Evaluate MIL-F-8785C at one condition of ``aircraft`` (an Aircraft or a data-file path).

    Every requirement of the catalogue (``docs/requirements``: short-period, phugoid, Dutch
    roll, roll and spiral modes, roll-rate oscillation, sideslip excursions, roll performance
    ...) is evaluated from the linear model, controls fixed; the Level of the condition is the
    worst applicable one (§1.5, §3.1.10).

    Parameters
    ----------
    aircraft : Aircraft or str or pathlib.Path
        The aircraft, or its data file.
    condition : str, optional
        Condition name (default: the first in the file).
    mil_class : {"I", "II-L", "II-C", "III", "IV"}, optional
        Airplane class (default: the file's).
    category : {"A", "B", "C"}, optional
        Flight-phase category (default: the file's).
    closed_loop : control.StateSpace or sequence of them, optional
        An augmented airplane (a named StateSpace whose airframe states keep their names), or
        one longitudinal and one lateral; the other axis is judged open loop.
    phase : str, optional
        Flight-phase code (PA, CO ...) for the phase-dependent rows.
    speed_range : str, optional
        Roll-performance speed range (Class III: L/M/H, Class IV: VL/L/M/H).
    envelope : dict of str to float, optional
        ``{V_min, V_max, Vo_min, Vo_max}`` equivalent airspeeds [m/s], from which the speed
        range of each Level is found (§3.3.4.1-2; the condition's EAS = V sqrt(rho/1.225)).
    roll_input_max : float, optional
        Maximum roll-control deflection [rad] for the time-to-bank check (without it that
        check is "not computable").
    equivalent : bool
        Judge the closed-loop axes on equivalent low-order matches (§3.1.12): pitch q over
        ``pitch_input`` at constant speed, lateral phi over the roll input; this also gives
        the equivalent time delays (Table XIV).
    pitch_input : str, optional
        The pitch input of the equivalent-system match (default: the first of delta_e_cmd,
        delta_e, q_cmd, theta_cmd ... found).

    Returns
    -------
    HQEvaluation
        One row per requirement with its value, unit, Level and clause; ``.level`` the worst.

    Raises
    ------
    RequirementError
        When a closed loop lacks the airframe states, or an option cannot be honoured.

    Examples
    --------
    >>> import fcsdesign
    >>> from fcsdesign.bundled import aircraft_file
    >>> ev = fcsdesign.evaluate_condition(aircraft_file())
    >>> ev.check("dutch_roll_damping").level  # zeta_d 0.035 < 0.08 (Table VI, Class III)
    3
    """
    from fcsdesign.aircraft import load_aircraft
    from fcsdesign.plant import lateral, longitudinal

    if isinstance(aircraft, (str, bytes)) or hasattr(aircraft, "__fspath__"):
        aircraft = load_aircraft(aircraft)
    cond = aircraft.condition(condition)
    phase = phase or getattr(cond, "flight_phase", None) or getattr(cond, "phase", None)
    cls = normalize_class(mil_class or aircraft.mil_class)
    cat = normalize_category(category or aircraft.category)
    loops: Sequence[Any] = () if closed_loop is None else (
        closed_loop if isinstance(closed_loop, (list, tuple)) else (closed_loop,))
    cl = {_axis(s): s for s in loops}
    if equivalent and not cl:
        raise RequirementError("equivalent=True needs a closed loop (closed_loop=...)")
    acc = _Acc(notes=["controls fixed only: the linear model has no feel-system or "
                      "free-control dynamics"])
    if envelope is not None and cls in ("III", "IV"):
        try:
            speed_range, rng_note = roll_speed_range(
                cls, cond.V * math.sqrt(cond.rho / RHO_SL), envelope["V_min"],
                envelope["V_max"], envelope["Vo_min"], envelope["Vo_max"])
        except KeyError as exc:
            raise RequirementError(f"envelope = {envelope!r}; expected keys V_min, V_max, "
                                   "Vo_min, Vo_max (equivalent airspeeds, m/s)") from exc
        acc.notes.append(f"roll-performance speed ranges by Level: {speed_range}"
                         + (f" ({rng_note})" if rng_note else ""))
    long_ol = longitudinal(aircraft, cond.name) if cond.has("longitudinal") else None
    lat_ol = lateral(aircraft, cond.name) if cond.has("lateral") else None
    long_sys = cl.get("longitudinal", long_ol)
    lat_sys = cl.get("lateral", lat_ol)
    if "longitudinal" in cl:
        acc.notes.append("longitudinal: closed loop; n/alpha from the bare airframe")
    if "lateral" in cl:
        acc.notes.append("lateral-directional: closed loop")
    if long_sys is not None:
        _measure_longitudinal(acc, long_sys, long_ol, cond.U0, cond.g,
                              equivalent and "longitudinal" in cl, pitch_input)
    if lat_sys is not None:
        lat_eq = equivalent and "lateral" in cl
        dr = _measure_lateral_modes(acc, lat_sys, cond.V, lat_eq)
        rin = next((i for i in _ROLL_INPUTS if i in _labels(lat_sys, "input")), None)
        if lat_eq:
            _lateral_equivalent(acc, lat_sys, rin)
        if rin is not None:
            _measure_roll_step(acc, lat_sys, rin, cond.V, dr, cls, cat, speed_range,
                               roll_input_max)
    meas = HQMeasurements(**acc.m)
    checks = evaluate_measurements(meas, cls, cat, phase, speed_range)
    return HQEvaluation(aircraft.name, cond.name, cls, cat, phase, bool(cl), checks, meas,
                        tuple(acc.notes), tuple(acc.loes), acc.extras, tuple(sorted(cl)))


def hq_report(path: str, condition: str | None = None, mil_class: str | None = None,
              category: str | None = None, as_json: bool = False) -> str:
    """What ``fcsdesign hq FILE [--condition] [--class] [--category] [--json]`` prints.

    Class and category default from the file. JSON: :meth:`HQEvaluation.to_dict` (schema in
    docs/hq-json.md), indented, strict (no NaN).
    """
    import json

    ev = evaluate_condition(path, condition, mil_class, category)
    return json.dumps(ev.to_dict(), indent=2, allow_nan=False) if as_json else str(ev)
