"""Pitch-attitude hold with a pitch-rate damper (phugoid suppression), B-747 cruise by default.

Requirements (stated here, checked by ``fcsdesign check`` and on every run):
  * gain margin >= 6 dB and phase margin >= 45 deg at every loop break (MIL-F-9490D §3.1.3.6);
  * phugoid suppressed: every closed-loop pole with zeta >= 0.3 except the slow real root
    that the theta/delta_e zero at -1/T_theta1 pins near the origin (PID cases of the UC3M
    Advanced Flight Mechanics notes, 'Pitch Attitude Controller');
  * a 5 deg pitch-attitude step: overshoot <= 10 %, 5 %-settling <= 15 s, no steady-state
    error (< 1 %), elevator within +-20 deg (0.349 rad);
An attitude hold is an autopilot mode: it is judged by these requirements, not by the
pilot-in-the-loop Levels of MIL-F-8785C, which judge the piloted airplane (§1.1); the report
shows the bare airframe's Levels.
Gains: the PID J(s) = k_i/s + k_p and the pitch-rate damper k_q are free (GAINS) and tuned
by fcsdesign.tuning (Level 1 and the margins first, then the least bandwidth at the elevator
command), starting from the classical design: k_q by root locus of the q loop to
short-period zeta = 0.7, then (k_p, k_i) by a short grid search (fcsdesign.tuning.pitch).
Elevator actuator 1/(0.05 s + 1). Signs: elevator trailing edge down positive, so all gains
are negative. The tuned gains for the B-747 are stored beside this script
(pitch_attitude.gains.yaml, written by `fcsdesign tune`).

    python controllers/pitch_attitude.py [AIRCRAFT_FILE] [--condition NAME] [--gain k_p=-1]
"""

from __future__ import annotations

import math
import sys
from pathlib import Path

import numpy as np

from fcsdesign import longitudinal
from fcsdesign.analysis.transfer import transfer_function
from fcsdesign.architectures.pitch_attitude import pitch_attitude
from fcsdesign.design import Demonstration, MarginSpec, PoleSpec, ResponseSpec
from fcsdesign.errors import DesignError
from fcsdesign.runner import run
from fcsdesign.tuning.pitch import pitch_attitude_tuning
from fcsdesign.tuning.template import DesignTemplate
from fcsdesign.tuning.tuner import Gain, Soft, crossover_frequency

STEP = math.radians(5.0)
ELEVATOR_LIMIT = math.radians(20.0)
ACTUATOR_TAU = 0.05
GAINS = (Gain("k_p", -8.0, -0.05, "log", "rad/rad"), Gain("k_i", -4.0, -0.002, "log", "1/s"),
         Gain("k_q", -5.0, -0.02, "log", "rad/(rad/s)"))


def architecture(plant, g):
    """The pitch-attitude hold with gains ``g`` (k_p, k_i, k_q)."""
    return pitch_attitude(plant, g["k_p"], g["k_i"], k_q=g["k_q"], actuator_tau=ACTUATOR_TAU)


def requirements(plant):
    return (
        MarginSpec(),
        PoleSpec(min_zeta=0.3, min_sigma=0.0, description="phugoid suppressed (closed-loop poles)",
                 source="UC3M notes, 'Phugoid suppression' (after Etkin & Reid 1996 "
                        "Fig. 8.5): attitude hold suppresses the phugoid"),
        ResponseSpec("theta_step", "theta", max_overshoot_pct=10.0, max_settling_time=15.0,
                     max_steady_state_error=0.01, source="design target"),
        ResponseSpec("theta_step", "delta_e", max_abs=ELEVATOR_LIMIT,
                     source="elevator travel +-20 deg"),
    )


def demonstrations(plant):
    return (Demonstration("theta_step", "theta_cmd", ("theta", "delta_e", "q"), amplitude=STEP,
                          duration=60.0, description="5 deg pitch-attitude step"),)


def classical(plant):
    """The classical first guess (root locus + grid); none where it does not apply."""
    try:
        return pitch_attitude_tuning(plant, actuator_tau=ACTUATOR_TAU).gains
    except DesignError:
        return None


def notes(design):
    z = transfer_function(design.plant, "delta_e", "theta").zeros
    slow = float(np.max(z.real)) if z.size else float("nan")
    return (f"slowest open-loop theta/delta_e zero at {slow:.4g} 1/s: a closed-loop root stays "
            "near it (slow creep of theta to its command)",)


TEMPLATE = DesignTemplate(
    name="pitch_attitude", title="Pitch-attitude hold",
    plant=lambda aircraft, condition: longitudinal(aircraft, condition, needs=("delta_e",)),
    architecture=architecture, gains=GAINS, requirements=requirements,
    demonstrations=demonstrations,
    soft=(Soft("bandwidth", crossover_frequency("delta_e_cmd"), scale=1.0),),
    initial=classical, root_locus=("theta_meas", "k_p"), notes=notes, kind="autopilot",
    stored=Path(__file__).with_suffix(".gains.yaml"))
design = TEMPLATE.design


if __name__ == "__main__":
    sys.exit(run(design, doc=__doc__))
