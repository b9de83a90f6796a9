"""Yaw damper with washout, B-747 cruise by default.

Requirements (stated here, checked by ``fcsdesign check`` and on every run):
  * gain margin >= 6 dB and phase margin >= 45 deg at every loop break (rudder command
    delta_r_cmd, yaw-rate measurement r_meas) (MIL-F-9490D §3.1.3.6);
  * Dutch roll at MIL-F-8785C Level 1 for the aircraft's class and category (§3.3.1.1
    Table VI; B-747 Class III, Category B: zeta_d >= 0.08, zeta_d omega_nd >= 0.15 rad/s,
    omega_nd >= 0.4 rad/s; the open-loop B-747 Dutch roll, zeta 0.035, is Level 3), judged
    on the closed loop by the compliance engine (fcsdesign.requirements.evaluate_condition);
  * no steady-turn opposition: the damper's steady rudder per unit steady yaw rate is zero
    (the washout removes it; a pure r -> delta_r damper would fight every turn).
Gains: K_r (the damper gain, its sign from the plant: damper_sign) and the washout time
constant tau_w are free (gains()) and tuned by fcsdesign.tuning (Level 1 and the margins
first, then the quickest wash-out and the least bandwidth), starting from the classical
design (fcsdesign.tuning.yaw_damper): for each tau_w of a family, K_r from the root locus of
the loop at delta_r_cmd to Dutch-roll zeta = 0.25, the shortest passing tau_w. Rudder
actuator 1/(0.1 s + 1), ideal yaw-rate gyro. Sign: rudder trailing edge left positive,
N_dr < 0, so r/delta_r < 0 and delta_r = +K_r r_wo with K_r > 0 (positive feedback in the
u = -K y convention). The tuned gains for the B-747 are in yaw_damper.gains.yaml.

    python controllers/yaw_damper.py [AIRCRAFT_FILE] [--condition NAME] [--gain k_r=0.2]
"""

from __future__ import annotations

import math
import sys
from functools import partial
from pathlib import Path

import numpy as np

from fcsdesign import lateral
from fcsdesign.analysis.lateral_metrics import rudder_per_yaw_rate, washout_point
from fcsdesign.architectures.yaw_damper import damper_sign, yaw_damper
from fcsdesign.design import CheckResult, Demonstration, FlyingQualitiesSpec, MarginSpec
from fcsdesign.errors import DesignError
from fcsdesign.runner import run
from fcsdesign.tuning.template import DesignTemplate
from fcsdesign.tuning.tuner import Gain, Soft, crossover_frequency
from fcsdesign.tuning.yaw_damper import (
    DUTCH_ROLL_IDS,
    TAU_W_FAMILY,
    damper_locus,
    dutch_roll_level,
    table_vi,
    yaw_damper_tuning,
)

ACTUATOR_TAU = 0.1
ZETA_TARGET = 0.25
SIDESLIP = math.radians(2.0)
BANK = math.radians(30.0)


class SteadyTurnSpec:
    """The damper's steady rudder per unit steady yaw rate must be zero (washout)."""

    depends_on_plant = False  # reads the controller only: evaluated once per sweep group

    source = ("UC3M Advanced Flight Mechanics notes, 'Yaw damper' (Etkin & Reid 1996 eq. "
              "7.8.12): the washout keeps the damper from opposing a steady turn")

    def checks(self, design, closed_loop) -> list:
        k = rudder_per_yaw_rate(design.architecture)
        return [CheckResult("steady-turn opposition", "r_meas", abs(k), 1e-9, abs(k) <= 1e-9,
                            f"steady rudder per unit steady yaw rate {k:.3g} s (0 required: "
                            "washout)", self.source)]


def gains(plant):
    """The free gains: K_r with the damper's sign (damper_sign), tau_w."""
    sign = damper_sign(plant)
    lo, hi = sorted((sign * 0.02, sign * 10.0))
    return (Gain("k_r", lo, hi, "log", "rad/(rad/s)"), Gain("tau_w", 0.5, 60.0, "log", "s"))


def architecture(plant, g):
    return yaw_damper(plant, g["k_r"], g["tau_w"], actuator_tau=ACTUATOR_TAU)


def requirements(plant):
    return (MarginSpec(), FlyingQualitiesSpec(level=1, requirement_ids=DUTCH_ROLL_IDS),
            SteadyTurnSpec())


def demonstrations(plant):
    return (
        Demonstration("sideslip_2deg", "delta_a", ("beta", "r", "delta_r"), duration=40.0,
                      x0={"v": plant.V * math.sin(SIDESLIP)}, description="2 deg initial "
                      "sideslip"),
        Demonstration("aileron_step", "delta_a", ("r", "delta_r_cmd"),
                      amplitude=math.radians(1.0), duration=60.0,
                      description="1 deg aileron step (turn entry)"),
    )


def classical(plant):
    """The classical first guess (root locus over a tau_w family); none where it fails."""
    try:
        return yaw_damper_tuning(plant, TAU_W_FAMILY, ZETA_TARGET, ACTUATOR_TAU).gains
    except DesignError:
        return None


