"""Tuning of the yaw damper with washout (:func:`fcsdesign.architectures.yaw_damper`), shared by
the yaw-damper and roll-controller design scripts.

For each washout time constant τw, the damper gain K_r is read from the root locus of the loop
broken at the rudder command where the Dutch-roll branch reaches a target ζ; the shortest τw
whose design has a Level 1 Dutch roll (MIL-F-8785C §3.3.1.1 Table VI, judged by the
compliance engine) and the MIL-F-9490D margins at both loop breaks is chosen (Etkin & Reid
(1996) §8.8; McRuer, Ashkenas & Graham, *Aircraft Dynamics and Automatic Control* (1973)
§9 on washed-out yaw dampers). The candidates keep their root loci for the figures.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

import control as ct

from fcsdesign.analysis.modes import ModeTable, modes
from fcsdesign.analysis.rootlocus import RootLocus
from fcsdesign.architectures.yaw_damper import damper_sign, yaw_damper
from fcsdesign.design.specs import MarginSpec, level_margin
from fcsdesign.errors import DesignError, RequirementError
from fcsdesign.plant.model import Plant
from fcsdesign.requirements.core import CheckResult, worst_level
from fcsdesign.requirements.measurements import phi_beta
from fcsdesign.requirements.mil_f_8785c import check_dutch_roll, table_vi_row
from fcsdesign.tuning.model import Candidate, Step, Tuning
from fcsdesign.tuning.rootlocus import branch_near, locus_at
from fcsdesign.tuning.search import search

TAU_W_FAMILY = (1.0, 1.5, 2.0, 3.0, 4.0, 5.0)
DUTCH_ROLL_IDS = ("dutch_roll_damping", "dutch_roll_frequency")


def table_vi(level: int, mil_class: str, category: str,
             phase: str | None = None) -> tuple[float, float, float]:
    """(min ζd, min ζd ωnd [rad/s], min ωnd [rad/s]) of MIL-F-8785C Table VI, from the
    compliance engine's data (a missing ζd ωnd minimum is 0)."""
    try:
        row = table_vi_row(level, mil_class, category, phase)
    except RequirementError as exc:
        raise DesignError(f"Table VI: {exc}") from None
    return float(row["zeta_min"]), float(row["zeta_wn_min"] or 0.0), float(row["wn_min"])


@dataclass(frozen=True)
class DutchRollPoint:
    """A system's Dutch roll judged by MIL-F-8785C Table VI: ζd, ωnd [rad/s], |φ/β|d, the
    Level attained (worse of damping and frequency; 4 = worse than Level 3) and the Level 1
    requirements at this frequency (ζ with the ζω rule, the |φ/β| increment and the Class III
    cap; ωn)."""

    zeta: float
    omega_n: float
    phi_beta: float | None
    level: int
    zeta_required: float
    omega_required: float
    checks: tuple[Any, ...] = ()

    def to_dict(self) -> dict:
        return {"zeta": self.zeta, "omega_n_rad_s": self.omega_n,
                "zeta_omega_rad_s": self.zeta * self.omega_n, "phi_beta": self.phi_beta,
                "level": self.level, "zeta_required": self.zeta_required,
                "omega_required_rad_s": self.omega_required}

    def __str__(self) -> str:
        return (f"Dutch roll zeta {self.zeta:.3f}, omega_n {self.omega_n:.3f} rad/s, zeta*omega "
                f"{self.zeta * self.omega_n:.3f} rad/s: Level "
                f"{self.level if self.level <= 3 else '>3'}")


def dutch_roll_level(sys: ct.StateSpace, mil_class: str, category: str, V: float,
                     phase: str | None = None, table: ModeTable | None = None
                     ) -> DutchRollPoint:
    """The Dutch roll of ``sys`` (identified by :func:`fcsdesign.modes`, or given as its mode
    ``table``) against Table VI, through the engine's
    :func:`~fcsdesign.requirements.mil_f_8785c.check_dutch_roll`."""
    dr = (table if table is not None else modes(sys)).dutch_roll
    if dr is None or dr.zeta is None or dr.omega_n is None:
        raise DesignError("Dutch roll: no Dutch-roll pair identified among the closed-loop "
                          "poles; expected an oscillatory beta/r mode")
    try:
        pb = phi_beta(sys, complex(dr.eigenvalues[0]), V)
    except RequirementError:
        pb = None
    d, f = check_dutch_roll(float(dr.zeta), float(dr.omega_n), pb, category, mil_class, phase)
    return DutchRollPoint(float(dr.zeta), float(dr.omega_n), pb, worst_level([d, f]),
                          float(d.bounds[1].lo), float(f.bounds[1].lo), (d, f))


