"""MIL-F-8785C tables at their cell boundaries: a value just inside and just outside each Level.

The expected numbers below are typed independently from MIL-F-8785C itself (5 November 1980;
page numbers are the printed ones), not read back from the package data, so a wrong cell in
``mil_f_8785c.yaml`` fails a test.
``IN``/``OUT`` step 2 % from a boundary: outside the 0.5 % "on boundary" band.
"""

import math

import pytest

from fcsdesign.errors import RequirementError
from fcsdesign.requirements import attained_level
from fcsdesign.requirements import mil_f_8785c as m
from fcsdesign.requirements.core import Interval

EPS = 0.02


def expected_level(value, lows, highs):
    """Reference judgement, written independently: first Level whose [min, max] holds value."""
    for lv in (1, 2, 3):
        lo, hi = lows[lv - 1], highs[lv - 1]
        if (lo is None or value >= lo) and (hi is None or value <= hi):
            return lv
    return 4


def cases(lows=(None,) * 3, highs=(None,) * 3):
    """(value, expected Level) just inside and just outside every boundary of the table."""
    out = []
    for b in {x for x in (*lows, *highs) if x is not None}:
        step = EPS * abs(b) if b else EPS * 0.05
        for v in (b - step, b + step):
            out.append((v, expected_level(v, lows, highs)))
    return sorted(out)


def lower_cases(lows):
    return cases(lows=tuple(lows))


def upper_cases(highs):
    return cases(highs=tuple(highs))


# Table IV p.13 (short-period damping): (Level 1, 2, 3 minima), (maxima)
TABLE_IV = {"A": ((0.35, 0.25, 0.15), (1.30, 2.00, None)),
            "B": ((0.30, 0.20, 0.15), (2.00, 2.00, None)),
            "C": ((0.35, 0.25, 0.15), (1.30, 2.00, None))}


@pytest.mark.parametrize("cat", "ABC")
def test_table_iv_short_period_damping(cat):
    lows, highs = TABLE_IV[cat]
    for value, level in cases(lows, highs):
        r = m.check_short_period_damping(value, cat)
        assert r.level == level, (cat, value)
        assert r.clause == "3.2.2.1.2" and "Table IV" in r.source


# Figures 1-3 pp.14-16: CAP lines
CAP = {"A": ((0.28, 0.16, 0.16), (3.6, 10.0, None)),
       "B": ((0.085, 0.038, 0.038), (3.6, 10.0, None)),
       "C": ((0.16, 0.096, 0.096), (3.6, 10.0, None))}


@pytest.mark.parametrize("cat", "ABC")
def test_figures_1_3_cap(cat):
    lows, highs = CAP[cat]
    n_alpha = 20.0
    for cap, level in cases(lows, highs):
        r = m.check_cap(math.sqrt(cap * n_alpha), n_alpha, cat)
        assert r.level == level, (cat, cap)
        assert r.value == pytest.approx(cap)
        assert r.units == "1/(s^2 g)"


@pytest.mark.parametrize(("cat", "cls", "floors"), [
    ("A", "IV", (1.0, 0.6, None)), ("A", "III", (1.0, 0.6, None)),
    ("C", "I", (0.87, 0.6, 0.6)), ("C", "II-C", (0.87, 0.6, 0.6)), ("C", "IV", (0.87, 0.6, 0.6)),
    ("C", "II-L", (0.7, 0.4, None)), ("C", "III", (0.7, 0.4, None)),
])
def test_figures_1_3_omega_floors(cat, cls, floors):
    for value, level in lower_cases(floors):
        assert m.check_short_period_frequency(value, cat, cls).level == level, (cat, cls, value)


