"""Lateral-directional small-perturbation plant (Etkin & Reid 1996, §4.9, eq. 4.9,19).

States x = [v, p, r, φ] (or [β, p, r, φ] with β = v/V) (+ ψ), inputs [δa, δr] (aileron
right-wing-down positive, rudder trailing edge left positive). Written as E ẋ = A' x + B' c:

    m v̇              = Y_v v + (Y_p + m W0) p + (Y_r − m U0) r + m g cos θ0 φ + Y_c
    I_x ṗ − I_zx ṙ   = L_v v + L_p p + L_r r + L_c
    −I_zx ṗ + I_z ṙ  = N_v v + N_p p + N_r r + N_c
    φ̇ = p + tan θ0 r,   ψ̇ = sec θ0 r

which is the primed-inertia form of Etkin & Reid (1996) §4.9. Gust inputs (v_g, p_g, r_g) enter the
aerodynamic terms as v − v_g, p − p_g, r − r_g. Outputs: beta (inertial, v/V), v, p, r, phi,
ay (lateral specific force ΔY/m = v̇ + U0 r − W0 p − g cos θ0 φ, m/s²), psi, and with gusts
beta_air = (v − v_g)/V, the sideslip a vane measures.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np

from fcsdesign.aircraft.model import Aircraft, Condition
from fcsdesign.conventions import LATERAL_GUSTS, LATERAL_INPUTS
from fcsdesign.errors import DesignError
from fcsdesign.plant._common import (
    PlantData,
    named_plant,
    plant_data,
    require_inputs,
    resolve,
    select_inputs,
)
from fcsdesign.plant._common import checked as _checked

if TYPE_CHECKING:
    from fcsdesign.plant.model import Plant


def lateral_matrices(cond: Condition) -> tuple[np.ndarray, np.ndarray, tuple[str, ...],
                                               np.ndarray | None]:
    """(A, B, input names, gust B or None) of the 4-state [v, p, r, φ] plant."""
    U0, W0, th, g = cond.U0, cond.W0, cond.theta0, cond.g
    kin = np.zeros((4, 4))  # the kinematic (non-aerodynamic) part of A
    kin[0, 1], kin[0, 2], kin[0, 3] = W0, -U0, g * np.cos(th)
    kin[3, 1], kin[3, 2] = 1.0, np.tan(th)
    if cond.lateral_plant is not None:
        p = cond.lateral_plant
        A, B = p.A[:4, :4], p.B[:4]
        if p.A.shape[0] == 5 and np.any(p.A[:4, 4] != 0.0):
            raise DesignError(f"condition {cond.name!r}: the published lateral matrix couples "
                              "psi into the airframe states")
        kin[3, :3] = A[3, :3]  # the printed φ row is all kinematics (p + r tan θ0)
        Bg = -(A[:, :3] - kin[:, :3])
        return A, B, p.inputs, Bg
    d = {k: cond.derivatives.get(k, 0.0) for k in (
        "Y_v", "Y_p", "Y_r", "L_v", "L_p", "L_r", "N_v", "N_p", "N_r", "Y_da", "Y_dr", "L_da",
        "L_dr", "N_da", "N_dr")}
    m, I = cond.mass, cond.inertia
    E = np.array([[m, 0, 0, 0], [0, I.Ix, -I.Ixz, 0], [0, -I.Ixz, I.Iz, 0], [0, 0, 0, 1.0]])
    aero = np.array([[d["Y_v"], d["Y_p"], d["Y_r"]], [d["L_v"], d["L_p"], d["L_r"]],
                     [d["N_v"], d["N_p"], d["N_r"]], [0.0, 0.0, 0.0]])
    Ap = np.zeros((4, 4))
    Ap[:, :3] = aero
    Ap += E @ kin
    Bp = np.array([[d["Y_da"], d["Y_dr"]], [d["L_da"], d["L_dr"]], [d["N_da"], d["N_dr"]],
                   [0.0, 0.0]])
    have = cond.inputs("lateral")  # a control the file lacks is absent, not zero
    B = np.linalg.solve(E, Bp)[:, [LATERAL_INPUTS.index(u) for u in have]]
    return np.linalg.solve(E, Ap), B, have, np.linalg.solve(E, -aero)


def lateral(aircraft: Aircraft | Condition, condition: str | None = None, *,
            sideslip: str = "v", heading: bool = False, gusts: bool = False,
            needs: tuple[str, ...] = ()) -> Plant:
    """Named lateral-directional plant of one flight condition.

    The small-perturbation equations of Etkin & Reid (1996) §4.9, eq. 4.9,19 (with the
    product of inertia I_xz kept: the primed L', N' derivatives), from the file's derivatives
    or its published matrices.

    Parameters
    ----------
    aircraft : Aircraft or Condition
        The aircraft (with ``condition``) or one of its conditions.
    condition : str, optional
        Condition name (default: the first in the file).
    sideslip : {"v", "beta"}
        First state: side velocity ``v`` [m/s], or sideslip ``beta = v/V`` [rad] (the first
        row and column scaled by V).
    heading : bool
        Add the heading state ``psi`` [rad] (psi' = r / cos(theta0)).
    gusts : bool
        Add the gust inputs ``v_g`` [m/s], ``p_g``, ``r_g`` [rad/s].
    needs : tuple of str
        The controls a design needs (``("delta_r",)``); a DataError naming the file when the
        data lack one. A control without derivatives is absent from the inputs, not zero.

    Returns
    -------
    Plant
        A named ``control.StateSpace`` with its flight condition. States ``v`` (or ``beta``),
        ``p``, ``r`` [rad/s], ``phi`` [rad] (+ ``psi``); inputs ``delta_a`` [rad, right wing
        down positive] and ``delta_r`` [rad, trailing edge left positive, so N_dr < 0] (those
        the data has); outputs ``beta, v, p, r, phi, ay`` (+ ``psi``), ``ay`` [m/s^2] the
        lateral specific force.
    """
    if sideslip not in ("v", "beta"):
        raise DesignError(f"sideslip = {sideslip!r}; expected 'v' or 'beta'")
    cond = resolve(aircraft, condition, "lateral")
    require_inputs(cond, "lateral", needs)
    if sideslip not in ("v", "beta"):
        pass
    return _checked(cond, lambda: _build(aircraft, cond, sideslip, heading, gusts))


def lateral_data(aircraft: Aircraft | Condition, condition: str | None = None) -> PlantData:
    """The matrices and signal names of the default :func:`lateral` plant, without building
    the python-control system (``fcsdesign modes`` reads A and the state names only)."""
    cond = resolve(aircraft, condition, "lateral")
    return _checked(cond, lambda: _build(aircraft, cond, "v", False, False, plant_data))


def _build(aircraft: Aircraft | Condition, cond: Condition, sideslip: str, heading: bool,
           gusts: bool, make=named_plant) -> Plant | PlantData:
    A4, B4, have, Bg = lateral_matrices(cond)
    B4, inputs = select_inputs(B4, tuple(have), LATERAL_INPUTS)
    if gusts:
        B4 = np.hstack([B4, Bg])
        inputs = inputs + list(LATERAL_GUSTS)
    n = 5 if heading else 4
    A = np.zeros((n, n))
    A[:4, :4] = A4
    B = np.zeros((n, B4.shape[1]))
    B[:4] = B4
    if heading:
        A[4, 2] = 1.0 / np.cos(cond.theta0)
    U0, W0, th, g, V = cond.U0, cond.W0, cond.theta0, cond.g, cond.V
    eye = np.eye(n)
    ay = A[0] + U0 * eye[2] - W0 * eye[1] - g * np.cos(th) * eye[3]
    rows = {"beta": eye[0] / V, "v": eye[0], "p": eye[1], "r": eye[2], "phi": eye[3], "ay": ay}
    drows = {k: np.zeros(B.shape[1]) for k in rows}
    drows["ay"] = B[0]
    outputs = ["beta", "v", "p", "r", "phi", "ay"]
    if gusts:  # what a vane measures: the sideslip of the air-relative velocity
        rows["beta_air"] = rows["beta"]
        drows["beta_air"] = np.zeros(B.shape[1])
        drows["beta_air"][inputs.index("v_g")] = -1.0 / V
        outputs.append("beta_air")
    if heading:
        rows["psi"], drows["psi"] = eye[4], np.zeros(B.shape[1])
        outputs.append("psi")
    C = np.array([rows[o] for o in outputs])
    D = np.array([drows[o] for o in outputs]).reshape(len(outputs), B.shape[1])
    states = ["v", "p", "r", "phi"] + (["psi"] if heading else [])
    if sideslip == "beta":  # x' = T x with T = diag(1/V, 1, ...): A' = T A T⁻¹
        T = np.ones(n)
        T[0] = 1.0 / V
        A = (T[:, None] * A) / T[None, :]
        B = T[:, None] * B
        C = C / T[None, :]
        states[0] = "beta"
    return make(A, B, C, D, states, inputs, outputs, name="lateral",
                       aircraft=aircraft, cond=cond)