@dataclass(frozen=True)
class DutchRollSpec:
    """Requirement: the closed loop's Dutch roll at ``level`` or better (Table VI), judged on
    the modes alone — the light form of :class:`fcsdesign.design.specs.FlyingQualitiesSpec`
    with the Dutch-roll ids, used while searching."""

    level: int = 1
    source: str = "MIL-F-8785C §3.3.1.1 Table VI"

    def checks(self, design: Any, closed_loop: Any) -> list[CheckResult]:
        p = design.plant
        pt = dutch_roll_level(closed_loop.sys, p.mil_class, p.category, p.V,
                              table=closed_loop.modes)
        return [CheckResult(f"MIL-F-8785C {c.id}", None, float(c.level), float(self.level),
                            c.level <= self.level, f"{c.id}: Level {c.level}", self.source,
                            level_margin(c, self.level))
                for c in pt.checks]


@dataclass(frozen=True)
class DamperLocus:
    """The rudder-loop root locus of one washout time constant (unit gain) and the index of
    its Dutch-roll branch."""

    tau_w: float | None
    locus: RootLocus
    branch: int


def damper_locus(plant: Plant, tau_w: float | None, sign: int,
                 actuator_tau: float | None = 0.1) -> DamperLocus:
    """Root locus of the loop at ``delta_r_cmd`` (unit gain of sign ``sign``) for one τw."""
    dr = modes(plant).dutch_roll
    if dr is None:
        raise DesignError("yaw damper: the open-loop plant has no Dutch-roll pair")
    rl = locus_at(yaw_damper(plant, sign * 1.0, tau_w, actuator_tau=actuator_tau),
                  "delta_r_cmd")
    return DamperLocus(tau_w, rl, branch_near(rl, complex(dr.eigenvalues[0])))


def yaw_damper_tuning(plant: Plant, tau_ws: Sequence[float] = TAU_W_FAMILY,
                      zeta_target: float = 0.25, actuator_tau: float | None = 0.1) -> Tuning:
    """(K_r, τw) as the module docstring says. Candidates keep their root loci."""
    sign = damper_sign(plant)
    loci: dict[float, DamperLocus] = {}

    def build(g: dict[str, float]):
        tw = g["tau_w"]
        loci[tw] = dl = damper_locus(plant, tw, sign, actuator_tau)
        pt = dl.locus.gain_for_damping(zeta_target, branch=dl.branch)
        if pt is None:
            raise DesignError("zeta target not reached")
        k_r = sign * pt.K
        return {"k_r": k_r, "tau_w": tw}, yaw_damper(plant, k_r, tw, actuator_tau=actuator_tau)

    found = search(plant, [{"tau_w": tw} for tw in tau_ws], build,
                   objective=lambda cl: cl.design.architecture.gains["tau_w"],
                   requirements=(DutchRollSpec(1), MarginSpec()))
    cands = tuple(Candidate(c.gains, c.feasible, c.objective, c.checks,
                            loci[c.gains["tau_w"]].locus if c.gains["tau_w"] in loci else None,
                            loci[c.gains["tau_w"]].branch if c.gains["tau_w"] in loci else None,
                            c.note, c.architecture) for c in found.candidates)
    if found.best is None:
        rows = "; ".join(candidate_text(c) for c in cands)
        raise DesignError(f"yaw damper: no tau_w in {tuple(tau_ws)} gives a Level 1 Dutch roll "
                          f"with 6 dB / 45 deg margins at zeta {zeta_target} ({rows})")
    k_r, tw = found.best.gains["k_r"], found.best.gains["tau_w"]
    method = (f"for each tau_w in {tuple(tau_ws)} s, K_r from the root locus of the loop at "
              f"delta_r_cmd for Dutch-roll zeta = {zeta_target}; the shortest tau_w meeting "
              f"Level 1 (Table VI) and 6 dB / 45 deg chosen: tau_w = {tw:g} s, K_r = "
              f"{k_r:.4g} s; delta_r = {'+' if sign > 0 else '-'}|K_r| r_wo "
              f"({'positive' if sign > 0 else 'negative'} feedback in u = -K y: r/delta_r "
              f"{'< 0' if sign > 0 else '> 0'})")
    return Tuning({"k_r": k_r, "tau_w": tw}, (Step("k_r, tau_w", method, found.best.gains,
                                                   cands),))


def candidate_text(c: Candidate) -> str:
    """``tau_w 3 s: K_r 1.06 (Level 1, margins ok)`` — one candidate for the notes."""
    k = c.gains.get("k_r")
    if not c.checks:
        what = c.note
    else:
        levels = [int(r.value) for r in c.checks if r.requirement.startswith("MIL-F-8785C")]
        margins = [r for r in c.checks if not r.requirement.startswith("MIL-F-8785C")]
        ok = "ok" if margins and all(r.passed for r in margins) else (
            "short" if margins else "not checked")
        what = f"Level {max(levels)}, margins {ok}"
    kt = "n/a" if k is None else f"{k:.3g}"
    return f"tau_w {c.gains['tau_w']:g} s: K_r {kt} ({what})"
