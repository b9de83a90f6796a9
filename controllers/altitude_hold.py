"""Altitude hold with speed hold (an elevator + throttle structure), B-747 by default.

Structure (UC3M Advanced Flight Mechanics notes, 'Altitude Controller', after Etkin & Reid
1996 ch. 8): δe = J_e(s)(k(F_c(s) h_cmd − h) − θ) with
J_e(s) = (a0/s + a1 + a2 s)/(1 + τ_e s), τ_e = 0.1 s; δp = J_p(s) C_p(s)(u_cmd − u) with
C_p(s) = b0/s + b1 (b2 = 0) and engine lag J_p(s) = 1/(1 + 2 s).

Requirements (stated here, checked on every run):
  * gain margin >= 6 dB and phase margin >= 45 deg at every loop break (MIL-F-9490D §3.1.3.6);
  * phugoid suppressed: every closed-loop pole with zeta >= 0.3 and decaying faster than
    0.01 1/s (a design target: the least-bandwidth tune otherwise leaves a mode of 0.004 1/s
    on the JSBSim 737, whose nonlinear climb then ends 9 m off the linear one);
  * a 30 m (98 ft) altitude step: overshoot <= 10 %, 5 %-settling <= 90 s, steady-state error
    < 1 %, airspeed held within 1 m/s;
  * elevator within +-20 deg (0.349 rad) and throttle increment within +-0.3.
Gains: a0, a1, a2, k, b0, b1 and the command prefilter's tau_c are free (GAINS) and tuned by
fcsdesign.tuning (the requirements first, then the least bandwidth at the elevator command).
The prefilter F_c(s) = 1/(1 + tau_c s) on h_cmd is not in the notes: it sits outside every loop
(the margins do not change) and keeps a step command from kicking the elevator through J_e's
derivative, which is what lets the JSBSim 737 meet the overshoot, elevator and airspeed limits
together. The tuner starts from the classical design (tau_c mid-range):
a2 by root locus of the attitude loop (a1 = a0 = k = 0) to short-period zeta = 0.7; a1 by
root locus to phugoid zeta = 0.6, a0 = 0.1 a1; then for each throttle PI on a short grid
(b1, b0/b1) the height gain k by root locus of the altitude loop to zeta = 0.4, keeping the
combination with the shortest 5 %-settling of the altitude step and overshoot <= 10 %.
Signs: elevator trailing edge down positive, so a0, a1, a2 < 0; k, b0, b1 > 0. The tuned
gains for the B-747 are in altitude_hold.gains.yaml.

    python controllers/altitude_hold.py [AIRCRAFT_FILE] [--condition NAME] [--gain k=0.001]
"""

from __future__ import annotations

import math
import sys
from functools import partial
from pathlib import Path

from fcsdesign import longitudinal
from fcsdesign.architectures.altitude_hold import altitude_hold
from fcsdesign.design import Demonstration, MarginSpec, PoleSpec, ResponseSpec
from fcsdesign.errors import DesignError
from fcsdesign.runner import run
from fcsdesign.tuning import gain_for_damping, grid, search, settling_time
from fcsdesign.tuning.template import DesignTemplate
from fcsdesign.tuning.tuner import Gain, Soft, crossover_frequency

STEP = 30.0                      # m altitude command
SPEED_TOLERANCE = 1.0            # m/s
ELEVATOR_LIMIT = math.radians(20.0)
THROTTLE_LIMIT = 0.3
TAU_E = 0.1                      # s, the lag of J_e
TAU_P = 2.0                      # s, engine lag J_p
MIN_DECAY = 0.01                 # 1/s, slowest closed-loop decay (time constant <= 100 s)
B1_GRID = (0.02, 0.05, 0.1)      # throttle per m/s
B0_RATIO_GRID = (0.05, 0.1)      # b0/b1, 1/s


GAINS = (Gain("a0", -5.0, -0.0005, "log", "1/s"), Gain("a1", -10.0, -0.01, "log", "rad/rad"),
         Gain("a2", -10.0, -0.005, "log", "s"), Gain("k", 1e-4, 0.05, "log", "rad/m"),
         Gain("b0", 1e-5, 0.2, "log", "1/m"), Gain("b1", 0.001, 1.0, "log", "1/(m/s)"),
         Gain("tau_c", 0.5, 30.0, "log", "s"))


def architecture(plant, g: dict[str, float]):
    """The architecture for the gains ``g`` (the classical start has no prefilter, tau_c)."""
    return altitude_hold(plant, g["a0"], g["a1"], g["a2"], g["k"], g["b0"], g["b1"],
                         tau_e=TAU_E, tau_p=TAU_P, tau_c=g.get("tau_c", 0.0))


