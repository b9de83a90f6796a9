# Tuned gains written by `fcsdesign tune` (fcsdesign.tuning.stored); `check` and `report`
# use them instead of re-tuning. Re-tune with `fcsdesign tune` or `--retune`.
format: fcsdesign-gains/1
design: lqr
entries:
- aircraft: Boeing 747 (cruise, 40 000 ft, M 0.8)
  conditions:
  - cruise_40kft_M08
  gains:
    theta_max: 0.523598775598299
    xi_theta_max: 0.11039298003318532
  tuned:
    seed: 0
    method: 'spec-driven tuning (CONDUIT phases: Level 1 first, then the soft objectives) of theta_max,
      xi_theta_max over 1 condition(s): 16 Sobol starts (seed 0), SLSQP refinement of the 3 best; 59 evaluations;
      worst normalised margin +0.010'
    evaluations: 59
    worst_margin: 0.01
    history:
      worst: [0.2262, -1.0, -0.01035, 0.181, 0.2268, 0.0502, 0.2159, -1.469, -0.635, 0.2263, 0.2268, -1.0,
        0.2268, -1.0, -0.181, 0.2043, 0.2267, 0.0502, 0.04984, 0.02704, 0.02704, 0.02668, 0.00916, 0.00916,
        0.0088, 0.01, 0.01, 0.00964, 0.2044, 0.204, -1.0, -1.0, -1.0, -1.0, -1.0, 0.2263, 0.2263, -1.0,
        0.2251, 0.2251, 0.2251, 0.2244, 0.2244, 0.2244, -0.1074, -0.1074, -0.1077, 0.02596, 0.02596, 0.0256,
        0.00904, 0.00904, 0.00868, 0.01012, 0.01012, 0.00976, 0.01, 0.01, 0.00952]
      objective: [9.544, null, null, 10.16, 10.75, 9.014, 13.17, null, null, 9.531, 11.51, null, 11.58,
        null, null, 9.393, 10.12, 9.014, 9.013, 8.957, 8.957, 8.957, 8.949, 8.949, 8.949, 8.95, 8.95,
        8.95, 9.393, 9.393, null, null, null, null, null, 9.531, 9.53, null, 9.171, 9.171, 9.171, 9.098,
        9.098, 9.097, null, null, null, 8.957, 8.957, 8.956, 8.949, 8.949, 8.949, 8.95, 8.95, 8.95, 8.95,
        8.95, 8.95]
    margins:
      cruise_40kft_M08:
        closed-loop stability: 0.221
        gain margin (delta_e_cmd): 2.0
        phase margin (delta_e_cmd): 0.5529
        closed-loop poles: 0.4914
        overshoot (theta): 0.8782
        settling time (theta): 0.01
        steady-state error (theta): 1.0
        peak magnitude (delta_e): 0.8806
