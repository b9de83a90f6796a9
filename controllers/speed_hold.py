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
Gains: the attitude hold first (elevator actuator 1/(0.05 s + 1)): k_q by root locus of the q
loop to short-period zeta = 0.7, then k_theta by root locus of the theta loop to phugoid
zeta = 0.6; then the autothrottle PI (k_u, k_ui; engine lag 1/(2 s + 1)) by a short grid
search minimising the 5 %-settling time of a speed step with overshoot <= 10 % and the
proportional throttle jump k_u * step within the throttle limit. Signs:
elevator trailing edge down positive (attitude gains negative); throttle gains positive.

    python controllers/speed_hold.py [AIRCRAFT_FILE] [--condition NAME] [--gain k_u=0.1]
"""

from __future__ import annotations

import math
import sys

from fcsdesign import longitudinal
from fcsdesign.architectures.pitch_attitude import pitch_attitude
from fcsdesign.architectures.speed_hold import autothrottle
from fcsdesign.design import (
    Demonstration,
    Design,
    MarginSpec,
    PoleSpec,
    ResponseSpec,
    resolve_aircraft,
)
from fcsdesign.errors import DesignError
from fcsdesign.runner import run
from fcsdesign.tuning import Step, Tuning, gain_for_damping, grid, search, settling_time

STEP_FRACTION = 0.025            # airspeed command, fraction of the trim speed
ELEVATOR_LIMIT = math.radians(20.0)
THROTTLE_LIMIT = 0.3             # fraction of full throttle about trim
ACTUATOR_TAU = 0.05              # s, elevator
ENGINE_TAU = 2.0                 # s, engine (thrust) lag
KU_GRID = (0.01, 0.02, 0.03, 0.04, 0.05, 0.06)
KI_RATIO_GRID = (0.02, 0.05, 0.1, 0.2)


def attitude_step(plant) -> Step:
    """k_q (short-period zeta 0.7) and k_theta (phugoid zeta 0.6), both by root locus."""
    q = gain_for_damping(pitch_attitude(plant, 0.0, k_q=-1.0, actuator_tau=ACTUATOR_TAU),
                         "q_fb", 0.7, what="short-period")
    k_q = -q.gains["K"]
    th = gain_for_damping(pitch_attitude(plant, -1.0, k_q=k_q, actuator_tau=ACTUATOR_TAU),
                          "theta_meas", 0.6, what="phugoid")
    g = {"theta_k_p": -th.gains["K"], "theta_k_q": k_q}
    return Step("attitude hold", f"attitude hold by root locus: k_q for short-period zeta = "
                                 f"0.7 ({k_q:.4g}), k_theta for phugoid zeta = 0.6 "
                                 f"({g['theta_k_p']:.4g})", g, (q, th))


def build(plant, g: dict[str, float]):
    """The architecture for the gains ``g`` (names as in the summary)."""
    return autothrottle(plant, g["k_u"], g["k_ui"], engine_tau=ENGINE_TAU,
                        pitch_gains={"k_p": g["theta_k_p"], "k_q": g["theta_k_q"]},
                        actuator_tau=ACTUATOR_TAU)


def tune(plant, step_size: float) -> Tuning:
    """Attitude hold by root locus, then the autothrottle PI by grid search."""
    att = attitude_step(plant)

    def trial(g):
        gains = {**att.gains, "k_u": g["k_u"], "k_ui": g["ratio"] * g["k_u"]}
        return gains, build(plant, gains)

    found = search(
        plant, grid(k_u=KU_GRID, ratio=KI_RATIO_GRID), trial,
        admissible=lambda g: g["k_u"] * step_size <= THROTTLE_LIMIT,
        objective=settling_time("search_step", "u"),
        requirements=(ResponseSpec("search_step", "u", max_overshoot_pct=10.0),),
        demonstrations=(Demonstration("search_step", "u_cmd", ("u",), duration=120.0),))
    if found.best is None:
        raise DesignError("speed hold: no (k_u, k_ui) in the search grid settles with "
                          "overshoot <= 10 %")
    pi = found.step("k_u, k_ui", (
        f"autothrottle (k_u, k_ui) by grid search over k_u in {KU_GRID}, k_ui/k_u in "
        f"{KI_RATIO_GRID}, minimising the 5 % settling time of a speed step with overshoot "
        f"<= 10 % and k_u * {step_size:.3g} m/s <= {THROTTLE_LIMIT:g}"))
    return Tuning(dict(found.best.gains), (att, pi))


def slow_root_locus(result) -> list:
    """Extra figure: the speed-loop root locus zoomed on the slow (phugoid, speed) poles."""
    from fcsdesign.analysis.rootlocus import root_locus
    from fcsdesign.plotting import plot_root_locus
    from fcsdesign.plotting.design import DesignFigure

    d = result.design
    k = d.gains["k_u"]
    rl = root_locus(result.closed_loop.loop_transfer("u_meas") / k, sign=1)
    return [DesignFigure("root_locus_slow", plot_root_locus(
        rl, chosen=[k], zoom=((-0.6, 0.1), (-0.5, 0.5)),
        title=f"{d.title}: root locus at u_meas (gain k_u = {k:.3g} per m/s), slow poles"),
        "Root locus of the speed loop (broken at u_meas), zoomed on the slow poles",
        kind="root_locus", loop="u_meas")]


def design(aircraft=None, condition=None, gains=None) -> Design:
    """The speed-hold design (gains may be overridden, e.g. for a detuned check)."""
    plant = longitudinal(resolve_aircraft(aircraft), condition)
    step_size = STEP_FRACTION * plant.V
    tuned = tune(plant, step_size).with_overrides(gains)
    return Design(
        name="speed_hold", title="Speed hold (autothrottle)", plant=plant,
        architecture=build(plant, tuned.gains), method=tuned.method, tuning=tuned,
        requirements=(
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
        ),
        demonstrations=(Demonstration("speed_step", "u_cmd", ("u", "delta_t", "delta_e",
                                                              "theta"),
                                      amplitude=step_size, duration=120.0,
                                      description=f"{step_size:.3g} m/s airspeed step"),),
        root_locus=("u_meas", "k_u"),
        extra_figures=slow_root_locus,
        notes=(f"engine lag 1/({ENGINE_TAU:g} s + 1) and elevator actuator "
               f"1/({ACTUATOR_TAU:g} s + 1) assumed (not in the aircraft data)",),
    )


if __name__ == "__main__":
    sys.exit(run(design, doc=__doc__))
