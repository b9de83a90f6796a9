"""Linearize a trimmed JSBSim model into the workbench's longitudinal and lateral plants.

Steps (each documented where it is done):

1. ``jsbsim.FGLinearization`` at the trim (full state, JSBSim units, normalised commands).
2. Surface gains k [rad per normalised command] measured through the model's own FCS at the
   trim (central difference of ``fcs/*-pos-rad`` over ``fcs/*-cmd-norm``), so B per radian
   of surface is B_cmd / k.  JSBSim's surface signs coincide with the workbench's
   (``fcsdesign.conventions``): ``fcs/elevator-pos-rad`` > 0 is trailing edge down (nose-down
   moment), ``fcs/left-aileron-pos-rad`` > 0 is left trailing edge down (right wing down),
   ``fcs/rudder-pos-rad`` > 0 is trailing edge left (nose left); the tests check
   M_de < 0, L_da > 0, N_dr < 0 on the shipped models.
3. FCS feedback (e.g. the 737's yaw damper, rudder += 0.35 rad per rad/s of r) is measured
   the same way (surface positions over state perturbations, least squares) and, with
   ``fcs_feedback="remove"`` (default), subtracted: A_bare = A - sum_s (B_s / k_s) F_s, so the
   plant is the bare airframe a designer closes loops around.
4. Reduction to [u, w, q, theta] and [v|beta, p, r, phi] (:mod:`fcsdesign.jsbsim.reduce`).
"""

from __future__ import annotations

import contextlib
import os
import sys
from collections.abc import Iterator
from dataclasses import dataclass, field
from typing import Any

import control
import numpy as np

from fcsdesign.errors import DesignError
from fcsdesign.jsbsim.model import import_jsbsim, load_fdm, resolve_model
from fcsdesign.jsbsim.reduce import reduce_lateral, reduce_longitudinal
from fcsdesign.jsbsim.trim import TrimRequest, TrimResult, trim
from fcsdesign.units import FT, SLUG, SLUG_FT2

#: (workbench name, JSBSim command property, JSBSim surface property, FGLinearization input)
SURFACES = (
    ("delta_e", "fcs/elevator-cmd-norm", "fcs/elevator-pos-rad", "DeCmd"),
    ("delta_a", "fcs/aileron-cmd-norm", "fcs/left-aileron-pos-rad", "DaCmd"),
    ("delta_r", "fcs/rudder-cmd-norm", "fcs/rudder-pos-rad", "DrCmd"),
)

#: FGLinearization state -> (IC property to perturb, property reading the state, step)
_FEEDBACK_STATES = (
    ("Vt", "ic/vt-fps", "velocities/vt-fps", 0.1),
    ("Alpha", "ic/alpha-rad", "aero/alpha-rad", 1e-4),
    ("Theta", "ic/theta-rad", "attitude/theta-rad", 1e-4),
    ("Q", "ic/q-rad_sec", "velocities/q-rad_sec", 1e-4),
    ("Beta", "ic/beta-rad", "aero/beta-rad", 1e-4),
    ("Phi", "ic/phi-rad", "attitude/phi-rad", 1e-4),
    ("P", "ic/p-rad_sec", "velocities/p-rad_sec", 1e-4),
    ("R", "ic/r-rad_sec", "velocities/r-rad_sec", 1e-4),
)


@contextlib.contextmanager
def quiet_stdout() -> Iterator[None]:
    """Silence C++ writes to file descriptor 1 (JSBSim's trim prints to stdout)."""
    sys.stdout.flush()
    try:
        fd = sys.stdout.fileno()
    except (AttributeError, OSError, ValueError):
        yield
        return
    saved = os.dup(fd)
    try:
        with open(os.devnull, "w") as devnull:
            os.dup2(devnull.fileno(), fd)
            yield
    finally:
        os.dup2(saved, fd)
        os.close(saved)