- aircraft: Navion (sea level, 176 ft/s)
  conditions:
  - sea_level_cruise
  gains:
    theta_max: 0.5233844400994966
    xi_theta_max: 0.2137572698934829
  tuned:
    seed: 0
    method: 'spec-driven tuning (CONDUIT phases: Level 1 first, then the soft objectives) of theta_max,
      xi_theta_max over 1 condition(s): 16 Sobol starts (seed 0), SLSQP refinement of the 3 best; 176
      evaluations; worst normalised margin +0.372'
    evaluations: 176
    worst_margin: 0.3718
    history:
      worst: [0.3393, -2.0, 0.2687, 0.3113, 0.3081, 0.36, 0.2373, -1.067, 0.235, 0.3412, 0.289, -1.0,
        0.2914, -0.7062, 0.238, 0.3406, 0.3239, 0.36, 0.36, -2.0, -2.0, -2.0, 0.3412, 0.3412, 0.3406,
        0.3406, -2.0, 0.3679, 0.3679, 0.3679, -2.0, 0.3243, 0.3244, 0.3237, -0.7282, -0.3829, 0.3483,
        0.3484, 0.3477, -1.851, -0.816, -0.4346, 0.3426, 0.3428, 0.342, -2.0, -0.9568, -0.435, 0.3402,
        0.3404, 0.3396, -2.0, -0.936, -0.4306, 0.3383, 0.3384, 0.3377, -2.0, -0.9415, -0.4419, 0.3364,
        0.3365, 0.3358, -2.0, -0.946, -0.4525, 0.3345, 0.3346, 0.334, -2.0, -0.9007, -0.3854, -0.2659,
        0.3345, 0.3345, 0.3339, -0.5587, -0.3148, 0.3338, 0.3339, -0.2582, -0.2488, 0.3338, 0.3339, -0.259,
        -0.252, 0.3338, 0.3339, -0.2601, -0.2596, 0.3341, 0.3342, -0.2619, -0.2814, -0.2815, -0.2892,
        0.3707, 0.3707, 0.3707, 0.3718, 0.3718, 0.3718, -0.3422, -0.2853, 0.3718, 0.3718, 0.3718, -0.5528,
        -0.5528, -0.5547, 0.3708, 0.3708, 0.3708, -0.4042, -0.4042, -0.4066, 0.3711, 0.3711, 0.3711, -0.3842,
        -0.3842, -0.3868, 0.3712, 0.3712, 0.3712, -0.3535, -0.3534, -0.3564, 0.3713, 0.3713, 0.3713, -0.3193,
        -0.3193, -0.3231, 0.3714, 0.3714, 0.3714, -0.2911, -0.291, -0.2962, 0.3715, 0.3715, 0.3715, -0.2408,
        0.3718, -0.2614, -0.8521, -0.8521, -0.8541, 0.3709, 0.3709, 0.3709, -0.7294, -0.7294, -0.7315,
        0.3709, 0.3709, 0.3709, -0.6796, -0.6796, -0.6816, 0.3708, 0.3708, 0.3708, -0.6296, -0.6296, -0.6316,
        0.3709, 0.3709, 0.3709, -0.5931, -0.5931, -0.595, 0.3708, 0.3708, 0.3708]
      objective: [35.48, null, 38.76, 36.73, 36.8, 34.7, 41.05, null, 40.77, 35.4, 37.73, null, 37.58,
        null, 40.71, 35.45, 36.1, 34.7, 34.7, null, null, null, 35.4, 35.4, 35.45, 35.45, null, 34.42,
        34.42, 34.42, null, 34.37, 34.37, 34.37, null, null, 34.34, 34.34, 34.34, null, null, null, 34.33,
        34.33, 34.33, null, null, null, 34.33, 34.33, 34.33, null, null, null, 34.33, 34.33, 34.33, null,
        null, null, 34.33, 34.33, 34.33, null, null, null, 34.33, 34.33, 34.33, null, null, null, null,
        34.33, 34.33, 34.33, null, null, 34.33, 34.33, null, null, 34.33, 34.33, null, null, 34.33, 34.33,
        null, null, 34.33, 34.33, null, null, null, null, 34.32, 34.32, 34.32, 34.28, 34.28, 34.28, null,
        null, 34.28, 34.28, 34.28, null, null, null, 34.31, 34.31, 34.31, null, null, null, 34.3, 34.3,
        34.3, null, null, null, 34.3, 34.3, 34.3, null, null, null, 34.3, 34.3, 34.3, null, null, null,
        34.29, 34.29, 34.29, null, null, null, 34.29, 34.29, 34.29, null, 34.28, null, null, null, null,
        34.31, 34.31, 34.31, null, null, null, 34.31, 34.31, 34.31, null, null, null, 34.31, 34.31, 34.31,
        null, null, null, 34.31, 34.31, 34.31, null, null, null, 34.31, 34.31, 34.31]
    margins:
      sea_level_cruise:
        closed-loop stability: 0.9587
        gain margin (delta_e_cmd): 2.0
        phase margin (delta_e_cmd): 0.3718
        closed-loop poles: 0.4074
        overshoot (theta): 1.0
        settling time (theta): 0.428
        steady-state error (theta): 1.0
        peak magnitude (delta_e): 0.883
