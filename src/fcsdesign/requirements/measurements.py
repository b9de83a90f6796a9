"""What the MIL-F-8785C evaluation measures on a linear model (controls fixed).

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

:func:`fcsdesign.requirements.evaluate.evaluate_condition` gathers these into
:class:`~fcsdesign.requirements.mil_f_8785c.HQMeasurements` and judges them.
"""


from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Any

import numpy as np
from scipy.integrate import cumulative_trapezoid

from fcsdesign.analysis.modes import modes
from fcsdesign.analysis.time import zoh_states
from fcsdesign.conventions import airframe_states
from fcsdesign.errors import RequirementError
from fcsdesign.requirements.elos import LOESFit, fit_loes
from fcsdesign.requirements.mil_f_8785c import (
    roll_performance_cells,
)

LN2 = math.log(2.0)
KT = 1852.0 / 3600.0  # m/s per knot
RHO_SL = 1.225  # kg/m^3, ISA sea level (equivalent airspeed)
ROLL_INPUTS = ("delta_a_cmd", "delta_a", "p_cmd", "phi_cmd", "lateral_stick")
PITCH_INPUTS = ("delta_e_cmd", "delta_e", "q_cmd", "theta_cmd", "nz_cmd", "pitch_stick")


def labels(sys: Any, kind: str) -> list[str]:
    return list(getattr(sys, f"{kind}_labels", []) or [])


def airframe_index(sys: Any) -> dict[str, int]:
    """Index of each airframe state (the package's one rule:
    :func:`fcsdesign.conventions.airframe_states`)."""
    return airframe_states(labels(sys, "state"))


def loop_axis(sys: Any) -> str:
    st = set(airframe_index(sys))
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
    st, ins = airframe_index(long_sys), labels(long_sys, "input")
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


def phi_beta(lat_sys: Any, eigenvalue: complex, V: float,
             eigen: tuple[np.ndarray, np.ndarray] | None = None) -> float:
    """|phi/beta|_d: |phi|/|beta| of the Dutch-roll eigenvector (beta in rad); ``eigen``:
    ``numpy.linalg.eig`` of the system's A when already computed."""
    st = airframe_index(lat_sys)
    lam, vecs = np.linalg.eig(np.asarray(lat_sys.A)) if eigen is None else eigen
    k = int(np.argmin(np.abs(lam - eigenvalue)))
    vec = vecs[:, k]
    if "beta" in st:
        beta = vec[st["beta"]]
    elif "v" in st:
        beta = vec[st["v"]] / V
    else:
        raise RequirementError(f"lateral states {labels(lat_sys, 'state')}; "
                               "expected 'v' or 'beta'")
    if abs(beta) < 1e-15:
        raise RequirementError("Dutch-roll eigenvector has no sideslip component")
    return float(abs(vec[st["phi"]]) / abs(beta))


def dgamma_dV(long_sys: Any, U0: float) -> float | None:
    """Throttle-fixed steady dgamma/dV for a pitch-control step, in deg/kt (§3.2.1.3)."""
    st, ins = airframe_index(long_sys), labels(long_sys, "input")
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

    st = labels(sys, "state")
    ix = airframe_index(sys)
    drop = {ix[k] for k in ("u", "h") if k in ix}
    keep = [i for i in range(len(st)) if i not in drop]
    if len(keep) == len(st):
        return sys
    A, B, C, D = (np.asarray(x, float) for x in (sys.A, sys.B, sys.C, sys.D))
    return ct.ss(A[np.ix_(keep, keep)], B[keep], C[:, keep], D, states=[st[i] for i in keep],
                 inputs=labels(sys, "input"), outputs=labels(sys, "output"))


