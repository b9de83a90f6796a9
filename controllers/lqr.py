"""Pitch-attitude command by LQI (LQR with integral action), B-747 cruise by default.

Requirements (stated here, checked by ``fcsdesign check`` and on every run):
  * at the plant input (elevator actuator command ``delta_e_cmd``), loop broken there: phase
    margin >= 60 deg and gain margin from -6 dB to +inf — the LQR guarantee (Safonov &
    Athans 1977), which holds because the actuator is in the design model and the surface
    position is fed back; it also covers MIL-F-9490D §3.1.3.6 (6 dB / 45 deg);
  * closed-loop poles with zeta >= 0.3 (phugoid suppressed, as the classical design);
  * a 5 deg pitch-attitude step: overshoot <= 10 %, 5 %-settling <= 10 s, no steady-state
    error (< 1 %), elevator within +-20 deg (0.349 rad).
Gains: u = -K [u, w, q, theta, delta_e, xi_theta] with xi_theta = integral of (theta -
theta_cmd), K from the continuous ARE with Bryson's-rule weights (max excursions: u, w 5 m/s,
q 5 deg/s, theta 5 deg, delta_e 20 deg, xi_theta 2 deg s; elevator command 20 deg). The
same elevator actuator 1/(0.05 s + 1) and the same manoeuvre as controllers/pitch_attitude.py,
whose classical design (fcsdesign.tuning.pitch: k_q by root locus, then k_p, k_i by a grid
search; the first guess that controllers/pitch_attitude.py then tunes) is built and compared
(step metrics, elevator usage, margins at delta_e_cmd).
Override an entry of K with ``--gain k_de_q=-2`` (names ``k_de_<state>``).

``lateral_design()`` (same module, evaluated by the tests and ``fcsdesign check`` callers
that ask for it) is the bank-angle LQI flown through control allocation: virtual controls
(roll and yaw acceleration) -> weighted pseudo-inverse -> ailerons, spoilers, rudder (the
3-surface effector model of fcsdesign.analysis.allocation), with the OSQP allocator and
its position/rate limits demonstrated on a 30 deg bank command.

    python controllers/lqr.py [AIRCRAFT_FILE] [--condition NAME] [--gain k_de_q=0]
"""

from __future__ import annotations

import math
import sys
from pathlib import Path

import numpy as np

from fcsdesign import lateral, longitudinal
from fcsdesign.analysis.allocation import (
    ControlAllocator,
    lateral_three_surface,
    pseudo_inverse,
    simulate_allocated,
    three_surface_plant,
)
from fcsdesign.analysis.loops import break_loop
from fcsdesign.analysis.margins import margins
from fcsdesign.analysis.time import step, step_metrics
from fcsdesign.architectures.lqr import lqr_architecture, lqr_design, virtual_plant
from fcsdesign.architectures.pitch_attitude import pitch_attitude
from fcsdesign.design import (
    Demonstration,
    Design,
    MarginSpec,
    PoleSpec,
    ResponseSpec,
    resolve_aircraft,
)
from fcsdesign.errors import FcsError
from fcsdesign.runner import run
from fcsdesign.tuning.pitch import pitch_attitude_tuning
from fcsdesign.tuning.template import DesignTemplate
from fcsdesign.tuning.tuner import Gain, Soft, crossover_frequency

STEP = math.radians(5.0)
ELEVATOR_LIMIT = math.radians(20.0)
ACTUATOR_TAU = 0.05
X_MAX = {"u": 5.0, "w": 5.0, "q": math.radians(5.0), "theta": math.radians(5.0),
         "delta_e": math.radians(20.0), "xi_theta": math.radians(2.0)}
U_MAX = {"delta_e": math.radians(20.0)}
LQR_SOURCE = ("LQR guarantee at the plant input: PM >= 60 deg, GM -6 dB..inf (Safonov & "
              "Athans, IEEE TAC 22(2), 1977)")


GAINS = (Gain("theta_max", math.radians(0.5), math.radians(30.0), "log", "rad"),
         Gain("xi_theta_max", math.radians(0.1), math.radians(30.0), "log", "rad s"))


