# MIL-F-8785C, "Military Specification - Flying Qualities of Piloted Airplanes", 5 November 1980
# (supersedes MIL-F-8785B, 7 August 1969). Values read from the EverySpec scan (95 pp.,
# https://everyspec.com/MIL-SPECS/MIL-SPECS-MIL-F/MIL-F-8785C_5295/); page numbers are the printed ones.
#
# Conventions of this file
#   units: frequency rad/s, n/alpha g/rad, CAP 1/(s^2 g), time s, angle deg, speed kt
#   every requirement carries `clause` (paragraph) and `source` (table or figure, page)
#   `confidence`: primary = read from a table of the scan; figure = pixel-read off a figure of the
#   scan (about +/-3 %); unconfirmed = not verified against a primary page (reported as such).
#   Classes: I, II-L, II-C, III, IV. Categories: A, B, C. A Level's bound that is null means
#   "no bound at that Level". Bound comparison: `min`/`max` inclusive unless `strict: true`.
meta:
  spec: MIL-F-8785C
  date: "1980-11-05"
  upstream: https://everyspec.com/MIL-SPECS/MIL-SPECS-MIL-F/MIL-F-8785C_5295/
  classes: [I, II-L, II-C, III, IV]
  categories: [A, B, C]
  phases:                       # section 1.4
    A: [CO, GA, WD, AR, RC, RR, TF, AS, FF]
    B: [CL, CR, LO, RT, D, ED, DE, AD]
    C: [TO, CT, PA, WO, L]
  levels_required: {operational_envelope: 1, service_envelope: 2}   # Table II p.9