@dataclass(frozen=True)
class Airframe:
    """Identity, geometry, mass and body-axis inertia read from the JSBSim model (SI).

    ``Ixz`` is Etkin's I_zx = integral of x z dm (body axes); JSBSim's property
    ``inertia/ixz-slugs_ft2`` has the opposite sign (checked in the tests from the
    linearization: r_dot/p_dot for the 737's pure-roll aileron is I_zx / I_z).
    """

    name: str
    S: float  # m^2
    b: float  # m
    cbar: float  # m
    mass: float  # kg
    Ix: float  # kg m^2
    Iy: float
    Iz: float
    Ixz: float

    def to_dict(self) -> dict[str, Any]:
        return {k: getattr(self, k) for k in self.__dataclass_fields__}


@dataclass(frozen=True)
class FeedbackPath:
    """One FCS feedback path found at trim: surface [rad] per unit of a JSBSim state."""

    surface: str
    state: str
    gain: float  # rad per state unit (ft/s, rad, rad/s)

    def __str__(self) -> str:
        return f"{self.surface} += {self.gain:.4g} rad per {self.state}"


@dataclass(frozen=True)
class JSBSimLinearization:
    """A JSBSim model linearized at a trim, reduced to the workbench plants.

    ``longitudinal``: ``control.StateSpace`` on [u, w, q, theta] (+ h when linearized with
    ``altitude=True``), inputs [delta_e, delta_t];
    ``lateral``: on [v|beta, p, r, phi], inputs [delta_a, delta_r]; outputs = states;
    SI, rad, stability axes unless ``axes == "body"``.  ``A_full``/``B_full`` are JSBSim's
    own matrices (its units, normalised commands, FCS feedback as JSBSim had it);
    ``A_bare`` the same with the FCS feedback removed.
    """

    model: str
    jsbsim_version: str
    trim: TrimResult
    airframe: Airframe
    axes: str
    sideslip: str
    fcs_feedback: str  # "removed" | "kept"
    surface_gains: dict[str, float]  # rad per normalised command, at the trim
    feedback: tuple[FeedbackPath, ...]
    x_names: tuple[str, ...]
    u_names: tuple[str, ...]
    A_full: np.ndarray = field(repr=False, compare=False)
    B_full: np.ndarray = field(repr=False, compare=False)
    A_bare: np.ndarray = field(repr=False, compare=False)
    longitudinal: Any = field(repr=False, compare=False)
    lateral: Any = field(repr=False, compare=False)

    @property
    def A_used(self) -> np.ndarray:
        """The full A the plants were reduced from (bare or with FCS feedback)."""
        return self.A_bare if self.fcs_feedback == "removed" else self.A_full

    def to_dict(self) -> dict[str, Any]:
        def mat(sys_: Any) -> dict[str, Any]:
            return {
                "states": list(sys_.state_labels),
                "inputs": list(sys_.input_labels),
                "A": np.asarray(sys_.A).tolist(),
                "B": np.asarray(sys_.B).tolist(),
            }

        return {
            "model": self.model,
            "jsbsim_version": self.jsbsim_version,
            "trim": self.trim.to_dict(),
            "airframe": self.airframe.to_dict(),
            "axes": self.axes,
            "sideslip": self.sideslip,
            "fcs_feedback": self.fcs_feedback,
            "surface_gains_rad_per_norm": dict(self.surface_gains),
            "feedback": [
                {"surface": f.surface, "state": f.state, "gain": f.gain} for f in self.feedback
            ],
            "longitudinal": mat(self.longitudinal),
            "lateral": mat(self.lateral),
        }

    def __str__(self) -> str:
        lon = np.linalg.eigvals(np.asarray(self.longitudinal.A))
        lat = np.linalg.eigvals(np.asarray(self.lateral.A))
        fb = "; ".join(str(f) for f in self.feedback) or "none"
        return (
            f"{self.trim}\nFCS feedback ({self.fcs_feedback}): {fb}\n"
            f"longitudinal eigenvalues: {np.array2string(np.sort_complex(lon), precision=4)}\n"
            f"lateral eigenvalues: {np.array2string(np.sort_complex(lat), precision=4)}"
        )