def test_figure_2_has_no_floor_and_fig3_class_split_n_alpha():
    r = m.check_short_period_frequency(0.1, "B", "III")
    assert r.applies is False and r.level is None and "does not apply" in r.note
    assert m.check_n_alpha(0.5, "A", "IV").applies is False
    for cls, mins in (("I", (2.7, 1.7, None)), ("II-C", (2.7, 1.7, None)),
                      ("IV", (2.7, 1.7, None)), ("II-L", (2.0, 1.0, None)),
                      ("III", (2.0, 1.0, None))):
        for value, level in lower_cases(mins):
            assert m.check_n_alpha(value, "C", cls).level == level, (cls, value)


def test_figure_3_level_3_frequency_is_strict_but_tolerant_on_boundary():
    # "omega_n always greater than 0.6" for Classes I, II-C, IV in Category C
    r = m.check_short_period_frequency(0.6, "C", "IV")
    assert r.level == 2 and r.on_boundary  # Level 2 floor 0.6 is inclusive
    assert r.bounds[3].lo == 0.6 and r.bounds[3].lo_strict
    assert m.check_short_period_frequency(0.58, "C", "IV").level == 4


def test_phugoid_3_2_1_2():
    wn = 0.07
    assert m.check_phugoid(0.0408, wn).level == 1
    assert m.check_phugoid(0.0392, wn).level == 2
    assert m.check_phugoid(0.0004, wn).level == 2
    # Level 3: time to double >= 55 s, i.e. zeta >= -ln2/(55 wn)
    z55 = -math.log(2) / (55.0 * wn)
    assert m.check_phugoid(0.98 * z55, wn).level == 3  # T2 a little over 55 s
    assert m.check_phugoid(1.02 * z55, wn).level == 4  # T2 a little under 55 s
    assert m.check_phugoid(None, None, t_double=56.0).level == 3
    assert m.check_phugoid(None, None, t_double=54.0).level == 4


def test_speed_stability_3_2_1_1():
    assert m.check_speed_stability(None).level == 1
    assert m.check_speed_stability(6.2).level == 3  # any divergence: not Level 2
    assert m.check_speed_stability(5.8).level == 4


def test_flight_path_stability_3_2_1_3_pa_only():
    for value, level in upper_cases((0.06, 0.15, 0.24)):
        assert m.check_flight_path_stability(value, "PA").level == level
    assert m.check_flight_path_stability(-0.1, "PA").level == 1
    r = m.check_flight_path_stability(0.5, "CR")
    assert r.applies is False and r.level is None


def test_table_xiv_time_delay():
    for value, level in upper_cases((0.10, 0.20, 0.25)):
        assert m.check_time_delay(value).level == level


# Table VI p.22: (zeta_min, zeta_wn_min, wn_min) at Levels 1, 2, 3
TABLE_VI = [
    ("A", "IV", "CO", (0.4, None, 1.0)),
    ("A", "I", None, (0.19, 0.35, 1.0)), ("A", "IV", "WD", (0.19, 0.35, 1.0)),
    ("A", "II-L", None, (0.19, 0.35, 0.4)), ("A", "II-C", None, (0.19, 0.35, 0.4)),
    ("A", "III", None, (0.19, 0.35, 0.4)),
    ("B", "I", None, (0.08, 0.15, 0.4)), ("B", "III", None, (0.08, 0.15, 0.4)),
    ("B", "IV", None, (0.08, 0.15, 0.4)),
    ("C", "I", None, (0.08, 0.15, 1.0)), ("C", "II-C", None, (0.08, 0.15, 1.0)),
    ("C", "IV", None, (0.08, 0.15, 1.0)),
    ("C", "II-L", None, (0.08, 0.10, 0.4)), ("C", "III", None, (0.08, 0.10, 0.4)),
]
L2, L3 = (0.02, 0.05, 0.4), (0.0, None, 0.4)


