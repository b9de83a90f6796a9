"""MIL-F-8785C requirements (data in ``data/mil_f_8785c.yaml``), one evaluator per requirement.

Every evaluator takes plain numbers (SI, rad/s, s; n/alpha in g/rad) with the airplane Class
(I, II-L, II-C, III, IV), the Flight Phase Category (A, B, C) and, where a table needs it, the
flight phase code (CO, PA, ...), and returns a :class:`~fcsdesign.requirements.core.LevelResult`.
:func:`evaluate_measurements` applies them all to a :class:`HQMeasurements`.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace
from functools import cache
from importlib import resources
from typing import Any

import numpy as np

from fcsdesign.errors import RequirementError
from fcsdesign.files import load_yaml
from fcsdesign.requirements.core import Interval, IntervalArray, LevelResult

CLASSES = ("I", "II-L", "II-C", "III", "IV")
CATEGORIES = ("A", "B", "C")
LN2 = math.log(2.0)


@cache
def load_data(name: str = "mil_f_8785c.yaml") -> dict[str, Any]:
    """The requirement data shipped with the package (parsed YAML)."""
    text = resources.files("fcsdesign.requirements").joinpath("data", name).read_text("utf-8")
    return load_yaml(text)


def _req(key: str) -> dict[str, Any]:
    return load_data()["requirements"][key]


@cache
def normalize_class(mil_class: str) -> str:
    """'III', 'II-L', 'II-C', ... (also accepts 'IIL', 'II L', 'ii-c', 1-4)."""
    s = str(mil_class).strip().upper().replace(" ", "-").replace("_", "-")
    s = {"1": "I", "2": "II", "3": "III", "4": "IV", "IIL": "II-L", "IIC": "II-C"}.get(s, s)
    if s == "II":
        raise RequirementError(
            "airplane class = 'II'; expected 'II-L' (land-based) or 'II-C' (carrier-based): "
            "MIL-F-8785C Tables VI, VII, IXa and Fig. 3 differ between them (§1.3.1)")
    if s not in CLASSES:
        raise RequirementError(f"airplane class = {mil_class!r}; expected one of {CLASSES}")
    return s


@cache
def normalize_category(category: str) -> str:
    s = str(category).strip().upper()
    if s not in CATEGORIES:
        raise RequirementError(f"flight phase category = {category!r}; expected one of A, B, C")
    return s


def phase_category(phase: str) -> str:
    """The Category (A, B, C) of a §1.4 flight-phase code (CO, CR, PA, ...)."""
    code = normalize_phase(phase)
    return next(cat for cat, codes in load_data()["meta"]["phases"].items() if code in codes)


def normalize_phase(phase: str) -> str:
    """A §1.4 flight-phase code in capitals (CO, GA, ..., CR, ..., PA, L)."""
    s = str(phase).strip().upper()
    codes = [c for cs in load_data()["meta"]["phases"].values() for c in cs]
    if s not in codes:
        raise RequirementError(f"flight phase = {phase!r}; expected one of {', '.join(codes)} "
                               "(MIL-F-8785C §1.4)")
    return s


def _levels(cell: dict[str, Any], lo_key: str = "min", hi_key: str = "max") -> dict[int, Interval]:
    # the cells are parts of the cached data (load_data), so their identity is a stable key
    key = (id(cell), lo_key, hi_key)
    hit = _LEVELS.get(key)
    if hit is not None and hit[0] is cell:
        return dict(hit[1])
    out = _levels_of(cell, lo_key, hi_key)
    _LEVELS[key] = (cell, out)
    return dict(out)


_LEVELS: dict[tuple[int, str, str], tuple[dict[str, Any], dict[int, Interval]]] = {}


def _levels_of(cell: dict[str, Any], lo_key: str, hi_key: str) -> dict[int, Interval]:
    out = {}
    for lv in (1, 2, 3):
        c = cell.get(f"level_{lv}") or {}
        strict = bool(c.get("strict", False))
        out[lv] = Interval(lo=c.get(lo_key), hi=c.get(hi_key),
                           lo_strict=strict and c.get(lo_key) is not None,
                           hi_strict=strict and c.get(hi_key) is not None)
    return out


def _class_cell(table: dict[str, Any], mil_class: str) -> dict[str, Any] | None:
    """Pick the entry of ``table`` whose key ('all' or 'I, II-C, IV') contains the class."""
    for key, cell in table.items():
        members = [k.strip() for k in str(key).split(",")]
        if key == "all" or mil_class in members:
            return cell
    return None


# --- longitudinal -------------------------------------------------------------------------

def check_short_period_damping(zeta: float, category: str) -> LevelResult:
    """Short-period damping ratio, Table IV (§3.2.2.1.2)."""
    r = _req("short_period_damping")
    b = _levels(r[normalize_category(category)])
    return LevelResult.evaluate("short_period_damping", r["clause"], r["source"], "short_period",
                                zeta, "", b, confidence=r["confidence"])


def check_cap(omega_n: float, n_alpha: float, category: str) -> LevelResult:
    """Control anticipation parameter CAP = omega_sp^2/(n/alpha), Figs 1-3 (§3.2.2.1.1)."""
    r = _req("short_period_cap")
    b = _levels(r[normalize_category(category)])
    if not n_alpha or n_alpha <= 0 or not math.isfinite(n_alpha):
        return LevelResult.not_computable("short_period_cap", r["clause"], r["source"],
                                          "short_period", "1/(s^2 g)",
                                          f"n/alpha = {n_alpha!r} g/rad; expected > 0", b)
    cap = omega_n**2 / n_alpha
    return LevelResult.evaluate("short_period_cap", r["clause"], r["source"], "short_period", cap,
                                "1/(s^2 g)", b, confidence=r["confidence"],
                                inputs={"omega_n": omega_n, "n_alpha": n_alpha})


def check_short_period_frequency(omega_n: float, category: str, mil_class: str) -> LevelResult:
    """Short-period frequency floors of Figs 1 and 3 (§3.2.2.1.1); Fig. 2 (Cat B) has none."""
    r = _req("short_period_frequency")
    cat, cls = normalize_category(category), normalize_class(mil_class)
    table = r[cat]
    if table is None:
        return LevelResult.not_applicable("short_period_frequency", r["clause"], r["source"],
                                          "short_period", "rad/s",
                                          f"Figure 2 (Category {cat}) has no omega_n floor",
                                          value=omega_n)
    cell = _class_cell(table, cls)
    return LevelResult.evaluate("short_period_frequency", r["clause"], r["source"],
                                "short_period", omega_n, "rad/s", _levels(cell),
                                confidence=r["confidence"])


def check_n_alpha(n_alpha: float, category: str, mil_class: str) -> LevelResult:
    """Minimum n/alpha of Figure 3 (Category C, §3.2.2.1.1)."""
    r = _req("short_period_n_alpha")
    cat, cls = normalize_category(category), normalize_class(mil_class)
    if r[cat] is None:
        return LevelResult.not_applicable("short_period_n_alpha", r["clause"], r["source"],
                                          "short_period", "g/rad",
                                          f"no n/alpha limit for Category {cat} (Fig. 3 only)",
                                          value=n_alpha)
    cell = _class_cell(r[cat], cls)
    return LevelResult.evaluate("short_period_n_alpha", r["clause"], r["source"], "short_period",
                                n_alpha, "g/rad", _levels(cell), confidence=r["confidence"])


def check_phugoid(zeta: float | None, omega_n: float | None,
                  t_double: float | None = None) -> LevelResult:
    """Phugoid, §3.2.1.2: zeta >= 0.04 (L1), >= 0 (L2), time to double >= 55 s (L3).

    The Level-3 time to double T2 = ln2/(-zeta omega_n) >= 55 s is written as a damping bound,
    zeta >= -ln2/(55 omega_n), so one value (zeta) is judged. An aperiodic (real-root) phugoid
    with a divergent root is judged on ``t_double`` alone (Level 3 or 4).
    """
    r = _req("phugoid")
    t3 = r["level_3"]["t_double_min_s"]
    if zeta is None or omega_n is None:
        if t_double is None:
            return LevelResult.not_computable("phugoid", r["clause"], r["source"], "phugoid", "",
                                              "no phugoid mode identified")
        b = {1: Interval(lo=math.inf), 2: Interval(lo=math.inf), 3: Interval(lo=t3)}
        return LevelResult.evaluate("phugoid", r["clause"], r["source"], "phugoid", t_double, "s",
                                    b, note="aperiodic divergent phugoid: judged on time to double")
    z3 = -LN2 / (t3 * omega_n)
    b = {1: Interval(lo=r["level_1"]["zeta_min"]), 2: Interval(lo=r["level_2"]["zeta_min"]),
         3: Interval(lo=z3, info={"t_double_min_s": t3})}
    return LevelResult.evaluate("phugoid", r["clause"], r["source"], "phugoid", zeta, "", b,
                                inputs={"omega_n": omega_n})


def check_speed_stability(t_double: float | None) -> LevelResult:
    """Speed stability, §3.2.1.1: no aperiodic airspeed divergence (L1, L2); T2 >= 6 s (L3).

    ``t_double`` is the time to double of an aperiodic divergent longitudinal root, None if
    there is none.
    """
    r = _req("speed_stability")
    t3 = r["level_3_t_double_min_s"]
    b = {1: Interval(lo=math.inf, info={"aperiodic_divergence": "none allowed"}),
         2: Interval(lo=math.inf, info={"aperiodic_divergence": "none allowed"}),
         3: Interval(lo=t3)}
    if t_double is None:
        return LevelResult.fixed("speed_stability", r["clause"], r["source"], "phugoid", 1, "s",
                                 b, "no aperiodic divergence (controls fixed)")
    return LevelResult.evaluate("speed_stability", r["clause"], r["source"], "phugoid", t_double,
                                "s", b, note="aperiodic divergence: time to double")


def check_flight_path_stability(dgamma_dV_deg_per_kt: float | None, phase: str | None,
                                category: str | None = None) -> LevelResult:
    """Flight-path stability dgamma/dV at Vo_min (deg/kt), §3.2.1.3; landing approach (PA) only.

    Without a phase: not computable in Category C (the phase may be PA), does not apply in
    Categories A and B (PA is a Category C phase).
    """
    r = _req("flight_path_stability")
    b = _levels(r, hi_key="max")
    if phase is None and category is not None and normalize_category(category) == "C":
        return LevelResult.not_computable(
            "flight_path_stability", r["clause"], r["source"], None, "deg/kt",
            "phase not given: applies to the landing approach (PA), a Category C phase; give "
            "the flight phase (flight_phase in the data file, --phase on the command line)", b)
    if phase is None or phase.upper() not in r["applies_to_phases"]:
        why = ("applies to the landing approach (PA) only; flight phase "
               + (f"is {phase}" if phase else "not given")
               + (f" and Category {normalize_category(category)} has no PA phase"
                  if phase is None and category is not None else ""))
        return LevelResult.not_applicable("flight_path_stability", r["clause"], r["source"], None,
                                          "deg/kt", why, b, value=dgamma_dV_deg_per_kt)
    if dgamma_dV_deg_per_kt is None:
        return LevelResult.not_computable("flight_path_stability", r["clause"], r["source"], None,
                                          "deg/kt", "no throttle-fixed speed response", b)
    return LevelResult.evaluate("flight_path_stability", r["clause"], r["source"], None,
                                dgamma_dV_deg_per_kt, "deg/kt", b,
                                note="throttle fixed, speed changed with pitch control")


def check_time_delay(tau_e: float, axis: str = "pitch") -> LevelResult:
    """Equivalent time delay of an equivalent-system match, Table XIV (§3.5.3)."""
    r = _req("equivalent_time_delay")
    return LevelResult.evaluate(f"equivalent_time_delay_{axis}", r["clause"], r["source"],
                                "short_period" if axis == "pitch" else "roll", tau_e, "s",
                                _levels(r))


# --- lateral-directional ------------------------------------------------------------------

def table_vi_row(level: int, mil_class: str, category: str,
                 phase: str | None = None) -> dict[str, Any]:
    """The Table VI row (§3.3.1.1) of a Level, Class, Category (and flight phase): a dict
    with ``zeta_min``, ``zeta_wn_min`` (rad/s, None where the table gives none) and
    ``wn_min`` (rad/s)."""
    r = _req("dutch_roll")
    cat, cls = normalize_category(category), normalize_class(mil_class)
    ph = phase.upper() if phase else None
    for cand in r["rows"]:
        if cand["level"] != level or cand["category"] not in ("all", cat):
            continue
        if cand["classes"] != "all" and cls not in cand["classes"]:
            continue
        if "phases" in cand and ph not in cand["phases"]:
            continue
        return cand
    raise RequirementError(f"Table VI has no row for Level {level!r}, Category {cat}, "
                           f"Class {cls}; expected Level 1, 2 or 3")


def _dutch_roll_zeta_required(omega_n: Any, x: Any, row: dict[str, Any], slope: float,
                              threshold: float, cap: float | None) -> tuple[Any, Any, Any]:
    """(zeta_req, phi/beta increment, capped) of one Table VI row: elementwise on arrays (NaN
    or None ``x``: |phi/beta| unknown, no increment), Python scalars for scalars; the rule of
    :func:`dutch_roll_bounds`."""
    zw = row["zeta_wn_min"] or 0.0
    w = np.asarray(omega_n, float)
    xa = np.asarray(np.nan if x is None else x, float)
    with np.errstate(invalid="ignore", divide="ignore"):
        delta = slope * np.where(xa > threshold, xa - threshold, 0.0)
        zeta_req = np.maximum(row["zeta_min"], np.where(w > 0, (zw + delta) / w, np.inf))
    capped = zeta_req > cap if cap is not None else np.zeros(zeta_req.shape, bool)
    if cap is not None:
        zeta_req = np.minimum(zeta_req, cap)
    if zeta_req.ndim == 0:
        return float(zeta_req), float(delta), bool(capped)
    return zeta_req, delta, capped


def dutch_roll_bounds(omega_n: float, phi_beta: float | None, category: str, mil_class: str,
                      phase: str | None = None) -> tuple[dict[int, Interval], dict[int, Interval]]:
    """Per-Level (damping, frequency) bounds of Table VI at this Dutch-roll frequency.

    Damping: zeta_req(L) = max(zeta_min(L), zw_min_eff(L)/omega_n) (footnote *: the larger zeta
    governs) with zw_min_eff(L) = zw_min(L) + slope(L) max(0, omega_n^2 |phi/beta| - 20) (the
    |phi/beta| increment; at Level 3, base 0 - an interpretation), capped at 0.7 for Class III.
    """
    r = _req("dutch_roll")
    cat, cls = normalize_category(category), normalize_class(mil_class)
    ph = phase.upper() if phase else None
    inc = r["phi_beta_increment"]
    x = omega_n**2 * phi_beta if phi_beta is not None else None
    cap = r["class_III_zeta_cap"] if cls == "III" else None
    damping: dict[int, Interval] = {}
    freq: dict[int, Interval] = {}
    for lv in (1, 2, 3):
        row = table_vi_row(lv, cls, cat, ph)
        zeta_req, delta, capped = _dutch_roll_zeta_required(
            omega_n, x, row, inc["slope"][f"level_{lv}"], inc["threshold"], cap)
        zw_eff = (row["zeta_wn_min"] or 0.0) + delta if (
            row["zeta_wn_min"] is not None or delta > 0) else None
        damping[lv] = Interval(lo=zeta_req, info={
            "zeta_min": row["zeta_min"], "zeta_wn_min": zw_eff, "phi_beta_increment": delta,
            "class_III_cap_applied": capped})
        freq[lv] = Interval(lo=row["wn_min"])
    return damping, freq


def dutch_roll_bound_arrays(omega_n: np.ndarray, phi_beta: np.ndarray, category: str,
                            mil_class: str, phase: str | None = None
                            ) -> tuple[dict[int, IntervalArray], dict[int, IntervalArray]]:
    """:func:`dutch_roll_bounds` at N points (``phi_beta`` NaN where unknown): the same
    Table VI rows and rule (:func:`_dutch_roll_zeta_required`) on arrays."""
    r = _req("dutch_roll")
    cat, cls = normalize_category(category), normalize_class(mil_class)
    ph = phase.upper() if phase else None
    inc = r["phi_beta_increment"]
    omega_n = np.asarray(omega_n, float)
    x = omega_n**2 * np.asarray(phi_beta, float)
    cap = r["class_III_zeta_cap"] if cls == "III" else None
    damping, freq = {}, {}
    for lv in (1, 2, 3):
        row = table_vi_row(lv, cls, cat, ph)
        zeta_req, _, _ = _dutch_roll_zeta_required(omega_n, x, row, inc["slope"][f"level_{lv}"],
                                                   inc["threshold"], cap)
        damping[lv] = IntervalArray(lo=zeta_req)
        freq[lv] = IntervalArray(lo=np.full(omega_n.shape, float(row["wn_min"])))
    return damping, freq


def check_dutch_roll(zeta: float, omega_n: float, phi_beta: float | None, category: str,
                     mil_class: str, phase: str | None = None) -> tuple[LevelResult, LevelResult]:
    """Dutch roll damping and frequency, Table VI (§3.3.1.1); ``phi_beta`` = |phi/beta|_d."""
    r = _req("dutch_roll")
    damping, freq = dutch_roll_bounds(omega_n, phi_beta, category, mil_class, phase)
    x = omega_n**2 * phi_beta if phi_beta is not None else None
    inputs = {"omega_n": omega_n, "zeta_omega_n": zeta * omega_n, "phi_beta": phi_beta,
              "omega_n2_phi_beta": x}
    note = "" if phi_beta is not None else "|phi/beta| unknown: increment not applied"
    if x is not None and x > r["phi_beta_increment"]["threshold"]:
        note = r["phi_beta_increment"]["level_3_note"]
    co_ga = [row for row in r["rows"] if "phases" in row]
    if phase is None and any(row["category"] == normalize_category(category) and
                             normalize_class(mil_class) in row["classes"] for row in co_ga):
        note = ((note + "; ") if note else "") + (
            "phase not given: the Level-1 row for phases CO and GA (zeta_d >= 0.4) is not "
            "applied")
    d = LevelResult.evaluate("dutch_roll_damping", r["clause"], r["source"], "dutch_roll", zeta,
                             "", damping, note=note, inputs=inputs)
    fnote = ("Class III may be excused the omega_n minimum with approval (footnote **)"
             if normalize_class(mil_class) == "III" else "")
    f = LevelResult.evaluate("dutch_roll_frequency", r["clause"], r["source"], "dutch_roll",
                             omega_n, "rad/s", freq, note=fnote)
    return d, f


def check_roll_mode(tau_r: float, category: str, mil_class: str) -> LevelResult:
    """Roll-mode time constant, Table VII (§3.3.1.2)."""
    r = _req("roll_mode")
    cell = _class_cell(r[normalize_category(category)], normalize_class(mil_class))
    return LevelResult.evaluate("roll_mode", r["clause"], r["source"], "roll", tau_r, "s",
                                _levels(cell))


def check_roll_divergence(t_double: float, category: str, mil_class: str) -> LevelResult:
    """A divergent roll root (λ > 0, no time constant): worse than Level 3 of Table VII."""
    r = _req("roll_mode")
    cell = _class_cell(r[normalize_category(category)], normalize_class(mil_class))
    return LevelResult.fixed("roll_mode", r["clause"], r["source"], "roll", 4, "s",
                             _levels(cell), f"divergent roll mode (time to double "
                             f"{t_double:.3g} s): Table VII allows none",
                             inputs={"t_double": t_double})


def check_divergence(roots: tuple[tuple[str, complex], ...]) -> LevelResult:
    """Divergent roots of modes no other requirement judges (interpretation of §1.5).

    ``roots``: (mode name, eigenvalue) of each such root. None: does not apply. Any: worse
    than Level 3, the value being the shortest time to double.
    """
    r = _req("divergence")
    b = {lv: Interval(lo=math.inf, info={"divergence": "none allowed"}) for lv in (1, 2, 3)}
    if not roots:
        return LevelResult.not_applicable("divergence", r["clause"], r["source"], None, "s",
                                          "no divergent root outside the modes judged by the "
                                          "other requirements", b, confidence=r["confidence"])
    t2 = min(LN2 / z.real for _, z in roots)
    listed = ", ".join(f"{z.real:.4g}{f' ± {abs(z.imag):.4g}i' if abs(z.imag) > 1e-9 else ''}"
                       f" ({name})" for name, z in roots)
    return LevelResult.fixed("divergence", r["clause"], r["source"], None, 4, "s", b,
                             f"divergent root(s) {listed} 1/s, time to double {t2:.3g} s: "
                             + r["note"], value=t2, confidence=r["confidence"],
                             inputs={"roots": listed})


def spiral_bounds(category: str) -> dict[int, Interval]:
    """Per-Level bounds on the spiral's time to double [s], Table VIII (§3.3.1.3)."""
    return _levels(_req("spiral")[normalize_category(category)])


