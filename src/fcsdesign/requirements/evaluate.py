"""MIL-F-8785C evaluation of one flight condition, open loop or augmented (closed loop):
the orchestration. What is measured, and how, is :mod:`fcsdesign.requirements.measurements`;
the requirements themselves are :mod:`fcsdesign.requirements.mil_f_8785c` with their data."""


from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from fcsdesign import display, plotters
from fcsdesign.aircraft import load_aircraft
from fcsdesign.errors import FcsError, RequirementError, with_context
from fcsdesign.plant import lateral, longitudinal
from fcsdesign.requirements.core import LevelResult, headline, not_computed, worst_level
from fcsdesign.requirements.elos import LOESFit
from fcsdesign.requirements.measurements import (
    ROLL_INPUTS,
    Measured,
    airframe_index,
    labels,
    loop_axis,
    measure_lateral_equivalent,
    measure_lateral_modes,
    measure_longitudinal,
    measure_roll_step,
)
from fcsdesign.requirements.mil_f_8785c import (
    HQMeasurements,
    evaluate_measurements,
    normalize_category,
    normalize_class,
    normalize_phase,
    phase_category,
    roll_speed_range,
)

RHO_SL = 1.225  # kg/m^3, ISA sea level (equivalent airspeed)


@dataclass(frozen=True)
class HQEvaluation:
    """MIL-F-8785C evaluation of one flight condition (see :func:`evaluate_condition`).

    ``ev.check("dutch_roll_damping")`` gives one requirement's row; in Jupyter the evaluation
    displays as the reports' compliance table, and ``ev.plot()`` draws its chart.

    Parameters
    ----------
    aircraft : str
        Aircraft name.
    condition : str
        Condition name.
    mil_class : {"I", "II-L", "II-C", "III", "IV"}
        Airplane class judged (§1.3).
    category : {"A", "B", "C"}
        Flight-phase category judged (§1.4).
    phase : str or None
        Flight-phase code (PA, CO, CR ...) for the phase-dependent rows.
    closed_loop : bool
        True when an augmented (closed-loop) system was judged.
    checks : tuple of LevelResult
        One row per requirement: id, clause, value and unit, Level (1, 2, 3, 4 = worse than
        Level 3, None = not evaluated), per-Level bounds, note.
    measurements : HQMeasurements
        The measured quantities (damping ratios, frequencies [rad/s], n/alpha [g/rad], time
        constants [s] ...).
    notes : tuple of str
        How each quantity was measured, in words.
    loes : tuple of LOESFit
        The equivalent-system matches used (``equivalent=True``).
    extras : dict of str to float or None
        Supporting numbers (1/T_theta2 [1/s], the Z_w approximation of n/alpha ...).
    closed_axes : tuple of str
        The axes judged closed loop.
    """

    aircraft: str
    condition: str
    mil_class: str
    category: str
    phase: str | None
    closed_loop: bool
    checks: tuple[LevelResult, ...]
    measurements: HQMeasurements
    notes: tuple[str, ...] = ()
    loes: tuple[LOESFit, ...] = ()
    extras: dict[str, float | None] = field(default_factory=dict)
    closed_axes: tuple[str, ...] = ()  # which axes were judged closed loop

    @property
    def level(self) -> int | None:
        """Worst Level over the applicable, evaluated requirements (4 = worse than Level 3)."""
        return worst_level(self.checks)

    @property
    def not_computed(self) -> tuple[str, ...]:
        """Ids of the requirements that apply but could not be computed."""
        return not_computed(self.checks)

    @property
    def headline(self) -> str:
        """The verdict with what it lacks: ``Level 3; not computed: roll_performance``."""
        return headline(self.checks)

    def check(self, id: str) -> LevelResult:
        for c in self.checks:
            if c.id == id:
                return c
        raise RequirementError(f"requirement id = {id!r}; expected one of "
                               f"{[c.id for c in self.checks]}")

    def to_dict(self) -> dict[str, Any]:
        """The ``fcsdesign hq --json`` document (docs/hq-json.md)."""
        return {"aircraft": self.aircraft, "condition": self.condition, "class": self.mil_class,
                "category": self.category, "phase": self.phase, "level": self.level,
                "not_computed": list(self.not_computed), "headline": self.headline,
                "requirements": [c.to_dict() for c in self.checks]}

    def __str__(self) -> str:
        lv = {None: "-", 4: ">3"}
        head = (f"MIL-F-8785C: {self.aircraft}, {self.condition} "
                f"({'closed' if self.closed_loop else 'open'} loop), Class {self.mil_class}, "
                f"Category {self.category}, "
                f"{'phase ' + self.phase if self.phase else 'phase not given'}")
        rows = [("requirement", "clause", "value", "Level", "Level-1 bound", "note")]
        for c in self.checks:
            val = "-" if c.value is None else f"{c.value:.4g} {c.units}".strip()
            level = lv.get(c.level, str(c.level)) if c.applies else "n/a"
            rows.append((c.id, c.clause, val, level, c.bound_text(1) if c.applies else "-",
                         (c.note[:60] + "...") if len(c.note) > 63 else c.note))
        w = [max(len(r[i]) for r in rows) for i in range(5)]
        lines = [head]
        for i, r in enumerate(rows):
            lines.append("  ".join(x.ljust(w[k]) for k, x in enumerate(r[:5])) + "  " + r[5])
            if i == 0:
                lines.append("  ".join("-" * x for x in w))
        overall = self.level
        text = {None: "- (nothing evaluated)", 4: "4 (worse than Level 3)"}.get(
            overall, f"{overall} (worst applicable)")
        missing = self.not_computed
        lines.append(f"Level of the condition: {text}"
                     + (f"; not computed: {', '.join(missing)}" if missing else ""))
        lines += [f"note: {n}" for n in self.notes]
        return "\n".join(lines)

    def _repr_html_(self) -> str:  # Jupyter's rich display (fcsdesign.display)
        return display.hq_evaluation_html(self)

    def plot(self, *args: Any, **kwargs: Any) -> Any:
        """This result's figure, drawn by the plotting layer (:func:`fcsdesign.plotters.plot`).

        Parameters
        ----------
        *args, **kwargs
            Passed to :func:`fcsdesign.plotting.results.plot_hq` (``chart="dutch_roll"``,
            ``"roll_spiral"`` or ``"short_period"``; default from the axis).

        Returns
        -------
        matplotlib.figure.Figure
            A headless figure (Jupyter shows it; :func:`fcsdesign.plotting.save_figure` saves
            it).
        """
        return plotters.plot(self, *args, **kwargs)