def read_airframe(fdm: Any) -> Airframe:
    """Geometry, mass and body-axis inertia of the loaded model, SI."""
    name = str(fdm.get_aircraft().get_aircraft_name())
    return Airframe(
        name=name,
        S=float(fdm["metrics/Sw-sqft"]) * FT**2,
        b=float(fdm["metrics/bw-ft"]) * FT,
        cbar=float(fdm["metrics/cbarw-ft"]) * FT,
        mass=float(fdm["inertia/mass-slugs"]) * SLUG,
        Ix=float(fdm["inertia/ixx-slugs_ft2"]) * SLUG_FT2,
        Iy=float(fdm["inertia/iyy-slugs_ft2"]) * SLUG_FT2,
        Iz=float(fdm["inertia/izz-slugs_ft2"]) * SLUG_FT2,
        Ixz=-float(fdm["inertia/ixz-slugs_ft2"]) * SLUG_FT2,
    )


def _central(fdm: Any, prop: str, h: float, reads: list[str]) -> tuple[np.ndarray, np.ndarray]:
    """Perturb ``prop`` by +-h (run_ic each time); return (reads at +h) - (reads at -h), base."""
    base = float(fdm[prop])
    out = []
    for delta in (h, -h):
        fdm[prop] = base + delta
        fdm.run_ic()
        out.append(np.array([float(fdm[r]) for r in reads]))
    fdm[prop] = base
    fdm.run_ic()
    return out[0] - out[1], np.array([float(fdm[r]) for r in reads])


def surface_gains(fdm: Any, h: float = 1e-4) -> dict[str, float]:
    """d(surface rad)/d(command norm) through the model's FCS at the current point."""
    gains = {}
    for name, cmd, pos, _ in SURFACES:
        d, _ = _central(fdm, cmd, h, [pos])
        gains[name] = float(d[0] / (2 * h))
    return gains


def fcs_feedback_matrix(fdm: Any) -> np.ndarray:
    """F [surface x state]: d(surface rad)/d(JSBSim state) through the FCS at the trim.

    Each IC perturbation may move several states (e.g. theta with alpha); F is the least
    squares fit dS = F dX over the eight central differences.
    """
    state_reads = [r for _, _, r, _ in _FEEDBACK_STATES]
    surf_reads = [pos for _, _, pos, _ in SURFACES]
    dX, dS = [], []
    for _, ic, _, h in _FEEDBACK_STATES:
        d, _ = _central(fdm, ic, h, state_reads + surf_reads)
        dX.append(d[: len(state_reads)])
        dS.append(d[len(state_reads) :])
    X = np.array(dX).T  # states x perturbations
    S = np.array(dS).T  # surfaces x perturbations
    F = S @ np.linalg.pinv(X)
    F[np.abs(F) < 1e-9] = 0.0
    return F


def _statespace(A: np.ndarray, B: np.ndarray, states: list[str], inputs: list[str]) -> Any:
    n = len(states)
    return control.ss(
        A, B, np.eye(n), np.zeros((n, len(inputs))),
        states=states, inputs=inputs, outputs=list(states),
    )