def notes(design):
    plant, g = design.plant, design.gains
    ol = dutch_roll_level(plant, plant.mil_class, plant.category, plant.V)
    wo = washout_point(yaw_damper(plant, g["k_r"], None, actuator_tau=ACTUATOR_TAU),
                       plant, plant.V, plant.g, BANK)
    return (f"open-loop Dutch roll: zeta {ol.zeta:.3f}, omega_n {ol.omega_n:.3f} rad/s, "
            f"Level {ol.level if ol.level <= 3 else '>3'}",
            f"without washout the same K_r holds {wo.turn_rudder_deg:.2f} deg of rudder "
            f"against a steady {math.degrees(BANK):g} deg banked turn"
            + (f" (turn-rate ratio {wo.turn_rate_ratio:.3g})" if wo.turn_rate_ratio is not None
               else ""))


TEMPLATE = DesignTemplate(
    name="yaw_damper", title="Yaw damper with washout",
    plant=lambda aircraft, condition: lateral(aircraft, condition, needs=("delta_r",)),
    architecture=architecture, gains=gains, requirements=requirements,
    demonstrations=demonstrations,
    soft=(Soft("washout time constant", lambda cl: cl.design.gains["tau_w"], scale=5.0),
          Soft("bandwidth", crossover_frequency("delta_r_cmd"), scale=1.0)),
    initial=classical, root_locus=("delta_r_cmd", "k_r"), notes=notes,
    kind="SAS", pilot_input="delta_a",
    extra_figures=lambda result: _figures(result),
    stored=Path(__file__).with_suffix(".gains.yaml"))
design = TEMPLATE.design


def _figures(result) -> list:
    from fcsdesign.analysis.time import step
    from fcsdesign.plotting.design import DesignFigure
    from fcsdesign.plotting.lateral import (
        plot_time_histories,
        plot_washout_root_loci,
        plot_washout_trade,
    )

    d = result.design
    plant = d.plant
    k_r, tw0 = d.gains["k_r"], d.gains["tau_w"]
    zmin, zwmin, _ = table_vi(1, plant.mil_class, plant.category)
    rows = []
    for tw in sorted({1.0, 2.0, float(tw0), 5.0}) + [None]:
        rl = damper_locus(plant, tw, damper_sign(plant), ACTUATOR_TAU).locus
        label = "no washout" if tw is None else f"tau_w = {tw:g} s"
        rows.append((label, rl, abs(k_r) if tw == tw0 else None))
    figs = [DesignFigure(
        "root_loci_washout_family", partial(
            plot_washout_root_loci, rows, zeta_min=zmin, sigma_min=zwmin,
            title=f"{d.title}: system poles for varying washout time constant\n"
                  f"{d.aircraft.name}"),
        "Root loci of the rudder loop against the damper gain for several washout time "
        "constants, with the Table VI Level 1 lines", kind="root_locus")]
    taus = (0.5, 1.0, 1.5, 2.0, 3.0, 4.0, 5.0, 8.0)
    pts = [washout_point(yaw_damper(plant, k_r, tw, actuator_tau=ACTUATOR_TAU), plant,
                         plant.V, plant.g, BANK) for tw in taus]
    none = washout_point(yaw_damper(plant, k_r, None, actuator_tau=ACTUATOR_TAU), plant,
                         plant.V, plant.g, BANK)
    lvl = dutch_roll_level(result.closed_loop.sys, plant.mil_class, plant.category, plant.V)
    figs.append(DesignFigure("washout_trade", partial(
        plot_washout_trade, taus, [p.zeta_d for p in pts], [p.turn_rudder_deg for p in pts],
        none.turn_rudder_deg,
        zeta_required=lvl.zeta_required, bank_deg=math.degrees(BANK),
        title=f"{d.title}: Dutch-roll damping vs steady-turn opposition (K_r = {k_r:.3g} s)"),
        "Dutch-roll damping against the steady-turn rudder the damper holds, for the washout "
        "time constant", kind="trade"))
    T = 600.0  # about 4 spiral time constants: the washed-out command decays with the turn
    hist = []
    for label, tw in ((f"washout tau_w = {tw0:g} s", tw0), ("no washout", None)):
        arch = yaw_damper(plant, k_r, tw, actuator_tau=ACTUATOR_TAU)
        r = step(arch.closed_loop, "delta_a", "delta_r_cmd", T=T)
        hist.append((r.t, label, np.degrees(math.radians(1.0) * r.y)))
    t = hist[0][0]
    figs.append(DesignFigure("turn_entry_rudder", partial(
        plot_time_histories, t, [(lab, np.interp(t, tt, y)) for tt, lab, y in hist],
        title="Yaw damper: rudder command after a 1 deg aileron step\n"
              "(steady turn: opposed without washout, not with it)",
        ylabel="delta_r_cmd [deg]"),
        "Rudder command after a 1 deg aileron step, with and without washout", kind="time"))
    return figs


if __name__ == "__main__":
    sys.exit(run(design, doc=__doc__))
