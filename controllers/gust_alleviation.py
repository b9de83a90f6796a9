"""Gust alleviation in moderate Dryden turbulence (lateral ay; longitudinal nz), B-747 cruise.

Requirements (stated here, checked by ``fcsdesign check`` and on every run):
  * gain margin >= 6 dB and phase margin >= 45 deg at each actuator command (delta_a_cmd,
    delta_r_cmd; delta_e_cmd for the longitudinal variant) (MIL-F-9490D §3.1.3.6);
  * in moderate turbulence at the condition's altitude (MIL-F-8785C §3.7, Dryden, via
    fcsdesign.analysis.turbulence) the RMS lateral acceleration ay is reduced by at least
    AY_FACTOR_MIN = 1.25 (RMS by the Lyapunov equation, exact), as much as the surface budget
    allows (the tuner's objective);
  * RMS aileron and rudder deflections <= 2 deg each (activity budget, design choice);
  * longitudinal gust-load alleviation: RMS nz reduced by at least NZ_FACTOR_MIN = 1.1 (as
    much as the budget allows) with RMS elevator <= 2 deg, and 6 dB / 45 deg at delta_e_cmd.
Gains: state feedback e = K x through first-order actuators (tau_a = tau_r = 0.1 s, tau_e =
0.05 s), the UC3M Advanced Flight Mechanics notes' structure, K by LQR on the bare airframe
with Bryson's rule: lateral z = [ay/ay_ref, phi/5 deg], surfaces surface_ref; longitudinal
z = [nz/nz_ref], elevator elevator_ref. The four reference values are the free gains (GAINS),
tuned by fcsdesign.tuning: the margins, the surface budgets and the minimum reductions
first, then the largest RMS reductions (the fixed reduction factors of a hand design do not
carry over: state feedback alone lowers RMS ay on a light airplane far less than on a
transport). LQR because the UC3M notes prescribe full state feedback, and the "Lecturenote
F13" notes (after Nelson), 'Modern Control Techniques', "a mathematically precise performance
criterion"; weighting ay directly targets the quantity to alleviate, the bank term keeps the
spiral regulated, and the surface terms bound activity. The actuators are left out of the
synthesis and checked afterwards by the loop-at-a-time margins. ``k_scale`` multiplies K
(1 = the LQR gain; a detuned check uses e.g. --gain k_scale=0.01). The first guess is a short
grid of the reference values. The tuned values for the B-747 are in
gust_alleviation.gains.yaml.

    python controllers/gust_alleviation.py [AIRCRAFT_FILE] [--condition NAME] [--gain k_scale=1]
"""

from __future__ import annotations

import math
import sys
from dataclasses import dataclass, replace
from functools import partial
from pathlib import Path

import control as ct
import numpy as np

from fcsdesign import lateral, longitudinal
from fcsdesign.analysis import stochastic as st
from fcsdesign.analysis import turbulence as tb
from fcsdesign.analysis.loops import break_loop
from fcsdesign.analysis.margins import margins
from fcsdesign.architectures.gust_alleviation import gust_alleviation, lqr_gain
from fcsdesign.design import CheckResult, MarginSpec
from fcsdesign.requirements.margins import loop_margin_checks
from fcsdesign.runner import run
from fcsdesign.tuning.template import DesignTemplate
from fcsdesign.tuning.tuner import Gain, Soft

TAU_A = TAU_R = 0.1
TAU_E = 0.05
AY_FACTOR_MIN = 1.25
NZ_FACTOR_MIN = 1.1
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


def _turbulence(cond, plant, components):
    """Dryden filters for the gust inputs the plant has, at the condition's altitude (at least
    MIN_TURBULENCE_ALTITUDE: a sea-level cruise condition is judged at 1000 ft, the top of
    the MIL-F-8785C low-altitude model)."""
    h = max(cond.altitude, MIN_TURBULENCE_ALTITUDE)
    params = tb.turbulence_parameters(h, SEVERITY)
    comps = tuple(c for c in components if c in plant.input_labels)
    return params, tb.dryden_filter(cond.V, params, cond.geometry.b, components=comps)


def lateral_loop(plant, g):
    """The lateral alleviation for Bryson references ``g`` and its turbulence filter."""
    _, filt = _turbulence(plant.condition, plant, ("v_g", "p_g", "r_g"))
    K = lqr_gain(plant, {"ay": g["ay_ref"], "phi": PHI_REF}, (g["surface_ref"],) * 2)
    arch = gust_alleviation(plant, K, (TAU_A, TAU_R), filt, k_scale=g["k_scale"])
    return replace(arch, gains={**arch.gains, **g}), K, filt


