"""Yaw-damper trade: Dutch-roll damping against the steady-turn yaw rate the damper opposes.

A pure yaw-rate damper δr = K_r r commands rudder in proportion to *any* yaw rate, including
the steady r = g tan φ / V of a coordinated turn (Etkin & Reid 1996 §6.9 / eq. 7.8.12; UC3M
notes, 'Why yaw damper?'): it fights the turn. A washout s/(s + 1/τw) has zero DC gain, so the
steady-state opposition vanishes, at the price of less Dutch-roll damping for short τw.
Everything here is computed numerically from the closed loop:

* ``rudder_per_yaw_rate`` — DC gain of the feedback path r → δr_cmd [rad per rad/s];
* ``turn_rudder_deg`` — the steady rudder the damper commands in a steady coordinated turn at
  bank ``bank`` (r = g tan φ / V), degrees (the pilot must hold the opposite pedal);
* ``turn_rate_ratio`` — steady yaw rate under a held aileron with the damper over the
  unaugmented airplane's (1: the turn is not opposed; < 1: the damper fights it); None when
  the closed or open loop has no stable steady state.
"""

from __future__ import annotations

import math
import warnings
from collections.abc import Sequence
from dataclasses import dataclass

import control as ct
import numpy as np

from fcsdesign.analysis.modes import modes
from fcsdesign.architectures.base import Architecture
from fcsdesign.errors import DesignError
from fcsdesign.jsonnum import json_number


@dataclass(frozen=True)
class WashoutPoint:
    """One yaw-damper setting: Dutch roll and steady-turn opposition (SI, rad)."""

    tau_w: float | None  # s; None = no washout
    k_r: float
    zeta_d: float | None
    omega_d: float | None  # natural frequency, rad/s
    rudder_per_yaw_rate: float  # rad per rad/s at steady state
    turn_rudder_deg: float  # rudder commanded in the reference steady turn, deg
    turn_rate_ratio: float | None
    bank_deg: float
    feedback: str  # the loop sign, stated

    def to_dict(self) -> dict:
        num = json_number
        return {"tau_w_s": num(self.tau_w), "k_r": self.k_r, "zeta_d": num(self.zeta_d),
                "omega_d_rad_s": num(self.omega_d),
                "rudder_per_yaw_rate_s": num(self.rudder_per_yaw_rate),
                "turn_rudder_deg": num(self.turn_rudder_deg),
                "turn_rate_ratio": num(self.turn_rate_ratio), "bank_deg": self.bank_deg,
                "feedback": self.feedback}

    def __str__(self) -> str:
        tw = "no washout" if self.tau_w is None else f"tau_w {self.tau_w:g} s"
        z = "n/a" if self.zeta_d is None else f"{self.zeta_d:.3f}"
        ratio = "n/a" if self.turn_rate_ratio is None else f"{self.turn_rate_ratio:.3f}"
        return (f"{tw}, K_r {self.k_r:.3g}: Dutch-roll zeta {z}; steady rudder in a "
                f"{self.bank_deg:g} deg turn {self.turn_rudder_deg:.3f} deg; turn-rate ratio "
                f"{ratio}")


def _dc(sys: ct.StateSpace, inp: str, out: str) -> float | None:
    A = np.asarray(sys.A, float)
    if A.size and np.max(np.linalg.eigvals(A).real) >= 0:
        return None
    i, j = list(sys.output_labels).index(out), list(sys.input_labels).index(inp)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        if not A.size:
            return float(np.asarray(sys.D)[i, j])
        x = np.linalg.solve(A, -np.asarray(sys.B, float)[:, j])
        return float(np.asarray(sys.C)[i] @ x + np.asarray(sys.D)[i, j])


def feedback_path(arch: Architecture, source: str = "r",
                  command: str = "delta_r_cmd") -> ct.StateSpace:
    """The controller alone, from the airframe output ``source`` to ``command`` (the plant,
    i.e. the block producing ``source``, removed; other external inputs held at zero)."""
    rest = [b for b in arch.blocks if source not in b.output_labels]
    if len(rest) == len(arch.blocks):
        raise DesignError(f"{arch.name}: no block produces {source!r}")
    try:
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            path = ct.interconnect(rest, inplist=[source], inputs=[source],
                                   outlist=[command], outputs=[command], check_unused=False)
    except (ValueError, TypeError) as exc:
        raise DesignError(f"{arch.name}: cannot isolate the path {source} → {command} "
                          f"({exc})") from exc
    return path if isinstance(path, ct.StateSpace) else ct.ss(path)


def rudder_per_yaw_rate(arch: Architecture) -> float:
    """Steady rudder command per unit steady yaw rate [rad per rad/s] of the damper path."""
    path = feedback_path(arch)
    if path.nstates:
        A = np.asarray(path.A, float)
        if np.max(np.linalg.eigvals(A).real) >= 0:
            raise DesignError(f"{arch.name}: the r → delta_r_cmd path is not stable")
        return float((np.asarray(path.C) @ np.linalg.solve(A, -np.asarray(path.B))
                      + np.asarray(path.D))[0, 0])
    return float(np.asarray(path.D)[0, 0])


def washout_point(arch: Architecture, plant: ct.StateSpace, V: float, g: float = 9.80665,
                  bank: float = math.radians(30.0)) -> WashoutPoint:
    """Dutch roll and steady-turn opposition of one yaw-damper architecture."""
    cl = arch.closed_loop
    dr = modes(cl).dutch_roll
    k = rudder_per_yaw_rate(arch)
    r_turn = g * math.tan(bank) / V
    r_cl = _dc(cl, "delta_a", "r")
    r_ol = _dc(plant, "delta_a", "r")
    ratio = None if r_cl is None or r_ol is None or r_ol == 0 else r_cl / r_ol
    k_r = float(arch.gains.get("k_r", float("nan")))
    return WashoutPoint(
        tau_w=arch.gains.get("tau_w"), k_r=k_r,
        zeta_d=None if dr is None else dr.zeta, omega_d=None if dr is None else dr.omega_n,
        rudder_per_yaw_rate=k, turn_rudder_deg=math.degrees(k * r_turn), turn_rate_ratio=ratio,
        bank_deg=math.degrees(bank),
        feedback="delta_r = +K_r r_wo (positive feedback in u = -K y; r/delta_r < 0)")


def washout_trade(build, plant: ct.StateSpace, taus: Sequence[float | None], V: float,
                  g: float = 9.80665, bank: float = math.radians(30.0)
                  ) -> tuple[WashoutPoint, ...]:
    """:func:`washout_point` for each τw in ``taus``; ``build(tau_w)`` returns the
    architecture (e.g. ``lambda tw: yaw_damper(plant, k_r, tw)``)."""
    return tuple(washout_point(build(tw), plant, V, g, bank) for tw in taus)