def check_spiral(t_double: float | None, category: str, t_half: float | None = None) -> LevelResult:
    """Spiral stability, Table VIII (§3.3.1.3): time to double > table value; stable passes.

    ``t_double`` None means the spiral is stable (or neutral): Level 1.
    """
    r = _req("spiral")
    b = spiral_bounds(category)
    if t_double is None:
        why = f"stable spiral (time to half {t_half:.3g} s)" if t_half else "stable spiral"
        return LevelResult.fixed("spiral", r["clause"], r["source"], "spiral", 1, "s", b, why,
                                 inputs={"t_half": t_half})
    return LevelResult.evaluate("spiral", r["clause"], r["source"], "spiral", t_double, "s", b,
                                note="unstable spiral: time to double")


def check_roll_spiral(zeta_omega_n: float | None, coupled: bool, category: str,
                      phase: str | None = None) -> LevelResult:
    """Coupled roll-spiral oscillation, §3.3.1.4: zeta*omega_n >= 0.5/0.3/0.15 rad/s (Cat B, C)."""
    r = _req("roll_spiral_coupling")
    cat = normalize_category(category)
    b = _levels(r)
    if not coupled:
        return LevelResult.not_applicable("roll_spiral_coupling", r["clause"], r["source"],
                                          "roll_spiral", "rad/s",
                                          "roll and spiral modes are not coupled", b)
    if zeta_omega_n is None:
        return LevelResult.not_computable("roll_spiral_coupling", r["clause"], r["source"],
                                          "roll_spiral", "rad/s", "no roll-spiral pair", b)
    if cat not in r["allowed_categories"] or (phase and phase.upper() in r["prohibited_phases"]):
        return LevelResult.fixed("roll_spiral_coupling", r["clause"], r["source"], "roll_spiral",
                                 4, "rad/s", b,
                                 "coupled roll-spiral not permitted: " + r["cat_A_note"],
                                 value=zeta_omega_n)
    return LevelResult.evaluate("roll_spiral_coupling", r["clause"], r["source"], "roll_spiral",
                                zeta_omega_n, "rad/s", b)