@pytest.mark.parametrize(("cat", "cls", "phase", "l1"), TABLE_VI)
def test_table_vi_dutch_roll_rows(cat, cls, phase, l1):
    for wn in (1.2, 4.0):  # zeta_min governs at high wn, zeta*wn at low wn (larger-zeta rule)
        reqs = []
        for zmin, zwmin, _ in (l1, L2, L3):
            req = max(zmin, (zwmin or 0.0) / wn)
            reqs.append(min(req, 0.7) if cls == "III" else req)
        for value, level in lower_cases(reqs):
            if value < 0:
                continue
            d, _ = m.check_dutch_roll(value, wn, 1.0, cat, cls, phase)
            assert d.level == level, (cat, cls, phase, wn, value)
    for value, level in lower_cases([l1[2], L2[2], L3[2]]):
        _, f = m.check_dutch_roll(0.9, value, 1.0, cat, cls, phase)
        assert f.level == level, (cat, cls, value)


def test_table_vi_larger_zeta_rule_b747_like():
    # zeta*wn governs: wn = 0.947 -> Level 1 needs zeta >= 0.15/0.947 = 0.1584, not 0.08
    d, _ = m.check_dutch_roll(0.10, 0.947, 1.0, "B", "III")
    assert d.bounds[1].lo == pytest.approx(0.15 / 0.947)
    assert d.bounds[2].lo == pytest.approx(0.05 / 0.947)  # not 0.02
    assert d.level == 2
    d, _ = m.check_dutch_roll(0.0349, 0.947, 1.0, "B", "III")  # the B-747 cruise Dutch roll
    assert d.level == 3


def test_table_vi_class_iii_cap_0_7():
    # Cat A Level 1 at wn = 0.4: 0.35/0.4 = 0.875 > 0.7, capped for Class III only
    d3, _ = m.check_dutch_roll(0.71, 0.4, 1.0, "A", "III")
    assert d3.bounds[1].lo == pytest.approx(0.7) and d3.level == 1
    d2, _ = m.check_dutch_roll(0.71, 0.4, 1.0, "A", "II-L")
    assert d2.bounds[1].lo == pytest.approx(0.875) and d2.level == 2


def test_table_vi_phi_beta_increment():
    wn, phib = 2.0, 10.0  # wn^2 |phi/beta| = 40 -> +0.014*20, +0.009*20, +0.005*20
    d, _ = m.check_dutch_roll(0.5, wn, phib, "B", "IV")
    assert d.bounds[1].lo == pytest.approx(max(0.08, (0.15 + 0.28) / wn))
    assert d.bounds[2].lo == pytest.approx(max(0.02, (0.05 + 0.18) / wn))
    assert d.bounds[3].lo == pytest.approx(0.10 / wn)
    for value, level in lower_cases([0.215, 0.115, 0.05]):
        assert m.check_dutch_roll(value, wn, phib, "B", "IV")[0].level == level
    # below the threshold no increment
    assert m.check_dutch_roll(0.5, wn, 4.9, "B", "IV")[0].bounds[1].lo == pytest.approx(0.075 * 1
                                                                                          + 0.005)


# Table VII p.23 (tau_R max)
TABLE_VII = [("A", "I", (1.0, 1.4, 10)), ("A", "IV", (1.0, 1.4, 10)),
             ("A", "II-L", (1.4, 3.0, 10)), ("A", "II-C", (1.4, 3.0, 10)),
             ("A", "III", (1.4, 3.0, 10)),
             ("B", "I", (1.4, 3.0, 10)), ("B", "IV", (1.4, 3.0, 10)),
             ("C", "I", (1.0, 1.4, 10)), ("C", "II-C", (1.0, 1.4, 10)), ("C", "IV", (1.0, 1.4, 10)),
             ("C", "II-L", (1.4, 3.0, 10)), ("C", "III", (1.4, 3.0, 10))]


@pytest.mark.parametrize(("cat", "cls", "maxima"), TABLE_VII)
def test_table_vii_roll_mode(cat, cls, maxima):
    for value, level in upper_cases(maxima):
        assert m.check_roll_mode(value, cat, cls).level == level, (cat, cls, value)


