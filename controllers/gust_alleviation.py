"""Gust alleviation in moderate Dryden turbulence (lateral ay; longitudinal nz), B-747 cruise.

Requirements (stated here, checked by ``fcsdesign check`` and on every run):
  * gain margin >= 6 dB and phase margin >= 45 deg at each actuator command (delta_a_cmd,
    delta_r_cmd; delta_e_cmd for the longitudinal variant) (MIL-F-9490D §3.1.3.6);
  * in moderate turbulence at the condition's altitude (MIL-F-8785C §3.7, Dryden, via
    fcsdesign.analysis.turbulence) the RMS lateral acceleration ay is reduced by at least
    AY_FACTOR_MIN = 2.5 (RMS by the Lyapunov equation, exact);
  * RMS aileron and rudder deflections <= 2 deg each (activity budget, design choice);
  * longitudinal gust-load alleviation: RMS nz reduced by at least NZ_FACTOR_MIN = 1.2 with
    RMS elevator <= 2 deg, and 6 dB / 45 deg at delta_e_cmd.
Gains: state feedback e = K x through first-order actuators (tau_a = tau_r = 0.1 s, tau_e =
0.05 s), the UC3M Advanced Flight Mechanics notes' structure. K by LQR on the bare airframe
with Bryson's rule: lateral z = [ay/ay_ref, phi/5 deg], surfaces delta_ref; longitudinal z =
[nz/nz_ref], elevator delta_ref; the reference values from a short grid, keeping the lowest
exact RMS ay (nz) whose RMS surfaces and margins meet the requirements (a search in
fcsdesign.tuning with the requirement set as its constraint). LQR because the UC3M notes
prescribe full state feedback, and the "Lecturenote F13" notes (after Nelson), 'Modern Control
Techniques', "a mathematically precise performance criterion"; weighting ay directly targets
the quantity to alleviate, the bank term keeps the spiral regulated, and the surface terms
bound activity. The actuators are left out of the synthesis and checked afterwards by the loop-
at-a-time margins. ``k_scale`` multiplies K (1 = the LQR gain; a detuned check uses e.g. --gain
k_scale=0.1).

    python controllers/gust_alleviation.py [AIRCRAFT_FILE] [--condition NAME] [--gain k_scale=1]
"""

from __future__ import annotations

import math
import sys
from dataclasses import dataclass, replace

import control as ct
import numpy as np

from fcsdesign import lateral, longitudinal
from fcsdesign.analysis import stochastic as st
from fcsdesign.analysis import turbulence as tb
from fcsdesign.analysis.loops import break_loop
from fcsdesign.analysis.margins import margins
from fcsdesign.architectures.gust_alleviation import gust_alleviation, lqr_gain
from fcsdesign.design import CheckResult, Design, MarginSpec, resolve_aircraft
from fcsdesign.errors import DesignError
from fcsdesign.requirements.margins import loop_margin_checks
from fcsdesign.runner import run
from fcsdesign.tuning import Step, Tuning, grid, search

TAU_A = TAU_R = 0.1
TAU_E = 0.05
AY_FACTOR_MIN = 2.5
NZ_FACTOR_MIN = 1.2
SURFACE_RMS_MAX = math.radians(2.0)
#: Bryson's-rule reference values searched: output (ay [m/s^2] or nz [g]) and surface [rad].
AY_REFS = (0.03, 0.1, 0.3)
NZ_REFS = (0.03, 0.05, 0.1, 0.3)
SURFACE_REFS = tuple(math.radians(x) for x in (1.0, 3.0, 5.0, 10.0))
PHI_REF = math.radians(5.0)
SEVERITY = "moderate"
MIN_TURBULENCE_ALTITUDE = 1000.0 * 0.3048  # m
RMS_SOURCE = "design target; Dryden turbulence MIL-F-8785C §3.7"


def rms_reduction(open_loop, closed_loop, output: str) -> float | None:
    """RMS of ``output`` open loop over closed loop (Lyapunov, exact); None when either has
    no stationary RMS (unstable)."""
    ol, cl = st.lyapunov_rms(open_loop), st.lyapunov_rms(closed_loop)
    a, b = ol[output], cl[output]
    if not ol.stable or not cl.stable or a is None or b is None:
        return None
    return a / b if b else math.inf


