"""Longitudinal small-perturbation plant (Etkin & Reid 1996, §4.9, eqs. 4.9,18-19).

States x = [Δu, w, q, Δθ] (+ Δh), perturbations in SI and rad in the condition's axes
(stability axes: U0 = V, W0 = 0). Inputs [δe, δt] (elevator trailing edge down positive,
throttle fraction). Written as E ẋ = A' x + B' c so that X_ẇ, Z_ẇ and M_ẇ enter exactly:

    m Δu̇ − X_ẇ ẇ          = X_u Δu + X_w w + (X_q − m W0) q − m g cos θ0 Δθ + X_c
    (m − Z_ẇ) ẇ            = Z_u Δu + Z_w w + (Z_q + m U0) q − m g sin θ0 Δθ + Z_c
    I_y q̇ − M_ẇ ẇ          = M_u Δu + M_w w + M_q q + M_c
    Δθ̇ = q,   Δḣ = sin θ0 Δu − cos θ0 w + (U0 cos θ0 + W0 sin θ0) Δθ

With X_ẇ = W0 = 0 this is the A of Etkin & Reid (1996) eq. 4.9,18.
Gust inputs (u_g, w_g, q_g) are air velocities along the axes: the aerodynamic terms see
Δu − u_g, w − w_g, q − q_g (Etkin & Reid §13.x; Z_ẇ, M_ẇ acting on ẇ_g are neglected).
Outputs: u, w, alpha (inertial, from w), q, theta, gamma (= θ − α), nz (load-factor increment,
up positive, nz = −ΔZ/(m g) = (U0 q − ẇ − g sin θ0 Δθ)/g; Etkin & Reid 1996 §4.9), h, and with
gusts alpha_air (the angle of attack of the air-relative velocity, what a vane measures).
"""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np

from fcsdesign.aircraft.model import Aircraft, Condition
from fcsdesign.conventions import LONGITUDINAL_GUSTS, LONGITUDINAL_INPUTS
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

_IDX = {"u": 0, "w": 1, "q": 2, "theta": 3, "h": 4}


def longitudinal_matrices(cond: Condition) -> tuple[np.ndarray, np.ndarray, tuple[str, ...],
                                                    np.ndarray | None]:
    """(A, B, input names, gust B or None) of the 4-state plant, from derivatives or matrices."""
    if cond.longitudinal_plant is not None:
        p = cond.longitudinal_plant
        # A published 5-state matrix may couple h into the airframe (density and thrust
        # gradients); the 4-state plant drops those terms (altitude=True keeps them).
        A, B = p.A[:4, :4], p.B[:4]
        # Gusts from a published matrix: u_g and w_g columns are minus the u and w columns
        # (stability axes: those columns are purely aerodynamic); q_g needs derivatives.
        Bg = -A[:, :2] if cond.axes == "stability" else None
        return A, B, p.inputs, Bg
    d = {k: cond.derivatives.get(k, 0.0) for k in (
        "X_u", "X_w", "X_q", "X_wdot", "Z_u", "Z_w", "Z_q", "Z_wdot", "M_u", "M_w", "M_q",
        "M_wdot", "X_de", "Z_de", "M_de", "X_dt", "Z_dt", "M_dt")}
    m, g, Iy, th = cond.mass, cond.g, cond.inertia.Iy, cond.theta0
    U0, W0 = cond.U0, cond.W0
    E = np.array([[m, -d["X_wdot"], 0, 0], [0, m - d["Z_wdot"], 0, 0],
                  [0, -d["M_wdot"], Iy, 0], [0, 0, 0, 1.0]])
    Ap = np.array([
        [d["X_u"], d["X_w"], d["X_q"] - m * W0, -m * g * np.cos(th)],
        [d["Z_u"], d["Z_w"], d["Z_q"] + m * U0, -m * g * np.sin(th)],
        [d["M_u"], d["M_w"], d["M_q"], 0.0],
        [0.0, 0.0, 1.0, 0.0],
    ])
    Bp = np.array([[d["X_de"], d["X_dt"]], [d["Z_de"], d["Z_dt"]], [d["M_de"], d["M_dt"]],
                   [0.0, 0.0]])
    aero = np.array([[d["X_u"], d["X_w"], d["X_q"]], [d["Z_u"], d["Z_w"], d["Z_q"]],
                     [d["M_u"], d["M_w"], d["M_q"]], [0.0, 0.0, 0.0]])
    A = np.linalg.solve(E, Ap)
    B = np.linalg.solve(E, Bp)
    Bg = np.linalg.solve(E, -aero)
    have = cond.inputs("longitudinal")  # a control the file lacks is absent, not zero
    return A, B[:, [LONGITUDINAL_INPUTS.index(u) for u in have]], have, Bg


