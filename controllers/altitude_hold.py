"""Altitude hold with speed hold (the seed's elevator + throttle structure), B-747 by default.

Structure (seed S0 l.5093-5219, seeds-digest §3.3): δe = J_e(s)(k(h_cmd − h) − θ) with
J_e(s) = (a0/s + a1 + a2 s)/(1 + τ_e s), τ_e = 0.1 s; δp = J_p(s) C_p(s)(u_cmd − u) with
C_p(s) = b0/s + b1 (b2 = 0) and engine lag J_p(s) = 1/(1 + 2 s).

Requirements (stated here, checked on every run):
  * gain margin >= 6 dB and phase margin >= 45 deg at every loop break (MIL-F-9490D §3.1.3.6);
  * phugoid suppressed: every closed-loop pole with zeta >= 0.3;
  * a 30 m (98 ft) altitude step: overshoot <= 10 %, 5 %-settling <= 90 s, steady-state error
    < 1 %, airspeed held within 1 m/s;
  * elevator within +-20 deg (0.349 rad) and throttle increment within +-0.3.
Gains: a2 by root locus of the attitude loop (a1 = a0 = k = 0) to short-period zeta = 0.7;
a1 by root locus to phugoid zeta = 0.6, a0 = 0.1 a1; then for each throttle PI on a short
grid (b1, b0/b1) the height gain k by root locus of the altitude loop to zeta = 0.4, keeping
the combination with the shortest 5 %-settling of the altitude step and overshoot <= 10 %.
Signs: elevator trailing edge down positive, so a0, a1, a2 < 0; k, b0, b1 > 0.

    python controllers/altitude_hold.py [AIRCRAFT_FILE] [--condition NAME] [--gain k=0.001]
"""

from __future__ import annotations

import math
import sys

from fcsdesign import longitudinal
from fcsdesign.analysis.loops import break_loop
from fcsdesign.analysis.rootlocus import root_locus
from fcsdesign.analysis.time import step, step_metrics
from fcsdesign.architectures.altitude_hold import altitude_hold
from fcsdesign.design import Demonstration, Design, MarginSpec, PoleSpec, ResponseSpec
from fcsdesign.design.script import resolve_aircraft, run
from fcsdesign.errors import DesignError

STEP = 30.0                      # m altitude command
SPEED_TOLERANCE = 1.0            # m/s
ELEVATOR_LIMIT = math.radians(20.0)
THROTTLE_LIMIT = 0.3
TAU_E = 0.1                      # s, the lag of J_e
TAU_P = 2.0                      # s, engine lag J_p
B1_GRID = (0.02, 0.05, 0.1)      # throttle per m/s
B0_RATIO_GRID = (0.05, 0.1)      # b0/b1, 1/s


def _gain_for(arch, signal: str, zeta: float, what: str) -> float:
    pt = root_locus(break_loop(list(arch.blocks), signal), sign=1).gain_for_damping(zeta)
    if pt is None:
        raise DesignError(f"altitude hold: no gain on the {signal} root locus gives {what} "
                          f"zeta = {zeta}")
    return pt.K


def build(plant, g: dict[str, float]):
    """The architecture for the gains ``g``."""
    return altitude_hold(plant, g["a0"], g["a1"], g["a2"], g["k"], g["b0"], g["b1"],
                         tau_e=TAU_E, tau_p=TAU_P)