@dataclass(frozen=True)
class RollStep:
    """Response to a unit step of a roll input (per unit input, SI, rad)."""

    t: np.ndarray
    p: np.ndarray
    phi: np.ndarray
    beta: np.ndarray
    sign: float  # +1 when the unit input rolls right

    def bank(self, scale: float = 1.0, rate: float | None = None) -> np.ndarray:
        """φ for an input of size ``scale``: abrupt, or rising at ``rate`` [1/s] (a rate-limited
        surface) to ``scale``; by superposition, rate [Φ(t) − Φ(t − scale/rate)] with Φ the
        integral of the unit-step response."""
        if rate is None or scale / rate <= self.t[1] - self.t[0]:
            return scale * self.phi
        integral = cumulative_trapezoid(self.phi, self.t, initial=0.0)
        return rate * (integral - np.interp(self.t - scale / rate, self.t, integral, left=0.0))

    def time_to_bank(self, bank_rad: float, scale: float = 1.0,
                     rate: float | None = None) -> float | None:
        """First time the bank change reaches ``bank_rad`` for an input of size ``scale``
        (applied abruptly, or at ``rate``)."""
        y = self.sign * self.bank(scale, rate)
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
    st, ins = airframe_index(lat_sys), labels(lat_sys, "input")
    A, B = np.asarray(lat_sys.A, float), np.asarray(lat_sys.B, float)
    j = ins.index(input)
    steps = int(round(t_final / dt))
    X = zoh_states(A, B[:, j], np.arange(steps + 1) * dt)
    bad = np.flatnonzero(~np.all(np.abs(X) < 1e12, axis=1))  # a divergent loop: cut there
    if bad.size:
        X = X[: bad[0]]
    t = np.arange(len(X)) * dt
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


def _modes(sys: Any, open_loop: Any = None) -> Any:
    return modes(sys, open_loop=open_loop)


def _real_roots(mode: Any) -> list[float]:
    return [float(e.real) for e in (mode.eigenvalues if mode else ()) if abs(e.imag) < 1e-12]


def _coupled_mode(table: Any) -> Any:
    for m in table.all:
        if "roll_spiral_coupled" in m.flags:
            return m
    return None


@dataclass
class Measured:
    """Measurements, notes and matches gathered while evaluating one condition."""

    m: dict[str, Any] = field(default_factory=dict)
    extras: dict[str, float | None] = field(default_factory=dict)
    notes: list[str] = field(default_factory=list)
    loes: list[LOESFit] = field(default_factory=list)
    divergent: list[tuple[str, complex]] = field(default_factory=list)  # judged by no check