def check_roll_rate_oscillation(ratio: float, category: str,
                                bank_reversal: bool = False) -> LevelResult:
    """Roll-rate oscillation p_min/p_peak after a step roll command, §3.3.2.2.

    ``bank_reversal``: the bank angle moved against the command, which no Level allows.
    """
    r = _req("roll_rate_oscillation")
    if bank_reversal:
        return LevelResult.fixed("roll_rate_oscillation", r["clause"], r["source"], "dutch_roll",
                                 4, "", _levels(r[normalize_category(category)]),
                                 "bank angle changed against the command (not allowed at any "
                                 "Level)", value=ratio)
    return LevelResult.evaluate("roll_rate_oscillation", r["clause"], r["source"], "dutch_roll",
                                ratio, "", _levels(r[normalize_category(category)]),
                                note=r["note"])


def check_sideslip_excursion(dbeta_over_k_deg: float, sense: str, category: str) -> LevelResult:
    """Sideslip excursion delta-beta/k (deg) in a step roll, §3.3.2.4 (adverse or proverse)."""
    r = _req("sideslip_excursion")
    if sense not in ("adverse", "proverse"):
        raise RequirementError(f"sideslip sense = {sense!r}; expected 'adverse' or 'proverse'")
    b = _levels(r[sense][normalize_category(category)])
    return LevelResult.evaluate(f"sideslip_{sense}", r["clause"], r["source"], "dutch_roll",
                                dbeta_over_k_deg, "deg", b, note=r["note"])


