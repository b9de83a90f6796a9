"""Bank-angle (roll) controller with a washed-out yaw damper, B-747 cruise by default.

Requirements (stated here, checked by ``fcsdesign check`` and on every run):
  * gain margin >= 6 dB and phase margin >= 45 deg at every loop break (aileron and rudder
    commands, bank-angle and yaw-rate measurements, roll-rate feedback when used)
    (MIL-F-9490D §3.1.3.6);
  * the Dutch roll damped to the MIL-F-8785C Table VI Level 1 values for the aircraft's class
    and category (a design target for the yaw damper kept with the bank hold engaged: a bank
    hold is an autopilot mode, judged by these requirements, not by pilot-in-the-loop
    Levels, MIL-F-8785C §1.1);
  * recovery from an initial bank of 15 deg with phi_cmd = 0 (example of the UC3M Advanced
    Flight Mechanics notes, 'Roll Controller'): bank back within 1 deg of zero in <= 15 s;
  * a 15 deg bank command: phi settles at phi_cmd without steady-state error (< 1 %),
    overshoot <= 5 %, 5 %-settling <= 30 s, aileron within +-20 deg (0.349 rad, design limit).
Gains: aileron and rudder servos (K/tau)/(s + 1/tau) with tau_a = tau_r = 0.1 s (the UC3M
notes' J_a, J_r), K_a = 1 (the notes' K_a only multiplies K_phi). Free (gains()) and tuned by
fcsdesign.tuning (Level 1, the margins and the responses first, then the least bandwidth at
the aileron command): the bank gain K_phi, the roll-rate inner-loop gain K_pr, the integral
gain k_i on the bank error (it removes the steady-state error a type-0 bank loop leaves,
about 2.5 % on the B-747), the yaw damper K_r (its sign from the plant) and its washout
tau_w. The first guess is the classical design: the yaw damper as in
controllers/yaw_damper.py, then (K_phi, K_pr, k_i) by a grid search minimising the 5 %
settling time of the 15 deg command. The tuned gains for the B-747 are in
roll_controller.gains.yaml.

    python controllers/roll_controller.py [AIRCRAFT_FILE] [--condition NAME] [--gain k_phi=0.2]
"""

from __future__ import annotations

import math
import sys
from pathlib import Path

from fcsdesign import lateral
from fcsdesign.architectures.roll_controller import roll_controller
from fcsdesign.architectures.yaw_damper import damper_sign
from fcsdesign.design import Demonstration, MarginSpec, ResponseSpec
from fcsdesign.errors import DesignError
from fcsdesign.runner import run
from fcsdesign.tuning import grid, search, settling_time
from fcsdesign.tuning.template import DesignTemplate
from fcsdesign.tuning.tuner import Gain, Soft, crossover_frequency
from fcsdesign.tuning.yaw_damper import DutchRollSpec, yaw_damper_tuning

BANK = math.radians(15.0)
AILERON_LIMIT = math.radians(20.0)
TAU_A = TAU_R = 0.1
K_PHI_GRID = (0.8, 1.0, 1.3, 1.5, 2.0)
K_PR_GRID = (0.0, 0.5)
KI_RATIO_GRID = (0.005, 0.01, 0.02)
MAX_OVERSHOOT = 5.0
BANK_SOURCE = "UC3M notes, 'Roll Controller' example"


def classical(plant):
    """Yaw damper first, then the bank loop by grid search on a 15 deg bank command (0.05 s
    samples) with the overshoot and aileron limits; none where it does not apply."""
    try:
        yd = yaw_damper_tuning(plant, actuator_tau=TAU_R)
    except DesignError:
        return None
    k_r, tau_w = yd.gains["k_r"], yd.gains["tau_w"]

    def build(g):
        gains = {"k_phi": g["k_phi"], "k_pr": g["k_pr"], "k_i": g["ratio"] * g["k_phi"],
                 "k_r": k_r, "tau_w": tau_w}
        return gains, architecture(plant, gains)

    found = search(
        plant, grid(k_phi=K_PHI_GRID, k_pr=K_PR_GRID, ratio=KI_RATIO_GRID), build,
        objective=settling_time("search_step", "phi"),
        requirements=(ResponseSpec("search_step", "phi", max_overshoot_pct=MAX_OVERSHOOT),
                      ResponseSpec("search_step", "delta_a", max_abs=AILERON_LIMIT)),
        demonstrations=(Demonstration("search_step", "phi_cmd", ("phi", "delta_a"),
                                      amplitude=BANK, duration=60.0, samples=1201),))
    return None if found.best is None else dict(found.best.gains)


def gains(plant):
    """The free gains (K_r with the yaw damper's sign)."""
    sign = damper_sign(plant)
    lo, hi = sorted((sign * 0.02, sign * 10.0))
    return (Gain("k_phi", 0.05, 10.0, "log", "rad/rad"),
            Gain("k_pr", 0.0, 3.0, "linear", "rad/(rad/s)"),
            Gain("k_i", 0.0005, 1.0, "log", "1/s"),
            Gain("k_r", lo, hi, "log", "rad/(rad/s)"), Gain("tau_w", 0.5, 60.0, "log", "s"))


def architecture(plant, g):
    return roll_controller(plant, g["k_phi"], g["k_r"], k_pr=g["k_pr"], k_i=g["k_i"],
                           tau_a=TAU_A, tau_r=TAU_R, tau_w=g["tau_w"])


def requirements(plant):
    return (
        MarginSpec(),
        DutchRollSpec(1, source="design target: MIL-F-8785C Table VI Level 1 values"),
        ResponseSpec("bank_recovery", "phi", max_settling_time=15.0, settling_band=1.0 / 15.0,
                     source=f"{BANK_SOURCE}: recovery from phi = 15 deg; back within 1 deg"),
        ResponseSpec("bank_command", "phi", max_overshoot_pct=MAX_OVERSHOOT,
                     max_settling_time=30.0, max_steady_state_error=0.01,
                     source=f"{BANK_SOURCE}: phi_cmd = 15 deg; design targets"),
        ResponseSpec("bank_command", "delta_a", max_abs=AILERON_LIMIT,
                     source="aileron travel +-20 deg (design limit)"),
        ResponseSpec("bank_recovery", "delta_a", max_abs=AILERON_LIMIT,
                     source="aileron travel +-20 deg (design limit)"),
    )


def demonstrations(plant):
    return (
        Demonstration("bank_recovery", "phi_cmd", ("phi", "delta_a", "delta_r", "beta"),
                      duration=40.0, x0={"phi": BANK}, description="recovery from phi0 = 15 deg"),
        Demonstration("bank_command", "phi_cmd", ("phi", "delta_a", "delta_r", "r"),
                      amplitude=BANK, duration=60.0, description="phi_cmd = 15 deg step"),
    )


TEMPLATE = DesignTemplate(
    name="roll_controller", title="Bank-angle controller with yaw damper",
    plant=lambda aircraft, condition: lateral(aircraft, condition,
                                              needs=("delta_a", "delta_r")),
    architecture=architecture, gains=gains, requirements=requirements,
    demonstrations=demonstrations,
    soft=(Soft("bandwidth", crossover_frequency("delta_a_cmd"), scale=1.0),),
    initial=classical, root_locus=("phi_meas", "k_phi"), kind="autopilot",
    notes=lambda d: ("yaw damper delta_r = +K_r r_wo (positive feedback in u = -K y, "
                     "r/delta_r < 0)",),
    stored=Path(__file__).with_suffix(".gains.yaml"))
design = TEMPLATE.design


if __name__ == "__main__":
    sys.exit(run(design, doc=__doc__))