def measure_longitudinal(acc: Measured, sys: Any, airframe: Any, U0: float, g: float,
                          equivalent: bool, pitch_input: str | None,
                          open_loop: Any = None, table: Any = None) -> None:
    """Short period, phugoid, speed stability, n/alpha and flight-path stability of the
    longitudinal ``sys`` (modes named by continuity with ``open_loop``, or given as ``table``,
    a :class:`~fcsdesign.analysis.modes.ModeTable` of ``sys``)."""
    m, extras = acc.m, acc.extras
    t = _modes(sys, open_loop) if table is None else table
    sp, ph = t.short_period, t.phugoid
    if sp is not None:
        roots = _real_roots(sp)
        if len(roots) == 2 and roots[0] * roots[1] < 0:  # negative stiffness: divergent
            m["sp_t_double"], m["sp_roots"] = LN2 / max(roots), tuple(sorted(roots))
        else:
            m["sp_zeta"], m["sp_omega_n"] = sp.zeta, sp.omega_n
    if ph is not None:
        roots = _real_roots(ph)
        if len(roots) == 2 and max(roots) > 0:  # aperiodic and divergent: the fastest root
            m["ph_t_double"] = LN2 / max(roots)
        else:
            m["ph_zeta"], m["ph_omega_n"] = ph.zeta, ph.omega_n
    elif any("speed_divergence" in mm.flags for mm in t.other):
        m["phugoid_note"] = ("no phugoid oscillation: the long-period roots are real, one "
                             "divergent (an aperiodic speed divergence, e.g. a transonic tuck "
                             "with M_u < 0), judged by speed_stability (3.2.1.1)")
    divergent = [r for mm in t.all if mm is not t.short_period for r in _real_roots(mm)
                 if r > 1e-9]
    if divergent:
        m["speed_stable"] = False
        m["speed_t_double"] = LN2 / max(divergent)
    acc.divergent += [("other", e) for mm in t.other for e in mm.eigenvalues
                      if e.real > 1e-9 and abs(e.imag) > 1e-9 and e.imag > 0]
    if airframe is not None:
        try:
            na, inv_t = n_alpha(airframe, U0, g)
        except RequirementError as exc:
            m["n_alpha_note"] = f"n/alpha undefined: {exc}"
        else:
            m["n_alpha"] = na
            extras["inv_T_theta2"] = inv_t
        st = airframe_index(airframe)
        if "w" in st:  # textbook approximation n/alpha = -U0 Z_w/g (Z_de neglected)
            kw = st["w"]
            extras["n_alpha_zw_approx"] = float(-U0 * np.asarray(airframe.A)[kw, kw] / g)
        m["dgamma_dV_deg_per_kt"] = dgamma_dV(airframe, U0)
    if not equivalent:
        return
    ins = labels(sys, "input")
    pin = pitch_input or next((i for i in PITCH_INPUTS if i in ins), None)
    if pin is None or "q" not in labels(sys, "output"):
        raise RequirementError(f"closed loop inputs {ins}; expected a pitch input "
                               f"({', '.join(PITCH_INPUTS)}) and an output 'q'")
    x0 = {"zeta": m.get("sp_zeta") or 0.5, "omega_n": m.get("sp_omega_n") or 1.0,
          "inv_T_theta2": extras.get("inv_T_theta2") or 0.5, "tau": 0.02}
    fit = fit_loes(constant_speed(sys), "pitch", input=pin, output="q", x0=x0)
    acc.loes.append(fit)
    m["sp_zeta"], m["sp_omega_n"] = fit.params["zeta"], fit.params["omega_n"]
    m["tau_e"] = fit.tau_e
    acc.notes.append("short period judged on the equivalent system (3.1.12), matched to q/"
                     f"{pin} at constant speed (u held): {fit}")


def measure_lateral_modes(acc: Measured, sys: Any, V: float, equivalent: bool,
                           open_loop: Any = None, table: Any = None,
                           eigen: tuple[np.ndarray, np.ndarray] | None = None) -> Any:
    """Dutch roll, roll, spiral (or roll-spiral) from the modes (named by continuity with
    ``open_loop``, or given as ``table``, with ``eigen`` the eigendecomposition of ``sys.A``
    when already computed); returns the Dutch-roll Mode."""
    m = acc.m
    t = _modes(sys, open_loop) if table is None else table
    dr = t.dutch_roll
    acc.divergent += [(mm.name, e) for mm in t.other for e in mm.eigenvalues
                      if e.real > 1e-9 and e.imag >= 0]
    if dr is not None:
        m["dr_zeta"], m["dr_omega_n"] = dr.zeta, dr.omega_n
        try:
            m["dr_phi_beta"] = phi_beta(sys, dr.eigenvalues[0], V, eigen)
        except RequirementError as exc:
            acc.notes.append(f"|phi/beta| of the Dutch roll undefined ({exc})")
        if dr.zeta is None or dr.omega_n is None:  # two real roots, one divergent
            acc.divergent += [("dutch_roll", e) for e in dr.eigenvalues if e.real > 1e-9]
            m["dr_zeta"] = m["dr_omega_n"] = None
    coupled = _coupled_mode(t)
    if coupled is not None and t.spiral is None:
        m["roll_spiral_coupled"] = True
        m["roll_spiral_zeta_omega_n"] = coupled.zeta * coupled.omega_n
        return dr
    roll = t.roll if t.roll is not None else coupled
    if roll is not None and len(roll.eigenvalues) == 1 and roll.eigenvalues[0].real > 1e-12:
        m["roll_t_double"] = LN2 / roll.eigenvalues[0].real
    elif roll is not None and roll.time_constant is not None:
        m["roll_tau"] = roll.time_constant
    elif roll is not None and roll.zeta and roll.omega_n:
        # roll root paired with a controller state (spiral intact): envelope time constant
        if roll.zeta * roll.omega_n > 0:
            m["roll_tau"] = 1.0 / (roll.zeta * roll.omega_n)
        else:
            m["roll_t_double"] = LN2 / abs(roll.eigenvalues[0].real or 1e-300)
        if not equivalent:
            acc.notes.append("roll root is paired with a controller state (a complex pair "
                             f"{roll.eigenvalues[0]:.4g}) while the spiral is separate: tau_R "
                             "taken as 1/(zeta omega_n) of that pair; use equivalent=True for "
                             "the 3.1.12 equivalent-system value")
    if t.spiral is not None:
        lam = [e.real for e in t.spiral.eigenvalues]  # the real part (an oscillatory spiral)
        if lam and lam[0] > 1e-12:
            m["spiral_stable"] = False
            m["spiral_t_double"] = LN2 / lam[0]
        else:
            m["spiral_stable"] = True
            m["spiral_t_half"] = LN2 / -lam[0] if lam and lam[0] < 0 else None
    return dr