@pytest.mark.parametrize(("cat", "minima"), [("A", (12, 8, 4)), ("B", (20, 8, 4)),
                                             ("C", (12, 8, 4))])
def test_table_viii_spiral(cat, minima):
    for value, level in lower_cases(minima):
        assert m.check_spiral(value, cat).level == level, (cat, value)
    stable = m.check_spiral(None, cat, t_half=95.0)
    assert stable.level == 1 and "stable" in stable.note


def test_roll_spiral_3_3_1_4():
    for value, level in lower_cases((0.5, 0.3, 0.15)):
        assert m.check_roll_spiral(value, True, "B").level == level
    assert m.check_roll_spiral(0.9, True, "A").level == 4  # not permitted in Category A
    assert m.check_roll_spiral(0.9, True, "C", phase="CO").level == 4
    assert m.check_roll_spiral(None, False, "B").applies is False


@pytest.mark.parametrize(("cat", "minima"), [("A", (0.60, 0.25, None)), ("B", (0.25, 0.0, None)),
                                             ("C", (0.60, 0.25, None))])
def test_3_3_2_2_roll_rate_oscillation(cat, minima):
    for value, level in lower_cases(minima):
        assert m.check_roll_rate_oscillation(value, cat).level == level, (cat, value)


@pytest.mark.parametrize(("cat", "adverse", "proverse"), [
    ("A", (6, 15, None), (2, 4, None)), ("B", (10, 15, None), (3, 4, None)),
    ("C", (10, 15, None), (3, 4, None))])
def test_3_3_2_4_sideslip_excursion(cat, adverse, proverse):
    for value, level in upper_cases(adverse):
        assert m.check_sideslip_excursion(value, "adverse", cat).level == level
    for value, level in upper_cases(proverse):
        assert m.check_sideslip_excursion(value, "proverse", cat).level == level


# Tables IXa p.27, IXb p.28, IXf p.30: (bank deg, (L1, L2, L3 time limits))
TABLE_IX = [
    ("I", "A", None, 60, (1.3, 1.7, 2.6)), ("I", "B", None, 60, (1.7, 2.5, 3.4)),
    ("I", "C", None, 30, (1.3, 1.8, 2.6)),
    ("II-L", "A", None, 45, (1.4, 1.9, 2.8)), ("II-L", "B", None, 45, (1.9, 2.8, 3.8)),
    ("II-L", "C", None, 30, (1.8, 2.5, 3.6)),
    ("II-C", "A", None, 45, (1.4, 1.9, 2.8)), ("II-C", "B", None, 45, (1.9, 2.8, 3.8)),
    ("II-C", "C", None, 25, (1.0, 1.5, 2.0)),
    ("III", "A", "L", 30, (1.8, 2.4, 3.0)), ("III", "A", "M", 30, (1.5, 2.0, 3.0)),
    ("III", "A", "H", 30, (2.0, 2.5, 3.0)),
    ("III", "B", "L", 30, (2.3, 3.9, 5.0)), ("III", "B", "M", 30, (2.0, 3.3, 5.0)),
    ("III", "B", "H", 30, (2.3, 3.9, 5.0)),
    ("III", "C", "M", 30, (2.5, 4.0, 6.0)),
    ("IV", "A", "VL", 30, (1.1, 1.6, 2.6)), ("IV", "A", "L", 30, (1.1, 1.5, 2.0)),
    ("IV", "A", "M", 90, (1.3, 1.7, 2.6)), ("IV", "A", "H", 50, (1.1, 1.3, 2.6)),
    ("IV", "B", "VL", 90, (2.0, 2.8, 3.7)), ("IV", "B", "H", 90, (1.7, 2.5, 3.4)),
    ("IV", "C", "L", 30, (1.1, 1.3, 2.0)),
]