def longitudinal_loop(aircraft, condition, g):
    """The gust-load alleviation (elevator) for ``g`` and its open loop."""
    lplant = longitudinal(aircraft, condition, gusts=True)
    _, lfilt = _turbulence(lplant.condition, lplant, ("u_g", "w_g", "q_g"))
    Kl = lqr_gain(lplant, {"nz": g["nz_ref"]}, (g["elevator_ref"],))
    gla = gust_alleviation(lplant, Kl, (TAU_E,), lfilt, k_scale=g["k_scale"],
                           name="gust_load_alleviation")
    return gla, Kl, gust_alleviation(lplant, None, (TAU_E,), lfilt).closed_loop


def open_lateral(plant):
    _, filt = _turbulence(plant.condition, plant, ("v_g", "p_g", "r_g"))
    return gust_alleviation(plant, None, (TAU_A, TAU_R), filt).closed_loop


@dataclass(frozen=True, eq=False)
class LongitudinalGlaSpec:
    """The longitudinal gust-load alleviation variant, built from the design's gains: nz RMS
    factor, elevator RMS and the MIL-F-9490D margins at its elevator command (the
    requirement engine's rule)."""

    min_factor: float = NZ_FACTOR_MIN
    surface_max: float = SURFACE_RMS_MAX
    margins: MarginSpec = MarginSpec()

    def checks(self, design, closed_loop) -> list:
        gla, _, open_long = longitudinal_loop(design.aircraft, design.condition, design.gains)
        rows = GustRmsSpec(open_long, "nz", self.min_factor, ("delta_e",), self.surface_max,
                           architecture=gla).checks(design, closed_loop)
        gm, pm, src = self.margins.required()
        m = margins(break_loop(list(gla.blocks), "delta_e_cmd"), name="delta_e_cmd")
        return rows + [replace(r, requirement=f"GLA {r.requirement}")
                       for r in loop_margin_checks(m, gm, pm, src)]


def reductions(cl) -> float | None:
    """Soft objective: 1/f_ay + 1/f_nz, the inverse RMS reduction factors (smaller is
    better); None when a loop is unstable."""
    d = cl.design
    f_ay = rms_reduction(open_lateral(d.plant), cl.sys, "ay")
    gla, _, open_long = longitudinal_loop(d.aircraft, d.condition, d.gains)
    f_nz = rms_reduction(open_long, gla.closed_loop, "nz")
    if not f_ay or not f_nz:
        return None
    return 1.0 / f_ay + 1.0 / f_nz


GAINS = (Gain("ay_ref", 0.01, 1.0, "log", "m/s^2"),
         Gain("surface_ref", math.radians(0.3), math.radians(30.0), "log", "rad"),
         Gain("nz_ref", 0.01, 1.0, "log", "g"),
         Gain("elevator_ref", math.radians(0.3), math.radians(30.0), "log", "rad"))


def classical(plant):
    """First guess: per axis, the references of a short grid with the largest RMS reduction
    whose surface RMS stays within the budget (the tuner then checks everything)."""
    ac, cond = plant.aircraft, plant.condition.name
    open_lat = open_lateral(plant)

    def lat(r, s):
        arch = lateral_loop(plant, {"k_scale": 1.0, "ay_ref": r, "surface_ref": s})[0]
        return rms_reduction(open_lat, arch.closed_loop, "ay"), arch.closed_loop

    def lon(r, s):
        gla, _, ol = longitudinal_loop(ac, cond, {"k_scale": 1.0, "nz_ref": r,
                                                  "elevator_ref": s})
        return rms_reduction(ol, gla.closed_loop, "nz"), gla.closed_loop

    g = {"k_scale": 1.0}
    for fn, refs, names, surfaces in ((lat, AY_REFS, ("ay_ref", "surface_ref"),
                                       ("delta_a", "delta_r")),
                                      (lon, NZ_REFS, ("nz_ref", "elevator_ref"),
                                       ("delta_e",))):
        top = None
        for r in refs:
            for sref in SURFACE_REFS:
                f, cl = fn(r, sref)
                rms = st.lyapunov_rms(cl)
                if f is None or any((rms[x] or 0.0) > SURFACE_RMS_MAX for x in surfaces):
                    continue
                if top is None or f > top[0]:
                    top = (f, r, sref)
        if top is None:
            return None
        g.update(dict(zip(names, top[1:], strict=True)))
    return g


