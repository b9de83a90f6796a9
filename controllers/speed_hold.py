"""Speed hold: autothrottle with a pitch-attitude hold on the elevator, B-747 cruise by default.

Requirements (stated here, checked on every run):
  * gain margin >= 6 dB and phase margin >= 45 deg at every loop break (MIL-F-9490D §3.1.3.6);
  * phugoid suppressed: every closed-loop pole with zeta >= 0.3 (seed S0 l.4853-4870: the
    phugoid is excited by throttle changes and must not persist);
  * an airspeed step of 2.5 % of the trim speed (5.9 m/s on the B-747): overshoot <= 10 %,
    5 %-settling <= 60 s (the settling time the seed's speed controller shows, S0
    l.5040-5060), steady-state error < 1 %;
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
from fcsdesign.analysis.loops import break_loop
from fcsdesign.analysis.rootlocus import root_locus
from fcsdesign.analysis.time import step, step_metrics
from fcsdesign.architectures.pitch_attitude import pitch_attitude
from fcsdesign.architectures.speed_hold import autothrottle
from fcsdesign.design import Demonstration, Design, MarginSpec, PoleSpec, ResponseSpec
from fcsdesign.design.script import resolve_aircraft, run
from fcsdesign.errors import DesignError

STEP_FRACTION = 0.025            # airspeed command, fraction of the trim speed
ELEVATOR_LIMIT = math.radians(20.0)
THROTTLE_LIMIT = 0.3             # fraction of full throttle about trim
ACTUATOR_TAU = 0.05              # s, elevator
ENGINE_TAU = 2.0                 # s, engine (thrust) lag
KU_GRID = (0.01, 0.02, 0.03, 0.04, 0.05, 0.06)
KI_RATIO_GRID = (0.02, 0.05, 0.1, 0.2)


def attitude_gains(plant) -> dict[str, float]:
    """k_q (short-period zeta 0.7) and k_theta (phugoid zeta 0.6), both by root locus."""
    probe = pitch_attitude(plant, 0.0, k_q=-1.0, actuator_tau=ACTUATOR_TAU)
    pt = root_locus(break_loop(list(probe.blocks), "q_fb"), sign=1).gain_for_damping(0.7)
    if pt is None:
        raise DesignError("speed hold: no pitch-damper gain gives short-period zeta = 0.7")
    k_q = -pt.K
    probe = pitch_attitude(plant, -1.0, k_q=k_q, actuator_tau=ACTUATOR_TAU)
    pt = root_locus(break_loop(list(probe.blocks), "theta_meas"), sign=1).gain_for_damping(0.6)
    if pt is None:
        raise DesignError("speed hold: no attitude gain gives phugoid zeta = 0.6")
    return {"theta_k_p": -pt.K, "theta_k_q": k_q}


def build(plant, g: dict[str, float]):
    """The architecture for the gains ``g`` (names as in the summary)."""
    return autothrottle(plant, g["k_u"], g["k_ui"], engine_tau=ENGINE_TAU,
                        pitch_gains={"k_p": g["theta_k_p"], "k_q": g["theta_k_q"]},
                        actuator_tau=ACTUATOR_TAU)


def choose_gains(plant, step_size: float) -> tuple[dict[str, float], str]:
    """Attitude hold by root locus, then the autothrottle PI by grid search."""
    g = attitude_gains(plant)
    best = None
    for k_u in KU_GRID:
        if k_u * step_size > THROTTLE_LIMIT:
            continue
        for ratio in KI_RATIO_GRID:
            trial = {**g, "k_u": k_u, "k_ui": ratio * k_u}
            m = step_metrics(step(build(plant, trial).closed_loop, "u_cmd", "u", T=120.0),
                             band=0.05)
            if m.status != "settled" or m.overshoot_pct > 10.0:
                continue
            if best is None or m.settling_time < best[0]:
                best = (m.settling_time, trial)
    if best is None:
        raise DesignError("speed hold: no (k_u, k_ui) in the search grid settles with "
                          "overshoot <= 10 %")
    method = (f"attitude hold by root locus: k_q for short-period zeta = 0.7 ("
              f"{g['theta_k_q']:.4g}), k_theta for phugoid zeta = 0.6 ({g['theta_k_p']:.4g}); "
              f"autothrottle (k_u, k_ui) by grid search over k_u in {KU_GRID}, k_ui/k_u in "
              f"{KI_RATIO_GRID}, minimising the 5 % settling time of a speed step with "
              f"overshoot <= 10 % and k_u * {step_size:.3g} m/s <= {THROTTLE_LIMIT:g}")
    return best[1], method


def slow_root_locus(result) -> dict:
    """Extra figure: the speed-loop root locus zoomed on the slow (phugoid, speed) poles."""
    from fcsdesign.plotting import plot_root_locus

    d = result.design
    k = d.gains["k_u"]
    rl = root_locus(break_loop(list(d.architecture.blocks), "u_meas") / k, sign=1)
    return {"root_locus_slow": plot_root_locus(
        rl, chosen=[k], zoom=((-0.6, 0.1), (-0.5, 0.5)),
        title=f"{d.title}: root locus at u_meas (gain k_u = {k:.3g} per m/s), slow poles")}


def design(aircraft=None, condition=None, gains=None) -> Design:
    """The speed-hold design (gains may be overridden, e.g. for a detuned check)."""
    ac = resolve_aircraft(aircraft)
    cond = ac.condition(condition)
    plant = longitudinal(ac, cond.name, needs=("delta_e", "delta_t"))
    step_size = STEP_FRACTION * cond.V
    chosen, method = choose_gains(plant, step_size)
    if gains:
        unknown = set(gains) - set(chosen)
        if unknown:
            raise DesignError(f"--gain {sorted(unknown)}; expected one of {sorted(chosen)}")
        chosen.update(gains)
        method += f"; overridden by the user: {gains}"
    arch = build(plant, chosen)
    return Design(
        name="speed_hold", title="Speed hold (autothrottle)", aircraft=ac,
        condition=cond.name, plant=plant, architecture=arch, method=method,
        requirements=(
            MarginSpec(),
            PoleSpec(min_zeta=0.3, min_sigma=0.0,
                     description="phugoid suppressed (closed-loop poles)",
                     source="seed S0 l.4853-4870: throttle changes excite the phugoid"),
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