- aircraft: Boeing 737 (JSBSim '737' model)
  conditions:
  - cruise
  gains:
    theta_max: 0.523598775598299
    xi_theta_max: 0.1302326578993304
  tuned:
    seed: 0
    method: 'spec-driven tuning (CONDUIT phases: Level 1 first, then the soft objectives) of theta_max,
      xi_theta_max over 1 condition(s): 16 Sobol starts (seed 0), SLSQP refinement of the 3 best; 60 evaluations;
      worst normalised margin +0.010'
    evaluations: 60
    worst_margin: 0.01
    history:
      worst: [0.2364, -1.0, 0.1368, 0.2224, 0.2369, 0.1466, 0.2284, -1.499, -0.4034, 0.2365, 0.237, -1.0,
        0.237, -1.0, -0.002345, 0.2349, 0.2368, 0.1466, 0.1462, 0.0358, 0.0358, 0.03544, 0.00832, 0.00832,
        0.00796, 0.01012, 0.01012, 0.00976, 0.01, 0.01, 0.00964, 0.2349, 0.2349, -1.0, -0.1384, -0.1383,
        -0.1389, -0.08792, -0.08792, -0.0884, 0.0004, 0.0004, -8.0e-05, 0.0118, 0.0118, 0.01144, 0.01096,
        0.01096, 0.0106, 0.00988, 0.00988, 0.00952, 0.01, 0.01, 0.00964, 0.2365, 0.2365, -1.0, -1.0, -1.0]
      objective: [12.03, null, 15.25, 12.76, 13.22, 11.48, 16.12, null, null, 12.0, 14.02, null, 14.03,
        null, null, 11.9, 12.59, 11.48, 11.48, 11.38, 11.38, 11.38, 11.37, 11.37, 11.37, 11.37, 11.37,
        11.37, 11.37, 11.37, 11.37, 11.9, 11.9, null, null, null, null, null, null, null, 11.38, 11.38,
        null, 11.37, 11.37, 11.37, 11.37, 11.37, 11.37, 11.37, 11.37, 11.37, 11.37, 11.37, 11.37, 12.0,
        12.0, null, null, null]
    margins:
      cruise:
        closed-loop stability: 0.2293
        gain margin (delta_e_cmd): 2.0
        phase margin (delta_e_cmd): 0.5475
        closed-loop poles: 0.4579
        overshoot (theta): 0.9179
        settling time (theta): 0.01
        steady-state error (theta): 1.0
        peak magnitude (delta_e): 0.9022
