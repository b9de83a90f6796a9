"""Roll (bank-angle) controller with a yaw damper (Etkin & Reid 1996 §8.8, eq. 8.8.12; UC3M
Advanced Flight Mechanics lecture notes (Sanjurjo Rivo et al.), 'Roll Controller' section).

    phi_cmd ─(+)─ e_phi ─ K_phi ─(+)─ K_a ─ delta_a_cmd ─ J_a ─ delta_a ─┐
          (−)│              (−)│                                       airframe ─┬─ phi, p
             └── phi_meas ─────┼── p_fb = K_pr p (optional inner loop) ──────────┤
                                                                                 │
    delta_r ─ J_r ─ delta_r_cmd ─(+)─ K_r ─ r_wo ─ s/(s + 1/τw) ─ r_meas ────────┘ r
                               (−)└─ K_beta β (optional turn coordination)

The UC3M notes' structure, states z = [v, p, r, φ, δa, δr, y] with y = δ̇r:
J_a = (K_a/τ_a)/(s + 1/τ_a), J_p = K_p (here ``k_phi``), J_r = (K_r/τ_r)/(s + 1/τ_r), washout
w = s/(s + 1/τ_w); δa = J_a K_p (φ_c − φ) and δr = J_r w r (the yaw damper, positive sign:
N_δr < 0). :func:`seed_matrices` builds the notes' P and Q (eq. 8.8.12) literally;
:func:`seed_state_map` maps this interconnection's states onto z, so ``T A_cl T⁻¹ = P`` and
``T B_cl = Q`` (tested). Options beyond the notes: a roll-rate inner loop (``k_pr``: δa_cmd =
K_a (K_phi e_phi − K_pr p)), a heading-hold outer loop (``k_psi``: φ_cmd = K_psi (ψ_cmd − ψ),
plant with ``heading=True``), integral action on the bank error (``k_i``: K_phi + k_i/s,
no steady-state bank error) and turn coordination (``k_beta``: δr_cmd = K_r r_wo −
K_beta β). Aileron right-wing-down positive and L_δa > 0, so K_phi, K_pr > 0.
"""

from __future__ import annotations

import control as ct
import numpy as np

import fcsdesign.blocks as blocks
from fcsdesign.architectures.base import Architecture, LoopBreak
from fcsdesign.errors import DesignError


def roll_controller(plant: ct.StateSpace, k_phi: float, k_r: float, *, k_a: float = 1.0,
                    k_pr: float = 0.0, tau_a: float = 0.1, tau_r: float = 0.1,
                    tau_w: float = 3.0, k_i: float = 0.0, k_psi: float = 0.0,
                    k_beta: float = 0.0, name: str = "roll_controller") -> Architecture:
    """Bank-angle hold around a lateral ``plant`` (states v|beta, p, r, phi[, psi]).

    External input ``phi_cmd`` [rad] (``psi_cmd`` with heading hold, ``k_psi`` ≠ 0, which
    needs the plant's ``psi`` output). Outputs beta, p, r, phi, ay[, psi], delta_a, delta_r
    and the actuator commands.
    """
    for k, v in (("k_phi", k_phi), ("k_r", k_r), ("k_a", k_a), ("k_pr", k_pr),
                 ("k_i", k_i), ("k_psi", k_psi), ("k_beta", k_beta)):
        if not np.isfinite(float(v)):
            raise DesignError(f"roll controller: {k} = {v!r}; expected a finite number")
    labels = list(plant.output_labels)
    need = ["phi", "p", "r"] + (["psi"] if k_psi else []) + (["beta"] if k_beta else [])
    missing = [o for o in need if o not in labels]
    if missing or list(plant.input_labels)[:2] != ["delta_a", "delta_r"]:
        raise DesignError(f"roll controller: plant outputs {labels}, inputs "
                          f"{list(plant.input_labels)}; expected outputs {need} and inputs "
                          "delta_a, delta_r (build it with fcsdesign.lateral"
                          f"{'(..., heading=True)' if k_psi else ''})")
    parts = [
        plant,
        blocks.sensor(0.0, inputs="phi", outputs="phi_meas", name="bank_sensor"),
        ct.summing_junction(inputs=["phi_cmd", "-phi_meas"], output="e_phi", name="phi_error"),
        (blocks.pid(k_phi, k_i, 0.0, None, inputs="e_phi", outputs="u_phi", name="K_phi")
         if k_i else blocks.gain(k_phi, inputs="e_phi", outputs="u_phi", name="K_phi")),
        blocks.gain(k_a, inputs="u_a", outputs="delta_a_cmd", name="K_a"),
        blocks.actuator_first_order(tau_a, inputs="delta_a_cmd", outputs="delta_a",
                                    name="aileron_actuator"),
        blocks.sensor(0.0, inputs="r", outputs="r_meas", name="yaw_rate_sensor"),
        blocks.washout(tau_w, inputs="r_meas", outputs="r_wo", name="washout"),
        blocks.gain(k_r, inputs="r_wo", outputs="delta_r_yd", name="K_r"),
        blocks.actuator_first_order(tau_r, inputs="delta_r_cmd", outputs="delta_r",
                                    name="rudder_actuator"),
    ]
    breaks = [LoopBreak("delta_a_cmd", "aileron actuator command"),
              LoopBreak("phi_meas", "bank-angle measurement"),
              LoopBreak("delta_r_cmd", "rudder actuator command"),
              LoopBreak("r_meas", "yaw-rate measurement")]
    gains = {"k_phi": float(k_phi), "k_a": float(k_a), "k_r": float(k_r),
             "tau_a": float(tau_a), "tau_r": float(tau_r), "tau_w": float(tau_w)}
    if k_i:
        gains["k_i"] = float(k_i)
    if k_pr:
        parts += [blocks.gain(k_pr, inputs="p", outputs="p_fb", name="K_pr"),
                  ct.summing_junction(inputs=["u_phi", "-p_fb"], output="u_a",
                                      name="roll_rate_sum")]
        breaks.append(LoopBreak("p_fb", "roll-rate feedback"))
        gains["k_pr"] = float(k_pr)
    else:
        parts.append(blocks.gain(1.0, inputs="u_phi", outputs="u_a", name="roll_rate_sum"))
    if k_beta:
        parts += [blocks.gain(k_beta, inputs="beta", outputs="beta_fb", name="K_beta"),
                  ct.summing_junction(inputs=["delta_r_yd", "-beta_fb"], output="delta_r_cmd",
                                      name="rudder_sum")]
        breaks.append(LoopBreak("beta_fb", "sideslip feedback (turn coordination)"))
        gains["k_beta"] = float(k_beta)
    else:
        parts.append(blocks.gain(1.0, inputs="delta_r_yd", outputs="delta_r_cmd",
                                 name="rudder_sum"))
    inputs = ("phi_cmd",)
    if k_psi:
        parts += [blocks.sensor(0.0, inputs="psi", outputs="psi_meas", name="heading_sensor"),
                  ct.summing_junction(inputs=["psi_cmd", "-psi_meas"], output="e_psi",
                                      name="psi_error"),
                  blocks.gain(k_psi, inputs="e_psi", outputs="phi_cmd", name="K_psi")]
        breaks.append(LoopBreak("psi_meas", "heading measurement"))
        gains["k_psi"] = float(k_psi)
        inputs = ("psi_cmd",)
    outs = [o for o in ("beta", "p", "r", "phi", "ay", "psi") if o in labels]
    outs += ["delta_a", "delta_r", "delta_a_cmd", "delta_r_cmd"] + (["phi_cmd"] if k_psi
                                                                     else [])
    return Architecture(
        name=name, blocks=tuple(parts), inputs=inputs, outputs=tuple(outs),
        loop_breaks=tuple(breaks), gains=gains,
        description="phi_cmd → K_phi (− K_pr p) → K_a → aileron servo; yaw damper r → washout "
                    "→ K_r → rudder servo (delta_r = +K_r r_wo)")