def longitudinal(aircraft: Aircraft | Condition, condition: str | None = None, *,
                 altitude: bool = False, gusts: bool = False,
                 needs: tuple[str, ...] = ()) -> Plant:
    """Named longitudinal plant of one flight condition.

    The small-perturbation equations of Etkin & Reid (1996) §4.9, eq. 4.9,18 (stability or
    body axes, with the ``w_dot`` derivatives moved to the left-hand side), from the file's
    derivatives or its published matrices. From a published 5-state matrix,
    ``altitude=False`` truncates h (its coupling into the airframe, e.g. the density gradient,
    is dropped); ``altitude=True`` keeps it exactly.

    Parameters
    ----------
    aircraft : Aircraft or Condition
        The aircraft (with ``condition``) or one of its conditions.
    condition : str, optional
        Condition name (default: the first in the file).
    altitude : bool
        Add the altitude state ``h`` [m]: h' = u sin(theta0) - w cos(theta0) + (U0 cos(theta0)
        + W0 sin(theta0)) theta (from a published 5-state matrix, its own h row).
    gusts : bool
        Add the gust inputs ``u_g, w_g`` [m/s] (and ``q_g`` [rad/s] when the data has the
        q derivatives), entering as the air-relative velocity.
    needs : tuple of str
        The controls a design needs (``("delta_t",)``); a DataError names the file, the
        condition and the derivatives when the data lack one. A control without derivatives
        in the file is not an input (not a zero column).

    Returns
    -------
    Plant
        A named ``control.StateSpace`` with its flight condition. States ``u`` [m/s],
        ``w`` [m/s], ``q`` [rad/s], ``theta`` [rad] (+ ``h`` [m]), perturbations from trim;
        inputs ``delta_e`` [rad, trailing edge down positive, so M_de < 0] and ``delta_t``
        [throttle, 0-1] (those the data has); outputs ``u, w, alpha, q, theta, gamma, nz``
        (+ ``h``), angles in rad, ``nz`` the normal load-factor increment in g (positive
        pulling up).

    Examples
    --------
    >>> import fcsdesign
    >>> from fcsdesign.bundled import aircraft_file
    >>> lon = fcsdesign.longitudinal(fcsdesign.load_aircraft(aircraft_file()))
    >>> lon.state_labels, lon.input_labels
    (['u', 'w', 'q', 'theta'], ['delta_e', 'delta_t'])
    """
    cond = resolve(aircraft, condition, "longitudinal")
    require_inputs(cond, "longitudinal", needs)
    return _checked(cond, lambda: _build(aircraft, cond, altitude, gusts))


def longitudinal_data(aircraft: Aircraft | Condition, condition: str | None = None) -> PlantData:
    """The matrices and signal names of the default :func:`longitudinal` plant, without building
    the python-control system (``fcsdesign modes`` reads A and the state names only)."""
    cond = resolve(aircraft, condition, "longitudinal")
    return _checked(cond, lambda: _build(aircraft, cond, False, False, plant_data))


def _build(aircraft: Aircraft | Condition, cond: Condition, altitude: bool, gusts: bool,
           make=named_plant) -> Plant | PlantData:
    A4, B4, have, Bg = longitudinal_matrices(cond)
    B4, inputs = select_inputs(B4, tuple(have), LONGITUDINAL_INPUTS)
    if gusts:
        if Bg is None:
            raise DesignError(f"condition {cond.name!r}: gust inputs need stability-axis data")
        gust_names = list(LONGITUDINAL_GUSTS[: Bg.shape[1]])
        B4 = np.hstack([B4, Bg])
        inputs = inputs + gust_names
    n = 5 if altitude else 4
    U0, W0, th, g, V = cond.U0, cond.W0, cond.theta0, cond.g, cond.V
    A = np.zeros((n, n))
    A[:4, :4] = A4
    B = np.zeros((n, B4.shape[1]))
    B[:4] = B4
    if altitude:
        if cond.longitudinal_plant is not None and cond.longitudinal_plant.A.shape[0] == 5:
            A[:4, 4] = cond.longitudinal_plant.A[:4, 4]
            A[4, :] = cond.longitudinal_plant.A[4, :]
            B[4, :] = select_inputs(cond.longitudinal_plant.B[4:5], have, LONGITUDINAL_INPUTS)[0]
        else:
            A[4, :4] = [np.sin(th), -np.cos(th), 0.0, U0 * np.cos(th) + W0 * np.sin(th)]
    eye = np.eye(n)
    alpha = (U0 * eye[1] - W0 * eye[0]) / V**2  # linearised α = atan(w/u)
    rows = {"u": eye[0], "w": eye[1], "alpha": alpha, "q": eye[2], "theta": eye[3],
            "gamma": eye[3] - alpha,
            "nz": (U0 * eye[2] - A[1] - g * np.sin(th) * eye[3]) / g}
    drows = {k: np.zeros(B.shape[1]) for k in rows}
    drows["nz"] = -B[1] / g
    outputs = ["u", "w", "alpha", "q", "theta", "gamma", "nz"]
    if gusts:  # what a vane measures: α of the air-relative velocity (w − w_g, u − u_g)
        rows["alpha_air"] = alpha
        drows["alpha_air"] = np.zeros(B.shape[1])
        drows["alpha_air"][inputs.index("u_g")] = W0 / V**2
        drows["alpha_air"][inputs.index("w_g")] = -U0 / V**2
        outputs.append("alpha_air")
    if altitude:
        rows["h"], drows["h"] = eye[4], np.zeros(B.shape[1])
        outputs.append("h")
    C = np.array([rows[o] for o in outputs])
    D = np.array([drows[o] for o in outputs]).reshape(len(outputs), B.shape[1])
    states = ["u", "w", "q", "theta"] + (["h"] if altitude else [])
    return make(A, B, C, D, states, inputs, outputs, name="longitudinal",
                       aircraft=aircraft, cond=cond)
