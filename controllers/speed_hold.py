"""Speed hold: autothrottle with a pitch-attitude hold on the elevator, B-747 cruise by default.

Requirements (stated here, checked on every run):
  * gain margin >= 6 dB and phase margin >= 45 deg at every loop break (MIL-F-9490D §3.1.3.6);
  * phugoid suppressed: every closed-loop pole with zeta >= 0.3 (Etkin & Reid 1996
    Fig. 7.21: the phugoid is excited by throttle changes and must not persist);
  * an airspeed step of 2.5 % of the trim speed (5.9 m/s on the B-747): overshoot <= 10 %,
    5 %-settling <= 60 s (the settling time the speed controller of the UC3M Advanced
    Flight Mechanics notes shows, 'Speed controller' B-747 example),
    steady-state error < 1 %;
  * throttle increment within +-0.3 of full travel and elevator within +-20 deg (0.349 rad).
Gains: the attitude hold on the elevator (actuator 1/(0.05 s + 1)) with k_theta, an integral
gain k_theta_i and the pitch damper k_q, and the autothrottle PI (k_u, k_ui; engine lag
1/(2 s + 1)), all free (GAINS) and tuned by fcsdesign.tuning (the requirements first, then
the least bandwidth at the throttle command). The integral on theta holds the attitude at
its trim value in the steady state, so the steady speed per throttle does not depend on
where the thrust line passes the CG (a thrust line below the CG pitches the nose up; under a
proportional attitude hold alone that can reverse the sign of speed per throttle). The first
guess is the classical design: k_q by root locus of the q loop to short-period zeta = 0.7,
k_theta to phugoid zeta = 0.6, then the autothrottle PI by a grid search. Signs: elevator
trailing edge down positive (attitude gains negative); throttle gains positive. The tuned
gains for the B-747 are in speed_hold.gains.yaml.

    python controllers/speed_hold.py [AIRCRAFT_FILE] [--condition NAME] [--gain k_u=0.1]
"""

from __future__ import annotations

import math
import sys
from functools import partial
from pathlib import Path

from fcsdesign import longitudinal
from fcsdesign.architectures.pitch_attitude import pitch_attitude
from fcsdesign.architectures.speed_hold import autothrottle
from fcsdesign.design import Demonstration, MarginSpec, PoleSpec, ResponseSpec
from fcsdesign.errors import DesignError
from fcsdesign.runner import run
from fcsdesign.tuning import gain_for_damping, grid, search, settling_time
from fcsdesign.tuning.template import DesignTemplate
from fcsdesign.tuning.tuner import Gain, Soft, crossover_frequency

STEP_FRACTION = 0.025            # airspeed command, fraction of the trim speed
ELEVATOR_LIMIT = math.radians(20.0)
THROTTLE_LIMIT = 0.3             # fraction of full throttle about trim
ACTUATOR_TAU = 0.05              # s, elevator
ENGINE_TAU = 2.0                 # s, engine (thrust) lag
KU_GRID = (0.01, 0.02, 0.03, 0.04, 0.05, 0.06)
KI_RATIO_GRID = (0.02, 0.05, 0.1, 0.2)
GAINS = (Gain("theta_k_p", -8.0, -0.05, "log", "rad/rad"),
         Gain("theta_k_i", -2.0, -0.0005, "log", "1/s"),
         Gain("theta_k_q", -5.0, -0.02, "log", "rad/(rad/s)"),
         Gain("k_u", 0.001, 0.5, "log", "1/(m/s)"), Gain("k_ui", 1e-5, 0.2, "log", "1/m"))


def architecture(plant, g):
    """The autothrottle with the attitude hold for the gains ``g``."""
    return autothrottle(plant, g["k_u"], g["k_ui"], engine_tau=ENGINE_TAU,
                        pitch_gains={"k_p": g["theta_k_p"], "k_i": g["theta_k_i"],
                                     "k_q": g["theta_k_q"]},
                        actuator_tau=ACTUATOR_TAU)