@dataclass(frozen=True, eq=False)
class GustRmsSpec:
    """RMS reduction of ``output`` by >= ``min_factor`` against ``open_loop`` and RMS surface
    deflections <= ``surface_max`` (Lyapunov, exact). ``architecture``: judge this one
    instead of the design's (the longitudinal variant)."""

    open_loop: ct.StateSpace
    output: str = "ay"
    min_factor: float = AY_FACTOR_MIN
    surfaces: tuple[str, ...] = ("delta_a", "delta_r")
    surface_max: float = SURFACE_RMS_MAX
    source: str = RMS_SOURCE
    architecture: object = None

    def checks(self, design, closed_loop) -> list:
        sys_cl = (closed_loop.sys if self.architecture is None else
                  self.architecture.closed_loop)
        ol, cl = st.lyapunov_rms(self.open_loop), st.lyapunov_rms(sys_cl)
        if not cl.stable:
            return [CheckResult.failed("gust RMS", None, "closed loop unstable: no stationary "
                                       "RMS", self.source)]
        if not ol.stable:
            return [CheckResult.failed(f"RMS {self.output} reduction", None, "the bare "
                                       "airframe is unstable: no open-loop RMS to reduce",
                                       self.source)]
        a, b = ol[self.output], cl[self.output]
        f = a / b if b else math.inf
        rows = [CheckResult.at_least(
            f"RMS {self.output} reduction", None, f, self.min_factor,
            f"RMS {self.output}: {a:.4g} open loop -> {b:.4g} with alleviation, factor "
            f"{f:.3f} (>= {self.min_factor:g})", self.source)]
        for s in self.surfaces:
            v = cl[s]
            rows.append(CheckResult.at_most(
                f"RMS {s}", s, v, self.surface_max,
                f"RMS {s} {math.degrees(v):.3f} deg (<= {math.degrees(self.surface_max):g} "
                "deg)", self.source))
        return rows


@dataclass(frozen=True, eq=False)
class LongitudinalGlaSpec:
    """The longitudinal gust-load alleviation variant: nz RMS factor, elevator RMS and the
    MIL-F-9490D margins at its elevator command (the requirement engine's rule)."""

    architecture: object
    open_loop: ct.StateSpace
    min_factor: float = NZ_FACTOR_MIN
    surface_max: float = SURFACE_RMS_MAX
    margins: MarginSpec = MarginSpec()

    def checks(self, design, closed_loop) -> list:
        rows = GustRmsSpec(self.open_loop, "nz", self.min_factor, ("delta_e",),
                           self.surface_max, architecture=self.architecture
                           ).checks(design, closed_loop)
        gm, pm, src = self.margins.required()
        m = margins(break_loop(list(self.architecture.blocks), "delta_e_cmd"),
                    name="delta_e_cmd")
        return rows + [replace(r, requirement=f"GLA {r.requirement}")
                       for r in loop_margin_checks(m, gm, pm, src)]


def _turbulence(cond, plant, components):
    """Dryden filters for the gust inputs the plant has, at the condition's altitude (at least
    MIN_TURBULENCE_ALTITUDE: a sea-level cruise condition is judged at 1000 ft, the top of
    the MIL-F-8785C low-altitude model)."""
    h = max(cond.altitude, MIN_TURBULENCE_ALTITUDE)
    params = tb.turbulence_parameters(h, SEVERITY)
    comps = tuple(c for c in components if c in plant.input_labels)
    return params, tb.dryden_filter(cond.V, params, cond.geometry.b, components=comps)


def lqr_step(plant, filt, taus, output, refs, surfaces, extra=None, name="K") -> Step:
    """The LQR gain whose exact RMS ``output`` reduction is largest over the Bryson's-rule grid
    ``refs`` x ``SURFACE_REFS``, with RMS surfaces <= SURFACE_RMS_MAX and the MIL-F-9490D
    margins at every actuator command."""
    open_loop = gust_alleviation(plant, None, taus, filt).closed_loop
    gains_of: dict[tuple[float, float], np.ndarray] = {}

    def build(g):
        K = lqr_gain(plant, {output: g["ref"], **(extra or {})}, (g["sref"],) * len(taus))
        gains_of[(g["ref"], g["sref"])] = K
        return gust_alleviation(plant, K, taus, filt)

    found = search(plant, grid(ref=refs, sref=SURFACE_REFS), build, maximize=True,
                   objective=lambda cl: rms_reduction(open_loop, cl.sys, output),
                   requirements=(GustRmsSpec(open_loop, output, 0.0, tuple(surfaces)),
                                 MarginSpec()))
    if found.best is None:
        raise DesignError(f"gust alleviation: no LQR weighting in the grid keeps the RMS "
                          f"surfaces <= {math.degrees(SURFACE_RMS_MAX):g} deg with 6 dB / 45 "
                          f"deg margins ({output})")
    b = found.best.gains
    return Step(name, f"{output} reference {b['ref']:g}, surfaces {math.degrees(b['sref']):g} "
                      "deg", {"ref": b["ref"], "sref": b["sref"]}, found.candidates), \
        gains_of[(b["ref"], b["sref"])]


