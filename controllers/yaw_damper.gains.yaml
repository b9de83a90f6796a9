# Tuned gains written by `fcsdesign tune` (fcsdesign.tuning.stored); `check` and `report`
# use them instead of re-tuning. Re-tune with `fcsdesign tune` or `--retune`.
format: fcsdesign-gains/1
design: yaw_damper
entries:
- aircraft: Navion (sea level, 176 ft/s)
  conditions:
  - sea_level_cruise
  gains:
    k_r: 0.051150425498197656
    tau_w: 0.5
  tuned:
    seed: 0
    method: 'spec-driven tuning (CONDUIT phases: Level 1 first, then the soft objectives) of k_r, tau_w
      over 1 condition(s): 16 Sobol starts (seed 0), SLSQP refinement of the 3 best; 32 evaluations; worst
      normalised margin +0.174'
    evaluations: 32
    worst_margin: 0.1742
    history:
      worst: [0.1733, -0.03928, 0.1609, 0.1455, 0.1216, 0.03123, 0.1713, 0.09187, -0.01758, -0.3448, 0.163,
        0.1023, 0.1107, 0.03124, 0.1734, 0.1014, 0.06234, 0.1734, 0.1734, 0.1742, 0.1742, 0.1742, 0.1733,
        0.1733, 0.1743, 0.1743, 0.1743, 0.163, 0.163, 0.1719, 0.1719, 0.1719]
      objective: [0.2, null, 3.147, 1.699, 4.821, 8.852, 0.856, 4.802, null, null, 0.3725, 11.05, 6.81,
        9.883, 0.1757, 4.867, 9.001, 0.1757, 0.1758, 0.1, 0.1, 0.1, 0.2, 0.2001, 0.1, 0.1, 0.1, 0.3725,
        0.3727, 0.1, 0.1, 0.1]
    margins:
      sea_level_cruise:
        closed-loop stability: 0.1742
        gain margin (delta_r_cmd): 2.0
        phase margin (delta_r_cmd): 2.0
        gain margin (r_meas): 2.0
        phase margin (r_meas): 2.0
        MIL-F-8785C dutch_roll_damping: 2.0
        MIL-F-8785C dutch_roll_frequency: 2.0
        steady-turn opposition (r_meas): 2.0
- aircraft: Boeing 737 (JSBSim '737' model)
  conditions:
  - cruise
  gains:
    k_r: 0.051150425498197656
    tau_w: 0.5
  tuned:
    seed: 0
    method: 'spec-driven tuning (CONDUIT phases: Level 1 first, then the soft objectives) of k_r, tau_w
      over 1 condition(s): 16 Sobol starts (seed 0), SLSQP refinement of the 3 best; 32 evaluations; worst
      normalised margin +0.142'
    evaluations: 32
    worst_margin: 0.1418
    history:
      worst: [0.1372, 0.005316, 0.1349, 0.1264, 0.1118, 0.03683, 0.1404, 0.09112, -0.3235, -0.1445, 0.136,
        0.09909, 0.1046, 0.03672, 0.1414, 0.09812, 0.06705, 0.1414, 0.1414, 0.1418, 0.1418, 0.1418, 0.136,
        0.136, 0.1406, 0.1406, 0.1406, 0.1404, 0.1404, 0.1422, 0.1422, 0.1422]
      objective: [2.291, 16.54, 2.452, 1.699, 3.397, 6.744, 0.856, 4.802, null, null, 0.3725, 11.05, 4.415,
        8.695, 0.1757, 4.306, 5.94, 0.1757, 0.1758, 0.1, 0.1, 0.1, 0.3725, 0.3727, 0.1, 0.1, 0.1, 0.856,
        0.8564, 0.1, 0.1, 0.1]
    margins:
      cruise:
        closed-loop stability: 0.1418
        gain margin (delta_r_cmd): 2.0
        phase margin (delta_r_cmd): 2.0
        gain margin (r_meas): 2.0
        phase margin (r_meas): 2.0
        MIL-F-8785C dutch_roll_damping: 0.498
        MIL-F-8785C dutch_roll_frequency: 2.0
        steady-turn opposition (r_meas): 2.0
- aircraft: Cessna 172P (JSBSim 'c172p' model)
  conditions:
  - cruise
  gains:
    k_r: 0.051150425498197656
    tau_w: 0.5
  tuned:
    seed: 0
    method: 'spec-driven tuning (CONDUIT phases: Level 1 first, then the soft objectives) of k_r, tau_w
      over 1 condition(s): 16 Sobol starts (seed 0), SLSQP refinement of the 3 best; 32 evaluations; worst
      normalised margin +0.502'
    evaluations: 32
    worst_margin: 0.5016
    history:
      worst: [0.4963, -0.04352, 0.4638, 0.4119, 0.3509, 0.08936, 0.4926, 0.2409, -0.0229, -0.3473, 0.4695,
        0.2219, 0.321, 0.08615, 0.4993, 0.2831, 0.1814, 0.4993, 0.4993, 0.5016, 0.5016, 0.5016, 0.4963,
        0.4963, 0.5005, 0.5005, 0.5005, 0.4694, 0.4694, 0.495, 0.495, 0.495]
      objective: [0.2, null, 3.331, 1.699, 4.981, 9.006, 0.856, 4.802, null, null, 0.3725, 11.05, 6.963,
        10.05, 0.1757, 5.059, 9.155, 0.1757, 0.1758, 0.1, 0.1, 0.1, 0.2, 0.2001, 0.1, 0.1, 0.1, 0.3725,
        0.3727, 0.1, 0.1, 0.1]
    margins:
      cruise:
        closed-loop stability: 0.5016
        gain margin (delta_r_cmd): 2.0
        phase margin (delta_r_cmd): 2.0
        gain margin (r_meas): 2.0
        phase margin (r_meas): 2.0
        MIL-F-8785C dutch_roll_damping: 1.748
        MIL-F-8785C dutch_roll_frequency: 2.0
        steady-turn opposition (r_meas): 2.0