def lqi(plant, g):
    """The LQI gain for the Bryson maxima ``g`` (theta_max, xi_theta_max; the rest X_MAX)."""
    x_max = {**X_MAX, "theta": g["theta_max"], "xi_theta": g["xi_theta_max"]}
    return lqr_design(plant, ("delta_e",), ("theta",), x_max=x_max, u_max=U_MAX,
                      actuator_tau=ACTUATOR_TAU)


def architecture(plant, g):
    """The LQI loop; ``k_de_<state>`` entries of ``g`` replace entries of K (no longer
    optimal: a detuned check)."""
    gain = lqi(plant, g)
    k = {n: v for n, v in g.items() if n.startswith("k_de_")}
    return lqr_architecture(plant, gain.with_gains(k) if k else gain)


def requirements(plant):
    return (
        MarginSpec(gm_db=6.0, pm_deg=60.0, loops=("delta_e_cmd",), source=LQR_SOURCE),
        PoleSpec(min_zeta=0.3, min_sigma=0.0,
                 description="phugoid suppressed (closed-loop poles)",
                 source="UC3M notes, 'Phugoid suppression' (after Etkin & Reid 1996 "
                        "Fig. 8.5): attitude hold suppresses the phugoid"),
        ResponseSpec("theta_step", "theta", max_overshoot_pct=10.0, max_settling_time=10.0,
                     max_steady_state_error=0.01, source="design target"),
        ResponseSpec("theta_step", "delta_e", max_abs=ELEVATOR_LIMIT,
                     source="elevator travel +-20 deg"),
    )


def demonstrations(plant):
    return (Demonstration("theta_step", "theta_cmd", ("theta", "delta_e", "q"), amplitude=STEP,
                          duration=60.0, description="5 deg pitch-attitude step"),)


def notes(design):
    arch = design.architecture
    overridden = any(k.startswith("k_de_") for k in (design.tuning.overrides if design.tuning
                                                     else {}))
    g = design.tuning.gains if design.tuning else {}
    maxima = {**X_MAX, "theta": g.get("theta_max"), "xi_theta": g.get("xi_theta_max")}
    lines = (f"{lqi(design.plant, g).method}; design model airframe + elevator actuator (tau "
             f"{ACTUATOR_TAU} s) + integrator of theta - theta_cmd; Bryson maxima "
             f"{_fmt_max(maxima)}; elevator command {U_MAX['delta_e']:.4g}",
             return_difference_note(arch))
    return lines + (comparison_notes(design.plant, arch) if not overridden else
                    ("comparison with the classical design skipped (gains overridden)",))


def k_entries(plant):
    """The names of K's entries (``k_de_<state>``), which ``--gain`` may set."""
    return tuple(lqi(plant, {"theta_max": X_MAX["theta"],
                             "xi_theta_max": X_MAX["xi_theta"]}).gains)


TEMPLATE = DesignTemplate(
    name="lqr", title="Pitch-attitude LQI",
    plant=lambda aircraft, condition: longitudinal(aircraft, condition, needs=("delta_e",)),
    architecture=architecture, gains=GAINS, requirements=requirements,
    demonstrations=demonstrations,
    soft=(Soft("bandwidth", crossover_frequency("delta_e_cmd"), scale=1.0),),
    initial=lambda plant: {"theta_max": X_MAX["theta"], "xi_theta_max": X_MAX["xi_theta"]},
    notes=notes, overridable=k_entries, kind="autopilot",
    stored=Path(__file__).with_suffix(".gains.yaml"))
design = TEMPLATE.design


def _fmt_max(d) -> str:
    return ", ".join(f"{k} {v:.4g}" for k, v in d.items())


def classical(plant):
    """The classical pitch-attitude hold on ``plant`` (fcsdesign.tuning.pitch: the first guess
    of controllers/pitch_attitude.py, before its tuner)."""
    g = pitch_attitude_tuning(plant, actuator_tau=ACTUATOR_TAU).gains
    return pitch_attitude(plant, g["k_p"], g["k_i"], k_q=g["k_q"], actuator_tau=ACTUATOR_TAU)