def roll_performance_cells(mil_class: str, category: str,
                           speed_range: str | None = None) -> dict[str, dict[str, float]]:
    """Table IX cells {speed range: {bank_deg, level_1, level_2, level_3}} of class/category."""
    r = _req("roll_performance")
    cls, cat = normalize_class(mil_class), normalize_category(category)
    cell = r[cls][cat]
    if "bank_deg" in cell:
        return {"all": cell}
    if speed_range is not None:
        if speed_range not in cell:
            raise RequirementError(f"speed range = {speed_range!r}; expected one of {list(cell)}")
        return {speed_range: cell[speed_range]}
    return dict(cell)


KT = 1852.0 / 3600.0  # m/s per knot


def roll_speed_range(mil_class: str, V: float, V_min: float, V_max: float, Vo_min: float,
                     Vo_max: float) -> tuple[dict[int, str], str]:
    """Roll-performance speed range per Level (§3.3.4.1 Class IV, §3.3.4.2 Class III).

    Speeds are equivalent airspeeds in m/s. Level 1 uses the Operational envelope (Vo_min,
    Vo_max), Levels 2 and 3 the Service envelope (V_min, V_max). Returns ({level: range},
    note). The printed Class IV Level 1 ranges leave a gap 1.4 V_min <= V < 1.4 Vo_min (L
    ends at 1.4 V_min, M starts at 1.4 Vo_min, probably a typo): such a speed is put in M and
    the note says so; a speed outside an envelope is put in the nearest range, with a note.
    """
    cls = normalize_class(mil_class)
    if not (0 < V_min <= Vo_min < Vo_max <= V_max):
        raise RequirementError(
            f"speeds V_min={V_min}, Vo_min={Vo_min}, Vo_max={Vo_max}, V_max={V_max} m/s; "
            "expected 0 < V_min <= Vo_min < Vo_max <= V_max")
    notes = []
    if cls == "III":
        l1 = [("L", Vo_min), ("M", max(1.8 * V_min, Vo_min)), ("H", min(0.7 * V_max, Vo_max))]
        l23 = [("L", V_min), ("M", 1.8 * V_min), ("H", 0.7 * V_max)]
        top1, top23 = Vo_max, V_max
    elif cls == "IV":
        k20 = 20.0 * KT
        l1 = [("VL", Vo_min), ("L", max(V_min + k20, Vo_min)), ("M", 1.4 * Vo_min),
              ("H", min(0.7 * V_max, Vo_max))]
        l23 = [("VL", V_min), ("L", V_min + k20), ("M", 1.4 * V_min), ("H", 0.7 * V_max)]
        top1, top23 = Vo_max, V_max
        if 1.4 * V_min <= V < 1.4 * Vo_min:
            notes.append("speed in the printed gap 1.4 V_min <= V < 1.4 Vo_min of 3.3.4.1 "
                         "(Level 1): range M assumed")
    else:
        raise RequirementError(f"airplane class = {cls!r}; speed ranges exist for III and IV only")
    out = {}
    for lv, table, top in ((1, l1, top1), (2, l23, top23), (3, l23, top23)):
        name = table[0][0]
        for rng, start in table:
            if V >= start:
                name = rng
        if V < table[0][1] or V > top:
            notes.append(f"V outside the {'Operational' if lv == 1 else 'Service'} envelope "
                         f"(Level {lv}): nearest range {name} used")
        out[lv] = name
    if cls == "IV" and out[1] == "L" and V >= 1.4 * V_min:
        out[1] = "M"
    return out, "; ".join(dict.fromkeys(notes))


