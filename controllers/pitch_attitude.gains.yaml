# Tuned gains written by `fcsdesign tune` (fcsdesign.tuning.stored); `check` and `report`
# use them instead of re-tuning. Re-tune with `fcsdesign tune` or `--retune`.
format: fcsdesign-gains/1
design: pitch_attitude
entries:
- aircraft: Boeing 747 (cruise, 40 000 ft, M 0.8)
  conditions:
  - cruise_40kft_M08
  gains:
    k_p: -1.499238917072617
    k_i: -0.2250000000002781
    k_q: -0.6388274195733624
  tuned:
    seed: 0
    method: 'spec-driven tuning (CONDUIT phases: Level 1 first, then the soft objectives) of k_p, k_i,
      k_q over 1 condition(s): 16 Sobol starts (seed 0), SLSQP refinement of the 3 best; 63 evaluations;
      worst normalised margin +0.053'
    evaluations: 63
    worst_margin: 0.05284
    history:
      worst: [0.05276, -1.0, -2.0, -1.0, -2.0, -1.0, -2.0, -2.0, -2.0, -2.0, -2.0, -1.0, -1.406, -1.0,
        -2.0, -1.0, -2.0, 0.05284, 0.05278, 0.05263, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0,
        -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0,
        -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0,
        -1.0, -1.0]
      objective: [1.609, null, null, null, null, null, null, null, null, null, null, null, null, null,
        null, null, null, 1.609, 1.609, 1.609, null, null, null, null, null, null, null, null, null, null,
        null, null, null, null, null, null, null, null, null, null, null, null, null, null, null, null,
        null, null, null, null, null, null, null, null, null, null, null, null, null, null, null, null,
        null]
    margins:
      cruise_40kft_M08:
        closed-loop stability: 0.2138
        gain margin (delta_e_cmd): 2.0
        phase margin (delta_e_cmd): 0.1378
        gain margin (theta_meas): 2.0
        phase margin (theta_meas): 0.2672
        gain margin (q_fb): 2.0
        phase margin (q_fb): 1.509
        closed-loop poles: 0.05284
        overshoot (theta): 0.4052
        settling time (theta): 0.2451
        steady-state error (theta): 1.0
        peak magnitude (delta_e): 0.6546