def linearize_trimmed(
    fdm: Any,
    trim_result: TrimResult,
    *,
    sideslip: str = "v",
    axes: str = "stability",
    fcs_feedback: str = "remove",
    altitude: bool = False,
) -> JSBSimLinearization:
    """Linearize ``fdm`` (left trimmed by :func:`fcsdesign.jsbsim.trim.trim`)."""
    jsbsim = import_jsbsim()
    if fcs_feedback not in ("remove", "keep"):
        raise DesignError(f"fcs_feedback = {fcs_feedback!r}; expected 'remove' or 'keep'")
    if sideslip not in ("v", "beta"):
        raise DesignError(f"sideslip = {sideslip!r}; expected 'v' or 'beta'")
    if axes not in ("stability", "body"):
        raise DesignError(f"axes = {axes!r}; expected 'stability' or 'body'")
    airframe = read_airframe(fdm)
    with quiet_stdout():
        lin = jsbsim.FGLinearization(fdm)
    A = np.array(lin.system_matrix, dtype=float)
    B = np.array(lin.input_matrix, dtype=float)
    x_names = tuple(lin.x_names)
    u_names = tuple(lin.u_names)
    if not (np.all(np.isfinite(A)) and np.all(np.isfinite(B))):
        raise DesignError(
            f"JSBSim {trim_result.model!r}: FGLinearization returned non-finite matrices"
        )
    gains = surface_gains(fdm)
    for name, g in gains.items():
        if abs(g) < 1e-9:
            raise DesignError(
                f"JSBSim {trim_result.model!r}: surface {name} does not move with its command "
                f"at the trim (gain {g!r} rad/norm); expected a non-zero FCS path"
            )
    F = fcs_feedback_matrix(fdm)
    fb_states = [s for s, _, _, _ in _FEEDBACK_STATES]
    paths = tuple(
        FeedbackPath(SURFACES[i][0], fb_states[j], float(F[i, j]))
        for i in range(len(SURFACES))
        for j in range(len(fb_states))
        if abs(F[i, j]) > 1e-6
    )
    A_bare = A.copy()
    for i, (name, _, _, ucol) in enumerate(SURFACES):
        b_rad = B[:, u_names.index(ucol)] / gains[name]
        for j, s in enumerate(fb_states):
            A_bare[:, x_names.index(s)] -= b_rad * F[i, j]
    A_use = A_bare if fcs_feedback == "remove" else A
    V0 = trim_result.V
    lon_cols = [u_names.index("DeCmd"), u_names.index("ThtlCmd")]
    Alon, Blon = reduce_longitudinal(
        A_use, B, x_names, lon_cols, [gains["delta_e"], 1.0], V0, trim_result.alpha, axes,
        altitude,
    )
    lat_cols = [u_names.index("DaCmd"), u_names.index("DrCmd")]
    Alat, Blat = reduce_lateral(
        A_use, B, x_names, lat_cols, [gains["delta_a"], gains["delta_r"]],
        V0, trim_result.alpha, trim_result.theta, sideslip, axes,
    )
    lon_states = ["u", "w", "q", "theta"] + (["h"] if altitude else [])
    lon = _statespace(Alon, Blon, lon_states, ["delta_e", "delta_t"])
    lat = _statespace(Alat, Blat, [sideslip, "p", "r", "phi"], ["delta_a", "delta_r"])
    return JSBSimLinearization(
        model=trim_result.model,
        jsbsim_version=str(jsbsim.__version__),
        trim=trim_result,
        airframe=airframe,
        axes=axes,
        sideslip=sideslip,
        fcs_feedback="removed" if fcs_feedback == "remove" else "kept",
        surface_gains=gains,
        feedback=paths,
        x_names=x_names,
        u_names=u_names,
        A_full=A,
        B_full=B,
        A_bare=A_bare,
        longitudinal=lon,
        lateral=lat,
    )


def linearize(
    model: str,
    *,
    altitude_ft: float,
    speed_kt: float,
    gamma_deg: float = 0.0,
    calibrated: bool = False,
    aircraft_dir: str | os.PathLike[str] | None = None,
    sideslip: str = "v",
    axes: str = "stability",
    fcs_feedback: str = "remove",
    altitude: bool = False,
    trim_method: str = "auto",
) -> JSBSimLinearization:
    """Load ``model``, trim it at the condition and linearize (see module docstring).

    Example: ``linearize("737", altitude_ft=35000, speed_kt=450)`` -> plants at M 0.78.
    """
    request = TrimRequest(float(altitude_ft), float(speed_kt), float(gamma_deg), calibrated)
    fdm = load_fdm(model, aircraft_dir)
    name = resolve_model(model, aircraft_dir)[0]
    with quiet_stdout():
        result = trim(fdm, name, request, method=trim_method)
    return linearize_trimmed(
        fdm, result, sideslip=sideslip, axes=axes, fcs_feedback=fcs_feedback, altitude=altitude
    )


def matched_relative_error(reduced: np.ndarray, full: np.ndarray) -> float:
    """Largest |lambda_r - lambda_f| / |lambda_f| over the reduced eigenvalues, each matched
    to its nearest full-system eigenvalue (used for the 2 % acceptance check)."""
    full = np.asarray(full, dtype=complex)
    worst = 0.0
    for lam in np.asarray(reduced, dtype=complex):
        j = int(np.argmin(np.abs(full - lam)))
        scale = max(abs(full[j]), 1e-12)
        worst = max(worst, abs(lam - full[j]) / scale)
    return worst


__all__ = [
    "Airframe",
    "FeedbackPath",
    "JSBSimLinearization",
    "linearize",
    "linearize_trimmed",
    "matched_relative_error",
]