def classical(plant):
    """k_q and k_theta by root locus, then the autothrottle PI by grid search; the theta
    integrator starts small. None where the procedure does not apply."""
    try:
        q = gain_for_damping(pitch_attitude(plant, 0.0, k_q=-1.0, actuator_tau=ACTUATOR_TAU),
                             "q_fb", 0.7, what="short-period")
        k_q = -q.gains["K"]
        th = gain_for_damping(pitch_attitude(plant, -1.0, k_q=k_q, actuator_tau=ACTUATOR_TAU),
                              "theta_meas", 0.6, what="phugoid")
    except DesignError:
        return None
    att = {"theta_k_p": -th.gains["K"], "theta_k_i": -0.01 * th.gains["K"], "theta_k_q": k_q}
    step_size = STEP_FRACTION * plant.V
    found = search(
        plant, grid(k_u=KU_GRID, ratio=KI_RATIO_GRID),
        lambda g: ((gains := {**att, "k_u": g["k_u"], "k_ui": g["ratio"] * g["k_u"]}),
                   architecture(plant, gains)),
        admissible=lambda g: g["k_u"] * step_size <= THROTTLE_LIMIT,
        objective=settling_time("search_step", "u"),
        requirements=(ResponseSpec("search_step", "u", max_overshoot_pct=10.0),),
        demonstrations=(Demonstration("search_step", "u_cmd", ("u",), duration=120.0),))
    return None if found.best is None else dict(found.best.gains)


def requirements(plant):
    return (
        MarginSpec(),
        PoleSpec(min_zeta=0.3, min_sigma=0.0,
                 description="phugoid suppressed (closed-loop poles)",
                 source="Etkin & Reid (1996) Fig. 7.21: throttle changes excite the phugoid"),
        ResponseSpec("speed_step", "u", max_overshoot_pct=10.0, max_settling_time=60.0,
                     max_steady_state_error=0.01, source="design target"),
        ResponseSpec("speed_step", "delta_t", max_abs=THROTTLE_LIMIT,
                     source="throttle travel about trim"),
        ResponseSpec("speed_step", "delta_e", max_abs=ELEVATOR_LIMIT,
                     source="elevator travel +-20 deg"),
    )


def demonstrations(plant):
    step_size = STEP_FRACTION * plant.V
    return (Demonstration("speed_step", "u_cmd", ("u", "delta_t", "delta_e", "theta"),
                          amplitude=step_size, duration=120.0,
                          description=f"{step_size:.3g} m/s airspeed step"),)


def slow_root_locus(result) -> list:
    """Extra figure: the speed-loop root locus zoomed on the slow (phugoid, speed) poles."""
    from fcsdesign.analysis.rootlocus import root_locus
    from fcsdesign.plotting import plot_root_locus
    from fcsdesign.plotting.design import DesignFigure

    d = result.design
    k = d.gains["k_u"]
    rl = root_locus(result.closed_loop.loop_transfer("u_meas") / k, sign=1)
    return [DesignFigure("root_locus_slow", partial(
        plot_root_locus, rl, chosen=[k], zoom=((-0.6, 0.1), (-0.5, 0.5)),
        title=f"{d.title}: root locus at u_meas (gain k_u = {k:.3g} per m/s), slow poles"),
        "Root locus of the speed loop (broken at u_meas), zoomed on the slow poles",
        kind="root_locus", loop="u_meas")]


TEMPLATE = DesignTemplate(
    name="speed_hold", title="Speed hold (autothrottle)",
    plant=lambda aircraft, condition: longitudinal(aircraft, condition,
                                                   needs=("delta_e", "delta_t")),
    architecture=architecture, gains=GAINS, requirements=requirements,
    demonstrations=demonstrations,
    soft=(Soft("bandwidth", crossover_frequency("delta_t_cmd"), scale=0.1),),
    initial=classical, root_locus=("u_meas", "k_u"), extra_figures=slow_root_locus,
    kind="autopilot",
    notes=lambda d: (f"engine lag 1/({ENGINE_TAU:g} s + 1) and elevator actuator "
                     f"1/({ACTUATOR_TAU:g} s + 1) assumed (not in the aircraft data)",),
    stored=Path(__file__).with_suffix(".gains.yaml"))
design = TEMPLATE.design


if __name__ == "__main__":
    sys.exit(run(design, doc=__doc__))