- aircraft: Navion (sea level, 176 ft/s)
  conditions:
  - sea_level_cruise
  gains:
    k_p: -0.9994926113859027
    k_i: -0.3000000000008963
    k_q: -0.02000000000000001
  tuned:
    seed: 0
    method: 'spec-driven tuning (CONDUIT phases: Level 1 first, then the soft objectives) of k_p, k_i,
      k_q over 1 condition(s): 16 Sobol starts (seed 0), SLSQP refinement of the 3 best; 578 evaluations;
      worst normalised margin +0.084'
    evaluations: 578
    worst_margin: 0.08406
    history:
      worst: [0.08394, -1.0, -2.0, -1.0, -2.0, -1.0, -1.412, -1.0, -2.0, -2.0, -0.5831, -1.0, -1.682,
        -1.0, -0.262, -1.0, -2.0, 0.08406, 0.08395, 0.08395, -1.0, -1.762, -1.764, -1.761, -1.762, -1.0,
        -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0,
        -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0,
        -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0,
        -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0,
        -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -0.2602, -0.2617, -0.2628, -0.9354, -0.9366, -0.9341, -0.9352,
        -0.7506, -0.7506, -0.7522, -0.7505, -0.2788, -0.2797, -0.2779, -0.2785, -1.523, -0.174, -0.174,
        -0.175, -0.174, 0.1849, 0.1017, 0.1009, 0.1024, 0.1019, -0.9318, -0.1707, -0.1707, -0.172, -0.1707,
        0.1672, 0.1665, 0.1678, 0.1674, 0.4278, 0.4278, 0.4278, 0.4279, 0.5337, 0.5333, 0.5342, 0.5339,
        0.4464, 0.5248, 0.5251, 0.5248, 0.5244, 0.5281, 0.5281, 0.528, 0.5283, 0.5668, 0.5664, 0.5673,
        0.567, -0.517, 0.5784, 0.5779, 0.5788, 0.5785, -1.597, 0.5953, 0.5955, 0.5953, 0.5953, -2.0, -0.1746,
        0.5974, 0.5975, 0.5974, 0.5973, -2.0, -0.2856, 0.5997, 0.5999, 0.5997, 0.5996, -1.885, -0.3446,
        0.6022, 0.6023, 0.6022, 0.6021, -2.0, -0.4978, 0.606, 0.6062, 0.606, 0.6059, -2.0, -0.4669, 0.6087,
        0.6089, 0.6087, 0.6085, -2.0, -0.5805, 0.6126, 0.6128, 0.6126, 0.6125, -2.0, -0.6533, -0.2039,
        0.6131, 0.6133, 0.6131, 0.6129, -2.0, -0.6647, -0.2172, 0.6135, 0.6137, 0.6135, 0.6134, -2.0,
        -0.5121, -0.1609, 0.6138, 0.6139, 0.6138, 0.6136, -1.215, -0.4201, -0.1451, 0.6139, 0.6141, 0.6139,
        0.6138, -2.0, -0.6791, -0.2422, -0.1037, 0.614, 0.6142, -0.07081, 0.6138, -0.2559, -0.2128, -0.1184,
        -0.06877, 0.614, 0.6142, -0.07212, 0.6139, -2.0, -0.2338, -0.2414, -0.1635, -0.08883, 0.6141,
        -0.06294, -0.07585, 0.614, 0.614, 0.6136, -0.07306, 0.6141, -1.295, -0.2671, -0.1632, -0.1061,
        -0.07182, 0.6136, -0.05783, -0.07433, 0.6137, 0.613, 0.6126, -0.07035, 0.6131, -1.941, -0.1022,
        0.6027, 0.612, 0.6126, 0.6122, -0.07049, 0.6128, 0.6124, 0.612, -0.07267, 0.6125, -0.06744, 0.6122,
        0.6118, -0.07406, 0.6124, -0.09498, -0.09636, -0.1013, -0.09528, 0.5548, 0.555, 0.5548, 0.5547,
        0.5672, 0.5674, 0.5672, 0.5672, -0.09211, 0.5767, 0.5768, 0.5767, 0.5767, -0.08799, 0.581, 0.5811,
        0.581, 0.581, -0.09208, 0.5846, 0.5847, 0.5845, 0.5846, -0.08156, 0.5877, 0.5878, 0.5877, 0.5878,
        -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0,
        -1.0, -1.0, -1.0, -1.0, -0.5842, -0.5823, -0.5826, 0.1857, 0.185, 0.1862, 0.186, -1.0, -1.0, -1.0,
        -1.0, -1.668, -2.0, -1.0, -1.0, -1.0, -1.0, -2.0, -1.0, -1.0, -1.0, -1.0, -2.0, -1.0, -1.0, -1.0,
        -1.0, -1.668, -1.0, -2.0, -1.0, -1.0, -1.331, -2.0, -2.0, -2.0, -2.0, -2.0, -2.0, -1.0, -2.0,
        -1.0, -1.0, -1.326, -2.0, -2.0, -2.0, -2.0, -2.0, -2.0, -1.0, -2.0, -1.0, -1.0, -1.331, -2.0,
        -2.0, -2.0, -2.0, 0.4521, 0.4521, 0.4521, 0.4523, -1.555, -1.555, -1.557, -1.555, -0.1334, -0.1316,
        -0.1332, -0.1346, 0.2883, 0.2886, 0.2883, 0.2883, 0.4108, 0.411, 0.4107, 0.4104, 0.4687, 0.4687,
        0.4687, 0.4689, -0.3283, 0.5014, 0.5014, 0.5014, 0.5017, -0.4619, 0.5248, 0.5248, 0.5248, 0.5251,
        -1.197, 0.582, 0.5822, 0.582, 0.5815, -0.1452, 0.5918, 0.5921, 0.5918, 0.5915, -1.797, -0.4153,
        -0.1706, 0.592, 0.5922, -0.103, 0.5917, -0.3537, -0.2828, -0.1701, -0.1081, 0.5921, 0.5923, -0.1053,
        0.5918, -0.3151, -0.2844, -0.1998, -0.1216, 0.5925, -0.0945, -0.109, 0.5922, 0.5562, 0.593, 0.5968,
        0.5969, 0.5968, 0.5968, -0.2042, -0.1073, 0.5969, 0.597, 0.5969, 0.5969, -0.1432, 0.5972, 0.5974,
        0.5972, 0.5973, -0.2268, -0.1409, 0.5975, 0.5977, -0.1043, 0.5976, -0.2708, -0.278, -0.228, -0.1662,
        -0.1075, 0.5976, 0.5977, -0.1063, 0.5977, -0.2985, -0.2987, -0.3001, -0.2985, 0.2322, 0.2325,
        0.2322, 0.232, -0.1955, 0.4578, 0.4582, 0.4578, 0.4577, -0.277, 0.52, 0.5202, 0.52, 0.5198, -0.25,
        0.5491, 0.5492, 0.5491, 0.549, -0.2403, 0.565, 0.5651, 0.565, 0.565, -0.2364, 0.575, 0.5752, 0.575,
        0.5751, -0.2337, 0.5818, 0.5819, 0.5817, 0.5818, -0.2328, 0.5864, 0.5865, 0.5864, 0.5865, -0.2312,
        0.59, 0.5901, 0.59, 0.5901, -0.2311, 0.5929, 0.593, 0.5929, 0.593, -0.2315, 0.5956, 0.5957, 0.5956,
        0.5957, -0.2311, -0.1148, 0.5959, 0.596, 0.5959, 0.596, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0,
        -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0]
      objective: [2.664, null, null, null, null, null, null, null, null, null, null, null, null, null,
        null, null, null, 2.662, 2.664, 2.664, null, null, null, null, null, null, null, null, null, null,
        null, null, null, null, null, null, null, null, null, null, null, null, null, null, null, null,
        null, null, null, null, null, null, null, null, null, null, null, null, null, null, null, null,
        null, null, null, null, null, null, null, null, null, null, null, null, null, null, null, null,
        null, null, null, null, null, null, null, null, null, null, null, null, null, null, null, null,
        null, null, null, null, null, null, null, null, null, null, null, null, null, null, null, null,
        null, null, null, null, null, null, 3.804, 4.63, 4.629, 4.63, 4.628, null, null, null, null, null,
        4.964, 4.964, 4.964, 4.962, 8.706, 8.706, 8.706, 8.702, 6.937, 6.936, 6.937, 6.934, 6.245, 6.64,
        6.639, 6.64, 6.637, 7.215, 7.215, 7.216, 7.213, 6.706, 6.705, 6.706, 6.703, null, 6.58, 6.58,
        6.58, 6.578, null, 6.379, 6.379, 6.379, 6.377, null, null, 6.352, 6.351, 6.352, 6.35, null, null,
        6.323, 6.322, 6.323, 6.321, null, null, 6.295, 6.294, 6.295, 6.292, null, null, 6.251, 6.25, 6.251,
        6.249, null, null, 6.222, 6.221, 6.222, 6.219, null, null, 6.179, 6.179, 6.179, 6.177, null, null,
        null, 6.174, 6.174, 6.174, 6.172, null, null, null, 6.169, 6.169, 6.17, 6.167, null, null, null,
        6.167, 6.167, 6.167, 6.165, null, null, null, 6.166, 6.165, 6.166, 6.163, null, null, null, null,
        6.165, 6.165, null, 6.163, null, null, null, null, 6.165, 6.164, null, 6.162, null, null, null,
        null, null, 6.164, null, null, 6.161, 6.172, 6.171, null, 6.169, null, null, null, null, null,
        6.174, null, null, 6.172, 6.184, 6.184, null, 6.182, null, null, 6.278, 6.193, 6.187, 6.187, null,
        6.185, 6.188, 6.187, null, 6.185, null, 6.187, 6.187, null, 6.185, null, null, null, null, 6.79,
        6.79, 6.79, 6.788, 6.686, 6.686, 6.686, 6.684, null, 6.597, 6.597, 6.597, 6.595, null, 6.554,
        6.554, 6.554, 6.552, null, 6.517, 6.516, 6.517, 6.514, null, 6.483, 6.482, 6.483, 6.48, null,
        null, null, null, null, null, null, null, null, null, null, null, null, null, null, null, null,
        null, null, null, null, null, null, 10.09, 10.09, 10.09, 10.08, null, null, null, null, null,
        null, null, null, null, null, null, null, null, null, null, null, null, null, null, null, null,
        null, null, null, null, null, null, null, null, null, null, null, null, null, null, null, null,
        null, null, null, null, null, null, null, null, null, null, null, null, null, null, null, 8.275,
        8.274, 8.275, 8.271, null, null, null, null, null, null, null, null, 10.72, 10.72, 10.72, 10.71,
        5.838, 5.838, 5.838, 5.837, 7.969, 7.969, 7.969, 7.966, null, 7.467, 7.466, 7.467, 7.464, null,
        7.166, 7.165, 7.166, 7.163, null, 6.23, 6.229, 6.23, 6.228, null, 6.309, 6.309, 6.309, 6.307,
        null, null, null, 6.309, 6.308, null, 6.306, null, null, null, null, 6.308, 6.308, null, 6.306,
        null, null, null, null, 6.308, null, null, 6.306, 6.767, 6.443, 6.379, 6.379, 6.379, 6.377, null,
        null, 6.381, 6.38, 6.381, 6.378, null, 6.379, 6.378, 6.379, 6.376, null, null, 6.376, 6.376, null,
        6.374, null, null, null, null, null, 6.376, 6.375, null, 6.373, null, null, null, null, 8.692,
        8.692, 8.692, 8.69, null, 7.546, 7.546, 7.547, 7.544, null, 7.102, 7.101, 7.102, 7.099, null,
        6.86, 6.859, 6.86, 6.858, null, 6.718, 6.717, 6.718, 6.715, null, 6.621, 6.621, 6.621, 6.619,
        null, 6.554, 6.554, 6.554, 6.552, null, 6.506, 6.505, 6.506, 6.503, null, 6.468, 6.467, 6.468,
        6.466, null, 6.436, 6.436, 6.436, 6.434, null, 6.407, 6.406, 6.407, 6.404, null, null, 6.404,
        6.403, 6.404, 6.402, null, null, null, null, null, null, null, null, null, null, null, null, null,
        null, null, null, null, null, null, null]
    margins:
      sea_level_cruise:
        closed-loop stability: 0.9445
        gain margin (delta_e_cmd): 2.0
        phase margin (delta_e_cmd): 0.4654
        gain margin (theta_meas): 1.67
        phase margin (theta_meas): 0.4703
        gain margin (q_fb): 2.0
        phase margin (q_fb): 2.0
        closed-loop poles: 0.08406
        overshoot (theta): 0.336
        settling time (theta): 0.2575
        steady-state error (theta): 1.0
        peak magnitude (delta_e): 0.7648
