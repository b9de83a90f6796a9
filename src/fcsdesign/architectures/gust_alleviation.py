"""Gust alleviation by state feedback through the surface actuators (UC3M Advanced Flight
Mechanics lecture notes, 'Gust alleviation'), lateral (ay) and longitudinal (gust-load
alleviation, nz).

The notes' system: ẋ = A x + B c + T g with g = [v_g, p_g, r1g, r2g] (lateral); actuators
J = diag((1/τa)/(s + 1/τa), (1/τr)/(s + 1/τr)), i.e. ċ = −P c + P e with P = diag(1/τa, 1/τr);
feedback e = K x (+ K_g g, optional gust feed-forward), so

    [ẋ; ċ] = [[A, B], [P K, −P]] [x; c] + [T; P K_g] g            (:func:`seed_augmented`).

:func:`lateral_gust_matrix` builds T from the plant's gust columns (``fcsdesign.lateral(...,
gusts=True)``: aerodynamic terms in v − v_g, p − p_g, r − r_g). The data files carry
whole-airplane Y_r, L_r, N_r, not the wing / fin split behind r1g (−∂u_g/∂y, acting on the
wing) and r2g (∂v_g/∂x, acting on the fin), so both rotary columns are the whole-airplane r_g
column; the Dryden model (``analysis.turbulence``) supplies r_g = ∂v_g/∂x, i.e. drives r2g,
with r1g = 0. :func:`longitudinal_gust_matrix` gives the [u_g, w_g] (+ q_g) columns.

:func:`gust_alleviation` wires the plant, the Dryden shaping filters (unit white noise in),
the state-feedback gain block and the actuators by signal name; loop breaks at the actuator
commands. :func:`lqr_gain` picks K by LQR on the bare airframe (actuators neglected in the
synthesis, checked afterwards by the loop-at-a-time margins) with a Bryson's-rule output
weighting.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence

import control as ct
import numpy as np

import fcsdesign.blocks as blocks
from fcsdesign.architectures.base import Architecture, LoopBreak
from fcsdesign.errors import DesignError

LATERAL = {"states": ("v", "p", "r", "phi"), "inputs": ("delta_a", "delta_r"),
           "gusts": ("v_g", "p_g", "r_g"), "taus": ("tau_a", "tau_r")}
LONGITUDINAL = {"states": ("u", "w", "q", "theta"), "inputs": ("delta_e",),
                "gusts": ("u_g", "w_g", "q_g"), "taus": ("tau_e",)}


def _axis(plant: ct.StateSpace) -> dict:
    states = tuple(plant.state_labels)
    for ax in (LATERAL, LONGITUDINAL):
        if states[:4] == ax["states"]:
            if not any(g in plant.input_labels for g in ax["gusts"][:2]):
                raise DesignError(f"gust alleviation: plant inputs {list(plant.input_labels)}; "
                                  f"expected gust inputs {ax['gusts']} (build the plant with "
                                  "gusts=True)")
            return ax
    raise DesignError(f"gust alleviation: plant states {list(states)}; expected v, p, r, phi "
                      "(fcsdesign.lateral, sideslip='v') or u, w, q, theta "
                      "(fcsdesign.longitudinal)")


def _columns(plant: ct.StateSpace, names: Sequence[str]) -> np.ndarray:
    labels = list(plant.input_labels)
    return np.asarray(plant.B, float)[:4, [labels.index(n) for n in names]]


def lateral_gust_matrix(plant: ct.StateSpace) -> np.ndarray:
    """The UC3M notes' T (4×4) for g = [v_g, p_g, r1g, r2g] from a gust-input lateral plant
    (both rotary columns = the whole-airplane r_g column, see the module docstring)."""
    if _axis(plant) is not LATERAL:
        raise DesignError("lateral_gust_matrix: expected a lateral plant (states v, p, r, phi)")
    Tv, Tp, Tr = _columns(plant, ("v_g", "p_g", "r_g")).T
    return np.column_stack([Tv, Tp, Tr, Tr])


def longitudinal_gust_matrix(plant: ct.StateSpace, rotary: bool = False) -> np.ndarray:
    """T (4×2, or 4×3 with q_g) for g = [u_g, w_g(, q_g)] of a gust-input longitudinal plant."""
    if _axis(plant) is not LONGITUDINAL:
        raise DesignError("longitudinal_gust_matrix: expected states u, w, q, theta")
    return _columns(plant, ("u_g", "w_g", "q_g") if rotary else ("u_g", "w_g"))


def seed_augmented(A: np.ndarray, B: np.ndarray, K: np.ndarray, taus: Sequence[float],
                   T: np.ndarray | None = None, K_g: np.ndarray | None = None
                   ) -> tuple[np.ndarray, np.ndarray | None]:
    """([[A, B], [P K, −P]], [T; P K_g]) of the UC3M notes ('Gust alleviation'), P = diag(1/τ)."""
    A, B, K = (np.asarray(x, float) for x in (A, B, K))
    n, m = B.shape
    if A.shape != (n, n) or K.shape != (m, n) or len(taus) != m:
        raise DesignError(f"seed_augmented: A {A.shape}, B {B.shape}, K {K.shape}, "
                          f"{len(taus)} time constants; expected (n, n), (n, m), (m, n), m")
    Pm = np.diag([1.0 / float(t) for t in taus])
    top = np.hstack([A, B])
    bottom = np.hstack([Pm @ K, -Pm])
    Aa = np.vstack([top, bottom])
    if T is None:
        return Aa, None
    T = np.asarray(T, float)
    Kg = np.zeros((m, T.shape[1])) if K_g is None else np.asarray(K_g, float)
    return Aa, np.vstack([T, Pm @ Kg])


def lqr_gain(plant: ct.StateSpace, weights: Mapping[str, float],
             surface_refs: Sequence[float]) -> np.ndarray:
    """State-feedback K (e = K x) by LQR on the airframe, Bryson's rule.

    Minimises ∫ Σ (y_i / y_i,max)² + Σ (c_j / c_j,max)² dt for plant outputs ``weights``
    (name → largest acceptable value, SI; outputs with feed-through such as ay add the cross
    term N), ``surface_refs`` the largest acceptable surface deflections [rad]
    (python-control ``lqr(A, B, Q, R, N)``; Bryson & Ho 1975 §5.4). Returns K = −K_lqr.
    """
    ax = _axis(plant)
    labels = list(plant.output_labels)
    inp = [list(plant.input_labels).index(i) for i in ax["inputs"]]
    A = np.asarray(plant.A, float)[:4, :4]
    B = np.asarray(plant.B, float)[:4, inp]
    if len(surface_refs) != B.shape[1]:
        raise DesignError(f"lqr_gain: {len(surface_refs)} surface limits; expected "
                          f"{B.shape[1]} for {ax['inputs']}")
    rows, drows = [], []
    for name, ref in weights.items():
        if name not in labels or not ref or ref <= 0:
            raise DesignError(f"lqr_gain: weight {name!r} = {ref!r}; expected a plant output "
                              f"of {labels} with a positive reference value")
        i = labels.index(name)
        rows.append(np.asarray(plant.C, float)[i, :4] / ref)
        drows.append(np.asarray(plant.D, float)[i, inp] / ref)
    Cz, Dz = np.array(rows), np.array(drows)
    Q = Cz.T @ Cz
    R = Dz.T @ Dz + np.diag([1.0 / float(r) ** 2 for r in surface_refs])
    N = Cz.T @ Dz
    K, _, _ = ct.lqr(A, B, Q, R, N)
    return -np.asarray(K, float)


def gust_alleviation(plant: ct.StateSpace, K: np.ndarray | None, taus: Sequence[float],
                     turbulence: ct.StateSpace | None = None, *, k_scale: float = 1.0,
                     outputs: Sequence[str] | None = None,
                     name: str = "gust_alleviation") -> Architecture:
    """State feedback e = k_scale·K x through first-order actuators around a gust-input plant.

    ``K`` (m × 4; None: no feedback, actuators idle — the unaugmented airplane) acts on the
    airframe states; ``taus`` the actuator time constants (τa, τr) or (τe,). ``turbulence``:
    a shaping filter whose outputs are the plant's gust inputs (``analysis.turbulence.
    dryden_filter``); its noise inputs become the external inputs, else the gust inputs are.
    """
    ax = _axis(plant)
    m = len(ax["inputs"])
    if len(taus) != m:
        raise DesignError(f"gust alleviation: {len(taus)} actuator time constants; expected "
                          f"{m} for {ax['inputs']}")
    cmds = [f"{s}_cmd" for s in ax["inputs"]]
    Kf = np.zeros((m, 4)) if K is None else float(k_scale) * np.asarray(K, float)
    if Kf.shape != (m, 4):
        raise DesignError(f"gust alleviation: K {Kf.shape}; expected ({m}, 4) on "
                          f"{ax['states']}")
    plant_out = list(plant.output_labels)
    missing = [s for s in ax["states"] if s not in plant_out]
    if missing:
        raise DesignError(f"gust alleviation: plant outputs {plant_out}; expected the states "
                          f"{missing} among them")
    gain = ct.ss(np.zeros((0, 0)), np.zeros((0, 4)), np.zeros((m, 0)), Kf,
                 inputs=list(ax["states"]), outputs=cmds, name="K")
    parts = [plant, gain]
    for s, c, tau in zip(ax["inputs"], cmds, taus, strict=True):
        parts.append(blocks.actuator_first_order(tau, inputs=c, outputs=s,
                                                 name=f"{s}_actuator"))
    if turbulence is not None:
        bad = [g for g in turbulence.output_labels if g not in plant.input_labels]
        if bad:
            raise DesignError(f"gust alleviation: turbulence outputs {bad} are not plant "
                              "inputs")
        parts.append(turbulence)
        inputs = tuple(turbulence.input_labels)
    else:
        inputs = tuple(g for g in ax["gusts"] if g in plant.input_labels)
    if outputs is None:
        want = ("ay", "p", "r", "phi", "beta") if ax is LATERAL else ("nz", "q", "theta",
                                                                      "alpha")
        outputs = [o for o in want if o in plant_out] + list(ax["inputs"])
    gains = {"k_scale": float(k_scale)}
    gains.update({t: float(v) for t, v in zip(ax["taus"], taus, strict=True)})
    return Architecture(
        name=name, blocks=tuple(parts), inputs=inputs, outputs=tuple(outputs),
        loop_breaks=tuple(LoopBreak(c, f"{s} actuator command")
                          for s, c in zip(ax["inputs"], cmds, strict=True)),
        gains=gains,
        description="gusts → airframe; e = K x → first-order actuators (UC3M notes [[A, B], "
                    "[P K, -P]])")