def _gain(arch, signal: str, zeta: float, what: str) -> float:
    return gain_for_damping(arch, signal, zeta, what=what).gains["K"]


def classical(plant):
    """Root loci for a2, a1 and k; a short grid for the throttle PI; none where it fails."""
    try:
        a2 = -_gain(altitude_hold(plant, 0.0, 0.0, -1.0, 0.0, tau_e=TAU_E, tau_p=TAU_P),
                    "theta_meas", 0.7, "short-period")
        a1 = -_gain(altitude_hold(plant, 0.0, -1.0, a2, 0.0, tau_e=TAU_E, tau_p=TAU_P),
                    "theta_meas", 0.6, "phugoid")
    except DesignError:
        return None

    def trial(g):
        gains = {"a0": 0.1 * a1, "a1": a1, "a2": a2, "k": 1.0, "b0": g["ratio"] * g["b1"],
                 "b1": g["b1"]}
        gains["k"] = _gain(architecture(plant, gains), "h_meas", 0.4, "altitude-loop")
        return gains, architecture(plant, gains)

    found = search(
        plant, grid(b1=B1_GRID, ratio=B0_RATIO_GRID), trial,
        objective=settling_time("search_step", "h"),
        requirements=(ResponseSpec("search_step", "h", max_overshoot_pct=10.0),),
        demonstrations=(Demonstration("search_step", "h_cmd", ("h",), duration=200.0),))
    return None if found.best is None else dict(found.best.gains)


def requirements(plant):
    return (
        MarginSpec(),
        PoleSpec(min_zeta=0.3, min_sigma=MIN_DECAY,
                 description="phugoid suppressed (closed-loop poles)",
                 source="UC3M notes, 'Speed stability': elevator and throttle together; "
                        "decay rate: design target"),
        ResponseSpec("altitude_step", "h", max_overshoot_pct=10.0, max_settling_time=90.0,
                     max_steady_state_error=0.01, source="design target"),
        ResponseSpec("altitude_step", "u", max_abs=SPEED_TOLERANCE,
                     source="speed held during the altitude change"),
        ResponseSpec("altitude_step", "delta_e", max_abs=ELEVATOR_LIMIT,
                     source="elevator travel +-20 deg"),
        ResponseSpec("altitude_step", "delta_t", max_abs=THROTTLE_LIMIT,
                     source="throttle travel about trim"),
    )


def demonstrations(plant):
    return (Demonstration("altitude_step", "h_cmd", ("h", "u", "theta", "delta_e", "delta_t"),
                          amplitude=STEP, duration=200.0,
                          description=f"{STEP:g} m altitude step"),)


def slow_root_locus(result) -> list:
    """Extra figure: the altitude-loop root locus zoomed on the slow (phugoid, height) poles."""
    from fcsdesign.analysis.rootlocus import root_locus
    from fcsdesign.plotting import plot_root_locus
    from fcsdesign.plotting.design import DesignFigure

    d = result.design
    k = d.gains["k"]
    rl = root_locus(result.closed_loop.loop_transfer("h_meas") / k, sign=1)
    return [DesignFigure("root_locus_slow", partial(
        plot_root_locus, rl, chosen=[k], zoom=((-0.5, 0.1), (-0.4, 0.4)),
        title=f"{d.title}: root locus at h_meas (gain k = {k:.3g} rad/m), slow poles"),
        "Root locus of the altitude loop (broken at h_meas), zoomed on the slow poles",
        kind="root_locus", loop="h_meas")]


TEMPLATE = DesignTemplate(
    name="altitude_hold", title="Altitude hold (elevator + throttle)",
    plant=lambda aircraft, condition: longitudinal(aircraft, condition, altitude=True,
                                                   needs=("delta_e", "delta_t")),
    architecture=architecture, gains=GAINS, requirements=requirements,
    demonstrations=demonstrations,
    soft=(Soft("bandwidth", crossover_frequency("delta_e_cmd"), scale=1.0),),
    initial=classical, root_locus=("h_meas", "k"), extra_figures=slow_root_locus,
    kind="autopilot",
    notes=lambda d: (f"J_e lag tau_e = {TAU_E:g} s and engine lag tau_p = {TAU_P:g} s chosen "
                     "here (the UC3M notes give no values)",),
    stored=Path(__file__).with_suffix(".gains.yaml"))
design = TEMPLATE.design


if __name__ == "__main__":
    sys.exit(run(design, doc=__doc__))