- aircraft: Boeing 737 (JSBSim '737' model)
  conditions:
  - cruise
  gains:
    k_p: -2.998477834153114
    k_i: -0.3000000000008963
    k_q: -0.7209207228585097
  tuned:
    seed: 0
    method: 'spec-driven tuning (CONDUIT phases: Level 1 first, then the soft objectives) of k_p, k_i,
      k_q over 1 condition(s): 16 Sobol starts (seed 0), SLSQP refinement of the 3 best; 581 evaluations;
      worst normalised margin +0.030'
    evaluations: 581
    worst_margin: 0.02989
    history:
      worst: [0.0298, -1.0, -2.0, -1.0, -1.0, -1.0, -0.9295, -1.0, -2.0, -2.0, -0.9515, -1.0, -2.0, -1.0,
        -0.2293, -1.0, -2.0, 0.02989, 0.0298, 0.02966, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0,
        -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0,
        -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0,
        -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0,
        -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0,
        -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0,
        -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0,
        -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0,
        -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0,
        -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0,
        -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0,
        -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0,
        -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0,
        -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0,
        -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0,
        -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0,
        -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0,
        -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0,
        -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0,
        -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0,
        -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0,
        -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0,
        -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0,
        -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0,
        -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0,
        -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0,
        -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0,
        -1.0, -1.0, -1.0, -1.0, -0.2289, -0.2293, -0.2294, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0,
        -0.93, -0.9295, -0.9295, -0.03921, -0.03884, -0.03912, -0.03948, -0.495, -0.4959, -0.4945, -0.4945,
        0.09372, 0.09355, 0.09358, 0.09383, 0.02312, 0.07497, 0.09932, 0.09871, 0.09965, 0.09958, 0.2279,
        0.2274, 0.2282, 0.2281, 0.2281, 0.2285, 0.2281, 0.228, 0.2342, 0.2342, 0.2342, 0.234, 0.2342,
        0.2342, 0.2342, 0.2339, 0.2342, 0.2342, 0.2342, 0.2339, 0.2344, 0.2345, 0.2344, 0.2341, 0.2346,
        0.2348, 0.2346, 0.2344, 0.235, 0.2345, 0.235, 0.2347, 0.235, 0.2345, 0.235, 0.2347, -1.0, -1.0,
        -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0,
        -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0,
        -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0,
        -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0]
      objective: [2.835, null, null, null, null, null, null, null, null, null, null, null, null, null,
        null, null, null, 2.834, 2.835, 2.835, null, null, null, null, null, null, null, null, null, null,
        null, null, null, null, null, null, null, null, null, null, null, null, null, null, null, null,
        null, null, null, null, null, null, null, null, null, null, null, null, null, null, null, null,
        null, null, null, null, null, null, null, null, null, null, null, null, null, null, null, null,
        null, null, null, null, null, null, null, null, null, null, null, null, null, null, null, null,
        null, null, null, null, null, null, null, null, null, null, null, null, null, null, null, null,
        null, null, null, null, null, null, null, null, null, null, null, null, null, null, null, null,
        null, null, null, null, null, null, null, null, null, null, null, null, null, null, null, null,
        null, null, null, null, null, null, null, null, null, null, null, null, null, null, null, null,
        null, null, null, null, null, null, null, null, null, null, null, null, null, null, null, null,
        null, null, null, null, null, null, null, null, null, null, null, null, null, null, null, null,
        null, null, null, null, null, null, null, null, null, null, null, null, null, null, null, null,
        null, null, null, null, null, null, null, null, null, null, null, null, null, null, null, null,
        null, null, null, null, null, null, null, null, null, null, null, null, null, null, null, null,
        null, null, null, null, null, null, null, null, null, null, null, null, null, null, null, null,
        null, null, null, null, null, null, null, null, null, null, null, null, null, null, null, null,
        null, null, null, null, null, null, null, null, null, null, null, null, null, null, null, null,
        null, null, null, null, null, null, null, null, null, null, null, null, null, null, null, null,
        null, null, null, null, null, null, null, null, null, null, null, null, null, null, null, null,
        null, null, null, null, null, null, null, null, null, null, null, null, null, null, null, null,
        null, null, null, null, null, null, null, null, null, null, null, null, null, null, null, null,
        null, null, null, null, null, null, null, null, null, null, null, null, null, null, null, null,
        null, null, null, null, null, null, null, null, null, null, null, null, null, null, null, null,
        null, null, null, null, null, null, null, null, null, null, null, null, null, null, null, null,
        null, null, null, null, null, null, null, null, null, null, null, null, null, null, null, null,
        null, null, null, null, null, null, null, null, null, null, null, null, null, null, null, null,
        null, null, null, null, null, null, null, null, null, null, null, null, null, null, null, null,
        null, null, null, null, null, null, null, null, null, null, null, null, null, null, null, null,
        null, null, null, null, null, null, null, null, 4.395, 4.395, 4.395, 4.393, 3.678, 4.098, 4.265,
        4.264, 4.265, 4.263, 3.82, 3.82, 3.82, 3.819, 3.64, 3.64, 3.64, 3.639, 3.594, 3.594, 3.595, 3.594,
        3.594, 3.593, 3.594, 3.593, 3.592, 3.592, 3.592, 3.592, 3.585, 3.585, 3.585, 3.584, 3.566, 3.565,
        3.566, 3.565, 3.564, 3.564, 3.564, 3.563, 3.564, 3.564, 3.564, 3.563, null, null, null, null,
        null, null, null, null, null, null, null, null, null, null, null, null, null, null, null, null,
        null, null, null, null, null, null, null, null, null, null, null, null, null, null, null, null,
        null, null, null, null, null, null, null, null, null, null, null, null, null, null, null, null,
        null, null, null, null, null, null, null, null, null, null, null, null, null]
    margins:
      cruise:
        closed-loop stability: 0.228
        gain margin (delta_e_cmd): 2.0
        phase margin (delta_e_cmd): 0.04258
        gain margin (theta_meas): 1.92
        phase margin (theta_meas): 0.2264
        gain margin (q_fb): 2.0
        phase margin (q_fb): 1.303
        closed-loop poles: 0.02989
        overshoot (theta): 0.6088
        settling time (theta): 0.7758
        steady-state error (theta): 1.0
        peak magnitude (delta_e): 0.3475