def choose_gains(plant) -> tuple[dict[str, float], str]:
    """Root loci for a2, a1 and k; a short grid for the throttle PI."""
    a2 = -_gain_for(altitude_hold(plant, 0.0, 0.0, -1.0, 0.0, tau_e=TAU_E, tau_p=TAU_P),
                    "theta_meas", 0.7, "short-period")
    a1 = -_gain_for(altitude_hold(plant, 0.0, -1.0, a2, 0.0, tau_e=TAU_E, tau_p=TAU_P),
                    "theta_meas", 0.6, "phugoid")
    a0 = 0.1 * a1
    best = None
    for b1 in B1_GRID:
        for ratio in B0_RATIO_GRID:
            g = {"a0": a0, "a1": a1, "a2": a2, "k": 1.0, "b0": ratio * b1, "b1": b1}
            try:
                g["k"] = _gain_for(build(plant, g), "h_meas", 0.4, "altitude-loop")
            except DesignError:
                continue
            m = step_metrics(step(build(plant, g).closed_loop, "h_cmd", "h", T=200.0),
                             band=0.05)
            if m.status != "settled" or m.overshoot_pct > 10.0:
                continue
            if best is None or m.settling_time < best[0]:
                best = (m.settling_time, g)
    if best is None:
        raise DesignError("altitude hold: no throttle PI in the search grid gives a settled "
                          "altitude step with overshoot <= 10 %")
    method = (f"a2 by root locus of the attitude loop to short-period zeta = 0.7 ({a2:.4g}); "
              f"a1 by root locus to phugoid zeta = 0.6 ({a1:.4g}), a0 = 0.1 a1; k by root "
              f"locus of the altitude loop to zeta = 0.4 for each (b1, b0/b1) in {B1_GRID} x "
              f"{B0_RATIO_GRID}, keeping the shortest 5 % settling with overshoot <= 10 %")
    return best[1], method


def slow_root_locus(result) -> dict:
    """Extra figure: the altitude-loop root locus zoomed on the slow (phugoid, height) poles."""
    from fcsdesign.plotting import plot_root_locus

    d = result.design
    k = d.gains["k"]
    rl = root_locus(break_loop(list(d.architecture.blocks), "h_meas") / k, sign=1)
    return {"root_locus_slow": plot_root_locus(
        rl, chosen=[k], zoom=((-0.5, 0.1), (-0.4, 0.4)),
        title=f"{d.title}: root locus at h_meas (gain k = {k:.3g} rad/m), slow poles")}


def design(aircraft=None, condition=None, gains=None) -> Design:
    """The altitude-hold design (gains may be overridden, e.g. for a detuned check)."""
    ac = resolve_aircraft(aircraft)
    cond = ac.condition(condition)
    plant = longitudinal(ac, cond.name, altitude=True, needs=("delta_e", "delta_t"))
    chosen, method = choose_gains(plant)
    if gains:
        unknown = set(gains) - set(chosen)
        if unknown:
            raise DesignError(f"--gain {sorted(unknown)}; expected one of {sorted(chosen)}")
        chosen.update(gains)
        method += f"; overridden by the user: {gains}"
    return Design(
        name="altitude_hold", title="Altitude hold (seed structure)", aircraft=ac,
        condition=cond.name, plant=plant, architecture=build(plant, chosen), method=method,
        requirements=(
            MarginSpec(),
            PoleSpec(min_zeta=0.3, min_sigma=0.0,
                     description="phugoid suppressed (closed-loop poles)",
                     source="seed S0 l.5105-5140: elevator and throttle together"),
            ResponseSpec("altitude_step", "h", max_overshoot_pct=10.0, max_settling_time=90.0,
                         max_steady_state_error=0.01, source="design target"),
            ResponseSpec("altitude_step", "u", max_abs=SPEED_TOLERANCE,
                         source="speed held during the altitude change"),
            ResponseSpec("altitude_step", "delta_e", max_abs=ELEVATOR_LIMIT,
                         source="elevator travel +-20 deg"),
            ResponseSpec("altitude_step", "delta_t", max_abs=THROTTLE_LIMIT,
                         source="throttle travel about trim"),
        ),
        demonstrations=(Demonstration("altitude_step", "h_cmd",
                                      ("h", "u", "theta", "delta_e", "delta_t"),
                                      amplitude=STEP, duration=200.0,
                                      description=f"{STEP:g} m altitude step"),),
        root_locus=("h_meas", "k"),
        extra_figures=slow_root_locus,
        notes=(f"J_e lag tau_e = {TAU_E:g} s and engine lag tau_p = {TAU_P:g} s chosen here "
               "(the seed gives no values)",),
    )


if __name__ == "__main__":
    sys.exit(run(design, doc=__doc__))