@pytest.mark.parametrize(("cls", "cat", "rng", "bank", "limits"), TABLE_IX)
def test_tables_ix_roll_performance(cls, cat, rng, bank, limits):
    for value, level in upper_cases(limits):
        r = m.check_roll_performance({float(bank): value}, cls, cat, rng)
        assert r.level == level, (cls, cat, rng, value)
        assert r.bounds[1].info["bank_deg"] == bank
    never = m.check_roll_performance({float(bank): None}, cls, cat, rng)
    assert never.level == 4


def test_roll_performance_without_speed_range_is_conservative():
    r = m.check_roll_performance({30.0: 2.1}, "III", "B")
    assert r.level == 2 and "assumed M" in r.note  # M (2.0 s) is the strictest Class III Cat B


def test_bad_class_and_category_are_explained():
    with pytest.raises(RequirementError, match="II-L"):
        m.check_roll_mode(1.0, "B", "II")
    with pytest.raises(RequirementError, match="expected one of A, B, C"):
        m.check_roll_mode(1.0, "D", "I")
    assert m.normalize_class("iil") == "II-L" and m.normalize_class(3) == "III"


def test_on_boundary_flag_and_margin():
    b = {1: Interval(lo=0.3, hi=2.0), 2: Interval(lo=0.2, hi=2.0), 3: Interval(lo=0.15)}
    out = attained_level(0.3004, b)  # within 0.5 % of 0.3: on the boundary, judged as met
    assert out.level == 1 and out.on_boundary
    out = attained_level(0.5, b)
    assert out.level == 1 and not out.on_boundary and out.margin == pytest.approx(0.2)
    out = attained_level(0.1, b)
    assert out.level == 4 and out.margin == pytest.approx(-0.05)
    with pytest.raises(RequirementError):
        attained_level(float("nan"), b)


# MIL-F-9490D 3.1.3.6.1 margins: headline 6 dB / 45 deg (secondary-confirmed); the
# frequency-dependent table is recalled only and must be reported as unconfirmed.
def test_mil_f_9490d_headline_and_table():
    from fcsdesign.requirements import check_margins

    ok = check_margins(gm_db=6.1, gm_low_db=-math.inf, pm_deg=45.5, loop="pitch")
    assert ok.passes and ok.gm_required_db == 6.0 and ok.pm_required_deg == 45.0
    assert ok.confidence == "secondary"
    assert not check_margins(gm_db=5.9, pm_deg=60.0).passes
    assert not check_margins(gm_db=8.0, pm_deg=44.0).passes
    assert not check_margins(gm_db=8.0, gm_low_db=-5.0, pm_deg=60.0).passes  # both ways
    assert not check_margins(gm_db=8.0, pm_deg=60.0, stable=False).passes
    low = check_margins(gm_db=4.6, pm_deg=31.0, mode_frequency_hz=0.03)
    assert low.passes and low.gm_required_db == 4.5 and low.confidence == "unconfirmed"
    assert not check_margins(gm_db=7.0, pm_deg=50.0, mode_frequency_hz=5.0,
                             first_ase_hz=3.0).passes  # above first ASE mode: 8 dB / 60 deg
    assert check_margins(gm_db=7.0, pm_deg=50.0, mode_frequency_hz=1.0, first_ase_hz=3.0).passes
    d = ok.to_dict()
    assert d["gm_low_db"] == "-inf" and d["clause"] == "3.1.3.6.1"
    with pytest.raises(RequirementError, match="expected one of"):
        check_margins(gm_db=7.0, pm_deg=50.0, mode_frequency_hz=1.0, speed="cruise")