def check_roll_performance(time_s: dict[float, float | None], mil_class: str, category: str,
                           speed_range: str | dict[int, str] | None = None) -> LevelResult:
    """Time to bank, Tables IXa/IXb/IXf (§3.3.4).

    ``time_s`` maps a bank-angle change (deg) to the time the airplane takes to reach it (s),
    None if never reached. ``speed_range`` (Classes III, IV): one range for all Levels, or
    {level: range} from :func:`roll_speed_range`. Without a speed range the strictest range's
    times are used (conservative) and the note says so.
    """
    r = _req("roll_performance")
    if isinstance(speed_range, dict):
        per_level = {lv: roll_performance_cells(mil_class, category, speed_range[lv])
                     for lv in (1, 2, 3)}
        if len({next(iter(c)) for c in per_level.values()}) > 1:
            return _roll_performance_by_level(time_s, per_level, r)
        speed_range = speed_range[1]
    cells = roll_performance_cells(mil_class, category, speed_range)
    note = ""
    if len(cells) > 1:
        key = min(cells, key=lambda k: cells[k]["level_1"] / cells[k]["bank_deg"])
        note = (f"speed range not given: assumed {key} (strictest of {', '.join(cells)})")
    else:
        key = next(iter(cells))
    cell = cells[key]
    bank = float(cell["bank_deg"])
    b = {lv: Interval(hi=cell[f"level_{lv}"], info={"bank_deg": bank}) for lv in (1, 2, 3)}
    t = time_s.get(bank)
    if t is None:
        if bank in time_s:
            return LevelResult.fixed("roll_performance", r["clause"], r["source"], None, 4, "s", b,
                                     f"bank change of {bank:g} deg never reached", value=None,
                                     inputs={"bank_deg": bank, "speed_range": key})
        return LevelResult.not_computable("roll_performance", r["clause"], r["source"], None, "s",
                                          f"no simulated time to {bank:g} deg of bank", b)
    return LevelResult.evaluate("roll_performance", r["clause"], r["source"], None, t, "s", b,
                                note=note, inputs={"bank_deg": bank, "speed_range": key})


