"""The split of a design's architecture for nonlinear flight: plant, actuators, controller.

* the **plant**: the block named ``longitudinal`` or ``lateral``, to be replaced by JSBSim;
* the **actuators**: the blocks whose outputs are plant inputs (``delta_e, delta_t,
  delta_a, delta_r``), each a unit-gain first- or second-order lag (or perfect);
* the **controller**: every other block, interconnected (and linearized if nonlinear), its
  inputs the plant outputs and commands it uses.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

import control as ct
import numpy as np

from fcsdesign.errors import DesignError
from fcsdesign.jsbsim.driver import SURFACE_PROPS

#: Plant block names the controller is split from.
PLANT_BLOCKS = ("longitudinal", "lateral")


@dataclass(frozen=True)
class Actuator:
    """A limited actuator: command signal -> surface signal (perturbation from trim)."""

    command: str
    surface: str
    kind: str  # "perfect" | "first" | "second"
    tau: float = 0.0
    omega_n: float = 0.0
    zeta: float = 0.0


def as_lti(blk: Any) -> ct.StateSpace:
    if isinstance(blk, ct.StateSpace):
        return blk
    if isinstance(blk, ct.TransferFunction):
        return ct.ss(blk)
    try:  # a nonlinear block (e.g. a limited actuator): its small-signal model
        return ct.linearize(blk, np.zeros(blk.nstates), np.zeros(blk.ninputs))
    except Exception as exc:
        raise DesignError(f"nonlinear validation: block {blk.name!r} cannot be linearized "
                          f"({exc}); expected a linear or smooth block") from exc


def actuator_of(blk: Any) -> Actuator:
    lti = as_lti(blk)
    if lti.ninputs != 1 or lti.noutputs != 1:
        raise DesignError(f"nonlinear validation: actuator block {blk.name!r} has inputs "
                          f"{list(blk.input_labels)}, outputs {list(blk.output_labels)}; "
                          "expected one command in and one surface out")
    cmd, surf = blk.input_labels[0], blk.output_labels[0]
    dc = float(np.real(ct.dcgain(lti)))
    if not math.isclose(dc, 1.0, rel_tol=1e-6):
        raise DesignError(f"nonlinear validation: actuator {blk.name!r} has DC gain {dc:.6g}; "
                          "expected 1 (a unit-gain lag)")
    poles = np.linalg.eigvals(np.asarray(lti.A)) if lti.nstates else np.zeros(0)
    if poles.size == 0:
        return Actuator(cmd, surf, "perfect")
    if poles.size == 1 and poles[0].real < 0:
        return Actuator(cmd, surf, "first", tau=-1.0 / float(poles[0].real))
    if poles.size == 2 and np.all(poles.real < 0):
        wn = float(np.sqrt(np.prod(np.abs(poles))))
        return Actuator(cmd, surf, "second", omega_n=wn,
                         zeta=float(-np.sum(poles.real) / (2 * wn)))
    raise DesignError(f"nonlinear validation: actuator {blk.name!r} has poles {poles}; "
                      "expected a stable first- or second-order lag")


def split_architecture(arch: Any) -> tuple[Any, list[Actuator], Any, list[str], list[str]]:
    """(plant, actuators, controller StateSpace or None, controller inputs, outputs)."""
    plants = [b for b in arch.blocks if b.name in PLANT_BLOCKS]
    if len(plants) != 1:
        raise DesignError(f"nonlinear validation: architecture {arch.name!r} has blocks "
                          f"{[b.name for b in arch.blocks]}; expected exactly one plant block "
                          f"named one of {PLANT_BLOCKS}")
    plant = plants[0]
    p_in, p_out = set(plant.input_labels), set(plant.output_labels)
    unknown = sorted(p_in - set(SURFACE_PROPS) - {"u_g", "w_g", "q_g", "v_g", "p_g", "r_g"})
    if unknown:
        raise DesignError(f"nonlinear validation: plant inputs {unknown} have no JSBSim "
                          f"counterpart; expected a subset of {sorted(SURFACE_PROPS)}")
    rest = [b for b in arch.blocks if b is not plant]
    actuators = [actuator_of(b) for b in rest if set(b.output_labels) & p_in]
    act_blocks = [b for b in rest if set(b.output_labels) & p_in]
    ctrl_blocks = [b for b in rest if b not in act_blocks]
    produced = {s for b in ctrl_blocks for s in b.output_labels}
    consumed = [s for b in ctrl_blocks for s in b.input_labels]
    c_in = list(dict.fromkeys(s for s in consumed if s not in produced))
    c_out = [a.command for a in actuators if a.command in produced]
    bad = [s for s in c_in if s not in p_out and s not in arch.inputs
           and s not in {a.surface for a in actuators}]
    if bad:
        raise DesignError(f"nonlinear validation: controller inputs {bad} are neither plant "
                          f"outputs {sorted(p_out)} nor external inputs {list(arch.inputs)}")
    if not ctrl_blocks or not c_out:
        return plant, actuators, None, c_in, c_out
    extra = sorted(produced - set(c_out))  # controller signals a demonstration may show
    ctrl = ct.interconnect(ctrl_blocks, inplist=c_in, inputs=c_in, outlist=c_out + extra,
                           outputs=c_out + extra, check_unused=False, name="controller")
    if not isinstance(ctrl, ct.StateSpace):
        ctrl = ct.linearize(ctrl, np.zeros(ctrl.nstates), np.zeros(ctrl.ninputs))
    return plant, actuators, ctrl, c_in, c_out + extra