def test_speed_ranges_3_3_4_1_and_3_3_4_2():
    kt = 1852.0 / 3600.0
    # Class III: V_min 100, Vo_min 120, Vo_max 250, V_max 300 (m/s EAS)
    env = (100.0, 300.0, 120.0, 250.0)
    assert m.roll_speed_range("III", 150.0, *env)[0] == {1: "L", 2: "L", 3: "L"}  # < 1.8 V_min
    assert m.roll_speed_range("III", 190.0, *env)[0] == {1: "M", 2: "M", 3: "M"}
    # 0.7 V_max = 210 < Vo_max: H from 210 in both envelopes
    assert m.roll_speed_range("III", 215.0, *env)[0] == {1: "H", 2: "H", 3: "H"}
    rng, note = m.roll_speed_range("III", 270.0, *env)
    assert rng[1] == "H" and "outside the Operational" in note
    # Class IV: VL below V_min + 20 kt
    env4 = (60.0, 400.0, 70.0, 300.0)
    assert m.roll_speed_range("IV", 60.0 + 19 * kt, *env4)[0][2] == "VL"
    assert m.roll_speed_range("IV", 60.0 + 21 * kt, *env4)[0][2] == "L"
    rng, note = m.roll_speed_range("IV", 90.0, *env4)  # 1.4 V_min = 84 <= V < 1.4 Vo_min = 98
    assert rng == {1: "M", 2: "M", 3: "M"} and "gap" in note
    assert m.roll_speed_range("IV", 290.0, *env4)[0] == {1: "H", 2: "H", 3: "H"}  # >= 0.7 V_max
    with pytest.raises(RequirementError):
        m.roll_speed_range("IV", 100.0, 80.0, 400.0, 70.0, 300.0)
    # a per-Level range with different bank angles (Class IV Cat A: L 30 deg, M 90 deg)
    r = m.check_roll_performance({30.0: 1.4, 90.0: 1.6}, "IV", "A", {1: "M", 2: "L", 3: "L"})
    assert r.level == 2  # 90 deg in 1.6 s > 1.3 s (L1, M); 30 deg in 1.4 s <= 1.5 s (L2, L)


def test_3_3_2_2_bank_reversal_is_worse_than_level_3():
    r = m.check_roll_rate_oscillation(0.9, "B", bank_reversal=True)
    assert r.level == 4 and "against the command" in r.note


def test_mil_f_9490d_on_analysis_loop_margins():
    # L = K/(s+1)^3 in closed form: phase crossover at sqrt(3) rad/s, |L| = K/8 there, so
    # GM = 20 log10(8/K); gain crossover where (1 + w^2)^1.5 = K, PM = 180 - 3 atan(w).
    # K = 2: GM 12.04 dB, PM 67.6 deg (passes); K = 4: GM 6.02 dB but PM 27.1 deg (fails).
    import control as ct

    from fcsdesign.analysis.margins import margins
    from fcsdesign.requirements import check_loop_breaks

    checks = check_loop_breaks({"k2": margins(ct.tf([2.0], [1, 3, 3, 1])),
                                "k4": margins(ct.tf([4.0], [1, 3, 3, 1]))})
    assert [c.loop for c in checks] == ["k2", "k4"]
    k2, k4 = checks
    assert k2.gm_db == pytest.approx(20 * math.log10(4.0), abs=1e-3)
    w = math.sqrt(2.0 ** (2 / 3) - 1)
    assert k2.pm_deg == pytest.approx(180 - 3 * math.degrees(math.atan(w)), abs=1e-2)
    assert k2.passes
    assert k4.gm_db == pytest.approx(20 * math.log10(2.0), abs=1e-3) and not k4.passes


def test_every_requirement_cites_clause_source_and_confidence():
    data = m.load_data()["requirements"]
    for key, req in data.items():
        assert req["clause"] and req["source"], key
        assert req["confidence"] in ("primary", "figure", "unconfirmed"), key
    # what the reference marks unconfirmed is flagged in the data
    assert data["roll_rate_oscillation_small_inputs"]["confidence"] == "unconfirmed"
    assert data["roll_performance"]["class_IV_special"]["confidence"] == "unconfirmed"
    assert m.load_data("mil_f_9490d.yaml")["table"]["confidence"] == "unconfirmed"