def _roll_performance_by_level(time_s: dict[float, float | None],
                               per_level: dict[int, dict[str, dict[str, float]]],
                               r: dict[str, Any]) -> LevelResult:
    """Roll performance when the speed range (hence bank and time) differs between Levels."""
    b = {}
    level = 4
    for lv in (3, 2, 1):
        rng, cell = next(iter(per_level[lv].items()))
        bank = float(cell["bank_deg"])
        b[lv] = Interval(hi=cell[f"level_{lv}"], info={"bank_deg": bank, "speed_range": rng})
        t = time_s.get(bank)
        if bank not in time_s:
            return LevelResult.not_computable("roll_performance", r["clause"], r["source"], None,
                                              "s", f"no simulated time to {bank:g} deg of bank",
                                              b)
        if t is not None and b[lv].check(t)[0]:
            level = lv
    b = dict(sorted(b.items()))
    rng1, c1 = next(iter(per_level[1].items()))
    t1 = time_s.get(float(c1["bank_deg"]))
    return LevelResult.fixed("roll_performance", r["clause"], r["source"], None, level, "s", b,
                             "speed range differs between Levels: each Level judged on its own "
                             "bank change; value is the time to the Level-1 bank change",
                             value=t1, inputs={"speed_range_level_1": rng1})