- aircraft: Boeing 747 (cruise, 40 000 ft, M 0.8)
  conditions:
  - cruise_40kft_M08
  gains:
    k_r: 0.9278704472148974
    tau_w: 2.1410062445749363
  tuned:
    seed: 0
    method: 'spec-driven tuning (CONDUIT phases: Level 1 first, then the soft objectives) of k_r, tau_w
      over 1 condition(s): 16 Sobol starts (seed 0), SLSQP refinement of the 3 best; 165 evaluations;
      worst normalised margin +0.010'
    evaluations: 165
    worst_margin: 0.01
    history:
      worst: [0.1068, -0.3734, -0.5884, -0.6457, -0.0213, 0.04594, -0.7502, -0.5754, -0.8824, -1.0, -0.6146,
        -0.7236, -0.1614, 0.04558, -0.755, -0.3927, -0.001446, 0.1067, 0.1067, -0.2201, 0.04438, 0.04432,
        0.04478, -0.06508, -0.06489, -0.06474, 0.008518, 0.008769, 0.008853, 0.009764, 0.01, 0.01011,
        0.009996, 0.01024, 0.01034, 0.01, 0.01024, 0.01034, 0.04592, 0.04592, -0.7761, -0.7761, -0.7761,
        -1.0, -0.7631, -0.7631, -0.763, -1.0, -0.6307, -0.6306, -0.6306, -0.2324, -0.2333, -0.2324, -0.4791,
        0.02409, 0.02407, 0.02408, 0.07705, 0.07703, 0.07703, 0.1003, 0.1003, 0.1003, -0.571, 0.1071,
        0.1071, 0.1071, -0.311, 0.1063, 0.1063, 0.1067, -0.03582, 0.096, 0.09601, 0.09642, -0.02258, 0.08694,
        0.08698, 0.08735, -0.01517, 0.0789, 0.07896, 0.07931, -0.01119, 0.06468, 0.06478, 0.06508, -0.004835,
        0.04163, 0.04178, 0.04202, 0.00282, 0.003043, 0.003166, 0.009739, 0.009977, 0.01008, 0.009993,
        0.01023, 0.01033, 0.01, 0.01024, 0.01034, 0.04556, 0.04557, -0.71, -0.71, -0.71, -0.6251, -0.625,
        -0.6251, -1.0, -0.2685, -0.2682, -0.2685, 0.01966, 0.01965, 0.01965, -0.3689, 0.0254, 0.02539,
        0.02539, -0.7577, 0.04271, 0.04269, 0.0427, 0.08838, 0.08836, 0.08836, -0.001631, -0.001152, -0.001558,
        -0.08817, -0.00184, -0.001369, -0.00175, -0.1698, -0.003693, -0.003235, -0.003576, -0.1838, -0.008762,
        -0.008332, -0.008604, -0.1586, -0.01738, -0.017, -0.01716, -0.08543, -0.02222, -0.0219, -0.02193,
        -0.01033, -0.01012, -0.00998, 0.008599, 0.008842, 0.008938, 0.009995, 0.01024, 0.01034, 0.01,
        0.01024, 0.01034]
      objective: [1.804, null, null, null, null, 4.283, null, null, null, null, null, null, null, 7.089,
        null, null, null, 1.804, 1.804, null, 1.678, 1.678, 1.678, null, null, null, 1.586, 1.586, 1.586,
        1.587, 1.587, 1.587, 1.587, 1.587, 1.587, 1.587, 1.587, 1.587, 4.283, 4.284, null, null, null,
        null, null, null, null, null, null, null, null, null, null, null, null, 4.845, 4.846, 4.846, 2.604,
        2.604, 2.605, 1.855, 1.856, 1.856, null, 1.746, 1.746, 1.746, null, 1.697, 1.698, 1.698, null,
        1.682, 1.682, 1.682, null, 1.669, 1.67, 1.67, null, 1.659, 1.659, 1.659, null, 1.641, 1.642, 1.642,
        null, 1.616, 1.617, 1.617, 1.582, 1.583, 1.583, 1.587, 1.587, 1.587, 1.587, 1.587, 1.587, 1.587,
        1.587, 1.587, 7.089, 7.091, null, null, null, null, null, null, null, null, null, null, 7.592,
        7.592, 7.595, null, 6.781, 6.781, 6.784, null, 5.395, 5.395, 5.397, 2.82, 2.82, 2.821, null, null,
        null, null, null, null, null, null, null, null, null, null, null, null, null, null, null, null,
        null, null, null, null, null, null, null, null, 1.586, 1.586, 1.586, 1.587, 1.587, 1.587, 1.587,
        1.587, 1.587]
    margins:
      cruise_40kft_M08:
        closed-loop stability: 0.1186
        gain margin (delta_r_cmd): 1.81
        phase margin (delta_r_cmd): 0.3583
        gain margin (r_meas): 1.81
        phase margin (r_meas): 0.3583
        MIL-F-8785C dutch_roll_damping: 0.01
        MIL-F-8785C dutch_roll_frequency: 1.027
        steady-turn opposition (r_meas): 2.0
schedules: []