requirements:
  speed_stability:
    clause: "3.2.1.1"
    source: "3.2.1.1 p.11"
    confidence: primary
    # Levels 1 and 2: no aperiodic divergence of airspeed; Level 3: time to double >= 6 s.
    level_3_t_double_min_s: 6.0

  phugoid:
    clause: "3.2.1.2"
    source: "3.2.1.2 p.12"
    confidence: primary
    level_1: {zeta_min: 0.04}
    level_2: {zeta_min: 0.0}
    level_3: {t_double_min_s: 55.0}

  flight_path_stability:
    clause: "3.2.1.3"
    source: "3.2.1.3 p.12"
    confidence: primary
    applies_to_phases: [PA]
    units: deg/kt
    level_1: {max: 0.06}
    level_2: {max: 0.15}
    level_3: {max: 0.24}

  divergence:
    clause: "1.5"
    source: "1.5 p.4 (Level 3: the airplane can be controlled safely)"
    confidence: unconfirmed       # an interpretation, not a numbered requirement of the spec
    note: "a divergent root of a mode no requirement of MIL-F-8785C names (an unidentified or controller mode) is taken as worse than Level 3 (interpretation)"

  short_period_damping:
    clause: "3.2.2.1.2"
    source: "Table IV p.13"
    confidence: primary
    note: "Level 3 minimum may be reduced above 20,000 ft with procuring-activity approval"
    A: {level_1: {min: 0.35, max: 1.30}, level_2: {min: 0.25, max: 2.00}, level_3: {min: 0.15, max: null}}
    B: {level_1: {min: 0.30, max: 2.00}, level_2: {min: 0.20, max: 2.00}, level_3: {min: 0.15, max: null}}
    C: {level_1: {min: 0.35, max: 1.30}, level_2: {min: 0.25, max: 2.00}, level_3: {min: 0.15, max: null}}

  short_period_cap:
    clause: "3.2.2.1.1"
    source: "Figures 1-3 pp.14-16 (CAP values printed on the figures)"
    confidence: primary
    note: "straight-line extensions outside n/alpha = 1-100 (Figs 1, 2); Fig. 3: only the Level 3 boundary extends below n/alpha = 1"
    A: {level_1: {min: 0.28, max: 3.6}, level_2: {min: 0.16, max: 10.0}, level_3: {min: 0.16, max: null}}
    B: {level_1: {min: 0.085, max: 3.6}, level_2: {min: 0.038, max: 10.0}, level_3: {min: 0.038, max: null}}
    C: {level_1: {min: 0.16, max: 3.6}, level_2: {min: 0.096, max: 10.0}, level_3: {min: 0.096, max: null}}

  short_period_frequency:
    clause: "3.2.2.1.1"
    source: "Figures 1 and 3 pp.14, 16 (horizontal omega_n floors)"
    confidence: figure
    # keyed by Category, then by class group; Figure 2 (Cat B) has no floor.
    A: {all: {level_1: {min: 1.0}, level_2: {min: 0.6}, level_3: {min: null}}}
    B: null
    C:
      "I, II-C, IV":                      # L3: figure note "omega_n always greater than 0.6" (strict)
        level_1: {min: 0.87}              # figure-read 0.85-0.87; corner (2.7, 0.87) lies on CAP 0.28
        level_2: {min: 0.6}
        level_3: {min: 0.6, strict: true, confidence: primary}
      "II-L, III":
        level_1: {min: 0.7}
        level_2: {min: 0.4}
        level_3: {min: null}

  short_period_n_alpha:
    clause: "3.2.2.1.1"
    source: "Figure 3 p.16 (vertical n/alpha limits)"
    confidence: figure
    A: null
    B: null
    C:
      "I, II-C, IV": {level_1: {min: 2.7}, level_2: {min: 1.7}, level_3: {min: null}}   # L2 figure-read 1.67-1.70
      "II-L, III":   {level_1: {min: 2.0}, level_2: {min: 1.0}, level_3: {min: null}}

  equivalent_time_delay:
    clause: "3.5.3"
    source: "Table XIV p.42"
    confidence: primary
    level_1: {max: 0.10}
    level_2: {max: 0.20}
    level_3: {max: 0.25}

  dutch_roll:
    clause: "3.3.1.1"
    source: "Table VI p.22"
    confidence: primary
    # rows are searched in order; the first whose level, category, class (and phase, if given) match wins
    rows:
      - {level: 1, category: A, phases: [CO, GA], classes: [IV], zeta_min: 0.4, zeta_wn_min: null, wn_min: 1.0}
      - {level: 1, category: A, classes: [I, IV], zeta_min: 0.19, zeta_wn_min: 0.35, wn_min: 1.0}
      - {level: 1, category: A, classes: [II-L, II-C, III], zeta_min: 0.19, zeta_wn_min: 0.35, wn_min: 0.4}
      - {level: 1, category: B, classes: all, zeta_min: 0.08, zeta_wn_min: 0.15, wn_min: 0.4}
      - {level: 1, category: C, classes: [I, II-C, IV], zeta_min: 0.08, zeta_wn_min: 0.15, wn_min: 1.0}
      - {level: 1, category: C, classes: [II-L, III], zeta_min: 0.08, zeta_wn_min: 0.10, wn_min: 0.4}
      - {level: 2, category: all, classes: all, zeta_min: 0.02, zeta_wn_min: 0.05, wn_min: 0.4}
      - {level: 3, category: all, classes: all, zeta_min: 0.0, zeta_wn_min: null, wn_min: 0.4}
    # footnote *: the governing damping requirement is the one giving the larger zeta_d
    class_III_zeta_cap: 0.7             # footnote *: for Class III, zeta_d need not exceed 0.7
    class_III_wn_min_waivable: true     # footnote **: with approval, if 3.3.2-3.3.2.4.1, 3.3.5, 3.3.9.4 are met
    phi_beta_increment:                 # when wn_d^2 |phi/beta|_d > 20 (rad/s)^2, raise zeta_d*wn_d min by slope*(x - 20)
      threshold: 20.0
      slope: {level_1: 0.014, level_2: 0.009, level_3: 0.005}
      level_3_note: "where Table VI gives no zeta*wn minimum (Level 3, the CO/GA row) the increment is applied from a base of 0 (interpretation)"

  roll_mode:
    clause: "3.3.1.2"
    source: "Table VII p.23"
    confidence: primary
    units: s
    A:
      "I, IV":        {level_1: {max: 1.0}, level_2: {max: 1.4}, level_3: {max: 10.0}}
      "II-L, II-C, III": {level_1: {max: 1.4}, level_2: {max: 3.0}, level_3: {max: 10.0}}
    B:
      all:            {level_1: {max: 1.4}, level_2: {max: 3.0}, level_3: {max: 10.0}}
    C:
      "I, II-C, IV":  {level_1: {max: 1.0}, level_2: {max: 1.4}, level_3: {max: 10.0}}
      "II-L, III":    {level_1: {max: 1.4}, level_2: {max: 3.0}, level_3: {max: 10.0}}

  spiral:
    clause: "3.3.1.3"
    source: "Table VIII p.23"
    confidence: primary
    note: "after a bank disturbance of up to 20 deg, controls free; time to double shall be greater than the value; a stable spiral passes"
    A: {level_1: {min: 12.0, strict: true}, level_2: {min: 8.0, strict: true}, level_3: {min: 4.0, strict: true}}
    B: {level_1: {min: 20.0, strict: true}, level_2: {min: 8.0, strict: true}, level_3: {min: 4.0, strict: true}}
    C: {level_1: {min: 12.0, strict: true}, level_2: {min: 8.0, strict: true}, level_3: {min: 4.0, strict: true}}

  roll_spiral_coupling:
    clause: "3.3.1.4"
    source: "3.3.1.4 p.23"
    confidence: primary
    prohibited_phases: [CO, GA]
    allowed_categories: [B, C]
    cat_A_note: "the paragraph prohibits the coupled mode in phases with more than gentle manoeuvring (CO, GA); other Category A phases are treated as prohibited (conservative interpretation)"
    level_1: {min: 0.5}
    level_2: {min: 0.3}
    level_3: {min: 0.15}

  roll_rate_oscillation:
    clause: "3.3.2.2"
    source: "3.3.2.2 p.24"
    confidence: primary
    note: "p at the first minimum after the first peak over p at the first peak; pedals free; Level 3: bank always in the commanded direction"
    A: {level_1: {min: 0.60}, level_2: {min: 0.25}, level_3: {min: null}}
    B: {level_1: {min: 0.25}, level_2: {min: 0.0}, level_3: {min: null}}
    C: {level_1: {min: 0.60}, level_2: {min: 0.25}, level_3: {min: null}}

  sideslip_excursion:
    clause: "3.3.2.4"
    source: "3.3.2.4 p.24"
    confidence: primary
    units: deg
    note: "delta-beta/k after a pedals-free step roll command; delta-beta = largest change within max(2 s, half a Dutch-roll period); no Level 3 value"
    adverse:
      A:   {level_1: {max: 6.0},  level_2: {max: 15.0}, level_3: {max: null}}
      B:   {level_1: {max: 10.0}, level_2: {max: 15.0}, level_3: {max: null}}
      C:   {level_1: {max: 10.0}, level_2: {max: 15.0}, level_3: {max: null}}
    proverse:
      A:   {level_1: {max: 2.0},  level_2: {max: 4.0}, level_3: {max: null}}
      B:   {level_1: {max: 3.0},  level_2: {max: 4.0}, level_3: {max: null}}
      C:   {level_1: {max: 3.0},  level_2: {max: 4.0}, level_3: {max: null}}

  roll_performance:
    clause: "3.3.4"
    source: "Tables IXa p.27, IXb p.28, IXf p.30"
    confidence: primary
    note: "time (s) from the start of control application to a bank change of `bank_deg`"
    # Table IXa: Classes I and II, no speed ranges
    I:
      A: {bank_deg: 60, level_1: 1.3, level_2: 1.7, level_3: 2.6}
      B: {bank_deg: 60, level_1: 1.7, level_2: 2.5, level_3: 3.4}
      C: {bank_deg: 30, level_1: 1.3, level_2: 1.8, level_3: 2.6}
    II-L:
      A: {bank_deg: 45, level_1: 1.4, level_2: 1.9, level_3: 2.8}
      B: {bank_deg: 45, level_1: 1.9, level_2: 2.8, level_3: 3.8}
      C: {bank_deg: 30, level_1: 1.8, level_2: 2.5, level_3: 3.6}
    II-C:
      A: {bank_deg: 45, level_1: 1.4, level_2: 1.9, level_3: 2.8}
      B: {bank_deg: 45, level_1: 1.9, level_2: 2.8, level_3: 3.8}
      C: {bank_deg: 25, level_1: 1.0, level_2: 1.5, level_3: 2.0}
    # Table IXf: Class III, 30 deg bank change, speed ranges L, M, H (3.3.4.2)
    III:
      A:
        L: {bank_deg: 30, level_1: 1.8, level_2: 2.4, level_3: 3.0}
        M: {bank_deg: 30, level_1: 1.5, level_2: 2.0, level_3: 3.0}
        H: {bank_deg: 30, level_1: 2.0, level_2: 2.5, level_3: 3.0}
      B:
        L: {bank_deg: 30, level_1: 2.3, level_2: 3.9, level_3: 5.0}
        M: {bank_deg: 30, level_1: 2.0, level_2: 3.3, level_3: 5.0}
        H: {bank_deg: 30, level_1: 2.3, level_2: 3.9, level_3: 5.0}
      C:
        L: {bank_deg: 30, level_1: 2.5, level_2: 4.0, level_3: 6.0}
        M: {bank_deg: 30, level_1: 2.5, level_2: 4.0, level_3: 6.0}
        H: {bank_deg: 30, level_1: 2.5, level_2: 4.0, level_3: 6.0}
    # Table IXb: Class IV, speed ranges VL, L, M, H (3.3.4.1)
    IV:
      A:
        VL: {bank_deg: 30, level_1: 1.1, level_2: 1.6, level_3: 2.6}
        L:  {bank_deg: 30, level_1: 1.1, level_2: 1.5, level_3: 2.0}
        M:  {bank_deg: 90, level_1: 1.3, level_2: 1.7, level_3: 2.6}
        H:  {bank_deg: 50, level_1: 1.1, level_2: 1.3, level_3: 2.6}
      B:
        VL: {bank_deg: 90, level_1: 2.0, level_2: 2.8, level_3: 3.7}
        L:  {bank_deg: 90, level_1: 1.7, level_2: 2.5, level_3: 3.4}
        M:  {bank_deg: 90, level_1: 1.7, level_2: 2.5, level_3: 3.4}
        H:  {bank_deg: 90, level_1: 1.7, level_2: 2.5, level_3: 3.4}
      C:
        VL: {bank_deg: 30, level_1: 1.1, level_2: 1.3, level_3: 2.0}
        L:  {bank_deg: 30, level_1: 1.1, level_2: 1.3, level_3: 2.0}
        M:  {bank_deg: 30, level_1: 1.1, level_2: 1.3, level_3: 2.0}
        H:  {bank_deg: 30, level_1: 1.1, level_2: 1.3, level_3: 2.0}
    # Speed ranges (equivalent airspeed). Level 1 uses the Operational envelope (Vo_min, Vo_max),
    # Levels 2 and 3 the Service envelope (V_min, V_max).
    speed_ranges:
      III:
        L: "Vo_min <= V < 1.8 V_min"
        M: "max(1.8 V_min, Vo_min) <= V < min(0.7 V_max, Vo_max)"
        H: "min(0.7 V_max, Vo_max) <= V <= Vo_max"
      IV:
        VL: "Vo_min <= V < V_min + 20 kt"
        L: "max(V_min + 20 kt, Vo_min) <= V < 1.4 V_min"
        M: "1.4 Vo_min <= V < min(0.7 V_max, Vo_max)"
        H: "min(0.7 V_max, Vo_max) <= V <= Vo_max"
      IV_note: "Level 1 L ends at 1.4 V_min but M starts at 1.4 Vo_min (as printed; likely a typo in the spec)"
    # Tables IXc-IXe (Class IV CO/GA special rolls, pp.29-30): kept as data, NOT evaluated.
    # Some cells span several speed-range rows; where the range is inferred from the cell
    # layout the entry says `confidence: unconfirmed`. Per Level: range -> {bank_deg: time_s}.
    class_IV_special:
      confidence: unconfirmed
      evaluated: false
      IXc_CO_360_rolls_1g:
        level_1: {VL: {30: 1.0}, L: {90: 1.4, 180: 2.3, 360: 4.1}, M: {90: 1.0, 180: 1.6, 360: 2.8}, H: {90: 1.4, 180: 2.3, 360: 4.1}}
        level_2: {VL: {30: 1.6}, L: {30: 1.3}, M: {90: 1.3, 180: 2.0, 360: 3.4}, H: {90: 1.7, 180: 2.6, 360: 4.4}}
        level_3: {VL: {30: 2.5}, L: {30: 2.0}, M: {90: 1.7, 180: 3.0}, H: {90: 2.1}}   # 180 deg -> M layout-inferred
      IXd_CO_rolls_at_load_factor:     # rolls started between 0.8 n_o(-) and 0.8 n_o(+); 90/180 -> M layout-inferred
        level_1: {VL: {30: 1.0}, L: {50: 1.1}, M: {90: 1.1, 180: 2.2}, H: {50: 1.0}}
        level_2: {VL: {30: 1.6}, L: {30: 1.3}, M: {90: 1.4, 180: 2.8}, H: {50: 1.4}}
        level_3: {VL: {30: 2.5}, L: {30: 2.0}, M: {90: 1.7, 180: 3.4}, H: {50: 1.7}}
      IXe_GA_large_stores:             # floor below which a GA relaxation of IXb may not go
        level_1: {VL: {30: 1.5}, L: {50: 1.7}, M: {90: 1.7, 180: 3.0}, H: {50: 1.5}}
        level_2: {VL: {30: 2.8}, L: {30: 2.2}, M: {90: 2.4, 180: 4.2}, H: {50: 2.4}}
        level_3: {VL: {30: 4.4}, L: {30: 3.8}, M: {90: 3.4, 180: 6.0}, H: {50: 3.4}}

  # --- kept as data, NOT evaluated (graphs not fully digitised, or force/feel requirements) ---
  roll_rate_oscillation_small_inputs:
    clause: "3.3.2.2.1, 3.3.2.3"
    source: "Figures 4 and 5 p.25"
    confidence: unconfirmed       # plateau values figure-read; psi_beta breakpoints not verified
    evaluated: false
    plateaus:                     # p_osc/p_av and phi_osc/phi_av: low -> high plateau
      cat_A_C_level_1: {low: 0.05, high: 0.25}
      cat_B_level_1_and_cat_A_C_level_2: {low: 0.10, high: 0.60}
      cat_B_level_2: {low: 0.20, high: 1.0}
  sideslip_small_inputs:
    clause: "3.3.2.4.1"
    source: "Figure 6 p.26"
    confidence: unconfirmed       # graph not digitised
    evaluated: false
    values: null
  control_surface_lag_max_deg:
    clause: "3.5.3"
    source: "Table XIII p.42"
    confidence: primary
    evaluated: false              # needs cockpit-force to surface phase, not in a linear airframe model
    A: {level_1: 15, level_2: 30, level_3: 60}
    B: {level_1: 30, level_2: 45, level_3: 60}
    C: {level_1: 15, level_2: 30, level_3: 60}
    upper_frequency: {pitch: "max(omega_n_sp, 2.0)", roll_yaw: "max(omega_nd, 1/tau_R, 2.0)"}