# --- all together -------------------------------------------------------------------------

@dataclass(frozen=True)
class HQMeasurements:
    """Measured quantities of one flight condition (SI, rad/s, s; n/alpha in g/rad).

    Leave a field None when it was not measured: its requirement is reported "not computable".
    ``spiral_t_double`` None with ``spiral_stable`` True means a stable spiral.
    """

    sp_zeta: float | None = None
    sp_omega_n: float | None = None
    n_alpha: float | None = None
    ph_zeta: float | None = None
    ph_omega_n: float | None = None
    ph_t_double: float | None = None
    speed_t_double: float | None = None
    speed_stable: bool = True
    dgamma_dV_deg_per_kt: float | None = None
    tau_e: float | None = None
    tau_e_roll: float | None = None
    dr_zeta: float | None = None
    dr_omega_n: float | None = None
    dr_phi_beta: float | None = None
    roll_tau: float | None = None
    spiral_t_double: float | None = None
    spiral_t_half: float | None = None
    spiral_stable: bool | None = None
    roll_spiral_coupled: bool = False
    roll_spiral_zeta_omega_n: float | None = None
    roll_rate_ratio: float | None = None
    roll_reversal: bool = False
    sideslip_adverse_deg: float | None = None
    sideslip_proverse_deg: float | None = None
    bank_times_s: dict[float, float | None] | None = None
    longitudinal: bool = True  # False: no longitudinal data (its requirements not computed)
    lateral: bool = True  # False: no lateral-directional data
    sp_t_double: float | None = None  # short period split into real roots, one divergent
    sp_roots: tuple[float, ...] = ()
    n_alpha_note: str | None = None  # why n/alpha is undefined
    phugoid_note: str | None = None  # why the phugoid requirement does not apply
    roll_t_double: float | None = None  # a divergent (real, positive) roll root
    roll_step_note: str | None = None  # why the roll step was not simulated
    roll_performance_note: str | None = None  # why 3.3.4 is not computed
    divergent_roots: tuple[tuple[str, complex], ...] = ()  # of modes no requirement judges


def _missing(id_: str, key: str, mode: str | None, units: str, why: str) -> LevelResult:
    r = _req(key)
    return LevelResult.not_computable(id_, r["clause"], r["source"], mode, units, why)


def evaluate_measurements(m: HQMeasurements, mil_class: str, category: str,
                          phase: str | None = None,
                          speed_range: str | dict[int, str] | None = None,
                          axes: tuple[str, ...] = ("longitudinal", "lateral")
                          ) -> tuple[LevelResult, ...]:
    """All MIL-F-8785C requirements on measured numbers, in a fixed order; ``axes`` limits
    them to the requirements of those axes (and the divergence row, always last)."""
    cls, cat = normalize_class(mil_class), normalize_category(category)
    out: list[LevelResult] = []
    if "longitudinal" in axes:
        out = _longitudinal_checks(m, cls, cat, phase)
        if not m.longitudinal:
            out = [_not_measured(c, "no longitudinal data in the file") for c in out]
    lat: list[LevelResult] = []
    if "lateral" in axes:
        lat = _lateral_checks(m, cls, cat, phase, speed_range)
        if not m.lateral:
            lat = [_not_measured(c, "no lateral-directional data in the file") for c in lat]
    return (*out, *lat, check_divergence(m.divergent_roots))


def _not_measured(c: LevelResult, why: str) -> LevelResult:
    """``c`` as not computable (an axis without data), unless it does not apply anyway."""
    if not c.applies:
        return c
    return LevelResult.not_computable(c.id, c.clause, c.source, c.mode, c.units, why, c.bounds,
                                      c.confidence)


def _short_period_divergent(m: HQMeasurements, cat: str, cls: str) -> list[LevelResult]:
    """Short period split into real roots with one divergent (λ1 λ2 < 0: negative pitch
    stiffness, a statically unstable airframe): no Level of Table IV or Figs 1-3 is met."""
    roots = ", ".join(f"{x:.4g}" for x in m.sp_roots)
    why = (f"statically unstable: the short period split into real roots {roots} 1/s, one "
           f"divergent (time to double {m.sp_t_double:.3g} s)")
    out = []
    for chk in (check_short_period_damping(0.0, cat), check_cap(1.0, 1.0, cat),
                check_short_period_frequency(1.0, cat, cls)):
        if not chk.applies:
            out.append(replace(chk, value=None))
            continue
        out.append(LevelResult.fixed(chk.id, chk.clause, chk.source, "short_period", 4,
                                     chk.units, chk.bounds, why + ": worse than Level 3",
                                     confidence=chk.confidence,
                                     inputs={"t_double": m.sp_t_double, "roots": roots}))
    return out