def measure_lateral_equivalent(acc: Measured, sys: Any, rin: str | None) -> None:
    m = acc.m
    if rin is None or "phi" not in labels(sys, "output"):
        raise RequirementError(f"closed loop inputs {labels(sys, 'input')}; expected a roll "
                               f"input ({', '.join(ROLL_INPUTS)}) and an output 'phi'")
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


def measure_roll_step(acc: Measured, sys: Any, rin: str, V: float, dr: Any, cls: str, cat: str,
                       speed_range: str | dict[int, str] | None,
                       roll_input_max: float | None, roll_rate_max: float | None = None) -> None:
    """Roll-rate oscillation, sideslip excursion and time to bank from a step roll command."""
    m = acc.m
    td = 2 * math.pi / (dr.omega_n * math.sqrt(1 - dr.zeta**2)) if (
        dr is not None and dr.omega_n and dr.zeta is not None and abs(dr.zeta) < 1) else 0.0
    step = roll_step(sys, rin, V, t_final=min(max(30.0, 3 * td), 300.0))
    if len(step.t) < 3 or not np.max(np.abs(step.p)) > 1e-12:
        m["roll_step_note"] = (f"the roll input '{rin}' gives no roll rate" if len(step.t) >= 3
                               else "the roll-step response diverges at once")
        m["roll_performance_note"] = m["roll_step_note"]
        return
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
    if k_ratio > 0:
        m["sideslip_adverse_deg"] = abs(math.degrees(max(float(np.max(b)), 0.0)) / k_ratio)
        m["sideslip_proverse_deg"] = abs(math.degrees(max(float(-np.min(b)), 0.0)) / k_ratio)
    acc.extras["sideslip_k_per_unit_input"] = float(k_ratio)
    if roll_input_max is not None:
        banks = {float(c["bank_deg"]) for c in roll_performance_cells(cls, cat).values()}
        m["bank_times_s"] = {bk: step.time_to_bank(math.radians(bk), roll_input_max,
                                                   roll_rate_max) for bk in sorted(banks)}
        how = ("abruptly" if roll_rate_max is None else
               f"at {math.degrees(roll_rate_max):.4g} deg/s")
        acc.notes.append(f"roll performance (3.3.4): '{rin}' of "
                         f"{math.degrees(roll_input_max):.4g} deg applied {how}, rudder fixed")
    acc.notes.append(f"roll step on '{rin}', rudder fixed; sideslip normalised by k for "
                     f"{c1['bank_deg']:g} deg in {c1['level_1']:g} s (Level 1, range {key})")