def seed_matrices(A: np.ndarray, B: np.ndarray, k_a: float, k_phi: float, k_r: float,
                  tau_a: float, tau_r: float, tau_w: float) -> tuple[np.ndarray, np.ndarray]:
    """The UC3M notes' P (7×7) and Q (7×1) of ż = P z + Q φ_c, z = [v, p, r, φ, δa, δr, y]
    (Etkin & Reid 1996 eq. 8.8.12), from the 4-state [v, p, r, φ] A and
    the [δa, δr] columns B, written entry by entry as printed."""
    A = np.asarray(A, float)
    B = np.asarray(B, float)
    if A.shape != (4, 4) or B.shape != (4, 2):
        raise DesignError(f"seed_matrices: A {A.shape}, B {B.shape}; expected (4, 4) and "
                          "(4, 2) for states v, p, r, phi and inputs delta_a, delta_r")
    P = np.zeros((7, 7))
    P[:4, :4] = A
    P[:4, 4:6] = B
    P[4, 3] = -k_a * k_phi / tau_a
    P[4, 4] = -1.0 / tau_a
    P[5, 6] = 1.0
    c = k_r / tau_r
    P[6, 0:3] = c * A[2, 0:3]
    P[6, 4] = c * B[2, 0]
    P[6, 5] = c * B[2, 1] - 1.0 / (tau_r * tau_w)
    P[6, 6] = -(1.0 / tau_r + 1.0 / tau_w)
    Q = np.zeros((7, 1))
    Q[4, 0] = k_a * k_phi / tau_a
    return P, Q


def seed_state_map(sys: ct.StateSpace, gains: dict) -> np.ndarray:
    """T with z = T x: this architecture's closed-loop states x → the notes' z (v, p, r, φ, δa,
    δr, y = δ̇r = (K_r (r − x_wo) − δr)/τ_r). Needs the notes' configuration (no k_pr, k_beta,
    k_psi) and a ``sideslip='v'`` plant."""
    if any(gains.get(k) for k in ("k_pr", "k_i", "k_beta", "k_psi")):
        raise DesignError("seed_state_map: the UC3M notes' structure has no roll-rate, integral, "
                          "sideslip or heading loop; expected k_pr = k_i = k_beta = k_psi = 0")
    labels = list(sys.state_labels)

    def idx(suffix: str) -> int:
        hits = [i for i, s in enumerate(labels) if s == suffix or s.endswith(suffix)]
        if len(hits) != 1:
            raise DesignError(f"seed_state_map: state {suffix!r} not unique in {labels}")
        return hits[0]

    n = len(labels)
    if n != 7:
        raise DesignError(f"seed_state_map: {n} states {labels}; expected 7")
    T = np.zeros((7, n))
    for row, s in enumerate(("lateral_v", "lateral_p", "lateral_r", "lateral_phi",
                             "aileron_actuator_x_act", "rudder_actuator_x_act")):
        T[row, idx(s)] = 1.0
    c = gains["k_r"] / gains["tau_r"]
    T[6, idx("lateral_r")] = c
    T[6, idx("washout_x_wo")] = -c
    T[6, idx("rudder_actuator_x_act")] = -1.0 / gains["tau_r"]
    return T
