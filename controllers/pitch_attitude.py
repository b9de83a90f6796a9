"""Pitch-attitude hold with a pitch-rate damper (phugoid suppression), B-747 cruise by default.

Requirements (stated here, checked by ``fcsdesign check`` and on every run):
  * gain margin >= 6 dB and phase margin >= 45 deg at every loop break (MIL-F-9490D §3.1.3.6);
  * phugoid suppressed: every closed-loop pole with zeta >= 0.3 except the slow real root
    that the theta/delta_e zero at -1/T_theta1 pins near the origin (PID cases of the UC3M
    Advanced Flight Mechanics notes, 'Pitch Attitude Controller');
  * a 5 deg pitch-attitude step: overshoot <= 10 %, 5 %-settling <= 15 s, no steady-state
    error (< 1 %), elevator within +-20 deg (0.349 rad);
  * MIL-F-8785C Level 1 longitudinal flying qualities of the augmented airplane (§3.2).
Gains (fcsdesign.tuning.pitch): the damper gain k_q by root locus of the q loop to
short-period zeta = 0.7; then the PI gains (k_p, k_i) by a short grid search minimising the
5 %-settling time with overshoot <= 10 %. Elevator actuator 1/(0.05 s + 1). Signs: elevator
trailing edge down positive, so all gains are negative.

    python controllers/pitch_attitude.py [AIRCRAFT_FILE] [--condition NAME] [--gain k_p=-1]
"""

from __future__ import annotations

import math
import sys

import numpy as np

from fcsdesign import longitudinal
from fcsdesign.analysis.transfer import transfer_function
from fcsdesign.architectures.pitch_attitude import pitch_attitude
from fcsdesign.design import (
    Demonstration,
    Design,
    FlyingQualitiesSpec,
    MarginSpec,
    PoleSpec,
    ResponseSpec,
    resolve_aircraft,
)
from fcsdesign.runner import run
from fcsdesign.tuning.pitch import pitch_attitude_tuning

STEP = math.radians(5.0)
ELEVATOR_LIMIT = math.radians(20.0)
ACTUATOR_TAU = 0.05


def design(aircraft=None, condition=None, gains=None) -> Design:
    """The pitch-attitude hold design (gains may be overridden, e.g. for a detuned check)."""
    plant = longitudinal(resolve_aircraft(aircraft), condition)
    tuned = pitch_attitude_tuning(plant, actuator_tau=ACTUATOR_TAU).with_overrides(gains)
    g = tuned.gains
    arch = pitch_attitude(plant, g["k_p"], g["k_i"], k_q=g["k_q"], actuator_tau=ACTUATOR_TAU)
    return Design(
        name="pitch_attitude", title="Pitch-attitude hold", plant=plant, architecture=arch,
        method=tuned.method, tuning=tuned,
        requirements=(
            MarginSpec(),
            PoleSpec(min_zeta=0.3, min_sigma=0.0,
                     description="phugoid suppressed (closed-loop poles)",
                     source="UC3M notes, 'Phugoid suppression' (after Etkin & Reid 1996 "
                            "Fig. 8.5): attitude hold suppresses the phugoid"),
            ResponseSpec("theta_step", "theta", max_overshoot_pct=10.0, max_settling_time=15.0,
                         max_steady_state_error=0.01, source="design target"),
            ResponseSpec("theta_step", "delta_e", max_abs=ELEVATOR_LIMIT,
                         source="elevator travel +-20 deg"),
            FlyingQualitiesSpec(level=1, axis="longitudinal",
                                source="MIL-F-8785C §3.2 (augmented airplane)"),
        ),
        demonstrations=(Demonstration("theta_step", "theta_cmd", ("theta", "delta_e", "q"),
                                      amplitude=STEP, duration=60.0,
                                      description="5 deg pitch-attitude step"),),
        root_locus=("theta_meas", "k_p"),
        notes=(f"slowest open-loop theta/delta_e zero at {_slow_root_bound(plant):.4g} 1/s: a "
               "closed-loop root stays near it (slow creep of theta to its command)",),
    )


def _slow_root_bound(plant) -> float:
    z = transfer_function(plant, "delta_e", "theta").zeros
    return float(np.max(z.real)) if z.size else float("nan")


if __name__ == "__main__":
    sys.exit(run(design, doc=__doc__))