def notes(design):
    g = design.gains
    _, K, _ = lateral_loop(design.plant, {k: g[k] for k in ("ay_ref", "surface_ref",
                                                            "k_scale")})
    _, Kl, _ = longitudinal_loop(design.aircraft, design.condition, g)
    params, _ = _turbulence(design.plant.condition, design.plant, ("v_g",))

    def deg(x):
        return f"{math.degrees(x):.3g} deg"

    return (str(params),
            f"lateral: ay_ref {g['ay_ref']:.3g} m/s^2, phi {deg(PHI_REF)}, surfaces "
            f"{deg(g['surface_ref'])} -> K = {np.array2string(K, precision=4)} (rows delta_a, "
            "delta_r; columns v, p, r, phi)",
            f"longitudinal: nz_ref {g['nz_ref']:.3g} g, elevator {deg(g['elevator_ref'])} -> "
            f"K = {np.array2string(Kl, precision=4)} (columns u, w, q, theta); times k_scale = "
            f"{g['k_scale']:g}",
            "K acts on the raw yaw rate (no washout): this state feedback opposes a steady "
            "turn; use it as a turbulence mode or add a washout")


TEMPLATE = DesignTemplate(
    name="gust_alleviation", title="Gust alleviation (Dryden, moderate)",
    plant=lambda aircraft, condition: lateral(aircraft, condition, gusts=True,
                                              needs=("delta_a", "delta_r")),
    architecture=lambda plant, g: lateral_loop(plant, g)[0], gains=GAINS,
    fixed={"k_scale": 1.0},
    requirements=lambda plant: (MarginSpec(), GustRmsSpec(open_lateral(plant)),
                                LongitudinalGlaSpec()),
    soft=(Soft("inverse RMS reductions", reductions, scale=1.0),),
    initial=classical, notes=notes, extra_figures=lambda result: _figures(result), kind="SAS",
    stored=Path(__file__).with_suffix(".gains.yaml"))
design = TEMPLATE.design


def _figures(result) -> list:
    from fcsdesign.plotting.design import DesignFigure
    from fcsdesign.plotting.lateral import plot_spectra

    d = result.design
    open_lat = open_lateral(d.plant)
    gla, _, open_long = longitudinal_loop(d.aircraft, d.condition, d.gains)
    cl = result.closed_loop.sys
    omega = np.logspace(-2, 1.5, 500)
    so, sc = st.output_spectrum(open_lat, omega), st.output_spectrum(cl, omega)
    dr = result.open_loop_modes.dutch_roll
    marks = [("open-loop Dutch roll", dr.omega_n)] if dr is not None else []
    ro, rc = st.lyapunov_rms(open_lat), st.lyapunov_rms(cl)
    figs = []
    for out, unit in (("ay", "(m/s^2)^2/(rad/s)"), ("p", "(rad/s)^2/(rad/s)"),
                      ("phi", "rad^2/(rad/s)")):
        figs.append(DesignFigure(f"spectrum_{out}", partial(
            plot_spectra, omega, [(f"no alleviation (RMS {ro[out]:.3g})", so.of(out)),
                    (f"with alleviation (RMS {rc[out]:.3g})", sc.of(out))],
            title=f"{d.title}: {out} spectra\n{d.aircraft.name}",
            ylabel=f"Phi_{out} [{unit}]", marks=marks),
            f"Power spectral density of {out} in moderate Dryden turbulence, with and without "
            "alleviation", kind="spectrum"))
    lo, lc = st.output_spectrum(open_long, omega), st.output_spectrum(gla.closed_loop, omega)
    rlo, rlc = st.lyapunov_rms(open_long), st.lyapunov_rms(gla.closed_loop)
    figs.append(DesignFigure("spectrum_nz", partial(
        plot_spectra, omega, [(f"no alleviation (RMS {rlo['nz']:.3g} g)", lo.of("nz")),
                (f"with GLA (RMS {rlc['nz']:.3g} g)", lc.of("nz"))],
        title=f"Gust-load alleviation: nz spectra\n{d.aircraft.name}",
        ylabel="Phi_nz [g^2/(rad/s)]"),
        "Power spectral density of nz in moderate Dryden turbulence, with and without gust-load "
        "alleviation", kind="spectrum"))
    return figs


if __name__ == "__main__":
    sys.exit(run(design, doc=__doc__))
