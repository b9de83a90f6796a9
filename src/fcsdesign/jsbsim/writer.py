"""Write a JSBSim linearization as an aircraft data file (``form: matrices``, SI).

The file follows the fcsdesign aircraft data format (``format: fcsdesign-aircraft/1``):
geometry, mass and body-axis inertia read from the JSBSim model, one condition holding the
trim point (``trim``), the JSBSim model and version (``provenance``) and the longitudinal and
lateral plants in stability axes exactly as computed; ``theta0`` is the reference pitch of
those axes (the flight-path angle, :func:`reference_pitch`), the body pitch attitude is
``trim.theta_deg``.  Deterministic output (no dates), so a
regenerated file differs only when the model or the code changed.
"""

from __future__ import annotations

import os
from pathlib import Path
from typing import Any

import numpy as np
import yaml

from fcsdesign.files import atomic_write
from fcsdesign.jsbsim.errors import OutputExistsError
from fcsdesign.jsbsim.linearize import JSBSimLinearization
from fcsdesign.units import DEG

_SIG = 10  # significant digits written for every number


def _num(x: float) -> float:
    v = float(f"{float(x):.{_SIG}g}")
    return 0.0 if v == 0.0 else v  # no -0.0


def _mat(M: Any) -> list[list[float]]:
    return [[_num(v) for v in row] for row in np.asarray(M, dtype=float)]


def _effective_g(lin: JSBSimLinearization) -> float:
    """Apparent gravity of the linearization, g = -A[u, theta] / cos(gamma0) (stability axes).

    JSBSim's rotating WGS84 Earth makes this the gravitation minus the centrifugal term
    (9.747 m/s^2 at the equator and 35 000 ft, against 9.781 for gravitation alone).
    """
    A = np.asarray(lin.longitudinal.A)
    if lin.axes == "stability":
        return float(-A[0, 3] / np.cos(lin.trim.gamma))
    return float(lin.trim.g)


def reference_pitch(lin: JSBSimLinearization) -> float:
    """theta0 [rad] of the file's axes: the reference pitch attitude of the x axis.

    In stability axes the x axis lies along the trim velocity, so theta0 is the flight-path
    angle gamma0 (0 in level flight), not the body pitch attitude alpha0 + gamma0; the
    workbench uses it for the altitude kinematics, the nz output and phi_dot = p + r tan
    theta0 (Etkin & Reid 1996, sec. 4.9).  In body axes it is the body pitch attitude.
    The body pitch is always recorded as ``trim.theta_deg``.
    """
    return lin.trim.gamma if lin.axes == "stability" else lin.trim.theta