def channel_metrics(arch, T: float = 60.0) -> dict[str, float | None]:
    """Step metrics of a 5 deg theta step, elevator usage and margins at delta_e_cmd."""
    cl = arch.closed_loop
    th = step(cl, "theta_cmd", "theta", T=T)
    m = step_metrics(th, band=0.05)
    de = step(cl, "theta_cmd", "delta_e", T=T)
    y = STEP * de.y
    rate = np.abs(np.diff(y) / np.diff(de.t))
    lm = margins(break_loop(list(arch.blocks), "delta_e_cmd"), name="delta_e_cmd")
    return {"overshoot_pct": m.overshoot_pct, "rise_time": m.rise_time,
            "settling_time": m.settling_time,
            "peak_delta_e_deg": math.degrees(float(np.max(np.abs(y)))),
            "peak_rate_deg_s": math.degrees(float(np.max(rate))),
            "effort_deg2_s": math.degrees(math.degrees(float(np.trapezoid(y**2, de.t)))),
            "gm_db": lm.gm_min_db, "pm_deg": lm.pm_deg,
            "disk_alpha": lm.disk.alpha}


def return_difference_note(arch) -> str:
    """min |1 + L(jω)| at delta_e_cmd over 1e-4..1e3 rad/s (>= 1 is the LQR guarantee)."""
    L = break_loop(list(arch.blocks), "delta_e_cmd")
    w = np.logspace(-4, 3, 3000)
    rd = np.abs(1.0 + np.asarray(L(1j * w)).reshape(-1))
    i = int(np.argmin(rd))
    return (f"return difference at delta_e_cmd: min |1 + L(jw)| = {rd[i]:.4f} at {w[i]:.3g} "
            "rad/s (>= 1 gives PM >= 60 deg and GM from -6 dB to +inf)")


def comparison_notes(plant, arch) -> tuple[str, ...]:
    """The comparison table (LQI vs classical pitch-attitude hold) as lines of text; a note
    saying why when the classical design cannot be built on this airplane."""
    try:
        b = channel_metrics(classical(plant))
    except FcsError as exc:
        return (f"comparison with the classical design skipped: {exc}",)
    a = channel_metrics(arch)
    rows = [("5 deg step: overshoot [%]", "overshoot_pct"),
            ("rise time 10-90 % [s]", "rise_time"),
            ("5 % settling time [s]", "settling_time"),
            ("peak |delta_e| [deg]", "peak_delta_e_deg"),
            ("peak |d delta_e/dt| [deg/s]", "peak_rate_deg_s"),
            ("elevator effort int delta_e^2 dt [deg^2 s]", "effort_deg2_s"),
            ("GM at delta_e_cmd (worst direction) [dB]", "gm_db"),
            ("PM at delta_e_cmd [deg]", "pm_deg"),
            ("disk margin alpha at delta_e_cmd", "disk_alpha")]

    def f(x):
        return "n/a" if x is None else ("inf" if math.isinf(x) else f"{x:.3g}")

    lines = ["comparison on the same plant, actuator and 5 deg theta step "
             "(LQI = this design; classical = root locus + grid search, fcsdesign.tuning.pitch, "
             "the first guess of controllers/pitch_attitude.py):",
             f"  {'metric':<44} {'LQI':>9} {'classical':>10}"]
    lines += [f"  {label:<44} {f(a[k]):>9} {f(b[k]):>10}" for label, k in rows]
    return tuple(lines)


BANK_STEP = math.radians(10.0)
BANK_BIG = math.radians(30.0)
SURFACE_WEIGHTS = (1.0, 1.5, 1.0)  # spoilers 1.5x as costly (drag, buffet) as ailerons
LAT_U_MAX = {"pdot": 0.02, "rdot": 0.01}  # rad/s^2: about 8 deg of aileron, 1.2 deg rudder
LAT_X_MAX = {"xi_phi": math.radians(5.0)}