def evaluate_condition(aircraft: Any, condition: str | None = None, mil_class: str | None = None,
                       category: str | None = None, closed_loop: Any = None, *,
                       phase: str | None = None, speed_range: str | None = None,
                       envelope: dict[str, float] | None = None,
                       roll_input_max: float | None = None, equivalent: bool = False,
                       pitch_input: str | None = None) -> HQEvaluation:
    """Evaluate MIL-F-8785C at one condition of ``aircraft`` (an Aircraft or a data-file path).

    Every requirement of the catalogue (``docs/requirements``: short-period, phugoid, Dutch
    roll, roll and spiral modes, roll-rate oscillation, sideslip excursions, roll performance
    ...) is evaluated from the linear model, controls fixed; the Level of the condition is the
    worst applicable one (§1.5, §3.1.10).

    Parameters
    ----------
    aircraft : Aircraft or str or pathlib.Path
        The aircraft, or its data file.
    condition : str, optional
        Condition name (default: the first in the file).
    mil_class : {"I", "II-L", "II-C", "III", "IV"}, optional
        Airplane class (default: the file's).
    category : {"A", "B", "C"}, optional
        Flight-phase category (default: the file's).
    closed_loop : control.StateSpace or sequence of them, optional
        An augmented airplane (a named StateSpace whose airframe states keep their names), or
        one longitudinal and one lateral; the other axis is judged open loop. Closed-loop
        modes are named by continuity with the bare airframe's
        (:func:`fcsdesign.analysis.modes.modes` with ``open_loop``).
    phase : str, optional
        Flight-phase code (PA, CO ...; default: the condition's ``flight_phase``); it sets the
        Category (a different ``category`` is an error) and selects the phase-dependent rows
        (3.2.1.3, Table VI's CO/GA row). Without one, those rows are reported "phase not
        given".
    speed_range : str, optional
        Roll-performance speed range (Class III: L/M/H, Class IV: VL/L/M/H).
    envelope : dict of str to float, optional
        ``{V_min, V_max, Vo_min, Vo_max}`` equivalent airspeeds [m/s], from which the speed
        range of each Level is found (§3.3.4.1-2; the condition's EAS = V sqrt(rho/1.225));
        default: the condition's envelope.
    roll_input_max : float, optional
        Maximum roll-control deflection [rad] for the time-to-bank check (default: the file's
        aileron travel, ``controls.delta_a``, applied at its rate limit when one is given;
        without one that check is "not computable").
    equivalent : bool
        Judge the closed-loop axes on equivalent low-order matches (§3.1.12): pitch q over
        ``pitch_input`` at constant speed, lateral phi over the roll input; this also gives
        the equivalent time delays (Table XIV).
    pitch_input : str, optional
        The pitch input of the equivalent-system match (default: the first of delta_e_cmd,
        delta_e, q_cmd, theta_cmd ... found).

    Returns
    -------
    HQEvaluation
        One row per requirement with its value, unit, Level and clause; ``.level`` the worst.

    Raises
    ------
    RequirementError
        When a closed loop lacks the airframe states, an option cannot be honoured, or a
        numerical step fails; every error names the file and the condition.

    Examples
    --------
    >>> import fcsdesign
    >>> from fcsdesign.bundled import aircraft_file
    >>> ev = fcsdesign.evaluate_condition(aircraft_file())
    >>> ev.check("dutch_roll_damping").level  # zeta_d 0.035 < 0.08 (Table VI, Class III)
    3
    """

    if isinstance(aircraft, (str, bytes)) or hasattr(aircraft, "__fspath__"):
        aircraft = load_aircraft(aircraft)
    cond = aircraft.condition(condition)
    try:
        return _evaluate(aircraft, cond, mil_class, category, closed_loop, phase, speed_range,
                         envelope, roll_input_max, equivalent, pitch_input)
    except FcsError as exc:
        raise with_context(exc, cond.where, cond.path) from None
    except (ArithmeticError, np.linalg.LinAlgError, ValueError) as exc:
        raise RequirementError(f"{cond.where}: the flying-qualities evaluation failed "
                               f"numerically ({type(exc).__name__}: {exc})") from exc