- aircraft: Cessna 172P (JSBSim 'c172p' model)
  conditions:
  - cruise
  gains:
    k_p: -0.9554599189148212
    k_i: -0.32083844300345254
    k_q: -0.2156504299791292
  tuned:
    seed: 0
    method: 'spec-driven tuning (CONDUIT phases: Level 1 first, then the soft objectives) of k_p, k_i,
      k_q over 1 condition(s): 16 Sobol starts (seed 0), SLSQP refinement of the 3 best; 852 evaluations;
      worst normalised margin +0.065'
    evaluations: 852
    worst_margin: 0.06494
    history:
      worst: [0.002966, -1.0, -2.0, -1.0, -2.0, -1.0, -1.284, -1.0, -2.0, -2.0, -0.5488, -1.0, -1.539,
        -1.0, -0.3409, -1.0, -2.0, 0.003091, 0.002969, 0.002926, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0,
        -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0,
        -1.0, -0.3409, -0.3423, -0.341, -0.7599, -0.761, -0.7588, -0.7597, -1.689, -1.688, -1.69, -1.689,
        0.1149, -0.8696, -1.308, -1.308, -1.31, -1.308, -0.08792, -0.0878, -0.08881, -0.0879, -0.8528,
        -0.05396, -0.05476, -0.05304, -0.05382, -0.8, -0.1579, -0.0617, -0.04349, -0.04345, -0.04419,
        -0.04343, 0.3147, 0.3148, 0.3147, 0.3146, 0.3139, 0.3199, 0.32, 0.3199, 0.3199, 0.3235, 0.3229,
        0.3237, 0.3236, 0.3398, 0.3399, 0.3398, 0.3398, -0.9476, 0.1449, 0.3436, 0.3437, 0.3436, 0.3436,
        -1.0, -0.8853, -0.07821, 0.3523, 0.3524, 0.3523, 0.3522, -2.0, -0.5897, -0.2184, -0.006835, 0.1382,
        0.3534, 0.3535, 0.3534, 0.3534, -1.0, -0.8498, -0.8497, -0.8509, -0.8497, 0.09666, 0.09594, 0.09736,
        0.09682, -0.4772, 0.171, 0.1707, 0.17, 0.1709, 0.1986, 0.1954, 0.1948, 0.1941, 0.1955, 0.1949,
        0.3421, 0.3415, 0.3427, 0.3422, 0.3473, 0.3474, 0.3473, 0.3473, 0.3503, 0.3503, 0.3503, 0.3503,
        0.3528, 0.3527, 0.3528, 0.3529, -0.07733, 0.2084, 0.353, 0.3529, 0.353, 0.353, -1.513, 0.01, 0.354,
        0.3539, 0.2489, 0.354, 0.1379, 0.1946, 0.2368, 0.354, 0.354, 0.3537, 0.247, 0.354, -1.259, 0.1459,
        0.1851, 0.228, 0.3538, 0.354, 0.354, 0.354, 0.354, 0.354, 0.354, 0.3537, 0.2469, 0.354, -0.7903,
        0.1416, 0.1415, 0.1406, 0.1416, 0.2605, 0.2605, 0.2605, 0.2605, 0.1007, 0.327, 0.3271, 0.327,
        0.327, 0.203, 0.3387, 0.3388, 0.3387, 0.3387, 0.2131, 0.3445, 0.3445, 0.3445, 0.3445, 0.2126,
        0.3476, 0.3477, 0.3476, 0.3476, 0.2107, 0.3495, 0.3496, 0.3495, 0.3495, 0.2111, 0.3507, 0.3508,
        0.3507, 0.3507, 0.2122, 0.3516, 0.3516, 0.3516, 0.3516, 0.2122, 0.3521, 0.3522, 0.3521, 0.3521,
        0.2165, 0.3526, 0.3527, 0.3526, 0.3526, 0.2127, 0.3529, 0.353, 0.3529, 0.3529, 0.2125, 0.3533,
        0.3533, 0.3533, 0.3533, 0.2175, 0.3535, 0.3536, 0.3535, 0.3535, 0.2134, 0.3538, 0.3539, 0.3538,
        0.3538, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0,
        -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0,
        -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0,
        -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0,
        -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0,
        -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0,
        -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0,
        -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0,
        -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0,
        -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0,
        -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0,
        -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0,
        -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0,
        -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0,
        -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0,
        -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0,
        -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0,
        -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0,
        -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0,
        -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0,
        -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0,
        -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0,
        -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0,
        -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -0.5498, -0.5481, -0.5484, 0.05103, 0.0503, 0.05151,
        0.0513, -0.9599, 0.2552, 0.2546, 0.2558, 0.2554, -1.0, -0.827, 0.07301, 0.07298, 0.07207, 0.07301,
        -1.047, 0.137, 0.1368, 0.1362, 0.137, -0.781, -0.044, 0.06116, 0.06042, 0.06192, 0.0613, -1.503,
        -0.1279, 0.06508, 0.06494, 0.06419, 0.06506, 0.1704, 0.142, 0.1413, 0.1427, 0.1421, 0.3324, 0.3318,
        0.333, 0.3325, 0.3474, 0.3475, 0.3474, 0.3474, 0.04822, 0.3491, 0.3492, 0.3491, 0.3491, -1.407,
        -0.03759, 0.3516, 0.3517, 0.3516, 0.3516, -1.0, -0.8517, -0.1567, 0.1113, 0.3527, 0.3528, 0.3527,
        0.3527, -1.239, -0.5278, -0.5276, -0.5289, -0.5278, -0.4174, -0.199, -0.1989, -0.2, -0.1991, -0.9268,
        -0.1169, -0.1168, -0.1177, -0.117, -0.9098, -0.06789, -0.0687, -0.06696, -0.06774, 0.31, 0.3094,
        0.3106, 0.3101, 0.1104, 0.3196, 0.319, 0.3202, 0.3197, -1.056, 0.05348, 0.3226, 0.322, 0.3232,
        0.3227, -1.0, -0.6786, -0.02261, 0.3275, 0.3269, 0.3281, 0.3276, -1.0, -0.7832, -0.2292, 0.02115,
        0.1638, 0.3285, 0.3279, 0.3291, 0.3286, -1.0, -0.9263, -0.9261, -0.9275, -0.9262, -0.09436, -0.09517,
        -0.09352, -0.09419, -0.8969, -0.06686, -0.06678, -0.06769, -0.06685, 0.09307, 0.07247, 0.07174,
        0.07325, 0.07263, 0.32, 0.3194, 0.3206, 0.3201, 0.3394, 0.3392, 0.3394, 0.3394, -0.1739, 0.3465,
        0.3466, 0.3465, 0.3465, -1.0, -0.315, 0.353, 0.3531, 0.353, 0.353, -1.0, -0.9015, -0.09459, 0.1715,
        0.3534, 0.3535, 0.3534, 0.3534, -2.0, -0.6939, -0.1894, 0.05161, 0.2053, 0.3537, 0.3538, 0.3537,
        0.3537, -1.0, -0.9972, -0.9969, -0.9984, -0.9972, -0.04136, -0.04215, -0.04053, -0.0412, -0.8311,
        -0.09925, -0.09916, -0.1001, -0.09921, 0.1116, 0.1109, 0.1123, 0.1117, 0.3091, 0.3085, 0.3097,
        0.3092, 0.3485, 0.3486, 0.3485, 0.3485, -1.927, -0.1068, 0.3531, 0.3532, 0.3531, 0.3531, -2.0,
        -0.4133, -0.02777, 0.1609, 0.3535, 0.3536, 0.3535, 0.3535, -1.0, -0.7475, -0.7473, -0.7485, -0.7474]
      objective: [6.902, null, null, null, null, null, null, null, null, null, null, null, null, null,
        null, null, null, 6.899, 6.902, 6.902, null, null, null, null, null, null, null, null, null, null,
        null, null, null, null, null, null, null, null, null, null, null, null, null, null, null, null,
        null, null, null, null, null, null, null, null, null, 2.108, null, null, null, null, null, null,
        null, null, null, null, null, null, null, null, null, null, null, null, null, null, null, 7.995,
        7.993, 7.995, 7.992, 9.965, 8.992, 8.991, 8.992, 8.989, 8.836, 8.835, 8.836, 8.832, 8.314, 8.312,
        8.314, 8.31, null, 7.547, 8.164, 8.162, 8.164, 8.16, null, null, null, 7.777, 7.775, 7.777, 7.773,
        null, null, null, null, 7.535, 7.723, 7.721, 7.723, 7.718, null, null, null, null, null, 8.22,
        8.219, 8.221, 8.216, null, 7.409, 7.407, 7.409, 7.403, 7.526, 7.451, 7.43, 7.428, 7.43, 7.424,
        7.612, 7.61, 7.612, 7.608, 7.992, 7.991, 7.992, 7.988, 8.408, 8.407, 8.408, 8.404, 8.48, 8.478,
        8.48, 8.475, null, 8.474, 8.479, 8.478, 8.479, 8.475, null, 8.372, 8.468, 8.466, 8.468, 8.463,
        7.336, 8.283, 8.449, 8.466, 8.467, 8.466, 8.467, 8.462, null, 7.568, 8.202, 8.431, 8.463, 8.465,
        8.466, 8.466, 8.467, 8.467, 8.467, 8.466, 8.467, 8.462, null, 7.386, 7.384, 7.386, 7.379, 11.69,
        11.69, 11.69, 11.69, 6.04, 9.513, 9.512, 9.513, 9.509, 8.073, 9.014, 9.013, 9.014, 9.01, 8.006,
        8.719, 8.717, 8.719, 8.714, 7.907, 8.525, 8.524, 8.525, 8.521, 7.81, 8.385, 8.384, 8.385, 8.381,
        7.811, 8.292, 8.29, 8.292, 8.287, 7.838, 8.229, 8.227, 8.229, 8.224, 7.834, 8.181, 8.18, 8.181,
        8.177, 7.943, 8.155, 8.154, 8.155, 8.151, 7.842, 8.125, 8.124, 8.125, 8.121, 7.836, 8.097, 8.096,
        8.097, 8.093, 7.975, 8.085, 8.083, 8.085, 8.081, 7.861, 8.063, 8.062, 8.063, 8.059, null, null,
        null, null, null, null, null, null, null, null, null, null, null, null, null, null, null, null,
        null, null, null, null, null, null, null, null, null, null, null, null, null, null, null, null,
        null, null, null, null, null, null, null, null, null, null, null, null, null, null, null, null,
        null, null, null, null, null, null, null, null, null, null, null, null, null, null, null, null,
        null, null, null, null, null, null, null, null, null, null, null, null, null, null, null, null,
        null, null, null, null, null, null, null, null, null, null, null, null, null, null, null, null,
        null, null, null, null, null, null, null, null, null, null, null, null, null, null, null, null,
        null, null, null, null, null, null, null, null, null, null, null, null, null, null, null, null,
        null, null, null, null, null, null, null, null, null, null, null, null, null, null, null, null,
        null, null, null, null, null, null, null, null, null, null, null, null, null, null, null, null,
        null, null, null, null, null, null, null, null, null, null, null, null, null, null, null, null,
        null, null, null, null, null, null, null, null, null, null, null, null, null, null, null, null,
        null, null, null, null, null, null, null, null, null, null, null, null, null, null, null, null,
        null, null, null, null, null, null, null, null, null, null, null, null, null, null, null, null,
        null, null, null, null, null, null, null, null, null, null, null, null, null, null, null, null,
        null, null, null, null, null, null, null, null, null, null, null, null, null, null, null, null,
        null, null, null, null, null, null, null, null, null, null, null, null, null, null, null, null,
        null, null, null, null, null, null, null, null, null, null, null, null, null, null, null, null,
        null, null, null, null, null, null, null, null, null, null, null, null, null, null, null, null,
        null, null, null, null, null, null, null, null, null, null, null, null, null, null, null, null,
        null, null, null, null, null, null, null, null, null, null, null, null, null, null, null, null,
        null, null, null, null, null, null, null, null, null, null, null, null, null, null, null, null,
        null, null, null, null, null, null, null, null, null, null, null, null, null, null, null, null,
        null, null, null, null, null, null, null, 13.97, 13.97, 13.97, 13.96, null, 8.077, 8.075, 8.077,
        8.074, null, null, 2.866, 2.861, 2.866, 2.865, null, 2.177, 2.175, 2.177, 2.177, null, null, 2.317,
        2.314, 2.317, 2.316, null, null, 1.959, 1.957, 1.959, 1.958, 7.28, 2.555, 2.551, 2.555, 2.554,
        8.172, 8.171, 8.172, 8.168, 8.565, 8.564, 8.565, 8.561, 8.481, 8.552, 8.551, 8.552, 8.548, null,
        null, 8.5, 8.499, 8.5, 8.496, null, null, null, 8.331, 8.471, 8.47, 8.471, 8.467, null, null,
        null, null, null, null, null, null, null, null, null, null, null, null, null, null, null, null,
        null, null, 8.549, 8.548, 8.549, 8.545, 8.141, 8.473, 8.472, 8.473, 8.469, null, 7.878, 8.391,
        8.389, 8.391, 8.386, null, null, null, 8.228, 8.227, 8.229, 8.224, null, null, null, 7.802, 8.115,
        8.212, 8.21, 8.212, 8.207, null, null, null, null, null, null, null, null, null, null, null, null,
        null, null, 7.908, 2.297, 2.294, 2.297, 2.296, 8.976, 8.974, 8.976, 8.972, 8.731, 8.73, 8.731,
        8.727, null, 8.444, 8.443, 8.444, 8.44, null, null, 8.162, 8.161, 8.162, 8.158, null, null, null,
        7.978, 8.144, 8.143, 8.144, 8.14, null, null, null, 7.704, 8.039, 8.13, 8.129, 8.13, 8.126, null,
        null, null, null, null, null, null, null, null, null, null, null, null, null, 8.0, 7.999, 8.001,
        7.996, 9.121, 9.12, 9.121, 9.117, 8.148, 8.147, 8.148, 8.144, null, null, 7.947, 7.945, 7.947,
        7.942, null, null, null, 7.785, 7.929, 7.927, 7.929, 7.924, null, null, null, null, null]
    margins:
      cruise:
        closed-loop stability: 1.235
        gain margin (delta_e_cmd): 2.0
        phase margin (delta_e_cmd): 1.547
        gain margin (theta_meas): 2.0
        phase margin (theta_meas): 0.8023
        gain margin (q_fb): 2.0
        phase margin (q_fb): 2.0
        closed-loop poles: 0.385
        overshoot (theta): 0.1129
        settling time (theta): 0.06494
        steady-state error (theta): 1.0
        peak magnitude (delta_e): 0.8258
schedules:
- aircraft: 737 (JSBSim '737' model)
  variable: dynamic_pressure
  points:
  - at: 6167.206906749437
    condition: h35000ft_v350kt
    gains:
      k_p: -2.998477834153114
      k_i: -0.45000000000011414
      k_q: -0.9588839957894353
  - at: 10194.77059592025
    condition: h35000ft_v450kt
    gains:
      k_p: -2.998477834153114
      k_i: -0.3000000000008963
      k_q: -0.7208999449492124
  - at: 17111.159288238425
    condition: h5000ft_v350kt
    gains:
      k_p: -1.9989852227669143
      k_i: -0.19999999999962423
      k_q: -0.2140001512666664
  - at: 17501.14098972644
    condition: h20000ft_v450kt
    gains:
      k_p: -0.9462995361398201
      k_i: -0.08660198620199255
      k_q: -0.2525023364556674
  - at: 28285.793911491375
    condition: h5000ft_v450kt
    gains:
      k_p: -0.6704864325017106
      k_i: -0.029278668057592536
      k_q: -0.10877776105115729