def lateral_design(aircraft=None, condition=None, gains=None) -> Design:
    """Bank-angle LQI on virtual controls, allocated to ailerons, spoilers and rudder."""
    ac = resolve_aircraft(aircraft)
    plant = lateral(ac, condition)
    eff = lateral_three_surface(plant)
    p3 = three_surface_plant(plant, 0.4)
    M = pseudo_inverse(eff.B, SURFACE_WEIGHTS)
    pv = virtual_plant(p3, M, ("pdot", "rdot"), eff.surfaces)
    gain = lqr_design(pv, ("pdot", "rdot"), ("phi",), u_max=LAT_U_MAX, x_max=LAT_X_MAX)
    method = (f"{gain.method} on the virtual plant B_v = B_3 M (M: weighted pseudo-inverse, "
              f"surface weights {SURFACE_WEIGHTS}); {eff.split}; Bryson maxima "
              f"{_fmt_max({**LAT_U_MAX, **LAT_X_MAX})}, defaults otherwise")
    if gains:
        gain = gain.with_gains(gains)
        method += f"; overridden by the user: {gains}"
    arch = lqr_architecture(p3, gain, allocation=(M, eff.surfaces))
    n = gain.A.shape[0]
    Bs = np.zeros((n, 3))
    Bs[:4] = np.asarray(p3.B)
    E = np.zeros((n, 1))
    E[gain.states.index("xi_phi")] = -1.0
    alloc = ControlAllocator(eff, dt=0.02, surface_weights=SURFACE_WEIGHTS)
    big = simulate_allocated(gain.A, Bs, E, gain.K, alloc, np.zeros(n), [BANK_BIG], 1500,
                             integrators=[gain.states.index("xi_phi")])
    cl = arch.closed_loop
    lin = {s: math.degrees(BANK_BIG * float(np.max(np.abs(step(cl, "phi_cmd", s, T=30.0).y))))
           for s in eff.surfaces}
    notes = (f"OSQP allocation, 30 deg bank command at 50 Hz with conditional integration: "
             f"{big}; bank angle after 30 s {math.degrees(big.x[-1, 3]):.2f} deg",
             "the same command through the linear allocation (no limits) would need "
             + ", ".join(f"{s} {v:.1f} deg" for s, v in lin.items()),)
    lim = {x.name: x.upper for x in eff.limits}
    return Design(
        name="lqr_lateral", title="Bank-angle LQI with control allocation", aircraft=ac,
        condition=plant.condition.name, plant=p3, architecture=arch, method=method,
        requirements=(
            MarginSpec(gm_db=6.0, pm_deg=60.0, loops=("pdot_cmd", "rdot_cmd"),
                       source=LQR_SOURCE.replace("plant input", "virtual-control input")),
            MarginSpec(loops=tuple(f"{s}_cmd" for s in eff.surfaces)),
            PoleSpec(min_zeta=0.08, min_sigma=0.15,
                     description="all closed-loop poles (Dutch roll Level 1, Cat B)",
                     source="MIL-F-8785C Table VI: zeta_d >= 0.08, zeta_d wn_d >= 0.15"),
            ResponseSpec("phi_step", "phi", max_overshoot_pct=10.0, max_settling_time=10.0,
                         max_steady_state_error=0.01, source="design target"),
            ResponseSpec("phi_step", "beta", max_abs=math.radians(2.0),
                         source="design target: sideslip within 2 deg"),
            *(ResponseSpec("phi_step", s, max_abs=lim[s], source=f"{s} travel")
              for s in eff.surfaces),
        ),
        demonstrations=(Demonstration("phi_step", "phi_cmd",
                                      ("phi", "beta", *eff.surfaces), amplitude=BANK_STEP,
                                      duration=30.0, description="10 deg bank-angle step"),),
        notes=notes,
    )


def _design_printing_comparison(aircraft=None, condition=None, gains=None):
    d = design(aircraft=aircraft, condition=condition, gains=gains)
    print("\n".join(d.notes))
    return d


if __name__ == "__main__":
    sys.exit(run(_design_printing_comparison, doc=__doc__))
