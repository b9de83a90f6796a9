"""Bank-angle (roll) controller with a washed-out yaw damper, B-747 cruise by default.

Requirements (stated here, checked by ``fcsdesign check`` and on every run):
  * gain margin >= 6 dB and phase margin >= 45 deg at every loop break (aileron and rudder
    commands, bank-angle and yaw-rate measurements, roll-rate feedback when used)
    (MIL-F-9490D §3.1.3.6);
  * Dutch roll at MIL-F-8785C Level 1 (Table VI) for the aircraft's class and category;
  * recovery from an initial bank of 15 deg with phi_cmd = 0 (example of the UC3M Advanced
    Flight Mechanics notes, 'Roll Controller'): bank back within 1 deg of zero in <= 15 s;
  * a 15 deg bank command: phi settles at phi_cmd without steady-state error (< 1 %),
    overshoot <= 5 %, 5 %-settling <= 30 s, aileron within +-20 deg (0.349 rad, design limit).
Gains: aileron and rudder servos (K/tau)/(s + 1/tau) with tau_a = tau_r = 0.1 s (the lecture
notes' J_a, J_r); yaw damper K_r, tau_w tuned as in controllers/yaw_damper.py
(fcsdesign.tuning.yaw_damper: root locus to Dutch-roll zeta 0.25, shortest passing tau_w);
then (K_phi, K_pr, k_i) by grid search over
the bank gain, the roll-rate inner-loop gain and the integral ratio, minimising the 5 %
settling time of the 15 deg command subject to the overshoot and aileron limits. K_a = 1
(the lecture notes' K_a only multiplies K_phi). Integral action on the bank error removes the
steady-state error a type-0 bank loop leaves (about 2.5 % on the B-747).

    python controllers/roll_controller.py [AIRCRAFT_FILE] [--condition NAME] [--gain k_phi=0.2]
"""

from __future__ import annotations

import math
import sys

from fcsdesign import lateral
from fcsdesign.architectures.roll_controller import roll_controller
from fcsdesign.design import (
    Demonstration,
    Design,
    FlyingQualitiesSpec,
    MarginSpec,
    ResponseSpec,
    resolve_aircraft,
)
from fcsdesign.errors import DesignError
from fcsdesign.runner import run
from fcsdesign.tuning import Tuning, grid, search, settling_time
from fcsdesign.tuning.yaw_damper import DUTCH_ROLL_IDS, yaw_damper_tuning

BANK = math.radians(15.0)
AILERON_LIMIT = math.radians(20.0)
TAU_A = TAU_R = 0.1
K_PHI_GRID = (0.8, 1.0, 1.3, 1.5, 2.0)
K_PR_GRID = (0.0, 0.5)
KI_RATIO_GRID = (0.005, 0.01, 0.02)
MAX_OVERSHOOT = 5.0
BANK_SOURCE = "UC3M notes, 'Roll Controller' example"


def tune(plant) -> Tuning:
    """Yaw damper first, then the bank loop by grid search on a 15 deg bank command (0.05 s
    samples) with the overshoot and aileron limits."""
    yd = yaw_damper_tuning(plant, actuator_tau=TAU_R)
    k_r, tau_w = yd.gains["k_r"], yd.gains["tau_w"]

    def build(g):
        gains = {"k_phi": g["k_phi"], "k_pr": g["k_pr"], "k_i": g["ratio"] * g["k_phi"],
                 "k_r": k_r, "tau_w": tau_w}
        return gains, roll_controller(plant, g["k_phi"], k_r, k_pr=g["k_pr"],
                                      k_i=gains["k_i"], tau_a=TAU_A, tau_r=TAU_R, tau_w=tau_w)

    found = search(
        plant, grid(k_phi=K_PHI_GRID, k_pr=K_PR_GRID, ratio=KI_RATIO_GRID), build,
        objective=settling_time("search_step", "phi"),
        requirements=(ResponseSpec("search_step", "phi", max_overshoot_pct=MAX_OVERSHOOT),
                      ResponseSpec("search_step", "delta_a", max_abs=AILERON_LIMIT)),
        demonstrations=(Demonstration("search_step", "phi_cmd", ("phi", "delta_a"),
                                      amplitude=BANK, duration=60.0, samples=1201),))
    if found.best is None:
        raise DesignError("roll controller: no (K_phi, K_pr, k_i) in the grid settles with "
                          f"overshoot <= {MAX_OVERSHOOT} % and aileron <= 20 deg")
    bank = found.step("k_phi, k_pr, k_i", (
        f"then (K_phi, K_pr, k_i) by grid search over K_phi in {K_PHI_GRID}, K_pr in "
        f"{K_PR_GRID}, k_i/K_phi in {KI_RATIO_GRID}, minimising the 5 % settling time of a 15 "
        f"deg bank command with overshoot <= {MAX_OVERSHOOT} % and |delta_a| <= 20 deg"))
    return Tuning(dict(found.best.gains), yd.steps + (bank,),
                  summary=f"yaw damper: {yd.method}; {bank.method}")


def design(aircraft=None, condition=None, gains=None) -> Design:
    """The roll-controller design (gains may be overridden, e.g. for a detuned check)."""
    plant = lateral(resolve_aircraft(aircraft), condition)
    tuned = tune(plant).with_overrides(gains)
    g = tuned.gains
    arch = roll_controller(plant, g["k_phi"], g["k_r"], k_pr=g["k_pr"], k_i=g["k_i"],
                           tau_a=TAU_A, tau_r=TAU_R, tau_w=g["tau_w"])
    return Design(
        name="roll_controller", title="Bank-angle controller with yaw damper", plant=plant,
        architecture=arch, method=tuned.method, tuning=tuned,
        requirements=(
            MarginSpec(),
            FlyingQualitiesSpec(level=1, requirement_ids=DUTCH_ROLL_IDS),
            ResponseSpec("bank_recovery", "phi", max_settling_time=15.0,
                         settling_band=1.0 / 15.0,
                         source=f"{BANK_SOURCE}: recovery from phi = 15 deg; back within "
                                "1 deg"),
            ResponseSpec("bank_command", "phi", max_overshoot_pct=MAX_OVERSHOOT,
                         max_settling_time=30.0, max_steady_state_error=0.01,
                         source=f"{BANK_SOURCE}: phi_cmd = 15 deg; design targets"),
            ResponseSpec("bank_command", "delta_a", max_abs=AILERON_LIMIT,
                         source="aileron travel +-20 deg (design limit)"),
            ResponseSpec("bank_recovery", "delta_a", max_abs=AILERON_LIMIT,
                         source="aileron travel +-20 deg (design limit)"),
        ),
        demonstrations=(
            Demonstration("bank_recovery", "phi_cmd", ("phi", "delta_a", "delta_r", "beta"),
                          duration=40.0, x0={"phi": BANK},
                          description="recovery from phi0 = 15 deg"),
            Demonstration("bank_command", "phi_cmd", ("phi", "delta_a", "delta_r", "r"),
                          amplitude=BANK, duration=60.0,
                          description="phi_cmd = 15 deg step"),
        ),
        root_locus=("phi_meas", "k_phi"),
        notes=("yaw damper delta_r = +K_r r_wo (positive feedback in u = -K y, r/delta_r < 0)",),
    )


if __name__ == "__main__":
    sys.exit(run(design, doc=__doc__))