- aircraft: Cessna 172P (JSBSim 'c172p' model)
  conditions:
  - cruise
  gains:
    theta_max: 0.523598775598299
    xi_theta_max: 0.21602283234103042
  tuned:
    seed: 0
    method: 'spec-driven tuning (CONDUIT phases: Level 1 first, then the soft objectives) of theta_max,
      xi_theta_max over 1 condition(s): 16 Sobol starts (seed 0), SLSQP refinement of the 3 best; 166
      evaluations; worst normalised margin +0.267'
    evaluations: 166
    worst_margin: 0.2673
    history:
      worst: [0.2517, -1.538, 0.2151, 0.237, 0.2361, 0.2616, 0.1934, -0.9696, 0.196, 0.2526, 0.2259, -1.0,
        0.2275, -0.4203, 0.1964, 0.2521, 0.2441, 0.2616, 0.2616, -2.0, -2.0, -2.0, -2.0, -2.0, -2.0, -2.0,
        0.2526, 0.2526, -2.0, -2.0, 0.2521, 0.2521, -2.0, 0.2655, 0.2655, 0.2655, -1.568, 0.2659, 0.2659,
        0.2659, -1.888, 0.2664, 0.2664, 0.2664, -0.597, 0.2667, 0.2667, 0.2667, -1.375, -0.4514, 0.2668,
        0.2668, 0.2668, -1.433, -0.5373, 0.2657, 0.2658, 0.2649, -0.7392, -0.4742, -0.2571, 0.264, 0.2642,
        0.2631, -1.157, -0.6404, -0.3789, 0.2604, 0.2607, 0.2595, -1.544, -1.544, -1.546, 0.2672, 0.2672,
        0.2672, -1.102, -1.102, -1.104, 0.2671, 0.2671, 0.2671, -0.8851, -0.8851, -0.8868, 0.267, 0.267,
        0.2671, -0.8419, -0.8419, -0.8434, 0.267, 0.267, 0.267, -0.7267, -0.7267, -0.7284, 0.2672, 0.2672,
        0.2672, -0.6751, -0.6751, -0.6768, 0.2672, 0.2672, 0.2672, -0.6684, -0.6684, -0.67, 0.2672, 0.2672,
        0.2672, -0.6303, -0.6303, -0.632, 0.2672, 0.2672, 0.2672, -0.6466, -0.6466, -0.6482, 0.2672, 0.2672,
        0.2672, -0.614, -0.614, -0.6157, 0.2672, 0.2672, 0.2672, -0.6369, -0.6369, -0.6386, 0.2672, 0.2672,
        0.2672, -0.6078, -0.6078, -0.6094, 0.2672, 0.2672, 0.2672, -0.5799, -0.5799, -0.5816, 0.2672,
        0.2672, 0.2672, -0.5535, -0.5535, -0.5552, 0.2672, 0.2672, 0.2672, -0.5283, -0.5283, -0.53, 0.2672,
        0.2672, 0.2672, -0.5042, -0.5042, -0.506, 0.2673, 0.2673, 0.2673]
      objective: [60.34, null, 63.33, 61.51, 61.53, 59.62, 65.73, null, 65.16, 60.26, 62.4, null, 62.24,
        null, 65.22, 60.31, 60.9, 59.62, 59.62, null, null, null, null, null, null, null, 60.26, 60.26,
        null, null, 60.31, 60.31, null, 59.35, 59.35, 59.35, null, 59.32, 59.32, 59.32, null, 59.29, 59.29,
        59.29, null, 59.27, 59.27, 59.27, null, null, 59.26, 59.26, 59.26, null, null, 59.25, 59.25, 59.25,
        null, null, null, 59.25, 59.25, 59.25, null, null, null, 59.24, 59.24, 59.24, null, null, null,
        59.23, 59.23, 59.23, null, null, null, 59.24, 59.24, 59.24, null, null, null, 59.24, 59.24, 59.24,
        null, null, null, 59.24, 59.24, 59.24, null, null, null, 59.23, 59.23, 59.23, null, null, null,
        59.23, 59.23, 59.23, null, null, null, 59.23, 59.23, 59.23, null, null, null, 59.23, 59.23, 59.23,
        null, null, null, 59.23, 59.24, 59.23, null, null, null, 59.23, 59.23, 59.23, null, null, null,
        59.23, 59.23, 59.23, null, null, null, 59.23, 59.23, 59.23, null, null, null, 59.23, 59.23, 59.23,
        null, null, null, 59.23, 59.23, 59.23, null, null, null, 59.23, 59.23, 59.23, null, null, null,
        59.23, 59.23, 59.23]
    margins:
      cruise:
        closed-loop stability: 1.291
        gain margin (delta_e_cmd): 2.0
        phase margin (delta_e_cmd): 0.2673
        closed-loop poles: 0.4107
        overshoot (theta): 1.0
        settling time (theta): 0.4386
        steady-state error (theta): 1.0
        peak magnitude (delta_e): 0.8765
schedules: []
