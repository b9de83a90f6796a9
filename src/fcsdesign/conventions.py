"""State, input and output names with their units and sign conventions, as data.

Axes and signs follow Etkin & Reid, *Dynamics of Flight* (3rd ed., 1996), ch. 4:
x forward, y right wing, z down; perturbations from a steady symmetric reference flight.
Control signs (Etkin 4.9 / Nelson 2.x, stated once here and used everywhere):

* ``delta_e`` elevator, trailing edge down positive (so Cm_de < 0; pitch-attitude gains < 0);
* ``delta_t`` throttle, 0..1 of full thrust, increase positive;
* ``delta_a`` aileron, right-wing-down rolling positive (right aileron up, left down), so
  Cl_da > 0 in this workbench.  Etkin's own convention (right aileron down positive) has the
  opposite sign; a file in that convention says ``aileron_sign: etkin`` and is flipped on load;
* ``delta_r`` rudder, trailing edge left positive (yaw left), so Cn_dr < 0 and CY_dr > 0.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache


@dataclass(frozen=True)
class Signal:
    """A named signal: its SI unit and a short description."""

    name: str
    unit: str
    description: str


_SIGNALS = [
    Signal("u", "m/s", "forward speed perturbation"),
    Signal("w", "m/s", "normal (z) velocity perturbation, down positive"),
    Signal("alpha", "rad", "angle-of-attack perturbation"),
    Signal("q", "rad/s", "pitch rate, nose up positive"),
    Signal("theta", "rad", "pitch-attitude perturbation, nose up positive"),
    Signal("gamma", "rad", "flight-path-angle perturbation, climb positive"),
    Signal("h", "m", "altitude perturbation, up positive (h = -z_E)"),
    Signal("nz", "g", "normal load-factor increment at the CG, up positive"),
    Signal("v", "m/s", "side velocity, right positive"),
    Signal("beta", "rad", "sideslip angle v/V, wind from the right positive"),
    Signal("p", "rad/s", "roll rate, right wing down positive"),
    Signal("r", "rad/s", "yaw rate, nose right positive"),
    Signal("phi", "rad", "bank angle, right wing down positive"),
    Signal("psi", "rad", "heading perturbation, nose right positive"),
    Signal("alpha_air", "rad", "angle of attack of the air-relative velocity (vane)"),
    Signal("beta_air", "rad", "sideslip of the air-relative velocity (vane)"),
    Signal("ay", "m/s^2", "lateral specific force at the CG (accelerometer), right positive"),
    Signal("delta_e", "rad", "elevator, trailing edge down positive"),
    Signal("delta_t", "1", "throttle, fraction of full thrust"),
    Signal("delta_a", "rad", "aileron, right-wing-down rolling positive"),
    Signal("delta_r", "rad", "rudder, trailing edge left (yaw left) positive"),
    Signal("u_g", "m/s", "gust velocity along x (air moving forward)"),
    Signal("w_g", "m/s", "gust velocity along z (air moving down)"),
    Signal("q_g", "rad/s", "rotary pitch gust"),
    Signal("v_g", "m/s", "gust velocity along y (air moving right)"),
    Signal("p_g", "rad/s", "rotary roll gust"),
    Signal("r_g", "rad/s", "rotary yaw gust"),
    Signal("theta_0", "rad", "main-rotor collective pitch, up positive"),
    Signal("theta_1c", "rad", "main-rotor lateral cyclic pitch"),
    Signal("theta_1s", "rad", "main-rotor longitudinal cyclic pitch"),
    Signal("theta_t", "rad", "tail-rotor collective pitch"),
]

SIGNALS: dict[str, Signal] = {s.name: s for s in _SIGNALS}

LONGITUDINAL_STATES = ("u", "w", "q", "theta")
LATERAL_STATES = ("v", "p", "r", "phi")
LONGITUDINAL_INPUTS = ("delta_e", "delta_t")
LATERAL_INPUTS = ("delta_a", "delta_r")
LONGITUDINAL_GUSTS = ("u_g", "w_g", "q_g")
LATERAL_GUSTS = ("v_g", "p_g", "r_g")

#: The coupled 6-DoF small-perturbation model (Padfield 2007 §4.2; x = [u v w p q r φ θ ψ]).
COUPLED_STATES = ("u", "v", "w", "p", "q", "r", "phi", "theta", "psi")
COUPLED_INPUTS = ("delta_e", "delta_t", "delta_a", "delta_r", "theta_0", "theta_1c",
                  "theta_1s", "theta_t")

#: States a published matrix may use, by axis (the loader maps them onto the canonical ones).
PUBLISHED_STATES = {
    "longitudinal": ("u", "w", "alpha", "q", "theta", "h"),
    "lateral": ("v", "beta", "p", "r", "phi", "psi"),
}
PUBLISHED_INPUTS = {
    "longitudinal": ("delta_e", "delta_t"),
    "lateral": ("delta_a", "delta_r"),
}


def unit(name: str) -> str:
    """SI unit of a named signal (``''`` for an unknown name, e.g. a controller state)."""
    base = name.split("_cmd")[0].split("_meas")[0]
    sig = SIGNALS.get(name) or SIGNALS.get(base)
    return sig.unit if sig else ""


#: Airframe state names of both axes (stability or body axes, Etkin & Reid 1996 §4.9).
AIRFRAME_STATES = ("u", "w", "alpha", "q", "theta", "h", "v", "beta", "p", "r", "phi", "psi")
#: Names under which ``control.interconnect`` may prefix the plant's states (``lateral_v``).
PLANT_PREFIXES = ("lateral", "longitudinal", "coupled", "plant", "airframe", "aircraft")


def airframe_states(labels: object) -> dict[str, int]:
    """Index of each airframe state among ``labels`` (a system's ``state_labels`` or the
    system itself), also after ``control.interconnect`` prefixed it with the plant's name
    (``lateral_v``, ``longitudinal_q``). A bare name wins; otherwise a prefixed name is taken
    when it is the only one with a known plant prefix, or the only one ending in ``_<s>``.
    This is the one rule the whole package uses to find θ, φ, β … in any system."""
    names = tuple(getattr(labels, "state_labels", labels) or ())
    return dict(_airframe_states(names))


@lru_cache(maxsize=256)
def _airframe_states(names: tuple[str, ...]) -> dict[str, int]:
    index = {s: i for i, s in enumerate(names) if s in AIRFRAME_STATES}
    for s in AIRFRAME_STATES:
        if s in index:
            continue
        hits = [i for i, n in enumerate(names) if n.endswith("_" + s)]
        known = [i for i in hits if names[i][: -len(s) - 1] in PLANT_PREFIXES]
        if len(known) == 1 or (not known and len(hits) == 1):
            index[s] = (known or hits)[0]
    return index


def airframe_axis(labels: object) -> str | None:
    """``"lateral"`` or ``"longitudinal"`` from the airframe states present, else None."""
    st = airframe_states(labels)
    if {"p", "r", "phi"} <= set(st):
        return "lateral"
    if "q" in st and ("w" in st or "alpha" in st):
        return "longitudinal"
    return None
