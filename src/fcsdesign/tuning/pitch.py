"""Tuning of the pitch-attitude hold (:func:`fcsdesign.architectures.pitch_attitude`), shared by
the classical design script and the LQI script's comparison.

The pitch-rate damper gain k_q by root locus of the q loop to short-period ζ (Etkin & Reid
(1996) §8.4, the pitch damper), then the PI gains (k_p, k_i = r k_p) by a search minimising
the 5 %-settling time of a θ step with a bounded overshoot (elevator trailing edge down
positive: every gain is negative).
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import replace

from fcsdesign.analysis.modes import modes
from fcsdesign.architectures.pitch_attitude import pitch_attitude
from fcsdesign.design.model import Demonstration
from fcsdesign.design.specs import ResponseSpec
from fcsdesign.errors import DesignError
from fcsdesign.plant.model import Plant
from fcsdesign.tuning.model import Step, Tuning
from fcsdesign.tuning.rootlocus import gain_for_damping
from fcsdesign.tuning.search import grid, search, settling_time

KP_GRID = (-0.5, -0.75, -1.0, -1.5, -2.0, -3.0)
KI_RATIO_GRID = (0.05, 0.1, 0.15, 0.2, 0.3)


def pitch_damper_step(plant: Plant, zeta: float = 0.7, actuator_tau: float = 0.05) -> Step:
    """k_q: the q-loop root-locus gain putting the short-period branch at ``zeta``."""
    probe = pitch_attitude(plant, 0.0, k_q=-1.0, actuator_tau=actuator_tau)
    sp = modes(plant).short_period
    if sp is None:
        raise DesignError(f"{plant.where}: pitch damper: no short period identified in the "
                          "plant")
    try:
        c = gain_for_damping(probe, "q_fb", zeta, near=sp.eigenvalues[0], gain="k_q")
    except DesignError:
        raise DesignError(f"pitch damper: no gain gives short-period zeta = {zeta} on the "
                          "root locus of the q loop") from None
    k_q = -c.gains["k_q"]
    return Step("k_q", f"k_q from the root locus of the q loop for short-period zeta = "
                       f"{zeta} (K = {k_q:.3f})", {"k_q": k_q},
                (replace(c, gains={"k_q": k_q}),))


def pitch_attitude_tuning(plant: Plant, *, actuator_tau: float = 0.05,
                          kp_grid: Sequence[float] = KP_GRID,
                          ki_ratio_grid: Sequence[float] = KI_RATIO_GRID,
                          zeta_sp: float = 0.7, max_overshoot_pct: float = 10.0,
                          duration: float = 60.0) -> Tuning:
    """k_q by root locus, then (k_p, k_i) by grid search (see the module docstring)."""
    damper = pitch_damper_step(plant, zeta_sp, actuator_tau)
    k_q = damper.gains["k_q"]
    demo = Demonstration("search_step", "theta_cmd", ("theta",), duration=duration)
    found = search(
        plant, grid(k_p=kp_grid, ratio=ki_ratio_grid),
        lambda g: ({"k_p": g["k_p"], "k_i": g["ratio"] * g["k_p"], "k_q": k_q},
                   pitch_attitude(plant, g["k_p"], g["ratio"] * g["k_p"], k_q=k_q,
                                  actuator_tau=actuator_tau)),
        objective=settling_time("search_step", "theta"),
        requirements=(ResponseSpec("search_step", "theta",
                                   max_overshoot_pct=max_overshoot_pct),),
        demonstrations=(demo,))
    if found.best is None:
        raise DesignError(f"pitch attitude: no (k_p, k_i) in the search grid settles with "
                          f"overshoot <= {max_overshoot_pct:g} %")
    pi = found.step("k_p, k_i", f"(k_p, k_i) by grid search over k_p in {tuple(kp_grid)}, "
                                f"k_i/k_p in {tuple(ki_ratio_grid)}, minimising the 5 % "
                                f"settling time of a theta step with overshoot <= "
                                f"{max_overshoot_pct:g} %")
    best = found.best.gains
    return Tuning({"k_p": best["k_p"], "k_i": best["k_i"], "k_q": k_q}, (damper, pi))