def design(aircraft=None, condition=None, gains=None) -> Design:
    """The gust-alleviation design (``k_scale`` may be overridden for a detuned check)."""
    ac = resolve_aircraft(aircraft)
    plant = lateral(ac, condition, gusts=True)
    cond = plant.condition
    params, filt = _turbulence(cond, plant, ("v_g", "p_g", "r_g"))
    lat, K = lqr_step(plant, filt, (TAU_A, TAU_R), "ay", AY_REFS, ("delta_a", "delta_r"),
                      {"phi": PHI_REF}, name="lateral K")
    lplant = longitudinal(ac, cond.name, gusts=True)
    _, lfilt = _turbulence(cond, lplant, ("u_g", "w_g", "q_g"))
    lon, Kl = lqr_step(lplant, lfilt, (TAU_E,), "nz", NZ_REFS, ("delta_e",), name="GLA K")

    def deg(x):
        return f"{math.degrees(x):g} deg"

    tuned = Tuning({"k_scale": 1.0}, (lat, lon), summary=(
        f"LQR (Bryson's rule) on the airframe, the reference values picked from the grid "
        f"(outputs {AY_REFS} m/s^2 / {NZ_REFS} g, surfaces "
        f"{[round(math.degrees(x), 1) for x in SURFACE_REFS]} deg) for the lowest exact "
        f"RMS with RMS surfaces <= {deg(SURFACE_RMS_MAX)} and 6 dB / 45 deg: lateral "
        f"weights ay {lat.gains['ref']:g} m/s^2, phi {deg(PHI_REF)}, surfaces "
        f"{deg(lat.gains['sref'])} -> K = {np.array2string(K, precision=4)} (rows delta_a, "
        f"delta_r; columns v, p, r, phi); longitudinal nz {lon.gains['ref']:g} g, elevator "
        f"{deg(lon.gains['sref'])} -> K = {np.array2string(Kl, precision=4)} (columns u, w, "
        "q, theta)")).with_overrides(gains)
    k_scale = tuned.gains["k_scale"]
    arch = gust_alleviation(plant, K, (TAU_A, TAU_R), filt, k_scale=k_scale)
    open_lat = gust_alleviation(plant, None, (TAU_A, TAU_R), filt).closed_loop
    gla = gust_alleviation(lplant, Kl, (TAU_E,), lfilt, k_scale=k_scale,
                           name="gust_load_alleviation")
    open_long = gust_alleviation(lplant, None, (TAU_E,), lfilt).closed_loop
    return Design(
        name="gust_alleviation", title="Gust alleviation (Dryden, moderate)", plant=plant,
        architecture=arch, method=f"{tuned.method}; times k_scale = {k_scale:g}",
        tuning=tuned,
        requirements=(MarginSpec(), GustRmsSpec(open_lat),
                      LongitudinalGlaSpec(gla, open_long)),
        notes=(str(params),
               "K acts on the raw yaw rate (no washout): this state feedback opposes a steady "
               "turn; use it as a turbulence mode or add a washout"),
        extra_figures=lambda result: _figures(result, open_lat, gla, open_long),
    )


def _figures(result, open_lat, gla, open_long) -> list:
    from fcsdesign.plotting.design import DesignFigure
    from fcsdesign.plotting.lateral import plot_spectra

    d = result.design
    cl = result.closed_loop.sys
    omega = np.logspace(-2, 1.5, 500)
    so, sc = st.output_spectrum(open_lat, omega), st.output_spectrum(cl, omega)
    dr = result.open_loop_modes.dutch_roll
    marks = [("open-loop Dutch roll", dr.omega_n)] if dr is not None else []
    ro, rc = st.lyapunov_rms(open_lat), st.lyapunov_rms(cl)
    figs = []
    for out, unit in (("ay", "(m/s^2)^2/(rad/s)"), ("p", "(rad/s)^2/(rad/s)"),
                      ("phi", "rad^2/(rad/s)")):
        figs.append(DesignFigure(f"spectrum_{out}", plot_spectra(
            omega, [(f"no alleviation (RMS {ro[out]:.3g})", so.of(out)),
                    (f"with alleviation (RMS {rc[out]:.3g})", sc.of(out))],
            title=f"{d.title}: {out} spectra\n{d.aircraft.name}",
            ylabel=f"Phi_{out} [{unit}]", marks=marks),
            f"Power spectral density of {out} in moderate Dryden turbulence, with and without "
            "alleviation", kind="spectrum"))
    lo, lc = st.output_spectrum(open_long, omega), st.output_spectrum(gla.closed_loop, omega)
    rlo, rlc = st.lyapunov_rms(open_long), st.lyapunov_rms(gla.closed_loop)
    figs.append(DesignFigure("spectrum_nz", plot_spectra(
        omega, [(f"no alleviation (RMS {rlo['nz']:.3g} g)", lo.of("nz")),
                (f"with GLA (RMS {rlc['nz']:.3g} g)", lc.of("nz"))],
        title=f"Gust-load alleviation: nz spectra\n{d.aircraft.name}",
        ylabel="Phi_nz [g^2/(rad/s)]"),
        "Power spectral density of nz in moderate Dryden turbulence, with and without gust-load "
        "alleviation", kind="spectrum"))
    return figs


if __name__ == "__main__":
    sys.exit(run(design, doc=__doc__))