def _phase_and_category(cond: Any, aircraft: Any, phase: str | None, category: str | None
                        ) -> tuple[str | None, str, str]:
    """(phase, category, note): an explicit phase sets the category; the file's phase yields
    to an explicit category of another Category (with a note)."""
    if phase is not None:
        phase = normalize_phase(phase)
        pcat = phase_category(phase)
        if category is not None and normalize_category(category) != pcat:
            raise RequirementError(f"flight phase {phase} with Category "
                                   f"{normalize_category(category)}; expected Category {pcat} "
                                   f"(phase {phase} is a Category {pcat} phase, §1.4)")
        return phase, pcat, f"flight phase {phase} (Category {pcat})"
    file_phase = cond.flight_phase
    if file_phase is not None:
        pcat = phase_category(file_phase)
        if category is None or normalize_category(category) == pcat:
            return file_phase, pcat, f"flight phase {file_phase} (Category {pcat}, from the file)"
        cat = normalize_category(category)
        return None, cat, (f"flight phase not given for Category {cat}: the file's phase "
                           f"{file_phase} is a Category {pcat} phase")
    cat = normalize_category(category or aircraft.category)
    return None, cat, (f"flight phase not given (Category {cat}"
                       f"{'' if category else ' from the file'}): the phase-dependent rows "
                       "(3.2.1.3 flight-path stability, Table VI for CO/GA) cannot be chosen")


def judged_as(aircraft: Any, cond: Any, mil_class: str | None = None,
              category: str | None = None, phase: str | None = None
              ) -> tuple[str, str, str | None]:
    """``(class, category, phase)`` the evaluation of ``cond`` judges (the rules of
    :func:`evaluate_condition`: an explicit phase sets the category, the file's phase yields to
    an explicit category of another Category)."""
    phase, cat, _ = _phase_and_category(cond, aircraft, phase, category)
    return normalize_class(mil_class or aircraft.mil_class), cat, phase


def reference_airframe(cond: Any, sys: Any) -> Any:
    """The bare airframe of ``cond`` in the airframe states of the closed loop ``sys`` (the
    reference its modes are named by continuity with), or None when the states differ."""
    axis = loop_axis(sys)
    return _reference(lateral if axis == "lateral" else longitudinal, cond, sys)


def _reference(build: Any, cond: Any, sys: Any) -> Any:
    """The bare airframe in the closed loop's airframe states (for naming modes by
    continuity), or None when the states differ."""
    st = set(airframe_index(sys))
    kw = {}
    if build.__name__ == "lateral":
        kw = {"sideslip": "beta" if "beta" in st else "v", "heading": "psi" in st}
    else:
        kw = {"altitude": "h" in st}
    try:
        return build(cond, **kw)
    except FcsError:
        return None