def aircraft_document(
    lin: JSBSimLinearization,
    *,
    mil_class: str,
    category: str = "B",
    condition: str = "cruise",
    name: str | None = None,
    command: str | None = None,
) -> dict[str, Any]:
    """The aircraft data file as a plain dict (what :func:`write_aircraft_file` dumps)."""
    t, a = lin.trim, lin.airframe
    req = t.request
    where = (
        f"JSBSim {lin.jsbsim_version} model '{lin.model}' trimmed ({t.method}) at "
        f"{req.describe()} and linearized with jsbsim.FGLinearization; reduced by "
        "fcsdesign.jsbsim (docs/jsbsim.md)"
    )
    fb = "; ".join(str(f) for f in lin.feedback) or "none found"
    has_h = "h" in lin.longitudinal.state_labels
    lon_source = (
        f"{where}: states Vt, alpha, q, theta{', Alt' if has_h else ''}"
        " -> u = dVt, w = V0 dalpha (stability axes); engine-speed states residualised; "
        + ("h = 0.3048 Alt; " if has_h else "altitude truncated; ")
        + f"elevator per rad of fcs/elevator-pos-rad ({lin.surface_gains['delta_e']:.6g} rad "
        "per unit elevator command at trim), throttle per unit command"
    )
    lat_source = (
        f"{where}: states beta, p, r, phi (body) -> {lin.sideslip}, p, r, phi in stability "
        "axes (p_s = p cos a0 + r sin a0, r_s = -p sin a0 + r cos a0, "
        "phi_s = phi cos th0 / cos g0); aileron per rad of fcs/left-aileron-pos-rad "
        f"({lin.surface_gains['delta_a']:.6g} rad/norm), rudder per rad of fcs/rudder-pos-rad "
        f"({lin.surface_gains['delta_r']:.6g} rad/norm); FCS feedback {lin.fcs_feedback} "
        f"({fb})"
    )
    props = "JSBSim properties metrics/Sw-sqft, bw-ft, cbarw-ft"
    doc: dict[str, Any] = {
        "format": "fcsdesign-aircraft/1",
        "name": name or f"{a.name} (JSBSim '{lin.model}' model)",
        "mil_class": mil_class,
        "category": category,
        "units": "SI",
        "source": f"JSBSim {lin.jsbsim_version} aircraft model '{lin.model}' "
        f"(aircraft/{lin.model}/{lin.model}.xml, shipped with the jsbsim package or the "
        "user's aircraft folder); JSBSim models are built from public data and are not "
        "manufacturer-validated",
        "gravity": _num(_effective_g(lin)),
        "geometry": {
            "S": _num(a.S),
            "b": _num(a.b),
            "cbar": _num(a.cbar),
            "source": f"{props} at load, converted to SI",
        },
        "mass": {"m": _num(a.mass), "source": "JSBSim inertia/mass-slugs at the trim (with fuel)"},
        "inertia": {
            "Ix": _num(a.Ix),
            "Iy": _num(a.Iy),
            "Iz": _num(a.Iz),
            "Ixz": _num(a.Ixz),
            "axes": "body",
            "source": "JSBSim inertia/ixx-, iyy-, izz-slugs_ft2 and -(ixz-slugs_ft2) (Etkin's "
            "I_zx = integral x z dm; JSBSim reports the tensor element), body axes, SI",
        },
        "conditions": {
            condition: {
                "altitude": _num(t.altitude),
                "V": _num(t.V),
                "rho": _num(t.rho),
                "theta0_deg": _num(round(reference_pitch(lin) / DEG, 10)),
                "alpha0_deg": _num(t.alpha / DEG),
                "source": where,
                "trim": {
                    "alpha_deg": _num(t.alpha / DEG),
                    "theta_deg": _num(t.theta / DEG),
                    "gamma_deg": _num(t.gamma / DEG),
                    "mach": _num(t.mach),
                    "V_cal": _num(t.V_cal),
                    "throttle": _num(t.throttle),
                    "elevator_rad": _num(t.elevator),
                    "aileron_rad": _num(t.aileron),
                    "rudder_rad": _num(t.rudder),
                    "phi_deg": _num(t.phi / DEG),
                    "pitch_cmd_norm": _num(t.pitch_cmd_norm),
                    "residual_udot": _num(t.udot),
                    "residual_wdot": _num(t.wdot),
                    "residual_qdot": _num(t.qdot),
                },
                "provenance": {
                    "jsbsim_model": lin.model,
                    "jsbsim_version": lin.jsbsim_version,
                    "trim_method": t.method,
                    "trim_request": req.describe(),
                    "fcs_feedback": f"{lin.fcs_feedback}: {fb}",
                    "generator": command or "fcsdesign.jsbsim.write_aircraft_file",
                },
                "longitudinal": {
                    "form": "matrices",
                    "axes": lin.axes,
                    "states": list(lin.longitudinal.state_labels),
                    "inputs": list(lin.longitudinal.input_labels),
                    "A": _mat(lin.longitudinal.A),
                    "B": _mat(lin.longitudinal.B),
                    "source": lon_source,
                },
                "lateral": {
                    "form": "matrices",
                    "axes": lin.axes,
                    "states": list(lin.lateral.state_labels),
                    "inputs": list(lin.lateral.input_labels),
                    "A": _mat(lin.lateral.A),
                    "B": _mat(lin.lateral.B),
                    "source": lat_source,
                },
            }
        },
    }
    return doc


def dump_document(doc: dict[str, Any]) -> str:
    """YAML text of a document: block style, matrix rows inline, keys in order."""
    header = (
        "# fcsdesign aircraft data file generated from a JSBSim model (do not edit by hand;\n"
        "# regenerate with `fcsdesign jsbsim-linearize`, see docs/jsbsim.md)\n"
    )
    return header + yaml.safe_dump(doc, sort_keys=False, default_flow_style=None, width=100)


def write_aircraft_file(
    lin: JSBSimLinearization,
    path: str | os.PathLike[str],
    *,
    mil_class: str,
    category: str = "B",
    condition: str = "cruise",
    name: str | None = None,
    overwrite: bool = False,
    command: str | None = None,
) -> Path:
    """Write ``lin`` to ``path`` atomically (temp file + ``os.replace``); return the path.

    Refuses to replace an existing file unless ``overwrite=True``.
    """
    out = Path(path)
    if out.exists() and not overwrite:
        raise OutputExistsError(
            f"{out}: file exists; expected a new path (or overwrite=True / --force)"
        )
    if not out.parent.is_dir():
        raise OutputExistsError(f"{out}: directory {out.parent} does not exist")
    text = dump_document(
        aircraft_document(
            lin, mil_class=mil_class, category=category, condition=condition, name=name,
            command=command,
        )
    )
    return atomic_write(out, text)