def _longitudinal_checks(m: HQMeasurements, cls: str, cat: str,
                         phase: str | None) -> list[LevelResult]:
    out: list[LevelResult] = []
    out.append(check_speed_stability(m.speed_t_double if not m.speed_stable else None))
    if m.ph_zeta is None and m.ph_t_double is None:
        if m.phugoid_note:
            r = _req("phugoid")
            out.append(LevelResult.not_applicable("phugoid", r["clause"], r["source"], "phugoid",
                                                  "", m.phugoid_note))
        else:
            out.append(_missing("phugoid", "phugoid", "phugoid", "",
                                "no phugoid mode identified"))
    else:
        out.append(check_phugoid(m.ph_zeta, m.ph_omega_n, m.ph_t_double))
    out.append(check_flight_path_stability(m.dgamma_dV_deg_per_kt, phase, cat))
    if m.sp_t_double is not None:
        out += _short_period_divergent(m, cat, cls)
    elif m.sp_zeta is None or m.sp_omega_n is None:
        why = "no short-period mode identified"
        out += [_missing("short_period_damping", "short_period_damping", "short_period", "", why),
                _missing("short_period_cap", "short_period_cap", "short_period", "1/(s^2 g)", why),
                _missing("short_period_frequency", "short_period_frequency", "short_period",
                         "rad/s", why)]
    else:
        out.append(check_short_period_damping(m.sp_zeta, cat))
        out.append(check_cap(m.sp_omega_n, m.n_alpha, cat) if m.n_alpha is not None else
                   _missing("short_period_cap", "short_period_cap", "short_period", "1/(s^2 g)",
                            m.n_alpha_note or "n/alpha not available"))
        out.append(check_short_period_frequency(m.sp_omega_n, cat, cls))
    if m.n_alpha is not None:
        out.append(check_n_alpha(m.n_alpha, cat, cls))
    else:
        na = check_n_alpha(1.0, cat, cls)
        out.append(na if not na.applies else _missing(
            "short_period_n_alpha", "short_period_n_alpha", "short_period", "g/rad",
            m.n_alpha_note or "n/alpha not available"))
    for axis, tau in (("pitch", m.tau_e), ("roll", m.tau_e_roll)):
        if tau is not None:
            out.append(check_time_delay(tau, axis))
        else:
            r = _req("equivalent_time_delay")
            out.append(LevelResult.not_applicable(
                f"equivalent_time_delay_{axis}", r["clause"], r["source"],
                "short_period" if axis == "pitch" else "roll", "s",
                f"no equivalent-system match of the {axis} axis (a bare-airframe linear model "
                "has no time delay)", _levels(r)))
    return out


def _lateral_checks(m: HQMeasurements, cls: str, cat: str, phase: str | None,
                    speed_range: str | dict[int, str] | None) -> list[LevelResult]:
    out: list[LevelResult] = []
    if m.dr_zeta is None or m.dr_omega_n is None:
        why = "no Dutch-roll mode identified"
        out += [_missing("dutch_roll_damping", "dutch_roll", "dutch_roll", "", why),
                _missing("dutch_roll_frequency", "dutch_roll", "dutch_roll", "rad/s", why)]
    else:
        out += list(check_dutch_roll(m.dr_zeta, m.dr_omega_n, m.dr_phi_beta, cat, cls, phase))
    if m.roll_spiral_coupled:
        r = _req("roll_mode")
        out.append(LevelResult.not_applicable("roll_mode", r["clause"], r["source"], "roll", "s",
                                              "roll and spiral are coupled (see 3.3.1.4)"))
        r = _req("spiral")
        out.append(LevelResult.not_applicable("spiral", r["clause"], r["source"], "spiral", "s",
                                              "roll and spiral are coupled (see 3.3.1.4)"))
    else:
        if m.roll_t_double is not None:
            out.append(check_roll_divergence(m.roll_t_double, cat, cls))
        else:
            out.append(check_roll_mode(m.roll_tau, cat, cls) if m.roll_tau is not None else
                       _missing("roll_mode", "roll_mode", "roll", "s", "no roll mode identified"))
        if m.spiral_stable is None and m.spiral_t_double is None:
            out.append(_missing("spiral", "spiral", "spiral", "s", "no spiral mode identified"))
        else:
            out.append(check_spiral(None if m.spiral_stable else m.spiral_t_double, cat,
                                    m.spiral_t_half))
    out.append(check_roll_spiral(m.roll_spiral_zeta_omega_n, m.roll_spiral_coupled, cat, phase))
    no_step = m.roll_step_note or "no roll-step simulation"
    out.append(check_roll_rate_oscillation(m.roll_rate_ratio, cat, m.roll_reversal)
               if m.roll_rate_ratio is not None
               else _missing("roll_rate_oscillation", "roll_rate_oscillation", "dutch_roll", "",
                             no_step))
    for sense, val in (("adverse", m.sideslip_adverse_deg), ("proverse", m.sideslip_proverse_deg)):
        out.append(check_sideslip_excursion(val, sense, cat) if val is not None else
                   _missing(f"sideslip_{sense}", "sideslip_excursion", "dutch_roll", "deg",
                            no_step))
    if m.bank_times_s is not None:
        out.append(check_roll_performance(m.bank_times_s, cls, cat, speed_range))
    else:
        out.append(_missing("roll_performance", "roll_performance", None, "s",
                            m.roll_performance_note or "needs the maximum roll-control "
                            "deflection (roll_input_max)"))
    return out