def _evaluate(aircraft, cond, mil_class, category, closed_loop, phase, speed_range, envelope,
              roll_input_max, equivalent, pitch_input) -> HQEvaluation:

    phase, cat, phase_note = _phase_and_category(cond, aircraft, phase, category)
    cls = normalize_class(mil_class or aircraft.mil_class)
    loops: Sequence[Any] = () if closed_loop is None else (
        closed_loop if isinstance(closed_loop, (list, tuple)) else (closed_loop,))
    cl = {loop_axis(s): s for s in loops}
    if equivalent and not cl:
        raise RequirementError("equivalent=True needs a closed loop (closed_loop=...)")
    acc = Measured(notes=["controls fixed only: the linear model has no feel-system or "
                      "free-control dynamics", phase_note])
    if envelope is None and cond.envelope is not None:
        envelope = cond.envelope.to_dict()
    if envelope is not None and cls in ("III", "IV") and speed_range is None:
        try:
            speed_range, rng_note = roll_speed_range(
                cls, cond.equivalent_airspeed, envelope["V_min"], envelope["V_max"],
                envelope["Vo_min"], envelope["Vo_max"])
        except KeyError as exc:
            raise RequirementError(f"envelope = {envelope!r}; expected keys V_min, V_max, "
                                   "Vo_min, Vo_max (equivalent airspeeds, m/s)") from exc
        acc.notes.append(f"roll-performance speed ranges by Level: {speed_range}"
                         + (f" ({rng_note})" if rng_note else ""))
    has_long, has_lat = cond.has("longitudinal"), cond.has("lateral")
    long_ol = longitudinal(cond) if has_long else None
    lat_ol = lateral(cond) if has_lat else None
    long_sys = cl.get("longitudinal", long_ol)
    lat_sys = cl.get("lateral", lat_ol)
    if "longitudinal" in cl:
        acc.notes.append("longitudinal: closed loop; n/alpha from the bare airframe")
    if "lateral" in cl:
        acc.notes.append("lateral-directional: closed loop")
    if long_sys is not None:
        ref = (_reference(longitudinal, cond, long_sys) if "longitudinal" in cl and has_long
               else None)
        measure_longitudinal(acc, long_sys, long_ol, cond.U0, cond.g,
                              equivalent and "longitudinal" in cl, pitch_input, ref)
    if lat_sys is not None:
        ref = _reference(lateral, cond, lat_sys) if "lateral" in cl and has_lat else None
        lat_eq = equivalent and "lateral" in cl
        dr = measure_lateral_modes(acc, lat_sys, cond.V, lat_eq, ref)
        rin = next((i for i in ROLL_INPUTS if i in labels(lat_sys, "input")), None)
        if lat_eq:
            measure_lateral_equivalent(acc, lat_sys, rin)
        if rin is not None:
            rmax, rrate = roll_input_max, None
            limit = aircraft.controls.get("delta_a")
            if rmax is None and limit is not None and rin in ("delta_a", "delta_a_cmd"):
                rmax, rrate = limit.symmetric_max, limit.rate_max
            elif rmax is None:
                acc.m["roll_performance_note"] = (
                    f"the roll input '{rin}' is not an aileron deflection: the aileron travel "
                    "does not bound it" if limit is not None else
                    "the data file gives no aileron travel (controls: {delta_a: {max_deg: ...}}"
                    ") and no roll_input_max was given")
            measure_roll_step(acc, lat_sys, rin, cond.V, dr, cls, cat, speed_range, rmax,
                               rrate)
        else:
            acc.m["roll_step_note"] = (f"no roll input among the inputs "
                                       f"{labels(lat_sys, 'input')} (expected one of "
                                       f"{', '.join(ROLL_INPUTS)})")
            acc.m["roll_performance_note"] = acc.m["roll_step_note"]
    acc.m["divergent_roots"] = tuple(acc.divergent)
    meas = HQMeasurements(**acc.m, longitudinal=long_sys is not None,
                          lateral=lat_sys is not None)
    checks = evaluate_measurements(meas, cls, cat, phase, speed_range)
    return HQEvaluation(aircraft.name, cond.name, cls, cat, phase, bool(cl), checks, meas,
                        tuple(acc.notes), tuple(acc.loes), acc.extras, tuple(sorted(cl)))


def hq_report(path: str, condition: str | None = None, mil_class: str | None = None,
              category: str | None = None, as_json: bool = False,
              phase: str | None = None) -> str:
    """What ``fcsdesign hq FILE [--condition] [--class] [--category] [--phase] [--json]``
    prints.

    Class, category and phase default from the file. JSON: :meth:`HQEvaluation.to_dict`
    (schema in docs/hq-json.md), indented, strict (no NaN).
    """
    import json

    ev = evaluate_condition(path, condition, mil_class, category, phase=phase)
    return json.dumps(ev.to_dict(), indent=2, allow_nan=False) if as_json else str(ev)
